//! Range checks on user input shared by the theory modules: each failure names
//! the parameter, the rejected value and the allowed range.

use std::fmt;

/// A user input outside its allowed range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{param} = {value} is out of range: allowed {allowed}")]
pub struct OutOfRange {
    /// Name of the offending parameter, as the function documents it.
    pub param: &'static str,
    /// The rejected value.
    pub value: f64,
    /// The allowed range, in words.
    pub allowed: String,
}

impl OutOfRange {
    /// An error for `param = value`, allowed range described by `allowed`.
    pub fn new(param: &'static str, value: f64, allowed: impl fmt::Display) -> Self {
        Self {
            param,
            value,
            allowed: allowed.to_string(),
        }
    }
}

/// `Ok(value)` if `lo < value < hi` (open interval), else an [`OutOfRange`] error.
pub fn require_open(param: &'static str, value: f64, lo: f64, hi: f64) -> Result<f64, OutOfRange> {
    if value > lo && value < hi {
        Ok(value)
    } else {
        Err(OutOfRange::new(param, value, format!("({lo}, {hi})")))
    }
}

/// `Ok(value)` if `lo ≤ value < ∞`, else an [`OutOfRange`] error.
pub fn require_at_least(param: &'static str, value: f64, lo: f64) -> Result<f64, OutOfRange> {
    if value >= lo && value.is_finite() {
        Ok(value)
    } else {
        Err(OutOfRange::new(param, value, format!("[{lo}, inf)")))
    }
}

/// `Ok(value)` if `value` is finite, else an [`OutOfRange`] error.
pub fn require_finite(param: &'static str, value: f64) -> Result<f64, OutOfRange> {
    require_open(param, value, f64::NEG_INFINITY, f64::INFINITY)
}
