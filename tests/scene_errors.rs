//! Every bad-input class of a scene gives one clear line naming the file, the line and
//! column where known, the field and the allowed range (snapshot `golden/scene_errors.snap`),
//! and writes no output.

mod scene_support;
use scene_support::*;

fn golden() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/golden"));
    s.set_prepend_module_to_snapshot(false);
    s
}

/// (label, scene text transform, extra files) → the error line of `surfdem check`.
#[test]
fn bad_scenes_give_one_clear_line_each() {
    let dir = scratch("scene_errors");
    let base = coupled_scene(20, 0.001, 0.0, 0.0);
    let series = base.replace(
        "[forcing.eq_2_1]\nperiod_s = 6.0\nphi_deg = 0\nu_max_m_s = 1.0",
        "[forcing.time_series]\npath = \"u.csv\"",
    );
    assert_ne!(series, base, "the forcing block to replace exists");
    let explicit = "\n[[grains]]\ndiameter_m = 0.001\nposition_m = [0.001, 0.001, 0.02]\n\n[[grains]]\ndiameter_m = 0.001\nposition_m = [0.0015, 0.001, 0.02]\n";
    let cases: Vec<(&str, String, Option<&str>)> = vec![
        (
            "unknown key",
            base.replace("seed = 7", "seed = 7\nsede = 8"),
            None,
        ),
        (
            "wrong type",
            base.replace("lx_m = 0.006", "lx_m = \"6 mm\""),
            None,
        ),
        (
            "unknown engine",
            base.replace("seed = 7", "seed = 7\nengine = \"turbo\""),
            None,
        ),
        (
            "no threads",
            base.replace("seed = 7", "seed = 7\nthreads = 0"),
            None,
        ),
        (
            "zero size",
            base.replace("lx_m = 0.006", "lx_m = 0.0"),
            None,
        ),
        (
            "negative stiffness",
            base.replace("k1_n_m = 1e4", "k1_n_m = -1e4"),
            None,
        ),
        (
            "restitution above 1",
            base.replace("k1_n_m = 1e4", "k1_n_m = 1e4\nrestitution = 1.5"),
            None,
        ),
        (
            "dt over the stability limit",
            base.replace("seed = 7", "seed = 7\ndt_s = 1e-4"),
            None,
        ),
        (
            "drag without fluid",
            base.replace("fluid = true", "fluid = false"),
            None,
        ),
        ("overlapping explicit grains", base.clone() + explicit, None),
        ("csv forcing missing", series.clone(), None),
        ("csv forcing empty", series.clone(), Some("time_s,u_m_s\n")),
        (
            "csv forcing non-monotone",
            series.clone(),
            Some("time_s,u_m_s\n0,0\n1,0.5\n0.5,1\n"),
        ),
        (
            "csv forcing too short for the run",
            series.clone(),
            Some("time_s,u_m_s\n0,0\n0.0005,0.5\n"),
        ),
        (
            "unknown forcing kind",
            base.replace("[forcing.eq_2_1]", "[forcing.eq_2_2]"),
            None,
        ),
        (
            "too few slabs",
            base.replace("slabs = 20", "slabs = 1"),
            None,
        ),
        (
            "box narrower than two neighbour cells",
            base.replace("ly_m = 0.005", "ly_m = 0.003"),
            None,
        ),
        (
            "area weight with another drag area",
            base.replace(
                "slabs = 20",
                "slabs = 20\ncomposite_drag_area = \"projected\"\narea_weight = 0.3",
            ),
            None,
        ),
        (
            "drag torque without drag",
            base.replace("slabs = 20", "slabs = 20\ncomposite_drag_torque = true")
                .replace("drag = true", "drag = false"),
            None,
        ),
        (
            "drag torque without rotation",
            base.replace("slabs = 20", "slabs = 20\ncomposite_drag_torque = true")
                .replace("rotation = true", "rotation = false"),
            None,
        ),
        (
            "unknown drag area",
            base.replace(
                "slabs = 20",
                "slabs = 20\ncomposite_drag_area = \"average\"",
            ),
            None,
        ),
        (
            "composite bed shape out of range",
            base.replace(
                "lattice_gap = 0.05",
                "lattice_gap = 0.05\ncomposite = { ratio = 2.0, gamma2_rad = 1.96 }",
            ),
            None,
        ),
        (
            "free-stream top under a steady pressure gradient",
            base.replace("top = \"stress_free\"", "top = \"free_stream\"")
                .replace(
                    "[forcing.eq_2_1]\nperiod_s = 6.0\nphi_deg = 0\nu_max_m_s = 1.0",
                    "[forcing.steady_pressure_gradient]\na_x_m_s2 = 0.1",
                ),
            None,
        ),
    ];
    let mut lines = Vec::new();
    for (label, text, csv) in cases {
        std::fs::write(dir.join("bad.toml"), text).unwrap();
        let _ = std::fs::remove_file(dir.join("u.csv"));
        if let Some(c) = csv {
            std::fs::write(dir.join("u.csv"), c).unwrap();
        }
        lines.push(format!("{label}: {}", error(&dir, &["check", "bad.toml"])));
        assert!(!dir.join("out").exists());
        lines.push(format!(
            "  run: {}",
            error(&dir, &["run", "bad.toml", "--out", "out"])
        ));
        let _ = std::fs::remove_dir_all(dir.join("out"));
    }
    std::fs::write(dir.join("good.toml"), &base).unwrap();
    std::fs::create_dir_all(dir.join("full")).unwrap();
    std::fs::write(dir.join("full/summary.json"), "{}").unwrap();
    lines.push(format!(
        "results folder: {}",
        error(&dir, &["run", "good.toml", "--out", "full"])
    ));
    assert_eq!(
        std::fs::read_to_string(dir.join("full/summary.json")).unwrap(),
        "{}",
        "no data lost"
    );
    lines.push(format!(
        "missing scene: {}",
        error(&dir, &["check", "nope.toml"])
    ));
    lines.push(format!(
        "resume without checkpoint: {}",
        error(&dir, &["run", "--resume", "full"])
    ));
    golden().bind(|| insta::assert_snapshot!("scene_errors", lines.join("\n")));
}

/// Every bundled scene parses, validates, and survives a TOML round trip unchanged.
#[test]
fn bundled_scenes_round_trip_and_check() {
    let root = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes"));
    let mut n = 0;
    for entry in std::fs::read_dir(root).unwrap() {
        let path = entry.unwrap().path();
        // repose-*.toml are `surfdem repose` scenes, another format (tests/repose.rs).
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if path.extension().is_none_or(|e| e != "toml") || name.starts_with("repose-") {
            continue;
        }
        let loaded = surfdem::scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let text = toml::to_string(&loaded.file).unwrap();
        let again = surfdem::scene::load::parse(&path, text).unwrap();
        assert_eq!(loaded.file, again.file, "{}", path.display());
        surfdem::scene::Scene::new(loaded).unwrap_or_else(|e| panic!("{e}"));
        n += 1;
    }
    assert!(n >= 8, "bundled scenes found: {n}");
}
