//! Reading what the figures draw: CSV columns, the scene copy of a run folder (wave
//! period, box length), fluid profiles and VTK grain frames. Every failure names the file
//! and the field.

use super::super::CliError;
use std::path::{Path, PathBuf};

fn at(path: &Path, e: impl std::fmt::Display) -> CliError {
    CliError(format!("{}: {e}", path.display()))
}

/// Columns of a CSV file, by header name ([`crate::io::columns::read`]).
pub fn read_columns(path: &Path, names: &[&str]) -> Result<Vec<Vec<f64>>, CliError> {
    crate::io::columns::read(path, names).map_err(CliError)
}

/// The scene copy `surfdem run` leaves in its folder (`scene.toml`), if readable.
fn scene(dir: &Path) -> Option<toml::Table> {
    let text = std::fs::read_to_string(dir.join("scene.toml")).ok()?;
    text.parse::<toml::Table>().ok()
}

/// The wave period (s) of the run's forcing: the `period_s` of its `[forcing.*]` table;
/// `None` for forcing without one (steady, time series) or without a scene copy.
pub fn wave_period(dir: &Path) -> Option<f64> {
    let forcing = scene(dir)?.get("forcing")?.as_table()?.clone();
    forcing.values().find_map(|v| {
        let p = v.as_table()?.get("period_s")?;
        p.as_float().or_else(|| p.as_integer().map(|i| i as f64))
    })
}

/// `domain.lx_m` of the run's scene copy.
pub fn box_length(dir: &Path) -> Option<f64> {
    let domain = scene(dir)?.get("domain")?.as_table()?.clone();
    let v = domain.get("lx_m")?;
    v.as_float().or_else(|| v.as_integer().map(|i| i as f64))
}

/// The fluid column at one output time.
pub struct Profile {
    pub t: f64,
    /// Slab centres (m).
    pub z: Vec<f64>,
    pub u: Vec<f64>,
    pub concentration: Vec<f64>,
}

/// Every profile of profiles.csv, in time order.
pub fn profiles(path: &Path) -> Result<Vec<Profile>, CliError> {
    let c = read_columns(path, &["t_s", "z_m", "u_fluid_m_s", "concentration"])?;
    let mut out: Vec<Profile> = Vec::new();
    for (((&t, &z), &u), &n) in c[0].iter().zip(&c[1]).zip(&c[2]).zip(&c[3]) {
        if out.last().is_none_or(|p| p.t != t) {
            out.push(Profile {
                t,
                z: Vec::new(),
                u: Vec::new(),
                concentration: Vec::new(),
            });
        }
        let p = out.last_mut().expect("pushed above");
        p.z.push(z);
        p.u.push(u);
        p.concentration.push(n);
    }
    Ok(out)
}

/// A VTK frame written by `surfdem run --vtk`: one entry per sphere element.
pub struct Frame {
    pub t: f64,
    pub file: PathBuf,
    /// Element centres (m), radii (m) and the body each belongs to.
    pub centre: Vec<[f64; 3]>,
    pub radius: Vec<f64>,
    pub body: Vec<usize>,
    /// Whether each element belongs to a sphere fixed to the plane (all false when the
    /// frame has no `fixed` field).
    pub fixed: Vec<bool>,
}

/// The frames of `grains.pvd`: (time, file), in the index's order.
pub fn frame_index(dir: &Path) -> Result<Vec<(f64, PathBuf)>, CliError> {
    let pvd = dir.join("grains.pvd");
    let text = std::fs::read_to_string(&pvd).map_err(|e| {
        at(
            &pvd,
            format!("{e}: no VTK frames to draw a snapshot from (run with --vtk and [run] trace_interval_s)"),
        )
    })?;
    let attr = |line: &str, name: &str| -> Option<String> {
        let start = line.find(&format!("{name}=\""))? + name.len() + 2;
        let len = line[start..].find('"')?;
        Some(line[start..start + len].to_string())
    };
    let mut frames = Vec::new();
    for line in text.lines().filter(|l| l.contains("<DataSet")) {
        let t = attr(line, "timestep").and_then(|t| t.parse::<f64>().ok());
        let (Some(t), Some(file)) = (t, attr(line, "file")) else {
            return Err(at(
                &pvd,
                format!("DataSet without timestep or file: {line}"),
            ));
        };
        frames.push((t, dir.join(file)));
    }
    if frames.is_empty() {
        return Err(at(&pvd, "no DataSet: no frames written yet"));
    }
    Ok(frames)
}

/// Reads one legacy-ASCII VTK frame (POINTS, then the point data `radius`, `body` and
/// `fixed`).
pub fn frame(t: f64, path: &Path) -> Result<Frame, CliError> {
    let text = std::fs::read_to_string(path).map_err(|e| at(path, e))?;
    let mut words = text.split_whitespace();
    let (mut centre, mut radius, mut body) = (Vec::new(), Vec::new(), Vec::new());
    let mut fixed = Vec::new();
    let number = |w: Option<&str>, field: &str| -> Result<f64, CliError> {
        w.and_then(|w| w.parse::<f64>().ok())
            .ok_or_else(|| at(path, format!("{field}: expected a number, found {w:?}")))
    };
    while let Some(w) = words.next() {
        match w {
            "POINTS" => {
                let n = number(words.next(), "POINTS")? as usize;
                words.next(); // the value type
                for _ in 0..n {
                    let mut p = [0.0; 3];
                    for c in &mut p {
                        *c = number(words.next(), "POINTS")?;
                    }
                    centre.push(p);
                }
            }
            "SCALARS" => {
                let name = words.next().unwrap_or_default().to_string();
                // type, optional component count, then LOOKUP_TABLE name
                for w in words.by_ref() {
                    if w == "LOOKUP_TABLE" {
                        break;
                    }
                }
                words.next();
                let n = centre.len();
                let mut values = Vec::with_capacity(n);
                for _ in 0..n {
                    values.push(number(words.next(), &name)?);
                }
                match name.as_str() {
                    "radius" => radius = values,
                    "body" => body = values.iter().map(|&b| b as usize).collect(),
                    "fixed" => fixed = values.iter().map(|&f| f != 0.0).collect(),
                    _ => {}
                }
            }
            _ => {}
        }
    }
    if centre.is_empty() {
        return Err(at(path, "POINTS: no grain in the frame"));
    }
    if radius.len() != centre.len() {
        return Err(at(path, "SCALARS radius: missing (one radius per point)"));
    }
    if body.len() != centre.len() {
        body = (0..centre.len()).collect();
    }
    if fixed.len() != centre.len() {
        fixed = vec![false; centre.len()];
    }
    Ok(Frame {
        t,
        file: path.to_path_buf(),
        centre,
        radius,
        body,
        fixed,
    })
}
