//! Properties over the whole in-limit state space: from any current state inside the limits
//! to any valid target, `calculate` succeeds with a finite, non-negative duration and a
//! trajectory that `common::check_trajectory` accepts (start, end, limits, continuity,
//! `at_time` agreement); unsynchronized DOFs are independent of each other.
//!
//! Case counts: the default keeps the whole file well under a minute in both `cargo test`
//! (debug) and `cargo test --release`. Set `OTG_PROPTEST_CASES=<n>` to run `n` cases per
//! property instead, e.g. `OTG_PROPTEST_CASES=100000 cargo test --release --test properties`.
//! Proptest's own `PROPTEST_RNG_SEED=<u64>` fixes the random seed (a failure prints the
//! shrunk input; failures are not persisted to files).

mod common;

use common::strategies::{self, dof};
use common::{Dof, input_of};
use otg::{Otg, Status};
use proptest::prelude::*;

/// Default number of cases of the main properties.
const DEFAULT_CASES: u32 = 2000;

/// The property for one input: success, a valid trajectory, finite non-negative duration,
/// and the overall duration the largest DOF duration.
fn valid<const N: usize>(input: &otg::Input<N>) -> Result<otg::Trajectory<N>, TestCaseError> {
    let traj = Otg::<N>::new(0.001)
        .calculate(input)
        .map_err(|e| TestCaseError::fail(format!("error {e:?} ({e}) for {input:?}")))?;
    let d = traj.duration();
    prop_assert!(d.is_finite() && d >= 0.0, "duration {d} for {input:?}");
    let max = (0..N)
        .map(|i| traj.dof_duration(i).unwrap_or(f64::NAN))
        .fold(0.0, f64::max);
    prop_assert!(
        max.to_bits() == d.to_bits(),
        "duration {d} is not the largest DOF duration {max}"
    );
    common::check_trajectory(input, &traj)
        .map_err(|e| TestCaseError::fail(format!("{e} for {input:?}")))?;
    Ok(traj)
}

proptest! {
    #![proptest_config(common::proptest_config(DEFAULT_CASES))]

    /// Limits in [1e-2, 1e2], positions up to ±1e3.
    #[test]
    fn one_dof_valid(d in dof(1e-2, 1e2, 1e3)) {
        valid(&input_of(&[d]))?;
    }

    /// Limits in [1e-3, 1e3] (the range of the Ruckig reference data), positions up to ±1e3.
    #[test]
    fn one_dof_valid_wide_limits(d in dof(1e-3, 1e3, 1e3)) {
        valid(&input_of(&[d]))?;
    }

    /// Limits in [0.1, 10] and small positions: short motions, where most profiles are
    /// plateau-free and the quartic families dominate.
    #[test]
    fn one_dof_valid_short_motions(d in dof(0.1, 10.0, 1.0)) {
        valid(&input_of(&[d]))?;
    }
}

proptest! {
    #![proptest_config(common::proptest_config(DEFAULT_CASES / 4))]

    /// Three unsynchronized DOFs: each DOF's profile (hence its duration) is exactly the
    /// one-DOF calculation of that DOF alone, and the trajectory is valid as a whole.
    #[test]
    fn three_dofs_are_independent(
        a in dof(1e-2, 1e2, 1e3),
        b in dof(1e-2, 1e2, 1e3),
        c in dof(1e-2, 1e2, 1e3),
    ) {
        let dofs: [Dof; 3] = [a, b, c];
        let mut input = input_of(&dofs);
        input.synchronization = otg::Synchronization::None;
        let traj = valid(&input)?;
        for (i, d) in dofs.iter().enumerate() {
            let alone = Otg::<1>::new(0.001)
                .calculate(&input_of(&[*d]))
                .map_err(|e| TestCaseError::fail(format!("dof {i} alone: {e}")))?;
            let (d3, d1) = (traj.dof_duration(i), alone.dof_duration(0));
            prop_assert!(
                d3.map(f64::to_bits) == d1.map(f64::to_bits),
                "dof {i}: {d3:?} in the 3-DOF input, {d1:?} alone"
            );
            prop_assert!(traj.profiles()[i] == alone.profiles()[0], "dof {i}: profiles differ");
        }
    }

    /// After the end, `at_time` extrapolates from the target with zero jerk (constant
    /// acceleration), and `step` from a state at the target with zero target velocity and
    /// acceleration is finished at once.
    #[test]
    fn after_the_end(d in dof(1e-2, 1e2, 1e3), extra in strategies::log_uniform(1e-6, 1e3)) {
        let input = input_of(&[d]);
        let traj = valid(&input)?;
        let t = traj.duration() + extra;
        let prof = &traj.profiles()[0];
        let s = prof.at_time(t);
        let e = prof.at_time(traj.duration());
        prop_assert!(e.position == d.pf && e.velocity == d.vf && e.acceleration == d.af);
        let tau = t - traj.duration();
        let p = d.pf + tau * (d.vf + 0.5 * tau * d.af);
        let v = d.vf + tau * d.af;
        let pscale = d.pf.abs() + tau * (d.vf.abs() + 0.5 * tau * d.af.abs());
        prop_assert!((s.position - p).abs() <= 1e-12 * pscale.max(1e-300), "{} vs {p}", s.position);
        prop_assert!((s.velocity - v).abs() <= 1e-12 * (d.vf.abs() + tau * d.af.abs()).max(1e-300));
        prop_assert!(s.acceleration == d.af && s.jerk == 0.0);
        // At rest on the target: finished in the first cycle, staying there.
        let mut rest = input;
        rest.current_position = [d.pf];
        rest.target_position = [d.pf];
        rest.current_velocity = [0.0];
        rest.current_acceleration = [0.0];
        rest.target_velocity = [0.0];
        rest.target_acceleration = [0.0];
        let out = Otg::<1>::new(0.001).step(&rest).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(out.status, Status::Finished);
        prop_assert!(out.duration == 0.0 && out.new_position == [d.pf] && out.new_velocity == [0.0]);
    }
}
