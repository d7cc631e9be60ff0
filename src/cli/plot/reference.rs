//! The references drawn beside a campaign's points (spec/plots.md): laws of the catalogue
//! (`theory::catalogue`) sampled over the x range (`--reference "ribberink --theta {x}"
//! --reference-field mass_flux`, up to three), stated points from a CSV with columns x,y,
//! or a stated value as a horizontal or vertical line; each with its source as legend entry.

use super::super::formula;
use super::super::CliError;
use super::Args;
use crate::chart::data;
use crate::chart::laws::{self, CurveError, LAW_DASHES};
use crate::chart::xy::{Reference, Xy};
use crate::theory::catalogue::{self, Arg};
use std::ops::Range;

/// Refuses incomplete or conflicting reference options, in one line.
pub fn check(args: &Args) -> Result<(), CliError> {
    let given: Vec<&str> = [
        ("--reference", !args.reference.is_empty()),
        ("--reference-csv", args.reference_csv.is_some()),
        ("--reference-hline", args.reference_hline.is_some()),
        ("--reference-vline", args.reference_vline.is_some()),
    ]
    .into_iter()
    .filter_map(|(name, set)| set.then_some(name))
    .collect();
    if given.len() > 1 {
        return Err(CliError(format!(
            "{} are different kinds of reference: give one kind (only --reference may repeat)",
            given.join(" and ")
        )));
    }
    let (laws, labels) = (args.reference.len(), args.reference_label.len());
    if laws > LAW_DASHES.len() {
        return Err(CliError(format!(
            "{laws} --reference: at most {} laws a figure, one line style each",
            LAW_DASHES.len()
        )));
    }
    if laws != args.reference_field.len() {
        return Err(CliError(format!(
            "each --reference FORMULA needs its --reference-field FIELD (the formula output to draw): {laws} --reference, {} --reference-field",
            args.reference_field.len()
        )));
    }
    if laws > 0 && labels != 0 && labels != laws {
        return Err(CliError(format!(
            "{labels} --reference-label for {laws} --reference: give one per law, in the same order, or none"
        )));
    }
    if laws == 0 && !given.is_empty() && labels != 1 {
        return Err(CliError(format!(
            "{} needs one --reference-label TEXT naming its source (e.g. \"seed Fig. 2.3\")",
            given[0]
        )));
    }
    if given.is_empty() && labels > 0 {
        return Err(CliError(
            "--reference-label labels a reference: give --reference, --reference-csv, --reference-hline or --reference-vline".into(),
        ));
    }
    Ok(())
}

/// The references the options ask for, formula curves sampled over `x_range`.
pub fn build(args: &Args, x_range: Range<f64>) -> Result<Vec<Reference>, CliError> {
    let mut laws = Vec::new();
    for (k, (template, field)) in args.reference.iter().zip(&args.reference_field).enumerate() {
        let (source, points) = law(template, field, x_range.clone())?;
        laws.push(Reference::Curve {
            label: args
                .reference_label
                .get(k)
                .cloned()
                .unwrap_or_else(|| source.to_string()),
            points,
            dash: LAW_DASHES[k],
        });
    }
    if !laws.is_empty() {
        return Ok(laws);
    }
    let label = args.reference_label.first().cloned().unwrap_or_default();
    if let Some(path) = &args.reference_csv {
        let c = data::read_columns(path, &["x", "y"])?;
        let points = c[0]
            .iter()
            .zip(&c[1])
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .map(|(&x, &y)| (x, y))
            .collect();
        return Ok(vec![Reference::Points { label, points }]);
    }
    if let Some(y) = args.reference_hline {
        return Ok(vec![Reference::Horizontal { label, y }]);
    }
    if let Some(x) = args.reference_vline {
        return Ok(vec![Reference::Vertical { label, x }]);
    }
    Ok(Vec::new())
}

/// One --reference law: its source and FIELD of its output at each sample of `x_range`.
/// The template is read once; the parameter written `{x}` takes each sample as a number.
fn law(
    template: &str,
    field: &str,
    x_range: Range<f64>,
) -> Result<(&'static str, Vec<Xy>), CliError> {
    let words: Vec<&str> = template.split_whitespace().collect();
    let Some((name, params)) = words.split_first() else {
        return Err(CliError(
            "--reference \"\": name a formula, e.g. \"ribberink --theta {x}\"".into(),
        ));
    };
    let f = catalogue::find(name)?;
    let raw: Vec<String> = params.iter().map(|p| p.to_string()).collect();
    let given = formula::given(&f, &raw)?;
    let free: Vec<String> = given
        .iter()
        .filter(|(_, a)| matches!(a, Arg::Text(t) if t.contains("{x}")))
        .map(|(k, _)| k.clone())
        .collect();
    let [x_name] = free.as_slice() else {
        return Err(CliError(format!(
            "--reference \"{template}\": put {{x}} as the value of one parameter, where the plotted x goes, e.g. \"{name} --theta {{x}}\""
        )));
    };
    if given[x_name] != Arg::Text("{x}".into()) {
        return Err(CliError(format!(
            "--reference \"{template}\": --{x_name} must be {{x}} itself (the plotted x), not an expression of it"
        )));
    }
    let points = laws::curve(&f, given, x_name, field, x_range).map_err(|e| {
        CliError(match e {
            CurveError::NoField(fields) => format!(
                "--reference-field {field}: formula `{name}` gives no number {field}; it gives {}",
                fields.join(", ")
            ),
            CurveError::At { x, message } => {
                format!("--reference \"{template}\" at x = {x}: {message}")
            }
        })
    })?;
    Ok((f.source, points))
}
