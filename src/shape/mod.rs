//! Particle shapes and their analytic mass properties (seed ch. 5).

pub mod composite;
pub mod sphere;

use crate::validate::{require, OutOfRange};

/// Checks that a length is finite and strictly positive (the parameter named as in the
/// API and on the command line).
pub(crate) fn positive_length(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    require(name, value, value > 0.0, "finite and > 0 (m)")
}
