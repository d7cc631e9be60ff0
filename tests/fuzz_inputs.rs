//! Fuzzing the readers of user files (issue 15): the scene parser and validator, the bed
//! file reader and the forcing time-series reader never panic, on arbitrary bytes or on
//! randomly edited valid files; they return a value or an error.

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};
use std::path::Path;
use surfdem::bed::bed_file;
use surfdem::forcing::TimeSeries;
use surfdem::scene::{load::parse, Scene};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn config(cases: u32) -> Config {
    Config {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        ..Config::default()
    }
}

/// Parses and validates scene `text` as if read from the bundled scenes' folder (so that
/// a bed file name in it resolves); panics are the only failure.
fn scene(text: String) {
    if let Ok(loaded) = parse(&Path::new(ROOT).join("scenes/fuzz.toml"), text) {
        let _ = Scene::new(loaded);
    }
}

/// `text` with `edits` (position fraction, byte) applied: each replaces one byte, or
/// inserts it when the byte is odd, or deletes one when it is 0.
fn edited(text: &str, edits: &[(f64, u8)]) -> Vec<u8> {
    let mut bytes = text.as_bytes().to_vec();
    for &(at, b) in edits {
        if bytes.is_empty() {
            break;
        }
        let k = ((at * bytes.len() as f64) as usize).min(bytes.len() - 1);
        match b {
            0 => {
                bytes.remove(k);
            }
            b if b % 2 == 1 => bytes.insert(k, b),
            b => bytes[k] = b,
        }
    }
    bytes
}

fn file_of(bytes: &[u8], name: &str) -> std::path::PathBuf {
    let dir = Path::new(ROOT).join("target/tmp/fuzz");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}-{:?}", std::thread::current().id()));
    std::fs::write(&path, bytes).unwrap();
    path
}

proptest! {
    #![proptest_config(config(3000))]

    #[test]
    fn the_scene_reader_never_panics_on_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        scene(String::from_utf8_lossy(&bytes).into_owned());
    }

    #[test]
    fn the_scene_reader_never_panics_on_edited_scenes(
        which in 0usize..4,
        edits in proptest::collection::vec((0.0f64..1.0, any::<u8>()), 1..6),
    ) {
        let names = ["quickstart.toml", "quickstart-bed.toml", "king-half-sine.toml", "stokes-layer.toml"];
        let text = std::fs::read_to_string(Path::new(ROOT).join("scenes").join(names[which])).unwrap();
        scene(String::from_utf8_lossy(&edited(&text, &edits)).into_owned());
    }

    #[test]
    fn the_bed_and_series_readers_never_panic(
        edits in proptest::collection::vec((0.0f64..1.0, any::<u8>()), 0..8),
        raw in proptest::collection::vec(any::<u8>(), 0..200),
    ) {
        let bed = "kind,diameter_m,x_m,y_m,z_m\nfixed,0.002,0.001,0.001,0.001\nmobile,0.0011,0.002,0.003,0.0025\n";
        let series = "time_s,u_m_s\n0,0\n1,0.5\n2,-0.5\n";
        for (name, text) in [("bed", bed), ("series", series)] {
            for bytes in [edited(text, &edits), raw.clone()] {
                let path = file_of(&bytes, name);
                let _ = bed_file::read(&path);
                let _ = TimeSeries::read(&path);
            }
        }
    }
}
