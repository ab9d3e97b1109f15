//! Totality (issue 19): valid inputs on the manifolds that closed-loop use lands on get a
//! valid time-optimal answer, generated on those manifolds directly: states exactly on a
//! limit (v, a or the braking velocity b0 = v + a|a|/(2J) on it, and a few ulps either
//! side), and motions whose magnitudes underflow the solver's powers.
//!
//! `OTG_PROPTEST_CASES=<n>` runs `n` cases per property instead of the default.

mod common;

use common::strategies::{self, fraction, limits, log_uniform};
use common::{Limits, check_trajectory, input1};
use otg::{Input, Otg};
use proptest::prelude::*;

fn solve<const N: usize>(input: &Input<N>) -> Result<f64, String> {
    let traj = Otg::<N>::new(0.001)
        .calculate(input)
        .map_err(|e| format!("error {e:?} for {input:?}"))?;
    check_trajectory(input, &traj).map_err(|e| format!("{e} for {input:?}"))?;
    Ok(traj.duration())
}

fn solve1(input: &Input<1>) -> f64 {
    solve(input).unwrap_or_else(|e| panic!("{e}"))
}

/// Issue 19, item 4: v on the velocity limit and a on the acceleration limit, b0 above
/// the velocity limit: the brake's X.005 chose X.006 by rounding, whose ramp then ended
/// 7e-11 of the limit beyond it. Ruckig 0.19.4's durations.
#[test]
fn on_velocity_and_acceleration_limit() {
    let lim = Limits::symmetric(1.0, 0.001, 1.0);
    for (s, expected) in [(1.0, 2412.8039722542703), (-1.0, 2415.6323951363784)] {
        let t = solve1(&input1(0.0, s, s * 0.001, 1.0, 0.0, 0.0, lim));
        assert!(
            (t - expected).abs() <= 1e-9 * expected,
            "{s}: {t} vs {expected}"
        );
        // Around the limit: the same motion within the rounding of the state.
        for a0 in [0.0009, 0.0011, 0.001f64.next_up(), 0.001f64.next_down()] {
            let t = solve1(&input1(0.0, s, s * a0, 1.0, 0.0, 0.0, lim));
            assert!((t - expected).abs() <= 1e-3 * expected, "{s}, {a0}: {t}");
        }
    }
}

/// Which quantity of the current state is put exactly on a limit.
#[derive(Clone, Copy, Debug)]
enum OnLimit {
    Velocity,
    Acceleration,
    Braking,
    Corner,
}

/// A current state with `which` exactly on the upper (`upper`) or lower limit, the other
/// quantity from fraction `u`, then moved by `ulps` ulps of the quantity on the limit.
fn on_limit(l: &Limits, which: OnLimit, upper: bool, u: f64, ulps: i32) -> (f64, f64) {
    let nudge = |mut x: f64| {
        for _ in 0..ulps.unsigned_abs() {
            x = if ulps > 0 { x.next_up() } else { x.next_down() };
        }
        x
    };
    let (vl, al) = if upper {
        (l.vmax, l.amax)
    } else {
        (l.vmin, l.amin)
    };
    let a_in = strategies::scaled(u, l.amin, l.amax);
    match which {
        OnLimit::Velocity => (nudge(vl), a_in),
        OnLimit::Acceleration => {
            let v = strategies::scaled(u, l.vmin, l.vmax);
            (v, nudge(al))
        }
        OnLimit::Braking => (nudge(vl - a_in * a_in.abs() / (2.0 * l.jmax)), a_in),
        OnLimit::Corner => (nudge(vl), nudge(al)),
    }
}

fn on_limit_kind() -> impl Strategy<Value = OnLimit> {
    prop_oneof![
        Just(OnLimit::Velocity),
        Just(OnLimit::Acceleration),
        Just(OnLimit::Braking),
        Just(OnLimit::Corner),
    ]
}

proptest! {
    #![proptest_config(common::proptest_config(600))]

    /// States on a limit (and a few ulps either side) to a target at rest: no error, a
    /// valid trajectory, and the duration continuous across the limit (the minimum time to
    /// a resting target is continuous in the state; the brake tree's decisions must not
    /// leave a gap between its branches or between it and the inside).
    #[test]
    fn states_on_a_limit(
        l in limits(1e-3, 1e3),
        which in on_limit_kind(),
        upper in any::<bool>(),
        u in fraction(),
        pf in log_uniform(1e-4, 1e4),
        pf_sign in any::<bool>(),
    ) {
        let pf = if pf_sign { pf } else { -pf };
        let mut durations = [0.0; 7];
        for (k, d) in durations.iter_mut().enumerate() {
            let (v0, a0) = on_limit(&l, which, upper, u, k as i32 - 3);
            let input = input1(0.0, v0, a0, pf, 0.0, 0.0, l);
            *d = solve(&input).map_err(TestCaseError::fail)?;
        }
        let on = durations[3];
        for (k, d) in durations.iter().enumerate() {
            prop_assert!(
                (d - on).abs() <= 1e-6 * on.max(1e-300),
                "{which:?} {} ulps: {d} vs {on} on the limit",
                k as i32 - 3
            );
        }
    }

    /// The same states to moving targets: no error and a valid trajectory.
    #[test]
    fn states_on_a_limit_to_moving_targets(
        l in limits(1e-3, 1e3),
        which in on_limit_kind(),
        upper in any::<bool>(),
        u in fraction(),
        ulps in -3i32..=3,
        (uvf, uaf) in (fraction(), fraction()),
        pf in -10.0..10.0f64,
    ) {
        let (v0, a0) = on_limit(&l, which, upper, u, ulps);
        let (vf, af) = strategies::state(&l, uvf, uaf, false);
        let input = input1(0.0, v0, a0, pf * l.vmax * l.vmax / l.amax, vf, af, l);
        solve(&input).map_err(TestCaseError::fail)?;
    }
}
