//! A run's events kept in its output directory (`events.ndjson.gz`: one JSON `Event` per line,
//! gzip), so any finished run can be replayed without the bus it was published on.
//! [`RecordingBus`] wraps the run's bus: every event published is also appended to the file,
//! once per sequence number (a retried publish is not written twice), in publishing order.
use crate::{BusError, EventBus, StreamPosition};
use flate2::Compression;
use flate2::read::MultiGzDecoder;
use flate2::write::GzEncoder;
use star_domain::{Event, RunId};
use std::fs::File;
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// The file name of a run's recorded events inside its output directory.
pub const RECORDING_FILE: &str = "events.ndjson.gz";

#[derive(Debug, thiserror::Error)]
pub enum RecordingError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}:{line}: not an event: {message}")]
    Parse {
        path: PathBuf,
        line: usize,
        message: String,
    },
}

struct Recorder {
    path: PathBuf,
    writer: Option<GzEncoder<BufWriter<File>>>,
    last_sequence: Option<u64>,
    failed: Option<String>,
}

/// An [`EventBus`] that publishes on `inner` and appends every new event to a recording.
#[derive(Clone)]
pub struct RecordingBus {
    inner: Arc<dyn EventBus>,
    recorder: Arc<Mutex<Recorder>>,
}

impl std::fmt::Debug for RecordingBus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RecordingBus")
            .field("inner", &self.inner)
            .finish_non_exhaustive()
    }
}

impl RecordingBus {
    /// Records into `path` (created, or truncated) what is published on `inner`.
    pub fn create(inner: Arc<dyn EventBus>, path: &Path) -> Result<Self, RecordingError> {
        let file = File::create(path).map_err(|source| RecordingError::Io {
            path: path.to_owned(),
            source,
        })?;
        Ok(Self {
            inner,
            recorder: Arc::new(Mutex::new(Recorder {
                path: path.to_owned(),
                writer: Some(GzEncoder::new(BufWriter::new(file), Compression::fast())),
                last_sequence: None,
                failed: None,
            })),
        })
    }

    /// Writes the gzip trailer. Events published afterwards still reach the inner bus but
    /// are not recorded. The first write error of the run, if any, is returned here (a
    /// recording must not stop a run, so publishing never fails because of it).
    pub fn finish(&self) -> Result<(), RecordingError> {
        let mut r = self
            .recorder
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let path = r.path.clone();
        let io = |source| RecordingError::Io {
            path: path.clone(),
            source,
        };
        if let Some(message) = r.failed.take() {
            return Err(io(std::io::Error::other(message)));
        }
        if let Some(writer) = r.writer.take() {
            writer.finish().map_err(io)?.flush().map_err(io)?;
        }
        Ok(())
    }

    fn record(&self, event: &Event) {
        let mut r = self
            .recorder
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if r.last_sequence.is_some_and(|last| event.sequence <= last) {
            return;
        }
        r.last_sequence = Some(event.sequence);
        let Some(writer) = r.writer.as_mut() else {
            return;
        };
        let written = serde_json::to_writer(&mut *writer, event)
            .map_err(std::io::Error::from)
            .and_then(|()| writer.write_all(b"\n"));
        if let Err(e) = written {
            r.failed.get_or_insert_with(|| e.to_string());
            r.writer = None;
        }
    }
}

#[async_trait::async_trait]
impl EventBus for RecordingBus {
    async fn publish(&self, event: &Event) -> Result<(), BusError> {
        self.inner.publish(event).await?;
        self.record(event);
        Ok(())
    }

    async fn read(
        &self,
        run: &RunId,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        self.inner.read(run, after, max, wait).await
    }

    async fn read_volumes(
        &self,
        after: &StreamPosition,
        max: usize,
        wait: Duration,
    ) -> Result<Vec<(StreamPosition, Event)>, BusError> {
        self.inner.read_volumes(after, max, wait).await
    }
}

/// Every event of a recording, in order. A recording cut off mid-file (a run that was
/// killed) yields the events before the cut; a line that is not an event is an error naming
/// the file and line.
pub fn read_recording(path: &Path) -> Result<Vec<Event>, RecordingError> {
    let file = File::open(path).map_err(|source| RecordingError::Io {
        path: path.to_owned(),
        source,
    })?;
    let mut events = Vec::new();
    for (i, line) in BufReader::new(MultiGzDecoder::new(file)).lines().enumerate() {
        let Ok(line) = line else {
            break; // the gzip stream ends early: the run stopped before finishing it
        };
        if line.trim().is_empty() {
            continue;
        }
        let event = serde_json::from_str(&line).map_err(|e| RecordingError::Parse {
            path: path.to_owned(),
            line: i + 1,
            message: e.to_string(),
        })?;
        events.push(event);
    }
    Ok(events)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::InProcessBus;
    use star_domain::{EventPayload, RejectionReason, RequestId};

    fn rejected(sequence: u64) -> Event {
        Event {
            run: RunId("r".into()),
            sequence,
            sim_time_s: sequence as f64,
            payload: EventPayload::RequestRejected {
                request: RequestId(format!("q{sequence}")),
                reason: RejectionReason::WaitExceeded,
            },
        }
    }

    #[tokio::test]
    async fn a_recording_holds_each_published_event_once_in_order() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(RECORDING_FILE);
        let inner: Arc<dyn EventBus> = Arc::new(InProcessBus::new(100));
        let bus = RecordingBus::create(inner.clone(), &path).unwrap();
        for s in [1, 2, 2, 3, 1] {
            bus.publish(&rejected(s)).await.unwrap();
        }
        bus.finish().unwrap();
        let recorded = read_recording(&path).unwrap();
        assert_eq!(recorded, vec![rejected(1), rejected(2), rejected(3)]);
        let on_bus = inner
            .read(&RunId("r".into()), &StreamPosition::start(), 10, Duration::ZERO)
            .await
            .unwrap();
        assert_eq!(on_bus.len(), 3, "the inner bus still gets every event");
    }

    #[tokio::test]
    async fn a_recording_cut_off_mid_file_yields_the_events_before_the_cut() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(RECORDING_FILE);
        let bus = RecordingBus::create(Arc::new(InProcessBus::new(100)), &path).unwrap();
        for s in 1..=200 {
            bus.publish(&rejected(s)).await.unwrap();
        }
        bus.finish().unwrap();
        let bytes = std::fs::read(&path).unwrap();
        std::fs::write(&path, &bytes[..bytes.len() - 20]).unwrap();
        let recorded = read_recording(&path).unwrap();
        assert!(!recorded.is_empty() && recorded.len() < 200, "{}", recorded.len());
        assert_eq!(recorded[..], (1..=recorded.len() as u64).map(rejected).collect::<Vec<_>>()[..]);
    }

    #[test]
    fn a_line_that_is_not_an_event_names_the_file_and_line() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(RECORDING_FILE);
        let mut gz = GzEncoder::new(File::create(&path).unwrap(), Compression::fast());
        writeln!(gz, "{}", serde_json::to_string(&rejected(1)).unwrap()).unwrap();
        writeln!(gz, "{{\"run\": 3}}").unwrap();
        gz.finish().unwrap();
        let err = read_recording(&path).unwrap_err().to_string();
        assert!(err.contains("events.ndjson.gz:2:"), "{err}");
    }
}
