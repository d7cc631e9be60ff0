//! Reference bedload laws (Wilson 1987, MPM 1948, Wong & Parker 2006, Ribberink 1998), the
//! Φ ↔ flux conversion and the seed's transverse-flux law (eq 4.2).

use proptest::prelude::*;
use std::f64::consts::PI;
use surfdem::theory::input::SubmergedGrain;
use surfdem::theory::transport_laws::{
    total_flux_magnitude, transverse_flux, BedloadLaw, FluxScale, TRANSVERSE_FLUX_K,
};

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 512,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

#[test]
fn wilson_1987_at_theta_1_gives_12() {
    // 12 · 1^1.5 = 12; powf(1, 1.5) is exact.
    assert_eq!(BedloadLaw::Wilson1987.phi(1.0).unwrap(), 12.0);
    // θ = 0.25: 12 · 0.125 = 1.5 (0.25^1.5 = 0.125 exactly representable; powf within an ulp).
    assert!((BedloadLaw::Wilson1987.phi(0.25).unwrap() - 1.5).abs() <= 1e-15);
}

#[test]
fn mpm_1948_is_zero_below_0_047_and_8_excess_to_the_1_5() {
    let law = BedloadLaw::MeyerPeterMuller1948;
    for theta in [0.0, 0.01, 0.046, 0.047, -0.047] {
        assert_eq!(law.phi(theta).unwrap(), 0.0, "theta {theta}");
    }
    // Excess 0.25 → 8 · 0.125 = 1; 0.047 + 0.25 carries one rounding: ~1e-16 relative → 1e-14.
    assert!((law.phi(0.297).unwrap() - 1.0).abs() <= 1e-14);
}

#[test]
fn wong_parker_2006_coefficient_and_threshold() {
    let law = BedloadLaw::WongParker2006;
    assert_eq!(law.phi(0.0495).unwrap(), 0.0);
    // Excess 1 → 3.97; the sum 0.0495 + 1 rounds by ≤ 1 ulp.
    assert!((law.phi(1.0495).unwrap() - 3.97).abs() <= 1e-14);
}

#[test]
fn ribberink_1998_coefficient_and_exponent() {
    let law = BedloadLaw::Ribberink1998 { theta_c: 0.05 };
    assert_eq!(law.phi(0.05).unwrap(), 0.0);
    // Excess 2 → 11 · 2^1.65 with 2^1.65 = exp(1.65 ln 2), an independent evaluation.
    let expected = 11.0 * (1.65 * 2f64.ln()).exp();
    assert!((law.phi(2.05).unwrap() - expected).abs() <= 1e-13 * expected);
    let bad = BedloadLaw::Ribberink1998 { theta_c: -0.1 }
        .phi(1.0)
        .unwrap_err();
    assert_eq!(bad.name, "theta_c");
    assert_eq!(law.phi(f64::INFINITY).unwrap_err().name, "theta");
}

#[test]
fn flux_scale_for_1_1_mm_quartz_in_fresh_water() {
    let scale = FluxScale::new(&SubmergedGrain::new(1.1e-3, 2650.0, 998.2, 9.81).unwrap());
    // √((s − 1) g D³) by hand.
    let by_hand = ((2650.0 / 998.2 - 1.0) * 9.81 * 1.1e-3f64.powi(3)).sqrt();
    println!(
        "unit volume flux {by_hand:.6e} m^2/s; Wilson at theta=1: q = {:.4} kg/m/s",
        scale.mass_flux(12.0)
    );
    assert!((scale.unit_volume_flux - by_hand).abs() <= 1e-15 * by_hand);
    // Mass flux is ρs times volume flux.
    assert!((scale.mass_flux(1.0) - 2650.0 * scale.volume_flux(1.0)).abs() <= 1e-15);
    assert_eq!(
        SubmergedGrain::new(1e-3, 1000.0, 1000.0, 9.81)
            .unwrap_err()
            .name,
        "grain_density"
    );
}

#[test]
fn eq_4_2_transverse_flux_at_10_degrees() {
    // q_t = 0.5 · (10π/180) · q_c; with q_c = 1 kg/m/s that is π/36.
    let q_t = transverse_flux(10f64.to_radians(), 1.0, TRANSVERSE_FLUX_K).unwrap();
    assert!((q_t - PI / 36.0).abs() <= 1e-15);
    assert_eq!(transverse_flux(2.0, 1.0, 0.5).unwrap_err().name, "alpha");
    assert_eq!(
        transverse_flux(0.1, -1.0, 0.5).unwrap_err().name,
        "total_along_flux"
    );
}

#[test]
fn eq_4_2_total_flux_is_sum_of_onshore_and_offshore_magnitudes() {
    // q(t) = sin ωt over one period sampled at cell midpoints: mean |q| = 2/π. The kinks of |sin|
    // fall on cell edges, so the midpoint rule is second order: error ≈ (2π/N)²/24 ≈ 2e-6.
    let n = 1000;
    let samples: Vec<f64> = (0..n)
        .map(|i| (2.0 * PI * (i as f64 + 0.5) / n as f64).sin())
        .collect();
    assert!((total_flux_magnitude(&samples) - 2.0 / PI).abs() <= 1e-5);
    // An asymmetric record: onshore mean 3 · ¼ and offshore mean −1 · ¾ → 0.75 + 0.75.
    assert_eq!(total_flux_magnitude(&[3.0, -1.0, -1.0, -1.0]), 1.5);
    assert_eq!(total_flux_magnitude(&[]), 0.0);
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn einstein_number_round_trips_through_mass_flux(
        phi in -100.0..100.0f64, d in 1e-4..1e-2f64, rho_s in 1100.0..8000.0f64,
    ) {
        let scale = FluxScale::new(&SubmergedGrain::new(d, rho_s, 1000.0, 9.81).unwrap());
        let back = scale.einstein_from_mass_flux(scale.mass_flux(phi));
        // One multiplication and one division by the same product: ≤ 2 ulps.
        prop_assert!((back - phi).abs() <= 4.0 * f64::EPSILON * phi.abs());
    }

    #[test]
    fn laws_are_odd_in_theta_and_monotone(theta in 0.0..5.0f64, dt in 0.0..1.0f64) {
        for law in [
            BedloadLaw::Wilson1987,
            BedloadLaw::MeyerPeterMuller1948,
            BedloadLaw::WongParker2006,
            BedloadLaw::Ribberink1998 { theta_c: 0.05 },
        ] {
            let phi = law.phi(theta).unwrap();
            // Flux follows the sign of the shear exactly (sign is applied after the magnitude).
            prop_assert_eq!(law.phi(-theta).unwrap(), -phi);
            prop_assert!(phi >= 0.0 && law.phi(theta + dt).unwrap() >= phi);
        }
    }
}

mod quasi_steady_pulse {
    //! The quasi-steady King reference (src/theory/quasi_steady.rs): Swart's f_w and one
    //! half-sine pulse integrated under Wilson and Ribberink, against closed forms.
    use std::f64::consts::PI;
    use surfdem::theory::input::SubmergedGrain;
    use surfdem::theory::quasi_steady::{swart_friction_factor, HalfSinePulse};
    use surfdem::theory::transport_laws::{BedloadLaw, FluxScale};

    const D: f64 = 0.0011;

    fn grain() -> SubmergedGrain {
        SubmergedGrain::new(D, 2650.0, 1024.76, 9.81).unwrap()
    }

    /// θ′ at U_max and the Φ = 1 mass flux, computed here from their definitions.
    fn peak_shields_and_unit(pulse: &HalfSinePulse) -> (f64, f64) {
        let g = grain();
        let a = pulse.u_max * pulse.period / (2.0 * PI);
        let f_w = swart_friction_factor(pulse.roughness, a).unwrap();
        let theta = 0.5 * f_w * pulse.u_max.powi(2)
            / (g.submerged_specific_gravity() * g.gravity * g.diameter);
        let unit = FluxScale::new(&g).mass_flux(1.0);
        (theta, unit)
    }

    #[test]
    fn swart_1974_friction_factor_and_its_cap() {
        // k_s = 2.5 D, A = 1.1 · 5 / 2π: exp(5.213 (k_s/A)^0.194 − 5.977) = 0.013943468011228
        // (Python math, independently); f64 evaluation differs by a few ulp → 1e-12.
        let f_w = swart_friction_factor(2.5 * D, 1.1 * 5.0 / (2.0 * PI)).unwrap();
        assert!((f_w / 0.013943468011228 - 1.0).abs() < 1e-12, "{f_w}");
        // k_s = A: exp(5.213 − 5.977) = 0.466 is above Swart's cap 0.3.
        assert_eq!(swart_friction_factor(0.01, 0.01).unwrap(), 0.3);
        assert!(swart_friction_factor(0.0, 1.0).is_err());
        assert!(swart_friction_factor(1e-3, -1.0).is_err());
    }

    #[test]
    fn wilson_pulse_is_the_closed_form_sine_cubed_integral() {
        // Φ = 12 θ′^1.5 ∝ |u|³, ∫₀^{T/2} sin³(2πt/T) dt = (T/2π)(4/3) exactly. Simpson with
        // 4000 intervals on a smooth integrand: relative error ~1e-14 → 1e-10.
        let pulse = HalfSinePulse::new(1.1, 5.0, 2.5 * D).unwrap();
        let (theta, unit) = peak_shields_and_unit(&pulse);
        let expected = unit * 12.0 * theta.powf(1.5) * 5.0 / (2.0 * PI) * 4.0 / 3.0;
        let got = pulse.transport(BedloadLaw::Wilson1987, grain()).unwrap();
        assert!((got.transport_kg_m / expected - 1.0).abs() < 1e-10);
        assert!((got.peak_shields / theta - 1.0).abs() < 1e-14);
    }

    #[test]
    fn ribberink_pulse_without_threshold_is_the_sine_power_3_3_integral() {
        // θc = 0: Φ = 11 θ′^1.65 ∝ sin^3.3, ∫₀^π sin^3.3 x dx = √π Γ(2.15)/Γ(2.65)
        // = 1.2805326406573543 (Python math.gamma). sin^3.3 ~ x^3.3 at the ends limits
        // Simpson to O(h^4.3): ~1e-13 relative at 4000 intervals → 1e-9.
        let pulse = HalfSinePulse::new(1.1, 5.0, 2.5 * D).unwrap();
        let (theta, unit) = peak_shields_and_unit(&pulse);
        let expected = unit * 11.0 * theta.powf(1.65) * 5.0 / (2.0 * PI) * 1.2805326406573543;
        let law = BedloadLaw::Ribberink1998 { theta_c: 0.0 };
        let got = pulse.transport(law, grain()).unwrap().transport_kg_m;
        assert!((got / expected - 1.0).abs() < 1e-9, "{got} vs {expected}");
        // The threshold only removes transport (pointwise (θ′ − θc)^n < θ′^n while θ′ > θc > 0),
        // and a pulse below it moves nothing.
        let with_threshold = BedloadLaw::Ribberink1998 { theta_c: 0.05 };
        let less = pulse
            .transport(with_threshold, grain())
            .unwrap()
            .transport_kg_m;
        assert!(less < got && less > 0.0, "{less} vs {got}");
        let weak = HalfSinePulse::new(0.1, 5.0, 2.5 * D).unwrap();
        assert_eq!(
            weak.transport(with_threshold, grain())
                .unwrap()
                .transport_kg_m,
            0.0
        );
    }
}
