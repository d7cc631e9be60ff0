//! Saved beds: one CSV row per body. A bed of spheres is `kind,diameter_m,x_m,y_m,z_m` with
//! kind `mobile` or `fixed`. A bed with composites (seed §5.2) adds six columns,
//! `kind,diameter_m,x_m,y_m,z_m,ratio,gamma2_rad,q_w,q_x,q_y,q_z`: a `composite` row gives
//! its larger ball's diameter 2 R1, its centre of mass, R2:R1, γ2 and its orientation as
//! the unit quaternion body → space (body z the axis); sphere rows leave the six empty.
//! `surfdem settle` writes one; a scene's `[bed] file = ...` reads it back (grains start at
//! rest). Numbers are written with Rust's shortest round-trip formatting, so a bed reloads
//! bit for bit, composites' shapes and orientations included.

use crate::shape::composite::Composite;
use crate::validate::OutOfRange;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use std::io::Write;
use std::path::{Path, PathBuf};

/// One body of a saved bed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BedBody {
    pub fixed: bool,
    /// A sphere's diameter; a composite's larger ball's, 2 R1 (m).
    pub diameter: f64,
    /// The centre (of mass, for a composite) (m).
    pub centre: Vector3<f64>,
    /// A composite's shape and orientation; None for a sphere.
    pub composite: Option<BedComposite>,
}

/// A composite of a bed file: its shape (R1 = the row's diameter / 2) and orientation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BedComposite {
    /// R2:R1 as given to [`Composite::new`] (R2 = ratio R1; R2/R1 need not give it back
    /// bit for bit, so it is kept).
    pub ratio: f64,
    pub shape: Composite,
    /// Body → space.
    pub orientation: UnitQuaternion<f64>,
}

/// A bed file that cannot be read.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum BedFileError {
    #[error("{path}: cannot read the bed file: {reason}")]
    Unreadable { path: PathBuf, reason: String },
    #[error("{path}: line {line}: {reason}")]
    BadRow {
        path: PathBuf,
        line: usize,
        reason: String,
    },
    #[error("{path}: the bed file has no spheres")]
    Empty { path: PathBuf },
}

const HEADER: &str = "kind,diameter_m,x_m,y_m,z_m";
/// The columns a composite row adds.
const COMPOSITE_COLUMNS: [&str; 6] = ["ratio", "gamma2_rad", "q_w", "q_x", "q_y", "q_z"];

/// How far |q| of a composite's orientation may be from 1: a few ulps of the engine's
/// normalised quaternions, far below any rotation a hand-written file would mean.
const UNIT_TOLERANCE: f64 = 1e-12;

/// Writes `bodies` as CSV to `out` (f64 in Rust's shortest round-trip form), with the
/// composite columns only if a body is a composite.
pub fn write(out: &mut impl Write, bodies: &[BedBody]) -> std::io::Result<()> {
    let composites = bodies.iter().any(|b| b.composite.is_some());
    let mut w = csv::Writer::from_writer(out);
    let mut header: Vec<&str> = HEADER.split(',').collect();
    if composites {
        header.extend(COMPOSITE_COLUMNS);
    }
    w.write_record(&header)?;
    for b in bodies {
        let kind = match (b.fixed, b.composite.is_some()) {
            (_, true) => "composite",
            (true, false) => "fixed",
            (false, false) => "mobile",
        };
        let c = b.centre;
        let mut row: Vec<String> = std::iter::once(kind.to_string())
            .chain([b.diameter, c.x, c.y, c.z].map(|v| v.to_string()))
            .collect();
        match b.composite {
            Some(k) => {
                let q = k.orientation.quaternion();
                let numbers = [k.ratio, k.shape.gamma2, q.w, q.i, q.j, q.k];
                row.extend(numbers.map(|v| v.to_string()));
            }
            None if composites => row.extend(COMPOSITE_COLUMNS.map(|_| String::new())),
            None => {}
        }
        w.write_record(&row)?;
    }
    w.flush()
}

/// Reads a bed file written by [`write`].
pub fn read(path: &Path) -> Result<Vec<BedBody>, BedFileError> {
    let unreadable = |reason: String| BedFileError::Unreadable {
        path: path.to_path_buf(),
        reason,
    };
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| unreadable(e.to_string()))?;
    let header = reader.headers().map_err(|e| unreadable(e.to_string()))?;
    let header = header.iter().collect::<Vec<_>>().join(",");
    let composite_header = format!("{HEADER},{}", COMPOSITE_COLUMNS.join(","));
    let composites = header == composite_header;
    if header != HEADER && !composites {
        return Err(unreadable(format!(
            "the header must be {HEADER} (spheres) or {composite_header} (with composites)"
        )));
    }
    let mut bodies = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| unreadable(e.to_string()))?;
        let line = record.position().map_or(0, |p| p.line() as usize);
        let bad = |reason: String| BedFileError::BadRow {
            path: path.to_path_buf(),
            line,
            reason,
        };
        let number = |k: usize, name: &str| {
            let field = &record[k];
            field
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad(format!("{name} = {field:?} is not a finite number")))
        };
        let (fixed, composite) = match &record[0] {
            "fixed" => (true, false),
            "mobile" => (false, false),
            "composite" if composites => (false, true),
            other => {
                let allowed = if composites {
                    "mobile, fixed or composite"
                } else {
                    "mobile or fixed (composite needs the composite columns)"
                };
                return Err(bad(format!("kind = {other:?}: allowed {allowed}")));
            }
        };
        let mut v = [0.0; 4];
        for (k, name) in ["diameter_m", "x_m", "y_m", "z_m"].iter().enumerate() {
            v[k] = number(k + 1, name)?;
        }
        if v[0] <= 0.0 {
            return Err(bad(OutOfRange::new("diameter_m", v[0], "> 0").to_string()));
        }
        let extra = 5..5 + COMPOSITE_COLUMNS.len();
        let composite = if composite {
            let mut c = [0.0; 6];
            for (k, name) in extra.zip(COMPOSITE_COLUMNS) {
                c[k - 5] = number(k, name)?;
            }
            let q = Quaternion::new(c[2], c[3], c[4], c[5]);
            if (q.norm() - 1.0).abs() > UNIT_TOLERANCE {
                return Err(bad(format!(
                    "the orientation q = ({}, {}, {}, {}) has |q| = {}: it must be a unit quaternion (within {UNIT_TOLERANCE:e})",
                    c[2], c[3], c[4], c[5], q.norm()
                )));
            }
            Some(BedComposite {
                ratio: c[0],
                shape: Composite::new(0.5 * v[0], c[0], c[1])
                    .map_err(|e| bad(format!("composite: {e}")))?,
                orientation: UnitQuaternion::new_unchecked(q),
            })
        } else {
            if composites && extra.clone().any(|k| !record[k].is_empty()) {
                return Err(bad(format!(
                    "a {} sphere leaves {} empty",
                    &record[0],
                    COMPOSITE_COLUMNS.join(", ")
                )));
            }
            None
        };
        bodies.push(BedBody {
            fixed,
            diameter: v[0],
            centre: Vector3::new(v[1], v[2], v[3]),
            composite,
        });
    }
    if bodies.is_empty() {
        return Err(BedFileError::Empty {
            path: path.to_path_buf(),
        });
    }
    Ok(bodies)
}
