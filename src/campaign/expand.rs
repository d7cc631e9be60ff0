//! A campaign file and its expansion into scenes (spec/campaign.md).
//!
//! ```toml
//! base = "../scenes/waveform-phi90.toml"   # relative to the campaign file
//! seeds = [1, 2, 3]                        # repeats (run.seed); default: the base's seed
//! [sweep]
//! "domain.beta_deg" = [-10.0, 0.0, 10.0]
//! "material.k1_n_m" = [1e4]
//! ```
//!
//! and optionally, before `[sweep]`, `reuse = ["../other/out"]`: campaign folders whose
//! finished runs of the same scene are copied in instead of run (reuse.rs).
//!
//! The product of the axes (keys in sorted order, the first varying slowest) is taken
//! once per seed, seeds outermost: every point's first seed comes before any second seed,
//! so a campaign stopped early has the widest coverage. Each run is the base scene with
//! the swept keys set, `run.seed` set, and its file paths (`bed.file`,
//! `forcing.time_series.path`) made absolute; its run folder `runs/NAME/` holds it as
//! `scene.toml` with those paths relative to the folder ([`RunSpec::scene_in`]).

use std::path::{Path, PathBuf};

/// A campaign file as written.
#[derive(Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct CampaignFile {
    base: String,
    #[serde(default)]
    seeds: Option<Vec<u64>>,
    #[serde(default)]
    sweep: toml::Table,
    /// Campaign folders whose finished runs stand in for this campaign's (reuse.rs).
    #[serde(default)]
    reuse: Vec<String>,
}

/// One expanded run.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunSpec {
    /// Folder name under `runs/`: `key=value` for each axis, then `seed=S`, joined by ','.
    pub name: String,
    /// The swept values, in axis order, as written in the campaign.
    pub values: Vec<String>,
    pub seed: u64,
    /// The scene's text with absolute file paths (not in campaign.json; its run folder
    /// holds [`RunSpec::scene_in`]).
    #[serde(skip)]
    pub scene: String,
}

/// A campaign: its axes and runs (saved as `DIR/campaign.json`).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Campaign {
    pub axes: Vec<String>,
    pub runs: Vec<RunSpec>,
    /// The `reuse` folders, absolute.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub reuse: Vec<PathBuf>,
}

/// Bad campaign input: names the file and the field.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("{}{message}", if file.is_empty() { String::new() } else { format!("{file}: ") })]
pub struct CampaignError {
    pub file: String,
    pub message: String,
}

/// Keys of a scene that name files, relative to the scene file.
const PATH_KEYS: [&str; 2] = ["bed.file", "forcing.time_series.path"];

/// A swept value as names and results.csv spell it.
pub(crate) fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(x) => format!("{x}"),
        other => other.to_string(),
    }
}

/// The table entry at dotted `key`, creating missing tables; Err names what is in the way.
fn entry<'a>(table: &'a mut toml::Table, key: &str) -> Result<&'a mut toml::Value, String> {
    let mut parts: Vec<&str> = key.split('.').collect();
    let last = parts
        .pop()
        .filter(|s| !s.is_empty())
        .ok_or("an empty key")?;
    let mut t = table;
    for (k, part) in parts.iter().enumerate() {
        let v = t
            .entry(part.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        t = v.as_table_mut().ok_or_else(|| {
            format!(
                "`{}` is not a table in the base scene",
                parts[..=k].join(".")
            )
        })?;
    }
    Ok(t.entry(last.to_string())
        .or_insert(toml::Value::Boolean(false)))
}

/// Puts `f` of each file path the scene names (`PATH_KEYS`) in its place.
fn map_paths(table: &mut toml::Table, f: impl Fn(&str) -> String) {
    for key in PATH_KEYS {
        let mut parts = key.split('.');
        let (a, b) = (parts.next().unwrap_or(""), parts.collect::<Vec<_>>());
        let mut node = table.get_mut(a);
        for p in &b {
            node = node
                .and_then(|v| v.as_table_mut())
                .and_then(|t| t.get_mut(*p));
        }
        if let Some(toml::Value::String(s)) = node {
            *s = f(s);
        }
    }
}

/// Makes the base scene's relative file paths absolute (they are relative to `base_dir`).
fn absolute_paths(table: &mut toml::Table, base_dir: &Path) {
    map_paths(table, |s| match Path::new(s).is_relative() {
        true => base_dir.join(s).display().to_string(),
        false => s.to_string(),
    });
}

impl RunSpec {
    /// The scene as its run folder `dir` holds it: each file path relative to `dir`
    /// (spec/campaign.md, "Scenes"), so that a committed run folder reruns from any clone.
    pub fn scene_in(&self, dir: &Path) -> Result<String, CampaignError> {
        let err = |e: &dyn std::fmt::Display| CampaignError {
            file: dir.join("scene.toml").display().to_string(),
            message: e.to_string(),
        };
        let mut table: toml::Table = toml::from_str(&self.scene).map_err(|e| err(&e))?;
        map_paths(&mut table, |s| {
            crate::io::paths::relative_to(Path::new(s), dir)
                .display()
                .to_string()
        });
        toml::to_string(&table).map_err(|e| err(&e))
    }
}

/// Whether the scene texts `a` and `b`, both files of folder `dir`, are one scene: the same
/// keys and values once their file paths are resolved from `dir`, so that the absolute
/// spelling of a bed file that run folders had before 2026-12-25 and the relative one of
/// [`RunSpec::scene_in`] are the same bed.
pub fn same_scene(a: &str, b: &str, dir: &Path) -> bool {
    let resolved = |text: &str| {
        let mut table: toml::Table = toml::from_str(text).ok()?;
        map_paths(&mut table, |s| {
            crate::io::paths::lexical(&dir.join(s))
                .display()
                .to_string()
        });
        Some(table)
    };
    resolved(a).is_some_and(|t| Some(t) == resolved(b))
}

/// A scene on a saved bed that is not shifted by its seed: the seed changes nothing.
fn identical_repeats(scene: &toml::Table) -> bool {
    let bed = scene.get("bed").and_then(|b| b.as_table());
    let has_file = bed.is_some_and(|b| b.contains_key("file"));
    let shifted = bed
        .and_then(|b| b.get("seeded_shift"))
        .and_then(|v| v.as_bool())
        .unwrap_or(false);
    has_file && !shifted
}

/// Reads and expands the campaign at `path`. Every run's scene text is produced here;
/// whether each is a valid scene is checked by the caller (the scene loader).
pub fn expand(path: &Path) -> Result<Campaign, CampaignError> {
    let err = |file: &Path, m: String| CampaignError {
        file: file.display().to_string(),
        message: m,
    };
    let text = std::fs::read_to_string(path).map_err(|e| err(path, e.to_string()))?;
    let file: CampaignFile = toml::from_str(&text).map_err(|e| err(path, e.to_string()))?;
    // Paths in the campaign file are relative to it; runs get absolute ones.
    let dir = std::path::absolute(path)
        .ok()
        .and_then(|p| p.parent().map(Path::to_path_buf))
        .unwrap_or_default();
    let base_path: PathBuf = dir.join(&file.base);
    let base_text = std::fs::read_to_string(&base_path)
        .map_err(|e| err(path, format!("base = {:?}: {e}", file.base)))?;
    let mut base: toml::Table =
        toml::from_str(&base_text).map_err(|e| err(&base_path, e.to_string()))?;
    absolute_paths(&mut base, base_path.parent().unwrap_or(Path::new(".")));
    let axes: Vec<String> = file.sweep.keys().cloned().collect();
    let mut values = Vec::new();
    for (key, v) in &file.sweep {
        match v.as_array() {
            Some(a) if !a.is_empty() => values.push(a.clone()),
            _ => {
                return Err(err(
                    path,
                    format!("sweep.\"{key}\" must be a non-empty array of values"),
                ))
            }
        }
    }
    // Short names unless two axes end in the same key.
    let last = |k: &str| k.rsplit('.').next().unwrap_or(k).to_string();
    let short: Vec<String> = axes.iter().map(|k| last(k)).collect();
    let unique = (0..short.len()).all(|i| short.iter().filter(|s| **s == short[i]).count() == 1);
    let label: Vec<String> = if unique { short } else { axes.clone() };
    let base_seed = base
        .get("run")
        .and_then(|r| r.get("seed"))
        .and_then(|s| s.as_integer())
        .unwrap_or(0) as u64;
    let seeds = file.seeds.clone();
    let mut runs = Vec::new();
    let n_points: usize = values.iter().map(|v| v.len()).product();
    for &seed in seeds.as_deref().unwrap_or(&[base_seed]) {
        for point in 0..n_points {
            let mut rest = point;
            let mut chosen = vec![toml::Value::Boolean(false); axes.len()];
            for a in (0..axes.len()).rev() {
                chosen[a] = values[a][rest % values[a].len()].clone();
                rest /= values[a].len();
            }
            let mut scene = base.clone();
            for (key, v) in axes.iter().zip(&chosen) {
                let slot = entry(&mut scene, key)
                    .map_err(|m| err(path, format!("sweep.\"{key}\": {m}")))?;
                *slot = match v {
                    toml::Value::String(f) if PATH_KEYS.contains(&key.as_str()) => {
                        toml::Value::String(dir.join(f).display().to_string())
                    }
                    _ => v.clone(),
                };
            }
            *entry(&mut scene, "run.seed").map_err(|m| err(path, m))? =
                toml::Value::Integer(seed as i64);
            if seeds.as_ref().is_some_and(|s| s.len() > 1) && identical_repeats(&scene) {
                return Err(err(path, "seeds: the scene's bed is a saved file (bed.file), the same for every seed, so the repeats would be identical runs: set bed.seeded_shift = true (spec/scene.md, \"Seeds\")".into()));
            }
            // A file path is named by its file name.
            let short = |key: &str, v: &toml::Value| match v {
                toml::Value::String(f) if PATH_KEYS.contains(&key) => Path::new(f)
                    .file_name()
                    .map_or(f.clone(), |n| n.to_string_lossy().into_owned()),
                _ => value_text(v),
            };
            let mut name: Vec<String> = label
                .iter()
                .zip(axes.iter().zip(&chosen))
                .map(|(k, (key, v))| format!("{k}={}", short(key, v).replace('/', "_")))
                .collect();
            if seeds.is_some() {
                name.push(format!("seed={seed}"));
            }
            let name = if name.is_empty() {
                "base".into()
            } else {
                name.join(",")
            };
            runs.push(RunSpec {
                name,
                values: chosen.iter().map(value_text).collect(),
                seed,
                scene: toml::to_string(&scene).map_err(|e| err(path, e.to_string()))?,
            });
        }
    }
    let reuse = file.reuse.iter().map(|r| dir.join(r)).collect();
    Ok(Campaign { axes, runs, reuse })
}
