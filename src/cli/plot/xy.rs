//! One x–y chart in the shared style: series (curves, every run's value, means with 95 %
//! error bars) and reference laws or stated values, with title, axis labels and legend.
//!
//! Each error bar is one SVG `<polyline>` of six vertices (lower cap, the bar, upper cap),
//! so a figure's bars can be counted (spec/plots.md).

use super::style;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::ops::Range;

pub type Xy = (f64, f64);

/// How a series is drawn.
pub enum Mark {
    /// A curve through the points.
    Line,
    /// One value per run: small hollow circles.
    Runs,
    /// Means: filled circles joined by a thin line, with a bar of ± the half-width where
    /// it is known (`None`: one run, no interval).
    Means(Vec<Option<f64>>),
}

pub struct Series {
    /// Legend entry; empty for none.
    pub label: String,
    pub colour: RGBColor,
    pub mark: Mark,
    pub points: Vec<Xy>,
}

/// Something drawn beside the simulation, in black, with its source as legend entry.
pub enum Reference {
    /// A closed-form law sampled over the x range: a solid curve.
    Curve { label: String, points: Vec<Xy> },
    /// Stated values (a paper's table or figure): open triangles.
    Points { label: String, points: Vec<Xy> },
    /// A stated value of y: a dashed horizontal line.
    Horizontal { label: String, y: f64 },
    /// A stated value of x: a dashed vertical line.
    Vertical { label: String, x: f64 },
}

impl Reference {
    fn label(&self) -> &str {
        match self {
            Reference::Curve { label, .. }
            | Reference::Points { label, .. }
            | Reference::Horizontal { label, .. }
            | Reference::Vertical { label, .. } => label,
        }
    }
}

/// Where the legend goes.
pub enum Legend {
    None,
    /// The corner of the chart with the fewest points under it.
    Best,
}

pub struct Chart {
    /// Drawn above the chart; `None` in a panel of a titled figure.
    pub title: Option<String>,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub references: Vec<Reference>,
    pub legend: Legend,
    /// Fixed axis ranges; `None`: padded to the data.
    pub x_range: Option<Range<f64>>,
    pub y_range: Option<Range<f64>>,
}

impl Chart {
    pub fn new(x_label: impl Into<String>, y_label: impl Into<String>) -> Chart {
        Chart {
            title: None,
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            references: Vec::new(),
            legend: Legend::Best,
            x_range: None,
            y_range: None,
        }
    }

    /// The x and y values the axes must hold.
    fn extent(&self) -> (Vec<f64>, Vec<f64>) {
        let (mut xs, mut ys) = (Vec::new(), Vec::new());
        for s in &self.series {
            xs.extend(s.points.iter().map(|p| p.0));
            ys.extend(s.points.iter().map(|p| p.1));
            if let Mark::Means(ci) = &s.mark {
                for (p, h) in s.points.iter().zip(ci) {
                    if let Some(h) = h {
                        ys.extend([p.1 - h, p.1 + h]);
                    }
                }
            }
        }
        for r in &self.references {
            match r {
                Reference::Curve { points, .. } | Reference::Points { points, .. } => {
                    xs.extend(points.iter().map(|p| p.0));
                    ys.extend(points.iter().map(|p| p.1));
                }
                Reference::Horizontal { y, .. } => ys.push(*y),
                Reference::Vertical { x, .. } => xs.push(*x),
            }
        }
        (xs, ys)
    }
}

/// `n` evenly spaced samples of `f` over `range` (points where `f` is not finite dropped).
pub fn sample(range: Range<f64>, n: usize, mut f: impl FnMut(f64) -> f64) -> Vec<Xy> {
    (0..n)
        .map(|k| range.start + (range.end - range.start) * k as f64 / (n - 1).max(1) as f64)
        .map(|x| (x, f(x)))
        .filter(|p| p.1.is_finite())
        .collect()
}

/// The corner whose box (40 % of the width, 35 % of the height) holds the fewest points
/// and curve samples, upper corners first on a tie.
fn emptiest_corner(c: &Chart, xr: &Range<f64>, yr: &Range<f64>) -> SeriesLabelPosition {
    let (xs, ys) = (xr.end - xr.start, yr.end - yr.start);
    let points: Vec<Xy> = c
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .chain(c.references.iter().flat_map(|r| {
            match r {
                Reference::Curve { points, .. } | Reference::Points { points, .. } => {
                    points.clone()
                }
                Reference::Horizontal { y, .. } => sample(xr.clone(), 21, |_| *y),
                Reference::Vertical { x, .. } => (0..21)
                    .map(|k| (*x, yr.start + ys * k as f64 / 20.0))
                    .collect(),
            }
        }))
        .map(|(x, y)| ((x - xr.start) / xs, (y - yr.start) / ys))
        .collect();
    let corners = [
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::LowerLeft, false, false),
        (SeriesLabelPosition::LowerRight, true, false),
    ];
    let count = |right: bool, upper: bool| {
        points
            .iter()
            .filter(|(u, v)| {
                (if right { *u > 0.6 } else { *u < 0.4 })
                    && (if upper { *v > 0.65 } else { *v < 0.35 })
            })
            .count()
    };
    corners
        .into_iter()
        .min_by_key(|(_, right, upper)| count(*right, *upper))
        .map(|(p, _, _)| p)
        .expect("four corners")
}

fn msg(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Draws `c` on `area`.
pub fn draw<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, c: &Chart) -> Result<(), String> {
    let (xs, ys) = c.extent();
    let xr = c.x_range.clone().unwrap_or_else(|| style::padded(xs));
    let yr = c.y_range.clone().unwrap_or_else(|| style::padded(ys));
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(style::MARGIN)
        .x_label_area_size(style::X_LABEL_AREA)
        .y_label_area_size(style::Y_LABEL_AREA);
    if let Some(t) = &c.title {
        builder.caption(t, style::title());
    }
    let mut chart = builder
        .build_cartesian_2d(xr.clone(), yr.clone())
        .map_err(msg)?;
    chart
        .configure_mesh()
        .x_desc(&c.x_label)
        .y_desc(&c.y_label)
        .label_style(style::tick())
        .axis_desc_style(style::axis())
        .x_labels(8)
        .y_labels(8)
        .light_line_style(TRANSPARENT)
        .bold_line_style(BLACK.mix(0.08))
        .axis_style(BLACK.stroke_width(1))
        .draw()
        .map_err(msg)?;
    let cap = 0.008 * (xr.end - xr.start);
    for s in &c.series {
        let colour = s.colour;
        let pts = s.points.clone();
        let drawn = match &s.mark {
            Mark::Line => chart
                .draw_series(LineSeries::new(pts, colour.stroke_width(2)))
                .map_err(msg)?,
            Mark::Runs => chart
                .draw_series(
                    pts.into_iter()
                        .map(move |p| Circle::new(p, 3, colour.stroke_width(1))),
                )
                .map_err(msg)?,
            Mark::Means(ci) => {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        pts.clone(),
                        colour.mix(0.7).stroke_width(1),
                    )))
                    .map_err(msg)?;
                let bars = pts.iter().zip(ci).filter_map(|(&(x, m), h)| {
                    let h = (*h)?;
                    Some(PathElement::new(
                        vec![
                            (x - cap, m - h),
                            (x + cap, m - h),
                            (x, m - h),
                            (x, m + h),
                            (x - cap, m + h),
                            (x + cap, m + h),
                        ],
                        colour.stroke_width(2),
                    ))
                });
                chart.draw_series(bars).map_err(msg)?;
                chart
                    .draw_series(
                        pts.into_iter()
                            .map(move |p| Circle::new(p, 5, colour.filled())),
                    )
                    .map_err(msg)?
            }
        };
        if !s.label.is_empty() {
            let legend = drawn.label(&s.label);
            match &s.mark {
                Mark::Line => legend.legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(2))
                }),
                Mark::Runs => {
                    legend.legend(move |(x, y)| Circle::new((x + 12, y), 3, colour.stroke_width(1)))
                }
                Mark::Means(_) => legend.legend(move |(x, y)| {
                    EmptyElement::at((x + 12, y))
                        + Circle::new((0, 0), 5, colour.filled())
                        + PathElement::new(vec![(0, -9), (0, 9)], colour.stroke_width(2))
                }),
            };
        }
    }
    for r in &c.references {
        let black = style::REFERENCE;
        let drawn = match r {
            Reference::Curve { points, .. } => chart
                .draw_series(LineSeries::new(points.clone(), black.stroke_width(2)))
                .map_err(msg)?,
            Reference::Points { points, .. } => chart
                .draw_series(
                    points
                        .iter()
                        .map(|&p| TriangleMarker::new(p, 8, black.stroke_width(2))),
                )
                .map_err(msg)?,
            Reference::Horizontal { y, .. } => chart
                .draw_series(DashedLineSeries::new(
                    [(xr.start, *y), (xr.end, *y)],
                    10,
                    6,
                    black.stroke_width(2),
                ))
                .map_err(msg)?,
            Reference::Vertical { x, .. } => chart
                .draw_series(DashedLineSeries::new(
                    [(*x, yr.start), (*x, yr.end)],
                    10,
                    6,
                    black.stroke_width(2),
                ))
                .map_err(msg)?,
        };
        let legend = drawn.label(r.label());
        match r {
            Reference::Points { .. } => legend
                .legend(move |(x, y)| TriangleMarker::new((x + 12, y), 8, black.stroke_width(2))),
            _ => legend.legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], black.stroke_width(2))
            }),
        };
    }
    let position = match &c.legend {
        Legend::None => None,
        Legend::Best => Some(emptiest_corner(c, &xr, &yr)),
    };
    if let Some(position) = position {
        chart
            .configure_series_labels()
            .position(position)
            .label_font(style::legend())
            .margin(12)
            .legend_area_size(34)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .draw()
            .map_err(msg)?;
    }
    Ok(())
}
