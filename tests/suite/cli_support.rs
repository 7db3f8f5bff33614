//! What the command-line modules share: the `yawlab` binary run as a user runs it, and the two outcomes
//! they check (it succeeds and prints; it fails with a message and no panic).

// A panic in a test is a failed test, not a crashed user session.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::process::{Command, Output};

/// Runs the binary with `args`.
pub fn yawlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_yawlab")).args(args).output().expect("the binary runs")
}

/// Its standard output, after asserting it succeeded.
pub fn ok(args: &[&str]) -> String {
    let out = yawlab(args);
    assert!(out.status.success(), "yawlab {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

/// Its standard error, after asserting it failed without a panic.
pub fn fails(args: &[&str]) -> String {
    let out = yawlab(args);
    assert!(!out.status.success(), "yawlab {args:?} should fail");
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(!err.contains("panicked"), "yawlab {args:?} panicked: {err}");
    err
}
