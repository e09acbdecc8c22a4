//! `star dispatcher` and `star policy` as an operator runs them: alone, on a port, healthy, and stopping cleanly on SIGTERM.
use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};

#[tokio::test]
async fn dispatcher_serves_health_and_stops_on_sigterm() {
    serves_health_and_stops_on_sigterm("dispatcher", "star.v1.Dispatcher").await;
}

#[tokio::test]
async fn policy_serves_health_and_stops_on_sigterm() {
    serves_health_and_stops_on_sigterm("policy", "star.v1.RebalancingPolicy").await;
}

async fn serves_health_and_stops_on_sigterm(command: &str, service: &str) {
    let dir = tempfile::tempdir().unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_star"))
        // An idle client connection holds tonic's graceful drain until the grace period ends;
        // keep it short here.
        .args([
            command,
            "--listen",
            "127.0.0.1:0",
            "--shutdown-grace-ms",
            "500",
            "--scenario-dir",
        ])
        .arg(dir.path())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let prefix = format!("{command} listening on ");
    let addr = line
        .trim()
        .strip_prefix(prefix.as_str())
        .unwrap_or_else(|| panic!("unexpected: {line}"))
        .to_owned();

    let channel = tonic::transport::Endpoint::from_shared(format!("http://{addr}"))
        .unwrap()
        .connect()
        .await
        .unwrap();
    let mut health = tonic_health::pb::health_client::HealthClient::new(channel);
    let reply = health
        .check(tonic_health::pb::HealthCheckRequest {
            service: service.into(),
        })
        .await
        .unwrap()
        .into_inner();
    assert_eq!(
        reply.status(),
        tonic_health::pb::health_check_response::ServingStatus::Serving
    );

    drop(health);
    let stopping = std::time::Instant::now();
    let killed = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    assert!(status.success(), "graceful shutdown exits 0, got {status}");
    eprintln!("stopped {:?} after SIGTERM", stopping.elapsed());
}
