//! The angle-of-repose tables of VALIDATION.md (its "Angle of repose" section), recomputed
//! from a campaign's run folders (`holds.csv`, `repose.csv`, `scene.toml`) as Markdown, one
//! row per variant and shape (spec/repose.md, "Tables"). Every angle comes from `holds.csv`
//! through the rules of `repose::failure`, so the columns vary the rule on the same runs:
//! sustained motion at v* = 1e-2, 1e-3, 1e-4 with the scene's T* (the first is the reported
//! angle) and with T* = 0.5 s, and the displacement rule at D* = 2, 1, 0.5 d.
//!
//! A variant NAME is a folder under the root; `a+b` pools the runs of folders `a` and `b`
//! (one protocol: the scene is read from `a`). A NAME whose folders do not all hold
//! `repose.csv` is skipped without a word (a campaign still running); any other missing or
//! malformed file is an error naming it. The numbers are printed as the campaign's first
//! tables were (Python's `:.1f`, `:g`, `statistics.mean`/`stdev`), byte for byte on every
//! folder of `campaign/out`; means and sds are `report::mean_sd`'s floating-point sums where
//! Python's are exact, which could move a last digit only at an exact rounding tie.

use super::failure::{self, critical_angle, displacement_angle, stop_angle, Hold};
use super::report::mean_sd;
use crate::io::table_text::significant;
use serde::de::DeserializeOwned;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The speeds v* (units of √(g d)) of the campaign's scenes; the first gives the reported angle.
const SPEEDS: [f64; 3] = [1e-2, 1e-3, 1e-4];
/// The sustain time T* (s) of the comparison column: the previous rule, the next hold only.
const SHORT_SUSTAIN_S: f64 = 0.5;
/// The sustain time T* (s) of a scene that does not set `sustain_s`.
const DEFAULT_SUSTAIN: &str = "1.0";
/// The displacement thresholds D* (grain diameters) of the displacement rule.
const DISPLACEMENTS: [f64; 3] = [2.0, 1.0, 0.5];
/// [`agreement`] without names takes every folder whose name starts so.
const CAMPAIGN_PREFIX: &str = "v2-";

/// A table of [`table`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Table {
    /// The angle under each rule (v*, T*, D*), the runs equal at v* = 1e-2 and 1e-3, and
    /// every run's reported angle.
    Rules,
    /// Protocol, reported angle, bed height, largest overlap, wall and simulated time (also
    /// without the rotate-back phase).
    Cost,
    /// Critical and stop angles on the way back, per v*.
    Stops,
}

impl Table {
    fn header(self) -> &'static str {
        match self {
            Table::Rules => "| variant | shape | S | runs | **v* = 1e-2, T* = 1 s** (°) | 1e-3 (°) | 1e-4 (°) | 1e-2, T* = 0.5 s (°) | D* = 2 d (°) | 1 d (°) | 0.5 d (°) | runs equal at 1e-2 and 1e-3 | per-run, reported (°) |",
            Table::Cost => "| variant | k1 (N/m) | steps/t_c | θ0, Δθ, t_h | rate (°/s) | shape | runs | angle (°) | per-run (°) | bed height (d) | largest overlap (d) | wall s/run | sim. s/run | sim. s without rotate-back | wall s without rotate-back (est.) |",
            Table::Stops => "| variant | shape | runs | critical, v* = 1e-2 (°) | stop, 1e-2 (°) | stop, 1e-3 (°) | stop, 1e-4 (°) | per-run critical → stop (°) |",
        }
    }
}

/// A missing or malformed file (or root folder), named.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("{file}: {message}")]
pub struct TableError {
    pub file: String,
    pub message: String,
}

fn error_at(path: &Path, message: impl std::fmt::Display) -> TableError {
    TableError {
        file: path.display().to_string(),
        message: message.to_string(),
    }
}

/// The Markdown table `table` of the variants `names` under `root`, header included.
pub fn table(root: &Path, table: Table, names: &[String]) -> Result<String, TableError> {
    require_folder(root)?;
    let header = table.header();
    let mut out = format!(
        "{header}\n|{}---|\n",
        "---|".repeat(header.matches(" | ").count())
    );
    for name in names {
        let Some(variant) = Variant::load(root, name)? else {
            continue;
        };
        let rules = Rules::of(&variant.scene)?;
        for shape in variant.shapes()? {
            let cells = match table {
                Table::Rules => rules_row(name, &rules, &shape),
                Table::Cost => cost_row(name, &variant.scene, &rules, &shape)?,
                Table::Stops => stops_row(name, &rules, &shape),
            };
            out += &format!("| {} |\n", cells.join(" | "));
        }
    }
    Ok(out)
}

/// Over every run of `names` (none: every `v2-*` folder under `root`, sorted) whose reported
/// angle exists, how often each other rule gives the same angle: the Markdown table of
/// runs compared, runs with the same angle, mean and largest difference (reported − other;
/// for D*, 2 d − 0.5 d). A rule with no run to compare shows "—".
pub fn agreement(root: &Path, names: &[String]) -> Result<String, TableError> {
    require_folder(root)?;
    let names = if names.is_empty() {
        campaign_variants(root)?
    } else {
        names.to_vec()
    };
    let mut differences: [(&str, Vec<f64>); 4] = [
        ("v* = 1e-3", Vec::new()),
        ("v* = 1e-4", Vec::new()),
        ("T* = 0.5 s", Vec::new()),
        ("D* = 0.5 d vs 2 d", Vec::new()),
    ];
    for name in &names {
        let Some(variant) = Variant::load(root, name)? else {
            continue;
        };
        let rules = Rules::of(&variant.scene)?;
        for holds in &variant.holds {
            let Some(reported) = rules.reported(holds) else {
                continue;
            };
            let others = [
                critical_angle(holds, SPEEDS[1], rules.following),
                critical_angle(holds, SPEEDS[2], rules.following),
                critical_angle(holds, SPEEDS[0], rules.following_short),
            ];
            for ((_, d), other) in differences.iter_mut().zip(others) {
                d.extend(other.map(|b| reported - b));
            }
            let (large, small) = (DISPLACEMENTS[0], DISPLACEMENTS[2]);
            if let (Some(x), Some(y)) = (
                displacement_angle(holds, large),
                displacement_angle(holds, small),
            ) {
                differences[3].1.push(x - y);
            }
        }
    }
    let mut out = String::from("| rule against the reported one | runs compared | runs with the same angle | mean difference (°) | largest (°) |\n|---|---|---|---|---|\n");
    for (rule, d) in &differences {
        let (mean, largest) = match (mean_sd(d).0, largest_magnitude(d)) {
            (Some(m), Some(l)) => (format!("{m:.2}"), significant(l, 6)),
            _ => ("—".to_string(), "—".to_string()),
        };
        let same = d.iter().filter(|&&x| x == 0.0).count();
        out += &format!("| {rule} | {} | {same} | {mean} | {largest} |\n", d.len());
    }
    Ok(out)
}

/// The folders under `root` whose name starts with `v2-`, sorted: the session-3 campaign.
fn campaign_variants(root: &Path) -> Result<Vec<String>, TableError> {
    let entries = std::fs::read_dir(root).map_err(|e| error_at(root, e))?;
    let mut names = Vec::new();
    for entry in entries {
        let name = entry.map_err(|e| error_at(root, e))?.file_name();
        if let Some(name) = name.to_str().filter(|n| n.starts_with(CAMPAIGN_PREFIX)) {
            names.push(name.to_string());
        }
    }
    names.sort();
    Ok(names)
}

/// Ok if `root` is a folder, else the error naming it.
fn require_folder(root: &Path) -> Result<(), TableError> {
    if root.is_dir() {
        Ok(())
    } else {
        Err(error_at(root, "no such folder"))
    }
}

/// The `key = value` lines of a scene.toml, read as text: a line that starts with a word
/// (letters, digits, `_`) and ` = ` gives that key the rest of the line up to a `#`,
/// trimmed. Sections are ignored and a later line wins, so `[tilt] hold_s` is `hold_s`.
struct SceneText {
    path: PathBuf,
    values: HashMap<String, String>,
}

impl SceneText {
    fn read(path: &Path) -> Result<SceneText, TableError> {
        let text = std::fs::read_to_string(path).map_err(|e| error_at(path, e))?;
        let values = text
            .lines()
            .filter_map(|line| {
                let key_end = line.find(|c: char| !(c.is_alphanumeric() || c == '_'))?;
                let rest = line[key_end..].strip_prefix(" = ")?;
                let value = rest.split('#').next().unwrap_or_default().trim();
                (key_end > 0).then(|| (line[..key_end].to_string(), value.to_string()))
            })
            .collect();
        Ok(SceneText {
            path: path.to_path_buf(),
            values,
        })
    }

    /// The text of `key`, or `default` if the scene has none.
    fn text<'a>(&'a self, key: &str, default: Option<&'a str>) -> Result<&'a str, TableError> {
        self.values
            .get(key)
            .map(String::as_str)
            .or(default)
            .ok_or_else(|| error_at(&self.path, format!("no {key}")))
    }

    /// The number of `key`, or of `default` if the scene has none.
    fn number(&self, key: &str, default: Option<&str>) -> Result<f64, TableError> {
        let text = self.text(key, default)?;
        text.parse()
            .map_err(|_| error_at(&self.path, format!("{key} = {text:?} is not a number")))
    }
}

/// (shape, R2:R1, γ2) as written in repose.csv and holds.csv: one shape of a variant.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
struct ShapeKey {
    shape: String,
    ratio: String,
    gamma2_rad: String,
}

/// One row of repose.csv: the columns the tables read (`max_overlap_fraction` is missing
/// or empty in runs made before it was recorded).
#[derive(serde::Deserialize)]
struct RunRow {
    shape: String,
    ratio: String,
    gamma2_rad: String,
    seed: String,
    sphericity: f64,
    settle_s: f64,
    bed_height_d: f64,
    #[serde(default)]
    max_overlap_fraction: Option<f64>,
    simulated_s: f64,
    wall_s: f64,
}

/// One row of holds.csv.
#[derive(serde::Deserialize)]
struct HoldRow {
    shape: String,
    ratio: String,
    gamma2_rad: String,
    seed: String,
    angle_deg: f64,
    rotating_back: bool,
    mean_downslope_d: f64,
    end_speed_sqrt_gd: f64,
    peak_ke_mgd: f64,
    #[serde(default)]
    max_overlap_fraction: Option<f64>,
}

/// A run: its shape and RNG seed, as written.
type RunKey = (ShapeKey, String);

fn run_key(shape: &str, ratio: &str, gamma2_rad: &str, seed: &str) -> RunKey {
    let key = ShapeKey {
        shape: shape.to_string(),
        ratio: ratio.to_string(),
        gamma2_rad: gamma2_rad.to_string(),
    };
    (key, seed.to_string())
}

impl HoldRow {
    /// Its run and its hold (overlap NaN where not recorded).
    fn into_hold(self) -> (RunKey, Hold) {
        let key = run_key(&self.shape, &self.ratio, &self.gamma2_rad, &self.seed);
        let hold = Hold {
            angle_deg: self.angle_deg,
            rotating_back: self.rotating_back,
            mean_downslope_d: self.mean_downslope_d,
            end_speed: self.end_speed_sqrt_gd,
            peak_ke: self.peak_ke_mgd,
            max_overlap_fraction: self.max_overlap_fraction.unwrap_or(f64::NAN),
        };
        (key, hold)
    }
}

/// Every row of a CSV file with a header, by column name.
fn read_csv<T: DeserializeOwned>(path: &Path) -> Result<Vec<T>, TableError> {
    let mut reader = csv::Reader::from_path(path).map_err(|e| error_at(path, e))?;
    reader
        .deserialize()
        .collect::<Result<_, _>>()
        .map_err(|e| error_at(path, e))
}

/// The runs of one NAME: the scene of its first folder, the repose.csv rows of every
/// folder in order, and each run's holds (runs in order of first appearance in holds.csv).
struct Variant {
    scene: SceneText,
    runs: Vec<RunRow>,
    holds: Vec<Vec<Hold>>,
    /// Index into `holds` of each run.
    run_holds: HashMap<RunKey, usize>,
    /// The first repose.csv, named in errors about the runs.
    runs_file: PathBuf,
}

/// One shape of a variant: its runs in repose.csv order and each run's holds.
struct Shape<'a> {
    key: ShapeKey,
    /// γ2 (rad), read from `key`.
    gamma2: f64,
    runs: Vec<&'a RunRow>,
    holds: Vec<&'a [Hold]>,
}

impl Variant {
    /// The variant `name` under `root`, None if a folder of it has no repose.csv.
    fn load(root: &Path, name: &str) -> Result<Option<Variant>, TableError> {
        let dirs: Vec<PathBuf> = name.split('+').map(|part| root.join(part)).collect();
        if !dirs.iter().all(|d| d.join("repose.csv").exists()) {
            return Ok(None);
        }
        let scene = SceneText::read(&dirs[0].join("scene.toml"))?;
        let mut runs = Vec::new();
        let mut holds: Vec<Vec<Hold>> = Vec::new();
        let mut run_holds = HashMap::new();
        for dir in &dirs {
            runs.extend(read_csv::<RunRow>(&dir.join("repose.csv"))?);
            for row in read_csv::<HoldRow>(&dir.join("holds.csv"))? {
                let (key, hold) = row.into_hold();
                let next = holds.len();
                let k = *run_holds.entry(key).or_insert(next);
                if k == next {
                    holds.push(Vec::new());
                }
                holds[k].push(hold);
            }
        }
        let runs_file = dirs[0].join("repose.csv");
        Ok(Some(Variant {
            scene,
            runs,
            holds,
            run_holds,
            runs_file,
        }))
    }

    /// Its shapes by increasing γ2 (equal γ2: in repose.csv order).
    fn shapes(&self) -> Result<Vec<Shape<'_>>, TableError> {
        let mut shapes: Vec<Shape> = Vec::new();
        for run in &self.runs {
            let (key, seed) = run_key(&run.shape, &run.ratio, &run.gamma2_rad, &run.seed);
            let Some(&k) = self.run_holds.get(&(key.clone(), seed)) else {
                let message = format!(
                    "run {} {} {} seed {} has no holds in holds.csv",
                    run.shape, run.ratio, run.gamma2_rad, run.seed
                );
                return Err(error_at(&self.runs_file, message));
            };
            let i = match shapes.iter().position(|s| s.key == key) {
                Some(i) => i,
                None => {
                    shapes.push(Shape::new(key, &self.runs_file)?);
                    shapes.len() - 1
                }
            };
            shapes[i].runs.push(run);
            shapes[i].holds.push(&self.holds[k]);
        }
        shapes.sort_by(|a, b| a.gamma2.total_cmp(&b.gamma2));
        Ok(shapes)
    }
}

impl Shape<'_> {
    /// A shape without runs yet; `runs_file` is named if its γ2 is not a number.
    fn new(key: ShapeKey, runs_file: &Path) -> Result<Self, TableError> {
        let gamma2 = key.gamma2_rad.parse().map_err(|_| {
            error_at(
                runs_file,
                format!("gamma2_rad {:?} is not a number", key.gamma2_rad),
            )
        })?;
        Ok(Shape {
            key,
            gamma2,
            runs: Vec::new(),
            holds: Vec::new(),
        })
    }
}

/// A variant's rules: t_h, and the holds m that must follow a failing one for its T*
/// and for T* = 0.5 s.
struct Rules {
    hold_s: f64,
    following: usize,
    following_short: usize,
}

impl Rules {
    fn of(scene: &SceneText) -> Result<Rules, TableError> {
        let hold_s = scene.number("hold_s", None)?;
        let sustain_s = scene.number("sustain_s", Some(DEFAULT_SUSTAIN))?;
        Ok(Rules {
            hold_s,
            following: failure::following_holds(sustain_s, hold_s),
            following_short: failure::following_holds(SHORT_SUSTAIN_S, hold_s),
        })
    }

    /// The reported angle: sustained motion at the first v* for the scene's T*.
    fn reported(&self, holds: &[Hold]) -> Option<f64> {
        critical_angle(holds, SPEEDS[0], self.following)
    }
}

/// `rule` applied to every run of `shape`.
fn angles(shape: &Shape, rule: impl Fn(&[Hold]) -> Option<f64>) -> Vec<Option<f64>> {
    shape.holds.iter().map(|h| rule(h)).collect()
}

/// The cells of a [`Table::Rules`] row.
fn rules_row(name: &str, rules: &Rules, shape: &Shape) -> Vec<String> {
    let reported = angles(shape, |h| rules.reported(h));
    let mut cells = vec![
        name.to_string(),
        shape_name(shape),
        format!("{:.3}", shape.runs[0].sphericity),
        shape.runs.len().to_string(),
        mean_sd_cell(&reported),
    ];
    for &v in &SPEEDS[1..] {
        cells.push(mean_sd_cell(&angles(shape, |h| {
            critical_angle(h, v, rules.following)
        })));
    }
    cells.push(mean_sd_cell(&angles(shape, |h| {
        critical_angle(h, SPEEDS[0], rules.following_short)
    })));
    for d in DISPLACEMENTS {
        cells.push(mean_sd_cell(&angles(shape, |h| displacement_angle(h, d))));
    }
    let lower = angles(shape, |h| critical_angle(h, SPEEDS[1], rules.following));
    let equal = lower.iter().zip(&reported).filter(|(a, b)| a == b).count();
    cells.push(format!("{equal}/{}", reported.len()));
    cells.push(list(reported.iter().map(|a| angle_text(*a))));
    cells
}

/// The cells of a [`Table::Stops`] row.
fn stops_row(name: &str, rules: &Rules, shape: &Shape) -> Vec<String> {
    let reported = angles(shape, |h| rules.reported(h));
    let mut cells = vec![
        name.to_string(),
        shape_name(shape),
        shape.runs.len().to_string(),
        mean_sd_cell(&reported),
    ];
    let stops: Vec<Vec<Option<f64>>> = SPEEDS
        .iter()
        .map(|&v| angles(shape, |h| stop_angle(h, v, rules.following)))
        .collect();
    cells.extend(stops.iter().map(|s| mean_sd_cell(s)));
    let pairs = reported
        .iter()
        .zip(&stops[0])
        .filter_map(|(a, b)| a.map(|a| format!("{} → {}", significant(a, 6), angle_text(*b))));
    cells.push(list(pairs));
    cells
}

/// The cells of a [`Table::Cost`] row.
fn cost_row(
    name: &str,
    scene: &SceneText,
    rules: &Rules,
    shape: &Shape,
) -> Result<Vec<String>, TableError> {
    let hold_s = rules.hold_s;
    let (start, step) = (
        scene.number("start_deg", None)?,
        scene.number("step_deg", None)?,
    );
    let ramp_s = scene.number("ramp_s", Some("0"))?;
    let reported = angles(shape, |h| rules.reported(h));
    let runs = &shape.runs;
    // Simulated time without rotate-back: settling, ramp and the tilt-up holds.
    let up_s: Vec<f64> = runs
        .iter()
        .zip(&shape.holds)
        .map(|(r, h)| r.settle_s + ramp_s + failure::tilt_up(h).len() as f64 * hold_s)
        .collect();
    let up_wall = runs
        .iter()
        .zip(&up_s)
        .map(|(r, up)| r.wall_s * up / r.simulated_s);
    Ok(vec![
        name.to_string(),
        scene.text("k1_n_m", None)?.to_string(),
        scene.text("steps_per_collision", None)?.to_string(),
        format!(
            "{}°, {}°, {} s",
            significant(start, 6),
            significant(step, 6),
            significant(hold_s, 6)
        ),
        significant(step / hold_s, 6),
        shape_name(shape),
        runs.len().to_string(),
        mean_sd_cell(&reported),
        list(reported.iter().map(|a| angle_text(*a))),
        format!("{:.3}", mean(runs.iter().map(|r| r.bed_height_d))),
        overlap_cell(runs),
        format!("{:.0}", mean(runs.iter().map(|r| r.wall_s))),
        format!("{:.1}", mean(runs.iter().map(|r| r.simulated_s))),
        format!("{:.1}", mean(up_s.iter().copied())),
        format!("{:.0}", mean(up_wall)),
    ])
}

/// "sphere", or "γ2 = kπ/8" with k = γ2 / (π/8) rounded (ties to even).
fn shape_name(shape: &Shape) -> String {
    if shape.key.shape == "sphere" {
        "sphere".to_string()
    } else {
        let eighths = (shape.gamma2 / std::f64::consts::PI * 8.0).round_ties_even();
        format!("γ2 = {eighths}π/8")
    }
}

/// The largest overlap of the runs to 2 significant digits, "(k of n runs)" if not all
/// recorded it, "—" if none did.
fn overlap_cell(runs: &[&RunRow]) -> String {
    let recorded: Vec<f64> = runs.iter().filter_map(|r| r.max_overlap_fraction).collect();
    if recorded.is_empty() {
        return "—".to_string();
    }
    let largest = recorded.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let tail = if recorded.len() == runs.len() {
        String::new()
    } else {
        format!(" ({} of {} runs)", recorded.len(), runs.len())
    };
    significant(largest, 2) + &tail
}

/// "mean ± sample sd" of the angles that exist, to 0.1° (one angle: itself, none: "—"),
/// then " (k none)" if k runs gave none.
fn mean_sd_cell(angles: &[Option<f64>]) -> String {
    let values: Vec<f64> = angles.iter().flatten().copied().collect();
    let body = match mean_sd(&values) {
        (Some(m), Some(sd)) => format!("{m:.1} ± {sd:.1}"),
        (Some(m), None) => format!("{m:.1}"),
        (None, _) => "—".to_string(),
    };
    match angles.len() - values.len() {
        0 => body,
        none => format!("{body} ({none} none)"),
    }
}

/// The mean of a shape's per-run values (a shape has at least one run).
fn mean(values: impl Iterator<Item = f64>) -> f64 {
    let values: Vec<f64> = values.collect();
    mean_sd(&values).0.expect("a shape has at least one run")
}

/// The value of largest magnitude, the first of equal ones (None for none).
fn largest_magnitude(values: &[f64]) -> Option<f64> {
    values
        .iter()
        .copied()
        .reduce(|best, x| if x.abs() > best.abs() { x } else { best })
}

/// An angle as in the per-run lists, "—" for none.
fn angle_text(angle: Option<f64>) -> String {
    angle.map_or("—".to_string(), |a| significant(a, 6))
}

/// The items joined by ", ".
fn list(items: impl Iterator<Item = String>) -> String {
    items.collect::<Vec<_>>().join(", ")
}
