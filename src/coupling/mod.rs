//! Fluid–grain coupling (seed §3.2.3, eq 3.12): grain volume in each slab, and
//! the forces each slab and each grain exert on one another.

pub mod closures;
pub mod coupled;
pub mod grain_force;
pub mod slab_volume;
