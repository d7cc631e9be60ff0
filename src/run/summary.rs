//! summary.json: the resolved scene, provenance, cost, and the transport statistics
//! (per wave period and over the whole run), plus a hash of the final state that
//! golden snapshots and the resume test compare.

use super::state::RunState;
use crate::observe::periods::{half_period_mean, period_stats, PeriodStats, Sample};
use crate::scene::{file::SceneFile, Scene};
use crate::sim::Model;
use serde_json::json;
use std::path::Path;

/// FNV-1a over the bits of the whole physical state: every body's position, velocity,
/// spin, angular momentum and orientation, the history (a_max, ξ) of every live contact
/// ([`World::for_each_state_value`]), and the slab velocities and accelerations. Equal
/// hashes mean bitwise-equal states; any change to the physics changes it.
///
/// [`World::for_each_state_value`]: crate::engine::World::for_each_state_value
pub fn state_hash(model: &Model) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |x: f64| {
        for byte in x.to_bits().to_le_bytes() {
            h = (h ^ byte as u64).wrapping_mul(0x0100_0000_01b3);
        }
    };
    if let Some(w) = model.world() {
        w.for_each_state_value(&mut eat);
    }
    if let Some(c) = model.column() {
        (0..2)
            .flat_map(|k| c.velocity(k).iter().chain(c.acceleration(k)))
            .for_each(|&u| eat(u));
    }
    format!("{h:016x}")
}

/// The summary of a finished run.
pub fn summary(
    scene: &Scene,
    model: &Model,
    run: &RunState,
    wall_s: f64,
    output_every: u64,
) -> serde_json::Value {
    let (grains, fixed) = model.grain_counts();
    let steps = model.steps();
    let dt_out = output_every as f64 * scene.dt;
    let q: Vec<f64> = run.samples.iter().map(|s| s.q).collect();
    let mean = |x: &[f64]| {
        if x.is_empty() {
            0.0
        } else {
            x.iter().sum::<f64>() / x.len() as f64
        }
    };
    let peak = q
        .iter()
        .cloned()
        .fold(0.0, |m: f64, x| if x.abs() > m.abs() { x } else { m });
    let periods = scene
        .forcing
        .as_ref()
        .and_then(|f| f.period())
        .map(|p| period_stats(&run.samples, dt_out, p));
    json!({
        "status": "completed",
        "surfdem_version": env!("CARGO_PKG_VERSION"),
        "surfdem_commit": env!("SURFDEM_COMMIT"),
        "scene_file": scene.loaded.path.display().to_string(),
        "scene": scene.loaded.file,
        "seed": scene.loaded.file.run.seed,
        "dt_s": scene.dt,
        "steps": steps,
        "simulated_time_s": model.time(),
        "mobile_grains": grains,
        "fixed_spheres": fixed,
        "settle": run.settle,
        "wall_time_s": wall_s,
        "particle_steps_per_s": if wall_s > 0.0 { grains as f64 * steps as f64 / wall_s } else { 0.0 },
        "run": {
            "mean_q_x_kg_m_s": mean(&q),
            "peak_q_x_kg_m_s": peak,
            "max_overlap_fraction": model.world().map_or(0.0, |w| w.stats().max_overlap_fraction),
        },
        "half_period_protocol": periods.as_deref().and_then(half_period_mean).map(|(n, mean)| {
            json!({ "counted_half_periods": n, "mean_transport_kg_m": mean })
        }),
        "periods": periods,
        "final_state_hash": state_hash(model),
    })
}

/// The summary of a run a guard stopped: where, when and why (no statistics: the state
/// is not trusted; the partial outputs stay as `NAME.part`, the checkpoint holds the state).
pub fn failed(scene: &Scene, model: &Model, reason: &str) -> serde_json::Value {
    json!({
        "status": "failed",
        "reason": reason,
        "surfdem_version": env!("CARGO_PKG_VERSION"),
        "surfdem_commit": env!("SURFDEM_COMMIT"),
        "scene_file": scene.loaded.path.display().to_string(),
        "seed": scene.loaded.file.run.seed,
        "dt_s": scene.dt,
        "steps": model.steps(),
        "simulated_time_s": model.time(),
    })
}

/// The per-period statistics of the finished run in `dir`, recomputed from its flux.csv at
/// the output cadence and wave period its `summary` (summary.json) records: the same
/// [`period_stats`] over the same samples (flux.csv prints every f64 exactly), so they
/// equal the summary's own and carry any statistic added since the run (spec/campaign.md).
/// `None` for forcing without a period.
pub fn period_stats_of_folder(
    dir: &Path,
    summary: &serde_json::Value,
) -> Result<Option<Vec<PeriodStats>>, String> {
    let at = |e: &dyn std::fmt::Display| format!("{}: {e}", dir.join("summary.json").display());
    let scene: SceneFile = serde_json::from_value(summary["scene"].clone()).map_err(|e| at(&e))?;
    let dt = summary["dt_s"].as_f64().ok_or_else(|| at(&"no dt_s"))?;
    let Some(period) = scene.forcing.as_ref().and_then(|f| f.period_s()) else {
        return Ok(None);
    };
    let dt_out = super::every(scene.run.output_interval_s, dt) as f64 * dt;
    let names = [
        "t_s",
        "u_inf_m_s",
        "a_inf_x_m_s2",
        "q_x_kg_m_s",
        "q_y_kg_m_s",
    ];
    let path = dir.join("flux.csv");
    // The sorting columns came later (issue 35): a run made before them reads as NaN.
    let flux_error = |e: std::io::Error| format!("{}: {e}", path.display());
    let mut header = String::new();
    std::io::BufRead::read_line(
        &mut std::io::BufReader::new(std::fs::File::open(&path).map_err(flux_error)?),
        &mut header,
    )
    .map_err(flux_error)?;
    let sorted = header.contains(",sorting_index,");
    let mut wanted = names.to_vec();
    if sorted {
        wanted.extend(["sorting_index", "sheet_median_diameter_m"]);
    }
    let c = crate::io::columns::read(&path, &wanted)?;
    let recorded = |k: usize, i: usize| if sorted { c[k][i] } else { f64::NAN };
    let samples: Vec<Sample> = (0..c[0].len())
        .map(|i| Sample {
            t: c[0][i],
            u: c[1][i],
            a: c[2][i],
            q: c[3][i],
            q_y: c[4][i],
            sorting: recorded(5, i),
            sheet_d50: recorded(6, i),
        })
        .collect();
    Ok(Some(period_stats(&samples, dt_out, period)))
}
