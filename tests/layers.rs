//! The crate's layers (spec/layers.md): every `crate::MODULE` path in `src/` (comments
//! stripped) names a top-level module earlier in [`LAYERS`] than the file's own, so no
//! import runs upward and the top-level modules form no cycle; and the model modules
//! name none of the command-line, progress-bar or chart crates.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The top-level modules of `src/`, lowest first: each may use only those before it.
const LAYERS: [&str; 24] = [
    "constants",
    "validate",
    "memory",
    "theory",
    "shape",
    "rigid_body",
    "fluid",
    "forcing",
    "particle",
    "contact",
    "engine",
    "coupling",
    "io",
    "bed",
    "observe",
    "repose",
    "scene",
    "sim",
    "progress",
    "run",
    "campaign",
    "figure",
    "chart",
    "cli",
];

/// The model: the modules up to and including `sim`, which a model crate split off would
/// hold. They use no command-line, terminal or chart crate.
const MODEL_END: &str = "sim";
const APPLICATION_CRATES: [&str; 3] = ["clap", "indicatif", "plotters"];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// `text` without its `//` comments (doc comments too; no string in `src/` holds `//`
/// before a `crate::` path, so string contents need no care here).
fn code(text: &str) -> String {
    text.lines()
        .map(|l| l.split("//").next().unwrap())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The top-level modules `code` names through `crate::NAME` or `crate::{A, B::…}`.
fn used_modules(code: &str) -> BTreeSet<String> {
    let ident = |s: &str| -> String {
        s.trim_start()
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    let mut used = BTreeSet::new();
    for (i, _) in code.match_indices("crate::") {
        let rest = &code[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // Top-level names of the group: split at depth-0 commas.
            let (mut depth, mut start) = (0usize, 0usize);
            for (j, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => {
                        used.insert(ident(&group[start..j]));
                        break;
                    }
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        used.insert(ident(&group[start..j]));
                        start = j + 1;
                    }
                    _ => {}
                }
            }
        } else {
            used.insert(ident(rest));
        }
    }
    used.remove("");
    used
}

/// Each file under `src/` (but lib.rs and main.rs) with its top-level module.
fn files_by_module() -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    rust_files(&src(), &mut files);
    files.sort();
    files
        .into_iter()
        .filter_map(|p| {
            let rel = p.strip_prefix(src()).unwrap();
            let first = rel
                .components()
                .next()
                .unwrap()
                .as_os_str()
                .to_str()
                .unwrap();
            let module = first.trim_end_matches(".rs").to_string();
            (module != "lib" && module != "main").then_some((p, module))
        })
        .collect()
}

fn rank(module: &str) -> usize {
    LAYERS
        .iter()
        .position(|m| *m == module)
        .unwrap_or_else(|| panic!("src/{module} is in no layer: add it to LAYERS"))
}

#[test]
fn no_import_runs_upward() {
    let mut upward = Vec::new();
    for (path, module) in files_by_module() {
        let text = code(&std::fs::read_to_string(&path).unwrap());
        for used in used_modules(&text) {
            if used != module && rank(&used) > rank(&module) {
                upward.push(format!("{} uses crate::{used}", path.display()));
            }
        }
    }
    assert!(
        upward.is_empty(),
        "imports that run upward:\n{}",
        upward.join("\n")
    );
}

#[test]
fn every_top_level_module_has_a_layer() {
    let modules: BTreeSet<String> = files_by_module().into_iter().map(|(_, m)| m).collect();
    let layered: BTreeSet<String> = LAYERS.iter().map(|m| m.to_string()).collect();
    assert_eq!(modules, layered, "src/'s top-level modules against LAYERS");
}

#[test]
fn the_model_modules_use_no_command_line_terminal_or_chart_crate() {
    let end = rank(MODEL_END);
    let mut found = Vec::new();
    for (path, module) in files_by_module() {
        if rank(&module) > end {
            continue;
        }
        let text = code(&std::fs::read_to_string(&path).unwrap());
        for krate in APPLICATION_CRATES {
            if text.contains(&format!("{krate}::")) {
                found.push(format!("{} uses {krate}", path.display()));
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

/// The parser sees through groups and comments, so the checks above can fail.
#[test]
fn the_use_parser_reads_groups_and_skips_comments() {
    let text = code(
        "use crate::engine::World;\nuse crate::{bed::{a, b}, scene, io::x};\n\
         // use crate::cli;\nlet x = 1; // crate::figure\nf(crate::theory::g());",
    );
    let got: Vec<String> = used_modules(&text).into_iter().collect();
    assert_eq!(got, ["bed", "engine", "io", "scene", "theory"]);
}
