//! A `star eval --out` folder as the reports read it: `FOLDER/fleet-F/POLICY/seed-S/metrics.json`,
//! one cell per fleet size, runs by policy and seed. Unfinished runs (no metrics.json yet) are
//! left out, so a report can be drawn while a sweep still runs.
use crate::error::{ReportError, Result};
use star_closed_loop::metrics::Metrics;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The entries of `dir`, sorted by path.
pub fn entries(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut found = std::fs::read_dir(dir)
        .and_then(|listing| listing.map(|e| e.map(|e| e.path())).collect::<std::io::Result<Vec<_>>>())
        .map_err(ReportError::read(dir))?;
    found.sort();
    Ok(found)
}

/// The folders in `dir`, sorted by path.
pub fn subdirs(dir: &Path) -> Result<Vec<PathBuf>> {
    Ok(entries(dir)?.into_iter().filter(|p| p.is_dir()).collect())
}

/// The last part of a path, as text.
pub fn name(path: &Path) -> String {
    path.file_name().unwrap_or_default().to_string_lossy().into_owned()
}

/// One cell's runs: by policy (folder name), by seed.
#[derive(Debug, Clone, Default)]
pub struct CellRuns {
    /// `PARENT/FOLDER fleet-F`: the eval folder's last two path parts and the fleet.
    pub name: String,
    pub fleet: u64,
    pub by_policy: BTreeMap<String, BTreeMap<u64, Metrics>>,
}

/// The cells of one `star eval --out` folder, by fleet size (`FOLDER/fleet-F/POLICY/seed-S/metrics.json`).
pub fn read_cells(root: &Path) -> Result<Vec<CellRuns>> {
    let number = |name: &str, prefix: &str| name.strip_prefix(prefix)?.parse::<u64>().ok();
    let mut fleets: Vec<(u64, PathBuf)> = entries(root)?
        .into_iter()
        .filter_map(|p| Some((number(&p.file_name()?.to_string_lossy(), "fleet-")?, p)))
        .collect();
    if fleets.is_empty() {
        return Err(ReportError::Nothing(format!(
            "{}: no fleet-*/ folders (a `star eval --out` folder?)",
            root.display()
        )));
    }
    fleets.sort();
    let parts: Vec<String> = root
        .components()
        .rev()
        .take(2)
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    let folder = parts.iter().rev().cloned().collect::<Vec<_>>().join("/");
    let mut cells = Vec::new();
    for (fleet, dir) in fleets {
        let mut cell = CellRuns {
            name: format!("{folder} fleet-{fleet}"),
            fleet,
            by_policy: BTreeMap::new(),
        };
        for policy_dir in entries(&dir)? {
            let Some(policy) = policy_dir
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
            else {
                continue;
            };
            for run_dir in entries(&policy_dir)? {
                let Some(seed) = run_dir
                    .file_name()
                    .and_then(|n| number(&n.to_string_lossy(), "seed-"))
                else {
                    continue;
                };
                let file = run_dir.join("metrics.json");
                if !file.exists() {
                    continue; // a run not finished yet
                }
                let run = crate::sweep::RecordedRun::read(&file)?;
                cell.by_policy
                    .entry(policy.clone())
                    .or_default()
                    .insert(seed, run.metrics);
            }
        }
        if !cell.by_policy.is_empty() {
            cells.push(cell);
        }
    }
    Ok(cells)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_are_read_from_an_eval_folder_by_fleet_policy_and_seed() {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().join("times").join("night");
        for (fleet, policy, seed) in [
            (100, "none", 1000),
            (10, "none", 1000),
            (10, "star", 1000),
            (10, "star", 1001),
        ] {
            let run_dir = root
                .join(format!("fleet-{fleet}"))
                .join(policy)
                .join(format!("seed-{seed}"));
            std::fs::create_dir_all(&run_dir).unwrap();
            let report = serde_json::json!({
                "seed": seed, "begin_s": 0.0, "end_s": 1800.0, "metrics": crate::tables::tests::run_at(1.0),
            });
            std::fs::write(run_dir.join("metrics.json"), report.to_string()).unwrap();
        }
        // An unfinished run has no metrics.json and is left out.
        std::fs::create_dir_all(root.join("fleet-10/star/seed-1002")).unwrap();
        let cells = read_cells(&root).unwrap();
        let names: Vec<&str> = cells.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["times/night fleet-10", "times/night fleet-100"]);
        assert_eq!((cells[0].fleet, cells[1].fleet), (10, 100));
        assert_eq!(
            cells[0].by_policy["star"]
                .keys()
                .copied()
                .collect::<Vec<_>>(),
            [1000, 1001]
        );
        let e = read_cells(dir.path()).unwrap_err().to_string();
        assert!(e.contains("no fleet-*/ folders"), "{e}");
    }
}
