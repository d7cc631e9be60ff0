//! Walton–Braun hysteretic normal force (seed eqs 3.7–3.9; Walton & Braun 1986).

use super::lane::Lane;
use super::{check_range, ContactError};

/// Stiffnesses of the Walton–Braun law (N/m).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WaltonBraun {
    /// Loading stiffness k1 (eq 3.7).
    pub k1: f64,
    /// Unloading stiffness k2 ≥ k1 (eq 3.8).
    pub k2: f64,
    /// Optional lower unloading branch k3 (eq 3.8); 0 disables it.
    pub k3: f64,
}

impl WaltonBraun {
    /// Law with k2 = k1/e² so that a binary collision restitutes e (eq 3.9).
    pub fn from_restitution(k1: f64, e: f64) -> Result<Self, ContactError> {
        let e = check_range("restitution e", e, 0.0, 1.0, false, "in (0, 1]")?;
        Self::new(k1, k1 / (e * e), 0.0)
    }

    /// Law from k1 > 0, k2 ≥ k1, 0 ≤ k3 ≤ k1.
    pub fn new(k1: f64, k2: f64, k3: f64) -> Result<Self, ContactError> {
        let k1 = check_range("k1", k1, 0.0, f64::MAX, false, "finite and > 0 N/m")?;
        let k2 = check_range("k2", k2, k1, f64::MAX, true, "finite and >= k1")?;
        let k3 = check_range("k3", k3, 0.0, k1, true, "in [0, k1]")?;
        Ok(Self { k1, k2, k3 })
    }

    /// Binary-collision restitution sqrt(k1/k2) (eq 3.9).
    pub fn restitution(&self) -> f64 {
        (self.k1 / self.k2).sqrt()
    }
}

/// Normal force magnitude (N) at overlap `a` (m) with history `a_max` (eqs 3.7, 3.8).
///
/// Virgin loading (a ≥ a_max): F = k1 a and a_max ← a (eq 3.7). Otherwise the contact is
/// on the unloading/reloading line F = k2 (a − a0), a0 = a_max (1 − k1/k2), or the k3
/// branch max(·, k3 a) of eq 3.8 when k3 > 0. F is clipped at 0 (no attraction).
#[inline(always)]
pub fn walton_braun_force<L: Lane>(law: &WaltonBraun, a: L, a_max: &mut L) -> L {
    let loading = a.ge(*a_max);
    let a0 = *a_max * L::splat(1.0 - law.k1 / law.k2);
    let f = L::splat(law.k2) * (a - a0);
    let f = if law.k3 > 0.0 {
        f.max(L::splat(law.k3) * a)
    } else {
        f
    };
    let unloading = f.max(L::splat(0.0));
    *a_max = L::select(loading, a, *a_max);
    L::select(loading, L::splat(law.k1) * a, unloading)
}
