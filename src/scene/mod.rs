//! Scene files (TOML) → validated scenes → simulation models. See spec/scene.md.

pub mod build;
pub mod file;
pub mod limits;
pub mod load;
pub mod model;

pub use build::Scene;
pub use load::{load, SceneError};
