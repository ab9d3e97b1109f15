//! States beyond the limits (the X.001–X.009 tree): the paper's example, and durations
//! against the committed Ruckig reference data for states beyond the limits.

mod common;

use otg::{Input, Intermediate, Otg, ProfileKind};

/// Kröger (ICRA 2012), eq. 13: from beyond both limits, four intermediate segments, then
/// `PosTrapZeroNegTrap`.
#[test]
fn paper_example() {
    let mut input = common::paper_input();
    input.target_acceleration = [0.0];
    let traj = Otg::<1>::new(0.001)
        .calculate(&input)
        .expect("a trajectory");
    let prof = &traj.profiles()[0];
    assert_eq!(
        prof.intermediate(),
        &[
            Intermediate::NegLin,
            Intermediate::NegLin,
            Intermediate::PosLinHld
        ]
    );
    assert_eq!(prof.kind(), ProfileKind::PosTrapZeroNegTrap);
    let segs = prof.segments();
    assert_eq!(segs.len(), 11);
    assert_eq!(segs[4].duration, 0.0, "the fifth segment has zero length");
    // Ruckig 0.19.4 on the same input (tools/.venv, offline calculate).
    let ruckig = 6.486423611111125;
    assert!(
        (traj.duration() - ruckig).abs() <= 1e-9 * ruckig,
        "{} vs {ruckig}",
        traj.duration()
    );
    check_after_brake(&input, &traj).expect("valid");
}

/// Number of segments each intermediate piece consists of.
fn piece_len(p: Intermediate) -> usize {
    match p {
        Intermediate::NegLin | Intermediate::PosLin => 1,
        Intermediate::PosLinNegLin | Intermediate::PosLinHld => 2,
        Intermediate::PosLinHldNegLin => 3,
        _ => unreachable!("unknown piece"),
    }
}

/// Checks a trajectory from a state beyond the limits: starts at the state, continuous,
/// |jerk| <= J throughout, ends exactly at the target; after the intermediate segments the
/// state satisfies eqs. 10 and 11 and never leaves the limits again.
pub fn check_after_brake(input: &Input<1>, traj: &otg::Trajectory<1>) -> Result<(), String> {
    let prof = &traj.profiles()[0];
    let vmax = input.max_velocity[0];
    let vmin = input.min_velocity.map_or(-vmax, |m| m[0]);
    let amax = input.max_acceleration[0];
    let amin = input.min_acceleration.map_or(-amax, |m| m[0]);
    let j = input.max_jerk[0];
    let n_brake: usize = prof.intermediate().iter().map(|&p| piece_len(p)).sum();
    let segs = prof.segments();
    if n_brake > 5 || segs.len() < n_brake {
        return Err(format!(
            "bad intermediate structure {:?}",
            prof.intermediate()
        ));
    }
    let s0 = prof.at_time(0.0);
    if s0.position != input.current_position[0]
        || s0.velocity != input.current_velocity[0]
        || s0.acceleration != input.current_acceleration[0]
    {
        return Err("does not start at the current state".into());
    }
    let vs = (vmax - vmin).max(input.current_velocity[0].abs());
    let as_ = (amax - amin).max(input.current_acceleration[0].abs());
    // Rounding scale: the largest velocity and acceleration the trajectory passes through
    // (a brake from far beyond the limits swings far; f64 keeps 1e-16 of that).
    let vs = segs.iter().fold(vs, |m, s| m.max(s.velocity.abs()));
    let as_ = segs.iter().fold(as_, |m, s| m.max(s.acceleration.abs()));
    let (mut p, mut v, mut a) = (segs[0].position, segs[0].velocity, segs[0].acceleration);
    let mut pscale: f64 = input.target_position[0].abs().max(p.abs());
    for (k, s) in segs.iter().enumerate() {
        if s.duration.is_nan() || s.duration < 0.0 || s.jerk.abs() > j * (1.0 + 1e-12) {
            return Err(format!(
                "segment {k}: duration {} jerk {}",
                s.duration, s.jerk
            ));
        }
        let t = s.duration;
        pscale = pscale.max(
            s.position.abs()
                + t * (s.velocity.abs() + t * (0.5 * s.acceleration.abs() + t * j / 6.0)),
        );
        if (s.position - p).abs() > 1e-12 * pscale
            || (s.velocity - v).abs() > 1e-12 * vs
            || (s.acceleration - a).abs() > 1e-12 * as_
        {
            return Err(format!("segment {k}: discontinuity"));
        }
        if k == n_brake {
            // eqs. 10 and 11 at the start of the basic profile
            let b = s.velocity + s.acceleration * s.acceleration.abs() / (2.0 * j);
            let tol_v = 1e-9 * (vmax - vmin);
            let tol_a = 1e-9 * (amax - amin);
            if s.velocity > vmax + tol_v
                || s.velocity < vmin - tol_v
                || s.acceleration > amax + tol_a
                || s.acceleration < amin - tol_a
                || b > vmax + tol_v
                || b < vmin - tol_v
            {
                return Err(format!(
                    "after the intermediate segments the state ({}, {}) violates eq. 10/11",
                    s.velocity, s.acceleration
                ));
            }
        }
        if k >= n_brake {
            let a_end = s.acceleration + s.jerk * t;
            let tol_v = 1e-9 * (vmax - vmin);
            let tol_a = 1e-9 * (amax - amin);
            if a_end > amax + tol_a || a_end < amin - tol_a {
                return Err(format!("segment {k}: acceleration {a_end} beyond limits"));
            }
            let v_end = s.velocity + t * (s.acceleration + 0.5 * t * s.jerk);
            let mut vext = v_end;
            if s.jerk != 0.0 && (s.acceleration < 0.0) != (a_end < 0.0) {
                vext = s.velocity - s.acceleration * s.acceleration / (2.0 * s.jerk);
            }
            for vv in [v_end, vext] {
                if vv > vmax + tol_v || vv < vmin - tol_v {
                    return Err(format!("segment {k}: velocity {vv} beyond limits"));
                }
            }
        }
        p = s.position + t * (s.velocity + t * (0.5 * s.acceleration + t * s.jerk / 6.0));
        v = s.velocity + t * (s.acceleration + 0.5 * t * s.jerk);
        a = s.acceleration + t * s.jerk;
    }
    let (pf, vf, af) = (
        input.target_position[0],
        input.target_velocity[0],
        input.target_acceleration[0],
    );
    if (p - pf).abs() > 1e-8 * pscale || (v - vf).abs() > 1e-9 * vs || (a - af).abs() > 1e-9 * as_ {
        return Err(format!(
            "ends at ({p}, {v}, {a}), target ({pf}, {vf}, {af})"
        ));
    }
    let e = prof.at_time(prof.duration());
    if e.position != pf || e.velocity != vf || e.acceleration != af {
        return Err("end state is not exactly the target".into());
    }
    Ok(())
}

#[test]
fn durations_equal_ruckig_beyond_limits() {
    let cases = common::read_reference(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/reference_beyond_1dof.csv"
    ));
    assert!(cases.len() >= 5_000);
    let otg = Otg::<1>::new(0.001);
    let (mut failures, mut ruckig_failed, mut ruckig_slower) = (Vec::new(), 0, 0);
    let mut worst: f64 = 0.0;
    for c in &cases {
        let traj = match otg.calculate(&c.input) {
            Err(e) => {
                failures.push(format!("case {} ({}): error {e}", c.id, c.kind));
                continue;
            }
            Ok(t) => t,
        };
        if let Err(e) = check_after_brake(&c.input, &traj) {
            failures.push(format!("case {} ({}): invalid: {e}", c.id, c.kind));
            continue;
        }
        let Some(d) = c.duration else {
            ruckig_failed += 1;
            continue;
        };
        let ours = traj.duration();
        let rel = (ours - d).abs() / d.max(1e-300);
        if ours < d && rel > 1e-9 {
            // Ours is shorter and has been checked valid above. Two classes are known:
            // long trajectories where Ruckig's duration is off by a few 1e-9 (case 4152:
            // every piece is rational, and exact arithmetic gives our duration to the last
            // digit), and narrow velocity bands where the tree's PosLinNegLin lands on the
            // opposite velocity limit while Ruckig brakes to the near one first.
            ruckig_slower += 1;
            continue;
        }
        worst = worst.max(rel);
        if rel > 1e-9 {
            failures.push(format!(
                "case {} ({}): ours {ours} vs ruckig {d} (rel {rel:e}) {:?} {}",
                c.id,
                c.kind,
                traj.profiles()[0].intermediate(),
                traj.profiles()[0].kind()
            ));
        }
    }
    println!(
        "{} cases: {ruckig_failed} where ruckig failed (ours valid), {ruckig_slower} where ours is shorter (valid), worst relative difference elsewhere {worst:e}",
        cases.len()
    );
    assert!(
        ruckig_failed > 0,
        "the reference data should record Ruckig's failures"
    );
    assert!(
        ruckig_slower * 100 < cases.len(),
        "too many cases where ours differs: {ruckig_slower}"
    );
    common::report(&failures, cases.len(), 20);
}

mod properties {
    //! Property tests over states beyond the limits: velocity and acceleration up to 100×
    //! their limits, both signs, every combination, plus the inevitable-overshoot states of
    //! eq. 9. `OTG_PROPTEST_CASES` scales the case count (default 2000).
    use super::check_after_brake;
    use otg::{Input, Otg};
    use proptest::prelude::*;

    fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
        (lo.ln()..hi.ln()).prop_map(f64::exp)
    }

    /// (v0, a0) as multiples of the limits: beyond in v, in a, in both, or inside but with an
    /// inevitable overshoot (eq. 9).
    fn beyond_state() -> impl Strategy<Value = (u8, f64, f64, f64)> {
        (0u8..4, -1.0f64..1.0, -1.0f64..1.0, 1.0f64..100.0)
    }

    fn build(kind: u8, x: f64, y: f64, factor: f64, vmax: f64, amax: f64, jmax: f64) -> (f64, f64) {
        let sign = |s: f64| if s < 0.0 { -1.0 } else { 1.0 };
        match kind {
            0 => (sign(x) * vmax * factor.max(1.0 + 1e-6), y * amax),
            1 => (x * vmax, sign(y) * amax * factor.max(1.0 + 1e-6)),
            2 => (x * vmax * factor, y * amax * factor),
            _ => {
                // Inside in v and a, braking velocity beyond: a·|a|/(2J) pushes past vmax.
                let a = sign(y) * amax * (0.2 + 0.8 * y.abs());
                let b_excess = a * a / (2.0 * jmax);
                let v = sign(y) * (vmax - b_excess * x.abs().max(0.01) * 0.99).clamp(-vmax, vmax);
                (v, a)
            }
        }
    }

    proptest! {
        #![proptest_config(crate::common::proptest_config(2000))]

        #[test]
        fn every_state_beyond_the_limits_gets_a_valid_trajectory(
            (kind, x, y, factor) in beyond_state(),
            vmax in log_uniform(0.1, 10.0),
            amax in log_uniform(0.1, 10.0),
            jmax in log_uniform(0.1, 100.0),
            p0 in -10.0f64..10.0,
            pf in -10.0f64..10.0,
            vf_frac in -1.0f64..1.0,
            af_frac in -1.0f64..1.0,
            target_type in 0u8..3,
        ) {
            let (v0, a0) = build(kind, x, y, factor, vmax, amax, jmax);
            // A valid target of Type III, IV or V: arriving with af must not need a velocity
            // beyond the limit (vf ∓ af²/(2J) within ±vmax).
            let vf = if target_type == 0 { 0.0 } else { vf_frac * vmax };
            let af_room = if af_frac > 0.0 { (2.0 * jmax * (vmax + vf)).sqrt() } else { (2.0 * jmax * (vmax - vf)).sqrt() };
            let af = if target_type == 2 { af_frac * amax.min(af_room) * 0.999 } else { 0.0 };
            let mut input = Input::<1>::new([vmax], [amax], [jmax]);
            input.current_position = [p0];
            input.current_velocity = [v0];
            input.current_acceleration = [a0];
            input.target_position = [pf];
            input.target_velocity = [vf];
            input.target_acceleration = [af];
            let traj = Otg::<1>::new(0.001).calculate(&input).map_err(|e| TestCaseError::fail(format!("{e}")))?;
            prop_assert!(traj.duration().is_finite() && traj.duration() >= 0.0);
            check_after_brake(&input, &traj).map_err(TestCaseError::fail)?;
        }
    }
}
