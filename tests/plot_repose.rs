//! `surfdem plot` on a repose folder draws seed Fig. 5.4: one dot per run.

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
    std::fs::write(dir.join("repose.csv"), csv).unwrap();
    let v = ok(&dir, &["plot", "."]);
    assert_eq!(
        v["written"].as_array().unwrap().len(),
        1,
        "only repose.svg: no flux.csv here"
    );
    let svg = std::fs::read_to_string(dir.join("repose.svg")).unwrap();
    assert_eq!(svg.matches("<circle").count(), runs.len());
    assert!(svg.contains("sphericity") && svg.contains("critical angle"));
}
