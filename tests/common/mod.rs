//! Helpers shared by the integration tests, by job: the trajectory oracle, the readers of
//! the reference data, building inputs, and proptest strategies. Each test file declares
//! `mod common;` and uses them through the re-exports below.
// Each test file uses only some of the helpers (and of the re-exports).
#![allow(dead_code, unused_imports)]

mod inputs;
mod oracle;
mod reference;
pub mod strategies;

pub use inputs::{
    Dof, Limits, arrival_velocity, braking_velocity, current_inside, input_of, input1, paper_input,
    target_valid,
};
pub use oracle::{check_trajectory, piece_len, rounding_sensitivity};
pub use reference::{
    Case, MultiCase, input_of_columns, read_reference, read_reference_multi, report,
};
pub use strategies::proptest_config;
