//! Committed run folders rerun anywhere (issue 37; spec/campaign.md, "Scenes"): a run
//! folder's `scene.toml` names its bed file relative to the folder, so a clone in another
//! place reruns it to the same bytes.

mod scene_support;
use scene_support::*;
use std::path::{Path, PathBuf};
use surfdem::io::paths::lexical;

/// Every `runs/NAME/` folder under `dir`.
fn run_folders(dir: &Path, found: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let path = entry.path();
        if !path.is_dir() {
            continue;
        }
        if path.parent().is_some_and(|p| p.ends_with("runs")) {
            found.push(path);
        } else {
            run_folders(&path, found);
        }
    }
}

/// The file paths a run scene names (`bed.file`, `forcing.time_series.path`).
fn file_paths(scene: &toml::Table) -> Vec<String> {
    let bed = scene.get("bed").and_then(|b| b.get("file"));
    let series = scene
        .get("forcing")
        .and_then(|f| f.get("time_series"))
        .and_then(|t| t.get("path"));
    [bed, series]
        .into_iter()
        .flatten()
        .filter_map(|v| v.as_str().map(str::to_string))
        .collect()
}

#[test]
fn every_committed_run_names_its_files_relative_to_its_folder() {
    let mut runs = Vec::new();
    run_folders(&Path::new(ROOT).join("campaign"), &mut runs);
    // The transport figures alone hold some 300 run folders; a walk that found none
    // would pass by finding nothing.
    assert!(runs.len() > 100, "{}", runs.len());
    let mut named = 0;
    for run in &runs {
        let Ok(text) = std::fs::read_to_string(run.join("scene.toml")) else {
            continue;
        };
        let scene: toml::Table = toml::from_str(&text).unwrap();
        for file in file_paths(&scene) {
            named += 1;
            assert!(Path::new(&file).is_relative(), "{}: {file}", run.display());
            assert!(run.join(&file).is_file(), "{}: {file}", run.display());
            // The summary records the scene as read: the same spelling.
            if let Ok(summary) = std::fs::read_to_string(run.join("summary.json")) {
                assert!(
                    summary.contains(&format!("\"{file}\"")),
                    "{}",
                    run.display()
                );
            }
        }
    }
    assert!(named > 100, "{named}");
}

#[test]
fn a_committed_run_reruns_its_first_half_second_from_another_folder() {
    // A φ = 0 run on the quick-start bed, made with the sorting columns (2026-12-24).
    let run = "campaign/transport/level/out-four-periods/runs/phi_deg=0,duration_s=24,seed=1";
    let committed = Path::new(ROOT).join(run);
    let clone = scratch("committed_rerun");
    let copy = clone.join(run);
    std::fs::create_dir_all(&copy).unwrap();
    // The scene and its bed at the same places relative to each other, elsewhere.
    let mut scene: toml::Table = toml::from_str(&read(&committed.join("scene.toml"))).unwrap();
    for file in file_paths(&scene) {
        let to = lexical(&copy.join(&file));
        assert!(to.starts_with(&clone), "{file} leaves the clone");
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(committed.join(&file), &to).unwrap();
    }
    scene["run"]["duration_s"] = toml::Value::Float(0.5);
    std::fs::write(copy.join("scene.toml"), toml::to_string(&scene).unwrap()).unwrap();
    ok(&copy, &["run", "scene.toml", "--out", "out", "--quiet"]);
    let rerun = read(&copy.join("out/flux.csv"));
    let lines = rerun.lines().count();
    // 0.5 s at the 0.01 s output interval: the header and 50 rows.
    assert_eq!(lines, 51);
    let whole = read(&committed.join("flux.csv"));
    let prefix: Vec<&str> = whole.lines().take(lines).collect();
    assert_eq!(rerun.lines().collect::<Vec<_>>(), prefix);
}
