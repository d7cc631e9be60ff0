//! figure.toml's `[[plot]]`s (spec/figures.md, "Plots"): each the chart of
//! [`super::campaign`] from the figure's committed run folders, with its lines, as
//! NAME.svg and NAME.png. `surfdem figure DIR` draws them beside figure.toml.

use super::campaign::{self, Legend, Points};
use super::laws::{self, CurveError, LAW_DASHES};
use super::series::{self, Selection};
use super::xy::{self, Reference};
use super::{output, ChartError};
use crate::campaign::summarise::Point;
use crate::figure::spec::{Given, PlotLine, PlotSpec, SeriesPlotSpec, SnapshotPlotSpec};
use crate::figure::sweep::stand_in;
use crate::figure::{self as fig, FigureError};
use crate::theory::catalogue::{self, Arg};
use std::collections::BTreeMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The size of a plot, px (as `surfdem plot DIR --x --y`).
const SIZE: (u32, u32) = (900, 640);

impl From<FigureError> for ChartError {
    fn from(e: FigureError) -> ChartError {
        ChartError(e.to_string())
    }
}

/// Draws every plot of the figure in `dir` into `out` (`dir` itself to write them beside
/// figure.toml), and returns the files written.
pub fn draw_all(dir: &Path, out: &Path) -> Result<Vec<PathBuf>, ChartError> {
    let figure = fig::load(dir)?;
    let mut written = Vec::new();
    for plot in &figure.plot {
        written.extend(draw(dir, plot, out)?);
    }
    for plot in &figure.series_plot {
        written.extend(draw_series(dir, plot, out)?);
    }
    for plot in &figure.snapshot_plot {
        written.extend(draw_snapshot(dir, plot, out)?);
    }
    Ok(written)
}

/// A snapshot plot of the figure in `dir`, into `out`: the frame nearest its time and the
/// run's profiles, as `surfdem plot RUN --snapshot --time T` draws them; nothing while its
/// run folder has no frames (they are not committed: `surfdem figure DIR --run-snapshots`).
pub fn draw_snapshot(
    dir: &Path,
    plot: &SnapshotPlotSpec,
    out: &Path,
) -> Result<Vec<PathBuf>, ChartError> {
    let run = dir.join(&plot.run);
    if !run.join("grains.pvd").is_file() {
        return Ok(Vec::new());
    }
    std::fs::create_dir_all(out).map_err(|e| ChartError(format!("{}: {e}", out.display())))?;
    let name = super::data::folder_name(&run);
    let mut written = super::snapshot::figure(&run, &name, Some(plot.time_s), out)?;
    written.extend(super::profiles::figure(&run, &name, None, out)?);
    Ok(written)
}

/// One time-series plot of the figure in `dir`, into `out`; nothing while its folder has
/// no finished run reaching the period.
pub fn draw_series(
    dir: &Path,
    plot: &SeriesPlotSpec,
    out: &Path,
) -> Result<Vec<PathBuf>, ChartError> {
    let source = format!("{} ({})", dir.join(fig::FIGURE_FILE).display(), plot.file);
    let folder = dir.join(&plot.runs);
    if !folder.join("campaign.json").is_file() {
        return Ok(Vec::new());
    }
    let listing = crate::campaign::saved(&folder).map_err(|e| ChartError(e.to_string()))?;
    let not_swept = |key: &str| {
        ChartError(format!(
            "{source}: {key} is not a swept key of {}; it sweeps {}",
            plot.runs,
            listing.axes.join(", ")
        ))
    };
    let line_axis = series::axis(&listing, &plot.key).ok_or_else(|| not_swept(&plot.key))?;
    let mut selects = Vec::new();
    for s in &plot.select {
        let (k, v) = s
            .split_once('=')
            .ok_or_else(|| ChartError(format!("{source}: select {s:?}: write it as KEY=VALUE")))?;
        selects.push((
            series::axis(&listing, k).ok_or_else(|| not_swept(k))?,
            v.to_string(),
        ));
    }
    let Some(seed) = plot
        .seed
        .or_else(|| listing.runs.iter().map(|r| r.seed).min())
    else {
        return Ok(Vec::new());
    };
    let sel = Selection {
        line_axis,
        selects: &selects,
        seed,
        period: plot.period,
    };
    let panels = series::panels(&folder, &listing, &plot.key, &sel)?;
    if panels[0].series.is_empty() {
        return Ok(Vec::new());
    }
    series::save(&svg_path(out, &plot.file)?, &plot.title, &panels)
}

/// `out/FILE.svg`, its folder made (a plot may sit in a subfolder, e.g. kappa-1/).
fn svg_path(out: &Path, file: &str) -> Result<PathBuf, ChartError> {
    let svg = out.join(format!("{file}.svg"));
    if let Some(parent) = svg.parent() {
        std::fs::create_dir_all(parent)
            .map_err(|e| ChartError(format!("{}: {e}", parent.display())))?;
    }
    Ok(svg)
}

/// One plot of the figure in `dir`, into `out`.
pub fn draw(dir: &Path, plot: &PlotSpec, out: &Path) -> Result<Vec<PathBuf>, ChartError> {
    let f = &plot.from;
    let source = format!("{} ({})", dir.join(fig::FIGURE_FILE).display(), plot.file);
    let (groups, legend) = if plot.series.is_empty() {
        let groups = fig::summarise(dir, &f.runs, &f.x, &plot.y, f.group.as_deref(), f.period)?;
        (groups, Legend::Key(f.group.as_deref()))
    } else {
        (series_groups(dir, plot, &source)?, Legend::Named)
    };
    // No finished run yet: no plot, as a table leaves out what has no runs.
    if groups.iter().all(|(_, points)| points.is_empty()) {
        return Ok(Vec::new());
    }
    let divisor = match &plot.normalise_at {
        Some(at) => Some(mean_at(&groups, at.group.as_deref(), at.x).ok_or_else(|| {
            ChartError(format!(
                "{source}: normalise_at: no finished run at group {:?}, x = {}",
                at.group, at.x
            ))
        })?),
        None => None,
    };
    let points = Points {
        groups: &groups,
        x: &f.x,
        source: &source,
        legend,
        divisor,
    };
    let (mut chart, span) = campaign::chart(&points, plot.x_label.clone(), plot.y_label.clone())?;
    chart.title = Some(plot.title.clone());
    chart.y_from_zero = plot.y_from_zero;
    let laws = plot
        .lines
        .iter()
        .filter(|l| matches!(l, PlotLine::Law { .. }))
        .count();
    if laws > LAW_DASHES.len() {
        return Err(ChartError(format!(
            "{source}: {laws} law lines: at most {}, one line style each",
            LAW_DASHES.len()
        )));
    }
    let mut law = 0;
    for line in &plot.lines {
        let drawn = match line {
            PlotLine::Law { .. } => {
                law += 1;
                law_line(line, span.clone(), LAW_DASHES[law - 1])
            }
            _ => reference(line, &groups),
        };
        if let Some(r) = drawn.map_err(|e| ChartError(format!("{source}: {e}")))? {
            chart.references.push(r);
        }
    }
    output::save(&svg_path(out, &plot.file)?, SIZE, |root| {
        xy::draw(root, &chart)
    })
}

/// The points of each of `plot`'s series, named by its label: its folders pooled, and with
/// a `select` only the runs whose swept key has that value. A series plot takes its folders
/// from the series alone, so `from.runs` and `from.group` must be empty.
fn series_groups(
    dir: &Path,
    plot: &PlotSpec,
    source: &str,
) -> Result<Vec<(String, Vec<Point>)>, ChartError> {
    let f = &plot.from;
    if !f.runs.is_empty() || f.group.is_some() {
        return Err(ChartError(format!(
            "{source}: a plot with `series` takes its folders from them: from.runs must be [] and from.group unset"
        )));
    }
    plot.series
        .iter()
        .map(|s| {
            let key = s.select.as_ref().map(|sel| sel.key.as_str());
            let groups = fig::summarise(dir, &s.runs.0, &f.x, &plot.y, key, f.period)?;
            let points = groups
                .into_iter()
                .filter(|(g, _)| s.select.as_ref().is_none_or(|sel| *g == sel.value))
                .flat_map(|(_, points)| points)
                .collect();
            Ok((s.label.clone(), points))
        })
        .collect()
}

/// The mean over seeds at x in `group` (the first group when none is named).
fn mean_at(groups: &[(String, Vec<Point>)], group: Option<&str>, x: f64) -> Option<f64> {
    let (_, points) = match group {
        Some(g) => groups.iter().find(|(name, _)| name == g)?,
        None => groups.first()?,
    };
    let p = points.iter().find(|p| p.x.parse::<f64>().ok() == Some(x))?;
    Some(p.mean)
}

/// The line as drawn; `None` for the mean at a point that has no finished run yet; an
/// error for a stand-in outside its laws' ranges.
fn reference(
    line: &PlotLine,
    groups: &[(String, Vec<Point>)],
) -> Result<Option<Reference>, String> {
    Ok(match line.clone() {
        PlotLine::MeanAt { x, label } => {
            mean_at(groups, None, x).map(|y| Reference::Horizontal { label, y })
        }
        PlotLine::Horizontal { y, label } => Some(Reference::Horizontal { label, y }),
        PlotLine::Vertical { x, label } => Some(Reference::Vertical { label, x }),
        PlotLine::Law { .. } => None,
        PlotLine::StandIn {
            reference,
            x,
            label,
        } => {
            let points = x
                .iter()
                .map(|&x| {
                    Ok((
                        x,
                        stand_in(&reference, x)
                            .map_err(|e| format!("stand_in at x = {x}: {e}"))?
                            .value,
                    ))
                })
                .collect::<Result<_, String>>()?;
            Some(Reference::Points { label, points })
        }
    })
}

/// A `law` line: the catalogue law sampled across `span` ([`laws::curve`]), drawn with
/// `dash`; an error names the formula and the field or parameter at fault.
fn law_line(
    line: &PlotLine,
    span: Range<f64>,
    dash: Option<(u32, u32)>,
) -> Result<Option<Reference>, String> {
    let PlotLine::Law {
        formula,
        x,
        given,
        field,
        label,
    } = line
    else {
        return Ok(None);
    };
    let f = catalogue::find(formula).map_err(|e| e.to_string())?;
    if !f.params.iter().any(|p| p.name == x) {
        let names: Vec<&str> = f.params.iter().map(|p| p.name).collect();
        return Err(format!(
            "law {formula}: x = {x:?} is not one of its parameters ({})",
            names.join(", ")
        ));
    }
    let given: BTreeMap<String, Arg> = given
        .iter()
        .map(|(k, v)| {
            let arg = match v {
                Given::Number(n) => Arg::Number(*n),
                Given::Word(w) => Arg::Text(w.clone()),
            };
            (k.clone(), arg)
        })
        .collect();
    let points = laws::curve(&f, given, x, field, span).map_err(|e| match e {
        CurveError::NoField(fields) => format!(
            "law {formula}: no number {field} in its output; it gives {}",
            fields.join(", ")
        ),
        CurveError::At { x, message } => format!("law {formula} at x = {x}: {message}"),
    })?;
    Ok(Some(Reference::Curve {
        label: label.clone(),
        points,
        dash,
    }))
}
