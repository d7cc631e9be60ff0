//! Thomas algorithm for tridiagonal systems, with caller-owned scratch so the
//! fluid step allocates nothing.

/// Solves `lower[i]·x[i−1] + diag[i]·x[i] + upper[i]·x[i+1] = rhs[i]` in place
/// (the solution overwrites `rhs`). `lower[0]` and `upper[n−1]` are ignored.
/// `scratch` must have length n. The fluid's matrices are diagonally dominant
/// (mass term plus a discrete Laplacian with non-negative coefficients), for
/// which the algorithm is stable without pivoting.
pub fn solve_in_place(
    lower: &[f64],
    diag: &[f64],
    upper: &[f64],
    rhs: &mut [f64],
    scratch: &mut [f64],
) {
    let n = rhs.len();
    debug_assert!(lower.len() == n && diag.len() == n && upper.len() == n && scratch.len() == n);
    if n == 0 {
        return;
    }
    // Forward sweep: scratch holds the modified super-diagonal.
    let mut denom = diag[0];
    scratch[0] = upper[0] / denom;
    rhs[0] /= denom;
    for i in 1..n {
        denom = diag[i] - lower[i] * scratch[i - 1];
        scratch[i] = upper[i] / denom;
        rhs[i] = (rhs[i] - lower[i] * rhs[i - 1]) / denom;
    }
    // Back substitution.
    for i in (0..n - 1).rev() {
        rhs[i] -= scratch[i] * rhs[i + 1];
    }
}
