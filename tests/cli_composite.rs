//! `surfdem composite` end to end: the JSON it prints equals the library values, and
//! bad input gives one line on stderr and a non-zero exit (spec/shape-composite.md).

use serde_json::Value;
mod cli_support;

fn json(args: &[&str]) -> Value {
    cli_support::json("composite", args)
}
use surfdem::constants::QUARTZ_DENSITY;
use surfdem::shape::composite::Composite;

/// serde_json's default float parser may be off by one ulp (no `float_roundtrip`
/// feature), so compare to 4 ulp rather than bit for bit.
fn close(v: &Value, expected: f64) {
    let got = v.as_f64().expect("a number");
    assert!(
        (got - expected).abs() <= 4.0 * f64::EPSILON * expected.abs(),
        "{got} vs {expected}"
    );
}

fn close_all(v: &Value, expected: &[f64]) {
    let got = v.as_array().expect("an array");
    assert_eq!(got.len(), expected.len());
    got.iter().zip(expected).for_each(|(g, e)| close(g, *e));
}

fn check_against_library(args: &[&str], r1: f64, ratio: f64, gamma2: f64, rho: f64) {
    let v = json(args);
    let p = Composite::new(r1, ratio, gamma2).unwrap();
    for (key, want) in [
        ("r1", r1),
        ("ratio", ratio),
        ("gamma2", gamma2),
        ("density", rho),
        ("r2", p.r2),
        ("gamma1", p.gamma1),
        ("volume", p.volume()),
        ("mass", p.mass(rho)),
        ("cm_offset", p.cm_offset()),
        ("axial_length", p.axial_length()),
        ("sphericity", p.sphericity()),
        ("projected_area_max", p.projected_area_max()),
        ("projected_area_min", p.projected_area_min()),
    ] {
        close(&v[key], want);
    }
    close_all(&v["inertia_cm"], &p.inertia_cm(rho));
    close_all(&v["inertia_origin"], &p.inertia_origin(rho));
    close_all(&v["sphere_centres_from_cm"], &p.sphere_centres_from_cm());
}

#[test]
fn composite_json_matches_library_with_quartz_default() {
    // Seed §5.5: R1 = 2.5 mm, R2:R1 = 0.5, γ2 = 5π/8 (the S = 0.8 grain).
    let gamma2 = 5.0 * std::f64::consts::PI / 8.0;
    let g = gamma2.to_string();
    check_against_library(
        &["--r1", "2.5e-3", "--ratio", "0.5", "--gamma2", &g],
        2.5e-3,
        0.5,
        gamma2,
        QUARTZ_DENSITY,
    );
}

#[test]
fn composite_json_matches_library_with_given_density() {
    let args = [
        "--r1",
        "1e-3",
        "--ratio",
        "1",
        "--gamma2",
        "3",
        "--density",
        "1000",
    ];
    check_against_library(&args, 1e-3, 1.0, 3.0, 1000.0);
}

fn assert_one_line_error(args: &[&str], flag: &str, range: &str) {
    let err = cli_support::error_line("composite", args);
    assert!(err.contains(flag) && err.contains(range), "{err}");
}

#[test]
fn bad_values_exit_nonzero_naming_flag_and_range() {
    assert_one_line_error(
        &["--r1", "1e-3", "--ratio", "1.5", "--gamma2", "1"],
        "--ratio",
        "(0, 1]",
    );
    assert_one_line_error(
        &["--r1", "1e-3", "--ratio", "0.5", "--gamma2", "-0.1"],
        "--gamma2",
        "[0, π]",
    );
    assert_one_line_error(
        &["--r1", "-1e-3", "--ratio", "0.5", "--gamma2", "1"],
        "--r1",
        "> 0",
    );
    assert_one_line_error(
        &[
            "--r1",
            "1e-3",
            "--ratio",
            "0.5",
            "--gamma2",
            "1",
            "--density",
            "0",
        ],
        "--density",
        "> 0",
    );
    assert_one_line_error(
        &["--r1", "NaN", "--ratio", "0.5", "--gamma2", "1"],
        "--r1",
        "> 0",
    );
}
