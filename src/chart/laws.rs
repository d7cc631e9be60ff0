//! A law of the catalogue (`theory::catalogue`) drawn as a reference curve: one output
//! field sampled across the plotted x range, one parameter taking each x (spec/plots.md,
//! "References"). `surfdem plot --reference` and figure.toml's `law` lines both use it.

use super::xy::{sample, Xy};
use crate::theory::catalogue::{Arg, Formula};
use std::collections::BTreeMap;
use std::ops::Range;

/// Samples of a law curve across the x range.
pub const SAMPLES: usize = 101;

/// The line of each law of a figure in turn: solid, then dashed, then dotted (dash and gap
/// in px), so that the laws stay apart in a black-and-white print.
pub const LAW_DASHES: [Option<(u32, u32)>; 3] = [None, Some((10, 6)), Some((2, 4))];

/// Why a law could not be drawn.
#[derive(Debug)]
pub enum CurveError {
    /// The law's output has no number `field`; these are the fields it has.
    NoField(Vec<String>),
    /// The law refused its parameters at x.
    At { x: f64, message: String },
}

/// `field` of `f`'s output with the parameters `given` and `x_name` set to each of
/// [`SAMPLES`] values across `range`.
pub fn curve(
    f: &Formula,
    mut given: BTreeMap<String, Arg>,
    x_name: &str,
    field: &str,
    range: Range<f64>,
) -> Result<Vec<Xy>, CurveError> {
    let mut failure = None;
    let points = sample(range, SAMPLES, |x| {
        given.insert(x_name.to_string(), Arg::Number(x));
        match f.values(&given).and_then(|v| f.evaluate(&v)) {
            Ok(out) => out[field].as_f64().unwrap_or_else(|| {
                let fields = out
                    .as_object()
                    .map(|m| m.keys().cloned().collect())
                    .unwrap_or_default();
                failure.get_or_insert(CurveError::NoField(fields));
                f64::NAN
            }),
            Err(e) => {
                failure.get_or_insert(CurveError::At {
                    x,
                    message: e.to_string(),
                });
                f64::NAN
            }
        }
    });
    failure.map_or(Ok(points), Err)
}
