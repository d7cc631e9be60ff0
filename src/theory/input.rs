//! The theory modules' validated inputs; their range checks are the crate's
//! (`crate::validate`), re-exported here for them.

pub use crate::validate::{require_at_least, require_finite, require_open, OutOfRange};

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
