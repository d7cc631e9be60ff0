//! The engine and the slab column stepped together through eq 3.12
//! (src/coupling/coupled.rs, spec/coupling.md).
mod coupling_support;
use coupling_support::{constant, down, free_flight_config, step_with_budget, unsteady, FRESH};
use nalgebra::Vector3;
use std::f64::consts::PI;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::coupling::coupled::{CoupledWorld, FluidAcceleration};
use surfdem::coupling::grain_force::{ForceTerms, ADDED_MASS_COEFFICIENT};
use surfdem::coupling::slab_volume::for_each_slab;
use surfdem::engine::{Stepper, World};
use surfdem::fluid::column::SlabColumn;
use surfdem::fluid::eddy_viscosity::MixingLength;
use surfdem::particle::ParticleSet;

fn column(n: usize, h: f64, mixing: Option<MixingLength>) -> SlabColumn {
    SlabColumn::new(n, h, FRESH, mixing, 1.0).unwrap()
}

#[test]
fn grains_and_fluid_change_momentum_only_by_the_pressure_gradient_and_bottom_stress() {
    // Eight quartz grains suspended 3–8 cm up a 10 cm column (no contacts, no plane),
    // gravity and buoyancy on, eddy viscosity on, an oscillating two-component a∞ and a
    // sheared initial fluid profile so drag, fluid acceleration and added mass all act.
    // spec/coupling.md: grain + reaction = ρV(a∞ − g), and the column's own budget
    // closes on ρ(1 − N_i)h a∞ and the bottom stress, so per step, horizontally,
    //   ΔP = dt [ρ a∞ (Σ V_k + Lx Ly Σ (1 − N_i) h) + Lx Ly τ_b]
    // (= dt [ρ a∞ Lx Ly n h + Lx Ly τ_b], the whole column's volume, since every
    // grain's volume lies in the slabs).
    let (n, h, lx, dt) = (100, 1e-3, 0.01, 1e-4);
    let r = 0.55e-3;
    let mut p = ParticleSet::new();
    for k in 0..8 {
        let s = k as f64;
        p.add_sphere(
            Vector3::new(0.001 + 0.0011 * s, 0.009 - 0.001 * s, 0.03 + 0.007 * s),
            Vector3::new(0.05 * (s * 1.3).sin(), -0.03 * s.cos(), -0.02 * s),
            Vector3::zeros(),
            r,
            QUARTZ_DENSITY,
        )
        .unwrap();
    }
    let world = World::new(free_flight_config(dt, down(), lx, false), p).unwrap();
    let mixing = Some(MixingLength {
        kappa: 0.41,
        z0: 0.0,
    });
    let forcing = unsteady();
    let a_inf = |t: f64| forcing.acceleration(t);
    let mut c = CoupledWorld::new(
        world,
        column(n, h, mixing),
        ForceTerms::ALL,
        forcing.clone(),
    )
    .unwrap();
    for i in 0..n {
        c.column_mut().velocity_mut(0)[i] = 0.2 * (i as f64 / 30.0).tanh();
        c.column_mut().velocity_mut(1)[i] = -0.05 * (i as f64 / 10.0).tanh();
    }
    let grain_volume = 8.0 * 4.0 / 3.0 * PI * r * r * r;
    let mut worst: f64 = 0.0;
    for s in 0..300 {
        let (_, err) = step_with_budget(&mut c, a_inf, grain_volume, FRESH.density, s);
        worst = worst.max(err);
    }
    println!("worst momentum-budget error / momentum scale: {worst:e}");
}

/// (ρs + c_m ρ) V dw/dt = (ρs − ρ) V g − ½ ρ C_d A |w| w with C_d = 24/Re + 4/√Re + 0.4
/// (eq 3.13), w the settling speed (down positive): RK4 samples at every `dt` from rest.
fn settling_rk4(d: f64, dt: f64, steps: usize, substeps: usize) -> Vec<f64> {
    let (rho, rho_s, nu) = (FRESH.density, QUARTZ_DENSITY, FRESH.kinematic_viscosity);
    let (volume, area) = (PI * d * d * d / 6.0, PI * d * d / 4.0);
    let mass = (rho_s + ADDED_MASS_COEFFICIENT * rho) * volume;
    let rate = |w: f64| {
        let drag = if w == 0.0 {
            0.0
        } else {
            let re = w.abs() * d / nu;
            let cd = 24.0 / re + 4.0 / re.sqrt() + 0.4;
            0.5 * rho * cd * area * w.abs() * w
        };
        ((rho_s - rho) * volume * GRAVITY - drag) / mass
    };
    let hstep = dt / substeps as f64;
    let mut w = 0.0;
    let mut out = vec![0.0];
    for _ in 0..steps {
        for _ in 0..substeps {
            let k1 = rate(w);
            let k2 = rate(w + 0.5 * hstep * k1);
            let k3 = rate(w + 0.5 * hstep * k2);
            let k4 = rate(w + hstep * k3);
            w += hstep / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        out.push(w);
    }
    out
}

/// Settles a 1.1 mm quartz sphere from rest at z = 0.19 m in still fresh water for
/// 0.25 s; returns the speed history at every step.
fn settle(dt: f64) -> Vec<f64> {
    let d = 1.1e-3;
    let mut p = ParticleSet::new();
    p.add_sphere(
        Vector3::new(0.005, 0.005, 0.19),
        Vector3::zeros(),
        Vector3::zeros(),
        0.5 * d,
        QUARTZ_DENSITY,
    )
    .unwrap();
    let world = World::new(free_flight_config(dt, down(), 0.01, false), p).unwrap();
    let mut c = CoupledWorld::new(
        world,
        column(200, 1e-3, None),
        ForceTerms::ALL,
        constant([0.0; 2]),
    )
    .unwrap();
    let steps = (0.25 / dt).round() as usize;
    let mut w = vec![0.0];
    for _ in 0..steps {
        c.step();
        w.push(-c.world().velocity(0).z);
    }
    assert!(c.world().position(0).z > 0.1, "stayed far above the bed");
    w
}

#[test]
fn single_grain_released_from_rest_reaches_the_terminal_velocity_and_follows_rk4() {
    let d = 1.1e-3;
    // Initial acceleration (ρs − ρ)g/(ρs + c_m ρ) ≈ 5.15 m/s², the largest |dw/dt|.
    let a0 = (QUARTZ_DENSITY - FRESH.density) * GRAVITY
        / (QUARTZ_DENSITY + ADDED_MASS_COEFFICIENT * FRESH.density);
    let mut errors = Vec::new();
    for dt in [1e-4, 5e-5] {
        let w = settle(dt);
        let exact = settling_rk4(d, dt, w.len() - 1, 20);
        let terminal = *w.last().unwrap();
        let re = terminal * d / FRESH.kinematic_viscosity;
        println!("dt {dt:e}: terminal {terminal:.5} m/s, Re {re:.1}");
        // Target 0.170 m/s, Re ≈ 187 (physics-references.md): 1 % and 2 %.
        assert!((terminal / 0.170 - 1.0).abs() < 0.01, "terminal {terminal}");
        assert!((re / 187.0 - 1.0).abs() < 0.02, "Re {re}");
        let err = w
            .iter()
            .zip(&exact)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        // The drag is explicit over a step (velocity at its start): forward-Euler-like,
        // global error ≲ (dt/2) max|dw/dt| for this contracting relaxation. Bound: dt·a0.
        println!(
            "dt {dt:e}: max |w − w_RK4| = {err:e} m/s (bound {:e})",
            dt * a0
        );
        assert!(err < dt * a0, "dt {dt}: error {err}");
        errors.push(err);
    }
    // First order: halving dt halves the error (the bound above is not slack).
    let ratio = errors[0] / errors[1];
    println!("error ratio dt / (dt/2): {ratio:.3}");
    assert!((1.8..2.2).contains(&ratio), "ratio {ratio}");
}

#[test]
fn grain_at_rest_in_uniformly_accelerating_fluid_takes_the_added_mass_ratio() {
    // Drag off, gravity off: (ρs + c_m ρ) V du_s/dt = (1 + c_m) ρ V Du_f/Dt, with Du_f/Dt
    // the slab acceleration of the previous step (explicit coupling).
    let (n, h, lx, dt, a) = (100, 1e-3, 0.05, 1e-4, 2.5);
    let r = 0.55e-3;
    let mut p = ParticleSet::new();
    p.add_sphere(
        Vector3::new(0.02, 0.02, 0.0504),
        Vector3::zeros(),
        Vector3::zeros(),
        r,
        QUARTZ_DENSITY,
    )
    .unwrap();
    let world = World::new(free_flight_config(dt, None, lx, false), p).unwrap();
    let terms = ForceTerms {
        drag: false,
        ..ForceTerms::ALL
    };
    let mut c = CoupledWorld::new(world, column(n, h, None), terms, constant([a, 0.0]))
        .unwrap()
        .with_fluid_acceleration(FluidAcceleration::Slabs);
    let (rho, rho_s, cm) = (FRESH.density, QUARTZ_DENSITY, ADDED_MASS_COEFFICIENT);
    let ratio = (1.0 + cm) * rho / (rho_s + cm * rho);
    for s in 0..50 {
        let z = c.world().position(0).z;
        let (mut volume, mut a_f) = (0.0, 0.0);
        for_each_slab(z, r, h, n, |i, v| {
            volume += v;
            a_f += v * c.column().acceleration(0)[i];
        });
        let a_f = a_f / volume;
        let v0 = c.world().velocity(0).x;
        c.step();
        let a_s = (c.world().velocity(0).x - v0) / dt;
        // Exact relation with the fluid acceleration the step saw: round-off only.
        assert!(
            (a_s - ratio * a_f).abs() <= 1e-12 * (ratio * a),
            "step {s}: {a_s} vs {}",
            ratio * a_f
        );
        if s >= 1 {
            // The fluid accelerates at a∞ up to the grain's reaction c_m ρ V (a_s − a∞)
            // spread over ρ h Lx Ly of fluid: relative (c_m V / (h Lx Ly)) ≈ 1.4e-4;
            // the wall's Stokes layer (√(ν t) ≈ 0.07 mm) is 50 mm below. Tolerance 1e-3.
            assert!(
                (a_s / (ratio * a) - 1.0).abs() < 1e-3,
                "step {s}: {a_s} vs {}",
                ratio * a
            );
        } else {
            assert_eq!(
                a_s, 0.0,
                "the fluid has no acceleration before its first step"
            );
        }
    }
    println!(
        "grain acceleration {:.6} m/s², (1 + c_m)ρ/(ρs + c_m ρ) a∞ = {:.6}",
        c.world().velocity(0).x / (c.time() - dt),
        ratio * a
    );
}

#[test]
fn mixing_origin_is_the_top_of_the_highest_slab_above_n_z() {
    // One fixed sphere of radius r in a 2r × 2r box over slabs 2r thick: slab 0 holds
    // N = (4/3 π r³)/(8 r³) = π/6 ≈ 0.524 > 0.4, so z0 = 2r; with N_z = 0.6, z0 = 0.
    let r = 0.5e-3;
    let mut p = ParticleSet::new();
    p.add_fixed_sphere(Vector3::new(r, r, r), r, QUARTZ_DENSITY)
        .unwrap();
    p.add_sphere(
        Vector3::new(r, r, 9.0 * r),
        Vector3::zeros(),
        Vector3::zeros(),
        0.5 * r,
        QUARTZ_DENSITY,
    )
    .unwrap();
    let make = || {
        let world =
            World::new(free_flight_config(1e-4, down(), 2.0 * r, false), p.clone()).unwrap();
        let mixing = Some(MixingLength {
            kappa: 0.41,
            z0: 0.0,
        });
        CoupledWorld::new(
            world,
            column(10, 2.0 * r, mixing),
            ForceTerms::ALL,
            constant([0.0; 2]),
        )
        .unwrap()
    };
    let c = make();
    let n0 = c.column().concentration()[0];
    assert!((n0 / (PI / 6.0) - 1.0).abs() < 1e-12, "N_0 = {n0}");
    assert!(c.column().concentration()[4] > 0.0); // the mobile grain, N = π/48
    assert_eq!(c.mixing_origin(), 2.0 * r);
    let c = make().with_mixing_threshold(0.6).unwrap();
    assert_eq!(c.mixing_origin(), 0.0);
    assert!(make().with_mixing_threshold(1.0).is_err());
}

#[test]
fn zero_external_force_and_mass_step_bit_identically_to_the_plain_engine() {
    // A sphere bouncing on the plane, both steppers: enabling the external arrays with
    // zeros must not change a single bit (F + 0 = F, 1/(m + 0) = 1/m).
    for stepper in [Stepper::VelocityVerlet, Stepper::Gear] {
        let mut cfg = free_flight_config(2e-6, down(), 0.01, false);
        cfg.stepper = stepper;
        cfg.effects.plane = true;
        cfg.effects.rotation = true;
        let mut p = ParticleSet::new();
        p.add_sphere(
            Vector3::new(0.005, 0.005, 0.6e-3),
            Vector3::new(0.01, 0.0, -0.05),
            Vector3::new(0.0, 3.0, 0.0),
            0.5e-3,
            QUARTZ_DENSITY,
        )
        .unwrap();
        let mut plain = World::new(cfg, p.clone()).unwrap();
        let mut hooked = World::new(cfg, p).unwrap();
        hooked.enable_external();
        assert!(plain.external_mut().is_none());
        for _ in 0..2000 {
            plain.step();
            hooked.step();
        }
        assert_eq!(plain.position(0), hooked.position(0), "{stepper:?}");
        assert_eq!(plain.velocity(0), hooked.velocity(0), "{stepper:?}");
        assert_eq!(plain.omega(0), hooked.omega(0), "{stepper:?}");
    }
}

#[test]
fn external_torque_gives_angular_momentum_tau_t_on_both_steppers() {
    // A free composite and a free sphere spinning, no gravity, no contacts, a constant
    // external torque τ: dL/dt = τ, so L(t) = L0 + τ t whatever the body turns to. Velocity
    // Verlet adds τ dt/2 twice a step: round-off only (1e-12). Gear integrates ω (Euler's
    // equations in the body frame for the composite) from derivatives set up before the
    // torque was set (as for any force switched on after set-up, `World::set_gravity`):
    // its corrector absorbs the jump within the first steps, leaving a lag of about half
    // a step's τ dt (measured 0.5 dt / t = 5e-4), so less than one step's: 1/steps.
    // Zero torque, enabled, must change no bit (L + 0 = L).
    let composite =
        surfdem::shape::composite::Composite::new(0.5e-3, 0.5, 1.9634954084936207).unwrap();
    let tau = Vector3::new(2.0e-9, -1.0e-9, 3.0e-9);
    for stepper in [Stepper::VelocityVerlet, Stepper::Gear] {
        let mut cfg = free_flight_config(1e-5, None, 0.01, true);
        cfg.stepper = stepper;
        let mut p = ParticleSet::new();
        let q = nalgebra::UnitQuaternion::from_euler_angles(0.3, 1.1, -0.4);
        let spin = Vector3::new(5.0, -3.0, 8.0);
        p.add_composite_shape(
            &composite,
            QUARTZ_DENSITY,
            Vector3::new(0.005, 0.005, 0.005),
            Vector3::zeros(),
            spin,
            q,
        )
        .unwrap();
        p.add_sphere(
            Vector3::new(0.002, 0.002, 0.005),
            Vector3::zeros(),
            spin,
            0.5e-3,
            QUARTZ_DENSITY,
        )
        .unwrap();
        let mut plain = World::new(cfg, p.clone()).unwrap();
        let mut hooked = World::new(cfg, p.clone()).unwrap();
        hooked.enable_external_torque();
        assert!(plain.external_torque_mut().is_none());
        let mut turned = World::new(cfg, p).unwrap();
        let l0 = turned.bodies().angular_momentum.clone();
        turned.enable_external_torque();
        turned.external_torque_mut().unwrap().fill(tau);
        let steps = 1000;
        for _ in 0..steps {
            plain.step();
            hooked.step();
            turned.step();
        }
        let t = steps as f64 * 1e-5;
        let tolerance = match stepper {
            Stepper::VelocityVerlet => 1e-12,
            Stepper::Gear => 1.0 / steps as f64,
        };
        for (b, l0) in l0.iter().enumerate() {
            assert_eq!(plain.omega(b), hooked.omega(b), "{stepper:?}, body {b}");
            assert_eq!(
                plain.orientation(b),
                hooked.orientation(b),
                "{stepper:?}, body {b}"
            );
            let l = turned.bodies().angular_momentum[b] - l0;
            println!("{stepper:?}, body {b}: L − L0 {l:?} vs τ t {:?}", tau * t);
            let error = (l - tau * t).norm() / (tau * t).norm();
            assert!(
                error < tolerance,
                "{stepper:?}, body {b}: {l:?}, error {error:e}"
            );
        }
    }
}

/// Eq 3.11's origin under each reading of "where N exceeds N_z" (spec/fluid.md): slabs of
/// 1 mm with N = 0.6, 0.5, 0.3, 0.1 and N_z = 0.4: the highest slab above N_z is slab 1, so
/// z0 = 2 mm (its top), 1.5 mm (its centre), or 1.5 + (0.5 − 0.4)/(0.5 − 0.3) = 2.0 mm on
/// the line between the centres of slabs 1 and 2 (exact in binary to round-off); no slab
/// above N_z gives 0, and the top slab interpolates to its centre.
#[test]
fn mixing_origin_readings_give_the_hand_worked_heights() {
    use surfdem::coupling::coupled::MixingOrigin;
    let (n, h) = ([0.6, 0.5, 0.3, 0.1], 1e-3);
    let close = |a: f64, b: f64| (a - b).abs() < 1e-18;
    assert!(close(MixingOrigin::SlabTop.height(&n, h, 0.4), 2e-3));
    assert!(close(MixingOrigin::SlabCentre.height(&n, h, 0.4), 1.5e-3));
    assert!(close(MixingOrigin::Interpolated.height(&n, h, 0.4), 2.0e-3));
    assert!(close(MixingOrigin::Interpolated.height(&n, h, 0.55), 1e-3)); // 0.5 + 0.5
    assert_eq!(MixingOrigin::SlabTop.height(&n, h, 0.7), 0.0);
    assert!(close(
        MixingOrigin::Interpolated.height(&[0.6, 0.6], h, 0.4),
        1.5e-3
    ));
}
