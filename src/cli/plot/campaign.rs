//! A campaign's COLUMN against a swept KEY (spec/plots.md, spec/campaign.md): every
//! run's value (hollow circles) and the mean over seeds with its 95 % Student-t interval
//! (filled circles and error bars), one colour and legend entry per value of `--group`,
//! and an optional reference (spec/plots.md, "References"); `--normalise-by` divides the
//! simulated values (seed Fig. 2.3 divides by the φ = 0 flat-bed flux).

use super::super::CliError;
use super::xy::{self, Chart, Mark, Series};
use super::{output, reference, style, Args};
use crate::campaign::summarise;
use plotters::prelude::*;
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
    let mut chart = Chart::new(
        args.x_label
            .clone()
            .unwrap_or_else(|| style::label_from_key(x)),
        args.y_label.clone().unwrap_or_else(|| match divisor {
            // A ratio: the column's name over the divisor, no unit.
            Some(d) => format!("{} / {d}", style::key_parts(y).0),
            None => style::label_from_key(y),
        }),
    );
    chart.y_from_zero = args.y_from_zero;
    let scaled = |v: f64| divisor.map_or(v, |d| v / d);
    let mut all_x = Vec::new();
    for (k, (g, points)) in groups.iter().enumerate() {
        let colour = style::colour(k);
        let (mut runs, mut means, mut ci) = (Vec::new(), Vec::new(), Vec::new());
        for p in points {
            let xv = p.x.parse::<f64>().map_err(|_| {
                CliError(format!(
                    "{}: {x} = {:?} is not a number to plot against",
                    results.display(),
                    p.x
                ))
            })?;
            all_x.push(xv);
            runs.extend(p.values.iter().map(|&v| (xv, scaled(v))));
            means.push((xv, scaled(p.mean)));
            ci.push(p.ci95.map(|c| scaled(c).abs()));
        }
        let label = match &args.group {
            Some(key) => format!("{}: mean ± 95 % CI", style::value_label(key, g)),
            None => "mean ± 95 % CI over seeds".to_string(),
        };
        chart.series.push(Series {
            label: String::new(),
            colour,
            mark: Mark::Runs,
            points: runs,
        });
        chart.series.push(Series {
            label,
            colour,
            mark: Mark::Means(ci),
            points: means,
        });
    }
    if all_x.is_empty() {
        return Err(CliError(format!(
            "{}: no finished, non-transient period to plot",
            results.display()
        )));
    }
    // One legend entry for the single runs, in grey whatever their group's colour.
    chart.series.push(Series {
        label: "single runs (one per seed)".into(),
        colour: RGBColor(0x55, 0x55, 0x55),
        mark: Mark::Runs,
        points: Vec::new(),
    });
    let lo = all_x.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all_x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    chart.references.extend(reference::build(args, lo..hi)?);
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
    output::save(&svg, (900, 640), |root| xy::draw(root, &chart))
}
