//! The angle-of-repose report (spec/repose.md): one CSV row per run, one per hold, and
//! the mean and sample sd of each shape's angles (critical and stop, per threshold v*).

use super::{GrainShape, ReposeResult, ReposeSetup};
use serde_json::{json, Value};
use std::path::Path;

/// (kind, R2:R1, γ2) of a shape, as the report writes them.
pub fn shape_cols(s: &GrainShape) -> (&'static str, f64, f64) {
    match *s {
        GrainShape::Sphere => ("sphere", 1.0, 0.0),
        GrainShape::Composite { ratio, gamma2 } => ("composite", ratio, gamma2),
    }
}

/// An angle in degrees to 4 decimals, empty when the bed did not fail (or stop).
pub fn fmt_angle(a: Option<f64>) -> String {
    a.map_or(String::new(), |v| format!("{v:.4}"))
}

/// Mean and sample standard deviation (None for no values; sd None for one).
pub(crate) fn mean_sd(v: &[f64]) -> (Option<f64>, Option<f64>) {
    let n = v.len() as f64;
    if v.is_empty() {
        return (None, None);
    }
    let m = v.iter().sum::<f64>() / n;
    let sd =
        (v.len() > 1).then(|| (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt());
    (Some(m), sd)
}

/// CSV text of string records (none holds a comma, a quote or a line break).
fn csv_text(header: Vec<String>, rows: Vec<Vec<String>>) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in std::iter::once(header).chain(rows) {
        w.write_record(&r).expect("writing to memory");
    }
    String::from_utf8(w.into_inner().expect("writing to memory")).expect("UTF-8 fields")
}

/// repose.csv: one row per run, in job order, with its angle at every threshold v*.
pub fn runs_csv(jobs: &[ReposeSetup], results: &[ReposeResult], thresholds: &[f64]) -> String {
    let mut header: Vec<String> = "shape,ratio,gamma2_rad,sphericity,seed,critical_angle_deg,settled,settle_s,bed_height_d,steps,max_overlap_fraction,simulated_s,wall_s"
        .split(',')
        .map(String::from)
        .collect();
    header.extend(thresholds.iter().map(|t| format!("angle_at_v{t}")));
    header.extend(thresholds.iter().map(|t| format!("stop_at_v{t}")));
    let rows = jobs
        .iter()
        .zip(results)
        .map(|(job, r)| {
            let (kind, ratio, g2) = shape_cols(&job.shape);
            let mut row = vec![
                kind.to_string(),
                ratio.to_string(),
                g2.to_string(),
                format!("{:.6}", r.sphericity),
                job.seed.to_string(),
                fmt_angle(r.critical_angle_deg),
                r.settled.to_string(),
                format!("{:.4}", r.settle_s),
                format!("{:.4}", r.bed_height_d),
                r.steps.to_string(),
                format!("{:.3e}", r.max_overlap_fraction),
                format!("{:.4}", r.simulated_s),
                format!("{:.2}", r.wall_s),
            ];
            row.extend(
                r.angles_by_threshold
                    .iter()
                    .chain(&r.stop_by_threshold)
                    .map(|a| fmt_angle(*a)),
            );
            row
        })
        .collect();
    csv_text(header, rows)
}

/// holds.csv: every hold of every run, in job order.
pub fn holds_csv(jobs: &[ReposeSetup], results: &[ReposeResult]) -> String {
    let header = "shape,ratio,gamma2_rad,seed,angle_deg,rotating_back,mean_downslope_d,end_speed_sqrt_gd,peak_ke_mgd,max_overlap_fraction"
        .split(',')
        .map(String::from)
        .collect();
    let mut rows = Vec::new();
    for (job, r) in jobs.iter().zip(results) {
        let (kind, ratio, g2) = shape_cols(&job.shape);
        for h in &r.holds {
            rows.push(vec![
                kind.to_string(),
                ratio.to_string(),
                g2.to_string(),
                job.seed.to_string(),
                format!("{:.4}", h.angle_deg),
                h.rotating_back.to_string(),
                format!("{:.6e}", h.mean_downslope_d),
                format!("{:.6e}", h.end_speed),
                format!("{:.6e}", h.peak_ke),
                format!("{:.3e}", h.max_overlap_fraction),
            ]);
        }
    }
    csv_text(header, rows)
}

/// Per shape (`results` in job order, `repeats` runs a shape): runs, failures, the mean
/// and sd of the critical angle, and per threshold the failure and stop angles.
pub fn shape_summaries(
    setups: &[ReposeSetup],
    results: &[ReposeResult],
    repeats: usize,
    thresholds: &[f64],
) -> Vec<Value> {
    setups
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let rs = &results[i * repeats..(i + 1) * repeats];
            let (kind, ratio, g2) = shape_cols(&s.shape);
            let by_threshold: Vec<Value> = thresholds
                .iter()
                .enumerate()
                .map(|(k, t)| {
                    let v: Vec<f64> = rs.iter().filter_map(|r| r.angles_by_threshold[k]).collect();
                    let stop: Vec<f64> = rs.iter().filter_map(|r| r.stop_by_threshold[k]).collect();
                    let (m, sd) = mean_sd(&v);
                    let (stop_m, stop_sd) = mean_sd(&stop);
                    json!({"speed_sqrt_gd": t, "runs_failed": v.len(), "mean_deg": m, "sd_deg": sd,
                           "runs_stopped": stop.len(), "stop_mean_deg": stop_m, "stop_sd_deg": stop_sd})
                })
                .collect();
            let v: Vec<f64> = rs.iter().filter_map(|r| r.critical_angle_deg).collect();
            let (m, sd) = mean_sd(&v);
            json!({
                "shape": kind,
                "ratio": ratio,
                "gamma2_rad": g2,
                "sphericity": rs[0].sphericity,
                "runs": rs.len(),
                "runs_failed": v.len(),
                "runs_settled": rs.iter().filter(|r| r.settled).count(),
                "mean_deg": m,
                "sd_deg": sd,
                "by_threshold": by_threshold,
                "mean_wall_s": rs.iter().map(|r| r.wall_s).sum::<f64>() / rs.len() as f64,
                "mean_simulated_s": rs.iter().map(|r| r.simulated_s).sum::<f64>() / rs.len() as f64,
            })
        })
        .collect()
}

/// One run's line for a log or a progress bar: shape, seed, angle, stop angle, wall time.
pub fn run_line(job: &ReposeSetup, r: &ReposeResult) -> String {
    let (kind, ratio, g2) = shape_cols(&job.shape);
    format!(
        "{kind} ratio {ratio} gamma2 {g2:.4} seed {}: angle {} deg, stop {} deg, {:.1} s wall",
        job.seed,
        fmt_angle(r.critical_angle_deg),
        fmt_angle(r.stop_by_threshold[0]),
        r.wall_s
    )
}

/// Writes `out/repose.csv`, `out/holds.csv` and `out/summary.json` (each whole or not at
/// all) for the runs `jobs` of `setups` from `scene`, `repeats` a shape; returns the
/// summary. Errors name the file.
pub fn write(
    out: &Path,
    scene: &Path,
    setups: &[ReposeSetup],
    jobs: &[ReposeSetup],
    results: &[ReposeResult],
    repeats: usize,
) -> Result<Value, String> {
    let thresholds = &setups[0].failure.speeds;
    let summary = json!({
        "scene": scene.display().to_string(),
        "repeats": repeats,
        "first_seed": setups[0].seed,
        "setup": setups[0],
        "shapes": shape_summaries(setups, results, repeats, thresholds),
    });
    let files = [
        ("repose.csv", runs_csv(jobs, results, thresholds)),
        ("holds.csv", holds_csv(jobs, results)),
        (
            "summary.json",
            serde_json::to_string_pretty(&summary).expect("JSON values always serialise"),
        ),
    ];
    for (name, text) in files {
        let path = out.join(name);
        crate::io::write_atomic(&path, &text)
            .map_err(|e| format!("{}: cannot write: {e}", path.display()))?;
    }
    Ok(summary)
}
