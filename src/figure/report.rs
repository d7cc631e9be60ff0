//! The tables VALIDATION.md quotes: each between a line `<!-- begin PATH -->` and a line
//! `<!-- end PATH -->`, PATH from the report's folder (the repository root). [`paste`]
//! writes each file's text in; [`stale`] names the blocks that differ from their file, which
//! is how a test tells a hand-edited table (spec/figures.md).

use super::FigureError;
use std::path::Path;

/// One quoted table: the file it names and the text between its two lines.
#[derive(Debug, PartialEq, Eq)]
pub struct Block {
    pub path: String,
    pub text: String,
}

fn marker<'a>(line: &'a str, word: &str) -> Option<&'a str> {
    line.strip_prefix("<!-- ")?
        .strip_suffix(" -->")?
        .strip_prefix(word)?
        .strip_prefix(' ')
}

/// The report's blocks in order. An unclosed block, a block inside another, or an end that
/// names another path is an error naming the line.
pub fn blocks(report: &str) -> Result<Vec<Block>, String> {
    let mut out = Vec::new();
    let mut open: Option<(usize, Block)> = None;
    for (k, line) in report.lines().enumerate() {
        if let Some(path) = marker(line, "begin") {
            if let Some((at, b)) = &open {
                return Err(format!(
                    "line {}: a block begins inside {:?} (line {})",
                    k + 1,
                    b.path,
                    at + 1
                ));
            }
            let block = Block {
                path: path.to_string(),
                text: String::new(),
            };
            open = Some((k, block));
        } else if let Some(path) = marker(line, "end") {
            match open.take() {
                Some((_, b)) if b.path == path => out.push(b),
                Some((at, b)) => {
                    return Err(format!(
                        "line {}: the end of {path:?} closes {:?} (line {})",
                        k + 1,
                        b.path,
                        at + 1
                    ))
                }
                None => return Err(format!("line {}: the end of {path:?} has no begin", k + 1)),
            }
        } else if let Some((_, b)) = &mut open {
            b.text.push_str(line);
            b.text.push('\n');
        }
    }
    match open {
        Some((at, b)) => Err(format!("line {}: {:?} is never ended", at + 1, b.path)),
        None => Ok(out),
    }
}

/// The text of the file a block names: under `root`, the report's folder.
fn read_under(root: &Path) -> impl Fn(&str) -> Result<String, String> + '_ {
    move |path| {
        std::fs::read_to_string(root.join(path))
            .map_err(|e| format!("{}: {e}", root.join(path).display()))
    }
}

/// The report with every block's text replaced by `read(PATH)`.
pub fn paste(
    report: &str,
    read: impl Fn(&str) -> Result<String, String>,
) -> Result<String, String> {
    blocks(report)?;
    let mut out = String::with_capacity(report.len());
    let mut inside = false;
    for line in report.lines() {
        if marker(line, "end").is_some() {
            inside = false;
        }
        if !inside {
            out.push_str(line);
            out.push('\n');
        }
        if let Some(path) = marker(line, "begin") {
            let text = read(path)?;
            out.push_str(&text);
            if !text.is_empty() && !text.ends_with('\n') {
                out.push('\n');
            }
            inside = true;
        }
    }
    Ok(out)
}

/// The paths of the blocks whose text differs from `read(PATH)` (an unreadable file counts).
pub fn stale(
    report: &str,
    read: impl Fn(&str) -> Result<String, String>,
) -> Result<Vec<String>, String> {
    Ok(blocks(report)?
        .into_iter()
        .filter(|b| read(&b.path).ok().as_deref() != Some(&b.text))
        .map(|b| b.path)
        .collect())
}

/// The stale blocks of the report file `path` (its folder is the root).
pub fn stale_in_file(path: &Path) -> Result<Vec<String>, FigureError> {
    let err = |m: String| FigureError::Runs {
        file: path.display().to_string(),
        message: m,
    };
    let root = path.parent().unwrap_or(Path::new("."));
    let text = std::fs::read_to_string(path).map_err(|e| err(e.to_string()))?;
    stale(&text, read_under(root)).map_err(err)
}

/// Pastes every block of the report file `path` (its folder is the root) in place.
pub fn paste_file(path: &Path) -> Result<(), FigureError> {
    let err = |m: String| FigureError::Write {
        file: path.display().to_string(),
        message: m,
    };
    let root = path.parent().unwrap_or(Path::new("."));
    let text = std::fs::read_to_string(path).map_err(|e| err(e.to_string()))?;
    let pasted = paste(&text, read_under(root)).map_err(err)?;
    crate::io::write_atomic(path, pasted).map_err(|e| err(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_are_read_between_their_lines() {
        let report = "a\n<!-- begin t/x.md -->\n| 1 |\n<!-- end t/x.md -->\nb\n";
        assert_eq!(
            blocks(report).unwrap(),
            vec![Block {
                path: "t/x.md".into(),
                text: "| 1 |\n".into()
            }]
        );
        assert!(blocks("<!-- begin a -->\n")
            .unwrap_err()
            .contains("never ended"));
        assert!(blocks("<!-- begin a -->\n<!-- end b -->\n")
            .unwrap_err()
            .contains("closes"));
        assert!(blocks("<!-- end b -->\n").unwrap_err().contains("no begin"));
    }

    #[test]
    fn paste_replaces_the_text_and_stale_names_the_edited_block() {
        let read = |p: &str| match p {
            "x.md" => Ok("| new |\n".to_string()),
            _ => Err(format!("{p}: no such file")),
        };
        let report = "a\n<!-- begin x.md -->\n| old |\n| old |\n<!-- end x.md -->\nb\n";
        assert_eq!(stale(report, read).unwrap(), vec!["x.md".to_string()]);
        let pasted = paste(report, read).unwrap();
        assert_eq!(
            pasted,
            "a\n<!-- begin x.md -->\n| new |\n<!-- end x.md -->\nb\n"
        );
        assert!(stale(&pasted, read).unwrap().is_empty());
        assert!(paste("<!-- begin y.md -->\n<!-- end y.md -->\n", read).is_err());
    }
}
