//! Solid homogeneous sphere: the seed's default particle (chs. 2–4) and the
//! γ2 = 0 limit of the composite particle (Fig. 5.2a). Spec: `spec/shape-sphere.md`.

use crate::validate::OutOfRange;
use std::f64::consts::PI;

/// A solid sphere of radius `radius` (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    pub radius: f64,
}

impl Sphere {
    /// Validated constructor: `radius` must be finite and > 0 (m).
    pub fn new(radius: f64) -> Result<Sphere, OutOfRange> {
        super::positive_length("radius", radius).map(|radius| Sphere { radius })
    }

    /// Volume V = (4/3) π R³ (m³); eq 5.2 with γ1 = γ2 = 0.
    pub fn volume(&self) -> f64 {
        let r = self.radius;
        4.0 / 3.0 * PI * (r * r * r)
    }

    /// Mass m = ρ V (kg) for a density ρ in kg m⁻³.
    pub fn mass(&self, density: f64) -> f64 {
        density * self.volume()
    }

    /// Moment of inertia about any axis through the centre, I = (2/5) m R² (kg m²);
    /// eq 5.5c with γ1 = γ2 = 0 (Goldstein 1980, eq 5.8 integrated over a ball).
    pub fn moment_of_inertia(&self, density: f64) -> f64 {
        0.4 * self.mass(density) * self.radius * self.radius
    }

    /// Projected (silhouette) area π R² (m²), the same in every direction.
    pub fn projected_area(&self) -> f64 {
        PI * self.radius * self.radius
    }
}
