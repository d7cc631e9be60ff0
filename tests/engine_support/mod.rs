//! Helpers shared by the tests/engine_*.rs files.
#![allow(dead_code)]

use nalgebra::Vector3;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::engine::{Config, ContactModel, DtCheck, DtPolicy, Effects, Stepper, World};
use surfdem::particle::{sphere_mass, ParticleSet};

/// Config with Walton–Braun k1, e, friction μ, no gravity, no plane, big box.
pub fn config(dt: f64, k1: f64, e: f64, mu: f64) -> Config {
    Config {
        dt,
        stepper: Stepper::VelocityVerlet,
        effects: Effects {
            gravity: None,
            contacts: true,
            plane: false,
            rotation: true,
        },
        contact: ContactModel::new(k1, e, mu).unwrap(),
        box_lengths: [0.05, 0.05],
        skin: None,
        dt_check: DtCheck {
            steps_per_collision: 10.0,
            policy: DtPolicy::Refuse,
        },
    }
}

/// Half collision time π sqrt(m_eff/k) for two equal quartz spheres of radius r.
pub fn pair_tc(r: f64, k: f64) -> f64 {
    let m = sphere_mass(r, QUARTZ_DENSITY);
    std::f64::consts::PI * (0.5 * m / k).sqrt()
}

/// Two quartz spheres of radius r approaching head-on along z (the non-periodic axis, whose
/// float grid near z = 4r is finer than the periodic one) at relative speed v, gap `gap` (m).
pub fn head_on(cfg: Config, r: f64, v: f64, gap: f64) -> World {
    let mut p = ParticleSet::new();
    let c = 0.5 * cfg.box_lengths[0];
    let zc = 4.0 * r;
    let z = Vector3::zeros();
    let h = r + 0.5 * gap;
    p.add_sphere(
        Vector3::new(c, c, zc - h),
        Vector3::new(0.0, 0.0, 0.5 * v),
        z,
        r,
        QUARTZ_DENSITY,
    )
    .unwrap();
    p.add_sphere(
        Vector3::new(c, c, zc + h),
        Vector3::new(0.0, 0.0, -0.5 * v),
        z,
        r,
        QUARTZ_DENSITY,
    )
    .unwrap();
    World::new(cfg, p).unwrap()
}

/// True while any pair contact pushes (its force at the last evaluation is non-zero).
/// Walton–Braun releases at a = a0 > 0, before the spheres separate geometrically.
/// Read from the bodies' forces, which either engine gives: without gravity and plane
/// (as `config` sets them), a body's force is the sum of its pair forces.
pub fn in_contact(w: &World) -> bool {
    let fx = w.config().effects;
    assert!(
        fx.gravity.is_none() && !fx.plane,
        "only pair forces on the bodies"
    );
    (0..w.len()).any(|b| w.force(b) != Vector3::zeros())
}

/// Runs until the contact force has switched on and off again; returns the number of
/// steps with a non-zero force. Panics after `max_steps`.
pub fn run_collision(w: &mut World, max_steps: u64) -> u64 {
    let mut touching = 0;
    for _ in 0..max_steps {
        w.step();
        if in_contact(w) {
            touching += 1;
        } else if touching > 0 {
            return touching;
        }
    }
    panic!("collision did not finish in {max_steps} steps");
}

/// Reads a benchmark bed (id,x,y,z,diameter; box from the header comment).
pub fn read_bed(path: &str) -> ([f64; 2], Vec<(Vector3<f64>, f64)>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lx = [0.0; 2];
    let mut rows = Vec::new();
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix("# box (m): ") {
            let f: Vec<&str> = rest.split([' ', ',']).filter(|s| !s.is_empty()).collect();
            lx = [f[2].parse().unwrap(), f[5].parse().unwrap()];
        } else if !line.starts_with('#') && !line.starts_with("id") && !line.is_empty() {
            let v: Vec<f64> = line.split(',').map(|s| s.parse().unwrap()).collect();
            rows.push((Vector3::new(v[1], v[2], v[3]), 0.5 * v[4]));
        }
    }
    (lx, rows)
}

/// Radius (m), initial speed (m/s) and k1 (N/m) of the rolling test.
pub const ROLL_R: f64 = 0.5e-3;
pub const V0: f64 = 0.1;
pub const ROLL_K1: f64 = 1e5;

/// A sphere resting at its equilibrium overlap on the plane, sliding at V0 along x.
pub fn sliding_sphere(mu: f64, steps_per_tc: f64, stepper: Stepper) -> World {
    let m = sphere_mass(ROLL_R, QUARTZ_DENSITY);
    let tc = std::f64::consts::PI * (m / ROLL_K1).sqrt();
    let mut cfg = config(tc / steps_per_tc, ROLL_K1, 0.6, mu);
    cfg.stepper = stepper;
    cfg.effects.gravity = Some(Vector3::new(0.0, 0.0, -GRAVITY));
    cfg.effects.plane = true;
    let mut p = ParticleSet::new();
    let z = ROLL_R - m * GRAVITY / ROLL_K1;
    p.add_sphere(
        Vector3::new(0.01, 0.01, z),
        Vector3::new(V0, 0.0, 0.0),
        Vector3::zeros(),
        ROLL_R,
        QUARTZ_DENSITY,
    )
    .unwrap();
    World::new(cfg, p).unwrap()
}

/// Time (s) at which v_x first falls to (5/7) v0, linearly interpolated between steps.
pub fn rolling_time(w: &mut World) -> f64 {
    let target = 5.0 / 7.0 * V0;
    let mut prev = (w.time(), w.velocity(0).x);
    loop {
        w.step();
        let v = w.velocity(0).x;
        if v <= target {
            return prev.0 + (w.time() - prev.0) * (prev.1 - target) / (prev.1 - v);
        }
        prev = (w.time(), v);
        assert!(w.time() < 1.0, "never reached rolling");
    }
}
