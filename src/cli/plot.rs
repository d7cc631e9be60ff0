//! `surfdem plot DIR`: from a `surfdem run` folder, flux.svg (u∞, a∞ and q_x against
//! time, as seed Fig. 3.6) and profiles.svg (the last fluid-velocity and concentration
//! profiles); from a `surfdem repose` folder, repose.svg (critical angle against
//! sphericity, every run and the mean per shape, as seed Fig. 5.4); from a `surfdem
//! campaign` folder with `--x KEY --y COLUMN`, COLUMN-vs-KEY.svg (every run, and the
//! mean over seeds with its 95 % interval).

use super::CliError;
use plotters::prelude::*;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// A folder written by `surfdem run`, `surfdem repose` or `surfdem campaign`.
    pub dir: PathBuf,
    /// Campaign folder: the swept key to plot against (with --y).
    #[arg(long, requires = "y")]
    pub x: Option<String>,
    /// Campaign folder: the results.csv column to plot (with --x).
    #[arg(long, requires = "x")]
    pub y: Option<String>,
}

/// Columns of a CSV file, by header name.
fn read_columns(path: &Path, names: &[&str]) -> Result<Vec<Vec<f64>>, CliError> {
    let err = |e: String| CliError(format!("{}: {e}", path.display()));
    let mut reader = csv::Reader::from_path(path).map_err(|e| err(e.to_string()))?;
    let header = reader.headers().map_err(|e| err(e.to_string()))?.clone();
    let index: Vec<usize> = names
        .iter()
        .map(|n| {
            header
                .iter()
                .position(|h| h == *n)
                .ok_or_else(|| err(format!("no column {n}")))
        })
        .collect::<Result<_, _>>()?;
    let mut cols = vec![Vec::new(); names.len()];
    for record in reader.records() {
        let record = record.map_err(|e| err(e.to_string()))?;
        for (c, &i) in index.iter().enumerate() {
            // An empty cell (a repose run that held to max_deg) is NaN; callers filter it.
            let cell = &record[i];
            let value = if cell.is_empty() {
                f64::NAN
            } else {
                cell.parse::<f64>()
                    .map_err(|e| err(format!("{cell:?}: {e}")))?
            };
            cols[c].push(value);
        }
    }
    if cols[0].is_empty() {
        return Err(err("no data rows".into()));
    }
    Ok(cols)
}

fn range(v: &[f64]) -> std::ops::Range<f64> {
    let (lo, hi) = v
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        1e-9f64.max(lo.abs() * 0.05)
    };
    (lo - pad)..(hi + pad)
}

type Panel<'a> = (&'a str, &'a [f64], &'a [f64]);

/// Stacked line panels (label, x, y) sharing the x label.
fn panels(path: &Path, x_label: &str, items: &[Panel<'_>]) -> Result<(), String> {
    let root = SVGBackend::new(path, (900, 300 * items.len() as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    for (area, (label, x, y)) in root.split_evenly((items.len(), 1)).iter().zip(items) {
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(70)
            .build_cartesian_2d(range(x), range(y))
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(*label)
            .draw()
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(LineSeries::new(
                x.iter().cloned().zip(y.iter().cloned()),
                &BLUE,
            ))
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())
}

/// What an error-bar figure shows: every run (dots), a centre line through `stats`
/// (x, centre, half-width: drawn as bars), and optional reference points (triangles).
struct ErrorBars<'a> {
    x_label: &'a str,
    y_label: &'a str,
    runs: &'a [(f64, f64)],
    stats: &'a [(f64, f64, f64)],
    stats_label: &'a str,
    reference: &'a [(f64, f64)],
    reference_label: &'a str,
}

fn error_bar_figure(svg: &Path, f: &ErrorBars<'_>) -> Result<(), CliError> {
    let xs: Vec<f64> = f.runs.iter().chain(f.reference).map(|p| p.0).collect();
    let ys: Vec<f64> = f
        .runs
        .iter()
        .chain(f.reference)
        .map(|p| p.1)
        .chain(f.stats.iter().flat_map(|&(_, m, h)| [m - h, m + h]))
        .collect();
    let draw = || -> Result<(), String> {
        let root = SVGBackend::new(svg, (700, 500)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&root)
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(60)
            .build_cartesian_2d(range(&xs), range(&ys))
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(f.x_label)
            .y_desc(f.y_label)
            .draw()
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(f.runs.iter().map(|&p| Circle::new(p, 3, BLUE.filled())))
            .map_err(|e| e.to_string())?
            .label("runs")
            .legend(|(x, y)| Circle::new((x, y), 3, BLUE.filled()));
        chart
            .draw_series(LineSeries::new(
                f.stats.iter().map(|&(x, m, _)| (x, m)),
                &RED,
            ))
            .map_err(|e| e.to_string())?
            .label(f.stats_label)
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RED));
        chart
            .draw_series(
                f.stats
                    .iter()
                    .map(|&(x, m, h)| PathElement::new(vec![(x, m - h), (x, m + h)], RED)),
            )
            .map_err(|e| e.to_string())?;
        if !f.reference.is_empty() {
            chart
                .draw_series(
                    f.reference
                        .iter()
                        .map(|&p| TriangleMarker::new(p, 7, BLACK)),
                )
                .map_err(|e| e.to_string())?
                .label(f.reference_label)
                .legend(|(x, y)| TriangleMarker::new((x, y), 6, BLACK));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperMiddle)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())
    };
    draw().map_err(|e| CliError(format!("{}: {e}", svg.display())))
}

/// The seed's values (§5.5.1, §5.5.1.1): (sphericity, critical angle in degrees).
const SEED_ANGLES: [(f64, f64); 2] = [(1.0, 26.0), (0.798, 32.9)];

/// Seed Fig. 5.4: critical angle against sphericity, every run (dots), the mean ± one
/// standard deviation per sphericity (line and bars), and the seed's two quoted values
/// (triangles). Runs that held to `max_deg` (no critical angle) are left out.
fn repose_figure(csv_path: &Path, svg: &Path) -> Result<(), CliError> {
    let c = read_columns(csv_path, &["sphericity", "critical_angle_deg"])?;
    let runs: Vec<(f64, f64)> = c[0]
        .iter()
        .zip(&c[1])
        .filter(|(_, a)| a.is_finite())
        .map(|(&s, &a)| (s, a))
        .collect();
    if runs.is_empty() {
        return Err(CliError(format!(
            "{}: no run has a critical angle (every bed held to max_deg)",
            csv_path.display()
        )));
    }
    let mut shapes: Vec<f64> = runs.iter().map(|r| r.0).collect();
    shapes.sort_by(f64::total_cmp);
    shapes.dedup();
    let stats: Vec<(f64, f64, f64)> = shapes
        .iter()
        .map(|&x| {
            let a: Vec<f64> = runs.iter().filter(|r| r.0 == x).map(|r| r.1).collect();
            let n = a.len() as f64;
            let mean = a.iter().sum::<f64>() / n;
            let var = a.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
            (x, mean, var.sqrt())
        })
        .collect();
    error_bar_figure(
        svg,
        &ErrorBars {
            x_label: "sphericity",
            y_label: "critical angle (deg)",
            runs: &runs,
            stats: &stats,
            stats_label: "mean ± sd",
            reference: &SEED_ANGLES,
            reference_label: "seed §5.5 (26° spheres, 32.9° at S = 0.8)",
        },
    )
}

/// A campaign's `y` against swept `x` (spec/campaign.md): each run's value (dots) and
/// the mean over seeds with its 95 % interval (line and bars), from `--summarise`.
fn campaign_figure(dir: &Path, x: &str, y: &str, svg: &Path) -> Result<(), CliError> {
    let s =
        crate::campaign::summarise::summarise(dir, x, y).map_err(|e| CliError(e.to_string()))?;
    let mut runs = Vec::new();
    let mut stats = Vec::new();
    for p in s["points"].as_array().into_iter().flatten() {
        let Some(xv) = p["x"].as_str().and_then(|v| v.parse::<f64>().ok()) else {
            return Err(CliError(format!(
                "{}: {x} = {} is not a number to plot against",
                dir.join("results.csv").display(),
                p["x"]
            )));
        };
        runs.extend(
            p["values"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|v| v.as_f64())
                .map(|v| (xv, v)),
        );
        let mean = p["mean"].as_f64().unwrap_or(f64::NAN);
        stats.push((xv, mean, p["ci95"].as_f64().unwrap_or(0.0)));
    }
    if runs.is_empty() {
        return Err(CliError(format!(
            "{}: no finished, non-transient period to plot",
            dir.join("results.csv").display()
        )));
    }
    error_bar_figure(
        svg,
        &ErrorBars {
            x_label: x,
            y_label: y,
            runs: &runs,
            stats: &stats,
            stats_label: "mean and 95 % CI over seeds",
            reference: &[],
            reference_label: "",
        },
    )
}

pub fn run(args: &Args) -> Result<Value, CliError> {
    let mut written = Vec::new();
    if let (Some(x), Some(y)) = (&args.x, &args.y) {
        let name: String = format!("{y}-vs-{x}.svg")
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || "._-".contains(c) {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        let svg = args.dir.join(name);
        campaign_figure(&args.dir, x, y, &svg)?;
        return Ok(json!({ "written": [svg.display().to_string()] }));
    }
    let repose = args.dir.join("repose.csv");
    if repose.exists() {
        let svg = args.dir.join("repose.svg");
        repose_figure(&repose, &svg)?;
        written.push(svg.display().to_string());
    }
    let flux = args.dir.join("flux.csv");
    if flux.exists() || written.is_empty() {
        let c = read_columns(&flux, &["t_s", "u_inf_m_s", "a_inf_x_m_s2", "q_x_kg_m_s"])?;
        let flux_svg = args.dir.join("flux.svg");
        panels(
            &flux_svg,
            "t (s)",
            &[
                ("u_inf (m/s)", &c[0], &c[1]),
                ("a_inf (m/s2)", &c[0], &c[2]),
                ("q_x (kg/m/s)", &c[0], &c[3]),
            ],
        )
        .map_err(|e| CliError(format!("{}: {e}", flux_svg.display())))?;
        written.push(flux_svg.display().to_string());
    }
    let profiles = args.dir.join("profiles.csv");
    if profiles.exists() {
        let p = read_columns(&profiles, &["t_s", "z_m", "u_fluid_m_s", "concentration"])?;
        let last = *p[0].last().expect("read_columns refuses empty files");
        let rows: Vec<usize> = (0..p[0].len()).filter(|&i| p[0][i] == last).collect();
        let pick = |k: usize| rows.iter().map(|&i| p[k][i]).collect::<Vec<f64>>();
        let (z, u, n) = (pick(1), pick(2), pick(3));
        let svg = args.dir.join("profiles.svg");
        panels(
            &svg,
            "value",
            &[
                ("z (m) vs u_fluid (m/s)", &u, &z),
                ("z (m) vs concentration", &n, &z),
            ],
        )
        .map_err(|e| CliError(format!("{}: {e}", svg.display())))?;
        written.push(svg.display().to_string());
    }
    Ok(json!({ "written": written }))
}
