//! `surfdem bench`: particle-steps per second of a benchmark bed under the dry protocol
//! (`bed::benchmark`) or of a scene's model, and its heap footprint per grain.
//! Spec: spec/cli.md ("surfdem bench").

use super::scene_commands::load;
use super::CliError;
use crate::bed::benchmark;
use crate::engine::Engine;
use crate::memory::HeapBytes;
use crate::run::settle;
use crate::sim::Model;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The engines `--engine` accepts, by name.
pub const ENGINES: [(&str, Engine); 2] = [("reference", Engine::Reference), ("fast", Engine::Fast)];

#[derive(clap::Args)]
pub struct Args {
    /// Scene file (TOML): time its model's step, after its settle phase if it has one.
    pub scene: Option<PathBuf>,
    /// Benchmark bed file (`id,x,y,z,diameter` rows and a `# box (m): x 0 LX, y 0 LY`
    /// line): time the dry protocol of ../shared/benchmarks/README.md on it.
    #[arg(long)]
    pub bed: Option<PathBuf>,
    /// Timed steps (at least 1).
    #[arg(long, default_value_t = 2000)]
    pub steps: u64,
    /// Untimed steps before the timing (neighbour lists built, contacts formed).
    #[arg(long, default_value_t = 200)]
    pub warmup: u64,
    /// Engine to time: "fast" or "reference" (default: the scene's `run.engine`, or
    /// "fast" for a bed).
    #[arg(long)]
    pub engine: Option<String>,
    /// Worker threads of the step, 1 to 64 (default: the scene's `run.threads`, or 1
    /// for a bed); every count gives the same bits (spec/fast-path.md, "Threads").
    #[arg(long)]
    pub threads: Option<usize>,
}

/// What is being timed: a model (its forcing inside it).
struct Subject {
    kind: &'static str,
    source: PathBuf,
    model: Model,
    dt: f64,
    settle: Option<Value>,
}

fn bed_subject(path: &Path) -> Result<Subject, CliError> {
    let bed = benchmark::read(path).map_err(|e| CliError(e.to_string()))?;
    let world = bed
        .world()
        .map_err(|e| CliError(format!("{}: cannot build the bed: {e}", path.display())))?;
    Ok(Subject {
        kind: "bed",
        source: path.to_path_buf(),
        model: Model::Grains(world),
        dt: benchmark::DT,
        settle: None,
    })
}

/// The scene's model as `surfdem run` builds it: a generated bed is settled first
/// (untimed; its report and wall time are printed under "settle").
fn scene_subject(path: &Path) -> Result<Subject, CliError> {
    let scene = load(path)?;
    let err = |e: &dyn std::fmt::Display| CliError(e.to_string());
    let (scene, settle) = match &scene.settle {
        Some(spec) => {
            let start = Instant::now();
            let (bed, report) = settle::settle(&scene, spec, true).map_err(|e| err(&e))?;
            let wall = start.elapsed().as_secs_f64();
            let mut v = json!(report);
            v["wall_s"] = json!(wall);
            (settle::with_bed(&scene, &bed), Some(v))
        }
        None => (scene, None),
    };
    let model = Model::new(&scene).map_err(|e| err(&e))?;
    Ok(Subject {
        kind: "scene",
        source: path.to_path_buf(),
        model,
        dt: scene.dt,
        settle,
    })
}

pub fn run(args: &Args) -> Result<Value, CliError> {
    let engine = match &args.engine {
        None => None,
        Some(name) => Some(
            ENGINES
                .iter()
                .find(|(n, _)| n == name)
                .map(|&(_, e)| e)
                .ok_or_else(|| {
                    let names: Vec<_> = ENGINES.iter().map(|(n, _)| *n).collect();
                    CliError(format!(
                        "--engine {name:?} is not available: allowed {}",
                        names.join(", ")
                    ))
                })?,
        ),
    };
    if args.steps == 0 {
        return Err(CliError::flag_out_of_range("steps", 0, "an integer >= 1"));
    }
    super::scene_commands::check_threads(args.threads)?;
    let mut subject = match (&args.scene, &args.bed) {
        (None, Some(bed)) => bed_subject(bed)?,
        (Some(scene), None) => scene_subject(scene)?,
        _ => {
            return Err(CliError(
                "give either SCENE.toml or --bed FILE.csv (one of them)".into(),
            ))
        }
    };
    if let Some(e) = engine {
        subject.model.set_engine(e);
    }
    if let Some(t) = args.threads {
        subject
            .model
            .set_threads(t)
            .map_err(|e| CliError(e.to_string()))?;
    }
    let threads = subject.model.world().map_or(1, |w| w.threads().count());
    let engine = subject
        .model
        .world()
        .map_or(Engine::default(), |w| w.engine());
    let (grains, fixed) = subject.model.grain_counts();
    if grains == 0 {
        return Err(CliError(format!(
            "{}: the model has no mobile grains: nothing to benchmark (allowed: a scene or bed with at least 1 mobile grain)",
            subject.source.display()
        )));
    }
    subject.model.run(args.warmup);
    let start = Instant::now();
    subject.model.run(args.steps);
    let wall_s = start.elapsed().as_secs_f64();
    let heap_bytes = subject.model.heap_bytes();
    Ok(json!({
        "engine": ENGINES.iter().find(|(_, e)| *e == engine).map(|(n, _)| *n),
        "threads": threads,
        "kind": subject.kind,
        "source": subject.source.display().to_string(),
        "grains": grains,
        "fixed_grains": fixed,
        "dt_s": subject.dt,
        "warmup_steps": args.warmup,
        "steps": args.steps,
        "wall_s": wall_s,
        "seconds_per_step": wall_s / args.steps as f64,
        "particle_steps_per_s": grains as f64 * args.steps as f64 / wall_s,
        "heap_bytes": heap_bytes,
        "bytes_per_grain": heap_bytes as f64 / grains as f64,
        "settle": subject.settle,
    }))
}
