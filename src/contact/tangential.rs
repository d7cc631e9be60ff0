//! Tangential spring with a Coulomb cap (seed eq 3.10; Drake & Walton 1995).

use super::lane::{Lane, V3};
use super::{check_range, ContactError};

/// Tangential stiffness (N/m) and friction coefficient.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TangentialSpring {
    pub kt: f64,
    pub mu: f64,
}

impl TangentialSpring {
    /// kt ≥ 0 (0 disables the spring), μ ≥ 0.
    pub fn new(kt: f64, mu: f64) -> Result<Self, ContactError> {
        Ok(Self {
            kt: check_range("kt", kt, 0.0, f64::MAX, true, "finite and >= 0 N/m")?,
            mu: check_range("mu", mu, 0.0, f64::MAX, true, "finite and >= 0")?,
        })
    }

    /// Default kt = (2/7) k1: for a sphere the tangential oscillation of the contact point
    /// (effective mass (2/7) m for a sphere rolling without slip) then has the same period
    /// as the normal one under k1.
    pub fn default_for(k1: f64, mu: f64) -> Result<Self, ContactError> {
        Self::new(2.0 / 7.0 * k1, mu)
    }
}

/// Tangential force (N) on body i at a contact with unit normal `n` (from i to j).
///
/// `xi` is the accumulated tangential displacement ds of eq 3.10 (history). It is first
/// rotated into the current tangent plane keeping its length, then incremented by the
/// tangential relative velocity `v_t` of i's contact point times `dt`. The trial force
/// −kt·ds is capped at μ F_n (eq 3.10); when capped, ds is shortened to match the force
/// (sliding), so the spring never stores more than μ F_n / kt.
#[inline(always)]
pub fn tangential_force<L: Lane>(
    law: &TangentialSpring,
    xi: &mut V3<L>,
    n: V3<L>,
    v_t: V3<L>,
    dt: f64,
    f_n: L,
) -> V3<L> {
    let zero = L::splat(0.0);
    let len2 = xi.dot(*xi);
    let proj = *xi - n * n.dot(*xi);
    let p2 = proj.dot(proj);
    let rotated = V3::select(p2.gt(zero), proj * (len2 / p2).sqrt(), V3::zero());
    *xi = V3::select(len2.gt(zero), rotated, *xi);
    *xi = *xi + v_t * L::splat(dt);
    let f = *xi * L::splat(-law.kt);
    let cap = L::splat(law.mu) * f_n;
    let f2 = f.dot(f);
    let slip = f2.gt(cap * cap);
    // Sliding is rare in a bed: its square root and divisions only when a lane slides.
    if !L::any(slip) {
        return f;
    }
    let capped = f * (cap / f2.sqrt());
    *xi = V3::select(slip, capped / L::splat(-law.kt), *xi);
    V3::select(slip, capped, f)
}
