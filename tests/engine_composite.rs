//! Composite particles (seed §5.3): torque-free precession at (I3 − I1)/I1 ω3 (Euler's
//! equations), conservation of energy and angular momentum, and an elastic bounce on the plane.

mod engine_support;

use engine_support::config;
use nalgebra::{UnitQuaternion, Vector3};
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::engine::{Stepper, World};
use surfdem::particle::ParticleSet;
use surfdem::shape::composite::Composite;

fn shape() -> Composite {
    Composite::new(0.5e-3, 0.6, 1.2).unwrap()
}

/// A free composite spinning about a tilted axis: ω_body = (ω⊥, 0, ω3).
fn free_top(stepper: Stepper, dt: f64) -> World {
    let mut cfg = config(dt, 1e5, 0.6, 0.5);
    cfg.stepper = stepper;
    cfg.effects.contacts = false;
    let q = UnitQuaternion::from_euler_angles(0.3, -0.2, 0.7);
    let omega_space = q * Vector3::new(40.0, 0.0, 300.0);
    let mut p = ParticleSet::new();
    p.add_composite_shape(
        &shape(),
        QUARTZ_DENSITY,
        Vector3::new(0.01, 0.01, 0.01),
        Vector3::new(0.1, 0.0, 0.0),
        omega_space,
        q,
    )
    .unwrap();
    World::new(cfg, p).unwrap()
}

/// Runs `steps` and returns (unwrapped angle of ω⊥ in the body frame, rel. energy drift,
/// rel. |ΔL|).
fn precess(w: &mut World, steps: u64) -> (f64, f64, f64) {
    let body_w = |w: &World| w.orientation(0).inverse() * w.omega(0);
    let e0 = w.kinetic_energy();
    let l0 = w.bodies().angular_momentum[0];
    let mut angle = 0.0;
    let mut prev = body_w(w);
    for _ in 0..steps {
        w.step();
        let now = body_w(w);
        angle += (prev.x * now.y - prev.y * now.x).atan2(prev.x * now.x + prev.y * now.y);
        prev = now;
    }
    let de = (w.kinetic_energy() - e0).abs() / e0;
    let dl = (w.bodies().angular_momentum[0] - l0).norm() / l0.norm();
    (angle, de, dl)
}

fn expected_rate() -> f64 {
    let [i1, _, i3] = shape().inertia_cm(QUARTZ_DENSITY);
    (i3 - i1) / i1 * 300.0
}

#[test]
fn euler_torque_free_composite_precesses_at_i3_minus_i1_over_i1_omega3() {
    let omega_p = expected_rate();
    for stepper in [Stepper::VelocityVerlet, Stepper::Gear] {
        let dt = 2e-6;
        let steps = 100_000;
        let mut w = free_top(stepper, dt);
        let (angle, de, dl) = precess(&mut w, steps);
        let expected = omega_p * dt * steps as f64;
        println!("{stepper:?}: precession angle {angle:.9} rad, expected {expected:.9} rad; energy drift {de:.2e}, |ΔL|/L {dl:.2e}");
        // dt |ω| = 6e-4 rad per step: second-order phase error ~ (dt ω)² over 1e5 steps is
        // far below 1e-6 relative; we allow 1e-6.
        assert!(
            (angle - expected).abs() < 1e-6 * expected.abs(),
            "{angle} vs {expected}"
        );
        assert!(de < 1e-6 && dl < 1e-6, "energy {de}, L {dl}");
    }
}

#[test]
#[ignore = "10⁶ steps (≈ 10 s in release): run by the validate step"]
fn euler_torque_free_composite_drift_below_1e_6_over_1e6_steps() {
    for stepper in [Stepper::VelocityVerlet, Stepper::Gear] {
        let mut w = free_top(stepper, 2e-6);
        let (angle, de, dl) = precess(&mut w, 1_000_000);
        let expected = expected_rate() * 2.0;
        println!("{stepper:?} 1e6 steps: angle {angle:.9} vs {expected:.9}; energy drift {de:.2e}, |ΔL|/L {dl:.2e}");
        assert!((angle - expected).abs() < 1e-6 * expected.abs());
        assert!(de < 1e-6 && dl < 1e-6, "energy {de}, L {dl}");
    }
}

/// Elastic (k1 = k2), frictionless composite dropped tilted on the plane: total energy
/// (kinetic + gravitational + ½ k1 a² of each sphere's overlap) is conserved.
#[test]
fn eq_3_9_composite_bouncing_on_plane_conserves_energy_when_k1_equals_k2() {
    // Soft contacts keep the run short: 100 steps per t_c, 0.1 s, overlaps ~1 % of d.
    let k1 = 1e2;
    let s = shape();
    let m = s.mass(QUARTZ_DENSITY);
    for stepper in [Stepper::VelocityVerlet, Stepper::Gear] {
        let dt = std::f64::consts::PI * (m / k1).sqrt() / 100.0;
        let mut cfg = config(dt, k1, 1.0, 0.0);
        cfg.stepper = stepper;
        cfg.effects.plane = true;
        cfg.effects.gravity = Some(Vector3::new(0.0, 0.0, -GRAVITY));
        let mut p = ParticleSet::new();
        let q = UnitQuaternion::from_euler_angles(1.0, 0.4, 0.0);
        p.add_composite_shape(
            &s,
            QUARTZ_DENSITY,
            Vector3::new(0.01, 0.01, 1.5e-3),
            Vector3::new(0.05, 0.0, -0.2),
            Vector3::new(0.0, 50.0, 0.0),
            q,
        )
        .unwrap();
        let mut w = World::new(cfg, p).unwrap();
        let energy = |w: &World| {
            let el = w.elements();
            let spring: f64 = el
                .position
                .iter()
                .zip(&el.radius)
                .map(|(x, r)| {
                    let a = (r - x.z).max(0.0);
                    0.5 * k1 * a * a
                })
                .sum();
            w.kinetic_energy() + m * GRAVITY * w.position(0).z + spring
        };
        let e0 = energy(&w);
        let mut worst: f64 = 0.0;
        let mut bounces = 0;
        let mut touching = false;
        for _ in 0..(0.1 / dt) as u64 {
            w.step();
            worst = worst.max((energy(&w) - e0).abs() / e0);
            let t = w.force(0).z > 0.0;
            if t && !touching {
                bounces += 1;
            }
            touching = t;
        }
        println!(
            "{stepper:?}: composite bounces {bounces}, worst relative energy error {worst:.2e}"
        );
        assert!(bounces >= 2, "only {bounces} bounces");
        // O(dt²) error of the integrators at 100 steps per t_c (spec/steppers.md): 1e-3.
        assert!(worst < 1e-3, "energy error {worst}");
    }
}
