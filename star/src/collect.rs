//! `star forecast collect`: simulated days for the forecaster's data set. Day `d` is one
//! `star sim` run over the same clock window shifted by `d` days (`--begin + 86400·d` to
//! `--end + 86400·d`), seed `--seed + d`, all logged into one database, so
//! `star trainer forecast` sees one run per day. On a real request file (Lower Manhattan's
//! covers days 0–20) each day replays that day's requests; on the built-in grid each day
//! draws new demand. Background traffic varies between days by a seeded factor, as real days
//! do (weather, events).
use crate::sim::SimArgs;
use anyhow::Context as _;
use rand::{Rng as _, SeedableRng as _};
use star_sumo_bridge::SimulationSpec;

pub const SECONDS_PER_DAY: f64 = 86_400.0;

#[derive(Debug, clap::Args)]
pub struct CollectArgs {
    /// Days to simulate.
    #[arg(long, default_value_t = 20)]
    pub days: u32,
    /// The first day's number (day d starts at --begin + 86400·d).
    #[arg(long, default_value_t = 0)]
    pub first_day: u32,
    /// Background traffic of a day is --background-per-hour × a factor drawn uniformly from
    /// [1 − v, 1 + v].
    #[arg(long, default_value_t = 0.2)]
    pub day_variation: f64,
    /// The simulation of each day (its --out is the collection's directory: day d goes to
    /// OUT/day-DD, and the default database is OUT/star.sqlite).
    #[command(flatten)]
    pub sim: SimArgs,
}

/// The simulation settings of day `day`. A named scenario keeps its window (seconds since
/// midnight) and lets the day's seed pick the day of its split; other scenarios shift the
/// window by whole days.
pub fn day_args(args: &CollectArgs, day: u32) -> SimulationSpec {
    let mut rng =
        rand::rngs::StdRng::seed_from_u64(args.sim.seed ^ (u64::from(day) << 32) ^ 0x5eed_da75);
    let factor = 1.0 + args.day_variation * rng.random_range(-1.0..=1.0);
    let shift = if args.sim.scenario.is_some() {
        0.0
    } else {
        SECONDS_PER_DAY * f64::from(day)
    };
    let mut sim = args.sim.spec();
    sim.begin_s += shift;
    sim.end_s += shift;
    sim.seed = args.sim.seed + u64::from(day);
    sim.demand.background_per_hour *= factor;
    sim.out = args.sim.out.join(format!("day-{day:02}"));
    sim.database_url = Some(args.sim.database_url_or_default());
    sim
}

pub fn run(args: CollectArgs) -> anyhow::Result<()> {
    anyhow::ensure!(args.days > 0, "--days: need at least one day");
    anyhow::ensure!(
        args.day_variation.is_finite() && (0.0..1.0).contains(&args.day_variation),
        "--day-variation: need 0 <= v < 1, got {}",
        args.day_variation
    );
    anyhow::ensure!(
        !args.sim.bare,
        "--bare: collecting needs the closed loop, which logs the region volumes"
    );
    std::fs::create_dir_all(&args.sim.out)
        .with_context(|| format!("cannot create {}", args.sim.out.display()))?;
    let started = std::time::Instant::now();
    for (i, day) in (args.first_day..args.first_day + args.days).enumerate() {
        let sim = day_args(&args, day);
        println!(
            "== day {day} ({}/{}): {:.0}-{:.0} s, seed {}, background {:.0}/h, {:.0} s elapsed",
            i + 1,
            args.days,
            sim.begin_s,
            sim.end_s,
            sim.seed,
            sim.demand.background_per_hour,
            started.elapsed().as_secs_f64()
        );
        crate::sim::simulate(sim, args.sim.policy_checkpoint.as_deref(), None)
            .with_context(|| format!("day {day}"))?;
    }
    let database = args.sim.database_url_or_default();
    println!(
        "{} days in {:.0} s; region volumes in {database}",
        args.days,
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser as _;

    #[derive(Debug, clap::Parser)]
    struct Cli {
        #[command(flatten)]
        collect: CollectArgs,
    }

    #[test]
    fn each_day_shifts_the_window_and_seed_and_shares_one_database() {
        let cli = Cli::parse_from([
            "collect", "--days", "3", "--out", "o", "--begin", "100", "--end", "200", "--seed", "7",
        ]);
        let days: Vec<SimulationSpec> = (0..3).map(|d| day_args(&cli.collect, d)).collect();
        for (d, sim) in days.iter().enumerate() {
            assert_eq!(sim.begin_s, 100.0 + 86_400.0 * d as f64);
            assert_eq!(sim.end_s - sim.begin_s, 100.0);
            assert_eq!(sim.seed, 7 + d as u64);
            assert_eq!(
                sim.out,
                std::path::Path::new("o").join(format!("day-{d:02}"))
            );
            assert_eq!(sim.database_url.as_deref(), Some("sqlite://o/star.sqlite"));
            let factor = sim.demand.background_per_hour / cli.collect.sim.background_per_hour;
            assert!((0.8..=1.2).contains(&factor), "day {d}: factor {factor}");
        }
        assert_ne!(
            days[0].demand.background_per_hour, days[1].demand.background_per_hour,
            "days differ"
        );
        assert_eq!(
            day_args(&cli.collect, 1).demand.background_per_hour,
            days[1].demand.background_per_hour,
            "and are reproducible"
        );
        // A named scenario keeps its window: the day's seed picks the day of its split.
        let named = Cli::parse_from([
            "collect",
            "--days",
            "3",
            "--scenario",
            "lower-manhattan-weekday",
            "--seed",
            "7",
        ]);
        let day2 = day_args(&named.collect, 2);
        assert_eq!(
            (day2.begin_s, day2.end_s),
            (named.collect.sim.begin, named.collect.sim.end)
        );
        assert_eq!(day2.seed, 9);
    }
}
