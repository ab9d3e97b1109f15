//! The root of a monotone function with a known slope, bracketed by a sign change:
//! safeguarded Newton steps, bisection where Newton leaves the bracket or crawls
//! ([`monotone_root`], [`monotone_root_from`]), and the test that ends the search on a
//! converging step ([`converged`]). Used on the monotone pieces of a polynomial, step 1's
//! crossing equation and step 2's cruise equation.

use super::super::R;
use super::super::math::abs;
use super::super::tolerance;
use crate::bounds::MAX_ITERATIONS;

/// Bisection point of `[lo, hi]`: the geometric mean when both ends have one sign and span
/// more than a factor 16 (a root near zero in a bracket reaching to 1 is then found in tens
/// of steps, not a thousand), the arithmetic mean otherwise.
pub(super) fn midpoint(lo: R, hi: R) -> R {
    if lo > 0.0 && hi > 16.0 * lo {
        super::super::math::sqrt_pos(lo * hi)
    } else if hi < 0.0 && lo < 16.0 * hi {
        -super::super::math::sqrt_pos(lo * hi)
    } else {
        0.5 * (lo + hi)
    }
}

/// Whether a Newton `step` from `x`, after a Newton step of length `before` (0 if the
/// last step was none), ends the iteration: it is below `within` of the iterate
/// ([`tolerance::FINAL_NEWTON_STEP`] where the root sets a duration,
/// [`tolerance::FIXED_NEWTON_STEP`] in step 2) and under a thousandth of the step
/// before (quadratic convergence shows as the square; a crawl along a square-root corner,
/// where the slope grows without bound and the steps shrink slowly, does not qualify).
pub(crate) fn converged(within: R, step: R, before: R, x: R) -> bool {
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
    lo: R,
    f_lo: R,
    hi: R,
    f_hi: R,
    within: R,
    f: &impl Fn(R) -> (R, R),
) -> R {
    // Start at the secant point of the bracket (the root of the chord), not the midpoint:
    // on a monotone piece it is the better first guess.
    let secant = lo - f_lo * (hi - lo) / (f_hi - f_lo);
    monotone_root_from(lo, f_lo, hi, secant, within, f)
}

/// [`monotone_root`] from the first guess `start` (the midpoint if it is not strictly
/// inside the bracket; the value at `hi` is not needed, only the sign of `f_lo`), with the
/// relative last step `within` (see [`converged`]) in place of
/// [`tolerance::FINAL_NEWTON_STEP`].
///
/// (One loop, kept whole: its safeguards share the bracket, the last two steps, the last
/// Newton step and the best iterate.)
pub(crate) fn monotone_root_from(
    mut lo: R,
    f_lo: R,
    mut hi: R,
    start: R,
    within: R,
    f: &impl Fn(R) -> (R, R),
) -> R {
    let rising = f_lo < 0.0;
    let mut x = if start > lo && start < hi {
        start
    } else {
        midpoint(lo, hi)
    };
    let mut best = (R::INFINITY, x);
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
        let rounding = tolerance::NEWTON_ROUNDING_ULPS * R::EPSILON * (abs(x) + abs(newton - x));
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
            // A root at a square-root corner (f ~ √(x − r), where an equation meets the
            // edge of its domain) sends Newton as far past it as it was short: half the
            // step, Newton's on f², which is linear there, lands on it (bisection would
            // take some fifty halvings to rounding).
            let half = x - 0.5 * fx / dfx;
            if !landed && abs(newton - end) <= rounding {
                landed = true;
                end
            } else if half > lo && half < hi {
                half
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
