//! A steady table: runs of a steady forcing (a constant pressure gradient), each read from
//! its run folder's flux.csv, whichever code made it (surfdem, or YADE with
//! HydroForceEngine through `campaign/transport/yade/yade_hfe.py`, which writes the same
//! `t_s` and `q_x_kg_m_s` columns). Issue 34's second model on the same case.
//!
//! A run's value is the mean of q_x over its steady window, the last half of the run: the
//! samples with t_end/2 ≤ t ≤ t_end, t_end its last sample's time. Its standard error comes
//! from block means: the window is cut into blocks of `block_s` seconds from its start, a
//! block holding fewer than half the samples of the fullest is left out (the window's end
//! falling just past a block's start), and SE = s(block means)/√n_blocks. The samples of
//! one run are correlated over much less than a block (0.5 s against a sample every 2 ms),
//! which is what makes the block means close to independent. Φ = q / (ρs √((s − 1) g D³))
//! and its SE scale by the same factor. A ratio of two runs carries the first-order
//! standard error r √((σ/q)² + (σ₀/q₀)²) (`comparison::propagated_ratio`), the runs taken as
//! independent. The laws are the catalogue's (`BedloadLaw`, `surfdem formula NAME`) at the
//! row's θ.

use super::comparison::propagated_ratio;
use super::spec::{Grain, SteadyCell, SteadyLaw, SteadyRow, SteadySpec};
use super::{spec_error, FigureError};
use crate::io::table_text::{fixed, markdown_table, MISSING};
use crate::theory::input::SubmergedGrain;
use crate::theory::transport_laws::{BedloadLaw, FluxScale};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A run's steady window: the mean of q over it and its block standard error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// The window's start and end (the last sample's time), s.
    pub start_s: f64,
    pub end_s: f64,
    /// The samples in the window.
    pub samples: usize,
    pub mean: f64,
    /// s(block means)/√n over the blocks kept; `None` with fewer than two.
    pub se: Option<f64>,
    /// The blocks kept.
    pub blocks: usize,
}

/// The steady window of the series `(t, q)` (see the module's text); `None` for an empty
/// series. `block_s` must be positive.
pub fn steady_window(t: &[f64], q: &[f64], block_s: f64) -> Option<Window> {
    let end_s = t.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !end_s.is_finite() {
        return None;
    }
    let start_s = end_s / 2.0;
    let mut sum = 0.0;
    let mut samples = 0;
    let mut blocks: BTreeMap<usize, (f64, usize)> = BTreeMap::new();
    for (&ti, &qi) in t.iter().zip(q) {
        if ti < start_s {
            continue;
        }
        sum += qi;
        samples += 1;
        let block = blocks
            .entry(((ti - start_s) / block_s).floor() as usize)
            .or_default();
        block.0 += qi;
        block.1 += 1;
    }
    let fullest = blocks.values().map(|b| b.1).max().unwrap_or(0);
    let means: Vec<f64> = blocks
        .values()
        .filter(|b| 2 * b.1 >= fullest)
        .map(|b| b.0 / b.1 as f64)
        .collect();
    let n = means.len();
    let se = (n >= 2).then(|| {
        let m = means.iter().sum::<f64>() / n as f64;
        let var = means.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (n - 1) as f64;
        (var / n as f64).sqrt()
    });
    Some(Window {
        start_s,
        end_s,
        samples,
        mean: sum / samples as f64,
        se,
        blocks: n,
    })
}

/// The law's Φ at `theta`.
pub fn law_phi(law: SteadyLaw, theta: f64) -> Result<f64, String> {
    let law = match law {
        SteadyLaw::WongParker => BedloadLaw::WongParker2006,
        SteadyLaw::Mpm => BedloadLaw::MeyerPeterMuller1948,
        SteadyLaw::Wilson => BedloadLaw::Wilson1987,
    };
    law.phi(theta).map_err(|e| e.to_string())
}

/// The table as Markdown from the run folders under `dir` (where figure.toml is). A run
/// folder with no flux.csv (a run not made) gives `—` in its cells.
pub fn render(dir: &Path, spec: &SteadySpec) -> Result<String, FigureError> {
    let spec_err = |m: String| spec_error(dir, format!("{}: {m}", spec.file));
    if !(spec.block_s.is_finite() && spec.block_s > 0.0) {
        return Err(spec_err(format!(
            "block_s = {} must be a positive number of seconds",
            spec.block_s
        )));
    }
    let g = spec.grain;
    let grain = SubmergedGrain::new(
        g.diameter_m,
        g.grain_density_kg_m3,
        g.fluid_density_kg_m3,
        g.gravity_m_s2,
    )
    .map_err(|e| spec_err(format!("grain: {e}")))?;
    let scale = FluxScale::new(&grain);
    let mut windows: BTreeMap<PathBuf, Option<Window>> = BTreeMap::new();
    let mut rows = Vec::new();
    for row in &spec.rows {
        let mut window = |name: &str| -> Result<(String, Option<Window>), FigureError> {
            let folder = row.runs.get(name).ok_or_else(|| {
                let listed: Vec<&String> = row.runs.keys().collect();
                spec_err(format!(
                    "row {:?}: a column reads its run {name:?}, and it lists {listed:?}",
                    row.label
                ))
            })?;
            let path = dir.join(folder);
            if !windows.contains_key(&path) {
                let w = read_window(&path, spec.block_s, &g, row)?;
                windows.insert(path.clone(), w);
            }
            Ok((folder.clone(), windows[&path]))
        };
        let mut cells = Vec::new();
        for c in &spec.columns {
            cells.push(match c {
                SteadyCell::Label => row.label.clone(),
                SteadyCell::Note => row.note.clone(),
                SteadyCell::Theta { decimals } => fixed(row.theta, *decimals),
                SteadyCell::Q { run, decimals } => {
                    let (_, w) = window(run)?;
                    w.map_or(MISSING.into(), |w| with_se(w.mean, w.se, *decimals))
                }
                SteadyCell::Phi { run, decimals } => {
                    let (_, w) = window(run)?;
                    w.map_or(MISSING.into(), |w| {
                        let phi = |q: f64| scale.einstein_from_mass_flux(q);
                        with_se(phi(w.mean), w.se.map(phi), *decimals)
                    })
                }
                SteadyCell::Ratio {
                    run,
                    over,
                    decimals,
                } => {
                    let ((a, wa), (b, wb)) = (window(run)?, window(over)?);
                    match (wa, wb) {
                        _ if a == b => "1".into(),
                        (Some(wa), Some(wb)) => ratio_cell(&wa, &wb, *decimals),
                        _ => MISSING.into(),
                    }
                }
                SteadyCell::Law { law, decimals } => {
                    let phi = law_phi(*law, row.theta)
                        .map_err(|m| spec_err(format!("row {:?}: {m}", row.label)))?;
                    fixed(phi, *decimals)
                }
            });
        }
        rows.push(cells);
    }
    Ok(markdown_table(&spec.header, &rows))
}

/// `m ± se` to `decimals` fixed decimals, `m` without a standard error.
fn with_se(m: f64, se: Option<f64>, decimals: usize) -> String {
    match se {
        Some(s) => format!("{} ± {}", fixed(m, decimals), fixed(s, decimals)),
        None => fixed(m, decimals),
    }
}

/// `×r ± se` of `a` over `b`, `×r` when neither has a standard error.
pub fn ratio_cell(a: &Window, b: &Window, decimals: usize) -> String {
    let (r, se) = propagated_ratio((a.mean, a.se), (b.mean, b.se));
    if a.se.is_none() && b.se.is_none() {
        format!("×{}", fixed(r, decimals))
    } else {
        format!("×{} ± {}", fixed(r, decimals), fixed(se, decimals))
    }
}

/// The steady window of the run in `folder`, `None` without a flux.csv; its summary.json,
/// where it has one, is checked against the table's grain and the row's θ first.
fn read_window(
    folder: &Path,
    block_s: f64,
    grain: &Grain,
    row: &SteadyRow,
) -> Result<Option<Window>, FigureError> {
    if folder.join("flux.csv").is_file() {
        check_summary(&folder.join("summary.json"), grain, row)?;
    }
    flux_window(folder, block_s)
}

/// The steady window of the `t_s` and `q_x_kg_m_s` columns of `folder`'s flux.csv, `None`
/// without one; an unreadable file, a missing column or a non-number names the file.
pub fn flux_window(folder: &Path, block_s: f64) -> Result<Option<Window>, FigureError> {
    let flux = folder.join("flux.csv");
    if !flux.is_file() {
        return Ok(None);
    }
    let mut csv = super::csv_file::CsvFile::open(&flux)?;
    let (ct, cq) = (csv.column("t_s")?, csv.column("q_x_kg_m_s")?);
    let header = csv.header.clone();
    let err = |m: String| FigureError::Runs {
        file: flux.display().to_string(),
        message: m,
    };
    let (mut t, mut q) = (Vec::new(), Vec::new());
    for (k, rec) in csv.reader.records().enumerate() {
        let rec = rec.map_err(|e| err(e.to_string()))?;
        let number = |c: usize| {
            rec[c].parse::<f64>().map_err(|_| {
                err(format!(
                    "row {}: {} = {:?} is not a number",
                    k + 2,
                    &header[c],
                    &rec[c]
                ))
            })
        };
        t.push(number(ct)?);
        q.push(number(cq)?);
    }
    Ok(steady_window(&t, &q, block_s))
}

/// A run's summary.json against the table: a surfdem run's scene must have the table's
/// grain and fluid densities, and a run that records its `theta` (yade_hfe.py's) the row's.
/// A folder without one is not checked.
fn check_summary(path: &Path, grain: &Grain, row: &SteadyRow) -> Result<(), FigureError> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return Ok(());
    };
    let err = |m: String| FigureError::Runs {
        file: path.display().to_string(),
        message: m,
    };
    let summary: serde_json::Value = serde_json::from_str(&text).map_err(|e| err(e.to_string()))?;
    let scene = &summary["scene"];
    if summary["surfdem_version"].is_string() {
        for (key, value, stated) in [
            (
                "material.density_kg_m3",
                &scene["material"]["density_kg_m3"],
                grain.grain_density_kg_m3,
            ),
            (
                "fluid.density_kg_m3",
                &scene["fluid"]["density_kg_m3"],
                grain.fluid_density_kg_m3,
            ),
        ] {
            if value.as_f64() != Some(stated) {
                return Err(err(format!(
                    "scene {key} = {value}, but the table's grain has {stated}"
                )));
            }
        }
    }
    if let Some(theta) = summary["theta"].as_f64() {
        if theta != row.theta {
            return Err(err(format!(
                "theta = {theta}, but row {:?} has θ = {}",
                row.label, row.theta
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// By hand: samples every 0.25 s from 0 to 4 s, so t_end = 4, the window is [2, 4] (9
    /// samples) and 1 s blocks from 2 s hold {2, 2.25, 2.5, 2.75}, {3, …, 3.75} and {4};
    /// the last, one sample against the fullest's four, is left out. q = 10 before the
    /// window (not read), then 1, 2, 3, 4 | 5, 6, 7, 8 | 9: mean 45/9 = 5; block means 2.5
    /// and 6.5, s = √8 (their difference over √2), SE = √8/√2 = 2.
    #[test]
    fn a_window_mean_and_its_block_standard_error_by_hand() {
        let t: Vec<f64> = (0..=16).map(|k| k as f64 * 0.25).collect();
        let q: Vec<f64> = (0..=16)
            .map(|k| if k < 8 { 10.0 } else { (k - 7) as f64 })
            .collect();
        let w = steady_window(&t, &q, 1.0).unwrap();
        assert_eq!((w.start_s, w.end_s, w.samples, w.blocks), (2.0, 4.0, 9, 2));
        assert_eq!(w.mean, 5.0);
        assert!((w.se.unwrap() - 2.0).abs() < 1e-14, "{:?}", w.se);
        // A block of two against the fullest's four is kept (half): q = k at t = k/4 up to
        // t_end = 4.5 s, the window [2.25, 4.5] holds k = 9..=18 (mean 13.5) in blocks
        // {9..=12}, {13..=16}, {17, 18} with means 21/2, 29/2, 35/2; their mean is 85/6,
        // their squared deviations sum to 888/36, so s² = 37/3 and SE = √37 / 3.
        let t2: Vec<f64> = (0..=18).map(|k| k as f64 * 0.25).collect();
        let q2: Vec<f64> = (0..=18).map(|k| k as f64).collect();
        let w2 = steady_window(&t2, &q2, 1.0).unwrap();
        assert_eq!((w2.start_s, w2.samples, w2.blocks), (2.25, 10, 3));
        assert!((w2.mean - 13.5).abs() < 1e-14, "{}", w2.mean);
        assert!(
            (w2.se.unwrap() - 37f64.sqrt() / 3.0).abs() < 1e-14,
            "{:?}",
            w2.se
        );
        // One block: no standard error.
        let w3 = steady_window(&t, &q, 10.0).unwrap();
        assert_eq!((w3.blocks, w3.se), (1, None));
        assert!(steady_window(&[], &[], 1.0).is_none());
    }

    fn window(mean: f64, se: Option<f64>) -> Window {
        Window {
            start_s: 0.0,
            end_s: 1.0,
            samples: 1,
            mean,
            se,
            blocks: 2,
        }
    }

    /// By hand: 0.9 ± 0.027 over 0.4 ± 0.016 is 2.25, relative errors 0.03 and 0.04, so
    /// the ratio's is 0.05 and its SE 2.25 × 0.05 = 0.1125.
    #[test]
    fn a_ratio_carries_both_relative_errors_in_quadrature() {
        let (a, b) = (window(0.9, Some(0.027)), window(0.4, Some(0.016)));
        let (r, se) = propagated_ratio((a.mean, a.se), (b.mean, b.se));
        assert!(
            (r - 2.25).abs() < 1e-15 && (se - 0.1125).abs() < 1e-15,
            "{r} {se}"
        );
        assert_eq!(ratio_cell(&a, &b, 2), "×2.25 ± 0.11");
        assert_eq!(
            ratio_cell(&window(0.9, None), &window(0.4, None), 3),
            "×2.250"
        );
        // One side without a standard error: the other's alone (2.25 × 0.04 = 0.09).
        assert_eq!(ratio_cell(&window(0.9, None), &b, 2), "×2.25 ± 0.09");
    }

    /// The laws are the catalogue's: Wong–Parker 3.97 (θ − 0.0495)^1.5, MPM
    /// 8 (θ − 0.047)^1.5, Wilson 12 θ^1.5, by hand at θ = 0.5, and what `surfdem formula`
    /// gives for the same law (the catalogue's evaluation).
    #[test]
    fn the_laws_are_the_catalogues_at_the_rows_theta() {
        let by_hand = [
            (
                SteadyLaw::WongParker,
                "wong-parker",
                3.97 * 0.4505_f64.powf(1.5),
            ),
            (SteadyLaw::Mpm, "mpm", 8.0 * 0.453_f64.powf(1.5)),
            (SteadyLaw::Wilson, "wilson", 12.0 * 0.5_f64.powf(1.5)),
        ];
        for (law, name, want) in by_hand {
            let got = law_phi(law, 0.5).unwrap();
            assert!((got - want).abs() < 1e-12, "{name}: {got} {want}");
            let formula = crate::theory::catalogue::find(name).unwrap();
            let given = [(
                "theta".to_string(),
                crate::theory::catalogue::Arg::Number(0.5),
            )]
            .into_iter()
            .collect();
            let out = formula.evaluate(&formula.values(&given).unwrap()).unwrap();
            assert_eq!(out["phi"].as_f64(), Some(got), "{name}");
        }
        // Wong–Parker at 0.5 is 1.200 as the YADE comparison quotes it.
        assert_eq!(
            fixed(law_phi(SteadyLaw::WongParker, 0.5).unwrap(), 3),
            "1.200"
        );
    }

    /// A folder of `flux.csv` rows `(t, q)` and, optionally, a summary.json.
    fn run(dir: &Path, name: &str, rows: &[(f64, f64)], summary: Option<&str>) {
        let folder = dir.join(name);
        std::fs::create_dir_all(&folder).unwrap();
        let mut text = String::from("t_s,u_inf_m_s,q_x_kg_m_s\n");
        for (t, q) in rows {
            text.push_str(&format!("{t},0,{q}\n"));
        }
        std::fs::write(folder.join("flux.csv"), text).unwrap();
        if let Some(s) = summary {
            std::fs::write(folder.join("summary.json"), s).unwrap();
        }
    }

    fn table(columns: &str, rows: &str) -> SteadySpec {
        toml::from_str(&format!(
            r#"file = "t.md"
block_s = 1.0
grain = {{ diameter_m = 0.1, grain_density_kg_m3 = 2000.0, fluid_density_kg_m3 = 1000.0, gravity_m_s2 = 10.0 }}
header = ["a", "b", "c", "d"]
columns = {columns}
rows = {rows}
"#
        ))
        .unwrap()
    }

    /// By hand: ρs = 2000 and ρ = 1000 kg/m³ (s − 1 = 1), g = 10 m/s² and D = 0.1 m give
    /// ρs √((s − 1) g D³) = 2000 × 0.1 = 200 kg m⁻¹ s⁻¹ for Φ = 1. Run a's window (t_end =
    /// 4 s) has q = 100 at t = 2 … 2.75, 300 at 3 … 3.75, and 200 at 4 s, a lone sample
    /// left out of the blocks but not of the mean: mean (400 + 1200 + 200)/9 = 200, Φ = 1;
    /// block means 100 and 300, SE = 100, Φ's 0.5. Run b is a's q halved, so a/b is 2 with
    /// relative errors 100/200 each: SE 2 √2 × 0.5 = 1.4142. A run over itself is 1, and a
    /// folder that does not exist reads —.
    #[test]
    fn a_table_gives_phi_ratios_and_laws_from_the_run_folders() {
        let dir = std::env::temp_dir().join(format!("surfdem-steady-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let mut a = vec![(0.0, 9.0), (1.0, 9.0)];
        for k in 0..4 {
            a.push((2.0 + 0.25 * k as f64, 100.0));
        }
        for k in 0..4 {
            a.push((3.0 + 0.25 * k as f64, 300.0));
        }
        a.push((4.0, 200.0));
        let b: Vec<(f64, f64)> = a.iter().map(|&(t, q)| (t, q / 2.0)).collect();
        run(
            &dir,
            "a",
            &a,
            Some(
                r#"{"surfdem_version": "0.1.0", "scene": {"material": {"density_kg_m3": 2000.0}, "fluid": {"density_kg_m3": 1000.0}}}"#,
            ),
        );
        run(
            &dir,
            "b",
            &b,
            Some(r#"{"yade_version": "2023.02a", "theta": 0.5}"#),
        );
        let spec = table(
            r#"[{ cell = "theta", decimals = 1 }, { cell = "phi", run = "a", decimals = 3 }, { cell = "ratio", run = "a", over = "b", decimals = 4 }, { cell = "law", law = "wilson", decimals = 3 }]"#,
            r#"[{ label = "x", theta = 0.5, runs = { a = "a", b = "b" } }, { label = "y", theta = 0.5, runs = { a = "a", b = "a" } }, { label = "z", theta = 0.5, runs = { a = "none", b = "a" } }]"#,
        );
        let got = render(&dir, &spec).unwrap();
        let wilson = fixed(12.0 * 0.5_f64.powf(1.5), 3);
        let want = format!(
            "| a | b | c | d |\n|---|---|---|---|\n| 0.5 | 1.000 ± 0.500 | ×2.0000 ± 1.4142 | {wilson} |\n| 0.5 | 1.000 ± 0.500 | 1 | {wilson} |\n| 0.5 | — | — | {wilson} |\n"
        );
        assert_eq!(got, want);
        // A column naming a run the row does not list, a surfdem scene of another grain
        // density, and a YADE run of another θ are refused, naming the file.
        let bad = table(
            r#"[{ cell = "phi", run = "c", decimals = 3 }]"#,
            r#"[{ label = "x", theta = 0.5, runs = { a = "a" } }]"#,
        );
        let denser = spec.grain.grain_density_kg_m3 + 1.0;
        let other = SteadySpec {
            grain: Grain {
                grain_density_kg_m3: denser,
                ..spec.grain
            },
            ..table(
                r#"[{ cell = "phi", run = "a", decimals = 3 }]"#,
                r#"[{ label = "x", theta = 0.5, runs = { a = "a" } }]"#,
            )
        };
        let theta = table(
            r#"[{ cell = "phi", run = "b", decimals = 3 }]"#,
            r#"[{ label = "x", theta = 1.0, runs = { b = "b" } }]"#,
        );
        for (refused, named) in [
            (bad, ["figure.toml", "\"c\""]),
            (other, ["a/summary.json", "material.density_kg_m3"]),
            (theta, ["b/summary.json", "theta = 0.5"]),
        ] {
            let e = render(&dir, &refused).unwrap_err().to_string();
            assert!(named.iter().all(|n| e.contains(n)), "{named:?}: {e}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
