//! Range checks on user input shared by the theory modules: each failure names
//! the parameter, the rejected value and the allowed range.

use std::fmt;

/// A user input outside its allowed range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{param} = {value} is out of range: allowed {allowed}")]
pub struct OutOfRange {
    /// Name of the offending parameter, as the function documents it.
    pub param: &'static str,
    /// The rejected value.
    pub value: f64,
    /// The allowed range, in words.
    pub allowed: String,
}

impl OutOfRange {
    /// An error for `param = value`, allowed range described by `allowed`.
    pub fn new(param: &'static str, value: f64, allowed: impl fmt::Display) -> Self {
        Self {
            param,
            value,
            allowed: allowed.to_string(),
        }
    }
}

/// `Ok(value)` if `lo < value < hi` (open interval), else an [`OutOfRange`] error.
pub fn require_open(param: &'static str, value: f64, lo: f64, hi: f64) -> Result<f64, OutOfRange> {
    if value > lo && value < hi {
        Ok(value)
    } else {
        Err(OutOfRange::new(param, value, format!("({lo}, {hi})")))
    }
}

/// `Ok(value)` if `lo ≤ value < ∞`, else an [`OutOfRange`] error.
pub fn require_at_least(param: &'static str, value: f64, lo: f64) -> Result<f64, OutOfRange> {
    if value >= lo && value.is_finite() {
        Ok(value)
    } else {
        Err(OutOfRange::new(param, value, format!("[{lo}, inf)")))
    }
}

/// `Ok(value)` if `value` is finite, else an [`OutOfRange`] error.
pub fn require_finite(param: &'static str, value: f64) -> Result<f64, OutOfRange> {
    require_open(param, value, f64::NEG_INFINITY, f64::INFINITY)
}

/// A grain in a fluid under gravity, validated once: D > 0 m, ρs > ρ > 0 kg m⁻³,
/// g > 0 m s⁻², all finite (the parameters of eqs 3.6, 3.13 and the Φ scale).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubmergedGrain {
    pub diameter: f64,
    pub grain_density: f64,
    pub fluid_density: f64,
    pub gravity: f64,
}

impl SubmergedGrain {
    pub fn new(
        diameter: f64,
        grain_density: f64,
        fluid_density: f64,
        gravity: f64,
    ) -> Result<Self, OutOfRange> {
        let inf = f64::INFINITY;
        let fluid_density = require_open("fluid_density", fluid_density, 0.0, inf)?;
        Ok(Self {
            grain_density: require_open("grain_density", grain_density, fluid_density, inf)?,
            diameter: require_open("diameter", diameter, 0.0, inf)?,
            gravity: require_open("gravity", gravity, 0.0, inf)?,
            fluid_density,
        })
    }

    /// Submerged specific gravity s − 1 = (ρs − ρ)/ρ.
    pub fn submerged_specific_gravity(&self) -> f64 {
        (self.grain_density - self.fluid_density) / self.fluid_density
    }
}
