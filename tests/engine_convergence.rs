//! Convergence of each stepper as dt halves: restitution (eq 3.9, exact answer sqrt(k1/k2))
//! and the rolling transition (v at a fixed time after rolling starts, successive halvings).
//! Prints the measured orders; the ignored test prints wall time per simulated second.

mod engine_support;

use engine_support::{
    config, head_on, pair_tc, read_bed, rolling_time, run_collision, sliding_sphere, V0,
};
use nalgebra::Vector3;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::engine::{DtPolicy, Stepper, World};
use surfdem::particle::ParticleSet;

const R: f64 = 0.5e-3;
const K1: f64 = 1e5;
const E: f64 = 0.6;

/// |e − 0.6| averaged over 8 entry phases (initial gaps spread over one step's travel), so
/// the step-grid phase of contact start and end does not scatter the convergence curve.
fn restitution_error(stepper: Stepper, n: f64) -> f64 {
    let mut cfg = config(pair_tc(R, K1) / n, K1, E, 0.5);
    cfg.stepper = stepper;
    cfg.dt_check.steps_per_collision = 1.0;
    let phases = 8;
    (0..phases)
        .map(|k| {
            let gap = 1e-6 + 0.2 * cfg.dt * k as f64 / phases as f64;
            let mut w = head_on(cfg, R, 0.2, gap);
            run_collision(&mut w, 100_000_000);
            ((w.velocity(1).z - w.velocity(0).z) / 0.2 - E).abs()
        })
        .sum::<f64>()
        / phases as f64
}

/// Transition time to rolling (s) for μ = 0.6 with `n` steps per t_c.
fn rolling_transition(stepper: Stepper, n: f64) -> f64 {
    rolling_time(&mut sliding_sphere(0.6, n, stepper))
}

fn sci(x: &[f64]) -> String {
    x.iter()
        .map(|v| format!("{v:.3e}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn order(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|p| (p[0] / p[1]).log2()).collect()
}

const NS: [f64; 4] = [50.0, 100.0, 200.0, 400.0];

#[test]
fn eq_3_9_restitution_error_falls_at_second_order_for_both_steppers() {
    let mut orders = Vec::new();
    for stepper in [Stepper::VelocityVerlet, Stepper::Gear] {
        let errs: Vec<f64> = NS.iter().map(|&n| restitution_error(stepper, n)).collect();
        let ord = order(&errs);
        println!(
            "{stepper:?} restitution |e − 0.6| for t_c/dt = {NS:?}: {}; orders {ord:.2?}",
            sci(&errs)
        );
        orders.push((stepper, ord));
    }
    // The force is continuous with kinks (contact start, a_max, release) and the entry phase
    // is averaged out: both steppers should show order 2 (Gear's formal order is capped by
    // the kinks); we accept [1.5, 2.6].
    for (stepper, ord) in orders {
        for o in ord {
            assert!((1.5..=2.6).contains(&o), "{stepper:?} order {o}");
        }
    }
}

#[test]
fn rolling_transition_converges_as_dt_halves() {
    let t_exact = 2.0 * V0 / (7.0 * 0.6 * GRAVITY);
    for stepper in [Stepper::VelocityVerlet, Stepper::Gear] {
        let ns = [25.0, 50.0, 100.0, 200.0];
        let t: Vec<f64> = ns.iter().map(|&n| rolling_transition(stepper, n)).collect();
        let err: Vec<f64> = t.iter().map(|x| (x - t_exact).abs() / t_exact).collect();
        let diffs: Vec<f64> = t.windows(2).map(|p| (p[0] - p[1]).abs()).collect();
        println!(
            "{stepper:?} rolling transition, t_c/dt = {ns:?}: relative error vs 2 v0/(7 μ g) {}; successive differences {} s; orders {:.2?}",
            sci(&err),
            sci(&diffs),
            order(&diffs)
        );
        // The rigid-body answer holds up to the tangential spring's compliance (≈1e-4
        // relative, spec/contact-tangential.md); every dt must be within 1e-3.
        for e in err {
            assert!(e < 1e-3, "{stepper:?} error {e}");
        }
        // The slip → stick switch of eq 3.10 happens on the step grid: an O(dt) timing
        // error, so first order is expected for both steppers; accept [0.8, 1.3].
        for o in order(&diffs) {
            assert!((0.8..=1.3).contains(&o), "{stepper:?} rolling order {o}");
        }
    }
}

/// Wall time per simulated second on the 2000-grain bed for each stepper and dt
/// (release: `cargo test --release --test engine_convergence -- --ignored --nocapture`).
#[test]
#[ignore = "timing run for VALIDATION.md, release mode"]
fn wall_time_per_simulated_second_on_bed_2000() {
    let (l, rows) = read_bed(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/benches/data/bed-2000.csv"
    ));
    for stepper in [Stepper::VelocityVerlet, Stepper::Gear] {
        for dt in [4e-7, 2e-7, 1e-7] {
            let mut cfg = config(dt, K1, E, 1.0);
            cfg.box_lengths = l;
            cfg.stepper = stepper;
            cfg.effects.plane = true;
            cfg.effects.gravity = Some(Vector3::new(0.0, 0.0, -GRAVITY));
            cfg.dt_check.policy = DtPolicy::Warn;
            let mut p = ParticleSet::new();
            for (x, r) in &rows {
                p.add_sphere(*x, Vector3::zeros(), Vector3::zeros(), *r, QUARTZ_DENSITY)
                    .unwrap();
            }
            let mut w = World::new(cfg, p).unwrap();
            w.run(500);
            let t0 = std::time::Instant::now();
            let steps = 5000;
            w.run(steps);
            let wall = t0.elapsed().as_secs_f64();
            println!("{stepper:?} dt = {dt:e} s: {:.3e} particle-steps/s, wall per simulated second {:.1} s",
                rows.len() as f64 * steps as f64 / wall, wall / (steps as f64 * dt));
        }
    }
}
