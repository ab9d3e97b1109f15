#![doc = include_str!("../README.md")]
#![cfg_attr(not(test), no_std)]
#![deny(missing_docs)]
// Exact float comparisons only where a comment says why exact is meant.
#![deny(clippy::float_cmp)]
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]
#![cfg_attr(not(test), deny(clippy::indexing_slicing))]
// `!(x > y)` is meant: it is true for NaN, which every such test must reject.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod bounds;
// The solver is one source compiled once per precision (`src/solver/`, see `float.rs`).
#[allow(clippy::duplicate_mod)]
mod double;
mod error;
mod float;
mod input;
mod otg;
mod output;
mod profile;
// Its unit tests (`#[cfg(test)]` in src/solver/) are written in f64 and run in `double`
// only; the single-precision build is tested through the public API (tests/f32*.rs).
// Constants are written to f64 precision; in f32 they round to the nearest.
#[cfg(not(test))]
#[allow(clippy::duplicate_mod, clippy::excessive_precision)]
mod single;
/// Test support, not part of the stable API: iteration counts of the bounded loops, for
/// the tests and measuring examples (recorded with the `stats` feature). Hidden from the
/// docs; it may change in any release.
#[doc(hidden)]
pub mod stats;
mod trajectory;

// The f64 range (each precision's: `Float::MAX_MAGNITUDE` and its siblings).
pub use double::solver::tolerance::{MAX_CYCLE_TIME, MAX_MAGNITUDE, MIN_CYCLE_TIME, MIN_LIMIT};
pub use error::Error;
pub use float::Float;
pub use input::{ControlInterface, DurationDiscretization, Input, Synchronization};
pub use otg::Otg;
pub use output::{Fallback, Output, Status};
pub use profile::{
    DofState, Intermediate, MAX_INTERMEDIATE, MAX_SEGMENTS, Profile, ProfileKind, Segment,
};
pub use trajectory::{Extrema, State, Trajectory};
