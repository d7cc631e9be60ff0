//! Guards in the step (spec/run.md, "Guards"): a run that goes wrong stops with a
//! one-line diagnostic, a failed summary.json and its checkpoint, and no bad value in an
//! output.

mod scene_support;
use scene_support::*;

/// Two 1 mm grains meet head-on at 2 m/s each with dt 40 times the stability limit
/// (allowed by dt_policy = "warn"): k1 cannot stop them within a step, the overlap passes
/// 5 % of a diameter and the guard stops the run (exit 2) naming the pair; summary.json
/// says failed with the same reason, the checkpoint is kept, the outputs stay `.part`
/// and every value in them is finite.
#[test]
fn an_overlap_beyond_the_limit_stops_the_run_with_a_failed_summary() {
    let dir = scratch("guard_overlap");
    let scene = r#"[run]
duration_s = 0.01
dt_s = 2e-5
dt_policy = "warn"
output_interval_s = 1e-4

[domain]
lx_m = 0.01
ly_m = 0.01

[effects]
contacts = true

[material]
k1_n_m = 1e4

[[grains]]
diameter_m = 0.001
position_m = [0.003, 0.005, 0.005]
velocity_m_s = [2.0, 0.0, 0.0]

[[grains]]
diameter_m = 0.001
position_m = [0.007, 0.005, 0.005]
velocity_m_s = [-2.0, 0.0, 0.0]
"#;
    std::fs::write(dir.join("s.toml"), scene).unwrap();
    let out = surfdem(&dir, &["run", "s.toml", "--out", "out", "--quiet"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    // The scene's dt_policy = "warn" gets its warning, then the run its one-line error.
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 2, "{stderr}");
    assert!(
        lines[0].starts_with("surfdem warning: s.toml: run.dt_s = 2e-5 s exceeds"),
        "{stderr}"
    );
    let e = lines[1];
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        e.contains("the run stopped") && e.contains("grains 0 and 1"),
        "{e}"
    );
    assert!(e.contains("run.overlap_limit = 0.05"), "{e}");
    let summary: serde_json::Value =
        serde_json::from_str(&read(&dir.join("out/summary.json"))).unwrap();
    assert_eq!(summary["status"], "failed");
    assert!(e.contains(summary["reason"].as_str().unwrap()));
    assert!(dir.join("out/checkpoint.bin").exists());
    assert!(!dir.join("out/flux.csv").exists());
    let flux = read(&dir.join("out/flux.csv.part"));
    assert!(
        flux.lines().count() > 1,
        "the rows before the trip are kept"
    );
    for value in flux.lines().skip(1).flat_map(|l| l.split(',')) {
        assert!(value.parse::<f64>().is_ok_and(f64::is_finite), "{value}");
    }
}

/// The same collision at the stability limit (30 steps a collision) stays far below the
/// limit and completes.
#[test]
fn the_same_collision_at_the_stability_limit_completes() {
    let dir = scratch("guard_ok");
    let scene = read(&std::path::Path::new(ROOT).join("tests/run_guards.rs"));
    let start = scene.find("[run]\nduration_s = 0.01").unwrap();
    let end = scene[start..].find("\"#;").unwrap();
    let text = scene[start..start + end].replace("dt_s = 2e-5\ndt_policy = \"warn\"\n", "");
    std::fs::write(dir.join("s.toml"), text).unwrap();
    let summary = ok(&dir, &["run", "s.toml", "--out", "out", "--quiet"]);
    assert_eq!(summary["status"], "completed");
    let max = summary["run"]["max_overlap_fraction"].as_f64().unwrap();
    // Closing at 4 m/s, m* = m/2 = 7e-7 kg, k1 = 1e4 N/m: the linear-spring estimate
    // a_max = v sqrt(m*/k1) = 3.3e-5 m, 3.3 % of d (the hysteretic loading branch is k1).
    assert!(max > 0.02 && max < 0.05, "{max}");
}
