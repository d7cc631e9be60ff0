//! Least-squares fits (faer's Householder QR), used to measure convergence orders
//! and to fit transport laws such as eq 3.18 to simulated fluxes.

use faer::prelude::*;
use faer::Mat;

/// Why a fit cannot be made.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum FitError {
    #[error("a fit needs at least {needed} points, got {got}")]
    TooFewPoints { needed: usize, got: usize },
    #[error("x and y have different lengths ({x} and {y})")]
    LengthMismatch { x: usize, y: usize },
    #[error("a power-law fit needs x > 0 and y > 0; point {index} is ({x}, {y})")]
    NotPositive { index: usize, x: f64, y: f64 },
    #[error("the design matrix is rank deficient (all x equal?)")]
    RankDeficient,
}

/// Coefficients c minimising ‖A c − y‖₂, where column j of A is `columns[j]`.
pub fn least_squares(columns: &[&[f64]], y: &[f64]) -> Result<Vec<f64>, FitError> {
    let (m, n) = (y.len(), columns.len());
    if m < n {
        return Err(FitError::TooFewPoints { needed: n, got: m });
    }
    if let Some(c) = columns.iter().find(|c| c.len() != m) {
        return Err(FitError::LengthMismatch { x: c.len(), y: m });
    }
    let a = Mat::<f64>::from_fn(m, n, |i, j| columns[j][i]);
    let b = Mat::<f64>::from_fn(m, 1, |i, _| y[i]);
    let qr = a.qr();
    // Householder QR: R's diagonal vanishes (relative to the column norms) iff A is rank deficient.
    let r = qr.R();
    let scale = (0..n).map(|j| a.col(j).norm_l2()).fold(0.0, f64::max);
    if (0..n).any(|j| r[(j, j)].abs() <= 1e-12 * scale) {
        return Err(FitError::RankDeficient);
    }
    let x = qr.solve_lstsq(&b);
    Ok((0..n).map(|j| x[(j, 0)]).collect())
}

/// A straight line y = intercept + slope·x.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    pub intercept: f64,
    pub slope: f64,
}

/// Least-squares straight line through (x, y).
pub fn line(x: &[f64], y: &[f64]) -> Result<Line, FitError> {
    if x.len() != y.len() {
        return Err(FitError::LengthMismatch {
            x: x.len(),
            y: y.len(),
        });
    }
    let ones = vec![1.0; x.len()];
    let c = least_squares(&[&ones, x], y)?;
    Ok(Line {
        intercept: c[0],
        slope: c[1],
    })
}

/// A power law y = prefactor·x^exponent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerLaw {
    pub prefactor: f64,
    pub exponent: f64,
}

/// Power law fitted as a straight line in log–log coordinates. With x = time
/// step and y = error, `exponent` is the measured order of convergence.
pub fn power_law(x: &[f64], y: &[f64]) -> Result<PowerLaw, FitError> {
    if x.len() != y.len() {
        return Err(FitError::LengthMismatch {
            x: x.len(),
            y: y.len(),
        });
    }
    if let Some(i) = (0..x.len()).find(|&i| !(x[i] > 0.0 && y[i] > 0.0)) {
        return Err(FitError::NotPositive {
            index: i,
            x: x[i],
            y: y[i],
        });
    }
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let l = line(&lx, &ly)?;
    Ok(PowerLaw {
        prefactor: l.intercept.exp(),
        exponent: l.slope,
    })
}
