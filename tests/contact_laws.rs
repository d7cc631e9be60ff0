//! Contact-law branches with analytic answers (issue 11, item 4): Walton–Braun reloading
//! and the k3 branch (seed eqs 3.7–3.8), the tangential spring history ξ of eq 3.10 under a
//! turning normal, and static friction / rolling / sliding on a tilted plane (eq 3.10);
//! and every law on four lanes giving the bits it gives on one contact (issue 33).

mod engine_support;

use approx::{assert_abs_diff_eq, assert_relative_eq};
use engine_support::config;
use nalgebra::Vector3;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::contact::normal::{walton_braun_force, WaltonBraun};
use surfdem::engine::{Config, Engine, World};
use surfdem::particle::{sphere_mass, ParticleSet};

const R: f64 = 0.5e-3;
const K1: f64 = 1e5;

// ---------------------------------------------------------------------------------------
// Item 1: Walton–Braun loading, unloading and reloading (eqs 3.7, 3.8)
// ---------------------------------------------------------------------------------------

/// k1 = 1e5, k2 = 4e5 (e = 0.5, eq 3.9): k1/k2 = 1/4 and 1 − k1/k2 = 3/4 are exact in binary,
/// so a0 = (3/4) a_max and every expected value below is a short hand computation.
fn law(k3: f64) -> WaltonBraun {
    WaltonBraun::new(1e5, 4e5, k3).unwrap()
}

/// Expected forces are products of numbers like 4e5 × 0.15e-6: the engine's k2 (a − a0)
/// rounds a0 = a_max·0.75 and a − a0 (a difference of two ~1e-6 numbers whose result is
/// ≥ 0.05e-6, so at most 20 ulp of relative error) — 1e-12 relative is far above that
/// rounding and far below any branch mistake (the branches differ by ≥ 10 %).
const LAW_EPS: f64 = 1e-12;

/// Drives `walton_braun_force` along `path` from a fresh contact: at each overlap `a` (m)
/// the force must be `f` (N; exactly 0 where 0 is expected) and a_max must then be
/// `a_max` (m).
fn follow(wb: &WaltonBraun, path: &[(f64, f64, f64)]) {
    let mut a_max = 0.0;
    for &(a, f, a_max_after) in path {
        let got = walton_braun_force(wb, a, &mut a_max);
        if f == 0.0 {
            assert_eq!(got, 0.0, "F at a = {a:e}");
        } else {
            assert_relative_eq!(got, f, max_relative = LAW_EPS);
        }
        assert_eq!(a_max, a_max_after, "a_max after a = {a:e}");
    }
}

#[test]
fn eq_3_8_reload_below_a_max_follows_k2_line_then_k1_beyond() {
    let path = [
        // eq 3.7, virgin loading to a_max = 1 µm: F = k1 a, a_max follows a.
        (0.5e-6, 0.05, 0.5e-6),
        (1.0e-6, 0.1, 1.0e-6),
        // eq 3.8, partial unload to 0.9 µm: a0 = 0.75 µm, F = 4e5 × 0.15e-6 = 0.06 N
        // (the loading line would give 0.09 N); a_max is kept.
        (0.9e-6, 0.06, 1.0e-6),
        // Reload below a_max: back up the same k2 line, not the k1 line (0.095 N).
        (0.95e-6, 0.08, 1.0e-6),
        // The k2 line meets the k1 line at a_max: k2 (a_max − a0) = k1 a_max = 0.1 N.
        (1.0e-6, 0.1, 1.0e-6),
        // Beyond a_max: virgin loading on k1 again, a_max updated to 1.2 µm.
        (1.2e-6, 0.12, 1.2e-6),
        // New unloading line: a0 = 0.9 µm; at 1.0 µm F = 4e5 × 0.1e-6 = 0.04 N.
        (1.0e-6, 0.04, 1.2e-6),
        // Below a0 the force is clipped at 0 (no attraction), a_max is kept (only
        // geometric separation resets it, in the engine).
        (0.8e-6, 0.0, 1.2e-6),
        (1e-12, 0.0, 1.2e-6),
        // Reload from inside the force-free gap: the same k2 line (elastic).
        (1.0e-6, 0.04, 1.2e-6),
    ];
    follow(&law(0.0), &path);
}

#[test]
fn eq_3_8_k3_branch_max_of_k2_line_and_k3_line() {
    // k3 = 5e4 = k1/2. After loading to a_max = 1 µm, a0 = 0.75 µm; the lines
    // k2 (a − a0) and k3 a cross at a* = k2 a0 / (k2 − k3) = 4e5 × 0.75e-6 / 3.5e5 ≈ 0.857 µm.
    let a_star = 4e5 * 0.75e-6 / 3.5e5;
    let path = [
        (1.0e-6, 0.1, 1.0e-6),
        // Above a*: the k2 line wins, 4e5 × 0.15e-6 = 0.06 N > 5e4 × 0.9e-6 = 0.045 N.
        (0.9e-6, 0.06, 1.0e-6),
        // Below a*: the k3 line wins, 5e4 × 0.8e-6 = 0.04 N > 4e5 × 0.05e-6 = 0.02 N.
        (0.8e-6, 0.04, 1.0e-6),
        // Below a0 the k2 line is negative; the k3 line keeps F = 5e4 × 0.3e-6 = 0.015 N:
        // with k3 > 0 the contact only lets go at geometric separation.
        (0.3e-6, 0.015, 1.0e-6),
        // At the crossing both lines give k3 a*.
        (a_star, 5e4 * a_star, 1.0e-6),
        // Reloading past a_max returns to the k1 line and updates a_max.
        (1.1e-6, 0.11, 1.1e-6),
        // F stays ≥ 0 everywhere; at a = 0 (touching) both branches vanish.
        (0.0, 0.0, 1.1e-6),
    ];
    follow(&law(5e4), &path);
}

/// The test's own statement of eqs 3.7–3.8 (history form, spec/contact-normal.md).
fn wb_expected(k: (f64, f64, f64), a: f64, a_max: &mut f64) -> f64 {
    let (k1, k2, k3) = k;
    if a >= *a_max {
        *a_max = a;
        return k1 * a;
    }
    let a0 = *a_max * (1.0 - k1 / k2);
    (k2 * (a - a0)).max(k3 * a).max(0.0)
}

/// A quartz sphere (r = 0.5 mm) put on the plane z = 0 at a = 0, at rest, under gravity
/// `g` (m/s², downwards), no contacts, rotation on. dt = 1/1000 of the k2 period.
fn sphere_on_plane(cfg: Config, g: f64) -> World {
    sphere_at(cfg, Vector3::new(0.0, 0.0, -g), R)
}

/// A quartz sphere (r = 0.5 mm) at rest with its centre at height `z` over the plane
/// z = 0, under `gravity`, no contacts.
fn sphere_at(mut cfg: Config, gravity: Vector3<f64>, z: f64) -> World {
    cfg.effects.gravity = Some(gravity);
    cfg.effects.contacts = false;
    cfg.effects.plane = true;
    let mut p = ParticleSet::new();
    p.add_sphere(
        Vector3::new(0.01, 0.01, z),
        Vector3::zeros(),
        Vector3::zeros(),
        R,
        QUARTZ_DENSITY,
    )
    .unwrap();
    World::new(cfg, p).unwrap()
}

/// Plane normal force on body 0 recovered from the total force F_z = F_n + m g_z,
/// exact up to one rounding of m g (≈ 2e-21 N).
fn plane_normal_force(w: &World) -> f64 {
    let g = w.config().effects.gravity.unwrap();
    w.force(0).z - g.z * w.bodies().mass[0]
}

/// Dropped from a = 0 at rest under g, a sphere on the plane loads along k1 to
/// a_max = 2 m g / k1 (the k1 oscillator about m g/k1), then runs elastically on the k2 line
/// between a0 = a_max (1 − k1/k2) (where F just reaches 0, at rest) and a_max — the reload
/// never leaves the k2 line. Doubling g at the bottom (a = a0, v = 0) puts the new k2
/// equilibrium a0 + 2mg/k2 exactly at a_max, so the sphere crosses a_max at speed
/// 2 g sqrt(m/k2) and continues on the k1 line (whose equilibrium is also a_max) to
/// a_max' = 2mg/k1 + 2mg/sqrt(k1 k2). Every step, the engine's normal force is compared with
/// the test's own eqs 3.7–3.8 at the same overlap and history.
#[test]
fn eq_3_7_3_8_engine_sphere_on_plane_reloads_on_k2_then_k1_beyond_a_max() {
    let (k1, e) = (K1, 0.5);
    let k2 = k1 / (e * e);
    let m = sphere_mass(R, QUARTZ_DENSITY);
    let dt = 2.0 * std::f64::consts::PI * (m / k2).sqrt() / 1000.0;
    let mut w = sphere_on_plane(config(dt, k1, e, 0.5), GRAVITY);
    assert_eq!(w.config().contact.normal.k2, k2);
    let mg = w.bodies().mass[0] * GRAVITY;
    let (mut a_max, mut prev_a, mut was_falling) = (0.0, 0.0, false);
    // Initial evaluation at a = 0.
    wb_expected((k1, k2, 0.0), R - w.position(0).z, &mut a_max);
    let mut first_peak = None;
    let mut min_f_k2_phase = f64::INFINITY;
    let mut worst_law = 0.0f64;
    let mut switched_at = None;
    let mut reloads_on_k2 = 0;
    for step in 0..20_000 {
        w.step();
        let a = R - w.position(0).z;
        let a_max_before = a_max;
        let f_expected = wb_expected((k1, k2, 0.0), a, &mut a_max);
        let f = plane_normal_force(&w);
        worst_law = worst_law.max((f - f_expected).abs() / mg);
        // A reload step: overlap growing while still below the history.
        if switched_at.is_none() && first_peak.is_some() && a > prev_a && a < a_max_before {
            reloads_on_k2 += 1;
        }
        if first_peak.is_none() && a < prev_a {
            first_peak = Some(prev_a);
        }
        if first_peak.is_some() && switched_at.is_none() {
            min_f_k2_phase = min_f_k2_phase.min(f);
            // Bottom of the k2 orbit: a stops falling. After ~3 k2 periods, double g.
            let falling = a < prev_a;
            if was_falling && !falling && step > 3000 {
                w.set_gravity(Some(Vector3::new(0.0, 0.0, -2.0 * GRAVITY)));
                switched_at = Some((step, a_max));
            }
            was_falling = falling;
        }
        prev_a = a;
    }
    let a_peak1 = first_peak.unwrap();
    let (_, a_max_at_switch) = switched_at.expect("gravity was doubled");
    let a_max1 = 2.0 * mg / k1;
    let a_max2 = 2.0 * mg / k1 + 2.0 * mg / (k1 * k2).sqrt();
    println!(
        "WB on plane: a_max expected {a_max1:.6e} obtained {a_peak1:.6e} (rel {:.1e}; history at switch {a_max_at_switch:.6e}); \
         min F_n on k2 orbit / mg = {:.3e}; after doubling g a_max' expected {a_max2:.6e} obtained {a_max:.6e} (rel {:.1e}); \
         worst |F_engine − F_law|/mg = {worst_law:.1e}; reload steps on k2 {reloads_on_k2}",
        a_peak1 / a_max1 - 1.0,
        min_f_k2_phase / mg,
        a_max / a_max2 - 1.0
    );
    // Verlet with 1000 steps per k2 period (≈ 500 per k1 period, ω1 dt ≈ 0.0126): the
    // sampled peak misses the true one by ≤ (ω dt)²/8 ≈ 2e-5 and Verlet's amplitude error is
    // of the same order: 1e-4 relative.
    assert_relative_eq!(a_peak1, a_max1, max_relative = 1e-4);
    // The elastic k2 orbit returns to a_max without pushing it up (beyond O((ω dt)²)).
    assert_relative_eq!(a_max_at_switch, a_peak1, max_relative = 1e-4);
    // It bottoms out where F = 0 (a = a0): the minimum force over the orbit is 0 up to the
    // sampling error k2 a_max (ω2 dt)²/8 ≈ 1e-5 mg: 1e-4 mg.
    assert!(min_f_k2_phase.abs() < 1e-4 * mg, "min F_n {min_f_k2_phase}");
    // About 2.75 k2 periods pass before the switch, each with a 500-step reload half.
    assert!(
        reloads_on_k2 > 500,
        "the reload branch was exercised ({reloads_on_k2} steps)"
    );
    // Beyond a_max on k1: the analytic new peak; the switch happens within one step of the
    // bottom (speed ≤ g dt there, kinetic energy ≤ (ω2 dt)²/8 of the orbit's) plus the
    // sampling error as above: 1e-4.
    assert_relative_eq!(a_max, a_max2, max_relative = 1e-4);
    // Same overlap, same history ⇒ same force: only the recovery of F_n from the total
    // force rounds (≤ 1 ulp of m g).
    assert!(
        worst_law < 1e-12,
        "engine force off the law by {worst_law} mg"
    );
}

/// The k3 branch through a scene (`material.k3_n_m`): k1 = 1e5, e = 0.5 (k2 = 4 k1),
/// k3 = k1/2. Dropped from a = 0 at rest, the sphere loads to a_max = 2 mg/k1; unloading
/// then runs on max(k2 (a − a0), k3 a), an elastic (history-only) curve, so the bottom a_b
/// of the orbit solves ∫_{a_b}^{a_max} F da = m g (a_max − a_b). In units u = a k1/(m g):
/// a0 = 3/2, the lines cross at u* = 12/7, ∫_{u*}^{2} 4 (u − 3/2) du = 20/49,
/// ∫_{u_b}^{u*} u/2 du = 36/49 − u_b²/4, so u_b² − 4 u_b + 24/7 = 0, u_b = 2 − 2/√7 ≈ 1.2441
/// (inside the k3 region u < 12/7; without k3 it would stop at a0 = 1.5 with F = 0).
#[test]
fn eq_3_8_k3_branch_from_scene_bottoms_out_at_two_minus_two_over_root_seven() {
    let m = sphere_mass(R, QUARTZ_DENSITY);
    let dt = 2.0 * std::f64::consts::PI * (m / 4e5).sqrt() / 1000.0;
    let text = format!(
        r#"[run]
duration_s = 1e-3
dt_s = {dt:e}
output_interval_s = 1e-4

[domain]
lx_m = 0.01
ly_m = 0.01

[effects]
gravity = true
plane = true
rotation = true

[material]
k1_n_m = 1e5
restitution = 0.5
friction = 0.5
k3_n_m = 5e4

[[grains]]
diameter_m = 0.001
position_m = [0.005, 0.005, 0.0005]
"#
    );
    let loaded = surfdem::scene::load::parse(std::path::Path::new("k3.toml"), text).unwrap();
    let scene = surfdem::scene::build::Scene::new(loaded).unwrap();
    let cfg = scene.config().unwrap();
    assert_eq!(
        cfg.contact.normal.k3, 5e4,
        "material.k3_n_m reaches the law"
    );
    let mut w = World::new(cfg, scene.particle_set().unwrap()).unwrap();
    let g = -w.config().effects.gravity.unwrap().z;
    let mg = w.bodies().mass[0] * g;
    let k = (1e5, 4e5, 5e4);
    let mut a_max = 0.0;
    wb_expected(k, R - w.position(0).z, &mut a_max);
    let (mut peak, mut a_min_after_peak, mut prev_a) = (None, f64::INFINITY, 0.0);
    let (mut worst_law, mut k3_steps) = (0.0f64, 0);
    for _ in 0..6000 {
        w.step();
        let a = R - w.position(0).z;
        let hist = a_max;
        let f_expected = wb_expected(k, a, &mut a_max);
        worst_law = worst_law.max((plane_normal_force(&w) - f_expected).abs() / mg);
        // On the k3 line: unloading (below the history) with k3 a above the k2 line.
        if a < hist && k.2 * a > k.1 * (a - 0.75 * hist) {
            k3_steps += 1;
        }
        if peak.is_none() && a < prev_a {
            peak = Some(prev_a);
        }
        if peak.is_some() {
            a_min_after_peak = a_min_after_peak.min(a);
        }
        prev_a = a;
    }
    let unit = mg / 1e5;
    let u_peak = peak.unwrap() / unit;
    let u_b = a_min_after_peak / unit;
    let u_b_expected = 2.0 - 2.0 / 7f64.sqrt();
    println!(
        "k3 branch: peak u = {u_peak:.7} (2), bottom u = {u_b:.7} (2 − 2/√7 = {u_b_expected:.7}, rel {:.1e}), \
         steps on k3 line {k3_steps}, worst |F − law|/mg = {worst_law:.1e}",
        u_b / u_b_expected - 1.0
    );
    // O((ω dt)²/8) sampling/Verlet error, 1000 steps per k2 period (see above): 1e-4.
    assert_relative_eq!(u_peak, 2.0, max_relative = 1e-4);
    assert_relative_eq!(u_b, u_b_expected, max_relative = 1e-4);
    assert!(k3_steps > 100, "k3 branch visited ({k3_steps} steps)");
    assert!(
        worst_law < 1e-12,
        "engine force off the law by {worst_law} mg"
    );
}

// ---------------------------------------------------------------------------------------
// Item 2: tangential spring history ξ under a turning normal (eq 3.10)
// ---------------------------------------------------------------------------------------

/// The test's own velocity-Verlet integration of one free sphere (radius R, mass m) touching
/// one fixed sphere of the same radius, with eqs 3.7–3.10 as spec/contact-tangential.md
/// states them: i = the fixed sphere, j = the free one, n from i to j, contact point at
/// r − a/2 from each centre, ξ rotated into the tangent plane keeping its length, then
/// ξ += v_t dt with v_t from v_rel = v_i − v_j at the contact point, F_t = −kt ξ capped at
/// μ F_n (ξ shortened to match). Positions use the same periodic representation offset as
/// the engine (the stored value A + x) so both round onto the same float grid.
struct TwoSpheres {
    fixed: Vector3<f64>,
    x: Vector3<f64>,
    v: Vector3<f64>,
    l: Vector3<f64>,
    omega: Vector3<f64>,
    xi: Vector3<f64>,
    a_max: f64,
    force: Vector3<f64>,
    torque: Vector3<f64>,
    /// Last contact force on i (the fixed sphere), as the engine's list stores it.
    force_i: Vector3<f64>,
    m: f64,
    inertia: f64,
    g: Vector3<f64>,
    wb: (f64, f64, f64),
    kt: f64,
    mu: f64,
}

impl TwoSpheres {
    fn forces(&mut self, dt_spring: f64) {
        let d = self.x - self.fixed;
        let reach = 2.0 * R;
        let d2 = d.norm_squared();
        self.force = self.g * self.m;
        self.torque = Vector3::zeros();
        self.force_i = Vector3::zeros();
        if d2 >= reach * reach {
            self.a_max = 0.0;
            self.xi = Vector3::zeros();
            return;
        }
        let dist = d2.sqrt();
        let n = d / dist;
        let a = reach - dist;
        let f_n = wb_expected(self.wb, a, &mut self.a_max);
        let arm_j = -n * (R - 0.5 * a);
        let v_rel = -(self.v + self.omega.cross(&arm_j));
        let v_t = v_rel - n * n.dot(&v_rel);
        // ξ rotated with the contact (projection, old length kept), stretched, capped.
        let len = self.xi.norm();
        if len > 0.0 {
            let proj = self.xi - n * n.dot(&self.xi);
            let p = proj.norm();
            self.xi = if p > 0.0 {
                proj * (len / p)
            } else {
                Vector3::zeros()
            };
        }
        self.xi += v_t * dt_spring;
        let mut f_t = -self.kt * self.xi;
        let cap = self.mu * f_n;
        if f_t.norm() > cap {
            f_t *= cap / f_t.norm();
            self.xi = -f_t / self.kt;
        }
        self.force_i = f_t - n * f_n;
        self.force -= self.force_i;
        self.torque = -arm_j.cross(&self.force_i);
    }

    fn kick(&mut self, h: f64) {
        self.v += self.force * (h / self.m);
        self.l += self.torque * h;
        self.omega = self.l / self.inertia;
    }

    fn step(&mut self, dt: f64) {
        self.kick(0.5 * dt);
        self.x += self.v * dt;
        self.forces(dt);
        self.kick(0.5 * dt);
    }
}

/// A sphere set near the top of a fixed sphere (16° off the vertical, at its equilibrium
/// overlap), given a sideways velocity and a spin about the vertical, rolls and then slides
/// off under gravity: the contact normal turns in 3D through ~50°. The engine's ξ, contact
/// force and motion are compared every step with the independent integration above; the
/// engine's ξ stays in the tangent plane and its tangential force never exceeds μ F_n.
/// k1 = 1e3 here (overlap ≈ 1.3e-8 m): one ulp of a stored position (5.6e-17 m in the
/// 0.05 m box) is then 4e-9 of the overlap, so rounding does not mask the comparison.
#[test]
fn eq_3_10_xi_follows_turning_normal_sphere_over_fixed_sphere() {
    let (k1, e, mu) = (1e3, 0.6, 0.5);
    let m = sphere_mass(R, QUARTZ_DENSITY);
    let dt = std::f64::consts::PI * (m / k1).sqrt() / 50.0;
    let mut cfg = config(dt, k1, e, mu);
    cfg.effects.gravity = Some(Vector3::new(0.0, 0.0, -GRAVITY));
    let centre = Vector3::new(0.025, 0.025, 0.005);
    let th0: f64 = 0.28;
    let dir = Vector3::new(th0.sin(), 0.0, th0.cos());
    let a_init = m * GRAVITY * th0.cos() / k1;
    let (v0, w0) = (Vector3::new(0.0, 0.01, 0.0), Vector3::new(0.0, 0.0, 30.0));
    let mut p = ParticleSet::new();
    p.add_fixed_sphere(centre, R, QUARTZ_DENSITY).unwrap();
    p.add_sphere(centre + dir * (2.0 * R - a_init), v0, w0, R, QUARTZ_DENSITY)
        .unwrap();
    let mut w = World::new(cfg, p).unwrap();
    // The contact list's per-pair force, read below, is written by the reference engine
    // only (the fast engine adds it to the bodies directly; same state, engine_fast.rs).
    w.set_engine(Engine::Reference);
    let k = (0..w.contacts().len())
        .find(|&k| (w.contacts().i[k], w.contacts().j[k]) == (0, 1))
        .expect("the pair is listed");
    let law = w.config().contact;
    let mass = w.bodies().mass[1];
    let mut s = TwoSpheres {
        fixed: w.bodies().position[0],
        x: w.bodies().position[1],
        v: v0,
        l: w.bodies().angular_momentum[1],
        omega: w0,
        xi: Vector3::zeros(),
        a_max: 0.0,
        force: Vector3::zeros(),
        torque: Vector3::zeros(),
        force_i: Vector3::zeros(),
        m: mass,
        inertia: 0.4 * mass * R * R,
        g: Vector3::new(0.0, 0.0, -GRAVITY),
        wb: (law.normal.k1, law.normal.k2, law.normal.k3),
        kt: law.tangential.kt,
        mu,
    };
    s.forces(0.0);
    let n0 = dir;
    let (mut worst_xi, mut worst_x, mut worst_v) = (0.0f64, 0.0f64, 0.0f64);
    let (mut worst_perp, mut worst_cap) = (0.0f64, f64::NEG_INFINITY);
    let (mut stick, mut slip, mut turn) = (0, 0, 0.0f64);
    let mut steps = 0;
    while steps < 400_000 {
        w.step();
        s.step(dt);
        steps += 1;
        let c = w.contacts();
        let (xi, f) = (c.xi[k], c.force[k]);
        if c.a_max[k] == 0.0 {
            break; // separated
        }
        let d = w.separation(0, 1);
        let n = d / d.norm();
        turn = turn.max(n.dot(&n0).clamp(-1.0, 1.0).acos());
        // Spring in the tangent plane: the projection leaves ξ·n at rounding level.
        if xi.norm() > 0.0 {
            worst_perp = worst_perp.max(xi.dot(&n).abs() / xi.norm());
        }
        // Coulomb cap on the tangential part of the engine's force.
        let f_n = -n.dot(&f);
        let f_t = (f + n * f_n).norm();
        worst_cap = worst_cap.max((f_t - mu * f_n) / f.norm().max(f64::MIN_POSITIVE));
        if f_t < 0.99 * mu * f_n {
            stick += 1;
        } else {
            slip += 1;
        }
        // Engine vs independent integration.
        let xi_scale = mu * m * GRAVITY / s.kt;
        worst_xi = worst_xi.max((xi - s.xi).norm() / xi_scale);
        worst_x = worst_x.max((w.bodies().position[1] - s.x).norm() / R);
        worst_v = worst_v.max((w.velocity(1) - s.v).norm() / 0.1);
    }
    println!(
        "ξ on a turning normal: {steps} steps, normal turned {:.1}°, stick {stick} / slip {slip} steps; \
         max |ξ_engine − ξ_test|/(μ m g/kt) = {worst_xi:.2e}, max |Δx|/r = {worst_x:.2e}, \
         max |Δv|/(0.1 m/s) = {worst_v:.2e}; max |ξ·n|/|ξ| = {worst_perp:.2e}; \
         max (|F_t| − μ F_n)/|F| = {worst_cap:.2e}",
        turn.to_degrees()
    );
    assert!(
        turn.to_degrees() > 30.0,
        "the normal turned by {}°",
        turn.to_degrees()
    );
    assert!(
        stick > 1000 && slip > 1000,
        "both branches of eq 3.10: {stick} / {slip}"
    );
    assert!(
        worst_perp < 1e-12,
        "ξ leaves the tangent plane: {worst_perp}"
    );
    assert!(
        worst_cap < 1e-12,
        "tangential force above μ F_n: {worst_cap}"
    );
    // The two integrations differ only in operation order (the rescale, the cap), ~1e-16
    // per step: over 1e4 steps ≲ 1e-12 (obtained: ξ 4e-13, positions bit-identical). The
    // bounds sit ~100× above that and ~100× below the smallest model change tried: dropping
    // the length-keeping rescale of ξ (projection only) gives ξ 8.8e-7, x 1.1e-10 r,
    // v 1.6e-9 × 0.1 m/s; dropping the projection gives ξ 9e-2.
    assert!(
        worst_xi < 1e-8,
        "ξ differs from the independent integration: {worst_xi}"
    );
    assert!(
        worst_x < 1e-11 && worst_v < 1e-10,
        "trajectories differ: {worst_x}, {worst_v}"
    );
}

// ---------------------------------------------------------------------------------------
// Item 3: static friction, rolling and sliding on the tilted plane (eq 3.10)
// ---------------------------------------------------------------------------------------

/// Plane-contact test rig: k1 = 1e5, e = 0.6, kt = (2/7) k1, dt = t_c/50 with
/// t_c = π sqrt(m/k1). The "slope" is gravity tilted by θ about y: g (sin θ, 0, −cos θ)
/// (the plane stays z = 0). The sphere starts at rest at its normal equilibrium overlap
/// m g cos θ / k1, so the normal spring does not ring.
fn on_slope(theta: f64, mu: f64, rotation: bool) -> World {
    let m = sphere_mass(R, QUARTZ_DENSITY);
    let dt = std::f64::consts::PI * (m / K1).sqrt() / 50.0;
    let mut cfg = config(dt, K1, 0.6, mu);
    cfg.effects.rotation = rotation;
    let gravity = GRAVITY * Vector3::new(theta.sin(), 0.0, -theta.cos());
    sphere_at(cfg, gravity, R - m * GRAVITY * theta.cos() / K1)
}

/// Below atan μ a body that cannot roll stays put. A free sphere would roll on any slope
/// (rolling needs only (2/7) m g sin θ of friction), so the body here is the sphere with
/// `effects.rotation = false`: its spin stays 0 and the contact point moves with the CM,
/// i.e. a block resting on one contact point — Coulomb's static limit is tan θ ≤ μ.
/// Tilted suddenly at tan θ = 0.45 μ, the undamped tangential spring (kt, mass m) rings
/// about x_eq = m g sin θ / kt: x − x0 = x_eq (1 − cos ω t) ∈ [0, 2 x_eq], and the peak
/// spring force 2 m g sin θ = 0.9 μ m g cos θ stays under the cap — no slip, no creep.
/// (At tan θ > μ/2 this overshoot would slip: that case is ramped, next test.)
#[test]
fn eq_3_10_non_rolling_sphere_below_atan_mu_stays_put_sudden_tilt() {
    let mu: f64 = 0.5;
    let theta = (0.45 * mu).atan();
    let mut w = on_slope(theta, mu, false);
    let m = w.bodies().mass[0];
    let kt = w.config().contact.tangential.kt;
    let x_eq = m * GRAVITY * theta.sin() / kt;
    let x0 = w.position(0);
    let (mut lo, mut hi, mut sum, mut off_axis) = (0.0f64, 0.0f64, 0.0, 0.0f64);
    let n = 100_000;
    for _ in 0..n {
        w.step();
        let d = w.position(0) - x0;
        lo = lo.min(d.x);
        hi = hi.max(d.x);
        sum += d.x;
        off_axis = off_axis.max(d.y.abs());
    }
    let omega_t = (kt / m).sqrt();
    println!(
        "static, sudden tilt tan θ = 0.45 μ: {n} steps ({:.0} spring periods); x − x0 in [{:.3e}, {:.4}] x_eq \
         (analytic [0, 2]), mean {:.4} x_eq (1), |Δy| ≤ {off_axis:.1e} m, x_eq = {x_eq:.3e} m",
        n as f64 * w.config().dt * omega_t / (2.0 * std::f64::consts::PI),
        lo / x_eq,
        hi / x_eq,
        sum / n as f64 / x_eq
    );
    // Verlet keeps the amplitude to O((ω dt)²) = (0.034)² ≈ 1e-3, and the position grid
    // (5.6e-17 m) is 5e-7 of x_eq: 2e-3 x_eq bounds the excursion outside [0, 2 x_eq]. Any
    // slip would move x by ≥ the spring length per slip event, and creep would grow without
    // bound over the 535 periods.
    assert!(lo > -2e-3 * x_eq, "moved up-slope {lo}");
    assert!(
        hi < 2.0 * x_eq * (1.0 + 2e-3),
        "excursion {hi} vs 2 x_eq = {}",
        2.0 * x_eq
    );
    // Mean of x_eq (1 − cos ωt) over 535 periods: x_eq to 1/(ω T) ≈ 3e-4, plus Verlet's
    // frequency shift: 1e-2.
    assert_relative_eq!(sum / n as f64, x_eq, max_relative = 1e-2);
    assert!(off_axis < 1e-15, "sideways drift {off_axis}");
    assert_eq!(w.omega(0), Vector3::zeros(), "rotation off keeps the spin");
}

/// Same block-like sphere, tilt ramped slowly to tan θ = 0.95 μ: g_x grows linearly over
/// T_r = 20 spring periods, so the equilibrium x_e = m g_x / kt moves at constant speed and
/// the undamped spring lags by x_eq/(ω T_r); the displacement never exceeds
/// x_eq (1 + 2/(ω T_r)) ≈ 1.016 x_eq, a spring force 0.966 μ F_n < μ F_n: it holds, up to
/// 0.95 of the friction angle, for the rest of 1e5 steps.
#[test]
fn eq_3_10_non_rolling_sphere_holds_up_to_0_95_mu_when_tilted_slowly() {
    let mu: f64 = 0.5;
    let theta1 = (0.95 * mu).atan();
    let mut w = on_slope(0.0, mu, false);
    let m = w.bodies().mass[0];
    let kt = w.config().contact.tangential.kt;
    let dt = w.config().dt;
    let omega_t = (kt / m).sqrt();
    let ramp_steps = (20.0 * 2.0 * std::f64::consts::PI / omega_t / dt).round() as u64;
    let gx1 = GRAVITY * theta1.sin();
    let x_eq = m * gx1 / kt;
    let x0 = w.position(0);
    let (mut lo, mut hi, mut late_sum, mut late_n) = (0.0f64, 0.0f64, 0.0, 0);
    let n = 100_000u64;
    for s in 1..=n {
        if s <= ramp_steps {
            let gx = gx1 * s as f64 / ramp_steps as f64;
            let gz = (GRAVITY * GRAVITY - gx * gx).sqrt();
            w.set_gravity(Some(Vector3::new(gx, 0.0, -gz)));
        }
        w.step();
        let d = (w.position(0) - x0).x;
        lo = lo.min(d);
        hi = hi.max(d);
        if s > n / 2 {
            late_sum += d;
            late_n += 1;
        }
    }
    let bound = x_eq * (1.0 + 2.0 / (omega_t * ramp_steps as f64 * dt));
    println!(
        "static, slow tilt to tan θ = 0.95 μ ({ramp_steps} ramp steps): x − x0 in [{:.3e}, {:.5}] x_eq, \
         bound {:.5} x_eq, late mean {:.5} x_eq (1)",
        lo / x_eq,
        hi / x_eq,
        bound / x_eq,
        late_sum / late_n as f64 / x_eq
    );
    // Verlet amplitude error O((ω dt)²) ≈ 1e-3 of x_eq on top of the analytic bound.
    assert!(lo > -2e-3 * x_eq, "moved up-slope {lo}");
    assert!(hi < bound + 2e-3 * x_eq, "excursion {hi} > {bound}");
    // Held: the late mean sits at the static equilibrium (ringing ≤ 1.6 %, averaged).
    assert_relative_eq!(late_sum / late_n as f64, x_eq, max_relative = 1e-2);
}

/// What `accelerate` measured from rest on a slope over T = 0.01 s.
struct Run {
    /// v_x(T)/T and ω_y(T)/T: mean accelerations from the start.
    a_mean: f64,
    alpha_mean: f64,
    /// Slopes over [T/2, T], after any start-up transient.
    a_late: f64,
    alpha_late: f64,
    /// Largest contact-point slip speed |v_x − ω_y r| over the run, relative to v_x(T).
    worst_slip: f64,
    /// Slip speed at T relative to v_x(T).
    final_slip: f64,
    v_end: f64,
    t_end: f64,
}

fn accelerate(theta: f64, mu: f64, rotation: bool) -> Run {
    let mut w = on_slope(theta, mu, rotation);
    let n = (0.01 / w.config().dt).round() as u64;
    let mut worst_slip = 0.0f64;
    let mut half = (0.0, 0.0, 0.0);
    for s in 1..=n {
        w.step();
        // Contact-point velocity along x for the plane below: v_x − ω_y r.
        worst_slip = worst_slip.max((w.velocity(0).x - w.omega(0).y * R).abs());
        if s == n / 2 {
            half = (w.time(), w.velocity(0).x, w.omega(0).y);
        }
    }
    let (t, v, om) = (w.time(), w.velocity(0), w.omega(0).y);
    assert!(
        v.y.abs() < 1e-15 && w.omega(0).x.abs() < 1e-12,
        "motion stays in x–z"
    );
    Run {
        a_mean: v.x / t,
        alpha_mean: om / t,
        a_late: (v.x - half.1) / (t - half.0),
        alpha_late: (om - half.2) / (t - half.0),
        worst_slip: worst_slip / v.x.abs(),
        final_slip: (v.x - om * R) / v.x,
        v_end: v.x,
        t_end: t,
    }
}

/// Above the static limit, a block-like sphere (rotation off) slides with
/// a = g (sin θ − μ cos θ); here tan θ = 1.5 μ. The start is analytic too: from rest the
/// spring (kt, mass m, ω = sqrt(kt/m)) stretches as in free oscillation,
/// v = (g sin θ/ω) sin ωt, until kt ξ reaches μ m g cos θ at cos ω t_b = 1 − μ cot θ; from
/// then on the cap holds and v(T) = (g sin θ/ω) sin ω t_b + a (T − t_b).
#[test]
fn eq_3_10_non_rolling_sphere_above_atan_mu_slides_at_g_sin_minus_mu_cos() {
    let mu: f64 = 0.5;
    let theta = (1.5 * mu).atan();
    let r = accelerate(theta, mu, false);
    let a = GRAVITY * (theta.sin() - mu * theta.cos());
    let m = sphere_mass(R, QUARTZ_DENSITY);
    let omega = (2.0 / 7.0 * K1 / m).sqrt();
    let t_b = (1.0 - mu / theta.tan()).acos() / omega;
    let v_expected = GRAVITY * theta.sin() / omega * (omega * t_b).sin() + a * (r.t_end - t_b);
    println!(
        "block slide tan θ = 1.5 μ: a expected {a:.7} obtained (late slope) {:.7} (rel {:.1e}); \
         v(T) expected {v_expected:.7e} obtained {:.7e} (rel {:.1e}); mean a over T {:.6}",
        r.a_late,
        r.a_late / a - 1.0,
        r.v_end,
        r.v_end / v_expected - 1.0,
        r.a_mean
    );
    // Once capped, the friction force is μ F_n every step and F_n sits at its equilibrium
    // (to the 1e-9 overlap resolution of the position grid): the late slope is a to 1e-6.
    assert_relative_eq!(r.a_late, a, max_relative = 1e-6);
    // The start-up carries 1.1e-3 of v(T) (the mean acceleration is 1.1e-3 above a); its
    // Verlet error O((ω dt)²) ≈ 1e-3 of that: 1e-5 relative on v(T).
    assert_relative_eq!(r.v_end, v_expected, max_relative = 1e-5);
    assert_eq!(r.alpha_mean, 0.0);
}

/// A free sphere rolls without slip, a = (5/7) g sin θ, whenever tan θ ≤ (7/2) μ — both below
/// atan μ (10°: it rolls although a block would stay) and above it (30° with μ = 0.5,
/// atan μ = 26.6°, atan 3.5 μ = 60.3°). Friction (2/7) m g sin θ ≤ μ m g cos θ holds it.
#[test]
fn eq_3_10_sphere_rolls_without_slip_at_five_sevenths_g_sin_theta() {
    let mu = 0.5;
    for deg in [10.0f64, 30.0] {
        let theta = deg.to_radians();
        let r = accelerate(theta, mu, true);
        let expected = 5.0 / 7.0 * GRAVITY * theta.sin();
        println!(
            "rolling θ = {deg}°: a expected {expected:.6} obtained {:.6} m/s² (rel {:.1e}); α r / a = {:.6}; \
             max |v − ω r| / v(T) = {:.1e}",
            r.a_mean,
            r.a_mean / expected - 1.0,
            r.alpha_mean * R / r.a_mean,
            r.worst_slip
        );
        // The tangential spring starts unstretched and rings (contact-point mass (2/7) m,
        // ω = sqrt(k1/m) = 2.7e5 s⁻¹): the friction impulse is off by at most
        // (2/7) m g sin θ / ω, i.e. 0.4/(ω T) = 1.5e-4 of m a T at T = 0.01 s: tol 3e-4.
        assert_relative_eq!(r.a_mean, expected, max_relative = 3e-4);
        // The contact point only rings: slip speed ≤ g sin θ / ω = 1.4/(ω T) = 5.2e-4 of
        // v(T); hence also α r = a to that (the lever r − a_n differs from r by 3e-7): 1e-3.
        assert!(r.worst_slip < 1e-3, "slip {}", r.worst_slip);
        assert_relative_eq!(r.alpha_mean * R, r.a_mean, max_relative = 1e-3);
    }
}

/// tan θ > (7/2) μ: the sphere slides all the way, a = g (sin θ − μ cos θ), spinning up at
/// α r = (5/2) μ g cos θ (torque μ m g cos θ r on I = (2/5) m r²); θ = 70°, μ = 0.5.
#[test]
fn eq_3_10_sphere_slides_and_spins_up_above_tan_theta_seven_halves_mu() {
    let mu = 0.5;
    let theta = 70f64.to_radians();
    assert!(theta.tan() > 3.5 * mu);
    let r = accelerate(theta, mu, true);
    let a_expected = GRAVITY * (theta.sin() - mu * theta.cos());
    let alpha_r_expected = 2.5 * mu * GRAVITY * theta.cos();
    let slip_expected = 1.0 - alpha_r_expected / a_expected;
    println!(
        "sliding θ = 70°: a expected {a_expected:.7} obtained (late slope) {:.7} (rel {:.1e}); α r expected \
         {alpha_r_expected:.7} obtained {:.7} (rel {:.1e}) m/s²; slip/v at T {:.4} (expected → {slip_expected:.4})",
        r.a_late,
        r.a_late / a_expected - 1.0,
        r.alpha_late * R,
        r.alpha_late * R / alpha_r_expected - 1.0,
        r.final_slip
    );
    // After the start-up (cap reached within ~1/ω) the friction is μ F_n every step: the
    // late slopes are exact up to the lever r − a_n (torque only: −a_n/r = −9.3e-8, which is
    // what α r shows) and the 1e-9 overlap resolution: 1e-6.
    assert_relative_eq!(r.a_late, a_expected, max_relative = 1e-6);
    assert_relative_eq!(r.alpha_late * R, alpha_r_expected, max_relative = 1e-6);
    // Slip keeps growing: (v − ω r)/v → 1 − α r / a; at T the start-up (≈ 1e-3 of v, as
    // for the block) still shows: 3e-3.
    assert_abs_diff_eq!(r.final_slip, slip_expected, epsilon = 3e-3);
}

// ---------------------------------------------------------------------------------------
// One law, two kernels (issue 33, spec/engine.md): the lanes give the scalar bits
// ---------------------------------------------------------------------------------------

mod lanes {
    //! Random contacts for the lane test: one `Contact` per lane.
    use nalgebra::Vector3;
    use rand::RngExt;
    use rand_pcg::Pcg64;
    use surfdem::contact::lane::{F64x4, LANES, V3};
    use surfdem::contact::point::{Body, History};

    /// One contact's inputs: radii, separation d = x_j − x_i, history, the two bodies'
    /// arms, velocities and spins, a height over the plane and a periodic difference.
    pub struct Contact {
        pub ri: f64,
        pub rj: f64,
        pub d: Vector3<f64>,
        pub a_max: f64,
        pub xi: Vector3<f64>,
        pub body: [[Vector3<f64>; 3]; 2],
        pub z: f64,
        pub image: f64,
    }

    fn unit(rng: &mut Pcg64) -> Vector3<f64> {
        let v = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        v / v.norm()
    }

    fn vector(rng: &mut Pcg64, size: f64) -> Vector3<f64> {
        unit(rng) * rng.random_range(0.0..size)
    }

    impl Contact {
        /// Drawn so that every branch occurs: apart or touching (d up to 1.0005 reach),
        /// a_max 0, below or above a (loading or unloading), ξ = 0 in a quarter of the
        /// draws, spins large enough to slide at μ = 0.05.
        pub fn random(rng: &mut Pcg64) -> Self {
            let (ri, rj) = (rng.random_range(4e-4..6e-4), rng.random_range(4e-4..6e-4));
            let d = unit(rng) * ((ri + rj) * rng.random_range(0.97..1.0005));
            let a_max = match rng.random_range(0..3) {
                0 => 0.0,
                1 => rng.random_range(0.0..2e-5),
                _ => rng.random_range(0.0..3e-6),
            };
            let xi = if rng.random_range(0..4) == 0 {
                Vector3::zeros()
            } else {
                vector(rng, 2e-6)
            };
            let mut body = || [vector(rng, 3e-4), vector(rng, 0.5), vector(rng, 300.0)];
            let body = [body(), body()];
            let z = rng.random_range(0.9..1.01) * ri;
            let image = rng.random_range(-0.006..0.006);
            Self {
                ri,
                rj,
                d,
                a_max,
                xi,
                body,
                z,
                image,
            }
        }

        /// Side `e` (0: i, 1: j) as a contact sees it.
        pub fn side(&self, e: usize) -> Body<f64> {
            let [arm, v, w] = self.body[e];
            Body {
                arm: arm.into(),
                v: v.into(),
                w: w.into(),
            }
        }

        pub fn history(&self) -> History<f64> {
            History {
                a_max: self.a_max,
                xi: self.xi.into(),
            }
        }
    }

    /// Lane l is `f(contacts[l])`.
    pub fn gather(c: &[Contact], f: impl Fn(&Contact) -> f64) -> F64x4 {
        F64x4::from_fn(|l| f(&c[l]))
    }

    pub fn gather3(c: &[Contact], f: impl Fn(&Contact) -> Vector3<f64>) -> V3<F64x4> {
        V3::from_fn(|l| f(&c[l]))
    }

    pub fn side(c: &[Contact], e: usize) -> Body<F64x4> {
        Body {
            arm: gather3(c, |c| c.body[e][0]),
            v: gather3(c, |c| c.body[e][1]),
            w: gather3(c, |c| c.body[e][2]),
        }
    }

    pub fn history(c: &[Contact]) -> History<F64x4> {
        History {
            a_max: gather(c, |c| c.a_max),
            xi: gather3(c, |c| c.xi),
        }
    }

    /// The bits of lane `l`.
    pub fn lane_bits(v: F64x4, l: usize) -> u64 {
        v.0[l].to_bits()
    }

    /// The bits of lane `l` of a vector.
    pub fn lane_bits3(v: V3<F64x4>, l: usize) -> [u64; 3] {
        bits3(v.get(l).into())
    }

    /// The bits of a vector computed on one contact.
    pub fn bits3(v: V3<f64>) -> [u64; 3] {
        [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()]
    }

    pub fn contacts(rng: &mut Pcg64) -> Vec<Contact> {
        (0..LANES).map(|_| Contact::random(rng)).collect()
    }
}

/// Every law written over `Lane` (sphere–sphere and plane geometry, eqs 3.7–3.8, eq 3.10
/// with ξ's rotation, the contact point's kinematics and torques, the minimum image) run
/// on four random contacts at once gives, lane by lane, the bits it gives on each contact
/// alone with `f64`: 20 000 blocks from a fixed seed, drawn so that every branch occurs
/// (loading and unloading, the k3 line, ξ = 0 and ξ ≠ 0, sticking and sliding, rotation
/// on and off, each side of the minimum image) and mixed within blocks. This is the
/// construction the fast engine relies on; tests/engine_fast.rs checks the engines.
#[test]
fn every_law_on_four_lanes_gives_the_bits_of_one_contact_at_a_time() {
    use lanes::{bits3, gather, lane_bits, lane_bits3};
    use rand::SeedableRng;
    use surfdem::contact::geometry::{
        overlap_fraction, sphere_plane, sphere_sphere, sphere_touches_plane, spheres_touch,
    };
    use surfdem::contact::lane::V3;
    use surfdem::contact::periodic::PeriodicAxis;
    use surfdem::contact::point::Laws;
    use surfdem::contact::tangential::TangentialSpring;
    use surfdem::contact::ContactModel;

    let mut rng = rand_pcg::Pcg64::seed_from_u64(33);
    let models = [
        ContactModel::new(1e5, 0.6, 0.5).unwrap(),
        ContactModel {
            normal: WaltonBraun::new(1e5, 4e5, 5e4).unwrap(),
            tangential: TangentialSpring::new(3e4, 0.05).unwrap(),
        },
    ];
    let axis = PeriodicAxis::new("x", 0.006).unwrap();
    let mut seen = [0usize; 5]; // loading, unloading, sliding, sticking, from ξ = 0
    for block in 0..20_000 {
        let laws = Laws {
            model: models[block % 2],
            dt: [0.0, 2e-7][(block / 2) % 2],
            rotation: block % 5 != 0,
        };
        let c = lanes::contacts(&mut rng);
        // Four at once.
        let (ri, rj) = (gather(&c, |c| c.ri), gather(&c, |c| c.rj));
        let d = lanes::gather3(&c, |c| c.d);
        let d2 = d.dot(d);
        let touch = spheres_touch(d2, ri + rj);
        let ov = sphere_sphere(d, d2, ri + rj);
        let fraction = overlap_fraction(ov.a, ri, rj);
        let mut h = lanes::history(&c);
        let pair = laws.pair(
            &ov,
            ri,
            rj,
            &lanes::side(&c, 0),
            &lanes::side(&c, 1),
            &mut h,
        );
        let z = gather(&c, |c| c.z);
        let on_plane = sphere_touches_plane(z, ri);
        let mut hp = lanes::history(&c);
        let plane = laws.plane(&sphere_plane(z, ri), ri, &lanes::side(&c, 0), &mut hp);
        let image = axis.min_image(gather(&c, |c| c.image));
        // One at a time.
        for (l, c) in c.iter().enumerate() {
            let d1 = V3::from(c.d);
            let d2_1 = d1.dot(d1);
            assert_eq!(spheres_touch(d2_1, c.ri + c.rj), touch.0[l]);
            let ov1 = sphere_sphere(d1, d2_1, c.ri + c.rj);
            let mut h1 = c.history();
            let pair1 = laws.pair(&ov1, c.ri, c.rj, &c.side(0), &c.side(1), &mut h1);
            assert_eq!(ov1.a.to_bits(), lane_bits(ov.a, l));
            assert_eq!(bits3(ov1.n), lane_bits3(ov.n, l));
            assert_eq!(
                overlap_fraction(ov1.a, c.ri, c.rj).to_bits(),
                lane_bits(fraction, l)
            );
            assert_eq!(
                bits3(pair1.force),
                lane_bits3(pair.force, l),
                "block {block}"
            );
            assert_eq!(bits3(pair1.torque_i), lane_bits3(pair.torque_i, l));
            assert_eq!(bits3(pair1.torque_j), lane_bits3(pair.torque_j, l));
            assert_eq!(h1.a_max.to_bits(), lane_bits(h.a_max, l));
            assert_eq!(bits3(h1.xi), lane_bits3(h.xi, l));
            assert_eq!(sphere_touches_plane(c.z, c.ri), on_plane.0[l]);
            let mut hp1 = c.history();
            let plane1 = laws.plane(&sphere_plane(c.z, c.ri), c.ri, &c.side(0), &mut hp1);
            assert_eq!(bits3(plane1.force), lane_bits3(plane.force, l));
            assert_eq!(bits3(plane1.torque), lane_bits3(plane.torque, l));
            assert_eq!(hp1.a_max.to_bits(), lane_bits(hp.a_max, l));
            assert_eq!(bits3(hp1.xi), lane_bits3(hp.xi, l));
            assert_eq!(axis.min_image(c.image).to_bits(), lane_bits(image, l));
            // Which branches this contact took (pair contacts that touch).
            if spheres_touch(d2_1, c.ri + c.rj) {
                seen[if ov1.a >= c.a_max { 0 } else { 1 }] += 1;
                let f_n = -pair1.force.dot(ov1.n);
                let f_t = pair1.force + ov1.n * f_n;
                let cap = laws.model.tangential.mu * f_n;
                let sliding = f_n > 0.0 && f_t.dot(f_t).sqrt() >= 0.999_999 * cap;
                seen[if sliding { 2 } else { 3 }] += 1;
                seen[4] += (c.xi == Vector3::zeros()) as usize;
            }
        }
    }
    println!(
        "lanes = scalar over 80 000 contacts: loading {}, unloading {}, sliding {}, \
         sticking {}, from ξ = 0 {}",
        seen[0], seen[1], seen[2], seen[3], seen[4]
    );
    let names = ["loading", "unloading", "sliding", "sticking", "ξ = 0"];
    for (name, n) in names.iter().zip(seen) {
        assert!(n > 1000, "only {n} contacts {name}");
    }
}
