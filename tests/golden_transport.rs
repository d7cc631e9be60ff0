//! Golden transport snapshots (`golden/transport_*.snap`, spec/golden.md): short coupled
//! runs on *settled* beds, so that the contact laws (eqs 3.7–3.10) carry the bed
//! throughout. The eq 2.1 waveform suite (φ = 0, 45, 90°), φ = 90° on a 5° slope
//! (eq 4.5) and a bed of composite particles (seed ch. 5). Each snapshot pins, at
//! 4 significant digits, the flux, sheet thickness, touching contacts and largest
//! overlap at six sample times, the run's mean and peak q_x, and the hash of the whole
//! final state (positions, velocities, spins, orientations, a_max, ξ, slab velocities).
//!
//! `.ci/run` runs this file under the dev and the release profile against the same
//! snapshots: the final-state hash is the same whatever the optimisation level.

mod scene_support;
use scene_support::*;
use std::path::Path;

fn golden() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/golden"));
    s.set_prepend_module_to_snapshot(false);
    s
}

/// `x` at 4 significant digits.
fn sig4(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else {
        format!("{x:.3e}")
    }
}

/// Runs `text` with `surfdem run` and renders the snapshot: the flux.csv rows (q_x,
/// sheet thickness, touching contacts, largest overlap so far), the run's mean and
/// peak q_x and the final-state hash. Asserts that contacts are in force at every
/// sample: a touching pair and a non-zero overlap.
fn render(name: &str, text: &str) -> String {
    let dir = scratch(name);
    std::fs::write(dir.join("s.toml"), text).unwrap();
    let s = ok(&dir, &["run", "s.toml", "--out", "out", "--quiet"]);
    let flux = read(&dir.join("out/flux.csv"));
    let mut lines = flux.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (t, q, sheet, ov, contacts) = (
        col("t_s"),
        col("q_x_kg_m_s"),
        col("sheet_thickness_m"),
        col("max_overlap_fraction"),
        col("active_contacts"),
    );
    let mut table =
        String::from("t_s q_x_kg_m_s sheet_thickness_m active_contacts max_overlap_fraction\n");
    for row in lines {
        let v: Vec<f64> = row.split(',').map(|x| x.parse().unwrap()).collect();
        assert!(v[contacts] > 0.0, "{name}: no contact at t = {}", v[t]);
        assert!(
            v[ov] > 0.0 && v[ov] < 0.05,
            "{name}: overlap {} at t = {}",
            v[ov],
            v[t]
        );
        table += &format!(
            "{:.3} {} {} {} {}\n",
            v[t],
            sig4(v[q]),
            sig4(v[sheet]),
            v[contacts],
            sig4(v[ov])
        );
    }
    let run = &s["run"];
    format!(
        "grains = {} mobile + {} fixed\nsteps = {}\n{table}mean_q_x_kg_m_s = {}\npeak_q_x_kg_m_s = {}\nfinal_state_hash = {}",
        s["mobile_grains"],
        s["fixed_spheres"],
        s["steps"],
        sig4(run["mean_q_x_kg_m_s"].as_f64().unwrap()),
        sig4(run["peak_q_x_kg_m_s"].as_f64().unwrap()),
        s["final_state_hash"].as_str().unwrap()
    )
}

/// The scene of snapshot `name` (see the tests below).
fn golden_scene(phi_deg: f64, beta_deg: f64, bed: Bed) -> String {
    let scene = settled_scene(phi_deg, beta_deg, bed, MATERIAL);
    match bed {
        // 4 ms sampled every 1 ms: chosen when a composite's coupled step cost ~60× a
        // sphere's; the closed-form slab volumes make it 2.2× (spec/fast-path.md), and
        // the snapshot keeps its length (a longer run would be another re-baseline).
        Bed::Composites => scene
            .replace("duration_s = 0.01", "duration_s = 0.004")
            .replace("output_interval_s = 0.002", "output_interval_s = 0.001"),
        _ => scene,
    }
}

/// Every snapshot: its name, φ (deg), bed slope β (deg) and bed.
const SNAPSHOTS: [(&str, f64, f64, Bed); 5] = [
    ("transport_eq_2_1_phi_0", 0.0, 0.0, Bed::Spheres),
    ("transport_eq_2_1_phi_45", 45.0, 0.0, Bed::Spheres),
    ("transport_eq_2_1_phi_90", 90.0, 0.0, Bed::Spheres),
    ("transport_eq_2_1_phi_90_slope_5", 90.0, 5.0, Bed::Spheres),
    (
        "transport_eq_2_1_phi_90_composites",
        90.0,
        0.0,
        Bed::Composites,
    ),
];

fn snapshot(k: usize) {
    let (name, phi, beta, bed) = SNAPSHOTS[k];
    let text = render(name, &golden_scene(phi, beta, bed));
    golden().bind(|| insta::assert_snapshot!(name, text));
}

#[test]
fn transport_eq_2_1_phi_0() {
    snapshot(0);
}

#[test]
fn transport_eq_2_1_phi_45() {
    snapshot(1);
}

#[test]
fn transport_eq_2_1_phi_90() {
    snapshot(2);
}

#[test]
fn transport_eq_2_1_phi_90_slope_5_deg() {
    snapshot(3);
}

#[test]
fn transport_eq_2_1_phi_90_composites() {
    snapshot(4);
}

/// Every snapshot rendered with `[run] engine = ENGINE` and `threads = THREADS` is the
/// committed one-thread fast-kernel text, final-state hash included (issue 33: both pair
/// kernels and every thread count give the same bits).
fn every_snapshot_with(engine: &str, threads: usize) {
    for (name, phi, beta, bed) in SNAPSHOTS {
        let setting = format!("[run]\nengine = \"{engine}\"\nthreads = {threads}\n");
        let scene = golden_scene(phi, beta, bed).replacen("[run]\n", &setting, 1);
        assert!(scene.contains(&setting), "{name}: no [run] table to set");
        let text = render(&format!("{name}_{engine}_{threads}"), &scene);
        assert_eq!(
            text,
            committed(name),
            "{name}: {engine} kernel on {threads} threads"
        );
    }
}

#[test]
fn every_snapshot_under_the_reference_kernel_on_one_thread() {
    every_snapshot_with("reference", 1);
}

#[test]
fn every_snapshot_under_the_reference_kernel_on_two_threads() {
    every_snapshot_with("reference", 2);
}

#[test]
fn every_snapshot_under_the_fast_kernel_on_two_threads() {
    every_snapshot_with("fast", 2);
}

/// The body of a committed snapshot (after insta's `---` header).
fn committed(name: &str) -> String {
    let snap = read(&Path::new(ROOT).join(format!("golden/{name}.snap")));
    snap.splitn(3, "---\n")
        .nth(2)
        .unwrap()
        .trim_end()
        .to_string()
}

/// A deliberate change to each contact law changes the readable numbers of the φ = 90°
/// snapshot, not only its hash: k1 by 1 % (eq 3.7), μ from 1.0 to 0.9 (eq 3.10), and
/// the unloading rule by a k3 branch at k1/2 (eq 3.8).
#[test]
fn snapshots_catch_contact_law_changes() {
    let base = committed("transport_eq_2_1_phi_90");
    for (what, material) in [
        ("k1", MATERIAL.replace("1e4", "1.01e4")),
        ("mu", MATERIAL.replace("friction = 1.0", "friction = 0.9")),
        ("k3", format!("{MATERIAL}k3_n_m = 5e3\n")),
    ] {
        let text = render(
            &format!("changed_{what}"),
            &settled_scene(90.0, 0.0, Bed::Spheres, &material),
        );
        let numbers = |s: &str| -> Vec<String> {
            s.lines()
                .filter(|l| !l.starts_with("final_state_hash"))
                .map(String::from)
                .collect()
        };
        let (new, old) = (numbers(&text), numbers(&base));
        let changed = new.iter().zip(&old).filter(|(a, b)| a != b).count();
        println!("{what}: {changed} of {} readable lines changed", old.len());
        assert!(
            changed > 0,
            "changing {what} left the snapshot's numbers unchanged"
        );
        let hash = |s: &str| s.lines().last().unwrap().to_string();
        assert_ne!(hash(&text), hash(&base), "changing {what} left the hash");
    }
}

/// Regenerates golden/beds/composites.toml (run by hand, then review and commit):
///   cargo test --release --test golden_transport -- --ignored settle_composite_bed
/// 54 composites on a lattice above six fixed 2 mm spheres fall in still
/// seawater until their rms speed is below 2 mm/s (checked every 2 ms, at most 0.6 s);
/// the resting bodies are written as `[[grains]]` (position and axis, at rest).
#[test]
#[ignore]
fn settle_composite_bed() {
    use surfdem::particle::BodyKind;
    use surfdem::sim::Model;
    let fixed = [(0.001, 0.00125), (0.003, 0.00125), (0.005, 0.00125)]
        .iter()
        .flat_map(|&(x, y)| [(x, y), (x, y + 0.0025)])
        .map(|(x, y)| {
            format!(
                "[[grains]]\nfixed = true\ndiameter_m = 0.002\nposition_m = [{x}, {y}, 0.001]\n"
            )
        })
        .collect::<String>();
    // The shape's bounding diameter about its CM is ≈ 1.64 mm: a 3 × 3 × 6 lattice at
    // 2 mm × 1.67 mm × 1.8 mm from z = 2.9 mm, with axes from a fixed sequence.
    let mut lattice = String::new();
    let mut k = 0u32;
    for layer in 0..6 {
        for i in 0..3 {
            for j in 0..3 {
                let f = |m: u32| ((k * m + 11) % 101) as f64 / 101.0 - 0.5;
                let (x, y, z) = (
                    0.001 + 2e-3 * i as f64,
                    0.0008 + 0.005 / 3.0 * j as f64,
                    0.0029 + 1.8e-3 * layer as f64,
                );
                lattice += &format!(
                    "[[grains]]\ncomposite = {COMPOSITE}\nposition_m = [{x}, {y}, {z}]\naxis = [{}, {}, {}]\n",
                    f(37), f(53), f(71) + 0.01
                );
                k += 1;
            }
        }
    }
    let still = scene_with(
        0.0,
        MATERIAL,
        "[forcing.steady_pressure_gradient]\na_x_m_s2 = 0.0\n",
        &(fixed.clone() + &lattice),
    );
    let dir = scratch("settle_composite_bed");
    let path = dir.join("settle.toml");
    std::fs::write(&path, &still).unwrap();
    let scene = surfdem::scene::Scene::new(surfdem::scene::load(&path).unwrap()).unwrap();
    let mut model = Model::new(&scene).unwrap();
    let every = (2e-3 / scene.dt).round() as u64;
    let rms = |m: &Model| {
        let w = m.world().unwrap();
        let moving: Vec<_> = (0..w.len())
            .filter(|&b| w.bodies().kind[b] != BodyKind::Fixed)
            .collect();
        (moving
            .iter()
            .map(|&b| w.velocity(b).norm_squared())
            .sum::<f64>()
            / moving.len() as f64)
            .sqrt()
    };
    while model.time() < 0.6 {
        for _ in 0..every {
            model.step();
        }
        if rms(&model) < 2e-3 {
            break;
        }
    }
    let w = model.world().unwrap();
    println!(
        "settled in {:.3} s, rms speed {:.2e} m/s, largest overlap {:.2e} d, {} touching",
        model.time(),
        rms(&model),
        w.stats().max_overlap_fraction,
        w.active_contacts()
    );
    let mut out = String::from(
        "# The settled composite bed of the golden snapshots (spec/golden.md), made by\n\
         #   cargo test --release --test golden_transport -- --ignored settle_composite_bed\n",
    );
    out += &fixed;
    for b in (0..w.len()).filter(|&b| w.bodies().kind[b] == BodyKind::Composite) {
        let (p, a) = (w.position(b), w.orientation(b) * nalgebra::Vector3::z());
        out += &format!(
            "[[grains]]\ncomposite = {COMPOSITE}\nposition_m = [{}, {}, {}]\naxis = [{}, {}, {}]\n",
            p.x, p.y, p.z, a.x, a.y, a.z
        );
    }
    std::fs::write(Path::new(ROOT).join("golden/beds/composites.toml"), out).unwrap();
}
