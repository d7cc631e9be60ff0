//! A campaign's time series side by side (as seed Fig. 4.6: one wave period of u∞ and of
//! the flux q_x over beds of several slopes): for each value of a swept key, the runs of
//! one seed whose other axes match every selection, their period N against the time since
//! the period's start, in two stacked panels (spec/plots.md). `surfdem plot DIR --series`
//! and figure.toml's `[[plot]]` with `series` draw it.

use super::xy::{self, Chart, Legend, Series};
use super::{data, output, style, ChartError};
use crate::campaign::expand::{Campaign, RunSpec};
use std::path::{Path, PathBuf};

/// Equal as numbers when both are, else as text ("90" = "90.0").
fn same_value(a: &str, b: &str) -> bool {
    match (a.parse::<f64>(), b.parse::<f64>()) {
        (Ok(x), Ok(y)) => x == y,
        _ => a == b,
    }
}

/// The axis index of `key` in the campaign's listing.
pub fn axis(listing: &Campaign, key: &str) -> Option<usize> {
    listing.axes.iter().position(|a| a == key)
}

/// What to draw: the axis whose values are the lines, the (axis, value) selections, the
/// seed and the period.
pub struct Selection<'a> {
    pub line_axis: usize,
    pub selects: &'a [(usize, String)],
    pub seed: u64,
    pub period: usize,
}

/// The u∞ and q_x panels of the finished runs `sel` picks from the campaign folder `dir`
/// (`listing` its campaign.json); both empty when no finished run reaches the period.
pub fn panels(
    dir: &Path,
    listing: &Campaign,
    key: &str,
    sel: &Selection,
) -> Result<[Chart; 2], ChartError> {
    let (mut u_chart, mut q_chart) = (
        Chart::new("t − t_period (s)", "u∞ (m s⁻¹)"),
        Chart::new("t − t_period (s)", "q_x (kg m⁻¹ s⁻¹)"),
    );
    q_chart.legend = Legend::None;
    // The runs selected, in the order of their value of KEY (numeric where it is a
    // number); a value's colour is its rank here, finished or not, so it keeps its colour
    // from seed to seed.
    let mut chosen: Vec<&RunSpec> = listing
        .runs
        .iter()
        .filter(|r| {
            r.seed == sel.seed
                && sel
                    .selects
                    .iter()
                    .all(|(a, v)| same_value(&r.values[*a], v))
        })
        .collect();
    let numeric = |r: &RunSpec| r.values[sel.line_axis].parse::<f64>().unwrap_or(f64::NAN);
    chosen.sort_by(|a, b| numeric(a).total_cmp(&numeric(b)));
    // More lines than the palette has colours: hues round the wheel, one a line.
    let lines = chosen.len();
    let colour = |k: usize| match lines > style::PALETTE.len() {
        true => style::phase_colour(k as f64 / lines as f64),
        false => style::colour(k),
    };
    for (k, run) in chosen.into_iter().enumerate() {
        let run_dir = dir.join("runs").join(&run.name);
        // A run still going (no summary yet) is left out.
        if !run_dir.join("summary.json").exists() {
            continue;
        }
        let flux = run_dir.join("flux.csv");
        let t_wave = data::wave_period(&run_dir).ok_or_else(|| {
            ChartError(format!(
                "{}: no forcing period_s, so no wave period to cut",
                run_dir.join("scene.toml").display()
            ))
        })?;
        let c = data::read_columns(&flux, &["t_s", "u_inf_m_s", "q_x_kg_m_s"])?;
        let t0 = sel.period as f64 * t_wave;
        // Whole output steps inside [t0, t0 + T), with a margin of round-off.
        let rows: Vec<usize> = (0..c[0].len())
            .filter(|&i| c[0][i] >= t0 - 1e-9 && c[0][i] < t0 + t_wave - 1e-9)
            .collect();
        if rows.is_empty() {
            continue;
        }
        let label = style::value_label(key, &run.values[sel.line_axis]);
        for (chart, col, label) in [(&mut u_chart, 1, label), (&mut q_chart, 2, String::new())] {
            chart.series.push(Series {
                label,
                colour: colour(k),
                mark: xy::Mark::Line,
                points: rows.iter().map(|&i| (c[0][i] - t0, c[col][i])).collect(),
            });
        }
    }
    Ok([u_chart, q_chart])
}

/// Writes the two panels under `title` as `svg` (1000 × 900 px) and its PNG.
pub fn save(svg: &Path, title: &str, panels: &[Chart; 2]) -> Result<Vec<PathBuf>, ChartError> {
    output::save(svg, (1000, 900), |root| {
        let area = root
            .titled(title, style::title())
            .map_err(|e| e.to_string())?;
        let halves = area.split_evenly((2, 1));
        xy::draw(&halves[0], &panels[0])?;
        xy::draw(&halves[1], &panels[1])
    })
}
