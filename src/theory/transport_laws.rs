//! Reference bedload laws in Einstein form and the seed's transverse-flux law (eq 4.2).
//!
//! Φ is the *volumetric* dimensionless flux, Φ = q_v / √((s − 1) g D³) with q_v in m² s⁻¹;
//! the seed reports *mass* flux q = ρs q_v in kg m⁻¹ s⁻¹ (§4.3.2.2), so Φ = q / (ρs √((s−1) g D³)).
//! [`FluxScale`] converts both ways. Sources and checks: `spec/transport-laws.md`.

use super::input::{require_at_least, require_finite, require_open, OutOfRange, SubmergedGrain};

/// Seed eq 4.2 regression constant k.
pub const TRANSVERSE_FLUX_K: f64 = 0.5;

/// Eq 4.2: q_t = k α q_c, the flux down a transverse slope α (rad; the fit covers 0–10°),
/// with q_c ≥ 0 the sum of the magnitudes of along-flow flux in one period (see
/// [`total_flux_magnitude`]); q_t has q_c's units and α's sign (down-slope). |α| < π/2, k ≥ 0.
pub fn transverse_flux(alpha: f64, total_along_flux: f64, k: f64) -> Result<f64, OutOfRange> {
    let half_pi = std::f64::consts::FRAC_PI_2;
    let alpha = require_open("alpha", alpha, -half_pi, half_pi)?;
    let q_c = require_at_least("total_along_flux", total_along_flux, 0.0)?;
    Ok(require_at_least("k", k, 0.0)? * alpha * q_c)
}

/// q_c of eq 4.2 from one period of uniformly sampled along-flow flux q(t): the period mean of
/// |q|, i.e. (onshore mean + |offshore mean|), in the units of the samples. Empty input → 0.
pub fn total_flux_magnitude(samples: &[f64]) -> f64 {
    if samples.is_empty() {
        return 0.0;
    }
    samples.iter().map(|q| q.abs()).sum::<f64>() / samples.len() as f64
}

/// Converts between dimensional flux and the Einstein number Φ for one grain and fluid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FluxScale {
    /// Grain density ρs, kg m⁻³.
    pub grain_density: f64,
    /// √((s − 1) g D³), m² s⁻¹: the volumetric flux for Φ = 1.
    pub unit_volume_flux: f64,
}

impl FluxScale {
    /// The scale of a validated grain (D > 0 m, ρs > ρ > 0 kg m⁻³, g > 0 m s⁻²).
    pub fn new(g: &SubmergedGrain) -> Self {
        let d = g.diameter;
        Self {
            grain_density: g.grain_density,
            unit_volume_flux: (g.submerged_specific_gravity() * g.gravity * d * d * d).sqrt(),
        }
    }

    /// Φ from a mass flux q (kg m⁻¹ s⁻¹): Φ = q / (ρs √((s − 1) g D³)).
    pub fn einstein_from_mass_flux(&self, mass_flux: f64) -> f64 {
        mass_flux / (self.grain_density * self.unit_volume_flux)
    }

    /// Mass flux q = ρs Φ √((s − 1) g D³), kg m⁻¹ s⁻¹.
    pub fn mass_flux(&self, phi: f64) -> f64 {
        phi * self.grain_density * self.unit_volume_flux
    }

    /// Volume flux q_v = Φ √((s − 1) g D³), m² s⁻¹.
    pub fn volume_flux(&self, phi: f64) -> f64 {
        phi * self.unit_volume_flux
    }
}

/// A reference law Φ = m (θ − θc)^n, zero for θ ≤ θc.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BedloadLaw {
    /// Wilson (1987), sheet flow: Φ = 12 θ^1.5.
    Wilson1987,
    /// Meyer-Peter & Müller (1948): Φ = 8 (θ − 0.047)^1.5.
    MeyerPeterMuller1948,
    /// Wong & Parker (2006) correction of MPM: Φ = 3.97 (θ − 0.0495)^1.5.
    WongParker2006,
    /// Ribberink (1998), quasi-steady oscillatory: Φ = 11 (θ − θc)^1.65 with the given θc.
    Ribberink1998 {
        /// Critical Shields parameter θc ≥ 0.
        theta_c: f64,
    },
}

impl BedloadLaw {
    /// (m, θc, n) of Φ = m (θ − θc)^n.
    fn coefficients(&self) -> (f64, f64, f64) {
        match *self {
            Self::Wilson1987 => (12.0, 0.0, 1.5),
            Self::MeyerPeterMuller1948 => (8.0, 0.047, 1.5),
            Self::WongParker2006 => (3.97, 0.0495, 1.5),
            Self::Ribberink1998 { theta_c } => (11.0, theta_c, 1.65),
        }
    }

    /// Φ(θ) for a finite Shields number θ. A negative θ (flow in −x) gives −Φ(|θ|): the flux
    /// follows the instantaneous bed shear, as Ribberink (1998) prescribes. Zero for |θ| ≤ θc.
    pub fn phi(&self, theta: f64) -> Result<f64, OutOfRange> {
        let (m, theta_c, n) = self.coefficients();
        require_at_least("theta_c", theta_c, 0.0)?;
        let excess = require_finite("theta", theta)?.abs() - theta_c;
        if excess <= 0.0 {
            return Ok(0.0);
        }
        Ok(theta.signum() * m * excess.powf(n))
    }
}
