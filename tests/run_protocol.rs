//! The seed's run protocol (spec/scene.md "Initial fluid state" and "Seeds"; issue 13):
//! a fluid at rest at the wave's zero up-crossing, the first period flagged transient,
//! and repeats on one saved bed made different by a seeded periodic shift.

mod scene_support;
use scene_support::*;
use surfdem::scene::bodies::BodySpec;
use surfdem::scene::build::Scene;
use surfdem::scene::load::parse;

/// A fluid-only column under eq 2.1 (φ = 0, where u(0) = U_max) with a 0.2 s period, for
/// 2.5 periods: fast enough to run whole in a test.
const COLUMN: &str = r#"[run]
duration_s = 0.5
dt_s = 1e-3
output_interval_s = 0.01
profile_interval_s = 0.01

[domain]
lx_m = 0.01
ly_m = 0.01

[effects]
fluid = true

[fluid]
slabs = 20

[forcing.eq_2_1]
period_s = 0.2
phi_deg = 0.0
u_max_m_s = 1.0
"#;

fn rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

/// At t = 0 every slab is at rest and so is the free stream, which then rises (u∞ is
/// eq 2.1 from its zero up-crossing); summary.json flags period 0 transient and only it.
#[test]
fn rest_start_has_the_column_and_free_stream_at_rest_and_flags_the_first_period() {
    let dir = scratch("protocol_rest");
    std::fs::write(dir.join("s.toml"), COLUMN).unwrap();
    let summary = ok(&dir, &["run", "s.toml", "--out", "out", "--quiet"]);
    let profiles = rows(&read(&dir.join("out/profiles.csv")));
    let at_zero: Vec<_> = profiles.iter().filter(|r| r[0] == 0.0).collect();
    assert_eq!(at_zero.len(), 20, "one profile row per slab at t = 0");
    assert!(
        at_zero.iter().all(|r| r[2] == 0.0),
        "every slab at rest at t = 0"
    );
    let header = read(&dir.join("out/flux.csv"));
    let cols: Vec<&str> = header.lines().next().unwrap().split(',').collect();
    let col = |name: &str| cols.iter().position(|c| *c == name).unwrap();
    let flux = rows(&header);
    let (u, t) = (col("u_inf_m_s"), col("t_s"));
    assert_eq!(flux[0][t], 0.0);
    // The up-crossing is found to round-off (tests/theory_waveform.rs).
    assert!(flux[0][u].abs() < 1e-12, "u_inf(0) = {}", flux[0][u]);
    assert!(flux[1][u] > 0.0, "u_inf rises from the start");
    let periods = summary["periods"].as_array().unwrap();
    assert_eq!(periods.len(), 2, "2.5 periods hold two whole ones");
    assert_eq!(periods[0]["transient"], true);
    assert_eq!(periods[1]["transient"], false);
}

/// The plug start's impulsive boundary layer moves the golden sphere bed at
/// 0.7 kg m⁻¹ s⁻¹ within 10 ms (golden/transport_eq_2_1_phi_0.snap); from rest, where
/// u∞ has only reached U_max ω t ≈ 0.01 m/s by then, the bed must not move: the peak
/// flux stays below 1 % of the plug start's.
#[test]
fn rest_start_has_no_impulsive_flux_spike() {
    let dir = scratch("protocol_spike");
    let plug = settled_scene(0.0, 0.0, Bed::Spheres, MATERIAL);
    let rest = plug.replace("start = \"plug\"\n", "");
    assert_ne!(plug, rest);
    let peak = |name: &str, text: &str| {
        std::fs::write(dir.join(format!("{name}.toml")), text).unwrap();
        let s = ok(
            &dir,
            &["run", &format!("{name}.toml"), "--out", name, "--quiet"],
        );
        s["run"]["peak_q_x_kg_m_s"].as_f64().unwrap().abs()
    };
    let (plug, rest) = (peak("plug", &plug), peak("rest", &rest));
    assert!(plug > 0.3, "the plug start spikes: {plug}");
    assert!(rest < 0.01 * plug, "rest {rest} vs plug {plug}");
}

/// A rest start needs a free stream that rises through zero: a non-zero steady waveform
/// is refused, naming fluid.start.
#[test]
fn rest_start_without_an_upcrossing_is_refused() {
    let dir = scratch("protocol_refused");
    let text = COLUMN.replace(
        "[forcing.eq_2_1]\nperiod_s = 0.2\nphi_deg = 0.0\nu_max_m_s = 1.0\n",
        "[forcing.time_series]\npath = \"u.csv\"\n",
    );
    std::fs::write(dir.join("u.csv"), "time_s,u_m_s\n0,0.5\n1,0.5\n").unwrap();
    std::fs::write(dir.join("s.toml"), &text).unwrap();
    let e = error(&dir, &["check", "s.toml"]);
    assert!(
        e.contains("fluid.start") && e.contains("does not start at u = 0"),
        "{e}"
    );
    std::fs::write(
        dir.join("p.toml"),
        text.replace("slabs = 20\n", "slabs = 20\nstart = \"plug\"\n"),
    )
    .unwrap();
    ok(&dir, &["check", "p.toml"]);
}

fn scene(text: &str) -> Scene {
    Scene::new(parse(std::path::Path::new("s.toml"), text.to_string()).unwrap()).unwrap()
}

/// `bed.seeded_shift`: two seeds give the same packing (every minimum-image pair distance
/// equal to round-off) at different places, and so runs that differ; without the shift
/// the seed leaves a saved bed where it is.
#[test]
fn seeded_shift_keeps_the_packing_and_changes_the_run() {
    let base = settled_scene(90.0, 0.0, Bed::Spheres, MATERIAL)
        .replace("[bed]\n", "[bed]\nseeded_shift = true\n")
        .replace("duration_s = 0.01", "duration_s = 0.002");
    let with_seed = |s: u64| base.replace("seed = 7", &format!("seed = {s}"));
    let centres = |text: &str| -> Vec<nalgebra::Vector3<f64>> {
        let position = |b: &BodySpec| match b {
            BodySpec::Sphere { position, .. } => *position,
            BodySpec::Composite(c) => c.position,
        };
        scene(text).bodies.iter().map(position).collect()
    };
    let [lx, ly] = scene(&base).box_lengths;
    let (a, b) = (centres(&with_seed(1)), centres(&with_seed(2)));
    let image = |d: f64, l: f64| d - l * (d / l).round();
    let dist = |p: &[nalgebra::Vector3<f64>], i: usize, j: usize| {
        let d = p[j] - p[i];
        (image(d.x, lx).powi(2) + image(d.y, ly).powi(2) + d.z.powi(2)).sqrt()
    };
    let mut moved = 0.0f64;
    for i in 0..a.len() {
        moved = moved.max((image(a[i].x - b[i].x, lx)).abs());
        for j in i + 1..a.len() {
            // Shifts of up to L = 6 mm: the sums round at ~1e-18 m.
            assert!(
                (dist(&a, i, j) - dist(&b, i, j)).abs() < 1e-15,
                "pair {i} {j}"
            );
        }
    }
    assert!(moved > 1e-5, "the seeds place the bed differently: {moved}");
    let unshifted = base.replace("seeded_shift = true\n", "");
    let fixed = |s: u64| centres(&unshifted.replace("seed = 7", &format!("seed = {s}")));
    assert_eq!(fixed(1), fixed(2));

    let dir = scratch("protocol_shift_runs");
    let hash = |s: u64| {
        std::fs::write(dir.join(format!("s{s}.toml")), with_seed(s)).unwrap();
        let out = format!("out{s}");
        ok(
            &dir,
            &["run", &format!("s{s}.toml"), "--out", &out, "--quiet"],
        )["final_state_hash"]
            .clone()
    };
    assert_ne!(hash(1), hash(2));
}

/// The column's mean velocity over the second period of eq 2.1 (T = 6 s, U_max = 1 m/s,
/// φ = 0) above the bare wall with the eddy viscosity, 40 slabs of 1 mm, under `top`
/// (None: the scene's default), relative to U_max; and the top the scene chose.
fn mean_current(top: Option<&str>) -> (f64, surfdem::fluid::column::Top) {
    let top_line = top.map_or(String::new(), |t| format!("top = \"{t}\"\n"));
    let text = COLUMN
        .replace("duration_s = 0.5", "duration_s = 12.0")
        .replace("fluid = true\n", "fluid = true\neddy_viscosity = true\n")
        .replace("slabs = 20\n", &format!("slabs = 40\n{top_line}"))
        .replace("period_s = 0.2", "period_s = 6.0");
    let scene = scene(&text);
    let mut model = surfdem::sim::Model::new(&scene).unwrap();
    let steps_per_period = 6000;
    let mut sum = 0.0;
    for s in 0..2 * steps_per_period {
        model.step();
        if s >= steps_per_period {
            let u = model.column().unwrap().velocity(0);
            sum += u.iter().sum::<f64>() / u.len() as f64;
        }
    }
    let top = model.column().unwrap().top();
    (sum / steps_per_period as f64, top)
}

/// spec/fluid.md "The top": a top held at u∞ (the default under a wave) lets the wall's
/// stress be carried down from the free stream, so no mean current builds up; a
/// stress-free top takes the momentum the wall removes from the column itself, and the
/// skewed wave's net wall stress leaves an offshore current.
#[test]
fn the_free_stream_top_leaves_no_mean_current() {
    use surfdem::fluid::column::Top;
    let (held, top) = mean_current(None);
    assert!(matches!(top, Top::FreeStream { .. }), "default top {top:?}");
    let (free, top) = mean_current(Some("stress_free"));
    assert_eq!(top, Top::StressFree);
    println!(
        "second-period mean velocity / U_max: free-stream top {held:.4}, stress-free {free:.4}"
    );
    // Measured −0.0039 (the oscillating boundary layer's own period-mean deficit) and
    // −0.0175: the bounds sit a factor 2.5 and 1.75 from them.
    assert!(held.abs() < 0.01, "free-stream top: {held}");
    assert!(free < -0.01, "stress-free top: {free}");
}

/// The mixing-length default decided from transport (spec/fluid.md, "The default, decided
/// from transport"): a wave scene that names no κ_l gets 0.41, the law-of-the-wall value,
/// and `fluid.mixing_length_constant = 1` (the seed read literally) is taken as given.
#[test]
fn the_mixing_length_constant_defaults_to_0_41() {
    let path = std::path::Path::new(ROOT).join("scenes/king-half-sine.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(
        !text.contains("mixing_length_constant"),
        "the bundled scene must not pin κ_l"
    );
    let kappa = |text: String| {
        let scene = Scene::new(parse(&path, text).unwrap()).unwrap();
        scene.column.unwrap().mixing.unwrap().kappa
    };
    assert_eq!(kappa(text.clone()), 0.41);
    let literal = text.replace("[fluid]\n", "[fluid]\nmixing_length_constant = 1.0\n");
    assert_eq!(kappa(literal), 1.0);
}

/// Eq 4.2's q_t per period (`transverse_transport_kg_m`) is −∫ q_y dt of flux.csv's
/// q_y column over the period's samples (the seed's z′ = −y), and a transverse slope
/// drives it down the slope: positive for α > 0 (spec/bed-frame.md). The golden sphere bed under the plug start's burst
/// (a 10 ms period of eq 2.1 at φ = 0), at α = −10°, 0 and +10°: the same bed and flow, so
/// the differences from α = 0 are the slope's; measured ±2e-4 kg/m around −3.3e-4.
#[test]
fn transverse_transport_is_the_q_y_integral_and_runs_down_a_transverse_slope() {
    let dir = scratch("protocol_transverse");
    let base = settled_scene(0.0, 0.0, Bed::Spheres, MATERIAL)
        .replace("period_s = 6.0", "period_s = 0.01")
        .replace("output_interval_s = 0.002", "output_interval_s = 0.0005");
    let q_t = |alpha: f64| {
        let name = format!("alpha{alpha}");
        let text = base.replace(
            "beta_deg = 0\n",
            &format!("beta_deg = 0\nalpha_deg = {alpha}\n"),
        );
        assert_ne!(text, base);
        std::fs::write(dir.join(format!("{name}.toml")), text).unwrap();
        let s = ok(
            &dir,
            &["run", &format!("{name}.toml"), "--out", &name, "--quiet"],
        );
        let period = &s["periods"][0];
        let q_t = period["transverse_transport_kg_m"].as_f64().unwrap();
        let flux = read(&dir.join(&name).join("flux.csv"));
        let col = flux
            .lines()
            .next()
            .unwrap()
            .split(',')
            .position(|c| c == "q_y_kg_m_s")
            .unwrap();
        // The period's 20 samples, t = 0 … 9.5 ms, each standing for one output interval.
        let sum: f64 = -rows(&flux)[..20].iter().map(|r| r[col]).sum::<f64>() * 0.0005;
        assert!((q_t - sum).abs() <= 1e-12 * sum.abs(), "{q_t} vs {sum}");
        q_t
    };
    let (down_z, flat, down_y) = (q_t(10.0), q_t(0.0), q_t(-10.0));
    // A reversed slope or q_y sign reverses both inequalities.
    assert!(down_z > flat && flat > down_y, "{down_z} {flat} {down_y}");
}
