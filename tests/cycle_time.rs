//! The control cycle time: every call that uses it (`step` always, `calculate` and
//! `calculate_into` with `DurationDiscretization::Discrete`) rejects one outside
//! [`otg::MIN_CYCLE_TIME`, `otg::MAX_CYCLE_TIME`] with `Error::InvalidCycleTime`, before
//! anything else; on both ends of that range, with inputs at the ends of the supported
//! magnitudes, nothing overflows.

// Exact comparisons are the point here: boundary values are accepted or not.
#![allow(clippy::float_cmp)]

mod common;

use otg::{
    DurationDiscretization, Error, Input, MAX_CYCLE_TIME, MAX_MAGNITUDE, MIN_CYCLE_TIME, MIN_LIMIT,
    Otg, Status, Synchronization, Trajectory,
};

/// Cycle times outside the range: not positive, not finite, and finite positive values
/// beyond either end (5e-324 once gave an infinite duration, 1e308 an infinite position).
const OUTSIDE: [f64; 10] = [
    0.0,
    -0.0,
    -1.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    5e-324,
    1e308,
    MIN_CYCLE_TIME * (1.0 - f64::EPSILON),
    MAX_CYCLE_TIME * (1.0 + f64::EPSILON),
];

/// Two DOFs moving to a moving target, with whole-cycle durations.
fn discrete() -> Input<2> {
    let mut input = Input::<2>::new([1.0, 2.0], [2.0, 3.0], [10.0, 20.0]);
    input.current_velocity = [0.1, -0.2];
    input.target_position = [1.0, -1.0];
    input.target_velocity = [0.5, 0.0];
    input.target_acceleration = [0.5, 0.0];
    input.duration_discretization = DurationDiscretization::Discrete;
    input
}

#[test]
fn discrete_calculation_rejects_cycle_times_outside_the_range() {
    for cycle in OUTSIDE {
        let otg = Otg::<2>::new(cycle);
        for sync in [
            Synchronization::Time,
            Synchronization::Phase,
            Synchronization::None,
        ] {
            let mut input = discrete();
            input.synchronization = sync;
            assert_eq!(
                otg.calculate(&input).map(|_| ()),
                Err(Error::InvalidCycleTime),
                "calculate, cycle time {cycle:e}, {sync:?}"
            );
            // A rejected input leaves the caller's storage unchanged.
            let mut traj = Trajectory::idle();
            assert_eq!(
                otg.calculate_into(&input, &mut traj),
                Err(Error::InvalidCycleTime),
                "calculate_into, cycle time {cycle:e}, {sync:?}"
            );
            assert_eq!(traj, Trajectory::idle());
        }
        // Checked before the input.
        let mut bad = discrete();
        bad.target_position[0] = f64::NAN;
        assert_eq!(
            otg.calculate(&bad).map(|_| ()),
            Err(Error::InvalidCycleTime),
            "cycle time {cycle:e}"
        );
    }
}

#[test]
fn continuous_calculation_does_not_use_the_cycle_time() {
    for cycle in OUTSIDE {
        let otg = Otg::<2>::new(cycle);
        let mut input = discrete();
        input.duration_discretization = DurationDiscretization::Continuous;
        let traj = otg
            .calculate(&input)
            .unwrap_or_else(|e| panic!("cycle time {cycle:e}: {e}"));
        assert_eq!(Some(traj), Otg::<2>::new(0.001).calculate(&input).ok());
        assert!(otg.min_durations(&input).is_ok());
    }
}

#[test]
fn step_rejects_cycle_times_outside_the_range() {
    for cycle in OUTSIDE {
        for discretization in [
            DurationDiscretization::Continuous,
            DurationDiscretization::Discrete,
        ] {
            let mut otg = Otg::<2>::new(cycle);
            let mut input = discrete();
            input.duration_discretization = discretization;
            assert_eq!(
                otg.step(&input),
                Err(Error::InvalidCycleTime),
                "cycle time {cycle:e}, {discretization:?}"
            );
            assert!(otg.trajectory().is_none());
        }
    }
}

/// Whole cycles of the smallest and the largest cycle time: the duration is finite and a
/// whole number of cycles, and the trajectory is valid.
#[test]
fn discrete_calculation_on_the_range_ends() {
    for cycle in [MIN_CYCLE_TIME, MAX_CYCLE_TIME] {
        let input = discrete();
        let traj = Otg::<2>::new(cycle)
            .calculate(&input)
            .unwrap_or_else(|e| panic!("cycle time {cycle:e}: {e}"));
        let d = traj.duration();
        let cycles = (d / cycle).round();
        assert!(d.is_finite() && cycles >= 1.0, "cycle time {cycle:e}: {d}");
        assert!(
            (d - cycles * cycle).abs() <= 1e-12 * d,
            "cycle time {cycle:e}: {d} is not whole cycles"
        );
        common::check_trajectory(&input, &traj).unwrap_or_else(|e| panic!("{cycle:e}: {e}"));
    }
}

/// The longest motions the supported magnitudes allow (a velocity and an acceleration of
/// `MAX_MAGNITUDE` beyond limits down to `MIN_LIMIT`, to a target at rest
/// `2·MAX_MAGNITUDE` away) rounded to cycles of `MIN_CYCLE_TIME`: the number of cycles
/// stays finite.
#[test]
fn longest_motions_in_the_smallest_cycles() {
    let big = MAX_MAGNITUDE;
    let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    input.current_position = [-big];
    input.target_position = [big];
    input.duration_discretization = DurationDiscretization::Discrete;
    let otg = Otg::<1>::new(MIN_CYCLE_TIME);
    let mut longest: f64 = 0.0;
    for limit in [1.0, 1e-3, 1e-6, MIN_LIMIT] {
        input.max_velocity = [limit];
        input.max_acceleration = [limit];
        input.max_jerk = [limit];
        for (v0, a0) in [(big, 0.0), (0.0, big), (big, big), (-big, big)] {
            input.current_velocity = [v0];
            input.current_acceleration = [a0];
            // The solver may give up on these extremes (`NoProfile`); what it returns
            // must be finite.
            if let Ok(traj) = otg.calculate(&input) {
                let d = traj.duration();
                longest = longest.max(d);
                assert!(d.is_finite() && d > 0.0, "{input:?}: duration {d}");
                let end = traj.at_time(d);
                assert!(end.position[0].is_finite(), "{input:?}: {end:?}");
            }
        }
    }
    // The longest motion of all (1.25e95 s) is what `MIN_CYCLE_TIME` was derived from.
    assert!(longest > 1e95 && longest < 1e96, "{longest:e}");
}

/// One cycle of `MAX_CYCLE_TIME` past the end of a motion to a target moving at the
/// largest velocity and acceleration: the extrapolated state, p + v·t + a·t²/2, is finite,
/// and so it stays for as many cycles as a test can run.
#[test]
fn step_of_the_largest_cycle_to_a_moving_target() {
    let big = MAX_MAGNITUDE;
    let mut input = Input::<2>::new([big; 2], [big; 2], [big; 2]);
    input.current_position = [big, -big];
    input.target_position = [-big, big];
    // Reachable: the target acceleration is braked at the jerk limit within the velocity
    // limit (a²/(2j) = big/2).
    input.target_acceleration = [-big, big];
    input.target_velocity = [big / 2.0, -big / 2.0];
    let mut otg = Otg::<2>::new(MAX_CYCLE_TIME);
    let mut out = otg.step(&input).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(out.status, Status::Finished);
    for _ in 0..1000 {
        let ok = out
            .new_position
            .iter()
            .chain(&out.new_velocity)
            .chain(&out.new_acceleration)
            .all(|x| x.is_finite());
        assert!(ok && out.time.is_finite(), "{out:?}");
        input.current_position = out.new_position;
        input.current_velocity = out.new_velocity;
        input.current_acceleration = out.new_acceleration;
        out = otg.step(&input).unwrap_or_else(|e| panic!("{e}"));
        assert!(!out.new_calculation);
    }
}

/// On the ends of the range, `step` runs.
#[test]
fn step_on_the_range_ends() {
    for cycle in [MIN_CYCLE_TIME, MAX_CYCLE_TIME] {
        let mut otg = Otg::<2>::new(cycle);
        let out = otg
            .step(&discrete())
            .unwrap_or_else(|e| panic!("cycle time {cycle:e}: {e}"));
        assert!(out.duration.is_finite() && out.time == cycle);
    }
}

/// The error's text gives the range.
#[test]
fn display_names_the_range() {
    let text = Error::InvalidCycleTime.to_string();
    assert!(text.contains("cycle time"), "{text}");
    for bound in [MIN_CYCLE_TIME, MAX_CYCLE_TIME] {
        assert!(
            text.contains(&format!("{bound:e}")),
            "{text} lacks {bound:e}"
        );
    }
}
