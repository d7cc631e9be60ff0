//! Bad input never crashes a run or leaks NaN (spec/scene.md, "Ranges"; issue 15): every
//! numeric value of the bundled scenes replaced by absurd ones. `surfdem check` must
//! answer each within a second, with a one-line error or an accepted scene; each accepted
//! coupled scene must then run (2 ms) to completion or to a guard's stop, never a panic
//! and never a NaN or infinity in an output.

mod scene_support;
use scene_support::*;
use std::path::Path;
use std::time::Instant;

const MUTATIONS: [&str; 10] = [
    "1e300", "-1e300", "0", "-1", "1e6", "1e-300", "\"one\"", "nan", "inf", "[1.0]",
];

/// Each `key = number` line of `text` with its value replaced by each mutation, and each
/// component of each `key = [numbers]` line likewise.
fn mutants(text: &str) -> Vec<(String, String)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut push = |n: usize, mutated: String| {
        let mut copy: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
        copy[n] = mutated.clone();
        out.push((mutated, copy.join("\n") + "\n"));
    };
    for (n, line) in lines.iter().enumerate() {
        let Some((key, value)) = line.split_once('=') else {
            continue;
        };
        let value = value.split('#').next().unwrap().trim();
        let array: Option<Vec<&str>> = value
            .strip_prefix('[')
            .and_then(|v| v.strip_suffix(']'))
            .map(|v| v.split(',').map(str::trim).collect())
            .filter(|items: &Vec<&str>| items.iter().all(|x| x.parse::<f64>().is_ok()));
        for m in MUTATIONS {
            if value.parse::<f64>().is_ok() {
                push(n, format!("{key}= {m}"));
            }
            for k in 0..array.as_ref().map_or(0, Vec::len) {
                let mut items = array.clone().unwrap();
                items[k] = m;
                push(n, format!("{key}= [{}]", items.join(", ")));
            }
        }
    }
    out
}

/// Every value in the run's CSV outputs (final or partial) is a finite number.
fn no_bad_numbers(dir: &Path) {
    for f in [
        "flux.csv",
        "profiles.csv",
        "flux.csv.part",
        "profiles.csv.part",
    ] {
        if let Ok(text) = std::fs::read_to_string(dir.join(f)) {
            for v in text.lines().skip(1).flat_map(|l| l.split(',')) {
                assert!(
                    v.parse::<f64>().is_ok_and(f64::is_finite),
                    "{}: {f}: {v}",
                    dir.display()
                );
            }
        }
    }
}

/// Mutates the bundled scene `scene` (see [`battery_of`]).
fn battery(scene: &str, run: bool) -> (usize, usize) {
    battery_of(
        scene,
        &read(&Path::new(ROOT).join("scenes").join(scene)),
        run,
    )
}

/// Checks every mutant of `base` (and runs the accepted ones when `run`), in a folder
/// named after `name` that holds the bundled beds.
fn battery_of(name: &str, base: &str, run: bool) -> (usize, usize) {
    let dir = scratch(&format!("mutations_{name}"));
    std::fs::create_dir_all(dir.join("beds")).unwrap();
    for bed in ["quickstart-bed.csv", "seed-scale-bed.csv"] {
        std::fs::copy(
            Path::new(ROOT).join("scenes/beds").join(bed),
            dir.join("beds").join(bed),
        )
        .unwrap();
    }
    let (mut refused, mut accepted) = (0, 0);
    for (k, (what, text)) in mutants(base).into_iter().enumerate() {
        let path = format!("m{k}.toml");
        std::fs::write(dir.join(&path), &text).unwrap();
        let clock = Instant::now();
        let out = surfdem(&dir, &["check", &path]);
        let took = clock.elapsed().as_secs_f64();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{what}: {stderr}");
        match out.status.code() {
            Some(2) => {
                refused += 1;
                assert_eq!(stderr.lines().count(), 1, "{what}: {stderr}");
                assert!(
                    stderr.starts_with(&format!("surfdem: {path}")),
                    "{what}: {stderr}"
                );
                // Refusals take milliseconds; 1 s is the bound (the 66 s of a
                // 1e6 m box was the case to catch).
                assert!(took < 1.0, "{what}: check took {took} s");
            }
            Some(0) => {
                accepted += 1;
                if run {
                    let short = text
                        .replace("duration_s = 0.8", "duration_s = 0.002")
                        .replace("duration_s = 0.01", "duration_s = 0.002");
                    std::fs::write(dir.join(&path), short).unwrap();
                    let o = format!("o{k}");
                    let r = surfdem(&dir, &["run", &path, "--out", &o, "--quiet"]);
                    let stderr = String::from_utf8_lossy(&r.stderr);
                    assert!(!stderr.contains("panicked"), "{what}: {stderr}");
                    assert!(
                        matches!(r.status.code(), Some(0) | Some(2)),
                        "{what}: {stderr}"
                    );
                    no_bad_numbers(&dir.join(&o));
                }
            }
            other => panic!("{what}: exit {other:?}: {stderr}"),
        }
    }
    (refused, accepted)
}

#[test]
fn mutated_quickstart_scenes_are_refused_clearly_or_run_cleanly() {
    let (refused, accepted) = battery("quickstart.toml", true);
    println!("quickstart: {refused} refused, {accepted} accepted and run");
    assert!(refused > 0 && accepted > 0);
}

#[test]
fn mutated_generated_bed_scenes_are_refused_clearly_or_accepted() {
    let (refused, accepted) = battery("quickstart-bed.toml", false);
    println!("quickstart-bed: {refused} refused, {accepted} accepted");
    assert!(refused > 0);
}

/// King's pulses on the seed-scale bed (the forcing and bed of the crash at a
/// huge `u_max_m_s`): checked only (a run is 10 s).
#[test]
fn mutated_king_scenes_are_refused_clearly_or_accepted() {
    let (refused, _) = battery("king-half-sine.toml", false);
    assert!(refused > 0);
}

/// Explicit grains with positions, velocities and spins (a huge initial velocity once
/// wrote NaN into flux.csv): every mutant refused or run 2 ms with finite outputs.
#[test]
fn mutated_explicit_grains_are_refused_clearly_or_run_cleanly() {
    let base = "[run]\nduration_s = 0.01\noutput_interval_s = 0.001\n\n[domain]\nlx_m = 0.005\nly_m = 0.005\n\n\
                [effects]\ngravity = true\ncontacts = true\nplane = true\nrotation = true\n\n\
                [material]\nk1_n_m = 10000.0\nrestitution = 0.6\nfriction = 1.0\n\n\
                [[grains]]\ndiameter_m = 0.001\nposition_m = [0.002, 0.002, 0.001]\nvelocity_m_s = [0.1, 0.0, -0.2]\nomega_rad_s = [0.0, 5.0, 0.0]\n\n\
                [[grains]]\ndiameter_m = 0.0012\nposition_m = [0.0032, 0.002, 0.001]\nvelocity_m_s = [-0.1, 0.0, 0.0]\n";
    let (refused, accepted) = battery_of("explicit", base, true);
    println!("explicit grains: {refused} refused, {accepted} accepted and run");
    assert!(refused > 0 && accepted > 0);
}

/// A reader that closes the pipe early (`surfdem check s.toml | head -1`) gets no panic
/// and no backtrace: the result is simply not read.
#[test]
fn a_closed_stdout_is_not_a_crash() {
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_surfdem"))
        .args(["check", &format!("{ROOT}/scenes/quickstart.toml")])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // closed before the scene is even loaded
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.is_empty(), "{stderr}");
    assert_eq!(out.status.code(), Some(0));
}

/// `surfdem check` prints the run's cost, so that an absurd duration shows before
/// anything runs: steps = duration / dt, particle-steps = mobile grains × steps, and the
/// estimated wall time = the measured seconds a step × steps.
#[test]
fn check_prints_the_cost_of_the_run() {
    let dir = scratch("check_cost");
    let v = ok(&dir, &["check", &format!("{ROOT}/scenes/quickstart.toml")]);
    let c = &v["cost"];
    let dt = v["time_step"]["dt_s"].as_f64().unwrap();
    let steps = c["steps"].as_f64().unwrap();
    assert_eq!(steps, (0.8 / dt).round());
    assert_eq!(c["particle_steps"].as_f64().unwrap(), 200.0 * steps);
    let per_step = c["seconds_per_step"].as_f64().unwrap();
    assert!(per_step > 0.0 && c["probe_steps"].as_u64().unwrap() > 0);
    let wall = c["estimated_wall_s"].as_f64().unwrap();
    assert!((wall / (per_step * steps) - 1.0).abs() < 1e-12, "{wall}");
}
