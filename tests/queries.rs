//! Queries on a trajectory: the position, velocity and acceleration extrema against dense
//! sampling of `at_time`, the first time at a position against a bisection on samples, on
//! random inputs inside and beyond the limits, synchronized or not; regressions with
//! closed-form answers; `Input::validate` and `Input::set_current_from`.
//!
//! `OTG_PROPTEST_CASES=<n>` runs `n` cases per property (default a few hundred).

mod common;

use common::strategies::dof;
use common::{Dof, input_of};
use otg::{Extrema, Input, Otg, Synchronization, Trajectory};
use proptest::prelude::*;

/// Samples per trajectory.
const SAMPLES: usize = 1000;

/// The sample times: `SAMPLES + 1` evenly spaced on `[0, duration]`.
fn times(d: f64) -> impl Iterator<Item = f64> {
    (0..=SAMPLES).map(move |k| {
        if k == SAMPLES {
            d
        } else {
            d * k as f64 / SAMPLES as f64
        }
    })
}

/// Which quantity of a state: 0 position, 1 velocity, 2 acceleration.
fn value<const N: usize>(traj: &Trajectory<N>, t: f64, i: usize, q: usize) -> f64 {
    let s = traj.at_time(t);
    [s.position[i], s.velocity[i], s.acceleration[i]][q]
}

/// How far DOF `i`'s last segment ends from its end state in quantity `q`: the end state
/// is snapped onto the target, within the end tolerances (which allow for the drift of a
/// long creep), and `at_time` approaches the one before the end and gives the other at it.
fn end_gap<const N: usize>(traj: &Trajectory<N>, i: usize, q: usize) -> f64 {
    let prof = &traj.profiles()[i];
    let Some(s) = prof.segments().last() else {
        return 0.0;
    };
    let t = s.duration;
    let end = [
        s.position + t * (s.velocity + t * (0.5 * s.acceleration + t * s.jerk / 6.0)),
        s.velocity + t * (s.acceleration + 0.5 * t * s.jerk),
        s.acceleration + t * s.jerk,
    ];
    let e = prof.end_state();
    (end[q] - [e.position, e.velocity, e.acceleration][q]).abs()
}

/// The rounding within which a value of DOF `i`'s quantity `q` with extrema `ext` is
/// taken: 2e-9 of its range and 1e-12 of its magnitude (the end tolerances of a profile),
/// the end gap ([`end_gap`]), and its rate times a few ulps of the times (a segment
/// shorter than an ulp of its start time is never sampled inside: one of 5e-14 s at
/// 1490 s, jerk 1000, moves the acceleration by 5e-11).
fn rounding<const N: usize>(traj: &Trajectory<N>, i: usize, q: usize, ext: &Extrema) -> f64 {
    let rate = match q {
        0 => traj
            .velocity_extrema(i)
            .map_or(0.0, |v| v.max.abs().max(v.min.abs())),
        1 => traj
            .acceleration_extrema(i)
            .map_or(0.0, |a| a.max.abs().max(a.min.abs())),
        _ => traj.profiles()[i]
            .segments()
            .iter()
            .map(|s| s.jerk.abs())
            .fold(0.0, f64::max),
    };
    2e-9 * (ext.max - ext.min)
        + 1e-12 * ext.max.abs().max(ext.min.abs())
        + end_gap(traj, i, q)
        + 4.0 * f64::EPSILON * traj.duration() * rate
        + 1e-300
}

/// The extrema of DOF `i`'s quantity `q` bound every sample, are taken where they say
/// (`at_time` at their times, or as the limit just before, gives them within rounding) and
/// lie in `[0, duration]`.
fn check_extrema<const N: usize>(traj: &Trajectory<N>, i: usize, q: usize) -> Result<(), String> {
    let ext: Extrema = match q {
        0 => traj.position_extrema(i),
        1 => traj.velocity_extrema(i),
        _ => traj.acceleration_extrema(i),
    }
    .ok_or("no extrema")?;
    let d = traj.duration();
    // The rounding of the values: the end tolerances of a profile (1e-9 of its range in
    // position and velocity: the end state is snapped onto the target) and ulps of the
    // magnitude.
    let tol = rounding(traj, i, q, &ext);
    let name = ["position", "velocity", "acceleration"][q];
    if !ext.min.is_finite() || !ext.max.is_finite() || ext.min > ext.max {
        return Err(format!("dof {i} {name}: bad extrema {ext:?}"));
    }
    for t in [ext.t_min, ext.t_max] {
        if !(0.0..=d).contains(&t) {
            return Err(format!(
                "dof {i} {name}: time {t} outside [0, {d}]: {ext:?}"
            ));
        }
    }
    // At their times, or just before (a segment's end, which `at_time` reaches only as a
    // limit: at the end itself it gives the next segment's start, or the end state snapped
    // onto the target, both within the profile's rounding of it).
    let taken = |t: f64, x: f64| {
        [t, t.next_down()]
            .iter()
            .any(|&s| (value(traj, s.max(0.0), i, q) - x).abs() <= tol)
    };
    if !taken(ext.t_min, ext.min) || !taken(ext.t_max, ext.max) {
        return Err(format!(
            "dof {i} {name}: at_time gives {}, {} at the extrema's times: {ext:?}",
            value(traj, ext.t_min, i, q),
            value(traj, ext.t_max, i, q)
        ));
    }
    for t in times(d) {
        let x = value(traj, t, i, q);
        if x < ext.min - tol || x > ext.max + tol {
            return Err(format!("dof {i} {name}: sample {x} at {t} outside {ext:?}"));
        }
    }
    Ok(())
}

/// The first time at position `x` of DOF `i` against the samples: it is no later than the
/// bisection of the first sample interval that crosses `x`,
/// and `at_time` there gives `x` within rounding. Where no sample crosses `x`, only a root
/// between samples or a touch may be reported, and it must be one.
fn check_first_time<const N: usize>(traj: &Trajectory<N>, i: usize, x: f64) -> Result<(), String> {
    let d = traj.duration();
    let ext = traj.position_extrema(i).ok_or("no extrema")?;
    let tol = rounding(traj, i, 0, &ext);
    let pos = |t: f64| traj.at_time(t).position[i];
    let got = traj.first_time_at_position(i, x);
    let side = (pos(0.0) - x).signum();
    // The first sample interval that reaches x, bisected.
    let ts: Vec<f64> = times(d).collect();
    // (A crossing beyond rounding: where the motion only touches x, or approaches it
    // tangentially, the first time within rounding is anywhere in a flat stretch, and only
    // `at_time` at the reported time is checked.)
    let mut reference = None;
    for k in 0..ts.len() {
        let y = pos(ts[k]) - x;
        if reference.is_none() && y.abs() > tol && y.signum() != side {
            let (mut lo, mut hi) = (if k == 0 { 0.0 } else { ts[k - 1] }, ts[k]);
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                let ym = pos(mid) - x;
                if ym.signum() != side {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            reference = Some(hi);
            break;
        }
    }
    match (got, reference) {
        (None, Some(r)) => Err(format!("dof {i}: x = {x} reached at {r}, but None")),
        (Some(t), r) => {
            if !(0.0..=d).contains(&t) {
                return Err(format!("dof {i}: time {t} outside [0, {d}]"));
            }
            if (pos(t) - x).abs() > tol {
                return Err(format!(
                    "dof {i}: at {t} the position is {}, not {x}",
                    pos(t)
                ));
            }
            // (The rounding of the positions moves a root by their ulps over the speed.)
            let slack = |r: f64| {
                let v = traj.at_time(r).velocity[i].abs();
                (1e-9 * d).max(64.0 * f64::EPSILON * (x.abs() + ext.max - ext.min) / v)
            };
            if let Some(r) = r
                && t > r + slack(r)
            {
                return Err(format!("dof {i}: x = {x} first at {t}, but reached at {r}"));
            }
            Ok(())
        }
        (None, None) => Ok(()),
    }
}

/// Every query of every DOF of the trajectory of `input`.
fn check_all<const N: usize>(input: &Input<N>, u: [f64; 4]) -> Result<(), TestCaseError> {
    let fail = |e: String| TestCaseError::fail(format!("{e} for {input:?}"));
    input
        .validate()
        .map_err(|e| fail(format!("validate: {e}")))?;
    let traj = Otg::<N>::new(0.001)
        .calculate(input)
        .map_err(|e| fail(format!("error {e}")))?;
    for i in 0..N {
        for q in 0..3 {
            check_extrema(&traj, i, q).map_err(fail)?;
        }
        let ext = traj.position_extrema(i).unwrap();
        let d = traj.duration();
        // A position passed at a random time, the extrema themselves, and beyond them.
        let passed = traj.at_time(u[0] * d).position[i];
        let inside = ext.min + u[1] * (ext.max - ext.min);
        for x in [passed, inside, ext.min, ext.max] {
            check_first_time(&traj, i, x).map_err(fail)?;
        }
        let t = traj.first_time_at_position(i, ext.max);
        prop_assert!(
            t.is_some_and(|t| t <= ext.t_max),
            "dof {i}: max {} at {} first reached at {t:?} for {input:?}",
            ext.max,
            ext.t_max
        );
        let margin = 1e-6 * (ext.max - ext.min) + 1e-9 * ext.max.abs().max(1.0);
        for x in [ext.max + margin, ext.min - margin] {
            prop_assert_eq!(
                traj.first_time_at_position(i, x),
                None,
                "x = {} dof {}",
                x,
                i
            );
        }
        let _ = (u[2], u[3]);
    }
    Ok(())
}

/// A DOF's current state pushed beyond its limits by the factor `k` (≥ 1).
fn beyond(mut d: Dof, k: f64) -> Dof {
    d.v0 = if d.v0 == 0.0 {
        k * d.lim.vmax
    } else {
        k * d.v0
    };
    d.a0 = if d.a0 == 0.0 {
        -k * d.lim.amin
    } else {
        k * d.a0
    };
    d
}

fn mode(k: u8) -> Synchronization {
    match k % 4 {
        0 => Synchronization::Time,
        1 => Synchronization::Phase,
        2 => Synchronization::None,
        _ => Synchronization::TimeIfNecessary,
    }
}

proptest! {
    #![proptest_config(common::proptest_config(120))]

    /// One DOF inside its limits.
    #[test]
    fn one_dof(d in dof(1e-2, 1e2, 1e2), u in prop::array::uniform4(0.0..=1.0f64)) {
        check_all(&input_of(&[d]), u)?;
    }

    /// One DOF beyond its limits (through the brake's segments).
    #[test]
    fn one_dof_beyond(
        d in dof(1e-2, 1e2, 1e2),
        k in 1.05..3.0f64,
        u in prop::array::uniform4(0.0..=1.0f64),
    ) {
        check_all(&input_of(&[beyond(d, k)]), u)?;
    }

    /// Limits over six decades and positions up to ±1e3, inside or beyond the limits.
    #[test]
    fn one_dof_wide(
        d in dof(1e-3, 1e3, 1e3),
        out in prop::bool::ANY,
        k in 1.05..3.0f64,
        u in prop::array::uniform4(0.0..=1.0f64),
    ) {
        check_all(&input_of(&[if out { beyond(d, k) } else { d }]), u)?;
    }

    /// Three DOFs, some beyond their limits, in every synchronization mode (stretched
    /// profiles, DOFs that end early and continue), with a minimum duration now and then.
    #[test]
    fn three_dofs_synchronized(
        ds in prop::array::uniform3(dof(1e-1, 1e1, 1e1)),
        out in prop::array::uniform3(prop::bool::weighted(0.3)),
        k in 1.05..2.0f64,
        m in 0u8..4,
        min_duration in prop::option::weighted(0.2, 0.0..20.0f64),
        u in prop::array::uniform4(0.0..=1.0f64),
    ) {
        let ds: [Dof; 3] = std::array::from_fn(|i| if out[i] { beyond(ds[i], k) } else { ds[i] });
        let mut input = input_of(&ds);
        input.synchronization = mode(m);
        input.minimum_duration = min_duration;
        check_all(&input, u)?;
    }
}

/// Rest to rest over 1 with unit limits: jerk +1, −1, −1, +1 for T = 2^(−1/3) each
/// (no limit reached). Velocity peaks at 2^(−2/3) at 2T, acceleration at ±2^(−1/3) at T
/// and 3T; by symmetry the midpoint 0.5 is passed at 2T, and 1 first reached at the end.
#[test]
fn rest_to_rest_closed_form() {
    let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    input.target_position = [1.0];
    let traj = Otg::<1>::new(0.001).calculate(&input).unwrap();
    let t = 2f64.powf(-1.0 / 3.0);
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12;
    assert!(close(traj.duration(), 4.0 * t));
    let p = traj.position_extrema(0).unwrap();
    assert_eq!((p.min, p.t_min), (0.0, 0.0));
    assert!(close(p.max, 1.0) && close(p.t_max, 4.0 * t), "{p:?}");
    let v = traj.velocity_extrema(0).unwrap();
    assert!(close(v.max, t * t) && close(v.t_max, 2.0 * t), "{v:?}");
    assert_eq!((v.min, v.t_min), (0.0, 0.0));
    let a = traj.acceleration_extrema(0).unwrap();
    assert!(close(a.max, t) && close(a.t_max, t), "{a:?}");
    assert!(close(a.min, -t) && close(a.t_min, 3.0 * t), "{a:?}");
    let half = traj.first_time_at_position(0, 0.5).unwrap();
    assert!(close(half, 2.0 * t), "{half}");
    assert_eq!(traj.first_time_at_position(0, 0.0), Some(0.0));
    // (1 is touched at the end with a triple root: p = 1 − (4T − t)³/6 is within an ulp
    // of 1 from (6·2⁻⁵²)^(1/3) ≈ 1.1e-5 before the end on.)
    let end = traj.first_time_at_position(0, 1.0).unwrap();
    assert!(end <= 4.0 * t && end >= 4.0 * t - 1.2e-5, "{end}");
    assert_eq!(traj.first_time_at_position(0, 1.0 + 1e-9), None);
    assert_eq!(traj.first_time_at_position(0, -1e-9), None);
    assert_eq!(traj.position_extrema(1), None);
    assert_eq!(traj.first_time_at_position(1, 0.5), None);
}

/// Kröger (2012), eq. 13, from beyond both limits (v0 = −270 with vmax 300 and a0 = −450
/// with amax 300): the brake drives the velocity further down before it turns, so the
/// position minimum lies inside the brake's segments' motion, after the start: where the
/// velocity crosses zero on the way up. Its value there is checked against the velocity
/// root found by bisection on `at_time`.
#[test]
fn extrema_across_the_brake() {
    let input = common::paper_input();
    let traj = Otg::<1>::new(0.001).calculate(&input).unwrap();
    let p = traj.position_extrema(0).unwrap();
    let v = traj.velocity_extrema(0).unwrap();
    // The velocity, at its minimum inside the brake, is below −270.
    assert!(v.min < -270.0 && v.t_min > 0.0, "{v:?}");
    // The velocity's zero crossing after its minimum, by bisection.
    let (mut lo, mut hi) = (v.t_min, traj.duration());
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if traj.at_time(mid).velocity[0] < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    assert!((p.t_min - hi).abs() < 1e-9, "{p:?} vs {hi}");
    assert!((p.min - traj.at_time(hi).position[0]).abs() < 1e-9, "{p:?}");
    assert!(p.min < -100.0);
    // The target moves at −100 m/s: its position 300 is first reached before the end.
    let t = traj.first_time_at_position(0, 300.0).unwrap();
    assert!(t < traj.duration(), "{t}");
    check_first_time(&traj, 0, 300.0).unwrap();
}

/// A DOF whose own profile ends before the trajectory (no synchronization) continues at
/// its target velocity: its extrema and first times count that motion, up to the end.
#[test]
fn motion_after_a_dofs_own_end() {
    let mut input = Input::<2>::new([1.0, 1.0], [1.0, 1.0], [1.0, 1.0]);
    input.target_position = [1.0, 5.0];
    input.target_velocity = [0.5, 0.0];
    input.synchronization = Synchronization::None;
    let traj = Otg::<2>::new(0.001).calculate(&input).unwrap();
    let own = traj.dof_duration(0).unwrap();
    let d = traj.duration();
    assert!(own < d);
    let p = traj.position_extrema(0).unwrap();
    assert!((p.max - (1.0 + 0.5 * (d - own))).abs() < 1e-12, "{p:?}");
    assert_eq!(p.t_max, d);
    let x = 1.0 + 0.25 * (d - own);
    let t = traj.first_time_at_position(0, x).unwrap();
    assert!((t - (own + 0.5 * (d - own))).abs() < 1e-9, "{t}");
}

/// `Input::validate` reports what `calculate` does, without solving; `set_current_from`
/// makes the next input the one a closed loop sends.
#[test]
fn validate_and_set_current_from() {
    let mut input = Input::<2>::new([1.0, 1.0], [1.0, 1.0], [1.0, 1.0]);
    input.target_position = [1.0, -1.0];
    assert_eq!(input.validate(), Ok(()));
    let mut bad = input;
    bad.target_velocity = [2.0, 0.0];
    let otg = Otg::<2>::new(0.001);
    assert_eq!(bad.validate().err(), otg.calculate(&bad).err());
    assert!(bad.validate().is_err());
    bad = input;
    bad.minimum_duration = Some(f64::NAN);
    assert_eq!(bad.validate().err(), otg.calculate(&bad).err());
    bad = input;
    bad.current_velocity = [f64::INFINITY, 0.0];
    assert_eq!(bad.validate().err(), otg.calculate(&bad).err());
    // A state beyond the limits is valid.
    bad = input;
    bad.current_velocity = [5.0, 0.0];
    assert_eq!(bad.validate(), Ok(()));

    let mut otg = Otg::<2>::new(0.01);
    let mut steps = 0;
    loop {
        let out = otg.step(&input).unwrap();
        input.set_current_from(&out);
        assert_eq!(input.current_position, out.new_position);
        assert_eq!(input.current_velocity, out.new_velocity);
        assert_eq!(input.current_acceleration, out.new_acceleration);
        steps += 1;
        if out.status == otg::Status::Finished {
            break;
        }
        assert!(!out.new_calculation || steps == 1, "the cache is kept");
        assert!(steps < 10_000);
    }
    assert_eq!(input.current_position, input.target_position);
}
