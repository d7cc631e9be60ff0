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

/// The 6 mm × 5 mm box on slope `beta_deg` with every effect of a coupled scene on.
fn box_and_effects(beta_deg: f64) -> String {
    format!(
        r#"[domain]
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
"#
    )
}

/// A small coupled scene: `grains` King-like grains on a lattice (no settle) in a
/// 6 mm x 5 mm box under eq 2.1 with phase `phi_deg`, for `duration` s. Its fluid starts
/// as a plug at u∞(0) (`fluid.start = "plug"`) under a stress-free top
/// (`fluid.top = "stress_free"`), the column these tests were written for.
pub fn coupled_scene(grains: usize, duration: f64, phi_deg: f64, beta_deg: f64) -> String {
    let box_and_effects = box_and_effects(beta_deg);
    format!(
        r#"[run]
duration_s = {duration}
output_interval_s = 2e-4
profile_interval_s = 1e-3
checkpoint_interval_s = 1e-3
trace_interval_s = 1e-3
seed = 7

{box_and_effects}
[material]
k1_n_m = 1e4

[fluid]
slabs = 20
start = "plug"
top = "stress_free"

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

pub const ROOT: &str = env!("CARGO_MANIFEST_DIR");
/// The seed's material at the project's transport stiffness (scenes/quickstart.toml).
pub const MATERIAL: &str = "k1_n_m = 1e4\nrestitution = 0.6\nfriction = 1.0\n";

/// Which settled bed a snapshot runs on.
#[derive(Clone, Copy)]
pub enum Bed {
    /// golden/beds/spheres.csv: 80 spheres of 0.9–1.3 mm on fixed 2 mm spheres.
    Spheres,
    /// golden/beds/composites.toml: R2:R1 = 0.5, γ2 = 5π/8 composites (S = 0.80).
    Composites,
}

/// The composite shape of the composite bed (seed §5.5.1: sphericity 0.8).
pub const COMPOSITE: &str = "{ r1_m = 0.00055, ratio = 0.5, gamma2_rad = 1.9634954084936207 }";

/// A snapshot scene (fluid started as a plug at u∞(0) under a stress-free top, as when the
/// snapshots were made):
/// eq 2.1 at phase `phi_deg` (T = 6 s, U_max = 1 m/s) over a bed on
/// slope `beta_deg`, 10 ms from the settled bed, in a 6 mm × 5 mm box with 20 slabs.
/// dt is given, so that a change of k1 changes the physics and not the step count: the
/// smallest pair (0.9 mm) collides in 2.2e-5 s at k1 = 1e4 N/m, 45 steps of 5e-7 s.
pub fn settled_scene(phi_deg: f64, beta_deg: f64, bed: Bed, material: &str) -> String {
    let bed = match bed {
        Bed::Spheres => format!("[bed]\nfile = \"{ROOT}/golden/beds/spheres.csv\"\n"),
        Bed::Composites => read(&Path::new(ROOT).join("golden/beds/composites.toml")),
    };
    let forcing =
        format!("[forcing.eq_2_1]\nperiod_s = 6.0\nphi_deg = {phi_deg}\nu_max_m_s = 1.0\n");
    scene_with(beta_deg, material, &forcing, &bed)
}

/// The snapshot scene with its forcing and bed sections given.
pub fn scene_with(beta_deg: f64, material: &str, forcing: &str, bed: &str) -> String {
    let box_and_effects = box_and_effects(beta_deg);
    format!(
        r#"[run]
duration_s = 0.01
dt_s = 5e-7
output_interval_s = 0.002
profile_interval_s = 0.005
checkpoint_interval_s = 0.005
seed = 7

{box_and_effects}
[material]
{material}
[fluid]
slabs = 20
start = "plug"
top = "stress_free"

{forcing}
{bed}"#
    )
}

pub fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Each of `files` holds the same bytes in folder `a` and in folder `b`.
pub fn assert_same_files(a: &Path, b: &Path, files: &[&str]) {
    for f in files {
        assert_eq!(
            read(&a.join(f)),
            read(&b.join(f)),
            "{} vs {}: {f}",
            a.display(),
            b.display()
        );
    }
}
