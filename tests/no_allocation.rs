//! No allocation per step (developers' standards: "speed is part of correctness"). A
//! counting global allocator records every allocation made by the test's own thread
//! while it steps a model that has warmed up (neighbour lists built, scratch sized): the dry benchmark bed (2000 grains, neighbour rebuilds included), and the
//! coupled golden beds of spheres and of composites (eq 3.12 forces, slab weights,
//! the column's implicit step).

mod scene_support;
use scene_support::*;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use surfdem::engine::Engine;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
/// Count every thread's allocations (the worker threads of a pool too), not only the
/// counting thread's; the tests hold `ONE_AT_A_TIME` so that no other test's are counted.
static EVERY_THREAD: AtomicBool = AtomicBool::new(false);
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());
thread_local! {
    /// Counting is per thread: the test harness runs other tests beside this one.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

// SAFETY: forwards to the system allocator; the counter has no effect on the memory.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) || EVERY_THREAD.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.with(Cell::get) || EVERY_THREAD.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by this thread while `f` runs.
/// Allocations made while `f` runs: by this thread, or by every thread if `threads` > 1.
fn allocations_during(threads: usize, f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    COUNTING.with(|c| c.set(true));
    EVERY_THREAD.store(threads > 1, Ordering::Relaxed);
    f();
    EVERY_THREAD.store(false, Ordering::Relaxed);
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.load(Ordering::Relaxed) - before
}

/// The dry protocol of `surfdem bench --bed` on benches/data/bed-2000.csv, with each
/// engine: 2000 steps and a neighbour-list rebuild. Warm-up: 100 steps and two rebuilds,
/// since the contact list double-buffers its pair arrays for the history merge and the
/// second buffer is sized at the first rebuild (48 allocations there, measured; none
/// after); the fast engine's pass-1 buffers grow to the largest pair list seen.
#[test]
fn dry_bed_steps_without_allocating() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    for (engine, threads) in [(Engine::Reference, 1), (Engine::Fast, 1), (Engine::Fast, 2)] {
        let path = std::path::Path::new(ROOT).join("benches/data/bed-2000.csv");
        let mut world = surfdem::bed::benchmark::read(&path)
            .unwrap()
            .world()
            .unwrap();
        world.set_engine(engine);
        world.set_threads(surfdem::engine::Threads::new(threads).unwrap());
        for _ in 0..2 {
            world.run(50);
            world.rebuild_neighbours();
        }
        world.run(10);
        let n = allocations_during(threads, || {
            world.run(2000);
            world.rebuild_neighbours();
            world.run(10);
        });
        assert_eq!(
            n, 0,
            "{engine:?} on {threads} threads: {n} allocations in 2010 steps and a rebuild"
        );
    }
}

/// The coupled golden scenes (spec/golden.md), stepped through `Model::step` as
/// `surfdem run` does, with each engine: 400 steps after 100 of warm-up.
#[test]
fn coupled_models_step_without_allocating() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    for (bed, engine, threads) in [Bed::Spheres, Bed::Composites].into_iter().flat_map(|b| {
        [
            (b, Engine::Reference, 1),
            (b, Engine::Fast, 1),
            (b, Engine::Fast, 2),
        ]
    }) {
        let dir = scratch("no_allocation");
        let path = dir.join("s.toml");
        std::fs::write(&path, settled_scene(90.0, 0.0, bed, MATERIAL)).unwrap();
        let scene = surfdem::scene::Scene::new(surfdem::scene::load(&path).unwrap()).unwrap();
        let mut model = surfdem::sim::Model::new(&scene).unwrap();
        model.set_engine(engine);
        model.set_threads(threads).unwrap();
        (0..100).for_each(|_| model.step());
        // `Model::run` enters a pool once, as `surfdem run` does for the whole run: a
        // hand-over into a pool from outside costs rayon's queue a block every 63.
        let n = allocations_during(threads, || model.run(400));
        assert_eq!(
            n, 0,
            "{engine:?} on {threads} threads: {n} allocations in 400 coupled steps"
        );
    }
}
