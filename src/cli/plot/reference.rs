//! The reference drawn beside a campaign's points (spec/plots.md): a law of the formula
//! registry sampled over the x range (`--reference "ribberink --theta {x}"
//! --reference-field mass_flux`), stated points from a CSV with columns x,y, or a stated
//! value as a horizontal or vertical line; each with its source as legend entry.

use super::super::formula;
use super::super::CliError;
use super::xy::{sample, Reference};
use super::{data, Args};
use std::ops::Range;

/// Samples of a formula curve across the x range.
const SAMPLES: usize = 101;

/// Refuses incomplete or conflicting reference options, in one line.
pub fn check(args: &Args) -> Result<(), CliError> {
    let given: Vec<&str> = [
        ("--reference", args.reference.is_some()),
        ("--reference-csv", args.reference_csv.is_some()),
        ("--reference-hline", args.reference_hline.is_some()),
        ("--reference-vline", args.reference_vline.is_some()),
    ]
    .into_iter()
    .filter_map(|(name, set)| set.then_some(name))
    .collect();
    if given.len() > 1 {
        return Err(CliError(format!(
            "{} draw one reference each: give only one of them",
            given.join(" and ")
        )));
    }
    if args.reference.is_some() != args.reference_field.is_some() {
        return Err(CliError(
            "--reference FORMULA needs --reference-field FIELD (the formula output to draw), and only it".into(),
        ));
    }
    let named_by_user = args.reference_csv.is_some()
        || args.reference_hline.is_some()
        || args.reference_vline.is_some();
    if named_by_user && args.reference_label.is_none() {
        return Err(CliError(format!(
            "{} needs --reference-label TEXT naming its source (e.g. \"seed Fig. 2.3\")",
            given[0]
        )));
    }
    if given.is_empty() && args.reference_label.is_some() {
        return Err(CliError(
            "--reference-label labels a reference: give --reference, --reference-csv, --reference-hline or --reference-vline".into(),
        ));
    }
    Ok(())
}

/// The reference the options ask for, a formula curve sampled over `x_range`.
pub fn build(args: &Args, x_range: Range<f64>) -> Result<Option<Reference>, CliError> {
    let label = args.reference_label.clone();
    if let (Some(template), Some(field)) = (&args.reference, &args.reference_field) {
        let words: Vec<&str> = template.split_whitespace().collect();
        let Some((name, params)) = words.split_first() else {
            return Err(CliError(
                "--reference \"\": name a formula, e.g. \"ribberink --theta {x}\"".into(),
            ));
        };
        if !params.iter().any(|p| p.contains("{x}")) {
            return Err(CliError(format!(
                "--reference \"{template}\": put {{x}} where the plotted x goes, e.g. \"{name} --theta {{x}}\""
            )));
        }
        let mut source = "";
        let mut failure = None;
        let points = sample(x_range, SAMPLES, |x| {
            let typed: Vec<String> = params
                .iter()
                .map(|p| p.replace("{x}", &format!("{x}")))
                .collect();
            match formula::evaluate(name, &typed) {
                Ok((out, s)) => {
                    source = s;
                    match out[field.as_str()].as_f64() {
                        Some(y) => y,
                        None => {
                            let fields: Vec<String> = out
                                .as_object()
                                .map(|m| m.keys().cloned().collect())
                                .unwrap_or_default();
                            failure.get_or_insert(format!(
                                "--reference-field {field}: formula `{name}` gives no number {field}; it gives {}",
                                fields.join(", ")
                            ));
                            f64::NAN
                        }
                    }
                }
                Err(e) => {
                    failure.get_or_insert(format!("--reference \"{template}\" at x = {x}: {e}"));
                    f64::NAN
                }
            }
        });
        if let Some(f) = failure {
            return Err(CliError(f));
        }
        return Ok(Some(Reference::Curve {
            label: label.unwrap_or_else(|| source.to_string()),
            points,
        }));
    }
    let label = label.unwrap_or_default();
    if let Some(path) = &args.reference_csv {
        let c = data::read_columns(path, &["x", "y"])?;
        let points = c[0]
            .iter()
            .zip(&c[1])
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .map(|(&x, &y)| (x, y))
            .collect();
        return Ok(Some(Reference::Points { label, points }));
    }
    if let Some(y) = args.reference_hline {
        return Ok(Some(Reference::Horizontal { label, y }));
    }
    if let Some(x) = args.reference_vline {
        return Ok(Some(Reference::Vertical { label, x }));
    }
    Ok(None)
}
