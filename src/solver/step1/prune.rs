//! Bounds that spare whole families where they cannot hold a solution: the velocity
//! limit's caps on the peak and trough accelerations ([`Caps`]), and the reach of short
//! profiles ([`out_of_reach`]).

use super::super::R;
use super::super::math::{abs, sqrt_pos};
use super::super::problem::Oriented;
use super::super::tolerance;
use crate::float::sealed::Elementary as _;

/// Bounds on the acceleration levels of a plateau-free profile in orientation `o`, from the
/// velocity limit alone (with [`PLAUSIBLE`](super::super::tolerance::PLAUSIBLE) slack, so they only ever widen an interval).
///
/// Up, the velocity rises while the acceleration is positive. With peak a1 ≥ 0 reached
/// from a0 and the acceleration back at zero, the velocity is v0 + a1² − a0²/2 ≤ V. If
/// the trough a2 stays positive instead (only where af > a2), the velocity at a2 is
/// a2²/2 lower and still at most vf − (af² − a2²)/2 ≤ V. Either way
/// a1² ≤ V − v0 + a0²/2 + max(af, 0)²/2. Mirrored in time, the trough obeys
/// a2² ≤ V − vf + af²/2 + max(−a0, 0)²/2. A peak held at the limit A (the `…Trap…`
/// first lobe) is therefore impossible where A exceeds the peak bound, and likewise a
/// trough held at Am.
#[derive(Clone, Copy, Debug)]
pub(super) struct Caps {
    /// Largest peak a1.
    pub(super) peak: R,
    /// Lowest trough a2 (negative).
    pub(super) trough: R,
}

pub(super) fn caps(o: &Oriented) -> Caps {
    let slack = tolerance::PLAUSIBLE * (o.vmax - o.vmin).fmax(abs(o.v0)).fmax(abs(o.vf));
    let (a0, af) = (o.a0, o.af);
    let over_start = 0.5 * a0 * a0 + 0.5 * af.fmax(0.0) * af.fmax(0.0);
    let over_end = 0.5 * af * af + 0.5 * (-a0).fmax(0.0) * (-a0).fmax(0.0);
    Caps {
        peak: sqrt_pos(o.vmax - o.v0 + over_start + slack),
        trough: -sqrt_pos(o.vmax - o.vf + over_end + slack),
    }
}

/// Whether no profile of normalized duration at most `t` can cover the displacement of
/// `o` inside the limits. On a profile of duration T ≤ t the velocity is at most vmax and
/// at most min(v0 + A·s, vf + A·(T − s)) at time s (A the larger acceleration limit), so
/// its displacement is at most min(vmax·T, max(v0, vf)·T + A·T²/4); likewise from below.
/// Both bounds are convex or linear in T, so their extremes over T ∈ [0, t] lie at an
/// end. The profiles without a crossing are short, and most motions are far longer:
/// their quartics are then not solved at all.
pub(super) fn out_of_reach(o: &Oriented, t: R) -> bool {
    let am = o.amax.fmax(-o.amin);
    let swing = 0.25 * am * t * t;
    let most = (t * o.vmax).fmin((t * o.v0.fmax(o.vf) + swing).fmax(0.0));
    let least = (t * o.vmin).fmax((t * o.v0.fmin(o.vf) - swing).fmin(0.0));
    let slack = tolerance::PLAUSIBLE * (abs(o.d) + o.p_abs + t * (o.vmax - o.vmin));
    o.d > most + slack || o.d < least - slack
}
