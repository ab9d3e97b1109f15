//! Every returned trajectory lands (issue 19, item 3): its last segment, integrated here and
//! not read from the snapped `end_state`, ends within 1e-8 of the motion's extent of the
//! target position and within 1e-8 of the velocity range of the target velocity. Where
//! `f64` cannot resolve a motion stretched over a very long time (by `minimum_duration`,
//! whole cycles of a long cycle time, or a slower DOF), the calculation says so
//! (`Error::BeyondPrecision`) instead of returning a hidden jump, and `step` falls back.
//! `OTG_PROPTEST_CASES` sets the number of random cases (default 300 per test).

mod common;

use common::Dof;
use common::strategies::{dof, log_uniform};
use otg::{DurationDiscretization, Error, Input, Otg, Trajectory};
use proptest::prelude::*;

/// The promise: DOF `i`'s last segment, integrated here, ends on its target within 1e-8
/// of the distance the motion covers plus 1e-11 of the largest |position| (the rounding a
/// state carries) and 80 ulp of it, and the velocity within 1e-8 of the velocity range.
fn lands<const N: usize>(input: &Input<N>, traj: &Trajectory<N>, i: usize) -> Result<(), String> {
    let prof = &traj.profiles()[i];
    let Some(last) = prof.segments().last() else {
        return Ok(());
    };
    let t = last.duration;
    let p =
        last.position + t * (last.velocity + t * (0.5 * last.acceleration + t * last.jerk / 6.0));
    let v = last.velocity + t * (last.acceleration + 0.5 * t * last.jerk);
    let (pf, vf) = (input.target_position[i], input.target_velocity[i]);
    let mut travel = 0.0;
    let mut pabs = pf.abs().max(p.abs());
    for s in prof.segments() {
        let t = s.duration;
        travel +=
            t * (s.velocity.abs() + t * (0.5 * s.acceleration.abs() + t * s.jerk.abs() / 6.0));
        pabs = pabs.max(s.position.abs());
    }
    let ptol = 1e-8 * travel + 1e-11 * pabs + 80.0 * (f64::EPSILON * pabs).max(f64::from_bits(1));
    let vmax = input.max_velocity[i];
    let vrange = (vmax - input.min_velocity.map_or(-vmax, |m| m[i])).max(vf.abs());
    if (p - pf).abs() <= ptol && (v - vf).abs() <= 1e-8 * vrange {
        Ok(())
    } else {
        Err(format!(
            "dof {i}: the last segment ends at ({p:e}, {v:e}), target ({pf:e}, {vf:e}), \
             travel {travel:e}, for {input:?}"
        ))
    }
}

/// A calculation either lands on every DOF's target with a valid trajectory, or is
/// `BeyondPrecision`; a step on the same input never fails. Returns whether it landed.
fn landed_or_refused<const N: usize>(input: &Input<N>, cycle: f64) -> Result<bool, String> {
    match Otg::<N>::new(cycle).calculate(input) {
        Ok(traj) => {
            common::check_trajectory(input, &traj)?;
            for i in (0..N).filter(|&i| input.enabled[i]) {
                lands(input, &traj, i)?;
            }
            Ok(true)
        }
        Err(Error::BeyondPrecision { .. }) => {
            let out = Otg::<N>::new(cycle).step(input);
            match out {
                Ok(out) if out.fallback.is_some() => Ok(false),
                other => Err(format!("step after BeyondPrecision: {other:?}")),
            }
        }
        Err(e) => Err(format!("{e} for {input:?}")),
    }
}

fn input_of<const N: usize>(dofs: &[Dof; N]) -> Input<N> {
    common::input_of(dofs)
}

/// The reproducers of issue 19, class 5: a state stretched by `minimum_duration` up to
/// 1e12 s (its last segment ended 5e-7 off at 1e11, 9e-5 at 1e12), and 3 DOFs stretched
/// by one with a velocity of 1e12 (its segments ended at −1.39e7 instead of 0.7 and 0.4).
#[test]
fn issue_reproducers_land() {
    let mut input = Input::<1>::new([1.0], [2.0], [10.0]);
    input.current_velocity = [0.3];
    input.current_acceleration = [-0.5];
    input.target_position = [1.0];
    input.target_velocity = [0.2];
    input.target_acceleration = [0.1];
    for exp in 0..=12 {
        input.minimum_duration = Some(10f64.powi(exp));
        let traj = Otg::<1>::new(0.001)
            .calculate(&input)
            .unwrap_or_else(|e| panic!("1e{exp}: {e}"));
        assert!(traj.duration() >= 10f64.powi(exp) * (1.0 - 1e-15));
        lands(&input, &traj, 0).unwrap_or_else(|e| panic!("1e{exp}: {e}"));
    }
    let mut input = Input::<3>::new([1.0; 3], [2.0; 3], [10.0; 3]);
    input.current_position = [0.0, 0.7, 0.4];
    input.current_velocity = [1e12, 0.3, 0.3];
    input.current_acceleration = [-0.5; 3];
    input.target_position = [1.0, 0.7, 0.4];
    input.target_velocity = [0.2; 3];
    input.target_acceleration = [0.1; 3];
    assert!(landed_or_refused(&input, 0.001).unwrap_or_else(|e| panic!("{e}")));
}

/// Whole cycles of the largest cycle times: a short motion stretched to one cycle of up to
/// 1e12 s lands (its creep closed its drift of up to 1e-5).
#[test]
fn long_cycles_land() {
    let mut input = Input::<2>::new([1.0, 2.0], [2.0, 3.0], [10.0, 20.0]);
    input.current_velocity = [0.1, -0.2];
    input.target_position = [1.0, -1.0];
    input.target_velocity = [0.5, 0.0];
    input.target_acceleration = [0.5, 0.0];
    input.duration_discretization = DurationDiscretization::Discrete;
    for exp in 0..=12 {
        assert!(
            landed_or_refused(&input, 10f64.powi(exp)).unwrap_or_else(|e| panic!("1e{exp}: {e}")),
            "cycle 1e{exp} s refused"
        );
    }
}

proptest! {
    #![proptest_config(common::proptest_config(300))]

    /// One DOF (inside its limits) stretched by `minimum_duration` to 1–1e12 of its own
    /// time unit amax/jmax: it lands.
    #[test]
    fn stretched_dof_lands(d in dof(1e-3, 1e3, 1e3), stretch in log_uniform(1.0, 1e12)) {
        let mut input = input_of(&[d]);
        let unit = d.lim.amax.min(-d.lim.amin) / d.lim.jmax;
        input.minimum_duration = Some((stretch * unit).min(1e12));
        // (Every creep of one DOF stretched this far closes its drift: none is refused.)
        let landed = landed_or_refused(&input, 0.001).map_err(TestCaseError::fail)?;
        prop_assert!(landed, "refused: {:?}", input);
    }

    /// A DOF synchronized to a slower one whose limits are 1e-3..1e-9 of its own, so stretched
/// by up to 1e9.
    #[test]
    fn dof_stretched_by_a_slow_one_lands(
        fast in dof(1e-2, 1e2, 10.0),
        slow in dof(1e-2, 1e2, 10.0),
        scale in log_uniform(1e-9, 1e-3),
    ) {
        // (A power of two: the scaled DOF is exactly as valid as the one generated.)
        let scale = 2f64.powi(scale.log2().round() as i32);
        let mut slow = slow;
        slow.lim.vmax *= scale;
        slow.lim.vmin *= scale;
        slow.lim.amax *= scale;
        slow.lim.amin *= scale;
        slow.lim.jmax *= scale;
        slow.v0 *= scale;
        slow.a0 *= scale;
        slow.vf *= scale;
        slow.af *= scale;
        let input = input_of(&[fast, slow]);
        // (Limits scaled below `MIN_LIMIT` are another test's business.)
        let rejected = Otg::<2>::new(0.001).calculate(&input);
        prop_assume!(!matches!(rejected, Err(Error::MagnitudeOutOfRange { .. })));
        landed_or_refused(&input, 0.001).map_err(TestCaseError::fail)?;
    }
}
