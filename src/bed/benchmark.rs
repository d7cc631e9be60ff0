//! The shared benchmark beds (`../shared/benchmarks/bed-N.csv`) and the dry benchmark
//! protocol they are timed under, used by `surfdem bench --bed` and `benches/step.rs`.
//!
//! A bed file has `#` comment lines, one of them `# box (m): x 0 LX, y 0 LY, ...` (the
//! periodic box), a header `id,x,y,z,diameter` and one row per sphere (centre and
//! diameter in m). The protocol: quartz spheres (2650 kg/m³) at rest, gravity −g ẑ,
//! the plane z = 0, periodic x and y, Walton–Braun k1 = 1e5 N/m, e = 0.6, μ = 1,
//! velocity Verlet with dt = 2e-7 s.

use super::bed_file::BedFileError;
use crate::constants::QUARTZ_DENSITY;
use crate::engine::{
    Config, ContactModel, DtCheck, DtPolicy, Effects, EngineError, Stepper, World,
};
use crate::particle::ParticleSet;
use crate::validate::OutOfRange;
use nalgebra::Vector3;
use std::path::Path;

/// Time step of the protocol (s).
pub const DT: f64 = 2e-7;
/// Normal stiffness k1 (N/m), restitution and friction of the protocol.
pub const K1: f64 = 1e5;
pub const RESTITUTION: f64 = 0.6;
pub const FRICTION: f64 = 1.0;

const BOX_PREFIX: &str = "# box (m): ";
const HEADER: &str = "id,x,y,z,diameter";

/// A benchmark bed: sphere centres and diameters (m) in a periodic box.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchmarkBed {
    /// Periodic lengths in x and y (m).
    pub box_lengths: [f64; 2],
    /// (centre, diameter) of each sphere, in file order.
    pub spheres: Vec<(Vector3<f64>, f64)>,
}

/// `x 0 LX, y 0 LY` → [LX, LY], both finite and > 0.
fn parse_box(rest: &str) -> Option<[f64; 2]> {
    let f: Vec<&str> = rest.split([' ', ',']).filter(|s| !s.is_empty()).collect();
    if f.len() < 6 || f[0] != "x" || f[3] != "y" {
        return None;
    }
    let num = |s: &str| s.parse::<f64>().ok().filter(|v| v.is_finite());
    let (x0, lx, y0, ly) = (num(f[1])?, num(f[2])?, num(f[4])?, num(f[5])?);
    (x0 == 0.0 && y0 == 0.0 && lx > 0.0 && ly > 0.0).then_some([lx, ly])
}

/// Reads a benchmark bed file.
pub fn read(path: &Path) -> Result<BenchmarkBed, BedFileError> {
    let p = path.to_path_buf();
    let text = std::fs::read_to_string(path).map_err(|e| BedFileError::Unreadable {
        path: p.clone(),
        reason: e.to_string(),
    })?;
    let bad = |line: usize, reason: String| BedFileError::BadRow {
        path: p.clone(),
        line,
        reason,
    };
    let mut box_lengths = None;
    let mut spheres = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let (n, line) = (k + 1, line.trim());
        if let Some(rest) = line.strip_prefix(BOX_PREFIX) {
            let lengths = parse_box(rest).ok_or_else(|| {
                bad(
                    n,
                    "the box must read `# box (m): x 0 LX, y 0 LY` with LX, LY > 0".into(),
                )
            })?;
            box_lengths = Some(lengths);
        } else if line.starts_with('#') || line == HEADER || line.is_empty() {
            continue;
        } else {
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if fields.len() != 5 {
                return Err(bad(
                    n,
                    format!(
                        "{} comma-separated fields: allowed 5 ({HEADER})",
                        fields.len()
                    ),
                ));
            }
            let mut v = [0.0; 4];
            for (slot, (name, field)) in v
                .iter_mut()
                .zip(["x", "y", "z", "diameter"].iter().zip(&fields[1..]))
            {
                *slot = field
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| bad(n, format!("{name} = {field:?} is not a finite number")))?;
            }
            if v[3] <= 0.0 {
                return Err(bad(n, OutOfRange::new("diameter", v[3], "> 0").to_string()));
            }
            spheres.push((Vector3::new(v[0], v[1], v[2]), v[3]));
        }
    }
    let box_lengths = box_lengths.ok_or_else(|| BedFileError::Unreadable {
        path: p.clone(),
        reason: format!("no `{BOX_PREFIX}x 0 LX, y 0 LY` line"),
    })?;
    if spheres.is_empty() {
        return Err(BedFileError::Empty { path: p });
    }
    Ok(BenchmarkBed {
        box_lengths,
        spheres,
    })
}

impl BenchmarkBed {
    /// The world of the dry protocol: every sphere a mobile quartz grain at rest.
    pub fn world(&self) -> Result<World, EngineError> {
        let mut p = ParticleSet::new();
        let z = Vector3::zeros();
        for &(centre, diameter) in &self.spheres {
            p.add_sphere(centre, z, z, 0.5 * diameter, QUARTZ_DENSITY)?;
        }
        let config = Config {
            dt: DT,
            stepper: Stepper::VelocityVerlet,
            effects: Effects::default(), // gravity −g ẑ, contacts, plane, rotation
            contact: ContactModel::new(K1, RESTITUTION, FRICTION)?,
            box_lengths: self.box_lengths,
            skin: None,
            dt_check: DtCheck {
                policy: DtPolicy::Refuse,
                ..DtCheck::default()
            },
        };
        World::new(config, p)
    }
}
