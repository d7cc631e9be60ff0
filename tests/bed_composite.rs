//! Composite beds (issue 36; spec/bed.md, "Composite beds"): a generated bed of
//! composites sized by equal-volume diameter, bed files with composite rows, the settle
//! phase saving them, and the committed natural-sand bed against its stated check.

mod scene_support;
use nalgebra::Vector3;
use scene_support::{scratch, ROOT};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use surfdem::bed::bed_file;
use surfdem::coupling::coupled::MixingOrigin;
use surfdem::particle::BodyKind;
use surfdem::scene::bodies::BodySpec;
use surfdem::scene::Scene;
use surfdem::shape::composite::Composite;
use surfdem::sim::Model;

/// The seed's natural-sand shape (§5.5.1: R2:R1 = 0.5, γ2 = 5π/8, sphericity 0.80).
const SHAPE: &str = "{ ratio = 0.5, gamma2_rad = 1.9634954084936207 }";

/// A still-water settle scene of `grains` composites of `SHAPE` (King sizes) in an
/// `lx` × 5.5 mm box on fixed 2 mm spheres, or (with `bed_file`) one that loads a bed.
fn scene_text(lx: f64, bed: &str, slabs: usize, h: f64) -> String {
    format!(
        "[run]\nduration_s = 0.01\noutput_interval_s = 0.001\nseed = 1\n\n\
         [domain]\nlx_m = {lx}\nly_m = 0.0055\n\n\
         [effects]\ngravity = true\ncontacts = true\nplane = true\nrotation = true\nfluid = true\n\
         buoyancy = true\ndrag = true\nadded_mass = true\nfluid_acceleration = true\n\n\
         [material]\nk1_n_m = 1e4\nrestitution = 0.6\nfriction = 1.0\n\n\
         [fluid]\nslabs = {slabs}\nslab_thickness_m = {h}\n\n\
         [forcing.steady_pressure_gradient]\na_x_m_s2 = 0.0\n\n{bed}"
    )
}

fn generated(grains: usize, settle: &str) -> String {
    format!(
        "[bed]\ngrains = {grains}\nlattice_gap = 0.05\ncomposite = {SHAPE}\n\
         fixed = {{ diameter_m = 0.002, spacing_x_m = 0.0025, spacing_y_m = 0.00275 }}\n\n\
         [bed.distribution.king_1991]\n{settle}"
    )
}

fn scene(dir: &Path, name: &str, text: &str) -> Scene {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    Scene::new(surfdem::scene::load(&path).unwrap()).unwrap_or_else(|e| panic!("{e}"))
}

/// Equal-volume diameter (6V/π)^{1/3} of a composite.
fn nominal(c: &Composite) -> f64 {
    (6.0 * c.volume() / PI).cbrt()
}

#[test]
fn a_generated_composite_bed_has_king_equal_volume_sizes_random_axes_and_no_overlap() {
    // 2000 composites on the lattice of a 2 cm box: every one of the seed's shape, its
    // equal-volume diameter in King's [0.7, 1.7] mm with the sample median within 4
    // standard errors of 1.1 mm (σ_median ≈ 1.25 σ_ln / √n · 1.1 mm = 4.6 µm), axes
    // isotropic (mean axis and ⟨a_z²⟩ − 1/3 within 4 standard errors, 1/√(3n) and
    // √(4/45 n)), and no two balls of different bodies overlapping.
    let dir = scratch("bed_composite_generated");
    let s = scene(
        &dir,
        "gen.toml",
        &scene_text(0.02, &generated(2000, ""), 200, 1e-3),
    );
    let composites: Vec<_> = s
        .bodies
        .iter()
        .filter_map(|b| match b {
            BodySpec::Composite(c) => Some(c),
            BodySpec::Sphere { fixed, .. } => {
                assert!(fixed, "the only spheres are the fixed ones");
                None
            }
        })
        .collect();
    let n = composites.len();
    assert_eq!(n, 2000);
    let mut d: Vec<f64> = composites.iter().map(|c| nominal(&c.shape)).collect();
    for c in &composites {
        assert_eq!((c.ratio, c.shape.gamma2), (0.5, 1.9634954084936207));
        assert!((c.shape.sphericity() - 0.80).abs() < 0.005);
    }
    d.sort_by(f64::total_cmp);
    assert!(d[0] >= 0.7e-3 * (1.0 - 1e-12) && d[n - 1] <= 1.7e-3 * (1.0 + 1e-12));
    let median = d[n / 2];
    let se_median = 1.25 * 0.15 / (n as f64).sqrt() * 1.1e-3;
    println!("median equal-volume diameter {median:e} m (1.1e-3 ± {se_median:e})");
    assert!((median - 1.1e-3).abs() < 4.0 * se_median);
    let axes: Vec<Vector3<f64>> = composites
        .iter()
        .map(|c| c.orientation * Vector3::z())
        .collect();
    let mean = axes.iter().sum::<Vector3<f64>>() / n as f64;
    let zz = axes.iter().map(|a| a.z * a.z).sum::<f64>() / n as f64;
    println!("mean axis {mean:?}, <a_z^2> {zz}");
    assert!(mean.norm() < 4.0 * (3.0 * n as f64).sqrt().recip() * 3f64.sqrt());
    assert!((zz - 1.0 / 3.0).abs() < 4.0 * (4.0 / (45.0 * n as f64)).sqrt());
    // Lattice cells hold the largest grain in any orientation: no overlaps at all.
    let set = Model::new(&s).unwrap();
    let w = set.world().unwrap();
    assert_eq!(w.stats().max_overlap_fraction, 0.0);
    assert!(worst_overlap(&bodies_of_world(w), [0.02, 0.0055]) <= 0.0);
}

/// The balls of a bed (body, radius, centre) from a world.
fn bodies_of_world(w: &surfdem::engine::World) -> Vec<(usize, f64, Vector3<f64>, bool)> {
    let e = w.elements();
    (0..e.radius.len())
        .map(|k| {
            let b = e.body[k] as usize;
            (
                b,
                e.radius[k],
                e.position[k],
                w.bodies().kind[b] == BodyKind::Fixed,
            )
        })
        .collect()
}

/// The largest overlap between balls of different bodies, or of a mobile ball with the
/// plane z = 0, as a fraction of the smaller diameter (periodic in x and y; brute force).
fn worst_overlap(balls: &[(usize, f64, Vector3<f64>, bool)], [lx, ly]: [f64; 2]) -> f64 {
    let wrap = |d: f64, l: f64| d - l * (d / l).round();
    let mut worst = f64::NEG_INFINITY;
    for (i, &(a, ra, ca, fixed)) in balls.iter().enumerate() {
        if !fixed {
            worst = worst.max((ra - ca.z) / (2.0 * ra));
        }
        for &(b, rb, cb, _) in &balls[i + 1..] {
            if a != b {
                let d = cb - ca;
                let dist = Vector3::new(wrap(d.x, lx), wrap(d.y, ly), d.z).norm();
                worst = worst.max((ra + rb - dist) / (2.0 * ra.min(rb)));
            }
        }
    }
    worst
}

#[test]
fn bed_files_with_composites_are_checked_and_errors_name_the_line() {
    let dir = scratch("bed_composite_file");
    let header = "kind,diameter_m,x_m,y_m,z_m,ratio,gamma2_rad,q_w,q_x,q_y,q_z\n";
    let fixed = "fixed,0.002,0.001,0.001,0.001,,,,,,\n";
    let read = |rows: &str| {
        std::fs::write(dir.join("b.csv"), format!("{header}{fixed}{rows}")).unwrap();
        bed_file::read(&dir.join("b.csv"))
    };
    let good = read("composite,0.001,0.003,0.002,0.004,0.5,1.9634954084936207,1,0,0,0\n").unwrap();
    assert_eq!(good.len(), 2);
    let c = good[1].composite.unwrap();
    assert_eq!(
        c.shape,
        Composite::new(0.0005, 0.5, 1.9634954084936207).unwrap()
    );
    let err = |rows: &str| read(rows).unwrap_err().to_string();
    assert!(err("composite,0.001,0.003,0.002,0.004,0.5,1.96,0.9,0,0,0\n")
        .contains("line 3: the orientation q = (0.9, 0, 0, 0) has |q| = 0.9: it must be a unit quaternion"));
    assert!(err("composite,0.001,0.003,0.002,0.004,1.5,1.96,1,0,0,0\n")
        .contains("line 3: composite: ratio = 1.5 is out of range: allowed (0, 1] (R2:R1)"));
    assert!(err("composite,0.001,0.003,0.002,0.004,0.5,,1,0,0,0\n")
        .contains("line 3: gamma2_rad = \"\" is not a finite number"));
    assert!(err("mobile,0.001,0.003,0.002,0.004,0.5,,,,,\n")
        .contains("line 3: a mobile sphere leaves ratio, gamma2_rad, q_w, q_x, q_y, q_z empty"));
    std::fs::write(
        dir.join("s.csv"),
        "kind,diameter_m,x_m,y_m,z_m\ncomposite,0.001,0,0,0.001\n",
    )
    .unwrap();
    assert!(bed_file::read(&dir.join("s.csv")).unwrap_err().to_string().contains(
        "line 2: kind = \"composite\": allowed mobile or fixed (composite needs the composite columns)"
    ));
    // A composite whose small ball dips into the fixed sphere (their centres 0.8 mm apart,
    // radii 1 mm and 0.25 mm) is refused by the scene with both lines named.
    let shape = Composite::new(0.0005, 0.5, 1.9634954084936207).unwrap();
    let [z1, z2] = shape.sphere_centres_from_cm();
    // Axis −z: ball 2 below the CM by |z2|; put its centre 0.8 mm above the fixed centre.
    let cm_z = 0.001 + 0.0008 + z2;
    let row = format!("composite,0.001,0.001,0.001,{cm_z},0.5,1.9634954084936207,0,1,0,0\n");
    std::fs::write(dir.join("b.csv"), format!("{header}{fixed}{row}")).unwrap();
    let text = scene_text(0.006, "[bed]\nfile = \"b.csv\"\n", 20, 1e-3);
    std::fs::write(dir.join("s.toml"), &text).unwrap();
    let e = Scene::new(surfdem::scene::load(&dir.join("s.toml")).unwrap())
        .err()
        .map(|e| e.to_string())
        .unwrap();
    println!("{e} (z1 {z1}, z2 {z2})");
    assert!(
        e.contains(
            "bed.file: b.csv: line 2 overlaps line 3 by more than 1 % of the smaller diameter"
        ),
        "{e}"
    );
}

#[test]
fn settling_a_composite_bed_saves_composites_that_reload_bit_for_bit() {
    // 12 composites fall 10 ms: the bed written by the settle phase holds 12 composite
    // rows, and the model built from it (`with_bed`, as a run does) has the settled
    // positions and orientations, bit for bit, and the scene's shapes.
    let dir = scratch("bed_composite_settle");
    let settle = "[bed.settle]\nmax_time_s = 0.01\nmax_speed_m_s = 0.1\n";
    let s = scene(
        &dir,
        "s.toml",
        &scene_text(0.006, &generated(12, settle), 40, 1e-3),
    );
    let spec = s.settle.clone().unwrap();
    let (bed, report) = surfdem::run::settle::settle(&s, &spec, true).unwrap();
    assert!(report.time_s >= 0.01 - 1e-9);
    let composites = bed.iter().filter(|b| b.composite.is_some()).count();
    assert_eq!(composites, 12);
    let path = dir.join("bed.csv");
    let mut f = std::fs::File::create(&path).unwrap();
    bed_file::write(&mut f, &bed).unwrap();
    drop(f);
    let back = bed_file::read(&path).unwrap();
    assert_eq!(back, bed);
    let model = Model::new(&surfdem::run::settle::with_bed(&s, &back)).unwrap();
    let w = model.world().unwrap();
    for (k, b) in back.iter().enumerate() {
        assert_eq!(w.position(k), b.centre, "body {k}");
        if let Some(c) = b.composite {
            assert_eq!(w.orientation(k), c.orientation);
            let e = w.bodies().first_element[k] as usize;
            assert_eq!(
                [w.elements().radius[e], w.elements().radius[e + 1]],
                [c.shape.r1, c.shape.r2]
            );
        }
    }
}

/// The numbers spec/bed.md states for a bed file: bodies, median equal-volume diameter of
/// the mobile bodies, depth (the height where the solid fraction, in slabs of 0.1 mm,
/// falls through 0.3, above the fixed spheres' tops) in those medians, and the largest
/// overlap (fraction of the smaller ball diameter).
struct BedCheck {
    mobile: usize,
    median: f64,
    depth: f64,
    overlap: f64,
}

fn check_bed(csv: &Path, lx: f64) -> BedCheck {
    let bed = bed_file::read(csv).unwrap();
    let mut d: Vec<f64> = bed
        .iter()
        .filter(|b| !b.fixed)
        .map(|b| b.composite.map_or(b.diameter, |c| nominal(&c.shape)))
        .collect();
    d.sort_by(f64::total_cmp);
    let median = d[d.len() / 2];
    let base = bed
        .iter()
        .filter(|b| b.fixed)
        .map(|b| b.centre.z + 0.5 * b.diameter)
        .fold(0.0, f64::max);
    // The model's own slab concentrations (union volumes for composites) in 0.1 mm slabs.
    let dir = csv.parent().unwrap();
    let h = 1e-4;
    let text = scene_text(
        lx,
        &format!("[bed]\nfile = {:?}\n", csv.file_name().unwrap()),
        400,
        h,
    );
    // One probe per bed and process: the tests run side by side.
    let stem = csv.file_stem().unwrap().to_string_lossy();
    let probe = dir.join(format!("probe-{stem}-{}.toml", std::process::id()));
    std::fs::write(&probe, text).unwrap();
    let scene = Scene::new(surfdem::scene::load(&probe).unwrap());
    std::fs::remove_file(&probe).unwrap();
    let model = Model::new(&scene.unwrap()).unwrap();
    let surface =
        MixingOrigin::Interpolated.height(model.column().unwrap().concentration(), h, 0.3);
    let overlap = worst_overlap(&bodies_of_world(model.world().unwrap()), [lx, 0.0055]);
    BedCheck {
        mobile: d.len(),
        median,
        depth: (surface - base) / median,
        overlap,
    }
}

fn bundled(name: &str) -> PathBuf {
    Path::new(ROOT).join("scenes/beds").join(name)
}

/// A bundled composite bed against its sphere counterpart (spec/bed.md, "Composite beds"),
/// both measured by [`check_bed`] in a box `lx` long: `grains` composites of the seed's
/// shape with King equal-volume sizes, the spheres' depth in medians to `depth_tolerance`,
/// and every overlap inside a tenth of the seed's 1 %.
fn check_counterpart(
    composite_bed: &str,
    sphere_bed: &str,
    lx: f64,
    grains: usize,
    depth_tolerance: f64,
) {
    let composite = check_bed(&bundled(composite_bed), lx);
    let spheres = check_bed(&bundled(sphere_bed), lx);
    for (name, c) in [(composite_bed, &composite), (sphere_bed, &spheres)] {
        println!(
            "{name}: {} mobile, median equal-volume diameter {:.4e} m, depth {:.3} medians, largest overlap {:.4} %",
            c.mobile, c.median, c.depth, 100.0 * c.overlap
        );
    }
    let bed = bed_file::read(&bundled(composite_bed)).unwrap();
    let shapes: Vec<_> = bed.iter().filter_map(|b| b.composite).collect();
    assert_eq!(
        (composite.mobile, shapes.len()),
        (grains, grains),
        "every mobile body a composite"
    );
    for c in &shapes {
        assert_eq!((c.ratio, c.shape.gamma2), (0.5, 1.9634954084936207));
        let d = nominal(&c.shape);
        assert!((0.7e-3..=1.7e-3).contains(&(d * (1.0 - 1e-12))), "{d}");
    }
    // The sample median of n King sizes: within 4 standard errors (1.25 σ_ln/√n · 1.1 mm).
    let se = 1.25 * 0.15 / (grains as f64).sqrt() * 1.1e-3;
    assert!(
        (composite.median - 1.1e-3).abs() < 4.0 * se,
        "{}",
        composite.median
    );
    assert!(
        (composite.depth - spheres.depth).abs() < depth_tolerance,
        "{} vs {}",
        composite.depth,
        spheres.depth
    );
    // Settled gently: every overlap far inside the seed's 1 % (a tenth of it).
    assert!(composite.overlap < 0.001, "{}", composite.overlap);
}

#[test]
fn the_quickstart_sized_composite_bed_matches_its_sphere_counterpart_and_its_spec() {
    // scenes/beds/composite-quickstart-bed.csv: 205 composites on 8 fixed spheres, settled by
    //   surfdem settle scenes/composite-quickstart-bed.toml --out scenes/beds/composite-quickstart-bed.csv
    // against scenes/beds/quickstart-bed.csv. Median 1.0825 mm (σ 14 µm). One grain moves
    // the surface by V/(Lx Ly φ d50) ≈ 0.017 medians here, and 200 composites fell 0.08
    // short; allowed 0.05 (three grains).
    check_counterpart(
        "composite-quickstart-bed.csv",
        "quickstart-bed.csv",
        0.01,
        205,
        0.05,
    );
}

#[test]
fn the_seed_scale_composite_bed_matches_its_sphere_counterpart_and_its_spec() {
    // scenes/beds/composite-king-bed.csv: 1035 composites in the seed-scale box, settled by
    //   surfdem settle scenes/composite-king-bed.toml --out scenes/beds/composite-king-bed.csv
    // against scenes/beds/seed-scale-bed.csv. One grain moves the surface by ≈ 0.008
    // medians in this box; allowed 0.05 (six grains).
    check_counterpart(
        "composite-king-bed.csv",
        "seed-scale-bed.csv",
        0.02,
        1035,
        0.05,
    );
}
