//! Body ↔ space frame maps and the rotational kinematic quantities (seed §5.3.2:
//! torque to body components, rotational velocity back to space).

use nalgebra::{UnitQuaternion, Vector3};

/// Body-frame vector to the space frame, v_s = R(q) v_b (seed §5.3.2).
#[inline]
pub fn body_to_space(q: &UnitQuaternion<f64>, v_body: &Vector3<f64>) -> Vector3<f64> {
    q.transform_vector(v_body)
}

/// Space-frame vector to the body frame, v_b = R(q)ᵀ v_s (seed §5.3.2: "the
/// components of the net torque in the body coordinate system").
#[inline]
pub fn space_to_body(q: &UnitQuaternion<f64>, v_space: &Vector3<f64>) -> Vector3<f64> {
    q.inverse_transform_vector(v_space)
}

/// Space-frame angular velocity from the space-frame angular momentum,
/// ω_s = R I⁻¹ Rᵀ L (Goldstein 1980 §5.1, body tensor diagonal: seed eq 5.4).
#[inline]
pub fn angular_velocity_space(
    q: &UnitQuaternion<f64>,
    l_space: &Vector3<f64>,
    inertia: &Vector3<f64>,
) -> Vector3<f64> {
    body_to_space(q, &space_to_body(q, l_space).component_div(inertia))
}

/// Space-frame angular momentum from the space-frame angular velocity,
/// L = R I Rᵀ ω_s (Goldstein 1980 §5.1, body tensor diagonal: seed eq 5.4).
#[inline]
pub fn angular_momentum_space(
    q: &UnitQuaternion<f64>,
    omega_space: &Vector3<f64>,
    inertia: &Vector3<f64>,
) -> Vector3<f64> {
    body_to_space(q, &space_to_body(q, omega_space).component_mul(inertia))
}

/// Rotational kinetic energy T = ½ Σ π_i² / I_i with π = Rᵀ L the body-frame
/// angular momentum (Goldstein 1980 §5.1), in joules.
#[inline]
pub fn rotational_energy(
    q: &UnitQuaternion<f64>,
    l_space: &Vector3<f64>,
    inertia: &Vector3<f64>,
) -> f64 {
    let pi = space_to_body(q, l_space);
    0.5 * pi.component_mul(&pi).component_div(inertia).sum()
}
