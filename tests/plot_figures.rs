//! `surfdem plot` figures (spec/plots.md): campaign summaries with error bars, groups and
//! references; profiles at several phases; the Fig. 2.1-style snapshot; the PNG beside
//! every SVG; one-line errors. Every folder is made by hand in a scratch dir.
#![cfg(feature = "charts")]

mod plot_support;
mod scene_support;
use plot_support::*;
use scene_support::{error, ok, scene_with, scratch, MATERIAL, ROOT};
use std::path::Path;

const BLUE: &str = "#0072B2"; // first series colour
const VERMILLION: &str = "#D55E00"; // second series colour
const GREEN: &str = "#009E73"; // third series colour

/// A hand-made campaign folder: net flux at β = −10 … 10° for φ = 0 and 90°, three seeds
/// at every point but β = 10° (one seed: no interval), each run with a transient period.
fn campaign(dir: &Path) {
    let mut rows = String::from(
        "name,forcing.eq_2_1.phi_deg,domain.beta_deg,seed,period,transient,net_flux_kg_m_s\n",
    );
    for phi in [0, 90] {
        for beta in [-10, -5, 0, 5, 10] {
            let seeds: &[i32] = if beta == 10 { &[1] } else { &[1, 2, 3] };
            for &s in seeds {
                let q = if phi == 0 { 0.07 } else { 0.12 } - 0.006 * beta as f64 + 0.003 * s as f64;
                let name = format!("\"phi={phi},beta={beta},seed={s}\"");
                rows += &format!(
                    "{name},{phi},{beta},{s},0,true,9\n{name},{phi},{beta},{s},1,false,{q}\n"
                );
            }
        }
    }
    std::fs::write(dir.join("results.csv"), rows).unwrap();
}

#[test]
fn campaign_groups_have_one_error_bar_per_point_with_seeds_and_a_stated_reference() {
    let dir = scratch("plot_campaign_groups");
    campaign(&dir);
    let v = ok(
        &dir,
        &[
            "plot",
            ".",
            "--x",
            "domain.beta_deg",
            "--y",
            "net_flux_kg_m_s",
            "--group",
            "forcing.eq_2_1.phi_deg",
            "--reference-hline",
            "0.072",
            "--reference-label",
            "seed eq 3.18",
        ],
    );
    let name = "net_flux_kg_m_s-vs-domain.beta_deg-by-forcing.eq_2_1.phi_deg";
    let written: Vec<&str> = v["written"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap())
        .collect();
    assert_eq!(written.len(), 2, "{written:?}");
    assert!(
        written[0].ends_with(&format!("{name}.svg"))
            && written[1].ends_with(&format!("{name}.png"))
    );
    let svg_path = dir.join(format!("{name}.svg"));
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    // Four of the five points per group have three seeds: four bars each, none at β = 10°.
    for colour in [BLUE, VERMILLION] {
        let bars = polylines_with(&svg, colour, 6);
        assert_eq!(bars.len(), 4, "{colour}");
        // Each bar is vertical (same x for its middle vertices) and centred on a mean
        // marker: a filled circle of the group's colour.
        let means: Vec<(f64, f64)> = elements(&svg, "circle")
            .into_iter()
            .filter(|c| attr(c, "fill") == Some(colour))
            .map(|c| {
                (
                    attr(c, "cx").unwrap().parse().unwrap(),
                    attr(c, "cy").unwrap().parse().unwrap(),
                )
            })
            .collect();
        assert_eq!(means.len(), 5 + 1, "five means and a legend marker");
        for b in &bars {
            assert_eq!(b[2].0, b[3].0);
            let mid = 0.5 * (b[2].1 + b[3].1);
            assert!(
                means
                    .iter()
                    .any(|m| (m.0 - b[2].0).abs() <= 1.0 && (m.1 - mid).abs() <= 1.5),
                "bar {b:?} is not centred on a mean"
            );
        }
    }
    // The seeds' spread is the same at every point (q = … + 0.003 s): equal bar lengths.
    let bars = polylines_with(&svg, BLUE, 6);
    let len = |b: &Vec<(f64, f64)>| (b[3].1 - b[2].1).abs();
    assert!(bars.iter().all(|b| (len(b) - len(&bars[0])).abs() <= 1.0));
    // Single runs: 29 hollow circles (4 x 3 + 1 per group, plus the legend's).
    let hollow = elements(&svg, "circle")
        .into_iter()
        .filter(|c| attr(c, "fill") == Some("none"))
        .count();
    assert_eq!(hollow, 2 * 13 + 1);
    let t = texts(&svg);
    for want in [
        "net flux against beta, by phi",
        "beta (°)",
        "net flux (kg m⁻¹ s⁻¹)",
        "phi = 0°: mean ± 95 % CI",
        "phi = 90°: mean ± 95 % CI",
        "single runs (one per seed)",
        "seed eq 3.18",
    ] {
        assert!(t.iter().any(|s| s == want), "no text {want:?} in {t:?}");
    }
    check_png(&svg_path, "net flux against beta, by phi", 2);
}

#[test]
fn campaign_reference_law_comes_from_the_formula_registry_and_csv_points_are_drawn() {
    let dir = scratch("plot_campaign_reference");
    let mut rows = String::from("name,theta,seed,period,transient,q_kg_m_s\n");
    for (k, th) in [0.2, 0.4, 0.6, 0.8].iter().enumerate() {
        for s in 1..=2 {
            rows += &format!(
                "r{k}s{s},{th},{s},1,false,{}\n",
                th * (1.0 + 0.01 * s as f64)
            );
        }
    }
    std::fs::write(dir.join("results.csv"), rows).unwrap();
    let plot = |reference: &[&str]| {
        let mut args = vec!["plot", ".", "--x", "theta", "--y", "q_kg_m_s"];
        args.extend_from_slice(reference);
        ok(&dir, &args)
    };
    plot(&[
        "--reference",
        "wilson --theta {x}",
        "--reference-field",
        "mass_flux",
        "--title",
        "Wilson check",
    ]);
    let svg_path = dir.join("q_kg_m_s-vs-theta.svg");
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    // The law, sampled at 101 points over θ = 0.2 … 0.8, in black, named by its source.
    let curve = polylines_with(&svg, "#000000", 101);
    assert_eq!(curve.len(), 1);
    // Φ = 12 θ^1.5 rises: screen y falls along the curve.
    assert!(curve[0].windows(2).all(|w| w[1].1 <= w[0].1));
    assert!(
        texts(&svg).iter().any(|s| s == "Wilson 1987"),
        "{:?}",
        texts(&svg)
    );
    assert_eq!(
        polylines_with(&svg, BLUE, 6).len(),
        4,
        "two seeds a point: four bars"
    );
    check_png(&svg_path, "Wilson check", 2);

    // A second law is dashed: Ribberink's 11 (θ − 0.05)^1.65 lies under Wilson's 12 θ^1.5
    // over θ = 0.2 … 0.8, so every dash vertex sits at or below (screen y ≥) the solid curve.
    plot(&[
        "--reference",
        "wilson --theta {x}",
        "--reference-field",
        "mass_flux",
        "--reference",
        "ribberink --theta {x} --theta-c 0.05",
        "--reference-field",
        "mass_flux",
    ]);
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    let wilson = polylines_with(&svg, "#000000", 101);
    assert_eq!(wilson.len(), 1, "the first law stays one solid curve");
    let wilson_y = |x: f64| {
        let w = wilson[0]
            .windows(2)
            .find(|w| w[0].0 <= x && x <= w[1].0)
            .unwrap();
        w[0].1 + (w[1].1 - w[0].1) * (x - w[0].0) / (w[1].0 - w[0].0).max(1e-9)
    };
    let (lo, hi) = (wilson[0][0].0, wilson[0][100].0);
    // The dashes: black 2 px polylines of a few vertices inside the curve's x range, not
    // level (the legend's samples are level; Ribberink rises by about 3 px a dash here).
    let dashes: Vec<_> = elements(&svg, "polyline")
        .into_iter()
        .filter(|e| attr(e, "stroke") == Some("#000000") && attr(e, "stroke-width") == Some("2"))
        .map(vertices)
        .filter(|v| v.len() < 101 && v.iter().all(|p| lo <= p.0 && p.0 <= hi))
        .filter(|v| v.iter().any(|p| p.1 != v[0].1))
        .collect();
    assert!(
        dashes.len() > 20,
        "the second law is drawn in dashes: {}",
        dashes.len()
    );
    // One pixel of slack for rounding to the SVG's integer coordinates.
    assert!(dashes.iter().flatten().all(|p| p.1 >= wilson_y(p.0) - 1.0));
    let t = texts(&svg);
    assert!(
        t.iter().any(|s| s == "Wilson 1987") && t.iter().any(|s| s == "Ribberink 1998"),
        "{t:?}"
    );

    std::fs::write(dir.join("seed.csv"), "x,y\n0.3,0.5\n0.5,0.9\n0.7,1.2\n").unwrap();
    plot(&[
        "--reference-csv",
        "seed.csv",
        "--reference-label",
        "seed Fig. 3.3",
    ]);
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    let triangles = elements(&svg, "polygon")
        .into_iter()
        .filter(|p| attr(p, "fill") == Some("#000000"))
        .count();
    assert_eq!(triangles, 3 + 1, "three stated points and the legend's");
    assert!(texts(&svg).iter().any(|s| s == "seed Fig. 3.3"));
}

/// A run folder by hand: a scene copy (a whole scene, read by the scene loader as every
/// reader of scene files does) with a period of 1 s, flux.csv, and profiles.csv with ten
/// 1 mm slabs at every `dt` s up to `end` s (grains in the lowest four).
fn run_folder(dir: &Path, dt: f64, end: f64) {
    let forcing = "[forcing.eq_2_1]\nperiod_s = 1.0\nphi_deg = 0.0\nu_max_m_s = 1.0\n";
    let bed = format!("[bed]\nfile = \"{ROOT}/golden/beds/spheres.csv\"\n");
    std::fs::write(
        dir.join("scene.toml"),
        scene_with(0.0, MATERIAL, forcing, &bed),
    )
    .unwrap();
    let mut flux = String::from("t_s,u_inf_m_s,a_inf_x_m_s2,q_x_kg_m_s\n");
    let mut prof = String::from("t_s,z_m,u_fluid_m_s,v_fluid_m_s,concentration\n");
    let steps = (end / dt).round() as usize;
    for k in 0..=steps {
        let t = k as f64 * dt;
        let u = (2.0 * std::f64::consts::PI * t).sin();
        flux += &format!("{t},{u},0.0,{}\n", 0.1 * u);
        for s in 0..10 {
            let z = 0.0005 + 0.001 * s as f64;
            let n = if s < 4 { 0.6 - 0.1 * s as f64 } else { 0.0 };
            prof += &format!("{t},{z},{},0,{n}\n", u * (1.0 - (-(s as f64)).exp()));
        }
    }
    std::fs::write(dir.join("flux.csv"), flux).unwrap();
    std::fs::write(dir.join("profiles.csv"), prof).unwrap();
}

/// Profile curves: polylines of three or more vertices (axes and ticks have two).
fn curves(svg: &str) -> Vec<&str> {
    elements(svg, "polyline")
        .into_iter()
        .filter(|p| vertices(p).len() >= 3)
        .collect()
}

#[test]
fn profiles_are_drawn_at_eight_phases_of_the_last_complete_period() {
    // Profiles every 1/16 s over two periods and a bit: the last complete period is [1, 2).
    check_second_period_profiles("plot_profiles_phases", 2.25);
}

#[test]
fn a_period_whose_last_profile_is_one_cadence_before_its_end_is_complete() {
    // As `surfdem run` writes them when its cadence does not divide its steps: two
    // periods whose last profile is at 2 − 1/16 s (spec/run.md). Drawing the first
    // period instead (the fluid at rest at t = 0) was seen on a Fig. 2.3 run.
    check_second_period_profiles("plot_profiles_short_end", 2.0 - 0.0625);
}

/// A run folder profiled every 1/16 s up to `end` draws the eight phases of [1, 2),
/// with the axes, legend, title and flux panels of a run's figures.
fn check_second_period_profiles(name: &str, end: f64) {
    let dir = scratch(name);
    run_folder(&dir, 0.0625, end);
    let v = ok(&dir, &["plot", ".", "--z-max-mm", "10"]);
    assert_eq!(
        v["written"].as_array().unwrap().len(),
        4,
        "flux and profiles, SVG and PNG"
    );
    let svg_path = dir.join("profiles.svg");
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    let c = curves(&svg);
    assert_eq!(c.len(), 2 * 8, "eight u(z) and eight N(z) curves");
    assert!(
        c.iter().all(|p| vertices(p).len() == 10),
        "ten slabs under 10 mm"
    );
    let colours: std::collections::BTreeSet<&str> =
        c.iter().map(|p| attr(p, "stroke").unwrap()).collect();
    assert_eq!(colours.len(), 8, "one colour per phase");
    let t = texts(&svg);
    for j in 0..8 {
        let want = format!(
            "t/T = {:.3} (t = {:.3} s)",
            j as f64 / 8.0,
            1.0 + j as f64 / 8.0
        );
        assert!(t.contains(&want), "no legend {want:?} in {t:?}");
    }
    for want in [
        "u (m/s)",
        "z (mm)",
        "N (solids fraction)",
        "phase t/T (time)",
    ] {
        assert!(t.iter().any(|s| s == want), "no {want:?}");
    }
    assert!(!t.iter().any(|s| s == "value"), "the old axis label");
    let title = t
        .iter()
        .find(|s| s.starts_with("Fluid velocity"))
        .unwrap()
        .clone();
    assert!(
        title.contains("8 phases of the last complete period"),
        "{title}"
    );
    check_png(&svg_path, &title, 2);
    // flux.svg: three panels with units.
    let flux = std::fs::read_to_string(dir.join("flux.svg")).unwrap();
    let t = texts(&flux);
    for want in ["u∞ (m s⁻¹)", "a∞ (m s⁻²)", "q_x (kg m⁻¹ s⁻¹)", "t (s)"] {
        assert!(t.iter().any(|s| s == want), "flux.svg: no {want:?}");
    }
    let title = t
        .iter()
        .find(|s| s.starts_with("Free stream"))
        .unwrap()
        .clone();
    check_png(&dir.join("flux.svg"), &title, 2);
}

#[test]
fn profiles_of_a_run_shorter_than_a_period_are_all_drawn() {
    let dir = scratch("plot_profiles_short");
    run_folder(&dir, 0.1, 0.3);
    ok(&dir, &["plot", "."]);
    let svg = std::fs::read_to_string(dir.join("profiles.svg")).unwrap();
    assert_eq!(curves(&svg).len(), 2 * 4, "t = 0, 0.1, 0.2, 0.3");
    let t = texts(&svg);
    assert!(t.iter().any(|s| s == "t = 0.300 s"), "{t:?}");
    // The automatic top: 1.5 x the highest slab with grains (3.5 mm) or 1.2 x the highest
    // where u differs from the top slab's by 2 % of the largest |u| (3.5 mm: e^-3 > 0.02 >
    // e^-4), so 5.25 mm: the slabs at 0.5 … 4.5 mm.
    assert!(curves(&svg).iter().all(|p| vertices(p).len() == 5));
}

/// A VTK frame as `surfdem run --vtk` writes it: (x, y, z, r, body) per sphere element.
fn vtk(path: &Path, elements: &[(f64, f64, f64, f64, usize)]) {
    let n = elements.len();
    let mut s = format!(
        "# vtk DataFile Version 3.0\nsurfdem grains\nASCII\nDATASET POLYDATA\nPOINTS {n} double\n"
    );
    for e in elements {
        s += &format!("{} {} {}\n", e.0, e.1, e.2);
    }
    s += &format!("VERTICES {n} {}\n", 2 * n);
    for i in 0..n {
        s += &format!("1 {i}\n");
    }
    s += &format!("POINT_DATA {n}\nSCALARS radius double 1\nLOOKUP_TABLE default\n");
    for e in elements {
        s += &format!("{}\n", e.3);
    }
    s += "SCALARS body int 1\nLOOKUP_TABLE default\n";
    for e in elements {
        s += &format!("{}\n", e.4);
    }
    s += "VECTORS velocity double\n";
    for _ in elements {
        s += "0 0 0\n";
    }
    std::fs::write(path, s).unwrap();
}

#[test]
fn snapshot_draws_every_grain_to_scale_shades_the_wide_ones_and_one_arrow_per_slab() {
    let dir = scratch("plot_snapshot");
    run_folder(&dir, 0.0625, 0.25);
    std::fs::create_dir_all(dir.join("vtk")).unwrap();
    vtk(
        &dir.join("vtk/grains_0.vtk"),
        &[(0.005, 0.002, 0.001, 0.0005, 0)],
    );
    // Frame at t = 0.125: five spheres (three of 2 mm, two of 1 mm) and a composite of two
    // 1.4 mm spheres 0.7 mm apart: each sphere is under 1.5 mm, the body (1.67 mm
    // volume-equivalent) is not, so both its circles are shaded.
    let grains = [
        (0.001, 0.001, 0.001, 0.001, 0),
        (0.003, 0.002, 0.001, 0.001, 1),
        (0.005, 0.003, 0.001, 0.001, 2),
        (0.007, 0.001, 0.0005, 0.0005, 3),
        (0.009, 0.002, 0.0005, 0.0005, 4),
        (0.0040, 0.002, 0.0025, 0.0007, 5),
        (0.0047, 0.002, 0.0025, 0.0007, 5),
    ];
    vtk(&dir.join("vtk/grains_1.vtk"), &grains);
    std::fs::write(
        dir.join("grains.pvd"),
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n\
         <DataSet timestep=\"0\" file=\"vtk/grains_0.vtk\"/>\n\
         <DataSet timestep=\"0.125\" file=\"vtk/grains_1.vtk\"/>\n</Collection>\n</VTKFile>\n",
    )
    .unwrap();
    // Drawn without --snapshot because grains.pvd is there; --time picks the nearest frame.
    let v = ok(&dir, &["plot", ".", "--time", "0.13"]);
    assert_eq!(v["written"].as_array().unwrap().len(), 6);
    let svg_path = dir.join("snapshot.svg");
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    let circles = elements(&svg, "circle");
    assert_eq!(circles.len(), grains.len(), "one circle per sphere element");
    let shaded = circles
        .iter()
        .filter(|c| attr(c, "fill") == Some("#7A5230"))
        .count();
    assert_eq!(shaded, 3 + 2, "three 2 mm spheres and the composite's two");
    // To scale: radius in px / radius in mm is one number (±0.5 px rounding). Circles
    // are drawn far to near, so pair the radii in sorted order.
    let mut r_px: Vec<f64> = circles
        .iter()
        .map(|c| attr(c, "r").unwrap().parse().unwrap())
        .collect();
    let mut r_mm: Vec<f64> = grains.iter().map(|g| g.3 * 1e3).collect();
    r_px.sort_by(f64::total_cmp);
    r_mm.sort_by(f64::total_cmp);
    let ratio: Vec<f64> = r_px.iter().zip(&r_mm).map(|(p, m)| p / m).collect();
    let (lo, hi) = ratio
        .iter()
        .fold((f64::MAX, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(hi - lo < 2.0, "{ratio:?}"); // ±0.5 px on the 0.5 mm radii
                                         // Arrows: grains reach 3.2 mm, so slabs up to 3.2 + 1 mm (centres 0.5 … 3.5 mm) get
                                         // one each where u ≠ 0 (u(t = 0.125) = sin(π/4)(1 − e^-s): not at s = 0), and the
                                         // scale arrow: 3 + 1 heads.
    let heads = elements(&svg, "polygon")
        .into_iter()
        .filter(|p| attr(p, "fill") == Some(BLUE))
        .count();
    assert_eq!(heads, 3 + 1);
    let t = texts(&svg);
    let title = t
        .iter()
        .find(|s| s.starts_with("Side view"))
        .unwrap()
        .clone();
    assert!(
        title.contains("t = 0.1250 s") && title.contains("grains_1.vtk"),
        "{title}"
    );
    assert!(t.iter().any(|s| s == "0.5 m/s"), "scale arrow label: {t:?}");
    assert!(t.iter().any(|s| s == "grain, d > 1.5 mm"));
    check_png(&svg_path, &title, 2);
}

#[test]
fn bad_input_gives_one_line_naming_the_file_and_the_field() {
    let dir = scratch("plot_errors");
    campaign(&dir);
    // Reference options around one law: the --y column first, then the parts.
    let law = [
        "--reference",
        "wilson --theta {x}",
        "--reference-field",
        "mass_flux",
    ];
    fn with_y<'a>(parts: &[&[&'a str]]) -> Vec<&'a str> {
        [&["net_flux_kg_m_s"][..], &parts.concat()].concat()
    }
    let four_laws = with_y(&[&law.repeat(4)]);
    let two_laws_one_field = with_y(&[&law[..2], &law]);
    let law_and_hline = with_y(&[&law, &["--reference-hline", "1", "--reference-label", "x"]]);
    let two_laws_one_label = with_y(&[&law, &law, &["--reference-label", "x"]]);
    // Each case: the options after `plot . --x domain.beta_deg --y`, and what the line names.
    let reference =
        |template| with_y(&[&["--reference", template, "--reference-field", "mass_flux"]]);
    let (no_x, x_expression) = (
        reference("wilson --theta 0.5"),
        reference("wilson --theta 2{x}"),
    );
    let cases: [(&[&str], &[&str]); 11] = [
        // The law's template: {x} the value of one parameter, and that value alone.
        (&no_x, &["put {x} as the value of one parameter"]),
        (&x_expression, &["--theta must be {x} itself"]),
        (&four_laws, &["4 --reference", "at most 3"]),
        (&["flux"], &["results.csv", "no column \"flux\""]),
        (
            &["net_flux_kg_m_s", "--group", "phi"],
            &["results.csv", "no column \"phi\""],
        ),
        (
            &["net_flux_kg_m_s", "--reference-csv", "seed.csv"],
            &["--reference-label"],
        ),
        (
            &[
                "net_flux_kg_m_s",
                "--reference",
                "wilson --theta {x}",
                "--reference-field",
                "phi_x",
            ],
            &["phi_x", "mass_flux"],
        ),
        (&two_laws_one_field, &["2 --reference, 1 --reference-field"]),
        (
            &law_and_hline,
            &["--reference and --reference-hline", "one kind"],
        ),
        (
            &two_laws_one_label,
            &["1 --reference-label for 2 --reference"],
        ),
        (
            &[
                "net_flux_kg_m_s",
                "--reference-csv",
                "nowhere.csv",
                "--reference-label",
                "x",
            ],
            &["nowhere.csv"],
        ),
    ];
    for (options, named) in cases {
        let mut args = vec!["plot", ".", "--x", "domain.beta_deg", "--y"];
        args.extend_from_slice(options);
        let e = error(&dir, &args);
        assert!(named.iter().all(|n| e.contains(n)), "{options:?}: {e}");
    }
    let e = error(&dir, &["plot", ".", "--group", "phi"]);
    assert!(e.contains("--group") && e.contains("--x"), "{e}");
    // A run folder.
    let run = scratch("plot_errors_run");
    let e = error(&run, &["plot", "."]);
    assert!(e.contains("flux.csv"), "{e}");
    run_folder(&run, 0.1, 0.2);
    std::fs::write(
        run.join("profiles.csv"),
        "t_s,z_m,u_fluid_m_s\n0,0.0005,0\n",
    )
    .unwrap();
    let e = error(&run, &["plot", "."]);
    assert!(
        e.contains("profiles.csv") && e.contains("no column concentration"),
        "{e}"
    );
    std::fs::remove_file(run.join("profiles.csv")).unwrap();
    let e = error(&run, &["plot", ".", "--snapshot"]);
    assert!(e.contains("grains.pvd") && e.contains("--vtk"), "{e}");
}

/// The numbers among a figure's texts (tick labels).
fn numbers(svg: &str) -> Vec<f64> {
    texts(svg).iter().filter_map(|t| t.parse().ok()).collect()
}

#[test]
fn campaign_plots_pool_folders_and_take_one_period() {
    let dir = scratch("plot_campaign_pool");
    // Two campaigns of the same setting, one seed each at k = 1 and 2: period 0 moves
    // 10 + k (+ 0.5 in the second), period 1 moves k.
    for (sub, extra, seed) in [("a", 0.0, 1), ("b", 0.5, 2)] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
        let mut rows = String::from("name,k,seed,period,transient,q_kg_m\n");
        for k in [1, 2] {
            let name = format!("k{k}-seed{seed}");
            rows += &format!("{name},{k},{seed},0,true,{}\n", 10.0 + k as f64 + extra);
            rows += &format!("{name},{k},{seed},1,false,{}\n", k as f64 + extra);
        }
        std::fs::write(dir.join(sub).join("results.csv"), rows).unwrap();
    }
    let base = ["plot", "a", "--x", "k", "--y", "q_kg_m", "--pool", "b"];
    ok(&dir, &base);
    let svg = std::fs::read_to_string(dir.join("a/q_kg_m-vs-k.svg")).unwrap();
    // Pooled: two runs at each k, so a bar at each; four hollow run circles and the legend's.
    assert_eq!(polylines_with(&svg, BLUE, 6).len(), 2);
    let hollow = |svg: &str| {
        elements(svg, "circle")
            .into_iter()
            .filter(|c| attr(c, "fill") == Some("none"))
            .count()
    };
    assert_eq!(hollow(&svg), 4 + 1);
    assert!(numbers(&svg).iter().all(|&v| v < 10.0), "period 1 only");
    ok(&dir, &[&base[..], &["--period", "0"]].concat());
    let svg = std::fs::read_to_string(dir.join("a/q_kg_m-vs-k-period-0.svg")).unwrap();
    assert_eq!(polylines_with(&svg, BLUE, 6).len(), 2);
    assert!(
        numbers(&svg).iter().any(|&v| v > 10.0),
        "the transient period 0"
    );
    assert!(texts(&svg).iter().any(|t| t == "q against k, period 0"));
    check_png(
        &dir.join("a/q_kg_m-vs-k-period-0.svg"),
        "q against k, period 0",
        2,
    );
    // The same run name in both folders is refused, naming the file.
    std::fs::copy(dir.join("a/results.csv"), dir.join("b/results.csv")).unwrap();
    let e = error(&dir, &base);
    assert!(e.contains("results.csv") && e.contains("is also in"), "{e}");
}

/// `--normalise-by D` divides every run, mean and interval (seed Fig. 2.3 divides by the
/// φ = 0 flat-bed flux) while references stay as given: a horizontal line at a mean's
/// divided value passes through that mean's marker, and the y label becomes a ratio.
#[test]
fn campaign_plots_normalise_the_simulated_values_only() {
    let dir = scratch("plot_campaign_normalise");
    // One seed pair per k: period 1 moves k and k + 0.5, so the means are 1.25 and 2.25.
    let mut rows = String::from("name,k,seed,period,transient,q_kg_m\n");
    for k in [1, 2] {
        for (seed, extra) in [(1, 0.0), (2, 0.5)] {
            rows += &format!("k{k}-s{seed},{k},{seed},1,false,{}\n", k as f64 + extra);
        }
    }
    std::fs::write(dir.join("results.csv"), rows).unwrap();
    let args = [
        "plot",
        ".",
        "--x",
        "k",
        "--y",
        "q_kg_m",
        "--reference-hline",
        "0.9",
        "--reference-label",
        "a stated ratio",
    ];
    let mean_y_and_line = |svg: &str| {
        let means: Vec<f64> = elements(svg, "circle")
            .into_iter()
            .filter(|c| attr(c, "fill") == Some(BLUE))
            .map(|c| attr(c, "cy").unwrap().parse().unwrap())
            .collect();
        // The dashed line: many black two-vertex horizontal dashes at one height (the
        // legend's sample is one dash elsewhere).
        let dashes: Vec<f64> = elements(svg, "polyline")
            .into_iter()
            .filter(|e| {
                attr(e, "stroke") == Some("#000000") && attr(e, "stroke-width") == Some("2")
            })
            .map(vertices)
            .filter(|v| v.len() == 2 && v[0].1 == v[1].1)
            .map(|v| v[0].1)
            .collect();
        let line = dashes
            .iter()
            .copied()
            .max_by_key(|y| dashes.iter().filter(|&&d| d == *y).count())
            .expect("the reference line");
        (means, line)
    };
    // 2.25 / 2.5 = 0.9: the line meets the k = 2 mean (to the pixel rounding).
    ok(&dir, &[&args[..], &["--normalise-by", "2.5"]].concat());
    let svg = std::fs::read_to_string(dir.join("q_kg_m-vs-k.svg")).unwrap();
    let (means, line) = mean_y_and_line(&svg);
    assert!(
        means.iter().any(|m| (m - line).abs() <= 1.0),
        "{means:?} {line}"
    );
    assert!(
        texts(&svg).iter().any(|t| t == "q / 2.5"),
        "{:?}",
        texts(&svg)
    );
    // Undivided, 0.9 lies below both means (1.25 and 2.25): the line meets neither.
    ok(&dir, &args);
    let svg = std::fs::read_to_string(dir.join("q_kg_m-vs-k.svg")).unwrap();
    let (means, line) = mean_y_and_line(&svg);
    assert!(
        means.iter().all(|m| (m - line).abs() > 20.0),
        "{means:?} {line}"
    );
    // The legend's sample is dashed like the line: two 9 px dashes at one height.
    let sample: Vec<Vec<(f64, f64)>> = elements(&svg, "polyline")
        .into_iter()
        .filter(|e| attr(e, "stroke") == Some("#000000") && attr(e, "stroke-width") == Some("2"))
        .map(vertices)
        .filter(|v| v.len() == 2 && v[0].1 == v[1].1 && v[0].1 != line)
        .collect();
    assert_eq!(sample.len(), 2, "{sample:?}");
    assert!(
        sample
            .iter()
            .all(|v| (v[1].0 - v[0].0).abs() == 9.0 && v[0].1 == sample[0][0].1),
        "{sample:?}"
    );
    let e = error(&dir, &[&args[..], &["--normalise-by", "0"]].concat());
    assert!(
        e.contains("--normalise-by 0") && e.contains("non-zero"),
        "{e}"
    );
}

/// `--y-from-zero` stretches the y axis down to 0: one seed moving 1 and 2.5 (no interval)
/// gets no tick at 0 (its padded axis starts near 0.9), and with the option it does; the
/// option without --x/--y is refused.
#[test]
fn campaign_plots_can_start_the_y_axis_at_zero() {
    let dir = scratch("plot_campaign_from_zero");
    let rows = "name,k,seed,period,transient,q_kg_m\nk1,1,1,1,false,1\nk2,2,1,1,false,2.5\n";
    std::fs::write(dir.join("results.csv"), rows).unwrap();
    let args = ["plot", ".", "--x", "k", "--y", "q_kg_m"];
    let ticks = |extra: &[&str]| {
        ok(&dir, &[&args[..], extra].concat());
        numbers(&std::fs::read_to_string(dir.join("q_kg_m-vs-k.svg")).unwrap())
    };
    let zoomed = ticks(&[]);
    assert!(zoomed.iter().all(|&v| v > 0.5), "{zoomed:?}");
    let from_zero = ticks(&["--y-from-zero"]);
    assert!(from_zero.contains(&0.0), "{from_zero:?}");
    // No tick below 0: the axis reaches 0 and its padding, not further (the x ticks are
    // k = 1 … 2).
    assert!(from_zero.iter().all(|&v| v >= 0.0), "{from_zero:?}");
    let e = error(&dir, &["plot", ".", "--y-from-zero"]);
    assert!(e.contains("--y-from-zero") && e.contains("--x KEY"), "{e}");
}

/// `plot DIR --series KEY --select KEY2=VALUE [--seed S] [--period N]` (seed Fig. 4.6): a
/// hand-made campaign of β = 10, −10, 0 × φ = 0, 90 × seeds 1, 2, each run one
/// `run_folder` (T = 1 s, output every 0.01 s, 2.5 s), the φ = 90, β = 0, seed 1 run still
/// going (no summary). Seed 1, period 1 draws the two finished φ = 90 runs, in order of β
/// (−10 in the first colour, 10 in the third), each as a 100-point line in both panels (u∞ and q_x) over
/// t − T = 0 … 0.99 s; bad keys, a bad --select, --x/--y-only options and a period no run
/// reaches are refused in one line.
#[test]
fn series_draws_one_period_of_each_value_of_the_key_in_order() {
    let dir = scratch("plot_series");
    let mut runs = Vec::new();
    for seed in [1, 2] {
        for beta in [10, -10, 0] {
            for phi in [0, 90] {
                let name = format!("beta_deg={beta},phi_deg={phi},seed={seed}");
                let run = dir.join("runs").join(&name);
                std::fs::create_dir_all(&run).unwrap();
                run_folder(&run, 0.01, 2.5);
                if !(beta == 0 && phi == 90 && seed == 1) {
                    std::fs::write(run.join("summary.json"), "{}").unwrap();
                }
                runs.push(serde_json::json!({"name": name, "values": [beta.to_string(), phi.to_string()], "seed": seed}));
            }
        }
    }
    let listing =
        serde_json::json!({"axes": ["domain.beta_deg", "forcing.eq_2_1.phi_deg"], "runs": runs});
    std::fs::write(dir.join("campaign.json"), listing.to_string()).unwrap();
    let base = [
        "plot",
        ".",
        "--series",
        "domain.beta_deg",
        "--select",
        "forcing.eq_2_1.phi_deg=90",
    ];
    let v = ok(&dir, &base);
    let svg_path = dir.join(v["written"][0].as_str().unwrap());
    assert!(
        svg_path
            .to_string_lossy()
            .ends_with("series-by-domain.beta_deg-forcing.eq_2_1.phi_deg_90-seed-1-period-1.svg"),
        "{svg_path:?}"
    );
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    // Colours follow β's rank among the selected runs, finished or not: β = 0 (unfinished)
    // keeps the second, so β = 10 has the third in both seeds.
    for (colour, lines) in [(BLUE, 2), (VERMILLION, 0), (GREEN, 2)] {
        assert_eq!(polylines_with(&svg, colour, 100).len(), lines, "{colour}");
    }
    assert!(
        texts(&svg).iter().any(|t| t.contains("-10")),
        "β = −10 in the legend"
    );
    // The u∞ panel's first line starts at sin(0) and spans the period: its x grows.
    let u = &polylines_with(&svg, BLUE, 100)[0];
    assert!(u[0].0 < u[99].0);
    check_png(&svg_path, "u∞ and q_x over period 1, by beta (seed 1)", 2);
    // Seed 2 has all three β.
    let mut seed2 = base.to_vec();
    seed2.extend(["--seed", "2", "--period", "0"]);
    let v = ok(&dir, &seed2);
    let svg = std::fs::read_to_string(dir.join(v["written"][0].as_str().unwrap())).unwrap();
    assert_eq!(
        polylines_with(&svg, VERMILLION, 100).len(),
        2,
        "β = 0 drawn"
    );
    let cases: [(&[&str], &[&str]); 5] = [
        (
            &["--series", "beta"],
            &[
                "campaign.json",
                "beta",
                "domain.beta_deg, forcing.eq_2_1.phi_deg",
            ],
        ),
        (
            &["--series", "domain.beta_deg", "--select", "phi=90"],
            &["--select phi", "not a swept key"],
        ),
        (
            &["--series", "domain.beta_deg", "--select", "90"],
            &["--select 90", "KEY=VALUE"],
        ),
        (
            &["--series", "domain.beta_deg", "--reference-hline", "1"],
            &["--reference-hline", "--series"],
        ),
        (
            &["--series", "domain.beta_deg", "--period", "5"],
            &["period 5"],
        ),
    ];
    for (options, named) in cases {
        let mut args = vec!["plot", "."];
        args.extend_from_slice(options);
        let e = error(&dir, &args);
        assert!(named.iter().all(|n| e.contains(n)), "{options:?}: {e}");
    }
    let e = error(
        &scratch("plot_series_none"),
        &["plot", ".", "--series", "domain.beta_deg"],
    );
    assert!(e.contains("campaign.json"), "{e}");
}
