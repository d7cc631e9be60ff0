//! Reading the figures `surfdem plot` writes: SVG elements and attributes, and the PNG
//! beside each SVG (signature, IHDR size, pixels).
#![allow(dead_code)] // each test file uses its own subset

use resvg::tiny_skia::Pixmap;
use std::path::Path;

/// Every `<tag …>` element of an SVG, as its opening text.
pub fn elements<'a>(svg: &'a str, tag: &str) -> Vec<&'a str> {
    let open = format!("<{tag} ");
    svg.match_indices(&open)
        .map(|(i, _)| {
            let end = svg[i..].find('>').expect("element closes") + i;
            &svg[i..=end]
        })
        .collect()
}

/// The value of attribute `name` of an element.
pub fn attr<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    let len = element[start..].find('"')?;
    Some(&element[start..start + len])
}

/// The vertices of a `<polyline>` or `<polygon>`.
pub fn vertices(element: &str) -> Vec<(f64, f64)> {
    attr(element, "points")
        .unwrap_or("")
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').expect("x,y");
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

/// Polylines of stroke `colour` (e.g. "#0072B2") with exactly `n` vertices: error bars
/// are the six-vertex ones (lower cap, bar, upper cap).
pub fn polylines_with(svg: &str, colour: &str, n: usize) -> Vec<Vec<(f64, f64)>> {
    elements(svg, "polyline")
        .into_iter()
        .filter(|e| attr(e, "stroke") == Some(colour))
        .map(vertices)
        .filter(|v| v.len() == n)
        .collect()
}

/// The text of every `<text>` element.
pub fn texts(svg: &str) -> Vec<String> {
    svg.match_indices("<text ")
        .map(|(i, _)| {
            let start = svg[i..].find('>').unwrap() + i + 1;
            let end = svg[start..].find("</text>").unwrap() + start;
            svg[start..end]
                .trim()
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&quot;", "\"")
                .replace("&amp;", "&")
        })
        .collect()
}

/// `width` and `height` of the root `<svg>` element.
pub fn svg_size(svg: &str) -> (u32, u32) {
    let root = elements(svg, "svg")[0];
    let num = |n: &str| attr(root, n).unwrap().parse::<u32>().unwrap();
    (num("width"), num("height"))
}

/// Checks the PNG beside `svg_path` as a figure: the PNG signature, an IHDR of
/// `scale` × the SVG's size, more than one colour, and dark (text) pixels inside the box
/// of the title, the SVG's first `<text>` whose content is `title`. Returns the pixmap.
pub fn check_png(svg_path: &Path, title: &str, scale: u32) -> Pixmap {
    let svg = std::fs::read_to_string(svg_path).unwrap();
    let png_path = svg_path.with_extension("png");
    let bytes = std::fs::read(&png_path).unwrap_or_else(|e| panic!("{png_path:?}: {e}"));
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let be = |k: usize| u32::from_be_bytes(bytes[k..k + 4].try_into().unwrap());
    let (w, h) = svg_size(&svg);
    assert_eq!((be(16), be(20)), (scale * w, scale * h), "IHDR size");
    let pix = Pixmap::decode_png(&bytes).expect("the PNG decodes");
    assert_eq!((pix.width(), pix.height()), (scale * w, scale * h));
    let px = pix.pixels();
    let first = px[0];
    assert!(px.iter().any(|p| *p != first), "{png_path:?} is one colour");
    // The title's box: plotters writes the caption's anchor (centre, top: dy = 0.76 em).
    let t = elements(&svg, "text")
        .into_iter()
        .zip(texts(&svg))
        .find(|(_, s)| s == title)
        .unwrap_or_else(|| panic!("no title {title:?} in {svg_path:?}"))
        .0;
    let x: f64 = attr(t, "x").unwrap().parse().unwrap();
    let y: f64 = attr(t, "y").unwrap().parse().unwrap();
    let size: f64 = attr(t, "font-size").unwrap().parse().unwrap();
    let half = 0.25 * size * title.chars().count() as f64; // a quarter em a character
    let s = scale as f64;
    let mut dark = 0;
    for row in (s * y) as u32..(s * (y + 1.2 * size)) as u32 {
        for col in (s * (x - half)).max(0.0) as u32..(s * (x + half)) as u32 {
            let p = pix.pixel(col, row).unwrap();
            if p.red() < 100 && p.green() < 100 && p.blue() < 100 {
                dark += 1;
            }
        }
    }
    // At least 4 px² of solid ink per character, in SVG pixels (a glyph at this size
    // inks some 30): zero when the text is not rendered.
    assert!(
        dark as f64 > 4.0 * s * s * title.chars().count() as f64,
        "{png_path:?}: only {dark} dark pixels where the title {title:?} is: its text was not rendered"
    );
    pix
}
