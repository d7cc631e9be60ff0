//! `surfdem plot DIR --series KEY [--select KEY2=VALUE…] [--seed S] [--period N]`: the
//! panels of `chart::series` (seed Fig. 4.6) for each value of the swept KEY, the runs of
//! seed S (default the campaign's first) whose other axes match every `--select`, their
//! period N (default 1, the first after the transient one) (spec/plots.md).

use super::super::CliError;
use super::Args;
use crate::campaign::expand::Campaign;
use crate::chart::series::{self, Selection};
use crate::chart::style;
use std::path::{Path, PathBuf};

/// The axis index of `key` in the listing, or an error naming the swept keys.
fn axis(listing: &Campaign, path: &Path, key: &str, flag: &str) -> Result<usize, CliError> {
    series::axis(listing, key).ok_or_else(|| {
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
        selects.push((axis(&listing, &path, k, "select")?, v.to_string()));
    }
    let seed = args
        .seed
        .or_else(|| listing.runs.iter().map(|r| r.seed).min())
        .ok_or_else(|| CliError(format!("{}: the campaign has no runs", path.display())))?;
    let period = args.period.unwrap_or(1);
    let sel = Selection {
        line_axis,
        selects: &selects,
        seed,
        period,
    };
    let panels = series::panels(dir, &listing, key, &sel)?;
    if panels[0].series.is_empty() {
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
    Ok(series::save(&svg, &title, &panels)?)
}
