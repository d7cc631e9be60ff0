//! `surfdem repose SCENE.toml --out DIR [--repeats N] [--threads T]`: angle of repose
//! by tilting gravity (seed §5.5, Fig. 5.4). Spec: `spec/repose.md`.
//!
//! Writes `DIR/repose.csv` (one row per run), `DIR/holds.csv` (every hold of every run)
//! and `DIR/summary.json` (mean and sd per shape), each through a temporary file renamed
//! into place. Run k of a shape uses RNG seed `seed + k`; with several threads the runs
//! are distributed dynamically but each is deterministic in its seed, and rows are written
//! in (shape, seed) order, so the files do not depend on the thread count (apart from the
//! wall times).

use super::CliError;
use crate::repose::{repeats, report};
use serde_json::Value;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// Scene file (TOML; see scenes/repose-*.toml and spec/repose.md).
    pub scene: PathBuf,
    /// Output directory (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// Independent runs per shape (seeds seed, seed+1, ...); overrides the scene's `repeats`.
    #[arg(long)]
    pub repeats: Option<usize>,
    /// Worker threads (runs in parallel); 1 to 64.
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
    /// Replace one key of the scene, KEY=VALUE: KEY dotted as the file nests it
    /// (`tilt.step_deg`, `material.k1_n_m`, `seed`), VALUE in TOML (`0.5`, `[1.96]`,
    /// `false`); repeatable. The scene as run is written to DIR/scene.toml, and the
    /// summary names that file.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// The scene text with each `--set KEY=VALUE` in place of the key's value; every KEY must
/// be one the scene has (a repose scene states every key but a few defaults).
fn with_values(scene: &Path, text: &str, set: &[String]) -> Result<String, CliError> {
    let name = scene.display();
    let mut table: toml::Table = text.parse().map_err(|e| CliError(format!("{name}: {e}")))?;
    for kv in set {
        let bad = |why: &str| CliError(format!("--set {kv}: {why}"));
        let (key, value) = kv
            .split_once('=')
            .ok_or_else(|| bad("expected KEY=VALUE"))?;
        let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {value}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .ok_or_else(|| {
                bad("VALUE is not a TOML value (a number, true/false, \"text\", [list])")
            })?;
        let mut parts: Vec<&str> = key.trim().split('.').collect();
        let last = parts.pop().unwrap_or_default();
        let mut t = &mut table;
        for part in parts {
            t = t
                .get_mut(part)
                .and_then(toml::Value::as_table_mut)
                .ok_or_else(|| bad(&format!("{name} has no table `{part}`")))?;
        }
        let slot = t
            .get_mut(last)
            .ok_or_else(|| bad(&format!("{name} has no key `{}`", key.trim())))?;
        *slot = value;
    }
    toml::to_string(&table).map_err(|e| CliError(format!("{name}: {e}")))
}

pub fn run(args: &Args) -> Result<Value, CliError> {
    let name = args.scene.display();
    let text = std::fs::read_to_string(&args.scene)
        .map_err(|e| CliError(format!("{name}: cannot read: {e}")))?;
    let (text, label) = match args.set.is_empty() {
        true => (text, name.to_string()),
        false => (
            with_values(&args.scene, &text, &args.set)?,
            format!("{name} with --set {}", args.set.join(" --set ")),
        ),
    };
    let scene = crate::scene::repose::parse(&label, &text).map_err(CliError)?;
    let repeats = args.repeats.unwrap_or(scene.repeats);
    if !(1..=10_000).contains(&repeats) {
        return Err(CliError::flag_out_of_range(
            "repeats",
            repeats,
            "[1, 10000]",
        ));
    }
    if !(1..=64).contains(&args.threads) {
        return Err(CliError::flag_out_of_range(
            "threads",
            args.threads,
            "[1, 64]",
        ));
    }
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError(format!("{}: cannot create: {e}", args.out.display())))?;
    // With --set, the scene as run goes beside its results (the record a rerun starts
    // from) and the summary names it.
    let record = match args.set.is_empty() {
        true => args.scene.clone(),
        false => args.out.join("scene.toml"),
    };
    if !args.set.is_empty() {
        if record.canonicalize().ok() == args.scene.canonicalize().ok() {
            return Err(CliError(format!(
                "{name}: --set would overwrite the scene itself with the scene as run: give another --out"
            )));
        }
        crate::io::write_atomic(&record, &text)
            .map_err(|e| CliError(format!("{}: cannot write: {e}", record.display())))?;
    }
    let jobs = repeats::jobs(&scene.setups, repeats);
    // A bar of runs on a terminal; the per-run line otherwise (a log).
    let bar = crate::progress::bar(jobs.len() as u64, false, "{bar:40} {pos}/{len} runs  {msg}");
    let results = repeats::run_all(
        &jobs,
        args.threads,
        crate::scene::repose::world,
        |job, r| {
            let line = report::run_line(job, r);
            if bar.is_hidden() {
                eprintln!("surfdem repose: {line}");
            } else {
                bar.inc(1);
                bar.set_message(line);
            }
        },
    )
    .map_err(|e| CliError(e.to_string()))?;
    bar.finish_and_clear();
    report::write(&args.out, &record, &scene.setups, &jobs, &results, repeats).map_err(CliError)
}

#[cfg(test)]
mod tests {
    use super::with_values;
    use crate::scene::repose::{load, parse};
    use std::path::Path;

    fn root(p: &str) -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
    }

    /// `--set` of the cheap composite campaign's keys on the bundled scene gives the setups
    /// of the scene that `campaign/make_scene.sh` (sed, now replaced) wrote for it.
    #[test]
    fn set_rebuilds_a_committed_campaign_scene_from_its_base() {
        let base = root("scenes/repose-composite.toml");
        let text = std::fs::read_to_string(&base).unwrap();
        let set: Vec<String> = [
            "tilt.start_deg=20.0",
            "shape.gamma2_rad=[1.9634954084936207]",
            "material.k1_n_m=1e4",
            "steps_per_collision=15",
        ]
        .map(String::from)
        .to_vec();
        let edited = with_values(&base, &text, &set).unwrap();
        let ours = parse("edited", &edited).unwrap();
        let theirs = load(&root("campaign/out/v2-comp5-cheap/scene.toml")).unwrap();
        assert_eq!(ours.setups, theirs.setups);
        assert_eq!(ours.repeats, theirs.repeats);
    }

    /// A key the scene lacks, a path through a non-table and a value that is not TOML are
    /// refused, naming the flag and the scene.
    #[test]
    fn set_refuses_keys_the_scene_lacks_and_values_that_are_not_toml() {
        let base = root("scenes/repose-spheres.toml");
        let text = std::fs::read_to_string(&base).unwrap();
        for (kv, why) in [
            ("tilt.step=0.5", "has no key `tilt.step`"),
            ("seed.x=1", "has no table `seed`"),
            ("tilt.step_deg=half", "is not a TOML value"),
            ("tilt.step_deg", "expected KEY=VALUE"),
        ] {
            let e = with_values(&base, &text, &[kv.to_string()]).unwrap_err().0;
            assert!(
                e.contains(&format!("--set {kv}")) && e.contains(why),
                "{kv}: {e}"
            );
        }
    }
}
