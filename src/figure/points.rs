//! A points table: a row per point (group value and x value) of one results.csv column,
//! each column a typed cell that reads that column or another at the same point: means,
//! `m ± c (n)`, ratios to the flat case of the same group (of the means, and per seed as
//! `sweep::paired_over_flat` pairs them), a closed form at the point (eq 4.13's onset from
//! the flat bed's, eq 3.18), and the seed's values from a CSV beside figure.toml (seed Fig.
//! 4.6: offshore onset and peak onshore flux per waveform and slope; Fig. 3.8: the
//! waveform suite).

use super::spec::{PointCell, PointsSpec};
use super::sweep::paired_cell;
use super::FigureError;
use crate::campaign::summarise::Point;
use crate::io::table_text::{fixed, markdown_table, mean_ci_n, MISSING};
use crate::theory::bed_frame::Slope;
use crate::theory::energetics::modified_bailard;
use crate::theory::shields::critical_shields_ratio;
use std::collections::BTreeMap;
use std::path::Path;

/// One seed value: where the seed gives it, and the value as written there.
#[derive(Debug, Clone, PartialEq)]
pub struct SeedValue {
    pub section: String,
    pub quantity: String,
    /// `None`: every group.
    pub group: Option<f64>,
    /// `None`: not at a point (a fitted constant).
    pub x: Option<f64>,
    /// As the seed writes it (e.g. `0.75`, `≈ 1`).
    pub value: String,
}

/// The columns a seed CSV must have, in order.
pub const SEED_COLUMNS: [&str; 5] = ["section", "quantity", "group", "x", "value"];

/// A seed CSV (columns [`SEED_COLUMNS`]; `group` and `x` numbers or empty, `value` text);
/// errors name the file and the row.
pub fn read_seed(path: &Path) -> Result<Vec<SeedValue>, FigureError> {
    let err = |m: String| FigureError::Runs {
        file: path.display().to_string(),
        message: m,
    };
    let mut csv = super::csv_file::CsvFile::open(path)?;
    let header: Vec<String> = csv.header.iter().map(str::to_string).collect();
    if header != SEED_COLUMNS {
        return Err(err(format!(
            "columns {header:?}: must be {}",
            SEED_COLUMNS.join(",")
        )));
    }
    let mut out = Vec::new();
    for (k, rec) in csv.reader.records().enumerate() {
        let rec = rec.map_err(|e| err(e.to_string()))?;
        let number = |i: usize| {
            rec[i].parse::<f64>().map_err(|_| {
                err(format!(
                    "row {}: {} = {:?} is not a number",
                    k + 2,
                    SEED_COLUMNS[i],
                    &rec[i]
                ))
            })
        };
        let optional = |i: usize| (!rec[i].is_empty()).then(|| number(i)).transpose();
        let (group, x) = (optional(2)?, optional(3)?);
        out.push(SeedValue {
            section: rec[0].to_string(),
            quantity: rec[1].to_string(),
            group,
            x,
            value: rec[4].to_string(),
        });
    }
    Ok(out)
}

/// The seed's `quantity` at (group, x), matched as numbers; the first row that fits.
pub fn seed_at<'a>(
    seed: &'a [SeedValue],
    quantity: &str,
    group: &str,
    x: &str,
) -> Option<&'a SeedValue> {
    let (g, x) = (group.parse::<f64>().ok(), x.parse::<f64>().ok()?);
    seed.iter().find(|s| {
        s.quantity == quantity && s.x == Some(x) && s.group.is_none_or(|sg| Some(sg) == g)
    })
}

/// The seed's `quantity` that is at no point (no group, no x): a fitted constant.
pub fn seed_constant<'a>(seed: &'a [SeedValue], quantity: &str) -> Option<&'a SeedValue> {
    seed.iter()
        .find(|s| s.quantity == quantity && s.group.is_none() && s.x.is_none())
}

/// The seed CSV `file` (relative to `dir`), or none.
pub fn seed_file(dir: &Path, file: Option<&String>) -> Result<Vec<SeedValue>, FigureError> {
    file.map_or(Ok(Vec::new()), |f| read_seed(&dir.join(f)))
}

/// Eq 4.13's u_c/u_c0 = √(θc/θc0) at the along-flow slope `beta_deg` (α = 0): the factor
/// the seed's §4.4.5.1 applies to the flat bed's offshore onset.
pub fn onset_ratio(beta_deg: f64, repose_deg: f64) -> Result<f64, String> {
    let slope = Slope::from_degrees(0.0, beta_deg).map_err(|e| e.to_string())?;
    Ok(critical_shields_ratio(&slope, repose_deg.to_radians())
        .map_err(|e| e.to_string())?
        .sqrt())
}

/// A column's points, by group.
type Summaries = BTreeMap<String, Vec<(String, Vec<Point>)>>;

/// The table as Markdown from the campaign folders under `dir`.
pub fn render(dir: &Path, spec: &PointsSpec) -> Result<String, FigureError> {
    let f = &spec.from;
    let spec_err = |m: String| super::spec_error(dir, m);
    let seed = seed_file(dir, spec.seed.as_ref())?;
    let mut ys: Vec<&str> = vec![&spec.y];
    for c in &spec.columns {
        ys.extend(cell_columns(c));
    }
    let mut summaries = Summaries::new();
    for y in ys {
        if !summaries.contains_key(y) {
            let s = super::summarise(dir, &f.runs, &f.x, y, f.group.as_deref(), f.period)?;
            summaries.insert(y.to_string(), s);
        }
    }
    // Each eq_3_18_fitted column's constants, fitted once.
    let fitted: Vec<Option<[f64; 3]>> = spec
        .columns
        .iter()
        .map(|c| match c {
            PointCell::Eq318Fitted { fit, .. } => super::fits::eq_3_18_constants(dir, fit),
            _ => Ok(None),
        })
        .collect::<Result<_, _>>()?;
    let mut rows = Vec::new();
    for (g, points) in &summaries[&spec.y] {
        for p in points {
            let at = At {
                group: g,
                x: &p.x,
                flat: spec.flat,
                summaries: &summaries,
            };
            let row: Result<Vec<String>, String> = spec
                .columns
                .iter()
                .zip(&fitted)
                .map(|(c, f)| {
                    if matches!(c, PointCell::Seed { .. }) && spec.seed.is_none() {
                        return Err("a `seed` column needs the table's `seed` file".into());
                    }
                    cell(c, &at, &seed, *f)
                })
                .collect();
            rows.push(row.map_err(spec_err)?);
        }
    }
    Ok(markdown_table(&spec.header, &rows))
}

/// The results.csv columns a cell reads.
fn cell_columns(c: &PointCell) -> Vec<&str> {
    match c {
        PointCell::Mean { y, .. }
        | PointCell::MeanCiN { y, .. }
        | PointCell::OverFlat { y, .. }
        | PointCell::PairedOverFlat { y, .. }
        | PointCell::DifferenceFromFlat { y, .. }
        | PointCell::Eq413Onset { y, .. } => vec![y],
        PointCell::Eq318 {
            u3, a_spike, over, ..
        }
        | PointCell::Eq318Fitted {
            u3, a_spike, over, ..
        } => [u3, a_spike]
            .into_iter()
            .chain(over)
            .map(String::as_str)
            .collect(),
        PointCell::Group { .. } | PointCell::X { .. } | PointCell::Seed { .. } => vec![],
    }
}

/// A row's point: its group and x, the flat x, and every column's points.
struct At<'a> {
    group: &'a str,
    x: &'a str,
    flat: f64,
    summaries: &'a Summaries,
}

impl At<'_> {
    /// Column `y`'s point at this row's group and `x`.
    fn point(&self, y: &str, x: Option<&str>) -> Option<&Point> {
        let (_, points) = self.summaries[y].iter().find(|(g, _)| g == self.group)?;
        points.iter().find(|p| match x {
            Some(x) => p.x == x,
            None => p.x.parse::<f64>().ok() == Some(self.flat),
        })
    }

    fn here(&self, y: &str) -> Option<&Point> {
        self.point(y, Some(self.x))
    }

    fn flat(&self, y: &str) -> Option<&Point> {
        self.point(y, None)
    }
}

fn signed(v: f64, magnitude: bool) -> f64 {
    if magnitude {
        v.abs()
    } else {
        v
    }
}

/// `p`'s mean less `f`'s, `±` √(c_p² + c_f²) (a run of one seed counts no scatter), and
/// whether the difference lies beyond that half-width.
fn difference_cell(p: &Point, f: &Point, decimals: usize) -> String {
    let d = p.mean - f.mean;
    let w = p.ci95.unwrap_or(0.0).hypot(f.ci95.unwrap_or(0.0));
    let sign = if d >= 0.0 { "+" } else { "" };
    let verdict = if d.abs() > w {
        "beyond it"
    } else {
        "within it"
    };
    format!(
        "{sign}{} ± {} ({verdict})",
        fixed(d, decimals),
        fixed(w, decimals)
    )
}

/// Eq 3.18 at the point's means of `u3` and `a_spike` with `constants` (k, K_a, a_crit),
/// or the mean of `over` over it; `—` without the constants, a point, or (for `over`) a
/// non-zero eq 3.18.
fn eq_3_18_cell(
    at: &At,
    u3: &str,
    a_spike: &str,
    constants: Option<[f64; 3]>,
    over: &Option<String>,
    decimals: usize,
) -> Result<String, String> {
    let (Some([k, k_a, a_crit]), Some(u), Some(a)) = (constants, at.here(u3), at.here(a_spike))
    else {
        return Ok(MISSING.into());
    };
    let q =
        modified_bailard(k, u.mean, a.mean, k_a, a_crit).map_err(|e| format!("eq_3_18: {e}"))?;
    Ok(match over {
        None => fixed(q, decimals),
        Some(y) => match at.here(y) {
            Some(p) if q != 0.0 => fixed(p.mean / q, decimals),
            _ => MISSING.into(),
        },
    })
}

/// One cell; an error only for a value the table cannot use (a non-numeric x for a closed
/// form, a slope eq 4.13 refuses).
fn cell(
    c: &PointCell,
    at: &At,
    seed: &[SeedValue],
    fitted: Option<[f64; 3]>,
) -> Result<String, String> {
    let missing = || MISSING.to_string();
    Ok(match c {
        PointCell::Group { suffix } => format!("{}{suffix}", at.group),
        PointCell::X { suffix } => format!("{}{suffix}", at.x),
        PointCell::Mean {
            y,
            decimals,
            magnitude,
        } => at
            .here(y)
            .map_or_else(missing, |p| fixed(signed(p.mean, *magnitude), *decimals)),
        PointCell::MeanCiN {
            y,
            decimals,
            magnitude,
        } => at.here(y).map_or_else(missing, |p| {
            mean_ci_n(
                signed(p.mean, *magnitude),
                p.ci95,
                p.values.len(),
                *decimals,
            )
        }),
        PointCell::OverFlat { y, decimals } => match (at.here(y), at.flat(y)) {
            (Some(p), Some(f)) => fixed(p.mean / f.mean, *decimals),
            _ => missing(),
        },
        PointCell::PairedOverFlat { y, decimals } => paired_cell(at.here(y), at.flat(y), *decimals),
        PointCell::DifferenceFromFlat { y, decimals } => match (at.here(y), at.flat(y)) {
            (Some(p), Some(f)) if p.x != f.x => difference_cell(p, f, *decimals),
            _ => missing(),
        },
        PointCell::Eq413Onset {
            y,
            decimals,
            magnitude,
            repose_deg,
        } => match at.flat(y) {
            Some(f) => {
                let beta: f64 =
                    at.x.parse()
                        .map_err(|_| format!("x = {:?} is not a number", at.x))?;
                let u = f.mean * onset_ratio(beta, *repose_deg)?;
                fixed(signed(u, *magnitude), *decimals)
            }
            None => missing(),
        },
        PointCell::Eq318 {
            u3,
            a_spike,
            k,
            k_a,
            a_crit,
            over,
            decimals,
        } => eq_3_18_cell(at, u3, a_spike, Some([*k, *k_a, *a_crit]), over, *decimals)?,
        PointCell::Eq318Fitted {
            u3,
            a_spike,
            over,
            decimals,
            ..
        } => eq_3_18_cell(at, u3, a_spike, fitted, over, *decimals)?,
        PointCell::Seed {
            quantity,
            decimals,
            magnitude,
        } => match seed_at(seed, quantity, at.group, at.x) {
            Some(s) => match decimals {
                Some(d) => {
                    let v: f64 = s.value.parse().map_err(|_| {
                        format!(
                            "seed {quantity} = {:?} is not a number (its column gives decimals)",
                            s.value
                        )
                    })?;
                    fixed(signed(v, *magnitude), *d)
                }
                None => s.value.clone(),
            },
            None => missing(),
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::figure::testing::point;

    /// Two groups; group 90 has an onset (a negative, offshore velocity) at β = 0 and 10.
    fn summaries() -> Summaries {
        let onset = vec![(
            "90".to_string(),
            vec![
                point("0", &[("b=0,seed=1", -0.8), ("b=0,seed=2", -0.6)]),
                point("10", &[("b=10,seed=1", -0.6), ("b=10,seed=2", -0.6)]),
            ],
        )];
        let mut s = Summaries::new();
        s.insert("onset".into(), onset);
        s
    }

    fn at<'a>(s: &'a Summaries, group: &'a str, x: &'a str) -> At<'a> {
        At {
            group,
            x,
            flat: 0.0,
            summaries: s,
        }
    }

    /// By hand: at β = 10 the mean onset is −0.6 (|u| 0.600), the flat mean −0.7, so over
    /// the flat 0.857; per seed 0.6/0.8 = 0.75 and 0.6/0.6 = 1, mean 0.875 with half-width
    /// 12.706 × 0.17678 / √2 = 1.588; a group without the column gives `—`.
    #[test]
    fn cells_read_the_point_and_the_flat_case_of_its_group() {
        let s = summaries();
        let here = at(&s, "90", "10");
        let y = || "onset".to_string();
        let run = |c: PointCell| cell(&c, &here, &[], None).unwrap();
        assert_eq!(
            run(PointCell::MeanCiN {
                y: y(),
                decimals: 3,
                magnitude: true
            }),
            "0.600 ± 0.000 (2)"
        );
        assert_eq!(
            run(PointCell::OverFlat {
                y: y(),
                decimals: 3
            }),
            "0.857"
        );
        assert_eq!(
            run(PointCell::PairedOverFlat {
                y: y(),
                decimals: 3
            }),
            "0.875 ± 1.588"
        );
        let elsewhere = at(&s, "0", "10");
        let c = PointCell::Mean {
            y: y(),
            decimals: 3,
            magnitude: false,
        };
        assert_eq!(cell(&c, &elsewhere, &[], None).unwrap(), "—");
    }

    /// By hand: at β = 10 the mean −0.6 (no scatter) less the flat mean −0.7 is +0.1, and
    /// the flat's half-width 12.706 × 0.1 = 1.2706 is the difference's, so it is within it;
    /// with the flat's half-width narrowed below 0.1 it is beyond it; at β = 0 `—`.
    #[test]
    fn a_difference_from_the_flat_case_carries_both_intervals() {
        let s = summaries();
        let c = PointCell::DifferenceFromFlat {
            y: "onset".into(),
            decimals: 3,
        };
        assert_eq!(
            cell(&c, &at(&s, "90", "10"), &[], None).unwrap(),
            "+0.100 ± 1.271 (within it)"
        );
        assert_eq!(cell(&c, &at(&s, "90", "0"), &[], None).unwrap(), "—");
        let (p, mut f) = (point("10", &[("a", -0.6)]), point("0", &[("b", -0.7)]));
        f.ci95 = Some(0.05);
        assert_eq!(difference_cell(&f, &p, 2), "-0.10 ± 0.05 (beyond it)");
    }

    /// Eq 4.13 at α = 0: u_c/u_c0 = √(cos β (1 − tan β / tan Φ)) at β, since eq 4.13 is
    /// written for offshore flow, which runs down a slope β > 0 (and √(cos β (1 + tan β /
    /// tan Φ)) at −β). Seed §4.4.5.1, Φ ≈ 26°: "approximately a 22% reduction (16%
    /// increase)" at β = 10° (−10°); by hand 0.79295 and 1.15795, i.e. −20.7 % and +15.8 %,
    /// within 1.5 points of the seed's rounded words.
    #[test]
    fn the_onset_ratio_is_eq_4_13s_square_root() {
        let (up, down) = (
            onset_ratio(10.0, 26.0).unwrap(),
            onset_ratio(-10.0, 26.0).unwrap(),
        );
        let (b, phi) = (10f64.to_radians(), 26f64.to_radians());
        let lowered = (b.cos() * (1.0 - b.tan() / phi.tan())).sqrt();
        let raised = (b.cos() * (1.0 + b.tan() / phi.tan())).sqrt();
        assert!((up - lowered).abs() < 1e-12, "{up} {lowered}");
        assert!((down - raised).abs() < 1e-12, "{down} {raised}");
        assert!(
            (up - 0.79295).abs() < 1e-5 && (down - 1.15795).abs() < 1e-5,
            "{up} {down}"
        );
        assert!((1.0 - up - 0.22).abs() < 0.015 && (down - 1.0 - 0.16).abs() < 0.015);
        let s = summaries();
        let c = PointCell::Eq413Onset {
            y: "onset".into(),
            decimals: 4,
            magnitude: true,
            repose_deg: 26.0,
        };
        assert_eq!(
            cell(&c, &at(&s, "90", "10"), &[], None).unwrap(),
            fixed(0.7 * up, 4)
        );
    }

    /// By hand, eq 3.18 with the seed's constants at ⟨u³⟩ = 0.05 and a_spike = 2:
    /// 0.8 · 0.05 + 0.07 · (2 − 1) = 0.11; a net flux of 0.055 is 0.5 of it. Without
    /// constants (a fit not yet possible) the cell is `—`, and so is a ratio to an eq 3.18
    /// of zero (a_spike below a_crit, ⟨u³⟩ = 0).
    #[test]
    fn eq_3_18_cells_give_the_value_or_the_ratio_to_it() {
        let mut s = Summaries::new();
        for (y, v) in [("u3", 0.05), ("a", 2.0), ("q", 0.055), ("zero", 0.0)] {
            s.insert(
                y.into(),
                vec![("90".to_string(), vec![point("0", &[("r", v)])])],
            );
        }
        let here = At {
            group: "90",
            x: "0",
            flat: 0.0,
            summaries: &s,
        };
        let seed = Some([0.8, 0.07, 1.0]);
        let over = |y: &str| Some(y.to_string());
        assert_eq!(
            eq_3_18_cell(&here, "u3", "a", seed, &None, 4).unwrap(),
            "0.1100"
        );
        assert_eq!(
            eq_3_18_cell(&here, "u3", "a", seed, &over("q"), 3).unwrap(),
            "0.500"
        );
        assert_eq!(eq_3_18_cell(&here, "u3", "a", None, &None, 4).unwrap(), "—");
        assert_eq!(
            eq_3_18_cell(&here, "zero", "zero", seed, &over("q"), 3).unwrap(),
            "—"
        );
    }

    /// A seed row with no group fits every group; x matches as a number ("10.0" is 10).
    #[test]
    fn seed_values_match_their_group_and_x() {
        let seed = vec![
            SeedValue {
                section: "§4.4.5.1".into(),
                quantity: "onset".into(),
                group: Some(90.0),
                x: Some(10.0),
                value: "-0.64".into(),
            },
            SeedValue {
                section: "§4.3.2.3".into(),
                quantity: "peak".into(),
                group: None,
                x: Some(10.0),
                value: "0.75".into(),
            },
        ];
        assert_eq!(
            seed_at(&seed, "onset", "90", "10.0").unwrap().value,
            "-0.64"
        );
        assert!(seed_at(&seed, "onset", "0", "10").is_none());
        assert_eq!(seed_at(&seed, "peak", "45", "10").unwrap().value, "0.75");
        let s = summaries();
        let c = |decimals| PointCell::Seed {
            quantity: "onset".into(),
            decimals,
            magnitude: true,
        };
        assert_eq!(
            cell(&c(Some(3)), &at(&s, "90", "10"), &seed, None).unwrap(),
            "0.640"
        );
        assert_eq!(
            cell(&c(None), &at(&s, "90", "10"), &seed, None).unwrap(),
            "-0.64"
        );
    }
}
