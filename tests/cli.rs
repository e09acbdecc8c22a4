//! The `star` binary as a user runs it.
use std::process::Command;

fn star() -> Command {
    Command::new(env!("CARGO_BIN_EXE_star"))
}

#[test]
fn a_malformed_network_names_the_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("broken.net.xml");
    std::fs::write(&file, "<net>\n  <edge id=\"a\" from=\"x\" to=\"y\">\n    <lane id=\"a_0\" index=\"0\" speed=\"fast\" length=\"10\" shape=\"0,0 1,1\"/>\n  </edge>\n</net>\n").unwrap();
    let out = star().arg("network").arg(&file).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(&format!("{}:3: <lane id=\"a_0\">", file.display())),
        "{stderr}"
    );
    assert!(
        stderr.contains("'speed' is not a number: 'fast'"),
        "{stderr}"
    );
}

#[test]
fn bad_flags_exit_with_the_config_error_code() {
    let out = star()
        .args(["network", "x.net.xml", "--regions", "many"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(64));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--regions"));
    let out = star()
        .args(["network", "x.net.xml", "--vclass", "hovercraft"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("--vclass: unknown SUMO vehicle class 'hovercraft'")
    );
}

#[test]
fn sim_builds_and_summarises_the_default_scenario() {
    let dir = tempfile::tempdir().unwrap();
    let out = star()
        .args(["sim", "--regions", "5", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}\n{}",
        stdout,
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("scenario: grid-8x24"), "{stdout}");
    assert!(
        stdout.contains("412 edges (412 routable, 412 in the main component"),
        "{stdout}"
    );
    assert_eq!(
        stdout
            .lines()
            .filter(|l| l
                .trim_start()
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_digit()))
            .count(),
        5
    );
    assert!(dir.path().join("scenario/grid.net.xml").is_file());
    assert!(stdout.contains("demand 28800-32400 s: "), "{stdout}");
    assert!(dir.path().join("scenario/requests.person.xml").is_file());
    assert!(dir.path().join("scenario/background.rou.xml").is_file());
    let out = star()
        .args(["sim", "--begin", "100", "--end", "50", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--begin/--end"));
}

/// The README's run command builds `star` without the `torch` feature on a machine without
/// libtorch: nothing in that build may depend on tch (from the workspace root the trainer's
/// own tch dependency once pulled it in, and the build failed looking for libtorch).
#[test]
fn the_default_build_does_not_link_libtorch() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let tree = |features: &[&str]| {
        Command::new(&cargo)
            .args([
                "tree",
                "--locked",
                "--offline",
                "-p",
                "star-cli",
                "-e",
                "normal",
            ])
            .args(features)
            .args(["-i", "tch"])
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap()
    };
    let default = tree(&[]);
    let printed = String::from_utf8_lossy(&default.stdout);
    assert!(
        !printed.contains("tch v"),
        "the default build links tch through: {printed}"
    );
    // …and the run command builds that package alone, not the workspace (whose members'
    // features would unify).
    let script = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scripts/sim.sh"),
    )
    .unwrap();
    let build = script
        .lines()
        .find(|l| l.starts_with("cargo run"))
        .expect("sim.sh runs cargo");
    assert!(build.contains("-p star-cli"), "{build}");
    let torch = tree(&["--features", "torch"]);
    assert!(
        String::from_utf8_lossy(&torch.stdout).contains("tch v"),
        "with the feature it does (the check itself works): {}",
        String::from_utf8_lossy(&torch.stderr)
    );
}
