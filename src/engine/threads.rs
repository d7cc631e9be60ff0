//! Threads for one world's step (spec/fast-path.md, "Threads"): a rayon pool built once,
//! by [`Threads::new`], and shared by the stages that split their work over it. One
//! thread is no pool at all: every stage then runs its single-threaded code and rayon is
//! never called. Each parallel stage writes only its own pairs' or grains' outputs and
//! sums them in the single-threaded order, so every thread count gives the same bits.

use super::EngineError;
use std::sync::Arc;

/// The worker threads of one world (and the fluid coupling around it); not state.
#[derive(Clone, Debug, Default)]
pub struct Threads {
    /// None for one thread.
    pool: Option<Arc<rayon::ThreadPool>>,
}

impl Threads {
    /// The allowed counts (`[run] threads`, `--threads`).
    pub const RANGE: std::ops::RangeInclusive<usize> = 1..=64;

    /// `n` worker threads (1 to 64), every one started before it returns; 1 builds no pool.
    pub fn new(n: usize) -> Result<Threads, EngineError> {
        if !Self::RANGE.contains(&n) {
            return Err(EngineError::BadThreads(n));
        }
        let pool = (n > 1)
            .then(|| {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(n)
                    .thread_name(|k| format!("surfdem-step-{k}"))
                    .build()
                    .map_err(|e| EngineError::ThreadPool(n, e.to_string()))
            })
            .transpose()?;
        // rayon starts its workers in the background, and a starting thread allocates (its
        // name, its stack guard). Waiting here for each to run once keeps that out of the
        // steps on a loaded machine, where a worker could still be starting many steps in
        // (tests/no_allocation.rs saw it 1 time in 5 with both cores busy).
        if let Some(p) = &pool {
            p.broadcast(|_| ());
        }
        Ok(Threads {
            pool: pool.map(Arc::new),
        })
    }

    /// Number of threads (1 without a pool).
    pub fn count(&self) -> usize {
        self.pool.as_ref().map_or(1, |p| p.current_num_threads())
    }

    /// The pool, None for one thread.
    pub fn pool(&self) -> Option<&rayon::ThreadPool> {
        self.pool.as_deref()
    }

    /// Runs `f` on the pool (the calling thread waits), or on the calling thread when
    /// there is none. Entering the pool once for a whole step, or for many, makes each
    /// stage's split a `rayon::join` among its threads rather than a hand-over from
    /// outside (a wake-up and a wait per stage); a stage's own `install` then runs in place.
    pub fn enter<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        match &self.pool {
            None => f(),
            Some(pool) => pool.install(f),
        }
    }
}
