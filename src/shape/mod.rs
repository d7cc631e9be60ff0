//! Particle shapes and their analytic mass properties (seed ch. 5).

pub mod composite;
pub mod sphere;

/// Invalid shape parameter supplied by the user. The message names the
/// parameter (as spelled in the API and on the command line) and its allowed range.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ShapeError {
    /// `name` was `value`, outside the range described by `allowed`.
    #[error("{name} = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        allowed: &'static str,
    },
}

/// Checks that a length is finite and strictly positive.
pub(crate) fn positive_length(name: &'static str, value: f64) -> Result<f64, ShapeError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ShapeError::OutOfRange {
            name,
            value,
            allowed: "finite and > 0 (m)",
        })
    }
}
