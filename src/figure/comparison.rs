//! A comparison table: each row one campaign folder's summary at one or more values of its
//! swept key, set against the nearest baseline row above it (VALIDATION.md, "Transport
//! level": the protocol table and the screening table).
//!
//! A row's value at x is the mean over seeds of its y column and the 95 % half-width
//! (`campaign::summarise::grouped`, as `campaign --summarise` gives them). Its ratio to the
//! baseline is r = m / m₀, with a half-width from first-order propagation of the two
//! independent relative half-widths, r √((c/m)² + (c₀/m₀)²): a row of one run has no
//! half-width of its own, so its interval is the baseline's scatter alone. A paired column
//! instead divides each run by the baseline's run of the same seed, which shares its bed,
//! and gives the mean and 95 % half-width over seeds of those ratios (as the sweep tables'
//! `paired_over_flat`). A row's wall time is the mean `wall_s` of its finished runs at x
//! (manifest.csv; one core a run).

use super::spec::{Cell, ComparisonSpec, RowSpec, Select};
use super::FigureError;
use crate::campaign::summarise::Point;
use crate::io::table_text::{fixed, markdown_table, significant, MISSING};
use crate::observe::stats::mean_ci;
use std::path::Path;

/// One row's summary: its points by x.
struct Summary {
    points: Vec<Point>,
}

impl Summary {
    fn at(&self, x: &str) -> Option<&Point> {
        self.points.iter().find(|p| p.x == x)
    }
}

/// The table as Markdown, from the campaign folders under `dir` (where figure.toml is).
/// A row whose folder has no results.csv yet, or no finished run, is left out.
pub fn render(dir: &Path, spec: &ComparisonSpec) -> Result<String, FigureError> {
    let mut rows = Vec::new();
    let mut baseline: Option<Summary> = None;
    let mut baseline_row: Option<&RowSpec> = None;
    for spec_row in &spec.rows {
        let row = &spec_row.inheriting(if spec_row.baseline {
            None
        } else {
            baseline_row
        });
        let summary = summarise(dir, row)?;
        let shown = summary.as_ref().is_some_and(|s| !s.points.is_empty());
        if shown {
            let s = summary.as_ref().expect("shown rows have a summary");
            // The baseline's point at the column's x, or else at the baseline's own `at`
            // (a row may set another `at`: spheres against a composite's "blend").
            let reference = if row.baseline {
                None
            } else {
                baseline.as_ref().map(|summary| Baseline {
                    summary,
                    at: baseline_row.and_then(|r| r.at.as_deref()),
                    x: baseline_row.and_then(|r| r.x.as_deref()),
                })
            };
            let cells: Result<Vec<String>, FigureError> = spec
                .columns
                .iter()
                .map(|c| cell(dir, row, c, s, reference))
                .collect();
            rows.push(cells?);
        }
        if row.baseline {
            baseline = summary;
            baseline_row = Some(spec_row);
        }
    }
    Ok(markdown_table(&spec.header, &rows))
}

/// The row's summary, or `None` when its folder has no results.csv.
fn summarise(dir: &Path, row: &RowSpec) -> Result<Option<Summary>, FigureError> {
    let runs = &row.runs.0;
    if !runs
        .iter()
        .any(|r| dir.join(r).join("results.csv").is_file())
    {
        return Ok(None);
    }
    let (x, y) = (key(dir, row, "x", &row.x)?, key(dir, row, "y", &row.y)?);
    let select = row.select.as_ref();
    let groups = super::summarise(dir, runs, x, y, select.map(|s| s.key.as_str()), row.period)?;
    let points = groups
        .into_iter()
        .filter(|(g, _)| select.is_none_or(|s| *g == s.value))
        .flat_map(|(_, p)| p)
        .collect();
    Ok(Some(Summary { points }))
}

/// The row's `name` key, which it or its baseline must set.
fn key<'a>(
    dir: &Path,
    row: &RowSpec,
    name: &str,
    value: &'a Option<String>,
) -> Result<&'a str, FigureError> {
    value.as_deref().ok_or_else(|| {
        super::spec_error(
            dir,
            format!(
                "row {:?}: no `{name}`, and no baseline above it sets one",
                row.label
            ),
        )
    })
}

/// A row's baseline: its summary, its `at` and its swept key.
#[derive(Clone, Copy)]
struct Baseline<'a> {
    summary: &'a Summary,
    at: Option<&'a str>,
    x: Option<&'a str>,
}

/// One cell of `row`: its label, case, or value, ratio, paired ratio or wall time at the
/// cell's x (or the row's `at`). `reference` is the baseline (`None` on a baseline row): a
/// ratio is to the baseline at the cell's x, or else at the baseline's `at`.
fn cell<'a>(
    dir: &Path,
    row: &'a RowSpec,
    c: &'a Cell,
    s: &Summary,
    reference: Option<Baseline>,
) -> Result<String, FigureError> {
    let x = |own: &'a Option<String>| column_x(dir, row, own);
    let baseline_at = |own: &Option<String>| {
        reference.and_then(|b| b.summary.at(own.as_deref().or(b.at).unwrap_or_default()))
    };
    Ok(match c {
        Cell::Label => row.label.clone(),
        Cell::Case => row.case.clone().unwrap_or_default(),
        Cell::Value(own) => s.at(x(own)?).map_or(MISSING.into(), value),
        Cell::Ratio(own) => {
            let baseline_point = baseline_at(own);
            match (row.baseline, s.at(x(own)?), baseline_point) {
                (true, Some(_), _) => "1".into(),
                // Two single runs have no scatter to give the ratio an interval.
                (false, Some(p), Some(b)) if p.ci95.is_none() && b.ci95.is_none() => {
                    format!("×{} (one run each)", fixed(p.mean / b.mean, 3))
                }
                (false, Some(p), Some(b)) => {
                    let (r, half) = ratio(p, b);
                    format!("×{} ± {}", fixed(r, 3), fixed(half, 3))
                }
                _ => MISSING.into(),
            }
        }
        // Seeds pair only within one campaign design: a row that sweeps another key than
        // its baseline (the spheres against the composites) has other beds at each seed.
        Cell::Paired(own) => match (row.baseline, s.at(x(own)?), baseline_at(own)) {
            (true, Some(_), _) => "1".into(),
            (false, Some(p), Some(b)) if row.x.as_deref() == reference.and_then(|r| r.x) => {
                paired(p, b)
            }
            _ => MISSING.into(),
        },
        Cell::Wall(own) => {
            let x_key = key(dir, row, "x", &row.x)?;
            let mut walls = Vec::new();
            for r in &row.runs.0 {
                walls.extend(walls_at(&dir.join(r), x_key, x(own)?, row.select.as_ref())?);
            }
            if walls.is_empty() {
                MISSING.into()
            } else {
                fixed(walls.iter().sum::<f64>() / walls.len() as f64, 0)
            }
        }
    })
}

/// A column's own x value, else the row's `at`.
fn column_x<'a>(
    dir: &Path,
    row: &'a RowSpec,
    own: &'a Option<String>,
) -> Result<&'a str, FigureError> {
    match own {
        Some(v) => Ok(v.as_str()),
        None => key(dir, row, "at", &row.at),
    }
}

/// `m ± c (n = k)`, m to 4 and c to 2 significant digits; `m (n = 1)` for one run.
fn value(p: &Point) -> String {
    let n = p.values.len();
    match p.ci95 {
        Some(c) => format!(
            "{} ± {} (n = {n})",
            significant(p.mean, 4),
            significant(c, 2)
        ),
        None => format!("{} (n = {n})", significant(p.mean, 4)),
    }
}

/// `×m ± c (n = k)` over the seeds both points have of each run over the baseline's run of
/// its seed (`sweep::paired_over_flat`), m and c to 3 decimals, c the 95 % Student-t
/// half-width; `×m (n = 1)` for one pair, `—` for none.
fn paired(p: &Point, baseline: &Point) -> String {
    let ratios = super::sweep::paired_over_flat(p, baseline);
    let n = ratios.len();
    match n {
        0 => MISSING.into(),
        _ => match mean_ci(&ratios) {
            (m, Some(c)) => format!("×{} ± {} (n = {n})", fixed(m, 3), fixed(c, 3)),
            (m, None) => format!("×{} (n = {n})", fixed(m, 3)),
        },
    }
}

/// r = m / m₀ and its 95 % half-width r √((c/m)² + (c₀/m₀)²) (a missing half-width, one
/// run, counts as 0; so does a zero mean's relative width).
pub fn ratio(p: &Point, baseline: &Point) -> (f64, f64) {
    propagated_ratio((p.mean, p.ci95), (baseline.mean, baseline.ci95))
}

/// r = m / m₀ of two independent values `(m, c)` and `(m₀, c₀)` with their widths (95 %
/// half-widths or standard errors, the same for both), and r's width to first order,
/// r √((c/m)² + (c₀/m₀)²). A missing width counts as 0, and so does a zero mean's relative
/// width.
pub fn propagated_ratio(value: (f64, Option<f64>), over: (f64, Option<f64>)) -> (f64, f64) {
    let relative = |(m, c): (f64, Option<f64>)| match c {
        Some(c) if m != 0.0 => c / m,
        _ => 0.0,
    };
    let r = value.0 / over.0;
    (r, r * relative(value).hypot(relative(over)))
}

/// The `wall_s` of the finished runs of `folder` (manifest.csv) whose `x` column reads
/// `value` (and the `select` key its value); none without a manifest (a folder not started).
fn walls_at(
    folder: &Path,
    x: &str,
    value: &str,
    select: Option<&Select>,
) -> Result<Vec<f64>, FigureError> {
    let path = folder.join("manifest.csv");
    if !path.is_file() {
        return Ok(Vec::new());
    }
    let mut csv = super::csv_file::CsvFile::open(&path)?;
    let (cx, cstatus, cwall) = (csv.column(x)?, csv.column("status")?, csv.column("wall_s")?);
    let selected = match select {
        Some(s) => Some((csv.column(&s.key)?, s.value.as_str())),
        None => None,
    };
    let err = |m: String| FigureError::Runs {
        file: path.display().to_string(),
        message: m,
    };
    let mut walls = Vec::new();
    for rec in csv.reader.records() {
        let rec = rec.map_err(|e| err(e.to_string()))?;
        let kept = selected.is_none_or(|(c, v)| &rec[c] == v);
        if &rec[cstatus] == "done" && &rec[cx] == value && kept {
            let w: f64 = rec[cwall]
                .parse()
                .map_err(|_| err(format!("wall_s {:?} is not a number", &rec[cwall])))?;
            walls.push(w);
        }
    }
    Ok(walls)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figure::spec::List;

    fn point(mean: f64, ci95: Option<f64>, n: usize) -> Point {
        Point {
            x: "1".into(),
            values: vec![mean; n],
            runs: vec![String::new(); n],
            mean,
            ci95,
        }
    }

    /// By hand: r = 0.9 / 0.75 = 1.2; relative widths 0.09/0.9 = 0.1 and 0.075/0.75 = 0.1,
    /// so the half-width is 1.2 × √0.02 = 0.16971 (to 5 digits).
    #[test]
    fn ratio_combines_relative_widths_in_quadrature() {
        let (r, h) = ratio(&point(0.9, Some(0.09), 3), &point(0.75, Some(0.075), 3));
        assert!((r - 1.2).abs() < 1e-15);
        assert!((h - 1.2 * 0.02_f64.sqrt()).abs() < 1e-15, "{h}");
        // One run: only the baseline's width, 1.2 × 0.1.
        let (_, h1) = ratio(&point(0.9, None, 1), &point(0.75, Some(0.075), 3));
        assert!((h1 - 0.12).abs() < 1e-15, "{h1}");
    }

    /// A row with its own `at` against a baseline at another: spheres at U_max 1.1 m/s
    /// (0.9) against composites' "blend" (0.75): 1.2 by hand, the baseline's width 0.1 × 1.2;
    /// a row at the baseline's own x (inheriting `at`) as before; a column's own x wins.
    #[test]
    fn a_ratio_is_to_the_baseline_at_its_own_at_unless_the_column_names_an_x() {
        let at = |x: &str, mean: f64, ci95: Option<f64>| Point {
            x: x.into(),
            ..point(mean, ci95, if ci95.is_some() { 3 } else { 1 })
        };
        let row = |at: &str| RowSpec {
            label: "spheres".into(),
            case: None,
            runs: List(vec!["unused".into()]),
            x: Some("k".into()),
            y: Some("y".into()),
            period: None,
            select: None,
            at: Some(at.into()),
            baseline: false,
        };
        let blend = Summary {
            points: vec![at("blend", 0.75, Some(0.075)), at("1.1", 0.5, None)],
        };
        let spheres = Summary {
            points: vec![at("1.1", 0.9, None)],
        };
        let dir = Path::new(".");
        let base = |summary| {
            Some(Baseline {
                summary,
                at: Some("blend"),
                x: Some("k"),
            })
        };
        let ratio_cell = |row: &RowSpec, own: Option<&str>, s: &Summary| {
            let c = Cell::Ratio(own.map(String::from));
            cell(dir, row, &c, s, base(&blend)).unwrap()
        };
        assert_eq!(ratio_cell(&row("1.1"), None, &spheres), "×1.200 ± 0.120");
        // The column's own x: both at 1.1 (0.9 / 0.5), one run each, so no interval.
        assert_eq!(
            ratio_cell(&row("1.1"), Some("1.1"), &spheres),
            "×1.800 (one run each)"
        );
        // Two single runs: no interval.
        let one = Summary {
            points: vec![at("blend", 0.75, None)],
        };
        let c = Cell::Ratio(None);
        let got = cell(dir, &row("1.1"), &c, &spheres, base(&one));
        assert_eq!(got.unwrap(), "×1.200 (one run each)");
        // No baseline point at the baseline's `at`: missing.
        let nothing = Summary { points: vec![] };
        let c = Cell::Ratio(None);
        let got = cell(dir, &row("1.1"), &c, &spheres, base(&nothing));
        assert_eq!(got.unwrap(), MISSING);
    }

    /// By hand: three seeds of a row (1.2, 2.4, 3.0) over the baseline's of the same seeds
    /// (1.0, 2.0, 2.5, listed in another order), each ×1.2: the ratio of the means, 2.2/1.833,
    /// is also 1.2 but carries the seeds' scatter, the paired mean carries none (± 0.000,
    /// n = 3). With ratios 1.1 and 1.3 (seed 3's run missing): mean 1.2, s = √0.02, half-width
    /// t(0.975, 1) s/√2 = 12.706 × 0.1 = 1.2706. A seed with one pair has no interval; a row
    /// that sweeps another key than its baseline is not paired; the baseline reads 1.
    #[test]
    fn a_paired_ratio_divides_each_run_by_the_baselines_run_of_its_seed() {
        use crate::figure::testing::point;
        let at = |x: &str, runs: &[(&str, f64)]| Point {
            x: x.into(),
            ..point(x, runs)
        };
        let blend = Summary {
            points: vec![at(
                "blend",
                &[
                    ("a=blend,seed=2", 2.0),
                    ("a=blend,seed=1", 1.0),
                    ("a=blend,seed=3", 2.5),
                ],
            )],
        };
        let row = |x: &str| RowSpec {
            label: "projected".into(),
            case: None,
            runs: List(vec!["unused".into()]),
            x: Some(x.into()),
            y: Some("y".into()),
            period: None,
            select: None,
            at: Some("projected".into()),
            baseline: false,
        };
        let reference = Some(Baseline {
            summary: &blend,
            at: Some("blend"),
            x: Some("a"),
        });
        let dir = Path::new(".");
        let c = Cell::Paired(None);
        let paired_cell = |row: &RowSpec, s: &Summary| cell(dir, row, &c, s, reference).unwrap();
        let same = Summary {
            points: vec![at(
                "projected",
                &[
                    ("a=projected,seed=1", 1.2),
                    ("a=projected,seed=2", 2.4),
                    ("a=projected,seed=3", 3.0),
                ],
            )],
        };
        assert_eq!(paired_cell(&row("a"), &same), "×1.200 ± 0.000 (n = 3)");
        let scattered = Summary {
            points: vec![at(
                "projected",
                &[("a=projected,seed=1", 1.1), ("a=projected,seed=2", 2.6)],
            )],
        };
        assert_eq!(paired_cell(&row("a"), &scattered), "×1.200 ± 1.271 (n = 2)");
        let one = Summary {
            points: vec![at("projected", &[("a=projected,seed=3", 2.0)])],
        };
        assert_eq!(paired_cell(&row("a"), &one), "×0.800 (n = 1)");
        // Another key (the spheres' U_max against the composites' drag area): not paired.
        let spheres = Summary {
            points: vec![at("projected", &[("u=1.1,seed=1", 1.2)])],
        };
        assert_eq!(paired_cell(&row("u"), &spheres), MISSING);
        let mut base_row = row("a");
        base_row.baseline = true;
        assert_eq!(cell(dir, &base_row, &c, &same, None).unwrap(), "1");
    }

    #[test]
    fn value_cells_give_the_interval_and_n() {
        assert_eq!(
            value(&point(0.83834, Some(0.05073), 3)),
            "0.8383 ± 0.051 (n = 3)"
        );
        assert_eq!(value(&point(1.0612, None, 1)), "1.061 (n = 1)");
    }
}
