//! Bundled physics scenes run end to end through `surfdem::run` and compared with
//! closed-form answers.

mod scene_support;
use scene_support::scratch;
use std::path::Path;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY, SEAWATER_DENSITY, SEAWATER_KINEMATIC_VISCOSITY};
use surfdem::run::{run, RunOptions};
use surfdem::scene::Scene;
use surfdem::theory::settling::Settler;
use surfdem::theory::waveform::Waveform;

fn bundled(name: &str) -> std::path::PathBuf {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes")).join(name)
}

/// Runs scene text `text` (as if read from `path`) into a scratch folder `tag`.
fn run_text(path: &Path, text: String, tag: &str, trace: bool) -> std::path::PathBuf {
    let scene = Scene::new(surfdem::scene::load::parse(path, text).unwrap()).unwrap();
    let out = scratch(tag).join("out");
    run(
        &scene,
        &out,
        RunOptions {
            quiet: true,
            trace,
            ..Default::default()
        },
    )
    .unwrap();
    out
}

fn run_bundled(name: &str, trace: bool) -> std::path::PathBuf {
    let path = bundled(name);
    let text = std::fs::read_to_string(&path).unwrap();
    run_text(&path, text, &format!("scene_{name}"), trace)
}

fn rows(path: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

/// scenes/stokes-layer.toml: the laminar column under eq 2.1 (φ = 0) is linear, so its
/// periodic state is the sum over the five harmonics A_k cos(kωt + p_k) of Stokes'
/// second problem, u_k(z, t) = A_k [cos(kωt + p_k) − e^{−z/δ_k} cos(kωt + p_k − z/δ_k)],
/// δ_k = √(2ν/(kω)). After three periods the slabs match it, but for the start's
/// transient: the column starts at rest, and the momentum of the Stokes layers it lacks
/// leaves a slow current that decays over 4H²/(π²ν) ≈ 40 s (H = 10 mm), not part of the
/// periodic state and the same on every grid; it is removed as each slab's mean error
/// over the last period (zero for the periodic state of a zero-mean forcing).
/// Largest |e − ē| over the profiles of the last period, e = u_slab − u_exact.
fn stokes_error(out: &Path) -> f64 {
    let p = rows(&out.join("profiles.csv"));
    let t_end = p.last().unwrap()[0];
    let w = Waveform::eq_2_1(2.0, 0.0, 1.0).unwrap();
    // The column starts at rest at the wave's zero up-crossing t0 (spec/scene.md): run
    // time t is wave time t + t0.
    let t0 = w.zero_upcrossing().unwrap();
    let h = w.harmonics().unwrap();
    let nu = SEAWATER_KINEMATIC_VISCOSITY;
    let mut errors: std::collections::BTreeMap<u64, Vec<f64>> = Default::default();
    for r in p.iter().filter(|r| r[0] > t_end - 2.0) {
        let (t, z) = (r[0], r[1]);
        let exact: f64 = h
            .amplitudes()
            .iter()
            .zip(h.phases())
            .enumerate()
            .map(|(k, (a, ph))| {
                let kw = (k + 1) as f64 * h.omega();
                let d = (2.0 * nu / kw).sqrt();
                let arg = kw * (t + t0) + ph;
                a * (arg.cos() - (-z / d).exp() * (arg - z / d).cos())
            })
            .sum();
        errors.entry(z.to_bits()).or_default().push(r[2] - exact);
    }
    errors
        .values()
        .map(|e| {
            let mean = e.iter().sum::<f64>() / e.len() as f64;
            e.iter().fold(0.0f64, |m, x| m.max((x - mean).abs()))
        })
        .fold(0.0, f64::max)
}

#[test]
fn stokes_layer_scene_matches_superposed_stokes_layers_of_eq_2_1() {
    let fine = stokes_error(&run_bundled("stokes-layer.toml", false));
    let path = bundled("stokes-layer.toml");
    let coarse_text = std::fs::read_to_string(&path).unwrap().replace(
        "slabs = 80\nslab_thickness_m = 0.000125",
        "slabs = 40\nslab_thickness_m = 0.00025",
    );
    let coarse = stokes_error(&run_text(&path, coarse_text, "stokes_coarse", false));
    let order = (coarse / fine).log2();
    println!("Stokes layers of eq 2.1: max error {coarse:.4e} (h = 0.25 mm), {fine:.4e} (h = 0.125 mm), order {order:.2}");
    // Second-order slabs (spec/fluid.md measured 1.87 for one harmonic); dt = 1 ms with
    // Crank–Nicolson adds < 1e-6 (checked at dt = 0.1 ms). The fine grid must be within
    // 1 % of U_max and the error must fall at order > 1.7.
    assert!(fine < 0.01, "{fine}");
    assert!(order > 1.7, "order {order}");
}

/// scenes/settling-sphere.toml: one 1.1 mm quartz sphere in still seawater reaches the
/// terminal velocity of the eq 3.13 drag balance (`theory::settling`).
#[test]
fn settling_sphere_scene_reaches_the_eq_3_13_terminal_velocity() {
    let out = run_bundled("settling-sphere.toml", true);
    let last = rows(&out.join("trace.csv")).pop().unwrap();
    let w = -last[7];
    let nu = SEAWATER_KINEMATIC_VISCOSITY;
    let s = Settler::new(1.1e-3, QUARTZ_DENSITY, SEAWATER_DENSITY, nu, GRAVITY)
        .unwrap()
        .terminal_velocity();
    println!(
        "settling: {w:.6} m/s vs {:.6} m/s (Re {:.1})",
        s.velocity, s.reynolds
    );
    // After 0.3 s ≈ 15 relaxation times the remaining approach is < 1e-4 relative; the
    // explicit coupling is first order in dt = 1e-5 s (≈ 5e-5 relative, tests/coupling_engine.rs).
    // Their sum, rounded up: 2e-4.
    assert!((w / s.velocity - 1.0).abs() < 2e-4, "{w} vs {}", s.velocity);
}
