//! VTK output that ParaView opens: one legacy ASCII PolyData file per frame (grain
//! centres as vertices with radius, body id, a fixed-sphere flag and velocity as point
//! data) and a `.pvd`
//! index giving each frame's simulated time; and their reader, for the snapshot figure.

use crate::engine::World;
use crate::particle::BodyKind;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Writes the sphere elements of `world` (written to a temporary file, then renamed).
pub fn write_grains(path: &Path, world: &World) -> std::io::Result<()> {
    let e = world.elements();
    let n = e.radius.len();
    let mut s = String::with_capacity(64 * n);
    s.push_str("# vtk DataFile Version 3.0\nsurfdem grains\nASCII\nDATASET POLYDATA\n");
    s.push_str(&format!("POINTS {n} double\n"));
    let bx = world.periodic_box();
    for p in &e.position {
        let u = bx.to_user(p);
        s.push_str(&format!("{} {} {}\n", u.x, u.y, u.z));
    }
    s.push_str(&format!("VERTICES {n} {}\n", 2 * n));
    for i in 0..n {
        s.push_str(&format!("1 {i}\n"));
    }
    s.push_str(&format!(
        "POINT_DATA {n}\nSCALARS radius double 1\nLOOKUP_TABLE default\n"
    ));
    for r in &e.radius {
        s.push_str(&format!("{r}\n"));
    }
    s.push_str("SCALARS body int 1\nLOOKUP_TABLE default\n");
    for b in &e.body {
        s.push_str(&format!("{b}\n"));
    }
    // 1 for the spheres fixed to the plane (seed §3.3.1), 0 for the grains.
    s.push_str("SCALARS fixed int 1\nLOOKUP_TABLE default\n");
    let kind = &world.bodies().kind;
    for b in &e.body {
        s.push_str(if kind[*b as usize] == BodyKind::Fixed {
            "1\n"
        } else {
            "0\n"
        });
    }
    s.push_str("VECTORS velocity double\n");
    for b in &e.body {
        let v = world.velocity(*b as usize);
        s.push_str(&format!("{} {} {}\n", v.x, v.y, v.z));
    }
    crate::io::write_atomic(path, s)
}

/// Writes the `.pvd` time index of the frames (time, file relative to the index).
pub fn write_index(path: &Path, frames: &[(f64, String)]) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(f, "<?xml version=\"1.0\"?>")?;
    writeln!(
        f,
        "<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>"
    )?;
    for (t, name) in frames {
        writeln!(f, "<DataSet timestep=\"{t}\" file=\"{name}\"/>")?;
    }
    writeln!(f, "</Collection>\n</VTKFile>")?;
    f.flush()
}

/// `path: e`, the reader's error.
fn at(path: &Path, e: impl std::fmt::Display) -> String {
    format!("{}: {e}", path.display())
}

/// A VTK frame as [`write_grains`] wrote it: one entry per sphere element.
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
pub fn frame_index(dir: &Path) -> Result<Vec<(f64, PathBuf)>, String> {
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
pub fn read_frame(t: f64, path: &Path) -> Result<Frame, String> {
    let text = std::fs::read_to_string(path).map_err(|e| at(path, e))?;
    let mut words = text.split_whitespace();
    let (mut centre, mut radius, mut body) = (Vec::new(), Vec::new(), Vec::new());
    let mut fixed = Vec::new();
    let number = |w: Option<&str>, field: &str| -> Result<f64, String> {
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
