//! The upstream decision tree X.001–X.009 (Kröger, "On-line trajectory generation:
//! nonconstant motion constraints", ICRA 2012): guides a DOF whose state lies beyond its
//! limits, or must overshoot them, back inside with at most five intermediate segments.
//!
//! A state needs the tree when |v| or |a| exceeds its limit (eq. 8), or when it is inside
//! but braking the acceleration to zero at full jerk would carry the velocity beyond its
//! limit (eq. 9). After the intermediate segments the state satisfies eqs. 10 and 11
//! (inside, and braking keeps it inside), so the basic tree (`step1`) continues from there
//! and keeps it inside.
//!
//! Each decision is one function named after its node. They work in a *frame* in which the
//! acceleration is not negative (X.001 switches the signs, X.009 switches them back); the
//! directional limits are swapped with the signs, so one piece of code serves both.

use super::R;
use super::math::sqrt_pos;
use super::problem::Limits;
use super::profile::integrate;
use crate::bounds::MAX_BRAKE_SEGMENTS;
use crate::float::sealed::Elementary as _;
use crate::profile::{Intermediate, MAX_INTERMEDIATE};

/// The intermediate motion the tree chose: segments (duration, jerk) in real units and the
/// names of the pieces they form.
#[derive(Clone, Debug, Default)]
pub(crate) struct Brake {
    pub segments: heapless::Vec<(R, R), MAX_BRAKE_SEGMENTS>,
    pub pieces: heapless::Vec<Intermediate, MAX_INTERMEDIATE>,
    /// State after the segments.
    pub p: R,
    pub v: R,
    pub a: R,
}

/// The state during the tree's walk, in the current frame (`sign` = +1 as given, −1 with
/// switched signs), with the limits of that frame.
struct Walk {
    sign: R,
    p: R,
    v: R,
    a: R,
    b: Limits,
    j: R,
    out: Brake,
}

impl Walk {
    /// Appends a segment given in the frame (jerk `frame_jerk` = ±J or 0) and advances the
    /// state.
    fn push(&mut self, t: R, frame_jerk: R) {
        let t = t.fmax(0.0);
        let _ = self.out.segments.push((t, self.sign * frame_jerk));
        (self.p, self.v, self.a) = integrate(self.p, self.v, self.a, frame_jerk, t);
    }

    fn piece(&mut self, name: Intermediate) {
        let _ = self.out.pieces.push(name);
    }

    /// Switches the signs of the state and swaps the limits (X.001, X.003, X.009).
    fn switch(&mut self) {
        self.sign = -self.sign;
        self.p = -self.p;
        self.v = -self.v;
        self.a = -self.a;
        let b = self.b;
        self.b = Limits {
            vmax: -b.vmin,
            vmin: -b.vmax,
            amax: -b.amin,
            amin: -b.amax,
        };
    }

    /// Velocity when the acceleration is brought from `a` ≥ 0 to zero at full jerk.
    fn braked_velocity(&self) -> R {
        self.v + self.a * self.a / (2.0 * self.j)
    }
}

/// X.001: is the acceleration negative? Then switch the signs of the state (and limits).
fn x_001(w: &mut Walk) {
    if w.a < 0.0 {
        w.switch();
    }
    x_002(w);
}

/// X.002: does the acceleration exceed its limit? Then NegLin: bring it down to the limit
/// at −J.
fn x_002(w: &mut Walk) {
    if w.a > w.b.amax {
        w.push((w.a - w.b.amax) / w.j, -w.j);
        w.a = w.b.amax; // exactly on the limit
        w.piece(Intermediate::NegLin);
    }
    x_003(w);
}

/// X.003: would bringing the acceleration to zero carry the velocity above its maximum?
/// Then NegLin: bring it to zero at −J, switch the signs, and continue at X.005 (the
/// velocity now lies below the minimum of the switched frame).
fn x_003(w: &mut Walk) {
    if w.braked_velocity() > w.b.vmax {
        w.push(w.a / w.j, -w.j);
        w.a = 0.0;
        w.piece(Intermediate::NegLin);
        w.switch();
        x_005(w);
    } else {
        x_004(w);
    }
}

/// X.004: is the velocity below its minimum? Then continue at X.005; otherwise the state is
/// inside (eqs. 10, 11 hold) and the tree ends at X.009.
fn x_004(w: &mut Walk) {
    if w.v < w.b.vmin {
        x_005(w);
    } else {
        x_009(w);
    }
}

/// X.005: the velocity is below its minimum and the acceleration not negative. Would raising
/// the acceleration at +J bring the velocity back to the minimum before the acceleration
/// reaches its limit? Then X.006, otherwise X.007.
fn x_005(w: &mut Walk) {
    let v_at_limit = w.v + (w.b.amax * w.b.amax - w.a * w.a) / (2.0 * w.j);
    if v_at_limit >= w.b.vmin {
        x_006(w)
    } else {
        x_007(w)
    }
}

/// X.006: raising the acceleration until the velocity reaches its minimum ends at
/// acceleration `ae`; would braking `ae` back to zero overshoot the maximum velocity?
/// No: PosLin (one +J ramp until the velocity is inside). Yes: PosLinNegLin (raise to a
/// peak and back to zero so that the velocity lands exactly on its maximum).
///
/// X.005 chose this node because `ae` is at most the limit; where the velocity reaches its
/// minimum just as the acceleration reaches its limit (a state on the boundary between
/// X.006 and X.007), `ae` and the peak come out a rounding error above the limit, so both
/// are held to it: the two nodes then give the same motion, and the state after it lies
/// on the acceleration limit, not beyond it (seen: 7e-11 of the limit beyond it, outside
/// what step 1 accepts, from v = vmax, a = amax).
fn x_006(w: &mut Walk) {
    let ae = sqrt_pos(w.a * w.a + 2.0 * w.j * (w.b.vmin - w.v)).fmin(w.b.amax);
    if w.b.vmin + ae * ae / (2.0 * w.j) <= w.b.vmax {
        w.push((ae - w.a) / w.j, w.j);
        w.v = w.b.vmin;
        w.piece(Intermediate::PosLin);
    } else {
        // Peak ap: v + (2ap² − a²)/(2J) = vmax.
        let ap = sqrt_pos(w.j * (w.b.vmax - w.v) + 0.5 * w.a * w.a).fmin(w.b.amax);
        w.push((ap - w.a) / w.j, w.j);
        w.push(ap / w.j, -w.j);
        w.v = w.b.vmax;
        w.a = 0.0;
        w.piece(Intermediate::PosLinNegLin);
    }
    x_009(w);
}

/// X.007: the acceleration would reach its limit before the velocity its minimum: the
/// motion holds the limit acceleration (or, when it must land on the maximum velocity
/// instead, may peak below it). X.008 decides which.
fn x_007(w: &mut Walk) {
    x_008(w);
}

/// X.008: holding the limit acceleration until the velocity reaches its minimum, would
/// braking back to zero then overshoot the maximum velocity? No: PosLinHld (ramp to the
/// limit at +J, hold until the velocity is inside). Yes: the velocity must land exactly on
/// its maximum with zero acceleration: PosLinHldNegLin (ramp, hold, ramp down) if the peak
/// that landing needs exceeds the limit, otherwise PosLinNegLin (ramp up to the peak and
/// down).
fn x_008(w: &mut Walk) {
    let amax = w.b.amax;
    let brake_dv = amax * amax / (2.0 * w.j);
    if w.b.vmin + brake_dv <= w.b.vmax {
        w.push((amax - w.a) / w.j, w.j);
        w.a = amax;
        w.push((w.b.vmin - w.v) / amax, 0.0);
        w.v = w.b.vmin;
        w.piece(Intermediate::PosLinHld);
    } else {
        let ap = sqrt_pos(w.j * (w.b.vmax - w.v) + 0.5 * w.a * w.a);
        if ap >= amax {
            w.push((amax - w.a) / w.j, w.j);
            w.a = amax;
            w.push((w.b.vmax - brake_dv - w.v) / amax, 0.0);
            w.push(amax / w.j, -w.j);
            w.piece(Intermediate::PosLinHldNegLin);
        } else {
            w.push((ap - w.a) / w.j, w.j);
            w.push(ap / w.j, -w.j);
            w.piece(Intermediate::PosLinNegLin);
        }
        w.v = w.b.vmax;
        w.a = 0.0;
    }
    x_009(w);
}

/// X.009: switch the signs back if they are switched; the basic tree continues from here.
fn x_009(w: &mut Walk) {
    if w.sign < 0.0 {
        w.switch();
    }
}

/// Runs the tree from (p, v, a) with limits `b` and jerk limit `j`. The returned state is
/// inside the limits (eqs. 10 and 11), exactly on a limit where a piece ends on one.
#[must_use]
pub(crate) fn plan(p: R, v: R, a: R, b: &Limits, j: R) -> Brake {
    let mut w = Walk {
        sign: 1.0,
        p,
        v,
        a,
        b: *b,
        j,
        out: Brake::default(),
    };
    x_001(&mut w);
    w.out.p = w.p;
    w.out.v = w.v;
    w.out.a = w.a;
    w.out
}
