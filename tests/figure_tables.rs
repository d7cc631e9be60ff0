//! The report's tables are what the committed runs give (spec/figures.md): every figure
//! folder with a figure.toml regenerates its tables from its run folders, byte for byte,
//! and every table VALIDATION.md quotes equals the file it names. A table edited by hand,
//! in its file or in the report, fails here.

use std::path::{Path, PathBuf};
use surfdem::figure::{self, report, FIGURE_FILE};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The figure folders: those under campaign/transport with a figure.toml.
fn figure_folders() -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root().join("campaign/transport"))
        .expect("campaign/transport is committed")
        .map(|e| e.expect("a readable entry").path())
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
