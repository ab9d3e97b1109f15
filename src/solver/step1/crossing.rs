//! The profiles whose acceleration crosses zero once between its lobes, every family held
//! or not (`PosTriNegTri`, `PosTrapNegTri`, `PosTriNegTrap`, `PosTrapNegTrap` with peak
//! a1 ≥ 0 ≥ trough a2), as one equation D(vp) = d in the velocity vp at the crossing; and
//! the plateau families (`…Zero…`), which reach the velocity limit: the same rise and fall
//! at vp = V with a cruise between.

use super::super::R;
use super::super::math::{abs, sort, sqrt_pos};
use super::super::problem::Oriented;
use super::super::roots::{self};
use super::super::tolerance;
use super::polish::{Affine, polish};
use super::select::{Best, Trust};
use crate::bounds::CROSSING_SAMPLES;
use crate::float::sealed::Elementary as _;

/// The plateau family: rise to (V, 0), cruise, fall to (vf, af); closed form: the
/// profile [`through_peak`] gives at vp = V, with the cruise that covers the rest of the
/// displacement ([`peak_travel`] covers the ramps).
pub(super) fn plateau(top: &Sample) -> [R; 7] {
    let mut t = top.t;
    t[3] = -top.r / top.vp;
    t
}

/// The crossing profile of one velocity vp ([`through_peak`]): its durations, its
/// displacement less the target's, `r`, and the slope of `r` in vp.
#[derive(Clone, Copy, Debug)]
pub(super) struct Sample {
    pub(super) vp: R,
    pub(super) t: [R; 7],
    pub(super) r: R,
    pub(super) slope: R,
}

impl Sample {
    /// A placeholder, before the sample is taken.
    pub(super) const NONE: Self = Self {
        vp: 0.0,
        t: [0.0; 7],
        r: 0.0,
        slope: 0.0,
    };
}

/// The [`Sample`] of orientation `o` at `vp`.
pub(super) fn sample(o: &Oriented, vp: R) -> Sample {
    let (t, p1, p2) = through_peak(o, vp);
    Sample {
        vp,
        t,
        r: peak_travel(o, vp, &t, p1, p2) - o.d,
        slope: (p1 + p2) * (vp / (p1 * p2) + 0.5),
    }
}

/// The profile of orientation `o` that rises to (vp, 0) and falls from there to the target
/// with no cruise between: its normalized durations, and the magnitudes of its peak and
/// trough accelerations (either held at its limit where the ramp needs it). Defined for
/// vp ≥ max(b0, bf), where the rise ramps up first and the fall down first.
pub(super) fn through_peak(o: &Oriented, vp: R) -> ([R; 7], R, R) {
    let (a, am, a0, af, v0, vf) = (o.amax, o.amin, o.a0, o.af, o.v0, o.vf);
    // Rise: peak p1 with p1² = vp − v0 + a0²/2 (at least a0: rounding at vp = b0).
    let p1 = sqrt_pos(vp - v0 + 0.5 * a0 * a0).fmax(a0);
    let (t1, h1, t3, p1) = if p1 > a {
        (
            a - a0,
            ((vp - v0 - a * a + 0.5 * a0 * a0) / a).fmax(0.0),
            a,
            a,
        )
    } else {
        (p1 - a0, 0.0, p1, p1)
    };
    // Fall: trough p2 with p2² = vp − vf + af²/2 (at most af).
    let p2 = (-sqrt_pos(vp - vf + 0.5 * af * af)).fmin(af);
    let (t5, h2, t7, p2) = if p2 < am {
        (
            -am,
            ((vp - vf - am * am + 0.5 * af * af) / -am).fmax(0.0),
            af - am,
            am,
        )
    } else {
        (-p2, 0.0, af - p2, p2)
    };
    ([t1, h1, t3, 0.0, t5, h2, t7], p1, -p2)
}

/// The displacement of the profile [`through_peak`] gives for `vp` (durations `t`, peak
/// and trough magnitudes `p1`, `p2`), in closed form: with J = 1, a ramp of duration τ
/// from (v, a) at jerk s covers v·τ + a·τ²/2 + s·τ³/6, and the holds move at constant
/// acceleration; the rise ends at vp, the fall starts there.
pub(super) fn peak_travel(o: &Oriented, vp: R, t: &[R; 7], p1: R, p2: R) -> R {
    let [t1, h1, t3, _, t5, h2, t7] = *t;
    let (v0, a0) = (o.v0, o.a0);
    // Rise: +J from a0 to p1, hold at p1, −J from p1 to zero (ending at vp, so the last
    // ramp covers vp·t3 − t3³/6 backwards from its end).
    let rise = t1 * (v0 + t1 * (0.5 * a0 + t1 * (1.0 / 6.0)))
        + h1 * (v0 + 0.5 * (p1 * p1 - a0 * a0) + 0.5 * p1 * h1)
        + t3 * (vp - t3 * t3 * (1.0 / 6.0));
    // Fall: −J from zero to −p2 (starting at vp), hold, +J from −p2 to af.
    let v5 = vp - 0.5 * t5 * t5;
    let v6 = v5 - p2 * h2;
    let fall = t5 * (vp - t5 * t5 * (1.0 / 6.0))
        + h2 * (v5 - 0.5 * p2 * h2)
        + t7 * (v6 + t7 * (-0.5 * p2 + t7 * (1.0 / 6.0)));
    rise + fall
}

/// The plateau-free profiles of orientation `o` whose acceleration crosses zero once, from
/// the peak down to the trough (peak a1 ≥ 0 ≥ trough a2; every family, held or not): the
/// roots of one equation in the velocity vp at the crossing.
///
/// Such a profile is a rise to (vp, 0) and a fall from there ([`through_peak`]), one for
/// every vp in [max(b0, bf), V], and its displacement D(vp) is continuously
/// differentiable: with the ramps' durations τk and their deficits Ek = ∫ (vp − v) dt,
/// D = vp·(τ1 + τ2) − E1 − E2, dEk/dvp = τk − pk/2 (see `step2::cruise::cruise_residual`) and
/// dτk/dvp = 1/pk (a triangle's peak grows as the square root of the velocity change,
/// a hold linearly), so D′(vp) = vp·(1/p1 + 1/p2) + (p1 + p2)/2 (p1, p2 the peak and
/// trough magnitudes). D grows wherever vp ≥ 0; for vp < 0 it turns where
/// vp = −p1·p2/2, which on each piece (each ramp a triangle or held) is a quadratic
/// equation in vp (its roots that lie off the piece are no turning points, and are not
/// sampled). D′ is continuous across the kinks where a ramp reaches its limit, so between
/// the ends and those turning points D is monotone: each sign change of D − d holds one
/// root, found by a safeguarded iteration of Halley's steps; a sample within rounding of d (a
/// tangency) is offered as it is. The candidates meet the target velocity and acceleration
/// by construction.
///
/// `top` is the sample at vp = V, which the plateau profile is built from. Where the whole
/// range is vp ≥ 0 (D grows) and D(V) falls short of d by more than rounding, there is no
/// root and no tangency (the plateau covers the rest), and nothing else is sampled.
pub(super) fn crossing(o: &Oriented, top: &Sample, best: &mut Best<'_>) {
    let lo = crossing_low(o);
    let hi = o.vmax;
    if !(lo <= hi) {
        return;
    }
    // The scale of the displacement's rounding: its terms (velocities over the duration),
    // and the magnitude of the positions it is the difference of (a state at rest a
    // rounding error off its target needs a profile whose travel is below an ulp of them).
    let scale = |s: &Sample| {
        abs(o.d) + o.p_abs + (abs(o.v0) + abs(s.vp) + abs(o.vf)) * s.t.iter().sum::<R>()
    };
    let tangent = |s: &Sample| abs(s.r) <= tolerance::PLAUSIBLE * scale(s);
    if lo >= 0.0 && top.r < 0.0 && !tangent(top) {
        return;
    }
    let (mut xs, n) = crossing_samples(o, lo, hi);
    let pts = xs.get_mut(..n).unwrap_or(&mut []);
    sort(pts);
    let mut prev: Option<Sample> = None;
    let mut prev_duration = 0.0;
    for &x in pts.iter() {
        #[allow(clippy::float_cmp)] // exact: the top sample is this one, already computed
        let s = if x == top.vp { *top } else { sample(o, x) };
        // (A coarse tangency, as a coarse root below, is polished, while no candidate is
        // exact.)
        if tangent(&s) && !best.offer(o, s.t) && coarse(o, &s) && best.precise.is_none() {
            let _ = best.offer(o, on_both_ends(o, &s));
        }
        // (The durations grow with vp, both ramps lengthening: a bracket whose lower end
        // is already too long to beat the best so far holds no root that could; nor one
        // whose lower end is no shorter than a precise best, such as a tangency there
        // that was taken as the best: the root of a target one ramp away lies on the
        // range's lower end, and a search toward it only bisects.)
        if let Some(p) = prev
            && p.vp < x
            && p.r != 0.0
            && s.r != 0.0
            && (p.r < 0.0) != (s.r < 0.0)
            && best.may_win(prev_duration)
            && !best.settled_at(prev_duration)
        {
            let root = bracket_root(o, &p, &s);
            // Exact where the displacement is met to well within the end tolerance (and
            // vp resolves the end position to as much).
            let s = sample(o, root);
            let coarse = coarse(o, &s);
            let trust = if !coarse && abs(s.r) <= tolerance::DEFER_RESIDUAL * scale(&s) {
                Trust::Exact
            } else {
                Trust::Valid
            };
            // (A coarse root that is not the precise best and may still beat it is
            // polished; an extremal that cannot is listed as it is.)
            if !best.offer_checked(o, s.t, trust) && coarse && best.may_beat(s.t.iter().sum::<R>())
            {
                let _ = best.offer(o, on_both_ends(o, &s));
            }
        }
        prev_duration = s.t.iter().sum::<R>();
        prev = Some(s);
    }
}

/// Whether the rounding of the crossing velocity of sample `s` may move its end position
/// beyond [`tolerance::CROSSING_RESOLUTION`] of its tolerance: the lobes' durations are
/// resolved to ε·|vp|/(2·level) (a held lobe's hold to ε·|vp|/A), but never beyond the
/// lobe itself (a lobe of zero length, a corner, does not depend on vp), and the largest
/// velocity carries that to the end.
fn coarse(o: &Oriented, s: &Sample) -> bool {
    let level = s.t[2].fmin(s.t[4]);
    let vm = abs(s.vp).fmax(abs(o.v0)).fmax(abs(o.vf));
    let rounding = R::EPSILON * abs(s.vp);
    let allowed = tolerance::CROSSING_RESOLUTION * tolerance::END_POSITION * abs(o.d);
    // (The lobe's error, the smaller of ε·|vp|/(2·level) and the level, without a
    // division.)
    if 2.0 * level * level <= rounding {
        level * vm > allowed
    } else {
        rounding * vm > allowed * 2.0 * level
    }
}

/// The crossing profile of sample `s` polished on the end velocity and position together
/// (`polish::polish`), in its two free variables (each lobe's level, or its hold where it
/// is held), for a root whose vp is too [`coarse`]: its rounding, some 1e-16·|vp|, each
/// lobe's duration amplifies by 1/(2·level), and the end position by |v| times that.
/// Apart, the levels are as fine as the lobes themselves.
#[cold]
#[inline(never)]
fn on_both_ends(o: &Oriented, s: &Sample) -> [R; 7] {
    let [t1, h1, t3, _, t5, h2, t7] = s.t;
    let (mut base, mut dx, mut dy) = ([0.0; 7], [0.0; 7], [0.0; 7]);
    // The rise: +J from a0 to the peak p1 (t1 = p1 − a0), a hold h1 at A, −J to zero
    // (t3 = p1); free: p1, or h1 where the peak is held.
    let x = if h1 > 0.0 {
        (base[0], base[2], dx[1]) = (t1, t3, 1.0);
        h1
    } else {
        (base[0], dx[0], dx[2]) = (-o.a0, 1.0, 1.0);
        t3
    };
    // The fall: −J to the trough −p2 (t5 = p2), a hold h2 at Am, +J to af (t7 = af + p2).
    let y = if h2 > 0.0 {
        (base[4], base[6], dy[5]) = (t5, t7, 1.0);
        h2
    } else {
        (base[6], dy[4], dy[6]) = (o.af, 1.0, 1.0);
        t5
    };
    let fam = Affine { base, dx, dy };
    let (x, y) = polish(o, &fam, x, y);
    fam.at(x, y)
}

/// The samples of [`crossing`]'s equation on [lo, hi]: the two ends, and the turning
/// points of D that lie between them (unsorted), with their number.
fn crossing_samples(o: &Oriented, lo: R, hi: R) -> ([R; CROSSING_SAMPLES], usize) {
    let (a, am, a0, af, v0, vf) = (o.amax, o.amin, o.a0, o.af, o.v0, o.vf);
    let (c1, c2) = (v0 - 0.5 * a0 * a0, vf - 0.5 * af * af);
    let mut xs = [0.0; CROSSING_SAMPLES];
    let mut n = 0;
    let mut push = |x: R| {
        if x >= lo
            && x <= hi
            && let Some(slot) = xs.get_mut(n)
        {
            *slot = x;
            n += 1;
        }
    };
    push(lo);
    push(hi);
    // The turning points vp = −p1·p2/2 < 0, squared: triangle and triangle
    // (p1² = vp − c1, p2² = vp − c2), held and triangle, triangle and held, held and held.
    // (D is continuously differentiable across the kinks where a ramp reaches its limit,
    // so only the turning points split it into monotone pieces; there are none where
    // every vp of the range is at least zero.)
    // Each candidate is a turning point only on its own piece (the rise held where
    // vp − c1 ≥ A², the fall where vp − c2 ≥ Am²); one off its piece is no turning point
    // and is not sampled. (Membership with slack: on a kink, where two pieces' candidates
    // meet, rounding may put both a hair outside.)
    if lo < 0.0 {
        let slack = tolerance::PLAUSIBLE * (abs(c1) + abs(c2) + a * a + am * am);
        let on = |x: R, c: R, lim: R, held: bool| {
            if held {
                x - c >= lim * lim - slack
            } else {
                x - c <= lim * lim + slack
            }
        };
        for (q2, q1, q0, held1, held2) in [
            (3.0, c1 + c2, -c1 * c2, false, false),
            (4.0, -a * a, a * a * c2, true, false),
            (4.0, -am * am, am * am * c1, false, true),
        ] {
            let disc = q1 * q1 - 4.0 * q2 * q0;
            if disc >= 0.0 {
                let r = sqrt_pos(disc);
                for x in [(-q1 - r) / (2.0 * q2), (-q1 + r) / (2.0 * q2)] {
                    if x < 0.0 && on(x, c1, a, held1) && on(x, c2, am, held2) {
                        push(x);
                    }
                }
            }
        }
        let x = 0.5 * a * am;
        if on(x, c1, a, true) && on(x, c2, am, true) {
            push(x);
        }
    }
    (xs, n)
}

/// The root of [`crossing`]'s equation between the samples `p` and `s` (`p.vp < s.vp`,
/// residuals of opposite signs), by Halley's steps, or in z = √(vp − lo) near a
/// square-root corner at the lower end ([`corner_root`]).
fn bracket_root(o: &Oriented, p: &Sample, s: &Sample) -> R {
    let x = s.vp;
    // The residual with the slope whose Newton step is Halley's, f/(f′ − f·f″/(2f′)): with
    // qk = 1/pk and p′k = qk/2 on a triangle (pk² = vp − ck), 0 on a held ramp,
    // D″ = q1 + q2 − vp·(p′1·q1² + p′2·q2²) + (p′1 + p′2)/2.
    let residual = |vp: R| {
        let s = sample(o, vp);
        let (q1, q2) = (1.0 / s.t[2], 1.0 / s.t[4]);
        let d1 = if s.t[1] > 0.0 { 0.0 } else { 0.5 * q1 };
        let d2 = if s.t[5] > 0.0 { 0.0 } else { 0.5 * q2 };
        let f2 = q1 + q2 - vp * (d1 * q1 * q1 + d2 * q2 * q2) + 0.5 * (d1 + d2);
        (s.r, s.slope - s.r * f2 / (2.0 * s.slope))
    };
    // The first guess: the root of the quadratic with the upper end's value and slope and
    // the lower end's value (D is convex where vp ≥ 0), else Newton's first step, else the
    // chord's.
    let fit = x - fit_below(s.r, s.slope, p.r, x - p.vp);
    let newton = x - s.r / s.slope;
    let start = if fit > p.vp && fit < x {
        fit
    } else if newton > p.vp && newton < x {
        newton
    } else {
        p.vp - p.r * (x - p.vp) / (s.r - p.r)
    };
    // (A corner: the slope at the lower end is infinite, or finite only by the
    // rounding of a ramp that vanishes there.)
    let corner = !(abs(p.slope) * (x - p.vp) <= tolerance::CORNER_STEEP * abs(s.r - p.r));
    if !corner || start - p.vp > CORNER_SHARE * (x - p.vp) {
        roots::monotone_root_from(p.vp, p.r, x, start, tolerance::FINAL_HALLEY_STEP, &residual)
    } else {
        corner_root(o, p.vp, p.r, s, start)
    }
}

/// The root of a [`crossing`] bracket from `lo` (residual `r_lo`) to the sample `top`
/// where a ramp vanishes at `lo` and the first guess lies near it ([`CORNER_SHARE`]):
/// there D has a square-root corner (an infinite slope), along which Newton's steps in vp
/// crawl. In z = √(vp − lo) D is smooth, and the root is solved there, from the first
/// `guess` in vp taken to z.
/// Its steps end where they move vp by [`tolerance::FINAL_NEWTON_STEP`] of the bracket's
/// velocities (a step δz moves vp by 2z·δz; at the guess's z, capped at 1e-6 of z), not
/// of z: the residual is only as fine as vp, whose rounding, seen from z, lies far above
/// z's own.
#[cold]
#[inline(never)]
pub(super) fn corner_root(o: &Oriented, lo: R, r_lo: R, top: &Sample, guess: R) -> R {
    let width = sqrt_pos(top.vp - lo);
    let in_z = |z: R| {
        let s = sample(o, lo + z * z);
        (s.r, 2.0 * z * s.slope)
    };
    let z = sqrt_pos(guess - lo);
    let z = if z > 0.0 && z < width { z } else { 0.5 * width };
    let scale = abs(lo).fmax(abs(top.vp));
    let within =
        (tolerance::FINAL_NEWTON_STEP * scale / (2.0 * z * z)).fmin(tolerance::CORNER_WITHIN);
    // Below z_res, vp = lo + z² rounds onto lo or an ulp or two off it, where the residual
    // only jumps (by the corner's slope times √ulp): a root there is lo to rounding, and a
    // search would bisect toward the jump to the last bit of z.
    let z_res = sqrt_pos(tolerance::CORNER_RESOLUTION_ULPS * R::EPSILON * abs(lo));
    let (z_lo, r_z_lo) = if z_res > 0.0 && z_res < width {
        let (r_res, _) = in_z(z_res);
        if (r_res < 0.0) != (r_lo < 0.0) {
            return if abs(r_lo) <= abs(r_res) {
                lo
            } else {
                lo + z_res * z_res
            };
        }
        (z_res, r_res)
    } else {
        (0.0, r_lo)
    };
    let z = roots::monotone_root_from(z_lo, r_z_lo, width, z, within, &in_z);
    lo + z * z
}

/// How far below the upper end of a bracket of width `w` the root lies of the quadratic
/// that has the residual `r` and slope `slope` at that end and the residual `r_lo` at the
/// lower one (convex: its curvature is clamped at zero), in the stable form (no division
/// by the curvature): the first guess of a crossing root ([`crossing`], [`refine`](super::estimate::refine)).
pub(super) fn fit_below(r: R, slope: R, r_lo: R, w: R) -> R {
    let c = ((r_lo - r + slope * w) / (w * w)).fmax(0.0);
    let disc = (slope * slope - 4.0 * c * r).fmax(0.0);
    2.0 * r / (slope + sqrt_pos(disc))
}

/// The lower end of [`crossing`]'s range: the larger of the velocities at which the rise
/// and the fall vanish.
pub(super) fn crossing_low(o: &Oriented) -> R {
    (o.v0 + 0.5 * o.a0 * abs(o.a0)).fmax(o.vf - 0.5 * o.af * abs(o.af))
}

/// The share of a [`crossing`] bracket with a square-root corner at its lower end within
/// which a first guess of its root sends the search to [`corner_root`] (above it, the
/// guess from the fit in vp converges faster).
pub(super) const CORNER_SHARE: R = 1.0 / 16.0;
