//! profiles.svg from a run folder: the fluid velocity u(z) and the solids fraction N(z)
//! at up to eight phases of the last complete wave period (all profile times when fewer,
//! or eight spread over the run when the forcing has no period or the run is shorter
//! than one), coloured by phase t/T with a legend giving t/T and the time.

use super::xy::{self, Chart, Legend, Mark, Series};
use super::ChartError;
use super::{data, output, style};
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Profiles drawn at most.
pub const PHASES: usize = 8;

/// The profiles drawn (indices into `times`) and the start of the period they span
/// (`None`: no complete period; then the whole run is spread over). A period is complete
/// when the profiles reach its end or its last cadence before the end: a run writes no
/// profile at its very end unless its cadence divides its steps (spec/run.md), so a
/// 12 s run of two 6 s periods profiled every 0.5 s ends at 11.5 s and its second
/// period counts.
pub fn pick(times: &[f64], period: Option<f64>) -> (Vec<usize>, Option<f64>) {
    let Some(&last) = times.last() else {
        return (Vec::new(), None);
    };
    let cadence = match times {
        [.., a, b] => b - a,
        _ => 0.0,
    };
    let reach = last + cadence;
    let window = match period {
        Some(p) if p > 0.0 && reach >= p * (1.0 - 1e-4) => {
            let k = (reach / p + 1e-4).floor();
            Some(((k - 1.0) * p, k * p, 1e-4 * p))
        }
        _ => None,
    };
    let inside: Vec<usize> = match window {
        Some((a, b, tol)) => (0..times.len())
            .filter(|&i| times[i] >= a - tol && times[i] < b - tol)
            .collect(),
        None => (0..times.len()).collect(),
    };
    if inside.len() <= PHASES {
        return (inside, window.map(|w| w.0));
    }
    let targets: Vec<f64> = match window {
        // Phases 0, 1/8, …, 7/8 of the period.
        Some((a, b, _)) => (0..PHASES)
            .map(|j| a + (b - a) * j as f64 / PHASES as f64)
            .collect(),
        // The first and last time and six between.
        None => (0..PHASES)
            .map(|j| times[0] + (last - times[0]) * j as f64 / (PHASES - 1) as f64)
            .collect(),
    };
    let mut picked: Vec<usize> = targets
        .iter()
        .map(|&t| {
            *inside
                .iter()
                .min_by(|&&a, &&b| (times[a] - t).abs().total_cmp(&(times[b] - t).abs()))
                .expect("more than PHASES profiles")
        })
        .collect();
    picked.dedup();
    (picked, window.map(|w| w.0))
}

/// The top of the plots (mm): 1.5 × the highest slab holding grains (N > 0.001) or 1.2 ×
/// the highest where u differs from the top slab's by more than 2 % of the largest |u|,
/// whichever is higher; the whole column when neither applies.
fn auto_top(profiles: &[&data::Profile], column_top: f64) -> f64 {
    let mut grains: f64 = 0.0;
    let mut shear: f64 = 0.0;
    let umax = profiles
        .iter()
        .flat_map(|p| p.u.iter())
        .fold(0.0f64, |m, u| m.max(u.abs()));
    for p in profiles {
        let u_top = p.u.last().copied().unwrap_or(0.0);
        for i in 0..p.z.len() {
            if p.concentration[i] > 1e-3 {
                grains = grains.max(p.z[i]);
            }
            if umax > 0.0 && (p.u[i] - u_top).abs() > 0.02 * umax {
                shear = shear.max(p.z[i]);
            }
        }
    }
    let top = (1.5 * grains).max(1.2 * shear) * 1e3;
    if top > 0.0 {
        top.min(column_top)
    } else {
        column_top
    }
}

pub fn figure(
    dir: &Path,
    name: &str,
    z_max_mm: Option<f64>,
    out: &Path,
) -> Result<Vec<PathBuf>, ChartError> {
    let path = dir.join("profiles.csv");
    let all = data::profiles(&path)?;
    let times: Vec<f64> = all.iter().map(|p| p.t).collect();
    let period = data::wave_period(dir);
    let (chosen, start) = pick(&times, period);
    let drawn: Vec<&data::Profile> = chosen.iter().map(|&i| &all[i]).collect();
    let column_top = drawn
        .iter()
        .flat_map(|p| {
            let half = if p.z.len() > 1 {
                0.5 * (p.z[1] - p.z[0])
            } else {
                p.z[0]
            };
            p.z.last().map(|z| (z + half) * 1e3)
        })
        .fold(0.0f64, f64::max);
    let z_top = z_max_mm.unwrap_or_else(|| auto_top(&drawn, column_top));
    // (label, colour) per drawn profile.
    let keys: Vec<(String, RGBColor)> = drawn
        .iter()
        .enumerate()
        .map(|(j, p)| match (start, period) {
            (Some(s), Some(t_wave)) => {
                let phase = (p.t - s) / t_wave;
                (
                    format!("t/T = {phase:.3} (t = {:.3} s)", p.t),
                    style::phase_colour(phase),
                )
            }
            _ => (
                format!("t = {:.3} s", p.t),
                style::phase_colour(0.8 * j as f64 / (drawn.len().max(2) - 1) as f64),
            ),
        })
        .collect();
    let curves = |value: &dyn Fn(&data::Profile) -> &Vec<f64>| -> Vec<Series> {
        drawn
            .iter()
            .zip(&keys)
            .map(|(p, (label, colour))| Series {
                label: label.clone(),
                colour: *colour,
                mark: Mark::Line,
                points: value(p)
                    .iter()
                    .zip(&p.z)
                    .map(|(&v, &z)| (v, z * 1e3))
                    .filter(|&(_, z)| z <= z_top)
                    .collect(),
            })
            .collect()
    };
    let mut u_chart = Chart::new("u (m/s)", "z (mm)");
    u_chart.series = curves(&|p| &p.u);
    u_chart.legend = Legend::None;
    u_chart.y_range = Some(0.0..z_top);
    let mut n_chart = Chart::new("N (solids fraction)", "z (mm)");
    n_chart.series = curves(&|p| &p.concentration);
    n_chart.legend = Legend::None;
    n_chart.y_range = Some(0.0..z_top);
    let n_max = drawn
        .iter()
        .flat_map(|p| p.concentration.iter())
        .fold(0.65f64, |m, &n| m.max(n));
    n_chart.x_range = Some(0.0..n_max * 1.02);
    let title = match start {
        Some(_) => format!(
            "Fluid velocity and solids fraction at {} phases of the last complete period ({name})",
            drawn.len()
        ),
        None => format!(
            "Fluid velocity and solids fraction at {} times ({name})",
            drawn.len()
        ),
    };
    let heading = match start {
        Some(_) => "phase t/T (time)",
        None => "time",
    };
    let svg = out.join("profiles.svg");
    output::save(&svg, (1300, 720), |root| {
        let body = root
            .titled(&title, style::title())
            .map_err(|e| e.to_string())?;
        let (left, rest) = body.split_horizontally(500);
        let (middle, right) = rest.split_horizontally(500);
        xy::draw(&left, &u_chart)?;
        xy::draw(&middle, &n_chart)?;
        key(&right, heading, &keys)
    })
}

/// The colour key beside the panels: a heading, then one line sample and label per
/// profile.
fn key<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    heading: &str,
    keys: &[(String, RGBColor)],
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    area.draw(&Text::new(heading.to_string(), (10, 40), style::legend()))
        .map_err(e)?;
    for (k, (label, colour)) in keys.iter().enumerate() {
        let y = 80 + 30 * k as i32;
        area.draw(&PathElement::new(
            vec![(10, y), (40, y)],
            colour.stroke_width(3),
        ))
        .map_err(e)?;
        area.draw(&Text::new(label.clone(), (48, y - 9), style::legend()))
            .map_err(e)?;
    }
    Ok(())
}
