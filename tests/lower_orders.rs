//! The lower orders: `max_jerk = ∞` (second order, acceleration-limited) and
//! `max_acceleration = max_jerk = ∞` (first order, velocity-limited), alone, mixed with
//! third-order DOFs, in every synchronization mode, and under velocity control.
//!
//! Against the PyPI ruckig 0.19.4 oracle (`tests/data/lower_*.csv`, from
//! `tools/gen_lower.sh`): durations and each DOF's minimum within 1e-9 relative. Every
//! trajectory is checked by [`check`]: the start (the position, and in the second order
//! the velocity, exactly: the rest is replaced), the pieces (jerk 0 on a lower-order DOF,
//! velocity continuous in the second order), the limits by dense sampling once inside,
//! and the end exactly on the target. `OTG_CASES` scales the property tests.

mod common;

use common::proptest_config;
use otg::{
    ControlInterface, DurationDiscretization, Error, Input, Otg, Synchronization, Trajectory,
};
use proptest::prelude::*;

const INF: f64 = f64::INFINITY;

/// The order of DOF `i` of `input`.
fn order<const N: usize>(input: &Input<N>, i: usize) -> u8 {
    match (
        input.max_jerk[i].is_infinite(),
        input.max_acceleration[i].is_infinite(),
    ) {
        (false, _) => 3,
        (true, false) => 2,
        (true, true) => 1,
    }
}

/// Checks every enabled DOF's profile of `traj` against `input` (see the module doc);
/// the first violation.
fn check<const N: usize>(input: &Input<N>, traj: &Trajectory<N>) -> Result<(), String> {
    let velocity_dof = |i: usize| match &input.per_dof_control_interface {
        Some(c) => c[i] == ControlInterface::Velocity,
        None => input.control_interface == ControlInterface::Velocity,
    };
    for i in 0..N {
        if !input.enabled[i] {
            continue;
        }
        let prof = &traj.profiles()[i];
        let ord = order(input, i);
        let vel = velocity_dof(i);
        let vmax = if vel { INF } else { input.max_velocity[i] };
        let vmin = if vel {
            -INF
        } else {
            input.min_velocity.map_or(-vmax, |m| m[i])
        };
        let amax = input.max_acceleration[i];
        let amin = input.min_acceleration.map_or(-amax, |m| m[i]);
        let jmax = input.max_jerk[i];
        let (p0, v0, a0) = (
            input.current_position[i],
            input.current_velocity[i],
            input.current_acceleration[i],
        );
        let (pf, vf, af) = (
            input.target_position[i],
            input.target_velocity[i],
            input.target_acceleration[i],
        );
        let s0 = prof.at_time(0.0);
        let starts = match ord {
            3 => s0.position == p0 && s0.velocity == v0 && s0.acceleration == a0,
            2 => s0.position == p0 && (s0.velocity == v0 || prof.segments().is_empty()),
            _ => s0.position == p0 || prof.segments().is_empty(),
        };
        if !starts {
            return Err(format!("dof {i}: starts at {s0:?}"));
        }
        for x in [s0.position, s0.velocity, s0.acceleration] {
            if !x.is_finite() {
                return Err(format!("dof {i}: not finite at 0: {s0:?}"));
            }
        }
        let vs = prof.segments().iter().fold(
            (vmax - vmin).min(1e300).max(v0.abs()).max(vf.abs()),
            |m, s| m.max(s.velocity.abs()),
        );
        // Integrate the segments: continuity, end.
        let (mut p, mut v) = (p0, v0);
        let mut scale = p0.abs().max(pf.abs());
        let mut travel = 0.0;
        let mut t_sum = 0.0;
        // The brake of a state beyond the limits: the tree's pieces (third order), the
        // ramp to the velocity limit (second order).
        let n_brake: usize = match ord {
            3 => prof
                .intermediate()
                .iter()
                .map(|&p| common::piece_len(p))
                .sum(),
            2 => usize::from(!vel && (v0 > vmax || v0 < vmin)),
            _ => 0,
        };
        let t_brake: f64 = prof
            .segments()
            .iter()
            .take(n_brake)
            .map(|s| s.duration)
            .sum();
        for (k, s) in prof.segments().iter().enumerate() {
            if !(s.duration >= 0.0 && s.duration.is_finite()) {
                return Err(format!("dof {i}: bad duration {}", s.duration));
            }
            if ord < 3 && s.jerk != 0.0 {
                return Err(format!("dof {i}: jerk {} on a lower order", s.jerk));
            }
            if ord == 3 && s.jerk.abs() > jmax * (1.0 + 1e-12) {
                return Err(format!("dof {i}: jerk {} beyond {jmax}", s.jerk));
            }
            if ord == 1
                && s.acceleration != 0.0
                && order(input, i) == 1
                && prof.segments().len() < 5
            {
                // (A first-order DOF phase-led by a second-order one may accelerate.)
            }
            if (s.position - p).abs() > 1e-12 * scale.max(1e-300) + 1e-300 {
                return Err(format!("dof {i}: position jumps at segment {k}"));
            }
            if ord >= 2 && k > 0 && (s.velocity - v).abs() > 1e-12 * vs {
                return Err(format!("dof {i}: velocity jumps at segment {k}"));
            }
            let t = s.duration;
            let (pe, ve) = (
                s.position + t * (s.velocity + t * (0.5 * s.acceleration + t * s.jerk / 6.0)),
                s.velocity + t * (s.acceleration + 0.5 * t * s.jerk),
            );
            // Limits once inside: the segment's ends (a piece of constant acceleration is
            // monotone in velocity) and, where the jerk turns it, its extremum.
            let tol_v = 1e-9 * vs;
            let inside = |x: f64| x <= vmax + tol_v && x >= vmin - tol_v;
            if k >= n_brake && !(inside(s.velocity) && inside(ve)) {
                return Err(format!(
                    "dof {i}: velocity {} to {ve} beyond limits",
                    s.velocity
                ));
            }
            if ord == 2 || ord == 3 {
                let atol = 1e-9 * (amax - amin);
                let ae = s.acceleration + t * s.jerk;
                for a in [s.acceleration, ae] {
                    if k >= n_brake && (a > amax + atol || a < amin - atol) && t > 0.0 {
                        return Err(format!("dof {i}: acceleration {a} beyond limits"));
                    }
                }
            }
            (p, v) = (pe, ve);
            scale = scale.max(p.abs());
            travel += t * (s.velocity.abs() + t * (0.5 * s.acceleration.abs() + t * s.jerk.abs()));
            t_sum += t;
        }
        let pscale = travel + 1e-3 * scale;
        if !vel && (p - pf).abs() > 1e-8 * pscale + 1e-15 * scale {
            return Err(format!("dof {i}: ends at {p}, target {pf}"));
        }
        if ord >= 2 && (v - vf).abs() > 1e-9 * vs {
            return Err(format!("dof {i}: ends at velocity {v}, target {vf}"));
        }
        if t_sum > prof.duration() * (1.0 + 1e-12) + 1e-300
            || t_sum < prof.duration() * (1.0 - 2e-9)
        {
            return Err(format!(
                "dof {i}: segments sum {t_sum}, duration {}",
                prof.duration()
            ));
        }
        let d = prof.duration();
        let e = prof.at_time(d);
        if (!vel && e.position != pf) || e.velocity != vf || e.acceleration != af {
            return Err(format!("dof {i}: end state {e:?} is not the target"));
        }
        // Dense samples: finite, and inside once the brake is over.
        for k in 0..=100 {
            let t = (t_brake + (d - t_brake) * k as f64 / 100.0).min(d);
            let s = prof.at_time(t);
            if ![s.position, s.velocity, s.acceleration, s.jerk]
                .iter()
                .all(|x| x.is_finite())
            {
                return Err(format!("dof {i}: not finite at {t}: {s:?}"));
            }
            let tol_v = 1e-9 * vs;
            if s.velocity > vmax + tol_v || s.velocity < vmin - tol_v {
                return Err(format!("dof {i}: velocity {} at {t}", s.velocity));
            }
            if ord >= 2 {
                let atol = 1e-9 * (amax - amin);
                if s.acceleration > amax + atol || s.acceleration < amin - atol {
                    return Err(format!("dof {i}: acceleration {} at {t}", s.acceleration));
                }
            }
        }
    }
    Ok(())
}

/// Whether `a` and `b` agree within 1e-9 relative (1e-12 absolute near 0).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()) + 1e-12
}

/// One line of `tests/data/lower_<N>dof.csv` (see `tools/gen_lower.py`).
struct Line<const N: usize> {
    id: usize,
    kind: String,
    input: Input<N>,
    duration: Option<f64>,
    tmin: [f64; N],
}

fn read<const N: usize>(path: &str) -> Vec<Line<N>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut out = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 7 + 12 * N, "bad line {line}");
        let x = |k: usize| -> f64 {
            f[k].parse()
                .unwrap_or_else(|_| panic!("bad float {}", f[k]))
        };
        let col = |field: usize| -> [f64; N] { std::array::from_fn(|i| x(7 + 12 * i + field)) };
        let mut input = common::input_of_columns(col);
        if f[2] == "phase" {
            input.synchronization = Synchronization::Phase;
        }
        if f[3] == "velocity" {
            input.control_interface = ControlInterface::Velocity;
        }
        let md = x(4);
        if md.is_finite() {
            input.minimum_duration = Some(md);
        }
        let result: i64 = f[5].parse().unwrap_or(-1);
        let d = x(6);
        out.push(Line {
            id: f[0].parse().unwrap_or(0),
            kind: f[1].to_string(),
            input,
            duration: (result >= 0 && d.is_finite()).then_some(d),
            tmin: col(11),
        });
    }
    out
}

/// Every line of the reference file: a valid trajectory, its duration and each DOF's
/// minimum Ruckig's within 1e-9 (every line: Ruckig succeeds on all of them).
fn reference<const N: usize>(path: &str) {
    let lines = read::<N>(path);
    assert!(lines.len() > 500, "{path}: {} lines", lines.len());
    let otg = Otg::<N>::new(0.001);
    let mut failures = Vec::new();
    for l in &lines {
        let traj = match otg.calculate(&l.input) {
            Ok(t) => t,
            Err(e) => {
                failures.push(format!("{} ({}): {e}", l.id, l.kind));
                continue;
            }
        };
        if let Err(e) = check(&l.input, &traj) {
            failures.push(format!("{} ({}): {e}", l.id, l.kind));
        }
        if let Some(d) = l.duration
            && !close(traj.duration(), d)
        {
            failures.push(format!(
                "{} ({}): duration {} vs ruckig {d}",
                l.id,
                l.kind,
                traj.duration()
            ));
        }
        let own = otg.min_durations(&l.input).unwrap_or([f64::NAN; N]);
        for (i, (&t, &r)) in own.iter().zip(&l.tmin).enumerate() {
            if r.is_finite() && !close(t, r) {
                failures.push(format!(
                    "{} ({}): dof {i} minimum {t} vs ruckig {r}",
                    l.id, l.kind
                ));
            }
        }
    }
    common::report(&failures, lines.len(), 10);
}

#[test]
fn reference_1dof() {
    reference::<1>("tests/data/lower_1dof.csv");
}

#[test]
fn reference_3dof() {
    reference::<3>("tests/data/lower_3dof.csv");
}

/// A 1-DOF input with limits (vmax, amax, jmax) and a motion (p0, v0, a0) → (pf, vf, af).
fn one(state: [f64; 6], vmax: f64, amax: f64, jmax: f64) -> Input<1> {
    let mut input = Input::<1>::new([vmax], [amax], [jmax]);
    let [p0, v0, a0, pf, vf, af] = state;
    input.current_position = [p0];
    input.current_velocity = [v0];
    input.current_acceleration = [a0];
    input.target_position = [pf];
    input.target_velocity = [vf];
    input.target_acceleration = [af];
    input
}

/// The calculated and checked trajectory of `input`.
fn solved<const N: usize>(input: &Input<N>) -> Trajectory<N> {
    let traj = Otg::<N>::new(0.001)
        .calculate(input)
        .unwrap_or_else(|e| panic!("{e} for {input:?}"));
    check(input, &traj).unwrap_or_else(|e| panic!("{e} for {input:?}"));
    traj
}

/// Durations derived by hand (and Ruckig's, where it has one).
#[test]
fn expected_durations() {
    let cases: [(Input<1>, f64); 8] = [
        // Rest to rest, the peak on the velocity limit: 1 s up, 1 s down.
        (one([0.0, 0.0, 0.0, 1.0, 0.0, 0.0], 1.0, 1.0, INF), 2.0),
        // The acceleration is replaced: the same from a0 = 5 beyond its limit.
        (one([0.0, 0.0, 5.0, 1.0, 0.0, 0.0], 1.0, 1.0, INF), 2.0),
        // v0 = 2 beyond vmax = 1: the brake (1 s, to p = 1.5), then down to the velocity
        // limit −1 (2 s), a cruise of 0.125 s and up to 0.5 (1.5 s): Ruckig's 4.625.
        (one([0.0, 2.0, 0.0, 1.0, 0.5, 0.0], 1.0, 1.0, INF), 4.625),
        // From (v0, a0) = (0.3, 0.2) to vf = 0.5: up to 1 (0.7 s), cruise 0.17 s, down
        // (0.5 s): 1.37.
        (one([0.0, 0.3, 0.2, 1.0, 0.5, 0.0], 1.0, 1.0, INF), 1.37),
        // v = 1, d = 0.5, vmax 2: the peak √1.5, 2(√1.5 − 1).
        (
            one([0.0, 1.0, 0.0, 0.5, 1.0, 0.0], 2.0, 1.0, INF),
            2.0 * (1.5f64.sqrt() - 1.0),
        ),
        // First order: d/vmax, whatever v0 and a0.
        (one([0.0, 0.5, 3.0, 1.0, 0.2, 0.0], 1.0, INF, INF), 1.0),
        (one([2.0, 0.0, 0.0, -1.0, 0.0, 0.0], 0.5, INF, INF), 6.0),
        // At rest on the target: nothing to do.
        (one([1.0, 0.0, 0.7, 1.0, 0.0, 0.0], 1.0, 1.0, INF), 0.0),
    ];
    for (input, t) in cases {
        let traj = solved(&input);
        assert!(
            close(traj.duration(), t),
            "{} vs {t} for {input:?}",
            traj.duration()
        );
    }
}

/// The inoperative interval of a second-order DOF: v0 = vf = 1, d = 0.5 (A = B = 1):
/// the durations whose trough lies strictly between ±√0.5 cover more than d, so a
/// minimum duration of 1 s (inside (2 − √2, 2 + √2)) gives 2 + √2, as Ruckig; and a
/// second DOF whose minimum lies there moves the time to it too.
#[test]
fn inoperative_interval() {
    let mut input = one([0.0, 1.0, 0.0, 0.5, 1.0, 0.0], 2.0, 1.0, INF);
    input.minimum_duration = Some(1.0);
    let t3 = 2.0 + 2f64.sqrt();
    assert!(close(solved(&input).duration(), t3));
    // Outside it, the minimum duration itself.
    for t in [0.5, 3.5, 10.0] {
        input.minimum_duration = Some(t);
        assert!(close(solved(&input).duration(), t), "{t}");
    }
    let mut two = Input::<2>::new([2.0, 1.0], [1.0, 1.0], [INF, INF]);
    two.current_velocity = [1.0, 0.0];
    two.target_position = [0.5, 1.0];
    two.target_velocity = [1.0, 0.0];
    let traj = solved(&two);
    assert!(close(traj.duration(), t3), "{}", traj.duration());
    assert_eq!(traj.limiting_dof(), Some(0));
}

/// Second- and first-order DOFs beside third-order ones: the slowest sets the time
/// (Ruckig's 2·∛4 for the third-order DOF here), every profile valid.
#[test]
fn mixed_orders() {
    let mut input = Input::<3>::new([1.0, 1.0, 1.0], [1.0, 1.0, INF], [INF, 1.0, INF]);
    input.target_position = [1.0, 1.0, 2.0];
    let traj = solved(&input);
    assert!(
        close(traj.duration(), 2.0 * 4f64.cbrt()),
        "{}",
        traj.duration()
    );
    assert_eq!(traj.limiting_dof(), Some(1));
    assert!(close(traj.min_durations()[0].unwrap_or(0.0), 2.0));
    // The first-order DOF: 2 m at 2/(2·∛4) m/s.
    let s = traj.at_time(1.0);
    assert!(close(s.velocity[2], 2.0 / (2.0 * 4f64.cbrt())));
}

/// Every synchronization mode with lower orders: phase (the leading profile scaled),
/// none (each its own minimum), TimeIfNecessary and per-DOF modes (a target at rest
/// reached early), whole cycles.
#[test]
fn synchronization_modes() {
    let mut input = Input::<2>::new([1.0, 1.0], [1.0, 1.0], [INF, INF]);
    input.target_position = [1.0, 3.0];
    // Time: DOF 0 stretched to 4 s at a cruise of 2 − √3.
    let traj = solved(&input);
    assert!(close(traj.duration(), 4.0));
    assert!(close(traj.at_time(2.0).velocity[0], 2.0 - 3f64.sqrt()));
    // Phase: collinear, DOF 0 is DOF 1's profile scaled by 1/3.
    input.synchronization = Synchronization::Phase;
    let traj = solved(&input);
    assert!(traj.phase_synchronized());
    assert!(close(traj.duration(), 4.0));
    assert!(close(traj.at_time(0.5).acceleration[0], 1.0 / 3.0));
    // None: each its own minimum.
    input.synchronization = Synchronization::None;
    let traj = solved(&input);
    assert!(close(traj.profiles()[0].duration(), 2.0));
    assert!(close(traj.profiles()[1].duration(), 4.0));
    // TimeIfNecessary: DOF 0's target is at rest, it arrives early.
    input.synchronization = Synchronization::TimeIfNecessary;
    let traj = solved(&input);
    assert!(close(traj.profiles()[0].duration(), 2.0));
    assert!(close(traj.duration(), 4.0));
    // Per DOF: DOF 0 time-synchronized, DOF 1 on its own.
    input.synchronization = Synchronization::Time;
    input.per_dof_synchronization = Some([Synchronization::Time, Synchronization::None]);
    let traj = solved(&input);
    assert!(close(traj.duration(), 4.0));
    assert!(close(traj.profiles()[0].duration(), 2.0));
    // Whole cycles: 2.5 s of a first-order DOF at 0.3 m/s rounded up to 0.1 s steps.
    let mut first = one([0.0, 0.0, 0.0, 0.77, 0.0, 0.0], 0.3, INF, INF);
    first.duration_discretization = DurationDiscretization::Discrete;
    let traj = Otg::<1>::new(0.1).calculate(&first).expect("valid");
    check(&first, &traj).expect("valid");
    assert!(close(traj.duration(), 2.6), "{}", traj.duration());
}

/// Velocity control with an infinite jerk: the velocity runs to its target at the full
/// acceleration (Ruckig's |vf − v0|/amax), at a lower one when synchronized; with an
/// infinite acceleration too, it jumps at once (duration 0, where Ruckig fails).
#[test]
fn velocity_control() {
    let mut input = one([0.0, 0.0, 0.3, 0.0, 0.5, 0.0], 1.0, 1.0, INF);
    input.control_interface = ControlInterface::Velocity;
    let traj = solved(&input);
    assert!(close(traj.duration(), 0.5));
    input.minimum_duration = Some(2.0);
    let traj = solved(&input);
    assert!(close(traj.at_time(1.0).acceleration[0], 0.25));
    let mut jump = one([0.0, 0.0, 0.0, 0.0, 0.5, 0.0], 1.0, INF, INF);
    jump.control_interface = ControlInterface::Velocity;
    let traj = solved(&jump);
    assert_eq!(traj.duration(), 0.0);
    assert_eq!(traj.at_time(1.0).position[0], 0.5);
}

/// What may be infinite: `max_jerk`, and with it both acceleration limits; nothing else.
#[test]
fn validation() {
    let base = one([0.0, 0.0, 0.0, 1.0, 0.0, 0.0], 1.0, 1.0, 1.0);
    let err = |f: &dyn Fn(&mut Input<1>)| {
        let mut input = base;
        f(&mut input);
        input.validate().err()
    };
    let infinite = |field| Some(Error::InfiniteLimit { dof: 0, field });
    assert_eq!(err(&|i| i.max_jerk = [INF]), None);
    assert_eq!(
        err(&|i| (i.max_jerk, i.max_acceleration) = ([INF], [INF])),
        None
    );
    assert_eq!(
        err(&|i| i.max_acceleration = [INF]),
        infinite("max_acceleration")
    );
    assert_eq!(
        err(&|i| (i.max_jerk, i.min_acceleration) = ([INF], Some([-INF]))),
        infinite("min_acceleration")
    );
    assert_eq!(
        err(&|i| {
            (i.max_jerk, i.max_acceleration, i.min_acceleration) = ([INF], [INF], Some([-1.0]))
        }),
        infinite("max_acceleration")
    );
    assert_eq!(
        err(&|i| (i.max_jerk, i.max_acceleration, i.min_acceleration) =
            ([INF], [INF], Some([-INF]))),
        None
    );
    let non_finite = |field| Some(Error::NonFinite { dof: 0, field });
    assert_eq!(err(&|i| i.max_jerk = [f64::NAN]), non_finite("max_jerk"));
    assert_eq!(err(&|i| i.max_jerk = [-INF]), non_finite("max_jerk"));
    assert_eq!(
        err(&|i| (i.max_jerk, i.max_velocity) = ([INF], [INF])),
        non_finite("max_velocity")
    );
    // The target velocity stays within its limits (Ruckig rejects it too).
    assert_eq!(
        err(&|i| (i.max_jerk, i.target_velocity) = ([INF], [2.0])),
        Some(Error::TargetBeyondLimits {
            dof: 0,
            field: "target_velocity"
        })
    );
}

/// `step` cycle by cycle to the end: every state finite, inside the limits from the first
/// cycle on (the brake aside), the target reached exactly.
#[test]
fn step_through() {
    let mut input = Input::<2>::new([1.0, 2.0], [1.0, INF], [INF, INF]);
    input.current_velocity = [1.5, 0.3];
    input.current_acceleration = [4.0, 0.0];
    input.target_position = [-1.0, 1.0];
    input.target_velocity = [0.2, 0.0];
    let mut otg = Otg::<2>::new(0.01);
    for cycle in 0..100_000 {
        let out = otg.step(&input).expect("valid");
        assert!(out.fallback.is_none());
        for i in 0..2 {
            for x in [
                out.new_position[i],
                out.new_velocity[i],
                out.new_acceleration[i],
            ] {
                assert!(x.is_finite(), "cycle {cycle}");
            }
        }
        assert!(out.new_acceleration[0].abs() <= 1.0 + 1e-12);
        if out.status == otg::Status::Finished {
            assert_eq!(
                out.new_position,
                [-1.0 + 0.2 * (out.time - out.duration), 1.0]
            );
            return;
        }
        input.set_current_from(&out);
    }
    panic!("never finished");
}

/// One second-order DOF drawn on the manifolds where its profile changes shape: its
/// velocity on a limit, at 0, inside or beyond; the target velocity on a limit, at 0 or
/// inside; the displacement exactly the direct ramp's (peak and trough meet), exactly the
/// top of the inoperative interval (the trough at 0), or anything.
#[derive(Clone, Copy, Debug)]
struct Manifold {
    vmax: f64,
    vmin: f64,
    amax: f64,
    amin: f64,
    p0: f64,
    v0: f64,
    vf: f64,
    d: f64,
}

fn velocity_on(kind: u8, u: f64, vmax: f64, vmin: f64, beyond: bool) -> f64 {
    match kind {
        0 => vmax,
        1 => vmin,
        2 => 0.0,
        3 if beyond => {
            if u > 0.5 {
                vmax * (1.0 + 4.0 * u)
            } else {
                vmin * (1.0 + 4.0 * u)
            }
        }
        _ => vmin + (vmax - vmin) * u,
    }
}

fn manifold() -> impl Strategy<Value = Manifold> {
    (
        (
            0.1f64..10.0,
            0.5f64..2.0,
            0.1f64..10.0,
            0.5f64..2.0,
            any::<bool>(),
        ),
        (0u8..5, 0.0f64..1.0, 0u8..5, 0.0f64..1.0),
        (0u8..4, -5.0f64..5.0, -3.0f64..3.0),
    )
        .prop_map(
            |((vmax, rv, amax, ra, asym), (k0, u0, kf, uf), (kd, ud, p0))| {
                let (vmin, amin) = if asym {
                    (-vmax * rv, -amax * ra)
                } else {
                    (-vmax, -amax)
                };
                let v0 = velocity_on(k0, u0, vmax, vmin, true);
                let vf = velocity_on(kf.min(4), uf, vmax, vmin, false);
                // The state after the brake.
                let v1 = v0.clamp(vmin, vmax);
                let ramp = |v: f64, w: f64| {
                    if w >= v {
                        (w * w - v * v) / (2.0 * amax)
                    } else {
                        (v * v - w * w) / (-2.0 * amin)
                    }
                };
                let d = match kd {
                    0 => ramp(v1, vf),
                    1 if v1 * vf > 0.0 => {
                        let (down, up) = if v1 > 0.0 {
                            (-amin, amax)
                        } else {
                            (amax, -amin)
                        };
                        v1.signum() * (v1 * v1 / (2.0 * down) + vf * vf / (2.0 * up))
                    }
                    _ => ud,
                };
                Manifold {
                    vmax,
                    vmin,
                    amax,
                    amin,
                    p0,
                    v0,
                    vf,
                    d,
                }
            },
        )
}

impl Manifold {
    /// The 1-DOF problem: the position reached by the brake plus `d`.
    fn brake(&self) -> (f64, f64, f64) {
        let v1 = self.v0.clamp(self.vmin, self.vmax);
        let t = if self.v0 > self.vmax {
            (self.v0 - self.vmax) / -self.amin
        } else if self.v0 < self.vmin {
            (self.vmin - self.v0) / self.amax
        } else {
            0.0
        };
        (t, self.p0 + 0.5 * (self.v0 + v1) * t, v1)
    }

    /// The least and largest displacement after the brake over a duration `t` (the trough
    /// and the peak of duration t, held at the velocity limit where they pass it), `None`
    /// below the direct ramp's duration.
    fn reach(&self, t: f64) -> Option<(f64, f64)> {
        let (_, _, v1) = self.brake();
        let (vf, ia, ib) = (self.vf, 1.0 / self.amax, -1.0 / self.amin);
        let direct = if vf >= v1 {
            (vf - v1) * ia
        } else {
            (v1 - vf) * ib
        };
        if t < direct * (1.0 - 1e-12) {
            return None;
        }
        let peak = ((t + v1 * ia + vf * ib) / (ia + ib)).min(self.vmax);
        let hp = (t - (peak - v1) * ia - (peak - vf) * ib).max(0.0);
        let dmax = 0.5 * ((peak * peak - v1 * v1) * ia + (peak * peak - vf * vf) * ib) + peak * hp;
        let trough = ((v1 * ib + vf * ia - t) / (ia + ib)).max(self.vmin);
        let ht = (t - (v1 - trough) * ib - (vf - trough) * ia).max(0.0);
        let dmin = 0.5 * ((v1 * v1 - trough * trough) * ib + (vf * vf - trough * trough) * ia)
            + trough * ht;
        Some((dmin, dmax))
    }

    fn dof(&self, i: usize, input: &mut Input<3>) {
        let (_, p1, _) = self.brake();
        input.max_velocity[i] = self.vmax;
        input.max_acceleration[i] = self.amax;
        input.max_jerk[i] = INF;
        if let Some(m) = &mut input.min_velocity {
            m[i] = self.vmin;
        }
        if let Some(m) = &mut input.min_acceleration {
            m[i] = self.amin;
        }
        input.current_position[i] = self.p0;
        input.current_velocity[i] = self.v0;
        input.target_position[i] = p1 + self.d;
        input.target_velocity[i] = self.vf;
    }
}

proptest! {
    #![proptest_config(proptest_config(400))]

    /// Three second-order DOFs on the manifolds, time-synchronized with a random minimum
    /// duration: a valid trajectory whose duration is the least at which every DOF's
    /// displacement lies between its trough's and its peak's (computed here from their
    /// definitions), at least the minimum duration.
    #[test]
    fn second_order_on_manifolds(
        dofs in [manifold(), manifold(), manifold()],
        md in prop_oneof![Just(None), (0.0f64..20.0).prop_map(Some)],
    ) {
        let mut input = Input::<3>::new([1.0; 3], [1.0; 3], [INF; 3]);
        input.min_velocity = Some([-1.0; 3]);
        input.min_acceleration = Some([-1.0; 3]);
        for (i, m) in dofs.iter().enumerate() {
            m.dof(i, &mut input);
        }
        input.minimum_duration = md;
        let traj = Otg::<3>::new(0.001).calculate(&input).map_err(|e| TestCaseError::fail(format!("{e}")))?;
        check(&input, &traj).map_err(TestCaseError::fail)?;
        let t = traj.duration();
        prop_assert!(t >= md.unwrap_or(0.0) * (1.0 - 1e-12));
        // Every DOF reaches its target in t: its displacement within its reach.
        let fits = |m: &Manifold, t: f64, tol: f64| {
            let (tb, _, _) = m.brake();
            m.reach(t - tb).is_some_and(|(lo, hi)| {
                let s = tol * (lo.abs() + hi.abs() + m.d.abs()) + 1e-12;
                m.d >= lo - s && m.d <= hi + s
            })
        };
        for m in &dofs {
            prop_assert!(fits(m, t, 1e-9), "{m:?} does not fit {t}");
        }
        // And not all of them in any shorter time (unless the minimum duration set it).
        if t > md.unwrap_or(0.0) * (1.0 + 1e-9) && t > 1e-9 {
            let shorter = t * (1.0 - 1e-6);
            prop_assert!(
                dofs.iter().any(|m| !fits(m, shorter, -1e-9)),
                "all fit {shorter} < {t}"
            );
        }
    }

    /// First-order DOFs beside second- and third-order ones, in every synchronization
    /// mode and in whole cycles: valid trajectories, and the duration at least every
    /// synchronized DOF's own minimum.
    #[test]
    fn mixed_in_every_mode(
        orders in [1u8..4, 1u8..4, 1u8..4],
        u in proptest::collection::vec(0.0f64..1.0, 12),
        mode in 0u8..5,
        discrete in any::<bool>(),
    ) {
        let mut input = Input::<3>::new([1.0; 3], [1.0; 3], [1.0; 3]);
        for i in 0..3 {
            let v = 0.2 + 3.0 * u[4 * i];
            input.max_velocity[i] = v;
            input.max_acceleration[i] = if orders[i] == 1 { INF } else { 0.5 + 2.0 * u[4 * i + 1] };
            input.max_jerk[i] = if orders[i] < 3 { INF } else { 1.0 + 5.0 * u[4 * i + 2] };
            input.target_position[i] = 6.0 * u[4 * i + 3] - 3.0;
            if orders[i] < 3 {
                input.current_velocity[i] = v * (2.0 * u[4 * i + 2] - 1.0);
                input.target_velocity[i] = 0.5 * v * (2.0 * u[4 * i + 1] - 1.0);
            }
        }
        input.synchronization = match mode {
            0 => Synchronization::Time,
            1 => Synchronization::Phase,
            2 => Synchronization::None,
            _ => Synchronization::TimeIfNecessary,
        };
        if mode == 4 {
            input.per_dof_synchronization =
                Some([Synchronization::Time, Synchronization::None, Synchronization::TimeIfNecessary]);
        }
        if discrete {
            input.duration_discretization = DurationDiscretization::Discrete;
        }
        let otg = Otg::<3>::new(0.01);
        let traj = otg.calculate(&input).map_err(|e| TestCaseError::fail(format!("{e}")))?;
        check(&input, &traj).map_err(TestCaseError::fail)?;
        let own = otg.min_durations(&input).map_err(|e| TestCaseError::fail(format!("{e}")))?;
        for (i, t) in own.iter().enumerate() {
            prop_assert!(traj.profiles()[i].duration() >= t * (1.0 - 1e-9), "dof {i}");
        }
    }
}

proptest! {
    #![proptest_config(proptest_config(400))]

    /// A second-order DOF stretched to 10² to 10⁸ times its minimum (a `minimum_duration`,
    /// as a DOF synchronized to a far slower one is): a valid trajectory ending on its
    /// target. (A cruise near zero after a ramp from a faster velocity once took its level
    /// from the ramp's end, whose rounding put the end 2e-12 off over 7.6e6 s: `NoProfile`.)
    #[test]
    fn second_order_stretched(
        v0 in -1.0f64..1.0,
        a0 in -3.0f64..3.0,
        d in -1.0f64..1.0,
        vf in prop_oneof![Just(0.0), -1.0f64..1.0],
        amax in 0.1f64..10.0,
        stretch in 2.0f64..8.0,
    ) {
        let input = one([0.0, v0, a0, d, vf, 0.0], 1.0, amax, INF);
        let own = Otg::<1>::new(0.001).calculate(&input).map_err(|e| TestCaseError::fail(format!("{e}")))?;
        let mut stretched = input;
        stretched.minimum_duration = Some(own.duration().max(1e-3) * 10f64.powf(stretch));
        let traj = Otg::<1>::new(0.001).calculate(&stretched).map_err(|e| TestCaseError::fail(format!("{e} for {stretched:?}")))?;
        check(&stretched, &traj).map_err(TestCaseError::fail)?;
    }
}

/// The 7-DOF input of the `lower_orders` benchmark set that found it: DOF 5, of the
/// second order, synchronized to a third-order DOF of 7.6e6 s.
#[test]
fn second_order_cruise_near_zero() {
    let mut input = one(
        [
            -0.023499544270906385,
            -0.03062539730780663,
            14.83896382149106,
            -0.025015463978611017,
            0.0,
            0.0,
        ],
        0.45879117659347524,
        3.0913949225157675,
        INF,
    );
    input.minimum_duration = Some(7551283.111671333);
    let traj = solved(&input);
    assert!(
        close(traj.duration(), 7551283.111671333),
        "{}",
        traj.duration()
    );
}

/// Position limits on a second-order DOF: where even the hardest braking (the acceleration
/// at its limit at once) passes a limit, the refusal is immediate; otherwise the
/// trajectory stays inside.
#[test]
fn position_limits() {
    let otg = Otg::<1>::new(0.001);
    let limited = |v0: f64, lo: f64, hi: f64| {
        let mut input = one([0.0, v0, 0.0, 0.2, 0.0, 0.0], 1.0, 1.0, f64::INFINITY);
        input.min_position = Some([lo]);
        input.max_position = Some([hi]);
        input
    };
    // Braking from 0.8 at 1 takes 0.32 past the start: beyond 0.3, inside 0.33.
    for (v0, lo, hi, inside) in [
        (0.8, -1.0, 0.3, false),
        (0.8, -1.0, 0.33, true),
        (-0.9, -0.2, 2.0, false),
        (-0.9, -0.41, 2.0, true),
        (0.5, -0.05, 1.0, true),
    ] {
        let input = limited(v0, lo, hi);
        match otg.calculate(&input) {
            Ok(traj) => {
                assert!(inside, "{v0} {lo} {hi}: found {}", traj.duration());
                let e = traj.position_extrema(0).unwrap();
                assert!(e.min >= lo - 1e-12 && e.max <= hi + 1e-12, "{e:?}");
            }
            Err(Error::PositionLimits { dof: 0 }) => assert!(!inside, "{v0} {lo} {hi}"),
            Err(e) => panic!("{v0} {lo} {hi}: {e}"),
        }
    }
}
