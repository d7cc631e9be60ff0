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
    #[error("a fit on the relative misfit needs y > 0; point {index} is {y}")]
    NotPositiveData { index: usize, y: f64 },
    #[error("the reference curve: {0}")]
    Reference(String),
}

/// Coefficients c minimising ‖A c − y‖₂, where column j of A is `columns[j]`.
pub fn least_squares(columns: &[&[f64]], y: &[f64]) -> Result<Vec<f64>, FitError> {
    Ok(solve(columns, y)?.0)
}

/// [`least_squares`]' coefficients and the n × n factor R of A = QR (Householder, faer).
fn solve(columns: &[&[f64]], y: &[f64]) -> Result<(Vec<f64>, Mat<f64>), FitError> {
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
    let r = Mat::<f64>::from_fn(n, n, |i, j| r[(i, j)]);
    Ok(((0..n).map(|j| x[(j, 0)]).collect(), r))
}

fn same_length(x: &[f64], y: &[f64]) -> Result<(), FitError> {
    if x.len() != y.len() {
        return Err(FitError::LengthMismatch {
            x: x.len(),
            y: y.len(),
        });
    }
    Ok(())
}

/// A straight line y = intercept + slope·x.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    pub intercept: f64,
    pub slope: f64,
}

/// Least-squares straight line through (x, y).
pub fn line(x: &[f64], y: &[f64]) -> Result<Line, FitError> {
    same_length(x, y)?;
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
    same_length(x, y)?;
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

/// Least-squares coefficients with their covariance s² (AᵀA)⁻¹, s² = RSS / (m − n).
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    pub coefficients: Vec<f64>,
    /// Row-major n × n covariance of the coefficients.
    pub covariance: Vec<Vec<f64>>,
    /// Degrees of freedom m − n of s².
    pub dof: usize,
}

impl Estimate {
    /// Standard error of coefficient j.
    pub fn standard_error(&self, j: usize) -> f64 {
        self.covariance[j][j].sqrt()
    }
}

/// [`least_squares`] with the coefficients' covariance; needs m > n points.
pub fn estimate(columns: &[&[f64]], y: &[f64]) -> Result<Estimate, FitError> {
    let (m, n) = (y.len(), columns.len());
    if m <= n {
        return Err(FitError::TooFewPoints {
            needed: n + 1,
            got: m,
        });
    }
    let (c, r) = solve(columns, y)?;
    let rss: f64 = (0..m)
        .map(|i| {
            let fit: f64 = (0..n).map(|j| c[j] * columns[j][i]).sum();
            (y[i] - fit).powi(2)
        })
        .sum();
    let s2 = rss / (m - n) as f64;
    // (AᵀA)⁻¹ = R⁻¹ R⁻ᵀ from the QR factor R (upper triangular, n × n).
    // Column k of R⁻¹ by back substitution of R x = e_k (zero below row k).
    let mut r_inv_cols = vec![vec![0.0; n]; n];
    for (k, col) in r_inv_cols.iter_mut().enumerate() {
        for i in (0..=k).rev() {
            let rhs = if i == k { 1.0 } else { 0.0 };
            let sum: f64 = (i + 1..=k).map(|j| r[(i, j)] * col[j]).sum();
            col[i] = (rhs - sum) / r[(i, i)];
        }
    }
    let covariance = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| s2 * r_inv_cols.iter().map(|col| col[i] * col[j]).sum::<f64>())
                .collect()
        })
        .collect();
    Ok(Estimate {
        coefficients: c,
        covariance,
        dof: m - n,
    })
}

/// Where a fitted line y = a + b x crosses y = 0, with its standard error by the delta
/// method, var x0 = gᵀ C g with g = ∂x0/∂(a, b) = (−1/b, a/b²) (e.g. a local equilibrium
/// bed slope from net flux against tan β, seed Fig. 2.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    pub line: Line,
    pub x0: f64,
    pub standard_error: f64,
    pub dof: usize,
}

/// The zero crossing of the least-squares line through (x, y) (≥ 3 points).
pub fn zero_crossing(x: &[f64], y: &[f64]) -> Result<Crossing, FitError> {
    same_length(x, y)?;
    let ones = vec![1.0; x.len()];
    let e = estimate(&[&ones, x], y)?;
    let (a, b) = (e.coefficients[0], e.coefficients[1]);
    let g = [-1.0 / b, a / (b * b)];
    let var: f64 = (0..2)
        .map(|i| {
            (0..2)
                .map(|j| g[i] * e.covariance[i][j] * g[j])
                .sum::<f64>()
        })
        .sum();
    Ok(Crossing {
        line: Line {
            intercept: a,
            slope: b,
        },
        x0: -a / b,
        standard_error: var.sqrt(),
        dof: e.dof,
    })
}

/// Eq 3.18 fitted to runs: q = k ⟨u³⟩ + K_a (a_spike − a_crit) where a_spike ≥ a_crit,
/// else k ⟨u³⟩. The hinge a_crit is found by profiling the residual over 2001 values
/// spanning the runs' a_spike (k and K_a linear at each); the standard errors are those
/// of the three-parameter Gauss–Newton linearisation at the optimum, s² (JᵀJ)⁻¹ with
/// J = [⟨u³⟩, max(0, a − a_crit), −K_a·1(a > a_crit)].
#[derive(Clone, Debug, PartialEq)]
pub struct Eq318Fit {
    pub k: f64,
    pub k_a: f64,
    pub a_crit: f64,
    /// Standard errors of (k, K_a, a_crit).
    pub standard_errors: [f64; 3],
    pub dof: usize,
}

/// Fits eq 3.18 to (⟨u³⟩, a_spike, q) of the runs (≥ 4 runs, some on each side of the
/// hinge for it to be determined).
pub fn eq_3_18(u3: &[f64], a_spike: &[f64], q: &[f64]) -> Result<Eq318Fit, FitError> {
    let m = q.len();
    for other in [u3.len(), a_spike.len()] {
        if other != m {
            return Err(FitError::LengthMismatch { x: other, y: m });
        }
    }
    if m < 4 {
        return Err(FitError::TooFewPoints { needed: 4, got: m });
    }
    let lo = a_spike.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = a_spike.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let hinge = |ac: f64| -> Vec<f64> { a_spike.iter().map(|&a| (a - ac).max(0.0)).collect() };
    let rss = |c: &[f64], h: &[f64]| -> f64 {
        (0..m)
            .map(|i| (q[i] - c[0] * u3[i] - c[1] * h[i]).powi(2))
            .sum()
    };
    let mut best: Option<(f64, f64, Vec<f64>)> = None;
    for s in 0..=2000 {
        let ac = lo + (hi - lo) * s as f64 / 2000.0;
        let h = hinge(ac);
        let Ok(c) = least_squares(&[u3, &h], q) else {
            continue;
        };
        let r = rss(&c, &h);
        if best.as_ref().is_none_or(|b| r < b.0) {
            best = Some((r, ac, c));
        }
    }
    let (_, a_crit, c) = best.ok_or(FitError::RankDeficient)?;
    let (k, k_a) = (c[0], c[1]);
    let h = hinge(a_crit);
    let d_ac: Vec<f64> = a_spike
        .iter()
        .map(|&a| if a > a_crit { -k_a } else { 0.0 })
        .collect();
    // The residuals of the profiled optimum as the response: the estimate's covariance is
    // s² (JᵀJ)⁻¹ with s² from them (its coefficients, ~0, are not used).
    let residual: Vec<f64> = (0..m).map(|i| q[i] - k * u3[i] - k_a * h[i]).collect();
    let e = estimate(&[u3, &h, &d_ac], &residual)?;
    Ok(Eq318Fit {
        k,
        k_a,
        a_crit,
        standard_errors: [0, 1, 2].map(|j| e.standard_error(j)),
        dof: e.dof,
    })
}

/// A reference curve with a threshold c, R_i(c), scaled by s to data y_i > 0 on the relative
/// misfit (y_i − s R_i) / y_i, every point weighted alike whatever its size (Fig. 3.3:
/// Ribberink's form Φ = m (θ′ − θc)^1.65 fitted to the runs' transport per U_max, m = 11 s).
#[derive(Clone, Debug, PartialEq)]
pub struct ScaledThreshold {
    /// The threshold c of least relative rms.
    pub threshold: f64,
    /// The scale s at c (the fixed one if given).
    pub scale: f64,
    /// rms of (y_i − s R_i) / y_i at c.
    pub relative_rms: f64,
    /// y_i / (s R_i(c)) per point.
    pub data_over_fit: Vec<f64>,
}

/// Fits [`ScaledThreshold`] with c in `[lo, hi]`: at each c the least-squares scale is
/// s = Σ q / Σ q² with q_i = R_i(c) / y_i (or `fixed_scale`); c is profiled by a scan of
/// 281 values (the old grid's 0.001 steps over θc = 0.02–0.30), then golden-section
/// search between the best value's neighbours down to 1e-9 of the range. `reference(c)`
/// gives R_i(c) for every point. Needs ≥ 2 points, each y > 0.
pub fn scaled_threshold(
    y: &[f64],
    (lo, hi): (f64, f64),
    fixed_scale: Option<f64>,
    reference: impl Fn(f64) -> Result<Vec<f64>, String>,
) -> Result<ScaledThreshold, FitError> {
    if y.len() < 2 {
        return Err(FitError::TooFewPoints {
            needed: 2,
            got: y.len(),
        });
    }
    if let Some(index) = y.iter().position(|v| v.is_nan() || *v <= 0.0) {
        return Err(FitError::NotPositiveData { index, y: y[index] });
    }
    // (misfit, scale, q) at c.
    let at = |c: f64| -> Result<(f64, f64, Vec<f64>), FitError> {
        let r = reference(c).map_err(FitError::Reference)?;
        same_length(&r, y)?;
        let q: Vec<f64> = r.iter().zip(y).map(|(r, y)| r / y).collect();
        let qq: f64 = q.iter().map(|v| v * v).sum();
        let s = fixed_scale.unwrap_or(if qq > 0.0 {
            q.iter().sum::<f64>() / qq
        } else {
            0.0
        });
        let ms = q.iter().map(|v| (1.0 - s * v).powi(2)).sum::<f64>() / q.len() as f64;
        Ok((ms.sqrt(), s, q))
    };
    const SCAN: usize = 280;
    let step = (hi - lo) / SCAN as f64;
    let mut best = (f64::INFINITY, 0usize);
    for k in 0..=SCAN {
        let m = at(lo + step * k as f64)?.0;
        if m < best.0 {
            best = (m, k);
        }
    }
    let (mut a, mut b) = (
        lo + step * best.1.saturating_sub(1) as f64,
        lo + step * (best.1 + 1).min(SCAN) as f64,
    );
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut c1, mut c2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (at(c1)?.0, at(c2)?.0);
    while b - a > 1e-9 * (hi - lo) {
        if f1 <= f2 {
            (b, c2, f2) = (c2, c1, f1);
            c1 = b - g * (b - a);
            f1 = at(c1)?.0;
        } else {
            (a, c1, f1) = (c1, c2, f2);
            c2 = a + g * (b - a);
            f2 = at(c2)?.0;
        }
    }
    // The scan's best stands if the search found nothing lower (a flat or kinked profile).
    let c = if f1.min(f2) < best.0 {
        if f1 <= f2 {
            c1
        } else {
            c2
        }
    } else {
        lo + step * best.1 as f64
    };
    let (relative_rms, scale, q) = at(c)?;
    Ok(ScaledThreshold {
        threshold: c,
        scale,
        relative_rms,
        data_over_fit: q.iter().map(|v| 1.0 / (scale * v)).collect(),
    })
}
