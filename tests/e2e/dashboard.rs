//! The operator's dashboard end to end, in a real headless Chromium driven over WebDriver
//! (Debian's `chromium` and `chromium-driver`, which `scripts/bootstrap.sh` installs): a short
//! `star sim` run and its `none` twin replayed and compared by `star dashboard`, and a run
//! watched live through `star sim --dashboard`. What the page shows is read off the page.
use crate::common::Bounded as _;
use crate::common::{free_port, http_get};
use fantoccini::{Client, ClientBuilder};
use hyper_util::client::legacy::connect::HttpConnector;
use serde_json::{Value, json};
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const SMALL_RUN: [&str; 14] = [
    "sim",
    "--grid",
    "5x8",
    "--fleet",
    "4",
    "--requests-per-hour",
    "60",
    "--background-per-hour",
    "200",
    "--begin",
    "28800",
    "--policy",
    "ha",
    "--free-flow",
];

/// A child process killed when the test ends, whatever happens.
struct Running(Child);

impl Drop for Running {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Starts `star ARGS` and returns it with the URL it prints as `dashboard: URL`.
fn star_serving(args: &[&str]) -> (Running, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("star starts");
    let stdout = child.stdout.take().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if let Some(url) = line.strip_prefix("dashboard: http") {
                let _ = tx.send(format!("http{}", url.trim()));
            }
        }
    });
    let url = rx
        .recv_timeout(Duration::from_secs(300))
        .expect("star prints the dashboard's address");
    (Running(child), url)
}

/// chromedriver on a free port, and a headless Chromium session through it.
async fn browser() -> (Running, Client) {
    let port = free_port();
    let driver = Command::new("chromedriver")
        .arg(format!("--port={port}"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("chromedriver runs: install Debian's chromium and chromium-driver (scripts/bootstrap.sh does)");
    let driver = Running(driver);
    let mut capabilities = serde_json::Map::new();
    capabilities.insert(
        "goog:chromeOptions".into(),
        json!({"args": ["--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
                        "--window-size=1400,1000"]}),
    );
    let started = Instant::now();
    loop {
        match ClientBuilder::new(HttpConnector::new())
            .capabilities(capabilities.clone())
            .connect(&format!("http://127.0.0.1:{port}"))
            .await
        {
            Ok(client) => return (driver, client),
            Err(e) if started.elapsed() < Duration::from_secs(30) => {
                let _ = e;
                tokio::time::sleep(Duration::from_millis(200)).await;
            }
            Err(e) => panic!("no WebDriver session from chromedriver: {e}"),
        }
    }
}

async fn eval(client: &Client, script: &str) -> Value {
    client.execute(script, vec![]).await.expect(script)
}

/// Waits until the page has loaded its runs (or says why it could not).
async fn wait_ready(client: &Client) {
    let started = Instant::now();
    loop {
        let state = eval(
            client,
            "const d = window.starDashboard; return d ? {ready: d.ready, error: d.error} : null;",
        )
        .await;
        if let Some(error) = state.get("error").and_then(Value::as_str) {
            panic!("the page failed: {error}");
        }
        if state.get("ready") == Some(&Value::Bool(true)) {
            return;
        }
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "the page did not get ready"
        );
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

/// A figure of the `view`-th run as the page shows it.
async fn field(client: &Client, view: usize, name: &str) -> String {
    let script = format!(
        "return document.querySelectorAll('.view')[{view}].querySelector('[data-field=\"{name}\"]').textContent;"
    );
    eval(client, &script)
        .await
        .as_str()
        .unwrap_or_default()
        .to_owned()
}

/// Waits for two animation frames, so that what was set is drawn.
async fn settle(client: &Client) {
    client
        .execute_async(
            "const done = arguments[0]; requestAnimationFrame(() => requestAnimationFrame(() => done(true)));",
            vec![],
        )
        .await
        .unwrap();
}

fn steps_csv(dir: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(dir.join("steps.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect()
}

fn screenshots_dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../out/dashboard");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A screenshot shows a drawn page: many colours, and a good share of pixels not background.
fn assert_not_blank(png_bytes: &[u8], path: &Path) {
    std::fs::write(path, png_bytes).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(png_bytes));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.line_size / info.width as usize;
    let pixels: Vec<&[u8]> = buf[..info.buffer_size()].chunks(channels).collect();
    let background = pixels[0];
    let drawn = pixels.iter().filter(|p| p[..3] != background[..3]).count();
    let colours: std::collections::HashSet<&[u8]> = pixels.iter().map(|p| &p[..3]).collect();
    assert!(
        drawn * 20 > pixels.len() && colours.len() > 50,
        "{}: looks blank ({drawn} of {} pixels drawn, {} colours)",
        path.display(),
        pixels.len(),
        colours.len()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_run_is_replayed_compared_and_watched_live_in_a_browser() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("ha");
    // A half-hour run and its `none` twin on the same seed (OUT/none).
    let status = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(SMALL_RUN)
        .args(["--end", "30600", "--compare", "none", "--out"])
        .arg(&run)
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(status.success(), "star sim failed");
    let twin = run.join("none");
    for d in [&run, &twin] {
        assert!(
            d.join(star_events::RECORDING_FILE).exists(),
            "{} holds its events",
            d.display()
        );
    }
    let fleet =
        serde_json::from_str::<Value>(&std::fs::read_to_string(run.join("metrics.json")).unwrap())
            .unwrap()["metrics"]["fleet_size"]
            .as_u64()
            .unwrap();
    let (_server, url) = star_serving(&[
        "dashboard",
        "--listen",
        "127.0.0.1:0",
        "--run",
        run.to_str().unwrap(),
        "--run",
        twin.to_str().unwrap(),
    ]);
    let (_driver, client) = browser().await;

    // Replay: the page shows the whole fleet, and the slider shows a past step's numbers as
    // steps.csv has them.
    client.goto(&format!("{url}?run=ha")).await.unwrap();
    wait_ready(&client).await;
    let steps = steps_csv(&run);
    let frames = eval(&client, "return window.starDashboard.frameCount();")
        .await
        .as_u64()
        .unwrap() as usize;
    assert_eq!(frames, steps.len(), "one frame per decision step");
    let last = frames - 1;
    eval(
        &client,
        &format!("const s = document.getElementById('slider'); s.value = {last}; s.dispatchEvent(new Event('input')); return true;"),
    )
    .await;
    settle(&client).await;
    assert_eq!(field(&client, 0, "vehicles").await, fleet.to_string());
    let k = frames / 2;
    eval(
        &client,
        &format!("const s = document.getElementById('slider'); s.value = {k}; s.dispatchEvent(new Event('input')); return true;"),
    )
    .await;
    settle(&client).await;
    let row = &steps[k];
    for (column, name) in [
        (0, "step"),
        (2, "requests_received"),
        (3, "requests_served"),
        (4, "requests_rejected"),
        (5, "open_requests"),
        (8, "fleet_co2_kg"),
        (10, "dispatch_ms"),
        (13, "rebalancing_moves"),
    ] {
        assert_eq!(
            field(&client, 0, name).await,
            row[column],
            "{name} at step {} as steps.csv has it",
            row[0]
        );
    }
    let shown_clock = field(&client, 0, "clock").await;
    let t: u64 = row[1].parse().unwrap();
    assert_eq!(
        shown_clock,
        format!("{:02}:{:02}:{:02}", t / 3600 % 24, t / 60 % 60, t % 60)
    );

    // Compare: both runs side by side on one clock.
    client
        .goto(&format!("{url}?compare=ha,none"))
        .await
        .unwrap();
    wait_ready(&client).await;
    let views = eval(&client, "return document.querySelectorAll('.view').length;").await;
    assert_eq!(views, json!(2));
    for (view, policy) in [(0, "ha"), (1, "none")] {
        assert_eq!(
            field(&client, view, "policy").await.split(' ').next(),
            Some(policy)
        );
        assert_eq!(field(&client, view, "vehicles").await, fleet.to_string());
    }
    eval(
        &client,
        "window.starDashboard.setFrame(window.starDashboard.frameCount() - 1); return true;",
    )
    .await;
    settle(&client).await;
    let shots = screenshots_dir();
    assert_not_blank(
        &client.screenshot().await.unwrap(),
        &shots.join("compare.png"),
    );

    // Live: a longer run watched as it goes; its clock advances on the page.
    let live_out = dir.path().join("live");
    let (_sim, live_url) = star_serving(
        &[
            SMALL_RUN.as_slice(),
            &[
                "--end",
                "36000",
                "--dashboard",
                "127.0.0.1:0",
                "--out",
                live_out.to_str().unwrap(),
            ],
        ]
        .concat(),
    );
    client.goto(&live_url).await.unwrap();
    wait_ready(&client).await;
    assert_eq!(
        eval(
            &client,
            "return document.getElementById('mode').textContent;"
        )
        .await,
        json!("live")
    );
    let first = eval(&client, "return window.starDashboard.frameCount();").await;
    let first_clock = eval(
        &client,
        "return document.getElementById('clock').textContent;",
    )
    .await;
    let started = Instant::now();
    loop {
        let now = eval(&client, "return window.starDashboard.frameCount();").await;
        if now.as_u64() > first.as_u64().map(|n| n + 1) {
            break;
        }
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "the live feed did not advance past {first}"
        );
        tokio::time::sleep(Duration::from_millis(250)).await;
    }
    settle(&client).await;
    let later_clock = eval(
        &client,
        "return document.getElementById('clock').textContent;",
    )
    .await;
    assert_ne!(first_clock, later_clock, "the clock follows the live run");
    assert_not_blank(&client.screenshot().await.unwrap(), &shots.join("live.png"));
    client.close().await.unwrap();
}

/// A recording of `vehicles` vehicles over `steps` decision steps on `net_file`, each vehicle
/// on a random edge every step: what a run of that size shows the page, made without
/// simulating it.
async fn synthetic_recording(dir: &Path, net_file: &str, vehicles: usize, steps: u64) {
    use star_domain as d;
    use star_events::EventBus as _;
    let net = star_roadnet::RoadNetwork::load(net_file).unwrap();
    let edges: Vec<&star_roadnet::Edge> =
        net.edges().iter().filter(|e| e.in_main_component).collect();
    std::fs::create_dir_all(dir).unwrap();
    let bus = star_events::RecordingBus::create(
        std::sync::Arc::new(star_events::InProcessBus::new(1_000)),
        &dir.join(star_events::RECORDING_FILE),
    )
    .unwrap();
    let run = d::RunId("synthetic".into());
    let mut sequence = 0;
    let mut publish = async |t: f64, payload: d::EventPayload| {
        sequence += 1;
        bus.publish(&d::Event {
            run: run.clone(),
            sequence,
            sim_time_s: t,
            payload,
        })
        .await
        .unwrap();
    };
    publish(
        28_800.0,
        d::EventPayload::RunStarted(d::RunStarted {
            network_file: net_file.to_owned(),
            policy: "none".into(),
            fleet_size: vehicles as u32,
            seed: 0,
            idle_mode: "cruise".into(),
            begin_s: 28_800.0,
            end_s: 28_800.0 + 90.0 * steps as f64,
            max_wait_s: 180.0,
            region_centroids: vec![(0.0, 0.0), (500.0, 500.0)],
        }),
    )
    .await;
    let duties = [
        d::FleetDuty::Idle,
        d::FleetDuty::Rebalancing,
        d::FleetDuty::ToPickup,
        d::FleetDuty::Occupied,
    ];
    for step in 1..=steps {
        let t = 28_800.0 + 90.0 * step as f64;
        for v in 0..vehicles {
            let e = edges[(v * 7919 + step as usize * 104_729) % edges.len()];
            publish(
                t,
                d::EventPayload::VehicleState {
                    vehicle: d::VehicleId(format!("taxi{v}")),
                    position: d::Position::new(e.id.clone(), e.length_m / 2.0),
                    speed_mps: 5.0,
                    onboard_count: 0,
                    idle_time_s: 0.0,
                    co2_g: 0.0,
                    distance_m: 0.0,
                    duty: duties[v % 4],
                    planned_stops: vec![],
                },
            )
            .await;
        }
        publish(
            t,
            d::EventPayload::StepCompleted(d::StepRecord {
                step,
                time_s: t,
                requests_received: step,
                requests_served: step / 2,
                requests_rejected: 0,
                open_requests: 0,
                idle_vehicles: 0,
                rebalanced: 0,
                fleet_co2_kg: step as f64,
                reward: 0.0,
                dispatch_ms: 10.0,
                distinct_edges: 0,
                max_vehicles_per_edge: 0,
                rebalancing_moves: 0,
                occupied_co2_kg: step as f64,
                to_pickup_co2_kg: 0.0,
                rebalancing_co2_kg: 0.0,
                idle_co2_kg: 0.0,
                fleet_distance_km: step as f64,
                idle_km: 0.0,
                mean_wait_s: Some(60.0),
                mean_delay_s: Some(30.0),
                forecast: vec![1.0, 2.0],
                system_co2_per_request_kg: Some(1.0),
                co2_per_passenger_km_kg: Some(0.4),
            }),
        )
        .await;
    }
    bus.finish().unwrap();
}

/// What the page costs at 100 and 1,000 vehicles (3 hours of steps each): the time from
/// navigation to a drawn page, and the frames per second while replaying, as headless
/// Chromium measures them. Printed, not asserted: the machine's load decides them.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn large_fleets_load_and_replay_in_a_browser() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("small");
    let status = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(SMALL_RUN)
        .args(["--end", "29700", "--out"])
        .arg(&run)
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(status.success(), "star sim failed");
    let events = star_events::read_recording(&run.join(star_events::RECORDING_FILE)).unwrap();
    let net_file = events
        .iter()
        .find_map(|e| match &e.payload {
            star_domain::EventPayload::RunStarted(h) => Some(h.network_file.clone()),
            _ => None,
        })
        .expect("a run's first event states its network");
    // The grid of the run, and Lower Manhattan's network where the shared data is here.
    let mut cases = vec![("grid", net_file.clone(), 100), ("grid", net_file, 1_000)];
    let manhattan = std::env::var("STAR_DATA_DIR")
        .map(|d| format!("{d}/lower-manhattan/osm.net.xml.gz"))
        .ok()
        .filter(|p| Path::new(p).exists());
    if let Some(net) = manhattan {
        cases.extend([("manhattan", net.clone(), 100), ("manhattan", net, 1_000)]);
    }
    let mut args = vec![
        "dashboard".to_owned(),
        "--listen".into(),
        "127.0.0.1:0".into(),
    ];
    for (name, net, vehicles) in &cases {
        let d = dir.path().join(format!("{name}-{vehicles}"));
        synthetic_recording(&d, net, *vehicles, 120).await;
        args.extend(["--run".into(), d.display().to_string()]);
    }
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let (_server, url) = star_serving(&args);
    let (_driver, client) = browser().await;
    for (name, _, vehicles) in &cases {
        client
            .goto(&format!("{url}?run={name}-{vehicles}"))
            .await
            .unwrap();
        wait_ready(&client).await;
        settle(&client).await;
        let loaded_ms = eval(&client, "return performance.now();")
            .await
            .as_f64()
            .unwrap();
        assert_eq!(field(&client, 0, "vehicles").await, vehicles.to_string());
        eval(&client, "document.getElementById('speed').value = '10'; window.starDashboard.play(true); return true;").await;
        tokio::time::sleep(Duration::from_secs(4)).await;
        let fps = eval(&client, "return window.starDashboard.fps;")
            .await
            .as_f64()
            .unwrap();
        let position = eval(&client, "return window.starDashboard.position;")
            .await
            .as_f64()
            .unwrap();
        assert!(position > 0.0, "the replay moves");
        let edges = eval(
            &client,
            "return window.starDashboard.views[0].network.edges.length;",
        )
        .await;
        eprintln!(
            "dashboard figures: {name} ({edges} edges), {vehicles} vehicles, 120 steps: drawn {loaded_ms:.0} ms after navigation, replay {fps:.1} frames/s"
        );
    }
    client.close().await.unwrap();
}

/// GET `path` from `addr`, which must answer 200; the body.
fn get_ok(addr: &str, path: &str) -> String {
    let (status, body) = http_get(addr, path);
    assert_eq!(status, 200, "GET {path}: {body}");
    body
}

/// `star dashboard --redis-url … --run-id …` follows a run another process published on
/// Redis: every step of it reaches the dashboard; `--database-url` replays it from its store.
#[test]
fn a_run_published_on_redis_is_followed_and_replayed_from_its_store_by_a_separate_dashboard() {
    let redis = std::env::var("REDIS_URL").unwrap_or_else(|_| "redis://127.0.0.1:6379".into());
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let output = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(SMALL_RUN)
        .args(["--end", "29700", "--redis-url", &redis, "--out"])
        .arg(&out)
        .bounded_output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let stdout = String::from_utf8_lossy(&output.stdout);
    let run_id = stdout
        .lines()
        .find_map(|l| l.strip_prefix("run ")?.split(':').next())
        .expect("star sim prints its run id");
    let events = star_events::read_recording(&out.join(star_events::RECORDING_FILE)).unwrap();
    let net = events
        .iter()
        .find_map(|e| match &e.payload {
            star_domain::EventPayload::RunStarted(h) => Some(h.network_file.clone()),
            _ => None,
        })
        .unwrap();
    let (_dashboard, url) = star_serving(&[
        "dashboard",
        "--listen",
        "127.0.0.1:0",
        "--redis-url",
        &redis,
        "--run-id",
        run_id,
        "--net",
        &net,
    ]);
    let addr = url
        .trim_start_matches("http://")
        .trim_end_matches('/')
        .to_owned();
    let steps = steps_csv(&out).len();
    let started = Instant::now();
    loop {
        let frames: Vec<Value> =
            serde_json::from_str(&get_ok(&addr, &format!("/api/runs/{run_id}/frames"))).unwrap();
        if frames.len() == steps {
            let last = &frames[steps - 1]["record"];
            assert_eq!(
                last["step"],
                json!(steps),
                "the last step as steps.csv has it"
            );
            break;
        }
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "{} of {steps} steps reached the dashboard",
            frames.len()
        );
        std::thread::sleep(Duration::from_millis(200));
    }

    // The same run replayed from the store it logged to (OUT/star.sqlite by default).
    let store = format!("sqlite://{}", out.join("star.sqlite").display());
    let (_replay, url) = star_serving(&[
        "dashboard",
        "--listen",
        "127.0.0.1:0",
        "--database-url",
        &store,
        "--run-id",
        run_id,
    ]);
    let addr = url
        .trim_start_matches("http://")
        .trim_end_matches('/')
        .to_owned();
    let frames: Vec<Value> =
        serde_json::from_str(&get_ok(&addr, &format!("/api/runs/{run_id}/frames"))).unwrap();
    let recorded =
        star_dashboard::frames::frames_of(&star_roadnet::RoadNetwork::load(&net).unwrap(), &events)
            .1;
    assert_eq!(frames.len(), steps);
    assert_eq!(
        frames,
        // Through text, as the server sends them (an f32 read back from text is not the f32
        // widened to f64).
        recorded
            .iter()
            .map(|f| serde_json::from_str::<Value>(&serde_json::to_string(f).unwrap()).unwrap())
            .collect::<Vec<_>>(),
        "the store and the recording replay the same frames"
    );
}
