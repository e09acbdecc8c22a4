//! `star loadtest` and `star health`: flags → `star_loadtest` (the generator, its clock,
//! calibration and report files) and the latency plot.
use crate::dispatcher::NetworkRegionArgs;
use anyhow::Context as _;
use std::path::PathBuf;
use std::time::Duration;

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Rpc {
    Rebalance,
    Dispatch,
    Predict,
}

impl From<Rpc> for star_loadtest::Rpc {
    fn from(rpc: Rpc) -> Self {
        match rpc {
            Rpc::Rebalance => Self::Rebalance,
            Rpc::Dispatch => Self::Dispatch,
            Rpc::Predict => Self::Predict,
        }
    }
}

#[derive(Debug, clap::Args)]
pub struct LoadtestArgs {
    /// The service to load (`http://HOST:PORT`; `https://` with STAR_TLS_CA).
    #[arg(long)]
    pub target: String,
    /// The call to send.
    #[arg(long, value_enum)]
    pub rpc: Rpc,
    /// Open loop: calls per second, sent on schedule whatever the answers.
    #[arg(long, conflicts_with = "concurrency")]
    pub rate: Option<f64>,
    /// Closed loop: callers, each waiting for its answer before the next call.
    #[arg(long)]
    pub concurrency: Option<usize>,
    /// How long each load (each rate of a ramp) runs, e.g. 30s, 2m.
    #[arg(long, default_value = "30s", value_parser = parse_duration)]
    pub duration: Duration,
    /// After each load, the same load against the server's health check (a call that does
    /// nothing) for this long: the floor under every figure, reported beside it.
    #[arg(long, default_value = "5s", value_parser = parse_duration)]
    pub calibration_duration: Duration,
    /// Skip the calibration load.
    #[arg(long)]
    pub no_calibration: bool,
    /// Vehicles in each Rebalance (all idle) or Dispatch call.
    #[arg(long, default_value_t = 100)]
    pub fleet: usize,
    /// Open requests in each call.
    #[arg(long, default_value_t = 20)]
    pub requests: usize,
    /// Rebalance: the policy to ask for (none, random, ha, star, …).
    #[arg(long, default_value = "ha")]
    pub policy: String,
    /// Payloads recorded from this `star sim` output directory: its network (the newest
    /// `*.net.xml` there or in its `scenario/`, unless --net names one), `--requests`
    /// consecutive requests of its demand (`*.person.xml`) as the open requests, and the
    /// vehicles at the drop-offs of its other requests (where a fleet waits); default:
    /// random positions on the built-in grid (or --net).
    #[arg(long)]
    pub payload_from: Option<PathBuf>,
    /// Send every position as a WGS84 point, as an operator backend does: each call then
    /// includes the service's map-matching (needs a geo-referenced network such as Lower
    /// Manhattan's).
    #[arg(long)]
    pub by_gps: bool,
    /// Also write the call's message as protobuf bytes to this file (to send the very same
    /// call from another generator, e.g. k6; see scripts/loadtest-crosscheck.sh).
    #[arg(long)]
    pub payload_out: Option<PathBuf>,
    /// Ramp: start at --rate (default 50/s), multiply by --ramp-factor after each
    /// --duration, stop when p99 exceeds --p99-bound-ms (or at --ramp-max).
    #[arg(long)]
    pub ramp: bool,
    #[arg(long, default_value_t = 1.5)]
    pub ramp_factor: f64,
    #[arg(long, default_value_t = 5.0)]
    pub p99_bound_ms: f64,
    #[arg(long, default_value_t = 20_000.0)]
    pub ramp_max: f64,
    /// Seed of the payloads.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Report directory: report.json, loads.csv, seconds.csv, latency.svg.
    #[arg(long, default_value = "out/loadtest")]
    pub out: PathBuf,
    #[command(flatten)]
    pub network: NetworkRegionArgs,
}

fn parse_duration(s: &str) -> Result<Duration, String> {
    let (number, unit) = s
        .find(|c: char| !c.is_ascii_digit() && c != '.')
        .map_or((s, "s"), |i| s.split_at(i));
    let value: f64 = number
        .parse()
        .map_err(|_| format!("'{s}': a duration such as 30s, 500ms or 2m"))?;
    let seconds = match unit {
        "ms" => value / 1e3,
        "s" => value,
        "m" => value * 60.0,
        _ => return Err(format!("'{s}': unit ms, s or m")),
    };
    if !(seconds > 0.0 && seconds <= 3_600.0) {
        return Err(format!("'{s}': between 1 ms and one hour"));
    }
    Ok(Duration::from_secs_f64(seconds))
}

impl LoadtestArgs {
    fn plan(&self) -> anyhow::Result<star_loadtest::Plan> {
        use star_loadtest::{Ramp, Shape, load::MAX_IN_FLIGHT};
        anyhow::ensure!(
            self.rate.is_some() || self.concurrency.is_some() || self.ramp,
            "give --rate R (open loop), --concurrency C (closed loop) or --ramp"
        );
        if let Some(r) = self.rate {
            anyhow::ensure!(
                r.is_finite() && r > 0.0 && r <= 100_000.0,
                "--rate: between 0 and 100,000 calls/s, got {r}"
            );
        }
        anyhow::ensure!(
            self.concurrency
                .is_none_or(|c| (1..=MAX_IN_FLIGHT).contains(&c)),
            "--concurrency: 1 ..= {MAX_IN_FLIGHT}"
        );
        anyhow::ensure!(self.ramp_factor > 1.0, "--ramp-factor: above 1");
        let shape = match (self.rate, self.concurrency, self.ramp) {
            (_, Some(concurrency), false) => Shape::ClosedLoop { concurrency },
            (rate, _, _) => Shape::OpenLoop {
                rate: rate.unwrap_or(50.0),
            },
        };
        Ok(star_loadtest::Plan {
            shape,
            ramp: self.ramp.then_some(Ramp {
                factor: self.ramp_factor,
                p99_bound_ms: self.p99_bound_ms,
                max_rate: self.ramp_max,
            }),
            duration: self.duration,
            calibration: (!self.no_calibration).then_some(self.calibration_duration),
        })
    }

    fn payload(&self) -> anyhow::Result<star_loadtest::Payload> {
        let (net, regions) = match (&self.payload_from, &self.network.net) {
            (Some(dir), None) => NetworkRegionArgs {
                net: Some(star_loadtest::payload::newest_file(dir, ".net.xml")?),
                ..self.network.clone()
            }
            .load()?,
            _ => self.network.load()?,
        };
        let spec = star_loadtest::PayloadSpec {
            rpc: self.rpc.into(),
            fleet: self.fleet,
            requests: self.requests,
            policy: self.policy.clone(),
            seed: self.seed,
            recorded_run: self.payload_from.clone(),
            by_gps: self.by_gps,
        };
        star_loadtest::payload::build(&spec, &net, &regions)
    }
}

pub fn run(args: LoadtestArgs) -> anyhow::Result<()> {
    let plan = args.plan()?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let payload = args.payload()?;
    if let Some(file) = &args.payload_out {
        let bytes = payload.encode().expect("a service call has a message");
        std::fs::write(file, bytes).with_context(|| format!("--payload-out {}", file.display()))?;
        println!("payload: {} ({})", file.display(), payload.method());
    }
    let runtime = tokio::runtime::Runtime::new()?;
    let outcome = runtime.block_on(async {
        let channel = star_runtime::client_endpoint(&args.target)?
            .connect_timeout(Duration::from_secs(5))
            .connect()
            .await
            .with_context(|| format!("cannot reach {}", star_domain::redact_url(&args.target)))?;
        let caller = star_loadtest::Caller::new(star_runtime::traced(channel), payload);
        anyhow::Ok(
            star_loadtest::run(&caller, plan, |s| {
                if args.ramp {
                    println!("{}", s.line());
                }
            })
            .await,
        )
    })?;
    if let Some(ramp) = plan.ramp {
        println!(
            "highest rate with p99 <= {} ms and every call OK: {}",
            ramp.p99_bound_ms,
            outcome
                .sustained_rate
                .map_or("none (even the first rate failed)".into(), |r| format!(
                    "{r:.1}/s"
                ))
        );
    }
    let header = serde_json::json!({
        "target": star_domain::redact_url(&args.target),
        "rpc": format!("{:?}", args.rpc).to_lowercase(),
        "fleet": args.fleet,
        "requests": args.requests,
    });
    star_loadtest::report::write(&args.out, header, &outcome.summaries, outcome.last.as_ref())?;
    if let Some(recorder) = &outcome.last {
        star_eval::plot::write_lines_svg(
            &args.out.join("latency.svg"),
            &format!("{:?} latency over time (last load)", args.rpc),
            "second",
            "latency (ms)",
            &["p50", "p99", "max"],
            &star_loadtest::report::latency_by_second(recorder),
        )?;
    }
    if !args.ramp {
        for s in &outcome.summaries {
            println!("{}", s.line());
        }
    }
    println!(
        "report: {0}/report.json, {0}/loads.csv, {0}/seconds.csv, {0}/latency.svg",
        args.out.display()
    );
    Ok(())
}

#[derive(Debug, clap::Args)]
pub struct HealthArgs {
    /// The service (`http://HOST:PORT`).
    #[arg(long)]
    pub target: String,
    /// The service name to ask about (default "": the whole server).
    #[arg(long, default_value = "")]
    pub service: String,
    /// How long to wait for an answer.
    #[arg(long, default_value = "2s", value_parser = parse_duration)]
    pub timeout: Duration,
}

/// `star health`: Ok when the service answers SERVING within the timeout.
pub async fn health(args: HealthArgs) -> anyhow::Result<()> {
    let check = async {
        let channel = star_runtime::client_endpoint(&args.target)?
            .connect()
            .await?;
        let reply = tonic_health::pb::health_client::HealthClient::new(channel)
            .check(tonic_health::pb::HealthCheckRequest {
                service: args.service.clone(),
            })
            .await?
            .into_inner();
        anyhow::Ok(reply.status())
    };
    let status = tokio::time::timeout(args.timeout, check)
        .await
        .map_err(|_| {
            anyhow::anyhow!(
                "{}: no answer within {:?}",
                star_domain::redact_url(&args.target),
                args.timeout
            )
        })??;
    println!("{status:?}");
    anyhow::ensure!(
        status == tonic_health::pb::health_check_response::ServingStatus::Serving,
        "{} is {status:?}",
        star_domain::redact_url(&args.target)
    );
    Ok(())
}
