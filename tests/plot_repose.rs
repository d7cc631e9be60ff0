//! `surfdem plot` on a repose folder draws seed Fig. 5.4: one dot per run, the mean ± sd
//! per shape and the seed's quoted values.
#![cfg(feature = "charts")]

mod plot_support;
mod scene_support;
use plot_support::{attr, check_png, elements, polylines_with, texts};
use scene_support::{ok, scratch};

#[test]
fn repose_folder_plots_one_dot_per_run_against_sphericity() {
    let dir = scratch("plot_repose");
    let mut csv = String::from("shape,ratio,gamma2_rad,sphericity,seed,critical_angle_deg\n");
    let runs = [
        (1.0, 25.0),
        (1.0, 24.0),
        (0.798, 33.0),
        (0.798, 34.5),
        (0.6934, 37.0),
    ];
    for (k, (s, a)) in runs.iter().enumerate() {
        csv += &format!("composite,0.5,1.0,{s},{k},{a}\n");
    }
    // A bed that held to max_deg has no critical angle: left out, not an error.
    csv += "composite,0.5,1.0,0.6934,9,\n";
    std::fs::write(dir.join("repose.csv"), csv).unwrap();
    let v = ok(&dir, &["plot", "."]);
    assert_eq!(
        v["written"].as_array().unwrap().len(),
        2,
        "only repose.svg and its PNG: no flux.csv here"
    );
    let svg = std::fs::read_to_string(dir.join("repose.svg")).unwrap();
    // One hollow dot per run with an angle, and one in the legend.
    let circles = elements(&svg, "circle");
    let hollow = circles
        .iter()
        .filter(|c| attr(c, "fill") == Some("none"))
        .count();
    assert_eq!(hollow, runs.len() + 1);
    // A filled mean per shape (and the legend's); a ± sd bar where a shape has two runs.
    assert_eq!(circles.len() - hollow, 3 + 1);
    assert_eq!(polylines_with(&svg, "#D55E00", 6).len(), 2);
    let t = texts(&svg);
    for want in [
        "Wadell sphericity S",
        "critical angle (°)",
        "mean ± sd",
        "seed §5.5 (26° spheres, 32.9° at S = 0.8)",
    ] {
        assert!(t.iter().any(|s| s == want), "no {want:?} in {t:?}");
    }
    check_png(
        &dir.join("repose.svg"),
        "Critical angle of repose against sphericity (seed Fig. 5.4)",
        2,
    );
}

/// `surfdem plot OUT --pool A B` on repose folders (the one Fig. 5.4 of several shapes'
/// folders, which `campaign/pool.py` used to pool) draws what one folder holding A's runs
/// then B's draws, byte for byte; a pool folder without repose.csv among repose folders is
/// refused, naming it.
#[test]
fn repose_folders_pool_into_one_figure() {
    let dir = scratch("plot_repose_pool");
    let header = "shape,ratio,gamma2_rad,sphericity,seed,critical_angle_deg\n";
    let a = "sphere,1,0,1,1,25\nsphere,1,0,1,2,24\n";
    let b = "composite,0.5,1.9634954084936207,0.798,1,33\ncomposite,0.5,1.9634954084936207,0.798,2,34.5\n";
    for (name, rows) in [("a", a), ("b", b), ("one", &format!("{a}{b}")[..])] {
        std::fs::create_dir_all(dir.join(name)).unwrap();
        std::fs::write(dir.join(name).join("repose.csv"), format!("{header}{rows}")).unwrap();
    }
    ok(&dir, &["plot", "one"]);
    ok(&dir, &["plot", "pooled", "--pool", "a", "b"]);
    for file in ["repose.svg", "repose.png"] {
        let read = |d: &str| std::fs::read(dir.join(d).join(file)).unwrap();
        assert!(read("pooled") == read("one"), "{file} differs");
    }
    std::fs::create_dir_all(dir.join("empty")).unwrap();
    let out = scene_support::surfdem(&dir, &["plot", "pooled", "--pool", "a", "empty"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("empty/repose.csv"), "{err}");
}
