//! A campaign's COLUMN against a swept KEY (spec/plots.md, spec/campaign.md): the chart of
//! `chart::campaign` (every run, the means over seeds with their 95 % intervals, a colour
//! per value of `--group`) and an optional reference (spec/plots.md, "References");
//! `--normalise-by` divides the simulated values (seed Fig. 2.3 divides by the φ = 0
//! flat-bed flux).

use super::super::CliError;
use super::{reference, Args};
use crate::campaign::summarise;
use crate::chart::campaign::{self, Legend, Points};
use crate::chart::{output, style, xy};
use std::path::PathBuf;

/// File-name-safe text.
pub(super) fn safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Draws `DIR/COLUMN-vs-KEY[-by-GROUP][-period-N].svg` and its PNG (from DIR's runs and
/// those of the `--pool` folders).
pub fn figure(args: &Args, x: &str, y: &str) -> Result<Vec<PathBuf>, CliError> {
    let divisor = match args.normalise_by {
        Some(d) if !d.is_finite() || d == 0.0 => {
            return Err(CliError::flag_out_of_range(
                "normalise-by",
                d,
                "a finite, non-zero number",
            ))
        }
        d => d,
    };
    let dir = &args.dir;
    let results = dir.join("results.csv");
    let dirs: Vec<&std::path::Path> = std::iter::once(dir)
        .chain(&args.pool)
        .map(|d| d.as_path())
        .collect();
    let groups = summarise::grouped(&summarise::Query {
        dirs: &dirs,
        x,
        y,
        group: args.group.as_deref(),
        period: args.period,
    })
    .map_err(|e| CliError(e.to_string()))?;
    let source = results.display().to_string();
    let points = Points {
        groups: &groups,
        x,
        source: &source,
        legend: Legend::Key(args.group.as_deref()),
        divisor,
    };
    let x_label = args
        .x_label
        .clone()
        .unwrap_or_else(|| style::label_from_key(x));
    let y_label = args.y_label.clone().unwrap_or_else(|| match divisor {
        // A ratio: the column's name over the divisor, no unit.
        Some(d) => format!("{} / {d}", style::key_parts(y).0),
        None => style::label_from_key(y),
    });
    let (mut chart, span) = campaign::chart(&points, x_label, y_label)?;
    chart.y_from_zero = args.y_from_zero;
    chart.references.extend(reference::build(args, span)?);
    let by = args
        .group
        .as_ref()
        .map(|g| format!(", by {}", style::key_parts(g).0))
        .unwrap_or_default();
    let period = args
        .period
        .map(|p| format!(", period {p}"))
        .unwrap_or_default();
    chart.title = Some(args.title.clone().unwrap_or_else(|| {
        format!(
            "{} against {}{by}{period}",
            style::key_parts(y).0,
            style::key_parts(x).0
        )
    }));
    let mut name = format!("{y}-vs-{x}");
    if let Some(g) = &args.group {
        name += &format!("-by-{g}");
    }
    if let Some(p) = args.period {
        name += &format!("-period-{p}");
    }
    let svg = dir.join(format!("{}.svg", safe(&name)));
    Ok(output::save(&svg, (900, 640), |root| {
        xy::draw(root, &chart)
    })?)
}
