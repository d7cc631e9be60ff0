//! Grain–fluid forces of eq 3.12 (src/coupling/grain_force.rs).
use nalgebra::Vector3;
use std::f64::consts::PI;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::coupling::closures::{di_felice, AddedMass, Closures, HinderedDrag};
use surfdem::coupling::grain_force::{
    drag_force, fluid_force, per_slab_drag, FluidAtGrain, FluidGeometry, ForceTerms,
    ADDED_MASS_COEFFICIENT,
};
use surfdem::fluid::column::FluidProperties;
use surfdem::theory::settling::{drag_coefficient, particle_reynolds};

const FRESH: FluidProperties = FluidProperties {
    density: 998.2,
    kinematic_viscosity: 1.004e-6,
};

fn sphere(d: f64) -> FluidGeometry {
    FluidGeometry {
        volume: PI * d * d * d / 6.0,
        area: PI * d * d / 4.0,
        diameter: d,
    }
}

fn still(at_velocity: Vector3<f64>, acceleration: Vector3<f64>) -> FluidAtGrain {
    FluidAtGrain {
        velocity: at_velocity,
        acceleration,
        pressure_acceleration: acceleration,
        concentration: 0.0,
    }
}

#[test]
fn drag_equals_eq_3_13_form_and_stokes_limit() {
    let s = sphere(1.1e-3);
    for w in [1e-4, 0.01, 0.17, 1.3] {
        let v = Vector3::new(w, -0.3 * w, 0.1 * w);
        let re = particle_reynolds(v.norm(), s.diameter, FRESH.kinematic_viscosity);
        let expected = v * (0.5 * FRESH.density * drag_coefficient(re) * s.area * v.norm());
        // Same expression rearranged: agreement to a few ulps.
        assert!(
            (drag_force(&FRESH, &s, &v) - expected).norm() < 1e-13 * expected.norm(),
            "w = {w}"
        );
    }
    // |w| → 0: Stokes drag 3πμDw (the 24/Re term), finite and linear.
    let w = Vector3::new(1e-12, 0.0, 0.0);
    let stokes = 3.0 * PI * FRESH.density * FRESH.kinematic_viscosity * s.diameter * w.x;
    assert!((drag_force(&FRESH, &s, &w).x / stokes - 1.0).abs() < 1e-3);
    assert_eq!(drag_force(&FRESH, &s, &Vector3::zeros()), Vector3::zeros());
}

#[test]
fn grain_at_rest_in_accelerating_fluid_takes_the_added_mass_ratio() {
    // Drag off, no gravity: (ρs + c_m ρ) V du_s/dt = (1 + c_m) ρ V a_f.
    let s = sphere(1.1e-3);
    let a_f = Vector3::new(2.5, -0.7, 0.0);
    let terms = ForceTerms {
        drag: false,
        ..ForceTerms::ALL
    };
    let f = fluid_force(
        terms,
        &FRESH,
        &Vector3::zeros(),
        &s,
        &Vector3::zeros(),
        &still(Vector3::zeros(), a_f),
        &Closures::SEED,
    );
    let a_s = f.on_grain / (QUARTZ_DENSITY * s.volume + f.added_mass);
    let ratio = (1.0 + ADDED_MASS_COEFFICIENT) * FRESH.density
        / (QUARTZ_DENSITY + ADDED_MASS_COEFFICIENT * FRESH.density);
    assert!(
        (a_s - a_f * ratio).norm() < 1e-13 * a_f.norm(),
        "{a_s:?} vs {:?}",
        a_f * ratio
    );
}

#[test]
fn grain_and_fluid_exchange_only_the_external_pressure_and_buoyancy_forces() {
    let s = sphere(0.9e-3);
    let g = Vector3::new(-0.3, 0.2, -GRAVITY);
    let at = FluidAtGrain {
        velocity: Vector3::new(0.8, 0.1, 0.0),
        acceleration: Vector3::new(1.7, -0.2, 0.0),
        pressure_acceleration: Vector3::new(1.5, 0.0, 0.0),
        concentration: 0.0,
    };
    let u_s = Vector3::new(0.2, -0.05, 0.01);
    let f = fluid_force(ForceTerms::ALL, &FRESH, &g, &s, &u_s, &at, &Closures::SEED);
    let du_s = Vector3::new(0.4, 0.3, -1.0); // any grain acceleration
                                             // Grain gets on_grain − m_a du_s; fluid gets on_fluid(du_s); the sum is ρV(a∞ − g).
    let total = f.on_grain - du_s * f.added_mass + f.on_fluid(&du_s);
    let external = (at.pressure_acceleration - g) * (FRESH.density * s.volume);
    assert!(
        (total - external).norm() < 1e-15,
        "{total:?} vs {external:?}"
    );
}

#[test]
fn disabled_terms_contribute_nothing() {
    let s = sphere(1.1e-3);
    let none = ForceTerms {
        buoyancy: false,
        fluid_acceleration: false,
        added_mass: false,
        drag: false,
    };
    let at = still(Vector3::new(1.0, 0.0, 0.0), Vector3::new(3.0, 0.0, 0.0));
    let f = fluid_force(
        none,
        &FRESH,
        &Vector3::new(0.0, 0.0, -GRAVITY),
        &s,
        &Vector3::zeros(),
        &at,
        &Closures::SEED,
    );
    assert_eq!(f.on_grain, Vector3::zeros());
    assert_eq!(f.added_mass, 0.0);
    assert_eq!(f.on_fluid(&Vector3::new(1.0, 1.0, 1.0)), Vector3::zeros());
}

#[test]
fn single_grain_settles_at_the_drag_law_terminal_velocity() {
    // Integrate (ρs + c_m ρ)V dw/dt = F(w) with RK4 in still fresh water; the terminal velocity of
    // a 1.1 mm quartz sphere under eq 3.13 is ≈ 0.170 m/s, Re ≈ 187 (physics-references.md).
    let s = sphere(1.1e-3);
    let g = Vector3::new(0.0, 0.0, -GRAVITY);
    let m = QUARTZ_DENSITY * s.volume;
    let accel = |w: f64| {
        let f = fluid_force(
            ForceTerms::ALL,
            &FRESH,
            &g,
            &s,
            &Vector3::new(0.0, 0.0, w),
            &still(Vector3::zeros(), Vector3::zeros()),
            &Closures::SEED,
        );
        (f.on_grain.z + m * g.z) / (m + f.added_mass)
    };
    let (mut w, dt) = (0.0f64, 1e-4);
    for _ in 0..20_000 {
        let k1 = accel(w);
        let k2 = accel(w + 0.5 * dt * k1);
        let k3 = accel(w + 0.5 * dt * k2);
        let k4 = accel(w + dt * k3);
        w += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    let re = particle_reynolds(w, s.diameter, FRESH.kinematic_viscosity);
    println!("terminal velocity {:.5} m/s, Re {re:.1}", -w);
    // 2 s is > 30 relaxation times (≈ 0.05 s): converged; 1 % is the tolerance.
    assert!((-w / 0.170 - 1.0).abs() < 0.01, "{w}");
    assert!((re / 187.0 - 1.0).abs() < 0.02, "{re}");
}

/// Di Felice (1994) against values worked by hand (Python, double precision): at N = 0.4,
/// |w| = 0.05 m/s, D = 1.1 mm, ν = 1.004e-6: ε = 0.6, Re_p = 32.8685, χ = 3.05009,
/// ε^−χ = 4.74962; at N = 0.2, 1 m/s: Re_p = 876.49, χ = 3.47043, 2.16930; N = 0.9 is
/// clamped to close packing (ε = 0.36); N = 0 gives 1; |w| = 0 gives χ = 3.7.
/// Tolerance 1e-12: the same operations in another order (log10, exp, powf).
#[test]
fn di_felice_hindrance_matches_hand_values() {
    let (d, nu) = (1.1e-3, 1.004e-6);
    let close = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-12;
    assert!(close(di_felice(0.4, 0.05, d, nu), 4.749621335258016));
    assert!(close(di_felice(0.2, 1.0, d, nu), 2.169298769787574));
    assert!(close(di_felice(0.9, 0.05, d, nu), 22.87063332753273));
    assert_eq!(di_felice(0.0, 0.3, d, nu), 1.0);
    assert!(close(di_felice(0.64, 0.0, d, nu), 0.36f64.powf(-3.7)));
}

/// Zuber's c_m = 0.5 (1 + 2N)/(1 − N): 0.5 at N = 0, 2 at N = 0.5, clamped at close
/// packing (0.5 · 2.28/0.36); the constant law is 0.5 at any N. The drag multiplier
/// scales eq 3.13's drag exactly (×1.5 is one rounding), and the seed's closures leave
/// fluid_force's bits unchanged against the drag of eq 3.13 alone.
#[test]
fn closures_scale_added_mass_and_drag_as_written() {
    let zuber = Closures {
        added_mass: AddedMass::Zuber,
        ..Closures::SEED
    };
    assert_eq!(zuber.added_mass_coefficient(0.0), 0.5);
    assert!((zuber.added_mass_coefficient(0.5) - 2.0).abs() < 1e-15);
    assert!((zuber.added_mass_coefficient(0.8) - 0.5 * 2.28 / 0.36).abs() < 1e-14);
    assert_eq!(
        Closures::SEED.added_mass_coefficient(0.6),
        ADDED_MASS_COEFFICIENT
    );
    assert!(zuber.needs_concentration() && !Closures::SEED.needs_concentration());

    let s = sphere(1.1e-3);
    let at = FluidAtGrain {
        concentration: 0.5,
        ..still(Vector3::new(0.6, 0.1, 0.0), Vector3::zeros())
    };
    let drag_only = ForceTerms {
        drag: true,
        ..ForceTerms::NONE
    };
    let u_s = Vector3::new(0.1, 0.0, 0.02);
    let eq_3_13 = drag_force(&FRESH, &s, &(at.velocity - u_s));
    let force = |c: &Closures| fluid_force(drag_only, &FRESH, &Vector3::zeros(), &s, &u_s, &at, c);
    assert_eq!(force(&Closures::SEED).on_grain, eq_3_13);
    let stronger = Closures {
        drag_multiplier: 1.5,
        ..Closures::SEED
    };
    assert_eq!(force(&stronger).on_grain, eq_3_13 * 1.5);
    let hindered = Closures {
        hindered_drag: HinderedDrag::DiFelice,
        ..Closures::SEED
    };
    let factor = di_felice(
        0.5,
        (at.velocity - u_s).norm(),
        s.diameter,
        FRESH.kinematic_viscosity,
    );
    assert!(
        (force(&hindered).on_grain - eq_3_13 * factor).norm() < 1e-15 * eq_3_13.norm() * factor
    );
    // Zuber's c_m at N = 0.5 on the implicit added mass: c_m ρ V.
    let f = fluid_force(
        ForceTerms::ALL,
        &FRESH,
        &Vector3::zeros(),
        &s,
        &u_s,
        &at,
        &zuber,
    );
    assert!((f.added_mass - 2.0 * FRESH.density * s.volume).abs() < 1e-15 * f.added_mass);
}

/// Drag per slab (§2.2.2) on a grain at rest straddling two slabs of 0.2 and 0.6 m/s with
/// volumes 1 : 3: the weighted sum ¼ drag(0.2) + ¾ drag(0.6) of eq 3.13, which exceeds the
/// drag at the mean 0.5 m/s (|w| w is convex) and equals it when both slabs move alike;
/// fluid_force leaves the drag out under drag_per_slab.
#[test]
fn drag_per_slab_is_the_volume_weighted_sum_of_slab_drags() {
    let s = sphere(1.1e-3);
    let per_slab = Closures {
        drag_per_slab: true,
        ..Closures::SEED
    };
    let (ux, uy) = ([0.0, 0.2, 0.6], [0.0; 3]);
    let weights = [(1, 1.0e-10), (2, 3.0e-10)];
    let rest = Vector3::zeros();
    let drag = per_slab_drag(
        &FRESH,
        &s,
        &per_slab,
        0.0,
        &weights,
        [&ux, &uy],
        &rest,
        None,
    );
    let x = |u: f64| drag_force(&FRESH, &s, &Vector3::new(u, 0.0, 0.0)).x;
    let expected = 0.25 * x(0.2) + 0.75 * x(0.6);
    assert!(
        (drag.x - expected).abs() < 1e-14 * expected,
        "{} vs {expected}",
        drag.x
    );
    assert!(
        drag.x > x(0.5) * 1.001,
        "convexity: {} vs {}",
        drag.x,
        x(0.5)
    );
    let same = per_slab_drag(
        &FRESH,
        &s,
        &per_slab,
        0.0,
        &weights,
        [&[0.0, 0.5, 0.5], &uy],
        &rest,
        None,
    );
    assert!((same.x - x(0.5)).abs() < 1e-15 * x(0.5));
    let drag_only = ForceTerms {
        drag: true,
        ..ForceTerms::NONE
    };
    let at = still(Vector3::new(0.5, 0.0, 0.0), Vector3::zeros());
    let f = fluid_force(
        drag_only,
        &FRESH,
        &Vector3::zeros(),
        &s,
        &rest,
        &at,
        &per_slab,
    );
    assert_eq!(f.on_grain, Vector3::zeros());
}
