//! Paths by their words: `.` and `..` taken out without asking the file system, and one
//! path spelled relative to a folder, so that a committed run folder names its bed file
//! relative to itself and reruns from any clone (spec/campaign.md, "Scenes").

use std::path::{Component, Path, PathBuf};

/// `path` made absolute with `.` and `..` taken out by its words, so that a folder not made
/// yet compares with another spelling of it (a symbolic link is not followed).
pub fn lexical(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in std::path::absolute(path)
        .unwrap_or_else(|_| path.to_path_buf())
        .components()
    {
        match part {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            part => out.push(part),
        }
    }
    out
}

/// `target` spelled relative to the folder `dir`, both taken by [`lexical`]: the `..` up
/// to their common ancestor, then the rest of `target`. With no common root (another
/// drive), `target` itself, absolute.
pub fn relative_to(target: &Path, dir: &Path) -> PathBuf {
    let (target, dir) = (lexical(target), lexical(dir));
    let t: Vec<Component> = target.components().collect();
    let d: Vec<Component> = dir.components().collect();
    let common = t.iter().zip(&d).take_while(|(a, b)| a == b).count();
    if common == 0 {
        return target;
    }
    let mut out: PathBuf = d[common..].iter().map(|_| Component::ParentDir).collect();
    out.extend(&t[common..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths_worked_by_hand() {
        let cases = [
            // (target, dir, expected): up two folders, then down.
            (
                "/w/main/scenes/beds/b.csv",
                "/w/main/fig/out/runs/r",
                "../../../../scenes/beds/b.csv",
            ),
            // the target's own `..` taken out first (a campaign's spelling of its bed)
            (
                "/w/main/fig/../scenes/b.csv",
                "/w/main/fig/out/runs/r",
                "../../../../scenes/b.csv",
            ),
            // the same folder, and a folder below
            ("/w/b.csv", "/w", "b.csv"),
            ("/w/a/b.csv", "/w/a/c/d", "../../b.csv"),
        ];
        for (target, dir, expected) in cases {
            let got = relative_to(Path::new(target), Path::new(dir));
            assert_eq!(got, Path::new(expected), "{target} from {dir}");
            // and it leads back to the target
            assert_eq!(
                lexical(&Path::new(dir).join(&got)),
                lexical(Path::new(target))
            );
        }
    }
}
