//! Input validation: one test per error variant, with the exact `Error` value (DOF index and
//! field name), its `Display` text, and the boundaries of the accepted ranges (limits in
//! [`otg::MIN_LIMIT`, `otg::MAX_MAGNITUDE`], values up to `otg::MAX_MAGNITUDE`).

// Exact comparisons are the point here: boundary values are accepted or not.
#![allow(clippy::float_cmp)]

mod common;

use otg::{Error, Input, MAX_CYCLE_TIME, MAX_MAGNITUDE, MIN_CYCLE_TIME, MIN_LIMIT, Otg};

/// Three DOFs at rest, moving to a nearby target, with modest symmetric limits: valid.
fn base() -> Input<3> {
    let mut input = Input::<3>::new([1.0, 2.0, 3.0], [2.0, 3.0, 4.0], [10.0, 20.0, 30.0]);
    input.current_position = [0.0, 1.0, -1.0];
    input.current_velocity = [0.1, -0.2, 0.3];
    input.current_acceleration = [0.2, 0.0, -0.3];
    input.target_position = [1.0, -1.0, 2.0];
    input.target_velocity = [0.0, 0.5, -0.5];
    input.target_acceleration = [0.0, 0.0, 0.5];
    input
}

fn calc<const N: usize>(input: &Input<N>) -> Result<otg::Trajectory<N>, Error> {
    Otg::<N>::new(0.001).calculate(input)
}

/// `calculate` and `step` both fail with `expected`, whose `Display` text is non-empty and
/// names the field (and the DOF).
fn rejects<const N: usize>(input: &Input<N>, expected: Error) {
    assert_eq!(
        calc(input).map(|_| ()),
        Err(expected),
        "calculate, input {input:?}"
    );
    assert_eq!(
        Otg::<N>::new(0.001).step(input).map(|_| ()),
        Err(expected),
        "step"
    );
    let text = expected.to_string();
    assert!(!text.is_empty());
    match expected {
        Error::NonFinite { dof, field }
        | Error::InfiniteLimit { dof, field }
        | Error::NonPositiveLimit { dof, field }
        | Error::NonNegativeMinLimit { dof, field }
        | Error::MagnitudeOutOfRange { dof, field }
        | Error::TargetBeyondLimits { dof, field }
        | Error::PositionOutsideLimits { dof, field } => {
            assert!(text.contains(field), "{text:?} does not name {field}");
            assert!(
                text.contains(&dof.to_string()),
                "{text:?} does not name dof {dof}"
            );
        }
        Error::TargetUnreachable { dof }
        | Error::NoProfile { dof }
        | Error::BeyondPrecision { dof }
        | Error::InvalidPositionLimits { dof }
        | Error::PositionLimits { dof } => {
            assert!(
                text.contains(&dof.to_string()),
                "{text:?} does not name dof {dof}"
            );
        }
        _ => {}
    }
}

/// `calculate` succeeds and the trajectory is valid.
fn accepts<const N: usize>(input: &Input<N>) {
    let traj = calc(input).unwrap_or_else(|e| panic!("rejected with {e:?} ({e}): {input:?}"));
    common::check_trajectory(input, &traj).unwrap_or_else(|e| panic!("{e}: {input:?}"));
}

type Field = fn(&mut Input<3>) -> &mut [f64; 3];

/// Every `[f64; N]` field of the input, by name, as spelled in `Input` and in the errors.
const VALUE_FIELDS: [(&str, Field); 6] = [
    ("current_position", |i| &mut i.current_position),
    ("current_velocity", |i| &mut i.current_velocity),
    ("current_acceleration", |i| &mut i.current_acceleration),
    ("target_position", |i| &mut i.target_position),
    ("target_velocity", |i| &mut i.target_velocity),
    ("target_acceleration", |i| &mut i.target_acceleration),
];

const LIMIT_FIELDS: [(&str, Field); 3] = [
    ("max_velocity", |i| &mut i.max_velocity),
    ("max_acceleration", |i| &mut i.max_acceleration),
    ("max_jerk", |i| &mut i.max_jerk),
];

#[test]
fn base_input_is_valid() {
    accepts(&base());
}

#[test]
fn non_finite_values() {
    for (field, get) in VALUE_FIELDS.iter().chain(LIMIT_FIELDS.iter()) {
        for dof in 0..3 {
            for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut input = base();
                get(&mut input)[dof] = x;
                // The lower orders: an infinite jerk limit is the second order (accepted:
                // tests/lower_orders.rs), an infinite acceleration limit needs it.
                match (*field, x) {
                    ("max_jerk", f64::INFINITY) => continue,
                    ("max_acceleration", f64::INFINITY) => {
                        rejects(&input, Error::InfiniteLimit { dof, field });
                    }
                    _ => rejects(&input, Error::NonFinite { dof, field }),
                }
            }
        }
    }
}

#[test]
fn non_finite_min_limits() {
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut input = base();
        input.min_velocity = Some([-1.0, x, -3.0]);
        rejects(
            &input,
            Error::NonFinite {
                dof: 1,
                field: "min_velocity",
            },
        );
        let mut input = base();
        input.min_acceleration = Some([-1.0, -1.0, x]);
        rejects(
            &input,
            Error::NonFinite {
                dof: 2,
                field: "min_acceleration",
            },
        );
    }
}

#[test]
fn invalid_cycle_time() {
    for cycle in [
        0.0,
        -0.0,
        -1e-3,
        -f64::MIN_POSITIVE,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        // Positive and finite, but outside [MIN_CYCLE_TIME, MAX_CYCLE_TIME].
        f64::MIN_POSITIVE,
        1e308,
    ] {
        let mut otg = Otg::<3>::new(cycle);
        assert_eq!(
            otg.step(&base()),
            Err(Error::InvalidCycleTime),
            "cycle time {cycle}"
        );
        // Checked before the input.
        let mut bad = base();
        bad.target_position[0] = f64::NAN;
        assert_eq!(
            otg.step(&bad),
            Err(Error::InvalidCycleTime),
            "cycle time {cycle}"
        );
        // The offline calculation does not use the cycle time.
        assert!(otg.calculate(&base()).is_ok());
    }
    assert!(!Error::InvalidCycleTime.to_string().is_empty());
    assert!(Error::InvalidCycleTime.to_string().contains("cycle"));
    // Tiny and large cycle times are fine, up to the ends of the range.
    for cycle in [MIN_CYCLE_TIME, 1e-9, 1e3, MAX_CYCLE_TIME] {
        assert!(
            Otg::<3>::new(cycle).step(&base()).is_ok(),
            "cycle time {cycle}"
        );
    }
}

#[test]
fn non_positive_limits() {
    for (field, get) in LIMIT_FIELDS {
        for dof in 0..3 {
            for x in [0.0, -0.0, -1.0, -MIN_LIMIT] {
                let mut input = base();
                get(&mut input)[dof] = x;
                rejects(&input, Error::NonPositiveLimit { dof, field });
            }
        }
    }
}

#[test]
fn non_negative_min_limits() {
    for x in [0.0, -0.0, 1.0, MIN_LIMIT] {
        let mut input = base();
        input.min_velocity = Some([-1.0, -2.0, x]);
        rejects(
            &input,
            Error::NonNegativeMinLimit {
                dof: 2,
                field: "min_velocity",
            },
        );
        let mut input = base();
        input.min_acceleration = Some([x, -3.0, -4.0]);
        rejects(
            &input,
            Error::NonNegativeMinLimit {
                dof: 0,
                field: "min_acceleration",
            },
        );
    }
}

#[test]
fn magnitude_of_values() {
    let over = MAX_MAGNITUDE.next_up();
    for (field, get) in VALUE_FIELDS {
        for x in [over, -over, 1e300, -1e300, f64::MAX] {
            let mut input = base();
            get(&mut input)[1] = x;
            rejects(&input, Error::MagnitudeOutOfRange { dof: 1, field });
        }
    }
    // Positions of magnitude exactly MAX_MAGNITUDE are accepted (and solved).
    let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    input.current_position = [MAX_MAGNITUDE];
    input.target_position = [MAX_MAGNITUDE - 10.0];
    accepts(&input);
    input.current_position = [-MAX_MAGNITUDE];
    input.target_position = [-MAX_MAGNITUDE + 1e4];
    accepts(&input);
}

#[test]
fn magnitude_of_limits() {
    let over = MAX_MAGNITUDE.next_up();
    let under = MIN_LIMIT.next_down();
    for (field, get) in LIMIT_FIELDS {
        for x in [over, under, f64::MIN_POSITIVE, 1e300] {
            let mut input = base();
            get(&mut input)[2] = x;
            rejects(&input, Error::MagnitudeOutOfRange { dof: 2, field });
        }
    }
    for x in [-over, -under, -f64::MIN_POSITIVE] {
        let mut input = base();
        input.min_velocity = Some([x, -2.0, -3.0]);
        rejects(
            &input,
            Error::MagnitudeOutOfRange {
                dof: 0,
                field: "min_velocity",
            },
        );
        let mut input = base();
        input.min_acceleration = Some([-2.0, x, -4.0]);
        rejects(
            &input,
            Error::MagnitudeOutOfRange {
                dof: 1,
                field: "min_acceleration",
            },
        );
    }
}

/// Limits exactly at the ends of the supported range are accepted, and solved.
#[test]
fn limits_on_the_range_ends() {
    let mut failures = Vec::new();
    for (vmax, amax, jmax) in [
        (MIN_LIMIT, 1.0, 1.0),
        (1.0, MIN_LIMIT, 1.0),
        (1.0, 1.0, MIN_LIMIT),
        (MAX_MAGNITUDE, 1.0, 1.0),
        (1.0, MAX_MAGNITUDE, 1.0),
        (1.0, 1.0, MAX_MAGNITUDE),
        (MAX_MAGNITUDE, MAX_MAGNITUDE, MAX_MAGNITUDE),
        (MIN_LIMIT, MIN_LIMIT, MIN_LIMIT),
    ] {
        for directional in [false, true] {
            let mut input = Input::<1>::new([vmax], [amax], [jmax]);
            input.target_position = [1.0];
            if directional {
                input.min_velocity = Some([-vmax]);
                input.min_acceleration = Some([-amax]);
            }
            match calc(&input) {
                Err(e) => failures.push(format!("{e:?} for {input:?}")),
                Ok(traj) => {
                    if let Err(e) = common::check_trajectory(&input, &traj) {
                        failures.push(format!("{e} for {input:?}"));
                    }
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn target_beyond_limits() {
    // Symmetric limits: dof 1 has vmax 2, amax 3, jmax 20.
    for vf in [2.0f64.next_up(), -2.0f64.next_up(), 5.0, -1e6] {
        let mut input = base();
        input.target_velocity[1] = vf;
        input.target_acceleration[1] = 0.0;
        rejects(
            &input,
            Error::TargetBeyondLimits {
                dof: 1,
                field: "target_velocity",
            },
        );
    }
    for af in [3.0f64.next_up(), -3.0f64.next_up(), 1e6] {
        let mut input = base();
        input.target_velocity[1] = 0.0;
        input.target_acceleration[1] = af;
        rejects(
            &input,
            Error::TargetBeyondLimits {
                dof: 1,
                field: "target_acceleration",
            },
        );
    }
    // Directional limits: the minimum side is checked against min_*.
    let mut input = base();
    input.min_velocity = Some([-1.0, -0.5, -3.0]);
    input.target_velocity[1] = -0.6;
    rejects(
        &input,
        Error::TargetBeyondLimits {
            dof: 1,
            field: "target_velocity",
        },
    );
    input.target_velocity[1] = 1.9; // beyond -min but inside max: fine
    accepts(&input);
    let mut input = base();
    input.min_acceleration = Some([-2.0, -3.0, -0.25]);
    input.target_acceleration[2] = -0.3;
    input.target_velocity[2] = 0.0;
    rejects(
        &input,
        Error::TargetBeyondLimits {
            dof: 2,
            field: "target_acceleration",
        },
    );
}

/// Targets exactly on their limits are valid.
#[test]
fn target_on_limits() {
    let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    input.target_position = [5.0];
    for (vf, af) in [
        (1.0, 0.0),
        (-1.0, 0.0),
        (0.5, -1.0),
        (-0.5, 1.0),
        (0.0, 0.5),
        (1.0, 1.0),
        (-1.0, -1.0),
    ] {
        input.target_velocity = [vf];
        input.target_acceleration = [af];
        accepts(&input);
    }
}

/// A target acceleration whose braking (arrival) velocity vf − af·|af|/(2J) lies beyond a
/// velocity limit cannot be reached.
#[test]
fn target_unreachable() {
    // vmax = 1, J = 1: arriving at v = 1 with a = -0.5 means coming from 1.125.
    let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    input.target_position = [3.0];
    input.target_velocity = [1.0];
    input.target_acceleration = [-0.5];
    rejects(&input, Error::TargetUnreachable { dof: 0 });
    input.target_velocity = [-1.0];
    input.target_acceleration = [0.5];
    rejects(&input, Error::TargetUnreachable { dof: 0 });
    // Arrival velocity exactly on the limit: v = 0.5, a = -1 (from 1.0). Valid.
    input.target_velocity = [0.5];
    input.target_acceleration = [-1.0];
    accepts(&input);
    // A little further is not.
    input.target_velocity = [0.5 + 1e-15];
    rejects(&input, Error::TargetUnreachable { dof: 0 });
    // In a later DOF, with directional limits: dof 2 has vmax 3, vmin -0.1, J 30; arriving
    // at v = 0 with a = 3 means coming from -0.15.
    let mut input = base();
    input.min_velocity = Some([-1.0, -2.0, -0.1]);
    input.target_velocity[2] = 0.0;
    input.target_acceleration[2] = 3.0;
    rejects(&input, Error::TargetUnreachable { dof: 2 });
    // The same on the other side is fine: arriving at 0 with a = -3 comes from 0.15 < 3.
    input.target_acceleration[2] = -3.0;
    accepts(&input);
}

/// `NoProfile` cannot be produced on purpose (it reports a numerical failure); its text.
#[test]
fn no_profile_display() {
    let text = Error::NoProfile { dof: 7 }.to_string();
    assert!(!text.is_empty() && text.contains('7'), "{text:?}");
    let text = Error::BeyondPrecision { dof: 5 }.to_string();
    assert!(text.contains("dof 5") && text.contains("1e-8"), "{text:?}");
    let text = Error::PositionLimits { dof: 3 }.to_string();
    assert!(
        text.contains("dof 3") && text.contains("position limits"),
        "{text:?}"
    );
    let text = Error::InvalidPositionLimits { dof: 2 }.to_string();
    assert!(
        text.contains("dof 2") && text.contains("min_position"),
        "{text:?}"
    );
    let text = Error::PositionOutsideLimits {
        dof: 1,
        field: "target_position",
    }
    .to_string();
    assert!(
        text.contains("dof 1") && text.contains("target_position"),
        "{text:?}"
    );
}

/// The first invalid DOF is reported.
#[test]
fn first_invalid_dof_is_reported() {
    let mut input = base();
    input.max_jerk[2] = -1.0;
    input.current_position[1] = f64::NAN;
    rejects(
        &input,
        Error::NonFinite {
            dof: 1,
            field: "current_position",
        },
    );
}

/// Current states beyond the limits.
///
/// These were `Error::StateBeyondLimits { dof }` until the X.001–X.009 tree: that change
/// removed the variant and turned them into successes. They must now be calculated: the
/// trajectory starts at the state and ends exactly at the target.
mod beyond {
    use super::*;

    fn succeeds(input: &Input<3>) {
        let traj = calc(input).unwrap_or_else(|e| panic!("rejected with {e:?} ({e}): {input:?}"));
        assert!(traj.duration().is_finite() && traj.duration() > 0.0);
        for (i, prof) in traj.profiles().iter().enumerate() {
            let s = prof.at_time(0.0);
            assert_eq!(
                (s.position, s.velocity, s.acceleration),
                (
                    input.current_position[i],
                    input.current_velocity[i],
                    input.current_acceleration[i]
                ),
                "dof {i}"
            );
            let e = prof.at_time(prof.duration());
            assert_eq!(
                (e.position, e.velocity, e.acceleration),
                (
                    input.target_position[i],
                    input.target_velocity[i],
                    input.target_acceleration[i]
                ),
                "dof {i}"
            );
        }
        assert!(Otg::<3>::new(0.001).step(input).is_ok());
    }

    #[test]
    fn velocity_beyond() {
        // dof 1: vmax 2.
        let mut input = base();
        input.current_velocity[1] = 2.5;
        succeeds(&input);
        input.current_velocity[1] = -2.0 * (1.0 + 1e-9);
        succeeds(&input);
        // Directional: dof 0 with vmin -0.5.
        let mut input = base();
        input.min_velocity = Some([-0.5, -2.0, -3.0]);
        input.current_velocity[0] = -0.6;
        input.current_acceleration[0] = 0.0;
        succeeds(&input);
    }

    #[test]
    fn acceleration_beyond() {
        // dof 2: amax 4.
        let mut input = base();
        input.current_acceleration[2] = 4.5;
        input.current_velocity[2] = -2.0;
        succeeds(&input);
        input.current_acceleration[2] = -8.0;
        input.current_velocity[2] = 2.0;
        succeeds(&input);
    }

    #[test]
    fn braking_velocity_beyond() {
        // dof 0: vmax 1, amax 2, J 10: v = 0.9, a = 2 brakes to 0.9 + 0.2 = 1.1.
        let mut input = base();
        input.current_velocity[0] = 0.9;
        input.current_acceleration[0] = 2.0;
        succeeds(&input);
        input.current_velocity[0] = -0.9;
        input.current_acceleration[0] = -2.0;
        succeeds(&input);
    }
}

/// States within the crate's rounding tolerance of a limit (1e-11 of the limit range) are
/// inside: a controller feeds back states that ran along a limit.
#[test]
fn state_on_limits_up_to_rounding() {
    let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    input.target_position = [2.0];
    for (v, a) in [
        (1.0, 0.0),
        (-1.0, 0.0),
        (0.5, 1.0),
        (-0.5, -1.0),
        (1.0 + 1e-13, 0.0),
        (0.0, 1.0 + 1e-13),
        (0.5 + 1e-13, 1.0),
    ] {
        input.current_velocity = [v];
        input.current_acceleration = [a];
        let traj = calc(&input).unwrap_or_else(|e| panic!("({v}, {a}): {e}"));
        assert!(
            traj.profiles()[0].intermediate().is_empty(),
            "({v}, {a}) counts as beyond"
        );
        if common::current_inside(v, a, &common::Limits::of(&input, 0)) {
            common::check_trajectory(&input, &traj).unwrap_or_else(|e| panic!("({v}, {a}): {e}"));
        }
    }
}
