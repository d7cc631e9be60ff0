//! Golden transport snapshots (`golden/transport_*.snap`): short coupled runs for the
//! eq 2.1 waveform suite (φ = 0, 45, 90°) and a 5° sloping bed (eq 4.5). Each snapshot
//! holds the run statistics at 4 significant digits and the hash of the final state,
//! so any change to the physics shows up as a reviewed diff (spec/golden.md).

mod scene_support;
use scene_support::*;

fn golden() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/golden"));
    s.set_prepend_module_to_snapshot(false);
    s
}

fn sig4(v: &serde_json::Value) -> String {
    let x = v.as_f64().expect("a number");
    if x.abs() < 1e-12 {
        "0".into()
    } else {
        format!("{x:.4e}")
    }
}

fn snapshot(name: &str, phi_deg: f64, beta_deg: f64) {
    let dir = scratch(name);
    let path = dir.join("s.toml");
    std::fs::write(&path, coupled_scene(60, 0.003, phi_deg, beta_deg)).unwrap();
    let scene = surfdem::scene::Scene::new(surfdem::scene::load(&path).unwrap()).unwrap();
    let options = surfdem::run::RunOptions {
        quiet: true,
        ..Default::default()
    };
    let s = surfdem::run::run(&scene, &dir.join("out"), options).unwrap();
    let text = format!(
        "phi_deg = {phi_deg}\nbeta_deg = {beta_deg}\nsteps = {}\nmean_q_x_kg_m_s = {}\npeak_q_x_kg_m_s = {}\nmax_overlap_fraction = {}\nfinal_state_hash = {}",
        s["steps"],
        sig4(&s["run"]["mean_q_x_kg_m_s"]),
        sig4(&s["run"]["peak_q_x_kg_m_s"]),
        sig4(&s["run"]["max_overlap_fraction"]),
        s["final_state_hash"].as_str().unwrap()
    );
    golden().bind(|| insta::assert_snapshot!(name, text));
}

#[test]
fn transport_eq_2_1_phi_0() {
    snapshot("transport_eq_2_1_phi_0", 0.0, 0.0);
}

#[test]
fn transport_eq_2_1_phi_45() {
    snapshot("transport_eq_2_1_phi_45", 45.0, 0.0);
}

#[test]
fn transport_eq_2_1_phi_90() {
    snapshot("transport_eq_2_1_phi_90", 90.0, 0.0);
}

#[test]
fn transport_eq_2_1_phi_90_slope_5_deg() {
    snapshot("transport_eq_2_1_phi_90_slope_5", 90.0, 5.0);
}
