//! `surfdem repose SCENE.toml --out DIR [--repeats N] [--threads T]`: angle of repose
//! by tilting gravity (seed §5.5, Fig. 5.4). Spec: `spec/repose.md`.
//!
//! Writes `DIR/repose.csv` (one row per run), `DIR/holds.csv` (every hold of every run)
//! and `DIR/summary.json` (mean and sd per shape), each through a temporary file renamed
//! into place. Run k of a shape uses RNG seed `seed + k`; with several threads the runs
//! are distributed dynamically but each is deterministic in its seed, and rows are written
//! in (shape, seed) order, so the files do not depend on the thread count (apart from the
//! wall times).

use super::CliError;
use crate::repose::{repeats, report};
use serde_json::Value;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Scene file (TOML; see scenes/repose-*.toml and spec/repose.md).
    pub scene: PathBuf,
    /// Output directory (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Independent runs per shape (seeds seed, seed+1, ...); overrides the scene's `repeats`.
    #[arg(long)]
    pub repeats: Option<usize>,
    /// Worker threads (runs in parallel); 1 to 64.
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
}

pub fn run(args: &Args) -> Result<Value, CliError> {
    let scene = crate::scene::repose::load(&args.scene).map_err(CliError)?;
    let repeats = args.repeats.unwrap_or(scene.repeats);
    if !(1..=10_000).contains(&repeats) {
        return Err(CliError::flag_out_of_range(
            "repeats",
            repeats,
            "[1, 10000]",
        ));
    }
    if !(1..=64).contains(&args.threads) {
        return Err(CliError::flag_out_of_range(
            "threads",
            args.threads,
            "[1, 64]",
        ));
    }
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError(format!("{}: cannot create: {e}", args.out.display())))?;
    let jobs = repeats::jobs(&scene.setups, repeats);
    // A bar of runs on a terminal; the per-run line otherwise (a log).
    let bar = crate::progress::bar(jobs.len() as u64, false, "{bar:40} {pos}/{len} runs  {msg}");
    let results = repeats::run_all(
        &jobs,
        args.threads,
        crate::scene::repose::world,
        |job, r| {
            let line = report::run_line(job, r);
            if bar.is_hidden() {
                eprintln!("surfdem repose: {line}");
            } else {
                bar.inc(1);
                bar.set_message(line);
            }
        },
    )
    .map_err(|e| CliError(e.to_string()))?;
    bar.finish_and_clear();
    report::write(
        &args.out,
        &args.scene,
        &scene.setups,
        &jobs,
        &results,
        repeats,
    )
    .map_err(CliError)
}
