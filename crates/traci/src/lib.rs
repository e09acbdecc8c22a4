//! A TraCI client over TCP (protocol version 22, SUMO 1.28).
//!
//! Written here rather than taken from the `traci-rs` crate: that crate is young, EPL-2.0,
//! and drops the response SUMO sends with a new subscription (the current values), which the
//! decision loop needs on the step it subscribes. The protocol is small: big-endian values;
//! a message is `int32 total length` then commands, each `[ubyte len | 0, int32 len][id][payload]`;
//! every reply starts with one status block per command.
//!
//! Blocking I/O on purpose: one simulation has one client and every call waits for SUMO.

mod commands;
mod listener;
mod memory;
pub mod sumo;
mod wire;

pub use memory::peak_rss_mib;

use crate::sumo::SumoInstall;
use std::io::{BufReader, BufWriter, Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::process::{Child, Stdio};
use std::time::{Duration, Instant};
use wire::{Cursor, Payload, read_subscription};

/// Command and variable ids (SUMO's `traci/constants.py`).
pub mod ids {
    pub const TRACI_VERSION: i32 = 22;
    pub const CMD_GETVERSION: u8 = 0x00;
    pub const CMD_SIMSTEP: u8 = 0x02;
    pub const CMD_CLOSE: u8 = 0x7F;
    pub const CMD_GET_VEHICLE_VARIABLE: u8 = 0xa4;
    pub const CMD_SUBSCRIBE_VEHICLE_VARIABLE: u8 = 0xd4;
    pub const RESPONSE_SUBSCRIBE_VEHICLE_VARIABLE: u8 = 0xe4;
    pub const CMD_GET_SIM_VARIABLE: u8 = 0xab;
    pub const VAR_SPEED: u8 = 0x40;
    pub const VAR_ROAD_ID: u8 = 0x50;
    pub const VAR_LANEPOSITION: u8 = 0x56;
    pub const VAR_CO2EMISSION: u8 = 0x60;
    pub const VAR_ACCELERATION: u8 = 0x72;
    pub const VAR_DISTANCE: u8 = 0x84;
    pub const VAR_TIME: u8 = 0x66;
    pub const VAR_DEPARTED_VEHICLES_IDS: u8 = 0x74;
    pub const VAR_ARRIVED_VEHICLES_IDS: u8 = 0x7a;
    pub const VAR_TELEPORT_STARTING_VEHICLES_IDS: u8 = 0x76;
    pub const CMD_SET_VEHICLE_VARIABLE: u8 = 0xc4;
    pub const CMD_TAXI_DISPATCH: u8 = 0x21;
    pub const CMD_CHANGETARGET: u8 = 0x31;
    pub const CMD_GET_EDGE_VARIABLE: u8 = 0xaa;
    pub const VAR_CURRENT_TRAVELTIME: u8 = 0x5a;
    pub const CMD_GET_PERSON_VARIABLE: u8 = 0xae;
    pub const VAR_TAXI_RESERVATIONS: u8 = 0xc6;
    pub const CMD_SET_PERSON_VARIABLE: u8 = 0xce;
    pub const REMOVE: u8 = 0x81;
    pub const REMOVE_VAPORIZED: u8 = 0x03;
    pub const CMD_STOP: u8 = 0x12;
    pub const CMD_RESUME: u8 = 0x19;
    pub const STOP_PARKING: u8 = 0x01;
    pub const VAR_STOPSTATE: u8 = 0xb5;
    pub const VAR_EDGES: u8 = 0x54;
    pub const VAR_ROUTE_INDEX: u8 = 0x69;
    pub const LAST_STEP_VEHICLE_NUMBER: u8 = 0x10;
    pub const FIND_ROUTE: u8 = 0x86;
    /// Route with the travel times the rerouting device measures (smoothed, live traffic).
    pub const ROUTING_MODE_AGGREGATED: i32 = 1;
    pub const INVALID_DOUBLE: f64 = -1_073_741_824.0;
    pub const RTYPE_OK: u8 = 0x00;
    pub const RTYPE_NOTIMPLEMENTED: u8 = 0x01;
    pub const RTYPE_ERR: u8 = 0xFF;
}

#[derive(Debug, thiserror::Error)]
pub enum TraciError {
    #[error("TraCI connection failed: {0}")]
    Io(#[from] std::io::Error),
    #[error("SUMO rejected command 0x{command:02x}: {message}")]
    Sumo { command: u8, message: String },
    #[error("SUMO does not implement command 0x{command:02x}: {message}")]
    NotImplemented { command: u8, message: String },
    #[error("TraCI protocol error: {0}")]
    Protocol(String),
    #[error("could not start SUMO ({binary}): {message}")]
    Launch { binary: String, message: String },
}

impl TraciError {
    /// SUMO could not listen on the port it was given (another process took it first).
    pub fn port_taken(&self) -> bool {
        matches!(self, Self::Launch { message, .. } if message.contains("Address already in use"))
    }
}

pub type Result<T> = std::result::Result<T, TraciError>;

/// A typed TraCI value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    UByte(u8),
    Byte(i8),
    Int(i32),
    Double(f64),
    String(String),
    StringList(Vec<String>),
    DoubleList(Vec<f64>),
    Position2D(f64, f64),
    Position3D(f64, f64, f64),
    Color([u8; 4]),
    Compound(Vec<Value>),
}

impl Value {
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Self::Double(v) => Some(*v),
            Self::Int(v) => Some(f64::from(*v)),
            _ => None,
        }
    }

    pub fn as_str(&self) -> Option<&str> {
        match self {
            Self::String(s) => Some(s),
            _ => None,
        }
    }
}

/// The values of one subscribed object, as SUMO reports them.
#[derive(Debug, Clone, PartialEq)]
pub struct SubscriptionResult {
    pub response: u8,
    pub object: String,
    pub values: Vec<(u8, Value)>,
}

impl SubscriptionResult {
    pub fn get(&self, variable: u8) -> Option<&Value> {
        self.values
            .iter()
            .find(|(v, _)| *v == variable)
            .map(|(_, value)| value)
    }
}

/// A taxi reservation: one or more persons waiting for a ride (SUMO's `Reservation`).
#[derive(Debug, Clone, PartialEq)]
pub struct Reservation {
    pub id: String,
    pub persons: Vec<String>,
    pub group: String,
    pub from_edge: String,
    pub to_edge: String,
    pub depart_pos_m: f64,
    pub arrival_pos_m: f64,
    pub depart_s: f64,
    pub reservation_time_s: f64,
    /// SUMO's state bits: 1 new, 2 retrieved, 4 assigned, 8 picked up.
    pub state: i32,
}

impl Reservation {
    fn from_value(value: Value) -> Result<Self> {
        let bad = |what: &str| TraciError::Protocol(format!("reservation: {what}"));
        let Value::Compound(fields) = value else {
            return Err(bad("not a compound"));
        };
        let mut it = fields.into_iter();
        let mut next = || it.next().ok_or_else(|| bad("too few fields"));
        let string = |v: Value| match v {
            Value::String(s) => Ok(s),
            _ => Err(bad("expected a string")),
        };
        let number = |v: Value| v.as_f64().ok_or_else(|| bad("expected a number"));
        Ok(Self {
            id: string(next()?)?,
            persons: match next()? {
                Value::StringList(l) => l,
                _ => return Err(bad("expected the person list")),
            },
            group: string(next()?)?,
            from_edge: string(next()?)?,
            to_edge: string(next()?)?,
            depart_pos_m: number(next()?)?,
            arrival_pos_m: number(next()?)?,
            depart_s: number(next()?)?,
            reservation_time_s: number(next()?)?,
            state: match next()? {
                Value::Int(i) => i,
                _ => return Err(bad("expected the state")),
            },
        })
    }
}
/// Ports [`TraciClient::launch`] tries before it gives up on SUMO finding one free.
pub const LAUNCH_ATTEMPTS: usize = 5;

/// A port the OS says is free now, for SUMO to listen on (it listens, we connect).
fn free_port() -> std::io::Result<u16> {
    Ok(TcpListener::bind("127.0.0.1:0")?.local_addr()?.port())
}

/// How long `TraciClient::launch` waits for SUMO to open its TraCI port, in seconds.
pub const SUMO_START_TIMEOUT_VAR: &str = "STAR_SUMO_START_TIMEOUT_S";
/// SUMO opens the port only after it has read the network, which on a busy 2-core machine
/// running several simulations took over 30 s for Lower Manhattan. A SUMO that exits is seen
/// at once, so a generous wait costs nothing when the inputs are bad.
const DEFAULT_SUMO_START_TIMEOUT: Duration = Duration::from_secs(300);

fn sumo_start_timeout() -> std::result::Result<Duration, String> {
    parse_start_timeout(std::env::var(SUMO_START_TIMEOUT_VAR).ok().as_deref())
}

fn parse_start_timeout(value: Option<&str>) -> std::result::Result<Duration, String> {
    let Some(value) = value.map(str::trim).filter(|v| !v.is_empty()) else {
        return Ok(DEFAULT_SUMO_START_TIMEOUT);
    };
    match value.parse::<f64>() {
        Ok(secs) if secs.is_finite() && secs > 0.0 => Ok(Duration::from_secs_f64(secs)),
        _ => Err(format!(
            "{SUMO_START_TIMEOUT_VAR}={value:?} is not a positive number of seconds"
        )),
    }
}

/// SUMO's standard error, read on a thread of its own for the whole run: each line goes to
/// the log (target `sumo`), and the last ones are kept for an error message.
struct StderrTail {
    lines: std::sync::Arc<std::sync::Mutex<std::collections::VecDeque<String>>>,
    closed: std::sync::mpsc::Receiver<()>,
}

impl StderrTail {
    /// Lines kept for a launch error.
    const KEPT: usize = 40;

    fn drain(pipe: Option<std::process::ChildStderr>) -> Self {
        let lines = std::sync::Arc::new(std::sync::Mutex::new(std::collections::VecDeque::new()));
        let (at_end, closed) = std::sync::mpsc::channel::<()>();
        if let Some(pipe) = pipe {
            let kept = lines.clone();
            std::thread::spawn(move || {
                use std::io::BufRead as _;
                for line in BufReader::new(pipe)
                    .lines()
                    .map_while(std::result::Result::ok)
                {
                    tracing::warn!(target: "sumo", "{line}");
                    let mut kept = kept
                        .lock()
                        .unwrap_or_else(std::sync::PoisonError::into_inner);
                    if kept.len() == Self::KEPT {
                        kept.pop_front();
                    }
                    kept.push_back(line);
                }
                drop(at_end);
            });
        }
        Self { lines, closed }
    }

    /// The last lines, once SUMO closed its end (it exited) or after 5 s.
    fn until_closed(&self) -> String {
        let _ = self.closed.recv_timeout(Duration::from_secs(5));
        let kept = self
            .lines
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        kept.iter()
            .map(String::as_str)
            .collect::<Vec<_>>()
            .join("\n")
            .trim()
            .to_owned()
    }
}

/// A connection to one SUMO process.
#[derive(Debug)]
pub struct TraciClient {
    reader: BufReader<TcpStream>,
    writer: BufWriter<TcpStream>,
    child: Option<Child>,
}

impl TraciClient {
    /// Peak resident memory (MiB) of the SUMO process this client started, so far; `None`
    /// for a SUMO it did not start, or where /proc cannot tell.
    pub fn sumo_peak_rss_mib(&self) -> Option<f64> {
        peak_rss_mib(self.child.as_ref()?.id())
    }

    /// Starts `sumo` with `args` plus a free `--remote-port`, and connects to it.
    pub fn launch(sumo: &SumoInstall, args: &[String]) -> Result<Self> {
        Self::launch_on_ports(sumo, args, std::iter::repeat_with(free_port))
    }

    /// [`Self::launch`] on the first of `ports` SUMO can listen on: a port free when it was
    /// chosen can be taken by another process before SUMO binds it (several simulations
    /// starting at once), and SUMO then exits with "Address already in use"; the next port
    /// is tried, [`LAUNCH_ATTEMPTS`] in all. Any other failure is returned at once.
    pub fn launch_on_ports(
        sumo: &SumoInstall,
        args: &[String],
        ports: impl IntoIterator<Item = std::io::Result<u16>>,
    ) -> Result<Self> {
        let mut last = None;
        for port in ports.into_iter().take(LAUNCH_ATTEMPTS) {
            match Self::launch_on(sumo, args, port?) {
                Err(e) if e.port_taken() => {
                    tracing::warn!(error = %e, "SUMO's TraCI port was taken before it bound it; trying another");
                    last = Some(e);
                }
                other => return other,
            }
        }
        Err(last.unwrap_or_else(|| TraciError::Launch {
            binary: sumo.binary("sumo").display().to_string(),
            message: "no port to listen on".into(),
        }))
    }

    fn launch_on(sumo: &SumoInstall, args: &[String], port: u16) -> Result<Self> {
        let binary = sumo.binary("sumo");
        let launch_error = |message: String| TraciError::Launch {
            binary: binary.display().to_string(),
            message,
        };
        let start_timeout = sumo_start_timeout().map_err(launch_error)?;
        let mut child = sumo
            .command("sumo")
            .args(args)
            .args(["--remote-port", &port.to_string(), "--no-step-log", "true"])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| launch_error(e.to_string()))?;
        // Read from the start: SUMO writes its loading warnings before it answers the
        // handshake, and a full pipe would block it there for ever.
        let stderr = StderrTail::drain(child.stderr.take());
        let addr: SocketAddr = ([127, 0, 0, 1], port).into();
        let started = Instant::now();
        let mut held_by_another = false;
        loop {
            if let Some(status) = child.try_wait()? {
                return Err(launch_error(format!(
                    "exited with {status}: {}",
                    stderr.until_closed()
                )));
            }
            let listener = listener::on_port(port, child.id());
            held_by_another |= listener == listener::Listener::Other;
            let connected = match listener {
                listener::Listener::Ours | listener::Listener::Unknown => {
                    TcpStream::connect_timeout(&addr, Duration::from_millis(200)).ok()
                }
                // Another process's listener: ours is about to exit with "Address already
                // in use" (seen above on the next turn), and theirs is not ours to take.
                listener::Listener::Other | listener::Listener::Nobody => None,
            };
            let Some(stream) = connected else {
                if started.elapsed() >= start_timeout {
                    let _ = child.kill();
                    let _ = child.wait();
                    let holder = if held_by_another {
                        "; another process listens on it"
                    } else {
                        ""
                    };
                    return Err(launch_error(format!(
                        "no TraCI server of its own on {addr} after {} s ({SUMO_START_TIMEOUT_VAR}){holder}",
                        start_timeout.as_secs()
                    )));
                }
                std::thread::sleep(Duration::from_millis(50));
                continue;
            };
            // SUMO opens the port before it loads its inputs: a bad configuration shows up
            // as a dropped connection on the first command, so handshake here, within the
            // start timeout (a SUMO that never answers is an error, not a hang).
            stream.set_read_timeout(Some(start_timeout))?;
            let mut client = Self::from_stream(stream)?;
            let handshake = client.version();
            client.reader.get_ref().set_read_timeout(None)?;
            return match handshake {
                Ok((api, _)) if api == ids::TRACI_VERSION => {
                    client.child = Some(child);
                    Ok(client)
                }
                Ok((api, version)) => {
                    let _ = child.kill();
                    let _ = child.wait();
                    Err(launch_error(format!(
                        "{version} speaks TraCI {api}, expected {}",
                        ids::TRACI_VERSION
                    )))
                }
                Err(e) => {
                    // It dropped the connection because it is exiting: give it time to say why.
                    let exited = Instant::now();
                    while child.try_wait()?.is_none() && exited.elapsed() < Duration::from_secs(10)
                    {
                        std::thread::sleep(Duration::from_millis(50));
                    }
                    let _ = child.kill();
                    let status = child.wait()?;
                    Err(launch_error(format!(
                        "exited with {status} ({e}): {}",
                        stderr.until_closed()
                    )))
                }
            };
        }
    }

    /// Connects to a SUMO already listening on `addr`.
    pub fn connect(addr: SocketAddr) -> Result<Self> {
        Self::from_stream(TcpStream::connect(addr)?)
    }

    fn from_stream(stream: TcpStream) -> Result<Self> {
        // Every call is a small request/response: Nagle's delay would dominate.
        stream.set_nodelay(true)?;
        Ok(Self {
            reader: BufReader::new(stream.try_clone()?),
            writer: BufWriter::new(stream),
            child: None,
        })
    }

    fn encode_command(out: &mut Vec<u8>, command: u8, body: &[u8]) {
        if body.len() + 2 <= 255 {
            out.push((body.len() + 2) as u8);
        } else {
            out.push(0);
            out.extend_from_slice(&((body.len() + 6) as i32).to_be_bytes());
        }
        out.push(command);
        out.extend_from_slice(body);
    }

    /// Writes one message holding `commands` and reads the whole reply.
    fn exchange(&mut self, commands: &[u8]) -> Result<Vec<u8>> {
        self.writer
            .write_all(&((commands.len() + 4) as i32).to_be_bytes())?;
        self.writer.write_all(commands)?;
        self.writer.flush()?;
        let mut len = [0u8; 4];
        self.reader.read_exact(&mut len)?;
        let total = i32::from_be_bytes(len);
        let body_len = usize::try_from(total - 4)
            .map_err(|_| TraciError::Protocol(format!("bad message length {total}")))?;
        let mut reply = vec![0u8; body_len];
        self.reader.read_exact(&mut reply)?;
        Ok(reply)
    }

    /// Reads one status block; `Err` carries SUMO's message for a failed command.
    fn status(c: &mut Cursor<'_>, command: u8) -> Result<()> {
        let end = c.command_start()?;
        let answered = c.ubyte()?;
        let result = c.ubyte()?;
        let message = c.string()?;
        c.pos = end;
        if answered != command {
            return Err(TraciError::Protocol(format!(
                "status for 0x{answered:02x}, expected 0x{command:02x}"
            )));
        }
        match result {
            ids::RTYPE_OK => Ok(()),
            ids::RTYPE_NOTIMPLEMENTED => Err(TraciError::NotImplemented { command, message }),
            _ => Err(TraciError::Sumo { command, message }),
        }
    }

    /// Sends one command and returns the reply after the status block.
    fn call(&mut self, command: u8, payload: Payload) -> Result<Vec<u8>> {
        let mut cmd = Vec::with_capacity(payload.0.len() + 6);
        Self::encode_command(&mut cmd, command, &payload.0);
        let reply = self.exchange(&cmd)?;
        let mut c = Cursor {
            data: &reply,
            pos: 0,
        };
        Self::status(&mut c, command)?;
        Ok(reply[c.pos..].to_vec())
    }

    /// The same get command for many objects in one message (one round trip): what makes
    /// reading every edge of a city network each decision step cheap.
    pub fn get_many(&mut self, command: u8, variable: u8, objects: &[&str]) -> Result<Vec<Value>> {
        let mut message = Vec::with_capacity(objects.len() * 24);
        for object in objects {
            let body = Payload::default().ubyte(variable).string(object);
            Self::encode_command(&mut message, command, &body.0);
        }
        let reply = self.exchange(&message)?;
        let mut c = Cursor {
            data: &reply,
            pos: 0,
        };
        let mut first_error = None;
        let mut values = Vec::with_capacity(objects.len());
        for object in objects {
            // Every command gets a status; only a successful one is followed by its response.
            if let Err(e) = Self::status(&mut c, command) {
                first_error.get_or_insert(e);
                continue;
            }
            let end = c.command_start()?;
            let _response = c.ubyte()?;
            let var = c.ubyte()?;
            let id = c.string()?;
            if var != variable || id != *object {
                return Err(TraciError::Protocol(format!(
                    "answer for 0x{var:02x} '{id}', asked 0x{variable:02x} '{object}'"
                )));
            }
            values.push(c.value()?);
            c.pos = end;
        }
        match first_error {
            Some(e) => Err(e),
            None => Ok(values),
        }
    }

    /// A number per object, e.g. every edge's travel time or vehicle count.
    pub fn get_many_f64(
        &mut self,
        command: u8,
        variable: u8,
        objects: &[&str],
    ) -> Result<Vec<f64>> {
        self.get_many(command, variable, objects)?
            .into_iter()
            .map(|v| {
                v.as_f64()
                    .ok_or_else(|| TraciError::Protocol(format!("expected a number, got {v:?}")))
            })
            .collect()
    }

    /// (TraCI API version, SUMO version string).
    pub fn version(&mut self) -> Result<(i32, String)> {
        let reply = self.call(ids::CMD_GETVERSION, Payload::default())?;
        let mut c = Cursor {
            data: &reply,
            pos: 0,
        };
        c.command_start()?;
        c.ubyte()?;
        Ok((c.int()?, c.string()?))
    }

    /// Advances the simulation to `target_s` (0: one step) and returns the subscription results.
    pub fn step(&mut self, target_s: f64) -> Result<Vec<SubscriptionResult>> {
        let reply = self.call(ids::CMD_SIMSTEP, Payload::default().double(target_s))?;
        let mut c = Cursor {
            data: &reply,
            pos: 0,
        };
        let n = c.count()?;
        (0..n).map(|_| read_subscription(&mut c)).collect()
    }

    fn get(&mut self, command: u8, variable: u8, object: &str) -> Result<Value> {
        self.get_with(command, variable, object, Payload::default())
    }

    /// A get command whose variable takes a typed parameter (`parameter` is appended).
    fn get_with(
        &mut self,
        command: u8,
        variable: u8,
        object: &str,
        parameter: Payload,
    ) -> Result<Value> {
        let mut payload = Payload::default().ubyte(variable).string(object);
        payload.0.extend_from_slice(&parameter.0);
        let reply = self.call(command, payload)?;
        let mut c = Cursor {
            data: &reply,
            pos: 0,
        };
        c.command_start()?;
        let _response = c.ubyte()?;
        let var = c.ubyte()?;
        let id = c.string()?;
        if var != variable || id != object {
            return Err(TraciError::Protocol(format!(
                "answer for 0x{var:02x} '{id}', asked 0x{variable:02x} '{object}'"
            )));
        }
        c.value()
    }

    fn set(&mut self, command: u8, variable: u8, object: &str, value: Payload) -> Result<()> {
        let mut payload = Payload::default().ubyte(variable).string(object);
        payload.0.extend_from_slice(&value.0);
        self.call(command, payload).map(drop)
    }
}

impl Drop for TraciClient {
    fn drop(&mut self) {
        // A client dropped without close() must not leave SUMO running.
        if let Some(mut child) = self.child.take() {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sumo_start_timeout_defaults_parses_and_rejects_nonsense() {
        assert_eq!(parse_start_timeout(None), Ok(DEFAULT_SUMO_START_TIMEOUT));
        assert_eq!(
            parse_start_timeout(Some(" ")),
            Ok(DEFAULT_SUMO_START_TIMEOUT)
        );
        assert_eq!(
            parse_start_timeout(Some("2.5")),
            Ok(Duration::from_millis(2500))
        );
        for bad in ["0", "-3", "soon", "inf"] {
            let err = parse_start_timeout(Some(bad)).unwrap_err();
            assert!(
                err.contains(SUMO_START_TIMEOUT_VAR) && err.contains(bad),
                "{err}"
            );
        }
    }
}
