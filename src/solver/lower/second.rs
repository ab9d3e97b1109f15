//! The second order (acceleration-limited, `max_jerk = ∞`) in closed form: the minimum
//! time, the profile of a prescribed duration and the inoperative interval, from a
//! velocity `v1` inside the velocity limits to the target velocity `vf`, covering `d`
//! (see the module doc of `lower` for the derivation).

use super::super::R;
use super::super::math::{abs, sqrt_pos};
use super::super::problem::Limits;
use super::super::tolerance;
use super::{Main, Piece};
use crate::float::sealed::Elementary as _;

/// The ramp from velocity `v` to `w` at the full acceleration (`amax` up, `amin` down):
/// (duration, acceleration).
#[inline(always)]
pub(super) fn ramp(v: R, w: R, b: &Limits) -> Piece {
    if w >= v {
        ((w - v) / b.amax, b.amax)
    } else {
        ((v - w) / -b.amin, b.amin)
    }
}

/// The displacement of the direct ramp from `v1` to `vf`: where peak and trough meet.
/// (One expression for every stage: which side of it `d` lies on decides the family
/// and whether there is an inoperative interval, and the stages must agree to the bit.)
#[inline(always)]
fn direct(v1: R, vf: R, b: &Limits) -> R {
    0.5 * (v1 + vf) * ramp(v1, vf, b).0
}

/// Ramp to the level `c`, cruise `h` there, ramp to `vf`; and the level.
fn pieces(v1: R, c: R, h: R, vf: R, b: &Limits) -> Main {
    ([ramp(v1, c, b), (h.fmax(0.0), 0.0), ramp(c, vf, b)], c)
}

/// The displacement of the profile through the level `c` without a cruise.
fn through(v1: R, c: R, vf: R, b: &Limits) -> R {
    let (r1, r2) = (ramp(v1, c, b), ramp(c, vf, b));
    0.5 * ((v1 + c) * r1.0 + (c + vf) * r2.0)
}

/// The minimum-time pieces from `v1` to `vf` over `d`: a peak (or a cruise at `vmax`)
/// where `d` is at least the direct ramp's displacement, a trough (or a cruise at
/// `vmin`) otherwise.
#[inline(never)]
pub(super) fn min_pieces(v1: R, vf: R, d: R, b: &Limits) -> Main {
    let (ia, ib) = (1.0 / b.amax, -1.0 / b.amin);
    let (c, h) = if d >= direct(v1, vf, b) {
        // (c² − v1²)/(2A) + (c² − vf²)/(2B) = d.
        let c2 = (d + 0.5 * (v1 * v1 * ia + vf * vf * ib)) / (0.5 * (ia + ib));
        let c = sqrt_pos(c2).fmax(v1.fmax(vf));
        if c > b.vmax {
            (b.vmax, (d - through(v1, b.vmax, vf, b)) / b.vmax)
        } else {
            (c, 0.0)
        }
    } else {
        // (v1² − c²)/(2B) + (vf² − c²)/(2A) = d.
        let c2 = (0.5 * (v1 * v1 * ib + vf * vf * ia) - d) / (0.5 * (ia + ib));
        let c = (-sqrt_pos(c2)).fmin(v1.fmin(vf));
        if c < b.vmin {
            (b.vmin, (d - through(v1, b.vmin, vf, b)) / b.vmin)
        } else {
            (c, 0.0)
        }
    };
    pieces(v1, c, h, vf, b)
}

/// The discriminant `x` of a quadratic whose terms are of size `scale`, with a rounding
/// below zero taken as zero; `None` where it is truly negative.
fn discriminant(x: R, scale: R) -> Option<R> {
    if x >= 0.0 {
        Some(x)
    } else if x >= -tolerance::LOWER_DISCRIMINANT * scale {
        Some(0.0)
    } else {
        None
    }
}

/// The pieces from `v1` to `vf` over `d` lasting exactly `tau`: the level `c` of the
/// cruise, unique as the displacement grows with it (its slope is the cruise's
/// duration); `None` where no level within the velocity limits gives `d` (`tau` below the
/// minimum, or inoperative).
#[inline(never)]
pub(super) fn pieces_of(v1: R, vf: R, d: R, tau: R, b: &Limits) -> Option<Main> {
    let (ia, ib) = (1.0 / b.amax, -1.0 / b.amin);
    let (lo, hi) = (v1.fmin(vf), v1.fmax(vf));
    let span = tau - ramp(v1, vf, b).0;
    let d_direct = direct(v1, vf, b);
    if !(span >= -tolerance::SAME_DURATION * tau) {
        return None;
    }
    let span = span.fmax(0.0);
    let k2 = 0.5 * (ia + ib);
    let c = if d > d_direct + hi * span {
        // Above: k2·c² − g·c + k = 0, the smaller root (the cruise lasts g/(2·k2) − c).
        let g = tau + ia * v1 + ib * vf;
        let k = 0.5 * (ia * v1 * v1 + ib * vf * vf) + d;
        let x = discriminant(g * g - 4.0 * k2 * k, g * g + abs(4.0 * k2 * k))?;
        let c = if g > 0.0 {
            2.0 * k / (g + sqrt_pos(x))
        } else {
            (g - sqrt_pos(x)) / (2.0 * k2)
        };
        if !(c <= b.vmax + tolerance::LIMIT * (b.vmax - b.vmin)) {
            return None;
        }
        c.fmax(hi).fmin(b.vmax.fmax(hi))
    } else if d < d_direct + lo * span {
        // Below: k2·c² + g·c + k = 0, the larger root.
        let g = tau - ib * v1 - ia * vf;
        let k = 0.5 * (ib * v1 * v1 + ia * vf * vf) - d;
        let x = discriminant(g * g - 4.0 * k2 * k, g * g + abs(4.0 * k2 * k))?;
        let c = if g > 0.0 {
            -2.0 * k / (g + sqrt_pos(x))
        } else {
            (-g + sqrt_pos(x)) / (2.0 * k2)
        };
        if !(c >= b.vmin - tolerance::LIMIT * (b.vmax - b.vmin)) {
            return None;
        }
        c.fmax(b.vmin.fmin(lo)).fmin(lo)
    } else if span > 0.0 {
        ((d - d_direct) / span).fmax(lo).fmin(hi)
    } else {
        v1
    };
    let h = tau - ramp(v1, c, b).0 - ramp(c, vf, b).0;
    Some(pieces(v1, c, h, vf, b))
}

/// The inoperative interval (τ2, τ3) of the durations after the brake, if any: with `v1`
/// and `vf` both positive, the durations whose least displacement (the trough) exceeds
/// `d`; both negative, mirrored (the peak falls short of it).
#[inline(never)]
pub(super) fn inoperative(v1: R, vf: R, d: R, b: &Limits) -> Option<(R, R)> {
    // In the frame where both velocities are positive (mirrored where negative): the
    // ramps down run at `down`, the ramps up at `up`, the floor is the velocity limit
    // below.
    // (The direct ramp's displacement in the given frame, as the minimum's family sees it.)
    let d_direct = direct(v1, vf, b);
    let (v1, vf, d, d_direct, down, up, floor) = if v1 > 0.0 && vf > 0.0 {
        (v1, vf, d, d_direct, -b.amin, b.amax, b.vmin)
    } else if v1 < 0.0 && vf < 0.0 {
        (-v1, -vf, -d, -d_direct, b.amax, -b.amin, -b.vmax)
    } else {
        return None;
    };
    let (i_down, i_up) = (1.0 / down, 1.0 / up);
    // The trough's displacement at the level 0, its largest.
    let top = 0.5 * (v1 * v1 * i_down + vf * vf * i_up);
    if !(d >= d_direct && d < top) {
        return None;
    }
    // The trough levels ±r whose displacement is d.
    let r = sqrt_pos((top - d) / (0.5 * (i_down + i_up))).fmin(v1.fmin(vf));
    let t2 = (v1 - r) * i_down + (vf - r) * i_up;
    let t3 = if -r >= floor {
        (v1 + r) * i_down + (vf + r) * i_up
    } else {
        let at_floor =
            0.5 * ((v1 * v1 - floor * floor) * i_down + (vf * vf - floor * floor) * i_up);
        (v1 - floor) * i_down + (vf - floor) * i_up + (d - at_floor) / floor
    };
    (t3 > t2).then_some((t2, t3))
}
