//! Static packings stay at rest (seed §3.3.1, fixed spheres on the plane): a sphere on
//! three fixed spheres and a small settled pile, 10⁵ steps each.

mod engine_support;

use engine_support::config;
use nalgebra::Vector3;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::engine::World;
use surfdem::particle::{BodyKind, ParticleSet};

fn gravity_config(dt: f64, k1: f64, l: f64) -> surfdem::engine::Config {
    let mut cfg = config(dt, k1, 0.6, 1.0);
    cfg.box_lengths = [l, l];
    cfg.effects.gravity = Some(Vector3::new(0.0, 0.0, -GRAVITY));
    cfg.effects.plane = true;
    cfg
}

/// Largest displacement of any moving body from `start` (minimum image).
fn max_displacement(w: &World, start: &[Vector3<f64>]) -> f64 {
    (0..w.len())
        .map(|k| {
            let mut d = w.position(k) - start[k];
            for a in 0..2 {
                let l = [w.periodic_box().x.length, w.periodic_box().y.length][a];
                d[a] -= l * (d[a] / l).round();
            }
            d.norm()
        })
        .fold(0.0, f64::max)
}

#[test]
fn sphere_on_three_fixed_spheres_stays_at_rest_1e5_steps() {
    let r = 0.5e-3;
    let k1 = 1e5;
    let m = surfdem::particle::sphere_mass(r, QUARTZ_DENSITY);
    let dt = std::f64::consts::PI * (m / k1).sqrt() / 40.0;
    let mut p = ParticleSet::new();
    let c = Vector3::new(0.005, 0.005, r);
    // Three touching fixed spheres in a triangle (circumradius 2r/sqrt 3).
    let rc = 2.0 * r / 3f64.sqrt();
    for k in 0..3 {
        let a = k as f64 * 2.0 * std::f64::consts::PI / 3.0;
        p.add_fixed_sphere(
            c + Vector3::new(rc * a.cos(), rc * a.sin(), 0.0),
            r,
            QUARTZ_DENSITY,
        )
        .unwrap();
    }
    // On top, just touching: centre distance 2r → height sqrt(4r² − rc²).
    let top = c + Vector3::new(0.0, 0.0, (4.0 * r * r - rc * rc).sqrt());
    p.add_sphere(top, Vector3::zeros(), Vector3::zeros(), r, QUARTZ_DENSITY)
        .unwrap();
    let mut w = World::new(gravity_config(dt, k1, 0.01), p).unwrap();
    let start: Vec<_> = (0..w.len()).map(|k| w.position(k)).collect();
    let mut ke_first = 0.0f64;
    for s in 0..100_000u32 {
        w.step();
        if s < 2000 {
            ke_first = ke_first.max(w.kinetic_energy());
        }
    }
    let ke = w.kinetic_energy();
    let disp = max_displacement(&w, &start);
    let ov = w.stats().max_overlap_fraction;
    println!("sphere on 3 fixed: KE max early {ke_first:e} J, final {ke:e} J, max displacement {disp:e} m, max overlap {ov:e} d");
    // Fixed spheres did not move.
    for (k, s) in start.iter().enumerate().take(3) {
        assert_eq!(w.bodies().kind[k], BodyKind::Fixed);
        assert_eq!(w.position(k), *s);
    }
    // It sinks by its static overlap ~ m g/(k1 cos θ) ≈ 2e-10 m and no more: 1e-4 r bounds creep.
    assert!(disp < 1e-4 * r, "creep {disp}");
    // Hysteresis dissipates only while an overlap exceeds its a_max; small oscillations
    // afterwards run elastically along the k2 line (spec/contact-normal.md). So: KE must not
    // grow past its early maximum, and stays below 1e-6 m g r (sub-µm/s motion).
    let mg_r = m * GRAVITY * r;
    assert!(ke <= ke_first, "KE grew: {ke} > {ke_first}");
    assert!(ke < 1e-6 * mg_r, "KE {ke} vs m g r {mg_r}");
    assert!(ov < 0.01, "overlap {ov}");
}

/// ~64 grains dropped in a 4×4-cell periodic box, settled, then watched for 10⁵ steps.
/// A softer k1 = 10³ N/m keeps the settling short; overlaps stay far below 1 %.
#[test]
fn small_settled_pile_stays_at_rest_1e5_steps() {
    let r = 0.5e-3;
    let k1 = 1e3;
    let m = surfdem::particle::sphere_mass(0.8 * r, QUARTZ_DENSITY);
    let dt = std::f64::consts::PI * (0.5 * m / k1).sqrt() / 40.0;
    let l = 8.0 * r * 1.01;
    let mut p = ParticleSet::new();
    let mut k = 0u32;
    for layer in 0..4 {
        for i in 0..4 {
            for j in 0..4 {
                // Polydisperse radii 0.8–1.0 r, deterministic jitter.
                let f = ((k * 7919) % 97) as f64 / 97.0;
                let x = Vector3::new(
                    (i as f64 + 0.5 + 0.1 * f) * l / 4.0,
                    (j as f64 + 0.5 - 0.1 * f) * l / 4.0,
                    r + layer as f64 * 2.05 * r,
                );
                p.add_sphere(
                    x,
                    Vector3::zeros(),
                    Vector3::zeros(),
                    r * (0.8 + 0.2 * f),
                    QUARTZ_DENSITY,
                )
                .unwrap();
                k += 1;
            }
        }
    }
    let mut w = World::new(gravity_config(dt, k1, l), p).unwrap();
    // Settle: 0.3 s of free fall and rattling.
    w.run((0.3 / dt) as u64);
    let ke0 = w.kinetic_energy();
    let start: Vec<_> = (0..w.len()).map(|k| w.position(k)).collect();
    let mut ke_max = ke0;
    for _ in 0..100 {
        w.run(1000);
        ke_max = ke_max.max(w.kinetic_energy());
    }
    let ke = w.kinetic_energy();
    let disp = max_displacement(&w, &start);
    let ov = w.stats().max_overlap_fraction;
    let mg_r = m * GRAVITY * r;
    println!("pile of {}: KE after settling {ke0:e} J, max {ke_max:e} J, final {ke:e} J (m g r = {mg_r:e} J); max displacement {disp:e} m; max overlap {ov:e} d", w.len());
    // At rest: KE never exceeds its value after settling (no explosion) and ends below
    // 1e-3 m g r (mm/s-scale residual elastic ringing, see the test above); displacements
    // stay a few percent of a radius (no creep).
    assert!(ke < 1e-3 * mg_r, "final KE {ke}");
    assert!(ke_max <= ke0, "KE grew to {ke_max}");
    assert!(disp < 0.05 * r, "creep {disp}");
    assert!(ov < 0.01, "overlap {ov}");
}
