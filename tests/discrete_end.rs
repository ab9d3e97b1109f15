//! With `DurationDiscretization::Discrete`, `Otg::step` fed back its own output lands on
//! the target exactly at the last cycle of the trajectory, and reports it finished there:
//! the state is the target bit for bit, and the time is the duration bit for bit. (The time
//! was accumulated cycle by cycle and fell a rounding short of `n · cycle_time`; a brake's
//! segments summed a few ulps past it: either left the state 1e-11 off the target and the
//! status one cycle late.)

mod common;

use common::{Dof, input_of, proptest_config, strategies};
use otg::{DurationDiscretization, Input, Otg, Status};
use proptest::prelude::*;

/// Steps `input` in closed loop until finished; checks the last cycle against the target.
/// Returns the number of cycles.
fn land<const N: usize>(mut input: Input<N>, cycle: f64) -> Result<usize, TestCaseError> {
    input.duration_discretization = DurationDiscretization::Discrete;
    let mut otg = Otg::<N>::new(cycle);
    let Ok(traj) = otg.calculate(&input) else {
        return Ok(0);
    };
    let n = (traj.duration() / cycle).round();
    prop_assert_eq!(traj.duration().to_bits(), (n * cycle).to_bits());
    // A bound well past the trajectory's whole cycles: the loop ends there at the latest.
    for k in 1..=(n as usize + 2) {
        let out = otg
            .step(&input)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(out.fallback.is_none());
        if out.status == Status::Finished {
            prop_assert_eq!(k as f64, n, "finished at cycle {} of {}", k, n);
            prop_assert_eq!(out.time.to_bits(), out.duration.to_bits());
            prop_assert_eq!(out.new_position, input.target_position);
            prop_assert_eq!(out.new_velocity, input.target_velocity);
            prop_assert_eq!(out.new_acceleration, input.target_acceleration);
            return Ok(k);
        }
        input.current_position = out.new_position;
        input.current_velocity = out.new_velocity;
        input.current_acceleration = out.new_acceleration;
    }
    Err(TestCaseError::fail(format!(
        "not finished after {n} + 2 cycles"
    )))
}

/// One DOF inside the limits, or beyond them by a factor of up to 3 in velocity and
/// acceleration (the brake's intermediate pieces first).
fn dof() -> impl Strategy<Value = Dof> {
    (
        strategies::dof(0.5, 5.0, 5.0),
        prop_oneof![Just(1.0), 1.0..3.0f64],
    )
        .prop_map(|(mut d, k)| {
            d.v0 *= k;
            d.a0 *= k;
            d
        })
}

/// Runs `f` on a thread with a stack of 64 MiB: a step of a debug build, whose frames
/// are unoptimized, overflows the test thread's 2 MiB.
fn with_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(f)
        .expect("a thread")
        .join()
        .unwrap_or_else(|e| std::panic::resume_unwind(e));
}

#[test]
fn lands_on_the_target_at_the_last_cycle() {
    with_stack(|| {
        let strategy = (
            [dof(), dof(), dof()],
            prop_oneof![Just(0.001), Just(0.004), 0.0005..0.01f64],
        );
        proptest::test_runner::TestRunner::new(proptest_config(48))
            .run(&strategy, |(dofs, cycle)| {
                land(input_of(&dofs), cycle).map(|_| ())
            })
            .unwrap_or_else(|e| panic!("{e}"));
    });
}

/// The paper's example (Kröger 2012, eq. 13), from beyond both limits: 6487 cycles of 1 ms.
#[test]
fn paper_example_lands_at_its_last_cycle() {
    with_stack(paper_example);
}

fn paper_example() {
    let input = common::paper_input();
    assert_eq!(land(input, 0.001).map_err(|e| e.to_string()), Ok(6487));
}
