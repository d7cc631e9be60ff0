//! Critical Shields parameter: eq 4.3, eqs 4.10–4.13 (seed §4.4.5.1) and Soulsby (1997).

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

#[test]
fn eq_4_12_alpha_10_gives_0_91() {
    let ratio = transverse_slope_ratio(10f64.to_radians(), repose()).unwrap();
    let velocity_drop = 1.0 - ratio.sqrt();
    println!(
        "eq 4.12 alpha=10 deg: theta_c/theta_c0 = {ratio:.6}, u_c drop = {:.3} %",
        100.0 * velocity_drop
    );
    // The seed prints 0.91; the formula gives 0.918, so the seed truncated to two decimals
    // rather than rounding. Accept the truncation interval [0.91, 0.92) of the printed value.
    assert!((0.91..0.92).contains(&ratio), "ratio {ratio}");
    // Seed: "less than a 5% decrease in the critical free stream velocity".
    assert!(
        velocity_drop > 0.0 && velocity_drop < 0.05,
        "drop {velocity_drop}"
    );
}

/// Percentage change of u_c at β (α = 0, Φ = 26°) from eq 4.13 and eq 4.3 at fixed c_f.
fn velocity_change_percent(beta_deg: f64) -> f64 {
    100.0
        * (along_flow_slope_ratio(beta_deg.to_radians(), repose())
            .unwrap()
            .sqrt()
            - 1.0)
}

#[test]
fn eq_4_13_beta_plus_10_lowers_critical_velocity_about_22_percent() {
    let ratio = along_flow_slope_ratio(10f64.to_radians(), repose()).unwrap();
    let change = velocity_change_percent(10.0);
    println!("eq 4.13 beta=+10 deg: ratio = {ratio:.6}, u_c change = {change:.2} %");
    // Seed: "approximately a 22% reduction"; the formula gives -20.7 %. ±1.5 percentage points
    // covers the seed's rounding and its "approximately" (see spec/critical-shields.md).
    assert!((change - -22.0).abs() <= 1.5, "change {change}");
}

#[test]
fn eq_4_13_beta_minus_10_raises_critical_velocity_about_16_percent() {
    let ratio = along_flow_slope_ratio(-10f64.to_radians(), repose()).unwrap();
    let change = velocity_change_percent(-10.0);
    println!("eq 4.13 beta=-10 deg: ratio = {ratio:.6}, u_c change = {change:.2} %");
    // Seed: "16% increase"; ±1.5 percentage points as above.
    assert!((change - 16.0).abs() <= 1.5, "change {change}");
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
    assert!((up - 0.64).abs() <= 0.05, "up-slope {up}");
    assert!((down - 0.96).abs() <= 0.05, "down-slope {down}");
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
    assert!((c_f - by_hand).abs() <= 1e-15);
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
        assert_eq!(e.param, "alpha", "{e}");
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
                .param,
            "beta"
        );
    }
    // α = 0: the limit is the repose angle itself (tan β_max = tan Φ).
    assert!((max_along_flow_angle(0.0, repose()).unwrap() - repose()).abs() <= 1e-15);
}

#[test]
fn eq_4_11_rejects_repose_outside_0_90() {
    let flat = Slope {
        alpha: 0.0,
        beta: 0.0,
    };
    for phi in [0.0, -0.1, std::f64::consts::FRAC_PI_2, f64::NAN] {
        assert_eq!(
            critical_shields_ratio(&flat, phi).unwrap_err().param,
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
        prop_assert!((general - transverse_slope_ratio(alpha, phi).unwrap()).abs() <= 1e-12);
    }

    #[test]
    fn eq_4_11_reduces_to_eq_4_13_at_alpha_0(b in -0.999..0.999f64, phi_deg in 15.0..40.0f64) {
        let phi = phi_deg.to_radians();
        let beta = b * phi;
        let general = critical_shields_ratio(&Slope { alpha: 0.0, beta }, phi).unwrap();
        // Values ≤ 2 here; 1e-12 is many ulps of rounding headroom.
        prop_assert!((general - along_flow_slope_ratio(beta, phi).unwrap()).abs() <= 1e-12);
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
        prop_assert!((u / u0 - critical_velocity_ratio(&slope, phi).unwrap()).abs() <= 1e-12);
    }

    #[test]
    fn eq_4_3_round_trips(theta in 0.0..2.0f64, u in 0.01..3.0f64, d in 1e-4..5e-3f64) {
        let grain = Grain::new(2.65, d, 9.81).unwrap();
        let c_f = grain.friction_factor(theta, u).unwrap();
        let back = grain.shields_number(c_f, u).unwrap();
        // Two multiplications and divisions each way: a few ulps.
        prop_assert!((back - theta).abs() <= 1e-14 * (1.0 + theta));
        if theta > 0.0 {
            prop_assert!((grain.velocity(theta, c_f).unwrap() - u).abs() <= 1e-13 * u);
        }
    }
}

#[test]
fn eq_4_3_rejects_bad_grain_and_inputs() {
    assert_eq!(
        Grain::new(1.0, 1e-3, 9.81).unwrap_err().param,
        "relative_density"
    );
    assert_eq!(Grain::new(2.65, 0.0, 9.81).unwrap_err().param, "diameter");
    let grain = Grain::new(2.65, 1e-3, 9.81).unwrap();
    assert_eq!(
        grain.friction_factor(0.05, 0.0).unwrap_err().param,
        "velocity"
    );
    assert_eq!(grain.velocity(-0.1, 0.002).unwrap_err().param, "theta");
    assert_eq!(
        grain.shields_number(-1.0, 1.0).unwrap_err().param,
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
    // Notes print 0.0322 (4 decimals): half a unit in the last place.
    assert!((theta - 0.0322).abs() <= 5e-5, "theta {theta}");
    // D* by hand: 1.1e-3 (1.6548 · 9.81 / 1.004e-6²)^(1/3), with s − 1 = 1651.8/998.2.
    let by_hand = 1.1e-3 * ((1651.8 / 998.2) * 9.81 / (1.004e-6f64).powi(2)).cbrt();
    assert!((d_star - by_hand).abs() <= 1e-12 * by_hand);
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
    assert!((fine - 0.30).abs() < 1e-4, "fine {fine}");
    // D* = 2.5e5: the first term is 1e-6 and exp(−5000) = 0.
    assert!((coarse - 0.055).abs() < 2e-6, "coarse {coarse}");
    assert_eq!(
        dimensionless_grain_size(&tiny, 0.0).unwrap_err().param,
        "kinematic_viscosity"
    );
}
