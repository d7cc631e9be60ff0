//! Running the built `surfdem` binary from the CLI tests.
#![allow(dead_code)] // each test file uses its own subset

use serde_json::Value;
use std::process::{Command, Output};

/// `surfdem <sub> <args…>`.
pub fn run(sub: &str, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_surfdem"))
        .arg(sub)
        .args(args)
        .output()
        .expect("the binary runs")
}

/// The words of a command line, split on white space (so no word may hold a space).
pub fn words(line: &str) -> Vec<&str> {
    line.split_whitespace().collect()
}

/// JSON on stdout of a run that must succeed.
pub fn json(sub: &str, args: &[&str]) -> Value {
    let out = run(sub, args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

/// The one stderr line of a run that must fail as user errors do: exit status 2,
/// nothing on stdout, exactly one line, no panic or backtrace.
pub fn error_line(sub: &str, args: &[&str]) -> String {
    let out = run(sub, args);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{args:?} should fail with status 2"
    );
    assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    let err = String::from_utf8(out.stderr).expect("UTF-8 stderr");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(
        !err.contains("panicked") && !err.contains("backtrace"),
        "{err}"
    );
    err
}

/// A numeric field of a JSON object.
pub fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}
