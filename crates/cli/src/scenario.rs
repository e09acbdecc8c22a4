//! `star scenario`: building scenario inputs from users' files.
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct ScenarioArgs {
    #[command(subcommand)]
    pub command: ScenarioCommand,
}

#[derive(Debug, clap::Subcommand)]
pub enum ScenarioCommand {
    /// Convert an OpenStreetMap extract into a SUMO network (the paper's netconvert options).
    ImportOsm {
        /// The `.osm` / `.osm.xml` / `.osm.xml.gz` file.
        file: PathBuf,
        /// The network to write.
        #[arg(long, short, default_value = "out/osm.net.xml.gz")]
        output: PathBuf,
    },
}

pub fn run(args: ScenarioArgs) -> anyhow::Result<()> {
    match args.command {
        ScenarioCommand::ImportOsm { file, output } => {
            let sumo = star_sumo_bridge::SumoInstall::from_env()?;
            let scenario = star_sumo_bridge::scenario::import_osm(&sumo, &file, &output)?;
            println!(
                "{}: {}",
                scenario.net_file.display(),
                scenario.network.summary()
            );
            Ok(())
        }
    }
}
