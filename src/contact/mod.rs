//! Contacts: force laws, geometry, the periodic box, neighbour search and the contact list
//! with per-pair history (seed §3.2.1, eqs 3.7–3.10; §3.3.1; §5.3.1).

pub mod geometry;
pub mod list;
pub mod neighbour;
pub mod normal;
pub mod periodic;
pub mod tangential;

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
