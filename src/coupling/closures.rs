//! How eq 3.12's drag and added mass may depend on a grain's surroundings (issue 34;
//! spec/coupling.md, "Closure options"). The seed's simulations use eq 3.13's C_d and
//! c_m = 0.5, both constant (§3.2.3); its chapter 2 model, the one behind the "within
//! 20 %" King comparison, let "the coefficients of drag and added mass depend on the
//! volume concentration of particles in the fluid" (§2.2.1), and §3.2.3 cites
//! fluidised-bed laws for it. Each option here is off by default and, off, changes no
//! bit of the seed's laws.

use super::grain_force::ADDED_MASS_COEFFICIENT;

/// The largest concentration the laws are evaluated at: random close packing. A slab
/// thinner than a grain can report more (its share of a packed layer), which the
/// suspension laws were never fitted to.
pub const CLOSE_PACKING: f64 = 0.64;

/// A drag correction for the grains around a grain.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HinderedDrag {
    /// The single-grain drag of eq 3.13 (the seed's).
    #[default]
    None,
    /// Di Felice (1994): the single-grain drag times ε^(−χ), ε = 1 − N,
    /// χ = 3.7 − 0.65 exp(−(1.5 − log10 Re_p)²/2), Re_p = ε |w| D / ν.
    DiFelice,
}

/// The added-mass coefficient c_m.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AddedMass {
    /// c_m = 0.5, an isolated sphere (Batchelor 1967; the seed's).
    #[default]
    Constant,
    /// Zuber (1964): c_m = 0.5 (1 + 2N)/(1 − N), a sphere among others (0.5 at N = 0).
    Zuber,
}

/// The closure options of one coupled scene.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Closures {
    /// Factor on eq 3.13's C_d (Schmeeckle 1998 finds eq 3.13 "underestimates the true
    /// drag coefficient by as much as 50 % or more", §3.2.3).
    pub drag_multiplier: f64,
    pub hindered_drag: HinderedDrag,
    pub added_mass: AddedMass,
    /// Drag summed over the slabs a grain occupies, each slab's share V_i/V of the
    /// drag at that slab's velocity (§2.2.2: "each layer exerts buoyancy, drag and
    /// added-mass forces on particles embedded within it"), instead of one drag at the
    /// volume-averaged velocity.
    pub drag_per_slab: bool,
}

impl Closures {
    /// The seed's laws: eq 3.13 at the grain's mean slab velocity, c_m = 0.5.
    pub const SEED: Closures = Closures {
        drag_multiplier: 1.0,
        hindered_drag: HinderedDrag::None,
        added_mass: AddedMass::Constant,
        drag_per_slab: false,
    };

    /// Whether a law needs the concentration around the grain.
    pub fn needs_concentration(&self) -> bool {
        self.hindered_drag != HinderedDrag::None || self.added_mass != AddedMass::Constant
    }

    /// The factor on the single-grain drag at concentration `n` for a relative speed
    /// `speed` (m/s), grain diameter `d` (m) and kinematic viscosity `nu` (m²/s): the
    /// multiplier times the hindrance (1 without one).
    pub fn drag_factor(&self, n: f64, speed: f64, d: f64, nu: f64) -> f64 {
        match self.hindered_drag {
            HinderedDrag::None => self.drag_multiplier,
            HinderedDrag::DiFelice => self.drag_multiplier * di_felice(n, speed, d, nu),
        }
    }

    /// c_m at concentration `n`.
    pub fn added_mass_coefficient(&self, n: f64) -> f64 {
        match self.added_mass {
            AddedMass::Constant => ADDED_MASS_COEFFICIENT,
            AddedMass::Zuber => {
                let n = n.clamp(0.0, CLOSE_PACKING);
                ADDED_MASS_COEFFICIENT * (1.0 + 2.0 * n) / (1.0 - n)
            }
        }
    }
}

/// Di Felice's (1994) ε^(−χ) at concentration `n` (clamped to [0, close packing]).
/// At Re_p → 0, log10 Re_p → −∞ and χ → 3.7; the factor is finite for every input.
pub fn di_felice(n: f64, speed: f64, d: f64, nu: f64) -> f64 {
    let eps = 1.0 - n.clamp(0.0, CLOSE_PACKING);
    let re = eps * speed * d / nu;
    let chi = if re > 0.0 {
        let x = 1.5 - re.log10();
        3.7 - 0.65 * (-0.5 * x * x).exp()
    } else {
        3.7
    };
    eps.powf(-chi)
}
