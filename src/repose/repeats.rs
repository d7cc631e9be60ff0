//! Repeats of the tilt test (spec/repose.md, "Runs"): run k of a shape uses RNG seed
//! `seed + k`. The runs go `threads` at a time on a rayon pool; each is deterministic in
//! its seed and the results come back in (shape, seed) order whatever the order they
//! finish in, so nothing depends on the thread count but the wall times.

use super::{run, ReposeError, ReposeResult, ReposeSetup};
use crate::engine::World;

/// Every run of `setups`, `repeats` seeds a shape, in (shape, seed) order.
pub fn jobs(setups: &[ReposeSetup], repeats: usize) -> Vec<ReposeSetup> {
    setups
        .iter()
        .flat_map(|s| {
            (0..repeats as u64).map(move |k| ReposeSetup {
                seed: s.seed + k,
                ..s.clone()
            })
        })
        .collect()
}

/// Runs `jobs` on `threads` threads, each on the bed `bed` builds for it
/// (`scene::repose::world`); `on_done` sees each run as it finishes.
pub fn run_all(
    jobs: &[ReposeSetup],
    threads: usize,
    bed: impl Fn(&ReposeSetup) -> Result<World, ReposeError> + Sync,
    on_done: impl Fn(&ReposeSetup, &ReposeResult) + Sync,
) -> Result<Vec<ReposeResult>, ReposeError> {
    use rayon::prelude::*;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| ReposeError::Threads(format!("cannot start {threads} threads: {e}")))?;
    pool.install(|| {
        jobs.par_iter()
            .map(|job| {
                let r = run(job, bed(job)?);
                on_done(job, &r);
                Ok(r)
            })
            .collect()
    })
}
