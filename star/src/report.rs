//! `star report`: tables and charts computed from finished runs, the ones the result pages show.
use star_eval::eval_dir::{CellRuns, read_cells};
use star_eval::frontier::FrontierEntry;
use star_eval::learning::Curve;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct ReportCommand {
    #[command(subcommand)]
    pub kind: ReportKind,
}

#[derive(Debug, clap::Subcommand)]
pub enum ReportKind {
    /// Every policy of `star eval` folders against `none` on the same seeds, one cell per
    /// folder and fleet size: the paired service difference, CO2 per passenger against
    /// `none`, whether it passes the bar of a policy safe outside its training conditions
    /// (service not below `none`'s by more than the interval, CO2 per passenger at most 10 %
    /// above), and each policy's worst cell. Markdown on standard output.
    Robustness {
        /// `star eval --out` folders (each with fleet-F/POLICY/seed-S/metrics.json).
        #[arg(required = true)]
        folders: Vec<PathBuf>,
    },
    /// What the rebalancing moves bought, paired against `none` on the same seeds: extra
    /// passengers and extra CO2 per run, extra passengers per 100 moves, and extra CO2 per
    /// extra passenger (a policy's CO2 per passenger is below `none`'s exactly when that is
    /// below `none`'s CO2 per passenger). Markdown on standard output.
    Moves(EvalFolder),
    /// CO2 per served passenger split by duty (occupied, to pickup, rebalancing, idle), the
    /// pooled share, and each part's paired difference against `none`. Markdown on standard
    /// output.
    Duties(EvalFolder),
    /// CO2 per passenger and service rate interval by interval through the runs (from each
    /// run's steps.csv: passengers by when they were served, CO2 by when it was emitted), with
    /// idle vehicles, and the paired difference against `none`: does the value of rebalancing
    /// change as the fleet drifts from where it started? Markdown on standard output.
    ByInterval {
        /// A `star eval --out` folder.
        folder: PathBuf,
        #[arg(long)]
        fleet: u64,
        /// Interval width, seconds.
        #[arg(long, default_value_t = 1800.0)]
        interval_s: f64,
        /// Also plot each policy's service rate and CO2 per passenger by interval (SVG).
        #[arg(long)]
        svg: Option<PathBuf>,
    },
    /// How STAR's attention weight of a vehicle relates to its region's congestion and to
    /// its distance from the nearest open request (the paper's Fig. 5 as numbers): Pearson's
    /// and Spearman's correlation over every attention.csv of each policy folder. Markdown.
    Attention {
        /// A `star eval --out` folder.
        folder: PathBuf,
        /// Policy folders to read (default: every `star*` one).
        policies: Vec<String>,
    },
    /// The same policies across worlds: every run under an experiment's folder of `star eval`
    /// outputs (EVAL/fleet-F/POLICY/seed-S/metrics.json), placed by the idle mode and scenario
    /// its metrics.json records; levels, − none paired by seed within each world, CO2 by duty,
    /// wall time, and the legal places' use under `parking`. Markdown on standard output.
    Worlds {
        /// The experiment's output folder (one `star eval --out` folder per world or stage).
        root: PathBuf,
        /// Where a world has no `none` run at the curb, derive it from the same scenario's
        /// park-anywhere `none` runs, every hour stood booked at the curb-idling rate (the
        /// motion is the same; only the engine differs).
        #[arg(long)]
        derive_curb_idling: bool,
        /// A top folder of ROOT whose `none` runs check the derivation seed by seed instead
        /// of being rows.
        #[arg(long, value_name = "FOLDER")]
        check: Option<String>,
    },
    /// How fast the traffic of bare SUMO runs moves, half hour by half hour of departure,
    /// against a measured street speed: a folder of trips-RUN.xml (--tripinfo-output),
    /// stats-RUN.xml (--statistic-output) and optional summary-RUN.xml (--summary-output);
    /// mean trip speed and the grid (L1) speed taxi records measure, travel-time index,
    /// teleports, vehicles on the network. Markdown on standard output, or with --pick the
    /// run the calibration rule chooses.
    Speeds {
        /// The folder of runs (runs without stats-RUN.xml are still going: left out).
        folder: PathBuf,
        /// The network the runs drove (lane shapes for the L1 distances).
        #[arg(long)]
        net: PathBuf,
        /// The measured mean speed to calibrate against, mph.
        #[arg(long)]
        target_mph: f64,
        /// Tolerance around it, as a share.
        #[arg(long, default_value_t = 0.15)]
        band: f64,
        /// Window start and end, seconds of the day: the half hours of departure counted
        /// (runs may drive past the end, so that the last half hour's trips can arrive).
        #[arg(long, default_value_t = 28_800.0)]
        begin: f64,
        #[arg(long, default_value_t = 39_600.0)]
        end: f64,
        /// Print only the name of the run in the band in every half hour with no jam
        /// teleport that is nearest the target (smaller background scale on a tie); fail when
        /// none is.
        #[arg(long)]
        pick: bool,
        /// Also plot the speeds (SVG).
        #[arg(long)]
        svg: Option<PathBuf>,
    },
    /// Whether two `star eval --out` folders hold the same runs: for every fleet/policy/seed
    /// both hold, metrics.json field by field (run id and wall times aside) and trips.csv.
    /// Markdown on standard output.
    Compare { a: PathBuf, b: PathBuf },
    /// One column of several `star train` learning curves (learning.csv) against the episode,
    /// a line per training: an SVG.
    Learning {
        /// The SVG to write.
        #[arg(long)]
        out: PathBuf,
        /// The learning.csv column, e.g. mean_forecast_mae.
        #[arg(long)]
        column: String,
        #[arg(long)]
        title: String,
        /// LABEL=LEARNING_CSV.
        #[arg(required = true)]
        curves: Vec<Curve>,
    },
    /// CO2 per passenger against service rate, one policy of each of several `star eval`
    /// runs as a point with its 95 % interval both ways: an SVG.
    Frontier {
        /// The SVG to write.
        #[arg(long)]
        out: PathBuf,
        #[arg(long)]
        fleet: u64,
        /// LABEL=TABLE3_CSV:POLICY: the policy's row of an eval's table3.csv, and its label.
        #[arg(required = true)]
        entries: Vec<FrontierEntry>,
    },
}

#[derive(Debug, clap::Args)]
pub struct EvalFolder {
    /// A `star eval --out` folder (fleet-F/POLICY/seed-S/metrics.json); runs still going are
    /// left out.
    folder: PathBuf,
    /// Only this fleet size (default: every fleet-F folder).
    #[arg(long)]
    fleet: Option<u64>,
}

impl EvalFolder {
    fn cells(&self) -> anyhow::Result<Vec<CellRuns>> {
        let cells: Vec<CellRuns> = read_cells(&self.folder)?
            .into_iter()
            .filter(|c| self.fleet.is_none_or(|f| c.fleet == f))
            .collect();
        anyhow::ensure!(
            !cells.is_empty(),
            "{}: no finished runs{}",
            self.folder.display(),
            self.fleet.map_or(String::new(), |f| format!(" at fleet {f}"))
        );
        Ok(cells)
    }
}

pub fn run(command: ReportCommand) -> anyhow::Result<()> {
    match command.kind {
        ReportKind::Robustness { folders } => {
            let mut rows = Vec::new();
            for folder in &folders {
                for cell in read_cells(folder)? {
                    rows.extend(star_eval::robustness::rows(&cell)?);
                }
            }
            print!("{}", star_eval::robustness::markdown(&rows));
        }
        ReportKind::Moves(folder) => {
            for cell in folder.cells()? {
                print!(
                    "{}",
                    star_eval::moves::markdown(&star_eval::moves::table(&cell)?)
                );
            }
        }
        ReportKind::Duties(folder) => {
            for cell in folder.cells()? {
                let table = star_eval::duties::table(&cell);
                if table.runs_without_shares > 0 {
                    eprintln!(
                        "{}: {} runs predate the CO2-by-duty shares; left out",
                        cell.name, table.runs_without_shares
                    );
                }
                anyhow::ensure!(
                    !table.rows.is_empty(),
                    "{}: no runs with CO2-by-duty shares",
                    cell.name
                );
                print!("{}", star_eval::duties::markdown(&table));
            }
        }
        ReportKind::ByInterval {
            folder,
            fleet,
            interval_s,
            svg,
        } => {
            let rows = star_eval::by_interval::rows(&folder.join(format!("fleet-{fleet}")), interval_s)?;
            println!(
                "Fleet {fleet}, intervals of {:.0} min (`star report by-interval {} --fleet {fleet}`).\n",
                interval_s / 60.0,
                folder.display()
            );
            print!("{}", star_eval::by_interval::markdown(&rows));
            if let Some(svg) = svg {
                star_eval::by_interval::write_svg(&svg, fleet, &rows)?;
            }
        }
        ReportKind::Attention { folder, policies } => {
            let rows = star_eval::attention::summaries(&folder, &policies)?;
            print!("{}", star_eval::attention::markdown(&rows));
        }
        ReportKind::Worlds {
            root,
            derive_curb_idling,
            check,
        } => {
            let options = star_eval::worlds::Options {
                derive_curb_idling,
                check,
            };
            print!("{}", star_eval::worlds::markdown(&star_eval::worlds::read(&root, &options)?));
        }
        ReportKind::Speeds {
            folder,
            net,
            target_mph,
            band,
            begin,
            end,
            pick,
            svg,
        } => {
            anyhow::ensure!(target_mph > 0.0, "--target-mph {target_mph}: a speed above 0");
            anyhow::ensure!((0.0..1.0).contains(&band), "--band {band}: a share in [0, 1)");
            anyhow::ensure!(end > begin, "--end {end} is not after --begin {begin}");
            let check = star_eval::speeds::SpeedCheck {
                begin_s: begin,
                end_s: end,
                target_mph,
                band,
            };
            let runs = star_eval::speeds::read_runs(&folder, &net, &check)?;
            if pick {
                let (lo, hi) = check.band_mph();
                let Some(run) = star_eval::speeds::pick(&runs, &check) else {
                    anyhow::bail!(
                        "{}: no run is in {lo:.1}–{hi:.1} mph in every half hour without jam teleports",
                        folder.display()
                    );
                };
                println!("{}", run.name);
                return Ok(());
            }
            print!("{}", star_eval::speeds::markdown(&runs, &check));
            if let Some(svg) = svg {
                star_eval::speeds::write_svg(&svg, &runs, &check)?;
            }
        }
        ReportKind::Compare { a, b } => {
            let rows = star_eval::compare::compare(&a, &b)?;
            print!("{}", star_eval::compare::markdown(&a, &b, &rows));
        }
        ReportKind::Learning {
            out,
            column,
            title,
            curves,
        } => {
            star_eval::learning::write_svg(&out, &column, &title, &curves)?;
            println!("wrote {} ({} curves)", out.display(), curves.len());
        }
        ReportKind::Frontier {
            out,
            fleet,
            entries,
        } => {
            let points = star_eval::frontier::write(&out, fleet, &entries)?;
            println!("wrote {} ({} points)", out.display(), points.len());
        }
    }
    Ok(())
}
