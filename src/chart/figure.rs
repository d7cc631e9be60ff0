//! figure.toml's `[[plot]]`s (spec/figures.md, "Plots"): each the chart of
//! [`super::campaign`] from the figure's committed run folders, with its lines, as
//! NAME.svg and NAME.png. `surfdem figure DIR` draws them beside figure.toml.

use super::campaign::{self, Points};
use super::xy::{self, Reference};
use super::{output, ChartError};
use crate::figure::spec::{PlotLine, PlotSpec};
use crate::figure::{self as fig, FigureError};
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
    Ok(written)
}

/// One plot of the figure in `dir`, into `out`.
pub fn draw(dir: &Path, plot: &PlotSpec, out: &Path) -> Result<Vec<PathBuf>, ChartError> {
    let f = &plot.from;
    let groups = fig::summarise(dir, &f.runs, &f.x, &plot.y, f.group.as_deref(), f.period)?;
    let source = format!("{} ({})", dir.join(fig::FIGURE_FILE).display(), plot.file);
    let points = Points {
        groups: &groups,
        x: &f.x,
        source: &source,
        group: f.group.as_deref(),
        divisor: None,
    };
    let (mut chart, _) = campaign::chart(&points, plot.x_label.clone(), plot.y_label.clone())?;
    chart.title = Some(plot.title.clone());
    chart.y_from_zero = plot.y_from_zero;
    for line in &plot.lines {
        chart.references.extend(reference(line, &groups));
    }
    let svg = out.join(format!("{}.svg", plot.file));
    output::save(&svg, SIZE, |root| xy::draw(root, &chart))
}

/// The line as drawn; `None` for the mean at a point that has no finished run yet.
fn reference(
    line: &PlotLine,
    groups: &[(String, Vec<crate::campaign::summarise::Point>)],
) -> Option<Reference> {
    match line.clone() {
        PlotLine::MeanAt { x, label } => {
            let (_, first) = groups.first()?;
            let p = first.iter().find(|p| p.x.parse::<f64>().ok() == Some(x))?;
            Some(Reference::Horizontal { label, y: p.mean })
        }
        PlotLine::Horizontal { y, label } => Some(Reference::Horizontal { label, y }),
        PlotLine::Vertical { x, label } => Some(Reference::Vertical { label, x }),
    }
}
