//! Stretching (issue 19, classes 3 and 4): a DOF given a duration far longer than its own
//! minimum, by `minimum_duration`, `Discrete` or a slower DOF. Regression tests with the
//! reproducers, and properties generated on the manifolds directly: states sampled from
//! the solver's own trajectories in their last segments, stretched by a slower DOF or a
//! minimum duration; states cruising on (or just below) the velocity limit to a target
//! cruising there, stretched by a minimum duration.
//!
//! `OTG_PROPTEST_CASES=<n>` runs `n` cases per property instead of the default.

mod common;

use common::strategies::{self, log_uniform};
use common::{Dof, Limits, check_trajectory, input_of, input1};
use otg::{DurationDiscretization, Input, Otg, Synchronization};
use proptest::prelude::*;

fn solve<const N: usize>(input: &Input<N>, cycle: f64) -> f64 {
    let traj = Otg::<N>::new(cycle)
        .calculate(input)
        .unwrap_or_else(|e| panic!("error {e:?} for {input:?}"));
    check_trajectory(input, &traj).unwrap_or_else(|e| panic!("{e} for {input:?}"));
    traj.duration()
}

fn close(t: f64, expected: f64) -> bool {
    (t - expected).abs() <= 1e-9 * expected
}

/// Issue 19, class 3: from a state cruising at (or just below) the velocity limit to a
/// target cruising there, the profile that dips to near rest and back is a valid extremal
/// (about 2000 s) but bounds no inoperative interval: 1001 s is feasible by a dip to
/// 0.999001 and a cruise.
#[test]
fn dip_from_the_velocity_limit_is_no_interval() {
    let lim = Limits::symmetric(1.0, 0.001, 1.0);
    for v in [0.999999999999999, 1.0, 0.999] {
        let mut input = input1(0.0, v, 0.0, 1000.001, v, 0.0, lim);
        input.minimum_duration = Some(1001.0);
        let t = solve(&input, 0.001);
        assert!(close(t, 1001.0), "{v}: {t}");
    }
}

/// Issue 19, class 3, with a jerk limit 1e9 times the acceleration limit: Ruckig 0.19.4
/// gives the minimum duration 487.8 s; with a0 = 0.539, phase synchronization and whole
/// cycles it gives 487.695 s, below the minimum duration (its error): 487.8 s is feasible.
#[test]
fn minimum_duration_at_the_velocity_limit() {
    let lim = Limits::symmetric(876.8227225763959, 1.7978924699332304, 1655370688.3700716);
    for (a0, phase) in [(0.0, false), (0.5393677409799691, true)] {
        let v = lim.vmax;
        let mut input = input1(0.0, v, a0, 427621.840396577, v, 0.0, lim);
        input.minimum_duration = Some(487.8);
        if phase {
            input.synchronization = Synchronization::Phase;
            input.duration_discretization = DurationDiscretization::Discrete;
        }
        let t = solve(&input, 0.001);
        assert!(close(t, 487.8), "{a0}: {t}");
    }
}

/// Issue 19, class 4: a DOF on its final ramp to rest (its braking velocity 0 up to
/// rounding), stretched to 64.8 s by the minimum duration. Ruckig 0.19.4: 64.7944750905921 s.
#[test]
fn final_ramp_stretched_by_the_minimum_duration() {
    let lim = Limits::symmetric(2.6323402463342083, 71.73902166169414, 5292.202245631065);
    let mut input = input1(
        -0.02970450194737101,
        -0.11109189856337753,
        34.290546657891745,
        -0.02994443998917884,
        0.0,
        0.0,
        lim,
    );
    input.minimum_duration = Some(64.7944750905921);
    let t = solve(&input, 0.001);
    assert!(close(t, 64.7944750905921), "{t}");
}

/// Issue 19, class 4: DOF 1 on its final ramp to rest, synchronized to DOF 0's 5048 s
/// (cycle 0.5 ms). Ruckig 0.19.4: 5048.122530542716 s.
#[test]
fn final_ramp_synchronized_to_a_slow_dof() {
    let mut input = Input::<2>::new(
        [0.04592839412071264, 7011.084305450375],
        [0.0004300278595030408, 3293.9436406664067],
        [0.08369166719184795, 906812.5272575825],
    );
    input.current_position = [-1.9284257434677337, -543.8701549212383];
    input.current_velocity = [-0.4002242878841614, -2.434889162705654];
    input.current_acceleration = [0.0004300278595030408, 2101.4223731678567];
    input.target_position = [-1.6242471900274789, -543.872035769597];
    input.target_velocity = [0.03634039054860859, 0.0];
    let t = solve(&input, 0.0005);
    assert!(close(t, 5048.122530542716), "{t}");
}

/// Issue 19, class 5: phase synchronization (cycle 10 ms) from beyond the velocity limit
/// ends exactly on the target at rest, as time synchronization does.
#[test]
fn phase_synchronized_end_state_is_the_target() {
    let lim = Limits::symmetric(429.80507418753166, 70231.34689025482, 39842.40625465998);
    let pf = 182.3790895538049;
    for sync in [Synchronization::Time, Synchronization::Phase] {
        let mut input = input1(
            0.0,
            -1240.815774345674,
            12334.581847724892,
            pf,
            0.0,
            0.0,
            lim,
        );
        input.synchronization = sync;
        let traj = Otg::<1>::new(0.01).calculate(&input).expect("a trajectory");
        let e = traj.profiles()[0].end_state();
        assert_eq!(
            (e.position, e.velocity, e.acceleration),
            (pf, 0.0, 0.0),
            "{sync:?}"
        );
        let s = traj.at_time(traj.duration());
        assert_eq!(
            (s.position[0], s.velocity[0], s.acceleration[0]),
            (pf, 0.0, 0.0),
            "{sync:?}"
        );
    }
}

/// The trajectory of `input`, checked by the oracle, or why not.
fn calc<const N: usize>(input: &Input<N>, cycle: f64) -> Result<otg::Trajectory<N>, String> {
    let traj = Otg::<N>::new(cycle)
        .calculate(input)
        .map_err(|e| format!("error {e:?} for {input:?}"))?;
    check_trajectory(input, &traj).map_err(|e| format!("{e} for {input:?}"))?;
    Ok(traj)
}

/// `t` rounded up to whole cycles of `dt` (within rounding of a whole number stays).
fn whole_cycles(t: f64, dt: f64) -> f64 {
    let n = (t / dt * (1.0 - 1e-12)).ceil();
    n * dt
}

/// A DOF of the fixed set's kind, solved alone, and the state on its own trajectory a
/// remaining time `r` (a share of its duration, log-uniform down to 1e-5) before its end:
/// the DOF from that state to the same target, and the remaining time.
fn late_state() -> impl Strategy<Value = (Dof, f64)> {
    (strategies::dof(1e-2, 1e2, 10.0), log_uniform(1e-5, 0.2)).prop_filter_map(
        "no trajectory",
        |(d, share)| {
            let traj = Otg::<1>::new(0.001).calculate(&input_of(&[d])).ok()?;
            let total = traj.duration();
            let r = share * total;
            if r.is_nan() || r <= 0.0 {
                return None;
            }
            let s = traj.at_time(total - r);
            let late = Dof {
                p0: s.position[0],
                v0: s.velocity[0],
                a0: s.acceleration[0],
                ..d
            };
            Some((late, r))
        },
    )
}

/// A DOF at rest that moves to rest in `t` [s] (at most 1e6) at its minimum: a
/// displacement of 8 with limits (1, 1, 1) takes 10 s; scaled in time by s = t/10 and in
/// length by c = s² (s ≤ 1) or s, so that the limits stay within the accepted range.
fn slow_dof(t: f64) -> Dof {
    let s = t.min(1e6) / 10.0;
    let c = if s <= 1.0 { s * s } else { s };
    Dof {
        p0: 0.0,
        v0: 0.0,
        a0: 0.0,
        pf: 8.0 * c,
        vf: 0.0,
        af: 0.0,
        lim: Limits::symmetric(c / s, c / (s * s), c / (s * s * s)),
    }
}

proptest! {
    #![proptest_config(common::proptest_config(150))]

    /// A DOF late on its own trajectory, synchronized with a DOF whose minimum is up to
    /// 1e4 times its remaining time (in time synchronization, or in whole cycles): no
    /// error, a valid trajectory on which both end on target, and (for a target at rest,
    /// which every longer duration reaches) the slower DOF's minimum as the duration.
    #[test]
    fn late_state_synchronized_with_a_slower_dof(
        (late, r) in late_state(),
        factor in log_uniform(2.0, 1e4),
        discrete in prop::bool::weighted(0.3),
    ) {
        let dt = 0.001;
        let slow = slow_dof(factor * r);
        let t1 = calc(&input_of(&[slow]), dt).map_err(TestCaseError::fail)?.duration();
        let own = calc(&input_of(&[late]), dt).map_err(TestCaseError::fail)?.duration();
        let mut input = input_of(&[late, slow]);
        let mut expected = t1.max(own);
        if discrete {
            input.duration_discretization = DurationDiscretization::Discrete;
            expected = whole_cycles(expected, dt);
        }
        let traj = calc(&input, dt).map_err(TestCaseError::fail)?;
        let t = traj.duration();
        if late.vf == 0.0 && late.af == 0.0 {
            prop_assert!(close(t, expected), "{t} vs {expected} for {input:?}");
        } else {
            prop_assert!(t >= expected * (1.0 - 1e-12), "{t} vs {expected} for {input:?}");
        }
    }

    /// A DOF late on its own trajectory stretched by a minimum duration up to 1e4 times its
    /// remaining time: no error, a valid trajectory, and for a target at rest the minimum
    /// duration.
    #[test]
    fn late_state_stretched_by_the_minimum_duration(
        (late, r) in late_state(),
        factor in log_uniform(2.0, 1e4),
        discrete in prop::bool::weighted(0.3),
    ) {
        let dt = 0.001;
        let own = calc(&input_of(&[late]), dt).map_err(TestCaseError::fail)?.duration();
        let mut input = input_of(&[late]);
        input.minimum_duration = Some(factor * r);
        let mut expected = (factor * r).max(own);
        if discrete {
            input.duration_discretization = DurationDiscretization::Discrete;
            expected = whole_cycles(expected, dt);
        }
        let t = calc(&input, dt).map_err(TestCaseError::fail)?.duration();
        if late.vf == 0.0 && late.af == 0.0 {
            prop_assert!(close(t, expected), "{t} vs {expected} for {input:?}");
        } else {
            prop_assert!(t >= expected * (1.0 - 1e-12), "{t} vs {expected} for {input:?}");
        }
    }

    /// Cruising on the velocity limit, exactly or within a few ulps or a small share below
    /// it, to a target cruising at the same velocity a cruise T0 = d/v away, at least the
    /// time τ0 the ramp to rest takes, stretched by a minimum duration T = T0·(1 + x), in time or phase synchronization, Discrete or not. The cruise family (a ramp
    /// to vc, a cruise, a ramp back) covers T exactly where the ramps alone, at the vc
    /// whose ramps fill T, cover at most d (its displacement grows with vc, and at vc = v
    /// it is v·T ≥ d): there the minimum duration is the duration. Elsewhere (a genuine
    /// inoperative interval: with T0 = τ0, the reproducer's ratio, the ramps' displacement
    /// first grows as vc leaves rest) it is at least that. At T0 = τ0 the dip to rest and
    /// back is a valid extremal profile.
    #[test]
    fn cruise_on_the_velocity_limit_stretched(
        lim in strategies::limits(1e-2, 1e2),
        jerk_ratio in log_uniform(1e-2, 1e9),
        below in prop_oneof![Just(0.0), Just(1e-15), Just(1e-12), log_uniform(1e-9, 0.3)],
        cruise in prop_oneof![Just(1.0), log_uniform(1.0, 1e3)],
        x in log_uniform(1e-6, 1.0),
        down in prop::bool::ANY,
        phase in prop::bool::weighted(0.3),
        discrete in prop::bool::weighted(0.3),
    ) {
        let dt = 0.001;
        let mut lim = lim;
        lim.amin = -lim.amax;
        lim.jmax = lim.amax * jerk_ratio;
        let (a, j) = (lim.amax, lim.jmax);
        let v0 = if down { lim.vmin } else { lim.vmax } * (1.0 - below);
        let v = v0.abs();
        // The ramp from v to a cruise at vc (both at zero acceleration): its duration, and
        // the velocity change a duration τ makes.
        let ramp = |dv: f64| if dv >= a * a / j { dv / a + a / j } else { 2.0 * (dv / j).sqrt() };
        let change = |tau: f64| if tau >= 2.0 * a / j { a * (tau - a / j) } else { j * tau * tau / 4.0 };
        let tau0 = ramp(v);
        let t0 = cruise * tau0;
        let d = v0 * t0;
        let mut input = input1(0.0, v0, 0.0, d, v0, 0.0, lim);
        let t_min = t0 * (1.0 + x);
        input.minimum_duration = Some(t_min);
        if phase {
            input.synchronization = Synchronization::Phase;
        }
        let mut expected = t_min;
        if discrete {
            input.duration_discretization = DurationDiscretization::Discrete;
            expected = whole_cycles(expected, dt);
        }
        // The cruise velocity whose ramps fill the duration, and their displacement.
        let vc = v - change(0.5 * expected);
        let covered = 0.5 * expected * (v + vc);
        let t = calc(&input, dt).map_err(TestCaseError::fail)?.duration();
        // (Past rest the ramps run backwards, down to the other velocity limit.)
        let reverse = if down { lim.vmax } else { -lim.vmin };
        if vc >= -reverse && covered <= d.abs() * (1.0 - 1e-6) {
            prop_assert!(close(t, expected), "{t} vs {expected} for {input:?}");
        } else {
            prop_assert!(t >= expected * (1.0 - 1e-12), "{t} vs {expected} for {input:?}");
        }
    }
}

/// A state 1 ulp beyond its acceleration limit, stretched: step 2's first segment came out
/// -9.7e-19 s long, and integrated, it moved the hold after it an ulp off the start, so
/// that `at_time(0)` was not the current state. Durations a rounding below zero are none.
#[test]
fn negative_rounding_duration_is_none() {
    let mut input = Input::<1>::new([0.01], [0.010983499672338278], [1.2591999490004584]);
    input.current_position = [0.7001285553257462];
    input.current_velocity = [0.0007619647128453127];
    input.current_acceleration = [-0.01098349967233828];
    input.target_position = [0.700155020255834];
    input.minimum_duration = Some(0.14746976532234177);
    let traj = Otg::<1>::new(0.001).calculate(&input).unwrap();
    assert!(
        traj.profiles()[0]
            .segments()
            .iter()
            .all(|s| s.duration >= 0.0)
    );
    let s = traj.at_time(0.0);
    assert_eq!(s.acceleration, input.current_acceleration);
    assert_eq!(s.velocity, input.current_velocity);
    assert_eq!(s.position, input.current_position);
    check_trajectory(&input, &traj).unwrap();
}
