//! Binary collisions: Walton–Braun restitution (eq 3.9), contact duration, energy,
//! linear and angular momentum with friction (eqs 3.7–3.10).

mod engine_support;

use engine_support::{config, head_on, pair_tc, run_collision};
use nalgebra::Vector3;
use proptest::prelude::*;
use proptest::test_runner::Config as PropConfig;
use surfdem::constants::QUARTZ_DENSITY;
use surfdem::engine::World;
use surfdem::particle::ParticleSet;

const R: f64 = 0.5e-3;
const K1: f64 = 1e5;

/// Post-collision restitution of a head-on pair, with dt = t_c(k2) / n.
fn restitution(e: f64, n: f64) -> (f64, World) {
    let k2 = K1 / (e * e);
    let dt = pair_tc(R, k2) / n;
    let mut w = head_on(config(dt, K1, e, 0.5), R, 0.2, 1e-6);
    run_collision(&mut w, 100_000_000);
    let v_rel = w.velocity(1).z - w.velocity(0).z;
    (v_rel / 0.2, w)
}

proptest! {
    #![proptest_config(PropConfig { cases: 24, failure_persistence: None, ..PropConfig::default() })]

    /// eq 3.9: e = sqrt(k1/k2) for e in [0.1, 1]. The stepping error is O(dt²) (measured in
    /// engine_convergence); 3000 steps per unloading half period bring it below 1e-6.
    #[test]
    fn eq_3_9_restitution_is_sqrt_k1_over_k2(e in 0.1f64..=1.0) {
        let (got, _) = restitution(e, 3000.0);
        prop_assert!((got - e).abs() < 1e-6, "e = {e}, obtained {got}");
    }
}

/// Walton & Braun (1986): duration (π/2) sqrt(m_eff) (1/sqrt k1 + 1/sqrt k2).
#[test]
fn eq_3_8_contact_duration_walton_braun() {
    let e = 0.6;
    let k2 = K1 / (e * e);
    let m = surfdem::particle::sphere_mass(R, QUARTZ_DENSITY);
    let expected =
        std::f64::consts::FRAC_PI_2 * (0.5 * m).sqrt() * (1.0 / K1.sqrt() + 1.0 / k2.sqrt());
    let dt = pair_tc(R, k2) / 1000.0;
    let mut w = head_on(config(dt, K1, e, 0.5), R, 0.2, 1e-6);
    let steps = run_collision(&mut w, 10_000_000);
    let got = steps as f64 * dt;
    println!("contact duration: expected {expected:e} s, obtained {got:e} s (dt = {dt:e})");
    // Contact starts and ends between force evaluations: the count is off by at most one step
    // at each end.
    assert!((got - expected).abs() <= 2.0 * dt, "{got} vs {expected}");
}

/// k1 = k2: the collision is elastic; velocity Verlet returns the energy to 1e-9
/// relative with 40 000 steps per half period (its error is O(dt²)).
#[test]
fn eq_3_9_elastic_when_k1_equals_k2_energy_conserved() {
    let dt = pair_tc(R, K1) / 40_000.0;
    let mut w = head_on(config(dt, K1, 1.0, 0.5), R, 0.2, 1e-6);
    let e0 = w.kinetic_energy();
    run_collision(&mut w, 100_000_000);
    let rel = (w.kinetic_energy() - e0).abs() / e0;
    println!("elastic collision: relative energy change {rel:e}");
    assert!(rel < 1e-9, "relative energy change {rel}");
}

/// Random oblique collision of two spinning spheres of different sizes with friction.
fn oblique(seed: [f64; 8]) -> World {
    let [ra, rb, b, vx, vy, w1, w2, mu] = seed;
    let mut cfg = config(1.0, K1, 0.5, mu);
    let m = surfdem::particle::sphere_mass(ra.min(rb), QUARTZ_DENSITY);
    cfg.dt = std::f64::consts::PI * (0.5 * m / (K1 / 0.25)).sqrt() / 200.0;
    let c = 0.025;
    let mut p = ParticleSet::new();
    let d = ra + rb;
    // Start 1 % of d apart along the line of centres' x component.
    let dx = ((1.01 * d).powi(2) - (b * d).powi(2) - (0.3 * b * d).powi(2)).sqrt();
    p.add_sphere(
        Vector3::new(c - d, c, c),
        Vector3::new(vx, vy, 0.0),
        Vector3::new(w1, -w2, w2),
        ra,
        QUARTZ_DENSITY,
    )
    .unwrap();
    p.add_sphere(
        Vector3::new(c - d + dx, c + b * d, c + 0.3 * b * d),
        Vector3::new(-vx, 0.0, 0.1 * vy),
        Vector3::new(-w2, w1, 0.0),
        rb,
        QUARTZ_DENSITY,
    )
    .unwrap();
    World::new(cfg, p).unwrap()
}

fn total_mass(w: &World) -> f64 {
    w.bodies().mass.iter().sum()
}

proptest! {
    #![proptest_config(PropConfig { cases: 32, failure_persistence: None, ..PropConfig::default() })]

    /// Newton's third law per contact: total momentum is conserved to round-off.
    /// Each step adds ±f dt/(2m) to the velocities: the sum drifts by a few ulps per step.
    #[test]
    fn eq_3_10_oblique_friction_conserves_momentum_and_angular_momentum(
        ra in 0.4e-3f64..0.7e-3, rb in 0.4e-3f64..0.7e-3, b in -0.6f64..0.6,
        vx in 0.05f64..0.5, vy_frac in -0.4f64..0.4, w1 in -300.0f64..300.0, w2 in -300.0f64..300.0,
        mu in 0.1f64..1.0,
    ) {
        // Lateral speed at most 0.4 vx, i.e. 0.2 of the approach speed 2 vx: over the
        // ≤ 1.01 d of approach the impact parameter (≤ 0.63 d) grows by ≤ 0.2 d, so the
        // spheres always meet (a free vy let some cases miss: seen in CI).
        let vy = vy_frac * vx;
        let mut w = oblique([ra, rb, b, vx, vy, w1, w2, mu]);
        let p0 = w.linear_momentum();
        // Common CM (user coordinates) moves with constant velocity p0/M: use the CM at
        // each time as the reference point.
        let mass = total_mass(&w);
        let cm = |w: &World| {
            let s = w.separation(0, 1);
            w.position(0) + s * (w.bodies().mass[1] / mass)
        };
        let l0 = w.angular_momentum_about(&cm(&w));
        let mut steps = 0;
        let mut touched = false;
        while steps < 20_000 {
            w.step();
            steps += 1;
            touched |= w.contacts().a_max.iter().any(|&a| a > 0.0);
        }
        let p_scale = mass * vx;
        let dp = (w.linear_momentum() - p0).norm() / p_scale;
        let l_scale = p_scale * (ra + rb) + l0.norm();
        let dl = (w.angular_momentum_about(&cm(&w)) - l0).norm() / l_scale;
        // Momentum: only velocity round-off, ~1e-16 per step × 2e4 steps.
        prop_assert!(touched, "no collision");
        prop_assert!(dp < 1e-12, "momentum drift {dp}");
        // Verlet conserves L exactly in exact arithmetic (the pair torques balance about the
        // common contact point); in floating point each drift rounds x to the periodic grid
        // ulp(B) (spec/boundaries.md), changing r × p by ≤ ulp(B)·p per body and step.
        let b_pow2 = w.periodic_box().x.origin - w.periodic_box().x.length;
        let grid = b_pow2 * f64::EPSILON;
        let bound = 2.0 * steps as f64 * grid / (ra + rb);
        prop_assert!(dl < bound, "angular momentum drift {dl} > {bound}");
    }
}
