//! `surfdem campaign --summarise DIR… --x KEY --y COLUMN [--period N]`: the mean of a
//! results.csv column over seeds at each value of a swept key, with its 95 % confidence
//! interval (spec/campaign.md).
//!
//! A run contributes the mean of `y` over its non-transient periods (the seed reports
//! the second period; the first is transient), or its period N alone (transient or not:
//! King's single pulse from rest is period 0); runs at the same `x` (other axes pooled,
//! so sweep only `x` and seeds for a clean curve) give n values, their mean m, sample
//! standard deviation s and CI half-width t(0.975, n − 1) s / √n. Several folders pool
//! their runs (repeats of one setting run in separate campaigns); a run name in two of
//! them is refused.
//!
//! The seed's half-period protocol (§3.3.2; spec/wave-statistics.md): y =
//! `half_period_transport_kg_m` takes every period (its counting already drops the run's
//! first half period) unless `--period` names one, and weights each period by its
//! `counted_half_periods`, so a run contributes the mean over its counted half periods.

use super::expand::CampaignError;
use crate::observe::fit::{Crossing, Eq318Fit, FitError};
use crate::observe::stats::{mean_ci, t975};
use std::collections::BTreeMap;
use std::path::Path;

/// What a summary reads: results.csv of `dirs` (pooled), the swept key `x`, the column
/// `y`, an optional second key `group`, and one period (or the non-transient ones).
#[derive(Clone, Copy, Debug)]
pub struct Query<'a> {
    pub dirs: &'a [&'a Path],
    pub x: &'a str,
    pub y: &'a str,
    pub group: Option<&'a str>,
    pub period: Option<usize>,
}

/// One point of a summary: the runs at one value of the swept key.
#[derive(Debug, Clone)]
pub struct Point {
    /// The swept value as results.csv spells it.
    pub x: String,
    /// Each run's mean of `y` over the periods taken.
    pub values: Vec<f64>,
    /// The runs' names, in the order of `values`.
    pub runs: Vec<String>,
    pub mean: f64,
    /// The 95 % half-width; `None` for one run.
    pub ci95: Option<f64>,
}

/// The points of `y` against `x` from the runs of several campaign folders (over their
/// non-transient periods or over period `period` alone), one list per value of the
/// `group` column (one list, named "", without a group); each list sorted by x and the
/// lists by group value, numerically where the values are numbers (`surfdem plot
/// --group`). With x = `period` ([`PERIOD_COLUMN`]) a point per period: each run's value at
/// each of its periods, the transient ones too (unless `period` picks one).
pub fn grouped(q: &Query) -> Result<Vec<(String, Vec<Point>)>, CampaignError> {
    // Per run: its folder, group, x and the y of its periods.
    let mut runs: BTreeMap<String, Run> = BTreeMap::new();
    for d in 0..q.dirs.len() {
        read_runs(q, d, &mut runs)?;
    }
    // group → x → (the runs' values, their names).
    type Runs = (Vec<f64>, Vec<String>);
    let mut groups: BTreeMap<String, BTreeMap<String, Runs>> = BTreeMap::new();
    for (name, r) in runs {
        let (values, names) = groups.entry(r.group).or_default().entry(r.x).or_default();
        let weight: f64 = r.y.iter().map(|(_, w)| w).sum();
        values.push(r.y.iter().map(|(v, w)| v * w).sum::<f64>() / weight);
        names.push(name);
    }
    let numeric = |s: &str| s.parse::<f64>().unwrap_or(f64::NAN);
    let mut out: Vec<(String, Vec<Point>)> = groups
        .into_iter()
        .map(|(g, points)| {
            let mut points: Vec<Point> = points
                .into_iter()
                .map(|(xv, (values, runs))| {
                    let (mean, ci95) = mean_ci(&values);
                    Point {
                        x: xv,
                        values,
                        runs,
                        mean,
                        ci95,
                    }
                })
                .collect();
            points.sort_by(|a, b| numeric(&a.x).total_cmp(&numeric(&b.x)));
            (g, points)
        })
        .collect();
    out.sort_by(|a, b| numeric(&a.0).total_cmp(&numeric(&b.0)).then(a.0.cmp(&b.0)));
    Ok(out)
}

/// The summary as JSON: the folders' results, the keys, and per point its x (and group),
/// n, mean, 95 % half-width (null for one run) and the runs' values.
pub fn to_json(q: &Query, groups: &[(String, Vec<Point>)]) -> serde_json::Value {
    let Query {
        dirs,
        x,
        y,
        group,
        period,
    } = *q;
    let points: Vec<serde_json::Value> = groups
        .iter()
        .flat_map(|(g, points)| points.iter().map(move |p| (g, p)))
        .map(|(g, p)| {
            let mut v = serde_json::json!({ "x": p.x, "n": p.values.len(), "mean": p.mean, "ci95": p.ci95, "values": p.values });
            if group.is_some() {
                v["group"] = serde_json::json!(g);
            }
            v
        })
        .collect();
    let results: Vec<String> = dirs
        .iter()
        .map(|d| d.join("results.csv").display().to_string())
        .collect();
    serde_json::json!({
        "results": if results.len() == 1 { serde_json::json!(results[0]) } else { serde_json::json!(results) },
        "x": x,
        "y": y,
        "group": group,
        "period": period,
        "points": points,
    })
}

/// A summary table (`--table FILE`, e.g. a figure's summary.csv): one row per point with
/// the group value (when grouped), x, tan x when the x key is an angle in degrees (its name
/// ends in `_deg`: the seed plots slopes as tan β), the mean, the 95 % half-width (empty
/// for one run) and n. Headers are the keys' last dotted segments, `tan_<stem>`,
/// `<y>_mean`, `<y>_ci95` and `n`, unless `columns` renames them all.
pub fn write_table(
    path: &Path,
    q: &Query,
    groups: &[(String, Vec<Point>)],
    columns: Option<&[String]>,
) -> Result<(), CampaignError> {
    let Query { x, y, group, .. } = *q;
    let err = |m: String| CampaignError {
        file: path.display().to_string(),
        message: m,
    };
    let last = |key: &str| key.rsplit('.').next().unwrap_or(key).to_string();
    let angle = angle_stem(x);
    let mut header: Vec<String> = group.map(last).into_iter().collect();
    header.push(last(x));
    header.extend(angle.iter().map(|stem| format!("tan_{stem}")));
    header.extend([format!("{y}_mean"), format!("{y}_ci95"), "n".into()]);
    if let Some(names) = columns {
        if names.len() != header.len() {
            return Err(err(format!(
                "--columns has {} names; the table has {} columns ({})",
                names.len(),
                header.len(),
                header.join(",")
            )));
        }
        header = names.to_vec();
    }
    let mut w = csv::Writer::from_writer(Vec::new());
    let io = |e: csv::Error| err(e.to_string());
    w.write_record(&header).map_err(io)?;
    for (g, points) in groups {
        for p in points {
            let mut row: Vec<String> = group.map(|_| g.clone()).into_iter().collect();
            row.push(p.x.clone());
            if angle.is_some() {
                row.push(abscissa(p, x, true).map_err(err)?.to_string());
            }
            row.push(p.mean.to_string());
            row.push(p.ci95.map_or(String::new(), |c| c.to_string()));
            row.push(p.values.len().to_string());
            w.write_record(&row).map_err(io)?;
        }
    }
    let bytes = w.into_inner().map_err(|e| err(e.to_string()))?;
    crate::io::write_atomic(path, bytes).map_err(|e| err(e.to_string()))
}

/// One run as the summaries see it.
struct Run {
    /// Index of its folder in `dirs`.
    dir: usize,
    group: String,
    x: String,
    /// The periods' values of y and their weights (1, or the counted half periods).
    y: Vec<(f64, f64)>,
}

/// The period column: as x, a point per period ([`grouped`]).
pub const PERIOD_COLUMN: &str = "period";

/// The y column whose periods are weighted by their counted half periods.
const HALF_PERIOD_COLUMN: &str = "half_period_transport_kg_m";

/// Reads the runs of `dirs[d]/results.csv` into `runs` (see [`grouped`]).
fn read_runs(q: &Query, d: usize, runs: &mut BTreeMap<String, Run>) -> Result<(), CampaignError> {
    let Query {
        dirs,
        x,
        y,
        group,
        period,
    } = *q;
    let path = dirs[d].join("results.csv");
    let err = |m: String| CampaignError {
        file: path.display().to_string(),
        message: m,
    };
    let mut reader = csv::Reader::from_path(&path).map_err(|e| err(e.to_string()))?;
    let header = reader.headers().map_err(|e| err(e.to_string()))?.clone();
    let col = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            let names: Vec<&str> = header.iter().collect();
            err(format!("no column {name:?}: allowed {}", names.join(", ")))
        })
    };
    let (cx, cy, cname) = (col(x)?, col(y)?, col("name")?);
    let (ctrans, cperiod) = (col("transient")?, col("period")?);
    let cweight = if y == HALF_PERIOD_COLUMN {
        Some(col("counted_half_periods")?)
    } else {
        None
    };
    // A group key this folder did not sweep is read from each run's scene (its value there,
    // defaults included), so a campaign at the base value pools with one that swept it.
    let cgroup = match group {
        Some(g) if header.iter().any(|h| h == g) => Some(col(g)?),
        _ => None,
    };
    // x = "period": a point per period, each (run, period) its own value, the transient
    // periods too (how a run settles over its periods: issue 35's sorting).
    let per_period = x == PERIOD_COLUMN;
    for (k, rec) in reader.records().enumerate() {
        let rec = rec.map_err(|e| err(e.to_string()))?;
        let wanted = match period {
            Some(p) => rec[cperiod].parse::<usize>().ok() == Some(p),
            None => per_period || cweight.is_some() || &rec[ctrans] != "true",
        };
        if !wanted || rec[cy].is_empty() {
            continue;
        }
        let v: f64 = rec[cy].parse().map_err(|_| {
            err(format!(
                "row {}: {y} = {:?} is not a number",
                k + 2,
                &rec[cy]
            ))
        })?;
        use std::collections::btree_map::Entry;
        let key = if per_period {
            format!("{} (period {})", &rec[cname], &rec[cperiod])
        } else {
            rec[cname].to_string()
        };
        let entry = match runs.entry(key) {
            Entry::Occupied(e) => e.into_mut(),
            // A run's group (read from its scene when the folder did not sweep the key) once.
            Entry::Vacant(e) => {
                let group_value = match (group, cgroup) {
                    (_, Some(c)) => rec[c].to_string(),
                    (Some(key), None) => scene_value(dirs[d], &rec[cname], key).map_err(|why| {
                        let names: Vec<&str> = header.iter().collect();
                        err(format!(
                            "no column {key:?} (allowed {}), and not from the run's scene: {why}",
                            names.join(", ")
                        ))
                    })?,
                    (None, None) => String::new(),
                };
                e.insert(Run {
                    dir: d,
                    group: group_value,
                    x: rec[cx].to_string(),
                    y: Vec::new(),
                })
            }
        };
        if entry.dir != d {
            return Err(err(format!(
                "run {:?} is also in {}: pool folders of different runs",
                &rec[cname],
                dirs[entry.dir].display()
            )));
        }
        let weight = match cweight {
            Some(c) => rec[c].parse::<f64>().map_err(|_| {
                err(format!(
                    "row {}: counted_half_periods = {:?} is not a number",
                    k + 2,
                    &rec[c]
                ))
            })?,
            None => 1.0,
        };
        entry.y.push((v, weight));
    }
    Ok(())
}

/// The value of dotted `key` in run `name`'s scene (`dir/runs/name/scene.toml`), defaults
/// included, as results.csv would spell it.
fn scene_value(dir: &Path, name: &str, key: &str) -> Result<String, String> {
    let path = dir.join("runs").join(name).join("scene.toml");
    let scene = crate::scene::load::load(&path).map_err(|e| e.to_string())?;
    let mut node = toml::Value::try_from(&scene.file).map_err(|e| e.to_string())?;
    for part in key.split('.') {
        node = node
            .get(part)
            .cloned()
            .ok_or_else(|| format!("{} has no key {key:?}", path.display()))?;
    }
    Ok(super::expand::value_text(&node))
}

/// Which fit `--fit` adds to a summary, by the names of [`FitKind::NAMES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitKind {
    /// Per group, the line through every run's (x, y) and where it crosses y = 0, with
    /// its 95 % interval; an angle key (`_deg`) is fitted against its tangent (a local
    /// equilibrium slope, seed Fig. 2.3).
    ZeroCrossing,
    /// Eq 3.18 through every run's (⟨u³⟩, a_spike, y): k, K_a, a_crit with 95 % intervals
    /// (seed Fig. 3.8).
    Eq318,
    /// Eq 4.2 through every run's (α, y) with α an angle key in degrees: the line through
    /// the origin y = k α, α in radians, per group and over all runs (k from the
    /// transverse fraction q_t/q_c, seed Fig. 4.4 bottom).
    Eq42,
    /// Ribberink's form Φ = m (θ′ − θc)^1.65 of the Fig. 3.3 stand-in (King's pulse,
    /// `theory::quasi_steady::king_ribberink_transport`) through each group's point means
    /// against U_max (x a `…u_max_m_s` key): θc and m of least relative rms
    /// (`observe::fit::scaled_threshold`, θc in 0.02–0.30), and θc with m held at 11.
    Ribberink,
}

impl FitKind {
    /// Each fit with the name `--fit` takes.
    pub const NAMES: [(&'static str, FitKind); 4] = [
        ("zero-crossing", FitKind::ZeroCrossing),
        ("eq-3.18", FitKind::Eq318),
        ("eq-4.2", FitKind::Eq42),
        ("ribberink", FitKind::Ribberink),
    ];
}

impl std::str::FromStr for FitKind {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        let names: Vec<&str> = Self::NAMES.iter().map(|(n, _)| *n).collect();
        Self::NAMES
            .iter()
            .find(|(n, _)| *n == s)
            .map(|(_, k)| *k)
            .ok_or_else(|| format!("unknown fit {s:?}: allowed {}", names.join(", ")))
    }
}

/// The `--fit` of a summary's points (the runs' values, all groups for eq 3.18).
pub fn fit(
    kind: FitKind,
    q: &Query,
    groups: &[(String, Vec<Point>)],
) -> Result<serde_json::Value, CampaignError> {
    let Query { dirs, x, y, .. } = *q;
    let failed = |e: FitError| CampaignError {
        file: dirs[0].join("results.csv").display().to_string(),
        message: format!("--fit: {e}"),
    };
    let with_ci = |value: f64, se: f64, dof: usize| {
        serde_json::json!({"value": value, "standard_error": se,
                           "ci95": t975(dof).map(|t| t * se)})
    };
    let bad_x = |m: String| CampaignError {
        file: dirs[0].join("results.csv").display().to_string(),
        message: format!("--fit: {m}"),
    };
    match kind {
        FitKind::ZeroCrossing => {
            let angle = angle_stem(x).is_some();
            let mut out = Vec::new();
            for (g, points) in groups {
                let c = group_crossing(points, x).map_err(bad_x)?;
                let brackets: Vec<serde_json::Value> = c
                    .brackets
                    .iter()
                    .map(|b| {
                        let mut v =
                            serde_json::json!({"between": [b.between.0, b.between.1], "x0": b.x0});
                        if angle {
                            v["x0_deg"] = serde_json::json!(b.x0.atan().to_degrees());
                        }
                        v
                    })
                    .collect();
                // A group of a campaign still running may not have 3 runs yet: it is
                // listed without a line rather than failing the other groups' fits.
                let line = match c.line {
                    Err(e @ FitError::TooFewPoints { .. }) => {
                        let skipped = e.to_string();
                        out.push(serde_json::json!({"group": g, "n": c.n,
                                                    "skipped": skipped, "brackets": brackets}));
                        continue;
                    }
                    l => l.map_err(failed)?,
                };
                let mut v = serde_json::json!({
                    "group": g,
                    "intercept": line.line.intercept,
                    "slope": line.line.slope,
                    "x0": with_ci(line.x0, line.standard_error, line.dof),
                    "n": c.n,
                    "brackets": brackets,
                });
                if angle {
                    v["x0_deg"] = serde_json::json!(line.x0.atan().to_degrees());
                    v["x0_deg_interval"] = serde_json::json!(crossing_interval(&line)
                        .map(|(lo, hi)| [lo.atan().to_degrees(), hi.atan().to_degrees()]));
                }
                out.push(v);
            }
            Ok(
                serde_json::json!({"kind": "zero-crossing", "against": if angle { "tan" } else { "value" }, "lines": out}),
            )
        }
        FitKind::Eq318 => {
            let (f, runs) = eq_3_18_fit(q, groups)?;
            let f = f.map_err(failed)?;
            Ok(serde_json::json!({
                "kind": "eq-3.18",
                "y": y,
                "runs": runs,
                "k": with_ci(f.k, f.standard_errors[0], f.dof),
                "k_a": with_ci(f.k_a, f.standard_errors[1], f.dof),
                "a_crit": with_ci(f.a_crit, f.standard_errors[2], f.dof),
            }))
        }
        FitKind::Eq42 => {
            if angle_stem(x).is_none() {
                return Err(bad_x(format!(
                    "eq-4.2 needs an angle key in degrees (…_deg), not {x}"
                )));
            }
            let through_origin = |points: &[&Point]| -> Result<serde_json::Value, CampaignError> {
                let f = eq_4_2_fit(points, x).map_err(|e| match e {
                    Eq42Error::X(m) => bad_x(m),
                    Eq42Error::Fit(e) => failed(e),
                })?;
                Ok(serde_json::json!({
                    "k": with_ci(f.k, f.standard_error, f.dof),
                    "n": f.n,
                }))
            };
            let mut lines = Vec::new();
            for (g, points) in groups {
                let mut v = through_origin(&points.iter().collect::<Vec<_>>())?;
                v["group"] = serde_json::json!(g);
                lines.push(v);
            }
            let all: Vec<&Point> = groups.iter().flat_map(|(_, ps)| ps).collect();
            Ok(serde_json::json!({
                "kind": "eq-4.2",
                "y": y,
                "lines": lines,
                "all": through_origin(&all)?,
            }))
        }
        FitKind::Ribberink => {
            let mut lines = Vec::new();
            for (g, points) in groups {
                let f = ribberink_means_fit(points, x).map_err(|e| match e {
                    RibberinkError::X(m) => bad_x(m),
                    RibberinkError::Fit(e) => failed(e),
                })?;
                lines.push(serde_json::json!({
                    "group": g,
                    "u_max_m_s": f.u_max_m_s,
                    "best": {"theta_c": f.best.threshold, "m": RIBBERINK_M * f.best.scale,
                             "relative_rms": f.best.relative_rms,
                             "runs_over_fit": f.best.data_over_fit},
                    "m_11": {"theta_c": f.m_11.threshold, "relative_rms": f.m_11.relative_rms},
                }));
            }
            Ok(serde_json::json!({"kind": "ribberink", "y": y, "lines": lines}))
        }
    }
}

/// Ribberink's (1998) coefficient m of Φ = m (θ′ − θc)^1.65.
pub const RIBBERINK_M: f64 = 11.0;

/// Ribberink's form fitted to the point means at each U_max ([`FitKind::Ribberink`]):
/// θc and m = 11 · scale both free (`best`), and θc alone with m = 11 (`m_11`).
pub struct RibberinkFit {
    pub u_max_m_s: Vec<f64>,
    pub best: crate::observe::fit::ScaledThreshold,
    pub m_11: crate::observe::fit::ScaledThreshold,
}

/// Why [`ribberink_means_fit`] failed: the x key or a value is not a U_max, or the fit.
#[derive(Debug)]
pub enum RibberinkError {
    X(String),
    Fit(FitError),
}

/// [`RibberinkFit`] of the means of `points`, x a U_max key (…u_max_m_s).
pub fn ribberink_means_fit(points: &[Point], x: &str) -> Result<RibberinkFit, RibberinkError> {
    if !x.ends_with("u_max_m_s") {
        return Err(RibberinkError::X(format!(
            "ribberink needs a U_max key (…u_max_m_s), not {x}"
        )));
    }
    let u: Vec<f64> = points
        .iter()
        .map(|p| abscissa(p, x, false))
        .collect::<Result<_, _>>()
        .map_err(RibberinkError::X)?;
    let means: Vec<f64> = points.iter().map(|p| p.mean).collect();
    let f = |scale| ribberink_fit(&u, &means, scale).map_err(RibberinkError::Fit);
    Ok(RibberinkFit {
        best: f(None)?,
        m_11: f(Some(1.0))?,
        u_max_m_s: u,
    })
}

/// Ribberink's form on the means `y` at `u_max`: θc in 0.02–0.30 (the range of
/// thresholds the seed and Ribberink discuss, 0.05 inside it), m = 11 · scale.
fn ribberink_fit(
    u_max: &[f64],
    y: &[f64],
    scale: Option<f64>,
) -> Result<crate::observe::fit::ScaledThreshold, FitError> {
    use crate::theory::quasi_steady::king_ribberink_transport;
    crate::observe::fit::scaled_threshold(y, (0.02, 0.30), scale, |theta_c| {
        u_max
            .iter()
            .map(|&u| king_ribberink_transport(u, theta_c).map_err(|e| e.to_string()))
            .collect()
    })
}

/// Eq 3.18 fitted to every run of the points (all groups), each run's y joined by its name
/// to its `mean_u_cubed_m3_s3` and `a_spike_m_s2` over the same periods; with the number
/// of runs fitted.
pub fn eq_3_18_fit(
    q: &Query,
    groups: &[(String, Vec<Point>)],
) -> Result<(Result<Eq318Fit, FitError>, usize), CampaignError> {
    let by_run = |c: &str| -> Result<BTreeMap<String, f64>, CampaignError> {
        Ok(grouped(&Query { y: c, ..*q })?
            .into_iter()
            .flat_map(|(_, ps)| ps)
            .flat_map(|p| p.runs.into_iter().zip(p.values))
            .collect())
    };
    let (u3_of, a_of) = (by_run("mean_u_cubed_m3_s3")?, by_run("a_spike_m_s2")?);
    let (mut u3, mut a, mut flux) = (Vec::new(), Vec::new(), Vec::new());
    for p in groups.iter().flat_map(|(_, ps)| ps) {
        for (run, &value) in p.runs.iter().zip(&p.values) {
            if let (Some(&u), Some(&s)) = (u3_of.get(run), a_of.get(run)) {
                u3.push(u);
                a.push(s);
                flux.push(value);
            }
        }
    }
    Ok((crate::observe::fit::eq_3_18(&u3, &a, &flux), flux.len()))
}

/// The stem of an angle key in degrees (its last dotted segment ends in `_deg`): the
/// seed plots bed slopes against their tangent.
/// Eq 4.2's q_t / q_c = k α (α in radians), fitted through the origin over every run of
/// `points` (x an angle key in degrees): k, its standard error and degrees of freedom, and
/// the runs fitted.
pub struct Eq42Fit {
    pub k: f64,
    pub standard_error: f64,
    pub dof: usize,
    pub n: usize,
}

/// Why eq 4.2 could not be fitted: an x that is not a number, or the fit itself.
pub enum Eq42Error {
    X(String),
    Fit(FitError),
}

/// Eq 4.2 (the seed's q_t = 0.5 α q_c) through the origin over the runs of `points`.
pub fn eq_4_2_fit(points: &[&Point], x: &str) -> Result<Eq42Fit, Eq42Error> {
    let (mut alpha, mut ys) = (Vec::new(), Vec::new());
    for p in points {
        let a = abscissa(p, x, false).map_err(Eq42Error::X)?.to_radians();
        alpha.extend(std::iter::repeat_n(a, p.values.len()));
        ys.extend(&p.values);
    }
    let e = crate::observe::fit::estimate(&[&alpha], &ys).map_err(Eq42Error::Fit)?;
    Ok(Eq42Fit {
        k: e.coefficients[0],
        standard_error: e.standard_error(0),
        dof: e.dof,
        n: ys.len(),
    })
}

fn angle_stem(key: &str) -> Option<String> {
    let last = key.rsplit('.').next().unwrap_or(key);
    last.strip_suffix("_deg").map(str::to_string)
}

/// A point's x as a number, its tangent when `tangent` (an angle in degrees).
fn abscissa(p: &Point, x: &str, tangent: bool) -> Result<f64, String> {
    let v: f64 =
        p.x.parse()
            .map_err(|_| format!("{x} = {:?} is not a number", p.x))?;
    Ok(if tangent { v.to_radians().tan() } else { v })
}

/// One group's zero crossing ([`FitKind::ZeroCrossing`]): the least-squares line through
/// every run's (x, y), x the tangent of an angle key (`_deg`), and the brackets where the
/// point means change sign.
#[derive(Debug, PartialEq)]
pub struct GroupCrossing {
    /// The runs fitted.
    pub n: usize,
    /// The line and its crossing; an error with fewer than 3 runs or all x equal.
    pub line: Result<Crossing, FitError>,
    pub brackets: Vec<Bracket>,
}

/// A crossing between two neighbouring x values (as results.csv spells them) whose point
/// means change sign, interpolated linearly in the abscissa (tan x for an angle).
#[derive(Debug, Clone, PartialEq)]
pub struct Bracket {
    pub between: (String, String),
    pub x0: f64,
}

/// The zero crossing of one group's points against x (its tangent for an angle key).
pub fn group_crossing(points: &[Point], x: &str) -> Result<GroupCrossing, String> {
    let angle = angle_stem(x).is_some();
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for p in points {
        let xv = abscissa(p, x, angle)?;
        xs.extend(std::iter::repeat_n(xv, p.values.len()));
        ys.extend(&p.values);
    }
    Ok(GroupCrossing {
        n: xs.len(),
        line: crate::observe::fit::zero_crossing(&xs, &ys),
        brackets: brackets(points, x, angle)?,
    })
}

/// The crossing's 95 % interval x0 ± t(0.975, dof) se; `None` without degrees of freedom.
pub fn crossing_interval(c: &Crossing) -> Option<(f64, f64)> {
    t975(c.dof).map(|t| (c.x0 - t * c.standard_error, c.x0 + t * c.standard_error))
}

/// Whether `key` is an angle in degrees (its last dotted segment ends in `_deg`), which the
/// crossings fit against its tangent.
pub fn is_angle(key: &str) -> bool {
    angle_stem(key).is_some()
}

/// Where the point means change sign between neighbouring x values (sorted), each
/// crossing by linear interpolation in the abscissa (tan x for an angle), with the bracket
/// it lies in: a crossing that assumes no line beyond the two points around it.
fn brackets(points: &[Point], x: &str, angle: bool) -> Result<Vec<Bracket>, String> {
    let mut out = Vec::new();
    for pair in points.windows(2) {
        let (m0, m1) = (pair[0].mean, pair[1].mean);
        if (m0 < 0.0) == (m1 < 0.0) {
            continue;
        }
        let (a0, a1) = (abscissa(&pair[0], x, angle)?, abscissa(&pair[1], x, angle)?);
        out.push(Bracket {
            between: (pair[0].x.clone(), pair[1].x.clone()),
            x0: a0 - m0 * (a1 - a0) / (m1 - m0),
        });
    }
    Ok(out)
}

/// The groups with only the points whose x lies in [lo, hi] (`--fit-x-range`: a fit over
/// the range where a law is said to hold, e.g. |β| ≤ 7° in seed Fig. 2.3).
pub fn within(
    groups: &[(String, Vec<Point>)],
    x: &str,
    (lo, hi): (f64, f64),
) -> Result<Vec<(String, Vec<Point>)>, String> {
    let mut out = Vec::new();
    for (g, points) in groups {
        let mut kept = Vec::new();
        for p in points {
            if (lo..=hi).contains(&abscissa(p, x, false)?) {
                kept.push(p.clone());
            }
        }
        out.push((g.clone(), kept));
    }
    Ok(out)
}
