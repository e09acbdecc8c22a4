//! A `star eval` sweep run by a real Slurm cluster (slurmctld + slurmd, Debian's slurm-wlm,
//! started private to a temporary directory by scripts/slurm-cluster.sh): four cells as a
//! job array, the aggregation after them, and tables equal to a local `star eval` of the same
//! runs. Needs root and `scripts/bootstrap.sh slurm` (the test command's bootstrap installs it).
use crate::common::Bounded as _;
use crate::common::run;
use std::path::Path;
use std::process::Command;

/// The sweep's `star eval` options (the script is given these; a local run adds `eval`).
const SWEEP: [&str; 13] = [
    "--fleets",
    "2",
    "--seeds",
    "2",
    "--grid",
    "5x8",
    "--begin",
    "28800",
    "--end",
    "29400",
    "--background-per-hour",
    "0",
    "--baselines=none",
];

fn script(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scripts")
        .join(name)
}

/// The private cluster; stopped when dropped, whatever the test did.
struct Cluster {
    dir: std::path::PathBuf,
    conf: String,
}

impl Cluster {
    fn start(dir: &Path) -> Self {
        let out = Command::new(script("slurm-cluster.sh"))
            .arg("start")
            .arg(dir)
            .bounded_output()
            .unwrap();
        assert!(
            out.status.success(),
            "the Slurm cluster did not start: {}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        let stdout = String::from_utf8_lossy(&out.stdout);
        let conf = stdout
            .trim()
            .strip_prefix("export SLURM_CONF=")
            .unwrap_or_else(|| panic!("no SLURM_CONF in {stdout}"))
            .to_owned();
        Self {
            dir: dir.to_owned(),
            conf,
        }
    }

    fn sweep(&self, cells: &str, out: &Path, extra: &[&str]) -> std::process::Output {
        Command::new(script("slurm-sweep.sh"))
            .env("SLURM_CONF", &self.conf)
            .env("STAR", env!("CARGO_BIN_EXE_star"))
            .arg(cells)
            .args(SWEEP)
            .args(extra)
            .arg("--out")
            .arg(out)
            .bounded_output()
            .unwrap()
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let _ = Command::new(script("slurm-cluster.sh"))
            .arg("stop")
            .arg(&self.dir)
            .status();
    }
}

#[test]
fn a_sweep_split_into_slurm_array_tasks_gives_the_tables_of_a_local_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let cluster = Cluster::start(&dir.path().join("slurm"));
    let on_slurm = dir.path().join("on-slurm");
    let sweep = cluster.sweep("4", &on_slurm, &["--policies", "none,random"]);
    let stdout = String::from_utf8_lossy(&sweep.stdout);
    assert!(
        sweep.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&sweep.stderr)
    );
    // Each of the four runs was one array task, each task's log says so.
    for cell in 0..4 {
        let log = std::fs::read_to_string(on_slurm.join(format!("slurm/cell-{cell}.log")))
            .unwrap_or_else(|e| panic!("cell {cell} left no Slurm log: {e}"));
        assert!(log.contains(&format!("cell {cell} of 4: 1 runs")), "{log}");
    }
    assert!(
        stdout.contains("| 2 |"),
        "the aggregation printed its table: {stdout}"
    );

    let local = dir.path().join("local");
    let mut args: Vec<&str> = vec!["eval"];
    args.extend(SWEEP);
    args.extend([
        "--policies",
        "none,random",
        "--out",
        local.to_str().unwrap(),
    ]);
    run(&args);
    for table in ["table3.csv", "paired.csv"] {
        let slurm = std::fs::read_to_string(on_slurm.join(table)).unwrap();
        assert!(slurm.lines().count() > 2, "{table}: {slurm}");
        assert_eq!(
            slurm,
            std::fs::read_to_string(local.join(table)).unwrap(),
            "{table} from Slurm's cells differs from the local sweep's"
        );
    }

    // Cells that fail (2 and 3 run `star`, whose checkpoint is missing; 0 and 1 run `none`)
    // cancel the aggregation: the script names them and ends with an error, not a wait.
    let failing = cluster.sweep(
        "4",
        &dir.path().join("failing"),
        &["--policies", "none,star", "--checkpoints", "/nonexistent"],
    );
    assert!(!failing.status.success());
    assert!(
        String::from_utf8_lossy(&failing.stderr)
            .contains("the aggregation did not succeed: cell(s) 2 3 failed"),
        "{}",
        String::from_utf8_lossy(&failing.stderr)
    );
}
