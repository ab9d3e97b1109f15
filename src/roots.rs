//! Real roots of polynomials of degree at most four, restricted to an interval.
//!
//! A quartic is solved first by Ferrari's closed form ([`quartic_in`]): its resolvent
//! cubic's largest root splits it into two quadratics, whose real roots, each taken to
//! rounding by Newton's method on the quartic itself, are the candidates. It is trusted only
//! where its roots are well apart and no point between them comes near zero; otherwise
//! (2 % of the quartics with a root that the worst-case sets solve) the general method
//! runs. That method is exact in structure and bounded in cost: the critical points of the
//! polynomial (the roots of its derivative: of a quartic's cubic in closed form, each taken
//! one Newton step further, and of a cubic's quadratic likewise) split the interval into
//! pieces on which the polynomial is monotone; each piece holds at most one
//! root, which a safeguarded Newton iteration (bisection whenever Newton leaves the
//! bracket) finds in at most [`MAX_ITERATIONS`] steps. A critical point at which the
//! polynomial is zero up to rounding is a double root and is reported as such. No root in
//! the interval is missed, whatever the conditioning; close pairs of roots are separated by
//! their critical point.

use crate::bounds::{MAX_DEGREE, MAX_ITERATIONS, MAX_ROOTS, QUARTIC_CRITICAL, QUARTIC_POLISH};
use crate::math::abs;
use crate::tolerance;

/// The roots found, in no particular order; a near-double root may appear more than once.
pub(crate) type Roots = heapless::Vec<f64, MAX_ROOTS>;

/// Horner evaluation of `c[0] + c[1] x + … + c[4] x^4` and of the sum of the magnitudes of
/// its terms (the scale against which a value counts as zero). Written out for degree four
/// whatever the degree: the coefficients above it are zero, and a zero leading term
/// leaves every value bit for bit the same (0·x + c = c for finite x), without a loop or
/// an index check per term.
#[inline]
fn eval(c: &[f64; MAX_DEGREE + 1], x: f64) -> (f64, f64) {
    let [c0, c1, c2, c3, c4] = *c;
    let ax = abs(x);
    let v = (((c4 * x + c3) * x + c2) * x + c1) * x + c0;
    let m = (((abs(c4) * ax + abs(c3)) * ax + abs(c2)) * ax + abs(c1)) * ax + abs(c0);
    (v, m)
}

/// The value and slope of the polynomial `c` at `x` (by Horner, written out for degree
/// four as in [`eval`]).
#[inline]
fn eval_with_derivative(c: &[f64; MAX_DEGREE + 1], x: f64) -> (f64, f64) {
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
fn derivative(c: &[f64; MAX_DEGREE + 1], n: usize) -> [f64; MAX_DEGREE + 1] {
    let mut d = [0.0; MAX_DEGREE + 1];
    for (k, slot) in d.iter_mut().enumerate().take(n) {
        *slot = c.get(k + 1).copied().unwrap_or(0.0) * (k + 1) as f64;
    }
    d
}

/// Bisection point of `[lo, hi]`: the geometric mean when both ends have one sign and span
/// more than a factor 16 (a root near zero in a bracket reaching to 1 is then found in tens
/// of steps, not a thousand), the arithmetic mean otherwise.
pub(crate) fn midpoint(lo: f64, hi: f64) -> f64 {
    if lo > 0.0 && hi > 16.0 * lo {
        crate::math::sqrt_pos(lo * hi)
    } else if hi < 0.0 && lo < 16.0 * hi {
        -crate::math::sqrt_pos(lo * hi)
    } else {
        0.5 * (lo + hi)
    }
}

/// Appends to `out` the roots in `[lo, hi]` of the polynomial `c` of degree `n`: every
/// sign change between consecutive critical points, refined (by [`monotone_root_from`],
/// from the root of the parabola that has zero slope at a critical end: on the 100 slowest
/// 1-DOF inputs 2.4 % fewer instructions than from the chord's), plus every critical point (or
/// interval end) where the value is zero up to rounding (a double root, or a root pair
/// closer than rounding can separate; both roots of a pair that does change sign are
/// refined as well).
fn roots_rec(c: &[f64; MAX_DEGREE + 1], n: usize, lo: f64, hi: f64, out: &mut Roots) {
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
                x0 + w * crate::math::sqrt_pos(f0 / (f0 - f1))
            } else if crit1 {
                x1 - w * crate::math::sqrt_pos(f1 / (f1 - f0))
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

/// The real roots in `[lo, hi]` of the cubic `c[0] + c[1] x + c[2] x² + c[3] x³`
/// (`c[3] != 0`), in increasing order, in closed form (Cardano's formula for one real root,
/// the trigonometric one for three), each taken one Newton step further: the critical
/// points of a quartic ([`roots_rec`]), which split it into monotone pieces. Their
/// accuracy matters little there: an error δ of a critical point moves the quartic's
/// value at it by the order of δ² (its slope vanishes there), far below the double-root
/// threshold, so no sign change is lost (a root that the error moves to the far side of
/// the point lies within that threshold of it, and the point is reported as a double
/// root); after the Newton step the error is of the order of the formula's squared.
fn cubic_in(c: &[f64; MAX_DEGREE + 1], lo: f64, hi: f64, out: &mut Roots) {
    let [c0, c1, c2, c3, _] = *c;
    let (shift, ts) = monic_cubic_roots(c2 / c3, c1 / c3, c0 / c3);
    // Polished, inside [lo, hi] (NaN is not), sorted.
    let mut xs = [0.0; 3];
    let mut n = 0;
    for &t in &ts {
        let x0 = t - shift;
        let (f, df) = eval_with_derivative(c, x0);
        let step = f / df;
        let x = if step.is_finite() { x0 - step } else { x0 };
        if x >= lo
            && x <= hi
            && let Some(slot) = xs.get_mut(n)
        {
            *slot = x;
            n += 1;
        }
    }
    let xs = xs.get_mut(..n).unwrap_or(&mut []);
    crate::math::sort(xs);
    for &x in xs.iter() {
        let _ = out.push(x);
    }
}

/// cos x for 0 ≤ x ≤ π/3, by its Taylor series to x¹⁶ (the next term is below 2e-15 there).
/// (`libm::cos` reduces any argument, with tables: 8.2 KB more flash in the firmware image.)
fn cos_small(x: f64) -> f64 {
    let y = x * x;
    // 1 − y/2! + y²/4! − … + y⁸/16!, by Horner: c ← 1 − y/((2k)(2k − 1))·c.
    let mut c = 1.0;
    for k in (1..=8u32).rev() {
        let n = f64::from(2 * k);
        c = 1.0 - y / (n * (n - 1.0)) * c;
    }
    c
}

/// The roots in `[lo, hi]` of the quadratic `c[0] + c[1] x + c[2] x²` (`c[2] != 0`), in
/// increasing order, by the cancellation-free formula; a vertex within rounding of zero
/// (a double root) is reported once.
fn quadratic_in(c: &[f64; MAX_DEGREE + 1], lo: f64, hi: f64, out: &mut Roots) {
    let (c0, c1, c2) = (
        c.first().copied().unwrap_or(0.0),
        c.get(1).copied().unwrap_or(0.0),
        c.get(2).copied().unwrap_or(0.0),
    );
    let disc = c1 * c1 - 4.0 * c2 * c0;
    let scale = c1 * c1 + abs(4.0 * c2 * c0);
    let mut push = |x: f64| {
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
    let r = crate::math::sqrt_pos(disc);
    let q = -0.5 * (c1 + if c1 < 0.0 { -r } else { r });
    let (x1, x2) = (q / c2, c0 / q);
    let (a, b) = if x1 <= x2 { (x1, x2) } else { (x2, x1) };
    push(a);
    push(b);
}

/// The real roots in `[lo, hi]` of `c[0] + c[1] x + … + c[4] x^4` (see [`roots_rec`]). Leading
/// coefficients may be zero (the degree drops).
#[must_use]
pub(crate) fn roots_in(c: [f64; MAX_DEGREE + 1], lo: f64, hi: f64) -> Roots {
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
        for x in [lo, hi] {
            let (f, m) = eval(&c, x);
            // (Not twice: a root found exactly on the end.)
            if abs(f) <= tolerance::DOUBLE_ROOT * m && !out.contains(&x) {
                let _ = out.push(x);
            }
        }
        return out;
    }
    if n == 4 && quartic_in(&c, lo, hi, &mut out) {
        return out;
    }
    out.clear();
    roots_rec(&c, n, lo, hi, &mut out);
    out
}

/// The real roots in `[lo, hi]` of the quartic `c` (`c[4] != 0`) by Ferrari's closed form,
/// each polished by Newton's method on `c`, plus an end within rounding of a root (as
/// [`roots_in`] reports them); `false` (`out` then unspecified) where the closed form cannot
/// be trusted to separate the roots: a leading term small against the others on the
/// interval (the degree nearly drops), roots near one another or a complex pair near the
/// real axis (a near-double root, or a critical point between two roots or near the pair
/// where the quartic comes within rounding of zero, which the search reports as a root),
/// a polish that does not settle. Those are left to [`roots_rec`], which misses no root
/// whatever the conditioning. Only the roots that may lie in the interval are polished.
/// Over the 80,000 inputs of the worst-case sets (fixed and `--seed 20261214`, 1/3/6/7
/// DOFs) it took 9,761 of the 9,914 quartics it was given and found the same roots as
/// [`roots_rec`] to 1e-9 in each.
fn quartic_in(c: &[f64; MAX_DEGREE + 1], lo: f64, hi: f64, out: &mut Roots) -> bool {
    let [c0, c1, c2, c3, c4] = *c;
    let x_max = abs(lo).max(abs(hi));
    let (_, magnitude) = eval(c, x_max);
    let lead = abs(c4) * (x_max * x_max) * (x_max * x_max);
    if !(lead > tolerance::QUARTIC_DEGENERATE * magnitude) {
        return false;
    }
    // x⁴ + a x³ + b x² + e x + f; with x = y − a/4: y⁴ + p y² + q y + r.
    let inv = 1.0 / c4;
    let (a, b, e, f) = (c3 * inv, c2 * inv, c1 * inv, c0 * inv);
    let shift = 0.25 * a;
    let a2 = a * a;
    let p = b - 0.375 * a2;
    let q = e - 0.5 * a * b + 0.125 * a2 * a;
    let r = f - 0.25 * a * e + 0.0625 * a2 * b - (3.0 / 256.0) * a2 * a2;
    // Ferrari: y⁴ + p y² + q y + r = (y² + p/2 + m)² − (s·y − q/(2s))², s = √(2m), where m
    // is a root of the resolvent m³ + p m² + (p²/4 − r) m − q²/8 (the largest, positive
    // where q ≠ 0).
    let m = largest_cubic_root(p, 0.25 * p * p - r, -0.125 * q * q);
    let scale = abs(p) + crate::math::sqrt_pos(abs(r)) + crate::math::sqrt_pos(abs(q));
    if !(m > tolerance::QUARTIC_DEGENERATE * scale) {
        return false;
    }
    let sq = crate::math::sqrt_pos(2.0 * m);
    let half_q = 0.5 * q / sq;
    // y² − s·y + (p/2 + m + q/(2s)) and y² + s·y + (p/2 + m − q/(2s)); the real parts of
    // their complex pairs.
    let mut ys = [f64::NAN; 4];
    let mut centres = [f64::NAN; 2];
    for (k, (bq, tq)) in [(-sq, 0.5 * p + m + half_q), (sq, 0.5 * p + m - half_q)]
        .into_iter()
        .enumerate()
    {
        let disc = bq * bq - 4.0 * tq;
        if !(abs(disc) > tolerance::QUARTIC_DEGENERATE * (bq * bq + 4.0 * abs(tq))) {
            return false;
        }
        if disc > 0.0 {
            let root = crate::math::sqrt_pos(disc);
            let big = -0.5 * (bq + if bq < 0.0 { -root } else { root });
            if let Some(y) = ys.get_mut(2 * k) {
                *y = big;
            }
            if let Some(y) = ys.get_mut(2 * k + 1) {
                *y = tq / big;
            }
        } else if let Some(centre) = centres.get_mut(k) {
            *centre = -0.5 * bq - shift;
        }
    }
    // Polished on `c` itself where they may lie in the interval (the others only enter the
    // tests below, against a separation far above the closed form's error).
    let apart = crate::math::sqrt_pos(tolerance::QUARTIC_DEGENERATE);
    let reach = apart * x_max;
    let settle = |mut x: f64| {
        let mut last = f64::INFINITY;
        for _ in 0..QUARTIC_POLISH {
            let (fx, dfx) = eval_with_derivative(c, x);
            let step = fx / dfx;
            if !step.is_finite() {
                return None;
            }
            let size = abs(x) + x_max;
            // Settled: a step within rounding, or one that no longer shrinks where it is
            // already tiny (the rounding of f, amplified by a small slope).
            if abs(step) <= tolerance::QUARTIC_SETTLE * size && abs(step) >= 0.5 * last {
                return Some(x);
            }
            x -= step;
            if abs(step) <= tolerance::NEWTON_ROUNDING_ULPS * f64::EPSILON * size {
                return Some(x);
            }
            last = abs(step);
        }
        None
    };
    let mut real = [0.0; 4];
    let mut n = 0;
    for &y in &ys {
        if !y.is_finite() {
            continue;
        }
        let x = y - shift;
        let x = if x >= lo - reach && x <= hi + reach {
            let Some(x) = settle(x) else {
                return false;
            };
            x
        } else {
            x
        };
        if let Some(slot) = real.get_mut(n) {
            *slot = x;
            n += 1;
        }
    }
    // Two real roots close together (one from each factor: a pair in one factor has a
    // small discriminant): a near-double root, left to `roots_rec`. So is any point
    // between two real roots, or at a complex pair's real part, where the quartic comes
    // within [`tolerance::QUARTIC_NEAR`] of what `roots_rec` reports as a near-double root at a
    // critical point (which lies near there).
    let real = real.get_mut(..n).unwrap_or(&mut []);
    crate::math::sort(real);
    // Where the value at x comes within [`tolerance::QUARTIC_NEAR`] of the threshold, the
    // critical point near x decides ([`critical_near_double`]).
    let near_double = |x: f64, width: f64| {
        x >= lo && x <= hi && {
            let (fx, mx) = eval(c, x);
            abs(fx) <= tolerance::QUARTIC_NEAR * tolerance::DOUBLE_ROOT * mx
                && critical_near_double(c, x, width, lo, hi)
        }
    };
    for pair in real.windows(2) {
        if let [x, y] = *pair
            && (!(y - x > apart * (abs(x).max(abs(y)).max(x_max)))
                || near_double(0.5 * (x + y), 0.5 * (y - x)))
        {
            return false;
        }
    }
    if centres.iter().any(|&x| near_double(x, reach)) {
        return false;
    }
    for &x in real.iter() {
        if x >= lo && x <= hi {
            let _ = out.push(x);
        }
    }
    // An end within rounding of a root (a root a hair outside), once.
    for x in [lo, hi] {
        let (fx, mx) = eval(c, x);
        if abs(fx) <= tolerance::DOUBLE_ROOT * mx && !out.contains(&x) {
            let _ = out.push(x);
        }
    }
    true
}

/// Whether the critical point of the quartic `c` near `x` (Newton's method on the slope,
/// from `x`; its error moves the quartic's value there only by its square) is one that
/// [`roots_rec`] reports as a near-double root, within
/// [`tolerance::QUARTIC_CRITICAL_NEAR`]; also where that point is not found within
/// `width` of `x` inside [lo, hi] (then the search decides). Rare: out of line.
#[cold]
#[inline(never)]
fn critical_near_double(c: &[f64; MAX_DEGREE + 1], x: f64, width: f64, lo: f64, hi: f64) -> bool {
    let [_, c1, c2, c3, c4] = *c;
    let slope = [c1, 2.0 * c2, 3.0 * c3, 4.0 * c4, 0.0];
    let mut xc = x;
    for _ in 0..QUARTIC_CRITICAL {
        let (d1, d2) = eval_with_derivative(&slope, xc);
        xc -= d1 / d2;
    }
    let (fc, mc) = eval(c, xc);
    // (NaN-safe: a point not found, or a NaN value, counts as near-double.)
    let found = abs(xc - x) <= width && xc >= lo && xc <= hi;
    let clear = abs(fc) > tolerance::QUARTIC_CRITICAL_NEAR * tolerance::DOUBLE_ROOT * mc;
    !(found && clear)
}

/// The real roots of the monic cubic x³ + a x² + b x + e in closed form, as t − shift for
/// each t returned (NaN where there is none), the largest first: Cardano's formula where
/// it has one real root, the trigonometric one where three (shared by [`cubic_in`] and
/// [`largest_cubic_root`]).
#[inline]
fn monic_cubic_roots(a: f64, b: f64, e: f64) -> (f64, [f64; 3]) {
    // With x = t − a/3: t³ + p t + q.
    let shift = a * (1.0 / 3.0);
    let p = b - a * shift;
    let q = (2.0 / 27.0) * a * a * a - b * shift + e;
    let h = 0.25 * q * q + (1.0 / 27.0) * p * p * p;
    let mut ts = [f64::NAN; 3];
    if h > 0.0 {
        // One real root: t = u − p/(3u), u³ = −q/2 − sign(q)·√h (no cancellation).
        let r = crate::math::sqrt_pos(h);
        let u = crate::math::cbrt(-0.5 * q - if q < 0.0 { -r } else { r });
        if let Some(t) = ts.first_mut() {
            *t = if u == 0.0 { 0.0 } else { u - p / (3.0 * u) };
        }
    } else {
        // Three real roots (p ≤ 0): the largest t1 = 2√(−p/3)·cos(φ/3), cos φ =
        // (−q/2)/√(−p/3)³, φ ∈ [0, π]; the others from t³ + p t + q = (t − t1)(t² + t1 t +
        // t1² + p).
        let m = crate::math::sqrt_pos(-p * (1.0 / 3.0));
        let cos_phi = if m > 0.0 {
            (-0.5 * q / (m * m * m)).clamp(-1.0, 1.0)
        } else {
            0.0
        };
        let t1 = 2.0 * m * cos_small(libm::acos(cos_phi) * (1.0 / 3.0));
        let r = crate::math::sqrt_pos(-3.0 * t1 * t1 - 4.0 * p);
        ts = [t1, -0.5 * (t1 + r), -0.5 * (t1 - r)];
    }
    (shift, ts)
}

/// The largest real root of the monic cubic x³ + a x² + b x + e ([`monic_cubic_roots`]),
/// taken one Newton step further.
fn largest_cubic_root(a: f64, b: f64, e: f64) -> f64 {
    let (shift, [t, _, _]) = monic_cubic_roots(a, b, e);
    let x = t - shift;
    let f = ((x + a) * x + b) * x + e;
    let df = (3.0 * x + 2.0 * a) * x + b;
    let step = f / df;
    if step.is_finite() { x - step } else { x }
}

/// A cheap proof that `[lo, hi]` holds no root (nor a near-double root): with the
/// polynomial expanded around the midpoint m, p(m + h) = q0 + q1·h + … + qn·hⁿ, the value
/// cannot reach zero on |h| ≤ w (the half width) when |q0| exceeds Σ |qk|·wᵏ by more
/// than the double-root threshold. Most families' intervals hold no root, and this test
/// spares them the critical points.
fn root_free(c: &[f64; MAX_DEGREE + 1], n: usize, lo: f64, hi: f64) -> bool {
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
    let (_, magnitude) = eval(c, abs(lo).max(abs(hi)));
    q0 > bound + tolerance::DOUBLE_ROOT * magnitude.max(q0) + 4.0 * f64::EPSILON * (q0 + bound)
}

/// Whether a Newton `step` from `x`, after a Newton step of length `before` (0 if the
/// last step was none), ends the iteration: it is below `within` of the iterate
/// ([`tolerance::FINAL_NEWTON_STEP`] where the root sets a duration,
/// [`tolerance::FIXED_NEWTON_STEP`] in step 2) and under a thousandth of the step
/// before (quadratic convergence shows as the square; a crawl along a square-root corner,
/// where the slope grows without bound and the steps shrink slowly, does not qualify).
pub(crate) fn converged(within: f64, step: f64, before: f64, x: f64) -> bool {
    abs(step) <= within * abs(x) && abs(step) <= 1e-3 * before
}

/// The root of a function `f` (value and slope) that is monotone on `[lo, hi]` with `f_lo`
/// and `f_hi` of opposite signs. Newton steps are taken while they stay in the bracket and
/// are at most half the step before the last (a root of high multiplicity, or a start far
/// away, makes Newton crawl; a slope that is not finite gives no step); otherwise the bracket is
/// bisected; at most [`MAX_ITERATIONS`] steps; a step below `within` of the iterate ends
/// the search (see [`converged`]). A NaN value (outside the function's domain)
/// ends the search. Returns the iterate with the smallest |f| seen.
pub(crate) fn monotone_root(
    lo: f64,
    f_lo: f64,
    hi: f64,
    f_hi: f64,
    within: f64,
    f: &impl Fn(f64) -> (f64, f64),
) -> f64 {
    // Start at the secant point of the bracket (the root of the chord), not the midpoint:
    // on a monotone piece it is the better first guess.
    let secant = lo - f_lo * (hi - lo) / (f_hi - f_lo);
    monotone_root_from(lo, f_lo, hi, secant, within, f)
}

/// [`monotone_root`] from the first guess `start` (the midpoint if it is not strictly
/// inside the bracket; the value at `hi` is not needed, only the sign of `f_lo`), with the
/// relative last step `within` (see [`converged`]) in place of
/// [`tolerance::FINAL_NEWTON_STEP`].
pub(crate) fn monotone_root_from(
    mut lo: f64,
    f_lo: f64,
    mut hi: f64,
    start: f64,
    within: f64,
    f: &impl Fn(f64) -> (f64, f64),
) -> f64 {
    let rising = f_lo < 0.0;
    let mut x = if start > lo && start < hi {
        start
    } else {
        midpoint(lo, hi)
    };
    let mut best = (f64::INFINITY, x);
    // The last step and the one before it: a Newton step is taken only if it is at most
    // half the step before the last (as in Press et al.'s `rtsafe`). Against the last step
    // alone, a root at a bracket's end would be approached by bisection only: after one
    // bisection, every Newton step (the distance to that end) is twice the bisection's.
    let mut last_step = hi - lo;
    let mut step_before = hi - lo;
    // Whether a step overshooting an end was taken onto it.
    let mut landed = false;
    // The last Newton step taken (0 before the first): the evidence of convergence.
    let mut last_newton = 0.0;
    let mut tally = crate::stats::Tally::new(crate::stats::Loop::RootRefine);
    for _ in 0..MAX_ITERATIONS {
        tally.tick();
        let (fx, dfx) = f(x);
        if fx.is_nan() {
            break;
        }
        if abs(fx) < best.0 {
            best = (abs(fx), x);
        }
        if fx == 0.0 {
            return x;
        }
        if (fx < 0.0) == rising {
            lo = x;
        } else {
            hi = x;
        }
        let newton = x - fx / dfx;
        // Converged: the step is within rounding of the iterate (further steps would only
        // oscillate by an ulp, and the safeguard would turn them into bisections).
        let rounding = tolerance::NEWTON_ROUNDING_ULPS * f64::EPSILON * (abs(x) + abs(newton - x));
        if abs(newton - x) <= rounding {
            break;
        }
        // Converging: a step this small, inside the bracket, after one that was far longer
        // (the iteration converges quadratically there, not crawling along a square-root
        // corner where a steep slope makes every step look small), leaves an error of the
        // order of its square, below rounding; it is taken without evaluating the
        // function once more to see it vanish.
        if converged(within, newton - x, last_newton, x) && newton > lo && newton < hi {
            return newton;
        }
        // Ends included: Newton may land exactly on a root that an earlier iterate bounded;
        // one that overshoots an end by rounding lands on the end (see
        // `tolerance::NEWTON_ROUNDING_ULPS`).
        let next = if newton >= lo && newton <= hi {
            if 2.0 * abs(newton - x) <= step_before {
                newton
            } else {
                midpoint(lo, hi)
            }
        } else {
            // (Once: from an end within rounding of the root, a residual at the level of
            // its rounding can send the next step over the other end, and so on.)
            let end = if newton > hi { hi } else { lo };
            if !landed && abs(newton - end) <= rounding {
                landed = true;
                end
            } else {
                midpoint(lo, hi)
            }
        };
        #[allow(clippy::float_cmp)] // exact: a fixed point of the iteration
        if next == x || !(hi > lo) {
            break;
        }
        #[allow(clippy::float_cmp)] // exact: whether the Newton step was the one taken
        {
            last_newton = if next == newton { abs(next - x) } else { 0.0 };
        }
        step_before = last_step;
        last_step = abs(next - x);
        x = next;
    }
    best.1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_roots(r: &[f64]) -> [f64; 5] {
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
        r.sort_unstable_by(f64::total_cmp);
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

    /// scale·Π(x − ri) for the roots `r`, or, with `width`, with the complex pair
    /// r2 ± i·width in place of r2 and r3 (ascending coefficients).
    fn quartic(r: [f64; 4], width: Option<f64>, scale: f64) -> [f64; 5] {
        let [a, b, d, e] = r;
        if let Some(w) = width {
            let (q1, q0) = (-2.0 * d, d * d + w * w);
            let (p1, p0) = (-(a + b), a * b);
            [p0 * q0, p1 * q0 + p0 * q1, q0 + p1 * q1 + p0, q1 + p1, 1.0].map(|x| scale * x)
        } else {
            let s1 = a + b + d + e;
            let s2 = a * b + a * d + a * e + b * d + b * e + d * e;
            let s3 = a * b * d + a * b * e + a * d * e + b * d * e;
            [a * b * d * e, -s3, s2, -s1, 1.0].map(|x| scale * x)
        }
    }

    #[test]
    fn quartic_roots_from_closed_form_critical_points() {
        // Quartics from known roots (a pair 1e-3 apart or closer, a double root: a
        // tangency; or a complex pair), on intervals that cut some of them: every real
        // root inside is found, and every point reported is a root or a near-double one.
        let mut uniform = crate::math::xorshift(0x5eed_cafe);
        let mut next = move || uniform() * 2.0 - 1.0;
        let mut compared = 0;
        for k in 0..50_000 {
            let mut r = [next(), next(), next(), next()];
            let pair = k % 4 < 2;
            match k % 4 {
                0 => r[1] = r[0] + 1e-3 * next(),
                1 => r[1] = r[0],
                _ => {}
            }
            let scale = 0.1 + next().abs() * 10.0;
            let [a, b, d, e] = r;
            // (No other cluster: three roots within a hundredth are beyond any tolerance.)
            let apart = |x: f64, y: f64| (x - y).abs() > 1e-2;
            let others = [(a, d), (a, e), (b, d), (b, e), (d, e)];
            if !others.iter().all(|&(x, y)| apart(x, y)) || (!pair && !apart(a, b)) {
                continue;
            }
            let complex = k % 3 == 0;
            let c = quartic([a, b, d, e], complex.then(|| 0.05 + next().abs()), scale);
            let (lo, hi) = (-0.9 + 0.2 * next(), 0.9 + 0.2 * next());
            let found = roots_in(c, lo, hi);
            for &x in &found {
                let (f, m) = eval(&c, x);
                assert!(
                    f.abs() <= tolerance::DOUBLE_ROOT * m
                        || r.iter().any(|&y| (x - y).abs() <= 1e-6),
                    "case {k}: {x} is no root ({f:e}) of {c:?}"
                );
            }
            let real = if complex { &r[..2] } else { &r[..] };
            for (i, &x) in real.iter().enumerate() {
                if x > lo + 1e-3 && x < hi - 1e-3 {
                    let tol = if pair && i < 2 { 1e-3 } else { 1e-6 };
                    assert!(
                        found.iter().any(|&y| (x - y).abs() <= tol),
                        "case {k}: root {x} not among {found:?} (roots {r:?}, {lo}..{hi})"
                    );
                    compared += 1;
                }
            }
        }
        assert!(compared > 40_000, "only {compared} roots compared");
    }

    #[test]
    fn quartic_closed_form_agrees_with_the_monotone_pieces() {
        // Random quartics (four real roots, or two and a complex pair, some pairs close,
        // some double): where the closed form takes the quartic, it reports the roots the
        // search over monotone pieces finds, to 1e-9, and no other; it leaves close pairs
        // and double roots to that search.
        let mut uniform = crate::math::xorshift(0x0dd_ba11);
        let mut next = move || uniform() * 2.0 - 1.0;
        let (mut taken, mut left) = (0, 0);
        for k in 0..50_000 {
            let r = [next(), next(), next(), next()];
            let near = match k % 5 {
                0 => 1e-4,
                1 => 0.0,
                _ => 1.0,
            };
            let b = r[0] + near * (r[1] - r[0]);
            let (a, d, e) = (r[0], r[2], r[3]);
            let scale = 0.1 + next().abs() * 10.0;
            let c = quartic(
                [a, b, d, e],
                (k % 3 == 0).then(|| 0.05 + next().abs()),
                scale,
            );
            let (lo, hi) = (-0.9 + 0.2 * next(), 0.9 + 0.2 * next());
            let mut closed = Roots::new();
            if !quartic_in(&c, lo, hi, &mut closed) {
                left += 1;
                continue;
            }
            taken += 1;
            let mut rec = Roots::new();
            roots_rec(&c, 4, lo, hi, &mut rec);
            let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * (1.0 + x.abs());
            for (these, those) in [(&closed, &rec), (&rec, &closed)] {
                for &x in these.iter() {
                    assert!(
                        those.iter().any(|&y| close(x, y)),
                        "case {k}: {x} only in {these:?}, not {those:?} ({c:?} on {lo}..{hi})"
                    );
                }
            }
        }
        assert!(taken > 25_000 && left > 5_000, "taken {taken}, left {left}");
    }

    #[test]
    fn root_on_interval_end() {
        let c = from_roots(&[0.0, 2.0]);
        let r = roots_in(c, 0.0, 1.0);
        assert_eq!(r.len(), 1);
        assert!(r[0].abs() < 1e-300);
    }
}
