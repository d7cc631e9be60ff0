//! Quasi-steady reference transport of one King (1991) half-cycle pulse: a bedload law of
//! [`BedloadLaw`] applied at each instant to the skin-friction Shields number of the free
//! stream, θ′(t) = ½ f_w u(t)² / ((s − 1) g D), with Swart's (1974) wave friction factor
//! f_w, then integrated over the pulse (Ribberink 1998, §2). The stand-in for King's
//! measured rates in seed Fig. 3.3 / 4.2. Checks: `spec/transport-laws.md`.

use super::input::{require_open, OutOfRange, SubmergedGrain};
use super::transport_laws::{BedloadLaw, FluxScale};
use std::f64::consts::PI;

/// The cap of Swart's friction factor for rough beds at small excursion (Swart 1974, as
/// quoted by Nielsen 1992 eq 1.3.16 and Soulsby 1997 §5.3).
pub const SWART_MAX_FRICTION_FACTOR: f64 = 0.3;

/// Swart (1974): f_w = exp(5.213 (k_s / A)^0.194 − 5.977), at most 0.3, for the Nikuradse
/// roughness k_s > 0 m and the free-stream excursion amplitude A = U_max T / (2π) > 0 m.
pub fn swart_friction_factor(roughness: f64, excursion: f64) -> Result<f64, OutOfRange> {
    let k_s = require_open("roughness", roughness, 0.0, f64::INFINITY)?;
    let a = require_open("excursion", excursion, 0.0, f64::INFINITY)?;
    Ok((5.213 * (k_s / a).powf(0.194) - 5.977)
        .exp()
        .min(SWART_MAX_FRICTION_FACTOR))
}

/// One half-cycle sine pulse u(t) = U sin(2πt/T), 0 ≤ t ≤ T/2, over a bed of one grain size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfSinePulse {
    /// U_max > 0, m s⁻¹.
    pub u_max: f64,
    /// The full period T > 0 of the sine, s (the pulse lasts T/2).
    pub period: f64,
    /// Nikuradse skin roughness k_s > 0, m (the caller states it; spec/transport-laws.md
    /// uses 2.5 D50, Nielsen's (1992) grain roughness).
    pub roughness: f64,
}

/// The quasi-steady reference for one pulse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PulseTransport {
    /// Swart's f_w at A = U_max T / (2π).
    pub friction_factor: f64,
    /// θ′ at U_max.
    pub peak_shields: f64,
    /// ∫ q dt over the pulse, kg m⁻¹ (mass per metre of bed width).
    pub transport_kg_m: f64,
}

/// The Fig. 3.3 stand-in's case (spec/transport-laws.md): King's pulses of period T = 5 s
/// over quartz of D = 1.1 mm in seawater with k_s = 2.5 D, the defaults of `surfdem formula
/// half-sine-transport`.
pub const KING_PERIOD_S: f64 = 5.0;
pub const KING_DIAMETER_M: f64 = 0.0011;
pub const KING_ROUGHNESS_RATIO: f64 = 2.5;

/// The stand-in's pulse transport (kg/m) at `u_max` under Ribberink's law with threshold
/// `theta_c`, for the case above.
pub fn king_ribberink_transport(u_max: f64, theta_c: f64) -> Result<f64, OutOfRange> {
    use crate::constants::{GRAVITY, QUARTZ_DENSITY, SEAWATER_DENSITY};
    let grain = SubmergedGrain::new(KING_DIAMETER_M, QUARTZ_DENSITY, SEAWATER_DENSITY, GRAVITY)?;
    let pulse = HalfSinePulse::new(u_max, KING_PERIOD_S, KING_ROUGHNESS_RATIO * KING_DIAMETER_M)?;
    Ok(pulse
        .transport(BedloadLaw::Ribberink1998 { theta_c }, grain)?
        .transport_kg_m)
}

/// Composite Simpson intervals over the pulse: the integrand is smooth except where θ′
/// crosses θc, where (θ′ − θc)^n with n ≥ 1.5 is still C¹, so 4000 intervals leave a
/// relative error below 1e-9 (checked against the θc = 0 closed forms).
const INTERVALS: usize = 4000;

impl HalfSinePulse {
    /// Validated pulse.
    pub fn new(u_max: f64, period: f64, roughness: f64) -> Result<Self, OutOfRange> {
        let inf = f64::INFINITY;
        Ok(Self {
            u_max: require_open("u_max", u_max, 0.0, inf)?,
            period: require_open("period", period, 0.0, inf)?,
            roughness: require_open("roughness", roughness, 0.0, inf)?,
        })
    }

    /// Transport of the pulse under `law` for `grain` (D its diameter).
    pub fn transport(
        &self,
        law: BedloadLaw,
        grain: SubmergedGrain,
    ) -> Result<PulseTransport, OutOfRange> {
        let excursion = self.u_max * self.period / (2.0 * PI);
        let f_w = swart_friction_factor(self.roughness, excursion)?;
        let scale = FluxScale::new(&grain);
        let shields_per_u2 =
            0.5 * f_w / (grain.submerged_specific_gravity() * grain.gravity * grain.diameter);
        let flux = |t: f64| -> Result<f64, OutOfRange> {
            let u = self.u_max * (2.0 * PI * t / self.period).sin();
            Ok(scale.mass_flux(law.phi(shields_per_u2 * u * u)?))
        };
        let h = 0.5 * self.period / INTERVALS as f64;
        let mut sum = flux(0.0)? + flux(0.5 * self.period)?;
        for i in 1..INTERVALS {
            sum += if i % 2 == 1 { 4.0 } else { 2.0 } * flux(i as f64 * h)?;
        }
        Ok(PulseTransport {
            friction_factor: f_w,
            peak_shields: shields_per_u2 * self.u_max * self.u_max,
            transport_kg_m: sum * h / 3.0,
        })
    }
}
