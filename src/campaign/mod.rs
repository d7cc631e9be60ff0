//! `surfdem campaign`: a sweep of scenes run N at a time, resumable (spec/campaign.md).
//!
//! `DIR/runs/NAME/` holds each run (its `scene.toml` and the outputs of `surfdem run`);
//! `DIR/manifest.csv` one row per run with its status, rewritten atomically at every
//! change; `DIR/results.csv` one row per run and wave period, pooled from the finished
//! runs' `summary.json`. Running the same command again skips finished runs and resumes
//! interrupted ones from their checkpoint, so a kill loses at most the work since the
//! last checkpoint and the per-run results are those of an uninterrupted campaign.

pub mod expand;
pub mod lock;
pub mod plan;
pub mod queue;
pub mod reuse;
pub mod summarise;

use crate::run::{self, RunOptions};
use crate::scene::{self, Scene};
use expand::{Campaign, CampaignError, RunSpec};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, SystemTime};

/// Where a run stands.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    Pending,
    /// Not started: it could not end by `--deadline` (pending again in the next campaign).
    Deferred,
    Running,
    Done,
    Failed(String),
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Status::Pending => write!(f, "pending"),
            Status::Deferred => write!(f, "deferred"),
            Status::Running => write!(f, "running"),
            Status::Done => write!(f, "done"),
            Status::Failed(m) => write!(f, "failed: {m}"),
        }
    }
}

/// One manifest row.
#[derive(Debug, Clone)]
pub struct Row {
    pub spec: RunSpec,
    pub status: Status,
    pub wall_s: Option<f64>,
    pub particle_steps_per_s: Option<f64>,
    pub final_state_hash: Option<String>,
    /// Mobile grains × steps of the run (its cost).
    pub particle_steps: f64,
    /// Copied from a `reuse` folder by this campaign process, not run.
    pub reused: bool,
}

fn io_error(path: &Path, e: impl std::fmt::Display) -> CampaignError {
    CampaignError {
        file: path.display().to_string(),
        message: e.to_string(),
    }
}

fn write_atomic(path: &Path, text: &[u8]) -> Result<(), CampaignError> {
    crate::io::write_atomic(path, text).map_err(|e| io_error(path, e))
}

fn csv_text(header: Vec<String>, rows: impl Iterator<Item = Vec<String>>) -> Vec<u8> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(&header).expect("writing to memory");
    for r in rows {
        w.write_record(&r).expect("writing to memory");
    }
    w.into_inner().expect("writing to memory")
}

/// Writes `DIR/manifest.csv`.
pub fn write_manifest(out: &Path, axes: &[String], rows: &[Row]) -> Result<(), CampaignError> {
    let opt = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v}"));
    let header = ["name"]
        .iter()
        .map(|s| s.to_string())
        .chain(axes.iter().cloned())
        .chain(
            [
                "seed",
                "status",
                "wall_s",
                "particle_steps_per_s",
                "final_state_hash",
            ]
            .map(String::from),
        )
        .collect();
    let text = csv_text(
        header,
        rows.iter().map(|r| {
            std::iter::once(r.spec.name.clone())
                .chain(r.spec.values.iter().cloned())
                .chain([
                    r.spec.seed.to_string(),
                    r.status.to_string(),
                    opt(r.wall_s),
                    opt(r.particle_steps_per_s),
                    r.final_state_hash.clone().unwrap_or_default(),
                ])
                .collect()
        }),
    );
    write_atomic(&out.join("manifest.csv"), &text)
}

/// The per-period statistics that results.csv carries (`PeriodStats`).
const PERIOD_COLUMNS: [&str; 22] = [
    "period",
    "transient",
    "net_flux_kg_m_s",
    "onshore_transport_kg_m",
    "offshore_transport_kg_m",
    "total_transport_kg_m",
    "transverse_transport_kg_m",
    "transverse_fraction",
    "transverse_net_fraction",
    "peak_flux_kg_m_s",
    "peak_onshore_flux_kg_m_s",
    "peak_offshore_flux_kg_m_s",
    "mean_u_cubed_m3_s3",
    "a_spike_m_s2",
    "impulse_m_s",
    "onset_onshore_u_m_s",
    "onset_offshore_u_m_s",
    "counted_half_periods",
    "half_period_transport_kg_m",
    "sorting_index",
    "sorting_index_end",
    "sheet_median_diameter_m",
];

/// Writes `DIR/results.csv` from the finished runs: each one's periods recomputed from its
/// flux.csv (`period_stats_of_folder`), so that runs made before a statistic was added
/// carry it too.
pub fn write_results(out: &Path, axes: &[String], rows: &[Row]) -> Result<(), CampaignError> {
    let mut lines = Vec::new();
    for r in rows.iter().filter(|r| r.status == Status::Done) {
        let dir = out.join("runs").join(&r.spec.name);
        let path = dir.join("summary.json");
        let text = std::fs::read_to_string(&path).map_err(|e| io_error(&path, e))?;
        let s: serde_json::Value = serde_json::from_str(&text).map_err(|e| io_error(&path, e))?;
        let periods = run::summary::period_stats_of_folder(&dir, &s)
            .map_err(|e| io_error(&dir, e).message_only())?;
        let periods = serde_json::to_value(periods).expect("period statistics serialise");
        for p in periods.as_array().into_iter().flatten() {
            let cell = |k: &str| match &p[k] {
                serde_json::Value::Null => String::new(),
                v => v.to_string(),
            };
            lines.push(
                std::iter::once(r.spec.name.clone())
                    .chain(r.spec.values.iter().cloned())
                    .chain(std::iter::once(r.spec.seed.to_string()))
                    .chain(PERIOD_COLUMNS.iter().map(|k| cell(k)))
                    .collect(),
            );
        }
    }
    let header = std::iter::once("name".to_string())
        .chain(axes.iter().cloned())
        .chain(std::iter::once("seed".to_string()))
        .chain(PERIOD_COLUMNS.iter().map(|s| s.to_string()))
        .collect();
    write_atomic(
        &out.join("results.csv"),
        &csv_text(header, lines.into_iter()),
    )
}

/// Writes each run's scene file when `write` (refusing a folder that holds another
/// campaign's run of the same name) and validates it with the scene loader; returns the
/// manifest rows with the status found on disk.
fn prepare(out: &Path, campaign: &Campaign, write: bool) -> Result<Vec<Row>, CampaignError> {
    let mut rows = Vec::new();
    for spec in &campaign.runs {
        let dir = out.join("runs").join(&spec.name);
        if write {
            std::fs::create_dir_all(&dir).map_err(|e| io_error(&dir, e))?;
        }
        let path = dir.join("scene.toml");
        let text = spec.scene_in(&dir)?;
        match std::fs::read_to_string(&path) {
            Ok(old) if !expand::same_scene(&old, &text, &dir) => {
                return Err(io_error(
                    &path,
                    "holds another scene than this campaign expands to: choose another --out",
                ))
            }
            Ok(_) => {}
            Err(_) if write => write_atomic(&path, text.as_bytes())?,
            Err(_) => {}
        }
        // The absolute spelling: a planned folder may not exist yet for `..` to pass.
        let scene = load(&path, spec.scene.clone())?;
        let (mobile, _) = crate::sim::Model::new(&scene)
            .map_err(|e| io_error(&path, e))?
            .grain_counts();
        let steps = (scene.duration / scene.dt).round();
        let mut row = Row {
            spec: spec.clone(),
            status: Status::Pending,
            wall_s: None,
            particle_steps_per_s: None,
            final_state_hash: None,
            particle_steps: mobile as f64 * steps,
            reused: false,
        };
        if let Ok(text) = std::fs::read_to_string(dir.join("summary.json")) {
            let s: serde_json::Value =
                serde_json::from_str(&text).map_err(|e| io_error(&dir, e))?;
            finished(&mut row, &s);
        }
        rows.push(row);
    }
    Ok(rows)
}

/// The run scene `text`, whose file is (or would be) `path`.
fn load(path: &Path, text: String) -> Result<Scene, CampaignError> {
    let loaded = scene::load::parse(path, text).map_err(|e| io_error(path, e).message_only())?;
    Scene::new(loaded).map_err(|e| io_error(path, e).message_only())
}

impl CampaignError {
    /// Scene errors already name their file, line and column.
    fn message_only(self) -> CampaignError {
        CampaignError {
            file: String::new(),
            ..self
        }
    }
}

/// Records a run's summary.json in its row: done, or failed (a guard stopped it,
/// spec/run.md) with the summary's reason.
fn finished(row: &mut Row, summary: &serde_json::Value) {
    if summary["status"] == "failed" {
        let reason = summary["reason"].as_str().unwrap_or("no reason given");
        row.status = Status::Failed(reason.to_string());
        return;
    }
    row.status = Status::Done;
    row.wall_s = summary["wall_time_s"].as_f64();
    row.particle_steps_per_s = summary["particle_steps_per_s"].as_f64();
    row.final_state_hash = summary["final_state_hash"].as_str().map(String::from);
}

/// Writes the expanded (and validated) campaign into `out` (run folders,
/// `campaign.json`, `manifest.csv`); returns it with the rows as found on disk.
fn setup(campaign: Campaign, out: &Path) -> Result<(Campaign, Vec<Row>), CampaignError> {
    let rows = prepare(out, &campaign, true)?;
    let json = serde_json::to_vec_pretty(&campaign).expect("a campaign serialises");
    write_atomic(&out.join(CAMPAIGN_FILE), &json)?;
    write_manifest(out, &campaign.axes, &rows)?;
    Ok((campaign, rows))
}

/// The expansion saved in a campaign folder, for `--collect`.
const CAMPAIGN_FILE: &str = "campaign.json";

/// The expansion a campaign folder holds (`DIR/campaign.json`).
pub fn saved(out: &Path) -> Result<Campaign, CampaignError> {
    let path = out.join(CAMPAIGN_FILE);
    let text = std::fs::read_to_string(&path).map_err(|e| io_error(&path, e))?;
    serde_json::from_str(&text).map_err(|e| io_error(&path, e))
}

/// `surfdem campaign --collect DIR`: manifest.csv and results.csv rebuilt from the run
/// folders (a run is done when its summary.json exists; others are pending), e.g. after
/// the runs were made by a Slurm job array.
pub fn collect(out: &Path) -> Result<serde_json::Value, CampaignError> {
    let campaign = saved(out)?;
    let mut rows = Vec::new();
    for spec in campaign.runs {
        let mut row = Row {
            spec,
            status: Status::Pending,
            wall_s: None,
            particle_steps_per_s: None,
            final_state_hash: None,
            particle_steps: 0.0,
            reused: false,
        };
        let summary = out.join("runs").join(&row.spec.name).join("summary.json");
        if let Ok(text) = std::fs::read_to_string(&summary) {
            let s = serde_json::from_str(&text).map_err(|e| io_error(&summary, e))?;
            finished(&mut row, &s);
        }
        rows.push(row);
    }
    write_manifest(out, &campaign.axes, &rows)?;
    write_results(out, &campaign.axes, &rows)?;
    let done = rows.iter().filter(|r| r.status == Status::Done).count();
    Ok(serde_json::json!({ "out": out.display().to_string(), "runs": rows.len(), "done": done }))
}

/// `surfdem campaign CAMPAIGN.toml --out DIR --emit slurm`: expands and validates the
/// campaign, then writes `DIR/campaign.slurm`, a job array with one task per run, each
/// running `surfdem run` (or `--resume` from its checkpoint; nothing if it is done).
pub fn emit_slurm(path: &Path, out: &Path) -> Result<serde_json::Value, CampaignError> {
    let (campaign, _) = setup(expand::expand(path)?, out)?;
    let exe = std::env::current_exe().map_err(|e| io_error(out, e))?;
    let runs = std::fs::canonicalize(out.join("runs")).map_err(|e| io_error(out, e))?;
    let names: Vec<String> = campaign
        .runs
        .iter()
        .map(|r| format!("  '{}'", r.name.replace('\'', "'\\''")))
        .collect();
    let script = format!(
        "#!/bin/bash\n\
         # surfdem campaign {campaign_file}: one array task per run (spec/campaign.md).\n\
         # Submit with: sbatch {script}; then: surfdem campaign --collect {out}\n\
         #SBATCH --job-name=surfdem-campaign\n\
         #SBATCH --array=0-{last}\n\
         #SBATCH --cpus-per-task=1\n\
         #SBATCH --output={runs}/slurm-%A_%a.out\n\
         set -eu\n\
         runs=(\n{names}\n)\n\
         run='{runs}'/\"${{runs[$SLURM_ARRAY_TASK_ID]}}\"\n\
         surfdem='{exe}'\n\
         if [ -f \"$run/summary.json\" ]; then exit 0; fi\n\
         if [ -f \"$run/checkpoint.bin\" ]; then exec \"$surfdem\" run --resume \"$run\" --quiet; fi\n\
         exec \"$surfdem\" run \"$run/scene.toml\" --out \"$run\" --quiet\n",
        campaign_file = path.display(),
        script = out.join("campaign.slurm").display(),
        out = out.display(),
        last = campaign.runs.len().saturating_sub(1),
        runs = runs.display(),
        names = names.join("\n"),
        exe = exe.display(),
    );
    write_atomic(&out.join("campaign.slurm"), script.as_bytes())?;
    Ok(serde_json::json!({
        "script": out.join("campaign.slurm").display().to_string(),
        "array_tasks": campaign.runs.len(),
    }))
}

/// Runs one scene of the campaign: resumes from its checkpoint if it has one.
fn run_one(dir: &Path) -> Result<serde_json::Value, String> {
    let options = RunOptions {
        quiet: true,
        ..RunOptions::default()
    };
    let result = if dir.join(run::checkpoint::FILE).exists() {
        run::resume(dir, options)
    } else {
        let path = dir.join("scene.toml");
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let scene = load(&path, text).map_err(|e| e.to_string())?;
        run::run(&scene, dir, options)
    };
    result.map_err(|e| e.to_string())
}

/// The speed `flag` assumes for the runs of folder `out`: `given` (--rate), else the
/// slowest of its finished runs.
fn folder_rate(
    given: Option<f64>,
    out: &Path,
    rows: &[Row],
    flag: &str,
) -> Result<f64, CampaignError> {
    let slowest = rows
        .iter()
        .filter_map(|r| r.particle_steps_per_s)
        .reduce(f64::min);
    given.or(slowest).ok_or_else(|| {
        io_error(
            out,
            format!(
                "{flag} needs a speed, and no run of this folder has finished: \
                 give --rate PARTICLE_STEPS_PER_S (e.g. from `surfdem check` on a run's scene)"
            ),
        )
    })
}

/// `--deadline`: a run starts only if, at the speed of the slowest run this campaign (or
/// queue) has finished, or before one has at the particle-steps per second `rate`
/// (default: the slowest finished run of the folder), it ends by `at`; the others are
/// deferred.
#[derive(Debug, Clone, Copy)]
pub struct Deadline {
    pub at: SystemTime,
    pub rate: Option<f64>,
}

impl Deadline {
    /// The rate the estimate starts from: the given one, else the slowest run finished here.
    fn rate(&self, out: &Path, rows: &[Row]) -> Result<f64, CampaignError> {
        folder_rate(self.rate, out, rows, "--deadline")
    }

    /// Whether a run of `particle_steps`, started now at `rate`, ends by the deadline.
    fn fits(&self, particle_steps: f64, rate: f64) -> bool {
        SystemTime::now() + Duration::from_secs_f64(particle_steps / rate) <= self.at
    }
}

/// One campaign opened for running: its folder locked, its expansion written and its
/// rows as found on disk.
struct Open {
    path: PathBuf,
    out: PathBuf,
    axes: Vec<String>,
    /// Folders whose finished runs of the same scene are copied in (reuse.rs).
    reuse: Vec<PathBuf>,
    state: Mutex<Vec<Row>>,
    /// `--deadline` and the rate its estimate uses for this folder.
    deadline: Option<(Deadline, f64)>,
    _lock: lock::FolderLock,
}

impl Open {
    /// Writes the expansion into `out`, whose lock is held (`setup`), and with a deadline
    /// sets the rate.
    fn new(
        (path, out): &(PathBuf, PathBuf),
        campaign: Campaign,
        lock: lock::FolderLock,
        deadline: Option<Deadline>,
    ) -> Result<Open, CampaignError> {
        let (campaign, rows) = setup(campaign, out)?;
        let deadline = match deadline {
            Some(d) => Some((d, d.rate(out, &rows)?)),
            None => None,
        };
        Ok(Open {
            path: path.clone(),
            out: out.clone(),
            axes: campaign.axes,
            reuse: campaign.reuse,
            state: Mutex::new(rows),
            deadline,
            _lock: lock,
        })
    }

    fn rows(&self) -> std::sync::MutexGuard<'_, Vec<Row>> {
        self.state
            .lock()
            .expect("no job panics while holding the manifest")
    }

    /// The pending runs: row, folder and particle-steps.
    fn pending(&self) -> Vec<(usize, PathBuf, f64)> {
        let rows = self.rows();
        (0..rows.len())
            .filter(|&k| rows[k].status == Status::Pending)
            .map(|k| {
                let dir = self.out.join("runs").join(&rows[k].spec.name);
                (k, dir, rows[k].particle_steps)
            })
            .collect()
    }

    /// Runs row `k` from `dir` (resuming it), or defers it if it cannot end by the
    /// deadline; the manifest follows every change, results.csv every finished run.
    /// Errors writing them go to `shared` and the run goes on.
    fn run_row(&self, k: usize, dir: &Path, cost: f64, shared: &Shared) {
        let error = |e| shared.errors.lock().expect("error list").push(e);
        let record = |f: &dyn Fn(&mut Row)| {
            let mut rows = self.rows();
            f(&mut rows[k]);
            if let Err(e) = write_manifest(&self.out, &self.axes, &rows) {
                error(e);
            }
        };
        match reuse::find(&self.reuse, &dir.join("scene.toml")) {
            Ok(Some(src)) => match reuse::copy(&src, dir).and_then(|_| summary_of(dir)) {
                Ok(summary) => {
                    return record(&|r| {
                        finished(r, &summary);
                        r.reused = true;
                    })
                }
                Err(e) => return error(e),
            },
            Ok(None) => {}
            Err(e) => return error(e),
        }
        if let Some((d, rate)) = self.deadline {
            let rate = shared.measured.lock().expect("speed").unwrap_or(rate);
            if !d.fits(cost, rate) {
                return record(&|r| r.status = Status::Deferred);
            }
        }
        record(&|r| r.status = Status::Running);
        let result = std::panic::catch_unwind(|| run_one(dir))
            .unwrap_or_else(|_| Err("the run panicked".into()));
        match result {
            Ok(summary) => {
                record(&|r| finished(r, &summary));
                if let Some(r) = self.rows()[k].particle_steps_per_s.filter(|r| *r > 0.0) {
                    let mut slowest = shared.measured.lock().expect("speed");
                    *slowest = Some(slowest.map_or(r, |s| s.min(r)));
                }
                // results.csv is pooled again whenever a run finishes.
                if let Err(e) = write_results(&self.out, &self.axes, &self.rows()) {
                    error(e);
                }
            }
            Err(m) => record(&|r| r.status = Status::Failed(m.clone())),
        }
    }

    /// Pools results.csv a last time and gives the reply: runs done, failed, deferred.
    fn reply(self) -> Result<serde_json::Value, CampaignError> {
        let rows = self.state.into_inner().expect("manifest lock");
        write_results(&self.out, &self.axes, &rows)?;
        let count = |f: &dyn Fn(&Status) -> bool| rows.iter().filter(|r| f(&r.status)).count();
        Ok(serde_json::json!({
            "campaign": self.path.display().to_string(),
            "out": self.out.display().to_string(),
            "runs": rows.len(),
            "done": count(&|s| *s == Status::Done),
            "failed": count(&|s| matches!(s, Status::Failed(_))),
            "deferred": count(&|s| *s == Status::Deferred),
            "reused": rows.iter().filter(|r| r.reused).count(),
        }))
    }
}

/// A run folder's summary.json.
fn summary_of(dir: &Path) -> Result<serde_json::Value, CampaignError> {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).map_err(|e| io_error(&path, e))?;
    serde_json::from_str(&text).map_err(|e| io_error(&path, e))
}

/// Opens the campaigns `(file, out)`: every file is expanded (validated) and every folder
/// locked before any folder is written.
fn open_all(
    campaigns: &[(PathBuf, PathBuf)],
    deadline: Option<Deadline>,
) -> Result<Vec<Open>, CampaignError> {
    let expanded = campaigns
        .iter()
        .map(|(file, _)| expand::expand(file))
        .collect::<Result<Vec<_>, _>>()?;
    let locks = campaigns
        .iter()
        .map(|(_, out)| lock::FolderLock::acquire(out))
        .collect::<Result<Vec<_>, _>>()?;
    let open = campaigns
        .iter()
        .zip(expanded.into_iter().zip(locks))
        .map(|(files, (c, lock))| Open::new(files, c, lock, deadline))
        .collect::<Result<Vec<_>, _>>()?;
    for c in &open {
        reuse::check(&c.path, &c.reuse, &[])?;
    }
    Ok(open)
}

/// What the runs of one `run_all` share: the errors met, and the speed of the slowest run
/// finished there (particle-steps/s), the deadline's rate once there is one.
#[derive(Default)]
struct Shared {
    errors: Mutex<Vec<CampaignError>>,
    measured: Mutex<Option<f64>>,
}

/// Runs the pending runs of every campaign, campaign by campaign and in each in campaign
/// order, `jobs` at a time from one pool, so that no more than `jobs` run at once.
fn run_all(campaigns: &[Open], jobs: usize, quiet: bool) -> Result<(), CampaignError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| io_error(&campaigns[0].out, e))?;
    let shared = Shared::default();
    let total = campaigns.iter().map(|c| c.rows().len()).sum::<usize>();
    let bar = crate::progress::bar(total as u64, quiet, "{bar:40} {pos}/{len} runs  ETA {msg}");
    pool.scope_fifo(|s| {
        for c in campaigns {
            for (k, dir, cost) in c.pending() {
                let (shared, bar) = (&shared, &bar);
                s.spawn_fifo(move |_| {
                    c.run_row(k, &dir, cost, shared);
                    // A line a run that ended (made, copied or failed), none a deferred one.
                    let ended = matches!(c.rows()[k].status, Status::Done | Status::Failed(_));
                    if !quiet && ended {
                        progress(campaigns, jobs, bar, (c, k));
                    }
                });
            }
        }
    });
    bar.finish_and_clear();
    match shared
        .errors
        .into_inner()
        .expect("error list")
        .into_iter()
        .next()
    {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// `surfdem campaign CAMPAIGN.toml --out DIR --jobs N`: expands, validates every run,
/// then runs the unfinished ones `jobs` at a time, in campaign order; with a `deadline`,
/// only those that can end by it.
pub fn run_campaign(
    path: &Path,
    out: &Path,
    jobs: usize,
    quiet: bool,
    deadline: Option<Deadline>,
) -> Result<serde_json::Value, CampaignError> {
    let mut open = open_all(&[(path.to_path_buf(), out.to_path_buf())], deadline)?;
    run_all(&open, jobs, quiet)?;
    open.remove(0).reply()
}

/// Runs done / total over `campaigns`, and the ETA of the rest from the particle-steps
/// per second the finished runs measured, `jobs` at a time: on the bar, or as one stderr
/// line where there is none (a log), which also names the run that `ended` (campaign,
/// row) and its status.
fn progress(campaigns: &[Open], jobs: usize, bar: &indicatif::ProgressBar, ended: (&Open, usize)) {
    let (mut done, mut total, mut left, mut rates) = (0, 0, 0.0, Vec::new());
    for c in campaigns {
        let rows = c.rows();
        total += rows.len();
        for r in rows.iter() {
            match r.status {
                Status::Done => {
                    done += 1;
                    rates.extend(r.particle_steps_per_s);
                }
                Status::Pending | Status::Running => left += r.particle_steps,
                _ => {}
            }
        }
    }
    let rate = rates.iter().sum::<f64>() / rates.len().max(1) as f64 * jobs.max(1) as f64;
    let eta = if rate > 0.0 {
        format!("{:.0} s", (left / rate).max(0.0))
    } else {
        "unknown".into()
    };
    if bar.is_hidden() {
        let (c, k) = ended;
        let row = &c.rows()[k];
        eprintln!(
            "surfdem campaign: {done}/{total} done, ETA {eta}; ended: {} ({})",
            c.out.join("runs").join(&row.spec.name).display(),
            row.status
        );
    } else {
        bar.set_position(done as u64);
        bar.set_message(eta);
    }
}
