//! Running the `star` binary from the CLI's integration tests.
use std::process::Command;

/// Runs `star ARGS`, which must succeed; returns its standard output.
pub fn run(args: &[&str]) -> String {
    let output = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "star {args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// Runs `star ARGS`, which must fail; returns its standard error.
#[allow(dead_code)] // not every test file checks refusals
pub fn fails(args: &[&str]) -> String {
    let output = Command::new(env!("CARGO_BIN_EXE_star"))
        .args(args)
        .output()
        .unwrap();
    assert!(!output.status.success(), "star {args:?} should fail");
    String::from_utf8_lossy(&output.stderr).into_owned()
}
