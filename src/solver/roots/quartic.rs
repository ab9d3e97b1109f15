//! Closed forms of the cubic (Cardano's formula for one real root, the trigonometric one
//! for three; [`cubic_in`], [`largest_cubic_root`]) and of the quartic (Ferrari's, through
//! the resolvent cubic's largest root; [`quartic_in`]), each root taken to rounding by
//! Newton's method on the polynomial itself.

use super::super::R;
use super::super::math::abs;
use super::super::tolerance;
use super::Roots;
use super::eval::{eval, eval_with_derivative, push_ends};
use crate::bounds::{MAX_DEGREE, QUARTIC_CRITICAL, QUARTIC_POLISH};
use crate::float::sealed::Elementary as _;

/// The real roots in `[lo, hi]` of the cubic `c[0] + c[1] x + c[2] x² + c[3] x³`
/// (`c[3] != 0`), in increasing order, in closed form (Cardano's formula for one real root,
/// the trigonometric one for three), each taken one Newton step further: the critical
/// points of a quartic ([`roots_rec`]), which split it into monotone pieces. Their
/// accuracy matters little there: an error δ of a critical point moves the quartic's
/// value at it by the order of δ² (its slope vanishes there), far below the double-root
/// threshold, so no sign change is lost (a root that the error moves to the far side of
/// the point lies within that threshold of it, and the point is reported as a double
/// root); after the Newton step the error is of the order of the formula's squared.
///
/// [`roots_rec`]: super::poly::roots_rec
pub(super) fn cubic_in(c: &[R; MAX_DEGREE + 1], lo: R, hi: R, out: &mut Roots) {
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
    super::super::math::sort(xs);
    for &x in xs.iter() {
        let _ = out.push(x);
    }
}

/// cos x for 0 ≤ x ≤ π/3, by its Taylor series to x¹⁶ (the next term is below 2e-15 there).
/// (Not `libm::cos`: it reduces any argument, with tables the firmware image would carry.)
fn cos_small(x: R) -> R {
    let y = x * x;
    // 1 − y/2! + y²/4! − … + y⁸/16!, by Horner: c ← 1 − y/((2k)(2k − 1))·c.
    let mut c = 1.0;
    for k in (1..=8u16).rev() {
        let n = R::from(2 * k);
        c = 1.0 - y / (n * (n - 1.0)) * c;
    }
    c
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
/// Where it takes a quartic, it finds the roots [`roots_rec`] finds (the test
/// `quartic_closed_form_agrees_with_the_monotone_pieces`).
///
/// [`roots_rec`]: super::poly::roots_rec
/// [`roots_in`]: super::roots_in
pub(super) fn quartic_in(c: &[R; MAX_DEGREE + 1], lo: R, hi: R, out: &mut Roots) -> bool {
    let c4 = c[4];
    let x_max = abs(lo).fmax(abs(hi));
    let (_, magnitude) = eval(c, x_max);
    let lead = abs(c4) * (x_max * x_max) * (x_max * x_max);
    if !(lead > tolerance::QUARTIC_DEGENERATE * magnitude) {
        return false;
    }
    let Some(Ferrari { shift, ys, centres }) = ferrari(c) else {
        return false;
    };
    // Polished on `c` itself where they may lie in the interval (the others only enter the
    // tests below, against a separation far above the closed form's error).
    let apart = super::super::math::sqrt_pos(tolerance::QUARTIC_DEGENERATE);
    let reach = apart * x_max;
    let mut real = [0.0; 4];
    let mut n = 0;
    for &y in &ys {
        if !y.is_finite() {
            continue;
        }
        let x = y - shift;
        let x = if x >= lo - reach && x <= hi + reach {
            let Some(x) = settle(c, x, x_max) else {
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
    super::super::math::sort(real);
    // Where the value at x comes within [`tolerance::QUARTIC_NEAR`] of the threshold, the
    // critical point near x decides ([`critical_near_double`]).
    let near_double = |x: R, width: R| {
        x >= lo && x <= hi && {
            let (fx, mx) = eval(c, x);
            abs(fx) <= tolerance::QUARTIC_NEAR * tolerance::DOUBLE_ROOT * mx
                && critical_near_double(c, x, width, lo, hi)
        }
    };
    for pair in real.windows(2) {
        if let [x, y] = *pair
            && (!(y - x > apart * (abs(x).fmax(abs(y)).fmax(x_max)))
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
    push_ends(c, lo, hi, out);
    true
}

/// Root `x` of the quartic `c` polished by Newton's method until it settles (at most
/// [`QUARTIC_POLISH`] steps; `x_max` the interval's largest magnitude); `None` where it
/// does not.
#[inline]
fn settle(c: &[R; MAX_DEGREE + 1], mut x: R, x_max: R) -> Option<R> {
    let mut last = R::INFINITY;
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
        if abs(step) <= tolerance::NEWTON_ROUNDING_ULPS * R::EPSILON * size {
            return Some(x);
        }
        last = abs(step);
    }
    None
}

/// The candidates of Ferrari's closed form (see [`ferrari`]).
struct Ferrari {
    /// x = y − shift.
    shift: R,
    /// The real roots y of the two quadratic factors (NaN where a factor has none).
    ys: [R; 4],
    /// The real parts x of the factors' complex pairs (NaN where a factor has real roots).
    centres: [R; 2],
}

/// Ferrari's closed form of the quartic `c` (`c[4] != 0`): the depressed quartic, its
/// resolvent cubic's largest root m, and the two quadratic factors it gives; `None` where
/// m or a factor's discriminant lies within rounding of zero (a degenerate split, or a
/// double root of a factor).
#[inline]
fn ferrari(c: &[R; MAX_DEGREE + 1]) -> Option<Ferrari> {
    let [c0, c1, c2, c3, c4] = *c;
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
    let scale =
        abs(p) + super::super::math::sqrt_pos(abs(r)) + super::super::math::sqrt_pos(abs(q));
    if !(m > tolerance::QUARTIC_DEGENERATE * scale) {
        return None;
    }
    let sq = super::super::math::sqrt_pos(2.0 * m);
    let half_q = 0.5 * q / sq;
    // y² − s·y + (p/2 + m + q/(2s)) and y² + s·y + (p/2 + m − q/(2s)); the real parts of
    // their complex pairs.
    let mut ys = [R::NAN; 4];
    let mut centres = [R::NAN; 2];
    for (k, (bq, tq)) in [(-sq, 0.5 * p + m + half_q), (sq, 0.5 * p + m - half_q)]
        .into_iter()
        .enumerate()
    {
        let disc = bq * bq - 4.0 * tq;
        if !(abs(disc) > tolerance::QUARTIC_DEGENERATE * (bq * bq + 4.0 * abs(tq))) {
            return None;
        }
        if disc > 0.0 {
            let root = super::super::math::sqrt_pos(disc);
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
    Some(Ferrari { shift, ys, centres })
}

/// Whether the critical point of the quartic `c` near `x` (Newton's method on the slope,
/// from `x`; its error moves the quartic's value there only by its square) is one that
/// [`roots_rec`] reports as a near-double root, within
/// [`tolerance::QUARTIC_CRITICAL_NEAR`]; also where that point is not found within
/// `width` of `x` inside [lo, hi] (then the search decides). Rare: out of line.
///
/// [`roots_rec`]: super::poly::roots_rec
#[cold]
#[inline(never)]
fn critical_near_double(c: &[R; MAX_DEGREE + 1], x: R, width: R, lo: R, hi: R) -> bool {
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
fn monic_cubic_roots(a: R, b: R, e: R) -> (R, [R; 3]) {
    // With x = t − a/3: t³ + p t + q.
    let shift = a * (1.0 / 3.0);
    let p = b - a * shift;
    let q = (2.0 / 27.0) * a * a * a - b * shift + e;
    let h = 0.25 * q * q + (1.0 / 27.0) * p * p * p;
    let mut ts = [R::NAN; 3];
    if h > 0.0 {
        // One real root: t = u − p/(3u), u³ = −q/2 − sign(q)·√h (no cancellation).
        let r = super::super::math::sqrt_pos(h);
        let u = super::super::math::cbrt(-0.5 * q - if q < 0.0 { -r } else { r });
        if let Some(t) = ts.first_mut() {
            *t = if u == 0.0 { 0.0 } else { u - p / (3.0 * u) };
        }
    } else {
        // Three real roots (p ≤ 0): the largest t1 = 2√(−p/3)·cos(φ/3), cos φ =
        // (−q/2)/√(−p/3)³, φ ∈ [0, π]; the others from t³ + p t + q = (t − t1)(t² + t1 t +
        // t1² + p).
        let m = super::super::math::sqrt_pos(-p * (1.0 / 3.0));
        let cos_phi = if m > 0.0 {
            (-0.5 * q / (m * m * m)).clamp(-1.0, 1.0)
        } else {
            0.0
        };
        let t1 = 2.0 * m * cos_small(super::super::math::acos(cos_phi) * (1.0 / 3.0));
        let r = super::super::math::sqrt_pos(-3.0 * t1 * t1 - 4.0 * p);
        ts = [t1, -0.5 * (t1 + r), -0.5 * (t1 - r)];
    }
    (shift, ts)
}

/// The largest real root of the monic cubic x³ + a x² + b x + e ([`monic_cubic_roots`]),
/// taken one Newton step further.
fn largest_cubic_root(a: R, b: R, e: R) -> R {
    let (shift, [t, _, _]) = monic_cubic_roots(a, b, e);
    let x = t - shift;
    let f = ((x + a) * x + b) * x + e;
    let df = (3.0 * x + 2.0 * a) * x + b;
    let step = f / df;
    if step.is_finite() { x - step } else { x }
}

#[cfg(test)]
mod tests {
    use super::super::poly::roots_rec;
    use super::super::roots_in;
    use super::*;

    /// scale·Π(x − ri) for the roots `r`, or, with `width`, with the complex pair
    /// r2 ± i·width in place of r2 and r3 (ascending coefficients).
    fn quartic(r: [R; 4], width: Option<R>, scale: R) -> [R; 5] {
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
        let mut uniform = super::super::super::math::xorshift(0x5eed_cafe);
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
            let apart = |x: R, y: R| (x - y).abs() > 1e-2;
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
        let mut uniform = super::super::super::math::xorshift(0x0dd_ba11);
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
            let close = |x: R, y: R| (x - y).abs() <= 1e-9 * (1.0 + x.abs());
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
}
