//! One x–y chart in the shared style: series (curves, every run's value, means with 95 %
//! error bars) and reference laws or stated values, with title, axis labels and legend.
//!
//! Each error bar is one SVG `<polyline>` of six vertices (lower cap, the bar, upper cap),
//! so a figure's bars can be counted (spec/plots.md).

use super::style;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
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
    /// A closed-form law sampled over the x range: a curve, solid or of dashes and gaps
    /// of the given lengths (px).
    Curve {
        label: String,
        points: Vec<Xy>,
        dash: Option<(u32, u32)>,
    },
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
    /// The padded y range also holds y = 0 (a rate's size beside its spread).
    pub y_from_zero: bool,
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
            y_from_zero: false,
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
        if self.y_from_zero {
            ys.push(0.0);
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

/// The legend box's width and height as fractions of a plot of `plot_px` pixels: each entry
/// a row of the legend font's height, as wide as the longest label at about half an em a
/// character, plus the sample mark, padding and the margin from the plot's edge.
fn legend_box(c: &Chart, plot_px: (u32, u32)) -> (f64, f64) {
    let labels = c
        .series
        .iter()
        .map(|s| s.label.as_str())
        .filter(|l| !l.is_empty())
        .chain(c.references.iter().map(|r| r.label()));
    let (entries, chars) = labels.fold((0, 0), |(n, w), l| (n + 1, w.max(l.chars().count())));
    let em = style::LEGEND;
    let width = 0.5 * em * chars as f64 + 70.0;
    let height = (em + 6.0) * entries as f64 + 30.0;
    (
        (width / plot_px.0.max(1) as f64).min(1.0),
        (height / plot_px.1.max(1) as f64).min(1.0),
    )
}

/// The plot's size in pixels inside a chart area of `area_px`: less the margins, the
/// tick-label areas and (`titled`) the title's line.
fn plot_px(area_px: (u32, u32), titled: bool) -> (u32, u32) {
    let title = if titled { style::TITLE as u32 + 10 } else { 0 };
    (
        area_px
            .0
            .saturating_sub(style::Y_LABEL_AREA + 2 * style::MARGIN),
        area_px
            .1
            .saturating_sub(style::X_LABEL_AREA + 2 * style::MARGIN + title),
    )
}

/// The corner whose legend box (`size`: width and height as fractions of the plot) holds
/// the fewest points and curve samples, upper corners first on a tie, and that number.
fn emptiest_corner(
    c: &Chart,
    xr: &Range<f64>,
    yr: &Range<f64>,
    size: (f64, f64),
) -> (SeriesLabelPosition, usize) {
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
    // Within `extent` of the low (far: the high) edge, as a fraction of the axis.
    let within = |t: f64, extent: f64, far: bool| {
        if far {
            t > 1.0 - extent
        } else {
            t < extent
        }
    };
    let count = |right: bool, upper: bool| {
        points
            .iter()
            .filter(|(u, v)| within(*u, size.0, right) && within(*v, size.1, upper))
            .count()
    };
    corners
        .into_iter()
        .map(|(p, right, upper)| (p, count(right, upper)))
        .min_by_key(|(_, n)| *n)
        .expect("four corners")
}

/// The legend's corner and the y range that leaves it room: the emptiest corner of `yr`;
/// if every corner's box covers something, `yr` with its top raised by the legend's height
/// (unless the chart fixes its y range), so that the upper corners are clear.
fn place_legend(
    c: &Chart,
    xr: &Range<f64>,
    yr: Range<f64>,
    size: (f64, f64),
) -> (SeriesLabelPosition, Range<f64>) {
    let (corner, covered) = emptiest_corner(c, xr, &yr, size);
    if covered == 0 || c.y_range.is_some() || size.1 >= 0.5 {
        return (corner, yr);
    }
    let raised = yr.start..yr.start + (yr.end - yr.start) / (1.0 - size.1);
    (emptiest_corner(c, xr, &raised, size).0, raised)
}

fn msg(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Draws `c` on `area`.
pub fn draw<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, c: &Chart) -> Result<(), String> {
    let (xs, ys) = c.extent();
    let xr = c.x_range.clone().unwrap_or_else(|| style::padded(xs));
    let yr = c.y_range.clone().unwrap_or_else(|| style::padded(ys));
    let (position, yr) = match &c.legend {
        Legend::None => (None, yr),
        Legend::Best => {
            let size = legend_box(c, plot_px(area.dim_in_pixel(), c.title.is_some()));
            let (corner, yr) = place_legend(c, &xr, yr, size);
            (Some(corner), yr)
        }
    };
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
            Reference::Curve {
                points, dash: None, ..
            } => chart
                .draw_series(LineSeries::new(points.clone(), black.stroke_width(2)))
                .map_err(msg)?,
            Reference::Curve {
                points,
                dash: Some((dash, gap)),
                ..
            } => chart
                .draw_series(DashedLineSeries::new(
                    points.clone(),
                    *dash,
                    *gap,
                    black.stroke_width(2),
                ))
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
            Reference::Curve { dash: None, .. } => legend.legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], black.stroke_width(2))
            }),
            Reference::Curve {
                dash: Some((dash, gap)),
                ..
            } => {
                let (dash, gap) = (*dash, *gap);
                legend.legend(move |(x, y)| {
                    DashedPathElement::new(
                        vec![(x, y), (x + 24, y)],
                        dash,
                        gap,
                        black.stroke_width(2),
                    )
                })
            }
            // A stated value's sample is dashed like its line: two 9 px dashes.
            Reference::Horizontal { .. } | Reference::Vertical { .. } => {
                legend.legend(move |(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (9, 0)], black.stroke_width(2))
                        + PathElement::new(vec![(15, 0), (24, 0)], black.stroke_width(2))
                })
            }
        };
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Seed Fig. 4.2 bottom as first drawn: one mean low in the middle, the stand-in's
    /// points falling across the top, and a long reference label.
    fn one_mean_under_a_falling_reference() -> Chart {
        let mut c = Chart::new("beta", "transport");
        c.series.push(Series {
            label: "mean ± 95 % CI over seeds".into(),
            colour: style::PALETTE[0],
            mark: Mark::Means(vec![None]),
            points: vec![(0.0, 0.51)],
        });
        c.references.push(Reference::Points {
            label: "Ribberink (1998), Swart f_w, θc(β) of eq 4.13".into(),
            points: (-10..=10)
                .map(|b| (b as f64, 1.0375 - 0.0096 * b as f64))
                .collect(),
        });
        c
    }

    #[test]
    fn legend_box_covers_the_legend_plotters_draws() {
        // The committed fig-4.2.svg (2 entries and a third of 46 characters, 17-point
        // legend font) drew its legend 422 x 81 px, 12 px in from the corner, on a
        // 779 x 516 px plot (900 x 640 less margins, tick labels and title); the box
        // counted must hold it, and not be more than a tenth wider or taller.
        let mut c = one_mean_under_a_falling_reference();
        c.series.push(Series {
            label: "single runs (one per seed)".into(),
            colour: style::PALETTE[0],
            mark: Mark::Runs,
            points: vec![(0.0, 0.51)],
        });
        let (w, h) = legend_box(&c, plot_px((900, 640), true));
        let (pw, ph) = (779.0, 516.0);
        assert!(
            w * pw >= 434.0 && w * pw <= 1.1 * 434.0,
            "width {} px",
            w * pw
        );
        assert!(
            h * ph >= 93.0 && h * ph <= 1.1 * 93.0 + 10.0,
            "height {} px",
            h * ph
        );
    }

    #[test]
    fn legend_raises_the_top_when_every_corner_covers_a_point() {
        let c = one_mean_under_a_falling_reference();
        let (xr, yr) = (-11.0..11.0, 0.48..1.17);
        let size = (0.59, 0.19);
        assert!(
            emptiest_corner(&c, &xr, &yr, size).1 > 0,
            "no corner is clear at first"
        );
        let (corner, raised) = place_legend(&c, &xr, yr.clone(), size);
        assert_eq!(raised.start, yr.start);
        assert!(raised.end > yr.end);
        assert_eq!(emptiest_corner(&c, &xr, &raised, size), (corner, 0));
    }

    #[test]
    fn legend_keeps_the_range_when_a_corner_is_clear() {
        // A rising line leaves the upper left and lower right clear: upper first.
        let mut c = Chart::new("x", "y");
        c.series.push(Series {
            label: "rising".into(),
            colour: style::PALETTE[0],
            mark: Mark::Line,
            points: (0..=10).map(|k| (k as f64, k as f64)).collect(),
        });
        let (xr, yr) = (0.0..10.0, 0.0..10.0);
        let (corner, kept) = place_legend(&c, &xr, yr.clone(), (0.3, 0.2));
        assert_eq!(kept, yr);
        assert!(matches!(corner, SeriesLabelPosition::UpperLeft));
    }
}
