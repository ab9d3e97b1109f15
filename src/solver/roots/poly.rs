//! The real roots of a polynomial of degree at most four in an interval ([`roots_in`]):
//! none where a bound proves it (`eval::root_free`), a quadratic in closed form, a quartic
//! by Ferrari's closed form where that can be trusted (`quartic::quartic_in`), and
//! otherwise by the general method ([`roots_rec`]): the critical points split the interval
//! into monotone pieces, each refined by a safeguarded Newton search.

use super::super::R;
use super::super::math::abs;
use super::super::tolerance;
use super::Roots;
use super::eval::{derivative, eval, eval_with_derivative, push_ends, root_free};
use super::monotone::monotone_root_from;
use super::quartic::{cubic_in, quartic_in};
use crate::bounds::{MAX_DEGREE, MAX_ROOTS};

/// Appends to `out` the roots in `[lo, hi]` of the polynomial `c` of degree `n`: every
/// sign change between consecutive critical points, refined (by [`monotone_root_from`],
/// from the root of the parabola that has zero slope at a critical end: near that end the
/// polynomial is that parabola to second order, where the chord misses its curvature),
/// plus every critical point (or interval end) where the value is zero up to rounding (a
/// double root, or a root pair closer than rounding can separate; both roots of a pair
/// that does change sign are refined as well).
pub(super) fn roots_rec(c: &[R; MAX_DEGREE + 1], n: usize, lo: R, hi: R, out: &mut Roots) {
    if n == 0 {
        return;
    }
    // Critical points split [lo, hi] into monotone pieces: the roots of the derivative,
    // in closed form for a quadratic (the critical points of a cubic) and a line.
    let mut crit = Roots::new();
    if n == 2 {
        let (c1, c2) = (
            c.get(1).copied().unwrap_or(0.0),
            c.get(2).copied().unwrap_or(0.0),
        );
        let x = -c1 / (2.0 * c2);
        if x >= lo && x <= hi {
            let _ = crit.push(x);
        }
    } else if n == 3 {
        let d = derivative(c, n);
        quadratic_in(&d, lo, hi, &mut crit);
    } else if n >= 4 {
        // (Not where the cubic provably keeps one sign on the interval: the quartic is
        // monotone there.)
        let d = derivative(c, n);
        if !root_free(&d, 3, lo, hi) {
            cubic_in(&d, lo, hi, &mut crit);
        }
    }
    let mut x0 = lo;
    let (mut f0, m0) = eval(c, x0);
    if abs(f0) <= tolerance::DOUBLE_ROOT * m0 {
        let _ = out.push(x0);
    }
    // Whether the piece's lower end is a critical point (its slope zero).
    let mut crit0 = false;
    let last = crit.len();
    let mut points = crit.iter().copied().chain(core::iter::once(hi));
    for k in 0..=MAX_ROOTS {
        let Some(x1) = points.next() else { break };
        let crit1 = k < last;
        if !(x1 > x0) {
            continue;
        }
        let (f1, m1) = eval(c, x1);
        if f0 != 0.0 && f1 != 0.0 && (f0 < 0.0) != (f1 < 0.0) {
            // From the root of the parabola with zero slope at the critical end nearer
            // the root (the one of smaller value), else from the chord's.
            let w = x1 - x0;
            let start = if crit0 && (!crit1 || abs(f0) <= abs(f1)) {
                x0 + w * super::super::math::sqrt_pos(f0 / (f0 - f1))
            } else if crit1 {
                x1 - w * super::super::math::sqrt_pos(f1 / (f1 - f0))
            } else {
                x0 - f0 * w / (f1 - f0)
            };
            let _ = out.push(monotone_root_from(
                x0,
                f0,
                x1,
                start,
                tolerance::FINAL_NEWTON_STEP,
                &|x| eval_with_derivative(c, x),
            ));
        }
        if abs(f1) <= tolerance::DOUBLE_ROOT * m1 {
            let _ = out.push(x1);
        }
        x0 = x1;
        f0 = f1;
        crit0 = crit1;
    }
}

/// The roots in `[lo, hi]` of the quadratic `c[0] + c[1] x + c[2] x²` (`c[2] != 0`), in
/// increasing order, by the cancellation-free formula; a vertex within rounding of zero
/// (a double root) is reported once.
fn quadratic_in(c: &[R; MAX_DEGREE + 1], lo: R, hi: R, out: &mut Roots) {
    let (c0, c1, c2) = (
        c.first().copied().unwrap_or(0.0),
        c.get(1).copied().unwrap_or(0.0),
        c.get(2).copied().unwrap_or(0.0),
    );
    let disc = c1 * c1 - 4.0 * c2 * c0;
    let scale = c1 * c1 + abs(4.0 * c2 * c0);
    let mut push = |x: R| {
        if x >= lo && x <= hi {
            let _ = out.push(x);
        }
    };
    if disc < -tolerance::DOUBLE_ROOT * scale {
        return;
    }
    if disc <= tolerance::DOUBLE_ROOT * scale {
        push(-c1 / (2.0 * c2));
        return;
    }
    let r = super::super::math::sqrt_pos(disc);
    let q = -0.5 * (c1 + if c1 < 0.0 { -r } else { r });
    let (x1, x2) = (q / c2, c0 / q);
    let (a, b) = if x1 <= x2 { (x1, x2) } else { (x2, x1) };
    push(a);
    push(b);
}

/// The real roots in `[lo, hi]` of `c[0] + c[1] x + … + c[4] x^4` (see [`roots_rec`]). Leading
/// coefficients may be zero (the degree drops).
#[must_use]
pub(crate) fn roots_in(c: [R; MAX_DEGREE + 1], lo: R, hi: R) -> Roots {
    let mut out = Roots::new();
    if !(hi >= lo) || !lo.is_finite() || !hi.is_finite() {
        return out;
    }
    // Effective degree: strip exact zeros only (small leading coefficients are real).
    let mut n = MAX_DEGREE;
    while n > 0 && c.get(n).copied().unwrap_or(0.0) == 0.0 {
        n -= 1;
    }
    if n == 0 {
        return out;
    }
    if root_free(&c, n, lo, hi) {
        return out;
    }
    if n == 2 {
        // In closed form, plus an end within rounding of a root (a root a hair outside).
        quadratic_in(&c, lo, hi, &mut out);
        push_ends(&c, lo, hi, &mut out);
        return out;
    }
    if n == 4 && quartic_in(&c, lo, hi, &mut out) {
        return out;
    }
    out.clear();
    roots_rec(&c, n, lo, hi, &mut out);
    out
}

/// The real roots of c2·x² + c1·x + c0, wherever they lie (a degree drop handled: one
/// root of a line, none of a constant), by the cancellation-free formula; `None` for a
/// root that is not real.
pub(crate) fn quadratic(c2: R, c1: R, c0: R) -> [Option<R>; 2] {
    if c2 == 0.0 {
        return [if c1 == 0.0 { None } else { Some(-c0 / c1) }, None];
    }
    let disc = c1 * c1 - 4.0 * c2 * c0;
    if disc < 0.0 {
        return [None, None];
    }
    // The stable pair: q = −(c1 + sign(c1)·√disc)/2, roots q/c2 and c0/q.
    let r = super::super::math::sqrt_pos(disc);
    let q = -0.5 * (c1 + if c1 < 0.0 { -r } else { r });
    let x1 = q / c2;
    let x2 = if q == 0.0 { x1 } else { c0 / q };
    [Some(x1), Some(x2)]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_roots(r: &[R]) -> [R; 5] {
        // (x - r0)(x - r1)...
        let mut c = [0.0; 5];
        c[0] = 1.0;
        for (deg, &ri) in r.iter().enumerate() {
            let mut next = [0.0; 5];
            for k in 0..=deg {
                next[k + 1] += c[k];
                next[k] -= ri * c[k];
            }
            c = next;
        }
        c
    }

    #[test]
    fn finds_distinct_roots() {
        let c = from_roots(&[-2.0, -0.5, 1.0, 3.0]);
        let mut r = roots_in(c, -10.0, 10.0);
        r.sort_unstable_by(R::total_cmp);
        assert_eq!(r.len(), 4);
        for (got, want) in r.iter().zip([-2.0, -0.5, 1.0, 3.0]) {
            assert!((got - want).abs() < 1e-14, "{got} vs {want}");
        }
    }

    #[test]
    fn respects_interval() {
        let c = from_roots(&[-2.0, -0.5, 1.0, 3.0]);
        let r = roots_in(c, 0.0, 2.0);
        assert_eq!(r.as_slice().len(), 1);
        assert!((r[0] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn finds_double_root() {
        let c = from_roots(&[0.7, 0.7, -1.0]);
        let r = roots_in(c, -5.0, 5.0);
        assert!(r.iter().any(|x| (x - 0.7).abs() < 1e-7), "{r:?}");
        assert!(r.iter().any(|x| (x + 1.0).abs() < 1e-14), "{r:?}");
    }

    #[test]
    fn degree_drop() {
        // 2x - 1 with zero higher coefficients
        let r = roots_in([-1.0, 2.0, 0.0, 0.0, 0.0], -1.0, 1.0);
        assert_eq!(r.len(), 1);
        assert!((r[0] - 0.5).abs() < 1e-16);
    }

    #[test]
    fn close_roots_are_separated() {
        let c = from_roots(&[1.0, 1.0 + 1e-6, 5.0, -3.0]);
        let r = roots_in(c, 0.0, 2.0);
        assert!(r.iter().any(|x| (x - 1.0).abs() < 1e-9), "{r:?}"); // conditioning of a close pair: 1e-16 · |f| / |f'| ≈ 2e-10
        assert!(r.iter().any(|x| (x - 1.0 - 1e-6).abs() < 1e-9), "{r:?}");
    }

    #[test]
    fn root_on_interval_end() {
        let c = from_roots(&[0.0, 2.0]);
        let r = roots_in(c, 0.0, 1.0);
        assert_eq!(r.len(), 1);
        assert!(r[0].abs() < 1e-300);
    }
}
