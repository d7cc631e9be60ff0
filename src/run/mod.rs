//! `surfdem run`: a scene in, results out. See spec/run.md.
//!
//! A run (1) settles a generated bed if the scene asks for it, (2) steps the model for
//! `run.duration_s`, writing at integer step cadences flux.csv, profiles.csv and,
//! on request, trace.csv and VTK frames, (3) writes summary.json. Outputs are written
//! as `NAME.part` and renamed only when the run completes, so a folder never holds a
//! half-written result under its final name. Checkpoints (`checkpoint.bin`) store the
//! model state, the step, the statistics samples and the length of every partial
//! output; `--resume` truncates the partial outputs to those lengths and continues, so
//! a resumed run writes the same bytes as an uninterrupted one.

pub mod checkpoint;
mod guard;
mod outputs;
pub mod settle;
pub mod state;
pub mod summary;

use crate::scene::{Scene, SceneError};
use crate::sim::Model;
use checkpoint::Checkpoint;
use outputs::Outputs;
use state::RunState;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What can stop a run.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error("{path}: {reason}")]
    Io { path: PathBuf, reason: String },
    /// A guard tripped (spec/run.md, "Guards"); summary.json says so.
    #[error("{out}: the run stopped: {reason}")]
    Failed { out: PathBuf, reason: String },
}

impl RunError {
    pub fn io(path: &Path, e: impl std::fmt::Display) -> RunError {
        RunError::Io {
            path: path.to_path_buf(),
            reason: e.to_string(),
        }
    }
}

/// Run options from the command line.
#[derive(Debug, Clone, Copy, Default)]
pub struct RunOptions {
    pub quiet: bool,
    pub trace: bool,
    pub vtk: bool,
    /// Stop (as if killed) after this many steps, leaving the checkpoint: for tests.
    pub stop_after: Option<u64>,
    /// Worker threads, instead of the scene's `run.threads` (the same bits either way).
    pub threads: Option<usize>,
}

/// Steps of `dt` between outputs every `interval` seconds (at least one).
pub fn every(interval: f64, dt: f64) -> u64 {
    ((interval / dt).round() as u64).max(1)
}

/// Integer step cadences.
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct Steps {
    pub total: u64,
    pub output: u64,
    pub profile: u64,
    pub trace: u64,
    pub checkpoint: Option<u64>,
}

impl Steps {
    fn of(scene: &Scene) -> Steps {
        let every = |s: f64| every(s, scene.dt);
        Steps {
            total: (scene.duration / scene.dt).round() as u64,
            output: every(scene.cadence.output),
            profile: every(scene.cadence.profile),
            trace: every(scene.cadence.trace),
            checkpoint: scene.cadence.checkpoint.map(every),
        }
    }
}

/// A bar of a run's steps after `label` (hidden off a terminal).
pub(crate) fn progress_bar(total: u64, quiet: bool, label: &str) -> indicatif::ProgressBar {
    crate::progress::bar(
        total,
        quiet,
        &format!("{{bar:40}} {label}  steps: {{per_sec}}  ETA {{eta}}"),
    )
}

/// Runs `scene` into `out` (a new run) and returns the summary JSON.
pub fn run(scene: &Scene, out: &Path, options: RunOptions) -> Result<serde_json::Value, RunError> {
    outputs::prepare_folder(out)?;
    let scene = &Scene {
        threads: options.threads.unwrap_or(scene.threads),
        ..scene.clone()
    };
    let (scene, settle) = match &scene.settle {
        Some(spec) => {
            let (bed, report) = settle::settle(scene, spec, options.quiet)?;
            (settle::with_bed(scene, &bed), Some(report))
        }
        None => (scene.clone(), None),
    };
    let model = Model::new(&scene)?;
    let outputs = Outputs::create(out, &model, options)?;
    std::fs::write(out.join("scene.toml"), &scene.loaded.text).map_err(|e| RunError::io(out, e))?;
    let run = RunState::start(settle, options);
    // The whole run on the grains' thread pool, if any: each step's stages then split
    // among its threads without a hand-over per step (`Threads::enter`).
    let threads = model.threads();
    threads.enter(|| drive(&scene, model, run, outputs, out, options, false))
}

/// Continues the run checkpointed in `out`.
/// The trace/VTK choices are those of the original run.
pub fn resume(out: &Path, options: RunOptions) -> Result<serde_json::Value, RunError> {
    let cp = Checkpoint::read(out)?;
    let scene = cp.scene()?;
    let Checkpoint {
        mut model,
        run,
        lengths,
        ..
    } = cp;
    // The engine and thread count are the scene's (or --threads), not part of the state.
    model.set_engine(scene.engine);
    model
        .set_threads(options.threads.unwrap_or(scene.threads))
        .map_err(|e| {
            scene
                .loaded
                .error("run.threads", format!("run.threads: {e}"))
        })?;
    let options = RunOptions {
        trace: run.trace,
        vtk: run.vtk,
        ..options
    };
    let vtk = run.vtk.then(|| run.vtk_frames.clone());
    let outputs = Outputs::reopen(out, &model, &lengths, run.trace, vtk)?;
    let threads = model.threads();
    threads.enter(|| drive(&scene, model, run, outputs, out, options, true))
}

fn drive(
    scene: &Scene,
    mut model: Model,
    mut run: RunState,
    mut outputs: Outputs,
    out: &Path,
    options: RunOptions,
    resumed: bool,
) -> Result<serde_json::Value, RunError> {
    let steps = Steps::of(scene);
    let bar = progress_bar(steps.total, options.quiet, "t = {msg} s");
    let first = model.steps();
    bar.set_position(first);
    let clock = Instant::now();
    let forcing = scene.forcing.as_ref();
    let save = |run: &RunState, outputs: &mut Outputs, model: &Model| {
        let saved = RunState {
            vtk_frames: outputs.vtk_frames(),
            wall_time_s: run.wall_time_s + clock.elapsed().as_secs_f64(),
            ..run.clone()
        };
        Checkpoint::save(out, scene, model, &saved, outputs.lengths()?)
    };
    loop {
        let step = model.steps();
        if let Err(reason) = guard::check(scene, &model, guard::due(step, &steps)) {
            // Stop: the state for inspection, the reason, no statistics (spec/run.md).
            save(&run, &mut outputs, &model)?;
            outputs::write_summary(out, &summary::failed(scene, &model, &reason))?;
            bar.finish_and_clear();
            return Err(RunError::Failed {
                out: out.to_path_buf(),
                reason,
            });
        }
        // A checkpoint is taken after its step's outputs were written.
        if !(resumed && step == first) {
            outputs.record(step, &steps, &model, forcing, &mut run.samples)?;
        }
        if step >= steps.total {
            break;
        }
        let stop = options.stop_after.is_some_and(|n| step >= first + n);
        if stop || (step > first && steps.checkpoint.is_some_and(|c| step.is_multiple_of(c))) {
            save(&run, &mut outputs, &model)?;
        }
        if stop {
            return Ok(serde_json::json!({ "stopped_at_step": step }));
        }
        model.step();
        if step.is_multiple_of(1000) {
            bar.set_position(step);
            bar.set_message(format!("{:.4}", model.time()));
        }
    }
    bar.finish_and_clear();
    let wall = run.wall_time_s + clock.elapsed().as_secs_f64();
    let summary = summary::summary(scene, &model, &run, wall, steps.output);
    outputs.finish(&summary)?;
    checkpoint::remove(out);
    Ok(summary)
}
