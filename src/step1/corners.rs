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
