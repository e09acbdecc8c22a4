//! The dashboard's HTTP side: one page (its assets compiled into the binary), the runs it
//! shows as JSON, and a live feed per run as server-sent events. A run is either a recording
//! (replayed: every frame known at once) or followed live on an event bus (frames appended
//! as its steps complete; the feed pushes each one, nobody polls a database).
use crate::frames::{Frame, FrameBuilder, NetworkView};
use axum::extract::{Path as UrlPath, Query, State};
use axum::http::{StatusCode, header};
use axum::response::sse::{Event as SseEvent, KeepAlive, Sse};
use axum::response::{Html, IntoResponse, Response};
use serde::{Deserialize, Serialize};
use star_domain::{Event, RunId, RunStarted};
use star_events::{EventBus, RECORDING_FILE, StreamPosition, read_recording};
use star_roadnet::RoadNetwork;
use std::convert::Infallible;
use std::path::{Path, PathBuf};
use std::sync::{Arc, RwLock};
use std::time::Duration;
use tokio::sync::watch;

const INDEX_HTML: &str = include_str!("../assets/index.html");
const APP_JS: &str = include_str!("../assets/app.js");
const STYLE_CSS: &str = include_str!("../assets/style.css");

#[derive(Debug, thiserror::Error)]
pub enum DashboardError {
    #[error(transparent)]
    Recording(#[from] star_events::RecordingError),
    #[error(
        "{0}: no {RECORDING_FILE}: the run was made before runs recorded their events, or is not a run directory"
    )]
    NoRecording(PathBuf),
    #[error(
        "{source_name}: the run's events have no RunStarted, so its network is unknown: give --net"
    )]
    NoHeader { source_name: String },
    #[error(
        "{0}: no events logged for this run (an unknown run id, or a run made before runs logged their events)"
    )]
    NoEvents(String),
    #[error(transparent)]
    Network(#[from] star_roadnet::NetworkError),
    #[error("event bus: {0}")]
    Bus(#[from] star_events::BusError),
}

/// What `/api/runs` lists of a run.
#[derive(Debug, Clone, Serialize)]
pub struct RunSummary {
    pub id: String,
    pub label: String,
    pub live: bool,
    pub finished: bool,
    pub frames: usize,
    pub header: Option<RunStarted>,
}

/// One run the dashboard shows: its network and its frames, serialised once.
#[derive(Debug)]
pub struct RunView {
    id: String,
    label: String,
    live: bool,
    header: RwLock<Option<RunStarted>>,
    network: RwLock<Option<Arc<str>>>,
    frames: RwLock<Vec<Arc<str>>>,
    /// Frames so far and whether the run has ended; the live feeds wait on it.
    progress: watch::Sender<(usize, bool)>,
}

impl RunView {
    fn new(id: String, label: String, live: bool) -> Self {
        Self {
            id,
            label,
            live,
            header: RwLock::new(None),
            network: RwLock::new(None),
            frames: RwLock::new(Vec::new()),
            progress: watch::channel((0, false)).0,
        }
    }

    /// A finished run from its output directory's recording. `net` replaces the network file
    /// the recording names (a run made on another machine).
    pub fn from_run_dir(dir: &Path, net: Option<&Path>) -> Result<Self, DashboardError> {
        let path = dir.join(RECORDING_FILE);
        if !path.exists() {
            return Err(DashboardError::NoRecording(dir.to_owned()));
        }
        let events = read_recording(&path)?;
        let name = dir.file_name().map_or_else(
            || dir.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        Self::finished(name, &path.display().to_string(), &events, net)
    }

    /// A finished run from its events (`source_name` says where they came from, for errors).
    pub fn finished(
        id: String,
        source_name: &str,
        events: &[Event],
        net: Option<&Path>,
    ) -> Result<Self, DashboardError> {
        if events.is_empty() {
            return Err(DashboardError::NoEvents(source_name.to_owned()));
        }
        let network_file = match net {
            Some(n) => n.to_owned(),
            None => PathBuf::from(crate::frames::network_file(events).ok_or_else(|| {
                DashboardError::NoHeader {
                    source_name: source_name.to_owned(),
                }
            })?),
        };
        let network = RoadNetwork::load(&network_file)?;
        let view = Self::new(id.clone(), id, false);
        let mut builder = FrameBuilder::new(&network);
        for event in events {
            view.take(&network, &mut builder, event);
        }
        view.finish();
        Ok(view)
    }

    /// A run to follow on a bus; frames arrive through [`follow`].
    pub fn live(run: &RunId, label: &str) -> Self {
        Self::new(run.0.clone(), label.to_owned(), true)
    }

    pub fn id(&self) -> &str {
        &self.id
    }

    pub fn frame_count(&self) -> usize {
        self.progress.borrow().0
    }

    /// No more frames will come.
    pub fn finish(&self) {
        self.progress.send_modify(|p| p.1 = true);
    }

    fn take(&self, net: &RoadNetwork, builder: &mut FrameBuilder<'_>, event: &Event) {
        if let star_domain::EventPayload::RunStarted(h) = &event.payload {
            let view = NetworkView::new(net, &h.region_centroids);
            *write(&self.network) =
                Some(serde_json::to_string(&view).expect("serialisable").into());
            *write(&self.header) = Some(h.clone());
        }
        if let Some(frame) = builder.push(event) {
            self.append(&frame);
        }
    }

    fn append(&self, frame: &Frame) {
        let json: Arc<str> = serde_json::to_string(frame).expect("serialisable").into();
        let count = {
            let mut frames = write(&self.frames);
            frames.push(json);
            frames.len()
        };
        self.progress.send_modify(|p| p.0 = count);
    }

    fn summary(&self) -> RunSummary {
        let (frames, finished) = *self.progress.borrow();
        RunSummary {
            id: self.id.clone(),
            label: self.label.clone(),
            live: self.live,
            finished,
            frames,
            header: read(&self.header).clone(),
        }
    }
}

fn read<T>(lock: &RwLock<T>) -> std::sync::RwLockReadGuard<'_, T> {
    lock.read()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn write<T>(lock: &RwLock<T>) -> std::sync::RwLockWriteGuard<'_, T> {
    lock.write()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Follows `view`'s run on `bus` from its first event until `stop` turns true, building its
/// frames on `net` (the network the run simulates). Returns when stopped; a bus error is
/// returned (the frames so far stay).
pub async fn follow(
    bus: Arc<dyn EventBus>,
    view: Arc<RunView>,
    net: Arc<RoadNetwork>,
    mut stop: watch::Receiver<bool>,
) -> Result<(), DashboardError> {
    let run = RunId(view.id.clone());
    let mut position = StreamPosition::start();
    let mut builder = FrameBuilder::new(&net);
    loop {
        if *stop.borrow() {
            return Ok(());
        }
        let batch = tokio::select! {
            read = bus.read(&run, &position, 1_000, Duration::from_millis(500)) => read?,
            _ = stop.changed() => Vec::new(),
        };
        for (p, event) in batch {
            view.take(&net, &mut builder, &event);
            position = p;
        }
    }
}

/// The runs one dashboard serves.
#[derive(Debug, Default)]
pub struct Dashboard {
    runs: RwLock<Vec<Arc<RunView>>>,
}

impl Dashboard {
    pub fn add(&self, run: Arc<RunView>) {
        write(&self.runs).push(run);
    }

    fn get(&self, id: &str) -> Option<Arc<RunView>> {
        read(&self.runs).iter().find(|r| r.id == id).cloned()
    }
}

#[derive(Debug, Deserialize)]
struct FromQuery {
    #[serde(default)]
    from: usize,
}

fn not_found(id: &str) -> Response {
    (
        StatusCode::NOT_FOUND,
        format!("no run {id} on this dashboard\n"),
    )
        .into_response()
}

fn json(body: String) -> Response {
    ([(header::CONTENT_TYPE, "application/json")], body).into_response()
}

/// The dashboard's routes.
pub fn router(dashboard: Arc<Dashboard>) -> axum::Router {
    use axum::routing::get;
    axum::Router::new()
        .route("/", get(|| async { Html(INDEX_HTML) }))
        .route(
            "/app.js",
            get(|| async { ([(header::CONTENT_TYPE, "text/javascript")], APP_JS) }),
        )
        .route(
            "/style.css",
            get(|| async { ([(header::CONTENT_TYPE, "text/css")], STYLE_CSS) }),
        )
        .route(
            "/api/runs",
            get(|State(d): State<Arc<Dashboard>>| async move {
                let runs: Vec<RunSummary> = read(&d.runs).iter().map(|r| r.summary()).collect();
                axum::Json(runs)
            }),
        )
        .route(
            "/api/runs/{id}/network",
            get(
                |State(d): State<Arc<Dashboard>>, UrlPath(id): UrlPath<String>| async move {
                    let Some(run) = d.get(&id) else {
                        return not_found(&id);
                    };
                    match read(&run.network).clone() {
                        Some(n) => json(n.to_string()),
                        None => (
                            StatusCode::SERVICE_UNAVAILABLE,
                            format!("run {id} has not started yet\n"),
                        )
                            .into_response(),
                    }
                },
            ),
        )
        .route(
            "/api/runs/{id}/frames",
            get(
                |State(d): State<Arc<Dashboard>>,
                 UrlPath(id): UrlPath<String>,
                 Query(q): Query<FromQuery>| async move {
                    let Some(run) = d.get(&id) else {
                        return not_found(&id);
                    };
                    let frames = read(&run.frames);
                    let tail = frames.get(q.from.min(frames.len())..).unwrap_or_default();
                    let mut body = String::from("[");
                    for (i, f) in tail.iter().enumerate() {
                        if i > 0 {
                            body.push(',');
                        }
                        body.push_str(f);
                    }
                    body.push(']');
                    json(body)
                },
            ),
        )
        .route(
            "/api/runs/{id}/live",
            get(
                |State(d): State<Arc<Dashboard>>,
                 UrlPath(id): UrlPath<String>,
                 Query(q): Query<FromQuery>| async move {
                    let Some(run) = d.get(&id) else {
                        return not_found(&id);
                    };
                    Sse::new(live_feed(run, q.from))
                        .keep_alive(KeepAlive::default())
                        .into_response()
                },
            ),
        )
        .with_state(dashboard)
}

/// Every frame from `from` on, as each is built; an `end` event once the run has finished.
fn live_feed(
    run: Arc<RunView>,
    from: usize,
) -> impl futures_util::Stream<Item = Result<SseEvent, Infallible>> {
    let progress = run.progress.subscribe();
    futures_util::stream::unfold(
        (run, progress, from, false),
        |(run, mut progress, next, ended)| async move {
            if ended {
                return None;
            }
            loop {
                let (count, finished) = *progress.borrow_and_update();
                if next < count {
                    let frame = read(&run.frames)[next].clone();
                    let event = SseEvent::default().event("frame").data(frame.to_string());
                    return Some((Ok(event), (run, progress, next + 1, false)));
                }
                if finished {
                    let event = SseEvent::default().event("end").data(count.to_string());
                    return Some((Ok(event), (run, progress, next, true)));
                }
                if progress.changed().await.is_err() {
                    return None;
                }
            }
        },
    )
}

/// Serves `dashboard` on `listener` until `shutdown` resolves.
pub async fn serve(
    listener: tokio::net::TcpListener,
    dashboard: Arc<Dashboard>,
    shutdown: impl std::future::Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    axum::serve(listener, router(dashboard))
        .with_graceful_shutdown(shutdown)
        .await
}
