//! The services as separate processes: the bridge driving them, a materialized scenario they
//! serve, and what a run survives (services killed and restarted, Postgres and Redis
//! stopped, a dispatcher host cut off).
use crate::common::Bounded as _;
use crate::common::{
    self, Service, assert_events_complete, free_port, report, run_store, wait_until_connected,
};
use star_domain as d;
use star_storage::Store;
use std::path::Path;
use std::process::Command;

#[test]
fn the_bridge_drives_separately_running_services() {
    let dir = tempfile::tempdir().unwrap();
    // Both services build the same default grid the sim builds; each serves /metrics.
    let dispatcher_metrics = format!("127.0.0.1:{}", free_port());
    let dispatcher = Service::start_with(
        "dispatcher",
        "127.0.0.1:0",
        &dir.path().join("dispatcher"),
        &["--metrics-listen", &dispatcher_metrics],
    );
    let policy = Service::start("policy", &dir.path().join("policy"));
    let out = dir.path().join("sim");
    let sim_metrics = format!("127.0.0.1:{}", free_port());
    let sim = Command::new(env!("CARGO_BIN_EXE_star"))
        .args([
            "sim",
            "--begin",
            "28800",
            "--end",
            "29700",
            "--fleet",
            "5",
            "--background-per-hour",
            "0",
        ])
        .args([
            "--dispatcher-addr",
            &dispatcher.1,
            "--policy-addr",
            &policy.1,
            "--metrics-listen",
            &sim_metrics,
            "--out",
        ])
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // The bridge's own metrics while it runs: decision steps and SUMO's step time.
    let waited = std::time::Instant::now();
    let scraped = loop {
        let body = std::net::TcpStream::connect(&sim_metrics)
            .is_ok()
            .then(|| common::scrape(&sim_metrics));
        if let Some(body) = body
            && common::sample(&body, "star_bridge_decision_steps_total").is_some_and(|n| n >= 2.0)
        {
            break body;
        }
        assert!(
            waited.elapsed() < std::time::Duration::from_secs(120),
            "the bridge's metrics never showed two decision steps"
        );
        std::thread::sleep(std::time::Duration::from_millis(100));
    };
    assert!(
        common::sample(&scraped, "star_bridge_sumo_step_seconds_count").is_some_and(|n| n >= 180.0),
        "{scraped}"
    );
    let output = sim.wait_with_output().unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let m = &report(&out)["metrics"];
    assert!(m["requests_served"].as_u64().unwrap() > 0, "{m}");
    assert_eq!(report(&out)["dispatch_failures"].as_u64(), Some(0));
    // The dispatcher counted every solve by status and timed it.
    let scraped = common::scrape(&dispatcher_metrics);
    let solves: f64 = scraped
        .lines()
        .filter(|l| l.starts_with("star_dispatch_solves_total{method=\"exact\""))
        .map(|l| l.rsplit(' ').next().unwrap().parse::<f64>().unwrap())
        .sum();
    assert!(solves >= 10.0, "{scraped}");
    assert_eq!(
        common::sample(
            &scraped,
            "star_dispatch_solve_seconds_count{method=\"exact\"}"
        ),
        Some(solves),
        "{scraped}"
    );
}

/// `star scenario materialize` writes a scenario once; a dispatcher and a policy started
/// from it (`--scenario-from`, as compose and Kubernetes start them) serve the network and
/// regions the sim has for the same flags — here a grid other than the default, which a
/// service building its own default would not know — and a manifest whose files changed
/// is refused, naming it.
#[test]
fn services_started_from_a_materialized_scenario_serve_the_sims_network_and_regions() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("scenario");
    let scenario_flags = ["--grid", "5x8", "--begin", "28800", "--end", "29700"];
    let materialized = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["scenario", "materialize", "--out"])
        .arg(&scenario)
        .args(scenario_flags)
        .args(["--fleet", "5"]) // a run's flag, accepted and ignored
        .bounded_output()
        .unwrap();
    assert!(
        materialized.status.success(),
        "{}",
        String::from_utf8_lossy(&materialized.stderr)
    );
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(scenario.join("scenario.json")).unwrap())
            .unwrap();
    assert_eq!(manifest["name"], "grid-5x8", "{manifest}");
    assert_eq!(manifest["regions_from_demand"], false, "{manifest}");
    assert!(scenario.join(manifest["net"].as_str().unwrap()).exists());
    assert!(String::from_utf8_lossy(&materialized.stdout).contains("grid-5x8"));

    let from = ["--scenario-from", scenario.to_str().unwrap()];
    let dispatcher = Service::start_with("dispatcher", "127.0.0.1:0", &dir.path().join("d"), &from);
    let policy = Service::start_with("policy", "127.0.0.1:0", &dir.path().join("p"), &from);
    let out = dir.path().join("sim");
    let sim = Command::new(env!("CARGO_BIN_EXE_star"))
        .arg("sim")
        .args(scenario_flags)
        .args([
            "--fleet",
            "5",
            "--policy",
            "ha",
            "--background-per-hour",
            "0",
        ])
        .args([
            "--dispatcher-addr",
            &dispatcher.1,
            "--policy-addr",
            &policy.1,
            "--out",
        ])
        .arg(&out)
        .bounded_output()
        .unwrap();
    assert!(
        sim.status.success(),
        "{}",
        String::from_utf8_lossy(&sim.stderr)
    );
    let run = report(&out);
    assert_eq!(run["scenario"], "grid-5x8");
    assert_eq!(run["network"], manifest["network_fingerprint"], "{run}");
    assert_eq!(run["regions"], manifest["regions_fingerprint"], "{run}");
    assert_eq!(run["dispatch_failures"].as_u64(), Some(0), "{run}");
    assert_eq!(run["rebalance_fallbacks"].as_u64(), Some(0), "{run}");
    assert!(
        run["metrics"]["requests_served"].as_u64().unwrap() > 0,
        "{run}"
    );
    drop((dispatcher, policy));

    // A manifest that no longer describes its files is an error at start, naming the file.
    let mut changed = manifest.clone();
    changed["regions"] = serde_json::json!(manifest["regions"].as_u64().unwrap() - 1);
    std::fs::write(scenario.join("scenario.json"), changed.to_string()).unwrap();
    let refused = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["policy", "--listen", "127.0.0.1:0"])
        .args(from)
        .bounded_output()
        .unwrap();
    assert!(!refused.status.success());
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(
        stderr.contains("--scenario-from") && stderr.contains("scenario.json"),
        "{stderr}"
    );
    assert!(stderr.contains("its regions came out as"), "{stderr}");
    // And a folder without one says how to write it.
    let missing = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["dispatcher", "--listen", "127.0.0.1:0", "--scenario-from"])
        .arg(dir.path().join("nowhere"))
        .bounded_output()
        .unwrap();
    assert!(!missing.status.success());
    let stderr = String::from_utf8_lossy(&missing.stderr);
    assert!(stderr.contains("star scenario materialize"), "{stderr}");
}

/// kill -9 of the policy and of the dispatcher mid-run, each restarted on its address: the
/// run finishes, the steps without a policy fall back to `none` (counted) and those without
/// a dispatcher count failures, the bridge finds both again, and every step's rows and
/// every event are there, once.
#[test]
fn killed_services_fall_back_and_restarted_ones_are_found_again() {
    let dir = tempfile::tempdir().unwrap();
    let redis_dir = dir.path().join("redis");
    std::fs::create_dir_all(&redis_dir).unwrap();
    let redis_port = free_port();
    let redis_url = format!("redis://127.0.0.1:{redis_port}");
    let _redis = PrivateRedis::start(&redis_dir, redis_port);
    let mut dispatcher = Service::start("dispatcher", &dir.path().join("dispatcher"));
    let mut policy = Service::start("policy", &dir.path().join("policy"));
    let port: u16 = policy.1.rsplit(':').next().unwrap().parse().unwrap();
    let out = dir.path().join("sim");
    let sim = Command::new(env!("CARGO_BIN_EXE_star"))
        // Three simulated hours: the run outlasts the outages and the restarts by far.
        .args(["sim", "--begin", "28800", "--end", "39600", "--fleet", "5"])
        .args([
            "--background-per-hour",
            "0",
            "--policy",
            "ha",
            "--idle-threshold",
            "90",
        ])
        .args([
            "--dispatcher-addr",
            &dispatcher.1,
            "--policy-addr",
            &policy.1,
            "--redis-url",
            &redis_url,
            "--out",
        ])
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Once the bridge has connected, the policy dies without a goodbye (kill -9).
    wait_until_connected(port);
    std::thread::sleep(std::time::Duration::from_secs(1));
    policy.0.kill().unwrap();
    let _ = policy.0.wait();
    // The dispatcher dies too, and is started again on the same port at once (it needs
    // about a second to load its network, while the run's dispatches fail); the policy
    // comes back two seconds later.
    dispatcher.0.kill().unwrap();
    let _ = dispatcher.0.wait();
    let listen = dispatcher.1.trim_start_matches("http://").to_owned();
    let _dispatcher = Service::start_at("dispatcher", &listen, &dir.path().join("dispatcher"));
    std::thread::sleep(std::time::Duration::from_secs(2));
    let listen = policy.1.trim_start_matches("http://").to_owned();
    let _policy = Service::start_at("policy", &listen, &dir.path().join("policy"));
    let output = sim.wait_with_output().unwrap();
    assert!(
        output.status.success(),
        "the run goes on without its services: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let report = report(&out);
    let steps = std::fs::read_to_string(out.join("steps.csv"))
        .unwrap()
        .lines()
        .count() as u64
        - 1;
    let fallbacks = report["rebalance_fallbacks"].as_u64().unwrap();
    assert!(
        fallbacks > 0,
        "every due rebalance while the policy was away fell back: {report}"
    );
    // The restarted policy was found again: the last 40 steps did not fall back (they
    // moved vehicles again).
    assert!(
        fallbacks < steps - 40,
        "{fallbacks} fallbacks in {steps} steps: {report}"
    );
    let moves: u64 = std::fs::read_to_string(out.join("steps.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .take(40)
        .map(|l| l.split(',').nth(7).unwrap().parse::<u64>().unwrap())
        .sum();
    assert!(
        moves > 0,
        "the last 40 steps were rebalanced by the policy again"
    );
    assert_eq!(
        report["forecast_fallbacks"].as_u64(),
        Some(0),
        "no forecaster in this run"
    );
    assert!(
        report["dispatch_failures"].as_u64().unwrap() > 0,
        "dispatches failed while it was down: {report}"
    );
    // Served although the dispatcher was away for a while: the bridge found the restarted
    // one on the same address (the first second of the run alone serves hardly anyone).
    let served = report["metrics"]["requests_served"].as_u64().unwrap();
    assert!(served > 20, "{report}");
    let run = d::RunId(report["run"].as_str().unwrap().to_owned());
    let rt = tokio::runtime::Runtime::new().unwrap();
    let store = run_store(&out, &rt);
    assert_one_row_per_step(&store, &rt, &out, &run);
    assert_events_complete(&redis_url, &rt, &run);
}

/// A private Redis with AOF persistence (fsync on every write) in `dir`; killed when dropped.
struct PrivateRedis(std::process::Child);

impl PrivateRedis {
    fn start(dir: &Path, port: u16) -> Self {
        let child = Command::new("redis-server")
            .args([
                "--port",
                &port.to_string(),
                "--bind",
                "127.0.0.1",
                "--save",
                "",
            ])
            .args(["--appendonly", "yes", "--appendfsync", "always", "--dir"])
            .arg(dir)
            .stdout(std::process::Stdio::null())
            .spawn()
            .expect("redis-server (scripts/bootstrap.sh installs it)");
        let waited = std::time::Instant::now();
        while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
            assert!(
                waited.elapsed() < std::time::Duration::from_secs(30),
                "redis did not start"
            );
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
        Self(child)
    }

    fn kill(mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

impl Drop for PrivateRedis {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// A private PostgreSQL cluster in `dir` (initdb on first start, trust auth on loopback),
/// run with `pg_ctl` as the `postgres` user when the tests run as root (Postgres refuses
/// root); stopped when dropped.
struct PrivatePostgres {
    bin: std::path::PathBuf,
    data: std::path::PathBuf,
    port: u16,
    user: Option<(u32, u32)>,
}

impl PrivatePostgres {
    fn start(dir: &Path, port: u16) -> Self {
        let bin = std::fs::read_dir("/usr/lib/postgresql")
            .expect("PostgreSQL server binaries (scripts/bootstrap.sh installs them)")
            .filter_map(|e| Some(e.ok()?.path().join("bin")))
            .filter(|b| b.join("initdb").is_file())
            .max()
            .expect("an initdb under /usr/lib/postgresql/*/bin");
        let user = running_as_root().then(|| user_ids("postgres"));
        let data = dir.join("pgdata");
        std::fs::create_dir_all(&data).unwrap();
        if let Some((uid, gid)) = user {
            // The cluster's own user must reach and own its directory.
            use std::os::unix::fs::PermissionsExt as _;
            std::fs::set_permissions(dir, std::fs::Permissions::from_mode(0o755)).unwrap();
            std::os::unix::fs::chown(&data, Some(uid), Some(gid)).unwrap();
        }
        let this = Self {
            bin,
            data,
            port,
            user,
        };
        let init = this
            .command("initdb")
            .args(["--auth=trust", "--username=postgres", "--no-sync", "-D"])
            .arg(&this.data)
            .bounded_output()
            .unwrap();
        assert!(
            init.status.success(),
            "initdb: {}",
            String::from_utf8_lossy(&init.stderr)
        );
        this.resume();
        this
    }

    fn command(&self, program: &str) -> Command {
        let mut command = Command::new(self.bin.join(program));
        if let Some((uid, gid)) = self.user {
            use std::os::unix::process::CommandExt as _;
            command.uid(uid).gid(gid);
        }
        command.stdout(std::process::Stdio::null());
        command
    }

    fn url(&self) -> String {
        format!("postgres://postgres@127.0.0.1:{}/postgres", self.port)
    }

    /// Starts the server and waits until it accepts connections.
    fn resume(&self) {
        let options = format!(
            "-p {} -c listen_addresses=127.0.0.1 -c unix_socket_directories=''",
            self.port
        );
        let started = self
            .command("pg_ctl")
            .args(["start", "-w", "-t", "60", "-l"])
            .arg(self.data.join("log"))
            .args(["-o", &options, "-D"])
            .arg(&self.data)
            .bounded_output()
            .unwrap();
        assert!(
            started.status.success(),
            "pg_ctl start: {}",
            String::from_utf8_lossy(&started.stderr)
        );
    }

    /// Stops the server at once, as a crash would (`-m immediate`: no checkpoint, every
    /// connection cut).
    fn crash(&self) {
        let _ = self
            .command("pg_ctl")
            .args(["stop", "-m", "immediate", "-D"])
            .arg(&self.data)
            .bounded_output();
    }
}

impl Drop for PrivatePostgres {
    fn drop(&mut self) {
        self.crash();
    }
}

fn running_as_root() -> bool {
    std::fs::read_to_string("/proc/self/status")
        .unwrap_or_default()
        .lines()
        .find_map(|l| l.strip_prefix("Uid:"))
        .and_then(|ids| ids.split_whitespace().nth(1).map(|e| e == "0"))
        .unwrap_or(false)
}

/// (uid, gid) of `name` in /etc/passwd.
fn user_ids(name: &str) -> (u32, u32) {
    let passwd = std::fs::read_to_string("/etc/passwd").unwrap();
    passwd
        .lines()
        .map(|l| l.split(':').collect::<Vec<_>>())
        .find(|f| f.len() > 3 && f[0] == name)
        .map(|f| (f[2].parse().unwrap(), f[3].parse().unwrap()))
        .unwrap_or_else(|| panic!("no user '{name}' (the PostgreSQL package creates it)"))
}

/// Every decision step of the run in `out` has exactly one region-volume row, and every
/// step after the first exactly one transition (the first step has no predecessor): the
/// rows are keyed by (run, step), so a retried write cannot duplicate one; this checks
/// none was lost.
fn assert_one_row_per_step(
    store: &Store,
    rt: &tokio::runtime::Runtime,
    out: &Path,
    run: &d::RunId,
) {
    let steps_csv = std::fs::read_to_string(out.join("steps.csv")).unwrap();
    let steps: Vec<u64> = steps_csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert!(steps.len() > 10, "{} steps", steps.len());
    let volume_steps: Vec<u64> = rt
        .block_on(store.region_volumes(run))
        .unwrap()
        .iter()
        .map(|v| v.step)
        .collect();
    assert_eq!(volume_steps, steps, "one volume row per decision step");
    let transition_steps: Vec<u64> = rt
        .block_on(store.transitions(run))
        .unwrap()
        .iter()
        .map(|t| t.step)
        .collect();
    assert_eq!(
        transition_steps,
        steps[1..].to_vec(),
        "one transition per decision step after the first"
    );
}

/// Postgres and Redis both go away for 30 s in the middle of a run — Postgres stopped as by
/// a crash, Redis killed with -9 — and come back: the run finishes, every step's rows and
/// every event are there, and the run is recorded as completed.
#[test]
fn store_and_bus_stopped_for_30_s_mid_run_lose_nothing() {
    const OUTAGE: std::time::Duration = std::time::Duration::from_secs(30);
    let dir = tempfile::tempdir().unwrap();
    let redis_dir = dir.path().join("redis");
    std::fs::create_dir_all(&redis_dir).unwrap();
    let redis_port = free_port();
    let redis_url = format!("redis://127.0.0.1:{redis_port}");
    let redis = PrivateRedis::start(&redis_dir, redis_port);
    let postgres = PrivatePostgres::start(&dir.path().join("postgres"), free_port());
    let out = dir.path().join("sim");
    let sim = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["sim", "--begin", "28800", "--end", "32400", "--fleet", "5"])
        .args(["--background-per-hour", "0", "--policy", "ha"])
        .args(["--database-url", &postgres.url(), "--redis-url", &redis_url])
        .arg("--out")
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    wait_until_connected(redis_port);
    // Some steps out, then both die and stay away for the outage.
    std::thread::sleep(std::time::Duration::from_secs(1));
    postgres.crash();
    redis.kill();
    std::thread::sleep(OUTAGE);
    postgres.resume();
    let _redis = PrivateRedis::start(&redis_dir, redis_port);
    let output = sim.wait_with_output().unwrap();
    assert!(
        output.status.success(),
        "the run outlives the outage: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let r = report(&out);
    assert!(
        r["failed_write_attempts"].as_u64().unwrap() > 0
            && r["held_back_writes_max"].as_u64().unwrap() > 0,
        "the outage was hit: {r}"
    );
    let run = d::RunId(r["run"].as_str().unwrap().to_owned());
    let rt = tokio::runtime::Runtime::new().unwrap();
    let store = rt.block_on(Store::connect(&postgres.url())).unwrap();
    assert_one_row_per_step(&store, &rt, &out, &run);
    assert_events_complete(&redis_url, &rt, &run);
    assert!(
        rt.block_on(store.completed(&run)).unwrap(),
        "the run is recorded as completed"
    );
}

/// A host of its own: a network namespace joined to this one by a veth pair on a /30 of
/// 10.201.0.0/16, so that cutting its link partitions it (packets dropped, no reset: what a
/// lost switch port or a hung host looks like). Removed when dropped.
struct NamespacedHost {
    name: String,
    inside: String,
}

impl NamespacedHost {
    /// `None` when this sandbox may not create network namespaces (no CAP_NET_ADMIN).
    fn create() -> Option<Self> {
        // A subnet of this process's own, so parallel test runs do not collide.
        let n = std::process::id() % 16_000;
        let (third, fourth) = (n / 64, (n % 64) * 4);
        let name = format!("star-test-{}", std::process::id());
        let outside = format!("10.201.{third}.{}", fourth + 1);
        let inside = format!("10.201.{third}.{}", fourth + 2);
        let host = Self {
            name: name.clone(),
            inside: inside.clone(),
        };
        let (veth_out, veth_in) = host.veths();
        let probe = Command::new("ip")
            .args(["netns", "add", &name])
            .bounded_output()
            .expect("ip (iproute2)");
        if !probe.status.success() {
            eprintln!(
                "cannot create a network namespace here: {}",
                String::from_utf8_lossy(&probe.stderr).trim()
            );
            std::mem::forget(host); // nothing to delete
            return None;
        }
        for args in [
            vec![
                "link", "add", &veth_out, "type", "veth", "peer", "name", &veth_in, "netns", &name,
            ],
            vec!["addr", "add", &format!("{outside}/30"), "dev", &veth_out],
            vec!["link", "set", &veth_out, "up"],
            vec![
                "-n",
                &name,
                "addr",
                "add",
                &format!("{inside}/30"),
                "dev",
                &veth_in,
            ],
            vec!["-n", &name, "link", "set", &veth_in, "up"],
            vec!["-n", &name, "link", "set", "lo", "up"],
        ] {
            ip(&args);
        }
        Some(host)
    }

    fn veths(&self) -> (String, String) {
        let id = std::process::id();
        (format!("stv{id}o"), format!("stv{id}i"))
    }

    /// Whether a client here holds an established TCP connection to the host's `port` (this
    /// namespace's /proc/net/tcp: remote address in network byte order, state 01).
    fn has_a_connection_on(&self, port: u16) -> bool {
        let octets: Vec<u8> = self.inside.split('.').map(|o| o.parse().unwrap()).collect();
        let remote = format!(
            "{:02X}{:02X}{:02X}{:02X}:{port:04X}",
            octets[3], octets[2], octets[1], octets[0]
        );
        std::fs::read_to_string("/proc/net/tcp")
            .unwrap_or_default()
            .lines()
            .skip(1)
            .any(|l| {
                let f: Vec<&str> = l.split_whitespace().collect();
                f.len() > 3 && f[2] == remote && f[3] == "01"
            })
    }

    /// Cuts (`false`) or restores (`true`) the host's only link.
    fn link(&self, up: bool) {
        let (_, veth_in) = self.veths();
        ip(&[
            "-n",
            &self.name,
            "link",
            "set",
            &veth_in,
            if up { "up" } else { "down" },
        ]);
    }
}

impl Drop for NamespacedHost {
    fn drop(&mut self) {
        let _ = Command::new("ip")
            .args(["netns", "del", &self.name])
            .status();
    }
}

fn ip(args: &[&str]) {
    let out = Command::new("ip")
        .args(args)
        .bounded_output()
        .expect("ip (iproute2)");
    assert!(
        out.status.success(),
        "ip {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The dispatcher runs on a host of its own (a network namespace) behind a bearer token, and
/// that host is cut off for 12 s mid-run: the calls in flight hit their deadline instead of
/// hanging the loop, the steps in between count dispatch failures, and once the link is
/// back the run is served again and logs every step. Needs root with CAP_NET_ADMIN
/// (network namespaces); elsewhere it says so and checks nothing.
#[test]
fn a_dispatcher_on_a_host_that_is_cut_off_mid_run_is_survived() {
    if !running_as_root() {
        eprintln!("skipped: creating network namespaces needs root");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let Some(host) = NamespacedHost::create() else {
        eprintln!("skipped: this sandbox cannot create network namespaces");
        return;
    };
    let token = dir.path().join("token");
    std::fs::write(&token, "partition-test-token\n").unwrap();
    let listen = format!("{}:50051", host.inside);
    let dispatcher = {
        use std::io::BufRead as _;
        let mut child = Command::new("ip")
            .args(["netns", "exec", &host.name, env!("CARGO_BIN_EXE_star")])
            .args(["dispatcher", "--listen", &listen, "--scenario-dir"])
            .arg(dir.path().join("dispatcher"))
            .arg("--auth-token-file")
            .arg(&token)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        let line = std::io::BufReader::new(child.stdout.take().unwrap())
            .lines()
            .next()
            .expect("the dispatcher prints its address")
            .unwrap();
        assert!(line.ends_with(&listen), "{line}");
        Service(child, format!("http://{listen}"))
    };
    // The policy stays on this host (loopback), with the same token.
    let policy = Service::start_with(
        "policy",
        "127.0.0.1:0",
        &dir.path().join("policy"),
        &["--auth-token-file", token.to_str().unwrap()],
    );
    let out = dir.path().join("sim");
    let mut sim = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(["sim", "--begin", "28800", "--end", "36000", "--fleet", "5"])
        .args(["--background-per-hour", "0", "--policy", "ha"])
        .args([
            "--dispatcher-addr",
            &dispatcher.1,
            "--policy-addr",
            &policy.1,
            "--out",
        ])
        .arg(&out)
        .env("STAR_AUTH_TOKEN_FILE", &token)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Served for a while, then the host drops off the network.
    let waited = std::time::Instant::now();
    while !host.has_a_connection_on(50051) {
        if let Some(status) = sim.try_wait().unwrap() {
            let mut stderr = String::new();
            std::io::Read::read_to_string(&mut sim.stderr.take().unwrap(), &mut stderr).unwrap();
            panic!("the run ended before it connected ({status}): {stderr}");
        }
        assert!(
            waited.elapsed() < std::time::Duration::from_secs(120),
            "the bridge never connected to the dispatcher"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_secs(2));
    host.link(false);
    std::thread::sleep(std::time::Duration::from_secs(12));
    host.link(true);
    let output = sim.wait_with_output().unwrap();
    assert!(
        output.status.success(),
        "the run outlives the partition: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let r = report(&out);
    let failures = r["dispatch_failures"].as_u64().unwrap();
    assert!(failures > 0, "the partition was hit: {r}");
    let steps = std::fs::read_to_string(out.join("steps.csv"))
        .unwrap()
        .lines()
        .count() as u64
        - 1;
    assert!(
        failures < steps / 2,
        "dispatches resumed after the link came back: {r}"
    );
    assert!(
        r["metrics"]["requests_served"].as_u64().unwrap() > 20,
        "{r}"
    );
    let run = d::RunId(r["run"].as_str().unwrap().to_owned());
    let rt = tokio::runtime::Runtime::new().unwrap();
    let store = run_store(&out, &rt);
    assert_one_row_per_step(&store, &rt, &out, &run);
}
