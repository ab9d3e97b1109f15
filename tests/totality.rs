//! Totality (issue 19): valid inputs on the manifolds that closed-loop use lands on get a
//! valid time-optimal answer, generated on those manifolds directly: states exactly on a
//! limit (v, a or the braking velocity b0 = v + a|a|/(2J) on it, and a few ulps either
//! side), and motions whose magnitudes underflow the solver's powers.
//!
//! `OTG_PROPTEST_CASES=<n>` runs `n` cases per property instead of the default.

mod common;

use common::{Limits, check_trajectory, input1};
use otg::{Input, Otg};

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
