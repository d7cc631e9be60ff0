//! Energetics (Bagnold/Bowen/Bailard) bedload laws and equilibrium slopes (seed eqs 2.2, 2.3,
//! 3.1, 3.2, 3.18, 3.19). Fluxes are mass per unit width per unit time, kg m⁻¹ s⁻¹.

use crate::validate::{require, require_positive, OutOfRange};

/// Best-fit k of eq 3.18 (seed §3.4.2, Fig. 3.8), kg s² m⁻⁴.
pub const SEED_K: f64 = 0.8;
/// Best-fit K_a of eq 3.18, kg s m⁻².
pub const SEED_K_A: f64 = 0.07;
/// a_crit of eq 3.18, m s⁻².
pub const SEED_A_CRIT: f64 = 1.0;
/// tan φ_r of eqs 2.2, 2.3 (Bagnold 1956).
pub const TAN_PHI_R: f64 = 0.63;

/// Invalid parameter (naming it and its allowed range), or no samples.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnergeticsError {
    #[error(transparent)]
    OutOfRange(#[from] OutOfRange),
    #[error("velocity samples are empty")]
    NoSamples,
}

fn finite(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    require(name, value, true, "finite")
}

/// Sediment, fluid and bed constants of eqs 3.1 and 3.19 (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energetics {
    /// Sediment density ρs, kg m⁻³.
    pub rho_s: f64,
    /// Fluid density ρ, kg m⁻³ (< ρs).
    pub rho: f64,
    /// Gravitational acceleration g, m s⁻².
    pub g: f64,
    /// Friction coefficient c_f (seed: 0.003, range 0.001–0.006).
    pub c_f: f64,
    /// Tangent of the internal friction angle, tan φ.
    pub tan_phi: f64,
}

impl Energetics {
    fn validated(&self) -> Result<Self, EnergeticsError> {
        require_positive("rho_s", self.rho_s)?;
        require_positive("rho", self.rho)?;
        require(
            "rho",
            self.rho,
            self.rho < self.rho_s,
            "finite, > 0 and < rho_s",
        )?;
        require_positive("g", self.g)?;
        require_positive("c_f", self.c_f)?;
        require_positive("tan_phi", self.tan_phi)?;
        Ok(*self)
    }

    /// ρs ρ c_f / (g (ρs − ρ) tan φ), kg s² m⁻⁴: k of eq 3.19 per unit bedload efficiency.
    fn k_per_efficiency(&self) -> Result<f64, EnergeticsError> {
        let p = self.validated()?;
        Ok(p.rho_s * p.rho * p.c_f / (p.g * (p.rho_s - p.rho) * p.tan_phi))
    }

    /// Eq 3.19: k = ρs ρ c_f e_b / (g (ρs − ρ) tan φ), kg s² m⁻⁴.
    pub fn k(&self, e_b: f64) -> Result<f64, EnergeticsError> {
        Ok(require_positive("e_b", e_b)? * self.k_per_efficiency()?)
    }

    /// Eq 3.19 solved for the bedload efficiency: e_b = k g (ρs − ρ) tan φ / (ρs ρ c_f).
    pub fn bedload_efficiency(&self, k: f64) -> Result<f64, EnergeticsError> {
        Ok(require_positive("k", k)? / self.k_per_efficiency()?)
    }
}

/// The three terms of eq 3.1 (vectors of dimension D, kg m⁻¹ s⁻¹) and their sum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BailardFlux<const D: usize> {
    /// k ⟨|u|² ũ⟩: transport by the oscillatory flow.
    pub oscillatory: [f64; D],
    /// k ⟨|u|²⟩ ū: transport by the mean current.
    pub mean: [f64; D],
    /// −k (tan β / tan φ) ⟨|u|³⟩ along axis 0: downslope gravity transport.
    pub slope: [f64; D],
    /// Sum of the three.
    pub total: [f64; D],
}

/// Eq 3.1 (Bailard 1981): ⟨q⟩ = k (⟨|u|² ũ⟩ + ⟨|u|²⟩ ū − (tan β/tan φ) ⟨|u|³⟩ x̂), k from eq 3.19.
///
/// `u` holds uniform samples over one period of the total velocity u = ū + ũ (component 0
/// cross-shore, positive onshore, i.e. in the direction of wave propagation; component 1, if any,
/// alongshore). `tan_beta` is the cross-shore bed slope, positive when the bed rises onshore
/// (seed ch. 2: "slopes greater than zero correspond to wave propagation in the uphill direction").
/// The seed prints "+ tan β/tan φ"; with this sign convention the slope term must be negative
/// (gravity pulls grains downslope, offshore), which is Bailard's sign and the one for which the
/// zero of eq 3.1 is eq 2.3 (`spec/energetics.md`).
pub fn bailard_flux<const D: usize>(
    constants: &Energetics,
    e_b: f64,
    u: &[[f64; D]],
    tan_beta: f64,
) -> Result<BailardFlux<D>, EnergeticsError> {
    let k = constants.k(e_b)?;
    finite("tan_beta", tan_beta)?;
    if u.is_empty() {
        return Err(EnergeticsError::NoSamples);
    }
    if let Some(bad) = u.iter().flatten().find(|x| !x.is_finite()) {
        return Err(OutOfRange::new("u", bad, "finite").into());
    }
    let n = u.len() as f64;
    let mut u_bar = [0.0; D];
    for s in u {
        (0..D).for_each(|d| u_bar[d] += s[d] / n);
    }
    let (mut osc, mut speed2, mut speed3) = ([0.0; D], 0.0, 0.0);
    for s in u {
        let s2: f64 = s.iter().map(|x| x * x).sum();
        (0..D).for_each(|d| osc[d] += s2 * (s[d] - u_bar[d]) / n);
        speed2 += s2 / n;
        speed3 += s2 * s2.sqrt() / n;
    }
    let mut slope = [0.0; D];
    if let Some(x) = slope.first_mut() {
        *x = -k * tan_beta / constants.tan_phi * speed3;
    }
    let oscillatory = osc.map(|x| k * x);
    let mean = u_bar.map(|x| k * speed2 * x);
    let total = std::array::from_fn(|d| oscillatory[d] + mean[d] + slope[d]);
    Ok(BailardFlux {
        oscillatory,
        mean,
        slope,
        total,
    })
}

/// Eq 3.2: ⟨q⟩ = k ⟨u³⟩ (horizontal bed, no mean current, cross-shore), kg m⁻¹ s⁻¹.
pub fn bailard_oscillatory(k: f64, u3: f64) -> Result<f64, EnergeticsError> {
    Ok(require_positive("k", k)? * finite("u3", u3)?)
}

/// Eq 3.18, literal: ⟨q⟩ = k⟨u³⟩ + K_a (a_spike − a_crit) if a_spike ≥ a_crit, else k⟨u³⟩.
///
/// One-sided as printed: a negative (offshore) a_spike never adds transport; Hoefel & Elgar (2003)
/// later made it symmetric with sgn(a_spike), which is not the seed's law.
pub fn modified_bailard(
    k: f64,
    u3: f64,
    a_spike: f64,
    k_a: f64,
    a_crit: f64,
) -> Result<f64, EnergeticsError> {
    let velocity_term = bailard_oscillatory(k, u3)?;
    let (a_spike, k_a) = (
        finite("a_spike", a_spike)?,
        require("k_a", k_a, k_a >= 0.0, "finite and >= 0")?,
    );
    let a_crit = require("a_crit", a_crit, a_crit >= 0.0, "finite and >= 0")?;
    Ok(velocity_term
        + if a_spike >= a_crit {
            k_a * (a_spike - a_crit)
        } else {
            0.0
        })
}

/// Eq 2.2 (Inman & Bagnold 1963): tan β = tan φ_r (1 − c)/(1 + c), c = offshore/onshore dissipation.
pub fn inman_bagnold_slope(c: f64, tan_phi_r: f64) -> Result<f64, EnergeticsError> {
    let c = require("c", c, c >= 0.0, "finite and >= 0")?;
    Ok(require_positive("tan_phi_r", tan_phi_r)? * (1.0 - c) / (1.0 + c))
}

/// Eq 2.3 (Bailard & Inman 1981): tan β = tan φ_r ⟨u³⟩/⟨|u|³⟩.
pub fn bailard_inman_slope(u3: f64, abs_u3: f64, tan_phi_r: f64) -> Result<f64, EnergeticsError> {
    let abs_u3 = require_positive("abs_u3", abs_u3)?;
    // |⟨u³⟩| ≤ ⟨|u|³⟩ always; allow round-off of a few ulps.
    let u3 = require(
        "u3",
        u3,
        u3.abs() <= abs_u3 * (1.0 + 1e-12),
        "finite with |u3| <= abs_u3",
    )?;
    Ok(require_positive("tan_phi_r", tan_phi_r)? * u3 / abs_u3)
}
