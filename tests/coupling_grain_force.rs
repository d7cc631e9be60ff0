//! Grain–fluid forces of eq 3.12 (src/coupling/grain_force.rs).
use nalgebra::Vector3;
use std::f64::consts::PI;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY};
use surfdem::coupling::grain_force::{
    drag_force, fluid_force, FluidAtGrain, FluidGeometry, ForceTerms, ADDED_MASS_COEFFICIENT,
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
    };
    let u_s = Vector3::new(0.2, -0.05, 0.01);
    let f = fluid_force(ForceTerms::ALL, &FRESH, &g, &s, &u_s, &at);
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
