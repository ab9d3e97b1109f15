//! The lower orders: a DOF with `max_jerk = ∞` moves time-optimally with its
//! acceleration limited (second order), with `max_acceleration = ∞` too with only its
//! velocity limited (first order). Solved in closed form, these stand in for brake,
//! step 1 and step 2 of the third order, as `velocity` does.
//!
//! # The profile model
//! A profile is a list of pieces (duration, value) stored as segments of jerk 0. In the
//! second order the value is the piece's acceleration, the velocity continuous (each
//! segment starts where the last ended), the acceleration jumping between segments; in
//! the first order it is the piece's velocity, with acceleration 0. So `at_time` and the
//! queries evaluate the jumps exactly, and no infinity enters any product. The current
//! acceleration (second order) or velocity and acceleration (first order) are not part
//! of the state such a DOF can keep: they are replaced at once by the first piece's, as
//! an infinite jerk (acceleration) would. `at_time(0)` gives that first piece's state.
//! The end state is the target (pf, vf, af): the target acceleration is reached by the
//! same jump at the end (and the target velocity too in the first order).
//!
//! # States beyond the limits
//! A velocity beyond its limit (second order) is braked first at the full acceleration
//! towards it: `amin` for v0 > vmax (for (v0 − vmax)/−amin), `amax` for v0 < vmin. An
//! acceleration beyond its limit needs nothing: it is replaced. In the first order no
//! state is beyond (the velocity is replaced too).
//!
//! # Second order (`second.rs`)
//! With A = amax, B = −amin, the velocity runs from v1 (after the brake) to a level c,
//! cruises there for h and runs to vf, each ramp at the full acceleration (up at A, down
//! at B). The displacement of a ramp from v to w is (v + w)/2 times its duration.
//! * Minimum time: where d is at least the direct ramp's displacement, the level is a
//!   peak c ≥ max(v1, vf), (c² − v1²)/(2A) + (c² − vf²)/(2B) = d, held at vmax where
//!   it exceeds it; otherwise a trough, mirrored.
//! * A duration τ: over the levels with h ≥ 0 the displacement D(c) grows with slope h
//!   (in every region: above both velocities, between them, below both), so one level
//!   gives d: between v1 and vf, c = (d − D_direct)/(τ − τ_direct); above, the smaller
//!   root of (1/A + 1/B)/2·c² − (τ + v1/A + vf/B)·c + (v1²/A + vf²/B)/2 + d = 0; below,
//!   the larger root of (1/A + 1/B)/2·c² + (τ − v1/B − vf/A)·c + (v1²/B + vf²/A)/2 − d
//!   = 0; a level beyond the velocity limits means τ is infeasible.
//! * Inoperative interval: the feasible durations are those with Dmin(τ) ≤ d ≤ Dmax(τ)
//!   (the reachable displacements of a linear system under convex limits form an
//!   interval). Dmax(τ), the peak's, has slope c(τ), which grows with τ; Dmin(τ) has the
//!   trough's, which falls. With v1, vf > 0, Dmin rises from D_direct to
//!   v1²/(2B) + vf²/(2A) (trough 0) and then falls without bound: for d in between the
//!   durations whose trough level lies strictly between ±r, r² = (v1²/B + vf²/A − 2d)/
//!   (1/A + 1/B), are inoperative (at −r the trough may be held at vmin instead), above
//!   the minimum (the peak's). Mirrored for v1, vf < 0; none otherwise.
//!
//! # First order (`first.rs`)
//! The velocity is c = d/τ for the whole duration: the minimum d/vmax (d > 0) or d/vmin,
//! every longer duration feasible.
//!
//! # Velocity control
//! With `max_jerk = ∞` the velocity runs from v0 to vf at a constant acceleration:
//! (vf − v0)/τ, at least the full one (the minimum), every longer duration feasible;
//! with `max_acceleration = ∞` too it jumps to vf at once (duration 0).

mod first;
mod second;

use super::Profile;
use super::R;
use super::Segment;
use super::math::abs;
use super::problem::{DofProblem, Limits};
use super::profile::integrate;
use super::tolerance;
use crate::float::sealed::Elementary as _;
use crate::profile::{DofState, Intermediate, ProfileKind};

/// One piece of a lower-order profile: (duration, acceleration) in the second order,
/// (duration, velocity) in the first.
pub(crate) type Piece = (R, R);

/// The pieces after the brake (ramp, cruise, ramp) and the cruise's velocity level (NaN
/// where it has none): the cruise segment starts exactly at that level, not at the end
/// of the ramp before it (whose rounding, of the velocities it ramps between, can be far
/// coarser than a cruise near zero: a level of −1.8e-10 after a ramp from −0.03 came out
/// 1.6e-9 of itself off, 2e-12 of position over a cruise of 7.6e6 s).
pub(crate) type Main = ([Piece; 3], R);

/// The order of a lower-order DOF.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Order {
    First,
    Second,
}

/// One lower-order DOF, planned: its brake, its minimum and its inoperative interval.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Lower {
    order: Order,
    /// Under velocity control (the position free).
    velocity: bool,
    p0: R,
    v0: R,
    /// The brake (duration, acceleration), zero-length where none, and the state after it.
    brake: Piece,
    p1: R,
    v1: R,
    pf: R,
    vf: R,
    af: R,
    limits: Limits,
    /// The brake's duration, and with it the minimum duration.
    pub(crate) t_brake: R,
    pub(crate) t_min: R,
    /// The inoperative interval (with the brake's duration), if any.
    pub(crate) blocked: Option<(R, R)>,
}

impl Lower {
    #[inline(never)]
    pub(crate) fn new(pr: &DofProblem) -> Self {
        let b = pr.limits;
        let order = if pr.limits.amax == R::INFINITY {
            Order::First
        } else {
            Order::Second
        };
        let velocity = pr.velocity();
        let brake = if order == Order::First || velocity {
            (0.0, 0.0)
        } else if pr.v0 > b.vmax {
            ((pr.v0 - b.vmax) / -b.amin, b.amin)
        } else if pr.v0 < b.vmin {
            ((b.vmin - pr.v0) / b.amax, b.amax)
        } else {
            (0.0, 0.0)
        };
        let (p1, mut v1, _) = integrate(pr.p0, pr.v0, brake.1, 0.0, brake.0);
        if brake.0 > 0.0 {
            v1 = if pr.v0 > b.vmax { b.vmax } else { b.vmin };
        }
        let mut plan = Self {
            order,
            velocity,
            p0: pr.p0,
            v0: pr.v0,
            brake,
            p1,
            v1,
            pf: pr.pf,
            vf: pr.vf,
            af: pr.af,
            limits: b,
            t_brake: brake.0,
            t_min: 0.0,
            blocked: None,
        };
        let (main, _) = plan.min_pieces();
        plan.t_min = plan.t_brake + main.iter().map(|p| p.0).sum::<R>();
        if order == Order::Second && !velocity {
            plan.blocked = second::inoperative(v1, pr.vf, pr.pf - p1, &b)
                .map(|(l, r)| (plan.t_brake + l, plan.t_brake + r));
        }
        plan
    }

    /// The minimum-time pieces after the brake.
    fn min_pieces(&self) -> Main {
        let (d, b) = (self.pf - self.p1, &self.limits);
        let z = (0.0, 0.0);
        match (self.order, self.velocity) {
            (Order::Second, false) => second::min_pieces(self.v1, self.vf, d, b),
            (Order::Second, true) => ([second::ramp(self.v1, self.vf, b), z, z], R::NAN),
            (Order::First, false) => ([first::min_piece(d, b), z, z], R::NAN),
            (Order::First, true) => ([z, z, z], R::NAN),
        }
    }

    /// The pieces after the brake lasting `tau`; `None` where there are none.
    fn pieces_of(&self, tau: R) -> Option<Main> {
        let (d, b) = (self.pf - self.p1, &self.limits);
        let z = (0.0, 0.0);
        match (self.order, self.velocity) {
            (Order::Second, false) => second::pieces_of(self.v1, self.vf, d, tau, b),
            (Order::Second, true) => {
                let (t, a) = second::ramp(self.v1, self.vf, b);
                if !(tau >= t * (1.0 - tolerance::SAME_DURATION)) {
                    return None;
                }
                // The same velocity change over the longer duration, at a lower level.
                let a = if tau > t {
                    (self.vf - self.v1) / tau
                } else {
                    a
                };
                Some(([(tau.fmax(0.0), a), z, z], R::NAN))
            }
            (Order::First, false) => first::piece_of(d, tau, b).map(|p| ([p, z, z], R::NAN)),
            (Order::First, true) => Some(([(tau.fmax(0.0), self.vf), z, z], R::NAN)),
        }
    }

    /// Writes the profile of the pieces after the brake (with the brake first) to `out`;
    /// `false` where it misses the target or leaves the limits.
    fn build(&self, (main, level): Main, out: &mut Profile) -> bool {
        let [r1, h, r2] = main;
        let list = [self.brake, r1, h, r2];
        let first = self.order == Order::First;
        write(out, self.p0, self.v0, &list, first, level, self.kind(main));
        self.end_ok(out)
    }

    /// The name of the profile, in the vocabulary of the third order: the first and last
    /// pieces as acceleration lobes (`Trap`: at the acceleration limit), a cruise as the
    /// plateau.
    fn kind(&self, [r1, h, r2]: [Piece; 3]) -> ProfileKind {
        if self.order == Order::First {
            return ProfileKind::from_shape(r1.1 >= 0.0, false, true, false);
        }
        let first_up = if r1.0 > 0.0 { r1.1 > 0.0 } else { r2.1 < 0.0 };
        let second_up = if r2.0 > 0.0 { r2.1 > 0.0 } else { !first_up };
        ProfileKind::from_lobes(first_up, second_up, r1.0 > 0.0, h.0 > 0.0, r2.0 > 0.0)
    }

    /// Whether `out` keeps the limits after its brake and ends on the target (the position
    /// within [`tolerance::LOWER_END`] of its travel plus the rounding of |p|, free under
    /// velocity control; the velocity within it of the velocity scale); then its end state
    /// is snapped onto the target.
    fn end_ok(&self, out: &mut Profile) -> bool {
        let b = &self.limits;
        let vtol = tolerance::LIMIT * (b.vmax - b.vmin);
        let braked = self.brake.0 > 0.0;
        let mut travel: R = 0.0;
        let mut vscale = abs(self.v0).fmax(abs(self.vf));
        let mut pabs = abs(self.pf);
        for (k, s) in out.segments().iter().enumerate() {
            let (_, v_end, _) = integrate(s.position, s.velocity, s.acceleration, 0.0, s.duration);
            let inside = |v: R| v <= b.vmax + vtol && v >= b.vmin - vtol;
            // (The brake starts beyond the limits; the first order jumps to its velocity.)
            if !(inside(v_end) && (inside(s.velocity) || (k == 0 && braked))) {
                return false;
            }
            travel += s.duration * (abs(s.velocity) + 0.5 * abs(s.acceleration) * s.duration);
            vscale = vscale.fmax(abs(s.velocity)).fmax(abs(v_end));
            pabs = pabs.fmax(abs(s.position));
        }
        let e = out.end_state();
        let pos_ok = self.velocity
            || abs(e.position - self.pf)
                <= tolerance::LOWER_END * (travel + tolerance::POSITION_FLOOR * pabs)
                    + tolerance::POSITION_ULPS * R::EPSILON * pabs;
        // (In the first order the end velocity jumps onto the target's.)
        let vel_ok = self.order == Order::First
            || abs(e.velocity - self.vf) <= tolerance::LOWER_END * vscale;
        if pos_ok && vel_ok {
            let pf = if self.velocity { e.position } else { self.pf };
            out.snap_end(pf, self.vf, self.af);
        }
        pos_ok && vel_ok
    }

    /// The minimum-time profile (with the brake first).
    #[inline(never)]
    pub(crate) fn min_profile(&self, out: &mut Profile) -> bool {
        self.build(self.min_pieces(), out)
    }

    /// The profile of duration `t` (with the brake first); `false` where there is none.
    #[inline(never)]
    pub(crate) fn profile_of(&self, t: R, out: &mut Profile) -> bool {
        self.pieces_of(t - self.t_brake)
            .is_some_and(|main| self.build(main, out))
    }
}

/// Writes the pieces `list` from position `p0` and velocity `v0` (second order: each
/// piece's acceleration, the velocity continuous; `first`: each piece's velocity) to
/// `out` as segments of jerk 0, the pieces of zero length left out; the end state is
/// where the last ends (with the last acceleration). In the second order, a piece of zero
/// acceleration starts at the velocity `level` where that is finite (see [`Main`]).
#[inline(never)]
fn write(
    out: &mut Profile,
    p0: R,
    v0: R,
    list: &[Piece],
    first: bool,
    level: R,
    kind: ProfileKind,
) {
    for slot in out.intermediate.iter_mut().take(out.n_intermediate) {
        *slot = Intermediate::NegLin;
    }
    out.n_intermediate = 0;
    out.kind = kind;
    let (mut p, mut v, mut a) = (p0, v0, 0.0);
    let (mut n, mut total) = (0, 0.0);
    for &(t, x) in list {
        if !(t > 0.0) {
            continue;
        }
        let Some(slot) = out.segments.get_mut(n) else {
            break;
        };
        (v, a) = if first {
            (x, 0.0)
        } else if x == 0.0 && level.is_finite() {
            (level, x)
        } else {
            (v, x)
        };
        *slot = Segment {
            duration: t,
            jerk: 0.0,
            position: p,
            velocity: v,
            acceleration: a,
        };
        p += t * (v + t * (0.5 * a));
        v += t * a;
        n += 1;
        total += t;
    }
    // The slots past the new length read as in an idle profile (see `set_seven`).
    for slot in out.segments.iter_mut().take(out.len).skip(n) {
        *slot = Segment::ZERO;
    }
    out.len = n;
    out.duration = total;
    out.end = DofState {
        position: p,
        velocity: v,
        acceleration: a,
        jerk: 0.0,
    };
}

/// [`Lower`]'s minimum-time profile of `pr`.
#[cold]
#[inline(never)]
pub(crate) fn min_profile(pr: &DofProblem, out: &mut Profile) -> bool {
    Lower::new(pr).min_profile(out)
}

/// The profile of duration `t` of `pr`, or just above its minimum or an end of its
/// inoperative interval (where a quadratic's double root can round off) that extremal
/// profile, ending early within [`tolerance::near_below`] (of cycle time `cycle`); `false`
/// where none.
#[cold]
#[inline(never)]
pub(crate) fn profile_of(pr: &DofProblem, t: R, cycle: R, out: &mut Profile) -> bool {
    let plan = Lower::new(pr);
    if plan.profile_of(t, out) {
        return true;
    }
    let near = |d: R| tolerance::near_below(d, t, cycle);
    if near(plan.t_min) && plan.min_profile(out) {
        return true;
    }
    plan.blocked
        .and_then(|(l, r)| [l, r].into_iter().find(|&d| near(d)))
        .is_some_and(|d| plan.profile_of(d, out))
}

/// The stop of a lower-order DOF (the safety layer's): to rest at the full acceleration
/// after the brake (second order), at once (first order), its end where it stops.
#[cold]
#[inline(never)]
pub(crate) fn stop(pr: &DofProblem, out: &mut Profile) {
    let at_rest = DofProblem {
        vf: 0.0,
        af: 0.0,
        ..*pr
    };
    let plan = Lower::new(&at_rest);
    let ramp = if plan.order == Order::First {
        (0.0, 0.0)
    } else {
        second::ramp(plan.v1, 0.0, &pr.limits)
    };
    write(
        out,
        pr.p0,
        pr.v0,
        &[plan.brake, ramp],
        plan.order == Order::First,
        R::NAN,
        ProfileKind::Stop,
    );
    let end = out.end_state().position;
    out.snap_end(end, 0.0, 0.0);
}

/// Phase synchronization of a lower-order leading profile `lead` onto the DOF `pr`: the
/// lead's pieces with their values scaled by `lambda`, from `pr`'s start; `false` where
/// that leaves `pr`'s limits or misses its target (or the orders differ: a first-order
/// lead's velocity jumps are no motion of a second-order DOF).
#[cold]
#[inline(never)]
pub(crate) fn scaled(
    lead: &Profile,
    lead_pr: &DofProblem,
    lambda: R,
    pr: &DofProblem,
    out: &mut Profile,
) -> bool {
    let first = lead_pr.limits.amax == R::INFINITY;
    let plan = Lower::new(pr);
    if first != (plan.order == Order::First) || !pr.lower() {
        return false;
    }
    let mut list = [(0.0, 0.0); MAX_LEAD];
    for (slot, s) in list.iter_mut().zip(lead.segments()) {
        let x = if first { s.velocity } else { s.acceleration };
        *slot = (s.duration, lambda * x);
    }
    let b = &pr.limits;
    let atol = tolerance::LIMIT * (b.amax - b.amin);
    if !first
        && !list
            .iter()
            .all(|&(_, a)| a <= b.amax + atol && a >= b.amin - atol)
    {
        return false;
    }
    let n = lead.segments().len().min(MAX_LEAD);
    write(
        out,
        pr.p0,
        pr.v0,
        list.get(..n).unwrap_or(&[]),
        first,
        R::NAN,
        lead.kind(),
    );
    plan.end_ok(out)
}

/// Most segments of a lower-order profile: the brake and three pieces.
const MAX_LEAD: usize = 4;
