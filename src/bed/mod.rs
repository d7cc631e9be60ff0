//! Generated beds as the seed builds them (§3.3.1): grains drawn from a size
//! distribution, placed on a regular lattice above a smooth plane carrying fixed
//! spheres, then settled under gravity (the settling itself is a run phase,
//! `run::settle`). Saved beds are CSV files (`bed_file`); the shared benchmark beds
//! and their dry protocol are in `benchmark`. See spec/bed.md.

pub mod bed_file;
pub mod benchmark;
pub mod distribution;
pub mod lattice;
