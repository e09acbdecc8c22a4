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
