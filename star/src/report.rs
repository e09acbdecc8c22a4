//! `star report`: tables computed from finished runs, the ones the result pages show.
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
}

pub fn run(command: ReportCommand) -> anyhow::Result<()> {
    match command.kind {
        ReportKind::Robustness { folders } => {
            let mut rows = Vec::new();
            for folder in &folders {
                for cell in star_eval::robustness::read_cells(folder)? {
                    rows.extend(star_eval::robustness::rows(&cell)?);
                }
            }
            print!("{}", star_eval::robustness::markdown(&rows));
            Ok(())
        }
    }
}
