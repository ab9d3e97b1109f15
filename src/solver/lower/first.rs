//! The first order (velocity-limited, `max_acceleration = max_jerk = ∞`): one cruise at
//! the velocity d/τ (see the module doc of `lower`).

use super::super::R;
use super::super::problem::Limits;
use super::super::tolerance;
use super::Piece;
use crate::float::sealed::Elementary as _;

/// The minimum-time piece over `d`: at the velocity limit in its direction.
pub(super) fn min_piece(d: R, b: &Limits) -> Piece {
    if d > 0.0 {
        (d / b.vmax, b.vmax)
    } else if d < 0.0 {
        (d / b.vmin, b.vmin)
    } else {
        (0.0, 0.0)
    }
}

/// The piece over `d` lasting `tau`; `None` where its velocity lies beyond the limits
/// (`tau` below the minimum).
pub(super) fn piece_of(d: R, tau: R, b: &Limits) -> Option<Piece> {
    if !(tau > 0.0) {
        #[allow(clippy::float_cmp)] // exact: no motion at all
        return (d == 0.0 && tau == 0.0).then_some((0.0, 0.0));
    }
    let c = d / tau;
    let vtol = tolerance::LIMIT * (b.vmax - b.vmin);
    if !(c <= b.vmax + vtol && c >= b.vmin - vtol) {
        return None;
    }
    Some((tau, c.fmax(b.vmin).fmin(b.vmax)))
}
