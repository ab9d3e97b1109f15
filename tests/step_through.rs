//! Closed-loop use of `Otg::step`: the output fed back as the next current state reaches the
//! target and reports `Finished` in exactly the cycle in which the trajectory time reaches
//! the duration; a new calculation happens only when the input changes; errors leave the
//! cached trajectory intact. Also the principle of optimality: replanning from any state
//! of a time-optimal trajectory leaves exactly the rest of its duration.
//!
//! `OTG_PROPTEST_CASES=<n>` runs `n` cases per property instead of the default (which keeps
//! the file well under a minute in debug and release builds); `PROPTEST_RNG_SEED=<u64>`
//! fixes the random seed.

mod common;

use common::strategies::{self, dof};
use common::{Dof, Limits, input_of};
use otg::{Error, Input, Otg, Status};
use proptest::prelude::*;

/// Most cycles a closed-loop case may take (longer trajectories are skipped).
const MAX_CYCLES: f64 = 20_000.0;

/// A control cycle: 1 ms, or log-uniform in [1e-4, 1e-2] s.
fn cycle_time() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.001), strategies::log_uniform(1e-4, 1e-2)]
}

fn fail(e: impl std::fmt::Display) -> TestCaseError {
    TestCaseError::fail(e.to_string())
}

/// The input with the current state replaced by the output's new state.
fn feed_back<const N: usize>(input: &Input<N>, out: &otg::Output<N>) -> Input<N> {
    let mut next = *input;
    next.current_position = out.new_position;
    next.current_velocity = out.new_velocity;
    next.current_acceleration = out.new_acceleration;
    next
}

/// Runs `input` in closed loop until `Finished` and checks every cycle; returns the number
/// of cycles and the last output. `fresh`: whether the first call must calculate.
fn run_to_target<const N: usize>(
    otg: &mut Otg<N>,
    input: &Input<N>,
    fresh: bool,
) -> Result<(u64, otg::Output<N>), TestCaseError> {
    let cycle = otg.cycle_time();
    let traj = otg.calculate(input).map_err(fail)?;
    let d = traj.duration();
    let n_expected = (d / cycle).ceil().max(1.0);
    let lims: Vec<Limits> = (0..N).map(|i| Limits::of(input, i)).collect();
    let mut cur = *input;
    let mut prev: Option<otg::Output<N>> = None;
    for k in 1..=(n_expected as u64 + 2) {
        let out = otg
            .step(&cur)
            .map_err(|e| fail(format!("cycle {k}: {e} for {cur:?}")))?;
        prop_assert_eq!(
            out.new_calculation,
            k == 1 && fresh,
            "cycle {}: new_calculation",
            k
        );
        prop_assert!(
            out.duration.to_bits() == d.to_bits(),
            "cycle {k}: duration {} vs {d}",
            out.duration
        );
        let t = k as f64 * cycle;
        prop_assert!(
            (out.time - t).abs() <= 1e-12 * t,
            "cycle {k}: time {} vs {t}",
            out.time
        );
        prop_assert_eq!(
            out.status == Status::Finished,
            out.time >= out.duration,
            "cycle {}",
            k
        );
        // The state is the calculated trajectory's at the reported time.
        let s = traj.at_time(out.time);
        prop_assert!(
            s.position == out.new_position
                && s.velocity == out.new_velocity
                && s.acceleration == out.new_acceleration,
            "cycle {k}: output differs from the trajectory at t = {}",
            out.time
        );
        // Continuity: changes per cycle bounded by the limits (jerk-limited motion). After
        // its own profile's end a DOF moves on at the target acceleration (zero jerk), and
        // its velocity may then leave the limits.
        if let Some(p) = &prev {
            for (i, l) in lims.iter().enumerate() {
                let after_end = (out.time - traj.dof_duration(i).unwrap_or(0.0)).max(0.0);
                // A start state whose braking velocity lies beyond a limit (near the end of
                // a motion to a target on the velocity limit with the acceleration pointing
                // outwards) must overshoot the limit, up to that braking velocity.
                let (v0, a0) = (input.current_velocity[i], input.current_acceleration[i]);
                let b0 = common::braking_velocity(v0, a0, l.jmax).abs();
                let vbound = l.vmax.max(-l.vmin).max(v0.abs()).max(b0)
                    + input.target_acceleration[i].abs() * after_end;
                let abound = l.amax.max(-l.amin);
                let dp = (out.new_position[i] - p.new_position[i]).abs();
                let dv = (out.new_velocity[i] - p.new_velocity[i]).abs();
                let da = (out.new_acceleration[i] - p.new_acceleration[i]).abs();
                let pscale = out.new_position[i].abs().max(1.0);
                let slack = 1.0 + 1e-9;
                prop_assert!(
                    dp <= vbound * cycle * slack + 1e-12 * pscale,
                    "cycle {k}, dof {i}: position jump {dp}"
                );
                prop_assert!(
                    dv <= abound * cycle * slack + 1e-12 * vbound,
                    "cycle {k}, dof {i}: velocity jump {dv}"
                );
                prop_assert!(
                    da <= l.jmax * cycle * slack + 1e-12 * abound,
                    "cycle {k}, dof {i}: acceleration jump {da}"
                );
            }
        }
        if out.status == Status::Finished {
            // Finished exactly in cycle ceil(d / cycle) (where d / cycle is not within
            // rounding of an integer, which the accumulated time may round either way).
            let q = d / cycle;
            let near_integer = (q - q.round()).abs() <= 1e-9 * q.max(1.0);
            prop_assert!(
                k as f64 == n_expected || (near_integer && (k as f64 - n_expected).abs() <= 1.0),
                "finished in cycle {k}, expected {n_expected} (duration {d}, cycle {cycle})"
            );
            // At the target, advanced past the end at constant acceleration.
            let tau = out.time - d;
            prop_assert!(
                tau >= 0.0 && tau <= cycle * (1.0 + 1e-9),
                "overran the end by {tau}"
            );
            for i in 0..N {
                let (pf, vf, af) = (
                    input.target_position[i],
                    input.target_velocity[i],
                    input.target_acceleration[i],
                );
                // Time since this DOF's own profile ended.
                let tau = out.time - traj.dof_duration(i).unwrap_or(f64::NAN);
                let p = pf + tau * (vf + 0.5 * tau * af);
                let v = vf + tau * af;
                let pscale = pf.abs() + tau * (vf.abs() + tau * af.abs());
                prop_assert!(
                    (out.new_position[i] - p).abs() <= 1e-12 * pscale.max(1e-300),
                    "dof {i}: position"
                );
                prop_assert!(
                    (out.new_velocity[i] - v).abs()
                        <= 1e-12 * (vf.abs() + tau * af.abs()).max(1e-300)
                );
                prop_assert!(out.new_acceleration[i] == af, "dof {i}: acceleration");
                if vf == 0.0 && af == 0.0 {
                    prop_assert!(
                        out.new_position[i] == pf && out.new_velocity[i] == 0.0,
                        "dof {i}: not at rest"
                    );
                }
            }
            return Ok((k, out));
        }
        prev = Some(out);
        cur = feed_back(&cur, &out);
    }
    Err(fail(format!(
        "not finished after {} cycles (duration {d}, cycle {cycle})",
        n_expected + 2.0
    )))
}

/// Skips cases whose trajectory needs too many cycles.
fn short_enough<const N: usize>(input: &Input<N>, cycle: f64) -> Result<(), TestCaseError> {
    let d = Otg::<N>::new(cycle)
        .calculate(input)
        .map_err(fail)?
        .duration();
    prop_assume!(d / cycle <= MAX_CYCLES);
    Ok(())
}

proptest! {
    #![proptest_config(common::proptest_config(200))]

    /// One DOF in closed loop, from any in-limit state to any valid target.
    #[test]
    fn closed_loop_one_dof(d in dof(0.1, 10.0, 5.0), cycle in cycle_time()) {
        let input = input_of(&[d]);
        short_enough(&input, cycle)?;
        let mut otg = Otg::<1>::new(cycle);
        let (_, last) = run_to_target(&mut otg, &input, true)?;
        // Stepping on after the end stays on the cached trajectory, finished.
        let mut cur = feed_back(&input, &last);
        for _ in 0..3 {
            let out = otg.step(&cur).map_err(fail)?;
            prop_assert!(!out.new_calculation && out.status == Status::Finished);
            cur = feed_back(&cur, &out);
        }
    }
}

proptest! {
    #![proptest_config(common::proptest_config(100))]

    /// Three DOFs, time-synchronized (the default), in closed loop: finished when the
    /// synchronization time is reached, every DOF on its target.
    #[test]
    fn closed_loop_three_dofs(
        a in dof(0.1, 10.0, 5.0),
        b in dof(0.1, 10.0, 5.0),
        c in dof(0.1, 10.0, 5.0),
        cycle in cycle_time(),
    ) {
        let input = input_of(&[a, b, c]);
        short_enough(&input, cycle)?;
        run_to_target(&mut Otg::<3>::new(cycle), &input, true)?;
    }

    /// Changing the target mid-motion triggers a new calculation, and the motion still
    /// reaches the new target.
    #[test]
    fn target_change_mid_motion(
        d in dof(0.1, 10.0, 5.0),
        other in dof(0.1, 10.0, 5.0),
        frac in 0.0..1.0f64,
        cycle in cycle_time(),
    ) {
        let input = input_of(&[d]);
        short_enough(&input, cycle)?;
        let mut otg = Otg::<1>::new(cycle);
        let d0 = otg.calculate(&input).map_err(fail)?.duration();
        let switch_after = ((frac * d0 / cycle) as u64).max(1);
        let mut cur = input;
        for k in 1..=switch_after {
            let out = otg.step(&cur).map_err(fail)?;
            prop_assert_eq!(out.new_calculation, k == 1);
            cur = feed_back(&cur, &out);
        }
        // The new target must be valid for the limits in force: take the other DOF's
        // target state if it is, a target at rest otherwise.
        let mut changed = cur;
        changed.target_position = [other.pf];
        let (vf, af) = (other.vf, other.af);
        let ok = common::target_valid(vf, af, &common::Limits::of(&cur, 0));
        changed.target_velocity = [if ok { vf } else { 0.0 }];
        changed.target_acceleration = [if ok { af } else { 0.0 }];
        prop_assume!(changed != cur);
        short_enough(&changed, cycle)?;
        let mut probe = otg;
        let first = probe.step(&changed).map_err(fail)?;
        prop_assert!(first.new_calculation, "a changed target must trigger a new calculation");
        prop_assert!(first.time.to_bits() == cycle.to_bits(), "the new trajectory starts anew");
        run_to_target(&mut otg, &changed, true)?;
    }

    /// Principle of optimality, targets at rest (Type III): from the state at time t of a
    /// time-optimal trajectory, the time-optimal trajectory to the same target takes the
    /// remaining duration. Times are drawn uniformly, and also exactly at segment
    /// boundaries.
    #[test]
    fn principle_of_optimality_rest_targets(
        d in dof(1e-2, 1e2, 1e3),
        frac in prop_oneof![Just(0.0), 0.0..1.0f64],
        boundary in proptest::option::weighted(0.3, 0usize..12),
    ) {
        let d = Dof { vf: 0.0, af: 0.0, ..d };
        remaining_duration(&d, frac, boundary)?;
    }

    /// Principle of optimality, moving targets (Types IV and V: vf or af non-zero).
    ///
    /// A moving target is not an equilibrium: a state a rounding error "ahead" of the last
    /// segment that reaches it exactly cannot reach it on a short profile and must come
    /// round again. In exact arithmetic the minimum time from such a rounded state really
    /// is long; but the remainder of the original profile from it ends within ~1e-16 of the
    /// target, far inside the crate's end tolerances (1e-9). Failures here therefore show
    /// replanning making a detour (Ruckig 0.19.4 makes the same one from most such states).
    #[test]
    fn principle_of_optimality_moving_targets(
        d in dof(1e-2, 1e2, 1e3),
        frac in prop_oneof![Just(0.0), 0.0..1.0f64],
        boundary in proptest::option::weighted(0.3, 0usize..12),
    ) {
        prop_assume!(d.vf != 0.0 || d.af != 0.0);
        remaining_duration(&d, frac, boundary)?;
    }

    /// As `principle_of_optimality_rest_targets`, with the limits of the reference data,
    /// [1e-3, 1e3].

    #[test]
    fn principle_of_optimality_rest_targets_wide_limits(
        d in dof(1e-3, 1e3, 1e3),
        frac in 0.0..1.0f64,
        boundary in proptest::option::weighted(0.3, 0usize..12),
    ) {
        let d = Dof { vf: 0.0, af: 0.0, ..d };
        remaining_duration(&d, frac, boundary)?;
    }
}

/// Whether a current state is inside the limits up to the tolerance the crate grants a
/// state it produced itself (1e-11 of the limit range).
fn inside_up_to_rounding(v: f64, a: f64, l: &Limits) -> bool {
    let (vt, at) = (1e-11 * (l.vmax - l.vmin), 1e-11 * (l.amax - l.amin));
    let b = common::braking_velocity(v, a, l.jmax);
    let within = |x: f64, lo: f64, hi: f64, tol: f64| x >= lo - tol && x <= hi + tol;
    within(v, l.vmin, l.vmax, vt) && within(a, l.amin, l.amax, at) && within(b, l.vmin, l.vmax, vt)
}

/// Replans from `at_time(t)` (t = `frac` of the duration, or the start of segment
/// `boundary`) and compares the new duration with the remaining one: equal within 1e-9 of
/// the full duration, plus what rounding the state to `f64` can change
/// ([`common::rounding_sensitivity`]). Replanning starts only from states inside the
/// limits: near the end of a motion to a target on the velocity limit with the
/// acceleration pointing outwards, the braking velocity lies beyond the limit.
fn remaining_duration(d: &Dof, frac: f64, boundary: Option<usize>) -> Result<(), TestCaseError> {
    let input = input_of(&[*d]);
    let otg = Otg::<1>::new(0.001);
    let traj = otg
        .calculate(&input)
        .map_err(|e| fail(format!("{e} for {input:?}")))?;
    let full = traj.duration();
    let segs = traj.profiles()[0].segments();
    let t = match boundary {
        Some(k) if !segs.is_empty() => segs.iter().take(k % segs.len()).map(|s| s.duration).sum(),
        _ => frac * full,
    };
    let s = traj.at_time(t);
    prop_assume!(inside_up_to_rounding(
        s.velocity[0],
        s.acceleration[0],
        &d.lim
    ));
    let mut again = input;
    again.current_position = s.position;
    again.current_velocity = s.velocity;
    again.current_acceleration = s.acceleration;
    let rest = otg.calculate(&again).map_err(|e| {
        fail(format!(
            "replanning at t = {t} of {full}: {e} for {again:?}; original {input:?}"
        ))
    })?;
    common::check_trajectory(&again, &rest)
        .map_err(|e| fail(format!("replanned at t = {t}: {e} for {again:?}")))?;
    let diff = rest.duration() - (full - t);
    let tol = 1e-9 * full + common::rounding_sensitivity(&input, &traj);
    prop_assert!(
        diff.abs() <= tol,
        "replanned at t = {t} of {full}: remaining {} instead of {} ({}, diff {diff:e}, tolerance {tol:e}); \
         {} -> {}; replanned input {again:?}; original input {input:?}",
        rest.duration(),
        full - t,
        if diff < 0.0 {
            "shorter: the original is not time-optimal"
        } else {
            "longer"
        },
        traj.profiles()[0].kind(),
        rest.profiles()[0].kind()
    );
    Ok(())
}

/// A trajectory of a few seconds, for the deterministic tests below.
fn example() -> Input<2> {
    let mut input = Input::<2>::new([1.0, 2.0], [2.0, 1.5], [10.0, 5.0]);
    input.current_position = [0.0, 1.0];
    input.current_velocity = [0.5, -0.2];
    input.current_acceleration = [-0.3, 0.4];
    input.target_position = [2.5, -1.0];
    input.target_velocity = [0.2, 0.0];
    input.target_acceleration = [0.0, 0.0];
    input
}

/// Errors leave the cache intact: after an `Err` from `step`, stepping with the previous
/// consistent input continues on the cached trajectory (no new calculation) exactly as if
/// the bad call had not happened.
#[test]
fn errors_leave_the_cache_intact() {
    let input = example();
    let mut otg = Otg::<2>::new(0.001);
    let mut reference = otg;
    let mut cur = input;
    for _ in 0..50 {
        let out = otg.step(&cur).unwrap();
        assert_eq!(reference.step(&cur).unwrap(), out);
        cur = feed_back(&cur, &out);
    }
    let mut bad_inputs = Vec::new();
    let mut bad = cur;
    bad.target_position[1] = f64::NAN;
    bad_inputs.push((
        bad,
        Error::NonFinite {
            dof: 1,
            field: "target_position",
        },
    ));
    let mut bad = cur;
    bad.target_velocity[0] = 3.0;
    bad_inputs.push((
        bad,
        Error::TargetBeyondLimits {
            dof: 0,
            field: "target_velocity",
        },
    ));
    let mut bad = cur;
    bad.max_jerk[1] = 0.0;
    bad_inputs.push((
        bad,
        Error::NonPositiveLimit {
            dof: 1,
            field: "max_jerk",
        },
    ));
    let mut bad = cur;
    bad.current_velocity[0] = f64::INFINITY;
    bad_inputs.push((
        bad,
        Error::NonFinite {
            dof: 0,
            field: "current_velocity",
        },
    ));
    for (bad, expected) in bad_inputs {
        let traj_before = *otg.trajectory().unwrap();
        assert_eq!(otg.step(&bad), Err(expected));
        assert_eq!(
            otg.trajectory(),
            Some(&traj_before),
            "the cached trajectory changed"
        );
        let out = otg.step(&cur).unwrap();
        assert!(
            !out.new_calculation,
            "the cache was lost by the error {expected}"
        );
        assert_eq!(reference.step(&cur).unwrap(), out);
        cur = feed_back(&cur, &out);
    }
    // And on to the target.
    loop {
        let out = otg.step(&cur).unwrap();
        assert!(!out.new_calculation);
        cur = feed_back(&cur, &out);
        if out.status == Status::Finished {
            assert_eq!(out.new_position[1], -1.0);
            break;
        }
    }
}

/// An invalid cycle time is an error of every step, and keeps nothing.
#[test]
fn invalid_cycle_time_steps_fail() {
    for cycle in [0.0, -0.0, -1e-3, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut otg = Otg::<2>::new(cycle);
        for _ in 0..3 {
            assert_eq!(
                otg.step(&example()),
                Err(Error::InvalidCycleTime),
                "cycle {cycle}"
            );
        }
        assert!(otg.trajectory().is_none());
    }
}

/// `reset` forgets the cache; the same input is then calculated anew, with the same result.
#[test]
fn reset_recalculates() {
    let input = example();
    let mut otg = Otg::<2>::new(0.001);
    assert!(otg.trajectory().is_none());
    let first = otg.step(&input).unwrap();
    assert!(first.new_calculation);
    let traj = *otg.trajectory().unwrap();
    assert_eq!(traj, otg.calculate(&input).unwrap());
    let cur = feed_back(&input, &first);
    let second = otg.step(&cur).unwrap();
    assert!(!second.new_calculation);
    otg.reset();
    assert!(otg.trajectory().is_none());
    let again = otg.step(&input).unwrap();
    assert!(again.new_calculation);
    assert_eq!(again, first);
}

/// An input that differs from the expected one in any field, however slightly, is a new
/// calculation (the cache is only reused for exactly the closed-loop input).
#[test]
fn any_change_recalculates() {
    let input = example();
    let mut base = Otg::<2>::new(0.001);
    let out = base.step(&input).unwrap();
    let cur = feed_back(&input, &out);
    type Edit = fn(&mut Input<2>);
    let edits: [Edit; 10] = [
        |i| i.current_position[0] = i.current_position[0].next_up(),
        |i| i.current_velocity[1] = i.current_velocity[1].next_down(),
        |i| i.current_acceleration[0] = i.current_acceleration[0].next_up(),
        |i| i.target_position[1] += 1e-9,
        |i| i.target_velocity[0] *= 0.5,
        |i| i.target_acceleration[1] = 0.1,
        |i| i.max_velocity[0] *= 1.5,
        |i| i.max_jerk[1] *= 2.0,
        |i| i.min_velocity = Some([-1.0, -2.0]),
        |i| i.min_acceleration = Some([-1.0, -1.0]),
    ];
    for (k, edit) in edits.iter().enumerate() {
        let mut changed = cur;
        edit(&mut changed);
        assert_ne!(changed, cur);
        let mut otg = base;
        let out = otg
            .step(&changed)
            .unwrap_or_else(|e| panic!("edit {k}: {e}"));
        assert!(out.new_calculation, "edit {k}");
        assert_eq!(out.time, 0.001, "edit {k}");
    }
    // min_velocity = Some(-max_velocity) describes the same limits, but is a different
    // input: recalculated, to the same trajectory.
    let mut same = cur;
    same.min_velocity = Some([-1.0, -2.0]);
    let mut otg = base;
    let out = otg.step(&same).unwrap();
    assert!(out.new_calculation);
    let mut otg2 = base;
    let cached = otg2.step(&cur).unwrap();
    assert!(!cached.new_calculation);
    let traj_same = Otg::<2>::new(0.001).calculate(&same).unwrap();
    let traj_cur = Otg::<2>::new(0.001).calculate(&cur).unwrap();
    assert_eq!(traj_same, traj_cur);
}
