//! Particle-steps per second of the default engine (`Engine::default()`, the fast one,
//! as for `surfdem bench --bed`) on the settled benchmark beds
//! (benches/data, copied from ../shared/benchmarks) under the dry protocol of
//! `surfdem::bed::benchmark`: quartz, gravity, Walton–Braun
//! k1 = 1e5 N/m, e = 0.6, μ = 1, dt = 2e-7 s, plane z = 0, periodic x and y.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::hint::black_box;
use std::path::Path;
use surfdem::bed::benchmark;
use surfdem::engine::World;

/// The bed file `name` under the protocol of `surfdem::bed::benchmark`.
fn load(name: &str) -> World {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("benches/data")
        .join(name);
    let bed = benchmark::read(&path).expect("bed file");
    bed.world().expect("bench world")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    g.sample_size(10);
    for name in ["bed-2000.csv", "bed-8000.csv"] {
        let mut w = load(name);
        w.run(2000); // warm-up: lists built, contacts settled into the new law
        let steps = 100;
        g.throughput(Throughput::Elements((w.len() * steps) as u64));
        g.bench_function(name, |b| {
            b.iter(|| {
                w.run(steps as u64);
                black_box(w.stats().steps)
            })
        });
        println!(
            "{name}: {} grains, {} candidate pairs, {} in contact, max overlap {:.2e} d",
            w.len(),
            w.contacts().len(),
            w.contacts().active(),
            w.stats().max_overlap_fraction
        );
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
