//! `surfdem repose-table` (spec/repose.md, "Tables"): the displacement rule, the tables of
//! a synthetic campaign worked out by hand, the committed campaign's rules table against
//! the values of VALIDATION.md, and the errors.

mod scene_support;
use scene_support::{error, scratch, surfdem};
use std::path::Path;
use surfdem::repose::table::{agreement, table, Table};
use surfdem::repose::{displacement_angle, Hold};

fn hold(angle_deg: f64, rotating_back: bool, mean_downslope_d: f64) -> Hold {
    Hold {
        angle_deg,
        rotating_back,
        mean_downslope_d,
        end_speed: 0.0,
        peak_ke: 0.0,
        max_overlap_fraction: 0.0,
    }
}

#[test]
fn displacement_rule_takes_the_first_tilt_up_hold_after_theta0_beyond_d_star() {
    // θ0 = 18° moves 5 d (the ramp's settling, ignored by the rule), then 0.4, 1.2, 3 d;
    // the back hold at 20° moves 10 d but is not on the way up.
    let holds = [
        hold(18.0, false, 5.0),
        hold(19.0, false, 0.4),
        hold(20.0, false, 1.2),
        hold(21.0, false, 3.0),
        hold(20.0, true, 10.0),
    ];
    assert_eq!(displacement_angle(&holds, 2.0), Some(21.0));
    assert_eq!(displacement_angle(&holds, 1.0), Some(20.0));
    assert_eq!(displacement_angle(&holds, 0.3), Some(19.0));
    assert_eq!(displacement_angle(&holds, 1.2), Some(21.0), "D > D*, not ≥");
    assert_eq!(displacement_angle(&holds, 4.0), None, "θ0 and back holds");
    assert_eq!(displacement_angle(&holds[..1], 0.0), None, "θ0 alone");
}

/// Seed 1's hold record (θ, rotating back, D in d, V in √(g d)): θ0 = 20°, Δθ = 1°,
/// t_h = 0.25 s. A slip at 21–23° is arrested at 24° (V = 5e-4), failure from 25° on; after
/// 29° it is rotated back and comes to rest at 26° (V < 1e-2), 25° (< 1e-3), 24° (< 1e-4).
const SEED_1: [(f64, bool, f64, f64); 15] = [
    (20.0, false, 3.0, 1e-5),
    (21.0, false, 0.7, 5e-2),
    (22.0, false, 1.5, 2e-2),
    (23.0, false, 0.2, 2e-2),
    (24.0, false, 0.01, 5e-4),
    (25.0, false, 2.5, 0.1),
    (26.0, false, 5.0, 0.1),
    (27.0, false, 5.0, 0.1),
    (28.0, false, 5.0, 0.1),
    (29.0, false, 5.0, 0.1),
    (28.0, true, 5.0, 0.5),
    (27.0, true, 1.0, 5e-2),
    (26.0, true, 0.1, 5e-3),
    (25.0, true, 0.01, 5e-4),
    (24.0, true, 1e-3, 5e-5),
];

/// Writes variant folder `dir` holding one run of `seed` with `holds` and the repose.csv
/// cells `run` (settle_s, bed_height_d, max_overlap_fraction, simulated_s, wall_s).
fn write_run(dir: &Path, seed: u32, holds: &[(f64, bool, f64, f64)], run: &str) {
    std::fs::create_dir_all(dir).unwrap();
    let mut text = String::from("shape,ratio,gamma2_rad,seed,angle_deg,rotating_back,mean_downslope_d,end_speed_sqrt_gd,peak_ke_mgd,max_overlap_fraction\n");
    for (angle, back, d, v) in holds {
        text += &format!("sphere,1,0,{seed},{angle:.4},{back},{d:e},{v:e},1e-3,1e-2\n");
    }
    std::fs::write(dir.join("holds.csv"), text).unwrap();
    let header = "shape,ratio,gamma2_rad,sphericity,seed,settle_s,bed_height_d,max_overlap_fraction,simulated_s,wall_s";
    let row = format!("sphere,1,0,1.000000,{seed},{run}");
    std::fs::write(dir.join("repose.csv"), format!("{header}\n{row}\n")).unwrap();
}

/// Campaign root with variants `a` (seed 1: [`SEED_1`]) and `b` (seed 2: seed 1's tilt-up
/// holds 2° steeper, not rotated back); only `a` has the scene, as when pooling "a+b".
fn synthetic_campaign(name: &str) -> std::path::PathBuf {
    let root = scratch(name);
    write_run(&root.join("a"), 1, &SEED_1, "0.3,3.5,1.2e-2,4.55,45.5");
    let seed_2: Vec<_> = SEED_1[..10]
        .iter()
        .map(|&(a, back, d, v)| (a + 2.0, back, d, v))
        .collect();
    write_run(&root.join("b"), 2, &seed_2, "0.25,3.6,,3.25,29");
    let scene = "# read line by line: key = value up to a #\nk1_n_m = 1e4   # soft\nsteps_per_collision = 15\n\n[tilt]\nstart_deg = 20.0\nstep_deg = 1.0\nhold_s = 0.25\nramp_s = 0.5\n\n[failure]\nsustain_s = 1.0\n";
    std::fs::write(root.join("a/scene.toml"), scene).unwrap();
    root
}

#[test]
fn tables_of_a_synthetic_campaign_match_the_rules_worked_by_hand() {
    let root = synthetic_campaign("repose_table_synthetic");
    let names = ["a+b".to_string(), "not-run".to_string()];
    let rows = |t| table(&root, t, &names).unwrap();
    // T* = 1 s of 0.25 s holds: the failing hold and m = 4 more. Seed 1 at v* = 1e-2: the
    // windows from 21° to 24° hold 24° (V = 5e-4); 25°–29° all move: 25°. At 1e-3 also 25°;
    // at 1e-4 the window 21°–25° moves: 21°. T* = 0.5 s (m = 2): 21°–23°: 21°. D* (after
    // the θ0 hold's 3 d): > 2 d first at 25°, > 1 d at 22°, > 0.5 d at 21°. Seed 2 is 2°
    // higher throughout, so each mean is seed 1's + 1° and each sd √2 = 1.4°; "not-run"
    // has no repose.csv and gives no row.
    let rules = "| a+b | sphere | 1.000 | 2 | 26.0 ± 1.4 | 26.0 ± 1.4 | 22.0 ± 1.4 | 22.0 ± 1.4 | 26.0 ± 1.4 | 23.0 ± 1.4 | 22.0 ± 1.4 | 2/2 | 25, 27 |\n";
    assert!(rows(Table::Rules).ends_with(&format!("---|\n{rules}")));
    // Stops of seed 1: 26°, 25°, 24°; seed 2 was not rotated back.
    let stops = "| a+b | sphere | 2 | 26.0 ± 1.4 | 26.0 (1 none) | 25.0 (1 none) | 24.0 (1 none) | 25 → 26, 27 → — |\n";
    assert!(rows(Table::Stops).ends_with(&format!("---|\n{stops}")));
    // Without rotate-back: seed 1 0.3 + 0.5 + 10 × 0.25 = 3.3 s of its 4.55 s, so
    // 45.5 × 3.3 / 4.55 = 33 s of wall time; seed 2 3.25 s, 29 s (no back holds). Means:
    // bed 3.55 d, wall 37.25 s, simulated 3.9 s and 3.275 s, wall 31 s; the overlap only
    // seed 1 recorded. Rate 1° / 0.25 s = 4°/s.
    let cost = "| a+b | 1e4 | 15 | 20°, 1°, 0.25 s | 4 | sphere | 2 | 26.0 ± 1.4 | 25, 27 | 3.550 | 0.012 (1 of 2 runs) | 37 | 3.9 | 3.3 | 31 |\n";
    assert!(rows(Table::Cost).ends_with(&format!("---|\n{cost}")));
    // Against the reported 25° and 27°: 1e-3 the same, 1e-4 and T* = 0.5 s 4° lower, and
    // D* = 0.5 d 4° below D* = 2 d.
    let same = agreement(&root, &names).unwrap();
    for row in [
        "| v* = 1e-3 | 2 | 2 | 0.00 | 0 |",
        "| v* = 1e-4 | 2 | 0 | 4.00 | 4 |",
        "| T* = 0.5 s | 2 | 0 | 4.00 | 4 |",
        "| D* = 0.5 d vs 2 d | 2 | 0 | 4.00 | 4 |",
    ] {
        assert!(same.lines().any(|l| l == row), "{row} in\n{same}");
    }
}

#[test]
fn cli_rules_table_of_the_committed_campaign_matches_validation_md() {
    // campaign/out/v2-sph-k1e4 (4 sphere runs, committed). The expected row is the one in
    // VALIDATION.md's rules table, made by campaign/table.py (since removed), an independent Python
    // implementation of the rules that this command replaced: a cross-implementation check.
    let out = surfdem(
        Path::new(env!("CARGO_MANIFEST_DIR")),
        &["repose-table", "--rules", "v2-sph-k1e4"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let row = "| v2-sph-k1e4 | sphere | 1.000 | 4 | 24.5 ± 1.9 | 24.5 ± 1.9 | 24.2 ± 2.2 | 24.5 ± 1.9 | 25.0 ± 1.8 | 24.8 ± 1.7 | 23.5 ± 2.5 | 4/4 | 23, 27, 23, 25 |";
    assert_eq!(text.lines().count(), 3, "{text}");
    assert_eq!(text.lines().last(), Some(row), "{text}");
}

#[test]
fn cli_names_a_missing_root_and_a_malformed_holds_file() {
    let root = synthetic_campaign("repose_table_errors");
    let err = error(&root, &["repose-table", "--root", "absent", "a"]);
    assert_eq!(err, "surfdem: absent: no such folder");
    let holds = root.join("a/holds.csv");
    let text = std::fs::read_to_string(&holds).unwrap();
    std::fs::write(&holds, text.replacen("21.0000", "21.0x", 1)).unwrap();
    for mode in ["--rules", "--agreement"] {
        let err = error(&root, &["repose-table", "--root", ".", mode, "a"]);
        assert!(err.starts_with("surfdem: ./a/holds.csv: "), "{err}");
        assert!(err.contains("line: 3"), "{err}");
    }
}
