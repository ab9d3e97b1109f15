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
mod brake;
mod error;
mod fallback;
mod input;
mod limits;
mod math;
mod otg;
mod output;
mod problem;
mod profile;
mod queries;
mod roots;
/// Test support, not part of the stable API: iteration counts of the bounded loops, for
/// the tests and measuring examples (recorded with the `stats` feature). Hidden from the
/// docs; it may change in any release.
#[doc(hidden)]
pub mod stats;
mod step1;
mod step2;
mod sync;
mod tolerance;
mod trajectory;
mod validate;
mod velocity;

pub use error::Error;
pub use input::{ControlInterface, DurationDiscretization, Input, Synchronization};
pub use otg::Otg;
pub use output::{Fallback, Output, Status};
pub use profile::{
    DofState, Intermediate, MAX_INTERMEDIATE, MAX_SEGMENTS, Profile, ProfileKind, Segment,
};
pub use queries::Extrema;
pub use tolerance::{MAX_CYCLE_TIME, MAX_MAGNITUDE, MIN_CYCLE_TIME, MIN_LIMIT};
pub use trajectory::{State, Trajectory};
