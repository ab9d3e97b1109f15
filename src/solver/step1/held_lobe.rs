//! The profiles without a crossing that hold one lobe at its acceleration limit:
//! `PosTrapNegTri` with its trough above zero (towards af > 0) and `PosTriNegTrap` with
//! its peak below zero (from a0 < 0). Each is one quartic in its free lobe's level.

use super::super::R;
use super::super::math::sqrt_pos;
use super::super::problem::Oriented;
use super::super::roots::roots_in;
use super::super::tolerance;
use super::polish::{Affine, Pairs};
use super::prune::{Caps, out_of_reach};
use super::select::Best;
use crate::float::sealed::Elementary as _;

/// `PosTrapNegTri` with its trough above zero: the peak held at A for h1, the trough a2
/// free; or, with `reversed`, `PosTriNegTrap` with its peak below zero, the same family
/// of the problem run backward ([`Oriented::reversed`]: its held peak is the trough held
/// at Am, its trough above zero the peak a1 = −a2 below zero, its segments in reverse
/// order).
///
/// With the hold h1 from the velocity equation, the position equation is a quartic in a2,
/// whose roots in the interval the family's constraints leave are the candidates.
// (Inlined into `solve`, as the two functions it replaces were: its two calls differ
// only in the branches on `reversed`.)
#[inline(always)]
pub(super) fn held_lobe(o: &Oriented, caps: &Caps, best: &mut Best<'_>, reversed: bool) {
    // Crossing profiles (a2 ≤ 0) are `crossing`'s; here a trough above zero (af > 0),
    // asked before the reversed problem is formed.
    let (a, af, peak) = if reversed {
        (-o.amin, -o.a0, -caps.trough)
    } else {
        (o.amax, o.af, caps.peak)
    };
    if a > peak || !(af > 0.0) {
        return;
    }
    let (r, trough) = if reversed {
        (o.reversed(), -caps.peak)
    } else {
        (*o, caps.trough)
    };
    let (a0, v0, vf, d) = (r.a0, r.v0, r.vf, r.d);
    let s = tolerance::ROOT_INTERVAL;
    // The segments (h1, a2 free) of the problem as given: reversed, in reverse order.
    let fam = if reversed {
        Affine {
            base: [af, 0.0, 0.0, 0.0, a, 0.0, a - a0],
            dx: [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
            dy: [-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0],
        }
    } else {
        Affine {
            base: [a - a0, 0.0, a, 0.0, 0.0, 0.0, af],
            dx: [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            dy: [0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0],
        }
    };
    // Only troughs whose profile would beat the best so far: the duration
    // T(a2) = 2A − a0 + af − 2a2 + h1(a2) is a convex quadratic in a2.
    let c0 = 2.0 * a - a0 + af + (-a * a + 0.5 * a0 * a0 - 0.5 * af * af + r.dv) / a;
    // (A hold of at least zero: a2² ≥ A² − a0²/2 + af²/2 + v0 − vf, from h1 below.)
    let held = a * a - 0.5 * a0 * a0 + 0.5 * af * af - r.dv;
    let lowest = r.amin.fmax(trough).fmax(0.0).fmax(sqrt_pos(held));
    let Some((lo, hi)) = best.shorter_where(1.0 / a, -2.0, c0, lowest - s, a.fmin(af) + s) else {
        return;
    };
    let longest = |x: R| (x / a - 2.0) * x + c0;
    if out_of_reach(&r, longest(lo).fmax(longest(hi))) {
        return;
    }
    // With u0 = v0 − a0²/2 and uf = vf − af²/2 (factored with sympy from its 15 monomials):
    // A²(u0 + uf) + A(af³/3 − a0³/3 + 2(af·uf − a0·u0) − 2d) + (uf − u0)(uf + u0).
    let (u0, uf) = (v0 - 0.5 * a0 * a0, vf - 0.5 * af * af);
    let c0 = a * a * (u0 + uf)
        + a * ((af * af * af - a0 * a0 * a0) * (1.0 / 3.0) + 2.0 * (af * uf - a0 * u0) - 2.0 * d)
        + (r.dv - 0.5 * (af * af - a0 * a0)) * (uf + u0);
    let c = [
        c0,
        2.0 * a * af * af - 4.0 * a * vf,
        a * a - af * af + 2.0 * vf,
        -2.0 * a,
        1.0,
    ];
    let mut pairs = Pairs::new();
    for a2 in roots_in(c, lo, hi) {
        let h1 = (-a * a + 0.5 * a0 * a0 + a2 * a2 - 0.5 * af * af + r.dv) / a;
        pairs.keep_worth(o, &fam, h1, a2, best);
    }
    pairs.polish_shortest_first(o, &fam, best);
}
