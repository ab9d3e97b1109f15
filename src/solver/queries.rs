//! Queries on a calculated trajectory, exact from its segments: per DOF the extrema of
//! position, velocity and acceleration with their times, and the first time at which a
//! position is reached.
//!
//! On `[0, duration]` a DOF's motion is a chain of cubic pieces: its profile's
//! constant-jerk segments in order (the brake's first, where its state was beyond the
//! limits), then its end state continued at constant acceleration until the trajectory's
//! end, as [`Profile::at_time`] continues it (a DOF whose profile ends early: no
//! synchronization, a target at rest reached early, a disabled DOF). On a piece the
//! position is a cubic in the time τ since the piece's start, the velocity a quadratic,
//! the acceleration linear. So a position extremum lies at an end of a piece or at a root
//! of v(τ) inside it (the quadratic, in closed form), a velocity extremum at an end or
//! where a(τ) = 0 (one division), an acceleration extremum at an end. Between those roots
//! of v the position is monotone: each such stretch holds at most one root of p(τ) − x,
//! bracketed by the signs at its ends and found by the safeguarded Newton search of
//! `roots`. Nothing is sampled; every loop walks the at most `MAX_SEGMENTS + 1` pieces.

use super::Extrema;
use super::Profile;
use super::R;
use super::math::abs;
use super::profile::integrate;
use super::roots::{monotone_root, quadratic};
use super::tolerance;
use crate::float::sealed::Elementary as _;
use crate::trajectory::Quantity;

/// One cubic piece of a DOF's motion: the state at its start, its jerk and its length.
#[derive(Clone, Copy)]
struct Piece {
    /// Start time on the trajectory \[s\].
    t0: R,
    p: R,
    v: R,
    a: R,
    j: R,
    len: R,
}

impl Piece {
    /// The state (p, v, a) at τ after the piece's start, as `at_time` evaluates it.
    fn at(&self, tau: R) -> (R, R, R) {
        integrate(self.p, self.v, self.a, self.j, tau)
    }

    /// The roots of v(τ) = v + aτ + jτ²/2 strictly inside the piece, increasing (`NaN`
    /// for none).
    fn velocity_roots(&self) -> [R; 2] {
        let inside = |r: Option<R>| r.filter(|&t| t > 0.0 && t < self.len).unwrap_or(R::NAN);
        let [r0, r1] = quadratic(0.5 * self.j, self.a, self.v);
        let (r0, r1) = (inside(r0), inside(r1));
        // (NaN last, so that the inside roots come first in time order.)
        if r1 < r0 || r0.is_nan() {
            [r1, r0]
        } else {
            [r0, r1]
        }
    }
}

/// The pieces of the motion of the DOF with profile `prof` on a trajectory of duration
/// `total`, in time order: its segments, then its end state held at constant acceleration
/// from the profile's end to `total` (a piece of zero length where the profile lasts
/// `total`: its end state, at its end).
fn pieces(prof: &Profile, total: R) -> impl Iterator<Item = Piece> + '_ {
    let mut start = 0.0;
    let segments = prof.segments().iter().map(move |s| {
        let piece = Piece {
            t0: start,
            p: s.position,
            v: s.velocity,
            a: s.acceleration,
            j: s.jerk,
            len: s.duration,
        };
        start += s.duration;
        piece
    });
    let e = prof.end_state();
    let tail = Piece {
        t0: prof.duration(),
        p: e.position,
        v: e.velocity,
        a: e.acceleration,
        j: 0.0,
        len: (total - prof.duration()).fmax(0.0),
    };
    segments.chain(core::iter::once(tail))
}

/// The extrema of `q` of the DOF with profile `prof` over `[0, total]`.
#[inline(never)]
pub(crate) fn extrema(prof: &Profile, total: R, q: Quantity) -> Extrema {
    let value = |piece: &Piece, tau: R| {
        let (p, v, a) = piece.at(tau);
        match q {
            Quantity::Position => p,
            Quantity::Velocity => v,
            Quantity::Acceleration => a,
        }
    };
    let first = prof.segments().first().map_or(
        match q {
            Quantity::Position => prof.end_state().position,
            Quantity::Velocity => prof.end_state().velocity,
            Quantity::Acceleration => prof.end_state().acceleration,
        },
        |s| match q {
            Quantity::Position => s.position,
            Quantity::Velocity => s.velocity,
            Quantity::Acceleration => s.acceleration,
        },
    );
    let mut ext = Extrema::at(first, 0.0);
    // (Times as sums of segment durations may pass the end by rounding.)
    let mut add = |x: R, t: R| ext.add(x, t.fmin(total).fmax(0.0));
    for piece in pieces(prof, total) {
        add(value(&piece, 0.0), piece.t0);
        // The critical points inside: v = 0 for the position, a = 0 for the velocity.
        let inner = match q {
            Quantity::Position => piece.velocity_roots(),
            Quantity::Velocity if piece.j != 0.0 => {
                let t = -piece.a / piece.j;
                [if t > 0.0 && t < piece.len { t } else { R::NAN }, R::NAN]
            }
            _ => [R::NAN; 2],
        };
        for tau in inner.into_iter().filter(|t| !t.is_nan()) {
            add(value(&piece, tau), piece.t0 + tau);
        }
        // The end of a piece, as its own evaluation reaches it (the next piece starts
        // there, to rounding).
        add(value(&piece, piece.len), piece.t0 + piece.len);
    }
    ext
}

/// The first time in `[0, total]` at which the DOF with profile `prof` is at position `x`,
/// `None` if it never is (to within [`tolerance::AT_POSITION_ULPS`]).
#[inline(never)]
pub(crate) fn first_time_at(prof: &Profile, total: R, x: R) -> Option<R> {
    if !x.is_finite() {
        return None;
    }
    // (Times as sums of segment durations may pass the end by rounding.)
    let at = |t: R| Some(t.fmin(total).fmax(0.0));
    for piece in pieces(prof, total) {
        // The rounding of the piece's positions: of their magnitude and of the terms
        // that make them (at most the piece's travel).
        let len = piece.len;
        let travel =
            len * (abs(piece.v) + len * (0.5 * abs(piece.a) + len * abs(piece.j) * (1.0 / 6.0)));
        let tol = tolerance::AT_POSITION_ULPS * R::EPSILON * (abs(piece.p) + abs(x) + travel);
        let f = |tau: R| piece.at(tau).0 - x;
        // The monotone stretches: between the ends and the roots of the velocity inside.
        let [r0, r1] = piece.velocity_roots();
        let mut lo = 0.0;
        let mut f_lo = f(0.0);
        for hi in [r0, r1, len] {
            if hi.is_nan() {
                continue;
            }
            if abs(f_lo) <= tol {
                return at(piece.t0 + lo);
            }
            let f_hi = f(hi);
            if (f_lo < 0.0) != (f_hi < 0.0) {
                let g = |tau: R| {
                    let (p, v, _) = piece.at(tau);
                    (p - x, v)
                };
                let tau = monotone_root(lo, f_lo, hi, f_hi, tolerance::FINAL_NEWTON_STEP, &g);
                return at(piece.t0 + tau.fmax(lo).fmin(hi));
            }
            (lo, f_lo) = (hi, f_hi);
        }
        if abs(f_lo) <= tol {
            return at(piece.t0 + lo);
        }
    }
    None
}
