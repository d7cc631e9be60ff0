//! The one range check of the crate: every component validates its inputs with these
//! functions and reports [`OutOfRange`], which names the field, the rejected value and
//! the allowed range in one sentence (the scene's own table of ranges is
//! `scene::limits`, spec/scene.md "Ranges").

use std::borrow::Cow;
use std::fmt::Display;

/// A value outside its allowed range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{name} = {value} is out of range: allowed {allowed}")]
pub struct OutOfRange {
    /// The field, as the caller's user spells it (a scene key, a parameter name).
    pub name: Cow<'static, str>,
    /// The rejected value, as written in the message.
    pub value: String,
    /// The allowed range, in words.
    pub allowed: Cow<'static, str>,
}

impl OutOfRange {
    pub fn new(
        name: impl Into<Cow<'static, str>>,
        value: impl Display,
        allowed: impl Into<Cow<'static, str>>,
    ) -> Self {
        OutOfRange {
            name: name.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}

/// `Ok(value)` if `ok` holds and `value` is finite, else an [`OutOfRange`] error.
pub fn require(
    name: impl Into<Cow<'static, str>>,
    value: f64,
    ok: bool,
    allowed: impl Into<Cow<'static, str>>,
) -> Result<f64, OutOfRange> {
    if ok && value.is_finite() {
        Ok(value)
    } else {
        Err(OutOfRange::new(name, value, allowed))
    }
}

/// `Ok(value)` if `value` is finite and > 0.
pub fn require_positive(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    require(name, value, value > 0.0, "finite and > 0")
}

/// `Ok(value)` if `lo < value < hi` (open interval).
pub fn require_open(name: &'static str, value: f64, lo: f64, hi: f64) -> Result<f64, OutOfRange> {
    if value > lo && value < hi {
        Ok(value)
    } else {
        Err(OutOfRange::new(name, value, format!("({lo}, {hi})")))
    }
}

/// `Ok(value)` if `lo ≤ value < ∞`.
pub fn require_at_least(name: &'static str, value: f64, lo: f64) -> Result<f64, OutOfRange> {
    if value >= lo && value.is_finite() {
        Ok(value)
    } else {
        Err(OutOfRange::new(name, value, format!("[{lo}, inf)")))
    }
}

/// `Ok(value)` if `value` is finite (the message gives the range (-inf, inf)).
pub fn require_finite(name: &'static str, value: f64) -> Result<f64, OutOfRange> {
    require_open(name, value, f64::NEG_INFINITY, f64::INFINITY)
}
