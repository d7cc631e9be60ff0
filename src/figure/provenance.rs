//! Where a table's numbers come from (spec/figures.md, "Provenance"): the finished runs of
//! the campaign folders it reads, counted by the code that made them, from each run's
//! summary.json (`surfdem_version`, and `surfdem_commit` since 2026-12-25; build.rs). A
//! folder that keeps only results.csv (its run folders lost) counts its runs as such. A
//! steady table reads run folders directly, each with its summary.json; YADE's (written by
//! `campaign/transport/yade/yade_hfe.py`) names `yade_version` and counts as YADE's. The
//! stamp is made from the committed runs alone, so a table and its stamp regenerate to the
//! same bytes in any clone.

use super::FigureError;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// What made a run: the surfdem version and commit its summary.json names, or the YADE
/// version of a run of `campaign/transport/yade/yade_hfe.py` (`yade_version`), or that it
/// names neither.
fn maker(summary: &serde_json::Value) -> String {
    if let (None, Some(yade)) = (
        summary.get("surfdem_version"),
        summary["yade_version"].as_str(),
    ) {
        return format!("by YADE {yade}");
    }
    let Some(version) = summary["surfdem_version"].as_str() else {
        return "by a code its summary.json does not name".into();
    };
    match summary["surfdem_commit"].as_str() {
        Some(c) => format!("by surfdem {version} at commit {c}"),
        None => format!("by surfdem {version} (commit not recorded)"),
    }
}

/// The stamp of the tables that read `folders` (relative to `dir`): "Runs: n, by …" (or
/// "Runs: n: k by …, …" when several builds made them) and the version of `surfdem figure`
/// that wrote the table; empty when they read no runs (a references or claims table, or
/// folders not started). A folder is a campaign folder (results.csv) or, without one, a
/// single run folder with its summary.json (a steady table's, surfdem's or YADE's).
pub fn stamp(dir: &Path, folders: &[String]) -> Result<String, FigureError> {
    let mut by: BTreeMap<String, usize> = BTreeMap::new();
    let mut seen = BTreeSet::new();
    for f in folders {
        let folder = dir.join(f);
        let results = folder.join("results.csv");
        if !seen.insert(folder.clone()) {
            continue;
        }
        if !results.is_file() {
            let path = folder.join("summary.json");
            if path.is_file() {
                *by.entry(maker(&read_summary(&path)?)).or_default() += 1;
            }
            continue;
        }
        let runs = folder.join("runs");
        if runs.is_dir() {
            for name in run_names(&results)? {
                let path = runs.join(&name).join("summary.json");
                *by.entry(maker(&read_summary(&path)?)).or_default() += 1;
            }
        } else {
            let n = run_names(&results)?.len();
            *by.entry("with no run folder kept".into()).or_default() += n;
        }
    }
    let total: usize = by.values().sum();
    if total == 0 {
        return Ok(String::new());
    }
    let made = match by.keys().collect::<Vec<_>>().as_slice() {
        [one] => format!("Runs: {total}, {one}"),
        _ => {
            let parts: Vec<String> = by.iter().map(|(m, n)| format!("{n} {m}")).collect();
            format!("Runs: {total}: {}", parts.join(", "))
        }
    };
    Ok(format!(
        "{made}. Table: surfdem figure {}.",
        env!("CARGO_PKG_VERSION")
    ))
}

/// A run's summary.json, parsed.
fn read_summary(path: &Path) -> Result<serde_json::Value, FigureError> {
    let text = std::fs::read_to_string(path).map_err(|e| runs_error(path, e))?;
    serde_json::from_str(&text).map_err(|e| runs_error(path, e))
}

/// The distinct run names of a results.csv (its first column), in order.
fn run_names(results: &Path) -> Result<Vec<String>, FigureError> {
    let mut reader = csv::Reader::from_path(results).map_err(|e| runs_error(results, e))?;
    let mut names: Vec<String> = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| runs_error(results, e))?;
        let name = record.get(0).unwrap_or_default();
        if !names.iter().any(|n| n == name) {
            names.push(name.to_string());
        }
    }
    Ok(names)
}

fn runs_error(path: &Path, e: impl std::fmt::Display) -> FigureError {
    FigureError::Runs {
        file: path.display().to_string(),
        message: e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// By hand: folder a has two runs, one with a commit and one without; folder b keeps
    /// only results.csv (one run over two periods); folder c has no results.csv yet.
    #[test]
    fn a_stamp_counts_the_runs_by_what_made_them() {
        let dir = std::env::temp_dir().join(format!("surfdem-provenance-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let write = |p: &str, text: &str| {
            let path = dir.join(p);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, text).unwrap();
        };
        write("a/results.csv", "name,period\nr1,0\nr1,1\nr2,0\n");
        write("a/runs/r1/summary.json", r#"{"surfdem_version": "0.1.0"}"#);
        write(
            "a/runs/r2/summary.json",
            r#"{"surfdem_version": "0.1.0", "surfdem_commit": "abc"}"#,
        );
        write("b/results.csv", "name,period\n\"s,1\",0\n\"s,1\",1\n");
        let folders: Vec<String> = ["a", "b", "c", "a"].map(String::from).to_vec();
        assert_eq!(
            stamp(&dir, &folders).unwrap(),
            format!("Runs: 3: 1 by surfdem 0.1.0 (commit not recorded), 1 by surfdem 0.1.0 at commit abc, 1 with no run folder kept. Table: surfdem figure {}.", env!("CARGO_PKG_VERSION"))
        );
        assert_eq!(stamp(&dir, &["c".to_string()]).unwrap(), "");
        assert!(stamp(&dir, &["b".to_string()])
            .unwrap()
            .starts_with("Runs: 1, with no run folder kept. "));
        // Run folders without results.csv (a steady table's): one run each, by what its
        // summary.json names: YADE's yade_version, surfdem's version, or neither; d has no
        // summary.json and is not counted.
        write(
            "y/summary.json",
            r#"{"theta": 0.5, "yade_version": "2023.02a"}"#,
        );
        write("s/summary.json", r#"{"surfdem_version": "0.1.0"}"#);
        write("u/summary.json", r#"{"steps": 3}"#);
        write("d/flux.csv", "t_s,q_x_kg_m_s\n");
        let runs: Vec<String> = ["y", "s", "u", "d", "y"].map(String::from).to_vec();
        assert_eq!(
            stamp(&dir, &runs).unwrap(),
            format!("Runs: 3: 1 by YADE 2023.02a, 1 by a code its summary.json does not name, 1 by surfdem 0.1.0 (commit not recorded). Table: surfdem figure {}.", env!("CARGO_PKG_VERSION"))
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
