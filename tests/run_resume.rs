//! `surfdem run` end to end: outputs, resume bit for bit, effects that are off.

mod scene_support;
use scene_support::*;

/// Runs `dir/s.toml` whole (into `whole/`) and stopped after `stop` steps then resumed
/// (into `part/`, with the options `resume_with`), both with --trace, calling `between`
/// on the stopped folder before resuming; returns (whole, stopped, resumed) summaries.
fn whole_and_resumed_with(
    dir: &std::path::Path,
    stop: &str,
    resume_with: &[&str],
    between: impl Fn(&std::path::Path),
) -> [serde_json::Value; 3] {
    let run = |out: &str, extra: &[&str]| {
        let mut args = vec!["run", "s.toml", "--out", out, "--quiet", "--trace"];
        args.extend_from_slice(extra);
        ok(dir, &args)
    };
    let whole = run("whole", &[]);
    let stopped = run("part", &["--stop-after", stop]);
    between(&dir.join("part"));
    let mut args = vec!["run", "--resume", "part", "--quiet"];
    args.extend_from_slice(resume_with);
    let resumed = ok(dir, &args);
    [whole, stopped, resumed]
}

/// [`whole_and_resumed_with`] and no options.
fn whole_and_resumed(
    dir: &std::path::Path,
    stop: &str,
    between: impl Fn(&std::path::Path),
) -> [serde_json::Value; 3] {
    whole_and_resumed_with(dir, stop, &[], between)
}

/// The whole and the resumed run (see [`whole_and_resumed`]) ended in the same state and
/// wrote the same bytes to each of `files`.
fn assert_same_outputs(
    dir: &std::path::Path,
    whole: &serde_json::Value,
    resumed: &serde_json::Value,
    files: &[&str],
) {
    assert_eq!(whole["final_state_hash"], resumed["final_state_hash"]);
    assert_same_files(&dir.join("whole"), &dir.join("part"), files);
}

/// A run killed after a checkpoint and resumed writes the same bytes and ends in the
/// same state (hash of every position, velocity and slab velocity bit) as one that
/// never stopped; the folder of the stopped run holds no final outputs.
#[test]
fn resume_equals_uninterrupted_bit_for_bit() {
    let dir = scratch("resume");
    std::fs::write(dir.join("s.toml"), coupled_scene(40, 0.004, 90.0, 0.0)).unwrap();
    let [whole, stopped, resumed] = whole_and_resumed(&dir, "2500", |part| {
        assert!(
            !part.join("flux.csv").exists(),
            "a stopped run leaves only .part files"
        );
        assert!(part.join("checkpoint.bin").exists());
    });
    assert!(stopped["stopped_at_step"].as_u64().is_some());
    assert_same_outputs(
        &dir,
        &whole,
        &resumed,
        &["flux.csv", "profiles.csv", "trace.csv"],
    );
    assert_eq!(whole["steps"], resumed["steps"]);
    assert!(
        !dir.join("part/checkpoint.bin").exists(),
        "a finished run removes its checkpoint"
    );
    // flux.csv: one row per output interval from t = 0 to the end, inclusive.
    let dt = whole["dt_s"].as_f64().unwrap();
    let every = (2e-4 / dt).round() as u64;
    let rows = read(&dir.join("whole/flux.csv")).lines().count() - 1;
    assert_eq!(rows as u64, whole["steps"].as_u64().unwrap() / every + 1);
}

/// Turning the fluid on with every eq 3.12 force off changes no grain trajectory: the
/// trace equals that of the same scene in vacuum, value for value.
#[test]
fn fluid_with_every_force_off_changes_nothing() {
    let dir = scratch("effects_off");
    let coupled = coupled_scene(30, 0.002, 0.0, 0.0);
    let inert = coupled
        .replace("buoyancy = true", "buoyancy = false")
        .replace("drag = true", "drag = false")
        .replace("added_mass = true", "added_mass = false")
        .replace("fluid_acceleration = true", "fluid_acceleration = false");
    let vacuum = inert
        .replace("fluid = true", "fluid = false")
        .replace("eddy_viscosity = true", "eddy_viscosity = false")
        .split("[fluid]")
        .next()
        .unwrap()
        .to_string()
        + &coupled[coupled.find("[bed]").unwrap()..];
    std::fs::write(dir.join("inert.toml"), inert).unwrap();
    std::fs::write(dir.join("vacuum.toml"), &vacuum).unwrap();
    let built = ok(&dir, &["check", "vacuum.toml"]);
    assert!(
        built["built"]["fluid_slabs"].is_null(),
        "a fluid-free scene builds no fluid"
    );
    ok(
        &dir,
        &["run", "inert.toml", "--out", "a", "--quiet", "--trace"],
    );
    ok(
        &dir,
        &["run", "vacuum.toml", "--out", "b", "--quiet", "--trace"],
    );
    let parse = |p: &str| -> Vec<f64> {
        read(&dir.join(p))
            .lines()
            .skip(1)
            .flat_map(|l| {
                l.split(',')
                    .map(|x| x.parse::<f64>().unwrap())
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    let (a, b) = (parse("a/trace.csv"), parse("b/trace.csv"));
    assert_eq!(a.len(), b.len());
    // == treats −0.0 and 0.0 as equal: the inert coupling may add +0.0 to a −0.0 force.
    assert!(a.iter().zip(&b).all(|(x, y)| x == y), "trajectories differ");
    assert!(
        !dir.join("b/profiles.csv").exists(),
        "no fluid, no profiles"
    );
}

/// A fluid-only scene builds no grains; `check` reports the column.
#[test]
fn fluid_only_scene_builds_no_grains() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes");
    let v = ok(std::path::Path::new(root), &["check", "stokes-layer.toml"]);
    assert!(v["built"]["grains"].is_null());
    assert_eq!(v["built"]["fluid_slabs"], 80);
}

/// `--vtk` writes one legacy PolyData frame per trace interval and a `.pvd` index that
/// lists them with their times; `surfdem plot` draws the figures from the folder.
#[test]
fn vtk_frames_index_and_plots_are_written() {
    let dir = scratch("vtk_plot");
    std::fs::write(dir.join("s.toml"), coupled_scene(12, 0.002, 45.0, 0.0)).unwrap();
    let s = ok(&dir, &["run", "s.toml", "--out", "o", "--quiet", "--vtk"]);
    let pvd = read(&dir.join("o/grains.pvd"));
    let frames: Vec<&str> = pvd.lines().filter(|l| l.contains("<DataSet")).collect();
    let dt = s["dt_s"].as_f64().unwrap();
    let every = (1e-3 / dt).round() as u64;
    assert_eq!(
        frames.len() as u64,
        s["steps"].as_u64().unwrap() / every + 1
    );
    let bodies = s["mobile_grains"].as_u64().unwrap() + s["fixed_spheres"].as_u64().unwrap();
    for f in &frames {
        let name = f
            .split("file=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        let vtk = read(&dir.join("o").join(name));
        assert!(vtk.starts_with("# vtk DataFile Version 3.0"));
        assert!(vtk.contains(&format!("POINTS {bodies} double")), "{name}");
        assert!(vtk.contains("SCALARS fixed int 1"), "{name}");
    }
    assert!(
        s["fixed_spheres"].as_u64().unwrap() > 0,
        "the scene has fixed spheres"
    );
    // The reader beside the writer (io::vtk) gets back the index and the last frame: one
    // entry per sphere, the fixed ones flagged, radii of the bed's grains.
    let index = surfdem::io::vtk::frame_index(&dir.join("o")).unwrap();
    assert_eq!(index.len(), frames.len());
    let (t, file) = index.last().unwrap();
    let frame = surfdem::io::vtk::read_frame(*t, file).unwrap();
    assert_eq!(frame.centre.len() as u64, bodies);
    let fixed = frame.fixed.iter().filter(|&&f| f).count() as u64;
    assert_eq!(fixed, s["fixed_spheres"].as_u64().unwrap());
    assert!(frame.radius.iter().all(|&r| r > 0.0 && r < 1e-2));
    // With the `charts` feature: SVG and PNG of the flux, the profiles and, from the VTK
    // frames, the snapshot (spec/plots.md).
    #[cfg(feature = "charts")]
    {
        let plotted = ok(&dir, &["plot", "o"]);
        assert_eq!(plotted["written"].as_array().unwrap().len(), 6);
        for f in ["flux.svg", "profiles.svg", "snapshot.svg"] {
            assert!(read(&dir.join("o").join(f)).contains("<svg"), "{f}");
            assert!(dir.join("o").join(f).with_extension("png").exists(), "{f}");
        }
        // The snapshot reads the frames as written: one circle per sphere of the last frame,
        // the spheres fixed to the plane grey (the frames' `fixed` field).
        let snapshot = read(&dir.join("o/snapshot.svg"));
        assert_eq!(snapshot.matches("<circle").count() as u64, bodies);
        let grey = snapshot
            .split("<circle")
            .skip(1)
            .filter(|c| c.split("/>").next().unwrap().contains("fill=\"#A0A0A0\""))
            .count() as u64;
        assert_eq!(grey, s["fixed_spheres"].as_u64().unwrap());
    }
}

/// The same with the Gear stepper (its predictor history is part of the checkpoint) and
/// an explicit composite grain (quaternion state, union slab volumes) in the fluid.
#[test]
fn resume_with_gear_and_a_composite_equals_uninterrupted() {
    let dir = scratch("resume_gear");
    let text = coupled_scene(20, 0.002, 45.0, 0.0).replace("seed = 7", "seed = 7\nstepper = \"gear\"")
        + "\n[[grains]]\ncomposite = { r1_m = 0.0005, ratio = 0.5, gamma2_rad = 1.9635 }\nposition_m = [0.003, 0.0025, 0.03]\nvelocity_m_s = [0.0, 0.0, -0.1]\nomega_rad_s = [20.0, 5.0, 0.0]\naxis = [1.0, 0.0, 1.0]\n";
    std::fs::write(dir.join("s.toml"), text).unwrap();
    let [whole, _, resumed] = whole_and_resumed(&dir, "1700", |_| ());
    assert_same_outputs(&dir, &whole, &resumed, &["flux.csv", "trace.csv"]);
    // The composite (the last body) turned: its orientation quaternion changed.
    let trace = read(&dir.join("whole/trace.csv"));
    let id = trace
        .lines()
        .last()
        .unwrap()
        .split(',')
        .nth(1)
        .unwrap()
        .to_string();
    let q: Vec<Vec<f64>> = trace
        .lines()
        .skip(1)
        .filter(|l| l.split(',').nth(1) == Some(id.as_str()))
        .map(|l| l.split(',').skip(11).map(|x| x.parse().unwrap()).collect())
        .collect();
    let turned: f64 = (0..4).map(|k| (q[0][k] - q[q.len() - 1][k]).abs()).sum();
    assert!(turned > 1e-3, "orientation change {turned}");
}

/// Resume with live contact history: the settled golden bed (golden/beds/spheres.csv)
/// under eq 2.1 (φ = 90°) stopped after 1 ms, when ~70 pairs touch (a_max > 0, eq 3.8)
/// and ~45 of them carry a tangential spring ξ ≠ 0 (eq 3.10), then resumed: the outputs and the
/// final state (hash over positions, spins, a_max, ξ, slab velocities) equal those of the
/// uninterrupted run byte for byte.
#[test]
fn resume_with_live_contact_history_equals_uninterrupted() {
    use surfdem::run::checkpoint::Checkpoint;
    let dir = scratch("resume_contacts");
    let text = settled_scene(90.0, 0.0, Bed::Spheres, MATERIAL)
        .replace("duration_s = 0.01", "duration_s = 0.004");
    std::fs::write(dir.join("s.toml"), text).unwrap();
    let [whole, _, resumed] = whole_and_resumed(&dir, "2000", |part| {
        let cp = Checkpoint::read(part).unwrap();
        let model = &cp.model;
        let c = model.world().unwrap().contacts();
        let live = c.a_max.iter().filter(|&&a| a > 0.0).count();
        let sheared = c.xi.iter().filter(|x| x.norm() > 0.0).count();
        println!(
            "checkpoint at step {}: {live} live contacts, {sheared} with |xi| > 0",
            cp.step
        );
        // Floors well below the measured 70 and 46: the point is that the checkpoint
        // carries many live springs, whatever a change to the bed does to the count.
        assert!(live >= 40, "only {live} live contacts at the checkpoint");
        assert!(sheared >= 20, "only {sheared} of {live} contacts carry xi");
    });
    assert_same_outputs(
        &dir,
        &whole,
        &resumed,
        &["flux.csv", "profiles.csv", "trace.csv"],
    );
}

/// The live-contact scene above, 4 ms, with `[run]` lines `run_lines` added, stopped after
/// 1 ms on one thread and resumed on two (`--threads 2`; the thread count is not state,
/// spec/fast-path.md "Threads"): the outputs and the final state equal those of the
/// unbroken run on one thread. Returns the scratch folder.
fn resumed_on_two_threads_matches(name: &str, run_lines: &str) -> std::path::PathBuf {
    let dir = scratch(name);
    let text = settled_scene(90.0, 0.0, Bed::Spheres, MATERIAL)
        .replace("duration_s = 0.01", "duration_s = 0.004")
        .replacen("[run]\n", &format!("[run]\n{run_lines}"), 1);
    assert!(text.contains(&format!("[run]\n{run_lines}")));
    std::fs::write(dir.join("s.toml"), text).unwrap();
    let [whole, _, resumed] = whole_and_resumed_with(&dir, "2000", &["--threads", "2"], |_| ());
    assert_same_outputs(
        &dir,
        &whole,
        &resumed,
        &["flux.csv", "profiles.csv", "trace.csv"],
    );
    dir
}

/// The fast pair kernel (the default); and `--threads 0` is refused by name.
#[test]
fn resume_on_two_threads_equals_an_unbroken_run_on_one() {
    let dir = resumed_on_two_threads_matches("resume_threads", "");
    let e = error(
        &dir,
        &["run", "--resume", "part", "--quiet", "--threads", "0"],
    );
    assert!(
        e.contains("--threads 0 is out of range: allowed an integer from 1 to 64"),
        "{e}"
    );
}

/// The same under the reference pair kernel (issue 33: the resume tests pass under both).
#[test]
fn resume_under_the_reference_kernel_equals_an_unbroken_run() {
    resumed_on_two_threads_matches("resume_reference", "engine = \"reference\"\n");
}

/// A damaged checkpoint is refused with a clear one-line error, never a panic: not a
/// checkpoint at all, another format version, truncated, one flipped bit in the body.
#[test]
fn damaged_checkpoints_are_refused_by_name() {
    use surfdem::run::checkpoint::{FILE, FORMAT_VERSION, MAGIC};
    let dir = scratch("resume_damaged");
    std::fs::write(dir.join("s.toml"), coupled_scene(20, 0.002, 90.0, 0.0)).unwrap();
    ok(
        &dir,
        &[
            "run",
            "s.toml",
            "--out",
            "part",
            "--quiet",
            "--stop-after",
            "500",
        ],
    );
    let good = std::fs::read(dir.join("part").join(FILE)).unwrap();
    assert!(good.starts_with(MAGIC));
    let mut other_format = good.clone();
    other_format[MAGIC.len()..MAGIC.len() + 4].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
    let mut flipped = good.clone();
    let last = flipped.len() - 100;
    flipped[last] ^= 0x10;
    let cases: [(&str, Vec<u8>, &str); 5] = [
        (
            "not a checkpoint",
            b"hello".to_vec(),
            "not a surfdem checkpoint",
        ),
        (
            "other format",
            other_format,
            &format!("checkpoint format {}", FORMAT_VERSION + 1),
        ),
        (
            "truncated header",
            good[..MAGIC.len() + 3].to_vec(),
            "header is incomplete",
        ),
        (
            "truncated body",
            good[..good.len() - 7].to_vec(),
            "truncated or padded",
        ),
        ("flipped bit", flipped, "checksum does not match"),
    ];
    for (what, bytes, expect) in cases {
        std::fs::write(dir.join("part").join(FILE), bytes).unwrap();
        let e = error(&dir, &["run", "--resume", "part", "--quiet"]);
        assert!(
            e.contains("cannot resume") && e.contains(expect),
            "{what}: {e}"
        );
    }
    std::fs::write(dir.join("part").join(FILE), good).unwrap();
    ok(&dir, &["run", "--resume", "part", "--quiet"]);
}
