//! Granular-flow numbers that delimit collision-dominated sheet flow (seed §3.2, eqs 3.4–3.6).
//! Checks and sources: `spec/granular-numbers.md`.

use super::input::{require_at_least, require_finite, require_open, OutOfRange, SubmergedGrain};

/// Bagnold's (1954) threshold above which grain–grain collisions dominate viscous effects.
pub const BAGNOLD_COLLISIONAL: f64 = 450.0;
/// Dingler & Inman's (1976) field threshold of the mobility number for sheet flow.
pub const DINGLER_INMAN_SHEET_FLOW: f64 = 240.0;
/// Maximum solids volume concentration N0 of eq 3.5 (seed: N0 ≈ 0.65).
pub const MAX_CONCENTRATION: f64 = 0.65;

/// Eq 3.5 (Bagnold 1954): linear concentration λ with λ⁻¹ = (N0/N)^{1/3} − 1.
/// `concentration` N ∈ (0, N0), `max_concentration` N0 ∈ (0, 1). λ → ∞ as N → N0.
pub fn linear_concentration(concentration: f64, max_concentration: f64) -> Result<f64, OutOfRange> {
    let n0 = require_open("max_concentration", max_concentration, 0.0, 1.0)?;
    let n = require_open("concentration", concentration, 0.0, n0)?;
    Ok(1.0 / ((n0 / n).cbrt() - 1.0))
}

/// Eq 3.4 (Bagnold 1954): B = ρs λ^{1/2} D² (du/dz) / μ, dimensionless.
/// OCR: the seed's "r_s" is ρs (grain density, kg m⁻³) and "m" is μ (dynamic viscosity, Pa s),
/// as in Bagnold's definition N = σ λ^{1/2} D² (dU/dy)/η. `shear_rate` du/dz in s⁻¹; its sign is
/// ignored (B measures a magnitude). D in m, λ ≥ 0.
pub fn bagnold_number(
    grain_density: f64,
    diameter: f64,
    linear_concentration: f64,
    shear_rate: f64,
    dynamic_viscosity: f64,
) -> Result<f64, OutOfRange> {
    let rho_s = require_open("grain_density", grain_density, 0.0, f64::INFINITY)?;
    let d = require_open("diameter", diameter, 0.0, f64::INFINITY)?;
    let lambda = require_at_least("linear_concentration", linear_concentration, 0.0)?;
    let mu = require_open("dynamic_viscosity", dynamic_viscosity, 0.0, f64::INFINITY)?;
    let shear = require_finite("shear_rate", shear_rate)?.abs();
    Ok(rho_s * lambda.sqrt() * d * d * shear / mu)
}

/// Eq 3.6 (Dingler & Inman 1976): Θ = ρ U² / ((ρs − ρ) g D), dimensionless mobility number.
/// `velocity` U = maximum orbital velocity, m s⁻¹, for the validated `grain`.
pub fn dingler_inman_number(velocity: f64, grain: &SubmergedGrain) -> Result<f64, OutOfRange> {
    let u = require_finite("velocity", velocity)?;
    Ok(u * u / mobility_scale(grain))
}

/// Eq 3.6 inverted: the orbital velocity U = √(Θ (ρs − ρ) g D / ρ) that gives mobility `theta`
/// (≥ 0), m s⁻¹. With Θ = 240 this is the sheet-flow velocity threshold for the grain.
pub fn dingler_inman_velocity(theta: f64, grain: &SubmergedGrain) -> Result<f64, OutOfRange> {
    Ok((require_at_least("theta", theta, 0.0)? * mobility_scale(grain)).sqrt())
}

/// (ρs − ρ) g D / ρ, m² s⁻².
fn mobility_scale(g: &SubmergedGrain) -> f64 {
    g.submerged_specific_gravity() * g.gravity * g.diameter
}

/// Which of the seed's two sheet-flow criteria (§3.2) hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SheetFlowCriteria {
    /// B ≥ 450: collision dominated (Bagnold 1954, eq 3.4).
    pub collisional: bool,
    /// Θ ≥ 240: sheet flow in the field (Dingler & Inman 1976, eq 3.6).
    pub sheet_flow: bool,
}

impl SheetFlowCriteria {
    /// Evaluate both thresholds for a Bagnold number B and a mobility number Θ.
    pub fn evaluate(bagnold: f64, mobility: f64) -> Self {
        Self {
            collisional: bagnold >= BAGNOLD_COLLISIONAL,
            sheet_flow: mobility >= DINGLER_INMAN_SHEET_FLOW,
        }
    }

    /// Both criteria hold: collision-dominated sheet flow, the regime the seed simulates.
    pub fn both(&self) -> bool {
        self.collisional && self.sheet_flow
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fresh water at 20 °C and quartz (the seed's King 1991 comparison conditions).
    const RHO: f64 = 998.2;
    const RHO_S: f64 = 2650.0;
    const G: f64 = 9.81;

    #[test]
    fn eq_3_5_linear_concentration_is_1_at_n0_over_8() {
        // (N0/N)^{1/3} = 2 → λ = 1; the division and cbrt round by ~1 ulp.
        let lambda = linear_concentration(MAX_CONCENTRATION / 8.0, MAX_CONCENTRATION).unwrap();
        assert!((lambda - 1.0).abs() <= 1e-14, "{lambda}");
    }

    #[test]
    fn eq_3_5_linear_concentration_grows_without_bound_towards_n0() {
        let near = linear_concentration(0.649_999, MAX_CONCENTRATION).unwrap();
        // 1/((1 + 1.54e-6)^{1/3} − 1) ≈ 3/1.54e-6 ≈ 1.95e6.
        assert!(near > 1e6, "{near}");
        assert_eq!(
            linear_concentration(0.65, 0.65).unwrap_err().name,
            "concentration"
        );
        assert_eq!(
            linear_concentration(0.3, 1.0).unwrap_err().name,
            "max_concentration"
        );
    }

    #[test]
    fn eq_3_4_bagnold_number_by_hand() {
        // λ = 1, D = 1.1 mm, du/dz = 100 s⁻¹, μ = 1e-3 Pa s: 2650 · 1.21e-6 · 100 / 1e-3 = 320.65.
        let b = bagnold_number(RHO_S, 1.1e-3, 1.0, -100.0, 1e-3).unwrap();
        assert!((b - 320.65).abs() <= 1e-12, "{b}");
        // √λ scaling: λ = 4 doubles B.
        let b4 = bagnold_number(RHO_S, 1.1e-3, 4.0, 100.0, 1e-3).unwrap();
        assert!((b4 - 2.0 * b).abs() <= 1e-12);
        assert_eq!(
            bagnold_number(RHO_S, 1.1e-3, 1.0, 1.0, 0.0)
                .unwrap_err()
                .name,
            "dynamic_viscosity"
        );
    }

    #[test]
    fn eq_3_6_dingler_inman_at_1_m_s_for_1_1_mm_quartz() {
        let grain = SubmergedGrain::new(1.1e-3, RHO_S, RHO, G).unwrap();
        let theta = dingler_inman_number(1.0, &grain).unwrap();
        let by_hand = RHO / ((RHO_S - RHO) * G * 1.1e-3);
        let u_240 = dingler_inman_velocity(DINGLER_INMAN_SHEET_FLOW, &grain).unwrap();
        println!("eq 3.6: Theta(U = 1 m/s, D = 1.1 mm) = {theta:.3}; Theta = 240 needs U = {u_240:.3} m/s");
        assert!((theta - by_hand).abs() <= 1e-12 * by_hand);
        // Inverse: Θ(U_240) = 240 to rounding.
        let back = dingler_inman_number(u_240, &grain).unwrap();
        assert!((back - 240.0).abs() <= 1e-11);
        // The seed's "order of 1 m/s" for coarse sand: Θ ≥ 240 needs about 2 m/s at 1.1 mm.
        assert!(theta < DINGLER_INMAN_SHEET_FLOW && (1.0..3.0).contains(&u_240));
        // A grain lighter than the fluid is refused where the grain is made.
        assert_eq!(
            SubmergedGrain::new(1e-3, 900.0, RHO, G).unwrap_err().name,
            "grain_density"
        );
    }

    #[test]
    fn sheet_flow_needs_both_criteria() {
        assert!(SheetFlowCriteria::evaluate(450.0, 240.0).both());
        let only_mobile = SheetFlowCriteria::evaluate(449.9, 300.0);
        assert!(!only_mobile.collisional && only_mobile.sheet_flow && !only_mobile.both());
        assert!(!SheetFlowCriteria::evaluate(1e4, 239.9).both());
    }
}
