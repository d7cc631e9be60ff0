//! Periodic seam (seed §3.3.1): a pair colliding across the x or y boundary evolves bit for
//! bit like the same pair in the middle of the box (spec/boundaries.md).

mod engine_support;

use engine_support::config;
use nalgebra::Vector3;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::engine::{Stepper, World};
use surfdem::particle::ParticleSet;

/// Dyadic numbers: exactly representable, so both set-ups store exactly shifted positions.
const L: f64 = 1.0 / 64.0;
const R: f64 = 1.0 / 2048.0;

/// Two spheres on the plane near `centre` along `axis`, colliding obliquely with spins.
fn pair(centre: Vector3<f64>, axis: usize, stepper: Stepper) -> World {
    let mut cfg = config(2e-7, 1e5, 0.6, 0.5);
    cfg.box_lengths = [L, L];
    cfg.stepper = stepper;
    cfg.effects.gravity = Some(Vector3::new(0.0, 0.0, -GRAVITY));
    cfg.effects.plane = true;
    let mut along = Vector3::zeros();
    along[axis] = R + 1.0 / 65536.0;
    let mut side = Vector3::zeros();
    side[1 - axis] = R / 4.0;
    let up = Vector3::new(0.0, 0.0, R);
    let mut v = Vector3::zeros();
    v[axis] = 0.25;
    let mut p = ParticleSet::new();
    p.add_sphere(
        centre - along + up,
        v,
        Vector3::new(30.0, -20.0, 10.0),
        R,
        QUARTZ_DENSITY,
    )
    .unwrap();
    p.add_sphere(
        centre + along + side + up,
        -v * 0.5,
        Vector3::new(0.0, 40.0, 0.0),
        R,
        QUARTZ_DENSITY,
    )
    .unwrap();
    World::new(cfg, p).unwrap()
}

fn compare(axis: usize, stepper: Stepper) {
    let mut seam_centre = Vector3::new(L / 2.0, L / 2.0, 0.0);
    seam_centre[axis] = 0.0;
    let mid_centre = Vector3::new(L / 2.0, L / 2.0, 0.0);
    let mut a = pair(seam_centre, axis, stepper);
    let mut b = pair(mid_centre, axis, stepper);
    let mut touched = false;
    for _ in 0..4000 {
        a.step();
        b.step();
        touched |= a.contacts().a_max.iter().any(|&x| x > 0.0);
    }
    assert!(touched, "the pair never collided");
    for k in 0..2 {
        assert_eq!(
            a.velocity(k),
            b.velocity(k),
            "velocity of {k} ({stepper:?}, axis {axis})"
        );
        assert_eq!(a.omega(k), b.omega(k), "spin of {k}");
    }
    assert_eq!(a.separation(0, 1), b.separation(0, 1), "relative position");
    // The pair really sits across the seam: the user positions differ by ~L/2 on `axis`
    // and one body is near each side.
    let x = [a.position(0)[axis], a.position(1)[axis]];
    assert!(
        x.iter().any(|&u| u > L - 4.0 * R) && x.iter().any(|&u| u < 4.0 * R),
        "{x:?}"
    );
    // Exact translation by L/2 in user coordinates.
    for k in 0..2 {
        let d = b.position(k) - a.position(k);
        let shift = (d[axis] + L) % L;
        assert_eq!(shift, L / 2.0, "shift of body {k}");
    }
}

#[test]
fn seam_x_pair_bitwise_equal_to_mid_box_pair() {
    compare(0, Stepper::VelocityVerlet);
}

#[test]
fn seam_y_pair_bitwise_equal_to_mid_box_pair() {
    compare(1, Stepper::VelocityVerlet);
}

#[test]
fn seam_x_and_y_bitwise_with_gear() {
    compare(0, Stepper::Gear);
    compare(1, Stepper::Gear);
}
