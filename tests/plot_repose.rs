//! `surfdem plot` on a repose folder draws seed Fig. 5.4: one dot per run, the mean ± sd
//! per shape and the seed's quoted values.

mod scene_support;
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
        1,
        "only repose.svg: no flux.csv here"
    );
    let svg = std::fs::read_to_string(dir.join("repose.svg")).unwrap();
    // One dot per run with an angle, and one in the legend.
    assert_eq!(svg.matches("<circle").count(), runs.len() + 1);
    assert!(svg.contains("sphericity") && svg.contains("critical angle"));
    assert!(svg.contains("mean ± sd") && svg.contains("32.9° at S = 0.8"));
}
