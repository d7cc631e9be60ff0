//! A scene's bodies: explicit `[[grains]]`, a generated lattice bed (settled by the run)
//! or a saved bed file, checked for range and overlap, and their particle set
//! (spec/scene.md, spec/bed.md).

use super::file::*;
use super::limits::within;
use super::load::{LoadedScene, SceneError};
use crate::bed::bed_file::{self, BedBody};
use crate::bed::distribution::SizeDistribution;
use crate::bed::lattice::{fixed_centres, lattice_centres, FixedLayer, Lattice};
use crate::particle::ParticleSet;
use crate::shape::composite::Composite;
use crate::validate::OutOfRange;
use nalgebra::{Unit, UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_pcg::Pcg64;

/// One body of the initial state.
#[derive(Debug, Clone, PartialEq)]
pub enum BodySpec {
    Sphere {
        fixed: bool,
        diameter: f64,
        position: Vector3<f64>,
        velocity: Vector3<f64>,
        omega: Vector3<f64>,
    },
    Composite(CompositeSpec),
}

/// A composite grain of the initial state: its shape and its state at t = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct CompositeSpec {
    pub shape: Composite,
    /// R2:R1 as the shape was made from (kept for a bed file, `BedComposite::ratio`).
    pub ratio: f64,
    pub position: Vector3<f64>,
    pub velocity: Vector3<f64>,
    pub omega: Vector3<f64>,
    pub orientation: UnitQuaternion<f64>,
}

/// Explicit grains plus the bed; the settle phase if the bed is generated.
pub(super) fn bodies(
    s: &LoadedScene,
    f: &SceneFile,
    box_lengths: [f64; 2],
) -> Result<(Vec<BodySpec>, Option<SettleSection>), SceneError> {
    let mut out = Vec::new();
    let mut settle = None;
    if let Some(bed) = &f.bed {
        if let Some(file) = &bed.file {
            if bed.grains.is_some()
                || bed.distribution.is_some()
                || bed.composite.is_some()
                || bed.fixed.is_some()
                || bed.settle.is_some()
            {
                return Err(s.error("bed.file", "bed.file excludes bed.grains, bed.distribution, bed.composite, bed.fixed and bed.settle (a saved bed is already settled)"));
            }
            let saved =
                bed_file::read(&s.resolve(file)).map_err(|e| s.error("bed.file", e.to_string()))?;
            check_bed_file(s, file, &saved, box_lengths)?;
            let shift = if bed.seeded_shift {
                seeded_shift(box_lengths, f.run.seed)
            } else {
                Vector3::zeros()
            };
            // World::new wraps the shifted centres into the box.
            out.extend(saved.iter().map(|b| saved_body(b, shift)));
        } else {
            out.extend(generated_bed(s, bed, box_lengths, f.run.seed)?);
            settle = bed.settle.clone();
        }
    }
    for (k, g) in f.grains.iter().enumerate() {
        let field = |name: &str| format!("grains[{k}].{name}");
        let vec3 = |name: &str, v: [f64; 3]| -> Result<Vector3<f64>, SceneError> {
            if v.iter().all(|c| c.is_finite()) {
                Ok(Vector3::from(v))
            } else {
                Err(s.error(
                    &field(name),
                    format!("{} = {v:?} must be finite", field(name)),
                ))
            }
        };
        // Each component within the key's limit.
        let limited = |name: &str, v: [f64; 3]| -> Result<Vector3<f64>, SceneError> {
            for c in v {
                within(s, &format!("grains.{name}"), &field(name), c)?;
            }
            Ok(Vector3::from(v))
        };
        let position = limited("position_m", g.position_m)?;
        let velocity = limited("velocity_m_s", g.velocity_m_s)?;
        let omega = limited("omega_rad_s", g.omega_rad_s)?;
        out.push(match (g.diameter_m, &g.composite) {
            (Some(d), None) => BodySpec::Sphere {
                fixed: g.fixed,
                diameter: within(s, "grains.diameter_m", &field("diameter_m"), d)?,
                position,
                velocity,
                omega,
            },
            (None, Some(c)) => {
                if g.fixed {
                    return Err(s.error(
                        &field("fixed"),
                        format!("{}: a fixed body must be a sphere", field("fixed")),
                    ));
                }
                within(s, "grains.composite.r1_m", &field("composite.r1_m"), c.r1_m)?;
                let shape = Composite::new(c.r1_m, c.ratio, c.gamma2_rad).map_err(|e| {
                    s.error(&field("composite"), format!("{}: {e}", field("composite")))
                })?;
                let axis = vec3("axis", g.axis.unwrap_or([0.0, 0.0, 1.0]))?;
                let axis = Unit::try_new(axis, 1e-12).ok_or_else(|| {
                    s.error(
                        &field("axis"),
                        format!("{} must be a non-zero vector", field("axis")),
                    )
                })?;
                let orientation = axis_orientation(&axis);
                BodySpec::Composite(CompositeSpec {
                    shape,
                    ratio: c.ratio,
                    position,
                    velocity,
                    omega,
                    orientation,
                })
            }
            _ => {
                return Err(s.error(
                    &field("diameter_m"),
                    format!("grains[{k}] needs exactly one of diameter_m (a sphere) or composite"),
                ))
            }
        });
    }
    Ok((out, settle))
}

/// A saved body as a body of the initial state, at rest, its centre moved by `shift`.
pub(crate) fn saved_body(b: &BedBody, shift: Vector3<f64>) -> BodySpec {
    let (position, velocity, omega) = (b.centre + shift, Vector3::zeros(), Vector3::zeros());
    match b.composite {
        Some(c) => BodySpec::Composite(CompositeSpec {
            shape: c.shape,
            ratio: c.ratio,
            position,
            velocity,
            omega,
            orientation: c.orientation,
        }),
        None => BodySpec::Sphere {
            fixed: b.fixed,
            diameter: b.diameter,
            position,
            velocity,
            omega,
        },
    }
}

/// The balls of saved body `b`: (radius, centre), one for a sphere, two for a composite
/// (centres CM + q (0, 0, z_k), as `ParticleSet::add_composite_shape` places them).
fn balls(b: &BedBody) -> Vec<(f64, Vector3<f64>)> {
    match &b.composite {
        None => vec![(0.5 * b.diameter, b.centre)],
        Some(c) => {
            let [z1, z2] = c.shape.sphere_centres_from_cm();
            let axis = c.orientation * Vector3::z();
            vec![
                (c.shape.r1, b.centre + axis * z1),
                (c.shape.r2, b.centre + axis * z2),
            ]
        }
    }
}

/// A saved bed obeys the limits of explicit grains: its size (`bed.grains`), each
/// body's diameter (a composite's 2 R1) and place, and overlaps of at most
/// [`EXPLICIT_OVERLAP_LIMIT`] of the smaller ball diameter between balls of different
/// bodies or of a mobile ball with the plane z = 0 (found on a grid of cells one largest
/// ball diameter wide: O(N)). Errors name the file and its line (body k is line k + 2).
fn check_bed_file(
    s: &LoadedScene,
    file: &str,
    bodies: &[BedBody],
    [lx, ly]: [f64; 2],
) -> Result<(), SceneError> {
    let line = |k: usize| k + 2;
    let bad = |m: String| Err(s.error("bed.file", format!("bed.file: {file}: {m}")));
    let (count, d, p) = (
        super::limits::limit("bed.grains"),
        super::limits::limit("grains.diameter_m"),
        super::limits::limit("grains.position_m"),
    );
    if !count.contains(bodies.len() as f64) {
        return bad(format!(
            "{} bodies: allowed {}",
            bodies.len(),
            count.range()
        ));
    }
    for (k, b) in bodies.iter().enumerate() {
        if !d.contains(b.diameter) {
            let e = OutOfRange::new("diameter_m", b.diameter, d.range());
            return bad(format!("line {}: {e}", line(k)));
        }
        if !b.centre.iter().all(|&c| p.contains(c)) {
            return bad(format!(
                "line {}: the centre {:?} is out of range: each component {}",
                line(k),
                [b.centre.x, b.centre.y, b.centre.z],
                p.range()
            ));
        }
    }
    // (body, radius, centre) of every ball.
    let balls: Vec<(usize, f64, Vector3<f64>)> = bodies
        .iter()
        .enumerate()
        .flat_map(|(k, b)| balls(b).into_iter().map(move |(r, c)| (k, r, c)))
        .collect();
    let limit = |r: f64| EXPLICIT_OVERLAP_LIMIT * 2.0 * r;
    let cell = balls.iter().map(|b| 2.0 * b.1).fold(0.0, f64::max);
    let n = [
        ((lx / cell).floor() as i64).max(1),
        ((ly / cell).floor() as i64).max(1),
    ];
    let key = |c: &Vector3<f64>| {
        [
            ((c.x.rem_euclid(lx) / lx * n[0] as f64) as i64).min(n[0] - 1),
            ((c.y.rem_euclid(ly) / ly * n[1] as f64) as i64).min(n[1] - 1),
            (c.z / cell).floor() as i64,
        ]
    };
    let mut grid: std::collections::HashMap<[i64; 3], Vec<usize>> = Default::default();
    for (k, b) in balls.iter().enumerate() {
        grid.entry(key(&b.2)).or_default().push(k);
    }
    let wrap = |d: f64, l: f64| d - l * (d / l).round();
    for (a, &(body, r, centre)) in balls.iter().enumerate() {
        if !bodies[body].fixed && r - centre.z > limit(r) {
            return bad(format!("line {}: the body reaches below the bottom plane z = 0 by more than {} % of its diameter", line(body), 100.0 * EXPLICIT_OVERLAP_LIMIT));
        }
        let [cx, cy, cz] = key(&centre);
        for (dx, dy, dz) in neighbour_cells() {
            let c = [
                (cx + dx).rem_euclid(n[0]),
                (cy + dy).rem_euclid(n[1]),
                cz + dz,
            ];
            for &o in grid.get(&c).into_iter().flatten().filter(|&&o| o > a) {
                let (other, ro, oc) = balls[o];
                if other == body {
                    continue;
                }
                let d = oc - centre;
                let dist = Vector3::new(wrap(d.x, lx), wrap(d.y, ly), d.z).norm();
                let sum = r + ro;
                if sum - dist > limit(r.min(ro)) {
                    return bad(format!(
                        "line {} overlaps line {} by more than {} % of the smaller diameter (centre distance {dist:e} m, sum of radii {sum:e} m)",
                        line(body), line(other), 100.0 * EXPLICIT_OVERLAP_LIMIT
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The 27 neighbour offsets of a cell, itself included.
fn neighbour_cells() -> impl Iterator<Item = (i64, i64, i64)> {
    (-1..=1).flat_map(|x| (-1..=1).flat_map(move |y| (-1..=1).map(move |z| (x, y, z))))
}

/// A translation of the whole bed, uniform over the periodic box, drawn from `seed`: the
/// same packing (every pair distance is kept), a different realisation of its round-off
/// (spec/scene.md, "Seeds").
fn seeded_shift([lx, ly]: [f64; 2], seed: u64) -> Vector3<f64> {
    use rand::RngExt;
    let mut rng = Pcg64::seed_from_u64(seed);
    Vector3::new(rng.random::<f64>() * lx, rng.random::<f64>() * ly, 0.0)
}

fn generated_bed(
    s: &LoadedScene,
    bed: &BedSection,
    [lx, ly]: [f64; 2],
    seed: u64,
) -> Result<Vec<BodySpec>, SceneError> {
    let n = bed.grains.ok_or_else(|| {
        s.error(
            "bed.grains",
            "a generated bed needs bed.grains (or bed.file)",
        )
    })?;
    within(s, "bed.grains", "bed.grains", n as f64)?;
    let (kind, dist) = match bed
        .distribution
        .clone()
        .unwrap_or(DistributionSection::King1991 {})
    {
        DistributionSection::Identical { diameter_m } => (
            "identical",
            SizeDistribution::Identical {
                diameter: diameter_m,
            },
        ),
        DistributionSection::Uniform { min_m, max_m } => (
            "uniform",
            SizeDistribution::Uniform {
                min: min_m,
                max: max_m,
            },
        ),
        DistributionSection::Lognormal {
            median_m,
            sigma_ln,
            min_m,
            max_m,
        } => (
            "lognormal",
            SizeDistribution::Lognormal {
                median: median_m,
                sigma_ln,
                min: min_m,
                max: max_m,
            },
        ),
        DistributionSection::King1991 {} => ("king_1991", SizeDistribution::king_1991()),
        DistributionSection::Table {
            diameters_m,
            mass_fractions,
        } => (
            "table",
            SizeDistribution::Table {
                diameters: diameters_m,
                mass_fractions,
            },
        ),
    };
    dist.validate(&format!("bed.distribution.{kind}"))
        .map_err(|e| s.range_error(e))?;
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut out = Vec::new();
    let mut z_base = 0.0;
    if let Some(fixed) = &bed.fixed {
        within(
            s,
            "bed.fixed.diameter_m",
            "bed.fixed.diameter_m",
            fixed.diameter_m,
        )?;
        within(
            s,
            "bed.fixed.spacing_m",
            "bed.fixed.spacing_x_m",
            fixed.spacing_x_m,
        )?;
        within(
            s,
            "bed.fixed.spacing_m",
            "bed.fixed.spacing_y_m",
            fixed.spacing_y_m,
        )?;
        let layer = FixedLayer {
            diameter: fixed.diameter_m,
            spacing: [fixed.spacing_x_m, fixed.spacing_y_m],
        };
        for c in fixed_centres(&layer, lx, ly).map_err(|e| s.range_error(e))? {
            out.push(BodySpec::Sphere {
                fixed: true,
                diameter: fixed.diameter_m,
                position: c,
                velocity: Vector3::zeros(),
                omega: Vector3::zeros(),
            });
        }
        z_base = fixed.diameter_m;
    }
    within(s, "bed.lattice_gap", "bed.lattice_gap", bed.lattice_gap)?;
    within(
        s,
        "bed.lattice_jitter",
        "bed.lattice_jitter",
        bed.lattice_jitter,
    )?;
    let composite = match &bed.composite {
        Some(c) => Some(
            GrainShape::new(c)
                .map_err(|e| s.error("bed.composite", format!("bed.composite: {e}")))?,
        ),
        None => None,
    };
    // A lattice cell holds the largest grain whatever its orientation.
    let reach = composite.as_ref().map_or(1.0, |c| c.reach);
    let lattice = Lattice {
        d_max: dist.max_diameter() * reach,
        gap: bed.lattice_gap,
        jitter: bed.lattice_jitter,
    };
    let centres =
        lattice_centres(&lattice, n, [lx, ly], z_base, &mut rng).map_err(|e| s.range_error(e))?;
    for c in centres {
        let diameter = dist.sample(&mut rng);
        out.push(match &composite {
            Some(shape) => BodySpec::Composite(shape.grain(diameter, c, &mut rng)),
            None => BodySpec::Sphere {
                fixed: false,
                diameter,
                position: c,
                velocity: Vector3::zeros(),
                omega: Vector3::zeros(),
            },
        });
    }
    Ok(out)
}

/// The shape of a generated composite bed (`[bed] composite`), at R1 = 1.
struct GrainShape {
    ratio: f64,
    gamma2: f64,
    /// Equal-volume diameter (6V/π)^{1/3} at R1 = 1.
    nominal: f64,
    /// Diameter of the smallest sphere about the CM that holds the grain in any
    /// orientation, 2 max(|z_k| + R_k), over the equal-volume diameter.
    reach: f64,
}

impl GrainShape {
    fn new(c: &BedCompositeShape) -> Result<GrainShape, OutOfRange> {
        let unit = Composite::new(1.0, c.ratio, c.gamma2_rad)?;
        let nominal = unit.equal_volume_diameter();
        let [z1, z2] = unit.sphere_centres_from_cm();
        let bound = 2.0 * (z1.abs() + unit.r1).max(z2.abs() + unit.r2);
        Ok(GrainShape {
            ratio: c.ratio,
            gamma2: c.gamma2_rad,
            nominal,
            reach: bound / nominal,
        })
    }

    /// A grain of equal-volume diameter `diameter` (R1 = diameter / the unit shape's) at
    /// `position`, at rest, its axis uniform on the sphere (z uniform in [−1, 1], azimuth
    /// uniform), drawn from `rng`.
    fn grain(&self, diameter: f64, position: Vector3<f64>, rng: &mut Pcg64) -> CompositeSpec {
        use rand::RngExt;
        let shape = Composite::new(diameter / self.nominal, self.ratio, self.gamma2)
            .expect("the unit shape was valid and R1 > 0");
        let z: f64 = 2.0 * rng.random::<f64>() - 1.0;
        let phi = 2.0 * std::f64::consts::PI * rng.random::<f64>();
        let rho = ((1.0 - z) * (1.0 + z)).sqrt();
        let axis = Unit::new_normalize(Vector3::new(rho * phi.cos(), rho * phi.sin(), z));
        CompositeSpec {
            shape,
            ratio: self.ratio,
            position,
            velocity: Vector3::zeros(),
            omega: Vector3::zeros(),
            orientation: axis_orientation(&axis),
        }
    }
}

/// The rotation taking body z to `axis` (the half turn about x for −z).
fn axis_orientation(axis: &Unit<Vector3<f64>>) -> UnitQuaternion<f64> {
    UnitQuaternion::rotation_between_axis(&Vector3::z_axis(), axis).unwrap_or_else(|| {
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
    })
}

/// Builds the particle set.
pub(super) fn particle_set(
    s: &LoadedScene,
    bodies: &[BodySpec],
    density: f64,
) -> Result<ParticleSet, SceneError> {
    let mut set = ParticleSet::new();
    for b in bodies {
        let added = match b {
            BodySpec::Sphere {
                fixed: true,
                diameter,
                position,
                ..
            } => set.add_fixed_sphere(*position, 0.5 * diameter, density),
            BodySpec::Sphere {
                fixed: false,
                diameter,
                position,
                velocity,
                omega,
            } => set.add_sphere(*position, *velocity, *omega, 0.5 * diameter, density),
            BodySpec::Composite(c) => set.add_composite_shape(
                &c.shape,
                density,
                c.position,
                c.velocity,
                c.omega,
                c.orientation,
            ),
        };
        added.map_err(|e| s.error("grains", format!("grains: {e}")))?;
    }
    Ok(set)
}

/// Largest overlap allowed between explicit bodies, or of one with the plane, as a
/// fraction of the smaller diameter: a settled packing copied into `[[grains]]` keeps
/// its contact overlaps (the seed keeps them below 1 %, §3.3.2), while a grain placed
/// inside another is refused.
pub const EXPLICIT_OVERLAP_LIMIT: f64 = 0.01;

/// Refuses explicit bodies (the last `[[grains]]` entries of `set`) that overlap each
/// other, a bed sphere or (their lowest point) the plane z = 0 by more than
/// [`EXPLICIT_OVERLAP_LIMIT`] of the smaller diameter.
pub(super) fn check_explicit_overlaps(
    s: &LoadedScene,
    set: &ParticleSet,
) -> Result<(), SceneError> {
    let n_explicit = s.file.grains.len();
    let first_explicit = set.bodies.mass.len() - n_explicit;
    let e = &set.elements;
    let [lx, ly] = [s.file.domain.lx_m, s.file.domain.ly_m];
    let wrap = |d: f64, l: f64| d - l * (d / l).round();
    let limit = |r: f64| EXPLICIT_OVERLAP_LIMIT * 2.0 * r;
    for a in 0..e.radius.len() {
        let body_a = e.body[a] as usize;
        if body_a < first_explicit {
            continue;
        }
        let k = body_a - first_explicit;
        if e.radius[a] - e.position[a].z > limit(e.radius[a]) {
            return Err(s.error(
                &format!("grains[{k}].position_m"),
                format!(
                    "grains[{k}] reaches below the bottom plane z = 0 by more than {} % of its diameter",
                    100.0 * EXPLICIT_OVERLAP_LIMIT
                ),
            ));
        }
        for b in 0..e.radius.len() {
            if e.body[b] as usize == body_a || (e.body[b] as usize >= first_explicit && b > a) {
                continue;
            }
            let d = e.position[a] - e.position[b];
            let dist = Vector3::new(wrap(d.x, lx), wrap(d.y, ly), d.z).norm();
            if e.radius[a] + e.radius[b] - dist > limit(e.radius[a].min(e.radius[b])) {
                let other = e.body[b] as usize;
                let who = if other >= first_explicit {
                    format!("grains[{}]", other - first_explicit)
                } else {
                    format!("bed sphere {other}")
                };
                return Err(s.error(
                    &format!("grains[{k}].position_m"),
                    format!(
                        "grains[{k}] overlaps {who} by more than {} % of the smaller diameter (centre distance {dist:e} m, sum of radii {:e} m)",
                        100.0 * EXPLICIT_OVERLAP_LIMIT,
                        e.radius[a] + e.radius[b]
                    ),
                ));
            }
        }
    }
    Ok(())
}
