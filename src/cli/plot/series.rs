//! A campaign's time series side by side (as seed Fig. 4.6: one wave period of u∞ and of
//! the flux q_x over beds of several slopes): `surfdem plot DIR --series KEY [--select
//! KEY2=VALUE…] [--seed S] [--period N]` draws, for each value of the swept KEY, the runs
//! of seed S (default the campaign's first) whose other axes match every `--select`,
//! their period N (default 1, the first after the transient one) against the time since
//! the period's start, in two stacked panels (spec/plots.md).

use super::super::CliError;
use super::Args;
use crate::campaign::expand::{Campaign, RunSpec};
use crate::chart::xy::{self, Chart, Legend, Series};
use crate::chart::{data, output, style};
use std::path::{Path, PathBuf};

/// Equal as numbers when both are, else as text ("90" = "90.0").
fn same_value(a: &str, b: &str) -> bool {
    match (a.parse::<f64>(), b.parse::<f64>()) {
        (Ok(x), Ok(y)) => x == y,
        _ => a == b,
    }
}

/// The axis index of `key` in the listing, or an error naming the swept keys.
fn axis(listing: &Campaign, path: &Path, key: &str, flag: &str) -> Result<usize, CliError> {
    listing.axes.iter().position(|a| a == key).ok_or_else(|| {
        CliError(format!(
            "{}: --{flag} {key} is not a swept key; the campaign sweeps {}",
            path.display(),
            listing.axes.join(", ")
        ))
    })
}

/// Draws `DIR/series-by-KEY[-KEY2=VALUE…]-seed-S-period-N.svg` and its PNG.
pub fn figure(args: &Args, key: &str) -> Result<Vec<PathBuf>, CliError> {
    let dir = &args.dir;
    let path = dir.join("campaign.json");
    let listing = crate::campaign::saved(dir)
        .map_err(|e| CliError(format!("{e} (--series needs a campaign folder)")))?;
    let line_axis = axis(&listing, &path, key, "series")?;
    let mut selects = Vec::new();
    for s in &args.select {
        let (k, v) = s.split_once('=').ok_or_else(|| {
            CliError(format!(
                "--select {s}: write it as KEY=VALUE, e.g. forcing.eq_2_1.phi_deg=90"
            ))
        })?;
        selects.push((axis(&listing, &path, k, "select")?, v));
    }
    let seed = args
        .seed
        .or_else(|| listing.runs.iter().map(|r| r.seed).min())
        .ok_or_else(|| CliError(format!("{}: the campaign has no runs", path.display())))?;
    let period = args.period.unwrap_or(1);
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
        .filter(|r| r.seed == seed && selects.iter().all(|&(a, v)| same_value(&r.values[a], v)))
        .collect();
    let numeric = |r: &RunSpec| r.values[line_axis].parse::<f64>().unwrap_or(f64::NAN);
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
            CliError(format!(
                "{}: no forcing period_s, so no wave period to cut",
                run_dir.join("scene.toml").display()
            ))
        })?;
        let c = data::read_columns(&flux, &["t_s", "u_inf_m_s", "q_x_kg_m_s"])?;
        let t0 = period as f64 * t_wave;
        // Whole output steps inside [t0, t0 + T), with a margin of round-off.
        let rows: Vec<usize> = (0..c[0].len())
            .filter(|&i| c[0][i] >= t0 - 1e-9 && c[0][i] < t0 + t_wave - 1e-9)
            .collect();
        if rows.is_empty() {
            continue;
        }
        let label = style::value_label(key, &run.values[line_axis]);
        for (chart, col, label) in [(&mut u_chart, 1, label), (&mut q_chart, 2, String::new())] {
            chart.series.push(Series {
                label,
                colour: colour(k),
                mark: xy::Mark::Line,
                points: rows.iter().map(|&i| (c[0][i] - t0, c[col][i])).collect(),
            });
        }
    }
    if u_chart.series.is_empty() {
        return Err(CliError(format!(
            "{}: no finished run of seed {seed} reaches period {period}{}",
            dir.display(),
            if args.select.is_empty() {
                String::new()
            } else {
                format!(" with --select {}", args.select.join(" "))
            }
        )));
    }
    let mut name = format!("series-by-{key}");
    for s in &args.select {
        name += &format!("-{s}");
    }
    name += &format!("-seed-{seed}-period-{period}");
    let title = args.title.clone().unwrap_or_else(|| {
        format!(
            "u∞ and q_x over period {period}, by {} (seed {seed})",
            style::key_parts(key).0
        )
    });
    let svg = dir.join(format!("{}.svg", super::campaign::safe(&name)));
    let written = output::save(&svg, (1000, 900), |root| {
        let area = root
            .titled(&title, style::title())
            .map_err(|e| e.to_string())?;
        let panels = area.split_evenly((2, 1));
        xy::draw(&panels[0], &u_chart)?;
        xy::draw(&panels[1], &q_chart)
    })?;
    Ok(written)
}
