//! The dip family: jerk +J, −J, +J, −J with no cruise, the peaks a1, a3 possibly held at
//! the acceleration limit and a trough a2 between them, for durations just above the
//! minimum of a motion whose acceleration never changes sign.
//!
//! With the trough as the variable (or the first hold, where both peaks are held), the
//! duration and the velocity change are a linear and a quadratic equation in the peaks,
//! solved in closed form ([`dip`]); the displacement is the equation left, scanned at the
//! corners of each variant's domain ([`dip_corners`], where a segment or a level reaches
//! its bound) and then at dense spreads ([`dips`]).

use super::super::R;
use super::super::math::{sort, sqrt_pos};
use super::super::problem::{DofProblem, Units};
use super::super::roots::{quadratic, scan};
use super::super::tolerance;
use super::frame::Frame;
use super::shape::Shape;
use crate::bounds::{DIP_POINTS, DIP_SAMPLES, MAX_CORNERS};
use crate::float::sealed::Elementary as _;

/// Variants of the dip family, by which peaks are held at the acceleration limit, each
/// with the variable that starts at a corner of the family (a zero-length first or last
/// ramp, or a zero hold), so that the scan starts on the family's edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Dip {
    /// No hold; the variable is the first peak a1 ∈ [a0, A].
    FirstPeak,
    /// No hold; the variable is the second peak a3 ∈ [af, A].
    SecondPeak,
    /// The first peak held at the limit A; the variable is the hold h1 ≥ 0.
    Acc0,
    /// The second peak held at the limit; the variable is the hold h3 ≥ 0.
    Acc1,
    /// Both peaks held; the variable is the first hold (the trough is fixed).
    Acc0Acc1,
}

/// The dip family (+1, hold, −1, +1, hold, −1) at variable `x`; `None` where it is not
/// realizable (a negative segment, a peak beyond the limit).
///
/// Duration and velocity change, with peaks a1, a3, trough a2 and holds h1, h3:
/// 2a1 + 2a3 − 2a2 − a0 − af + h1 + h3 = T and
/// a1² + a3² − a2² − (a0² + af²)/2 + a1·h1 + a3·h3 = Δv. Given one peak p and its hold,
/// the other peak q and the trough follow from q − a2 = m (duration) and
/// q² − a2² = n (velocity): q + a2 = n/m.
fn dip(f: &Frame, variant: Dip, x: R) -> Option<Shape> {
    let (a0, af, big_a, tt) = (f.o.a0, f.o.af, f.o.amax, f.t);
    let dv = f.o.dv;
    let ends = 0.5 * (a0 * a0 + af * af);
    // The other peak and the trough from the given peak p held for h.
    let pair = |p: R, h: R| -> Option<(R, R)> {
        let m = 0.5 * (tt - h + a0 + af) - p;
        if !(m > 0.0) {
            return None;
        }
        let n = dv + ends - p * p - p * h;
        let s = n / m;
        Some((0.5 * (s + m), 0.5 * (s - m)))
    };
    let (a1, h1, a2, a3, h3) = match variant {
        Dip::FirstPeak => {
            let (a3, a2) = pair(x, 0.0)?;
            (x, 0.0, a2, a3, 0.0)
        }
        Dip::SecondPeak => {
            let (a1, a2) = pair(x, 0.0)?;
            (a1, 0.0, a2, x, 0.0)
        }
        Dip::Acc0 => {
            let (a3, a2) = pair(big_a, x)?;
            (big_a, x, a2, a3, 0.0)
        }
        Dip::Acc1 => {
            let (a1, a2) = pair(big_a, x)?;
            (a1, 0.0, a2, big_a, x)
        }
        Dip::Acc0Acc1 => {
            // Trough: a2² − 2A·a2 − K = 0, a2 ≤ A; the holds share H = h1 + h3.
            let k = 2.0 * big_a * big_a - ends + big_a * (tt - 4.0 * big_a + a0 + af) - dv;
            let q = big_a * big_a + k;
            if q < 0.0 {
                return None;
            }
            let a2 = big_a - sqrt_pos(q);
            let hsum = tt - 4.0 * big_a + 2.0 * a2 + a0 + af;
            (big_a, x, a2, big_a, hsum - x)
        }
    };
    let t = [a1 - a0, h1, a1 - a2, 0.0, a3 - a2, h3, a3 - af];
    let slack = tolerance::NEGATIVE_DURATION * (1.0 + tt);
    let lim = tolerance::LIMIT * (f.o.amax - f.o.amin);
    if t.iter().any(|&ti| !(ti >= -slack))
        || a1 > big_a + lim
        || a3 > big_a + lim
        || a2 < f.o.amin - lim
    {
        return None;
    }
    Some(Shape {
        t: t.map(|ti| ti.fmax(0.0)),
        j: [1.0, 0.0, -1.0, 0.0, 1.0, 0.0, -1.0],
        level: [0.0, a1, 0.0, 0.0, 0.0, a3, 0.0],
        first_up: true,
        second_up: true,
    })
}

/// The corners of a dip variant's domain: the values of its variable at which a segment
/// length or a peak reaches its bound (a ramp of zero length, a peak at the limit, the
/// trough at the minimum). The domain is an interval between such corners; near an
/// extremal duration it can be far narrower than any fixed sampling, so the scan samples
/// the corners themselves. With the given peak p, hold h and m = m0 + m1·x,
/// n = n0 + n1·x + n2·x² (see [`dip`]), the other peak q = (n/m + m)/2 and the trough
/// a2 = (n/m − m)/2 meet a level c where n − 2c·m ± m² = 0.
fn dip_corners(f: &Frame, variant: Dip, out: &mut [R; MAX_CORNERS]) -> usize {
    let (a0, af, big_a) = (f.o.a0, f.o.af, f.o.amax);
    let dv = f.o.dv;
    let ends = 0.5 * (a0 * a0 + af * af);
    let half = 0.5 * (f.t + a0 + af);
    // (m0, m1, n0, n1, n2, bound of the other peak at its own ramp's end)
    let (m0, m1, n0, n1, n2, other_end) = match variant {
        Dip::FirstPeak => (half, -1.0, dv + ends, 0.0, -1.0, af),
        Dip::SecondPeak => (half, -1.0, dv + ends, 0.0, -1.0, a0),
        Dip::Acc0 => (
            half - big_a,
            -0.5,
            dv + ends - big_a * big_a,
            -big_a,
            0.0,
            af,
        ),
        Dip::Acc1 => (
            half - big_a,
            -0.5,
            dv + ends - big_a * big_a,
            -big_a,
            0.0,
            a0,
        ),
        Dip::Acc0Acc1 => return 0,
    };
    let mut k = 0;
    let mut push = |x: Option<R>| {
        if let Some(x) = x
            && x.is_finite()
            && let Some(slot) = out.get_mut(k)
        {
            *slot = x;
            k += 1;
        }
    };
    // The other peak at a level c: n − 2c·m + m² = 0.
    for c in [other_end, big_a] {
        for x in quadratic(
            n2 + m1 * m1,
            n1 - 2.0 * c * m1 + 2.0 * m0 * m1,
            n0 - 2.0 * c * m0 + m0 * m0,
        ) {
            push(x);
        }
    }
    // The trough at the minimum: n − 2c·m − m² = 0.
    let c = f.o.amin;
    for x in quadratic(
        n2 - m1 * m1,
        n1 - 2.0 * c * m1 - 2.0 * m0 * m1,
        n0 - 2.0 * c * m0 - m0 * m0,
    ) {
        push(x);
    }
    // The trough at the given peak (FirstPeak, SecondPeak: p = x): n − 2x·m − m² = 0.
    if matches!(variant, Dip::FirstPeak | Dip::SecondPeak) {
        for x in quadratic(
            n2 - 2.0 * m1 - m1 * m1,
            n1 - 2.0 * m0 - 2.0 * m0 * m1,
            n0 - m0 * m0,
        ) {
            push(x);
        }
    }
    // The other peak meeting the trough: m = 0.
    push(Some(-m0 / m1));
    k
}

/// Relative nudge (of the interval's width) of the points placed on both sides of each
/// corner, so that a domain narrower than the sampling still gets a point inside (in f32
/// 1e-5, some 80 ulps: 1e-9 would round onto the corner itself).
const CORNER_NUDGE: R = super::super::tolerance::by_precision(1e-9, 1e-5);

/// Corner `c` and its two neighbours nudged by [`CORNER_NUDGE`] of the width `w`, within
/// [lo, hi].
#[inline(always)]
fn nudged(c: R, w: R, lo: R, hi: R) -> [R; 3] {
    [c - CORNER_NUDGE * w, c, c + CORNER_NUDGE * w].map(|x| x.fmax(lo).fmin(hi))
}

/// Sample points over [lo, hi]: uniform, plus geometric toward `lo` (from 1e-12 of the
/// width), plus each corner inside and its two nudged neighbours, sorted. Unused slots
/// repeat `hi` (the scan skips repeated points).
fn spread(lo: R, hi: R, corners: &[R], xs: &mut [R; DIP_POINTS]) {
    let w = hi - lo;
    xs.fill(hi);
    let (uniform, rest) = xs.split_at_mut(DIP_SAMPLES + 1);
    for (k, x) in uniform.iter_mut().enumerate() {
        *x = lo + w * (k as R) / (DIP_SAMPLES as R);
    }
    let (geometric, near) = rest.split_at_mut(DIP_SAMPLES);
    let mut r = 1e-12;
    for x in geometric.iter_mut() {
        *x = lo + w * r;
        r *= GEOMETRIC_STEP;
    }
    let mut slots = near.iter_mut();
    for &c in corners {
        if !(c > lo && c < hi) {
            continue;
        }
        for x in nudged(c, w, lo, hi) {
            if let Some(slot) = slots.next() {
                *slot = x;
            }
        }
    }
    sort(xs);
}

/// Ratio of consecutive geometric sample points: 10^(12 / [`DIP_SAMPLES`]), so that they
/// run from 1e-12 of the width to (nearly) all of it.
const GEOMETRIC_STEP: R = 3.162_277_660_168_379_5;

/// The ends of [lo, hi] and each corner inside with its two nudged neighbours, sorted: the
/// first, cheap pass of a dip scan (most roots lie between corners). Returns the count.
fn corner_points(lo: R, hi: R, corners: &[R], xs: &mut [R; DIP_POINTS]) -> usize {
    let w = hi - lo;
    let mut n = 0;
    let mut push = |x: R| {
        if let Some(slot) = xs.get_mut(n) {
            *slot = x;
            n += 1;
        }
    };
    push(lo);
    push(hi);
    for &c in corners {
        if c > lo && c < hi {
            for x in nudged(c, w, lo, hi) {
                push(x);
            }
        }
    }
    sort(xs.get_mut(..n).unwrap_or(&mut []));
    n
}

/// The dip family, both orientations, every variant: at its ends and corners, or (with
/// `dense`) at the dense spreads; `build` checks a root's profile.
pub(super) fn dips(
    pr: &DofProblem,
    u: &Units,
    duration: R,
    dense: bool,
    build: &mut impl FnMut(&Frame, Option<Shape>) -> bool,
) -> bool {
    let mut xs = [0.0; DIP_POINTS];
    // The orientation whose lobes point the way the velocity changes first: a dip profile
    // keeps its acceleration's sign but for the dip, so that is where its roots mostly lie
    // (either orientation's root is a valid profile; the order only saves work).
    let rising = pr.vf >= pr.v0;
    for up in [rising, !rising] {
        let f = Frame::new(pr, u, up, duration);
        for variant in [
            Dip::FirstPeak,
            Dip::SecondPeak,
            Dip::Acc0,
            Dip::Acc1,
            Dip::Acc0Acc1,
        ] {
            // Peaks from their lower end (the corner of a zero-length ramp) to the
            // limit; holds from zero up to the whole duration (or both holds' sum).
            let (lo, hi) = match variant {
                Dip::FirstPeak => (f.o.a0, f.o.amax),
                Dip::SecondPeak => (f.o.af, f.o.amax),
                Dip::Acc0 | Dip::Acc1 => (0.0, f.t),
                Dip::Acc0Acc1 => match dip(&f, Dip::Acc0Acc1, 0.0) {
                    Some(sh) => (0.0, sh.t[5]),
                    None => continue,
                },
            };
            if !(hi > lo) {
                continue;
            }
            let mut corners = [0.0; MAX_CORNERS];
            let nc = dip_corners(&f, variant, &mut corners);
            let corners = corners.get(..nc).unwrap_or(&[]);
            let n = if dense {
                spread(lo, hi, corners, &mut xs);
                DIP_POINTS
            } else {
                corner_points(lo, hi, corners, &mut xs)
            };
            let residual =
                |x: R| dip(&f, variant, x).map(|sh| (sh.travel(f.o.v0, f.o.a0) - f.o.d, R::NAN));
            let no_margin = |_: R| (R::NAN, R::NAN);
            // The domain's edges are corners (`dip_corners` has every bound of every
            // segment and level), each a sample with its nudged neighbours, so the last
            // realizable sample before an unrealizable one is the edge, to within the
            // nudge: a search beyond it would only chase the slack that `dip` allows past
            // a corner (whose clamped profiles come out short and fail the check).
            if scan(
                xs.get(..n).unwrap_or(&[]),
                &residual,
                &no_margin,
                false,
                R::INFINITY,
                &|| f.tolerable(),
                &mut |x| build(&f, dip(&f, variant, x)),
            ) {
                return true;
            }
        }
    }
    false
}
