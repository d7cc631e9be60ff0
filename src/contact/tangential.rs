//! Tangential spring with a Coulomb cap (seed eq 3.10; Drake & Walton 1995).

use super::{check_range, ContactError};
use nalgebra::Vector3;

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
pub fn tangential_force(
    law: &TangentialSpring,
    xi: &mut Vector3<f64>,
    n: &Vector3<f64>,
    v_t: &Vector3<f64>,
    dt: f64,
    f_n: f64,
) -> Vector3<f64> {
    let len2 = xi.norm_squared();
    if len2 > 0.0 {
        let proj = *xi - n * n.dot(xi);
        let p2 = proj.norm_squared();
        *xi = if p2 > 0.0 {
            proj * (len2 / p2).sqrt()
        } else {
            Vector3::zeros()
        };
    }
    *xi += v_t * dt;
    let f = *xi * -law.kt;
    let cap = law.mu * f_n;
    let f2 = f.norm_squared();
    if f2 > cap * cap {
        let f = f * (cap / f2.sqrt());
        *xi = f / -law.kt;
        f
    } else {
        f
    }
}
