//! Effective viscosity of eq 3.11 with a mixing length measured up from z0.
//!
//! Seed eq 3.11 prints ν_eff = max(ν, ρ l² |∂u/∂z|); the ρ is a typesetting slip
//! (ν_eff is kinematic, m² s⁻¹, and l²|∂u/∂z| already is), so we use
//! ν_eff = max(ν, l² |∂u/∂z|). The seed defines l only as "the vertical distance
//! upward from an origin z0"; we write l = κ_l·max(0, z − z0) with κ_l a scene
//! parameter (spec/fluid.md discusses the choice and its effect on the law of the wall).

/// Mixing-length model: l(z) = kappa·max(0, z − z0).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MixingLength {
    /// Mixing-length constant κ_l (0.41 = Prandtl's l = κz; 1 = the seed read literally).
    pub kappa: f64,
    /// Origin z0 (m): the highest level where the solids concentration exceeds N_z.
    pub z0: f64,
}

impl MixingLength {
    /// l(z) in metres.
    #[inline]
    pub fn length(&self, z: f64) -> f64 {
        self.kappa * (z - self.z0).max(0.0)
    }

    /// Eq 3.11: ν_eff = max(ν, l(z)²·|∂u/∂z|), with `shear` = |∂u/∂z| (s⁻¹).
    #[inline]
    pub fn effective_viscosity(&self, nu: f64, z: f64, shear: f64) -> f64 {
        let l = self.length(z);
        nu.max(l * l * shear)
    }
}
