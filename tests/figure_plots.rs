//! figure.toml's `[[plot]]`s (spec/figures.md, "Plots"): every committed plot is what its
//! runs give, redrawn byte for byte into a scratch folder; a mean-at line is drawn at the
//! mean of its point; a bad line kind names figure.toml and the kind.
#![cfg(feature = "charts")]

use std::path::PathBuf;
use surfdem::chart::figure::draw_all;
use surfdem::figure::FIGURE_FILE;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn every_committed_plot_is_what_its_runs_give() {
    let mut drawn = 0;
    for entry in std::fs::read_dir(root().join("campaign/transport")).unwrap() {
        let dir = entry.unwrap().path();
        if !dir.join(FIGURE_FILE).is_file() {
            continue;
        }
        let name = dir.file_name().unwrap().to_string_lossy().to_string();
        let out = scratch(&format!("figure_plots_{name}"));
        for file in draw_all(&dir, &out).unwrap_or_else(|e| panic!("{e}")) {
            let committed = dir.join(file.strip_prefix(&out).unwrap());
            let same = std::fs::read(&committed).ok() == Some(std::fs::read(&file).unwrap());
            assert!(
                same,
                "{} differs from what its runs give; run `surfdem figure {}`",
                committed.display(),
                dir.display()
            );
            drawn += 1;
        }
    }
    // Two plots each of Fig. 2.3, Fig. 4.2 (κ_l = 0.41 and 1), Fig. 3.4 and §3.3.3.1, SVG
    // and PNG.
    assert!(drawn >= 16, "only {drawn} plot files drawn");
}

/// The text of every `<text …>…</text>` element, trimmed.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            Some(
                t.split_once('>')?
                    .1
                    .split_once("</text>")?
                    .0
                    .trim()
                    .to_string(),
            )
        })
        .collect()
}

/// By hand: two seeds at x = 1 (0.2 and 0.4) put the mean-at line at y = 0.3, so the plot
/// is the one with a stated horizontal line at 0.3, byte for byte, and not the one at 0.35;
/// a point with no run draws no line; a bad line kind, a law's unknown parameter and a
/// field it lacks are named.
#[test]
fn a_mean_at_line_sits_at_its_points_mean_and_a_bad_line_is_named() {
    let dir = scratch("figure_plot_lines");
    std::fs::create_dir_all(dir.join("out")).unwrap();
    std::fs::write(
        dir.join("out/results.csv"),
        "name,k,seed,period,transient,q\n\"k=1,seed=1\",1,1,0,true,0.2\n\"k=1,seed=2\",1,2,0,true,0.4\n\"k=2,seed=1\",2,1,0,true,0.5\n",
    )
    .unwrap();
    let svg_of = |lines: &str| {
        let text = format!("[[plot]]\nfile = \"p\"\nfrom = {{ runs = [\"out\"], x = \"k\", period = 0 }}\ny = \"q\"\ntitle = \"t\"\nx_label = \"x\"\ny_label = \"y\"\nlines = [{lines}]\n");
        std::fs::write(dir.join(FIGURE_FILE), text).unwrap();
        draw_all(&dir, &dir).map(|w| {
            assert_eq!(w.len(), 2, "an SVG and a PNG: {w:?}");
            std::fs::read_to_string(dir.join("p.svg")).unwrap()
        })
    };
    let mean = svg_of(r#"{ line = "mean_at", x = 1.0, label = "L" }"#).unwrap();
    let stated = |y: f64| {
        svg_of(&format!(
            r#"{{ line = "horizontal", y = {y}, label = "L" }}"#
        ))
        .unwrap()
    };
    assert!(
        texts(&mean).contains(&"L".to_string()),
        "the line's legend entry"
    );
    assert_eq!(mean, stated(0.3));
    assert_ne!(mean, stated(0.35));
    let none = svg_of(r#"{ line = "mean_at", x = 3.0, label = "L" }"#).unwrap();
    assert!(
        !texts(&none).contains(&"L".to_string()),
        "no run at x = 3, no line"
    );
    let e = svg_of(r#"{ line = "diagonal", label = "d" }"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("figure.toml") && e.contains("diagonal"), "{e}");
    // A law line whose x is none of the law's parameters, or whose field it lacks.
    let law = |x: &str, field: &str| {
        let line = format!(
            r#"{{ line = "law", formula = "modified-bailard", x = "{x}", given = {{ a-spike = 0.0 }}, field = "{field}", label = "m" }}"#
        );
        svg_of(&line).unwrap_err().to_string()
    };
    let e = law("u9", "q_kg_m_s");
    assert!(
        e.contains("figure.toml") && e.contains("u9") && e.contains("a-spike"),
        "{e}"
    );
    let e = law("u3", "flux");
    assert!(
        e.contains("no number flux") && e.contains("q_kg_m_s"),
        "{e}"
    );
}

/// `surfdem figure DIR --check` redraws the plots too: it passes on what `surfdem figure`
/// drew and fails, naming the file, once a plot's SVG is edited.
#[test]
fn figure_check_fails_on_an_edited_plot() {
    let dir = scratch("figure_plot_check");
    std::fs::create_dir_all(dir.join("out")).unwrap();
    std::fs::write(
        dir.join("out/results.csv"),
        "name,k,seed,period,transient,q\n\"k=1,seed=1\",1,1,0,true,0.2\n\"k=2,seed=1\",2,1,0,true,0.5\n",
    )
    .unwrap();
    std::fs::write(
        dir.join(FIGURE_FILE),
        "[[plot]]\nfile = \"p\"\nfrom = { runs = [\"out\"], x = \"k\", period = 0 }\ny = \"q\"\ntitle = \"t\"\nx_label = \"x\"\ny_label = \"y\"\n",
    )
    .unwrap();
    std::fs::write(dir.join("report.md"), "").unwrap();
    let figure = |check: bool| {
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_surfdem"));
        c.arg("figure")
            .arg(&dir)
            .arg("--report")
            .arg(dir.join("report.md"));
        if check {
            c.arg("--check");
        }
        let o = c.output().unwrap();
        (o.status.success(), String::from_utf8(o.stderr).unwrap())
    };
    assert!(figure(false).0, "draws");
    let (ok, err) = figure(true);
    assert!(ok, "{err}");
    let svg = dir.join("p.svg");
    let text = std::fs::read_to_string(&svg).unwrap();
    std::fs::write(&svg, text.replacen("<svg", "<svg data-edited=\"1\"", 1)).unwrap();
    let (ok, err) = figure(true);
    assert!(!ok && err.contains("p.svg"), "{err}");
}

/// A `[[snapshot_plot]]` draws nothing while its run folder has no frames; `run_missing`
/// makes the campaign's one run with VTK frames, after which the figure's snapshot and
/// profiles are, byte for byte, what `surfdem plot RUN --snapshot --time T` draws in the run
/// folder (the path `fig-2.1/figure.sh` took); a second call makes nothing, and a campaign
/// of two runs is refused naming figure.toml.
#[test]
fn a_snapshot_plot_is_what_surfdem_plot_draws_from_its_run() {
    use surfdem::figure::snapshot::run_missing;
    let dir = scratch("figure_snapshot");
    let campaign = |durations: &str| {
        format!(
            "base = \"{}/scenes/quickstart.toml\"\n[sweep]\n\"run.duration_s\" = [{durations}]\n\"run.trace_interval_s\" = [0.01]\n\"run.profile_interval_s\" = [0.01]\n",
            root().display()
        )
    };
    std::fs::write(dir.join("campaign.toml"), campaign("0.03")).unwrap();
    std::fs::write(
        dir.join(FIGURE_FILE),
        "[[snapshot_plot]]\ncampaign = \"campaign.toml\"\nrun = \"run\"\ntime_s = 0.02\n",
    )
    .unwrap();
    let out = dir.join("drawn");
    assert!(draw_all(&dir, &out).unwrap().is_empty(), "no frames yet");
    assert_eq!(run_missing(&dir).unwrap(), vec![dir.join("run")]);
    let drawn = draw_all(&dir, &out).unwrap();
    let names: Vec<String> = drawn
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "snapshot.svg",
            "snapshot.png",
            "profiles.svg",
            "profiles.png"
        ]
    );
    let plotted = std::process::Command::new(env!("CARGO_BIN_EXE_surfdem"))
        .args(["plot", "--snapshot", "--time", "0.02"])
        .arg(dir.join("run"))
        .output()
        .unwrap();
    assert!(plotted.status.success(), "{plotted:?}");
    for name in &names {
        let (a, b) = (out.join(name), dir.join("run").join(name));
        assert!(
            std::fs::read(&a).unwrap() == std::fs::read(&b).unwrap(),
            "{name} differs"
        );
    }
    assert!(run_missing(&dir).unwrap().is_empty(), "the run is there");
    std::fs::write(dir.join("campaign.toml"), campaign("0.03, 0.04")).unwrap();
    std::fs::remove_dir_all(dir.join("run")).unwrap();
    let e = run_missing(&dir).unwrap_err().to_string();
    assert!(e.contains("figure.toml") && e.contains("2 runs"), "{e}");
}

/// A plot's `series` (issue 36: spheres beside composites): each is one legend entry from
/// its own folder, and `select` keeps one case of a folder that sweeps several. Folder a
/// holds φ = 90 (0.2, 0.4) and φ = 0 (5.0) at x = 1; b holds 0.3. The plot is the same,
/// byte for byte, when a's φ = 0 row is deleted (select dropped it, and only it), and not
/// the same without the select (the 5.0 stretches the axis). A series plot that also names
/// `from.runs` is refused, naming the file.
#[test]
fn a_series_plot_draws_one_legend_entry_per_series_and_keeps_the_selected_case() {
    let dir = scratch("figure_plot_series");
    for d in ["a", "b"] {
        std::fs::create_dir_all(dir.join(d)).unwrap();
    }
    let a_rows =
        "\"k=1,phi=90,seed=1\",1,90,1,1,false,0.2\n\"k=1,phi=90,seed=2\",1,90,2,1,false,0.4\n";
    let a_phi0 = "\"k=1,phi=0,seed=1\",1,0,1,1,false,5.0\n";
    let header = "name,k,phi,seed,period,transient,q\n";
    std::fs::write(
        dir.join("a/results.csv"),
        format!("{header}{a_rows}{a_phi0}"),
    )
    .unwrap();
    std::fs::write(
        dir.join("b/results.csv"),
        "name,k,seed,period,transient,q\n\"k=1,seed=1\",1,1,1,false,0.3\n",
    )
    .unwrap();
    let svg_of = |runs: &str, select: &str| {
        let text = format!(
            "[[plot]]\nfile = \"p\"\nfrom = {{ runs = [{runs}], x = \"k\" }}\ny = \"q\"\ntitle = \"t\"\nx_label = \"x\"\ny_label = \"y\"\nseries = [{{ label = \"spheres\", runs = \"a\"{select} }}, {{ label = \"composites\", runs = [\"b\"] }}]\n"
        );
        std::fs::write(dir.join(FIGURE_FILE), text).unwrap();
        draw_all(&dir, &dir).map(|_| std::fs::read_to_string(dir.join("p.svg")).unwrap())
    };
    let select = r#", select = { key = "phi", value = "90" }"#;
    let svg = svg_of("", select).unwrap();
    let t = texts(&svg);
    for entry in ["spheres: mean ± 95 % CI", "composites: mean ± 95 % CI"] {
        assert!(t.contains(&entry.to_string()), "{entry} in {t:?}");
    }
    assert_ne!(
        svg,
        svg_of("", "").unwrap(),
        "without the select φ = 0 is drawn"
    );
    std::fs::write(dir.join("a/results.csv"), format!("{header}{a_rows}")).unwrap();
    assert_eq!(svg, svg_of("", select).unwrap());
    let e = svg_of("\"a\"", select).unwrap_err().to_string();
    assert!(e.contains("figure.toml") && e.contains("series"), "{e}");
}
