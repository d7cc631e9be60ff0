//! Critical Shields parameter: eq 4.3, eqs 4.10–4.13 (seed §4.4.5.1) and Soulsby (1997).

use approx::{abs_diff_eq, assert_abs_diff_eq, assert_relative_eq, relative_eq};
use proptest::prelude::*;
use surfdem::theory::bed_frame::Slope;
use surfdem::theory::shields::{
    along_flow_slope_ratio, critical_shields_ratio, critical_velocity_ratio,
    dimensionless_grain_size, eq_4_10_residual, max_along_flow_angle, soulsby_critical_shields,
    transverse_slope_ratio, Grain,
};

/// The seed's repose angle for its simulations, Φ ≈ 26° (§4.4.5.1).
fn repose() -> f64 {
    26f64.to_radians()
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 512,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

// Exact values of eqs 4.12 and 4.13 at Φ = 26°, evaluated independently with mpmath at 40
// significant digits (`cos(a)*sqrt(1 - tan(a)**2/tan(P)**2)` and `cos(b)*(1 - tan(b)/tan(P))`
// with a = b = radians(±10), P = radians(26)) and confirmed with sympy's `N(..., 20)` of the same
// closed forms. The f64 evaluations use about ten correctly rounded or ≤ 1-ulp libm operations
// (to_radians, cos, tan, sqrt, ×, ÷, −), so their relative error is a few 1e-16; 1e-14 relative
// (≈ 45 ulp) leaves an order of magnitude of headroom for another libm and is still ten digits
// tighter than any physics question. Percent changes are 100(√r − 1), whose absolute error is
// 100 × (that of √r) ≲ 1e-13 points; they are asserted to 1e-12 points.
const EQ_4_12_RATIO_ALPHA_10: f64 = 0.918_198_161_108_161_9;
const EQ_4_12_VELOCITY_DROP_PERCENT_ALPHA_10: f64 = 4.177_342_913_684_454;
const EQ_4_13_RATIO_BETA_PLUS_10: f64 = 0.628_776_227_258_456_6;
const EQ_4_13_CHANGE_PERCENT_BETA_PLUS_10: f64 = -20.704_588_577_997_994;
const EQ_4_13_RATIO_BETA_MINUS_10: f64 = 1.340_839_278_765_959_5;
const EQ_4_13_CHANGE_PERCENT_BETA_MINUS_10: f64 = 15.794_614_674_688_542;

#[test]
fn eq_4_12_alpha_10_gives_0_918198() {
    let ratio = transverse_slope_ratio(10f64.to_radians(), repose()).unwrap();
    let velocity_drop = 100.0 * (1.0 - ratio.sqrt());
    println!(
        "eq 4.12 alpha=10 deg: theta_c/theta_c0 = {ratio:.16}, u_c drop = {velocity_drop:.15} %"
    );
    assert_relative_eq!(ratio, EQ_4_12_RATIO_ALPHA_10, max_relative = 1e-14);
    assert_abs_diff_eq!(
        velocity_drop,
        EQ_4_12_VELOCITY_DROP_PERCENT_ALPHA_10,
        epsilon = 1e-12
    );
    // Seed: "less than a 5% decrease in the critical free stream velocity".
    assert!(
        velocity_drop > 0.0 && velocity_drop < 5.0,
        "drop {velocity_drop} %"
    );
}

/// Percentage change of u_c at β (α = 0, Φ = 26°) from eq 4.13 and eq 4.3 at fixed c_f.
fn velocity_change_percent(beta_deg: f64) -> f64 {
    velocity_change_percent_at(beta_deg, repose())
}

fn velocity_change_percent_at(beta_deg: f64, phi: f64) -> f64 {
    100.0
        * (along_flow_slope_ratio(beta_deg.to_radians(), phi)
            .unwrap()
            .sqrt()
            - 1.0)
}

#[test]
fn eq_4_13_beta_plus_10_changes_critical_velocity_by_minus_20_705_percent() {
    let ratio = along_flow_slope_ratio(10f64.to_radians(), repose()).unwrap();
    let change = velocity_change_percent(10.0);
    println!("eq 4.13 beta=+10 deg: ratio = {ratio:.16}, u_c change = {change:.15} %");
    assert_relative_eq!(ratio, EQ_4_13_RATIO_BETA_PLUS_10, max_relative = 1e-14);
    assert_abs_diff_eq!(change, EQ_4_13_CHANGE_PERCENT_BETA_PLUS_10, epsilon = 1e-12);
}

#[test]
fn eq_4_13_beta_minus_10_changes_critical_velocity_by_plus_15_795_percent() {
    let ratio = along_flow_slope_ratio(-10f64.to_radians(), repose()).unwrap();
    let change = velocity_change_percent(-10.0);
    println!("eq 4.13 beta=-10 deg: ratio = {ratio:.16}, u_c change = {change:.15} %");
    assert_relative_eq!(ratio, EQ_4_13_RATIO_BETA_MINUS_10, max_relative = 1e-14);
    assert_abs_diff_eq!(
        change,
        EQ_4_13_CHANGE_PERCENT_BETA_MINUS_10,
        epsilon = 1e-12
    );
}

/// Value rounded to `places` decimals (half away from zero), and truncated toward zero.
fn rounded(x: f64, places: i32) -> f64 {
    let k = 10f64.powi(places);
    (x * k).round() / k
}

fn truncated(x: f64, places: i32) -> f64 {
    let k = 10f64.powi(places);
    (x * k).trunc() / k
}

#[test]
fn seed_printed_0_91_minus_22_plus_16_percent_vs_eqs_4_12_4_13() {
    // The seed (§4.4.5.1, "Φ ≈ 26°") prints θc = 0.91 θc0 at α = 10°, "approximately a 22%
    // reduction" at β = +10° and a "16% increase" at β = −10°. How each printed figure relates
    // to the exact value at Φ = 26° (asserted above):
    let phi26 = repose();
    let r_alpha = transverse_slope_ratio(10f64.to_radians(), phi26).unwrap();
    let up = velocity_change_percent(10.0);
    let down = velocity_change_percent(-10.0);
    println!(
        "Phi = 26 deg: 0.91 vs {r_alpha:.6} (rounded {}, truncated {}); -22 vs {up:.3} (rounded {}); +16 vs {down:.3} (rounded {})",
        rounded(r_alpha, 2),
        truncated(r_alpha, 2),
        rounded(up, 0),
        rounded(down, 0)
    );
    // 0.918198 truncates to the printed 0.91; rounding would print 0.92.
    assert_eq!(truncated(r_alpha, 2), 0.91);
    assert_eq!(rounded(r_alpha, 2), 0.92);
    // −20.705 % rounds to −21 %, not to the printed −22 %: the seed is 1.295 points off its formula.
    assert_eq!(rounded(up, 0), -21.0);
    assert_abs_diff_eq!(up - -22.0, 1.295_411_422_002_006, epsilon = 1e-12);
    // +15.795 % rounds to the printed +16 %.
    assert_eq!(rounded(down, 0), 16.0);
    // All three printed figures are roundings of the formulas at Φ = 25° instead (mpmath:
    // 0.911686, −21.743 %, +16.499 %), so the seed's arithmetic is consistent with Φ = 25°
    // rather than the 26° it states. Recorded, not used: the tests above keep the stated 26°.
    let phi25 = 25f64.to_radians();
    let r25 = transverse_slope_ratio(10f64.to_radians(), phi25).unwrap();
    let up25 = velocity_change_percent_at(10.0, phi25);
    let down25 = velocity_change_percent_at(-10.0, phi25);
    println!("Phi = 25 deg: {r25:.6}, {up25:.3} %, {down25:.3} %");
    assert_relative_eq!(r25, 0.911_686_463_521_997_7, max_relative = 1e-14);
    assert_abs_diff_eq!(up25, -21.742_857_561_012_2, epsilon = 1e-12);
    assert_abs_diff_eq!(down25, 16.498_818_524_172_75, epsilon = 1e-12);
    assert_eq!(rounded(r25, 2), 0.91);
    assert_eq!(rounded(up25, 0), -22.0);
    assert_eq!(rounded(down25, 0), 16.0);
}

#[test]
fn eq_4_13_predicted_critical_velocities_near_seed_observed_0_64_and_0_96() {
    // Seed Fig. 4.6: u_c ≈ 0.80 m/s on a flat bed, ≈ 0.64 at β = +10°, ≈ 0.96 at β = −10°.
    let up = 0.80 * (1.0 + velocity_change_percent(10.0) / 100.0);
    let down = 0.80 * (1.0 + velocity_change_percent(-10.0) / 100.0);
    println!(
        "predicted u_c: beta=+10 -> {up:.4} m/s (seed 0.64), beta=-10 -> {down:.4} m/s (seed 0.96)"
    );
    // Loose: the observed values are read off simulated time series by a 0.1 kg/m/s flux
    // threshold and the seed calls the agreement "roughly consistent". 0.05 m/s is about the
    // scatter of such readings (the seed's own ±20 % summary vs the −21/+16 % prediction).
    assert_abs_diff_eq!(up, 0.64, epsilon = 0.05);
    assert_abs_diff_eq!(down, 0.96, epsilon = 0.05);
    // Direction of the effect must match exactly: lower up-slope, higher down-slope.
    assert!(up < 0.80 && down > 0.80);
}

#[test]
fn eq_4_3_seed_example_gives_friction_factor_near_0_0015() {
    // Seed §4.3.2.2: s = 2.65, g = 9.8, D = 1.1 mm (printed "0.0011 mm"), u_c ≈ 0.8, θc = 0.05.
    let grain = Grain::new(2.65, 1.1e-3, 9.8).unwrap();
    let c_f = grain.friction_factor(0.05, 0.8).unwrap();
    let by_hand = 0.05 * 1.65 * 9.8 * 1.1e-3 / (0.8 * 0.8);
    println!("eq 4.3: c_f = {c_f:.6} (seed 0.0015)");
    // Same arithmetic, two orders of evaluation: agreement to rounding.
    assert_abs_diff_eq!(c_f, by_hand, epsilon = 1e-15);
    // u_c is "about 0.8 m/s" (one significant figure: 0.75–0.85). The seed's 0.0015 must lie in
    // the c_f band that this precision implies.
    let band = [
        grain.friction_factor(0.05, 0.85).unwrap(),
        grain.friction_factor(0.05, 0.75).unwrap(),
    ];
    println!("c_f band for u_c in [0.75, 0.85]: {band:?}");
    assert!(band[0] < 0.0015 && 0.0015 < band[1]);
    // The literal "0.0011 mm" would give c_f a thousand times smaller, far outside field values.
    let literal = Grain::new(2.65, 1.1e-6, 9.8)
        .unwrap()
        .friction_factor(0.05, 0.8)
        .unwrap();
    assert!(literal < 0.0015 / 500.0);
}

#[test]
fn eq_4_11_is_one_on_a_flat_bed() {
    let ratio = critical_shields_ratio(
        &Slope {
            alpha: 0.0,
            beta: 0.0,
        },
        repose(),
    )
    .unwrap();
    // cos 0 = 1, tan 0 = 0 exactly in IEEE arithmetic.
    assert_eq!(ratio, 1.0);
}

#[test]
fn eq_4_11_rejects_alpha_at_or_beyond_repose() {
    for alpha_deg in [26.0, 30.0, -26.0, -40.0] {
        let e = critical_shields_ratio(
            &Slope {
                alpha: f64::to_radians(alpha_deg),
                beta: 0.0,
            },
            repose(),
        )
        .unwrap_err();
        assert_eq!(e.name, "alpha", "{e}");
    }
}

#[test]
fn eq_4_11_rejects_beta_where_bed_is_unstable_at_rest() {
    let alpha = 10f64.to_radians();
    let beta_max = max_along_flow_angle(alpha, repose()).unwrap();
    // Just inside the limit θc is small and positive; at the limit θc = 0 (eq 4.11) → error.
    let inside = critical_shields_ratio(
        &Slope {
            alpha,
            beta: beta_max * (1.0 - 1e-9),
        },
        repose(),
    )
    .unwrap();
    assert!(inside > 0.0 && inside < 1e-6, "inside {inside}");
    for beta in [beta_max, -beta_max, 1.2] {
        assert_eq!(
            critical_shields_ratio(&Slope { alpha, beta }, repose())
                .unwrap_err()
                .name,
            "beta"
        );
    }
    // α = 0: the limit is the repose angle itself (tan β_max = tan Φ).
    assert_abs_diff_eq!(
        max_along_flow_angle(0.0, repose()).unwrap(),
        repose(),
        epsilon = 1e-15
    );
}

#[test]
fn eq_4_11_rejects_repose_outside_0_90() {
    let flat = Slope {
        alpha: 0.0,
        beta: 0.0,
    };
    for phi in [0.0, -0.1, std::f64::consts::FRAC_PI_2, f64::NAN] {
        assert_eq!(
            critical_shields_ratio(&flat, phi).unwrap_err().name,
            "repose"
        );
    }
}

/// A slope inside the stable range for a repose angle in [15°, 40°], with its Φ.
fn stable_slope() -> impl Strategy<Value = (Slope, f64)> {
    (15.0..40.0f64, -0.999..0.999f64, -0.999..0.999f64).prop_map(|(phi_deg, a, b)| {
        let phi = phi_deg.to_radians();
        let alpha = a * phi;
        let beta = b * max_along_flow_angle(alpha, phi).unwrap();
        (Slope { alpha, beta }, phi)
    })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn eq_4_11_reduces_to_eq_4_12_at_beta_0(a in -0.999..0.999f64, phi_deg in 15.0..40.0f64) {
        let phi = phi_deg.to_radians();
        let alpha = a * phi;
        let general = critical_shields_ratio(&Slope { alpha, beta: 0.0 }, phi).unwrap();
        // Same operations up to cos 0 = 1 and tan 0 = 0: equal to rounding (values ≤ 1).
        prop_assert!(abs_diff_eq!(general, transverse_slope_ratio(alpha, phi).unwrap(), epsilon = 1e-12));
    }

    #[test]
    fn eq_4_11_reduces_to_eq_4_13_at_alpha_0(b in -0.999..0.999f64, phi_deg in 15.0..40.0f64) {
        let phi = phi_deg.to_radians();
        let beta = b * phi;
        let general = critical_shields_ratio(&Slope { alpha: 0.0, beta }, phi).unwrap();
        // Values ≤ 2 here; 1e-12 is many ulps of rounding headroom.
        prop_assert!(abs_diff_eq!(general, along_flow_slope_ratio(beta, phi).unwrap(), epsilon = 1e-12));
    }

    #[test]
    fn eq_4_11_is_the_positive_root_of_eq_4_10((slope, phi) in stable_slope()) {
        let x = critical_shields_ratio(&slope, phi).unwrap();
        prop_assert!(x > 0.0);
        // Residual of a quadratic whose terms are O(1/tan²Φ) ≤ 14: rounding ~1e-15 per term.
        prop_assert!(eq_4_10_residual(x, &slope, phi).abs() <= 1e-12);
        // Vieta: the other root is −2 sin β / tan Φ − x, and it must be negative (the product of
        // the roots, the constant term, is negative on a bed that is stable at rest).
        let other = -2.0 * slope.beta.sin() / phi.tan() - x;
        prop_assert!(eq_4_10_residual(other, &slope, phi).abs() <= 1e-11);
        prop_assert!(other < 0.0);
    }

    #[test]
    fn eq_4_3_velocity_ratio_is_sqrt_of_shields_ratio((slope, phi) in stable_slope()) {
        // u_c from eq 4.3 at a fixed c_f, on the slope and on the flat bed, for a 1.1 mm grain.
        let grain = Grain::new(2.65, 1.1e-3, 9.81).unwrap();
        let theta_c0 = 0.05;
        let ratio = critical_shields_ratio(&slope, phi).unwrap();
        let u = grain.velocity(theta_c0 * ratio, 0.0015).unwrap();
        let u0 = grain.velocity(theta_c0, 0.0015).unwrap();
        // Independent route (two eq 4.3 inversions) vs √ratio: rounding only.
        prop_assert!(abs_diff_eq!(u / u0, critical_velocity_ratio(&slope, phi).unwrap(), epsilon = 1e-12));
    }

    #[test]
    fn eq_4_3_round_trips(theta in 0.0..2.0f64, u in 0.01..3.0f64, d in 1e-4..5e-3f64) {
        let grain = Grain::new(2.65, d, 9.81).unwrap();
        let c_f = grain.friction_factor(theta, u).unwrap();
        let back = grain.shields_number(c_f, u).unwrap();
        // Two multiplications and divisions each way: a few ulps.
        // max(1e-14, 1e-14 θ): at most the former 1e-14 (1 + θ) bound.
        prop_assert!(relative_eq!(back, theta, epsilon = 1e-14, max_relative = 1e-14));
        if theta > 0.0 {
            prop_assert!(relative_eq!(grain.velocity(theta, c_f).unwrap(), u, epsilon = 0.0, max_relative = 1e-13));
        }
    }
}

#[test]
fn eq_4_3_rejects_bad_grain_and_inputs() {
    assert_eq!(
        Grain::new(1.0, 1e-3, 9.81).unwrap_err().name,
        "relative_density"
    );
    assert_eq!(Grain::new(2.65, 0.0, 9.81).unwrap_err().name, "diameter");
    let grain = Grain::new(2.65, 1e-3, 9.81).unwrap();
    assert_eq!(
        grain.friction_factor(0.05, 0.0).unwrap_err().name,
        "velocity"
    );
    assert_eq!(grain.velocity(-0.1, 0.002).unwrap_err().name, "theta");
    assert_eq!(
        grain.shields_number(-1.0, 1.0).unwrap_err().name,
        "friction_factor"
    );
}

#[test]
fn soulsby_1997_1_1_mm_quartz_fresh_water_gives_0_0322() {
    // Fresh water at 20 °C: ρ = 998.2 kg/m³, ν = 1.004e-6 m²/s; quartz 2650 kg/m³; g = 9.81.
    let fresh = Grain::new(2650.0 / 998.2, 1.1e-3, 9.81).unwrap();
    let theta = soulsby_critical_shields(&fresh, 1.004e-6).unwrap();
    let d_star = dimensionless_grain_size(&fresh, 1.004e-6).unwrap();
    let sea = Grain::new(2650.0 / 1024.76, 1.1e-3, 9.81).unwrap();
    let theta_sea = soulsby_critical_shields(&sea, 1.0766e-3 / 1024.76).unwrap();
    println!("Soulsby: fresh D* = {d_star:.4}, theta_cr = {theta:.5}; seawater theta_cr = {theta_sea:.5}");
    // Exact (mpmath, 30 digits, same inputs): D* = 27.77835419298360, θcr = 0.03218161369295310;
    // seawater D* = 26.57210703480278, θcr = 0.03179565616492976. A cube root, an exp and a few
    // arithmetic operations: 1e-13 relative is ~500 ulp of headroom over their round-off.
    assert_relative_eq!(d_star, 27.778_354_192_983_6, max_relative = 1e-13);
    assert_relative_eq!(theta, 0.032_181_613_692_953_1, max_relative = 1e-13);
    assert_relative_eq!(theta_sea, 0.031_795_656_164_929_76, max_relative = 1e-13);
    // Notes print 0.0322 (4 decimals): half a unit in the last place.
    assert_abs_diff_eq!(theta, 0.0322, epsilon = 5e-5);
    // D* by hand: 1.1e-3 (1.6548 · 9.81 / 1.004e-6²)^(1/3), with s − 1 = 1651.8/998.2.
    let by_hand = 1.1e-3 * ((1651.8 / 998.2) * 9.81 / (1.004e-6f64).powi(2)).cbrt();
    assert_relative_eq!(d_star, by_hand, epsilon = 0.0, max_relative = 1e-12);
    // Seawater (src/constants.rs) is reported in VALIDATION.md. D* is smaller (26.6) but still
    // above the curve's minimum (0.0299 at D* ≈ 17), so θcr lies between 0.03 and the fresh value.
    assert!(
        theta_sea > 0.03 && theta_sea < theta,
        "seawater {theta_sea}"
    );
}

#[test]
fn soulsby_1997_limits() {
    // D* → 0: θcr → 0.30; D* → ∞: θcr → 0.055 (Soulsby 1997 eq 77 by inspection).
    let tiny = Grain::new(2.65, 1e-9, 9.81).unwrap();
    let huge = Grain::new(2.65, 10.0, 9.81).unwrap();
    let fine = soulsby_critical_shields(&tiny, 1e-6).unwrap();
    let coarse = soulsby_critical_shields(&huge, 1e-6).unwrap();
    // D* = 2.5e-4 here: 0.30/(1 + 3e-4) differs from 0.30 by 9e-5, the exp term adds 3e-7.
    assert_abs_diff_eq!(fine, 0.30, epsilon = 1e-4);
    // D* = 2.5e5: the first term is 1e-6 and exp(−5000) = 0.
    assert_abs_diff_eq!(coarse, 0.055, epsilon = 2e-6);
    assert_eq!(
        dimensionless_grain_size(&tiny, 0.0).unwrap_err().name,
        "kinematic_viscosity"
    );
}
