//! Particle-steps per second of the reference engine on the settled benchmark beds
//! (benches/data, copied from ../shared/benchmarks): quartz, gravity, Walton–Braun
//! k1 = 1e5 N/m, e = 0.6, μ = 1, dt = 2e-7 s, plane z = 0, periodic x and y.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use nalgebra::Vector3;
use std::hint::black_box;
use surfdem::constants::QUARTZ_DENSITY;
use surfdem::engine::{Config, ContactModel, DtCheck, DtPolicy, Effects, Stepper, World};
use surfdem::particle::ParticleSet;

/// Reads `id,x,y,z,diameter` rows and the box from the `# box (m): x 0 LX, y 0 LY` header.
fn load(name: &str) -> World {
    let path = format!("{}/benches/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("bed file");
    let mut lengths = [0.0; 2];
    let mut p = ParticleSet::new();
    for line in text.lines() {
        if let Some(rest) = line.strip_prefix("# box (m): ") {
            let f: Vec<&str> = rest.split([' ', ',']).filter(|s| !s.is_empty()).collect();
            lengths = [f[2].parse().unwrap(), f[5].parse().unwrap()];
        } else if !line.starts_with('#') && !line.starts_with("id") && !line.is_empty() {
            let v: Vec<f64> = line.split(',').map(|s| s.parse().unwrap()).collect();
            let z = Vector3::zeros();
            p.add_sphere(
                Vector3::new(v[1], v[2], v[3]),
                z,
                z,
                0.5 * v[4],
                QUARTZ_DENSITY,
            )
            .unwrap();
        }
    }
    let config = Config {
        dt: 2e-7,
        stepper: Stepper::VelocityVerlet,
        effects: Effects::default(), // gravity −g ẑ, contacts, plane, rotation
        contact: ContactModel::new(1e5, 0.6, 1.0).unwrap(),
        box_lengths: lengths,
        skin: None,
        dt_check: DtCheck {
            policy: DtPolicy::Refuse,
            ..DtCheck::default()
        },
    };
    World::new(config, p).expect("bench world")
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
