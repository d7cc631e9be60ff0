//! Least-squares fits (src/observe/fit.rs) against independent computations.
use surfdem::observe::fit::{least_squares, line, power_law, FitError};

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
