//! `surfdem bench` end to end (spec/cli.md): the JSON carries the protocol's fields with
//! consistent values on a tiny bed and on scenes, and bad input gives one line on stderr
//! and exit status 2. Nothing here is timed and no speed is asserted.

mod cli_support;
mod scene_support;

use cli_support::{error_line, json, num};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// A 4 mm × 4 mm periodic box holding 2 layers of 4 × 4 spheres of 1 mm on a 1.05 mm
/// lattice, the bottom layer on the plane: 32 grains in the benchmark bed format.
fn tiny_bed(dir: &Path) -> PathBuf {
    let mut text = String::from(
        "# a tiny test bed\n# box (m): x 0 0.004, y 0 0.004, periodic in x and y\nid,x,y,z,diameter\n",
    );
    let mut id = 0;
    for k in 0..2 {
        for j in 0..4 {
            for i in 0..4 {
                id += 1;
                let (x, y, z) = (
                    0.0005 + 0.00105 * i as f64,
                    0.0005 + 0.00105 * j as f64,
                    0.0005 + 0.00105 * k as f64,
                );
                text += &format!("{id},{x},{y},{z},0.001\n");
            }
        }
    }
    let path = dir.join("tiny-bed.csv");
    std::fs::write(&path, text).unwrap();
    path
}

/// A bed file with `text` as its only content.
fn bed_with(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// The fields every bench prints, checked for consistency with each other.
fn check_fields(v: &Value, grains: u64, steps: u64, warmup: u64, source: &str) {
    assert!(v["engine"] == "fast" || v["engine"] == "reference", "{v}");
    assert_eq!(v["grains"].as_u64(), Some(grains), "{v}");
    assert_eq!(v["steps"].as_u64(), Some(steps), "{v}");
    assert_eq!(v["warmup_steps"].as_u64(), Some(warmup), "{v}");
    assert_eq!(v["source"], source);
    let wall = num(v, "wall_s");
    assert!(wall > 0.0, "{v}");
    // The printed rate is grains × steps / wall_s of the printed wall_s, to within
    // serde_json's parse (which may be off by an ulp).
    let rate = num(v, "particle_steps_per_s");
    let expected = grains as f64 * steps as f64 / wall;
    assert!(
        (rate - expected).abs() <= 1e-12 * expected,
        "{rate} vs {expected}"
    );
    let per_step = num(v, "seconds_per_step");
    assert!(
        (per_step - wall / steps as f64).abs() <= 1e-12 * per_step,
        "{v}"
    );
    let heap = num(v, "heap_bytes");
    let per_grain = num(v, "bytes_per_grain");
    assert!(per_grain > 0.0, "{v}");
    assert!(
        (per_grain - heap / grains as f64).abs() <= 1e-12 * per_grain,
        "{v}"
    );
    // At least a body's position, velocity, spin and angular momentum (4 × 24 bytes).
    assert!(per_grain >= 96.0, "{v}");
}

#[test]
fn bed_prints_the_protocol_fields() {
    let dir = scene_support::scratch("cli_bench_bed");
    let bed = tiny_bed(&dir);
    let b = bed.display().to_string();
    let v = json("bench", &["--bed", &b, "--steps", "30", "--warmup", "5"]);
    check_fields(&v, 32, 30, 5, &b);
    assert_eq!(v["kind"], "bed");
    assert_eq!(v["fixed_grains"].as_u64(), Some(0));
    assert_eq!(num(&v, "dt_s"), 2e-7);
    assert!(v["settle"].is_null());
    // The fast engine is the default; --engine reference may be given; no warm-up is
    // allowed.
    assert_eq!(v["engine"], "fast");
    let v = json(
        "bench",
        &[
            "--bed",
            &b,
            "--steps",
            "3",
            "--warmup",
            "0",
            "--engine",
            "reference",
        ],
    );
    check_fields(&v, 32, 3, 0, &b);
    assert_eq!(v["engine"], "reference");
}

#[test]
fn scene_times_the_model_step() {
    let quickstart = format!("{}/scenes/quickstart.toml", scene_support::ROOT);
    let v = json("bench", &[&quickstart, "--steps", "10", "--warmup", "2"]);
    check_fields(&v, 200, 10, 2, &quickstart);
    assert_eq!(v["kind"], "scene");
    assert!(v["settle"].is_null());
}

#[test]
fn scene_with_a_settle_phase_settles_first() {
    let dir = scene_support::scratch("cli_bench_settle");
    let text = scene_support::coupled_scene(6, 0.001, 0.0, 0.0)
        + "\n[bed.settle]\nrms_speed_m_s = 1e-9\nmax_time_s = 2e-5\ncheck_interval_s = 1e-5\n";
    let scene = dir.join("settle.toml");
    std::fs::write(&scene, text).unwrap();
    let s = scene.display().to_string();
    let v = json("bench", &[&s, "--steps", "5", "--warmup", "1"]);
    check_fields(&v, 6, 5, 1, &s);
    let settle = &v["settle"];
    assert!(num(settle, "time_s") >= 2e-5, "{v}");
    assert_eq!(settle["converged"], false);
    assert!(num(settle, "wall_s") > 0.0, "{v}");
}

#[test]
fn bad_input_is_one_line_and_status_2() {
    let dir = scene_support::scratch("cli_bench_errors");
    let good = tiny_bed(&dir).display().to_string();
    let missing = dir.join("missing.csv").display().to_string();
    let e = error_line("bench", &["--bed", &missing]);
    assert!(
        e.contains("missing.csv") && e.contains("cannot read"),
        "{e}"
    );

    let head = "# box (m): x 0 0.004, y 0 0.004\nid,x,y,z,diameter\n";
    let cases = [
        (
            "short.csv",
            format!("{head}1,0.001,0.001,0.0005\n"),
            "line 3",
        ),
        (
            "nan.csv",
            format!("{head}1,0.001,abc,0.0005,0.001\n"),
            "y = \"abc\"",
        ),
        (
            "negative.csv",
            format!("{head}1,0.001,0.001,0.0005,-0.001\n"),
            "allowed > 0",
        ),
        (
            "nobox.csv",
            "id,x,y,z,diameter\n1,0.001,0.001,0.0005,0.001\n".to_string(),
            "# box (m)",
        ),
        (
            "badbox.csv",
            "# box (m): x 0 -1, y 0 0.004\n".to_string(),
            "LX, LY > 0",
        ),
        ("empty.csv", head.to_string(), "no spheres"),
    ];
    for (name, text, expect) in cases {
        let path = bed_with(&dir, name, &text);
        let e = error_line("bench", &["--bed", &path]);
        assert!(e.contains(name) && e.contains(expect), "{name}: {e}");
    }

    let e = error_line("bench", &["--bed", &good, "--steps", "0"]);
    assert!(e.contains("--steps") && e.contains(">= 1"), "{e}");
    let e = error_line("bench", &["--bed", &good, "--engine", "turbo"]);
    assert!(
        e.contains("--engine") && e.contains("allowed reference, fast"),
        "{e}"
    );
    let e = error_line("bench", &[]);
    assert!(e.contains("--bed"), "{e}");
    let quickstart = format!("{}/scenes/quickstart.toml", scene_support::ROOT);
    let e = error_line("bench", &[&quickstart, "--bed", &good]);
    assert!(e.contains("one of them"), "{e}");
    let fluid_only = format!("{}/scenes/stokes-layer.toml", scene_support::ROOT);
    let e = error_line("bench", &[&fluid_only]);
    assert!(
        e.contains("stokes-layer.toml") && e.contains("no mobile grains"),
        "{e}"
    );
    let e = error_line("bench", &[&missing.replace(".csv", ".toml")]);
    assert!(e.contains("missing.toml"), "{e}");
}
