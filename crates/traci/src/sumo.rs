//! Locating SUMO's binaries and running its command-line tools.
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Debug, thiserror::Error)]
pub enum SumoError {
    #[error("SUMO not found: set SUMO_HOME or run `scripts/bootstrap.sh sumo` (looked for {0})")]
    NotFound(PathBuf),
    #[error("failed to start {tool}: {source}")]
    Spawn {
        tool: String,
        source: std::io::Error,
    },
    #[error("{tool} failed ({status}): {stderr}")]
    Failed {
        tool: String,
        status: String,
        stderr: String,
    },
}

/// A SUMO installation: `$SUMO_HOME` with its `bin/` directory.
#[derive(Debug, Clone)]
pub struct SumoInstall {
    home: PathBuf,
}

impl SumoInstall {
    /// From `$SUMO_HOME` (the bootstrap writes it to `.star-env`).
    pub fn from_env() -> Result<Self, SumoError> {
        let home = std::env::var_os("SUMO_HOME")
            .map(PathBuf::from)
            .unwrap_or_default();
        Self::at(home)
    }

    pub fn at(home: impl Into<PathBuf>) -> Result<Self, SumoError> {
        let home = home.into();
        let sumo = home.join("bin/sumo");
        if !sumo.is_file() {
            return Err(SumoError::NotFound(sumo));
        }
        Ok(Self { home })
    }

    pub fn home(&self) -> &Path {
        &self.home
    }

    pub fn binary(&self, tool: &str) -> PathBuf {
        self.home.join("bin").join(tool)
    }

    /// A command for one of SUMO's binaries, with the environment SUMO expects: `SUMO_HOME`,
    /// and PROJ's data (the wheel ships `proj.db`; without it SUMO prints "Cannot find
    /// proj.db" for every network with a geo-projection).
    pub fn command(&self, tool: &str) -> Command {
        let mut command = Command::new(self.binary(tool));
        command.env("SUMO_HOME", &self.home);
        let proj = self.home.join("data/proj");
        if proj.join("proj.db").is_file() {
            command.env("PROJ_DATA", &proj).env("PROJ_LIB", &proj);
        }
        command
    }

    /// Runs a SUMO tool to completion, turning a non-zero exit into an error carrying its stderr.
    pub fn run(&self, tool: &str, args: &[&str], cwd: &Path) -> Result<(), SumoError> {
        let output = self
            .command(tool)
            .args(args)
            .current_dir(cwd)
            .output()
            .map_err(|source| SumoError::Spawn {
                tool: tool.to_owned(),
                source,
            })?;
        if !output.status.success() {
            return Err(SumoError::Failed {
                tool: tool.to_owned(),
                status: output.status.to_string(),
                stderr: String::from_utf8_lossy(&output.stderr).trim().to_owned(),
            });
        }
        Ok(())
    }
}
