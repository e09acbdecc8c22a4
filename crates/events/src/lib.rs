//! The event bus the sumo-bridge publishes on: one stream per run, events encoded as
//! `star.v1.Event` protobuf. Two implementations behind [`EventBus`]: [`RedisBus`] (Redis
//! Streams, bounded with MAXLEN) for production, [`InProcessBus`] as the embedded default and
//! for unit tests. Readers poll with a position, so a consumer that restarts resumes where it
//! left off. A run's events carry increasing sequence numbers, and publishing one at or below
//! the highest already published is a no-op: a publisher may retry (at-least-once delivery)
//! and each sequence number is still on the stream exactly once.
//!
//! Region-volume events also go to one shared stream ([`EventBus::read_volumes`]), so the
//! forecaster follows every run with one read instead of discovering run streams.
mod recording;

pub use recording::{RECORDING_FILE, RecordingBus, RecordingError, read_recording};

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

    /// The highest sequence number of `run` on its stream: what makes a retried publish a
    /// no-op.
    pub fn published_key(run: &RunId) -> String {
        format!("star:events:{run}:published")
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

/// Appends an event unless its sequence number is already on the run's stream, atomically
/// (a script runs whole, and AOF logs it whole): a publish retried after its answer was lost
/// is a no-op, so each sequence number is on the stream once. Region volumes also go to the
/// shared stream (KEYS[3]) in the same step, so a forecaster never sees volumes the run's
/// stream lacks. Returns 1 when appended, 0 when already there.
static PUBLISH_ONCE: std::sync::LazyLock<redis::Script> = std::sync::LazyLock::new(|| {
    redis::Script::new(
        r"
        local last = tonumber(redis.call('GET', KEYS[2]) or '0')
        if tonumber(ARGV[1]) <= last then return 0 end
        redis.call('XADD', KEYS[1], 'MAXLEN', ARGV[2], '*', 'event', ARGV[3])
        if KEYS[3] then
            redis.call('XADD', KEYS[3], 'MAXLEN', '~', ARGV[4], '*', 'event', ARGV[3])
        end
        redis.call('SET', KEYS[2], ARGV[1])
        return 1
        ",
    )
});

#[async_trait::async_trait]
impl EventBus for RedisBus {
    async fn publish(&self, event: &Event) -> Result<(), BusError> {
        let mut conn = self.conn.clone();
        let bytes = encode(event);
        let volumes_key = is_volumes(event).then_some(Self::VOLUMES_KEY);
        let mut invocation = PUBLISH_ONCE.prepare_invoke();
        invocation
            .key(Self::stream_key(&event.run))
            .key(Self::published_key(&event.run))
            .arg(event.sequence)
            .arg(self.max_len)
            .arg(&bytes)
            .arg(VOLUMES_MAX_LEN);
        if let Some(key) = volumes_key {
            invocation.key(key);
        }
        let _added: i64 = invocation.invoke_async(&mut conn).await?;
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
    /// The highest sequence number published per run (a retry at or below it is a no-op).
    sequences: Mutex<HashMap<RunId, u64>>,
    published: Notify,
}

impl InProcessBus {
    pub fn new(max_len: usize) -> Self {
        Self {
            max_len: max_len.max(1),
            streams: Mutex::default(),
            volumes: Mutex::default(),
            sequences: Mutex::default(),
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
        {
            let mut sequences = self
                .sequences
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            let last = sequences.entry(event.run.clone()).or_default();
            if event.sequence <= *last {
                return Ok(()); // already on the stream, as on Redis
            }
            *last = event.sequence;
        }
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
