//! `star dashboard`: the operator's dashboard (`star_dashboard`) on finished runs (their
//! recordings: every run directory holds `events.ndjson.gz`) and on a run followed live on
//! Redis; `star sim --dashboard` serves the run it simulates (see [`LiveDashboard`]).
use anyhow::Context as _;
use clap::Args;
use star_dashboard::{Dashboard, RunView};
use star_domain::RunId;
use star_events::{EventBus, RedisBus};
use star_roadnet::RoadNetwork;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;
use tokio::sync::watch;

#[derive(Debug, Args)]
pub struct DashboardArgs {
    /// Address to serve the page on.
    #[arg(long, default_value = "127.0.0.1:8090")]
    pub listen: SocketAddr,
    /// A finished run's output directory (repeat it: the page compares any two).
    #[arg(long = "run", value_name = "DIR")]
    pub runs: Vec<PathBuf>,
    /// Follow a run live on this Redis (the bus `star sim --redis-url` publishes on); needs
    /// one --run-id.
    #[arg(long, requires = "run_ids", conflicts_with = "database_url")]
    pub redis_url: Option<String>,
    /// Replay runs logged in this store (`postgres://…` or `sqlite://FILE`, what `star sim
    /// --database-url` logs to; by default a run logs to OUT/star.sqlite); needs --run-id.
    #[arg(long, requires = "run_ids")]
    pub database_url: Option<String>,
    /// A run to follow on --redis-url or replay from --database-url (printed by `star sim` as
    /// "run ID: …"); repeat it for several runs of a store.
    #[arg(long = "run-id", value_name = "ID")]
    pub run_ids: Vec<String>,
    /// The SUMO network to draw, instead of the one each run names (runs made elsewhere).
    #[arg(long)]
    pub net: Option<PathBuf>,
}

pub fn run(args: DashboardArgs) -> anyhow::Result<()> {
    if args.runs.is_empty() && args.redis_url.is_none() && args.database_url.is_none() {
        anyhow::bail!(
            "nothing to show: give --run DIR (a finished run), --database-url with --run-id, or --redis-url with --run-id"
        );
    }
    anyhow::ensure!(
        args.redis_url.is_none() || args.run_ids.len() == 1,
        "--redis-url follows one run: give exactly one --run-id"
    );
    anyhow::ensure!(
        !args.run_ids.is_empty() == (args.redis_url.is_some() || args.database_url.is_some()),
        "--run-id names a run of --redis-url or --database-url"
    );
    let dashboard = Arc::new(Dashboard::default());
    for dir in &args.runs {
        let view = RunView::from_run_dir(dir, args.net.as_deref())
            .with_context(|| format!("--run {}", dir.display()))?;
        eprintln!("{}: {} steps", dir.display(), view.frame_count());
        dashboard.add(Arc::new(view));
    }
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?;
    runtime.block_on(async move {
        if let Some(url) = &args.database_url {
            let store = star_storage::Store::connect(url)
                .await
                .with_context(|| format!("--database-url {}", star_domain::redact_url(url)))?;
            for id in &args.run_ids {
                let events = store
                    .run_events(&RunId(id.clone()))
                    .await
                    .with_context(|| format!("--run-id {id}"))?;
                let view = RunView::finished(
                    id.clone(),
                    &format!("run {id}"),
                    &events,
                    args.net.as_deref(),
                )
                .with_context(|| format!("--run-id {id}"))?;
                eprintln!("run {id}: {} steps", view.frame_count());
                dashboard.add(Arc::new(view));
            }
        }
        let (_stop, stopped) = watch::channel(false);
        if let (Some(url), Some(run_id)) = (&args.redis_url, args.run_ids.first()) {
            let net = args
                .net
                .as_ref()
                .context("--redis-url: give --net, the network the run simulates")?;
            let net = Arc::new(
                RoadNetwork::load(net).with_context(|| format!("--net {}", net.display()))?,
            );
            let bus: Arc<dyn EventBus> = Arc::new(
                RedisBus::connect(url, star_events::DEFAULT_MAX_LEN)
                    .await
                    .with_context(|| format!("--redis-url {}", star_domain::redact_url(url)))?,
            );
            let view = Arc::new(RunView::live(&RunId(run_id.clone()), run_id));
            dashboard.add(view.clone());
            tokio::spawn(async move {
                if let Err(e) = star_dashboard::follow(bus, view, net, stopped).await {
                    tracing::error!("following the run on Redis stopped: {e}");
                }
            });
        }
        let listener = tokio::net::TcpListener::bind(args.listen)
            .await
            .with_context(|| format!("--listen {}", args.listen))?;
        println!("dashboard: http://{}/", listener.local_addr()?);
        star_dashboard::serve(listener, dashboard, async {
            let _ = tokio::signal::ctrl_c().await;
        })
        .await?;
        Ok(())
    })
}

/// The dashboard of a `star sim --dashboard` run: served on its own thread and runtime from
/// the simulation's in-process bus, before the run starts, and kept up after it ends.
#[derive(Debug)]
pub struct LiveDashboard {
    view: Arc<RunView>,
    stop: watch::Sender<bool>,
    thread: std::thread::JoinHandle<anyhow::Result<()>>,
}

impl LiveDashboard {
    /// Serves `run` (followed on `bus`, drawn on the network file `net`) at `listen`; prints
    /// the page's address once it is listening.
    pub fn start(
        listen: SocketAddr,
        bus: Arc<dyn EventBus>,
        run: &RunId,
        label: &str,
        net: &std::path::Path,
    ) -> anyhow::Result<Self> {
        let net = Arc::new(
            RoadNetwork::load(net).with_context(|| format!("dashboard: {}", net.display()))?,
        );
        let view = Arc::new(RunView::live(run, label));
        let dashboard = Arc::new(Dashboard::default());
        dashboard.add(view.clone());
        let (stop, stopped) = watch::channel(false);
        let (bound, bound_rx) = std::sync::mpsc::channel();
        let follower = view.clone();
        let thread = std::thread::Builder::new().name("dashboard".into()).spawn(
            move || -> anyhow::Result<()> {
                let runtime = tokio::runtime::Builder::new_multi_thread()
                    .worker_threads(1)
                    .enable_all()
                    .build()?;
                runtime.block_on(async move {
                    let listener = match tokio::net::TcpListener::bind(listen).await {
                        Ok(l) => l,
                        Err(e) => {
                            let _ = bound.send(Err(anyhow::anyhow!("--dashboard {listen}: {e}")));
                            return Ok(());
                        }
                    };
                    let _ = bound.send(Ok(listener.local_addr()?));
                    let mut until_stopped = stopped.clone();
                    tokio::spawn(star_dashboard::follow(bus, follower, net, stopped));
                    star_dashboard::serve(listener, dashboard, async move {
                        let _ = until_stopped.wait_for(|s| *s).await;
                    })
                    .await?;
                    Ok(())
                })
            },
        )?;
        let addr = bound_rx
            .recv()
            .context("the dashboard thread stopped before listening")??;
        println!("dashboard: http://{addr}/");
        Ok(Self { view, stop, thread })
    }

    /// The run has ended after `steps` decision steps: once the follower has read them off
    /// the bus the page says so, and it keeps serving until Ctrl-C.
    pub fn run_finished_then_wait(self, steps: usize) -> anyhow::Result<()> {
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(10);
        while self.view.frame_count() < steps && std::time::Instant::now() < deadline {
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
        if self.view.frame_count() < steps {
            tracing::warn!(
                "dashboard: {} of the run's {steps} steps reached the page",
                self.view.frame_count()
            );
        }
        self.view.finish();
        println!("dashboard: the run has finished; the page stays up until Ctrl-C");
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()?;
        runtime.block_on(async {
            let _ = tokio::signal::ctrl_c().await;
        });
        let _ = self.stop.send(true);
        self.thread
            .join()
            .map_err(|_| anyhow::anyhow!("the dashboard thread panicked"))?
    }
}
