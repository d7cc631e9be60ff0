//! Static packings stay at rest (seed §3.3.1, fixed spheres on the plane): a sphere on
//! three fixed spheres and a small settled pile, 10⁵ steps each.

mod engine_support;

use engine_support::config;
use nalgebra::Vector3;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::engine::{Engine, World};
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

/// Recoverable elastic energy stored in the contacts, bounded from above: a contact
/// carrying force F stores F_n²/(2 k2) in its normal spring on the k2 line of eq 3.8
/// (F_n²/(2 k2) also at virgin loading, where F_n = k1 a = k2 (a − a0)) and F_t²/(2 k_t)
/// in its tangential spring (eq 3.10); both are ≤ |F|²/(2 k_t) since k_t = (2/7) k1 < k2.
/// Plane forces come from each body's force balance: total force − weight − pair forces.
fn elastic_energy_bound(w: &World) -> f64 {
    let kt = w.config().contact.tangential.kt;
    let (c, e) = (w.contacts(), w.elements());
    let g = w.config().effects.gravity.unwrap();
    let mut plane: Vec<Vector3<f64>> = (0..w.len())
        .map(|b| w.force(b) - g * w.bodies().mass[b])
        .collect();
    let mut u = 0.0;
    for k in 0..c.len() {
        let f = c.force[k];
        u += f.norm_squared() / (2.0 * kt);
        plane[e.body[c.i[k] as usize] as usize] -= f;
        plane[e.body[c.j[k] as usize] as usize] += f;
    }
    u + plane
        .iter()
        .map(|f| f.norm_squared() / (2.0 * kt))
        .sum::<f64>()
}

/// Kinetic plus gravitational potential energy (J), z measured in user coordinates.
fn kinetic_and_potential(w: &World) -> f64 {
    let g = GRAVITY;
    w.kinetic_energy()
        + (0..w.len())
            .map(|b| w.bodies().mass[b] * g * w.position(b).z)
            .sum::<f64>()
}

/// ~64 grains dropped in a 4×4-cell periodic box, settled, then watched for 10⁵ steps.
/// A softer k1 = 10³ N/m keeps the settling short; overlaps stay far below 1 %.
///
/// What "at rest" means here does not depend on the chaotic details of one trajectory:
/// the pile rings elastically along the k2 lines (spec/contact-normal.md), so its energy
/// KE + PE + U_elastic can only fall (hysteresis and Coulomb slip dissipate, eqs 3.8,
/// 3.10). Hence KE + PE never exceeds its start value plus the elastic energy stored at
/// the start, grains do not creep, and the ringing stays at the m g / k1 scale.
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
    // `elastic_energy_bound` reads the contact list's per-pair forces, which only the
    // reference engine writes (the fast engine adds them to the bodies directly; the
    // two give the same state, tests/engine_fast.rs).
    w.set_engine(Engine::Reference);
    // Settle: 0.3 s of free fall and rattling.
    w.run((0.3 / dt) as u64);
    let (ke0, e0, u0) = (
        w.kinetic_energy(),
        kinetic_and_potential(&w),
        elastic_energy_bound(&w),
    );
    let start: Vec<_> = (0..w.len()).map(|k| w.position(k)).collect();
    let mut excess = f64::MIN;
    let mut ke_max = ke0;
    for _ in 0..100 {
        w.run(1000);
        excess = excess.max(kinetic_and_potential(&w) - e0);
        ke_max = ke_max.max(w.kinetic_energy());
    }
    let ke = w.kinetic_energy();
    let disp = max_displacement(&w, &start);
    let ov = w.stats().max_overlap_fraction;
    let n = w.len() as f64;
    let ringing = n * m * m * GRAVITY * GRAVITY / k1;
    println!("pile of {n}: KE after settling {ke0:e} J, max {ke_max:e} J, final {ke:e} J; elastic energy bound {u0:e} J; largest rise of KE + PE {excess:e} J; N m² g²/k1 = {ringing:e} J; max displacement {disp:e} m; max overlap {ov:e} d");
    // Energy: KE + PE rises by at most the elastic energy stored at the start. Velocity
    // Verlet's energy error at ω dt = π/40 is ~(ω dt)²/8 ≈ 1e-3 of the ringing energy:
    // 1 % of u0 covers it.
    assert!(
        excess <= 1.01 * u0,
        "KE + PE rose by {excess} > stored elastic {u0}"
    );
    // Ringing amplitude: a grain released from its static overlap m g/k1 oscillates with
    // energy ~ m² g²/k1; the pile as a whole stays within a few times N of that.
    assert!(
        ke_max < 10.0 * ringing,
        "KE max {ke_max} vs N m² g²/k1 = {ringing}"
    );
    // No creep: displacements stay a few percent of a radius.
    assert!(disp < 0.05 * r, "creep {disp}");
    assert!(ov < 0.01, "overlap {ov}");
}
