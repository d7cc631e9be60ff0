//! Generated beds (spec/bed.md).

use nalgebra::Vector3;
use proptest::prelude::*;
use rand::SeedableRng;
use rand_pcg::Pcg64;
use surfdem::bed::bed_file::{self, BedBody};
use surfdem::bed::distribution::SizeDistribution;
use surfdem::bed::lattice::{lattice_centres, Lattice};

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn lattice_grains_never_overlap_and_fill_layers(
        n in 1usize..200, gap in 0.02f64..0.5, jitter in 0.0f64..=1.0,
        lx in 0.004f64..0.02, ly in 0.004f64..0.02, seed in 0u64..1000,
    ) {
        let d = 1.5e-3;
        let lattice = Lattice { d_max: d, gap, jitter };
        let mut rng = Pcg64::seed_from_u64(seed);
        let c = lattice_centres(&lattice, n, [lx, ly], 2e-3, &mut rng).unwrap();
        prop_assert_eq!(c.len(), n);
        let s = d * (1.0 + gap);
        let per_layer = ((lx / s).floor() * (ly / s).floor()) as usize;
        for (k, p) in c.iter().enumerate() {
            prop_assert!(p.x > 0.0 && p.x < lx && p.y > 0.0 && p.y < ly);
            // Layer k / per_layer sits at z_base + (layer + 1/2) s, exactly.
            let layer = (k / per_layer) as f64;
            prop_assert!((p.z - (2e-3 + (layer + 0.5) * s)).abs() < 1e-15);
        }
        let wrap = |x: f64, l: f64| x - l * (x / l).round();
        for a in 0..n {
            for b in 0..a {
                let dv = c[a] - c[b];
                let dist = Vector3::new(wrap(dv.x, lx), wrap(dv.y, ly), dv.z).norm();
                // Cells of size ≥ s with jitter ≤ gap·d/2 each way: distance ≥ d (1e-12 for round-off).
                prop_assert!(dist >= d * (1.0 - 1e-12), "{} {} {}", a, b, dist);
            }
        }
    }
}

#[test]
fn table_distribution_draws_number_fractions_from_mass_fractions() {
    let (d, w) = (vec![0.8e-3, 1.1e-3, 1.6e-3], vec![0.2, 0.5, 0.3]);
    let dist = SizeDistribution::Table {
        diameters: d.clone(),
        mass_fractions: w.clone(),
    };
    dist.validate("bed.distribution.table").unwrap();
    let mut rng = Pcg64::seed_from_u64(3);
    let n = 40_000;
    let mut counts = [0usize; 3];
    for _ in 0..n {
        let x = dist.sample(&mut rng);
        counts[d.iter().position(|&di| di == x).unwrap()] += 1;
    }
    let p: Vec<f64> = (0..3).map(|i| w[i] / d[i].powi(3)).collect();
    let total: f64 = p.iter().sum();
    for i in 0..3 {
        let pi = p[i] / total;
        let sigma = (n as f64 * pi * (1.0 - pi)).sqrt();
        // 4σ of the binomial count: a false failure has probability ~6e-5 per class.
        assert!(
            (counts[i] as f64 - n as f64 * pi).abs() < 4.0 * sigma,
            "class {i}: {} vs {}",
            counts[i],
            n as f64 * pi
        );
    }
}

#[test]
fn truncated_lognormal_stays_in_range_with_the_right_median() {
    let dist = SizeDistribution::king_1991();
    let SizeDistribution::Lognormal {
        median, min, max, ..
    } = dist.clone()
    else {
        unreachable!()
    };
    let mut rng = Pcg64::seed_from_u64(11);
    let mut x: Vec<f64> = (0..20_000).map(|_| dist.sample(&mut rng)).collect();
    assert!(x.iter().all(|&d| (min..=max).contains(&d)));
    x.sort_by(f64::total_cmp);
    let m = x[x.len() / 2];
    // Truncation at ln(0.7/1.1) = −0.45 and ln(1.7/1.1) = +0.44 is nearly symmetric in
    // ln d, so the median stays 1.1 mm; the sampling error of a median of 20 000 draws
    // is ~1.25 σ_ln/√n ≈ 0.13 %: 1 % tolerance.
    assert!((m / median - 1.0).abs() < 0.01, "median {m}");
}

#[test]
fn bed_file_round_trips_bit_for_bit() {
    let spheres: Vec<BedBody> = (0..50)
        .map(|k| {
            let s = k as f64;
            BedBody {
                fixed: k % 7 == 0,
                diameter: 1e-3 * (1.0 + 0.1 * (s * 0.77).sin()),
                centre: Vector3::new(
                    0.01 * (s * 1.3).cos().abs(),
                    0.0055 / 3.0 * s.sqrt(),
                    1e-3 * std::f64::consts::PI * s,
                ),
                composite: None,
            }
        })
        .collect();
    let path = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bed_round_trip.csv");
    let mut f = std::fs::File::create(&path).unwrap();
    bed_file::write(&mut f, &spheres).unwrap();
    drop(f);
    let back = bed_file::read(&path).unwrap();
    assert_eq!(back.len(), spheres.len());
    for (a, b) in spheres.iter().zip(&back) {
        assert_eq!(a.fixed, b.fixed);
        assert_eq!(a.diameter.to_bits(), b.diameter.to_bits());
        for k in 0..3 {
            assert_eq!(a.centre[k].to_bits(), b.centre[k].to_bits());
        }
    }
}
