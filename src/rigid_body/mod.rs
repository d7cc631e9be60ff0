//! Rigid-body rotation of composite particles (seed §5.3.2).
//!
//! # Conventions
//! * Orientation: a unit quaternion `q` that maps **body-frame** vectors to the
//!   **space** frame, `v_space = q ⊗ v_body ⊗ q⁻¹` (`q * v` in nalgebra). The body
//!   frame is the principal frame about the centre of mass, body axis 3 being the
//!   symmetry axis ẑ' of a composite particle (seed Fig. 5.1, eqs 5.9).
//! * Principal moments `inertia = (I1, I2, I3)` (kg m²) in the body frame.
//! * State for the symplectic stepper: `q` and the space-frame angular momentum
//!   `L` (kg m² s⁻¹); ω is derived from them (`angular_velocity_space`).
//!
//! The seed tracks only the body-axis unit vector ẑ' (§5.3.2). A quaternion also
//! tracks the spin about ẑ', which asymmetric bodies and output need, and it is
//! renormalised at no cost to a rotation, whereas an integrated axis vector drifts
//! off the unit sphere.
//!
//! # Rotational velocity Verlet (for the engine)
//! With τ the space-frame torque about the CM (§5.3.1), one step of length `dt` is
//! ```text
//! L += τ(q) dt/2;                         // half kick
//! free_rotation_step(&mut q, &L, &I, dt); // exact (I1 = I2) or 1-2-3-2-1 splitting
//! τ = torques at the new q;               // force stage
//! L += τ(q) dt/2;                         // half kick
//! ```
//! Each part is a symplectic map and the sequence is symmetric, so the whole step
//! is symplectic, time-reversible and second-order (Dullweber, Leimkuhler &
//! McLachlan 1997, J. Chem. Phys. 107:5840).
//!
//! For a predictor–corrector stepper (as in the seed's code) `euler_rhs` and
//! `quaternion_rate` give the body-frame Euler equations and the quaternion rate.

mod euler;
mod frames;
mod free_rotation;

pub use euler::{euler_rhs, quaternion_rate};
pub use frames::{
    angular_momentum_space, angular_velocity_space, body_to_space, rotational_energy, space_to_body,
};
pub use free_rotation::{free_rotation_step, splitting_step, symmetric_axis};

use nalgebra::Vector3;

/// Bad principal moments of inertia given by the user.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RigidBodyError {
    /// A principal moment is not finite and positive.
    #[error("principal moment I{axis} = {value} kg m² must be finite and > 0")]
    NonPositiveMoment {
        /// Body axis (1, 2 or 3).
        axis: usize,
        /// The offending value.
        value: f64,
    },
    /// The moments violate the triangle inequality I_i ≤ I_j + I_k of a real body.
    #[error("principal moments {moments:?} violate I{axis} <= sum of the other two")]
    TriangleInequality {
        /// Body axis (1, 2 or 3) whose moment is too large.
        axis: usize,
        /// The three moments (I1, I2, I3).
        moments: [f64; 3],
    },
}

/// Checks principal moments before they reach the steppers, which assume them
/// valid: each finite and positive, and I_i ≤ I_j + I_k (from
/// I_i = ∫ρ(x_j² + x_k²) dV, seed eq 5.3), with a 1e-12 relative slack for round-off
/// in moments of thin bodies computed from eqs 5.5/5.9.
pub fn check_inertia(inertia: &Vector3<f64>) -> Result<(), RigidBodyError> {
    for (i, &value) in inertia.iter().enumerate() {
        if !(value.is_finite() && value > 0.0) {
            return Err(RigidBodyError::NonPositiveMoment { axis: i + 1, value });
        }
    }
    let sum = inertia.sum();
    for (i, &value) in inertia.iter().enumerate() {
        if value > (sum - value) * (1.0 + 1e-12) {
            return Err(RigidBodyError::TriangleInequality {
                axis: i + 1,
                moments: [inertia.x, inertia.y, inertia.z],
            });
        }
    }
    Ok(())
}
