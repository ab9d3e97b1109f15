//! A velocity DOF's profile of a prescribed duration (its step 2): the level c of the
//! acceleration's plateau such that the velocity gained over τ is dv (see the module doc
//! of `velocity` for the regions and the roots).

use super::super::R;
use super::super::math::{abs, sqrt_pos};
use super::super::problem::Limits;
use super::super::tolerance;
use super::segments;
use crate::float::sealed::Elementary as _;

/// The discriminant `d` of a quadratic whose terms are of size `scale`, with a rounding
/// below zero taken as zero; `None` where it is truly negative.
fn discriminant(d: R, scale: R) -> Option<R> {
    if d >= 0.0 {
        Some(d)
    } else if d >= -tolerance::VELOCITY_DISCRIMINANT * scale {
        Some(0.0)
    } else {
        None
    }
}

/// The segments (after the brake) from acceleration `a1` to `af` gaining velocity `dv` in
/// exactly `tau`; `None` where no level within the limits `b` does (`tau` below the
/// minimum, or in the inoperative interval).
pub(super) fn segments_of(a1: R, af: R, dv: R, tau: R, b: &Limits, j: R) -> Option<[(R, R); 3]> {
    let (lo, hi) = (a1.fmin(af), a1.fmax(af));
    let direct = 0.5 * (a1 + af) * (hi - lo) / j;
    let span = tau - (hi - lo) / j;
    if !(span >= -tolerance::SAME_DURATION * tau) {
        return None;
    }
    let span = span.fmax(0.0);
    let (s, q) = (a1 + af, 0.5 * (a1 * a1 + af * af));
    let c = if dv > direct + hi * span {
        // Above: c² − 2g·c + (q + J·dv) = 0 with g = (Jτ + s)/2, the smaller root.
        let g = 0.5 * (j * tau + s);
        let k = q + j * dv;
        let d = discriminant(g * g - k, g * g + abs(k))?;
        let c = if g > 0.0 {
            k / (g + sqrt_pos(d))
        } else {
            g - sqrt_pos(d)
        };
        if c > b.amax * (1.0 + tolerance::LIMIT) {
            return None;
        }
        c.fmax(hi).fmin(b.amax.fmax(hi))
    } else if dv < direct + lo * span {
        // Below: c² + 2g·c + (q − J·dv) = 0 with g = (Jτ − s)/2, the larger root.
        let g = 0.5 * (j * tau - s);
        let k = q - j * dv;
        let d = discriminant(g * g - k, g * g + abs(k))?;
        let c = if g > 0.0 {
            -k / (g + sqrt_pos(d))
        } else {
            -g + sqrt_pos(d)
        };
        if c < b.amin * (1.0 + tolerance::LIMIT) {
            return None;
        }
        c.fmax(b.amin.fmin(lo)).fmin(lo)
    } else if span > 0.0 {
        ((dv - direct) / span).fmax(lo).fmin(hi)
    } else {
        a1
    };
    let h = tau - abs(c - a1) / j - abs(af - c) / j;
    Some(segments(a1, c, h, af, j))
}
