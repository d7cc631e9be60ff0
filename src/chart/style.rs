//! The look every figure shares: font sizes, margins, the colour palette and the axis
//! labels derived from column names (spec/plots.md).

use plotters::prelude::*;
use plotters::style::TextStyle;

/// Font sizes as plotters takes them (the SVG font-size is the size / 1.24).
pub const TITLE: f64 = 26.0;
const AXIS: f64 = 21.0;
const TICK: f64 = 17.0;
pub const LEGEND: f64 = 17.0;

pub fn title() -> TextStyle<'static> {
    ("sans-serif", TITLE).into_font().color(&BLACK)
}
pub fn axis() -> TextStyle<'static> {
    ("sans-serif", AXIS).into_font().color(&BLACK)
}
pub fn tick() -> TextStyle<'static> {
    ("sans-serif", TICK).into_font().color(&BLACK)
}
pub fn legend() -> TextStyle<'static> {
    ("sans-serif", LEGEND).into_font().color(&BLACK)
}

/// Space around a chart and for its tick labels and axis titles (px).
pub const MARGIN: u32 = 16;
pub const X_LABEL_AREA: u32 = 60;
pub const Y_LABEL_AREA: u32 = 90;

/// Okabe & Ito (2008) colour-blind-safe palette, in the order series take it.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(0x00, 0x72, 0xB2), // blue
    RGBColor(0xD5, 0x5E, 0x00), // vermillion
    RGBColor(0x00, 0x9E, 0x73), // bluish green
    RGBColor(0xCC, 0x79, 0xA7), // reddish purple
    RGBColor(0xE6, 0x9F, 0x00), // orange
    RGBColor(0x56, 0xB4, 0xE9), // sky blue
];

/// The k-th series colour (the palette repeats).
pub fn colour(k: usize) -> RGBColor {
    PALETTE[k % PALETTE.len()]
}

/// Reference laws and stated values are drawn in black.
pub const REFERENCE: RGBColor = BLACK;

/// A colour for phase `p` in [0, 1) of a wave period: hue round the colour wheel, so
/// phases 0 and 1 meet.
pub fn phase_colour(p: f64) -> RGBColor {
    let (r, g, b) = HSLColor(p.rem_euclid(1.0), 0.8, 0.42).rgb();
    RGBColor(r, g, b)
}

/// Units spelled by the suffix of a column or key name (`net_flux_kg_m_s`), longest first.
const UNITS: [(&str, &str); 14] = [
    ("_kg_m_s", "kg m⁻¹ s⁻¹"),
    ("_m3_s3", "m³ s⁻³"),
    ("_kg_m3", "kg m⁻³"),
    ("_m2_s", "m² s⁻¹"),
    ("_kg_m", "kg m⁻¹"),
    ("_m_s2", "m s⁻²"),
    ("_n_m", "N m⁻¹"),
    ("_rad", "rad"),
    ("_m_s", "m s⁻¹"),
    ("_deg", "°"),
    ("_mm", "mm"),
    ("_s", "s"),
    ("_m", "m"),
    ("_kg", "kg"),
];

/// The name and unit of a column or swept key: its last dotted segment with underscores
/// as spaces, and the unit its suffix names (`domain.beta_deg` → ("beta", Some("°"))).
pub fn key_parts(key: &str) -> (String, Option<&'static str>) {
    let last = key.rsplit('.').next().unwrap_or(key);
    for (suffix, unit) in UNITS {
        if let Some(stem) = last.strip_suffix(suffix) {
            if !stem.is_empty() {
                return (stem.replace('_', " "), Some(unit));
            }
        }
    }
    (last.replace('_', " "), None)
}

/// An axis label from a column or swept key, the unit in brackets, e.g.
/// `domain.beta_deg` → "beta (°)", `net_flux_kg_m_s` → "net flux (kg m⁻¹ s⁻¹)".
pub fn label_from_key(key: &str) -> String {
    match key_parts(key) {
        (name, Some(unit)) => format!("{name} ({unit})"),
        (name, None) => name,
    }
}

/// A legend entry for one value of a key: "phi = 45°", "u max = 1.25 m s⁻¹".
pub fn value_label(key: &str, value: &str) -> String {
    match key_parts(key) {
        (name, Some("°")) => format!("{name} = {value}°"),
        (name, Some(unit)) => format!("{name} = {value} {unit}"),
        (name, None) => format!("{name} = {value}"),
    }
}

/// A padded axis range holding every value (finite ones only).
pub fn padded(values: impl IntoIterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
    if lo > hi {
        return 0.0..1.0;
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        1e-9f64.max(lo.abs() * 0.05)
    };
    (lo - pad)..(hi + pad)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_name_the_unit_of_the_suffix() {
        assert_eq!(label_from_key("domain.beta_deg"), "beta (°)");
        assert_eq!(label_from_key("net_flux_kg_m_s"), "net flux (kg m⁻¹ s⁻¹)");
        assert_eq!(
            label_from_key("onshore_transport_kg_m"),
            "onshore transport (kg m⁻¹)"
        );
        assert_eq!(label_from_key("forcing.eq_2_1.u_max_m_s"), "u max (m s⁻¹)");
        assert_eq!(label_from_key("seed"), "seed");
        assert_eq!(value_label("forcing.eq_2_1.phi_deg", "45"), "phi = 45°");
    }
}
