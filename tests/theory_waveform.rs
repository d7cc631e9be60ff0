//! Waveforms (seed eqs 2.1, 3.14) and wave statistics (eqs 3.15, 3.17): checks against closed
//! forms, discrete Fourier analysis, finite differences and the fundamental theorem of calculus.

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};
use surfdem::theory::wave_stats::{self, WaveStats};
use surfdem::theory::waveform::{HarmonicSeries, Waveform};

const T: f64 = 6.0; // seed: T = 6 s for every waveform
const PHIS: [f64; 5] = [0.0, PI / 8.0, FRAC_PI_4, 3.0 * PI / 8.0, FRAC_PI_2];

/// The five waveform kinds with U_max = 1 m/s (the seed's value) at φ = π/4.
fn all_kinds() -> Vec<(&'static str, Waveform)> {
    vec![
        ("eq2.1", Waveform::eq_2_1(T, FRAC_PI_4, 1.0).unwrap()),
        (
            "eq3.14",
            Waveform::eq_3_14_literal(T, FRAC_PI_4, 1.0).unwrap(),
        ),
        ("king", Waveform::king_half_sine(T, 1.0).unwrap()),
        ("sine", Waveform::sine(T, 1.0).unwrap()),
        ("steady", Waveform::steady(T, 0.7).unwrap()),
    ]
}

/// Upper bound of |d^m u/dt^m| for a harmonic series: Σ |A_k| (kω)^m.
fn derivative_bound(s: &HarmonicSeries, m: i32) -> f64 {
    s.amplitudes()
        .iter()
        .enumerate()
        .map(|(k, a)| a.abs() * ((k + 1) as f64 * s.omega()).powi(m))
        .sum()
}

#[test]
fn eq_2_1_max_equals_u_max_by_brute_force_sampling() {
    for phi in PHIS {
        for u_max in [0.5, 1.0, 1.5] {
            let w = Waveform::eq_2_1(T, phi, u_max).unwrap();
            let n = 1 << 20;
            let sampled = (0..n)
                .map(|i| w.velocity(i as f64 * T / n as f64))
                .fold(f64::MIN, f64::max);
            // Near the maximum u = U_max − ½|u''|δt², δt ≤ half a step: sampling misses at most this.
            let dt = T / n as f64;
            let miss = 0.125 * derivative_bound(w.harmonics().unwrap(), 2) * dt * dt;
            let (_, refined) = w.harmonics().unwrap().maximum();
            println!("eq 2.1 phi = {phi:.4}: U_max = {u_max}, refined max = {refined:.15}, sampled max = {sampled:.15}");
            // 1e-12: the refinement is bisection to the last bit of t, so only round-off of u remains.
            assert!(
                (refined - u_max).abs() < 1e-12,
                "refined max {refined} vs U_max {u_max}"
            );
            // The brute-force max lies within the sampling miss below U_max (miss < 1e-10 < 1e-9).
            assert!(sampled <= u_max + 1e-12 && u_max - sampled <= miss + 1e-12);
            assert!((sampled - u_max).abs() < 1e-9);
        }
    }
}

#[test]
fn eq_2_1_fourier_coefficients_are_2_pow_1_minus_k_with_phase_k_minus_1_phi() {
    // Discrete Fourier transform of 64 samples (exact for harmonics < 32): c_k = (2/n) Σ u_i e^{−ikθ_i}
    // equals u₀ 2^{1−k} e^{i(k−1)φ} for eq 2.1.
    for phi in PHIS {
        let w = Waveform::eq_2_1(T, phi, 1.0).unwrap();
        let n = 64;
        let (_, u, _) = w.sample(n);
        let coeff = |k: usize| {
            let (mut re, mut im) = (0.0, 0.0);
            for (i, ui) in u.iter().enumerate() {
                let th = TAU * (k * i) as f64 / n as f64;
                re += 2.0 * ui * th.cos() / n as f64;
                im -= 2.0 * ui * th.sin() / n as f64;
            }
            (re, im)
        };
        let (u0, _) = coeff(1);
        for k in 1..=8usize {
            let (re, im) = coeff(k);
            let (amp, phase) = if k <= 5 {
                (u0 * 0.5f64.powi(k as i32 - 1), (k - 1) as f64 * phi)
            } else {
                (0.0, 0.0)
            };
            // 1e-12: the DFT of a trigonometric polynomial is exact up to the round-off of 64 sums.
            assert!(
                (re - amp * phase.cos()).abs() < 1e-12 && (im - amp * phase.sin()).abs() < 1e-12,
                "k = {k}, phi = {phi}"
            );
        }
    }
}

#[test]
fn eq_3_14_literal_acceleration_is_a_positive_multiple_of_the_forcing() {
    // F(t) = Σ_{i=0..4} 2^{−i} sin((i+1)ωt + iφ), written here independently of the library.
    for phi in PHIS {
        let w = Waveform::eq_3_14_literal(T, phi, 1.0).unwrap();
        let forcing = |t: f64| {
            (0..5)
                .map(|i| 0.5f64.powi(i) * ((i + 1) as f64 * TAU * t / T + i as f64 * phi).sin())
                .sum::<f64>()
        };
        let (t_ref, _) = (0..600)
            .map(|i| i as f64 * 0.01)
            .map(|t| (t, forcing(t).abs()))
            .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        let c = w.acceleration(t_ref) / forcing(t_ref);
        assert!(c > 0.0);
        for i in 0..997 {
            let t = i as f64 * T / 997.0;
            // 1e-12 relative to the peak acceleration: both sides are the same trigonometric sum.
            assert!(
                (w.acceleration(t) - c * forcing(t)).abs() < 1e-12 * c * 2.0,
                "phi = {phi}, t = {t}"
            );
        }
        let (_, u, _) = w.sample(64);
        assert!(
            wave_stats::mean(&u).unwrap().abs() < 1e-15,
            "zero-mean velocity"
        );
        assert!((w.harmonics().unwrap().maximum().1 - 1.0).abs() < 1e-12);
    }
}

#[test]
fn acceleration_matches_central_difference_of_velocity() {
    let h = 1e-5;
    for (name, w) in all_kinds() {
        for i in 0..240 {
            let t = 0.013 + i as f64 * T / 240.0;
            let tau = t.rem_euclid(T);
            if name == "king" && (tau < 2.0 * h || (tau - T / 2.0).abs() < 2.0 * h) {
                continue; // du/dt jumps at the ends of the pulse
            }
            let fd = (w.velocity(t + h) - w.velocity(t - h)) / (2.0 * h);
            // Central-difference error h²/6 |u'''| ≤ 1.7e-11 · 20 m s⁻⁴ ≈ 3e-10, plus round-off 1e-16/h ≈ 1e-11.
            assert!(
                (fd - w.acceleration(t)).abs() < 1e-8,
                "{name} at t = {t}: {fd} vs {}",
                w.acceleration(t)
            );
        }
    }
}

#[test]
fn king_half_sine_pulse_shape() {
    let w = Waveform::king_half_sine(T, 1.1).unwrap();
    assert_eq!(w.velocity(0.0), 0.0);
    assert!((w.velocity(T / 4.0) - 1.1).abs() < 1e-15);
    assert_eq!(w.velocity(0.75 * T), 0.0);
    assert!(
        (w.velocity(T / 4.0 + 3.0 * T) - 1.1).abs() < 1e-12,
        "periodic"
    );
    assert_eq!(w.acceleration(0.6 * T), 0.0);
}

/// The continuous reading of King's waves (seed §3.3.2, spec/waveforms.md): u = U sin ωt in
/// both halves, so a rest start is at t = 0 and the second half is the offshore mirror of
/// the first. Tolerances: a few ulps of U (sin is correctly rounded to within 1 ulp).
#[test]
fn sine_is_one_harmonic_with_zero_upcrossing_at_zero() {
    let (u, w) = (1.1, Waveform::sine(T, 1.1).unwrap());
    let omega = TAU / T;
    assert_eq!(w.velocity(0.0), 0.0);
    assert_eq!(w.zero_upcrossing(), Some(0.0));
    for i in 0..97 {
        let t = T * i as f64 / 97.0;
        assert!(
            (w.velocity(t) - u * (omega * t).sin()).abs() < 1e-15,
            "u at {t}"
        );
        assert!(
            (w.acceleration(t) - u * omega * (omega * t).cos()).abs() < 1e-14,
            "a at {t}"
        );
        assert!(
            (w.velocity(t + 0.5 * T) + w.velocity(t)).abs() < 1e-14,
            "odd half at {t}"
        );
    }
    assert!((w.velocity(T / 4.0) - u).abs() < 1e-15);
    assert!(Waveform::sine(0.0, 1.0).is_err() && Waveform::sine(T, -1.0).is_err());
}

/// ⟨u³⟩ of u = Σ A_k cos(kθ + p_k) from its Fourier coefficients: writing each cosine as two
/// exponentials, only triples with j + l = m survive the average, giving
/// ⟨u³⟩ = (3/4) Σ_{j,l ≥ 1, j+l ≤ n} A_j A_l A_{j+l} cos(p_j + p_l − p_{j+l}) (checked with sympy).
fn u3_closed_form(amplitudes: &[f64], phases: &[f64]) -> f64 {
    let n = amplitudes.len();
    let mut sum = 0.0;
    for j in 1..=n {
        for l in 1..=n - j {
            let m = j + l;
            sum += amplitudes[j - 1]
                * amplitudes[l - 1]
                * amplitudes[m - 1]
                * (phases[j - 1] + phases[l - 1] - phases[m - 1]).cos();
        }
    }
    0.75 * sum
}

#[test]
fn eq_2_1_u3_matches_triple_product_closed_form() {
    for phi in PHIS {
        let w = Waveform::eq_2_1(T, phi, 1.0).unwrap();
        let u0 = w.harmonics().unwrap().amplitudes()[0];
        let amps: Vec<f64> = (0..5).map(|i| u0 * 0.5f64.powi(i)).collect();
        let phases: Vec<f64> = (0..5).map(|i| i as f64 * phi).collect();
        let expected = u3_closed_form(&amps, &phases);
        let s = WaveStats::of_waveform(&w, 128).unwrap();
        println!(
            "eq 2.1 phi = {phi:.4}: <u^3> sampled = {:.15e}, closed form = {expected:.15e}",
            s.u3
        );
        // 1e-10 relative (1e-15 absolute at φ = π/2 where both vanish): 128 samples integrate the
        // degree-15 polynomial u³ exactly, leaving round-off.
        assert!((s.u3 - expected).abs() <= 1e-10 * expected.abs() + 1e-15);
    }
}

#[test]
fn sawtooth_phi_pi_2_odd_moments_vanish_while_a_spike_is_positive() {
    // Symmetry: with θ = ωt, eq 2.1 at φ = π/2 obeys u(−θ) = −u(θ − π) because
    // cos(−kθ + (k−1)π/2) = −cos(k(θ−π) + (k−1)π/2 ) for every k (ks = −kπ). So the values of u over
    // a period are symmetric about 0 and every odd moment vanishes; the acceleration obeys
    // a(−θ) = +a(θ − π) instead, so its odd moments need not vanish.
    let w = Waveform::eq_2_1(T, FRAC_PI_2, 1.0).unwrap();
    let (dt, u, a) = w.sample(256);
    let s = WaveStats::from_samples(&u, &a, dt).unwrap();
    let u5 = u.iter().map(|x| x.powi(5)).sum::<f64>() / u.len() as f64;
    println!(
        "sawtooth: <u> = {:e}, <u^3> = {:e}, <u^5> = {u5:e}, a_spike = {:?}",
        s.mean, s.u3, s.a_spike
    );
    // 1e-14: round-off of a 256-term mean of numbers of magnitude ≤ 1.
    for odd in [s.mean, s.u3, u5, s.velocity_skewness.unwrap()] {
        assert!(odd.abs() < 1e-14);
    }
    assert!(
        s.a_spike.unwrap() > 1.0,
        "sawtooth a_spike is large and positive"
    );
    assert!((s.u3 / s.abs_u3).abs() < 1e-14);
}

#[test]
fn king_half_sine_moments_match_closed_forms() {
    // u = U sin(ωt) on half the period: ⟨u⟩ = U/π, ⟨u³⟩ = ⟨|u|³⟩ = (1/2π)·U³·(4/3) = 2U³/(3π).
    let u_max = 1.1;
    let w = Waveform::king_half_sine(T, u_max).unwrap();
    let n = 1 << 14;
    let s = WaveStats::of_waveform(&w, n).unwrap();
    // Euler–Maclaurin: the periodic trapezoid rule errs by (dt²/12)·Σ|jump of f'|/T where f' jumps
    // at the pulse ends (u' jumps by Uω twice; (u³)' does not jump since u = 0 there). Factor 2 margin.
    let dt = T / n as f64;
    let tol_mean = 2.0 * dt * dt / 12.0 * 2.0 * u_max * TAU / T / T;
    println!(
        "king: <u> = {:.12}, <u^3> = {:.12}, impulse = {:?}",
        s.mean, s.u3, s.impulse
    );
    assert!((s.mean - u_max / PI).abs() < tol_mean);
    let u3 = 2.0 * u_max.powi(3) / (3.0 * PI);
    assert!((s.u3 - u3).abs() < tol_mean && (s.abs_u3 - u3).abs() < tol_mean);
    // Eq 3.15: the acceleration lobe is [0, T/4] and the impulse the whole rise 0 → U_max.
    let imp = s.impulse.unwrap();
    assert!(imp.t_up.abs() < 1e-12 && (imp.t_down - T / 4.0).abs() < 1e-12);
    assert!((imp.value - u_max).abs() < 1e-12);
}

#[test]
fn eq_3_15_waveform_impulse_equals_velocity_jump() {
    // Fundamental theorem: ∫ a dt over [t_up, t_down] = u(t_down) − u(t_up), with the integral done by
    // quadrature of a(t) and u from the analytic series.
    let mut cases: Vec<Waveform> = PHIS
        .iter()
        .map(|&phi| Waveform::eq_2_1(T, phi, 1.0).unwrap())
        .collect();
    cases.extend(
        PHIS.iter()
            .map(|&phi| Waveform::eq_3_14_literal(T, phi, 1.0).unwrap()),
    );
    for w in cases {
        let imp = wave_stats::waveform_impulse(&w, 1024).unwrap().unwrap();
        let jump = w.velocity(imp.t_down) - w.velocity(imp.t_up);
        println!(
            "impulse {:.12} m/s on [{:.6}, {:.6}] s, velocity jump {jump:.12}",
            imp.value, imp.t_up, imp.t_down
        );
        // 1e-9 (task): Gauss–Legendre on 256 panels is exact to round-off for five harmonics.
        assert!((imp.value - jump).abs() < 1e-9);
        // The limits are acceleration zero crossings (1e-9 m/s²: bisected to the last bit of t).
        assert!(w.acceleration(imp.t_up).abs() < 1e-9 && w.acceleration(imp.t_down).abs() < 1e-9);
        assert!(
            imp.t_up >= 0.0 && imp.t_up < T && imp.t_down > imp.t_up && imp.t_down < imp.t_up + T
        );
        // The lobe contains the largest acceleration of a dense sample.
        let (dt, _, a) = w.sample(4096);
        let i_max = (0..a.len()).max_by(|&i, &j| a[i].total_cmp(&a[j])).unwrap();
        let t_max = i_max as f64 * dt;
        assert!(
            (imp.t_up..=imp.t_down).contains(&t_max)
                || (imp.t_up..=imp.t_down).contains(&(t_max + T))
        );
    }
}

#[test]
fn eq_3_15_sampled_impulse_converges_to_waveform_impulse() {
    for phi in PHIS {
        let w = Waveform::eq_2_1(T, phi, 1.0).unwrap();
        let exact = wave_stats::waveform_impulse(&w, 1024).unwrap().unwrap();
        let n = 4096;
        let (dt, _, a) = w.sample(n);
        let sampled = wave_stats::impulse(&a, dt).unwrap().unwrap();
        // Trapezoid error ≤ (length) dt² max|a''|/12; doubled for the interpolated end segments.
        let tol = 2.0 * T * dt * dt * derivative_bound(w.harmonics().unwrap(), 3) / 12.0;
        assert!(
            (sampled.value - exact.value).abs() < tol,
            "phi = {phi}: {} vs {}",
            sampled.value,
            exact.value
        );
        assert!(
            (sampled.t_up - exact.t_up).abs() < 1e-4
                && (sampled.t_down - exact.t_down).abs() < 1e-4
        );
    }
}

#[test]
fn periodic_derivative_is_second_order() {
    let w = Waveform::eq_2_1(T, 0.3, 1.0).unwrap();
    let (dt, u, a) = w.sample(2000);
    let d = wave_stats::periodic_derivative(&u, dt).unwrap();
    // Central difference error ≤ dt²/6 max|u'''|.
    let tol = dt * dt / 6.0 * derivative_bound(w.harmonics().unwrap(), 3);
    assert!(d.iter().zip(&a).all(|(x, y)| (x - y).abs() <= tol));
}

#[test]
fn steady_flow_statistics() {
    let s = WaveStats::of_waveform(&Waveform::steady(T, -0.7).unwrap(), 64).unwrap();
    assert!(
        (s.mean + 0.7).abs() < 1e-15
            && (s.u3 + 0.343).abs() < 1e-15
            && (s.abs_u3 - 0.343).abs() < 1e-15
    );
    assert_eq!(
        (
            s.velocity_skewness,
            s.acceleration_skewness,
            s.a_spike,
            s.impulse
        ),
        (None, None, None, None)
    );
}

#[test]
fn invalid_parameters_are_errors_naming_the_parameter() {
    assert_eq!(
        Waveform::eq_2_1(-1.0, 0.0, 1.0).unwrap_err().to_string(),
        "period = -1 s is out of range: allowed finite and > 0"
    );
    assert!(Waveform::eq_2_1(f64::NAN, 0.0, 1.0)
        .unwrap_err()
        .to_string()
        .contains("period"));
    assert!(Waveform::eq_3_14_literal(6.0, 0.0, -1.0)
        .unwrap_err()
        .to_string()
        .contains("u_max"));
    assert!(Waveform::eq_2_1(6.0, f64::INFINITY, 1.0)
        .unwrap_err()
        .to_string()
        .contains("phi"));
    assert!(Waveform::king_half_sine(0.0, 1.0).is_err());
    assert!(Waveform::steady(6.0, f64::NAN).is_err());
    assert!(HarmonicSeries::new(6.0, vec![1.0], vec![]).is_err());
    assert!(wave_stats::mean(&[])
        .unwrap_err()
        .to_string()
        .contains("empty"));
    assert!(wave_stats::impulse(&[1.0, -1.0], 0.0)
        .unwrap_err()
        .to_string()
        .contains("dt"));
    assert!(WaveStats::from_samples(&[1.0], &[1.0, 2.0], 1.0).is_err());
    assert!(WaveStats::of_waveform(&Waveform::steady(6.0, 1.0).unwrap(), 3).is_err());
    assert!(wave_stats::mean_cube(&[1.0, f64::NAN]).is_err());
}

fn random_series() -> impl Strategy<Value = HarmonicSeries> {
    (
        1.0..20.0f64,
        prop::collection::vec((-1.0..1.0f64, 0.0..TAU), 1..=5),
    )
        .prop_map(|(period, terms)| {
            HarmonicSeries::new(
                period,
                terms.iter().map(|t| t.0).collect(),
                terms.iter().map(|t| t.1).collect(),
            )
            .unwrap()
        })
}

proptest! {
    #![proptest_config(Config { cases: 256, failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("regressions"))), ..Config::default() })]

    /// Seed §3.4.2: a_spike = ⟨a²⟩^{1/2} a_skew, for signed a with ⟨a⟩ = 0 (one full period).
    #[test]
    fn eq_3_17_a_spike_identity_for_random_waveforms(series in random_series()) {
        let w = Waveform::series(series).unwrap();
        let (_, _, a) = w.sample(256);
        let rms = (a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64).sqrt();
        prop_assume!(rms > 1e-6);
        let spike = wave_stats::a_spike(&a).unwrap().unwrap();
        let skew = wave_stats::skewness(&a).unwrap().unwrap();
        // 1e-10 of the rms acceleration: only round-off separates the two sides.
        prop_assert!((spike - rms * skew).abs() <= 1e-10 * rms, "{} vs {}", spike, rms * skew);
    }

    /// The refined maximum of a random series is never below a dense sample and attained by u.
    #[test]
    fn refined_maximum_dominates_samples(series in random_series()) {
        let (t_max, u_max) = series.maximum();
        let period = TAU / series.omega();
        let sampled = (0..4096).map(|i| series.velocity(i as f64 * period / 4096.0)).fold(f64::MIN, f64::max);
        // 1e-12: bisection leaves only round-off of u.
        prop_assert!(u_max >= sampled - 1e-12);
        // 1e-12: wrapping t_max into [0, T) changes the cosine arguments by round-off.
        prop_assert!((series.velocity(t_max) - u_max).abs() < 1e-12 && (0.0..period).contains(&t_max));
    }
}

/// The first zero up-crossing of u, by brute force: the first of 10⁶ samples where u
/// goes from ≤ 0 to > 0 (accurate to T/10⁶).
fn brute_upcrossing(w: &Waveform) -> Option<f64> {
    const N: usize = 1_000_000;
    let t = |i: usize| w.period() * i as f64 / N as f64;
    (0..N)
        .find(|&i| w.velocity(t(i)) <= 0.0 && w.velocity(t(i + 1)) > 0.0)
        .map(|i| t(i + 1))
}

/// `Waveform::zero_upcrossing` (the rest start, spec/scene.md): for every eq 2.1 and
/// eq 3.14 phase, u(t₀) = 0 to round-off, u rises through it, and it is the first
/// up-crossing a 10⁶-sample scan finds; King's pulse starts at 0; a non-zero steady flow
/// has none.
#[test]
fn zero_upcrossing_is_the_first_rising_zero_of_u() {
    for &phi in &PHIS {
        for w in [
            Waveform::eq_2_1(T, phi, 1.0).unwrap(),
            Waveform::eq_3_14_literal(T, phi, 1.0).unwrap(),
        ] {
            let t0 = w.zero_upcrossing().unwrap();
            // Bisection to adjacent floats: |u| <= |du/dt| * 2 ulp(t) ≈ 1e-15 m/s.
            assert!(
                w.velocity(t0).abs() < 1e-12,
                "phi {phi}: u(t0) = {}",
                w.velocity(t0)
            );
            assert!(w.acceleration(t0) > 0.0, "phi {phi}: u must rise at t0");
            let brute = brute_upcrossing(&w).unwrap();
            assert!((t0 - brute).abs() <= T / 1e6, "phi {phi}: {t0} vs {brute}");
        }
    }
    assert_eq!(
        Waveform::king_half_sine(T, 1.1).unwrap().zero_upcrossing(),
        Some(0.0)
    );
    assert_eq!(Waveform::steady(T, 0.7).unwrap().zero_upcrossing(), None);
    assert_eq!(
        Waveform::steady(T, 0.0).unwrap().zero_upcrossing(),
        Some(0.0)
    );
}
