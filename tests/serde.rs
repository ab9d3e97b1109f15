//! With the `serde` feature: inputs and profiles survive a JSON round trip, and a
//! deserialized profile evaluates exactly like the original (`cargo test --features serde`).
#![cfg(feature = "serde")]

use otg::{Input, Otg, Profile};

#[test]
fn input_and_profile_round_trip() {
    let mut input = Input::<2>::new([1.0, 2.0], [3.0, 4.0], [10.0, 20.0]);
    input.current_velocity = [0.5, -0.25];
    input.target_position = [1.0, -2.0];
    input.min_velocity = Some([-0.5, -1.0]);
    let text = serde_json::to_string(&input).expect("serialize input");
    let back: Input<2> = serde_json::from_str(&text).expect("deserialize input");
    assert_eq!(back, input);

    let traj = Otg::<2>::new(0.001)
        .calculate(&input)
        .expect("a trajectory");
    for prof in traj.profiles() {
        let text = serde_json::to_string(prof).expect("serialize profile");
        let back: Profile = serde_json::from_str(&text).expect("deserialize profile");
        assert_eq!(&back, prof);
        for k in 0..=20 {
            let t = prof.duration() * k as f64 / 20.0;
            assert_eq!(back.at_time(t), prof.at_time(t));
        }
    }
}

mod common;

use common::{Dof, input_of, proptest_config, strategies};
use otg::{Error, Output, Trajectory};
use proptest::prelude::*;

/// `value` through JSON and back.
fn round_trip<T: serde::Serialize + serde::de::DeserializeOwned>(value: &T) -> T {
    let text = serde_json::to_string(value).expect("serialize");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("deserialize {text}: {e}"))
}

/// A replayed trajectory is the original: equal, and equal at every sampled instant, before
/// its start, on it, at the segment bounds and after its end.
fn check_replay<const N: usize>(traj: &Trajectory<N>) {
    let back = round_trip(traj);
    assert_eq!(&back, traj);
    assert_eq!(back.duration().to_bits(), traj.duration().to_bits());
    let d = traj.duration();
    let mut times: Vec<f64> = (0..=64).map(|k| d * f64::from(k) / 64.0).collect();
    times.extend([-1.0, 1.5 * d + 1.0]);
    for prof in traj.profiles() {
        let mut t = 0.0;
        for s in prof.segments() {
            t += s.duration;
            times.push(t);
        }
    }
    for t in times {
        assert_eq!(back.at_time(t), traj.at_time(t), "at t = {t}");
    }
}

/// Steps through `input` a few cycles (output fed back), replaying each Output and the
/// cached trajectory.
fn check_steps<const N: usize>(input: &otg::Input<N>, cycles: usize) {
    let mut otg = Otg::<N>::new(0.001);
    let mut cur = *input;
    for _ in 0..cycles {
        let Ok(out) = otg.step(&cur) else { return };
        let back: Output<N> = round_trip(&out);
        assert_eq!(back, out);
        if let Some(traj) = otg.trajectory() {
            check_replay(traj);
        }
        cur.current_position = out.new_position;
        cur.current_velocity = out.new_velocity;
        cur.current_acceleration = out.new_acceleration;
    }
}

/// The paper's example (Kröger 2012, eq. 13): a trajectory with intermediate pieces.
#[test]
fn trajectory_with_brake_replays() {
    let input = common::paper_input();
    let traj = Otg::<1>::new(0.001)
        .calculate(&input)
        .expect("a trajectory");
    assert_eq!(traj.profiles()[0].intermediate().len(), 3);
    check_replay(&traj);
    check_steps(&input, 5);
}

/// An Output of the safety layer carries its Fallback, error and stopped DOFs through.
#[test]
fn fallback_output_replays() {
    let mut input = Input::<3>::new([1.0; 3], [2.0; 3], [10.0; 3]);
    input.target_position = [1.0, -0.5, 0.25];
    input.current_velocity = [0.3, 1.5, -0.2];
    let out = Otg::<3>::new(0.001)
        .step_with_failure(&input, [false, true, false])
        .expect("a valid input");
    let fallback = out.fallback.expect("the safety layer ran");
    assert_eq!(fallback.stopped, [false, true, false]);
    assert_eq!(round_trip(&out), out);
}

/// Every kind of error survives the round trip; a field name no input has is refused.
#[test]
fn errors_replay() {
    let fields = [
        "current_position",
        "current_velocity",
        "current_acceleration",
        "target_position",
        "target_velocity",
        "target_acceleration",
        "max_velocity",
        "max_acceleration",
        "max_jerk",
        "min_velocity",
        "min_acceleration",
        "min_position",
        "max_position",
    ];
    let mut errors = vec![
        Error::InvalidCycleTime,
        Error::InvalidMinimumDuration,
        Error::TargetUnreachable { dof: 3 },
        Error::NoProfile { dof: 7 },
        Error::BeyondPrecision { dof: 2 },
        Error::InvalidPositionLimits { dof: 4 },
        Error::PositionLimits { dof: 5 },
    ];
    for (dof, field) in fields.into_iter().enumerate() {
        errors.extend([
            Error::NonFinite { dof, field },
            Error::NonPositiveLimit { dof, field },
            Error::NonNegativeMinLimit { dof, field },
            Error::MagnitudeOutOfRange { dof, field },
            Error::TargetBeyondLimits { dof, field },
            Error::PositionOutsideLimits { dof, field },
        ]);
    }
    for e in errors {
        assert_eq!(round_trip(&e), e);
    }
    // What the library returns, not only what is constructed here.
    let mut input = Input::<2>::new([1.0; 2], [1.0; 2], [1.0; 2]);
    input.max_jerk[1] = 0.0;
    let e = Otg::<2>::new(0.001)
        .calculate(&input)
        .expect_err("rejected");
    assert_eq!(round_trip(&e), e);
    let text = r#"{"NonFinite":{"dof":0,"field":"no_such_field"}}"#;
    assert!(serde_json::from_str::<Error>(text).is_err());
}

/// Three DOFs inside the limits, or beyond them by a factor of up to 3 in velocity and
/// acceleration (the brake's intermediate pieces in the profiles).
fn dof() -> impl Strategy<Value = Dof> {
    (
        strategies::dof(0.1, 10.0, 10.0),
        prop_oneof![Just(1.0), 1.0..3.0f64],
    )
        .prop_map(|(mut d, k)| {
            d.v0 *= k;
            d.a0 *= k;
            d
        })
}

fn dofs3() -> impl Strategy<Value = [Dof; 3]> {
    [dof(), dof(), dof()]
}

proptest! {
    #![proptest_config(proptest_config(64))]

    /// Any calculated trajectory, and the outputs of a few cycles on it, replay exactly.
    #[test]
    fn trajectories_and_outputs_replay(dofs in dofs3()) {
        let input = input_of(&dofs);
        if let Ok(traj) = Otg::<3>::new(0.001).calculate(&input) {
            check_replay(&traj);
        }
        check_steps(&input, 3);
    }
}
