//! Closed-form profiles on the edges of the families, which root searches lose to
//! rounding: the corners (a first or last ramp of zero length), the coast (no jerk at all)
//! and the loop back onto a moving target the state already lies on.

use super::select::{Best, may_reach};
use crate::math::{abs, sqrt_pos};
use crate::problem::Oriented;
use crate::tolerance;

/// The corners of the plateau-free families, in closed form: the profiles whose first or
/// last ramp has zero length, so that the acceleration reaches the target acceleration
/// with the last ramp exactly. They are roots on an interval end of the families above;
/// from a state evaluated on a trajectory (replanning near its end) rounding can move that
/// root a hair outside, where the polynomial route loses it.
///
/// A corner that crosses zero acceleration (ending on the −J ramp into af ≤ 0, or
/// starting on the −J ramp from a0 ≥ 0) is the crossing profile at vp = bf or vp = b0,
/// which [`crossing`](super::crossing::crossing) samples and offers within rounding where it is the lower end of its
/// velocity range, max(b0, bf). The others are offered here, and those two also where the
/// other braking velocity lies above by no more than rounding (the corner then needs a
/// ramp a rounding error below zero, which `Best::offer` clamps).
pub(super) fn corners(o: &Oriented, best: &mut Best<'_>) {
    let (a, am, a0, af, v0, vf) = (o.amax, o.amin, o.a0, o.af, o.v0, o.vf);
    let (b0, bf) = (v0 + 0.5 * a0 * abs(a0), vf - 0.5 * af * abs(af));
    let rounding = tolerance::PLAUSIBLE * (o.vmax - o.vmin).max(abs(v0)).max(abs(vf));
    // Most corners miss the displacement by far: they are not offered then.
    let offer = |best: &mut Best<'_>, t: [f64; 7]| {
        if may_reach(o, &t) {
            let _ = best.offer(o, t);
        }
    };
    if af > 0.0 || (b0 >= bf && b0 - bf <= rounding) {
        // Up, then down to af (no final +J): a1² = (vf − v0) + (a0² + af²)/2.
        // A square a rounding error below zero is a peak of zero (a state on the braking
        // curve of its target, replanned from the last ramp of a trajectory).
        let a1_sq = vf - v0 + 0.5 * (a0 * a0 + af * af);
        let slack = 8.0 * f64::EPSILON * (abs(vf) + abs(v0) + 0.5 * (a0 * a0 + af * af));
        if a1_sq >= -slack {
            let a1 = sqrt_pos(a1_sq);
            offer(best, [a1 - a0, 0.0, a1 - af, 0.0, 0.0, 0.0, 0.0]);
        }
        // Up to the limit, hold, down to af.
        let h1 = (vf - v0 - 0.5 * (a * a - a0 * a0) - 0.5 * (a * a - af * af)) / a;
        offer(best, [a - a0, h1, a - af, 0.0, 0.0, 0.0, 0.0]);
    }
    if a0 < 0.0 || (bf >= b0 && bf - b0 <= rounding) {
        // Down to the minimum, hold, up to af.
        let h2 = (vf - v0 - 0.5 * (a0 * a0 - am * am) - 0.5 * (af * af - am * am)) / am;
        offer(best, [0.0, 0.0, a0 - am, 0.0, 0.0, h2, af - am]);
    }
}

/// The single ramp from a0 to af, where it meets the target velocity (the remainder of any
/// profile on its last ramp, or a target one ramp away), and that ramp with a cruise at zero
/// acceleration before it (from a0 = 0) or after it (onto af = 0), the cruise lasting what
/// the displacement leaves. The ramp's duration comes from the accelerations alone: the
/// corners take their levels from the velocity equation, whose square root amplifies the
/// rounding of vf − v0 (a ramp of 1e-5 s at 44 m/s ended 2 tolerances off the target), and
/// the families near a vanishing lobe lose it to the same rounding. Every orientation holds
/// the ramp: +J in slot 0 or 6, −J in slot 2 or 4, the cruise in slot 3.
pub(super) fn one_ramp(o: &Oriented, best: &mut Best<'_>) {
    let (a0, af, v0, vf) = (o.a0, o.af, o.v0, o.vf);
    let r = af - a0;
    // The ramp's velocity gain, |r|·(a0 + af)/2 for either sign of the jerk.
    let gain = 0.5 * abs(r) * (a0 + af);
    // Relative to the velocities of the motion itself, not to the range: a state within
    // the end tolerance of a target at rest is no ramp away (a ramp of 2e-20 s that leaves
    // v0 = −1e-19 as it is would beat the exact profile).
    let vs = tolerance::PLAUSIBLE * (abs(v0) + abs(vf) + abs(gain));
    if !(abs(v0 + gain - vf) <= vs) {
        return;
    }
    let (t, j) = (abs(r), if r >= 0.0 { 1.0 } else { -1.0 });
    // The ramp after a cruise of `first`, or before one of `last`.
    let ramp = |first: f64, last: f64| {
        let mut t7 = [0.0, 0.0, 0.0, first + last, 0.0, 0.0, 0.0];
        match (r >= 0.0, first > 0.0) {
            (true, true) => t7[6] = t,
            (true, false) => t7[0] = t,
            (false, true) => t7[4] = t,
            (false, false) => t7[2] = t,
        }
        t7
    };
    let (d_ramp, _, _) = crate::profile::integrate(0.0, v0, a0, j, t);
    if t > 0.0 {
        let t7 = ramp(0.0, 0.0);
        if may_reach(o, &t7) {
            let _ = best.offer(o, t7);
        }
    }
    // The cruise, where the acceleration at its level is zero to the pre-check's slack.
    let az = tolerance::PLAUSIBLE * (o.amax - o.amin);
    for (first, level, v) in [(true, a0, v0), (false, af, vf)] {
        if abs(level) <= az && v != 0.0 {
            let h = (o.d - d_ramp) / v;
            if h > 0.0 {
                let t7 = if first { ramp(h, 0.0) } else { ramp(0.0, h) };
                if may_reach(o, &t7) {
                    let _ = best.offer(o, t7);
                }
            }
        }
    }
}

/// The coast: where the state moves at the target's velocity with the target's
/// acceleration zero, and the target lies ahead, holding that velocity until it is reached
/// (no jerk at all). It is the limit of the crossing family as its peak velocity falls to
/// the state's, where that family's ramps shrink below rounding: a state a few ulps of
/// position behind its moving target would otherwise be given a loop of seconds instead
/// of a coast of picoseconds. Mostly far slower than a profile that speeds up, against
/// which it competes as any candidate.
pub(super) fn coast(o: &Oriented, best: &mut Best<'_>) {
    #[allow(clippy::float_cmp)] // exact: only the very velocity of the target coasts onto it
    let on_course = o.a0 == 0.0 && o.af == 0.0 && o.v0 == o.vf && o.v0 > 0.0;
    if on_course && o.d > 0.0 {
        let _ = best.offer(o, [0.0, 0.0, 0.0, o.d / o.v0, 0.0, 0.0, 0.0]);
    }
}

/// The shortest loop that leaves a state lying exactly on a moving target and returns to
/// it (asked for by synchronization: a later arrival). There the resultant of `free_lobes`
/// vanishes identically (displacement 0, equal velocities and accelerations), so it is
/// solved directly: the velocity equation gives the trough a2 = −a1, and the
/// displacement 2a1³ + (4v0 − 2a0²)·a1 = 0 gives a1² = a0² − 2v0.
pub(super) fn loop_back(o: &Oriented, best: &mut Best<'_>) {
    let sq = o.a0 * o.a0 - 2.0 * o.v0;
    if sq > 0.0 {
        let a1 = sqrt_pos(sq);
        let _ = best.offer(o, [a1 - o.a0, 0.0, a1, 0.0, a1, 0.0, a1 + o.a0]);
    }
}
