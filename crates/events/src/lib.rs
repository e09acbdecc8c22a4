//! The event bus the sumo-bridge publishes on: one stream per run, events encoded as
//! `star.v1.Event` protobuf. Two implementations behind [`EventBus`]: [`RedisBus`] (Redis
//! Streams, bounded with MAXLEN) for production, [`InProcessBus`] as the embedded default and
//! for unit tests. Readers poll with a position, so a consumer that restarts resumes where it
//! left off and duplicates are recognisable by `Event::sequence`.
use prost::Message as _;
use star_domain::{Event, RunId};
use star_proto::pb;
use std::collections::HashMap;
use std::sync::Mutex;
use std::time::Duration;
use tokio::sync::Notify;

/// Events kept per run unless configured otherwise.
pub const DEFAULT_MAX_LEN: usize = 100_000;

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
}

fn encode(event: &Event) -> Vec<u8> {
    pb::Event::from(event.clone()).encode_to_vec()
}

fn decode(position: &str, bytes: &[u8]) -> Result<Event, BusError> {
    let corrupt = |message: String| BusError::Corrupt { position: position.to_owned(), message };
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
        f.debug_struct("RedisBus").field("max_len", &self.max_len).finish()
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
        Ok(Self { client, conn, max_len })
    }

    pub fn stream_key(run: &RunId) -> String {
        format!("star:events:{run}")
    }

    /// Entries currently held for `run`.
    pub async fn len(&self, run: &RunId) -> Result<usize, BusError> {
        let mut conn = self.conn.clone();
        Ok(redis::cmd("XLEN").arg(Self::stream_key(run)).query_async(&mut conn).await?)
    }
}

#[async_trait::async_trait]
impl EventBus for RedisBus {
    async fn publish(&self, event: &Event) -> Result<(), BusError> {
        let mut conn = self.conn.clone();
        let _: String = redis::cmd("XADD")
            .arg(Self::stream_key(&event.run))
            .arg("MAXLEN")
            .arg(self.max_len)
            .arg("*")
            .arg("event")
            .arg(encode(event))
            .query_async(&mut conn)
            .await?;
        Ok(())
    }

    async fn read(
        &self,
        run: &RunId,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        let wait = wait.min(Self::MAX_READ_WAIT);
        let key = [Self::stream_key(run)];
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
            let mut conn = self.client.get_multiplexed_async_connection_with_config(&config).await?;
            let options = redis::streams::StreamReadOptions::default().count(max).block(wait.as_millis().max(1) as usize);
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

/// The embedded default: per-run bounded buffers in memory; positions are offsets.
#[derive(Debug, Default)]
pub struct InProcessBus {
    max_len: usize,
    streams: Mutex<HashMap<RunId, (u64, std::collections::VecDeque<(u64, Vec<u8>)>)>>,
    published: Notify,
}

impl InProcessBus {
    pub fn new(max_len: usize) -> Self {
        Self { max_len: max_len.max(1), streams: Mutex::default(), published: Notify::new() }
    }

    fn after(&self, run: &RunId, after: &StreamPosition, max: usize) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        let first: u64 = after.0.parse().unwrap_or(0);
        let streams = self.streams.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        let Some((_, entries)) = streams.get(run) else { return Ok(Vec::new()) };
        entries
            .iter()
            .filter(|(n, _)| *n > first)
            .take(max)
            .map(|(n, bytes)| Ok((StreamPosition(n.to_string()), decode(&n.to_string(), bytes)?)))
            .collect()
    }
}

#[async_trait::async_trait]
impl EventBus for InProcessBus {
    async fn publish(&self, event: &Event) -> Result<(), BusError> {
        {
            let mut streams = self.streams.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
            let (last, entries) = streams.entry(event.run.clone()).or_default();
            *last += 1;
            entries.push_back((*last, encode(event)));
            while entries.len() > self.max_len {
                entries.pop_front();
            }
        }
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
