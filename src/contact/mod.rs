//! Contacts: force laws, geometry, the periodic box, neighbour search and the contact list
//! with per-pair history (seed §3.2.1, eqs 3.7–3.10; §3.3.1; §5.3.1).
//!
//! The laws (`geometry`, `normal`, `tangential`, `point`, and the minimum image of
//! `periodic`) are written once over the lane type of `lane`: the reference engine runs
//! them on `f64`, the fast engine on four contacts at a time (spec/engine.md).

pub mod geometry;
pub mod lane;
pub mod list;
pub mod neighbour;
pub mod normal;
pub mod periodic;
pub mod point;
pub mod tangential;

use normal::WaltonBraun;
use tangential::TangentialSpring;
use thiserror::Error;

/// Bad contact or box parameters.
#[derive(Debug, Error, PartialEq)]
pub enum ContactError {
    #[error("{name} = {value} out of range: must be {allowed}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        allowed: &'static str,
    },
    #[error(
        "periodic box {axis} = {length} m is smaller than two neighbour cells of {cell} m \
         (largest contact diameter + skin); enlarge the box or use smaller grains"
    )]
    BoxTooSmall {
        axis: &'static str,
        length: f64,
        cell: f64,
    },
}

/// Checks `lo < value` (or `<=` when `inclusive`) and `value <= hi`, finite.
pub(crate) fn check_range(
    name: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    inclusive_lo: bool,
    allowed: &'static str,
) -> Result<f64, ContactError> {
    let above = if inclusive_lo {
        value >= lo
    } else {
        value > lo
    };
    if value.is_finite() && above && value <= hi {
        Ok(value)
    } else {
        Err(ContactError::OutOfRange {
            name,
            value,
            allowed,
        })
    }
}

/// The contact model: a normal law and a tangential law, each a slot (the LAMMPS
/// granular idea: a second law is a second type in its slot). Today Walton–Braun
/// (eqs 3.7–3.9) and the Coulomb-capped tangential spring (eq 3.10).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactModel {
    pub normal: WaltonBraun,
    pub tangential: TangentialSpring,
}

impl ContactModel {
    /// Walton–Braun with k2 = k1/e² (eq 3.9) and kt = (2/7) k1, friction μ.
    pub fn new(k1: f64, e: f64, mu: f64) -> Result<Self, ContactError> {
        Ok(Self {
            normal: WaltonBraun::from_restitution(k1, e)?,
            tangential: TangentialSpring::default_for(k1, mu)?,
        })
    }
}
