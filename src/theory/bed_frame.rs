//! Gravity in the frame of a sloping bed (seed §4.4.5.1, eqs 4.4–4.5).
//!
//! Two right-handed frames are used:
//! - the *seed frame* of eq 4.5, after the two rotations of eq 4.4:
//!   x′ along the flow (wave propagation, onshore), y′ bed-normal up, z′ transverse;
//! - the *simulation frame* of surfdem: x along the flow, y transverse, z bed-normal up.
//!
//! They share the flow axis and the bed normal; right-handedness then forces
//! y_sim = −z′ (x′ × (−z′) = y′). Sign conventions (see `spec/bed-frame.md`):
//! - β > 0: waves propagate up-slope, gravity has a component along −x (opposing onshore flow);
//! - α > 0: gravity has a transverse component along +z′ = −y_sim (downhill is −y in surfdem).

use super::input::{require_open, OutOfRange};

/// Orientation of the local bed: α transverse to the flow, β along it, radians (seed Fig. 4.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slope {
    /// Transverse ("alongshore") angle α, rad; the second rotation, about x′.
    pub alpha: f64,
    /// Along-flow ("cross-shore") angle β, rad; the first rotation; > 0 = waves propagate up-slope.
    pub beta: f64,
}

impl Slope {
    /// A slope with |α| < π/2 and |β| < π/2 (beyond that the bed is vertical or overturned).
    pub fn new(alpha: f64, beta: f64) -> Result<Self, OutOfRange> {
        let half_pi = std::f64::consts::FRAC_PI_2;
        Ok(Self {
            alpha: require_open("alpha", alpha, -half_pi, half_pi)?,
            beta: require_open("beta", beta, -half_pi, half_pi)?,
        })
    }

    /// Same as [`Slope::new`] with the angles in degrees.
    pub fn from_degrees(alpha_deg: f64, beta_deg: f64) -> Result<Self, OutOfRange> {
        Self::new(alpha_deg.to_radians(), beta_deg.to_radians()).map_err(|e| {
            let value = if e.name == "alpha" {
                alpha_deg
            } else {
                beta_deg
            };
            OutOfRange::new(e.name, value, "(-90, 90) degrees")
        })
    }

    /// Euler matrix of eq 4.4 (Goldstein 1980 p. 147 with ψ = 0, φ → β, θ → α):
    /// rows (cos β, sin β, 0), (−cos α sin β, cos α cos β, sin α), (sin α sin β, −sin α cos β, cos α).
    /// Maps components in the gravity-aligned frame (gravity along −y) to the seed bed frame.
    pub fn euler_matrix(&self) -> [[f64; 3]; 3] {
        let (sa, ca) = self.alpha.sin_cos();
        let (sb, cb) = self.beta.sin_cos();
        [
            [cb, sb, 0.0],
            [-ca * sb, ca * cb, sa],
            [sa * sb, -sa * cb, ca],
        ]
    }

    /// Rotate a vector given in the gravity-aligned frame into the seed bed frame: v′ = A v (eq 4.4).
    pub fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        let a = self.euler_matrix();
        std::array::from_fn(|i| a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2])
    }

    /// Gravity in the seed bed frame (x′ flow, y′ normal, z′ transverse), eq 4.5:
    /// g′ = A (0, −g, 0) = −g (sin β, cos α cos β, −sin α cos β). `g` in m s⁻².
    pub fn gravity_seed_frame(&self, g: f64) -> [f64; 3] {
        self.rotate([0.0, -g, 0.0])
    }

    /// Gravity in the surfdem simulation frame (x flow, y transverse, z normal up), from eq 4.5
    /// with y = −z′, z = y′: g_sim = (−g sin β, −g sin α cos β, −g cos α cos β).
    pub fn gravity_sim_frame(&self, g: f64) -> [f64; 3] {
        seed_to_sim(self.gravity_seed_frame(g))
    }
}

/// Components in the seed bed frame (x′, y′, z′) → simulation frame (x, y, z) = (x′, −z′, y′).
pub fn seed_to_sim(v: [f64; 3]) -> [f64; 3] {
    [v[0], -v[2], v[1]]
}

/// Components in the simulation frame (x, y, z) → seed bed frame (x′, y′, z′) = (x, z, −y).
pub fn sim_to_seed(v: [f64; 3]) -> [f64; 3] {
    [v[0], v[2], -v[1]]
}
