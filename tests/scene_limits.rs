//! The ranges of the scene keys (`scene::limits`, spec/scene.md "Ranges").

use surfdem::scene::limits::LIMITS;

/// spec/scene.md lists every limit exactly as the code enforces it.
#[test]
fn the_spec_lists_every_limit() {
    let spec =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/spec/scene.md")).unwrap();
    let missing: Vec<String> = LIMITS
        .iter()
        .map(|l| l.spec_row())
        .filter(|row| !spec.contains(row.as_str()))
        .collect();
    assert!(
        missing.is_empty(),
        "rows missing from spec/scene.md:\n{}",
        missing.join("\n")
    );
}

/// Each limit admits its bounds as stated and refuses what lies beyond them, NaN and ±∞.
#[test]
fn limits_admit_their_range_and_nothing_else() {
    for l in LIMITS {
        assert!(l.contains(l.hi), "{}", l.key);
        assert_eq!(l.contains(l.lo), !l.lo_open, "{}", l.key);
        assert!(!l.contains(l.hi * (1.0 + 1e-12) + 1e-300), "{}", l.key);
        assert!(!l.contains(l.lo - l.lo.abs() * 1e-12 - 1e-300), "{}", l.key);
        for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(!l.contains(v), "{} {v}", l.key);
        }
    }
}
