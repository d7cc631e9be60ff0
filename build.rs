//! Records the commit the binary is built from, so that every run's summary.json names the
//! code that made it (`surfdem_commit`, spec/run.md) and every figure table names the code
//! that made its runs (spec/figures.md, "Provenance"): `git rev-parse HEAD` at build time,
//! `unknown` outside a git checkout. A tree with uncommitted changes is not marked: build
//! campaign binaries from a clean worktree (spec/golden.md, "The campaign build").

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    let commit = git(&["rev-parse", "--short=12", "HEAD"]).unwrap_or_else(|| "unknown".into());
    println!("cargo:rustc-env=SURFDEM_COMMIT={commit}");
    // Rebuild when HEAD moves: HEAD itself (detached), the branch it names, and the packed
    // refs; only files that exist, since cargo reruns a script whose watched file is absent.
    println!("cargo:rerun-if-changed=build.rs");
    let branch = git(&["symbolic-ref", "-q", "HEAD"]);
    let watched = ["HEAD", "packed-refs"]
        .into_iter()
        .map(String::from)
        .chain(branch);
    for name in watched {
        if let Some(p) = git(&["rev-parse", "--git-path", &name]) {
            if std::path::Path::new(&p).exists() {
                println!("cargo:rerun-if-changed={p}");
            }
        }
    }
}
