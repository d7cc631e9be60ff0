//! snapshot.svg from a run folder, as seed Fig. 2.1: a side view (x–z) of the grains of
//! one VTK frame, every sphere element a circle to scale, grains whose (volume-equivalent)
//! diameter exceeds 1.5 mm shaded darker, the spheres fixed to the plane grey (the frame's
//! `fixed` field), and beside them the fluid velocity of each slab
//! at that time as a horizontal arrow at the slab's height, with a scale arrow.

use super::ChartError;
use super::{data, output, style};
use crate::io::vtk::{self, Frame};
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Grains wider than this (m) are shaded.
pub const SHADED_DIAMETER: f64 = 1.5e-3;
/// Fill of the grains up to 1.5 mm and of the wider ones.
pub const LIGHT: RGBColor = RGBColor(0xE3, 0xC5, 0x8A);
pub const DARK: RGBColor = RGBColor(0x7A, 0x52, 0x30);
/// Fill of the spheres fixed to the plane.
pub const FIXED: RGBColor = RGBColor(0xA0, 0xA0, 0xA0);
const ARROW: RGBColor = RGBColor(0x00, 0x72, 0xB2);
/// Width of the chart's plotting area (px).
const PLOT_WIDTH: f64 = 1100.0;

/// Volume of the lens two spheres (radii a, b, centres d apart) share.
fn lens(a: f64, b: f64, d: f64) -> f64 {
    if d >= a + b {
        0.0
    } else if d <= (a - b).abs() {
        4.0 / 3.0 * std::f64::consts::PI * a.min(b).powi(3)
    } else {
        std::f64::consts::PI
            * (a + b - d).powi(2)
            * (d * d + 2.0 * d * (a + b) - 3.0 * (a - b).powi(2))
            / (12.0 * d)
    }
}

/// The volume-equivalent diameter of each body (m): 2r for a sphere; for a composite of
/// two overlapping spheres the volume V1 + V2 − lens (more elements: the sum less the
/// lenses of consecutive pairs).
pub fn body_diameters(frame: &Frame) -> BTreeMap<usize, f64> {
    let mut elements: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for (i, &b) in frame.body.iter().enumerate() {
        elements.entry(b).or_default().push(i);
    }
    let ball = |r: f64| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    elements
        .into_iter()
        .map(|(b, e)| {
            let mut v: f64 = e.iter().map(|&i| ball(frame.radius[i])).sum();
            for w in e.windows(2) {
                let (p, q) = (frame.centre[w[0]], frame.centre[w[1]]);
                let d =
                    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
                v -= lens(frame.radius[w[0]], frame.radius[w[1]], d);
            }
            (b, (6.0 * v / std::f64::consts::PI).cbrt())
        })
        .collect()
}

/// The largest of 1, 2, 5 × 10ⁿ not above `v` (> 0).
fn nice(v: f64) -> f64 {
    let p = 10f64.powf(v.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&c| c <= v * (1.0 + 1e-9))
        .unwrap_or(p)
}

pub fn figure(
    dir: &Path,
    name: &str,
    time: Option<f64>,
    out: &Path,
) -> Result<Vec<PathBuf>, ChartError> {
    let index = vtk::frame_index(dir).map_err(ChartError)?;
    let (t, file) = match time {
        Some(want) => index
            .iter()
            .min_by(|a, b| (a.0 - want).abs().total_cmp(&(b.0 - want).abs())),
        None => index.last(),
    }
    .cloned()
    .expect("frame_index refuses an empty index");
    let frame = vtk::read_frame(t, &file).map_err(ChartError)?;
    let diameters = body_diameters(&frame);
    let shaded: Vec<bool> = frame
        .body
        .iter()
        .map(|b| diameters[b] > SHADED_DIAMETER)
        .collect();
    // The fluid: slab centres (mm) and u at the profile nearest in time.
    let profiles = dir.join("profiles.csv");
    let fluid = if profiles.exists() {
        let all = data::profiles(&profiles)?;
        all.into_iter()
            .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
    } else {
        None
    };
    // Geometry in mm.
    let mm = |v: f64| v * 1e3;
    let g0 = frame
        .centre
        .iter()
        .zip(&frame.radius)
        .map(|(c, r)| mm(c[0] - r))
        .fold(0.0f64, f64::min);
    let lx = data::box_length(dir).map(mm);
    let g1 = frame
        .centre
        .iter()
        .zip(&frame.radius)
        .map(|(c, r)| mm(c[0] + r))
        .fold(lx.unwrap_or(0.0), f64::max);
    let top = frame
        .centre
        .iter()
        .zip(&frame.radius)
        .map(|(c, r)| mm(c[2] + r))
        .fold(0.0f64, f64::max);
    let pad = (0.25 * top).max(1.0);
    let width = g1 - g0;
    let strip = (0.6 * width).max(4.0);
    let s0 = g1 + 0.05 * width;
    let s1 = s0 + strip;
    let arrows_top = top + pad;
    let scale_z = top + 1.6 * pad;
    let z_top = top + 2.2 * pad;
    let px_per_mm = PLOT_WIDTH / (s1 - g0);
    let plot_h = (z_top * px_per_mm).clamp(200.0, 1600.0);
    let title_h = 60.0;
    let key_h = 60.0;
    let size = (
        (PLOT_WIDTH + (style::Y_LABEL_AREA + 2 * style::MARGIN) as f64) as u32,
        (plot_h + (style::X_LABEL_AREA + 2 * style::MARGIN) as f64 + title_h + key_h) as u32,
    );
    let slabs: Vec<(f64, f64)> = fluid
        .as_ref()
        .map(|p| {
            p.z.iter()
                .zip(&p.u)
                .map(|(&z, &u)| (mm(z), u))
                .filter(|&(z, _)| z <= arrows_top)
                .collect()
        })
        .unwrap_or_default();
    let umax = slabs.iter().fold(0.0f64, |m, s| m.max(s.1.abs()));
    let (umin_signed, umax_signed) = slabs
        .iter()
        .fold((0.0f64, 0.0f64), |(lo, hi), s| (lo.min(s.1), hi.max(s.1)));
    let (x0, gain) = if umin_signed >= 0.0 {
        (s0 + 0.05 * strip, 0.9 * strip / umax.max(1e-300))
    } else if umax_signed <= 0.0 {
        (s1 - 0.05 * strip, 0.9 * strip / umax.max(1e-300))
    } else {
        (s0 + 0.5 * strip, 0.45 * strip / umax.max(1e-300))
    };
    let slab_dz = fluid
        .as_ref()
        .filter(|p| p.z.len() > 1)
        .map_or(1.0, |p| mm(p.z[1] - p.z[0]));
    let rel = |p: &Path| p.strip_prefix(dir).unwrap_or(p).display().to_string();
    let title = format!(
        "Side view (x–z) of the grains at t = {:.4} s ({name}, {})",
        frame.t,
        rel(&frame.file)
    );
    let fluid_label = match &fluid {
        Some(p) => format!(
            "fluid velocity u of each slab (profile at t = {:.4} s)",
            p.t
        ),
        None => "no profiles.csv: no fluid velocity".to_string(),
    };
    let svg = out.join("snapshot.svg");
    // Far grains (larger y) first, so the nearer ones hide them as in a photograph.
    let mut order: Vec<usize> = (0..frame.centre.len()).collect();
    order.sort_by(|&a, &b| frame.centre[b][1].total_cmp(&frame.centre[a][1]));
    output::save_edited(
        &svg,
        size,
        |root| {
            let e = |e: DrawingAreaErrorKind<_>| e.to_string();
            let body = root.titled(&title, style::title()).map_err(e)?;
            let (chart_area, key_area) =
                body.split_vertically(body.dim_in_pixel().1 as i32 - key_h as i32);
            let build = |z_hi: f64| {
                ChartBuilder::on(&chart_area)
                    .margin(style::MARGIN)
                    .x_label_area_size(style::X_LABEL_AREA)
                    .y_label_area_size(style::Y_LABEL_AREA)
                    .build_cartesian_2d(g0..s1, 0.0..z_hi)
            };
            // Equal scales on x and z: the z range the plotting area's shape allows.
            let (w, h) = build(z_top).map_err(e)?.plotting_area().dim_in_pixel();
            let scale = w as f64 / (s1 - g0);
            let mut chart = build(h as f64 / scale).map_err(e)?;
            chart
                .configure_mesh()
                .x_desc("x (mm)")
                .y_desc("z (mm)")
                .label_style(style::tick())
                .axis_desc_style(style::axis())
                .light_line_style(TRANSPARENT)
                .bold_line_style(BLACK.mix(0.06))
                .draw()
                .map_err(e)?;
            // The periodic box's ends.
            for x in [Some(0.0), lx].into_iter().flatten() {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(x, 0.0), (x, top)],
                        6,
                        4,
                        BLACK.mix(0.5).stroke_width(1),
                    ))
                    .map_err(e)?;
            }
            chart
                .draw_series(order.iter().map(|&i| {
                    let (c, r) = (frame.centre[i], frame.radius[i]);
                    let px = (mm(r) * scale).round().max(1.0) as i32;
                    Circle::new(
                        (mm(c[0]), mm(c[2])),
                        px,
                        match (frame.fixed[i], shaded[i]) {
                            (true, _) => FIXED,
                            (false, true) => DARK,
                            (false, false) => LIGHT,
                        }
                        .filled(),
                    )
                }))
                .map_err(e)?;
            if umax > 0.0 {
                let hw = 0.3 * slab_dz;
                chart
                    .draw_series(DashedLineSeries::new(
                        [(x0, 0.0), (x0, arrows_top)],
                        6,
                        4,
                        ARROW.mix(0.6).stroke_width(1),
                    ))
                    .map_err(e)?;
                let mut draw_arrow = |z: f64, u: f64, from: f64| -> Result<(), String> {
                    let tip = from + u * gain;
                    let hl = (0.04 * strip).min((tip - from).abs());
                    let back = tip - hl * u.signum();
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![(from, z), (back, z)],
                            ARROW.stroke_width(2),
                        )))
                        .map_err(e)?;
                    chart
                        .draw_series(std::iter::once(Polygon::new(
                            vec![(tip, z), (back, z + hw), (back, z - hw)],
                            ARROW.filled(),
                        )))
                        .map_err(e)?;
                    Ok(())
                };
                for &(z, u) in &slabs {
                    if u != 0.0 {
                        draw_arrow(z, u, x0)?;
                    }
                }
                let v = nice(umax);
                draw_arrow(scale_z, v, s0 + 0.05 * strip)?;
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{v} m/s"),
                        (s0 + 0.05 * strip, scale_z + 0.35 * pad),
                        style::legend(),
                    )))
                    .map_err(e)?;
            }
            // The key, under the chart.
            let mut entries: Vec<(RGBColor, String)> = vec![
                (LIGHT, "grain, d ≤ 1.5 mm".into()),
                (DARK, "grain, d > 1.5 mm".into()),
            ];
            if frame.fixed.contains(&true) {
                entries.push((FIXED, "fixed sphere".into()));
            }
            entries.push((ARROW, fluid_label.clone()));
            let mut x = style::Y_LABEL_AREA as i32;
            for (colour, label) in entries {
                key_area
                    .draw(&Rectangle::new([(x, 18), (x + 18, 36)], colour.filled()))
                    .map_err(e)?;
                key_area
                    .draw(&Text::new(label.clone(), (x + 26, 18), style::legend()))
                    .map_err(e)?;
                x += 60 + (9.0 * label.chars().count() as f64) as i32;
            }
            Ok(())
        },
        outline,
    )
}

/// Gives every grain (a filled circle) a thin dark outline, so that touching grains stay
/// apart; plotters draws a circle either filled or outlined, not both.
fn outline(svg: String) -> String {
    svg.lines()
        .map(|line| {
            if line.starts_with("<circle") && line.contains(" stroke=\"none\"") {
                line.replacen(
                    " stroke=\"none\" stroke-width=\"1\"",
                    " stroke=\"#3D2814\" stroke-width=\"0.7\"",
                    1,
                )
            } else {
                line.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}
