//! Drag coefficient (seed eq 3.13) and terminal settling velocity of a sphere.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use proptest::prelude::*;
use std::f64::consts::PI;
use surfdem::constants::{GRAVITY, QUARTZ_DENSITY, SEAWATER_DENSITY, SEAWATER_KINEMATIC_VISCOSITY};
use surfdem::theory::settling::{
    drag_coefficient, particle_reynolds, FergusonChurchShape, Settler,
};

/// Fresh water at 20 °C (the notes' and Dietrich's conditions): ρ = 998.2 kg/m³, ν = 1.004e-6 m²/s.
const FRESH_DENSITY: f64 = 998.2;
const FRESH_NU: f64 = 1.004e-6;

fn fresh(d: f64) -> Settler {
    Settler::new(d, QUARTZ_DENSITY, FRESH_DENSITY, FRESH_NU, GRAVITY).unwrap()
}

/// Seawater, the engine's default fluid.
fn seawater(d: f64) -> Settler {
    let nu = SEAWATER_KINEMATIC_VISCOSITY;
    Settler::new(d, QUARTZ_DENSITY, SEAWATER_DENSITY, nu, GRAVITY).unwrap()
}

/// Drag minus submerged weight over the weight, from the test's own transcription of eq 3.13:
/// (½ ρ C_d A w² − (ρs − ρ) g V) / ((ρs − ρ) g V).
fn force_balance_error(s: &Settler, w: f64) -> f64 {
    let re = w * s.diameter / s.kinematic_viscosity;
    let cd = 24.0 / re + 4.0 / re.sqrt() + 0.4;
    let area = PI * s.diameter * s.diameter / 4.0;
    let volume = PI * s.diameter.powi(3) / 6.0;
    let weight = (s.grain_density - s.fluid_density) * s.gravity * volume;
    (0.5 * s.fluid_density * cd * area * w * w - weight) / weight
}

#[test]
fn eq_3_13_drag_coefficient_values() {
    // 24 + 4 + 0.4 at Re = 1; 0.24 + 0.4 + 0.4 at Re = 100: exact decimal arithmetic to rounding.
    assert_abs_diff_eq!(drag_coefficient(1.0), 28.4, epsilon = 1e-14);
    assert_abs_diff_eq!(drag_coefficient(100.0), 1.04, epsilon = 1e-15);
    assert_abs_diff_eq!(particle_reynolds(-0.2, 1e-3, 1e-6), 200.0, epsilon = 1e-12);
}

#[test]
fn eq_3_13_settling_of_1_1_mm_quartz_in_fresh_water_is_0_170() {
    let s = fresh(1.1e-3);
    let t = s.terminal_velocity();
    let sea = seawater(1.1e-3).terminal_velocity();
    println!(
        "fresh: w = {:.5} m/s, Re = {:.2}, C_d = {:.4}, {} iterations; seawater: w = {:.5}, Re = {:.2}",
        t.velocity, t.reynolds, t.drag_coefficient, t.iterations, sea.velocity, sea.reynolds
    );
    println!(
        "fresh: w = {:.17} m/s, Re = {:.14}; seawater: w = {:.17} m/s",
        t.velocity, t.reynolds, sea.velocity
    );
    // Exact root of the same balance (mpmath findroot, 30 digits, same inputs): fresh w =
    // 0.17023469218513329 m/s, Re = 186.51211295183926; seawater w = 0.16439804133727981 m/s.
    // The solver stops at a force-balance residual ≤ 1e-10 relative (property test below), and the
    // balance's logarithmic slope in w is between 1 and 2, so w is within 1e-10 relative.
    assert_relative_eq!(t.velocity, 0.170_234_692_185_133_3, max_relative = 1e-10);
    assert_relative_eq!(t.reynolds, 186.512_112_951_839_26, max_relative = 1e-10);
    assert_relative_eq!(sea.velocity, 0.164_398_041_337_279_8, max_relative = 1e-10);
    // Notes (and Dietrich 1982): 0.170 m/s, Re ≈ 187; half a unit in the last printed place.
    assert_abs_diff_eq!(t.velocity, 0.170, epsilon = 5e-4);
    assert_abs_diff_eq!(t.reynolds, 187.0, epsilon = 0.5);
    // Seawater: denser, more viscous fluid → slower settling.
    assert!(sea.velocity < t.velocity);
    // Quadratic convergence from the bracket's end: a handful of steps.
    assert!(t.iterations <= 12, "{} iterations", t.iterations);
}

#[test]
fn settling_approaches_stokes_law_at_20_microns() {
    let s = fresh(20e-6);
    let w = s.terminal_velocity().velocity;
    let stokes = s.stokes_velocity();
    // Stokes' law by hand: (s − 1) g D² / (18 ν).
    let by_hand = (QUARTZ_DENSITY / FRESH_DENSITY - 1.0) * GRAVITY * 4e-10 / (18.0 * FRESH_NU);
    assert_relative_eq!(stokes, by_hand, epsilon = 0.0, max_relative = 1e-14);
    // Eq 3.13 makes w_St / w = 1 + √Re/6 + Re/60 exactly, so the relative deficit is below
    // √Re_St/6 + Re_St/60 (Re_St from the Stokes speed is an upper bound on Re).
    let re = particle_reynolds(stokes, 20e-6, FRESH_NU);
    let deficit = (stokes - w) / stokes;
    println!(
        "D = 20 um: w = {w:.6e}, Stokes {stokes:.6e}, deficit {deficit:.4e}, sqrt(Re)/6 = {:.4e}",
        re.sqrt() / 6.0
    );
    assert!(deficit > 0.0 && deficit <= re.sqrt() / 6.0 + re / 60.0);
    // And the deficit is dominated by the 4/√Re term: at least half of √Re/6.
    assert!(deficit >= 0.5 * re.sqrt() / 6.0);
}

#[test]
fn ferguson_church_2004_for_1_1_mm_in_fresh_water() {
    let s = fresh(1.1e-3);
    let sphere = s.ferguson_church(FergusonChurchShape::Sphere);
    let natural = s.ferguson_church(FergusonChurchShape::NaturalSand);
    println!("Ferguson & Church: sphere {sphere:.4} m/s, natural sand {natural:.4} m/s");
    // Exact closed form (mpmath, same inputs): 0.19924762509875762 and 0.13511926286933278 m/s;
    // a square root and a few operations: 1e-14 relative.
    assert_relative_eq!(sphere, 0.199_247_625_098_757_6, max_relative = 1e-14);
    assert_relative_eq!(natural, 0.135_119_262_869_332_8, max_relative = 1e-14);
    // Notes: 0.199 and 0.135 m/s (three decimals: ±5e-4).
    assert_abs_diff_eq!(sphere, 0.199, epsilon = 5e-4);
    assert_abs_diff_eq!(natural, 0.135, epsilon = 5e-4);
}

#[test]
fn settler_rejects_bad_input() {
    let e = Settler::new(1e-3, 900.0, 1000.0, 1e-6, 9.81).unwrap_err();
    assert_eq!(e.name, "grain_density", "{e}");
    assert_eq!(
        Settler::new(0.0, 2650.0, 1000.0, 1e-6, 9.81)
            .unwrap_err()
            .name,
        "diameter"
    );
    assert_eq!(
        Settler::new(1e-3, 2650.0, 1000.0, -1.0, 9.81)
            .unwrap_err()
            .name,
        "kinematic_viscosity"
    );
    assert_eq!(
        Settler::new(1e-3, 2650.0, f64::NAN, 1e-6, 9.81)
            .unwrap_err()
            .name,
        "fluid_density"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn terminal_velocity_satisfies_force_balance(d_mm in 0.1..5.0f64, fluid in 0.0..1.0f64) {
        // Fresh water to seawater properties, interpolated.
        let rho = FRESH_DENSITY + fluid * (SEAWATER_DENSITY - FRESH_DENSITY);
        let nu = FRESH_NU + fluid * (SEAWATER_KINEMATIC_VISCOSITY - FRESH_NU);
        let s = Settler::new(d_mm * 1e-3, QUARTZ_DENSITY, rho, nu, GRAVITY).unwrap();
        let t = s.terminal_velocity();
        // The solver stops at a 4-ulp step; 1e-10 leaves room for the test's own rounding.
        prop_assert!(force_balance_error(&s, t.velocity).abs() <= 1e-10);
        prop_assert!(t.iterations < 50);
        // Bounds used by the bracket: below Stokes and below the C_d = 0.4 (Newton) speed.
        let newton = (4.0 * (QUARTZ_DENSITY / rho - 1.0) * GRAVITY * s.diameter / (3.0 * 0.4)).sqrt();
        prop_assert!(t.velocity < s.stokes_velocity() && t.velocity < newton);
    }
}
