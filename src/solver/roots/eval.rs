//! Evaluation of a polynomial of degree at most four (Horner, written out for degree four),
//! its derivative, and a cheap proof that an interval holds no root ([`root_free`]).

use super::super::R;
use super::super::math::abs;
use super::super::tolerance;
use super::Roots;
use crate::bounds::MAX_DEGREE;
use crate::float::sealed::Elementary as _;

/// Horner evaluation of `c[0] + c[1] x + … + c[4] x^4` and of the sum of the magnitudes of
/// its terms (the scale against which a value counts as zero). Written out for degree four
/// whatever the degree: the coefficients above it are zero, and a zero leading term
/// leaves every value bit for bit the same (0·x + c = c for finite x), without a loop or
/// an index check per term.
#[inline]
pub(super) fn eval(c: &[R; MAX_DEGREE + 1], x: R) -> (R, R) {
    let [c0, c1, c2, c3, c4] = *c;
    let ax = abs(x);
    let v = (((c4 * x + c3) * x + c2) * x + c1) * x + c0;
    let m = (((abs(c4) * ax + abs(c3)) * ax + abs(c2)) * ax + abs(c1)) * ax + abs(c0);
    (v, m)
}

/// The value and slope of the polynomial `c` at `x` (by Horner, written out for degree
/// four as in [`eval`]).
#[inline]
pub(super) fn eval_with_derivative(c: &[R; MAX_DEGREE + 1], x: R) -> (R, R) {
    let [c0, c1, c2, c3, c4] = *c;
    let v = c4;
    let d = v;
    let v = v * x + c3;
    let d = d * x + v;
    let v = v * x + c2;
    let d = d * x + v;
    let v = v * x + c1;
    let d = d * x + v;
    let v = v * x + c0;
    (v, d)
}

/// Derivative coefficients (ascending) of a polynomial of degree `n`.
pub(super) fn derivative(c: &[R; MAX_DEGREE + 1], n: usize) -> [R; MAX_DEGREE + 1] {
    let mut d = [0.0; MAX_DEGREE + 1];
    for (k, slot) in d.iter_mut().enumerate().take(n) {
        *slot = c.get(k + 1).copied().unwrap_or(0.0) * (k + 1) as R;
    }
    d
}

/// A cheap proof that `[lo, hi]` holds no root (nor a near-double root): with the
/// polynomial expanded around the midpoint m, p(m + h) = q0 + q1·h + … + qn·hⁿ, the value
/// cannot reach zero on |h| ≤ w (the half width) when |q0| exceeds Σ |qk|·wᵏ by more
/// than the double-root threshold. Most families' intervals hold no root, and this test
/// spares them the critical points.
pub(super) fn root_free(c: &[R; MAX_DEGREE + 1], n: usize, lo: R, hi: R) -> bool {
    let (m, w) = (0.5 * (lo + hi), 0.5 * (hi - lo));
    // Taylor shift by repeated synthetic division (Horner): q = c(x + m), written out for
    // degree four (the coefficients above the degree are zero, and stay so).
    let [mut q0, mut q1, mut q2, mut q3, q4] = *c;
    q3 += q4 * m;
    q2 += q3 * m;
    q1 += q2 * m;
    q0 += q1 * m;
    q3 += q4 * m;
    q2 += q3 * m;
    q1 += q2 * m;
    q3 += q4 * m;
    q2 += q3 * m;
    q3 += q4 * m;
    let _ = n;
    let q0 = abs(q0);
    let bound = (((abs(q4) * w + abs(q3)) * w + abs(q2)) * w + abs(q1)) * w;
    // The magnitude of the terms grows with |x|: its largest value on the interval bounds
    // the double-root threshold anywhere in it.
    let (_, magnitude) = eval(c, abs(lo).fmax(abs(hi)));
    q0 > bound + tolerance::DOUBLE_ROOT * magnitude.fmax(q0) + 4.0 * R::EPSILON * (q0 + bound)
}

/// Appends to `out` each end of `[lo, hi]` at which `c` is zero up to rounding (a root a
/// hair outside the interval), unless `out` holds it already (a root found exactly there).
pub(super) fn push_ends(c: &[R; MAX_DEGREE + 1], lo: R, hi: R, out: &mut Roots) {
    for x in [lo, hi] {
        let (f, m) = eval(c, x);
        if abs(f) <= tolerance::DOUBLE_ROOT * m && !out.contains(&x) {
            let _ = out.push(x);
        }
    }
}
