//! Critical Shields parameter: eq 4.3 (incipient motion under a free stream),
//! the Fredsøe–Deigaard slope correction generalised to an arbitrary bed (eqs 4.10–4.13,
//! seed §4.4.5.1) and Soulsby's (1997) flat-bed threshold. Derivations and checks:
//! `spec/critical-shields.md`.

use super::bed_frame::Slope;
use super::input::{require_at_least, require_finite, require_open, OutOfRange};
use std::f64::consts::FRAC_PI_2;

/// Grain and fluid numbers that scale a bed stress into a Shields parameter (eq 4.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grain {
    /// Relative density s = ρs/ρ (> 1).
    pub relative_density: f64,
    /// Nominal grain diameter D, m (> 0).
    pub diameter: f64,
    /// Gravity g, m s⁻² (> 0).
    pub gravity: f64,
}

impl Grain {
    /// Validated grain: s > 1, D > 0, g > 0, all finite.
    pub fn new(relative_density: f64, diameter: f64, gravity: f64) -> Result<Self, OutOfRange> {
        Ok(Self {
            relative_density: require_open(
                "relative_density",
                relative_density,
                1.0,
                f64::INFINITY,
            )?,
            diameter: require_open("diameter", diameter, 0.0, f64::INFINITY)?,
            gravity: require_open("gravity", gravity, 0.0, f64::INFINITY)?,
        })
    }

    /// (s − 1) g D, m² s⁻²: the denominator of eq 4.3.
    fn scale(&self) -> f64 {
        (self.relative_density - 1.0) * self.gravity * self.diameter
    }

    /// Eq 4.3: θ = c_f u² / ((s − 1) g D). `friction_factor` c_f ≥ 0 (the seed's "drag
    /// coefficient" of the bed stress τ = ρ c_f u², not C_d of eq 3.13); `velocity` u in m s⁻¹.
    pub fn shields_number(&self, friction_factor: f64, velocity: f64) -> Result<f64, OutOfRange> {
        require_at_least("friction_factor", friction_factor, 0.0)?;
        require_finite("velocity", velocity)?;
        Ok(friction_factor * velocity * velocity / self.scale())
    }

    /// Eq 4.3 solved for c_f: c_f = θ (s − 1) g D / u². θ ≥ 0, u ≠ 0.
    pub fn friction_factor(&self, theta: f64, velocity: f64) -> Result<f64, OutOfRange> {
        require_at_least("theta", theta, 0.0)?;
        if velocity == 0.0 || !velocity.is_finite() {
            return Err(OutOfRange::new("velocity", velocity, "finite and non-zero"));
        }
        Ok(theta * self.scale() / (velocity * velocity))
    }

    /// Eq 4.3 solved for the free-stream speed: u = √(θ (s − 1) g D / c_f), m s⁻¹. θ ≥ 0, c_f > 0.
    pub fn velocity(&self, theta: f64, friction_factor: f64) -> Result<f64, OutOfRange> {
        require_at_least("theta", theta, 0.0)?;
        require_open("friction_factor", friction_factor, 0.0, f64::INFINITY)?;
        Ok((theta * self.scale() / friction_factor).sqrt())
    }
}

/// Checks the angle of repose Φ ∈ (0, π/2) and returns μs = tan Φ (eq 4.6).
fn friction_from_repose(repose: f64) -> Result<f64, OutOfRange> {
    Ok(require_open("repose", repose, 0.0, FRAC_PI_2)?.tan())
}

/// Steepest along-flow angle β_max(α) for which a bed of repose angle Φ is stable at rest:
/// the constant term of eq 4.10 is negative iff |tan β| < √(tan²Φ cos²α − sin²α), rad.
/// Requires |α| < Φ (otherwise no β is stable).
pub fn max_along_flow_angle(alpha: f64, repose: f64) -> Result<f64, OutOfRange> {
    let mu = friction_from_repose(repose)?;
    require_open("alpha", alpha, -repose, repose)?;
    let (sa, ca) = alpha.sin_cos();
    Ok((mu * mu * ca * ca - sa * sa).sqrt().atan())
}

/// Validates a slope for eqs 4.10–4.13: |α| < Φ and |β| < β_max(α) (bed stable at rest; this
/// is exactly where eq 4.10 has one positive and one negative root, so θc > 0). Returns tan Φ.
fn check_slope(slope: &Slope, repose: f64) -> Result<f64, OutOfRange> {
    let mu = friction_from_repose(repose)?;
    let beta_max = max_along_flow_angle(slope.alpha, repose)?;
    require_open("beta", slope.beta, -beta_max, beta_max)?;
    Ok(mu)
}

/// Left-hand side of eq 4.10 at a trial ratio x = θc/θc0:
/// x² + (2 sin β / tan Φ) x + (sin²β + sin²α cos²β)/tan²Φ − cos²α cos²β.
/// Zero at the critical ratio. No range checks (a residual, for verification).
pub fn eq_4_10_residual(ratio: f64, slope: &Slope, repose: f64) -> f64 {
    let mu = repose.tan();
    let (sa, ca) = slope.alpha.sin_cos();
    let (sb, cb) = slope.beta.sin_cos();
    ratio * ratio + 2.0 * sb / mu * ratio + (sb * sb + sa * sa * cb * cb) / (mu * mu)
        - ca * ca * cb * cb
}

/// Eq 4.11: θc/θc0 = cos β (cos α √(1 − tan²α/tan²Φ) − tan β / tan Φ), the positive root of
/// eq 4.10. Angles in rad; `repose` Φ ∈ (0, π/2). Errors: |α| ≥ Φ ("alpha") or
/// |β| ≥ β_max(α) ("beta", see [`max_along_flow_angle`]).
pub fn critical_shields_ratio(slope: &Slope, repose: f64) -> Result<f64, OutOfRange> {
    let mu = check_slope(slope, repose)?;
    let ta = slope.alpha.tan();
    let root = (1.0 - ta * ta / (mu * mu)).sqrt();
    positive(
        slope.beta.cos() * (slope.alpha.cos() * root - slope.beta.tan() / mu),
        slope,
        repose,
    )
}

/// Guards the last ulp at β → β_max, where rounding could give θc ≤ 0 inside the open range.
fn positive(ratio: f64, slope: &Slope, repose: f64) -> Result<f64, OutOfRange> {
    if ratio > 0.0 {
        return Ok(ratio);
    }
    let beta_max = max_along_flow_angle(slope.alpha, repose)?;
    Err(OutOfRange::new(
        "beta",
        slope.beta,
        format!("({}, {}) rad with θc > 0", -beta_max, beta_max),
    ))
}

/// Eq 4.12 (β = 0, Fredsøe & Deigaard 1992 example 7.3): θc/θc0 = cos α √(1 − tan²α/tan²Φ).
/// |α| < Φ.
pub fn transverse_slope_ratio(alpha: f64, repose: f64) -> Result<f64, OutOfRange> {
    let mu = check_slope(&Slope { alpha, beta: 0.0 }, repose)?;
    let ta = alpha.tan();
    Ok(alpha.cos() * (1.0 - ta * ta / (mu * mu)).sqrt())
}

/// Eq 4.13 (α = 0, Fredsøe & Deigaard 1992 example 7.4): θc/θc0 = cos β (1 − tan β / tan Φ).
/// |β| < Φ; β > 0 (waves up-slope, offshore drag down-slope) lowers θc.
pub fn along_flow_slope_ratio(beta: f64, repose: f64) -> Result<f64, OutOfRange> {
    let slope = Slope { alpha: 0.0, beta };
    let mu = check_slope(&slope, repose)?;
    positive(beta.cos() * (1.0 - beta.tan() / mu), &slope, repose)
}

/// Critical free-stream velocity ratio u_c/u_c0 = √(θc/θc0): eq 4.3 at fixed c_f, s, g, D
/// with θc/θc0 from eq 4.11. Same ranges as [`critical_shields_ratio`].
pub fn critical_velocity_ratio(slope: &Slope, repose: f64) -> Result<f64, OutOfRange> {
    Ok(critical_shields_ratio(slope, repose)?.sqrt())
}

/// Dimensionless grain size D* = D ((s − 1) g / ν²)^{1/3} (Soulsby 1997 eq 75).
/// `kinematic_viscosity` ν in m² s⁻¹ (> 0).
pub fn dimensionless_grain_size(
    grain: &Grain,
    kinematic_viscosity: f64,
) -> Result<f64, OutOfRange> {
    let nu = require_open(
        "kinematic_viscosity",
        kinematic_viscosity,
        0.0,
        f64::INFINITY,
    )?;
    Ok(grain.diameter * ((grain.relative_density - 1.0) * grain.gravity / (nu * nu)).cbrt())
}

/// Soulsby (1997, eq 77) flat-bed critical Shields parameter:
/// θcr = 0.30/(1 + 1.2 D*) + 0.055 (1 − exp(−0.020 D*)).
pub fn soulsby_critical_shields(
    grain: &Grain,
    kinematic_viscosity: f64,
) -> Result<f64, OutOfRange> {
    let d_star = dimensionless_grain_size(grain, kinematic_viscosity)?;
    Ok(0.30 / (1.0 + 1.2 * d_star) + 0.055 * (1.0 - (-0.020 * d_star).exp()))
}
