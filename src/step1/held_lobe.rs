//! The profiles without a crossing that hold one lobe at its acceleration limit:
//! `PosTrapNegTri` with its trough above zero (towards af > 0) and `PosTriNegTrap` with
//! its peak below zero (from a0 < 0). Each is one quartic in its free lobe's level.

use super::polish::{Affine, Pairs};
use super::prune::{Caps, out_of_reach};
use super::select::Best;
use crate::math::sqrt_pos;
use crate::problem::Oriented;
use crate::roots::roots_in;
use crate::tolerance;

/// `PosTrapNegTri`: peak held at A for h1, trough a2 free.
pub(super) fn acc0(o: &Oriented, caps: &Caps, best: &mut Best<'_>) {
    let (a, a0, af, v0, vf, d) = (o.amax, o.a0, o.af, o.v0, o.vf, o.d);
    // Crossing profiles (a2 ≤ 0) are `crossing`'s; here a trough above zero (af > 0).
    if a > caps.peak || !(af > 0.0) {
        return;
    }
    let s = tolerance::ROOT_INTERVAL;
    let fam = Affine {
        base: [a - a0, 0.0, a, 0.0, 0.0, 0.0, af],
        dx: [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        dy: [0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0],
    };
    // Only troughs whose profile would beat the best so far: the duration
    // T(a2) = 2A − a0 + af − 2a2 + h1(a2) is a convex quadratic in a2.
    let c0 = 2.0 * a - a0 + af + (-a * a + 0.5 * a0 * a0 - 0.5 * af * af - v0 + vf) / a;
    // (A hold of at least zero: a2² ≥ A² − a0²/2 + af²/2 + v0 − vf, from h1 below.)
    let held = a * a - 0.5 * a0 * a0 + 0.5 * af * af + v0 - vf;
    let lowest = o.amin.max(caps.trough).max(0.0).max(sqrt_pos(held));
    let Some((lo, hi)) = best.shorter_where(1.0 / a, -2.0, c0, lowest - s, a.min(af) + s) else {
        return;
    };
    let longest = |x: f64| (x / a - 2.0) * x + c0;
    if out_of_reach(o, longest(lo).max(longest(hi))) {
        return;
    }
    // With u0 = v0 − a0²/2 and uf = vf − af²/2 (factored with sympy from its 15 monomials):
    // A²(u0 + uf) + A(af³/3 − a0³/3 + 2(af·uf − a0·u0) − 2d) + (uf − u0)(uf + u0).
    let (u0, uf) = (v0 - 0.5 * a0 * a0, vf - 0.5 * af * af);
    let c0 = a * a * (u0 + uf)
        + a * ((af * af * af - a0 * a0 * a0) * (1.0 / 3.0) + 2.0 * (af * uf - a0 * u0) - 2.0 * d)
        + (uf - u0) * (uf + u0);
    let c = [
        c0,
        2.0 * a * af * af - 4.0 * a * vf,
        a * a - af * af + 2.0 * vf,
        -2.0 * a,
        1.0,
    ];
    let mut pairs = Pairs::new();
    for a2 in roots_in(c, lo, hi) {
        let h1 = (-a * a + 0.5 * a0 * a0 + a2 * a2 - 0.5 * af * af - v0 + vf) / a;
        pairs.keep_worth(o, &fam, h1, a2, best);
    }
    pairs.polish_shortest_first(o, &fam, best);
}

/// `PosTriNegTrap`: peak a1 free, trough held at Am for h2.
pub(super) fn acc1(o: &Oriented, caps: &Caps, best: &mut Best<'_>) {
    let (am, a0, af, v0, vf, d) = (o.amin, o.a0, o.af, o.v0, o.vf, o.d);
    // Crossing profiles (a1 ≥ 0) are `crossing`'s; here a peak below zero (a0 < 0).
    if am < caps.trough || !(a0 < 0.0) {
        return;
    }
    let s = tolerance::ROOT_INTERVAL;
    let fam = Affine {
        base: [-a0, 0.0, -am, 0.0, 0.0, 0.0, af - am],
        dx: [1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
        dy: [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
    };
    // Only peaks whose profile would beat the best so far: the duration
    // T(a1) = 2a1 − a0 − 2Am + af + h2(a1) is a convex quadratic in a1 (Am < 0).
    let c0 = -a0 - 2.0 * am + af + (am * am + 0.5 * a0 * a0 - 0.5 * af * af - v0 + vf) / am;
    // (A hold of at least zero: a1² ≥ Am² + a0²/2 − af²/2 − v0 + vf, from h2 below.)
    let held = am * am + 0.5 * a0 * a0 - 0.5 * af * af - v0 + vf;
    let highest = o.amax.min(caps.peak).min(0.0).min(-sqrt_pos(held));
    let Some((lo, hi)) = best.shorter_where(-1.0 / am, 2.0, c0, a0.max(am) - s, highest + s) else {
        return;
    };
    let longest = |x: f64| (2.0 - x / am) * x + c0;
    if out_of_reach(o, longest(lo).max(longest(hi))) {
        return;
    }
    // With u0 = v0 − a0²/2 and uf = vf − af²/2, as in `acc0`:
    // Am²(u0 + uf) + Am(a0³/3 − af³/3 + 2(a0·u0 − af·uf) + 2d) + (u0 − uf)(u0 + uf).
    let (u0, uf) = (v0 - 0.5 * a0 * a0, vf - 0.5 * af * af);
    let c0 = am * am * (u0 + uf)
        + am * ((a0 * a0 * a0 - af * af * af) * (1.0 / 3.0) + 2.0 * (a0 * u0 - af * uf) + 2.0 * d)
        + (u0 - uf) * (u0 + uf);
    let c = [
        c0,
        2.0 * am * a0 * a0 - 4.0 * am * v0,
        am * am - a0 * a0 + 2.0 * v0,
        -2.0 * am,
        1.0,
    ];
    let mut pairs = Pairs::new();
    for a1 in roots_in(c, lo, hi) {
        let h2 = (am * am + 0.5 * a0 * a0 - a1 * a1 - 0.5 * af * af - v0 + vf) / am;
        pairs.keep_worth(o, &fam, a1, h2, best);
    }
    pairs.polish_shortest_first(o, &fam, best);
}
