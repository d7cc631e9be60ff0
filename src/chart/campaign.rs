//! A campaign's points as a chart (spec/plots.md): every run's value (hollow circles) and
//! the mean over seeds with its 95 % Student-t interval (filled circles and error bars), one
//! colour and legend entry per group value, and one grey legend entry for the single runs.
//! `surfdem plot DIR --x KEY --y COLUMN` and figure.toml's `[[plot]]` ([`super::figure`])
//! both draw it.

use super::style;
use super::xy::{Chart, Mark, Series};
use super::ChartError;
use crate::campaign::summarise::Point;
use plotters::prelude::RGBColor;
use std::ops::Range;

/// What the chart is made of.
pub struct Points<'a> {
    /// The points by group value (`campaign::summarise::grouped`).
    pub groups: &'a [(String, Vec<Point>)],
    /// The swept key of the x axis, and the file the points came from (for errors).
    pub x: &'a str,
    pub source: &'a str,
    /// How each group's legend entry is named.
    pub legend: Legend<'a>,
    /// Every value, mean and half-width is divided by it (seed Fig. 2.3).
    pub divisor: Option<f64>,
}

/// How a chart names each group of its points in the legend.
#[derive(Clone, Copy)]
pub enum Legend<'a> {
    /// "KEY = value", the group's value of this swept key ("mean ± 95 % CI over seeds"
    /// without one).
    Key(Option<&'a str>),
    /// The group's name itself (a plot's `series`: "spheres", "composites").
    Named,
}

/// The chart of `points` with its axis labels, and the range of x its points span (over
/// which a reference law is sampled).
pub fn chart(
    points: &Points,
    x_label: String,
    y_label: String,
) -> Result<(Chart, Range<f64>), ChartError> {
    let mut chart = Chart::new(x_label, y_label);
    let scaled = |v: f64| points.divisor.map_or(v, |d| v / d);
    let mut all_x = Vec::new();
    for (k, (g, group)) in points.groups.iter().enumerate() {
        let colour = style::colour(k);
        let (mut runs, mut means, mut ci) = (Vec::new(), Vec::new(), Vec::new());
        for p in group {
            let xv = p.x.parse::<f64>().map_err(|_| {
                ChartError(format!(
                    "{}: {} = {:?} is not a number to plot against",
                    points.source, points.x, p.x
                ))
            })?;
            all_x.push(xv);
            runs.extend(p.values.iter().map(|&v| (xv, scaled(v))));
            means.push((xv, scaled(p.mean)));
            ci.push(p.ci95.map(|c| scaled(c).abs()));
        }
        let label = match points.legend {
            Legend::Key(Some(key)) => format!("{}: mean ± 95 % CI", style::value_label(key, g)),
            Legend::Key(None) => "mean ± 95 % CI over seeds".to_string(),
            Legend::Named => format!("{g}: mean ± 95 % CI"),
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
        return Err(ChartError(format!(
            "{}: no finished, non-transient period to plot",
            points.source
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
    Ok((chart, lo..hi))
}
