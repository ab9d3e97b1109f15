//! Closed-form profiles on the edges of the families, which root searches lose to
//! rounding: the corners (a first or last ramp of zero length), the coast (no jerk at all)
//! and the loop back onto a moving target the state already lies on.

use super::super::R;
use super::super::math::{abs, sqrt_pos};
use super::super::problem::Oriented;
use super::super::tolerance;
use super::select::{Best, clearly_negative, may_reach};
use super::shape::PATTERN;
use crate::float::sealed::Elementary as _;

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
/// ramp a rounding error below zero, which `Best::offer` clamps). From states fast beyond
/// [`tolerance::FAST_STATE`] the crossing's variable cannot resolve the holds among them
/// (`crossing::coarse`: a hold from a0 > 0 at 3.5e7 lobe velocities was answered by a
/// loop of hours), and both holds are offered from every fast state.
pub(super) fn corners(o: &Oriented, best: &mut Best<'_>) {
    let (a, am, a0, af, v0, vf) = (o.amax, o.amin, o.a0, o.af, o.v0, o.vf);
    let (b0, bf) = (v0 + 0.5 * a0 * abs(a0), vf - 0.5 * af * abs(af));
    let rounding = tolerance::PLAUSIBLE * (o.vmax - o.vmin).fmax(abs(v0)).fmax(abs(vf));
    // Most corners miss the displacement by far: they are not offered then. A hold `k`
    // is refined on the position first (`on_position`), where the corner has no negative
    // segment and may still win.
    let offer = |best: &mut Best<'_>, t: [R; 7], hold: Option<usize>| {
        if clearly_negative(&t) || !best.may_win(t.iter().sum()) {
            return;
        }
        let t = hold.map_or(t, |k| on_position(o, t, k));
        if may_reach(o, &t) {
            let _ = best.offer(o, t);
        }
    };
    let up = af > 0.0 || (b0 >= bf && b0 - bf <= rounding);
    let down = a0 < 0.0 || (bf >= b0 && bf - b0 <= rounding);
    if up {
        // Up, then down to af (no final +J): a1² = (vf − v0) + (a0² + af²)/2.
        // A square a rounding error below zero is a peak of zero (a state on the braking
        // curve of its target, replanned from the last ramp of a trajectory).
        let a1_sq = o.dv + 0.5 * (a0 * a0 + af * af);
        let slack = 8.0 * R::EPSILON * (abs(vf) + abs(v0) + 0.5 * (a0 * a0 + af * af));
        if a1_sq >= -slack {
            let a1 = sqrt_pos(a1_sq);
            offer(best, [a1 - a0, 0.0, a1 - af, 0.0, 0.0, 0.0, 0.0], None);
        }
    }
    let fast = is_fast(o);
    if up || fast {
        // Up to the limit, hold, down to af.
        let h1 = (o.dv - 0.5 * (a * a - a0 * a0) - 0.5 * (a * a - af * af)) / a;
        offer(best, [a - a0, h1, a - af, 0.0, 0.0, 0.0, 0.0], Some(1));
    }
    if down || fast {
        // Down to the minimum, hold, up to af.
        let h2 = (o.dv - 0.5 * (a0 * a0 - am * am) - 0.5 * (af * af - am * am)) / am;
        offer(best, [0.0, 0.0, a0 - am, 0.0, 0.0, h2, af - am], Some(5));
    }
}

/// The corner `t` with its hold `k` (at a limit, its duration from the velocity equation)
/// refined by one Newton step on the end position, from states fast beyond
/// [`tolerance::FAST_STATE`]: there the rounding of vf − v0 in the hold's duration, times
/// |v|, puts the end off the target (see [`two_ramps`]). A step beyond the pre-check's slack
/// is no rounding, and leaves `t` as it is.
fn on_position(o: &Oriented, mut t: [R; 7], k: usize) -> [R; 7] {
    if !is_fast(o) {
        return t;
    }
    // The end position, and its slope in the hold's duration: the velocity at the hold's
    // end plus its acceleration times the time after it.
    let (mut p, mut v, mut a) = (0.0, o.v0, o.a0);
    let (mut slope, mut after) = (0.0, 0.0);
    for (i, (&ti, &j)) in t.iter().zip(PATTERN.iter()).enumerate() {
        let ti = ti.fmax(0.0);
        (p, v, a) = super::super::profile::integrate(p, v, a, j, ti);
        if i == k {
            slope = v;
        } else if i > k {
            after += ti;
        }
    }
    let hold_a = if k == 1 { o.amax } else { o.amin };
    slope += hold_a * after;
    let step = (p - o.d) / slope;
    if let Some(h) = t.get_mut(k)
        && abs(step) <= tolerance::PLAUSIBLE * (1.0 + abs(*h))
    {
        *h -= step;
    }
    t
}

/// Whether the state or the target is fast beyond [`tolerance::FAST_STATE`].
fn is_fast(o: &Oriented) -> bool {
    let spread = 0.5 * (o.a0 * o.a0 + o.af * o.af);
    abs(o.v0).fmax(abs(o.vf)) > tolerance::FAST_STATE * (1.0 + spread)
}

/// The single ramp from a0 to af, where it meets the target velocity (the remainder of any
/// profile on its last ramp, or a target one ramp away), and that ramp with a cruise at zero
/// acceleration before it (from a0 = 0) or after it (onto af = 0), the cruise lasting what
/// the displacement leaves. The ramp's duration comes from the accelerations alone: the
/// corners take their levels from the velocity equation, whose square root amplifies the
/// rounding of vf − v0 (a ramp of 1e-5 s at 44 m/s ended 2 tolerances off the target), and
/// the families near a vanishing lobe lose it to the same rounding. Every orientation holds
/// the ramp: +J in slot 0 or 6, −J in slot 2 or 4, the cruise in slot 3.
///
/// Returns whether the ramp alone was taken as the best, on the target within the end
/// tolerances: it is then the minimum (no profile changes the acceleration from a0 to af
/// faster than at full jerk, in |af − a0|/J), and the cruises, longer, are not offered
/// (unless every extremal is collected).
pub(super) fn one_ramp(o: &Oriented, best: &mut Best<'_>) -> bool {
    let (a0, af, v0, vf) = (o.a0, o.af, o.v0, o.vf);
    if !ramp_meets_velocity(o) {
        return false;
    }
    let r = af - a0;
    if r == 0.0 && hold_alone(o, best) {
        return true;
    }
    let (t, j) = (abs(r), if r >= 0.0 { 1.0 } else { -1.0 });
    // The ramp of `t` after a cruise of `first`, or before one of `last`.
    let ramp = |t: R, first: R, last: R| {
        let mut t7 = [0.0, 0.0, 0.0, first + last, 0.0, 0.0, 0.0];
        match (r >= 0.0, first > 0.0) {
            (true, true) => t7[6] = t,
            (true, false) => t7[0] = t,
            (false, true) => t7[4] = t,
            (false, false) => t7[2] = t,
        }
        t7
    };
    let (d_ramp, _, _) = super::super::profile::integrate(0.0, v0, a0, j, t);
    let mut alone = false;
    if t > 0.0 {
        alone = offer_ramp(o, best, (t, j), || d_ramp, |t| ramp(t, 0.0, 0.0));
        // (Collecting every extremal, the cruises are extremals too.)
        if alone && best.all.is_none() {
            return true;
        }
    }
    // The cruise, where the acceleration at its level is zero to the pre-check's slack.
    let az = tolerance::PLAUSIBLE * (o.amax - o.amin);
    for (first, level, v) in [(true, a0, v0), (false, af, vf)] {
        if abs(level) <= az && v != 0.0 {
            let h = (o.d - d_ramp) / v;
            if h > 0.0 {
                let t7 = if first {
                    ramp(t, h, 0.0)
                } else {
                    ramp(t, 0.0, h)
                };
                if may_reach(o, &t7) {
                    let _ = best.offer(o, t7);
                }
            }
        }
    }
    alone
}

/// The ramp's duration `t` (jerk `j`, displacement `d_ramp`) moved by one Newton step onto
/// the target position, where that step is rounding (within the pre-check's slack of `t`):
/// the difference af − a0 of large accelerations keeps only a few digits of a short ramp
/// (a ramp of 1.2e-7 s between accelerations of 1.18 lost 2e-8 of its duration, and at
/// 1.8 m/s 20 tolerances of the target position), which the end position recovers.
fn ramp_on_position(o: &Oriented, t: R, j: R, d_ramp: R) -> Option<R> {
    let v_end = o.v0 + t * (o.a0 + 0.5 * j * t);
    let step = (o.d - d_ramp) / v_end;
    (abs(step) <= tolerance::PLAUSIBLE * t && step != 0.0).then_some(t + step)
}

/// The hold alone, from a0 = af on an acceleration limit to the target velocity and
/// position (the remainder of a profile on its acceleration plateau, a trapezoid's top):
/// whether it was taken as the best, precise or within the end tolerances (it is then the
/// minimum: the velocity changes no faster than at the limit; see `Best::proven`). Its
/// duration comes from the velocities, then one Newton step on the position, as
/// [`ramp_on_position`].
#[allow(clippy::float_cmp)] // exact: a state on the limit, held there
fn hold_alone(o: &Oriented, best: &mut Best<'_>) -> bool {
    let slot = if o.a0 == o.amax {
        1
    } else if o.a0 == o.amin {
        5
    } else {
        return false;
    };
    let h = o.dv / o.a0;
    if !(h > 0.0) {
        return false;
    }
    let v_end = o.v0 + o.a0 * h;
    let step = (o.d - h * (o.v0 + 0.5 * o.a0 * h)) / v_end;
    let h = if abs(step) <= tolerance::PLAUSIBLE * h {
        h + step
    } else {
        h
    };
    let mut t7 = [0.0; 7];
    if let Some(x) = t7.get_mut(slot) {
        *x = h;
    }
    let tier = may_reach(o, &t7).then(|| best.offer_tier(o, t7)).flatten();
    best.take_minimum(tier)
}

/// Whether the single ramp from a0 to af ends at the target velocity (to the pre-check's
/// slack): the first test of [`one_ramp`].
fn ramp_meets_velocity(o: &Oriented) -> bool {
    let r = o.af - o.a0;
    // The ramp's velocity gain, |r|·(a0 + af)/2 for either sign of the jerk.
    let gain = 0.5 * abs(r) * (o.a0 + o.af);
    // Relative to the velocities of the motion itself, not to the range: a state within
    // the end tolerance of a target at rest is no ramp away (a ramp of 2e-20 s that leaves
    // v0 = −1e-19 as it is would beat the exact profile).
    let vs = tolerance::PLAUSIBLE * (abs(o.v0) + abs(o.vf) + abs(gain));
    abs(gain - o.dv) <= vs
}

/// The single ramp of [`one_ramp`] alone, offered first where synchronization may not need
/// the extremals (`step1::min_time_all_or_decided`), unless it lasts less than `floor`
/// \[s\]: whether it was taken as the best (see [`offer_ramp`]).
pub(super) fn ramp_alone(o: &Oriented, best: &mut Best<'_>, floor: R) -> bool {
    let r = o.af - o.a0;
    if !(r != 0.0) || !(abs(r) * best.units.t >= floor) || !ramp_meets_velocity(o) {
        return false;
    }
    // (+J in slot 0, −J in slot 2: the ramp that `one_ramp` offers without a cruise.)
    let ramp = |t: R| {
        if r > 0.0 {
            [t, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        } else {
            [0.0, 0.0, t, 0.0, 0.0, 0.0, 0.0]
        }
    };
    let (t, j) = (abs(r), if r > 0.0 { 1.0 } else { -1.0 });
    let d_ramp = || super::super::profile::integrate(0.0, o.v0, o.a0, j, t).0;
    offer_ramp(o, best, (t, j), d_ramp, ramp)
}

/// Offers the ramp of duration `t` and jerk `j` (its profile `t7_of(t)`), and where that
/// is not taken as precise, the ramp refined on the position ([`ramp_on_position`], from
/// its displacement `d_ramp()`): whether either was taken as the best, precise or within
/// the end tolerances (then proven: `Best::proven`).
fn offer_ramp(
    o: &Oriented,
    best: &mut Best<'_>,
    (t, j): (R, R),
    d_ramp: impl FnOnce() -> R,
    t7_of: impl Fn(R) -> [R; 7],
) -> bool {
    let mut offer = |t7: [R; 7]| {
        if may_reach(o, &t7) {
            best.offer_tier(o, t7)
        } else {
            None
        }
    };
    let first = offer(t7_of(t));
    if first == Some(true) {
        return true;
    }
    let refined = ramp_on_position(o, t, j, d_ramp()).and_then(|t| offer(t7_of(t)));
    if refined == Some(true) {
        return true;
    }
    // Merely tolerable, the ramp is still the minimum.
    best.take_minimum(refined.or(first))
}

/// The two-ramp profiles (+J to a peak a1, −J to af; or −J to a trough a2, +J to af), both
/// roots of their level from the velocity equation (a1² = vf − v0 + (a0² + af²)/2, or
/// a2² = (a0² + af²)/2 − (vf − v0)), each refined by one Newton step on the end position:
/// the remainder of a profile on its last two ramps, or a target two ramps away. The
/// families hold them as their corners where a ramp vanishes, and lose them to rounding:
/// from states fast beyond [`tolerance::FAST_STATE`] the level from the velocity alone
/// misses the position by the rounding of vf − v0 times |v|, which `free_lobes` magnifies
/// (it pairs its levels through the velocity equation's square root); from slow states its
/// corner root can miss the end acceleration by tens of tolerances, and its polish cannot
/// keep a ramp at zero length. Each is the other orientation's too (a peak there is a
/// trough here), and offered as one ramp across zero acceleration: the crossing family
/// holds it split there, at a zero-length cruise whose start the build snaps onto zero,
/// a rounding off the ramp's end in states fast against their lobes.
pub(super) fn two_ramps(o: &Oriented, best: &mut Best<'_>) {
    let (a0, af, v0, d) = (o.a0, o.af, o.v0, o.d);
    let spread = 0.5 * (a0 * a0 + af * af);
    let dv = o.dv;
    let slack = tolerance::ROOT_INTERVAL * (o.amax - o.amin);
    // j = 1: peak, segments 0 and 2; j = −1: trough, segments 4 and 6. With the level
    // x, the ramps last t1 = j(x − a0) and t2 = j(x − af), T = t1 + t2, and the end
    // position is v0·T + a0·T²/2 + j(T³/6 − t2³/3), whose slope in x is
    // j·(2v0 + 2a0·T + jT² − j·t2²).
    for j in [1.0, -1.0] {
        let sq = j * dv + spread;
        if !(sq >= 0.0) {
            continue;
        }
        let root = sqrt_pos(sq);
        for mut x in [root, -root] {
            // The level must lie beyond both ends' accelerations, within the limits, and
            // the profile may still win.
            let (t1, t2) = (j * (x - a0), j * (x - af));
            let tt = t1 + t2;
            let inside = j * x >= (j * a0).fmax(j * af) - slack
                && x <= o.amax + slack
                && x >= o.amin - slack;
            if !(inside && best.may_win(tt)) {
                continue;
            }
            // One step: the level is off by the rounding of vf − v0, and the step leaves
            // the square of that.
            let p = v0 * tt + a0 * 0.5 * tt * tt + j * (tt * tt * tt / 6.0 - t2 * t2 * t2 / 3.0);
            let slope = j * (2.0 * v0 + 2.0 * a0 * tt + j * tt * tt - j * t2 * t2);
            // A step beyond the pre-check's slack is no rounding but another motion's
            // level (it would trade the position's error for the velocity's), unless the
            // level already ends within the ulps of the positions that the end check
            // accepts: a displacement of a few ulps, known to no better than that.
            let step = (p - d) / slope;
            if abs(step) <= tolerance::PLAUSIBLE * (1.0 + abs(x)) {
                x -= step;
            } else if !(abs(p - d) <= tolerance::POSITION_ULPS * R::EPSILON * o.p_abs) {
                continue;
            }
            let (t1, t2) = (j * (x - a0), j * (x - af));
            let t7 = if j > 0.0 {
                [t1, 0.0, t2, 0.0, 0.0, 0.0, 0.0]
            } else {
                [0.0, 0.0, 0.0, 0.0, t1, 0.0, t2]
            };
            if may_reach(o, &t7) {
                let _ = best.offer(o, t7);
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
