//! Figures as SVG and, rasterised from it, PNG (spec/plots.md), behind the cargo feature
//! `charts` (on by default; plotters and resvg come with it):
//!
//! - of a `surfdem run` folder: flux (u∞, a∞ and q_x against time, as seed Fig. 3.6),
//!   profiles (u(z) and N(z) at up to eight phases of the last complete period) and a
//!   snapshot from its VTK frames (a side view of the grains with the slab velocities, as
//!   seed Fig. 2.1);
//! - of a `surfdem repose` folder: seed Fig. 5.4;
//! - of campaign folders: every run and the means over seeds (`campaign`), for `surfdem
//!   plot DIR --x --y` and figure.toml's `[[plot]]`s (`figure`);
//! - the x–y chart every figure is drawn on (`xy`), its styles and the SVG/PNG output.
//!
//! `surfdem plot` (`cli::plot`) chooses the figures from its options.

pub mod campaign;
pub mod data;
pub mod figure;
pub mod flux;
pub mod laws;
pub mod output;
pub mod profiles;
pub mod repose;
pub mod series;
pub mod snapshot;
pub mod style;
pub mod xy;

/// A figure that could not be read or drawn: one line naming the file and the field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ChartError(pub String);
