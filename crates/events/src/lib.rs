//! The event bus the sumo-bridge publishes on: one stream per run, events encoded as
//! `star.v1.Event` protobuf. Two implementations behind [`EventBus`]: [`RedisBus`] (Redis
//! Streams, bounded with MAXLEN) for production, [`InProcessBus`] as the embedded default and
//! for unit tests. Readers poll with a position, so a consumer that restarts resumes where it
//! left off and duplicates are recognisable by `Event::sequence`.
//!
//! Region-volume events also go to one shared stream ([`EventBus::read_volumes`]), so the
//! forecaster follows every run with one read instead of discovering run streams.
use prost::Message as _;
use star_domain::{Event, RunId};
use star_proto::pb;
use std::collections::HashMap;
use std::sync::Mutex;
use std::time::Duration;
use tokio::sync::Notify;

/// Events kept per run unless configured otherwise.
pub const DEFAULT_MAX_LEN: usize = 100_000;
/// Region-volume events kept on the shared volumes stream (a 3-hour run has 120).
pub const VOLUMES_MAX_LEN: usize = 20_000;

fn is_volumes(event: &Event) -> bool {
    matches!(event.payload, star_domain::EventPayload::RegionVolumes(_))
}

#[derive(Debug, thiserror::Error)]
pub enum BusError {
    #[error("event bus unavailable: {0}")]
    Unavailable(#[from] redis::RedisError),
    #[error("undecodable event at {position}: {message}")]
    Corrupt { position: String, message: String },
}

/// Where a reader is in a run's stream; `StreamPosition::start()` reads from the beginning.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StreamPosition(pub String);

impl StreamPosition {
    pub fn start() -> Self {
        Self("0".into())
    }
}

#[async_trait::async_trait]
pub trait EventBus: Send + Sync + std::fmt::Debug {
    async fn publish(&self, event: &Event) -> Result<(), BusError>;
    /// Up to `max` events after `after`, waiting up to `wait` when there are none yet.
    async fn read(
        &self,
        run: &RunId,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError>;
    /// Up to `max` region-volume events of any run after `after`, waiting up to `wait`.
    async fn read_volumes(
        &self,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError>;
}

fn encode(event: &Event) -> Vec<u8> {
    pb::Event::from(event.clone()).encode_to_vec()
}

fn decode(position: &str, bytes: &[u8]) -> Result<Event, BusError> {
    let corrupt = |message: String| BusError::Corrupt {
        position: position.to_owned(),
        message,
    };
    let wire = pb::Event::decode(bytes).map_err(|e| corrupt(e.to_string()))?;
    Event::try_from(wire).map_err(|e| corrupt(e.to_string()))
}

/// Redis Streams: key `star:events:<run>`, field `event`, trimmed to `max_len` entries.
#[derive(Clone)]
pub struct RedisBus {
    client: redis::Client,
    conn: redis::aio::ConnectionManager,
    max_len: usize,
}

impl std::fmt::Debug for RedisBus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RedisBus")
            .field("max_len", &self.max_len)
            .finish()
    }
}

impl RedisBus {
    /// Blocking reads wait up to this long; the connection's response timeout must exceed it.
    pub const MAX_READ_WAIT: Duration = Duration::from_secs(30);

    pub async fn connect(url: &str, max_len: usize) -> Result<Self, BusError> {
        let client = redis::Client::open(url)?;
        let config = redis::aio::ConnectionManagerConfig::new()
            .set_connection_timeout(Some(Duration::from_secs(5)))
            .set_response_timeout(Some(Self::MAX_READ_WAIT + Duration::from_secs(5)));
        let conn = redis::aio::ConnectionManager::new_with_config(client.clone(), config).await?;
        Ok(Self {
            client,
            conn,
            max_len,
        })
    }

    pub fn stream_key(run: &RunId) -> String {
        format!("star:events:{run}")
    }

    /// The shared stream of every run's region volumes.
    pub const VOLUMES_KEY: &'static str = "star:volumes";

    /// Entries currently held for `run`.
    pub async fn len(&self, run: &RunId) -> Result<usize, BusError> {
        let mut conn = self.conn.clone();
        Ok(redis::cmd("XLEN")
            .arg(Self::stream_key(run))
            .query_async(&mut conn)
            .await?)
    }
}

#[async_trait::async_trait]
impl EventBus for RedisBus {
    async fn publish(&self, event: &Event) -> Result<(), BusError> {
        let mut conn = self.conn.clone();
        let bytes = encode(event);
        let mut pipe = redis::pipe();
        // Both entries or neither: a forecaster never sees volumes the run's stream lacks.
        pipe.atomic()
            .cmd("XADD")
            .arg(Self::stream_key(&event.run))
            .arg("MAXLEN")
            .arg(self.max_len)
            .arg("*")
            .arg("event")
            .arg(&bytes)
            .ignore();
        if is_volumes(event) {
            pipe.cmd("XADD")
                .arg(Self::VOLUMES_KEY)
                .arg("MAXLEN")
                .arg("~")
                .arg(VOLUMES_MAX_LEN)
                .arg("*")
                .arg("event")
                .arg(&bytes)
                .ignore();
        }
        let () = pipe.query_async(&mut conn).await?;
        Ok(())
    }

    async fn read(
        &self,
        run: &RunId,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        self.read_key(Self::stream_key(run), after, max, wait).await
    }

    async fn read_volumes(
        &self,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        self.read_key(Self::VOLUMES_KEY.to_owned(), after, max, wait)
            .await
    }
}

impl RedisBus {
    async fn read_key(
        &self,
        key: String,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        let wait = wait.min(Self::MAX_READ_WAIT);
        let key = [key];
        let position = [after.0.as_str()];
        let reply: Option<redis::streams::StreamReadReply> = if wait.is_zero() {
            // BLOCK 0 would mean "forever": a non-blocking read has no BLOCK at all.
            let options = redis::streams::StreamReadOptions::default().count(max);
            let mut conn = self.conn.clone();
            redis::AsyncCommands::xread_options(&mut conn, &key, &position, &options).await?
        } else {
            // A blocking XREAD stalls every command behind it on a multiplexed connection, so
            // it gets a connection of its own.
            let config = redis::AsyncConnectionConfig::new()
                .set_connection_timeout(Some(Duration::from_secs(5)))
                .set_response_timeout(Some(wait + Duration::from_secs(5)));
            let mut conn = self
                .client
                .get_multiplexed_async_connection_with_config(&config)
                .await?;
            let options = redis::streams::StreamReadOptions::default()
                .count(max)
                .block(wait.as_millis().max(1) as usize);
            redis::AsyncCommands::xread_options(&mut conn, &key, &position, &options).await?
        };
        let mut out = Vec::new();
        for key in reply.map(|r| r.keys).unwrap_or_default() {
            for entry in key.ids {
                let bytes: Vec<u8> = entry.get("event").ok_or_else(|| BusError::Corrupt {
                    position: entry.id.clone(),
                    message: "entry without an 'event' field".into(),
                })?;
                out.push((StreamPosition(entry.id.clone()), decode(&entry.id, &bytes)?));
            }
        }
        Ok(out)
    }
}

/// One bounded stream: the offset of its first kept entry and the (offset, event) entries.
type BoundedStream = (u64, std::collections::VecDeque<(u64, Vec<u8>)>);

/// The embedded default: per-run bounded buffers in memory; positions are offsets.
#[derive(Debug, Default)]
pub struct InProcessBus {
    max_len: usize,
    streams: Mutex<HashMap<RunId, BoundedStream>>,
    volumes: Mutex<BoundedStream>,
    published: Notify,
}

impl InProcessBus {
    pub fn new(max_len: usize) -> Self {
        Self {
            max_len: max_len.max(1),
            streams: Mutex::default(),
            volumes: Mutex::default(),
            published: Notify::new(),
        }
    }

    fn after(
        &self,
        run: Option<&RunId>,
        after: &StreamPosition,
        max: usize,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        let first: u64 = after.0.parse().unwrap_or(0);
        let read = |entries: &std::collections::VecDeque<(u64, Vec<u8>)>| {
            entries
                .iter()
                .filter(|(n, _)| *n > first)
                .take(max)
                .map(|(n, bytes)| {
                    Ok((
                        StreamPosition(n.to_string()),
                        decode(&n.to_string(), bytes)?,
                    ))
                })
                .collect()
        };
        match run {
            Some(run) => {
                let streams = self
                    .streams
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner);
                streams
                    .get(run)
                    .map_or_else(|| Ok(Vec::new()), |(_, entries)| read(entries))
            }
            None => read(
                &self
                    .volumes
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner)
                    .1,
            ),
        }
    }

    async fn wait_for(
        &self,
        run: Option<&RunId>,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        let deadline = tokio::time::Instant::now() + wait;
        loop {
            // Register interest before looking, so a publish in between is not missed.
            let notified = self.published.notified();
            let found = self.after(run, after, max)?;
            if !found.is_empty() || tokio::time::Instant::now() >= deadline {
                return Ok(found);
            }
            if tokio::time::timeout_at(deadline, notified).await.is_err() {
                return self.after(run, after, max);
            }
        }
    }
}

fn push_bounded(
    stream: &mut (u64, std::collections::VecDeque<(u64, Vec<u8>)>),
    bytes: Vec<u8>,
    max_len: usize,
) {
    let (last, entries) = stream;
    *last += 1;
    entries.push_back((*last, bytes));
    while entries.len() > max_len {
        entries.pop_front();
    }
}

#[async_trait::async_trait]
impl EventBus for InProcessBus {
    async fn publish(&self, event: &Event) -> Result<(), BusError> {
        let bytes = encode(event);
        if is_volumes(event) {
            push_bounded(
                &mut self
                    .volumes
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner),
                bytes.clone(),
                VOLUMES_MAX_LEN,
            );
        }
        let mut streams = self
            .streams
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        push_bounded(
            streams.entry(event.run.clone()).or_default(),
            bytes,
            self.max_len,
        );
        drop(streams);
        self.published.notify_waiters();
        Ok(())
    }

    async fn read(
        &self,
        run: &RunId,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        self.wait_for(Some(run), after, max, wait).await
    }

    async fn read_volumes(
        &self,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        self.wait_for(None, after, max, wait).await
    }
}
