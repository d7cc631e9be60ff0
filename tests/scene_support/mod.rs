//! Scratch folders and scene texts for the scene/run tests.
#![allow(dead_code)] // each test file uses its own subset

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A fresh, empty folder under the target tmp dir, named after the test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `surfdem args…` run inside `dir`.
pub fn surfdem(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_surfdem"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Runs and requires success; returns stdout as JSON.
pub fn ok(dir: &Path, args: &[&str]) -> serde_json::Value {
    let out = surfdem(dir, args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

/// Runs and requires a user error: exit 2, one stderr line, no panic, nothing on stdout.
pub fn error(dir: &Path, args: &[&str]) -> String {
    let out = surfdem(dir, args);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    err.trim_end().to_string()
}

/// A small coupled scene: `grains` King-like grains on a lattice (no settle) in a
/// 6 mm x 5 mm box under eq 2.1 with phase `phi_deg`, for `duration` s.
pub fn coupled_scene(grains: usize, duration: f64, phi_deg: f64, beta_deg: f64) -> String {
    format!(
        r#"[run]
duration_s = {duration}
output_interval_s = 2e-4
profile_interval_s = 1e-3
checkpoint_interval_s = 1e-3
trace_interval_s = 1e-3
seed = 7

[domain]
lx_m = 0.006
ly_m = 0.005
beta_deg = {beta_deg}

[effects]
gravity = true
contacts = true
plane = true
rotation = true
fluid = true
eddy_viscosity = true
buoyancy = true
drag = true
added_mass = true
fluid_acceleration = true

[material]
k1_n_m = 1e4

[fluid]
slabs = 20

[forcing.eq_2_1]
period_s = 6.0
phi_deg = {phi_deg}
u_max_m_s = 1.0

[bed]
grains = {grains}
lattice_gap = 0.05
fixed = {{ diameter_m = 0.002, spacing_x_m = 0.003, spacing_y_m = 0.005 }}
"#
    )
}
