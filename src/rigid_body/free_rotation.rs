//! Torque-free rotation over one step: the "drift" of rotational velocity Verlet.
//!
//! Free rigid body, H(π) = Σ π_i² / (2 I_i) with π = Rᵀ L the body-frame angular
//! momentum (Goldstein 1980 §5.6). In a free step L (space frame) is constant; only
//! q moves. The flow of a single term π_i²/(2 I_i) is an exact rotation about body
//! axis i by θ = π_i t / I_i: q ← q ⊗ r_i(θ) and π ← r_i(θ)⁻¹ π (so L = Rπ stays).
//!
//! * Symmetric bodies (two equal moments I⊥, symmetry axis k; all composite
//!   particles, eq 5.9) and spheres: H = |π|²/(2 I⊥) + π_k² (1/I_k − 1/I⊥)/2 and the
//!   two terms Poisson-commute, so composing their exact flows is the EXACT
//!   solution for any dt (Goldstein §5.6: uniform precession). No division other
//!   than by a moment occurs, so I_k = I⊥ (sphere) needs no special case.
//! * Asymmetric bodies: the symmetric splitting 1(½)–2(½)–3(1)–2(½)–1(½) of
//!   Dullweber, Leimkuhler & McLachlan (1997, J. Chem. Phys. 107:5840, §III):
//!   symplectic, time-reversible, second order, energy error bounded, |L| exact.
//!
//! The product of unit quaternions drifts off |q| = 1 by round-off only (~1e-16 a
//! step); nalgebra does not renormalise products, so each step ends with one
//! first-order renormalisation (`renormalize_fast`), accurate to O(δ²) for a drift δ.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use super::frames::space_to_body;

/// Two moments closer than this relative amount are treated as equal
/// (`symmetric_axis`). The rate error it can introduce (≤ 1e-12 relative) is far
/// below the splitting error of any usable step.
const SYMMETRY_RTOL: f64 = 1e-12;

/// Splitting sequence (body axis index, fraction of dt) of DLM 1997.
const SPLITTING: [(usize, f64); 5] = [(0, 0.5), (1, 0.5), (2, 1.0), (1, 0.5), (0, 0.5)];

/// Index (0, 1, 2 for body axes 1, 2, 3) of a symmetry axis: the axis whose two
/// companion moments are equal within 1e-12 relative; axis 3 is preferred, so a
/// sphere (I1 = I2 = I3) gives 2. `None` for an asymmetric top.
#[inline]
pub fn symmetric_axis(inertia: &Vector3<f64>) -> Option<usize> {
    [2, 0, 1].into_iter().find(|&k| {
        let (a, b) = (inertia[(k + 1) % 3], inertia[(k + 2) % 3]);
        (a - b).abs() <= SYMMETRY_RTOL * a.max(b)
    })
}

/// Rotation by `theta` (rad) about body axis `axis` (0, 1, 2), as a unit quaternion.
#[inline]
fn axis_rotation(axis: usize, theta: f64) -> UnitQuaternion<f64> {
    let (s, c) = (0.5 * theta).sin_cos();
    let mut imag = Vector3::zeros();
    imag[axis] = s;
    UnitQuaternion::new_unchecked(Quaternion::from_parts(c, imag))
}

/// One free step of length `dt` (s): advances `q` under constant space-frame
/// angular momentum `l_space` (kg m² s⁻¹) for principal moments `inertia`
/// (kg m², validated by `check_inertia`). Exact for symmetric bodies and spheres,
/// DLM 1997 splitting otherwise (module doc). Negative `dt` steps backwards.
#[inline]
pub fn free_rotation_step(
    q: &mut UnitQuaternion<f64>,
    l_space: &Vector3<f64>,
    inertia: &Vector3<f64>,
    dt: f64,
) {
    match symmetric_axis(inertia) {
        Some(k) => symmetric_step(q, l_space, inertia, k, dt),
        None => splitting_step(q, l_space, inertia, dt),
    }
}

/// Exact free rotation of a body symmetric about axis `k`: rotation about π by
/// |π| dt / I⊥, then about body axis k by π_k (1/I_k − 1/I⊥) dt (module doc).
#[inline]
fn symmetric_step(
    q: &mut UnitQuaternion<f64>,
    l_space: &Vector3<f64>,
    inertia: &Vector3<f64>,
    k: usize,
    dt: f64,
) {
    let i_perp = 0.5 * (inertia[(k + 1) % 3] + inertia[(k + 2) % 3]);
    let pi = space_to_body(q, l_space);
    let spin = UnitQuaternion::from_scaled_axis(pi * (dt / i_perp));
    let body_precession = axis_rotation(k, pi[k] * (1.0 / inertia[k] - 1.0 / i_perp) * dt);
    *q = *q * spin * body_precession;
    q.renormalize_fast();
}

/// The DLM 1997 splitting 1-2-3-2-1 for any principal moments (second order,
/// symplectic, time-reversible). `free_rotation_step` uses it for asymmetric
/// bodies; it is public so its accuracy can be checked on symmetric tops too.
#[inline]
pub fn splitting_step(
    q: &mut UnitQuaternion<f64>,
    l_space: &Vector3<f64>,
    inertia: &Vector3<f64>,
    dt: f64,
) {
    let mut pi = space_to_body(q, l_space);
    let mut turn = UnitQuaternion::identity();
    for (axis, fraction) in SPLITTING {
        let r = axis_rotation(axis, fraction * dt * pi[axis] / inertia[axis]);
        turn *= r;
        pi = r.inverse_transform_vector(&pi);
    }
    *q *= turn;
    q.renormalize_fast();
}
