//! Round trips of the two file formats, as quickcheck properties (issue 11): a bed file
//! written by `bed_file::write` reads back bit for bit, composites' shapes and orientations
//! included (src/bed/bed_file.rs promises "a bed reloads bit for bit"), and a `SceneFile` serialised to TOML parses back to an
//! equal struct. quickcheck's shrinking fits here better than proptest's strategies: the
//! inputs are plain data whose interesting cases (subnormals, −0, huge exponents, empty
//! options) come from `Arbitrary` for the primitive types.

use nalgebra::Vector3;
use quickcheck::{Arbitrary, Gen, QuickCheck, TestResult};
use std::sync::atomic::{AtomicUsize, Ordering};
use surfdem::bed::bed_file::{self, BedBody, BedComposite};
use surfdem::engine::Engine;
use surfdem::scene::file::{
    AccelerationSource, AddedMass, BedCompositeShape, BedSection, CompositeDragArea,
    CompositeShape, DistributionSection, DomainSection, DtPolicy, EffectsSection, FixedSection,
    FluidSection, FluidStart, FluidTop, ForcingSection, GrainEntry, HalfSineWave, HinderedDrag,
    MaterialSection, MixingOrigin, RunSection, SceneFile, SeriesFile, SeriesWave, SettleSection,
    SteadyGradient, Stepper,
};
use surfdem::shape::composite::Composite;

/// Number of random cases per property: enough to hit subnormals, −0 and 17-digit values
/// many times over, and a few hundred milliseconds at opt-level 1.
const CASES: u64 = 500;

/// A finite f64 drawn half the time from quickcheck's own `f64` (small values and the special
/// finite values 0, −0, MIN, MAX, MIN_POSITIVE, EPSILON) and half from uniformly random bits
/// (every exponent, subnormals, 17-significant-digit mantissas). Non-finite draws are redrawn.
fn finite(g: &mut Gen) -> f64 {
    loop {
        let x = if bool::arbitrary(g) {
            f64::arbitrary(g)
        } else {
            f64::from_bits(u64::arbitrary(g))
        };
        if x.is_finite() {
            return x;
        }
    }
}

/// A finite f64 > 0 (bed files refuse diameters ≤ 0).
fn positive(g: &mut Gen) -> f64 {
    let x = finite(g).abs();
    if x == 0.0 {
        f64::MIN_POSITIVE
    } else {
        x
    }
}

fn maybe<T>(g: &mut Gen, f: impl FnOnce(&mut Gen) -> T) -> Option<T> {
    if bool::arbitrary(g) {
        Some(f(g))
    } else {
        None
    }
}

fn triple(g: &mut Gen) -> [f64; 3] {
    [finite(g), finite(g), finite(g)]
}

#[derive(Debug, Clone)]
struct Bed(Vec<BedBody>);

/// A valid composite of a bed file with R1 = `diameter` / 2: R2:R1 in (0, 1), γ2 in
/// [0, π), any orientation (unit to round-off).
fn composite(g: &mut Gen, diameter: f64) -> BedComposite {
    let ratio = 1.0 / (1.0 + positive(g));
    let gamma2 = (finite(g) % std::f64::consts::PI).abs();
    let angle = |g: &mut Gen| finite(g) % 7.0;
    BedComposite {
        ratio,
        shape: Composite::new(0.5 * diameter, ratio, gamma2).unwrap(),
        orientation: nalgebra::UnitQuaternion::from_euler_angles(angle(g), angle(g), angle(g)),
    }
}

impl Arbitrary for Bed {
    fn arbitrary(g: &mut Gen) -> Bed {
        // At least one body: an empty bed file is an error by design (`BedFileError::Empty`).
        // A third of the beds hold composites (a mobile body a composite half the time).
        let n = 1 + usize::arbitrary(g) % 40;
        let composites = u8::arbitrary(g) % 3 == 0;
        Bed((0..n)
            .map(|_| {
                let fixed = bool::arbitrary(g);
                // R1 = d/2 must stay a normal number > 0.
                let diameter = positive(g).max(4.0 * f64::MIN_POSITIVE);
                let composite =
                    (composites && !fixed && bool::arbitrary(g)).then(|| composite(g, diameter));
                BedBody {
                    fixed,
                    diameter,
                    centre: Vector3::new(finite(g), finite(g), finite(g)),
                    composite,
                }
            })
            .collect())
    }

    fn shrink(&self) -> Box<dyn Iterator<Item = Bed>> {
        // Drop one sphere at a time (keeping at least one); the floats are not shrunk, since a
        // failing bit pattern is the information.
        let v = self.0.clone();
        let n = if v.len() > 1 { v.len() } else { 0 };
        Box::new((0..n).map(move |k| {
            let mut w = v.clone();
            w.remove(k);
            Bed(w)
        }))
    }
}

fn bits(s: &BedBody) -> (bool, [u64; 4], Option<[u64; 6]>) {
    let c = s.centre;
    let composite = s.composite.map(|k| {
        let q = k.orientation.quaternion();
        [k.ratio, k.shape.gamma2, q.w, q.i, q.j, q.k].map(f64::to_bits)
    });
    (
        s.fixed,
        [s.diameter, c.x, c.y, c.z].map(f64::to_bits),
        composite,
    )
}

fn bed_round_trip(bed: Bed) -> TestResult {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let path = std::env::temp_dir().join(format!(
        "surfdem-roundtrip-{}-{}.csv",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let mut text = Vec::new();
    bed_file::write(&mut text, &bed.0).unwrap();
    std::fs::write(&path, &text).unwrap();
    let back = bed_file::read(&path);
    std::fs::remove_file(&path).unwrap();
    let back = match back {
        Ok(b) => b,
        Err(e) => return TestResult::error(format!("{e}")),
    };
    // Bit-identical: compare the IEEE bit patterns, so −0 vs 0 or a one-ulp drift would fail.
    let same =
        back.len() == bed.0.len() && back.iter().zip(&bed.0).all(|(a, b)| bits(a) == bits(b));
    TestResult::from_bool(same)
}

#[test]
fn bed_file_write_then_read_is_bit_identical() {
    QuickCheck::new()
        .tests(CASES)
        .quickcheck(bed_round_trip as fn(Bed) -> TestResult);
}

#[derive(Debug, Clone)]
struct Scene(SceneFile);

fn run_section(g: &mut Gen) -> RunSection {
    RunSection {
        duration_s: finite(g),
        dt_s: maybe(g, finite),
        stepper: *g.choose(&[Stepper::VelocityVerlet, Stepper::Gear]).unwrap(),
        steps_per_collision: finite(g),
        overlap_limit: finite(g),
        dt_policy: *g.choose(&[DtPolicy::Refuse, DtPolicy::Warn]).unwrap(),
        output_interval_s: finite(g),
        profile_interval_s: maybe(g, finite),
        checkpoint_interval_s: maybe(g, finite),
        trace_interval_s: maybe(g, finite),
        // TOML integers are i64 (TOML 1.0 §Integer): a seed above i64::MAX cannot be written
        // to or read from a scene file, so the property covers 0..=i64::MAX.
        seed: u64::arbitrary(g) >> 1,
        engine: *g.choose(&[Engine::Reference, Engine::Fast]).unwrap(),
        threads: usize::arbitrary(g) % 64 + 1,
    }
}

fn effects(g: &mut Gen) -> EffectsSection {
    EffectsSection {
        gravity: bool::arbitrary(g),
        contacts: bool::arbitrary(g),
        plane: bool::arbitrary(g),
        rotation: bool::arbitrary(g),
        fluid: bool::arbitrary(g),
        eddy_viscosity: bool::arbitrary(g),
        buoyancy: bool::arbitrary(g),
        fluid_acceleration: bool::arbitrary(g),
        added_mass: bool::arbitrary(g),
        drag: bool::arbitrary(g),
    }
}

fn material(g: &mut Gen) -> MaterialSection {
    MaterialSection {
        density_kg_m3: finite(g),
        k1_n_m: finite(g),
        restitution: finite(g),
        k3_n_m: maybe(g, finite),
        kt_n_m: maybe(g, finite),
        friction: finite(g),
    }
}

fn fluid(g: &mut Gen) -> FluidSection {
    FluidSection {
        density_kg_m3: finite(g),
        kinematic_viscosity_m2_s: finite(g),
        // usize is written as a TOML (i64) integer, as the seed above.
        slabs: usize::arbitrary(g) >> 1,
        slab_thickness_m: finite(g),
        mixing_threshold: finite(g),
        mixing_length_constant: finite(g),
        theta: finite(g),
        composite_drag_area: *g
            .choose(&[
                CompositeDragArea::Blend,
                CompositeDragArea::Min,
                CompositeDragArea::Max,
                CompositeDragArea::Mean,
                CompositeDragArea::Projected,
            ])
            .unwrap(),
        area_weight: maybe(g, finite),
        composite_drag_torque: bool::arbitrary(g),
        drag_multiplier: finite(g),
        hindered_drag: *g
            .choose(&[HinderedDrag::None, HinderedDrag::DiFelice])
            .unwrap(),
        added_mass: *g.choose(&[AddedMass::Constant, AddedMass::Zuber]).unwrap(),
        drag_per_slab: bool::arbitrary(g),
        mixing_origin: *g
            .choose(&[
                MixingOrigin::SlabTop,
                MixingOrigin::SlabCentre,
                MixingOrigin::Interpolated,
            ])
            .unwrap(),
        fluid_acceleration_at_grains: *g
            .choose(&[AccelerationSource::FreeStream, AccelerationSource::Slabs])
            .unwrap(),
        start: *g.choose(&[FluidStart::Rest, FluidStart::Plug]).unwrap(),
        top: *g
            .choose(&[None, Some(FluidTop::FreeStream), Some(FluidTop::StressFree)])
            .unwrap(),
    }
}

fn series(g: &mut Gen) -> SeriesWave {
    SeriesWave {
        period_s: finite(g),
        phi_deg: finite(g),
        u_max_m_s: finite(g),
        direction_deg: finite(g),
    }
}

fn forcing(g: &mut Gen) -> ForcingSection {
    let half_sine = |g: &mut Gen| HalfSineWave {
        period_s: finite(g),
        u_max_m_s: finite(g),
        direction_deg: finite(g),
    };
    match u8::arbitrary(g) % 6 {
        0 => ForcingSection::Eq21(series(g)),
        1 => ForcingSection::Eq314Literal(series(g)),
        2 => ForcingSection::KingHalfSine(half_sine(g)),
        5 => ForcingSection::Sine(half_sine(g)),
        3 => ForcingSection::SteadyPressureGradient(SteadyGradient {
            a_x_m_s2: finite(g),
            a_y_m_s2: finite(g),
        }),
        _ => ForcingSection::TimeSeries(SeriesFile {
            path: String::arbitrary(g),
        }),
    }
}

fn floats(g: &mut Gen) -> Vec<f64> {
    (0..usize::arbitrary(g) % 6).map(|_| finite(g)).collect()
}

fn distribution(g: &mut Gen) -> DistributionSection {
    match u8::arbitrary(g) % 5 {
        0 => DistributionSection::Identical {
            diameter_m: finite(g),
        },
        1 => DistributionSection::Uniform {
            min_m: finite(g),
            max_m: finite(g),
        },
        2 => DistributionSection::Lognormal {
            median_m: finite(g),
            sigma_ln: finite(g),
            min_m: finite(g),
            max_m: finite(g),
        },
        3 => DistributionSection::King1991 {},
        _ => DistributionSection::Table {
            diameters_m: floats(g),
            mass_fractions: floats(g),
        },
    }
}

fn bed(g: &mut Gen) -> BedSection {
    BedSection {
        file: maybe(g, String::arbitrary),
        grains: maybe(g, |g| usize::arbitrary(g) >> 1),
        distribution: maybe(g, distribution),
        composite: maybe(g, |g| BedCompositeShape {
            ratio: finite(g),
            gamma2_rad: finite(g),
        }),
        fixed: maybe(g, |g| FixedSection {
            diameter_m: finite(g),
            spacing_x_m: finite(g),
            spacing_y_m: finite(g),
        }),
        lattice_gap: finite(g),
        lattice_jitter: finite(g),
        settle: maybe(g, |g| SettleSection {
            rms_speed_m_s: finite(g),
            max_time_s: finite(g),
            check_interval_s: finite(g),
            max_speed_m_s: maybe(g, finite),
        }),
        seeded_shift: bool::arbitrary(g),
    }
}

fn grain(g: &mut Gen) -> GrainEntry {
    GrainEntry {
        diameter_m: maybe(g, finite),
        composite: maybe(g, |g| CompositeShape {
            r1_m: finite(g),
            ratio: finite(g),
            gamma2_rad: finite(g),
        }),
        position_m: triple(g),
        velocity_m_s: triple(g),
        omega_rad_s: triple(g),
        axis: maybe(g, triple),
        fixed: bool::arbitrary(g),
    }
}

impl Arbitrary for Scene {
    fn arbitrary(g: &mut Gen) -> Scene {
        Scene(SceneFile {
            run: run_section(g),
            domain: DomainSection {
                lx_m: finite(g),
                ly_m: finite(g),
                alpha_deg: finite(g),
                beta_deg: finite(g),
            },
            effects: effects(g),
            material: maybe(g, material),
            fluid: maybe(g, fluid),
            forcing: maybe(g, forcing),
            bed: maybe(g, bed),
            grains: (0..usize::arbitrary(g) % 4).map(|_| grain(g)).collect(),
        })
    }
}

/// Bit-level equality of every f64 in the scene: `PartialEq` alone would accept −0 for 0.
fn float_bits(s: &SceneFile) -> Vec<u64> {
    let v = serde_json::to_value(s).unwrap();
    let mut out = Vec::new();
    fn walk(v: &serde_json::Value, out: &mut Vec<u64>) {
        match v {
            serde_json::Value::Number(n) if n.is_f64() => out.push(n.as_f64().unwrap().to_bits()),
            serde_json::Value::Array(a) => a.iter().for_each(|x| walk(x, out)),
            serde_json::Value::Object(o) => o.values().for_each(|x| walk(x, out)),
            _ => {}
        }
    }
    walk(&v, &mut out);
    out
}

fn scene_round_trip(scene: Scene) -> TestResult {
    let text = match toml::to_string(&scene.0) {
        Ok(t) => t,
        Err(e) => return TestResult::error(format!("serialise: {e}")),
    };
    let back: SceneFile = match toml::from_str(&text) {
        Ok(b) => b,
        Err(e) => return TestResult::error(format!("parse: {e}\n{text}")),
    };
    if back != scene.0 {
        return TestResult::error(format!("not equal after the round trip:\n{text}"));
    }
    TestResult::from_bool(float_bits(&back) == float_bits(&scene.0))
}

#[test]
fn scene_file_to_toml_and_back_is_equal() {
    QuickCheck::new()
        .tests(CASES)
        .quickcheck(scene_round_trip as fn(Scene) -> TestResult);
}
