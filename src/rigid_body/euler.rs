//! Right-hand sides for a predictor–corrector stepper (seed §5.3.2: "solving
//! Euler's equations of motion for a rigid body" in the body frame).

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// Euler's equations in the principal body frame (Goldstein 1980 §5.5),
/// dω/dt = I⁻¹ (τ − ω × Iω), in rad s⁻²; `torque_body` in N m.
#[inline]
pub fn euler_rhs(
    omega_body: &Vector3<f64>,
    torque_body: &Vector3<f64>,
    inertia: &Vector3<f64>,
) -> Vector3<f64> {
    let l_body = omega_body.component_mul(inertia);
    (torque_body - omega_body.cross(&l_body)).component_div(inertia)
}

/// Quaternion rate for a body-to-space quaternion, dq/dt = ½ q ⊗ (0, ω_body)
/// (equivalently ½ (0, ω_space) ⊗ q), from R(t + dt) = R(t) R(ω_body dt) to first
/// order in dt.
/// The result is tangent to the unit sphere (q · dq/dt = 0).
#[inline]
pub fn quaternion_rate(q: &UnitQuaternion<f64>, omega_body: &Vector3<f64>) -> Quaternion<f64> {
    (q.quaternion() * Quaternion::from_imag(*omega_body)) * 0.5
}
