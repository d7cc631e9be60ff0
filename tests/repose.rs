//! Angle of repose (seed §5.5, spec/repose.md): a small, fast version of the protocol
//! that still separates spheres from dumbbell-like composites, determinism, and the
//! CLI's error handling.

mod scene_support;
use scene_support::scratch;
use std::f64::consts::PI;
use std::process::Command;
use surfdem::repose::{
    critical_angle, stop_angle, Failure, GrainShape, Hold, ReposeError, ReposeResult, ReposeSetup,
    Tilt,
};

/// One tilt test on the bed the scene builder makes for `s` (`surfdem repose`'s path).
fn run(s: &ReposeSetup) -> Result<ReposeResult, ReposeError> {
    Ok(surfdem::repose::run(s, surfdem::scene::repose::world(s)?))
}

/// The bed of `s` settled (`surfdem::repose::settled_bed` on the scene builder's bed).
fn settled_bed(s: &ReposeSetup) -> (surfdem::engine::World, bool, f64, f64) {
    surfdem::repose::settled_bed(s, surfdem::scene::repose::world(s).unwrap())
}

/// A 60-grain bed in a 4 d × 3 d box (bed ≈ 4.5 d thick, stoppers every 4 d), k1 = 1e4 N/m
/// and 15 steps per collision (a 6× cheaper step count than the seed's k1 = 1e5 at 30 steps;
/// the cost table in VALIDATION.md shows what k1 and dt change), tilt 1° per 0.25 s from
/// `start` after a 0.2 s ramp, no rotate-back. Failure speeds as in the bundled scenes.
fn small(shape: GrainShape, seed: u64, start: f64) -> ReposeSetup {
    ReposeSetup {
        grains: 60,
        shape,
        k1: 1e4,
        box_d: [4.0, 3.0],
        steps_per_collision: 15.0,
        tilt: Tilt {
            start_deg: start,
            step_deg: 1.0,
            hold_s: 0.25,
            max_deg: 55.0,
            ramp_s: 0.2,
            rotate_back: false,
        },
        failure: Failure {
            speeds: vec![1e-2, 1e-3, 1e-4],
            end_window: 0.2,
            sustain_s: 1.0,
        },
        seed,
        ..ReposeSetup::seed_spheres()
    }
}

const DUMBBELL: GrainShape = GrainShape::Composite {
    ratio: 0.5,
    gamma2: PI,
};

#[test]
fn small_beds_of_dumbbells_stand_steeper_than_beds_of_spheres() {
    // Two workers (seed 1 and seed 2), each running one sphere bed and one dumbbell bed.
    // Dumbbells start at 26° (11 holds saved): a dumbbell bed as weak as the sphere beds
    // (≈ 25°) would fail in its first hold, giving 26° < spheres + 4°, and fail the test.
    let runs: Vec<(f64, f64)> = std::thread::scope(|sc| {
        let jobs: Vec<_> = [1, 2]
            .map(|seed| {
                sc.spawn(move || {
                    let s = run(&small(GrainShape::Sphere, seed, 15.0)).unwrap();
                    let c = run(&small(DUMBBELL, seed, 26.0)).unwrap();
                    eprintln!(
                        "seed {seed}: spheres {:?} ({} steps, {:.1} s), dumbbells {:?} ({} steps, {:.1} s)",
                        s.angles_by_threshold, s.steps, s.wall_s, c.angles_by_threshold, c.steps, c.wall_s
                    );
                    assert!(s.settled && c.settled, "both beds settle before tilting");
                    for (name, r) in [("spheres", &s), ("dumbbells", &c)] {
                        let before: Vec<String> = r.holds.iter().map(|h| format!("{}:{:.1e}", h.angle_deg, h.max_overlap_fraction)).collect();
                        eprintln!("seed {seed}: {name} overlap by hold {}, run {:.2e}", before.join(" "), r.max_overlap_fraction);
                    }
                    (
                        s.critical_angle_deg.expect("spheres fail below 55°"),
                        c.critical_angle_deg.expect("dumbbells fail below 55°"),
                    )
                })
            })
            .into_iter()
            .collect();
        jobs.into_iter().map(|j| j.join().unwrap()).collect()
    });
    let spheres: Vec<f64> = runs.iter().map(|r| r.0).collect();
    let dumbbells: Vec<f64> = runs.iter().map(|r| r.1).collect();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (ms, mc) = (mean(&spheres), mean(&dumbbells));
    eprintln!("mean spheres {ms}°, dumbbells {mc}°");
    // Spheres: a wide band around the seed's 26°. Small beds depend on their geometry (a
    // stopper every 4 d under a 4.5 d bed; measured 23–34° per run while calibrating with
    // 48–60 grains and 0.2–0.3 s holds) and the critical hold is ≥ the true angle by up to
    // 1°, so [18, 34]° does not reject a working engine, but does reject a bed that slides at
    // once (fails in its first holds, ≤ 16°) or is as strong as the dumbbells.
    assert!(
        (18.0..=34.0).contains(&ms),
        "spheres {ms}° not in [18, 34]°"
    );
    // The seed's Fig. 5.4 rises by ≈ 10° from spheres to the dumbbell end (S ≈ 0.63), and
    // calibration runs gave 10–18°; we ask for 4°, about twice the scatter of a 2-run mean
    // difference (per-run spread ≈ 2–3°).
    assert!(
        mc > ms + 4.0,
        "dumbbells {mc}° not ≥ 4° steeper than spheres {ms}°"
    );
}

fn up(angle_deg: f64, mean_downslope_d: f64, end_speed: f64) -> Hold {
    Hold {
        angle_deg,
        rotating_back: false,
        mean_downslope_d,
        end_speed,
        peak_ke: 0.0,
        max_overlap_fraction: 0.0,
    }
}

/// The failure rule on the hold record of a measured run (250 spheres, seed 8 of
/// `campaign/out/v2-sph-cheap`, 1° per 0.5 s, values to 3 digits): a slip at 21–22°
/// (D = 1.58 and 1.72 d, still moving at the end of both holds) that was at rest from 23°
/// on, then the failure at 28°. With T* = 1 s (2 following holds) the rule reports 28° for
/// every v* from just above the bed's creep (≤ 9.2e-6) to the speed the failure reached in its first
/// hold (0.65); asking only for the next hold (T* = 0.5 s) reports the slip (21°), as would
/// a displacement threshold of 1 d.
#[test]
fn critical_angle_needs_one_second_of_motion_so_an_arrested_slip_is_not_failure() {
    let record = [
        (18.0, 6.93e-2, 8.66e-6),
        (19.0, 1.17e-4, 9.22e-6),
        (20.0, 1.39e-4, 5.69e-6),
        (21.0, 1.58, 8.09e-2),
        (22.0, 1.72, 1.03e-2),
        (23.0, 6.31e-2, 4.59e-7),
        (24.0, 7.96e-5, 7.90e-7),
        (25.0, 1.03e-4, 1.05e-6),
        (26.0, 1.16e-4, 1.20e-9),
        (27.0, 7.27e-4, -6.00e-8),
        (28.0, 7.24, 0.649),
        (29.0, 23.4, 1.33),
        (30.0, 40.0, 2.00),
    ];
    let holds: Vec<Hold> = record.iter().map(|&(a, d, v)| up(a, d, v)).collect();
    let failure = Failure {
        speeds: vec![],
        end_window: 0.2,
        sustain_s: 1.0,
    };
    let m = failure.following_holds(0.5);
    assert_eq!(m, 2);
    for v in [1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.6] {
        assert_eq!(critical_angle(&holds, v, m), Some(28.0), "v* = {v}");
    }
    assert_eq!(critical_angle(&holds, 1e-2, 1), Some(21.0), "T* = 0.5 s");
    assert_eq!(
        critical_angle(&holds, 1.0, m),
        None,
        "1.33 at 29° is the last > 1"
    );
    assert_eq!(
        critical_angle(&holds[..12], 1e-2, m),
        None,
        "28°, 29° alone"
    );
    // Back holds are not part of the tilt-up sequence; the stop is the first at rest.
    let mut with_back = holds.clone();
    for (a, v) in [
        (29.0, 2.16),
        (18.0, 0.137),
        (17.0, 4.66e-3),
        (16.0, 5.81e-3),
        (15.0, 1.59e-6),
    ] {
        with_back.push(Hold {
            rotating_back: true,
            ..up(a, 1.0, v)
        });
    }
    assert_eq!(critical_angle(&with_back, 1e-2, m), Some(28.0));
    assert_eq!(stop_angle(&with_back, 1e-2, m), Some(17.0));
    assert_eq!(stop_angle(&with_back, 1e-3, m), Some(15.0));
    assert_eq!(stop_angle(&holds, 1e-2, m), None, "never rotated back");
    assert_eq!(stop_angle(&with_back, 3.0, m), None, "never failed at 3");
}

/// After failure gravity is rotated back (seed §5.5) and the flow must stop at a positive
/// tilt: a bed of frictional spheres dissipates, so on a slope well below its failure
/// angle it comes to rest (seed run: stops 13–21° after failing at 22–27°). A tilt that did
/// not follow the schedule back, or a step that fed energy into the flow, would keep the
/// bed moving to 0° (no stop angle) or stop it only near 0°; the bound 5° leaves room for an
/// energetic flow of this small bed.
#[test]
fn rotated_back_the_failed_bed_comes_to_rest_below_its_critical_angle() {
    let mut s = small(GrainShape::Sphere, 1, 18.0);
    s.tilt.rotate_back = true;
    let r = run(&s).unwrap();
    let crit = r.critical_angle_deg.expect("spheres fail below 55°");
    let stop = r.stop_by_threshold[0].expect("the flow stops before 0°");
    eprintln!(
        "critical {crit}°, stop {stop}°, {} holds, {:.1} s",
        r.holds.len(),
        r.wall_s
    );
    assert!(
        stop > 5.0 && stop < crit,
        "stop {stop}° not in (5°, {crit}°)"
    );
    // The run ends at the first back hold at rest for the smallest v* (1e-3).
    let last = r.holds.last().unwrap();
    assert!(last.rotating_back && last.end_speed < 1e-3 && last.angle_deg <= stop);
}

#[test]
fn the_same_seed_gives_the_same_angle_and_history() {
    let mut a = small(GrainShape::Sphere, 7, 20.0);
    a.tilt.max_deg = 23.0;
    let r1 = run(&a).unwrap();
    let r2 = run(&a).unwrap();
    assert_eq!(r1.steps, r2.steps);
    assert_eq!(r1.angles_by_threshold, r2.angles_by_threshold);
    // Bit-identical hold records: every displacement and KE of the run.
    assert_eq!(r1.holds, r2.holds);
    // A different seed moves the lattice jitter, so the history differs.
    a.seed = 8;
    let r3 = run(&a).unwrap();
    assert_ne!(r1.holds, r3.holds);
}

fn scene_text(extra: &str) -> String {
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/repose-spheres.toml"
    ))
    .unwrap();
    format!("{base}\n{extra}")
}

/// Runs the binary on a scene text; returns (exit code, stderr).
fn cli(name: &str, text: &str) -> (Option<i32>, String) {
    let (code, _, err) = command(name, text, &["repose"], true);
    (code, err)
}

/// `surfdem ARGS… SCENE [--out OUT]` on a scene text: (exit code, stdout, stderr).
fn command(name: &str, text: &str, args: &[&str], out: bool) -> (Option<i32>, String, String) {
    let dir = scratch(&format!("repose-test-{name}"));
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, text).unwrap();
    let mut c = Command::new(env!("CARGO_BIN_EXE_surfdem"));
    c.args(args).arg(&scene);
    if out {
        c.arg("--out").arg(dir.join("out"));
    }
    let o = c.output().unwrap();
    let text = |b: Vec<u8>| String::from_utf8(b).unwrap();
    (o.status.code(), text(o.stdout), text(o.stderr))
}

/// `surfdem check` takes a repose scene (its `[tilt]` marks it): the bundled one passes,
/// reporting one setup and a bed of the grains plus the stopper row (six spheres one
/// diameter apart across a box six diameters wide); an out-of-range value is refused as
/// `surfdem repose` refuses it, naming the file, the field and the range.
/// A repose scene is a scene (issue 37; spec/repose.md, "Through the scene builder"): its
/// transport-scene form, written as a TOML scene file and read by the scene loader, builds
/// the world `surfdem repose` steps, bit for bit; the bed has `grains` mobile grains over
/// one row of touching stoppers at x = L_x/2, and dt is the engine's own t_c /
/// steps_per_collision, with no margin (`engine::timestep::choose_dt`).
#[test]
fn a_repose_scene_builds_through_the_scene_builder() {
    use surfdem::engine::timestep::{choose_dt, smallest_collision_time};
    use surfdem::engine::{DtCheck, DtPolicy, World};
    use surfdem::particle::BodyKind;
    let composite = GrainShape::Composite {
        ratio: 0.5,
        gamma2: 5.0 * PI / 8.0,
    };
    for shape in [GrainShape::Sphere, composite] {
        let s = ReposeSetup {
            grains: 40,
            shape,
            ..ReposeSetup::seed_spheres()
        };
        let w = surfdem::scene::repose::world(&s).unwrap();
        let file = surfdem::scene::repose::scene_file(&s);
        let path = scratch(&format!("repose-as-scene-{}", w.len())).join("scene.toml");
        std::fs::write(&path, toml::to_string(&file).unwrap()).unwrap();
        let scene = surfdem::scene::Scene::new(surfdem::scene::load(&path).unwrap()).unwrap();
        let set = scene.particle_set().unwrap();
        let tc = smallest_collision_time(&set.bodies, s.k1);
        let again = World::new(scene.config().unwrap(), set).unwrap();
        assert_eq!(again.len(), w.len());
        for i in 0..w.len() {
            assert_eq!(again.position(i), w.position(i), "body {i}");
            assert_eq!(again.orientation(i), w.orientation(i), "body {i}");
        }
        assert_eq!(again.config(), w.config());
        let check = DtCheck {
            steps_per_collision: s.steps_per_collision,
            policy: DtPolicy::Refuse,
        };
        assert_eq!(w.config().dt, choose_dt(None, tc, check).unwrap().0);
        let d = 2.0 * s.radius;
        let (lx, ds) = (s.box_d[0] * d, s.stopper_d * d);
        let kind = &w.bodies().kind;
        let stoppers: Vec<usize> = (0..w.len())
            .filter(|&i| kind[i] == BodyKind::Fixed)
            .collect();
        assert_eq!(w.len() - stoppers.len(), s.grains);
        // 6 d of box along y over stoppers 1 d wide: six, touching.
        assert_eq!(stoppers.len(), 6);
        for &i in &stoppers {
            let c = w.position(i);
            // The world keeps positions wrapped into the box: x to within round-off.
            assert!((c.x - 0.5 * lx).abs() <= 1e-12 * lx, "stopper {i}: {c:?}");
            assert_eq!(c.z, 0.5 * ds, "stopper {i}");
        }
    }
}

#[test]
fn check_validates_a_repose_scene_with_its_ranges() {
    let (code, out, err) = command("check-ok", &scene_text(""), &["check"], false);
    assert_eq!(code, Some(0), "stderr: {err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["kind"], "repose", "{v}");
    assert_eq!(v["setups"].as_array().map(Vec::len), Some(1), "{v}");
    assert_eq!(v["built"]["bodies"][0], 250 + 6, "{v}");
    let text = scene_text("").replace("restitution = 0.6", "restitution = 1.5");
    let (code, _, err) = command("check-bad", &text, &["check"], false);
    assert_eq!(code, Some(2), "stderr: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    for named in ["scene.toml", "material.restitution", "(0, 1]"] {
        assert!(err.contains(named), "{named}: {err}");
    }
}

/// `--set` into the scene's own folder would write the scene as run over the scene itself:
/// refused in one line, the scene file left as it was (no data lost).
#[test]
fn set_refuses_to_overwrite_its_own_scene() {
    let dir = scratch("repose-test-set-onto-itself");
    let scene = dir.join("scene.toml");
    let text = scene_text("");
    std::fs::write(&scene, &text).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_surfdem"))
        .args(["repose", "--set", "tilt.step_deg=0.5", "--out"])
        .arg(&dir)
        .arg(&scene)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(
        err.contains("overwrite") && err.contains("scene.toml"),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&scene).unwrap(), text);
}

#[test]
fn cli_rejects_an_unknown_key_with_file_and_key_on_one_line() {
    let text = scene_text("").replace("[tilt]\n", "[tilt]\nhold_time = 2.0\n");
    let (code, err) = cli("unknown", &text);
    assert_eq!(code, Some(2), "stderr: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(err.contains("scene.toml"), "{err}");
    assert!(err.contains("hold_time"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn cli_rejects_out_of_range_values_naming_field_and_range() {
    for (name, from, to, field, range) in [
        (
            "restitution",
            "restitution = 0.6",
            "restitution = 1.5",
            "material.restitution",
            "(0, 1]",
        ),
        (
            "step",
            "step_deg = 1.0",
            "step_deg = 0.0",
            "tilt.step_deg",
            "(0, 10]",
        ),
        (
            "sustain",
            "sustain_s = 1.0",
            "sustain_s = -1.0",
            "failure.sustain_s",
            "[0, 100] s",
        ),
        (
            "window",
            "end_window = 0.2 ",
            "end_window = 1.5 ",
            "failure.end_window",
            "(0, 1] of a hold",
        ),
        (
            "grains",
            "grains = 250",
            "grains = 0",
            "grains",
            "[1, 100000]",
        ),
    ] {
        let text = scene_text("").replace(from, to);
        assert_ne!(text, scene_text(""), "{from} is in the bundled scene");
        let (code, err) = cli(name, &text);
        assert_eq!(code, Some(2), "stderr: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
        assert!(err.contains("scene.toml"), "{err}");
        assert!(err.contains(field) && err.contains(range), "{err}");
    }
    // A composite with γ2 outside [0, π] names the scene's key.
    let text = scene_text("").replace(
        "kind = \"sphere\"",
        "kind = \"composite\"\nratio = 0.5\ngamma2_rad = [0.5, 4.0]",
    );
    let (code, err) = cli("gamma", &text);
    assert_eq!(code, Some(2), "stderr: {err}");
    assert!(err.contains("shape.gamma2_rad = 4"), "{err}");
}

/// `World::set_gravity` (used for the tilt, eq 4.5) takes effect exactly at the step
/// boundary: a free sphere falling under g1 for n1 steps, then g2 for n2 steps, has velocity
/// g1 n1 dt + g2 n2 dt. Velocity Verlet is exact for piecewise constant forces, so the only
/// error is round-off (1e-12 relative); forgetting the m Δg correction of the force already
/// evaluated would leave an error of (g2 − g1) dt/2, 3e-4 relative here.
#[test]
fn set_gravity_changes_the_force_from_the_next_step_on() {
    use nalgebra::Vector3;
    use surfdem::engine::{Config, ContactModel, DtCheck, DtPolicy, Effects, Stepper, World};
    use surfdem::particle::ParticleSet;
    let mut p = ParticleSet::new();
    let z = Vector3::zeros();
    p.add_sphere(Vector3::new(0.01, 0.01, 1.0), z, z, 1e-3, 2650.0)
        .unwrap();
    let dt = 1e-4;
    let g1 = Vector3::new(0.0, 0.0, -9.81);
    let cfg = Config {
        dt,
        stepper: Stepper::VelocityVerlet,
        effects: Effects {
            gravity: Some(g1),
            contacts: false,
            plane: false,
            rotation: true,
        },
        contact: ContactModel::new(1e5, 0.6, 1.0).unwrap(),
        box_lengths: [0.02, 0.02],
        skin: None,
        dt_check: DtCheck {
            steps_per_collision: 30.0,
            policy: DtPolicy::Refuse,
        },
    };
    let mut w = World::new(cfg, p).unwrap();
    w.run(500);
    let g2 = Vector3::new(-9.81 * 0.5, 0.0, -9.81 * 0.75f64.sqrt());
    w.set_gravity(Some(g2));
    w.run(500);
    let expected = (g1 + g2) * (500.0 * dt);
    let err = (w.velocity(0) - expected).norm() / expected.norm();
    assert!(err < 1e-12, "relative velocity error {err:e}");
}

/// Gentle deposition (spec/bed.md, "Settling"; issue 15): the seed's composite bed
/// (250 grains, R1 = 2.5 mm, R2:R1 = 0.5, γ2 = 5π/8, k1 = 10⁵ N/m) settled from the
/// lattice as today (a free fall from up to ~0.35 m, landing at ~2.6 m/s) and with speeds
/// capped to 0.3 m/s (an impact overlap v √(m*/k1) of ~0.2 % of d), given 5 s. Today's
/// settle leaves overlaps above the seed's 1 % (1.5–1.7 %, VALIDATION.md); the gentle one
/// must keep them below 1 % and settle. Prints both overlaps and bed heights (the packing) for VALIDATION.md.
///   cargo test --release --test repose -- --ignored gentle_deposition
#[test]
#[ignore = "about a minute of release time per seed"]
fn gentle_deposition_keeps_composite_overlaps_below_one_percent() {
    for seed in [1, 2] {
        let mut s = ReposeSetup::seed_spheres();
        s.shape = GrainShape::Composite {
            ratio: 0.5,
            gamma2: 5.0 * PI / 8.0,
        };
        s.lattice_gap = 0.05;
        s.seed = seed;
        let (today, _, _, h_today) = settled_bed(&s);
        s.settle_max_speed = Some(0.3);
        s.settle_max_s = 5.0;
        let (gentle, settled, ke, h_gentle) = settled_bed(&s);
        let (o_today, o_gentle) = (
            today.stats().max_overlap_fraction,
            gentle.stats().max_overlap_fraction,
        );
        println!(
            "seed {seed}: max overlap today {:.3} %, gentle {:.3} %; mean height today {h_today:.3} d, gentle {h_gentle:.3} d; gentle settled {settled} (KE {ke:.1e} m g d) at {:.2} s vs {:.2} s",
            100.0 * o_today,
            100.0 * o_gentle,
            gentle.time(),
            today.time()
        );
        assert!(settled, "the gentle bed settles");
        assert!(o_gentle < 0.01, "gentle deposition overlap {o_gentle}");
    }
}

/// `surfdem repose --threads 2` gives the same runs as `--threads 1` (rayon pool, results
/// in job order): repose.csv equal but for its wall-time column, holds.csv equal.
/// A 20-grain bed, two repeats, three short holds: about a second.
#[test]
fn cli_runs_the_same_on_one_or_two_threads() {
    let mut text = scene_text("");
    for (key, value) in [
        ("grains", "20"),
        ("box_d", "[4.0, 3.0]"),
        ("repeats", "2"),
        ("max_s", "0.2"),
        ("start_deg", "20.0"),
        ("step_deg", "10.0"),
        ("hold_s", "0.05"),
        ("max_deg", "40.0"),
        ("ramp_s", "0.05"),
        ("sustain_s", "0.05"),
    ] {
        let start = text.find(&format!("\n{key} = ")).unwrap() + 1;
        let end = start + text[start..].find('\n').unwrap();
        text.replace_range(start..end, &format!("{key} = {value}"));
    }
    let dir = scratch("repose-threads");
    std::fs::write(dir.join("s.toml"), &text).unwrap();
    let run = |threads: &str| {
        let out = dir.join(format!("o{threads}"));
        let status = Command::new(env!("CARGO_BIN_EXE_surfdem"))
            .args([
                "repose",
                "s.toml",
                "--out",
                out.to_str().unwrap(),
                "--threads",
                threads,
            ])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert_eq!(
            status.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&status.stderr)
        );
        let read = |f: &str| std::fs::read_to_string(out.join(f)).unwrap();
        let header = read("repose.csv").lines().next().unwrap().to_string();
        let wall = header.split(',').position(|c| c == "wall_s").unwrap();
        let rows: Vec<Vec<String>> = read("repose.csv")
            .lines()
            .map(|l| {
                let mut cells: Vec<String> = l.split(',').map(String::from).collect();
                cells.remove(wall);
                cells
            })
            .collect();
        (rows, read("holds.csv"))
    };
    let (one, two) = (run("1"), run("2"));
    assert_eq!(one.0.len(), 3, "a header and two runs");
    assert_eq!(one, two);
}
