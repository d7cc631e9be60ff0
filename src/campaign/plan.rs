//! `surfdem campaign … --plan`: when the pending runs of a campaign or queue would start and
//! end, `jobs` at a time, without running or writing anything (spec/campaign.md, "Plans").
//!
//! The pool is simulated as it works: each run in order takes the core that is free first,
//! lasts its particle-steps over the folder's speed (--rate, else its slowest finished run),
//! and with a deadline is deferred, leaving its core free, if it would end after it. A run
//! whose scene a `reuse` folder has already finished costs nothing. A run that a live
//! campaign process is making (its folder locked, `running` in the manifest) holds a core
//! from now for the share of it left, read from the last time in its `flux.csv.part`; the
//! plan is of what follows, for that process or the next one.

use super::expand::{self, CampaignError};
use super::{folder_rate, lock, prepare, reuse, Row, Status};
use serde_json::json;
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

/// The runs of folder `out` that its live campaign process is making (none if no live
/// process holds its lock).
fn running(out: &Path) -> Vec<String> {
    if !lock::held(out) {
        return Vec::new();
    }
    let Ok(mut manifest) = csv::Reader::from_path(out.join("manifest.csv")) else {
        return Vec::new();
    };
    let header = manifest.headers().cloned().unwrap_or_default();
    let column = |name: &str| header.iter().position(|h| h == name);
    let (Some(n), Some(s)) = (column("name"), column("status")) else {
        return Vec::new();
    };
    manifest
        .records()
        .filter_map(Result::ok)
        .filter(|r| r.get(s) == Some("running"))
        .filter_map(|r| r.get(n).map(String::from))
        .collect()
}

/// The share of run `row` (in folder `dir`) still to make: 1 − the last time of its
/// `flux.csv.part` over its duration.
fn share_left(dir: &Path, row: &Row) -> f64 {
    let duration = toml::from_str::<toml::Table>(&row.spec.scene)
        .ok()
        .and_then(|t| t.get("run")?.get("duration_s")?.as_float());
    let reached = std::fs::read_to_string(dir.join("flux.csv.part"))
        .ok()
        .and_then(|t| t.lines().last()?.split(',').next()?.parse::<f64>().ok());
    match (duration, reached) {
        (Some(d), Some(t)) if d > 0.0 => (1.0 - t / d).clamp(0.0, 1.0),
        _ => 1.0,
    }
}

/// The plan of the campaigns `(file, out)`: each pending run's start and end (s from now),
/// the deferred and reused runs, the core-hours and when the last run ends.
pub fn plan(
    campaigns: &[(PathBuf, PathBuf)],
    jobs: usize,
    deadline: Option<SystemTime>,
    rate: Option<f64>,
) -> Result<serde_json::Value, CampaignError> {
    let now = SystemTime::now();
    let limit = deadline.map(|at| match at.duration_since(now) {
        Ok(d) => d.as_secs_f64(),
        Err(e) => -e.duration().as_secs_f64(),
    });
    let mut free = vec![0.0_f64; jobs.max(1)];
    let (mut runs, mut deferred, mut reused, mut core_s) = (vec![], vec![], vec![], 0.0);
    let outs: Vec<PathBuf> = campaigns.iter().map(|(_, out)| out.clone()).collect();
    for (file, out) in campaigns {
        let campaign = expand::expand(file)?;
        reuse::check(file, &campaign.reuse, &outs)?;
        let rows = prepare(out, &campaign, false)?;
        let name = |r: &Row| json!({ "campaign": file.display().to_string(), "run": r.spec.name });
        let in_flight = running(out);
        // The runs in flight first: they hold their cores from now.
        let (flying, waiting): (Vec<&Row>, Vec<&Row>) = rows
            .iter()
            .filter(|r| r.status == Status::Pending)
            .partition(|r| in_flight.contains(&r.spec.name));
        let mut speed = None;
        for row in flying.into_iter().chain(waiting) {
            let dir = out.join("runs").join(&row.spec.name);
            let scene = dir.join("scene.toml");
            if scene.exists() && reuse::find(&campaign.reuse, &scene)?.is_some() {
                reused.push(name(row));
                continue;
            }
            let r = match speed {
                Some(r) => r,
                None => *speed.insert(folder_rate(rate, out, &rows, "--plan")?),
            };
            let core = (0..free.len())
                .min_by(|&a, &b| free[a].total_cmp(&free[b]))
                .expect("a core or more");
            let flying = in_flight.contains(&row.spec.name);
            let share = if flying { share_left(&dir, row) } else { 1.0 };
            let (start, end) = (free[core], free[core] + share * row.particle_steps / r);
            if !flying && limit.is_some_and(|l| end > l) {
                deferred.push(name(row));
                continue;
            }
            free[core] = end;
            core_s += end - start;
            let mut entry = name(row);
            entry["start_s"] = json!(start);
            entry["end_s"] = json!(end);
            if flying {
                entry["running"] = json!(true);
            }
            runs.push(entry);
        }
    }
    let ends = free.iter().copied().fold(0.0, f64::max);
    Ok(json!({
        "runs": runs,
        "deferred": deferred,
        "reused": reused,
        "core_hours": core_s / 3600.0,
        "ends_s": ends,
        "ends_at": humantime::format_rfc3339_seconds(now + Duration::from_secs_f64(ends)).to_string(),
    }))
}
