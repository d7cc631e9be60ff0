//! Energetics laws (seed eqs 2.2, 2.3, 3.1, 3.2, 3.18, 3.19): seed numbers, limits and
//! conservation-style identities.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
use surfdem::theory::energetics::{
    bailard_flux, bailard_inman_slope, bailard_oscillatory, inman_bagnold_slope, modified_bailard,
    Energetics, SEED_A_CRIT, SEED_K, SEED_K_A, TAN_PHI_R,
};
use surfdem::theory::wave_stats::WaveStats;
use surfdem::theory::waveform::Waveform;

const T: f64 = 6.0;

fn beta_deg(w: &Waveform) -> f64 {
    let s = WaveStats::of_waveform(w, 256).unwrap();
    bailard_inman_slope(s.u3, s.abs_u3, TAN_PHI_R)
        .unwrap()
        .atan()
        .to_degrees()
}

/// Seed §3.4.2 constants: quartz, c_f = 0.003, with the fluid density, g and tan φ under test.
fn seed_constants(rho: f64, g: f64, tan_phi: f64) -> Energetics {
    Energetics {
        rho_s: 2650.0,
        rho,
        g,
        c_f: 0.003,
        tan_phi,
    }
}

// β of eq 2.3 computed independently in mpmath (30 digits) from the same series
// u = Σ A_k cos(kωt + p_k): `exact` with ⟨u³⟩ and ⟨|u|³⟩ as integrals over the period (split at
// the zeros of u), `trap256` with the 256-sample means that `beta_deg` takes. The f64 result must
// equal `trap256` to round-off (a 256-term sum and an atan: 1e-10° is ~1e-12 relative, far above
// it); its distance from `exact` is the 256-sample rule's error on ⟨|u|³⟩ (|u|³ is not smooth
// where u = 0), −4.26e-7° at worst (eq 2.1, φ = π/4) and asserted to 1e-6°.
struct Beta {
    phi: f64,
    exact: f64,
    trap256: f64,
}

const EQ_2_1_BETA: [Beta; 2] = [
    Beta {
        phi: 0.0,
        exact: 25.196_367_511_256_847,
        trap256: 25.196_367_569_400_88,
    },
    Beta {
        phi: FRAC_PI_4,
        exact: 20.124_425_170_398,
        trap256: 20.124_424_744_879_814,
    },
];

const EQ_3_14_LITERAL_BETA: [Beta; 2] = [
    Beta {
        phi: 0.0,
        exact: -15.342_417_293_369_762,
        trap256: -15.342_417_280_320_794,
    },
    Beta {
        phi: FRAC_PI_4,
        exact: -11.444_049_586_979_334,
        trap256: -11.444_049_617_514_218,
    },
];

fn assert_beta(got: f64, b: &Beta) {
    assert_abs_diff_eq!(got, b.trap256, epsilon = 1e-10);
    assert_abs_diff_eq!(got, b.exact, epsilon = 1e-6);
}

#[test]
fn eq_2_3_with_eq_2_1_gives_25_20_0_degrees() {
    for (b, seed) in EQ_2_1_BETA.iter().zip([25.0, 20.0]) {
        let beta = beta_deg(&Waveform::eq_2_1(T, b.phi, 1.0).unwrap());
        println!(
            "eq 2.3 with eq 2.1, phi = {:.4}: beta = {beta:.12} deg (exact {}, 256 samples {}, seed {seed})",
            b.phi, b.exact, b.trap256
        );
        assert_beta(beta, b);
        // Seed §2.3 prints 25° and 20° (to the degree): within ±0.5° of them.
        assert_abs_diff_eq!(beta, seed, epsilon = 0.5);
    }
    // φ = π/2: ⟨u³⟩ = 0 by symmetry (theory_waveform), so β = 0 up to round-off; seed 0°.
    let beta = beta_deg(&Waveform::eq_2_1(T, FRAC_PI_2, 1.0).unwrap());
    println!("eq 2.3 with eq 2.1, phi = pi/2: beta = {beta:e} deg (exact 0, seed 0)");
    assert_abs_diff_eq!(beta, 0.0, epsilon = 1e-10);
}

#[test]
fn eq_2_3_with_eq_3_14_literal_flips_the_sign() {
    // Eq 3.14 integrated literally is offshore-skewed: β < 0 where eq 2.1 gives β > 0. The notes
    // (shared/notes/physics-references.md, an independent numpy check) print −15.3°, −11.4°, to
    // 0.1°: within ±0.05° of them, besides the exact values.
    for (b, note) in EQ_3_14_LITERAL_BETA.iter().zip([-15.3, -11.4]) {
        let beta = beta_deg(&Waveform::eq_3_14_literal(T, b.phi, 1.0).unwrap());
        println!(
            "eq 2.3 with eq 3.14 literal, phi = {:.4}: beta = {beta:.12} deg (exact {}, 256 samples {})",
            b.phi, b.exact, b.trap256
        );
        assert!(beta < 0.0);
        assert_beta(beta, b);
        assert_abs_diff_eq!(beta, note, epsilon = 0.05);
    }
    assert_abs_diff_eq!(
        beta_deg(&Waveform::eq_3_14_literal(T, FRAC_PI_2, 1.0).unwrap()),
        0.0,
        epsilon = 1e-10
    );
}

#[test]
fn eq_2_3_steady_flow_limit_is_the_friction_angle() {
    // u = U > 0: ⟨u³⟩ = ⟨|u|³⟩, so tan β = tan φ_r; reversed flow gives −tan φ_r.
    let s = WaveStats::of_waveform(&Waveform::steady(T, 0.8).unwrap(), 16).unwrap();
    assert_abs_diff_eq!(
        bailard_inman_slope(s.u3, s.abs_u3, 0.63).unwrap(),
        0.63,
        epsilon = 1e-15
    );
    assert_abs_diff_eq!(
        bailard_inman_slope(-s.u3, s.abs_u3, 0.63).unwrap(),
        -0.63,
        epsilon = 1e-15
    );
}

#[test]
fn eq_2_2_limits() {
    // c = 1 (equal dissipation) → flat; c = 0 → tan φ_r; c = 1/3 → tan φ_r/2; c → ∞ → −tan φ_r.
    assert_eq!(inman_bagnold_slope(1.0, TAN_PHI_R).unwrap(), 0.0);
    assert_eq!(inman_bagnold_slope(0.0, TAN_PHI_R).unwrap(), TAN_PHI_R);
    assert_abs_diff_eq!(
        inman_bagnold_slope(1.0 / 3.0, TAN_PHI_R).unwrap(),
        TAN_PHI_R / 2.0,
        epsilon = 1e-15
    );
    assert_abs_diff_eq!(
        inman_bagnold_slope(1e12, TAN_PHI_R).unwrap(),
        -TAN_PHI_R,
        epsilon = 1e-11
    );
    assert!(inman_bagnold_slope(-0.1, TAN_PHI_R)
        .unwrap_err()
        .to_string()
        .contains("c = -0.1"));
}

#[test]
fn eq_3_19_k_closed_form_and_inverse() {
    // ρs = 2, ρ = 1, g = 1, c_f = 1, tan φ = 1, e_b = 1: k = 2·1·1·1/(1·1·1) = 2.
    let unit = Energetics {
        rho_s: 2.0,
        rho: 1.0,
        g: 1.0,
        c_f: 1.0,
        tan_phi: 1.0,
    };
    assert_eq!(unit.k(1.0).unwrap(), 2.0);
    let c = seed_constants(1024.76, 9.81, 0.47);
    for e_b in [0.12, 0.5, 1.03] {
        // Round trip through eq 3.19 and its inverse: a few ulps.
        assert_abs_diff_eq!(
            c.bedload_efficiency(c.k(e_b).unwrap()).unwrap(),
            e_b,
            epsilon = 1e-14
        );
    }
}

#[test]
fn eq_3_19_seed_values_give_e_b_1_03_only_with_fresh_water_and_tan_phi_0_63() {
    // Seed §3.4.2: k = 0.8 kg s² m⁻⁴, c_f = 0.003, tan φ = 0.47 stated, e_b = 1.03 printed (±0.01).
    // Exact e_b = k g (ρs − ρ) tan φ / (ρs ρ c_f) in rational arithmetic (Python fractions) of the
    // decimal inputs, rounded to f64; six roundings: 1e-14 relative.
    let exact = [
        (9.81, 1000.0, 0.47, 0.765_550_188_679_245_3),
        (9.81, 1000.0, 0.63, 1.026_163_018_867_924_5),
        (9.81, 1024.76, 0.47, 0.735_842_827_736_195_2),
        (9.81, 1024.76, 0.63, 0.986_342_513_774_048_9),
        (9.8, 1000.0, 0.47, 0.764_769_811_320_754_7),
        (9.8, 1000.0, 0.63, 1.025_116_981_132_075_5),
        (9.8, 1024.76, 0.47, 0.735_092_733_110_572_2),
        (9.8, 1024.76, 0.63, 0.985_337_067_786_511_6),
    ];
    for (g, rho, tan_phi, e_exact) in exact {
        let e_b = seed_constants(rho, g, tan_phi)
            .bedload_efficiency(SEED_K)
            .unwrap();
        println!(
            "eq 3.19: rho = {rho}, g = {g}, tan phi = {tan_phi}: e_b = {e_b:.4} (exact {e_exact})"
        );
        assert_relative_eq!(e_b, e_exact, epsilon = 0.0, max_relative = 1e-14);
        let reproduces = (e_b - 1.03).abs() <= 0.01;
        // Only ρ = 1000 (fresh) with tan φ = 0.63 reproduces 1.03; tan φ = 0.47 gives 0.74–0.77.
        assert_eq!(
            reproduces,
            rho == 1000.0 && tan_phi == 0.63,
            "rho = {rho}, g = {g}, tan phi = {tan_phi}: {e_b}"
        );
    }
}

#[test]
fn eq_3_2_is_eq_3_1_for_zero_mean_flow_on_a_flat_bed() {
    let c = seed_constants(1024.76, 9.81, 0.63);
    let w = Waveform::eq_2_1(T, 0.4, 1.2).unwrap();
    let (_, u, _) = w.sample(256);
    let samples: Vec<[f64; 1]> = u.iter().map(|&x| [x]).collect();
    let q = bailard_flux(&c, 1.03, &samples, 0.0).unwrap();
    let k = c.k(1.03).unwrap();
    let expected = bailard_oscillatory(k, WaveStats::of_waveform(&w, 256).unwrap().u3).unwrap();
    // 1e-14 relative: the zero-mean series makes ⟨|u|²ũ⟩ = ⟨u³⟩ up to round-off of ū ≈ 1e-17.
    assert_relative_eq!(q.total[0], expected, epsilon = 1e-16, max_relative = 1e-14);
    assert_abs_diff_eq!(q.mean[0], 0.0, epsilon = 1e-15);
    assert_eq!(q.slope[0], 0.0);
}

#[test]
fn eq_3_1_vanishes_at_the_eq_2_3_slope() {
    // Zero net flux of eq 3.1 (no mean flow) ⇔ tan β = tan φ ⟨u³⟩/⟨|u|³⟩ = eq 2.3 with φ_r = φ.
    let c = seed_constants(1000.0, 9.81, TAN_PHI_R);
    for phi in [0.0, FRAC_PI_4, 1.2] {
        let w = Waveform::eq_2_1(T, phi, 1.0).unwrap();
        let s = WaveStats::of_waveform(&w, 256).unwrap();
        let tan_beta = bailard_inman_slope(s.u3, s.abs_u3, TAN_PHI_R).unwrap();
        let (_, u, _) = w.sample(256);
        let samples: Vec<[f64; 1]> = u.iter().map(|&x| [x]).collect();
        let q = bailard_flux(&c, 1.0, &samples, tan_beta).unwrap();
        // Cancellation of two terms of size k⟨u³⟩: round-off 1e-13 of the oscillatory term.
        assert!(
            q.total[0].abs() < 1e-13 * q.oscillatory[0].abs().max(1e-3),
            "phi = {phi}: {:?}",
            q
        );
        assert!(
            q.slope[0] < 0.0 || tan_beta == 0.0,
            "uphill slope drives offshore transport"
        );
    }
}

#[test]
fn eq_3_1_steady_current_is_the_mean_term() {
    // u = U: ũ = 0 and ⟨|u|²⟩ū = U³.
    let c = seed_constants(1000.0, 9.81, 0.63);
    let q = bailard_flux(&c, 0.5, &[[0.9]; 10], 0.0).unwrap();
    let k = c.k(0.5).unwrap();
    assert_abs_diff_eq!(q.oscillatory[0], 0.0, epsilon = 1e-15);
    assert_abs_diff_eq!(q.mean[0], k * 0.729, epsilon = 1e-14);
}

#[test]
fn eq_3_1_rotates_with_the_velocity_field() {
    // Flat bed: the flux vector of eq 3.1 is covariant; rotating every velocity sample by θ rotates it.
    let c = seed_constants(1024.76, 9.81, 0.63);
    let w = Waveform::eq_2_1(T, 0.3, 1.0).unwrap();
    let (_, u, _) = w.sample(128);
    let field: Vec<[f64; 2]> = u
        .iter()
        .enumerate()
        .map(|(i, &x)| [x + 0.1, 0.3 * (i as f64 * 0.2).sin() - 0.05])
        .collect();
    let (cos, sin) = (0.7f64.cos(), 0.7f64.sin());
    let rotated: Vec<[f64; 2]> = field
        .iter()
        .map(|v| [cos * v[0] - sin * v[1], sin * v[0] + cos * v[1]])
        .collect();
    let (q, qr) = (
        bailard_flux(&c, 1.0, &field, 0.0).unwrap(),
        bailard_flux(&c, 1.0, &rotated, 0.0).unwrap(),
    );
    for (a, b) in [
        (q.oscillatory, qr.oscillatory),
        (q.mean, qr.mean),
        (q.total, qr.total),
    ] {
        let expected = [cos * a[0] - sin * a[1], sin * a[0] + cos * a[1]];
        // 1e-14 relative: the rotation changes only the summation round-off.
        assert_abs_diff_eq!(b[0], expected[0], epsilon = 1e-14);
        assert_abs_diff_eq!(b[1], expected[1], epsilon = 1e-14);
    }
}

#[test]
fn eq_3_18_branches() {
    let u3 = 0.09; // m³ s⁻³, about eq 2.1 at φ = 0 with U_max = 1 m/s
    let base = SEED_K * u3;
    let q = |a_spike: f64| modified_bailard(SEED_K, u3, a_spike, SEED_K_A, SEED_A_CRIT).unwrap();
    // Below a_crit, and for any negative a_spike (one-sided law): velocity term only.
    for a in [-5.0, 0.0, 0.999] {
        assert_eq!(q(a), base);
    }
    // At a_crit the law is continuous; above, it adds K_a (a_spike − a_crit): 0.07·0.5 = 0.035.
    assert_eq!(q(SEED_A_CRIT), base);
    assert_abs_diff_eq!(q(1.5), 0.072 + 0.035, epsilon = 1e-15);
    assert!(modified_bailard(SEED_K, u3, 1.0, -1.0, 1.0)
        .unwrap_err()
        .to_string()
        .contains("k_a"));
}

#[test]
fn invalid_constants_are_rejected_with_names() {
    let bad = seed_constants(2700.0, 9.81, 0.63);
    assert!(bad.k(1.0).unwrap_err().to_string().contains("rho = 2700"));
    assert!(seed_constants(1000.0, 0.0, 0.63)
        .k(1.0)
        .unwrap_err()
        .to_string()
        .contains("g = 0"));
    assert!(seed_constants(1000.0, 9.81, 0.63)
        .k(-1.0)
        .unwrap_err()
        .to_string()
        .contains("e_b"));
    assert!(bailard_inman_slope(2.0, 1.0, 0.63)
        .unwrap_err()
        .to_string()
        .contains("u3"));
    assert!(bailard_flux::<1>(&seed_constants(1000.0, 9.81, 0.63), 1.0, &[], 0.0).is_err());
}
