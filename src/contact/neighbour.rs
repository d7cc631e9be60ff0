//! Neighbour search: a cell list (periodic in x and y) building a Verlet pair list.
//!
//! Cells are at least `2 r_max + skin` wide, so every pair closer than r_i + r_j + skin
//! lies in the same or an adjacent cell. The list is rebuilt when some element has
//! moved more than skin/2 since the last build: then no pair can have come into
//! contact unseen. Stencil cells are de-duplicated, so boxes of two cells per axis do
//! not double count; fewer than two cells per periodic axis is refused (the minimum
//! image would no longer be unique). Pairs of the same body (composite companions) and
//! pairs of two fixed spheres are never listed.

use super::periodic::PeriodicBox;
use super::{check_range, ContactError};
use crate::particle::{BodyKind, Elements};
use nalgebra::Vector3;

/// Cell list + Verlet list with reusable buffers (no allocation once warmed up).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct NeighbourSearch {
    /// Verlet skin (m).
    pub skin: f64,
    cutoff: f64,
    ncx: usize,
    ncy: usize,
    wx: f64,
    wy: f64,
    cell_start: Vec<u32>,
    cell_items: Vec<u32>,
    cell_of: Vec<u32>,
    fill: Vec<u32>,
    reference: Vec<Vector3<f64>>,
    /// The current candidate pairs (i < j), sorted.
    pub pairs: Vec<(u32, u32)>,
    /// Number of builds so far.
    pub builds: u64,
}

/// Distinct indices among c−1, c, c+1 (periodic with `n` cells, or clipped if not periodic).
fn stencil(c: usize, n: usize, periodic: bool) -> ([usize; 3], usize) {
    let mut out = [c; 3];
    let mut len = 1;
    let cands = if periodic {
        [(c + n - 1) % n, (c + 1) % n]
    } else {
        [c.wrapping_sub(1), c + 1]
    };
    for k in cands {
        if k < n && !out[..len].contains(&k) {
            out[len] = k;
            len += 1;
        }
    }
    (out, len)
}

// Cell arrays, reference positions and the pair list.
crate::memory::heap_bytes_of_fields!(NeighbourSearch: cell_start, cell_items, cell_of, fill,
    reference, pairs);

/// The grid's bounds (memory: 4 bytes a cell): cells a side in x and y, and cells in
/// all (layers beyond share the top one). Sand beds use a few to a few hundred a side
/// and tens of layers; the bounds only act on scenes at the edge of the scene ranges
/// (spec/scene.md), e.g. 1 µm grains in a 1 m box.
pub const MAX_CELLS_PER_AXIS: usize = 3000;
pub const MAX_CELLS: usize = 10_000_000;

impl NeighbourSearch {
    /// Search for elements up to `max_radius` (m) with Verlet `skin` (m) in `bx`.
    pub fn new(bx: &PeriodicBox, max_radius: f64, skin: f64) -> Result<Self, ContactError> {
        let r = check_range("max radius", max_radius, 0.0, f64::MAX, false, "> 0 m")?;
        let skin = check_range("skin", skin, 0.0, f64::MAX, false, "> 0 m")?;
        let cutoff = 2.0 * r + skin;
        // Cells of at least the cutoff, at most MAX_CELLS_PER_AXIS a side (wider cells
        // are still correct: the stencil covers the cutoff).
        let cells = |l: f64| ((l / cutoff).floor() as usize).min(MAX_CELLS_PER_AXIS);
        let (ncx, ncy) = (cells(bx.x.length), cells(bx.y.length));
        for (axis, n, l) in [("x", ncx, bx.x.length), ("y", ncy, bx.y.length)] {
            if n < 2 {
                return Err(ContactError::BoxTooSmall {
                    axis,
                    length: l,
                    cell: cutoff,
                });
            }
        }
        Ok(Self {
            skin,
            cutoff,
            ncx,
            ncy,
            wx: bx.x.length / ncx as f64,
            wy: bx.y.length / ncy as f64,
            cell_start: Vec::new(),
            cell_items: Vec::new(),
            cell_of: Vec::new(),
            fill: Vec::new(),
            reference: Vec::new(),
            pairs: Vec::new(),
            builds: 0,
        })
    }

    /// Makes the next `needs_rebuild` true.
    pub fn invalidate(&mut self) {
        self.reference.clear();
    }

    /// True if some element moved more than skin/2 since the last build (or never built).
    pub fn needs_rebuild(&self, pos: &[Vector3<f64>], bx: &PeriodicBox) -> bool {
        if self.reference.len() != pos.len() {
            return true;
        }
        let lim2 = 0.25 * self.skin * self.skin;
        pos.iter()
            .zip(&self.reference)
            .any(|(p, r)| bx.separation(r, p).norm_squared() > lim2)
    }

    /// Rebuilds `pairs` from the element positions (stored coordinates).
    pub fn build(&mut self, elements: &Elements, kinds: &[BodyKind], bx: &PeriodicBox) {
        let pos = &elements.position;
        let n = pos.len();
        self.builds += 1;
        self.pairs.clear();
        self.reference.clear();
        self.reference.extend_from_slice(pos);
        if n == 0 {
            return;
        }
        let (zmin, zmax) = pos.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| {
            (lo.min(p.z), hi.max(p.z))
        });
        // Far-flung grains share the top layer: still correct, only slower.
        // Saturating: a non-finite or far-flung z (a run about to be stopped by its guard,
        // spec/run.md) must not overflow the cell count.
        let ncz = (((zmax - zmin) / self.cutoff).floor() as usize)
            .saturating_add(1)
            .min(n + 1)
            .min((MAX_CELLS / (self.ncx * self.ncy)).max(1));
        let ncells = self.ncx * self.ncy * ncz;
        let cell = |p: &Vector3<f64>| -> (usize, usize, usize) {
            // Composite elements may sit up to a radius outside [0, L): wrap them first.
            let ux = bx.x.to_user(p.x).rem_euclid(bx.x.length);
            let uy = bx.y.to_user(p.y).rem_euclid(bx.y.length);
            let cx = ((ux / self.wx) as usize).min(self.ncx - 1);
            let cy = ((uy / self.wy) as usize).min(self.ncy - 1);
            let cz = (((p.z - zmin) / self.cutoff) as usize).min(ncz - 1);
            (cx, cy, cz)
        };
        let index = |(cx, cy, cz): (usize, usize, usize)| (cz * self.ncy + cy) * self.ncx + cx;
        // Counting sort of elements into cells.
        self.cell_start.clear();
        self.cell_start.resize(ncells + 1, 0);
        self.cell_of.clear();
        for p in pos {
            let c = index(cell(p));
            self.cell_of.push(c as u32);
            self.cell_start[c + 1] += 1;
        }
        for c in 0..ncells {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.cell_items.clear();
        self.cell_items.resize(n, 0);
        self.fill.clear();
        self.fill.extend_from_slice(&self.cell_start);
        for (e, &c) in self.cell_of.iter().enumerate() {
            let slot = &mut self.fill[c as usize];
            self.cell_items[*slot as usize] = e as u32;
            *slot += 1;
        }
        for i in 0..n {
            let (cx, cy, cz) = cell(&pos[i]);
            let bi = elements.body[i] as usize;
            let fixed_i = kinds[bi] == BodyKind::Fixed;
            let ri = elements.radius[i];
            let (sx, nx) = stencil(cx, self.ncx, true);
            let (sy, ny) = stencil(cy, self.ncy, true);
            let (sz, nz) = stencil(cz, ncz, false);
            for &z in &sz[..nz] {
                for &y in &sy[..ny] {
                    for &x in &sx[..nx] {
                        let c = index((x, y, z));
                        let (a, b) = (self.cell_start[c] as usize, self.cell_start[c + 1] as usize);
                        for &j in &self.cell_items[a..b] {
                            let ju = j as usize;
                            if ju <= i {
                                continue;
                            }
                            let bj = elements.body[ju] as usize;
                            if bj == bi || (fixed_i && kinds[bj] == BodyKind::Fixed) {
                                continue;
                            }
                            let reach = ri + elements.radius[ju] + self.skin;
                            if bx.separation(&pos[i], &pos[ju]).norm_squared() < reach * reach {
                                self.pairs.push((i as u32, j));
                            }
                        }
                    }
                }
            }
        }
        self.pairs.sort_unstable();
    }
}
