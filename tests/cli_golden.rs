//! Golden snapshots (insta, kept in `golden/`) of the command line's user-facing
//! text: the formula registry and the one-line error messages. A change to a
//! law's parameters, ranges or messages shows up as a reviewed diff
//! (spec/golden.md says how to accept one).
mod cli_support;

fn golden() -> insta::Settings {
    let mut s = insta::Settings::clone_current();
    s.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/golden"));
    s.set_prepend_module_to_snapshot(false);
    s
}

#[test]
fn formula_registry_is_unchanged() {
    let list = cli_support::json("formula", &["--list"]);
    // One line per law: name, source and its parameters with units and ranges.
    let mut table = String::new();
    for f in list.as_array().unwrap() {
        table.push_str(&format!(
            "{} ({})\n",
            f["name"].as_str().unwrap(),
            f["source"].as_str().unwrap()
        ));
        for p in f["params"].as_array().unwrap() {
            table.push_str(&format!(
                "    --{} [{}] allowed {} default {}\n",
                p["name"].as_str().unwrap(),
                p["unit"].as_str().unwrap(),
                p["allowed"].as_str().unwrap(),
                p["default"].as_str().unwrap_or("(required)")
            ));
        }
    }
    golden().bind(|| insta::assert_snapshot!("formula_registry", table));
}

#[test]
fn error_messages_are_unchanged() {
    let cases: &[&[&str]] = &[
        &["formula", "no-such-law"],
        &[
            "formula",
            "critical-shields",
            "--alpha-deg",
            "30",
            "--repose-deg",
            "26",
        ],
        &["formula", "critical-shields", "--alpha-deg", "abc"],
        &["formula", "critical-shields", "--bogus", "1"],
        &["formula", "settling-velocity", "--diameter", "-0.001"],
        &["formula", "equilibrium-slope", "--waveform", "square"],
        &[
            "composite",
            "--r1",
            "0.001",
            "--ratio",
            "1.5",
            "--gamma2",
            "1.0",
        ],
        &[
            "composite",
            "--r1",
            "-1",
            "--ratio",
            "0.5",
            "--gamma2",
            "1.0",
        ],
        &[
            "composite",
            "--r1",
            "0.001",
            "--ratio",
            "0.5",
            "--gamma2",
            "4",
        ],
    ];
    let mut text = String::new();
    for args in cases {
        // Every failure: exit status 2, nothing on stdout, exactly one line, no panic or backtrace.
        let stderr = cli_support::error_line(args[0], &args[1..]);
        text.push_str(&format!("$ surfdem {}\n{stderr}", args.join(" ")));
    }
    golden().bind(|| insta::assert_snapshot!("error_messages", text));
}
