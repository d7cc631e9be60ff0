//! The fast engine against the reference (spec/fast-path.md): the same scene stepped by
//! both gives the same state bit for bit, on contact-heavy scenes: the settled golden
//! beds of spheres (velocity Verlet and Gear) and of composites avalanching dry on a
//! 60° slope, contacts across the periodic seam, and coupled transport on both beds.
//!
//! "Same" is exact equality of every value of `World::for_each_state_value` (positions,
//! velocities, spins, angular momenta, orientations, live contacts' a_max and ξ, plane
//! history), compared every `EVERY` steps, and for `surfdem run` the bytes of every
//! output file. No tolerance: the fast engine is only allowed other scratch.

mod scene_support;

use surfdem::engine::{Engine, Threads, World};

const EVERY: u64 = 500;

/// The bits of every state value of `w`.
fn state_bits(w: &World) -> Vec<u64> {
    let mut bits = Vec::new();
    w.for_each_state_value(|x| bits.push(x.to_bits()));
    bits
}

/// Steps `world` with each engine for `steps` steps and requires equal state bits at
/// every `EVERY` steps; returns the fast world at the end.
fn same_bits(world: World, steps: u64) -> World {
    let mut reference = world.clone();
    reference.set_engine(Engine::Reference);
    let mut fast = world;
    fast.set_engine(Engine::Fast);
    for block in 0..steps / EVERY {
        reference.run(EVERY);
        fast.run(EVERY);
        assert!(
            state_bits(&reference) == state_bits(&fast),
            "states differ after {} steps",
            (block + 1) * EVERY
        );
    }
    assert_eq!(
        reference.stats().max_overlap_fraction.to_bits(),
        fast.stats().max_overlap_fraction.to_bits()
    );
    fast
}

/// The golden bed `bed` (spec/golden.md: settled, one contact network) dry, on a
/// `beta_deg` slope (eq 4.5: gravity rotated), stepped by `stepper`: at 60°, beyond
/// repose (μ = 1), the bed avalanches, so contacts load, unload, slide and break, across the periodic seam too.
fn dry_bed(bed: scene_support::Bed, beta_deg: f64, stepper: &str) -> World {
    use scene_support::*;
    let bed = match bed {
        Bed::Spheres => format!("[bed]\nfile = \"{ROOT}/golden/beds/spheres.csv\"\n"),
        Bed::Composites => read(&std::path::Path::new(ROOT).join("golden/beds/composites.toml")),
    };
    let text = format!(
        "[run]\nduration_s = 0.01\ndt_s = 2e-7\noutput_interval_s = 0.001\nstepper = \"{stepper}\"\n\n\
         [domain]\nlx_m = 0.006\nly_m = 0.005\nbeta_deg = {beta_deg}\n\n\
         [effects]\ngravity = true\ncontacts = true\nplane = true\nrotation = true\nfluid = false\n\n\
         [material]\n{MATERIAL}\n{bed}"
    );
    let loaded = surfdem::scene::load::parse(std::path::Path::new("dry.toml"), text).unwrap();
    let scene = surfdem::scene::Scene::new(loaded).unwrap();
    let model = surfdem::sim::Model::new(&scene).unwrap();
    model.world().unwrap().clone()
}

/// One engine default (spec/engine.md, "The engine choice"): a scene without
/// `run.engine`, `World::new` itself (through the repose bed, which sets no engine), and
/// a world read back from a checkpoint's bytes all take `Engine::default()`, the fast
/// engine, so no path runs the reference without saying so.
#[test]
fn one_engine_default_for_scenes_worlds_repose_and_checkpoints() {
    assert_eq!(Engine::default(), Engine::Fast);
    let scene_world = dry_bed(scene_support::Bed::Spheres, 0.0, "velocity_verlet");
    assert_eq!(scene_world.engine(), Engine::default());
    let setup = surfdem::repose::ReposeSetup {
        grains: 20,
        ..surfdem::repose::ReposeSetup::seed_spheres()
    };
    let mut repose = surfdem::scene::repose::world(&setup).unwrap();
    assert_eq!(repose.engine(), Engine::default());
    repose.set_engine(Engine::Reference);
    let bytes = postcard::to_stdvec(&repose).unwrap();
    let resumed: World = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(resumed.engine(), Engine::default());
}

/// Live contacts whose two elements sit on opposite sides of the x or y seam.
fn contacts_across_seam(w: &World) -> usize {
    let [lx, ly] = [w.periodic_box().x.length, w.periodic_box().y.length];
    let c = w.contacts();
    let pos = &w.elements().position;
    (0..c.len())
        .filter(|&k| c.a_max[k] > 0.0)
        .filter(|&k| {
            let d = pos[c.j[k] as usize] - pos[c.i[k] as usize];
            d.x.abs() > 0.5 * lx || d.y.abs() > 0.5 * ly
        })
        .count()
}

/// Bodies that moved more than `dist` (m) from where they started.
fn moved(start: &World, end: &World, dist: f64) -> usize {
    (0..start.len())
        .filter(|&b| (end.bodies().position[b] - start.bodies().position[b]).norm() > dist)
        .count()
}

/// [`same_bits`] on the avalanching `bed` for `steps` steps; the bed must have flowed
/// (more than `moving` grains moved 1 µm) and kept its contact network (more than
/// `live` live contacts at the end).
fn avalanche(bed: scene_support::Bed, stepper: &str, steps: u64, moving: usize, live: usize) {
    let start = dry_bed(bed, 60.0, stepper);
    let end = same_bits(start.clone(), steps);
    let n_moved = moved(&start, &end, 1e-6);
    assert!(n_moved > moving, "{n_moved} grains moved 1 µm");
    let n_live = end.contacts().active();
    assert!(n_live > live, "{n_live} live contacts");
}

#[test]
fn fast_equals_reference_on_an_avalanching_sphere_bed_velocity_verlet() {
    avalanche(
        scene_support::Bed::Spheres,
        "velocity_verlet",
        10_000,
        20,
        50,
    );
}

#[test]
fn fast_equals_reference_on_an_avalanching_sphere_bed_gear() {
    avalanche(scene_support::Bed::Spheres, "gear", 5_000, 10, 50);
}

#[test]
fn fast_equals_reference_across_the_periodic_seam() {
    let w = dry_bed(scene_support::Bed::Spheres, 60.0, "velocity_verlet");
    let across = contacts_across_seam(&w);
    assert!(across >= 5, "only {across} live contacts across the seam");
    let end = same_bits(w, 5_000);
    assert!(contacts_across_seam(&end) >= 5);
}

#[test]
fn fast_equals_reference_on_an_avalanching_composite_bed() {
    avalanche(
        scene_support::Bed::Composites,
        "velocity_verlet",
        5_000,
        10,
        30,
    );
}

/// `surfdem run` of `scene` with `engine = reference` and `fast`: every output file and
/// the final-state hash are the same bytes.
fn same_run_outputs(name: &str, scene: &str) {
    use scene_support::*;
    let dir = scratch(name);
    let mut hashes = Vec::new();
    for engine in ["reference", "fast"] {
        let text = scene.replacen("[run]\n", &format!("[run]\nengine = \"{engine}\"\n"), 1);
        std::fs::write(dir.join(format!("{engine}.toml")), text).unwrap();
        let s = ok(
            &dir,
            &["run", &format!("{engine}.toml"), "--out", engine, "--quiet"],
        );
        hashes.push(s["final_state_hash"].as_str().unwrap().to_string());
    }
    assert_eq!(hashes[0], hashes[1]);
    let files = ["flux.csv", "profiles.csv"];
    assert_same_files(&dir.join("reference"), &dir.join("fast"), &files);
}

#[test]
fn fast_equals_reference_in_coupled_transport_on_spheres() {
    use scene_support::*;
    let scene = settled_scene(90.0, 5.0, Bed::Spheres, MATERIAL)
        .replace("duration_s = 0.01", "duration_s = 0.004");
    same_run_outputs("fast_coupled_spheres", &scene);
}

#[test]
fn fast_equals_reference_in_coupled_transport_on_composites() {
    use scene_support::*;
    let scene = settled_scene(90.0, 0.0, Bed::Composites, MATERIAL)
        .replace("duration_s = 0.01", "duration_s = 0.001");
    same_run_outputs("fast_coupled_composites", &scene);
}

#[test]
fn fast_equals_reference_with_an_inert_fluid() {
    // Every eq 3.12 term off: the fast engine skips the (zero) exchange.
    use scene_support::*;
    let mut scene = settled_scene(90.0, 0.0, Bed::Spheres, MATERIAL)
        .replace("duration_s = 0.01", "duration_s = 0.004");
    for term in ["buoyancy", "drag", "added_mass", "fluid_acceleration"] {
        scene = scene.replace(&format!("{term} = true"), &format!("{term} = false"));
    }
    assert!(!scene.contains("drag = true"));
    same_run_outputs("fast_inert_fluid", &scene);
}

/// Steps `world` (fast engine) on 1, 2 and 3 threads for `steps` steps and requires equal
/// state bits every `EVERY` steps: the pair stage's chunks (of 64 pairs at least, so
/// four or more here, split unevenly over the threads) must add each body's pair
/// results in pair-list order.
fn same_bits_on_threads(world: World, steps: u64) {
    let mut worlds: Vec<World> = [1, 2, 3]
        .into_iter()
        .map(|n| {
            let mut w = world.clone();
            w.set_threads(Threads::new(n).unwrap());
            assert_eq!(w.threads().count(), n);
            w
        })
        .collect();
    for block in 0..steps / EVERY {
        worlds.iter_mut().for_each(|w| w.run(EVERY));
        let bits = state_bits(&worlds[0]);
        for w in &worlds[1..] {
            assert!(
                state_bits(w) == bits,
                "{} threads differ from one after {} steps",
                w.threads().count(),
                (block + 1) * EVERY
            );
        }
    }
    let max = worlds[0].stats().max_overlap_fraction.to_bits();
    assert!(worlds
        .iter()
        .all(|w| w.stats().max_overlap_fraction.to_bits() == max));
}

#[test]
fn threads_give_the_bits_of_one_thread_on_avalanching_beds() {
    for bed in [scene_support::Bed::Spheres, scene_support::Bed::Composites] {
        let w = dry_bed(bed, 60.0, "velocity_verlet");
        assert!(w.contacts().len() > 3 * 64, "{} pairs", w.contacts().len());
        same_bits_on_threads(w, 3_000);
    }
}

#[test]
fn threads_out_of_range_are_refused() {
    for n in [0, 65] {
        assert_eq!(
            Threads::new(n).unwrap_err().to_string(),
            format!("threads = {n} is out of range: allowed 1 to 64")
        );
    }
    assert!(
        Threads::new(1).unwrap().pool().is_none(),
        "one thread builds no pool"
    );
}

/// `surfdem run` of coupled transport with `[run] threads` = 1, 2 and 3: every output
/// file and the final-state hash are the same bytes.
#[test]
fn threads_give_the_bytes_of_one_thread_in_coupled_transport() {
    use scene_support::*;
    let scene = settled_scene(90.0, 5.0, Bed::Spheres, MATERIAL)
        .replace("duration_s = 0.01", "duration_s = 0.002");
    let dir = scratch("threads_coupled");
    let mut hashes = Vec::new();
    for n in [1, 2, 3] {
        let text = scene.replacen("[run]\n", &format!("[run]\nthreads = {n}\n"), 1);
        std::fs::write(dir.join(format!("t{n}.toml")), text).unwrap();
        let s = ok(
            &dir,
            &[
                "run",
                &format!("t{n}.toml"),
                "--out",
                &format!("t{n}"),
                "--quiet",
            ],
        );
        hashes.push(s["final_state_hash"].as_str().unwrap().to_string());
    }
    assert!(hashes.iter().all(|h| *h == hashes[0]), "{hashes:?}");
    for n in ["t2", "t3"] {
        assert_same_files(&dir.join("t1"), &dir.join(n), &["flux.csv", "profiles.csv"]);
    }
}
