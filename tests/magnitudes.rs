//! The accepted range of magnitudes (issue 19, item 3): motions far smaller than their
//! limits (down to the least subnormal displacement), values up to `MAX_MAGNITUDE` in a
//! DOF alone, and durations stretched by `minimum_duration` up to 1e8 time units. Inside the range every input
//! gets a valid trajectory whose segments, integrated here, end on the target.
//! `OTG_MAGNITUDE_CASES`
//! sets the number of random motions per decade (default 4).

mod common;

use otg::{Input, Otg, Trajectory};

fn cases() -> usize {
    std::env::var("OTG_MAGNITUDE_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(4)
}

/// A small deterministic generator of uniform numbers in [0, 1).
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The ulp of `x`, subnormals included.
fn ulp(x: f64) -> f64 {
    (x.abs() * f64::EPSILON).max(f64::from_bits(1))
}

/// Integrates DOF `i`'s segments from the current state (not trusting `end_state`) and
/// checks that they end on the target: the position within 1e-8 of the distance the
/// motion covers (plus 8 ulp of the largest |position|), velocity and acceleration within
/// 1e-9 of the largest met on the way.
///
/// With `unit_floor`, also within 1e-9 of the DOF's position unit A³/J² (A the acceleration
/// its limits allow): the floor of a DOF stretched far beyond its own motion, where an ulp
/// of its velocity drifts over the whole duration.
fn ends_on_target<const N: usize>(
    input: &Input<N>,
    traj: &Trajectory<N>,
    i: usize,
    unit_floor: bool,
) {
    let prof = &traj.profiles()[i];
    let (mut p, mut v, mut a) = (
        input.current_position[i],
        input.current_velocity[i],
        input.current_acceleration[i],
    );
    let (pf, vf, af) = (
        input.target_position[i],
        input.target_velocity[i],
        input.target_acceleration[i],
    );
    let mut travel = 0.0;
    let mut pabs = p.abs().max(pf.abs());
    let (mut vs, mut as_) = (
        input.max_velocity[i].max(v.abs()),
        input.max_acceleration[i],
    );
    for s in prof.segments() {
        let t = s.duration;
        assert!(t >= 0.0 && t.is_finite(), "dof {i}: segment of {t} s");
        travel +=
            t * (s.velocity.abs() + t * (0.5 * s.acceleration.abs() + t * s.jerk.abs() / 6.0));
        (vs, as_) = (vs.max(s.velocity.abs()), as_.max(s.acceleration.abs()));
        p = s.position + t * (s.velocity + t * (0.5 * s.acceleration + t * s.jerk / 6.0));
        v = s.velocity + t * (s.acceleration + 0.5 * t * s.jerk);
        a = s.acceleration + t * s.jerk;
        pabs = pabs.max(p.abs()).max(s.position.abs());
    }
    let (amax, jmax) = (input.max_acceleration[i], input.max_jerk[i]);
    let vrange =
        input.max_velocity[i] - input.min_velocity.map_or(-input.max_velocity[i], |m| m[i]);
    let au = amax.min((jmax * vrange).sqrt());
    let floor = if unit_floor {
        1e-9 * au * au * au / (jmax * jmax)
    } else {
        0.0
    };
    let ptol = 1e-8 * travel + 8.0 * ulp(pabs) + floor;
    assert!(
        (p - pf).abs() <= ptol && (v - vf).abs() <= 1e-9 * vs && (a - af).abs() <= 1e-9 * as_,
        "dof {i}: the segments end at ({p:e}, {v:e}, {a:e}), target ({pf:e}, {vf:e}, {af:e}), \
         position tolerance {ptol:e}, for {input:?}"
    );
}

/// A valid trajectory: the oracle's checks, and every enabled DOF's segments on its target.
fn valid<const N: usize>(input: &Input<N>, traj: &Trajectory<N>) {
    common::check_trajectory(input, traj).unwrap_or_else(|e| panic!("{e} for {input:?}"));
    for i in 0..N {
        if input.enabled[i] {
            ends_on_target(input, traj, i, false);
        }
    }
}

/// [`valid`] for DOFs stretched far beyond their own motion (see [`ends_on_target`]).
fn valid_stretched<const N: usize>(input: &Input<N>, traj: &Trajectory<N>) {
    common::check_trajectory(input, traj).unwrap_or_else(|e| panic!("{e} for {input:?}"));
    reach(input, traj);
}

/// Every enabled DOF's segments on its target (for the largest magnitudes, where the
/// oracle's continuity check, relative to the positions, does not apply: a brake from
/// 1e7 beyond the acceleration limit swings by 1e25).
fn reach<const N: usize>(input: &Input<N>, traj: &Trajectory<N>) {
    for i in 0..N {
        if input.enabled[i] {
            ends_on_target(input, traj, i, true);
        }
    }
}

/// `calculate` and `min_durations` agree on acceptance: the same validation error, and no
/// solver failure in either. Returns the trajectory and the minimum durations.
fn both<const N: usize>(
    input: &Input<N>,
    check: fn(&Input<N>, &Trajectory<N>),
) -> (Trajectory<N>, [f64; N]) {
    let otg = Otg::<N>::new(0.001);
    let traj = otg.calculate(input);
    let mins = otg.min_durations(input);
    match (traj, mins) {
        (Ok(t), Ok(m)) => {
            check(input, &t);
            (t, m)
        }
        (t, m) => panic!("calculate {:?}, min_durations {m:?} for {input:?}", t.err()),
    }
}

fn rest_to_rest(pf: f64, jmax: f64) -> f64 {
    // (cbrt of each: pf / 2J underflows for the least subnormal.)
    4.0 * pf.abs().cbrt() / (2.0 * jmax).cbrt()
}

/// The reproducers of the issue: a displacement of 1e-300 (and 5e-324, 2.2e-308, 1e-200,
/// 1e-105) from rest with limits 1, 2, 10 was `NoProfile`; it is the rest-to-rest profile
/// of 4·cbrt(pf/(2J)) (its peaks far below the limits), at 1 and 3 DOFs, by `calculate`
/// and `min_durations` alike. At 5e-324 no f64 trajectory passes through distinct
/// positions: the same profile, ending on the target to the least subnormal.
#[test]
fn tiny_displacements_of_the_issue() {
    let pfs = [1e-300, 5e-324, 2.2e-308, 1e-200, 1e-105, 1e-103, 1e-102];
    for pf in pfs {
        for sign in [1.0, -1.0] {
            let mut input = Input::<1>::new([1.0], [2.0], [10.0]);
            input.target_position = [sign * pf];
            let (traj, mins) = both(&input, valid);
            let exact = rest_to_rest(pf, 10.0);
            assert!(
                (traj.duration() - exact).abs() <= 1e-9 * exact,
                "{pf:e}: {:e} vs {exact:e}",
                traj.duration()
            );
            assert_eq!(mins[0], traj.duration());
        }
    }
    let mut input = Input::<3>::new([1.0; 3], [2.0; 3], [10.0; 3]);
    input.target_position = [1e-300, 5e-324, 1e-105];
    let (traj, mins) = both(&input, valid);
    for (m, pf) in mins.iter().zip(input.target_position) {
        let exact = rest_to_rest(pf, 10.0);
        assert!(
            (m - exact).abs() <= 1e-9 * exact,
            "{pf:e}: {m:e} vs {exact:e}"
        );
    }
    assert!((traj.duration() - rest_to_rest(1e-105, 10.0)).abs() <= 1e-9 * traj.duration());
    // Beside ordinary DOFs, stretched to their time.
    input.target_position = [1e-300, 1.0, -0.5];
    let (traj, mins) = both(&input, valid_stretched);
    assert_eq!(traj.duration(), mins[1]);
}

/// Tiny motions of every kind over the decades: a random motion of order one (in the
/// units of jerk 10: displacement, velocities and accelerations at both ends, alone and
/// combined) scaled by λ (displacements by λ³, velocities by λ², accelerations by λ), for
/// λ from 1e-3 down to 1e-100 (displacements down to 1e-300). Far below the limits the
/// problem has no scale but its own, so the duration is λ times that of the same motion
/// at λ = 1e-3 (solved in the limits' units); and every trajectory is valid.
#[test]
fn tiny_motions_scale_exactly() {
    let mut next = uniform(0x9e37_79b9_7f4a_7c15);
    let jmax = 10.0;
    let mut compared = 0;
    for case in 0..cases() * 8 {
        // Which quantities are non-zero: each alone (cases 0..5), then combinations.
        let mask = if case < 5 {
            1 << case
        } else {
            1 + (next() * 31.0) as u32
        };
        let mut pick = |bit: u32, scale: f64| {
            if mask & (1 << bit) != 0 {
                (2.0 * next() - 1.0) * scale
            } else {
                0.0
            }
        };
        let (d, v0, a0, vf, af) = (
            pick(0, 10.0),
            pick(1, 3.0),
            pick(2, 3.0),
            pick(3, 3.0),
            pick(4, 3.0),
        );
        let at = |lam: f64| {
            let mut input = Input::<1>::new([1.0], [2.0], [jmax]);
            input.target_position = [d * lam * lam * lam];
            input.current_velocity = [v0 * lam * lam];
            input.current_acceleration = [a0 * lam];
            input.target_velocity = [vf * lam * lam];
            input.target_acceleration = [af * lam];
            input
        };
        let base = both(&at(1e-3), valid).0.duration() / 1e-3;
        for k in 4..=100 {
            let lam = 10f64.powi(-k);
            let input = at(lam);
            let t = both(&input, valid).0.duration();
            assert!(
                (t / lam - base).abs() <= 1e-9 * base,
                "λ = 1e-{k}: {:e} vs {:e} for {input:?}",
                t / lam,
                base
            );
            compared += 1;
        }
    }
    assert!(compared >= 97 * 8 * cases());
}

/// Tiny motions alone over the decades, with limits over several decades and three DOFs
/// of different scales (time synchronization stretches the tinier ones): valid, and
/// `min_durations` accepts what `calculate` does.
#[test]
fn tiny_motions_synchronized() {
    let mut next = uniform(0x2545_f491_4f6c_dd1d);
    for _ in 0..cases() * 10 {
        let mut input = Input::<3>::new([1.0; 3], [1.0; 3], [1.0; 3]);
        for i in 0..3 {
            let (v, a, j) = (
                10f64.powf(4.0 * next() - 2.0),
                10f64.powf(4.0 * next() - 2.0),
                10f64.powf(4.0 * next() - 2.0),
            );
            input.max_velocity[i] = v;
            input.max_acceleration[i] = a;
            input.max_jerk[i] = j;
            // A decade from 1e-300 (in position) up to 1e-10, per quantity.
            let e = -10.0 - 290.0 * next();
            let x = 10f64.powf(e) * (2.0 * next() - 1.0);
            match (next() * 4.0) as u32 {
                0 => input.target_position[i] = x,
                1 => input.current_velocity[i] = x.signum() * x.abs().powf(2.0 / 3.0),
                2 => input.current_acceleration[i] = x.signum() * x.abs().cbrt(),
                _ => {
                    input.target_position[i] = x;
                    input.current_velocity[i] = -x.signum() * x.abs().powf(2.0 / 3.0);
                    input.target_acceleration[i] = 0.5 * x.signum() * x.abs().cbrt();
                }
            }
        }
        both(&input, valid_stretched);
    }
}

/// Large magnitudes up to `MAX_MAGNITUDE` in one DOF alone (positions, a velocity or an
/// acceleration far beyond its limits, braked by the X.001–X.009 tree): the DOF's own
/// motion, however long, ends on its target.
#[test]
fn large_magnitudes_alone() {
    let mut next = uniform(0x1234_5678_9abc_def1);
    for k in 0..=12 {
        for _ in 0..cases() {
            let x = 10f64.powi(k) * (1.0 + next());
            for field in 0..4 {
                let mut input = Input::<1>::new([1.0], [2.0], [10.0]);
                input.target_position = [1.0];
                input.target_velocity = [0.2];
                input.target_acceleration = [0.1];
                match field {
                    0 => input.current_position = [-x.min(1e12)],
                    1 => input.current_velocity = [x.min(1e12)],
                    2 => input.current_acceleration = [-x.min(1e12)],
                    _ => input.target_position = [x.min(1e12)],
                }
                both(&input, reach);
            }
        }
    }
}

/// `minimum_duration` over the decades, up to 2e7 s (1e8 time units of limits 1, 2, 10),
/// for random motions of order one: a valid trajectory of exactly that duration whose
/// segments end on the target. (Beyond, the rounding of the velocity drifts over the
/// duration: at 1e10 s the segments of the issue's motion end 3.3e-7 off, at 1e11 s 5e-7,
/// at 1e12 s 9e-5, which the end checks' drift floor accepts; see the commit.)
#[test]
fn minimum_duration_in_the_proven_range() {
    let mut next = uniform(0x0bad_5eed_1234_5678);
    let otg = Otg::<1>::new(0.001);
    for k in 0..=7 {
        for c in 0..cases() {
            let mut input = Input::<1>::new([1.0], [2.0], [10.0]);
            if c == 0 {
                // The issue's motion.
                input.current_velocity = [0.3];
                input.current_acceleration = [-0.5];
                input.target_position = [1.0];
                input.target_velocity = [0.2];
                input.target_acceleration = [0.1];
            } else {
                input.current_position = [2.0 * next() - 1.0];
                input.current_velocity = [0.8 * (2.0 * next() - 1.0)];
                input.current_acceleration = [0.5 * (2.0 * next() - 1.0)];
                input.target_position = [2.0 * next() - 1.0];
                input.target_velocity = [0.5 * (2.0 * next() - 1.0)];
                input.target_acceleration = [0.3 * (2.0 * next() - 1.0)];
            }
            let md = 10f64.powi(k) * (1.0 + next());
            input.minimum_duration = Some(md);
            let traj = otg
                .calculate(&input)
                .unwrap_or_else(|e| panic!("{e} for {input:?}"));
            valid_stretched(&input, &traj);
            // (From 100 s on, far above the motion's own time: exactly that.)
            let t = traj.duration();
            assert!(t >= md * (1.0 - 1e-12), "{t} vs {md}");
            assert!(
                k < 2 || (t - md).abs() <= 1e-9 * t,
                "{t} vs {md} for {input:?}"
            );
        }
    }
}
