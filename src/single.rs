//! The solver in single precision: `src/solver/` with `R = f32`.

pub(crate) type R = f32;

#[path = "solver/mod.rs"]
pub(crate) mod solver;
