//! `PosTriNegTri` without a crossing: peak and trough both free, the peak below zero
//! (from a0 < 0) or the trough above it (towards af > 0). A quartic (the resultant of the
//! velocity and position equations) in the peak, or, where one sign of the trough alone is
//! possible, the displacement solved on its monotone pieces.

use super::super::R;
use super::super::math::{abs, sqrt_pos};
use super::super::problem::Oriented;
use super::super::roots::{self, roots_in};
use super::super::tolerance;
use super::polish::{Affine, Pairs, relative_miss, worth_polishing};
use super::prune::{Caps, out_of_reach};
use super::select::{Best, Trust};
use crate::float::sealed::Elementary as _;

/// `PosTriNegTri`: peak a1 and trough a2 free; the resultant of the velocity and position
/// equations in a1, then a2 = ±sqrt(a1² − k) from the velocity equation.
pub(super) fn free_lobes(o: &Oriented, caps: &Caps, best: &mut Best<'_>, decide: bool) {
    let (a0, af, v0, vf) = (o.a0, o.af, o.v0, o.vf);
    // a2² = a1² + (v0 − vf) − a0²/2 + af²/2
    let k = -o.dv - 0.5 * a0 * a0 + 0.5 * af * af;
    // The crossing profiles (a1 ≥ 0 ≥ a2) are `crossing`'s; here the others: a peak
    // below zero (from a0 < 0), or a trough above it (up to af > 0, so that
    // a1² = a2² − k ≤ af² − k). The middle ramp falls (a1 ≥ a2): a trough above zero
    // needs a1 ≥ a2 = √(a1² + k), so k ≤ 0, and a peak below zero needs
    // a2 = −√(a1² + k) ≤ a1, so k ≥ 0. Where k lies clearly beyond rounding, it leaves one
    // of the two: the other's root pairs would have a negative ramp.
    let k_slack = tolerance::PLAUSIBLE * (abs(v0) + abs(vf) + 0.5 * (a0 * a0 + af * af));
    let peak_below = a0 < 0.0 && k >= -k_slack;
    let trough_above = af > 0.0 && k <= k_slack;
    let Some((lo, hi)) = peak_range(o, caps, k, peak_below, trough_above) else {
        return;
    };
    // The duration T = 2(a1 − a2) + af − a0, with |a2| = sqrt(a1² + k), is at most:
    let widest = abs(lo).fmax(abs(hi));
    let reach = sqrt_pos(widest * widest + k);
    if out_of_reach(o, 2.0 * (hi + reach) + af - a0) {
        return;
    }
    let fam = Affine {
        base: [-a0, 0.0, 0.0, 0.0, 0.0, 0.0, af],
        dx: [1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
        dy: [0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0],
    };
    // Decision: with one sign of the trough alone, the one k admits beyond rounding, the
    // displacement is solved on its monotone pieces, not through the quartic, whose roots
    // hold the other sign's too ([`free_lobes_monotone`]).
    let sigma = if peak_below { -1.0 } else { 1.0 };
    if decide && peak_below != trough_above && sigma * k < -k_slack {
        free_lobes_monotone(o, &fam, k, sigma, (lo, hi), best);
        return;
    }
    free_lobes_quartic(o, &fam, k, (peak_below, trough_above), (lo, hi), best);
}

/// The interval of [`free_lobes`]'s peak a1, widened by `tolerance::ROOT_INTERVAL`, from
/// the kinds the velocity equation's `k` admits (`peak_below`, `trough_above`); `None`
/// where it is empty.
fn peak_range(
    o: &Oriented,
    caps: &Caps,
    k: R,
    peak_below: bool,
    trough_above: bool,
) -> Option<(R, R)> {
    let (a0, af) = (o.a0, o.af);
    // (A peak below zero towards af < 0 rises to af at the end, from a trough at most af:
    // a1² + k = a2² ≥ af², so a1 ≤ −√(af² − k). Above it the last ramp is negative.)
    let mut top = R::NEG_INFINITY;
    if peak_below {
        top = if af < 0.0 {
            -sqrt_pos(af * af - k)
        } else {
            0.0
        };
    }
    if trough_above && af * af - k >= 0.0 {
        top = top.fmax(sqrt_pos(af * af - k));
    }
    if top == R::NEG_INFINITY {
        return None;
    }
    // The trough within the limits (this family holds no acceleration): below zero
    // (from a0 < 0) a2 ≥ amin, so a1² = a2² − k ≤ amin² − k; above zero a2 ≤ af.
    let mut widest_sq = R::NEG_INFINITY;
    if peak_below {
        widest_sq = o.amin * o.amin - k;
    }
    if trough_above {
        widest_sq = widest_sq.fmax(af * af - k);
    }
    if !(widest_sq >= 0.0) {
        return None;
    }
    let s = tolerance::ROOT_INTERVAL;
    // (A trough above zero alone: the peak lies above it, a1 ≥ √(−k).)
    let floor = if peak_below {
        R::NEG_INFINITY
    } else {
        sqrt_pos(-k)
    };
    let lo = a0.fmax(o.amin).fmax(-sqrt_pos(widest_sq)).fmax(floor) - s;
    let hi = o.amax.fmin(caps.peak).fmin(top) + s;
    Some((lo, hi))
}

/// [`free_lobes`] through the quartic: the roots a1 in [lo, hi] of the resultant of the
/// velocity and position equations, each with the trough signs the kinds admit, kept
/// where worth the polish and polished shortest first.
fn free_lobes_quartic(
    o: &Oriented,
    fam: &Affine,
    k: R,
    (peak_below, trough_above): (bool, bool),
    (lo, hi): (R, R),
    best: &mut Best<'_>,
) {
    let (a0, af, v0, vf, d) = (o.a0, o.af, o.v0, o.vf, o.d);
    let q = -a0 * a0 + af * af - 2.0 * o.dv;
    let r = -a0 * a0 * a0 + 3.0 * a0 * v0 + af * af * af - 3.0 * af * vf + 3.0 * d;
    // The resultant's constant term, 8r² − 9q(q + 2a0² − 4v0)² (factored: a tenth of the
    // operations of its 28 monomials, and fewer roundings).
    let a02 = a0 * a0;
    let g = q + 2.0 * a02 - 4.0 * v0;
    let c0 = 8.0 * r * r - 9.0 * q * g * g;
    let c = [
        c0,
        -48.0 * (2.0 * v0 - a02) * r,
        18.0 * q * q,
        -48.0 * r,
        36.0 * q,
    ];
    let mut pairs = Pairs::new();
    for a1 in roots_in(c, lo, hi) {
        let m = sqrt_pos(a1 * a1 + k);
        // Both signs where both kinds may hold (k within rounding of zero): the root a1
        // carries the quartic's conditioning, which the square root can amplify; the
        // polish restores the pair, and `offer` rejects what then lies outside the family
        // (a negative duration). Otherwise the sign of the kind that may.
        for a2 in [-m, m] {
            if (a2.is_sign_negative() && !peak_below) || (a2.is_sign_positive() && !trough_above) {
                continue;
            }
            // A sign whose segments come out clearly negative before the polish lies
            // outside the family (the polish only moves the pair by the conditioning of
            // the root, far less than tolerance::POLISH_REACH of the profile); so does a peak or a
            // trough clearly beyond the acceleration limits (this family holds neither),
            // and a pair that clearly crosses zero between them is `crossing`'s.
            // (Both signs of the trough meet the velocity equation, which holds a2²; only
            // the true one the displacement.)
            let t = fam.at(a1, a2);
            let reach = tolerance::POLISH_REACH * t.iter().map(|x| abs(*x)).sum::<R>();
            if a1 > o.amax + reach || a2 < o.amin - reach || (a1 > reach && a2 < -reach) {
                continue;
            }
            let Some((duration, miss, settled)) = worth_polishing(o, &t, best) else {
                continue;
            };
            // A root of the resultant is a root of one sign of the trough; the other sign
            // meets the velocity equation only. Where this sign misses the target by far
            // more than rounding and the other sign lands on it, the root is the other
            // sign's (mostly a crossing profile, `crossing`'s), and a polish from here
            // would walk up to a tenth of the variable to some other root (a neighbour's, or
            // a crossing profile).
            if miss > tolerance::SIGN_DOUBT
                && miss > tolerance::SIGN_SEPARATION * relative_miss(o, &fam.at(a1, -a2))
            {
                continue;
            }
            pairs.keep(duration, settled, a1, a2);
        }
    }
    pairs.polish_shortest_first(o, fam, best);
}

/// [`free_lobes`]'s profiles with the trough of sign `sigma` alone (a2 = σ·√(a1² + k), for k of
/// the opposite sign, beyond rounding) and the peak a1 in `range`, solved on the monotone
/// pieces of their displacement and offered to `best`.
///
/// With J = 1, from p = 0, the three ramps (a0 to a1, a1 to a2, a2 to af) cover
/// D = a0³/3 − a0²·af/2 − a0·v0 + af³/6 + af·v0 + a1³ + a1²·af + a1·(2v0 − a0²)
///     + a2³ − a2²·af + a2·(a0² − 2a1² − 2v0),
/// and along a2² = a1² + k its slope is dD/da1 = (a1 − a2)·(a1·a2 − 2a2² + af² − 2vf)/a2
/// (derived with sympy), or dD/da2 = (a1 − a2)·(a1·a2 − 2a2² + af² − 2vf)/a1. The
/// variable is the one the other is a smooth function of: the peak below zero (σ < 0,
/// k > 0, |a2| ≥ √k), the trough above it (σ > 0, k < 0, a1 ≥ √−k; in a1 the trough
/// would have a square-root corner where it vanishes, along which Newton's iterates
/// resolved the position only to about 3e-11). The first factor vanishes only where k = 0; the
/// second where a1·a2 = 2a2² + w (w = 2vf − af²), which squared with u = a1² reads
/// 3u² + (7k + 4w)·u + (2k + w)² = 0: for each of its roots u ≥ 0 with u + k > 0 the one
/// turning point a2 = σ·√(u + k), a1 = (2a2² + w)/a2 (a1 > 0 where σ > 0). So D is
/// monotone between the range's ends and the turning points (checked numerically on
/// 10⁵ pieces): each sign change of D − d between them holds one root, found by a
/// safeguarded Newton iteration, and none lies elsewhere, except at a sample within
/// rounding of the target (a tangency), which is offered as it is. The duration
/// 2(a1 − a2) + af − a0 grows with the variable where σ < 0 and falls where σ > 0
/// (|a1| < |a2| in the one, a1 > a2 > 0 in the other), so the pieces are taken shortest
/// first, each only while its shorter end may still win. Each root meets the target
/// velocity and acceleration by construction, and the position to rounding.
// (One function, longer than most: the sampling and the root search share the closures
// of the pair, the displacement and its slope, which a split would pass around.)
pub(super) fn free_lobes_monotone(
    o: &Oriented,
    fam: &Affine,
    k: R,
    sigma: R,
    range: (R, R),
    best: &mut Best<'_>,
) {
    let (a0, af, v0, vf) = (o.a0, o.af, o.v0, o.vf);
    let (lo, hi) = range;
    let peak_below = sigma < 0.0;
    // The pair (a1, a2) of the variable x, and the variable's range.
    let pair = |x: R| {
        if peak_below {
            (x, -sqrt_pos(x * x + k))
        } else {
            (sqrt_pos(x * x - k), x)
        }
    };
    let (x_lo, x_hi) = if peak_below {
        (lo, hi)
    } else {
        let s = tolerance::ROOT_INTERVAL;
        let below = if lo > 0.0 { sqrt_pos(lo * lo + k) } else { 0.0 };
        (below - s, sqrt_pos(hi * hi + k) + s)
    };
    let a02 = a0 * a0;
    let lin = 2.0 * v0 - a02;
    let c = a0 * (a02 * (1.0 / 3.0) - 0.5 * a0 * af - v0) + af * (af * af * (1.0 / 6.0) + v0) - o.d;
    let w = 2.0 * vf - af * af;
    let value = |(a1, a2): (R, R)| {
        c + a1 * (a1 * (a1 + af) + lin) + a2 * (a2 * (a2 - af) - 2.0 * a1 * a1 - lin)
    };
    let residual = |x: R| {
        let (a1, a2) = pair(x);
        let slope = (a1 - a2) * (a1 * a2 - 2.0 * a2 * a2 - w);
        (value((a1, a2)), slope / if peak_below { a2 } else { a1 })
    };
    // The rounding of D − d, over the magnitude of D's terms on the range (a bound).
    let m = abs(a0)
        .fmax(abs(af))
        .fmax(abs(lo))
        .fmax(abs(hi))
        .fmax(sqrt_pos(abs(k)));
    let tangent =
        tolerance::PLAUSIBLE * (abs(o.d) + o.p_abs + 8.0 * m * (m * m + abs(v0) + abs(vf)));
    // The samples (variable, residual): the ends and the turning points.
    let mut pts = [(0.0, 0.0); 4];
    let mut n = 0;
    let mut signs = [false; 2];
    let mut push = |x: R| {
        let r = value(pair(x));
        if let (Some(slot), Some(s)) = (pts.get_mut(n), signs.get_mut(usize::from(r < 0.0))) {
            *slot = (x, r);
            *s = true;
            n += 1;
        }
    };
    push(x_lo);
    push(x_hi);
    let (b, c0) = (7.0 * k + 4.0 * w, (2.0 * k + w) * (2.0 * k + w));
    let disc = b * b - 12.0 * c0;
    if disc >= 0.0 {
        let root = sqrt_pos(disc);
        for u in [(-b - root) * (1.0 / 6.0), (-b + root) * (1.0 / 6.0)] {
            if u >= 0.0 && u + k > 0.0 {
                let a2 = sigma * sqrt_pos(u + k);
                let a1 = (2.0 * (u + k) + w) / a2;
                let x = if peak_below { a1 } else { a2 };
                if x > x_lo && x < x_hi && (peak_below || a1 > 0.0) {
                    push(x);
                }
            }
        }
    }
    let pts = pts.get_mut(..n).unwrap_or(&mut []);
    for &(x, r) in pts.iter() {
        if abs(r) <= tangent {
            let (a1, a2) = pair(x);
            let _ = best.offer(o, fam.at(a1, a2));
        }
    }
    // One sign at every sample (or NaN): no root, the most common case.
    if signs != [true; 2] {
        return;
    }
    // Shortest first: by the duration, which is monotone in the variable.
    super::super::math::sort_by_key(pts, |&(x, _)| -sigma * x);
    for piece in pts.windows(2) {
        let [(x0, r0), (x1, r1)] = *piece else {
            continue;
        };
        if r0 == 0.0 || r1 == 0.0 || (r0 < 0.0) == (r1 < 0.0) {
            continue;
        }
        let (a1, a2) = pair(x0);
        if !best.may_win(fam.at(a1, a2).iter().sum::<R>()) {
            break;
        }
        let (l, rl, h, rh) = if x0 < x1 {
            (x0, r0, x1, r1)
        } else {
            (x1, r1, x0, r0)
        };
        let x = roots::monotone_root(l, rl, h, rh, tolerance::FINAL_NEWTON_STEP, &residual);
        let (a1, a2) = pair(x);
        let _ = best.offer_checked(o, fam.at(a1, a2), Trust::Likely);
    }
}
