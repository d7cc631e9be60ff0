//! Drag on a sphere (seed eq 3.13) and its terminal settling velocity; Ferguson & Church
//! (2004) for comparison. Checks: `spec/settling.md`.

use super::input::{require_open, OutOfRange, SubmergedGrain};

/// Particle Reynolds number Re_s = U_rel D / ν (seed after eq 3.13). `speed` |U_rel| in m s⁻¹
/// (sign ignored), D in m, ν in m² s⁻¹.
pub fn particle_reynolds(speed: f64, diameter: f64, kinematic_viscosity: f64) -> f64 {
    speed.abs() * diameter / kinematic_viscosity
}

/// Eq 3.13: C_d = 24/Re + 4/√Re + 0.4, the still-water drag coefficient of a sphere.
/// Valid for Re > 0 (C_d → ∞ as Re → 0; the drag force C_d Re² stays finite).
pub fn drag_coefficient(reynolds: f64) -> f64 {
    24.0 / reynolds + 4.0 / reynolds.sqrt() + 0.4
}

/// A sphere settling in still fluid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settler {
    /// Diameter D, m.
    pub diameter: f64,
    /// Grain density ρs, kg m⁻³ (> ρ).
    pub grain_density: f64,
    /// Fluid density ρ, kg m⁻³.
    pub fluid_density: f64,
    /// Kinematic viscosity ν, m² s⁻¹.
    pub kinematic_viscosity: f64,
    /// Gravity g, m s⁻².
    pub gravity: f64,
}

/// Terminal state of a settling sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settling {
    /// Terminal velocity w, m s⁻¹ (downward speed).
    pub velocity: f64,
    /// Re = w D / ν.
    pub reynolds: f64,
    /// C_d(Re) from eq 3.13.
    pub drag_coefficient: f64,
    /// Newton/bisection iterations used.
    pub iterations: u32,
}

/// Shape constants (C1, C2) of Ferguson & Church (2004, Table 1, eq 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FergusonChurchShape {
    /// Smooth spheres: C1 = 18, C2 = 0.4.
    Sphere,
    /// Natural sieved sand: C1 = 18, C2 = 1.0.
    NaturalSand,
}

impl FergusonChurchShape {
    fn constants(self) -> (f64, f64) {
        match self {
            Self::Sphere => (18.0, 0.4),
            Self::NaturalSand => (18.0, 1.0),
        }
    }
}

const MAX_ITERATIONS: u32 = 200;

impl Settler {
    /// Validated input: D, ν, g > 0 and ρs > ρ > 0, all finite.
    pub fn new(
        diameter: f64,
        grain_density: f64,
        fluid_density: f64,
        kinematic_viscosity: f64,
        gravity: f64,
    ) -> Result<Self, OutOfRange> {
        let g = SubmergedGrain::new(diameter, grain_density, fluid_density, gravity)?;
        Ok(Self {
            diameter: g.diameter,
            grain_density: g.grain_density,
            fluid_density: g.fluid_density,
            kinematic_viscosity: require_open(
                "kinematic_viscosity",
                kinematic_viscosity,
                0.0,
                f64::INFINITY,
            )?,
            gravity: g.gravity,
        })
    }

    /// Submerged specific gravity R = s − 1 = (ρs − ρ)/ρ.
    fn submerged_specific_gravity(&self) -> f64 {
        (self.grain_density - self.fluid_density) / self.fluid_density
    }

    /// Stokes' law w_St = (s − 1) g D² / (18 ν): the limit of the balance below as Re → 0.
    pub fn stokes_velocity(&self) -> f64 {
        self.submerged_specific_gravity() * self.gravity * self.diameter * self.diameter
            / (18.0 * self.kinematic_viscosity)
    }

    /// Terminal velocity from (ρs − ρ) g V = ½ ρ C_d(Re) A w² with C_d of eq 3.13,
    /// V = πD³/6, A = πD²/4. Dividing by ½ ρ A and writing x = √w turns it into
    /// f(x) = a x² + b x³ + c x⁴ − K = 0 with a = 24ν/D, b = 4√(ν/D), c = 0.4, K = (4/3)(s − 1) g D.
    /// f is increasing and convex for x > 0 with f(0) < 0, so the root is unique and bracketed by
    /// [0, x_hi], x_hi² = min(Stokes K/a, Newton-drag √(K/c)) (each drops positive terms, so
    /// f(x_hi) ≥ 0). Newton's method from x_hi then decreases monotonically and converges
    /// quadratically; a bisection step is taken if an iterate ever leaves the bracket (rounding).
    /// Stops when the step is below 4 ulp of x (relative force-balance error ~1e-15).
    pub fn terminal_velocity(&self) -> Settling {
        let d = self.diameter;
        let nu = self.kinematic_viscosity;
        let (a, b, c) = (24.0 * nu / d, 4.0 * (nu / d).sqrt(), 0.4);
        let k = 4.0 / 3.0 * self.submerged_specific_gravity() * self.gravity * d;
        let f = |x: f64| x * x * (a + x * (b + c * x)) - k;
        let df = |x: f64| x * (2.0 * a + x * (3.0 * b + 4.0 * c * x));
        let (mut lo, mut hi) = (0.0_f64, (k / a).min((k / c).sqrt()).sqrt());
        let mut x = hi;
        let mut iterations = 0;
        while iterations < MAX_ITERATIONS {
            iterations += 1;
            let residual = f(x);
            if residual == 0.0 {
                break;
            }
            if residual > 0.0 {
                hi = x;
            } else {
                lo = x;
            }
            let newton = x - residual / df(x);
            let next = if (lo..=hi).contains(&newton) {
                newton
            } else {
                0.5 * (lo + hi)
            };
            let step = (next - x).abs();
            x = next;
            if step <= 4.0 * f64::EPSILON * x {
                break;
            }
        }
        let w = x * x;
        let reynolds = particle_reynolds(w, d, nu);
        Settling {
            velocity: w,
            reynolds,
            drag_coefficient: drag_coefficient(reynolds),
            iterations,
        }
    }

    /// Ferguson & Church (2004, eq 4): w = R g D² / (C1 ν + √(0.75 C2 R g D³)), R = s − 1, m s⁻¹.
    pub fn ferguson_church(&self, shape: FergusonChurchShape) -> f64 {
        let (c1, c2) = shape.constants();
        let rgd = self.submerged_specific_gravity() * self.gravity * self.diameter;
        rgd * self.diameter
            / (c1 * self.kinematic_viscosity
                + (0.75 * c2 * rgd * self.diameter * self.diameter).sqrt())
    }
}
