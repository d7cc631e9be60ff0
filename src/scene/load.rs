//! Reading a scene file: TOML syntax and type errors carry serde's span, turned into
//! `file:line:column`; range errors found later name a field path (`run.dt_s`,
//! `grains[2].diameter_m`), which [`locate`] finds in the text so they carry a line
//! and column too.

use super::file::SceneFile;
use std::fmt;
use std::path::{Path, PathBuf};

/// A scene that cannot be used: the file, where in it (when known) and why.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneError {
    pub path: PathBuf,
    pub position: Option<(usize, usize)>,
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.position {
            Some((line, column)) => write!(
                f,
                "{}:{line}:{column}: {}",
                self.path.display(),
                self.message
            ),
            None => write!(f, "{}: {}", self.path.display(), self.message),
        }
    }
}

impl std::error::Error for SceneError {}

/// A scene file's text and its parse.
#[derive(Debug, Clone)]
pub struct LoadedScene {
    pub path: PathBuf,
    pub text: String,
    pub file: SceneFile,
}

impl LoadedScene {
    /// An error about `field` (a dotted path), located in the text when possible.
    pub fn error(&self, field: &str, message: impl Into<String>) -> SceneError {
        SceneError {
            path: self.path.clone(),
            position: locate(&self.text, field),
            message: message.into(),
        }
    }

    /// A range error at its scene key.
    pub fn range_error(&self, e: crate::validate::OutOfRange) -> SceneError {
        self.error(&e.name, e.to_string())
    }

    /// A path named in the scene, relative to the scene file's folder.
    pub fn resolve(&self, relative: &str) -> PathBuf {
        self.path.parent().unwrap_or(Path::new(".")).join(relative)
    }
}

/// Reads and parses `path`.
pub fn load(path: &Path) -> Result<LoadedScene, SceneError> {
    let text = std::fs::read_to_string(path).map_err(|e| SceneError {
        path: path.to_path_buf(),
        position: None,
        message: format!("cannot read the scene file: {e}"),
    })?;
    parse(path, text)
}

/// Parses scene `text` that came from `path`.
pub fn parse(path: &Path, text: String) -> Result<LoadedScene, SceneError> {
    match toml::from_str::<SceneFile>(&text) {
        Ok(file) => Ok(LoadedScene {
            path: path.to_path_buf(),
            text,
            file,
        }),
        Err(e) => {
            let message = e.message().trim().to_string();
            // A value of the wrong type or kind: name its key and the key's unit.
            let key = e.span().and_then(|s| key_at(&text, s.start));
            let message = match key {
                Some(k) => match unit_of(&k) {
                    Some(unit) => format!("{k} ({unit}): {message}"),
                    None => format!("{k}: {message}"),
                },
                None => message,
            };
            Err(SceneError {
                path: path.to_path_buf(),
                position: e.span().map(|s| line_column(&text, s.start)),
                message,
            })
        }
    }
}

/// The dotted key of the `key = value` line holding byte `offset` ("run.duration_s",
/// "grains.diameter_m" inside `[[grains]]`); None off such a line.
fn key_at(text: &str, offset: usize) -> Option<String> {
    let start = text[..offset.min(text.len())]
        .rfind('\n')
        .map_or(0, |i| i + 1);
    let line = text[start..].lines().next()?;
    let (key, _) = line.split_once('=')?;
    let key = key.trim().trim_matches('"');
    if key.is_empty() || key.starts_with('[') || key.starts_with('#') {
        return None;
    }
    let table = text[..start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .map(|h| h.trim_matches(|c| c == '[' || c == ']').trim().to_string());
    Some(match table {
        Some(t) if !t.is_empty() => format!("{t}.{key}"),
        _ => key.to_string(),
    })
}

/// The unit a key's name ends in (`_m_s` is m/s, spec/scene.md).
pub fn unit_of(key: &str) -> Option<&'static str> {
    const UNITS: [(&str, &str); 10] = [
        ("_m_s2", "m/s²"),
        ("_m2_s", "m²/s"),
        ("_kg_m3", "kg/m³"),
        ("_rad_s", "rad/s"),
        ("_n_m", "N/m"),
        ("_m_s", "m/s"),
        ("_deg", "degrees"),
        ("_rad", "rad"),
        ("_s", "s"),
        ("_m", "m"),
    ];
    UNITS
        .iter()
        .find(|(suffix, _)| key.ends_with(suffix))
        .map(|u| u.1)
}

/// 1-based line and column of byte `offset`.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, column)
}

/// Position of the key named by `field` ("table.sub.key", "grains[3].key"): the key's
/// line inside the right table, else the table header's line; None if absent.
pub fn locate(text: &str, field: &str) -> Option<(usize, usize)> {
    let mut parts: Vec<&str> = field.split('.').collect();
    let key = parts.pop()?;
    let (table, index) = match parts.join(".") {
        t if t.ends_with(']') => {
            let open = t.find('[')?;
            (
                t[..open].to_string(),
                t[open + 1..t.len() - 1].parse::<usize>().ok(),
            )
        }
        t => (t, None),
    };
    let mut current = String::new();
    let mut array_count: Option<usize> = None;
    let mut header_line = None;
    for (n, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if let Some(name) = line.strip_prefix("[[").and_then(|l| l.split("]]").next()) {
            current = name.trim().to_string();
            if current == table {
                array_count = Some(array_count.map_or(0, |c| c + 1));
            }
        } else if let Some(name) = line.strip_prefix('[').and_then(|l| l.split(']').next()) {
            current = name.trim().to_string();
        }
        let in_table = current == table && (index.is_none() || array_count == index);
        if in_table && header_line.is_none() && line.starts_with('[') {
            header_line = Some((n + 1, raw.find('[').unwrap_or(0) + 1));
        }
        let is_key = line
            .strip_prefix(key)
            .is_some_and(|rest| rest.trim_start().starts_with('='));
        if in_table && is_key {
            return Some((n + 1, raw.find(key).unwrap_or(0) + 1));
        }
    }
    header_line
}
