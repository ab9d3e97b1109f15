//! Roots of a function of one variable through its values at fixed sample points, as step
//! 2's families need them: the function may be undefined (`None`) outside a domain that
//! the samples straddle, and each root found is offered to the caller's check, the search
//! going on where it is refused. [`scan`] walks the samples; a sign change is refined by
//! [`monotone_root`] where the function grows and has a slope (step 2's cruise residual),
//! otherwise by Illinois steps ([`illinois`]); the edge of the domain between a sample
//! inside it and one outside is found by [`edge`].

use super::super::R;
use super::super::math::abs;
use super::super::tolerance;
use super::monotone::{midpoint, monotone_root};
use crate::bounds::{EDGE_BISECTIONS, ROOT_BISECTIONS};
use crate::float::sealed::Elementary as _;

/// Offers to `accept` the roots of the residual `sloped` (its value and slope) between the
/// sorted sample points `xs` until `accept` takes one; `false` if it takes none.
///
/// With `increasing`, the residual grows strictly over its domain and its slope is known:
/// sign changes are refined by Newton's method, and no edge is searched beyond a sample
/// above zero (or before one below). Otherwise the slope is ignored and sign changes are
/// refined by Illinois steps. Between a sample inside the domain and one outside, the
/// domain's edge is located ([`edge`]; by Newton steps on `margin`, the family's
/// continuous margin to its edge, where it has one) and the piece up to it searched,
/// unless the two lie at most `gap` apart: the sample inside then stands for the edge.
/// Where no sign change yields a root that `accept` takes, the sample closest to zero is
/// offered (a tangency: a double root shows no sign change) if its residual is at most
/// `tolerable()`, the largest residual the caller's check can pass.
pub(crate) fn scan(
    xs: &[R],
    sloped: &impl Fn(R) -> Option<(R, R)>,
    margin: &impl Fn(R) -> (R, R),
    increasing: bool,
    gap: R,
    tolerable: &impl Fn() -> R,
    accept: &mut impl FnMut(R) -> bool,
) -> bool {
    let residual = &|x: R| sloped(x).map(|(r, _)| r);
    let mut prev: Option<(R, Option<R>)> = None;
    // The sample closest to a root: a tangency (a double root, as on the edge of the
    // feasible durations, just above an extremal one) shows no sign change.
    let mut closest: Option<(R, R)> = None;
    for &x in xs {
        let fx = residual(x);
        if let Some(v) = fx
            && closest.is_none_or(|(_, c)| abs(v) < c)
        {
            closest = Some((x, abs(v)));
        }
        if let Some((xp, fp)) = prev
            && xp < x
        {
            let hit = match (fp, fx) {
                (Some(a), Some(b)) => bracket(xp, a, x, b, sloped, increasing, accept),
                (Some(_), None) | (None, Some(_)) if x - xp <= gap => false,
                (Some(a), None) => up_to_edge(xp, a, x, sloped, margin, increasing, accept),
                (None, Some(b)) => up_to_edge(x, b, xp, sloped, margin, increasing, accept),
                (None, None) => false,
            };
            if hit {
                return true;
            }
        }
        prev = Some((x, fx));
    }
    closest.is_some_and(|(x, r)| r <= tolerable() && accept(x))
}

/// Searches the piece of the domain from the sample `inside` it (residual `f_inside`) up
/// to its edge towards the sample `outside`: offers to `accept` the root of a sign change
/// there, else the edge itself (see [`scan`]).
fn up_to_edge(
    inside: R,
    f_inside: R,
    outside: R,
    sloped: &impl Fn(R) -> Option<(R, R)>,
    margin: &impl Fn(R) -> (R, R),
    increasing: bool,
    accept: &mut impl FnMut(R) -> bool,
) -> bool {
    let rightward = outside > inside;
    // A residual that grows over the domain has no root beyond its edge from a sample
    // already above zero (or before it from one below): the edge search is spared.
    if increasing
        && (if rightward {
            f_inside > 0.0
        } else {
            f_inside < 0.0
        })
    {
        return false;
    }
    let residual = &|x: R| sloped(x).map(|(r, _)| r);
    let (xe, fe) = edge(inside, outside, residual, margin);
    if rightward {
        bracket(inside, f_inside, xe, fe, sloped, increasing, accept) || (xe > inside && accept(xe))
    } else {
        bracket(xe, fe, inside, f_inside, sloped, increasing, accept) || (xe < inside && accept(xe))
    }
}

/// Whether `m` lies strictly between `a` and `b` (a bisection that can still shrink).
fn strictly_between(m: R, a: R, b: R) -> bool {
    m > a.fmin(b) && m < a.fmax(b)
}

/// The last point of the domain between `good` (inside it) and `bad` (outside), and its
/// residual. Where the function has a continuous `margin` with a slope that is at least
/// zero exactly on the domain (step 2's cruise time; NaN where there is none), the edge is
/// its root, found by Newton steps kept inside the bracket; otherwise by bisection. Either
/// way [`EDGE_BISECTIONS`] bounds the steps.
fn edge(
    good: R,
    bad: R,
    residual: &impl Fn(R) -> Option<R>,
    margin: &impl Fn(R) -> (R, R),
) -> (R, R) {
    let (mut g, mut b) = (good, bad);
    let mut fg = residual(good).unwrap_or(0.0);
    let (mg, sg) = margin(good);
    let (mb, sb) = margin(bad);
    let sloped = mg >= 0.0 && mb < 0.0;
    // The Newton step from the last point evaluated (on either side), and the length of
    // the step before. The first from an end whose slope is finite (at a turning velocity
    // a vanishing ramp makes it infinite), else a bisection first.
    let first = if sg.is_finite() {
        g - mg / sg
    } else {
        b - mb / sb
    };
    let (mut x, mut newton) = (g, if sloped { first } else { R::NAN });
    let mut last_step = R::INFINITY;
    let mut tally = crate::stats::Tally::new(crate::stats::Loop::Step2Edge);
    for _ in 0..EDGE_BISECTIONS {
        tally.tick();
        // Newton while it stays in the bracket and at least halves its step; bisection
        // otherwise. A Newton step onto the bad end itself (to the edge's rounding: the
        // margin there a rounding below zero) is taken that rounding short of it, inside
        // (bisection would crawl up to it from the good end).
        let short = b + (g - b).signum() * tolerance::EDGE_STEP * abs(b);
        let m = if strictly_between(newton, g, b) && 2.0 * abs(newton - x) <= last_step {
            newton
        } else if abs(newton - b) <= tolerance::EDGE_STEP * abs(b) && strictly_between(short, g, b)
        {
            short
        } else {
            0.5 * (g + b)
        };
        last_step = abs(m - x);
        x = m;
        if !strictly_between(m, g, b) {
            break;
        }
        let (mm, sm) = if sloped { margin(m) } else { (R::NAN, R::NAN) };
        newton = m - mm / sm;
        match residual(m) {
            Some(fm) => {
                g = m;
                fg = fm;
                // On the edge: Newton would move by no more than rounding (the bad end of
                // the bracket may still lie far off; it need not come closer).
                if abs(newton - m) <= tolerance::EDGE_STEP * abs(m) {
                    break;
                }
            }
            None => b = m,
        }
        if abs(b - g) <= 4.0 * R::EPSILON * abs(g).fmax(abs(b)) {
            break;
        }
    }
    (g, fg)
}

/// Refines a sign change of the residual `sloped` on [lo, hi], by Newton's method where
/// `newton` (the residual is monotone there and `sloped` gives its slope), else by
/// [`illinois`], and offers the root to `accept`.
fn bracket(
    lo: R,
    flo: R,
    hi: R,
    fhi: R,
    sloped: &impl Fn(R) -> Option<(R, R)>,
    newton: bool,
    accept: &mut impl FnMut(R) -> bool,
) -> bool {
    if flo == 0.0 {
        return accept(lo);
    }
    if fhi == 0.0 {
        return accept(hi);
    }
    if (flo < 0.0) == (fhi < 0.0) {
        return false;
    }
    // A residual that knows its slope converges by Newton. (Outside the function's domain
    // the residual is NaN, which ends the search.)
    if newton {
        let f = |x: R| sloped(x).unwrap_or((R::NAN, R::NAN));
        return accept(monotone_root(
            lo,
            flo,
            hi,
            fhi,
            tolerance::FIXED_NEWTON_STEP,
            &f,
        ));
    }
    illinois(lo, flo, hi, fhi, &|x| sloped(x).map(|(r, _)| r), accept)
}

/// The root of a sign change of `residual` on [lo, hi] by Illinois steps (for residuals
/// without a known slope), offered to `accept`; also, once, a point whose residual is
/// within [`tolerance::BRACKET_RESIDUAL`] of the bracket's.
fn illinois(
    mut lo: R,
    mut flo: R,
    mut hi: R,
    fhi: R,
    residual: &impl Fn(R) -> Option<R>,
    accept: &mut impl FnMut(R) -> bool,
) -> bool {
    // Illinois (regula falsi that halves the weight of an end kept twice), with a
    // bisection step whenever an interpolation step fails to halve the interval: the
    // residual is smooth on most brackets (a few steps), merely continuous on some (the
    // bisection bound holds).
    let mut fhi = fhi;
    let mut side = 0_i8;
    let mut width = abs(hi - lo);
    // A residual this small is mostly the root to rounding (the residual of a linear
    // equation, as the held variant's is, comes out so at the first interpolation, after
    // which the far end of the bracket would only be bisected down to it). It is offered
    // once; should `accept` refuse it, the search goes on.
    let mut zero = tolerance::BRACKET_RESIDUAL * abs(flo).fmax(abs(fhi));
    // The point offered for that residual, if `accept` refused it.
    let mut missed = R::NAN;
    let mut tally = crate::stats::Tally::new(crate::stats::Loop::Step2Root);
    for k in 0..ROOT_BISECTIONS {
        tally.tick();
        let interpolated = hi - fhi * (hi - lo) / (fhi - flo);
        let bisect = k % 2 == 1 && abs(hi - lo) > 0.5 * width;
        if k % 2 == 1 {
            width = abs(hi - lo);
        }
        // Bisection steps are geometric across orders of magnitude (a root near zero in a
        // bracket reaching to 1).
        let m = if !bisect && strictly_between(interpolated, lo, hi) {
            interpolated
        } else {
            midpoint(lo.fmin(hi), lo.fmax(hi))
        };
        if !strictly_between(m, lo, hi) || abs(hi - lo) <= 2.0 * R::EPSILON * abs(m) {
            break;
        }
        let Some(fm) = residual(m) else {
            break;
        };
        if fm == 0.0 {
            return accept(m);
        }
        if abs(fm) <= zero {
            if accept(m) {
                return true;
            }
            zero = -1.0;
            missed = m;
        }
        if (fm < 0.0) == (flo < 0.0) {
            lo = m;
            flo = fm;
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        } else {
            hi = m;
            fhi = fm;
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        }
    }
    let x = if abs(flo) <= abs(fhi) { lo } else { hi };
    // (Not the refused point again, to rounding: `accept` would refuse it again.)
    !(abs(x - missed) <= 4.0 * R::EPSILON * abs(x)) && accept(x)
}
