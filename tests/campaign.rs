//! `surfdem campaign` (spec/campaign.md): expansion, bad input, resume after kill -9.

mod cli_support;
mod scene_support;
use cli_support::words;
use scene_support::*;
use std::path::Path;
use surfdem::campaign::expand::expand;

/// A campaign `c.toml` over the quick-start scene, shortened by the sweep itself.
fn write_campaign(dir: &Path, sweep: &str, seeds: &str) -> std::path::PathBuf {
    write_named_campaign(dir, "c.toml", sweep, seeds)
}

/// The campaign of `write_campaign` in the file `name`.
fn write_named_campaign(dir: &Path, name: &str, sweep: &str, seeds: &str) -> std::path::PathBuf {
    let text = format!("base = \"{ROOT}/scenes/quickstart.toml\"\n{seeds}\n[sweep]\n{sweep}");
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// `surfdem <line>` started in `dir`, returned once the run folder `run` holds a checkpoint;
/// `never` is the failure should none appear within 120 s.
fn start_until_checkpoint(dir: &Path, line: &str, run: &Path, never: &str) -> std::process::Child {
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_surfdem"))
        .current_dir(dir)
        .args(words(line))
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    while !run.join("checkpoint.bin").exists() {
        assert!(t0.elapsed().as_secs() < 120, "{never}");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child
}

/// The final-state hash column of a campaign folder's manifest; every run must be
/// done, with a 16-digit hex hash (an empty hash would compare equal to another).
fn manifest_hashes(folder: &Path) -> Vec<String> {
    let hashes: Vec<String> = read(&folder.join("manifest.csv"))
        .lines()
        .skip(1)
        .map(|l| l.rsplit(',').next().unwrap().to_string())
        .collect();
    assert!(
        hashes
            .iter()
            .all(|h| h.len() == 16 && h.chars().all(|c| c.is_ascii_hexdigit())),
        "{}: {hashes:?}",
        folder.display()
    );
    hashes
}

#[test]
fn expansion_is_the_product_of_the_axes_once_per_seed_seeds_outermost() {
    let dir = scratch("campaign_expand");
    let path = write_campaign(
        &dir,
        "\"domain.beta_deg\" = [-5.0, 0.0, 5.0]\n\"material.k1_n_m\" = [1e4, 1e5]\n\"bed.seeded_shift\" = [true]\n",
        "seeds = [3, 4]",
    );
    let c = expand(&path).unwrap();
    assert_eq!(
        c.axes,
        ["bed.seeded_shift", "domain.beta_deg", "material.k1_n_m"]
    );
    assert_eq!(c.runs.len(), 3 * 2 * 2);
    let names: Vec<&str> = c.runs.iter().map(|r| r.name.as_str()).collect();
    assert_eq!(
        names[0],
        "seeded_shift=true,beta_deg=-5,k1_n_m=10000,seed=3"
    );
    assert_eq!(
        names[1],
        "seeded_shift=true,beta_deg=-5,k1_n_m=100000,seed=3"
    );
    assert_eq!(
        names[5],
        "seeded_shift=true,beta_deg=5,k1_n_m=100000,seed=3"
    );
    assert_eq!(
        names[6],
        "seeded_shift=true,beta_deg=-5,k1_n_m=10000,seed=4"
    );
    let unique: std::collections::HashSet<_> = names.iter().collect();
    assert_eq!(unique.len(), names.len());
    // Each scene is the base with the swept keys and the seed set, and its bed file
    // made absolute (the scene now lives in another folder).
    let r = &c.runs[5];
    let t: toml::Table = toml::from_str(&r.scene).unwrap();
    assert_eq!(t["domain"]["beta_deg"].as_float(), Some(5.0));
    assert_eq!(t["material"]["k1_n_m"].as_float(), Some(1e5));
    assert_eq!(t["run"]["seed"].as_integer(), Some(3));
    let bed = t["bed"]["file"].as_str().unwrap();
    assert!(
        Path::new(bed).is_absolute() && Path::new(bed).exists(),
        "{bed}"
    );
    assert_eq!(r.values, ["true", "5", "100000"]);
}

#[test]
fn no_seeds_means_one_run_per_point_with_the_base_seed() {
    let dir = scratch("campaign_no_seeds");
    let path = write_campaign(&dir, "\"domain.beta_deg\" = [1.0, 2.0]\n", "");
    let c = expand(&path).unwrap();
    assert_eq!(c.runs.len(), 2);
    assert_eq!(c.runs[0].name, "beta_deg=1");
    assert_eq!(c.runs[0].seed, 1); // scenes/quickstart.toml: seed = 1
}

/// A swept file path is relative to the campaign file, like `base`; the run's scene gets
/// it absolute, and the run's name shows the file name only.
#[test]
fn swept_file_paths_are_relative_to_the_campaign_file() {
    let dir = scratch("campaign_paths");
    let text = format!(
        "base = \"{ROOT}/scenes/quickstart.toml\"\n[sweep]\n\"bed.file\" = [\"beds/b.csv\"]\n"
    );
    std::fs::create_dir_all(dir.join("beds")).unwrap();
    std::fs::copy(
        Path::new(ROOT).join("scenes/beds/quickstart-bed.csv"),
        dir.join("beds/b.csv"),
    )
    .unwrap();
    std::fs::write(dir.join("c.toml"), text).unwrap();
    let c = expand(&dir.join("c.toml")).unwrap();
    assert_eq!(c.runs[0].name, "file=b.csv");
    let t: toml::Table = toml::from_str(&c.runs[0].scene).unwrap();
    let bed = Path::new(t["bed"]["file"].as_str().unwrap()).to_path_buf();
    assert!(bed.is_absolute(), "{}", bed.display());
    assert_eq!(
        bed.canonicalize().unwrap(),
        dir.join("beds/b.csv").canonicalize().unwrap()
    );
}

/// A run folder holds its scene with the bed relative to itself (spec/campaign.md,
/// "Scenes"); a folder of the absolute spelling that run folders had before 2026-12-25 is
/// the same scene, and one of another scene is refused.
#[test]
fn a_run_folder_names_its_bed_relative_to_itself() {
    let dir = scratch("campaign_relative");
    std::fs::create_dir_all(dir.join("beds")).unwrap();
    let bed = dir.join("beds/b.csv");
    std::fs::copy(Path::new(ROOT).join("scenes/beds/quickstart-bed.csv"), &bed).unwrap();
    let text = format!(
        "base = \"{ROOT}/scenes/quickstart.toml\"\n[sweep]\n\"bed.file\" = [\"beds/b.csv\"]\n\"run.duration_s\" = [0.002]\n"
    );
    std::fs::write(dir.join("c.toml"), text).unwrap();
    ok(&dir, &["campaign", "c.toml", "--out", "out", "--quiet"]);
    let run = dir.join("out/runs/file=b.csv,duration_s=0.002");
    let scene = read(&run.join("scene.toml"));
    let t: toml::Table = toml::from_str(&scene).unwrap();
    assert_eq!(t["bed"]["file"].as_str(), Some("../../../beds/b.csv"));
    // The absolute spelling of the same bed is the same scene: the folder is taken.
    let absolute = scene.replace(
        "../../../beds/b.csv",
        &bed.canonicalize().unwrap().display().to_string(),
    );
    assert_ne!(absolute, scene);
    std::fs::write(run.join("scene.toml"), &absolute).unwrap();
    ok(&dir, &["campaign", "c.toml", "--out", "out", "--quiet"]);
    // Another value is another scene.
    std::fs::remove_file(run.join("summary.json")).unwrap();
    std::fs::write(
        run.join("scene.toml"),
        scene.replace("seed = 1\n", "seed = 7\n"),
    )
    .unwrap();
    let e = error(&dir, &["campaign", "c.toml", "--out", "out", "--quiet"]);
    assert!(e.contains("holds another scene"), "{e}");
}

#[test]
fn bad_campaigns_give_one_clear_line() {
    let dir = scratch("campaign_errors");
    let cases = [
        // A key the scene does not have: the scene loader's file:line:column error.
        ("\"domain.beta_dge\" = [1.0]\n", "unknown field `beta_dge`"),
        (
            "\"domain.beta_deg\" = 5.0\n",
            "sweep.\"domain.beta_deg\" must be a non-empty array",
        ),
        ("\"domain.beta_deg\" = []\n", "must be a non-empty array"),
        ("\"run.seed.x\" = [1]\n", "`run.seed` is not a table"),
        ("\"domain.beta_deg\" = [100.0]\n", "beta_deg"),
        // Last: two seeds on the saved bed, unshifted (see `seeds` below).
        (
            "\"domain.beta_deg\" = [1.0]\n",
            "set bed.seeded_shift = true",
        ),
    ];
    let seeds = |k: usize| {
        if k + 1 == cases.len() {
            "seeds = [1, 2]"
        } else {
            ""
        }
    };
    for (k, (sweep, expect)) in cases.iter().enumerate() {
        let sub = dir.join(format!("case{k}"));
        std::fs::create_dir_all(&sub).unwrap();
        write_campaign(&sub, sweep, seeds(k));
        let e = error(&sub, &["campaign", "c.toml", "--out", "out", "--quiet"]);
        assert!(e.contains(expect), "{sweep}: {e}");
        // Nothing ran: no run folder holds an output.
        assert!(!sub
            .join("out/runs")
            .read_dir()
            .is_ok_and(|mut d| d.any(|r| r.unwrap().path().join("flux.csv").exists())));
    }
    let e = error(&dir, &["campaign", "missing.toml", "--out", "out"]);
    assert!(e.contains("missing.toml"), "{e}");
    std::fs::write(dir.join("bad.toml"), "base = \"nowhere.toml\"\n").unwrap();
    let e = error(&dir, &["campaign", "bad.toml", "--out", "out"]);
    assert!(e.contains("bad.toml") && e.contains("nowhere.toml"), "{e}");
}

/// Two short runs with a checkpoint every millisecond.
const SWEEP: &str = "\"domain.beta_deg\" = [0.0, 5.0]\n\"run.duration_s\" = [0.006]\n\"run.checkpoint_interval_s\" = [0.001]\n";

#[test]
fn resume_after_kill_9_equals_an_uninterrupted_campaign() {
    let dir = scratch("campaign_resume");
    write_campaign(&dir, SWEEP, "");
    ok(&dir, &words("campaign c.toml --out whole --quiet --jobs 1"));
    // Start again into another folder and kill -9 once the first run has checkpointed.
    let part = "campaign c.toml --out part --quiet --jobs 1";
    let first = dir.join("part/runs/beta_deg=0,checkpoint_interval_s=0.001,duration_s=0.006");
    let mut child = start_until_checkpoint(&dir, part, &first, "no checkpoint appeared");
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let manifest = read(&dir.join("part/manifest.csv"));
    assert!(manifest.contains(",running,"), "{manifest}");
    assert!(
        !first.join("summary.json").exists(),
        "the kill came too late to test resume"
    );
    ok(&dir, &words(part));
    assert_eq!(read(&dir.join("whole/manifest.csv")).lines().count(), 3);
    assert_eq!(
        manifest_hashes(&dir.join("whole")),
        manifest_hashes(&dir.join("part"))
    );
    for run in ["beta_deg=0", "beta_deg=5"] {
        let name = format!("runs/{run},checkpoint_interval_s=0.001,duration_s=0.006");
        let files = ["flux.csv", "profiles.csv"];
        assert_same_files(
            &dir.join("whole").join(&name),
            &dir.join("part").join(&name),
            &files,
        );
    }
    // A finished campaign run again does nothing and reports every run done.
    let v = ok(&dir, &["campaign", "c.toml", "--out", "part", "--quiet"]);
    assert_eq!((v["runs"].as_u64(), v["done"].as_u64()), (Some(2), Some(2)));
}

/// Without --quiet and without a terminal (a log), each run that ends gives one line:
/// runs done / total, the ETA, and the run's folder and status (spec/campaign.md, "Running").
#[test]
fn the_log_names_each_run_that_ended() {
    let dir = scratch("campaign_log");
    write_campaign(&dir, SWEEP, "");
    let out = surfdem(&dir, &words("campaign c.toml --out log --jobs 1"));
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    let lines: Vec<&str> = err
        .lines()
        .filter(|l| l.starts_with("surfdem campaign:"))
        .collect();
    assert_eq!(lines.len(), 2, "{err}");
    // One job: the runs end in campaign order.
    for (line, (count, beta)) in lines.iter().zip([("1/2", "0"), ("2/2", "5")]) {
        let run = format!("log/runs/beta_deg={beta},checkpoint_interval_s=0.001,duration_s=0.006");
        assert!(line.contains(&format!(": {count} done, ETA ")), "{line}");
        assert!(line.ends_with(&format!("; ended: {run} (done)")), "{line}");
    }
}

/// results.csv is pooled whenever a run finishes: while the second of two runs is
/// running, it already holds the first run's periods, and only those.
#[test]
fn results_are_pooled_as_each_run_finishes() {
    let dir = scratch("campaign_pooled");
    // A 3 ms wave period: each 6 ms run has two whole periods to pool.
    write_campaign(
        &dir,
        &format!("{SWEEP}\"forcing.eq_2_1.period_s\" = [0.003]\n"),
        "",
    );
    let second =
        dir.join("out/runs/beta_deg=5,period_s=0.003,checkpoint_interval_s=0.001,duration_s=0.006");
    let mut child = start_until_checkpoint(
        &dir,
        "campaign c.toml --out out --quiet --jobs 1",
        &second,
        "the second run never checkpointed",
    );
    let results = read(&dir.join("out/results.csv"));
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(
        !second.join("summary.json").exists(),
        "the second run finished too soon to test"
    );
    let rows: Vec<&str> = results.lines().skip(1).collect();
    assert!(!rows.is_empty(), "{results}");
    assert!(rows.iter().all(|r| r.contains("beta_deg=0,")), "{results}");
}

#[test]
fn collect_rebuilds_the_same_manifest_and_results_from_the_run_folders() {
    let dir = scratch("campaign_collect");
    write_campaign(&dir, SWEEP, "");
    ok(&dir, &["campaign", "c.toml", "--out", "out", "--quiet"]);
    let [manifest, results] =
        ["manifest.csv", "results.csv"].map(|f| read(&dir.join("out").join(f)));
    for f in ["manifest.csv", "results.csv"] {
        std::fs::remove_file(dir.join("out").join(f)).unwrap();
    }
    let v = ok(&dir, &["campaign", "--collect", "out"]);
    assert_eq!((v["runs"].as_u64(), v["done"].as_u64()), (Some(2), Some(2)));
    assert_eq!(read(&dir.join("out/manifest.csv")), manifest);
    assert_eq!(read(&dir.join("out/results.csv")), results);
}

/// results.csv's periods are recomputed from each run's flux.csv (spec/campaign.md,
/// "Across sessions"): they equal summary.json's, number for number, and a summary
/// written before a statistic existed (here: the onshore and offshore peaks taken out of
/// it, as in runs made before 2026-12-20) still gives that statistic.
#[test]
fn results_periods_are_recomputed_from_flux_csv_and_equal_the_summary() {
    let dir = scratch("campaign_recompute");
    // A 3 ms wave period: each 6 ms run has two whole periods.
    write_campaign(
        &dir,
        &format!("{SWEEP}\"forcing.eq_2_1.period_s\" = [0.003]\n"),
        "",
    );
    ok(&dir, &["campaign", "c.toml", "--out", "out", "--quiet"]);
    let results = read(&dir.join("out/results.csv"));
    let mut reader = csv::Reader::from_reader(results.as_bytes());
    let header = reader.headers().unwrap().clone();
    let first = header.iter().position(|h| h == "period").unwrap();
    let mut cells = 0;
    for record in reader.records() {
        let record = record.unwrap();
        let summary = dir.join("out/runs").join(&record[0]).join("summary.json");
        let s: serde_json::Value = serde_json::from_str(&read(&summary)).unwrap();
        let p = &s["periods"][record[first].parse::<usize>().unwrap()];
        for (key, cell) in header.iter().zip(record.iter()).skip(first) {
            let expected = match &p[key] {
                serde_json::Value::Null => String::new(),
                v => v.to_string(),
            };
            assert_eq!(cell, expected, "{key} of {}", summary.display());
            cells += 1;
        }
    }
    // 2 runs × 2 periods × 22 statistics.
    assert_eq!(cells, 88, "{results}");
    for run in std::fs::read_dir(dir.join("out/runs")).unwrap() {
        let summary = run.unwrap().path().join("summary.json");
        let mut s: serde_json::Value = serde_json::from_str(&read(&summary)).unwrap();
        for p in s["periods"].as_array_mut().unwrap() {
            let p = p.as_object_mut().unwrap();
            assert!(p.remove("peak_onshore_flux_kg_m_s").is_some());
            assert!(p.remove("peak_offshore_flux_kg_m_s").is_some());
        }
        std::fs::write(&summary, s.to_string()).unwrap();
    }
    ok(&dir, &["campaign", "--collect", "out"]);
    assert_eq!(read(&dir.join("out/results.csv")), results);
    // A finished run without its flux.csv is an error naming that file, and results.csv
    // is left as it was.
    let run = std::fs::read_dir(dir.join("out/runs"))
        .unwrap()
        .next()
        .unwrap()
        .unwrap();
    std::fs::remove_file(run.path().join("flux.csv")).unwrap();
    let e = error(&dir, &["campaign", "--collect", "out"]);
    let name = run.file_name().into_string().unwrap();
    assert!(e.contains(&format!("runs/{name}/flux.csv")), "{e}");
    assert_eq!(read(&dir.join("out/results.csv")), results);
}

#[test]
fn the_slurm_array_script_runs_each_task_like_the_campaign() {
    let dir = scratch("campaign_slurm");
    write_campaign(&dir, SWEEP, "");
    let v = ok(
        &dir,
        &["campaign", "c.toml", "--out", "array", "--emit", "slurm"],
    );
    assert_eq!(v["array_tasks"].as_u64(), Some(2));
    let script = read(&dir.join("array/campaign.slurm"));
    assert!(script.contains("#SBATCH --array=0-1\n"), "{script}");
    assert!(script.contains("'beta_deg=5,checkpoint_interval_s=0.001,duration_s=0.006'"));
    // Nothing ran yet; then each array task, as Slurm would start it.
    assert!(!dir
        .join("array/runs/beta_deg=0,checkpoint_interval_s=0.001,duration_s=0.006/summary.json")
        .exists());
    for task in ["0", "1"] {
        let out = std::process::Command::new("bash")
            .arg(dir.join("array/campaign.slurm"))
            .env("SLURM_ARRAY_TASK_ID", task)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    ok(&dir, &["campaign", "--collect", "array"]);
    ok(&dir, &["campaign", "c.toml", "--out", "local", "--quiet"]);
    assert_eq!(
        manifest_hashes(&dir.join("array")),
        manifest_hashes(&dir.join("local"))
    );
}

#[test]
fn summarise_gives_the_mean_and_student_t_interval_over_seeds() {
    let dir = scratch("campaign_summarise");
    // Hand-made results: at x = 5 three seeds with non-transient net flux 1, 2, 3 (and a
    // transient period that must be ignored); at x = -5 one seed (no interval).
    let rows = "name,domain.beta_deg,seed,period,transient,net_flux_kg_m_s\n\
                a,5,1,0,true,100\na,5,1,1,false,1\nb,5,2,1,false,2\nc,5,3,1,false,3\n\
                d,-5,1,1,false,0.5\n";
    std::fs::write(dir.join("results.csv"), rows).unwrap();
    let v = ok(
        &dir,
        &words("campaign --summarise . --x domain.beta_deg --y net_flux_kg_m_s"),
    );
    let p = v["points"].as_array().unwrap();
    assert_eq!(p[0]["x"], "-5");
    assert_eq!(p[0]["n"].as_u64(), Some(1));
    assert!(p[0]["ci95"].is_null());
    assert_eq!(p[1]["n"].as_u64(), Some(3));
    assert!((p[1]["mean"].as_f64().unwrap() - 2.0).abs() < 1e-12);
    // s = 1, t(0.975, 2) = 4.303: half-width 4.303 / sqrt(3).
    let ci = p[1]["ci95"].as_f64().unwrap();
    assert!((ci - 4.303 / 3f64.sqrt()).abs() < 1e-12, "{ci}");
    let e = error(
        &dir,
        &words("campaign --summarise . --x beta --y net_flux_kg_m_s"),
    );
    assert!(
        e.contains("no column \"beta\"") && e.contains("domain.beta_deg"),
        "{e}"
    );
}

/// x = period: a point per period, the transient period 0 too; at each period the seeds'
/// values of that period (period 0: 1 and 3, mean 2; period 1: 5 and 7; period 2: run a
/// alone); `--period 1` keeps period 1's point only.
#[test]
fn summarise_over_periods_gives_a_point_per_period() {
    let dir = scratch("campaign_summarise_periods");
    let rows = "name,phi,seed,period,transient,sorting_index\n\
                a,0,1,0,true,1\na,0,1,1,false,5\na,0,1,2,false,9\n\
                b,0,2,0,true,3\nb,0,2,1,false,7\n";
    std::fs::write(dir.join("results.csv"), rows).unwrap();
    let points = |extra: &str| {
        let v = ok(
            &dir,
            &words(&format!(
                "campaign --summarise . --x period --y sorting_index{extra}"
            )),
        );
        v["points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                (
                    p["x"].as_str().unwrap().to_string(),
                    p["mean"].as_f64().unwrap(),
                    p["n"].as_u64().unwrap(),
                )
            })
            .collect::<Vec<_>>()
    };
    let all = points("");
    assert_eq!(
        all,
        vec![
            ("0".into(), 2.0, 2),
            ("1".into(), 6.0, 2),
            ("2".into(), 9.0, 1)
        ]
    );
    assert_eq!(points(" --period 1"), vec![("1".into(), 6.0, 2)]);
}

/// The seed's half-period protocol (spec/wave-statistics.md): y = half_period_transport_kg_m
/// takes every period, transient included, weighted by its counted half periods, so run a
/// (period 0 with one half at 1, period 1 with two at mean 4) gives (1 + 2·4)/3 = 3 and run b
/// (no counted half in period 0, one at 6, one at 0) gives 3; an empty cell is skipped.
#[test]
fn summarise_weights_the_half_period_protocol_by_counted_halves() {
    let dir = scratch("campaign_summarise_half_periods");
    let rows = "name,x,seed,period,transient,counted_half_periods,half_period_transport_kg_m\n\
                a,1,1,0,true,1,1\na,1,1,1,false,2,4\n\
                b,1,2,0,true,0,\nb,1,2,1,false,1,6\nb,1,2,2,false,1,0\n";
    std::fs::write(dir.join("results.csv"), rows).unwrap();
    let v = ok(
        &dir,
        &words("campaign --summarise . --x x --y half_period_transport_kg_m"),
    );
    let p = &v["points"][0];
    let values: Vec<f64> = p["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(values, [3.0, 3.0], "{v}");
}

/// `--summarise A B --period 0`: the runs of two folders pooled, each contributing its
/// period 0 (transient or not: King's single pulse from rest); a run in both is refused.
#[test]
fn summarise_pools_folders_and_takes_one_period() {
    let dir = scratch("campaign_summarise_pooled");
    let header = "name,material.k1_n_m,seed,period,transient,onshore_transport_kg_m\n";
    for (folder, rows) in [
        ("a", "s1,1000,1,0,true,1\ns1,1000,1,1,false,100\n"),
        ("b", "s2,1000,2,0,true,3\ns2,1000,2,1,false,300\n"),
        ("c", "s2,1000,2,0,true,5\n"),
    ] {
        std::fs::create_dir_all(dir.join(folder)).unwrap();
        std::fs::write(
            dir.join(folder).join("results.csv"),
            format!("{header}{rows}"),
        )
        .unwrap();
    }
    let args = |folders: &[&'static str], period: &'static str| {
        let mut a = vec!["campaign", "--summarise"];
        a.extend_from_slice(folders);
        a.extend_from_slice(&["--x", "material.k1_n_m", "--y", "onshore_transport_kg_m"]);
        if !period.is_empty() {
            a.extend_from_slice(&["--period", period]);
        }
        a
    };
    let v = ok(&dir, &args(&["a", "b"], "0"));
    let p = &v["points"][0];
    assert_eq!(
        (p["n"].as_u64(), p["mean"].as_f64()),
        (Some(2), Some(2.0)),
        "{v}"
    );
    // Without --period: the non-transient periods, 100 and 300.
    let v = ok(&dir, &args(&["a", "b"], ""));
    assert_eq!(v["points"][0]["mean"].as_f64(), Some(200.0), "{v}");
    let e = error(&dir, &args(&["b", "c"], "0"));
    assert!(
        e.contains("c/results.csv") && e.contains("\"s2\" is also in b"),
        "{e}"
    );
}

/// `--summarise … --group KEY --table FILE [--columns …]`: a figure's summary.csv, one row
/// per (group, x) with tan x for an angle key; `--columns` renames the header, and a wrong
/// count of names is refused naming the table's columns.
#[test]
fn summarise_writes_a_grouped_table_with_the_slope_tangent() {
    let dir = scratch("campaign_summary_table");
    let rows =
        "name,forcing.waveform.phi_deg,domain.beta_deg,seed,period,transient,net_flux_kg_m_s\n\
                a,0,5,1,1,false,1\nb,0,5,2,1,false,3\nc,90,-5,1,1,false,0.5\n";
    std::fs::write(dir.join("results.csv"), rows).unwrap();
    let mut args = words(
        "campaign --summarise . --x domain.beta_deg --group forcing.waveform.phi_deg \
         --y net_flux_kg_m_s --table summary.csv",
    );
    let v = ok(&dir, &args);
    assert_eq!(v["points"][1]["group"], "90", "{v}");
    let table = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(
        lines[0],
        "phi_deg,beta_deg,tan_beta,net_flux_kg_m_s_mean,net_flux_kg_m_s_ci95,n"
    );
    // φ = 0, β = 5: mean 2, s = √2, t(0.975, 1) = 12.706 → 12.706·√2/√2 = 12.706.
    let f: Vec<&str> = lines[1].split(',').collect();
    assert_eq!((f[0], f[1], f[5]), ("0", "5", "2"), "{}", lines[1]);
    let tan: f64 = f[2].parse().unwrap();
    assert!((tan - 5f64.to_radians().tan()).abs() < 1e-15);
    assert_eq!(f[3].parse::<f64>().unwrap(), 2.0);
    assert!((f[4].parse::<f64>().unwrap() - 12.706).abs() < 1e-12);
    // One run: no interval.
    assert_eq!(lines[2].split(',').nth(4), Some(""), "{}", lines[2]);
    args.extend([
        "--columns",
        "phi_deg,beta_deg,tan_beta,net_flux_mean,net_flux_ci95,n",
    ]);
    ok(&dir, &args);
    let table = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    assert!(table.starts_with("phi_deg,beta_deg,tan_beta,net_flux_mean,net_flux_ci95,n\n"));
    args.pop();
    args.push("phi,beta");
    let e = error(&dir, &args);
    assert!(
        e.contains("--columns has 2 names") && e.contains("tan_beta"),
        "{e}"
    );
}

/// `--group KEY` over folders of which one did not sweep KEY: its runs take KEY's value
/// from their own scene (a default included), so the base campaign and a sweep of the key
/// pool into one group each.
#[test]
fn a_group_key_a_folder_did_not_sweep_comes_from_its_scenes() {
    let dir = scratch("campaign_group_from_scene");
    let x = "forcing.king_half_sine.u_max_m_s";
    let key = "fluid.mixing_length_constant";
    let base = format!("name,{x},seed,period,transient,onshore_transport_kg_m\n");
    let rows = [("b1", "1.1,1,0,true,0.5"), ("b2", "1.1,2,0,true,0.7")];
    std::fs::create_dir_all(dir.join("base")).unwrap();
    let mut text = base.clone();
    for (name, row) in rows {
        text += &format!("{name},{row}\n");
        let run = dir.join("base/runs").join(name);
        std::fs::create_dir_all(&run).unwrap();
        // The King scene leaves κ_l at its default, 0.41 (spec/fluid.md).
        std::fs::copy(
            format!("{ROOT}/scenes/king-half-sine.toml"),
            run.join("scene.toml"),
        )
        .unwrap();
    }
    std::fs::write(dir.join("base/results.csv"), text).unwrap();
    std::fs::create_dir_all(dir.join("kappa")).unwrap();
    let swept = format!(
        "name,{key},{x},seed,period,transient,onshore_transport_kg_m\nk1,1,1.1,1,0,true,0.9\n"
    );
    std::fs::write(dir.join("kappa/results.csv"), swept).unwrap();
    let line = format!(
        "campaign --summarise base kappa --x {x} --y onshore_transport_kg_m --group {key} \
         --period 0"
    );
    let v = ok(&dir, &words(&line));
    let p = v["points"].as_array().unwrap();
    assert_eq!(
        (p[0]["group"].as_str(), p[0]["n"].as_u64()),
        (Some("0.41"), Some(2)),
        "{v}"
    );
    assert!((p[0]["mean"].as_f64().unwrap() - 0.6).abs() < 1e-12);
    assert_eq!(
        (p[1]["group"].as_str(), p[1]["mean"].as_f64()),
        (Some("1"), Some(0.9)),
        "{v}"
    );
    // A key neither the results nor the scene has is refused, naming the scene.
    let bad = line.replace(key, "fluid.no_such_key");
    let e = error(&dir, &words(&bad));
    assert!(e.contains("no_such_key") && e.contains("scene.toml"), "{e}");
}

/// `--summarise … --fit zero-crossing`: per group, the line through every run's (tan β, q)
/// and its crossing (a local equilibrium slope); `--fit eq-3.18`: eq 3.18's k, K_a, a_crit
/// from the runs' ⟨u³⟩, a_spike and net flux.
#[test]
fn summarise_fits_the_equilibrium_slope_and_eq_3_18() {
    let dir = scratch("campaign_fits");
    // q = 0.1 (1 − tan β / tan 7°) exactly, two seeds a slope (same value): crossing at 7°.
    let t7 = 7f64.to_radians().tan();
    let mut rows = String::from("name,domain.beta_deg,seed,period,transient,net_flux_kg_m_s,mean_u_cubed_m3_s3,a_spike_m_s2\n");
    for (k, beta) in [-10.0f64, -5.0, 0.0, 5.0, 10.0].iter().enumerate() {
        for seed in 1..=2 {
            // ⟨u³⟩ and a_spike vary run by run, so eq 3.18 is determined below.
            let i = (2 * k + seed) as f64;
            let (u3, a) = (0.01 * i, 0.2 * i);
            let q_slope = 0.1 * (1.0 - beta.to_radians().tan() / t7);
            rows += &format!("r{k}{seed},{beta},{seed},1,false,{q_slope},{u3},{a}\n");
        }
    }
    std::fs::write(dir.join("results.csv"), &rows).unwrap();
    let args = |fit: &str| {
        format!("campaign --summarise . --x domain.beta_deg --y net_flux_kg_m_s --fit {fit}")
    };
    let v = ok(&dir, &words(&args("zero-crossing")));
    let line = &v["fit"]["lines"][0];
    assert!((line["x0_deg"].as_f64().unwrap() - 7.0).abs() < 1e-9, "{v}");
    assert!(
        (line["x0"]["value"].as_f64().unwrap() - t7).abs() < 1e-12,
        "{v}"
    );
    assert_eq!(line["n"].as_u64(), Some(10));
    // A second group with two runs (a campaign still running): listed without a line,
    // and the other group is fitted as before.
    let mut grouped = String::from(
        "name,domain.beta_deg,forcing.eq_2_1.phi_deg,seed,period,transient,net_flux_kg_m_s\n",
    );
    for l in rows.lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        grouped += &format!("{},{},90,{},{},{},{}\n", f[0], f[1], f[2], f[3], f[4], f[5]);
    }
    grouped += "s1,0,0,1,1,false,0.1\ns2,5,0,1,1,false,0.05\n";
    std::fs::write(dir.join("results.csv"), &grouped).unwrap();
    let v = ok(
        &dir,
        &words(&(args("zero-crossing") + " --group forcing.eq_2_1.phi_deg")),
    );
    let lines = v["fit"]["lines"].as_array().unwrap();
    assert_eq!(lines.len(), 2, "{v}");
    let (short, full) = (&lines[0], &lines[1]);
    assert_eq!(
        (short["group"].as_str(), short["n"].as_u64()),
        (Some("0"), Some(2)),
        "{v}"
    );
    assert!(
        short["skipped"].as_str().unwrap().contains("at least 3"),
        "{v}"
    );
    assert!(short.get("x0").is_none(), "{v}");
    assert_eq!(full["group"].as_str(), Some("90"), "{v}");
    assert!((full["x0_deg"].as_f64().unwrap() - 7.0).abs() < 1e-9, "{v}");
    // Eq 3.18 on the same runs with q replaced by the eq 3.18 values.
    let rows318: String = rows
        .lines()
        .enumerate()
        .map(|(n, l)| {
            if n == 0 {
                return format!("{l}\n");
            }
            let f: Vec<&str> = l.split(',').collect();
            let (u3, a): (f64, f64) = (f[6].parse().unwrap(), f[7].parse().unwrap());
            let q = 0.8 * u3 + 0.07 * (a - 1.0).max(0.0);
            format!(
                "{},{},{},{},{},{q},{},{}\n",
                f[0], f[1], f[2], f[3], f[4], f[6], f[7]
            )
        })
        .collect();
    std::fs::write(dir.join("results.csv"), rows318).unwrap();
    let v = ok(&dir, &words(&args("eq-3.18")));
    let fit = &v["fit"];
    // a_spike spans [0.2, 2.0]: the profiling grid's step is 9e-4, so a_crit lands within
    // half a step (4.5e-4) of 1; that offset moves the hinge term by ≤ K_a·4.5e-4 = 3e-5 a
    // run, and k and K_a by less (measured: 4e-5 and 5e-6).
    assert!(
        (fit["a_crit"]["value"].as_f64().unwrap() - 1.0).abs() <= 4.5e-4,
        "{v}"
    );
    assert!(
        (fit["k"]["value"].as_f64().unwrap() - 0.8).abs() < 1e-3,
        "{v}"
    );
    assert!(
        (fit["k_a"]["value"].as_f64().unwrap() - 0.07).abs() < 1e-4,
        "{v}"
    );
    assert_eq!(fit["runs"].as_u64(), Some(10));
}

/// `--fit zero-crossing --fit-x-range LO,HI` fits only the points in the range (the
/// summary keeps them all), and each line lists where the point means change sign by
/// interpolation between the two slopes around it. q = 0.1 (1 − tan β / tan 7°) on
/// |β| ≤ 5° with β = ±10° off that line: the range fit crosses at 7° exactly, the fit
/// through every run does not, and the bracket (5°, 10°) gives the interpolated tangent.
#[test]
fn a_fit_over_a_range_and_the_crossing_between_the_slopes_around_it() {
    let dir = scratch("campaign_fit_range");
    let t7 = 7f64.to_radians().tan();
    let q = |beta: f64| {
        if beta.abs() < 7.0 {
            0.1 * (1.0 - beta.to_radians().tan() / t7)
        } else if beta > 0.0 {
            -0.5
        } else {
            0.9
        }
    };
    let mut rows = String::from("name,domain.beta_deg,seed,period,transient,net_flux_kg_m_s\n");
    for beta in [-10.0, -5.0, 0.0, 5.0, 10.0] {
        rows += &format!("r{beta},{beta},1,1,false,{}\n", q(beta));
    }
    std::fs::write(dir.join("results.csv"), &rows).unwrap();
    let line = "campaign --summarise . --x domain.beta_deg --y net_flux_kg_m_s --fit zero-crossing";
    let all = ok(&dir, &words(line));
    let v = ok(&dir, &words(&format!("{line} --fit-x-range -7,7")));
    assert_eq!(v["points"].as_array().unwrap().len(), 5, "{v}");
    assert_eq!(v["fit"]["x_range"], serde_json::json!([-7.0, 7.0]), "{v}");
    let (fitted, full) = (&v["fit"]["lines"][0], &all["fit"]["lines"][0]);
    assert_eq!(fitted["n"].as_u64(), Some(3), "{v}");
    // Three points on one line: the crossing is exact to rounding.
    assert!(
        (fitted["x0_deg"].as_f64().unwrap() - 7.0).abs() < 1e-9,
        "{v}"
    );
    assert!(
        (full["x0_deg"].as_f64().unwrap() - 7.0).abs() > 0.1,
        "{all}"
    );
    // The bracket of the whole summary: the means at 5° and 10°, interpolated in tan β.
    let (t5, t10) = (5f64.to_radians().tan(), 10f64.to_radians().tan());
    let x0 = t5 - q(5.0) * (t10 - t5) / (q(10.0) - q(5.0));
    let b = full["brackets"].as_array().unwrap();
    assert_eq!(b.len(), 1, "{all}");
    assert_eq!(b[0]["between"], serde_json::json!(["5", "10"]), "{all}");
    assert!((b[0]["x0"].as_f64().unwrap() - x0).abs() < 1e-15, "{all}");
    assert!((b[0]["x0_deg"].as_f64().unwrap() - x0.atan().to_degrees()).abs() < 1e-12);
    // Within ±7° no mean changes sign.
    assert_eq!(fitted["brackets"], serde_json::json!([]), "{v}");
    for bad in ["7,-7", "7", "a,1", "nan,1"] {
        let e = error(&dir, &words(&format!("{line} --fit-x-range {bad}")));
        assert!(
            e.contains("--fit-x-range") && e.contains("LO <= HI"),
            "{bad}: {e}"
        );
    }
    let bad = line.replace("zero-crossing", "eq-9");
    let e = error(&dir, &words(&bad));
    assert!(
        e.contains("--fit")
            && e.contains(
                "unknown fit \"eq-9\": allowed zero-crossing, eq-3.18, eq-4.2, ribberink"
            ),
        "{e}"
    );
}

/// `--summarise … --fit ribberink` (Fig. 3.3): seven U_max whose two seeds sit at
/// 2 R(u; θc = 0.08) ± 1 %, R the King-pulse stand-in under Ribberink's law: the means are
/// 2 R, so the fit gives θc = 0.08 and m = 2 · 11 = 22 with no misfit; with m held at 11,
/// a lower θc and a misfit. A key that is no U_max is refused by name.
#[test]
fn summarise_fits_ribberink_threshold_and_coefficient() {
    use surfdem::theory::quasi_steady::king_ribberink_transport;
    let dir = scratch("campaign_fit_ribberink");
    let x = "forcing.king_half_sine.u_max_m_s";
    let mut rows = format!("name,{x},seed,period,transient,onshore_transport_kg_m\n");
    for u in [0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2] {
        let y = 2.0 * king_ribberink_transport(u, 0.08).unwrap();
        for (seed, f) in [(1, 1.01), (2, 0.99)] {
            rows += &format!("r{u}-{seed},{u},{seed},0,false,{}\n", f * y);
        }
    }
    std::fs::write(dir.join("results.csv"), &rows).unwrap();
    let line = format!("campaign --summarise . --x {x} --y onshore_transport_kg_m --fit ribberink");
    let v = ok(&dir, &words(&line));
    let fit = &v["fit"]["lines"][0];
    let num = |p: &str| fit.pointer(p).and_then(|n| n.as_f64()).unwrap_or(f64::NAN);
    // The means are 2 R to rounding (1e-16); the search stops at 1e-9 of the θc range.
    assert!((num("/best/theta_c") - 0.08).abs() < 1e-8, "{v}");
    assert!((num("/best/m") - 22.0).abs() < 1e-6, "{v}");
    assert!(num("/best/relative_rms") < 1e-7, "{v}");
    assert!(
        num("/m_11/theta_c") < 0.08 && num("/m_11/relative_rms") > 0.01,
        "{v}"
    );
    assert_eq!(fit["u_max_m_s"].as_array().unwrap().len(), 7, "{v}");
    let e = error(
        &dir,
        &words(&line.replace(x, "seed").replace("--y", "--group seed --y")),
    );
    assert!(e.contains("ribberink needs a U_max key"), "{e}");
}

/// `--summarise … --fit eq-4.2`: the line through the origin y = k α (α in radians) per
/// group and over all runs. Two waveforms with k = 0.4 and 0.6 over α = 0, 5, 10°, each
/// point's two seeds at k α ± 0.01: the ± cancel in Σ α y, so each k is exact and its
/// interval is not zero; pooled over the same α, k is their mean, 0.5 (the seed's).
#[test]
fn summarise_fits_eq_4_2_through_the_origin() {
    let dir = scratch("campaign_fit_eq_4_2");
    let mut rows = String::from(
        "name,forcing.eq_2_1.phi_deg,domain.alpha_deg,seed,period,transient,transverse_fraction\n",
    );
    for (phi, k) in [(90, 0.4), (0, 0.6)] {
        for alpha in [0.0f64, 5.0, 10.0] {
            for (seed, e) in [(1, 0.01), (2, -0.01)] {
                let y = k * alpha.to_radians() + e;
                rows += &format!("r{phi}-{alpha}-{seed},{phi},{alpha},{seed},1,false,{y}\n");
            }
        }
    }
    std::fs::write(dir.join("results.csv"), &rows).unwrap();
    let line = "campaign --summarise . --x domain.alpha_deg --group forcing.eq_2_1.phi_deg \
                --y transverse_fraction --fit eq-4.2";
    let v = ok(&dir, &words(line));
    let fit = &v["fit"];
    let k = |f: &serde_json::Value| f["k"]["value"].as_f64().unwrap();
    // Groups in sorted order of their value: "0" then "90".
    let lines = fit["lines"].as_array().unwrap();
    assert_eq!(lines[0]["group"], "0", "{v}");
    assert!((k(&lines[0]) - 0.6).abs() < 1e-12, "{v}");
    assert!((k(&lines[1]) - 0.4).abs() < 1e-12, "{v}");
    assert!(lines[0]["k"]["ci95"].as_f64().unwrap() > 0.0, "{v}");
    assert!((k(&fit["all"]) - 0.5).abs() < 1e-12, "{v}");
    assert_eq!(fit["all"]["n"].as_u64(), Some(12));
    // α must be an angle: a key without _deg is refused, naming the fit.
    let e = error(&dir, &words(&line.replace("domain.alpha_deg", "seed")));
    assert!(e.contains("eq-4.2 needs an angle key"), "{e}");
}

/// `DIR/campaign.lock`: a second campaign on a folder whose lock names a live process is
/// refused, naming it, and touches nothing; a lock left by a process that is gone (kill -9)
/// is taken over, and the finished campaign leaves no lock.
#[test]
fn a_folder_runs_one_campaign_at_a_time() {
    let dir = scratch("campaign_lock");
    write_campaign(&dir, "\"run.duration_s\" = [0.002]\n", "");
    std::fs::create_dir_all(dir.join("out")).unwrap();
    let lock = dir.join("out/campaign.lock");
    // This test's own process is alive.
    std::fs::write(&lock, std::process::id().to_string()).unwrap();
    let e = error(&dir, &["campaign", "c.toml", "--out", "out", "--quiet"]);
    assert!(
        e.contains("campaign.lock") && e.contains(&format!("process {}", std::process::id())),
        "{e}"
    );
    assert!(!dir.join("out/manifest.csv").exists(), "nothing written");
    // A process that has exited.
    let mut gone = std::process::Command::new("true").spawn().unwrap();
    let pid = gone.id();
    gone.wait().unwrap();
    std::fs::write(&lock, pid.to_string()).unwrap();
    ok(&dir, &["campaign", "c.toml", "--out", "out", "--quiet"]);
    assert!(!lock.exists(), "the lock is released");
    assert_eq!(manifest_hashes(&dir.join("out")).len(), 1);
}

/// `--deadline` (spec/campaign.md, "Deadlines"): a run starts only if its particle-steps
/// at the rate end by the deadline. Of a run and one ten times as long, at a rate that
/// gives the short one 60 s, a deadline 300 s away starts the short one only; a past one
/// starts none; the manifest marks the others deferred (pending again for the next
/// campaign). Without --rate, a finished run's speed is used, and before any has finished
/// the campaign asks for one.
#[test]
fn a_deadline_starts_only_the_runs_that_can_end_by_it() {
    let dir = scratch("campaign_deadline");
    write_campaign(&dir, "\"run.duration_s\" = [0.002, 0.02]\n", "");
    let past = "campaign c.toml --out out --quiet --deadline 2000-01-01T00:00:00Z";
    let e = error(&dir, &words(past));
    assert!(e.contains("--rate PARTICLE_STEPS_PER_S"), "{e}");
    let v = ok(&dir, &words(&format!("{past} --rate 1e9")));
    assert_eq!(
        (v["done"].as_u64(), v["deferred"].as_u64()),
        (Some(0), Some(2))
    );
    let [short, long] = ["0.002", "0.02"].map(|d| dir.join(format!("out/runs/duration_s={d}")));
    // Each run's particle-steps, as `surfdem check` counts them: ten times as many, to
    // the whole step each duration rounds to (one in the short run's 3676).
    let steps = |run: &Path| {
        let scene = run.join("scene.toml");
        ok(&dir, &["check", scene.to_str().unwrap()])["cost"]["particle_steps"]
            .as_f64()
            .unwrap()
    };
    let (p_short, p_long) = (steps(&short), steps(&long));
    assert!((p_long / p_short - 10.0).abs() < 1e-3, "{p_short} {p_long}");
    let soon = humantime::format_rfc3339_seconds(
        std::time::SystemTime::now() + std::time::Duration::from_secs(300),
    );
    let line = format!(
        "campaign c.toml --out out --quiet --deadline {soon} --rate {}",
        p_short / 60.0
    );
    let v = ok(&dir, &words(&line));
    assert_eq!(
        (v["done"].as_u64(), v["deferred"].as_u64()),
        (Some(1), Some(1))
    );
    assert!(short.join("summary.json").exists());
    assert!(
        !long.join("flux.csv").exists(),
        "the long run never started"
    );
    let manifest = read(&dir.join("out/manifest.csv"));
    assert!(
        manifest.contains("duration_s=0.02,0.02,1,deferred,"),
        "{manifest}"
    );
    for rate in ["0", "-1", "inf", "NaN"] {
        let e = error(&dir, &words(&format!("{past} --rate={rate}")));
        assert!(e.contains(&format!("--rate {rate} is out of range")), "{e}");
    }
    // Once a run has finished, its speed stands in for --rate: a day is enough for the rest.
    let tomorrow = humantime::format_rfc3339_seconds(
        std::time::SystemTime::now() + std::time::Duration::from_secs(86_400),
    );
    let v = ok(
        &dir,
        &words(&format!(
            "campaign c.toml --out out --quiet --deadline {tomorrow}"
        )),
    );
    assert_eq!(
        (v["done"].as_u64(), v["deferred"].as_u64()),
        (Some(2), Some(0))
    );
    let e = error(&dir, &words("campaign c.toml --out out --deadline 13:00"));
    assert!(
        e.contains("--deadline \"13:00\"") && e.contains("2026-12-22T13:00:00Z"),
        "{e}"
    );
}

/// `--queue LIST` (spec/campaign.md, "Queues"): the campaigns of the list run from one pool,
/// in list order. With --jobs 1, polled while it runs, no two runs of the two campaigns are
/// ever running at once and none of the second starts before the first's are done; each
/// folder ends with the hashes of its campaign run alone. A list line that is not two
/// paths, a folder named twice and a missing campaign file are refused before anything is
/// written, naming the list's line; a past deadline defers every run of every campaign.
#[test]
fn a_queue_runs_its_campaigns_from_one_pool_in_list_order() {
    let dir = scratch("campaign_queue");
    for (name, durations) in [("a", "[0.004, 0.002]"), ("b", "[0.003]")] {
        let sweep = format!("\"run.duration_s\" = {durations}\n");
        write_named_campaign(&dir, &format!("{name}.toml"), &sweep, "");
        ok(
            &dir,
            &words(&format!("campaign {name}.toml --out alone-{name} --quiet")),
        );
    }
    std::fs::create_dir(dir.join("lists")).unwrap();
    let list = "# two campaigns\n\n../a.toml ../out-a  # first\n../b.toml ../out-b\n";
    std::fs::write(dir.join("lists/q.list"), list).unwrap();
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_surfdem"))
        .current_dir(&dir)
        .args(words("campaign --queue lists/q.list --jobs 1 --quiet"))
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let statuses = |out: &str| -> Vec<String> {
        std::fs::read_to_string(dir.join(out).join("manifest.csv"))
            .unwrap_or_default()
            .lines()
            .skip(1)
            .filter_map(|l| l.split(',').nth(3).map(String::from))
            .collect()
    };
    let (mut polls, mut most_running) = (0, 0);
    while child.try_wait().unwrap().is_none() {
        let (a, b) = (statuses("out-a"), statuses("out-b"));
        let running = a.iter().chain(&b).filter(|s| *s == "running").count();
        most_running = most_running.max(running);
        let b_started = b.iter().any(|s| s == "running" || s == "done");
        // A row read mid-rename is absent, never wrong; a started b needs a's two rows done.
        if b_started && a.len() == 2 {
            assert!(a.iter().all(|s| s == "done"), "{a:?} {b:?}");
        }
        polls += 1;
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    let output = child.wait_with_output().unwrap();
    assert!(output.status.success());
    assert!(polls > 10, "the queue ended before it could be watched");
    assert_eq!(most_running, 1, "--jobs 1 over both campaigns");
    let v: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let done: Vec<_> = (0..2).map(|i| v["campaigns"][i]["done"].as_u64()).collect();
    assert_eq!(done, [Some(2), Some(1)], "{v}");
    for name in ["a", "b"] {
        assert_eq!(
            manifest_hashes(&dir.join(format!("out-{name}"))),
            manifest_hashes(&dir.join(format!("alone-{name}")))
        );
    }
    let bad = [
        ("../a.toml\n", "bad.list:1", "give CAMPAIGN.toml OUT_DIR"),
        (
            "../a.toml ../x\n../b.toml ../x/\n",
            "bad.list:2",
            "already that of lists/../a.toml",
        ),
        (
            "../a.toml ../x\n../none.toml ../y\n",
            "none.toml",
            "No such file",
        ),
        ("# nothing\n", "bad.list", "names no campaign"),
    ];
    for (text, place, message) in bad {
        std::fs::write(dir.join("lists/bad.list"), text).unwrap();
        let e = error(&dir, &words("campaign --queue lists/bad.list --quiet"));
        assert!(e.contains(place) && e.contains(message), "{text:?}: {e}");
        assert!(!dir.join("x").exists(), "{text:?}: nothing written");
    }
    let past = "campaign --queue lists/q.list --quiet --deadline 2000-01-01T00:00:00Z";
    let v = ok(&dir, &words(past));
    let deferred: Vec<_> = (0..2)
        .map(|i| v["campaigns"][i]["deferred"].as_u64())
        .collect();
    assert_eq!(
        deferred,
        [Some(0), Some(0)],
        "finished runs are not deferred: {v}"
    );
    std::fs::remove_dir_all(dir.join("out-b/runs/duration_s=0.003/")).unwrap();
    std::fs::remove_file(dir.join("out-b/manifest.csv")).unwrap();
    let v = ok(&dir, &words(&format!("{past} --rate 1e9")));
    assert_eq!(v["campaigns"][1]["deferred"].as_u64(), Some(1), "{v}");
}

/// `--deadline`'s speed follows the runs the campaign itself finishes (spec/campaign.md,
/// "Deadlines"): at a --rate of 1e12 particle-steps/s every run fits, but once the first
/// run has finished at this machine's real speed, a run 100 times as long no longer fits a
/// deadline 3 times the first's whole campaign away, and is deferred.
#[test]
fn a_deadline_takes_the_speed_of_the_runs_the_campaign_finished() {
    let dir = scratch("campaign_deadline_speed");
    write_campaign(&dir, "\"run.duration_s\" = [0.002]\n", "");
    let t0 = std::time::Instant::now();
    ok(&dir, &words("campaign c.toml --out alone --quiet"));
    let alone = t0.elapsed();
    write_campaign(&dir, "\"run.duration_s\" = [0.002, 0.2]\n", "");
    // Its ends: the short run alone ends well before the deadline (a third of the way),
    // and the long one, at the short one's speed, 100 times its run's time after it
    // (more than 3 × `alone` unless the run is under 2 % of its campaign's time).
    let deadline = humantime::format_rfc3339_nanos(std::time::SystemTime::now() + alone * 3);
    let line =
        format!("campaign c.toml --out out --quiet --jobs 1 --deadline {deadline} --rate 1e12");
    let v = ok(&dir, &words(&line));
    assert_eq!(
        (v["done"].as_u64(), v["deferred"].as_u64()),
        (Some(1), Some(1)),
        "{v} ({alone:?})"
    );
    assert!(dir.join("out/runs/duration_s=0.002/summary.json").exists());
}

/// `reuse = [DIR]` (spec/campaign.md, "Shared runs"): a run whose scene is that of a
/// finished run of DIR is copied, not run, though its scene text differs (its base path
/// spelled through `..`, an explicit default `domain.beta_deg = 0.0`); the copy's hash is
/// that of running its own scene afresh, and a run of another duration is made, not
/// copied. A reuse folder that is not a campaign folder is refused before any run.
#[test]
fn a_campaign_copies_the_finished_run_of_the_same_scene_from_a_reuse_folder() {
    let dir = scratch("campaign_reuse");
    write_campaign(&dir, "\"run.duration_s\" = [0.002, 0.003]\n", "");
    ok(&dir, &words("campaign c.toml --out out-a --quiet"));
    std::fs::create_dir(dir.join("b")).unwrap();
    let campaign_b = |reuse: &str| {
        let text = format!(
            "base = \"{ROOT}/scenes/../scenes/quickstart.toml\"\nreuse = [\"{reuse}\"]\n[sweep]\n\
             \"run.duration_s\" = [0.003, 0.004]\n\"domain.beta_deg\" = [0.0]\n"
        );
        std::fs::write(dir.join("b/b.toml"), text).unwrap();
    };
    campaign_b("../nowhere");
    let e = error(&dir, &words("campaign b/b.toml --out out-b --quiet"));
    assert!(
        e.contains("reuse") && e.contains("not a campaign folder"),
        "{e}"
    );
    assert!(!dir
        .join("out-b/runs/beta_deg=0,duration_s=0.003/flux.csv")
        .exists());
    campaign_b("../out-a");
    let v = ok(&dir, &words("campaign b/b.toml --out out-b --quiet"));
    assert_eq!(
        (v["done"].as_u64(), v["reused"].as_u64()),
        (Some(2), Some(1)),
        "{v}"
    );
    let (a, b) = (
        dir.join("out-a/runs/duration_s=0.003"),
        dir.join("out-b/runs/beta_deg=0,duration_s=0.003"),
    );
    assert_ne!(read(&a.join("scene.toml")), read(&b.join("scene.toml")));
    assert_same_files(&a, &b, &["flux.csv", "summary.json"]);
    let hash = |s: &serde_json::Value| s["final_state_hash"].as_str().unwrap().to_string();
    let scene = b.join("scene.toml");
    let fresh = ok(
        &dir,
        &["run", scene.to_str().unwrap(), "--out", "fresh", "--quiet"],
    );
    let copied: serde_json::Value = serde_json::from_str(&read(&b.join("summary.json"))).unwrap();
    assert_eq!(hash(&fresh), hash(&copied));
    let made = dir.join("out-b/runs/beta_deg=0,duration_s=0.004/summary.json");
    let made: serde_json::Value = serde_json::from_str(&read(&made)).unwrap();
    assert_eq!(
        made["simulated_time_s"].as_f64().map(|t| (t * 1e3).round()),
        Some(4.0)
    );
}

/// The bundled queue (campaign/transport/queue.list): every line names a campaign file
/// that expands, with a run or more, into its own folder, and each `reuse` folder it
/// names is a committed campaign folder of the repository.
#[test]
fn the_bundled_queue_names_campaigns_that_expand() {
    let list = Path::new(ROOT).join("campaign/transport/queue.list");
    let entries = surfdem::campaign::queue::read_list(&list).unwrap();
    assert!(entries.len() >= 10, "{entries:?}");
    for (file, _) in &entries {
        let c = expand(file).unwrap_or_else(|e| panic!("{e}"));
        assert!(!c.runs.is_empty(), "{}", file.display());
        for r in &c.reuse {
            assert!(
                r.join("campaign.json").exists(),
                "{}: {}",
                file.display(),
                r.display()
            );
        }
    }
}

/// `--plan` (spec/campaign.md, "Plans"): the pool simulated without running or writing.
/// Over a queue of runs of 0.002 and 0.004 s (campaign a) and 0.006 s (b), at a rate that
/// gives the first 60 s, two cores run a's two from 0 (to 60 and 120 s) and b's on the core
/// free first (60 to 240 s), 0.1 core-hours; a deadline 200 s away defers b's. A run that a
/// live process is making (lock, `running`, its flux.csv.part half way) holds its core for
/// the half left. Without a speed, the plan asks for --rate.
#[test]
fn a_plan_schedules_the_pending_runs_on_the_cores_without_running_them() {
    let dir = scratch("campaign_plan");
    for (name, durations) in [("a", "[0.002, 0.004]"), ("b", "[0.006]")] {
        let sweep = format!("\"run.duration_s\" = {durations}\n");
        write_named_campaign(&dir, &format!("{name}.toml"), &sweep, "");
    }
    std::fs::write(dir.join("q.list"), "a.toml out-a\nb.toml out-b\n").unwrap();
    let e = error(&dir, &words("campaign --queue q.list --plan"));
    assert!(
        e.contains("--plan needs a speed") && e.contains("--rate"),
        "{e}"
    );
    let e = error(&dir, &words("campaign a.toml --out out-a --rate 5"));
    assert!(
        e.contains("--rate is the speed of --deadline or --plan"),
        "{e}"
    );
    // The 0.002 s run's particle-steps, from `surfdem check` on its scene in another folder.
    ok(&dir, &words("campaign a.toml --out probe --emit slurm"));
    let short = dir.join("probe/runs/duration_s=0.002/scene.toml");
    let check = ok(&dir, &["check", short.to_str().unwrap()]);
    let rate = check["cost"]["particle_steps"].as_f64().unwrap() / 60.0;
    let plan = |extra: &str| {
        ok(
            &dir,
            &words(&format!(
                "campaign --queue q.list --plan --jobs 2 --rate {rate}{extra}"
            )),
        )
    };
    let spans = |v: &serde_json::Value| -> Vec<(String, f64, f64)> {
        v["runs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                let (s, e) = (r["start_s"].as_f64().unwrap(), r["end_s"].as_f64().unwrap());
                (r["run"].as_str().unwrap().to_string(), s, e)
            })
            .collect()
    };
    // Each duration rounds to whole steps: 1e-3 of a span, as in the deadline test.
    let near = |a: f64, b: f64| (a - b).abs() <= 1e-3 * b.max(1.0);
    let v = plan("");
    let s = spans(&v);
    let want = [
        ("duration_s=0.002", 0.0, 60.0),
        ("duration_s=0.004", 0.0, 120.0),
        ("duration_s=0.006", 60.0, 240.0),
    ];
    assert_eq!(s.len(), 3, "{v}");
    for ((name, start, end), (n, a, b)) in s.iter().zip(want) {
        assert!(name == n && near(*start, a) && near(*end, b), "{v}");
    }
    assert!(
        near(v["core_hours"].as_f64().unwrap() * 3600.0, 360.0),
        "{v}"
    );
    assert!(
        !dir.join("out-a").exists() && !dir.join("out-b").exists(),
        "nothing written"
    );
    let soon = humantime::format_rfc3339_seconds(
        std::time::SystemTime::now() + std::time::Duration::from_secs(200),
    );
    let v = plan(&format!(" --deadline {soon}"));
    assert_eq!(spans(&v).len(), 2, "{v}");
    assert_eq!(v["deferred"][0]["run"], "duration_s=0.006", "{v}");
    // a's 0.004 s run in flight, half made, under this (live) test process's lock.
    ok(&dir, &words("campaign a.toml --out out-a --emit slurm"));
    let manifest = dir.join("out-a/manifest.csv");
    let text = read(&manifest).replace(
        "duration_s=0.004,0.004,1,pending",
        "duration_s=0.004,0.004,1,running",
    );
    assert!(text.contains(",running,"), "{text}");
    std::fs::write(&manifest, text).unwrap();
    std::fs::write(
        dir.join("out-a/campaign.lock"),
        std::process::id().to_string(),
    )
    .unwrap();
    std::fs::write(
        dir.join("out-a/runs/duration_s=0.004/flux.csv.part"),
        "t_s,q\n0,0\n0.002,0\n",
    )
    .unwrap();
    let v = plan("");
    let s = spans(&v);
    assert_eq!(v["runs"][0]["running"], true, "{v}");
    let want = [
        ("duration_s=0.004", 0.0, 60.0),
        ("duration_s=0.002", 0.0, 60.0),
        ("duration_s=0.006", 60.0, 240.0),
    ];
    for ((name, start, end), (n, a, b)) in s.iter().zip(want) {
        assert!(name == n && near(*start, a) && near(*end, b), "{v}");
    }
}

/// `--plan` of a queue whose later campaign copies from the folder of an earlier one that
/// the queue has not made yet (spec/campaign.md, "Plans"): planned as the queue runs it
/// (that folder made first, empty, so b's run is made, not copied), where the lookup had
/// failed on the missing `runs` folder; the list may spell the folder otherwise. The same reuse folder outside any queue is refused
/// as a run refuses it, naming b's file.
#[test]
fn a_plan_takes_a_reuse_folder_that_its_queue_makes_first() {
    let dir = scratch("campaign_plan_reuse");
    write_named_campaign(&dir, "a.toml", "\"run.duration_s\" = [0.002]\n", "");
    write_named_campaign(
        &dir,
        "b.toml",
        "\"run.duration_s\" = [0.002]\n",
        "reuse = [\"out-a\"]",
    );
    // b's folder with its scenes (a plan reads them), then a's folder gone again.
    ok(&dir, &words("campaign a.toml --out out-a --emit slurm"));
    ok(&dir, &words("campaign b.toml --out out-b --emit slurm"));
    std::fs::remove_dir_all(dir.join("out-a")).unwrap();
    // a's folder spelled through `..`: the same folder as b's `reuse` names.
    let name = dir.file_name().unwrap().to_str().unwrap();
    let list = format!("a.toml ../{name}/out-a\nb.toml out-b\n");
    std::fs::write(dir.join("q.list"), list).unwrap();
    let v = ok(
        &dir,
        &words("campaign --queue q.list --plan --jobs 2 --rate 1e6"),
    );
    let planned: Vec<&str> = v["runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["campaign"].as_str().unwrap())
        .collect();
    assert_eq!(planned.len(), 2, "{v}");
    assert!(
        planned[1].ends_with("b.toml") && v["reused"] == serde_json::json!([]),
        "{v}"
    );
    assert!(!dir.join("out-a").exists(), "nothing written");
    let e = error(
        &dir,
        &words("campaign b.toml --out out-b --plan --rate 1e6"),
    );
    assert!(
        e.contains("b.toml") && e.contains("not a campaign folder"),
        "{e}"
    );
}
