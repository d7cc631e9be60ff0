//! The report's tables are what the committed runs give (spec/figures.md): every figure
//! folder with a figure.toml regenerates its tables from its run folders, byte for byte,
//! and every table VALIDATION.md quotes equals the file it names. A table edited by hand,
//! in its file or in the report, fails here.

use std::path::{Path, PathBuf};
use surfdem::figure::{self, report, FIGURE_FILE};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The figure folders: campaign/accuracy and those under campaign/transport with a
/// figure.toml.
fn figure_folders() -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root().join("campaign/transport"))
        .expect("campaign/transport is committed")
        .map(|e| e.expect("a readable entry").path())
        .chain(std::iter::once(root().join("campaign/accuracy")))
        .filter(|p| p.join(FIGURE_FILE).is_file())
        .collect();
    dirs.sort();
    dirs
}

#[test]
fn every_figure_table_is_what_its_runs_give() {
    let dirs = figure_folders();
    assert!(!dirs.is_empty(), "no figure.toml under campaign/transport");
    for dir in dirs {
        for (path, text) in figure::tables(&dir).unwrap_or_else(|e| panic!("{e}")) {
            let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| {
                panic!(
                    "{}: {e} (make it with `surfdem figure {}`)",
                    path.display(),
                    dir.display()
                )
            });
            assert!(
                committed == text,
                "{} differs from what its runs give; run `surfdem figure {}`.\nregenerated:\n{text}",
                path.display(),
                dir.display()
            );
        }
    }
}

#[test]
fn every_table_the_report_quotes_equals_its_file() {
    let report = root().join("VALIDATION.md");
    let stale = report::stale_in_file(&report).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        stale.is_empty(),
        "VALIDATION.md's copies of {stale:?} differ from the files; run `surfdem figure DIR` (it pastes them)"
    );
}

/// A hand edit is caught: the report with one quoted cell changed is stale.
#[test]
fn a_hand_edited_copy_is_caught() {
    let path = root().join("VALIDATION.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let block = report::blocks(&text)
        .unwrap()
        .into_iter()
        .next()
        .expect("the report quotes a table");
    let edited = text.replacen(&block.text, &block.text.replacen('|', "| edited", 1), 1);
    let read =
        |p: &str| std::fs::read_to_string(Path::new(&root()).join(p)).map_err(|e| e.to_string());
    assert_eq!(report::stale(&edited, read).unwrap(), vec![block.path]);
}

/// A bad figure.toml is refused with its file and the offending key or value named.
#[test]
fn a_bad_figure_file_names_the_file_and_the_field() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("figure_bad");
    std::fs::create_dir_all(&dir).unwrap();
    let cases = [
        ("[[comparison]]\nfile = \"t.md\"\nheader = [\"a\"]\ncolumns = [\"mean\"]\nrows = []\n", "\"mean\""),
        ("[[comparison]]\nfile = \"t.md\"\nheader = [\"a\"]\ncolumns = [\"label\"]\nrows = []\nextra = 1\n", "extra"),
    ];
    for (text, named) in cases {
        std::fs::write(dir.join(FIGURE_FILE), text).unwrap();
        let e = figure::tables(&dir).unwrap_err().to_string();
        assert!(e.contains("figure.toml") && e.contains(named), "{e}");
    }
    // A row without x or y, and no baseline above it to take them from.
    std::fs::create_dir_all(dir.join("out")).unwrap();
    std::fs::write(dir.join("out/results.csv"), "name,seed,period,transient\n").unwrap();
    std::fs::write(
        dir.join(FIGURE_FILE),
        "[[comparison]]\nfile = \"t.md\"\nheader = [\"a\"]\ncolumns = [\"label\"]\nrows = [{ label = \"r\", runs = \"out\" }]\n",
    )
    .unwrap();
    let e = figure::tables(&dir).unwrap_err().to_string();
    assert!(e.contains("figure.toml") && e.contains("no `x`"), "{e}");
}

/// The `[[table]]` kinds refuse a bad kind, key, column or value, naming figure.toml and
/// the field; a bad seed CSV is refused naming that file.
#[test]
fn a_bad_table_kind_names_the_file_and_the_field() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("figure_bad_table");
    std::fs::create_dir_all(dir.join("out")).unwrap();
    std::fs::write(
        dir.join("out/results.csv"),
        "name,domain.beta_deg,u,seed,period,transient,q\n\"b=0,seed=1\",0,1,1,1,false,0.5\n",
    )
    .unwrap();
    let from = r#"from = { runs = ["out"], x = "domain.beta_deg" }"#;
    let cases = [
        ("[[table]]\nkind = \"pie\"\nfile = \"t.md\"\n".to_string(), "pie"),
        (
            format!("[[table]]\nkind = \"grid\"\nfile = \"t.md\"\n{from}\ny = \"q\"\ndecimals = 2\ncorner = \"a\"\ncolumn = \"{{x}}\"\nrows = 1\n"),
            "rows",
        ),
        (
            format!("[[table]]\nkind = \"slope_crossings\"\nfile = \"t.md\"\n{from}\ny = \"q\"\nheader = [\"a\"]\ncolumns = [\"line@7..-7\"]\n"),
            "line@7..-7",
        ),
        (
            "[[table]]\nkind = \"slope_crossings\"\nfile = \"t.md\"\nfrom = { runs = [\"out\"], x = \"u\" }\ny = \"q\"\nheader = [\"a\"]\ncolumns = [\"group\"]\n".to_string(),
            "from.x",
        ),
        (
            format!("[[table]]\nkind = \"points\"\nfile = \"t.md\"\n{from}\ny = \"q\"\nheader = [\"a\"]\ncolumns = [{{ cell = \"mean\", y = \"q\" }}]\n"),
            "decimals",
        ),
        (
            format!("[[table]]\nkind = \"points\"\nfile = \"t.md\"\n{from}\ny = \"q\"\nheader = [\"a\"]\ncolumns = [{{ cell = \"seed\", quantity = \"q\" }}]\n"),
            "`seed` file",
        ),
        (
            format!("[[table]]\nkind = \"fit\"\nfile = \"t.md\"\n{from}\ny = \"q\"\nfit = \"eq_9\"\ndecimals = 3\nheader = [\"a\"]\nrows = []\n"),
            "eq_9",
        ),
    ];
    for (text, named) in cases {
        std::fs::write(dir.join(FIGURE_FILE), &text).unwrap();
        let e = figure::tables(&dir).unwrap_err().to_string();
        assert!(
            e.contains("figure.toml") && e.contains(named),
            "{text}: {e}"
        );
    }
    std::fs::write(dir.join("seed.csv"), "section,quantity,x,value\n").unwrap();
    std::fs::write(
        dir.join(FIGURE_FILE),
        format!("[[table]]\nkind = \"points\"\nfile = \"t.md\"\n{from}\ny = \"q\"\nseed = \"seed.csv\"\nheader = [\"a\"]\ncolumns = [{{ cell = \"x\" }}]\n"),
    )
    .unwrap();
    let e = figure::tables(&dir).unwrap_err().to_string();
    assert!(
        e.contains("seed.csv") && e.contains("section,quantity,group,x,value"),
        "{e}"
    );
}

/// A comparison row may pool folders and keep one value of a second swept key: by hand,
/// folder a holds seed 1 (φ = 0: 1, φ = 90: 10) and folder b seed 2 (φ = 0: 3), so the row
/// over [a, b] at φ = 0 is the mean 2 of 1 and 3, with the half-width t(0.975, 1) s/√2 =
/// 12.706 · √2 / √2 = 12.71 (n = 2), and the wall time the mean of 100 and 300 s. The
/// φ = 90 row of folder a alone is 10 (n = 1), ×5 of it.
#[test]
fn a_comparison_row_pools_folders_and_selects_a_second_key() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("figure_pooled");
    let head = "name,x,phi,seed,period,transient,q\n";
    let manifest = "name,x,phi,seed,status,wall_s\n";
    for (f, rows, walls) in [
        (
            "a",
            "\"p0,s1\",15,0,1,1,false,1\n\"p90,s1\",15,90,1,1,false,10\n",
            "\"p0,s1\",15,0,1,done,100\n\"p90,s1\",15,90,1,done,50\n",
        ),
        (
            "b",
            "\"p0,s2\",15,0,2,1,false,3\n",
            "\"p0,s2\",15,0,2,done,300\n",
        ),
    ] {
        std::fs::create_dir_all(dir.join(f)).unwrap();
        std::fs::write(dir.join(f).join("results.csv"), format!("{head}{rows}")).unwrap();
        std::fs::write(
            dir.join(f).join("manifest.csv"),
            format!("{manifest}{walls}"),
        )
        .unwrap();
    }
    std::fs::write(
        dir.join(FIGURE_FILE),
        r#"[[comparison]]
file = "t.md"
header = ["a", "b", "c", "d"]
columns = ["label", "value", "ratio", "wall"]
rows = [
  { label = "pooled", runs = ["a", "b"], x = "x", y = "q", at = "15", select = { key = "phi", value = "0" }, baseline = true },
  { label = "one", runs = "a", select = { key = "phi", value = "90" } },
]
"#,
    )
    .unwrap();
    let made = figure::tables(&dir).unwrap();
    let rows: Vec<&str> = made[0].1.lines().skip(2).collect();
    assert_eq!(
        rows[0], "| pooled | 2 ± 13 (n = 2) | 1 | 200 |",
        "{}",
        made[0].1
    );
    assert!(
        rows[1].starts_with("| one | 10 (n = 1) | ×5.000 ± "),
        "{}",
        rows[1]
    );
}

/// A claim that quotes a column no table has is refused, naming figure.toml, the claim and
/// the quoted file; a cell with no number for its rule likewise.
#[test]
fn a_bad_claim_quote_names_the_file_the_claim_and_the_column() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("figure_bad_claim");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("t.md"), "| a | b |\n|---|---|\n| x | — |\n").unwrap();
    let claim = |column: &str| {
        format!("[[table]]\nkind = \"claims\"\nfile = \"c.md\"\nheader = [\"a\", \"b\", \"c\", \"d\", \"e\"]\n[[table.rows]]\nclaim = \"slope\"\nseed = \"7\"\nours = [{{ file = \"t.md\", row = \"x\", column = \"{column}\" }}]\nverdict = {{ rule = \"inside\", seed = 7.0 }}\nsection = \"s\"\n")
    };
    for (column, named) in [("z", "\"z\""), ("b", "no number")] {
        std::fs::write(dir.join(FIGURE_FILE), claim(column)).unwrap();
        let e = figure::tables(&dir).unwrap_err().to_string();
        assert!(
            e.contains("figure.toml") && e.contains("\"slope\"") && e.contains(named),
            "{e}"
        );
    }
    // A claims table has five heads.
    let one_head = claim("b").replace("[\"a\", \"b\", \"c\", \"d\", \"e\"]", "[\"a\"]");
    std::fs::write(dir.join(FIGURE_FILE), one_head).unwrap();
    let e = figure::tables(&dir).unwrap_err().to_string();
    assert!(e.contains("figure.toml") && e.contains("has 5"), "{e}");
}

/// The YADE comparison (campaign/transport/yade) is one of the figure folders above, and its
/// steady windows are those `yade/compare.py` computed in Python from the same flux.csv
/// files when the runs were made (its results.json at commit b52c09c: q_kg_m_s and
/// q_se_kg_m_s of each run), to 1e-9 relative: the mean over the last half of the run and
/// the standard error from 0.5 s block means.
#[test]
fn the_yade_steady_windows_are_compare_py_s() {
    let yade = root().join("campaign/transport/yade");
    assert!(figure_folders().contains(&yade));
    let compare_py = [
        (
            "out-yade-theta0.5",
            0.16597776960000002,
            0.00520170466658736,
        ),
        (
            "out-surfdem-theta0.5",
            0.3893328388866203,
            0.008583390889357983,
        ),
        ("out-yade-theta1.0", 0.8212225059999999, 0.01151021352693631),
        (
            "out-surfdem-theta1.0",
            1.6336175152702725,
            0.022181457388695213,
        ),
        (
            "out-surfdem-theta0.5-di-felice",
            0.350350685857523,
            0.008814315750005434,
        ),
        (
            "out-yade-theta0.5-expoRZ0",
            0.18359207719999998,
            0.0075782168866798975,
        ),
        (
            "out-surfdem-theta0.5-slab0.25mm",
            0.36591727194582174,
            0.008755697604043362,
        ),
        (
            "out-surfdem-theta0.5-no-added-mass",
            0.37971153759025367,
            0.014234158860036586,
        ),
        (
            "out-surfdem-theta0.5-drag0.67",
            0.4023595291099825,
            0.012282053188010726,
        ),
        (
            "out-surfdem-theta1.0-deep",
            1.7396105343462451,
            0.015949367551916848,
        ),
    ];
    for (folder, q, se) in compare_py {
        let w = figure::steady::flux_window(&yade.join(folder), 0.5)
            .unwrap()
            .unwrap_or_else(|| panic!("{folder}: no flux.csv"));
        let se_got = w.se.expect("ten blocks");
        assert!(
            (w.mean / q - 1.0).abs() < 1e-9,
            "{folder}: q {} {q}",
            w.mean
        );
        assert!(
            (se_got / se - 1.0).abs() < 1e-9,
            "{folder}: se {se_got} {se}"
        );
    }
}

/// The YADE README quotes the table VALIDATION.md does, by its path from the README's folder
/// (`surfdem figure campaign/transport/yade --report campaign/transport/yade/README.md`
/// pastes it): its copy equals the file.
#[test]
fn the_yade_readme_quotes_its_table_as_made() {
    let readme = root().join("campaign/transport/yade/README.md");
    let text = std::fs::read_to_string(&readme).unwrap();
    let blocks = report::blocks(&text).unwrap();
    assert!(
        blocks.iter().any(|b| b.path == "table.md"),
        "README.md quotes no table"
    );
    let stale = report::stale_in_file(&readme).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        stale.is_empty(),
        "campaign/transport/yade/README.md's copies of {stale:?} differ from the files; run `surfdem figure campaign/transport/yade --report campaign/transport/yade/README.md`"
    );
}
