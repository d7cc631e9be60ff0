//! Writing a figure: the SVG plotters draws, then the PNG rasterised from that same SVG
//! with resvg (the SVG stays the one source of the figure), its text set in the bundled
//! DejaVu Sans so that it renders on a machine without fonts.

use super::ChartError;
use plotters::coord::Shift;
use plotters::prelude::*;
use resvg::{tiny_skia, usvg};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The PNG has this many pixels per SVG pixel.
pub const PNG_SCALE: u32 = 2;

/// DejaVu Sans 2.37 (Bitstream Vera licence, assets/fonts/DejaVuSans-LICENSE.txt).
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

type Svg<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// Draws a `size` (px) figure with `draw` and writes it as `svg` and, beside it, the PNG
/// (`PNG_SCALE` × `size`); returns both paths.
pub fn save(
    svg: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&Svg<'_>) -> Result<(), String>,
) -> Result<Vec<PathBuf>, ChartError> {
    save_edited(svg, size, draw, |text| text)
}

/// As [`save`], with the SVG text passed through `edit` before it is written (for what
/// plotters cannot say, such as a filled circle with an outline).
pub fn save_edited(
    svg: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&Svg<'_>) -> Result<(), String>,
    edit: impl FnOnce(String) -> String,
) -> Result<Vec<PathBuf>, ChartError> {
    let fail = |e: String| ChartError(format!("{}: {e}", svg.display()));
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fail(e.to_string()))?;
        draw(&root).map_err(fail)?;
        root.present().map_err(|e| fail(e.to_string()))?;
    }
    let text = edit(text);
    crate::io::write_atomic(svg, text.as_bytes()).map_err(|e| fail(e.to_string()))?;
    let png = svg.with_extension("png");
    let bytes =
        rasterise(&text, PNG_SCALE).map_err(|e| ChartError(format!("{}: {e}", png.display())))?;
    crate::io::write_atomic(&png, &bytes)
        .map_err(|e| ChartError(format!("{}: {e}", png.display())))?;
    Ok(vec![svg.to_path_buf(), png])
}

/// The PNG of an SVG document at `scale` pixels per SVG pixel, on white.
pub fn rasterise(svg: &str, scale: u32) -> Result<Vec<u8>, String> {
    let mut fonts = usvg::fontdb::Database::new();
    fonts.load_font_data(FONT.to_vec());
    fonts.set_sans_serif_family("DejaVu Sans");
    let options = usvg::Options {
        font_family: "DejaVu Sans".into(),
        fontdb: Arc::new(fonts),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| e.to_string())?;
    let size = tree.size().to_int_size();
    let (w, h) = (size.width() * scale, size.height() * scale);
    let mut pixmap =
        tiny_skia::Pixmap::new(w, h).ok_or_else(|| format!("cannot make a {w} x {h} image"))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    let s = scale as f32;
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(s, s),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().map_err(|e| e.to_string())
}
