//! `surfdem run`, `surfdem check` and `surfdem settle`: scenes in, results out.
//! Spec: spec/run.md and spec/scene.md.

use super::CliError;
use crate::bed::bed_file;
use crate::run::{self, RunOptions};
use crate::scene::{self, Scene};
use serde_json::{json, Value};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct RunArgs {
    /// Scene file (TOML).
    pub scene: Option<PathBuf>,
    /// Output folder (created; must not already hold results).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Continue the checkpointed run in this folder.
    #[arg(long, conflicts_with_all = ["scene", "out"])]
    pub resume: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Write grain states to trace.csv every run.trace_interval_s.
    #[arg(long)]
    pub trace: bool,
    /// Write VTK frames (vtk/, grains.pvd) every run.trace_interval_s.
    #[arg(long)]
    pub vtk: bool,
    /// Stop after this many steps, leaving a checkpoint (testing resume).
    #[arg(long, hide = true)]
    pub stop_after: Option<u64>,
    /// Worker threads of the step, 1 to 64, instead of the scene's `run.threads` (also
    /// with --resume); every count gives the same bits.
    #[arg(long)]
    pub threads: Option<usize>,
}

#[derive(clap::Args)]
pub struct CheckArgs {
    /// Scene file (TOML).
    pub scene: PathBuf,
}

#[derive(clap::Args)]
pub struct SettleArgs {
    /// Scene file (TOML) with a generated [bed] and [bed.settle].
    pub scene: PathBuf,
    /// Bed file to write (CSV, for `[bed] file = ...`).
    #[arg(long)]
    pub out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// `--threads`, if given, is within `Threads::RANGE`.
pub(super) fn check_threads(threads: Option<usize>) -> Result<(), CliError> {
    match threads {
        Some(t) if !crate::engine::Threads::RANGE.contains(&t) => Err(CliError::flag_out_of_range(
            "threads",
            t,
            "an integer from 1 to 64",
        )),
        _ => Ok(()),
    }
}

pub(super) fn load(path: &std::path::Path) -> Result<Scene, CliError> {
    let loaded = scene::load(path).map_err(|e| CliError(e.to_string()))?;
    Scene::new(loaded).map_err(|e| CliError(e.to_string()))
}

/// The summary without the (long) resolved scene.
fn brief(mut summary: Value, out: &std::path::Path) -> Value {
    if let Some(m) = summary.as_object_mut() {
        m.remove("scene");
        m.insert("out".into(), json!(out.display().to_string()));
    }
    summary
}

pub fn run(args: &RunArgs) -> Result<Value, CliError> {
    let options = RunOptions {
        quiet: args.quiet,
        trace: args.trace,
        vtk: args.vtk,
        stop_after: args.stop_after,
        threads: args.threads,
    };
    check_threads(args.threads)?;
    let err = |e: run::RunError| CliError(e.to_string());
    match (&args.resume, &args.scene, &args.out) {
        (Some(dir), _, _) => Ok(brief(run::resume(dir, options).map_err(err)?, dir)),
        (None, Some(path), Some(out)) => {
            let scene = load(path)?;
            if let Some(limit) = scene.dt_limit.filter(|&l| scene.dt > l) {
                eprintln!(
                    "surfdem warning: {}: run.dt_s = {:e} s exceeds the stability limit {limit:e} s (run.dt_policy = \"warn\")",
                    path.display(),
                    scene.dt
                );
            }
            Ok(brief(run::run(&scene, out, options).map_err(err)?, out))
        }
        _ => Err(CliError(
            "give SCENE.toml --out DIR, or --resume DIR".into(),
        )),
    }
}

/// Wall time `check` spends measuring the scene's own speed.
const COST_PROBE_S: f64 = 0.25;

/// The run's cost: its steps and particle-steps, and the wall time they would take at
/// the speed this machine measures now on the scene itself (up to 1000 steps or
/// [`COST_PROBE_S`]; a settle phase is not included).
fn cost(scene: &Scene, model: &mut crate::sim::Model) -> Value {
    let steps = (scene.duration / scene.dt).round();
    let grains = model.grain_counts().0 as f64;
    let clock = std::time::Instant::now();
    let mut probe = 0u64;
    while probe < 1000 && clock.elapsed().as_secs_f64() < COST_PROBE_S {
        model.step();
        probe += 1;
    }
    let per_step = clock.elapsed().as_secs_f64() / probe.max(1) as f64;
    json!({
        "steps": steps,
        "particle_steps": grains * steps,
        "probe_steps": probe,
        "seconds_per_step": per_step,
        "particle_steps_per_s": if per_step > 0.0 { grains / per_step } else { 0.0 },
        "estimated_wall_s": per_step * steps,
        "settle_phase_not_included": scene.settle.is_some(),
    })
}

pub fn check(args: &CheckArgs) -> Result<Value, CliError> {
    if scene::repose::is_repose_file(&args.scene) {
        return check_repose(args);
    }
    let scene = load(&args.scene)?;
    let mut model = crate::sim::Model::new(&scene).map_err(|e| CliError(e.to_string()))?;
    let report = model.world().and_then(|w| w.time_step_report());
    let effects = scene.effects;
    let cost = cost(&scene, &mut model);
    Ok(json!({
        "scene_file": args.scene.display().to_string(),
        "scene": scene.loaded.file,
        "built": {
            "grains": model.world().map(|w| w.len()),
            "fluid_slabs": model.column().map(|c| c.len()),
            "settle_phase": scene.settle.is_some(),
            "effects": effects,
        },
        "time_step": {
            "dt_s": scene.dt,
            "collision_time_s": report.map(|r| r.collision_time),
            "limit_s": report.map(|r| r.limit),
            "steps_per_collision": scene.dt_check.steps_per_collision,
            "within_limit": report.map(|r| !r.exceeded),
            "steps": (scene.duration / scene.dt).round() as u64,
        },
        "cost": cost,
    }))
}

/// A repose scene (spec/repose.md, "The scene file"), validated with its ranges and each
/// shape's bed built once, as `surfdem repose` would start it.
fn check_repose(args: &CheckArgs) -> Result<Value, CliError> {
    let loaded = scene::repose::load(&args.scene).map_err(CliError)?;
    let beds: Vec<usize> = loaded
        .setups
        .iter()
        .map(|s| scene::repose::world(s).map(|bed| bed.len()))
        .collect::<Result<_, _>>()
        .map_err(|e| CliError(format!("{}: {e}", args.scene.display())))?;
    Ok(json!({
        "scene_file": args.scene.display().to_string(),
        "kind": "repose",
        "repeats": loaded.repeats,
        "setups": loaded.setups,
        "built": { "bodies": beds },
    }))
}

pub fn settle(args: &SettleArgs) -> Result<Value, CliError> {
    let scene = load(&args.scene)?;
    let spec = scene.settle.clone().ok_or_else(|| {
        CliError(format!(
            "{}: the scene has no generated bed with [bed.settle]",
            args.scene.display()
        ))
    })?;
    let (bed, report) =
        run::settle::settle(&scene, &spec, args.quiet).map_err(|e| CliError(e.to_string()))?;
    let io = |e: std::io::Error| CliError(format!("{}: {e}", args.out.display()));
    let mut text = Vec::new();
    bed_file::write(&mut text, &bed).map_err(io)?;
    crate::io::write_atomic(&args.out, text).map_err(io)?;
    Ok(json!({ "bed_file": args.out.display().to_string(), "bodies": bed.len(), "settle": report }))
}
