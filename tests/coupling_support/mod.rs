//! The coupled momentum budget of spec/coupling.md, shared by the coupling tests.
#![allow(dead_code)] // each test file uses its own subset

use nalgebra::Vector3;
use surfdem::constants::GRAVITY;
use surfdem::coupling::coupled::CoupledWorld;
use surfdem::engine::{Config, ContactModel, DtCheck, DtPolicy, Effects, Stepper};
use surfdem::fluid::column::FluidProperties;
use surfdem::forcing::Forcing;
use surfdem::theory::waveform::Waveform;

/// A constant pressure gradient, a∞ fixed.
pub fn constant(a: [f64; 2]) -> Forcing {
    Forcing::PressureGradient { acceleration: a }
}

/// An a∞(t) that changes within the budget tests' 300 steps and has both components:
/// eq 2.1 (φ = 0.5 rad) at T = 10 ms and U_max = 1.5 mm/s along (0.6, −0.8), so
/// |a∞| ≈ ωU ≈ 1 m s⁻², the size of the grains' and slabs' other accelerations.
pub fn unsteady() -> Forcing {
    Forcing::Wave {
        waveform: Waveform::eq_2_1(0.01, 0.5, 0.0015).unwrap(),
        direction: [0.6, -0.8],
        origin: 0.003,
    }
}

/// Fresh water at 20 °C (the seed's King (1991) comparisons).
pub const FRESH: FluidProperties = FluidProperties {
    density: 998.2,
    kinematic_viscosity: 1.004e-6,
};

/// Downward gravity.
pub fn down() -> Option<Vector3<f64>> {
    Some(Vector3::new(0.0, 0.0, -GRAVITY))
}

/// Engine config without contacts or plane (grains far apart and far above z = 0),
/// velocity Verlet, rotation as given.
pub fn free_flight_config(
    dt: f64,
    gravity: Option<Vector3<f64>>,
    box_length: f64,
    rotation: bool,
) -> Config {
    Config {
        dt,
        stepper: Stepper::VelocityVerlet,
        effects: Effects {
            gravity,
            contacts: false,
            plane: false,
            rotation,
        },
        contact: ContactModel::new(1e4, 0.8, 0.5).unwrap(),
        box_lengths: [box_length; 2],
        skin: None,
        dt_check: DtCheck {
            steps_per_collision: 10.0,
            policy: DtPolicy::Refuse,
        },
    }
}

/// Advances `c` one step under the free-stream acceleration `a_inf` (the one the world
/// was built with) and asserts the per-step horizontal budget
///   ΔP = dt [ρ a∞ (Σ V_k + Lx Ly Σ (1 − N_i) h) + Lx Ly τ_b]
/// for grains of total volume `grain_volume` in fluid of density `rho`. Returns the
/// fluid volume Lx Ly Σ (1 − N_i) h and the step's worst error relative to the fluid
/// momentum scale ρ Lx Ly Σ h |u|.
pub fn step_with_budget(
    c: &mut CoupledWorld,
    a_inf: impl Fn(f64) -> [f64; 2],
    grain_volume: f64,
    rho: f64,
    step: usize,
) -> (f64, f64) {
    let (area, h, dt) = (c.bed_area(), c.column().thickness(), c.world().config().dt);
    c.update_concentration(); // the N_i the step will use: momentum read consistently
    let before = c.horizontal_momentum();
    let t = c.time();
    c.step();
    let after = c.horizontal_momentum();
    let fluid_volume: f64 = c
        .column()
        .concentration()
        .iter()
        .map(|&ni| area * (1.0 - ni) * h)
        .sum();
    let a = a_inf(t + 0.5 * dt);
    let scale: f64 = area
        * c.column()
            .velocity(0)
            .iter()
            .chain(c.column().velocity(1))
            .map(|u| rho * h * u.abs())
            .sum::<f64>();
    let mut worst: f64 = 0.0;
    for (k, &a_k) in a.iter().enumerate() {
        let expected =
            dt * (rho * a_k * (grain_volume + fluid_volume) + area * c.column().bottom_stress()[k]);
        let err = (after[k] - before[k] - expected).abs();
        worst = worst.max(err / scale);
        // Round-off of ~200 slab terms and a tridiagonal solve: a few hundred ulps of
        // the scale; tolerance 1e-12 of it. The smallest physical term a wrong exchange
        // would leave, ρ V a∞ dt for one grain (≳ 3e-11 kg m/s in these tests), is four
        // orders above: a reaction not spread with the weights that gave the grain its
        // fluid velocity, or not normalised by their sum, fails this.
        assert!(
            err < 1e-12 * scale,
            "step {step}, component {k}: ΔP = {:e}, expected {expected:e}",
            after[k] - before[k]
        );
    }
    (fluid_volume, worst)
}

/// Slab i's bounds with the bottom/top convention (volume below 0 in slab 0, above the
/// top in the top slab), for slabs of thickness `h` numbered 0..n.
pub fn slab_bounds(i: usize, h: f64, n: usize) -> (f64, f64) {
    let a = if i == 0 {
        f64::NEG_INFINITY
    } else {
        i as f64 * h
    };
    let b = if i == n - 1 {
        f64::INFINITY
    } else {
        (i + 1) as f64 * h
    };
    (a, b)
}
