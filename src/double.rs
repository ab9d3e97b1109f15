//! The solver in double precision: `src/solver/` with `R = f64`.

pub(crate) type R = f64;

#[path = "solver/mod.rs"]
pub(crate) mod solver;
