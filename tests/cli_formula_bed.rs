//! `surfdem formula` bed laws, run through the binary.

use serde_json::Value;
mod cli_support;
use cli_support::{num, words};

/// JSON of `surfdem formula <line>`, which must succeed.
fn json(line: &str) -> Value {
    cli_support::json("formula", &words(line))
}

/// The one error line of `surfdem formula <line>`, which must fail.
fn error_line(line: &str) -> String {
    cli_support::error_line("formula", &words(line))
}

#[test]
fn critical_shields_issue_example_eq_4_12() {
    let v = json("critical-shields --alpha-deg 10 --beta-deg 0 --repose-deg 26");
    // Eq 4.12 evaluated here independently of the library.
    let (a, phi) = (10f64.to_radians(), 26f64.to_radians());
    let expected = a.cos() * (1.0 - (a.tan() / phi.tan()).powi(2)).sqrt();
    // JSON prints f64 round-trip exactly; the library evaluates the same closed form: rounding.
    assert!((num(&v, "ratio") - expected).abs() <= 1e-14);
    assert!((num(&v, "theta_c") - 0.05 * expected).abs() <= 1e-14);
    assert!((num(&v, "velocity_ratio") - expected.sqrt()).abs() <= 1e-14);
}

#[test]
fn critical_shields_rejects_alpha_beyond_repose_in_one_line() {
    let err = error_line("critical-shields --alpha-deg 30 --repose-deg 26");
    assert!(
        err.contains("--alpha-deg") && err.contains("(-26, 26)"),
        "{err}"
    );
    let err = error_line("critical-shields --beta-deg 26 --repose-deg 26");
    assert!(err.contains("--beta-deg"), "{err}");
    let err = error_line("critical-shields --repose-deg 0");
    assert!(err.contains("--repose-deg"), "{err}");
}

#[test]
fn bed_gravity_eq_4_5() {
    let v = json("bed-gravity --alpha-deg 10 --beta-deg 5");
    let (sa, ca) = 10f64.to_radians().sin_cos();
    let (sb, cb) = 5f64.to_radians().sin_cos();
    let sim: Vec<f64> = v["sim_frame"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let expected = [-9.81 * sb, -9.81 * sa * cb, -9.81 * ca * cb];
    for k in 0..3 {
        // Same products, another order: rounding only.
        assert!((sim[k] - expected[k]).abs() <= 1e-14, "{sim:?}");
    }
    let err = error_line("bed-gravity --alpha-deg 90");
    assert!(err.contains("--alpha-deg"), "{err}");
}

#[test]
fn settling_velocity_issue_example_in_seawater() {
    let v = json("settling-velocity --diameter 0.0011");
    let (w, re, cd) = (num(&v, "w"), num(&v, "re"), num(&v, "cd"));
    println!("seawater 1.1 mm quartz: w = {w:.5} m/s, Re = {re:.2}, C_d = {cd:.4}");
    // Consistency of the three outputs with the seawater defaults (ν = μ/ρ) and eq 3.13.
    let nu = 1.0766e-3 / 1024.76;
    assert!((re - w * 0.0011 / nu).abs() <= 1e-10 * re);
    assert!((cd - (24.0 / re + 4.0 / re.sqrt() + 0.4)).abs() <= 1e-13);
    // Force balance: C_d w² = (4/3)(s − 1) g D, to the solver's precision (1e-10 relative).
    let rhs = 4.0 / 3.0 * (2650.0 / 1024.76 - 1.0) * 9.81 * 0.0011;
    assert!((cd * w * w - rhs).abs() <= 1e-10 * rhs);
    let err = error_line("settling-velocity --diameter 0.001 --density 1000");
    assert!(err.contains("--density"), "{err}");
    let err = error_line("settling-velocity");
    assert!(err.contains("--diameter"), "{err}");
}

#[test]
fn shields_drag_seed_example_eq_4_3() {
    let v = json("shields-drag --gravity 9.8");
    // Defaults are the seed's: u_c = 0.8, D = 1.1 mm, θc = 0.05, s = 2.65.
    let expected = 0.05 * 1.65 * 9.8 * 0.0011 / 0.64;
    assert!((num(&v, "friction_factor") - expected).abs() <= 1e-16);
}

#[test]
fn reference_laws_and_transverse_flux() {
    assert_eq!(num(&json("wilson --theta 1"), "phi"), 12.0);
    assert_eq!(num(&json("mpm --theta 0.04"), "phi"), 0.0);
    let r = json("ribberink --theta 1.05 --theta-c 0.05");
    // Excess 1 → Φ = 11; mass flux = ρs Φ √((s − 1) g D³) for the default seawater and 1.1 mm.
    assert!((num(&r, "phi") - 11.0).abs() <= 1e-13);
    let unit = ((2650.0 / 1024.76 - 1.0) * 9.81 * 0.0011f64.powi(3)).sqrt();
    assert!((num(&r, "mass_flux") - 2650.0 * num(&r, "phi") * unit).abs() <= 1e-12);
    let wp = json("wong-parker --theta 1.0495");
    assert!((num(&wp, "phi") - 3.97).abs() <= 1e-13);
    let t = json("transverse-flux --alpha-deg 10 --total-flux 2");
    assert!((num(&t, "transverse_flux") - 0.5 * 10f64.to_radians() * 2.0).abs() <= 1e-15);
}

#[test]
fn half_sine_transport_under_wilson_is_the_sine_cubed_closed_form() {
    // Wilson: Φ ∝ |u|³ and ∫₀^{T/2} sin³ = (T/2π)(4/3), so Q = ρs √((s−1)gD³) 12 θ′^1.5 (2T/3π)
    // with θ′ = f_w U²/(2(s−1)gD) and the reported f_w (the library's Simpson sum: 1e-10).
    let v = json("half-sine-transport --law wilson --u-max 1.1 --period 5");
    let s1 = 2650.0 / 1024.76 - 1.0;
    let theta = 0.5 * num(&v, "friction_factor") * 1.21 / (s1 * 9.81 * 0.0011);
    assert!((num(&v, "peak_shields") / theta - 1.0).abs() < 1e-14);
    let unit = 2650.0 * (s1 * 9.81 * 0.0011f64.powi(3)).sqrt();
    let expected = unit * 12.0 * theta.powf(1.5) * 2.0 * 5.0 / (3.0 * std::f64::consts::PI);
    assert!((num(&v, "transport_kg_m") / expected - 1.0).abs() < 1e-10);
    // Ribberink's threshold moves less than Wilson's larger coefficient at the same θ′ < 1.
    let r = json("half-sine-transport --u-max 1.1");
    assert!(num(&r, "transport_kg_m") < num(&v, "transport_kg_m"));
    let err = error_line("half-sine-transport --u-max 1.1 --law mpm");
    assert!(
        err.contains("--law") && err.contains("ribberink, wilson"),
        "{err}"
    );
}

#[test]
fn granular_numbers() {
    let s = json(
        "soulsby-critical-shields --diameter 0.0011 --fluid-density 998.2 --viscosity 1.0022e-3",
    );
    // Fresh water (ν = 1.0022e-3 / 998.2 ≈ 1.004e-6): the notes' 0.0322 ± half a last digit.
    assert!((num(&s, "theta_cr") - 0.0322).abs() <= 5e-5);
    let b = json("bagnold-number --concentration 0.08125 --shear-rate 100 --viscosity 1e-3");
    // N = N0/8 → λ = 1: B = 2650 · (1.1e-3)² · 100 / 1e-3 = 320.65 (eq 3.4 by hand).
    assert!((num(&b, "bagnold") - 320.65).abs() <= 1e-9);
    assert_eq!(b["collisional"], Value::Bool(false));
    let c = json("sheet-flow-criterion --concentration 0.5 --shear-rate 1000 --velocity 1");
    // Θ at 1 m/s and 1.1 mm is far below 240 (eq 3.6): not sheet flow, whatever B is.
    assert_eq!(c["sheet_flow"], Value::Bool(false));
    assert_eq!(c["both"], Value::Bool(false));
    let err = error_line("bagnold-number --concentration 0.7 --shear-rate 1");
    assert!(err.contains("--concentration"), "{err}");
}

#[test]
fn list_names_every_bed_law() {
    let list = json("--list");
    let names: Vec<&str> = list
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["name"].as_str().unwrap())
        .collect();
    for name in [
        "critical-shields",
        "bed-gravity",
        "settling-velocity",
        "shields-drag",
        "soulsby-critical-shields",
        "bagnold-number",
        "sheet-flow-criterion",
        "transverse-flux",
        "wilson",
        "mpm",
        "wong-parker",
        "ribberink",
        "half-sine-transport",
    ] {
        assert!(names.contains(&name), "{name} missing from {names:?}");
    }
}
