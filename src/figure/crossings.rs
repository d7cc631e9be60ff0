//! A slope-crossings table: per group (e.g. waveform φ), where the least-squares line of `y`
//! against tan β crosses zero, a local equilibrium slope (seed Fig. 2.3), with its 95 %
//! interval by the delta method (`observe::fit::zero_crossing`); the same over the runs
//! within a range of slopes (where the seed calls the response close to linear); and each
//! crossing interpolated between neighbouring slopes whose means change sign, which
//! assumes no line beyond them (`campaign::summarise::group_crossing`, the fit `surfdem
//! campaign --summarise --fit zero-crossing` writes).
//!
//! Degrees are written as jq wrote them before this module: the crossing to 2 decimals,
//! the interval's ends to 1, trailing zeros dropped (`io::table_text::rounded`).

use super::spec::{CrossingCell, CrossingsSpec};
use super::FigureError;
use crate::campaign::summarise::{crossing_interval, group_crossing, is_angle, within, Point};
use crate::io::table_text::{markdown_table, rounded, MISSING};
use std::path::Path;

/// The table as Markdown from the campaign folders under `dir`.
pub fn render(dir: &Path, spec: &CrossingsSpec) -> Result<String, FigureError> {
    let f = &spec.from;
    if !is_angle(&f.x) {
        return Err(super::spec_error(
            dir,
            format!(
                "slope_crossings: from.x = {:?} must be a slope in degrees (…_deg)",
                f.x
            ),
        ));
    }
    let groups = super::summarise(dir, &f.runs, &f.x, &spec.y, f.group.as_deref(), f.period)?;
    let runs_err = |m: String| FigureError::Runs {
        file: dir.display().to_string(),
        message: m,
    };
    let mut rows = Vec::new();
    for (g, points) in &groups {
        let mut row = Vec::new();
        for c in &spec.columns {
            row.push(match c {
                CrossingCell::Group => format!("{g}{}", spec.group_suffix),
                CrossingCell::Line(None) => line(points, &f.x).map_err(runs_err)?,
                CrossingCell::Line(Some(range)) => {
                    let kept =
                        within(&[(g.clone(), points.clone())], &f.x, *range).map_err(runs_err)?;
                    line(&kept[0].1, &f.x).map_err(runs_err)?
                }
                CrossingCell::Brackets => brackets(points, &f.x).map_err(runs_err)?,
            });
        }
        rows.push(row);
    }
    Ok(markdown_table(&spec.header, &rows))
}

fn degrees(tan: f64) -> f64 {
    tan.atan().to_degrees()
}

/// `x0° (lo° to hi°), n = N`; `— (n = N)` when the runs fix no line (fewer than 3, or all
/// on one slope).
fn line(points: &[Point], x: &str) -> Result<String, String> {
    let c = group_crossing(points, x)?;
    Ok(match c.line {
        Ok(l) => {
            let interval = crossing_interval(&l).map_or(String::new(), |(lo, hi)| {
                format!(
                    " ({}° to {}°)",
                    rounded(degrees(lo), 1),
                    rounded(degrees(hi), 1)
                )
            });
            format!("{}°{interval}, n = {}", rounded(degrees(l.x0), 2), c.n)
        }
        Err(_) => format!("{MISSING} (n = {})", c.n),
    })
}

/// `x0° (a° to b°)` for each sign change, joined by `, `; `none` without one.
fn brackets(points: &[Point], x: &str) -> Result<String, String> {
    let c = group_crossing(points, x)?;
    if c.brackets.is_empty() {
        return Ok("none".into());
    }
    let cells: Vec<String> = c
        .brackets
        .iter()
        .map(|b| {
            format!(
                "{}° ({}° to {}°)",
                rounded(degrees(b.x0), 2),
                b.between.0,
                b.between.1
            )
        })
        .collect();
    Ok(cells.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure::testing::unnamed as point;

    /// By hand: y = 1 − 10 tan β exactly at β = -5, 0, 5 (two runs each, so the residuals
    /// vanish and the interval closes on the crossing): tan β0 = 0.1, β0 = 5.7106°. The
    /// means change sign between 5° (0.1251) and 10° (1 − 10 tan 10° = −0.7633):
    /// interpolated in tan β, tan β0 = t5 − m5 (t10 − t5)/(m10 − m5) = 0.1 as well.
    #[test]
    fn an_exact_line_crosses_where_its_tangent_is_a_over_b() {
        let y = |b: f64| 1.0 - 10.0 * b.to_radians().tan();
        let points: Vec<Point> = [-5.0, 0.0, 5.0, 10.0]
            .iter()
            .map(|&b| point(&format!("{b}"), &[y(b), y(b)]))
            .collect();
        assert_eq!(
            line(&points, "domain.beta_deg").unwrap(),
            "5.71° (5.7° to 5.7°), n = 8"
        );
        assert_eq!(
            brackets(&points, "domain.beta_deg").unwrap(),
            "5.71° (5° to 10°)"
        );
        // Only two slopes within 0..5: the line is fitted through 4 runs there.
        assert_eq!(
            line(&points[1..3], "domain.beta_deg").unwrap(),
            "5.71° (5.7° to 5.7°), n = 4"
        );
        // One slope: no line.
        assert_eq!(line(&points[..1], "domain.beta_deg").unwrap(), "— (n = 2)");
        assert_eq!(brackets(&points[..2], "domain.beta_deg").unwrap(), "none");
    }
}
