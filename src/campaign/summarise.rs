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

use super::expand::CampaignError;
use std::collections::BTreeMap;
use std::path::Path;

/// Two-sided 95 % Student t quantiles t(0.975, ν) for ν = 1..=30 (e.g. Abramowitz &
/// Stegun 1964, table 26.10); beyond 30 the normal value 1.96 is used.
const T975: [f64; 30] = [
    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
    2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
    2.052, 2.048, 2.045, 2.042,
];

/// t(0.975, ν); ν = 0 has no interval.
pub fn t975(nu: usize) -> Option<f64> {
    match nu {
        0 => None,
        1..=30 => Some(T975[nu - 1]),
        _ => Some(1.96),
    }
}

/// Mean, and the CI half-width when n ≥ 2.
pub fn mean_ci(values: &[f64]) -> (f64, Option<f64>) {
    let n = values.len() as f64;
    let m = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (n - 1.0);
    (m, t975(values.len() - 1).map(|t| t * var.sqrt() / n.sqrt()))
}

/// The summary of one campaign folder over its non-transient periods.
pub fn summarise(dir: &Path, x: &str, y: &str) -> Result<serde_json::Value, CampaignError> {
    summarise_pooled(&[dir], x, y, None)
}

/// One point of a summary: the runs at one value of the swept key.
#[derive(Debug, Clone)]
pub struct Point {
    /// The swept value as results.csv spells it.
    pub x: String,
    /// Each run's mean of `y` over the periods taken.
    pub values: Vec<f64>,
    pub mean: f64,
    /// The 95 % half-width; `None` for one run.
    pub ci95: Option<f64>,
}

/// The points of `y` against `x` from the runs of several campaign folders (over their
/// non-transient periods or over period `period` alone), one list per value of the
/// `group` column (one list, named "", without a group); each list sorted by x and the
/// lists by group value, numerically where the values are numbers (`surfdem plot
/// --group`).
pub fn grouped(
    dirs: &[&Path],
    x: &str,
    y: &str,
    group: Option<&str>,
    period: Option<usize>,
) -> Result<Vec<(String, Vec<Point>)>, CampaignError> {
    // Per run: its folder, group, x and the y of its periods.
    let mut runs: BTreeMap<String, Run> = BTreeMap::new();
    for d in 0..dirs.len() {
        read_runs(dirs, d, x, y, group, period, &mut runs)?;
    }
    let mut groups: BTreeMap<String, BTreeMap<String, Vec<f64>>> = BTreeMap::new();
    for r in runs.into_values() {
        groups
            .entry(r.group)
            .or_default()
            .entry(r.x)
            .or_default()
            .push(r.y.iter().sum::<f64>() / r.y.len() as f64);
    }
    let numeric = |s: &str| s.parse::<f64>().unwrap_or(f64::NAN);
    let mut out: Vec<(String, Vec<Point>)> = groups
        .into_iter()
        .map(|(g, points)| {
            let mut points: Vec<Point> = points
                .into_iter()
                .map(|(xv, values)| {
                    let (mean, ci95) = mean_ci(&values);
                    Point {
                        x: xv,
                        values,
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

/// The summary of the runs of several campaign folders, over their non-transient
/// periods or over period `period` alone.
pub fn summarise_pooled(
    dirs: &[&Path],
    x: &str,
    y: &str,
    period: Option<usize>,
) -> Result<serde_json::Value, CampaignError> {
    let points: Vec<serde_json::Value> = grouped(dirs, x, y, None, period)?
        .into_iter()
        .flat_map(|(_, points)| points)
        .map(|p| {
            serde_json::json!({ "x": p.x, "n": p.values.len(), "mean": p.mean, "ci95": p.ci95, "values": p.values })
        })
        .collect();
    let results: Vec<String> = dirs
        .iter()
        .map(|d| d.join("results.csv").display().to_string())
        .collect();
    Ok(serde_json::json!({
        "results": if results.len() == 1 { serde_json::json!(results[0]) } else { serde_json::json!(results) },
        "x": x,
        "y": y,
        "period": period,
        "points": points,
    }))
}

/// One run as the summaries see it.
struct Run {
    /// Index of its folder in `dirs`.
    dir: usize,
    group: String,
    x: String,
    y: Vec<f64>,
}

/// Reads the runs of `dirs[d]/results.csv` into `runs` (see [`summarise_pooled`]).
fn read_runs(
    dirs: &[&Path],
    d: usize,
    x: &str,
    y: &str,
    group: Option<&str>,
    period: Option<usize>,
    runs: &mut BTreeMap<String, Run>,
) -> Result<(), CampaignError> {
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
    let cgroup = group.map(col).transpose()?;
    for (k, rec) in reader.records().enumerate() {
        let rec = rec.map_err(|e| err(e.to_string()))?;
        let wanted = match period {
            Some(p) => rec[cperiod].parse::<usize>().ok() == Some(p),
            None => &rec[ctrans] != "true",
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
        let entry = runs.entry(rec[cname].to_string()).or_insert_with(|| Run {
            dir: d,
            group: cgroup.map_or(String::new(), |c| rec[c].to_string()),
            x: rec[cx].to_string(),
            y: Vec::new(),
        });
        if entry.dir != d {
            return Err(err(format!(
                "run {:?} is also in {}: pool folders of different runs",
                &rec[cname],
                dirs[entry.dir].display()
            )));
        }
        entry.y.push(v);
    }
    Ok(())
}
