//! Least-squares fits (src/observe/fit.rs) against independent computations.
use surfdem::observe::fit::{least_squares, line, power_law, scaled_threshold, FitError};

/// Closed-form normal equations for a straight line, written independently of faer.
fn normal_equation_line(x: &[f64], y: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let (sx, sy) = (x.iter().sum::<f64>(), y.iter().sum::<f64>());
    let sxx: f64 = x.iter().map(|v| v * v).sum();
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| a * b).sum();
    let slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    ((sy - slope * sx) / n, slope)
}

#[test]
fn line_matches_normal_equations_on_noisy_data() {
    // Deterministic "noise" from a fixed irrational sequence.
    let x: Vec<f64> = (0..20).map(|i| i as f64 * 0.37).collect();
    let y: Vec<f64> = x
        .iter()
        .enumerate()
        .map(|(i, v)| 1.5 - 0.8 * v + ((i as f64) * 2.399).sin() * 0.1)
        .collect();
    let fit = line(&x, &y).unwrap();
    let (c0, c1) = normal_equation_line(&x, &y);
    // Both are backward stable on this well-conditioned problem: agreement to ~1e-13.
    assert!(
        (fit.intercept - c0).abs() < 1e-12,
        "{} vs {c0}",
        fit.intercept
    );
    assert!((fit.slope - c1).abs() < 1e-12, "{} vs {c1}", fit.slope);
}

#[test]
fn power_law_recovers_exact_order() {
    let dt = [1e-3, 5e-4, 2.5e-4, 1.25e-4];
    let err: Vec<f64> = dt.iter().map(|h| 3.0 * h * h).collect();
    let p = power_law(&dt, &err).unwrap();
    // Exact data: only round-off in the logarithms remains.
    assert!((p.exponent - 2.0).abs() < 1e-10, "{}", p.exponent);
    assert!((p.prefactor - 3.0).abs() < 1e-8, "{}", p.prefactor);
}

#[test]
fn quadratic_fit_with_three_columns() {
    let x: Vec<f64> = (0..10).map(|i| i as f64).collect();
    let x2: Vec<f64> = x.iter().map(|v| v * v).collect();
    let ones = vec![1.0; 10];
    let y: Vec<f64> = x.iter().map(|v| 2.0 - v + 0.5 * v * v).collect();
    let c = least_squares(&[&ones, &x, &x2], &y).unwrap();
    for (got, want) in c.iter().zip([2.0, -1.0, 0.5]) {
        assert!((got - want).abs() < 1e-10, "{got} vs {want}");
    }
}

#[test]
fn bad_input_is_reported() {
    assert_eq!(
        line(&[1.0], &[1.0, 2.0]),
        Err(FitError::LengthMismatch { x: 1, y: 2 })
    );
    assert_eq!(
        line(&[2.0, 2.0, 2.0], &[1.0, 2.0, 3.0]),
        Err(FitError::RankDeficient)
    );
    assert!(matches!(
        power_law(&[1.0, -1.0], &[1.0, 1.0]),
        Err(FitError::NotPositive { index: 1, .. })
    ));
    assert_eq!(
        line(&[1.0], &[1.0]),
        Err(FitError::TooFewPoints { needed: 2, got: 1 })
    );
}

mod with_errors {
    //! Coefficient covariances, zero crossings and the eq 3.18 fit (src/observe/fit.rs).
    use surfdem::observe::fit::{eq_3_18, estimate, zero_crossing};

    /// x = 0..10, y = 1 + 2x plus a fixed ±0.1 zig-zag (not fitted by the line).
    fn zigzag() -> (Vec<f64>, Vec<f64>) {
        let x: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let y = x
            .iter()
            .enumerate()
            .map(|(i, &x)| 1.0 + 2.0 * x + if i % 2 == 0 { 0.1 } else { -0.1 })
            .collect();
        (x, y)
    }

    #[test]
    fn line_covariance_is_the_textbook_one() {
        // var b = s²/Sxx, var a = s² (1/n + x̄²/Sxx), cov(a, b) = −x̄ s²/Sxx, s² = RSS/(n − 2),
        // computed here from sums (an independent route from the QR); 1e-12 relative.
        let (x, y) = zigzag();
        let ones = vec![1.0; x.len()];
        let e = estimate(&[&ones, &x], &y).unwrap();
        let n = x.len() as f64;
        let xm = x.iter().sum::<f64>() / n;
        let ym = y.iter().sum::<f64>() / n;
        let sxx: f64 = x.iter().map(|v| (v - xm).powi(2)).sum();
        let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - xm) * (b - ym)).sum();
        let b = sxy / sxx;
        let a = ym - b * xm;
        let rss: f64 = x
            .iter()
            .zip(&y)
            .map(|(xi, yi)| (yi - a - b * xi).powi(2))
            .sum();
        let s2 = rss / (n - 2.0);
        let close = |got: f64, want: f64| (got - want).abs() <= 1e-12 * want.abs().max(1e-300);
        assert!(close(e.coefficients[0], a) && close(e.coefficients[1], b));
        assert!(close(e.covariance[1][1], s2 / sxx), "{:?}", e.covariance);
        assert!(close(e.covariance[0][0], s2 * (1.0 / n + xm * xm / sxx)));
        assert!(close(e.covariance[0][1], -xm * s2 / sxx));
        assert_eq!(e.dof, 8);
        assert!(
            estimate(&[&ones[..2], &x[..2]], &y[..2]).is_err(),
            "2 points, 2 unknowns"
        );
    }

    #[test]
    fn zero_crossing_and_its_delta_method_error() {
        // y = 1 + 2x crosses at −0.5; with the zig-zag the line moves slightly, and the
        // error is gᵀCg with g = (−1/b, a/b²) from the textbook covariance above.
        let (x, y) = zigzag();
        let c = zero_crossing(&x, &y).unwrap();
        let (a, b) = (c.line.intercept, c.line.slope);
        assert!((c.x0 + a / b).abs() < 1e-15);
        assert!((c.x0 + 0.5).abs() < 0.05, "{}", c.x0);
        let ones = vec![1.0; x.len()];
        let e = estimate(&[&ones, &x], &y).unwrap();
        let g = [-1.0 / b, a / (b * b)];
        let var = g[0] * g[0] * e.covariance[0][0]
            + 2.0 * g[0] * g[1] * e.covariance[0][1]
            + g[1] * g[1] * e.covariance[1][1];
        assert!((c.standard_error / var.sqrt() - 1.0).abs() < 1e-12);
        assert!(c.standard_error > 0.0);
        // An exact line: no scatter, no error.
        let exact: Vec<f64> = x.iter().map(|v| 2.0 * (v - 0.1)).collect();
        let c = zero_crossing(&x, &exact).unwrap();
        assert!(
            (c.x0 - 0.1).abs() < 1e-13 && c.standard_error < 1e-12,
            "{c:?}"
        );
    }

    /// Runs of eq 3.18 with k = 0.8, K_a = 0.07, a_crit = 1 (the seed's values) and a_spike
    /// spanning [0, 2], so the profiling grid (step 0.001) holds a_crit exactly.
    fn seed_runs(wobble: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let a: Vec<f64> = (0..12).map(|i| 2.0 * i as f64 / 11.0).collect();
        let u3: Vec<f64> = (0..12)
            .map(|i| 0.02 + 0.01 * ((i * 7) % 12) as f64)
            .collect();
        let q = (0..12)
            .map(|i| {
                let sign = if i % 3 == 0 { 1.0 } else { -0.5 };
                0.8 * u3[i] + 0.07 * (a[i] - 1.0).max(0.0) + wobble * sign
            })
            .collect();
        (u3, a, q)
    }

    #[test]
    fn eq_3_18_fit_recovers_the_seed_parameters() {
        let (u3, a, q) = seed_runs(0.0);
        let f = eq_3_18(&u3, &a, &q).unwrap();
        // Exact data, a_crit on the grid: the hinge and the two slopes come back to round-off.
        assert!((f.a_crit - 1.0).abs() < 1e-12, "{f:?}");
        assert!(
            (f.k - 0.8).abs() < 1e-10 && (f.k_a - 0.07).abs() < 1e-10,
            "{f:?}"
        );
        // A ±1e-3 kg m⁻¹ s⁻¹ wobble: the estimates stay within 3 standard errors of the truth.
        let (u3, a, q) = seed_runs(1e-3);
        let f = eq_3_18(&u3, &a, &q).unwrap();
        for (got, want, se) in [
            (f.k, 0.8, f.standard_errors[0]),
            (f.k_a, 0.07, f.standard_errors[1]),
            (f.a_crit, 1.0, f.standard_errors[2]),
        ] {
            assert!(
                se > 0.0 && (got - want).abs() < 3.0 * se,
                "{got} vs {want} ± {se}: {f:?}"
            );
        }
        assert_eq!(f.dof, 9);
        assert!(eq_3_18(&u3[..3], &a[..3], &q[..3]).is_err());
    }
}

/// A thresholded power law R_i(c) = (x_i − c)^1.65 (0 below c), the shape of Ribberink's form.
fn thresholded(x: &[f64], c: f64) -> Result<Vec<f64>, String> {
    Ok(x.iter().map(|&v| (v - c).max(0.0).powf(1.65)).collect())
}

/// Data exactly 2 R(0.1): the profile finds c = 0.1 and s = 2 with zero misfit, and every
/// point's data over fit is 1. The range [0.0213, 0.3] puts 0.1 between two scan values
/// (0.0213 + 79.1 steps), so the golden-section search must find it.
#[test]
fn scaled_threshold_recovers_an_exact_threshold_and_scale() {
    let x = [0.3, 0.45, 0.6, 0.8, 1.0];
    let y: Vec<f64> = thresholded(&x, 0.1)
        .unwrap()
        .iter()
        .map(|r| 2.0 * r)
        .collect();
    let f = scaled_threshold(&y, (0.0213, 0.3), None, |c| thresholded(&x, c)).unwrap();
    // The golden-section search stops at 1e-9 of the range: c to ~3e-10; s and the
    // misfit follow to the same order.
    assert!((f.threshold - 0.1).abs() < 1e-8, "{f:?}");
    assert!((f.scale - 2.0).abs() < 1e-7, "{f:?}");
    assert!(f.relative_rms < 1e-7, "{f:?}");
    assert!(
        f.data_over_fit.iter().all(|r| (r - 1.0).abs() < 1e-7),
        "{f:?}"
    );
    // With the scale held at 1 the threshold moves down to make up the factor 2.
    let held = scaled_threshold(&y, (0.0, 0.3), Some(1.0), |c| thresholded(&x, c)).unwrap();
    assert_eq!(held.scale, 1.0);
    assert!(held.threshold < 0.1 && held.relative_rms > 0.0, "{held:?}");
}

/// The scale at a threshold-free reference, by hand: R = (1, 2), y = (1, 1): q = (1, 2),
/// s = Σq / Σq² = 3/5, misfit rms(1 − 0.6, 1 − 1.2) = √0.1; data over fit 1/0.6, 1/1.2.
#[test]
fn scaled_threshold_scale_and_misfit_by_hand() {
    let f = scaled_threshold(&[1.0, 1.0], (0.0, 1.0), None, |_| Ok(vec![1.0, 2.0])).unwrap();
    assert!((f.scale - 0.6).abs() < 1e-15, "{f:?}");
    assert!((f.relative_rms - 0.1f64.sqrt()).abs() < 1e-15, "{f:?}");
    assert!((f.data_over_fit[0] - 1.0 / 0.6).abs() < 1e-14);
    assert!((f.data_over_fit[1] - 1.0 / 1.2).abs() < 1e-14);
}

#[test]
fn scaled_threshold_refuses_bad_input() {
    let r = |_| Ok(vec![1.0]);
    assert_eq!(
        scaled_threshold(&[1.0], (0.0, 1.0), None, r),
        Err(FitError::TooFewPoints { needed: 2, got: 1 })
    );
    let e = scaled_threshold(&[1.0, 0.0], (0.0, 1.0), None, |_| Ok(vec![1.0, 1.0]));
    assert_eq!(e, Err(FitError::NotPositiveData { index: 1, y: 0.0 }));
    let e = scaled_threshold(&[1.0, 1.0], (0.0, 1.0), None, |_| Err("no curve".into()));
    assert_eq!(e, Err(FitError::Reference("no curve".into())));
}
