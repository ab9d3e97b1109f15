//! The safety layer of `Otg::step` (`otg::Fallback`): where the synchronized calculation
//! fails, every DOF moves on its own minimum-time profile, or stops to rest inside its
//! limits where that fails too. The failures are forced with the test hook
//! `Otg::step_with_failure`.
//!
//! `OTG_PROPTEST_CASES` sets the number of cases of each property test.

#![allow(clippy::needless_range_loop)] // DOF indices address several arrays at once

mod common;

use common::strategies::{dof, log_uniform};
use common::{Dof, Limits, braking_velocity, check_trajectory, input_of};
use otg::{Error, Input, Otg, ProfileKind, Status, Synchronization, Trajectory};
use proptest::prelude::*;

/// A DOF of the common strategy, with its state scaled by up to 3× (so beyond the limits
/// in about half the cases, and still a valid input: only the current state changes).
fn any_dof() -> impl Strategy<Value = Dof> {
    (
        dof(0.1, 10.0, 5.0),
        prop_oneof![1 => Just(1.0), 1 => log_uniform(1.0, 3.0)],
        prop_oneof![1 => Just(1.0), 1 => log_uniform(1.0, 3.0)],
    )
        .prop_map(|(mut d, fv, fa)| {
            d.v0 *= fv;
            d.a0 *= fa;
            d
        })
}

/// Whether (v, a) lies inside the limits `l`, within `tol` of their ranges (eqs. 10–11).
fn inside(v: f64, a: f64, l: &Limits, tol: f64) -> bool {
    let (vt, at) = (tol * (l.vmax - l.vmin), tol * (l.amax - l.amin));
    let b = braking_velocity(v, a, l.jmax);
    v <= l.vmax + vt
        && v >= l.vmin - vt
        && a <= l.amax + at
        && a >= l.amin - at
        && b <= l.vmax + vt
        && b >= l.vmin - vt
}

/// Checks DOF `i`'s stop profile of `traj` against `input`: a `Stop`, from the current
/// state, continuous, jerk within ±J, inside the limits after the brake (if any) by
/// sampling and at every velocity extremum, ending exactly at rest where its segments end.
fn check_stop<const N: usize>(
    input: &Input<N>,
    traj: &Trajectory<N>,
    i: usize,
) -> Result<(), String> {
    let prof = &traj.profiles()[i];
    let l = Limits::of(input, i);
    if prof.kind() != ProfileKind::Stop {
        return Err(format!("dof {i}: kind {:?}", prof.kind()));
    }
    let (p0, v0, a0) = (
        input.current_position[i],
        input.current_velocity[i],
        input.current_acceleration[i],
    );
    let s0 = prof.at_time(0.0);
    if (s0.position, s0.velocity, s0.acceleration) != (p0, v0, a0) {
        return Err(format!("dof {i}: starts at {s0:?}"));
    }
    let vs = (l.vmax - l.vmin).max(v0.abs());
    let as_ = (l.amax - l.amin).max(a0.abs());
    let (mut p, mut v, mut a) = (p0, v0, a0);
    let mut t_total = 0.0;
    let n_brake: usize = prof
        .intermediate()
        .iter()
        .map(|&x| common::piece_len(x))
        .sum();
    for (k, s) in prof.segments().iter().enumerate() {
        if !(s.duration >= 0.0 && s.duration.is_finite()) {
            return Err(format!("dof {i}: segment duration {}", s.duration));
        }
        if s.jerk.abs() > l.jmax * (1.0 + 1e-12) {
            return Err(format!("dof {i}: jerk {}", s.jerk));
        }
        let pscale = 1.0 + p.abs() + s.position.abs();
        if (s.position - p).abs() > 1e-12 * pscale
            || (s.velocity - v).abs() > 1e-12 * vs
            || (s.acceleration - a).abs() > 1e-12 * as_
        {
            return Err(format!("dof {i}: discontinuity before segment {k}"));
        }
        let t = s.duration;
        p = s.position + t * (s.velocity + t * (0.5 * s.acceleration + t * s.jerk / 6.0));
        v = s.velocity + t * (s.acceleration + 0.5 * t * s.jerk);
        a = s.acceleration + t * s.jerk;
        if k >= n_brake {
            // Inside at both ends of the segment and at its velocity extremum.
            let a_end = a;
            let mut checks = vec![(s.velocity, s.acceleration), (v, a_end)];
            if s.jerk != 0.0 && (s.acceleration < 0.0) != (a_end < 0.0) {
                checks.push((
                    s.velocity - s.acceleration * s.acceleration / (2.0 * s.jerk),
                    0.0,
                ));
            }
            for (cv, ca) in checks {
                if !inside(cv, ca, &l, 1e-9) {
                    return Err(format!("dof {i}: ({cv}, {ca}) beyond the limits {l:?}"));
                }
            }
        }
        t_total += t;
    }
    if (t_total - prof.duration()).abs() > 1e-12 * t_total {
        return Err(format!(
            "dof {i}: durations {t_total} vs {}",
            prof.duration()
        ));
    }
    if v.abs() > 1e-9 * vs || a.abs() > 1e-9 * as_ {
        return Err(format!("dof {i}: ends at v {v}, a {a}, not at rest"));
    }
    let e = prof.end_state();
    if e.velocity != 0.0 || e.acceleration != 0.0 {
        return Err(format!("dof {i}: end state {e:?} not exactly at rest"));
    }
    let pscale = 1.0 + p.abs() + vs * t_total;
    if (e.position - p).abs() > 1e-9 * pscale {
        return Err(format!("dof {i}: end position {} vs {p}", e.position));
    }
    // After the end it rests.
    let after = prof.at_time(prof.duration() + 1.0);
    if after.velocity != 0.0 || after.acceleration != 0.0 || after.position != e.position {
        return Err(format!("dof {i}: moves after the stop: {after:?}"));
    }
    Ok(())
}

/// The hook on a fresh generator: its output, and the fallback trajectory.
fn forced<const N: usize>(input: &Input<N>, stop: [bool; N]) -> (otg::Output<N>, Trajectory<N>) {
    let mut otg = Otg::<N>::new(0.001);
    let out = otg.step_with_failure(input, stop).expect("a valid input");
    let traj = *otg.trajectory().expect("a trajectory after a step");
    (out, traj)
}

proptest! {
    #![proptest_config(common::proptest_config(300))]

    /// With the synchronized calculation failing, every DOF takes its own minimum-time
    /// profile: what a calculation without synchronization gives it (the same duration),
    /// a valid trajectory to the target by the oracle; the output says so, with the
    /// minimum durations and no stopped DOF.
    #[test]
    fn each_dof_on_its_own_minimum(a in any_dof(), b in any_dof(), c in any_dof(),
                                   sync in 0..3u8) {
        let mut input = input_of(&[a, b, c]);
        input.synchronization = match sync {
            0 => Synchronization::Time,
            1 => Synchronization::Phase,
            _ => Synchronization::None,
        };
        let (out, traj) = forced(&input, [false; 3]);
        let f = out.fallback.expect("a fallback");
        prop_assert_eq!(f.error, Error::NoProfile { dof: 0 });
        prop_assert_eq!(f.stopped, [false; 3]);
        prop_assert!(out.new_calculation && out.limiting_dof.is_none() && !out.phase_synchronized);
        check_trajectory(&input, &traj).map_err(TestCaseError::fail)?;
        let mut alone = input;
        alone.synchronization = Synchronization::None;
        let reference = Otg::<3>::new(0.001).calculate(&alone).expect("solvable");
        for i in 0..3 {
            let (d, r) = (traj.profiles()[i].duration(), reference.profiles()[i].duration());
            prop_assert!((d - r).abs() <= 1e-12 * r, "dof {}: {} vs {}", i, d, r);
            // (The minimum's segment sum, equal to the built profile's within rounding.)
            let m = out.min_durations[i].unwrap_or(f64::NAN);
            prop_assert!((m - d).abs() <= 1e-12 * d, "dof {}: minimum {} vs {}", i, m, d);
        }
        prop_assert_eq!(out.duration, traj.duration());
        let s = traj.at_time(0.001);
        prop_assert_eq!(out.new_position, s.position);
        prop_assert_eq!(out.new_velocity, s.velocity);
        prop_assert_eq!(out.new_acceleration, s.acceleration);
    }

    /// Where a DOF's own calculation fails too, it stops: from any state, inside the
    /// limits or beyond them (after the brake), a jerk-limited motion to rest that keeps
    /// the limits; the others still reach their targets.
    #[test]
    fn stopped_dofs_come_to_rest_inside(a in any_dof(), b in any_dof(), c in any_dof(),
                                        mask in 1..8u8) {
        let input = input_of(&[a, b, c]);
        let stop = [mask & 1 != 0, mask & 2 != 0, mask & 4 != 0];
        let (out, traj) = forced(&input, stop);
        let f = out.fallback.expect("a fallback");
        prop_assert_eq!(f.stopped, stop);
        for i in 0..3 {
            if stop[i] {
                check_stop(&input, &traj, i).map_err(TestCaseError::fail)?;
                prop_assert_eq!(out.min_durations[i], None);
            } else {
                let mut one = input;
                one.enabled = [false; 3];
                one.enabled[i] = true;
                check_trajectory(&one, &traj).map_err(TestCaseError::fail)?;
            }
        }
        let longest = traj.profiles().iter().map(|p| p.duration()).fold(0.0, f64::max);
        prop_assert_eq!(out.duration, longest);
    }
}

/// One run of the closed loop on the safety layer: `input` fed back its own output every
/// cycle, each step forced to fail (stopping the DOFs of `stop`), at a cycle of 1/`k` of
/// the first fallback's duration. Every cycle: a fallback, a new calculation, jerk within
/// ±J, a state continuous with the last (one cycle of motion at that jerk), inside the
/// limits once it was; within the first duration and a margin, finished: every stopped
/// DOF at rest exactly, every other one on its target; and so it stays.
fn closed_loop<const N: usize>(input: &Input<N>, stop: [bool; N], k: f64) -> Result<(), String> {
    let (first, _) = forced(input, stop);
    let d0 = first.duration;
    if !(d0 > 0.0 && d0 < 1e3) {
        return Ok(());
    }
    let dt = (d0 / k).max(1e-6);
    let mut otg = Otg::<N>::new(dt);
    let lims: Vec<Limits> = (0..N).map(|i| Limits::of(input, i)).collect();
    let mut cur = *input;
    let mut was_inside: Vec<bool> = (0..N)
        .map(|i| {
            inside(
                cur.current_velocity[i],
                cur.current_acceleration[i],
                &lims[i],
                1e-11,
            )
        })
        .collect();
    let budget = (k * 1.5) as usize + 20;
    let mut finished_at = None;
    for cycle in 0..budget {
        let out = otg
            .step_with_failure(&cur, stop)
            .map_err(|e| format!("cycle {cycle}: {e}"))?;
        let f = out.fallback.ok_or(format!("cycle {cycle}: no fallback"))?;
        if f.stopped != stop || !out.new_calculation {
            return Err(format!("cycle {cycle}: {f:?}, new {}", out.new_calculation));
        }
        for i in 0..N {
            let l = &lims[i];
            let (p, v, a) = (
                cur.current_position[i],
                cur.current_velocity[i],
                cur.current_acceleration[i],
            );
            let (np, nv, na, nj) = (
                out.new_position[i],
                out.new_velocity[i],
                out.new_acceleration[i],
                out.new_jerk[i],
            );
            if !(np.is_finite() && nv.is_finite() && na.is_finite())
                || nj.abs() > l.jmax * (1.0 + 1e-12)
            {
                return Err(format!("cycle {cycle} dof {i}: ({np}, {nv}, {na}, {nj})"));
            }
            let (vs, as_) = (l.vmax - l.vmin + v.abs(), l.amax - l.amin + a.abs());
            let da = l.jmax * dt * (1.0 + 1e-9) + 1e-12 * as_;
            let dv = (a.abs() + l.jmax * dt) * dt * (1.0 + 1e-9) + 1e-12 * vs;
            let dp = (v.abs() + (a.abs() + l.jmax * dt) * dt) * dt * (1.0 + 1e-9)
                + 1e-12 * (1.0 + p.abs());
            if (na - a).abs() > da || (nv - v).abs() > dv || (np - p).abs() > dp {
                return Err(format!(
                    "cycle {cycle} dof {i}: jumps ({p}, {v}, {a}) -> ({np}, {nv}, {na})"
                ));
            }
            let now = inside(nv, na, l, 1e-9);
            if was_inside[i] && !now {
                return Err(format!(
                    "cycle {cycle} dof {i}: left the limits: ({nv}, {na}) {l:?}"
                ));
            }
            was_inside[i] |= now;
        }
        cur.current_position = out.new_position;
        cur.current_velocity = out.new_velocity;
        cur.current_acceleration = out.new_acceleration;
        if out.status == Status::Finished {
            finished_at.get_or_insert(cycle);
            for i in 0..N {
                let (p, v, a) = (
                    cur.current_position[i],
                    cur.current_velocity[i],
                    cur.current_acceleration[i],
                );
                let at_rest = v == 0.0 && a == 0.0;
                let on_target = {
                    let (pf, vf, af) = (
                        input.target_position[i],
                        input.target_velocity[i],
                        input.target_acceleration[i],
                    );
                    // Past its end by less than a cycle, at the target's motion.
                    let reach = (vf.abs() + af.abs() * dt) * dt;
                    (p - pf).abs() <= reach + 1e-9 * (1.0 + pf.abs())
                        && (v - vf).abs() <= af.abs() * dt + 1e-9 * (lims[i].vmax - lims[i].vmin)
                        && a == af
                };
                if (stop[i] && !at_rest) || (!stop[i] && !on_target) {
                    return Err(format!(
                        "cycle {cycle} dof {i}: finished at ({p}, {v}, {a})"
                    ));
                }
            }
        }
        // Once finished, the next cycles are checked as every other; then done.
        if finished_at.is_some_and(|c| cycle >= c + 3) {
            return Ok(());
        }
    }
    Err(format!(
        "not finished in {budget} cycles (first duration {d0}, cycle {dt})"
    ))
}

proptest! {
    #![proptest_config(common::proptest_config(60))]

    /// The fallback motion in closed loop, from any state (inside or beyond the limits),
    /// any mix of DOFs stopped and on their own minimum, targets of Types III (the targets
    /// are held at rest, so that "on the target" means staying there).
    #[test]
    fn closed_loop_on_the_safety_layer(a in any_dof(), b in any_dof(), c in any_dof(),
                                       mask in 0..8u8, k in 20.0..120.0f64) {
        let mut input = input_of(&[a, b, c]);
        input.target_velocity = [0.0; 3];
        input.target_acceleration = [0.0; 3];
        let stop = [mask & 1 != 0, mask & 2 != 0, mask & 4 != 0];
        closed_loop(&input, stop, k).map_err(TestCaseError::fail)?;
    }
}

/// A fixed 2-DOF input for the semantics tests (the second DOF beyond its velocity limit).
fn example() -> Input<2> {
    let mut input = Input::<2>::new([1.0, 2.0], [2.0, 3.0], [10.0, 20.0]);
    input.current_position = [0.1, -0.4];
    input.current_velocity = [0.3, 2.5];
    input.current_acceleration = [-0.5, 1.0];
    input.target_position = [1.0, 0.6];
    input.target_velocity = [0.2, 0.0];
    input
}

/// `calculate` and `min_durations` do not fall back: only `step` has a safety layer.
/// After a fallback, `trajectory()` holds the fallback trajectory and the next step
/// calculates anew: unforced, it is back on the synchronized trajectory a fresh
/// generator gives from that state.
#[test]
fn semantics_of_a_fallback() {
    let input = example();
    let mut otg = Otg::<2>::new(0.001);
    let out = otg.step_with_failure(&input, [true, false]).unwrap();
    let f = out.fallback.unwrap();
    assert_eq!(f.stopped, [true, false]);
    let traj = otg.trajectory().unwrap();
    assert_eq!(traj.profiles()[0].kind(), ProfileKind::Stop);
    assert!(
        !traj.profiles()[1].intermediate().is_empty(),
        "the brake first"
    );
    assert_eq!(out.min_durations[0], None);
    let mut cur = input;
    cur.current_position = out.new_position;
    cur.current_velocity = out.new_velocity;
    cur.current_acceleration = out.new_acceleration;
    let next = otg.step(&cur).unwrap();
    assert!(next.new_calculation && next.fallback.is_none());
    assert_eq!(next, Otg::<2>::new(0.001).step(&cur).unwrap());
    // A step along a cached trajectory does not calculate, so the hook changes nothing.
    let mut on = input;
    on.current_position = next.new_position;
    on.current_velocity = next.new_velocity;
    on.current_acceleration = next.new_acceleration;
    let mut probe = otg;
    let hooked = probe.step_with_failure(&on, [true; 2]).unwrap();
    assert!(!hooked.new_calculation && hooked.fallback.is_none());
    assert_eq!(hooked, otg.step(&on).unwrap());
    // `reset` forgets a fallback like any trajectory.
    let mut again = Otg::<2>::new(0.001);
    again.step_with_failure(&input, [false; 2]).unwrap();
    again.reset();
    assert!(again.trajectory().is_none());
}

/// A rejected input is rejected under the hook too (validation comes first), and leaves
/// the cache as it was.
#[test]
fn rejected_inputs_are_not_fallen_back_on() {
    let mut otg = Otg::<2>::new(0.001);
    otg.step(&example()).unwrap();
    let cached = *otg.trajectory().unwrap();
    let mut bad = example();
    bad.max_jerk[1] = 0.0;
    assert_eq!(
        otg.step_with_failure(&bad, [true; 2]),
        Err(Error::NonPositiveLimit {
            dof: 1,
            field: "max_jerk"
        })
    );
    assert_eq!(otg.trajectory(), Some(&cached));
    assert_eq!(
        Otg::<2>::new(f64::NAN).step_with_failure(&example(), [true; 2]),
        Err(Error::InvalidCycleTime)
    );
}

/// A disabled DOF keeps its motion on the safety layer (constant acceleration), and a
/// DOF at rest that stops stays exactly where it is.
#[test]
fn disabled_and_resting_dofs() {
    let mut input = example();
    input.enabled = [true, false];
    let (out, traj) = forced(&input, [true, true]);
    assert_eq!(out.fallback.unwrap().stopped, [true, false]);
    assert_eq!(traj.profiles()[1].kind(), ProfileKind::Idle);
    let t: f64 = 0.001;
    let expected = -0.4 + t * (2.5 + 0.5 * t * 1.0);
    assert!((out.new_position[1] - expected).abs() < 1e-15);
    assert_eq!(out.new_acceleration[1], 1.0);
    assert_eq!(out.min_durations[1], Some(0.0));
    let mut rest = Input::<1>::new([1.0], [1.0], [1.0]);
    rest.current_position = [0.25];
    rest.target_position = [1.0];
    let (out, traj) = forced(&rest, [true]);
    assert_eq!(traj.duration(), 0.0);
    assert_eq!(out.status, Status::Finished);
    assert_eq!(
        (out.new_position, out.new_velocity, out.new_acceleration),
        ([0.25], [0.0], [0.0])
    );
}

/// The stop's three cases in closed form (J = 10, amax = 2, vmax = 1): from v = 0.5 at
/// rest acceleration, the trough √(J·v) = √5 lies beyond the limit, so it holds −2 for
/// (0.5 − 2·4/20)/2 = 0.05 s; from v = 0.1, a = 0.5 the trough is √(0.125 + 1) and no
/// hold; mirrored from v = −0.1, a = −0.5.
#[test]
fn stop_in_closed_form() {
    let lim = Limits::symmetric(1.0, 2.0, 10.0);
    let run = |v: f64, a: f64| {
        let input = common::input1(0.0, v, a, 3.0, 0.0, 0.0, lim);
        let (_, traj) = forced(&input, [true]);
        check_stop(&input, &traj, 0).unwrap();
        traj.profiles()[0]
            .segments()
            .iter()
            .map(|s| (s.duration, s.jerk))
            .collect::<Vec<_>>()
    };
    let close = |x: f64, y: f64| (x - y).abs() < 1e-15;
    let s = run(0.5, 0.0);
    assert!(close(s[0].0, 0.2) && s[0].1 == -10.0, "{s:?}");
    assert!(close(s[1].0, 0.05) && s[1].1 == 0.0, "{s:?}");
    assert!(close(s[2].0, 0.2) && s[2].1 == 10.0, "{s:?}");
    let trough = 1.125f64.sqrt();
    for (v, a, sign) in [(0.1, 0.5, 1.0), (-0.1, -0.5, -1.0)] {
        let s = run(v, a);
        assert!(
            close(s[0].0, (0.5 + trough) / 10.0) && s[0].1 == -10.0 * sign,
            "{s:?}"
        );
        assert!(s[1].0 == 0.0, "{s:?}");
        assert!(
            close(s[2].0, trough / 10.0) && s[2].1 == 10.0 * sign,
            "{s:?}"
        );
    }
}

/// Inputs on which the solver has failed (issue 19): wherever `calculate` still fails,
/// `step` falls back with that error and a valid next state; wherever it succeeds, `step`
/// does not fall back.
#[test]
fn real_failures_fall_back() {
    let mut cases: Vec<Input<1>> = Vec::new();
    for (v0, a0) in [(1.0, 0.001), (-1.0, -0.001)] {
        let mut i = common::input1(
            0.0,
            v0,
            a0,
            1.0,
            0.0,
            0.0,
            Limits::symmetric(1.0, 0.001, 1.0),
        );
        i.target_position = [1.0];
        cases.push(i);
    }
    for pf in [1e-300, 5e-324, 2.2e-308, 1e-200, 1e-105] {
        cases.push(common::input1(
            0.0,
            0.0,
            0.0,
            pf,
            0.0,
            0.0,
            Limits::symmetric(1.0, 2.0, 10.0),
        ));
    }
    let mut stretched = common::input1(
        -0.02970450194737101,
        -0.11109189856337753,
        34.290546657891745,
        -0.02994443998917884,
        0.0,
        0.0,
        Limits::symmetric(2.6323402463342083, 71.73902166169414, 5292.202245631065),
    );
    stretched.minimum_duration = Some(64.7944750905921);
    cases.push(stretched);
    for input in &cases {
        let calculated = Otg::<1>::new(0.001).calculate(input);
        let mut otg = Otg::<1>::new(0.001);
        let out = otg.step(input).unwrap();
        match calculated {
            Ok(_) => assert!(out.fallback.is_none(), "{input:?}"),
            Err(e) => {
                assert_eq!(out.fallback.map(|f| f.error), Some(e), "{input:?}");
                let traj = otg.trajectory().unwrap();
                if out.fallback.unwrap().stopped[0] {
                    check_stop(input, traj, 0).unwrap();
                } else {
                    check_trajectory(input, traj).unwrap();
                }
            }
        }
    }
}
