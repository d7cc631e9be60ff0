//! Initial placement of a generated bed (seed §3.3.1): fixed spheres resting on the
//! plane z = 0 on a rectangular grid, and mobile grains on a regular cubic lattice
//! above them, one grain per cell, with a small seeded jitter that breaks the
//! lattice's symmetry without creating overlaps.

use crate::validate::OutOfRange;
use nalgebra::Vector3;
use rand::RngExt;
use rand_pcg::Pcg64;

/// Fixed spheres on the bottom plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedLayer {
    /// Diameter (m).
    pub diameter: f64,
    /// Grid spacing along x and y (m); a spacing ≥ the box length gives one row.
    pub spacing: [f64; 2],
}

/// Centres of the fixed spheres (touching z = 0) for a box `lx` × `ly`.
pub fn fixed_centres(
    layer: &FixedLayer,
    lx: f64,
    ly: f64,
) -> Result<Vec<Vector3<f64>>, OutOfRange> {
    let r = 0.5 * layer.diameter;
    if !(layer.diameter.is_finite() && layer.diameter > 0.0) {
        return Err(OutOfRange::new(
            "bed.fixed.diameter_m",
            layer.diameter,
            "finite and > 0 m",
        ));
    }
    let mut counts = [0usize; 2];
    for (c, (name, s, l)) in [
        ("spacing_x_m", layer.spacing[0], lx),
        ("spacing_y_m", layer.spacing[1], ly),
    ]
    .into_iter()
    .enumerate()
    {
        if !(s.is_finite() && s >= layer.diameter) {
            return Err(OutOfRange::new(
                format!("bed.fixed.{name}"),
                s,
                format!(">= the fixed diameter {} m", layer.diameter),
            ));
        }
        counts[c] = ((l / s).floor() as usize).max(1);
    }
    let (sx, sy) = (lx / counts[0] as f64, ly / counts[1] as f64);
    let mut centres = Vec::with_capacity(counts[0] * counts[1]);
    for i in 0..counts[0] {
        for j in 0..counts[1] {
            centres.push(Vector3::new(
                (i as f64 + 0.5) * sx,
                (j as f64 + 0.5) * sy,
                r,
            ));
        }
    }
    Ok(centres)
}

/// A cubic lattice for grains of diameter ≤ `d_max` (m): spacing d_max (1 + gap);
/// each centre is moved by up to ± jitter·gap·d_max/2 in x and y (jitter in [0, 1]),
/// so neighbours stay at least d_max apart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lattice {
    pub d_max: f64,
    pub gap: f64,
    pub jitter: f64,
}

/// Centres for `n` grains on `lattice`, filling the box `lx` × `ly` layer by layer
/// from height `z_base` (m).
pub fn lattice_centres(
    lattice: &Lattice,
    n: usize,
    [lx, ly]: [f64; 2],
    z_base: f64,
    rng: &mut Pcg64,
) -> Result<Vec<Vector3<f64>>, OutOfRange> {
    let Lattice { d_max, gap, jitter } = *lattice;
    if !(gap.is_finite() && gap > 0.0) {
        return Err(OutOfRange::new(
            "bed.lattice_gap",
            gap,
            "finite and > 0 (fraction of the largest diameter)",
        ));
    }
    if !(0.0..=1.0).contains(&jitter) {
        return Err(OutOfRange::new("bed.lattice_jitter", jitter, "[0, 1]"));
    }
    let s = d_max * (1.0 + gap);
    let (nx, ny) = ((lx / s).floor() as usize, (ly / s).floor() as usize);
    if nx == 0 || ny == 0 {
        return Err(OutOfRange::new(
            "domain.lx_m / domain.ly_m",
            format!("{lx} x {ly}"),
            format!(">= one lattice cell of {s} m (largest diameter x (1 + lattice_gap))"),
        ));
    }
    let (sx, sy) = (lx / nx as f64, ly / ny as f64);
    let wobble = 0.5 * jitter * gap * d_max;
    let mut centres = Vec::with_capacity(n);
    for k in 0..n {
        let (layer, cell) = (k / (nx * ny), k % (nx * ny));
        let (i, j) = (cell / ny, cell % ny);
        let dx = wobble * (2.0 * rng.random::<f64>() - 1.0);
        let dy = wobble * (2.0 * rng.random::<f64>() - 1.0);
        centres.push(Vector3::new(
            (i as f64 + 0.5) * sx + dx,
            (j as f64 + 0.5) * sy + dy,
            z_base + (layer as f64 + 0.5) * s,
        ));
    }
    Ok(centres)
}
