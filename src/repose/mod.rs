//! Angle of repose by tilting gravity (seed §5.5, §4.4.4, Fig. 5.4). Spec: `spec/repose.md`.
//!
//! Protocol: `n` identical grains (spheres, or composites R2:R1, γ2 of seed §5.2) are
//! placed on a jittered cubic lattice ([`crate::bed::lattice`]) above the smooth plane
//! z = 0, which carries one row of fixed spherical stoppers along y (normal to the tilt
//! direction x); x and y are periodic and there is no fluid. The grains settle under
//! g = (0, 0, −g) until the kinetic energy per grain falls below a threshold. Gravity is
//! then rotated about y, g = (−g sin θ, 0, −g cos θ) (eq 4.5 with α = 0, β = θ, in the
//! simulation frame: [`crate::theory::bed_frame::Slope::gravity_sim_frame`]), so down-slope is −x. θ starts at θ0
//! and grows by Δθ after every hold of t_h seconds (seed: 0.1° per 1 s).
//!
//! Failure is sustained motion: the bed is *moving at the end* of the hold at θ and at the
//! end of every following hold until `sustain_s` has passed (seed §5.5: "one second of
//! real time is sufficient for complete failure of the bed to develop"). "Moving" means the
//! mean down-slope speed of the mobile grains over the last `end_window` of the hold,
//! −⟨Δx⟩/Δt (unwrapped across the periodic seam), exceeds v* (units of √(g d), d = 2 R1).
//! An arrested slip, which stops within that time, is not a failure. The critical angle for
//! v* is that θ (the seed's convention: the angle at which failure is observed, precision
//! Δθ). Several v* are tracked in one run.
//! After failure gravity is rotated back by Δθ per hold (seed §5.5); the stop angle for v*
//! is the first tilt on the way back at which the bed is at rest (end speed < v*).

mod failure;
mod protocol;
pub mod repeats;
pub mod report;
pub mod table;
mod validate;

pub use failure::{critical_angle, displacement_angle, following_holds, stop_angle, Failure, Hold};
pub use protocol::{run, settled_bed};
pub use validate::validate;

use crate::constants::QUARTZ_DENSITY;
use crate::contact::ContactError;
use crate::engine::EngineError;
use crate::particle::ParticleError;
use crate::shape::composite::Composite;
use crate::validate::OutOfRange;

/// A parameter outside its range, or a failure of a lower layer.
#[derive(Debug, thiserror::Error)]
pub enum ReposeError {
    /// A parameter, a bed or a shape out of range.
    #[error(transparent)]
    OutOfRange(#[from] OutOfRange),
    #[error(transparent)]
    Engine(#[from] EngineError),
    #[error(transparent)]
    Contact(#[from] ContactError),
    #[error(transparent)]
    Particle(#[from] ParticleError),
    /// The worker threads could not start.
    #[error("{0}")]
    Threads(String),
    /// The bed could not be built (the scene builder's message).
    #[error("{0}")]
    Bed(String),
}

/// Grain shape.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum GrainShape {
    Sphere,
    /// Two overlapping spheres (seed §5.2): R2 = ratio·R1, angle γ2 (rad).
    Composite {
        ratio: f64,
        gamma2: f64,
    },
}

/// Tilt schedule (seed §5.5: θ0 = 0, Δθ = 0.1°, t_h = 1 s).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Tilt {
    pub start_deg: f64,
    pub step_deg: f64,
    pub hold_s: f64,
    /// Give up (no failure) after the hold at this angle.
    pub max_deg: f64,
    /// Gravity is turned from the normal to θ0 linearly over this time (s) before the
    /// first hold (0: a jump). A sudden jump to θ0 loads the elastic contact network
    /// dynamically (overshoot) and made some beds fail at θ0 well below their angle.
    pub ramp_s: f64,
    /// After failure, rotate back by Δθ per hold until the bed is at rest (seed §5.5).
    pub rotate_back: bool,
}

/// Everything one run needs.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ReposeSetup {
    pub grains: usize,
    /// Radius R1 of the (larger) sphere (m); d = 2 R1 is the length unit below.
    pub radius: f64,
    pub density: f64,
    pub shape: GrainShape,
    /// Walton–Braun loading stiffness k1 (N/m), restitution e, friction μ (eqs 3.7–3.10).
    pub k1: f64,
    pub restitution: f64,
    pub friction: f64,
    /// Periodic box [lx, ly] in units of d.
    pub box_d: [f64; 2],
    /// Stopper diameter in units of d (stoppers touch each other along y).
    pub stopper_d: f64,
    /// Lattice gap (fraction of the grain's bounding diameter) and jitter in [0, 1].
    pub lattice_gap: f64,
    pub lattice_jitter: f64,
    /// dt = (smallest collision time) / steps_per_collision.
    pub steps_per_collision: f64,
    /// Settled when KE per grain < settle_ke · m g d (checked every 10 ms).
    pub settle_ke: f64,
    /// Give up settling after this time (the run still proceeds; `settled` = false).
    pub settle_max_s: f64,
    /// Gentle deposition: speeds capped to this (m/s) while settling (spec/bed.md).
    pub settle_max_speed: Option<f64>,
    pub tilt: Tilt,
    pub failure: Failure,
    pub seed: u64,
}

impl ReposeSetup {
    /// Sphericity of the grain shape (1 for a sphere; `Composite::sphericity` at R1 =
    /// `radius`).
    pub fn sphericity(&self) -> f64 {
        match self.shape {
            GrainShape::Sphere => 1.0,
            GrainShape::Composite { ratio, gamma2 } => {
                Composite::new(self.radius, ratio, gamma2).map_or(f64::NAN, |c| c.sphericity())
            }
        }
    }

    /// The seed's bed (§5.5): 250 quartz grains R1 = 2.5 mm, k1 = 1e5 N/m, e = 0.6, μ = 1,
    /// tilted 0.1° per second; box, stoppers and thresholds are our choices (spec/repose.md).
    pub fn seed_spheres() -> Self {
        Self {
            grains: 250,
            radius: 2.5e-3,
            density: QUARTZ_DENSITY,
            shape: GrainShape::Sphere,
            k1: 1e5,
            restitution: 0.6,
            friction: 1.0,
            box_d: [6.0, 6.0],
            stopper_d: 1.0,
            lattice_gap: 0.1,
            lattice_jitter: 0.5,
            steps_per_collision: 30.0,
            settle_ke: 1e-5,
            settle_max_s: 3.0,
            settle_max_speed: None,
            tilt: Tilt {
                start_deg: 0.0,
                step_deg: 0.1,
                hold_s: 1.0,
                max_deg: 60.0,
                ramp_s: 0.0,
                rotate_back: true,
            },
            failure: Failure {
                speeds: vec![1e-2, 1e-3, 1e-4],
                end_window: 0.2,
                sustain_s: 1.0,
            },
            seed: 1,
        }
    }
}

/// Result of one run.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ReposeResult {
    /// Critical angle for `failure.speeds[0]` (degrees); None if the bed held to max_deg.
    pub critical_angle_deg: Option<f64>,
    /// Critical angle for each speed v*, in the order given.
    pub angles_by_threshold: Vec<Option<f64>>,
    /// Stop angle on the way back for each v* (None: not rotated back, or still moving at 0°).
    pub stop_by_threshold: Vec<Option<f64>>,
    pub sphericity: f64,
    pub settled: bool,
    /// Settling time (s).
    pub settle_s: f64,
    /// KE per grain at the end of settling, units of m g d.
    pub settle_ke: f64,
    /// Mean height of the grain centres after settling (units of d).
    pub bed_height_d: f64,
    pub dt: f64,
    pub steps: u64,
    /// Largest overlap of the run, as a fraction of the smaller diameter of the pair
    /// (seed §3.3.2 asks for < 1 %).
    pub max_overlap_fraction: f64,
    pub simulated_s: f64,
    pub wall_s: f64,
    pub holds: Vec<Hold>,
}
