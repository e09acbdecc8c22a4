//! Locating SUMO's binaries and running its command-line tools.
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Debug, thiserror::Error)]
pub enum SumoError {
    #[error("SUMO not found: set SUMO_HOME or run `scripts/bootstrap.sh sumo` (looked for {0})")]
    NotFound(PathBuf),
    #[error("failed to start {tool}: {source}")]
    Spawn { tool: String, source: std::io::Error },
    #[error("{tool} failed ({status}): {stderr}")]
    Failed { tool: String, status: String, stderr: String },
}

/// A SUMO installation: `$SUMO_HOME` with its `bin/` directory.
#[derive(Debug, Clone)]
pub struct SumoInstall {
    home: PathBuf,
}

impl SumoInstall {
    /// From `$SUMO_HOME` (the bootstrap writes it to `.star-env`).
    pub fn from_env() -> Result<Self, SumoError> {
        let home = std::env::var_os("SUMO_HOME").map(PathBuf::from).unwrap_or_default();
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

    /// Runs a SUMO tool to completion, turning a non-zero exit into an error carrying its stderr.
    pub fn run(&self, tool: &str, args: &[&str], cwd: &Path) -> Result<(), SumoError> {
        let output = Command::new(self.binary(tool))
            .args(args)
            .current_dir(cwd)
            .env("SUMO_HOME", &self.home)
            .output()
            .map_err(|source| SumoError::Spawn { tool: tool.to_owned(), source })?;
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
