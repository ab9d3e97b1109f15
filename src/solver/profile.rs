//! Building and checking a profile ([`crate::Profile`]): segments integrated from the start
//! state, the end check every candidate shares, the landing of a stretched profile, and
//! the evaluation at any time.

use super::R;
use super::math::abs;
use super::problem::Limits;
use super::tolerance;
use super::{DofState, Profile, Segment};
use crate::bounds::ANCHOR_SEGMENTS;
use crate::float::sealed::Elementary as _;
use crate::profile::{Intermediate, MAX_SEGMENTS, ProfileKind};

/// Advances the state (p, v, a) by `t` under constant jerk `j`.
#[inline]
#[must_use]
pub(crate) fn integrate(p: R, v: R, a: R, j: R, t: R) -> (R, R, R) {
    (
        p + t * (v + t * (0.5 * a + t * (j * (1.0 / 6.0)))),
        v + t * (a + t * (0.5 * j)),
        a + t * j,
    )
}

/// The integration of a profile under construction, segment by segment (shared by
/// [`Profile::from_segments`] and [`check_segments`], so that a candidate checked without
/// being stored is exactly the profile that would be built).
struct Walk {
    p: R,
    v: R,
    a: R,
    total: R,
    /// Rounding scale of the acceleration reached: the magnitudes that produced it, summed
    /// over every segment since the start (a bound on the rounding each one added).
    a_terms: R,
}

impl Walk {
    #[inline(always)]
    fn new(p: R, v: R, a: R) -> Self {
        Self {
            p,
            v,
            a,
            total: 0.0,
            // Nothing rounded yet: the start state is given (the current state, or the end
            // of a brake), and a plateau from it keeps its acceleration, so that the profile
            // starts exactly there (snapped, a state one ulp beyond a limit lost that ulp).
            a_terms: 0.0,
        }
    }

    /// The next segment, of duration `t` and jerk `j`, from the state reached; the state
    /// advances to its end.
    #[inline(always)]
    fn step(&mut self, mut t: R, j: R, next_is_plateau: bool, bounds: &Limits) -> Segment {
        // A duration a rounding below zero (a root of a step-2 equation at a vanishing
        // segment) is none: integrated, it moved the state back by an ulp, and the
        // profile's start was no longer exactly the caller's state. (And −0 is +0: the
        // clamps' max of −0 and +0 is either, by the FPU, and the boards' bits differed.)
        if t <= 0.0 {
            t = 0.0;
        }
        let mut a = self.a;
        if j != 0.0 && next_is_plateau {
            // A ramp into a plateau ends exactly on the plateau's level (zero or a limit)
            // when it ends within rounding of it: its duration is adjusted, so the
            // motion stays continuous and the plateau exact. (Not into a plateau of zero
            // length: there the ramp's duration, refined on the position, is the more exact
            // one.)
            // (Relative to every magnitude the acceleration carries the rounding of: a
            // tiny ramp after a large one ends within the large one's rounding of zero.)
            let a_end = a + j * t;
            let snap = tolerance::SNAP_ACCELERATION * (self.a_terms + abs(a) + abs(j * t));
            for level in [0.0, bounds.amax, bounds.amin] {
                if abs(a_end - level) <= snap {
                    let t_level = (level - a) / j;
                    if t_level >= 0.0 {
                        t = t_level;
                    }
                }
            }
        }
        if j == 0.0 {
            // What rounding leaves after the adjusted ramps (an ulp of their terms).
            let snap = tolerance::SNAP_ACCELERATION * self.a_terms;
            for level in [0.0, bounds.amax, bounds.amin] {
                if abs(a - level) <= snap {
                    a = level;
                }
            }
        }
        // (A ramp of zero length rounds nothing; one that follows others adds its terms to
        // the rounding they left.)
        if t > 0.0 {
            self.a_terms += abs(a) + abs(j * t);
        }
        let seg = Segment {
            duration: t,
            jerk: j,
            position: self.p,
            velocity: self.v,
            acceleration: a,
        };
        (self.p, self.v, self.a) = integrate(self.p, self.v, a, j, t);
        self.total += t;
        seg
    }
}

/// Integrates `segments` (duration, jerk) from the state (p, v, a) into `slots`, as many as
/// both hold (a ramp into a zero-jerk segment snapped onto its level, see [`Walk::step`]):
/// the walk at the end, and the count written.
fn walk_into<'s>(
    slots: impl Iterator<Item = &'s mut Segment>,
    (p, v, a): (R, R, R),
    segments: impl IntoIterator<Item = (R, R)>,
    bounds: &Limits,
) -> (Walk, usize) {
    let mut walk = Walk::new(p, v, a);
    let mut list = segments.into_iter().peekable();
    let mut n = 0;
    for slot in slots {
        let Some((t, j)) = list.next() else {
            break;
        };
        let next_is_plateau = list.peek().is_some_and(|&(tn, jn)| jn == 0.0 && tn > 0.0);
        *slot = walk.step(t, j, next_is_plateau, bounds);
        n += 1;
    }
    (walk, n)
}

/// The end-state check of a profile, segment by segment (see [`Profile::end_error`]).
struct EndCheck {
    vscale: R,
    ascale: R,
    vtol: R,
    atol: R,
    /// Position scale: the distance the motion covers (a bound on the excursion of every
    /// segment, so a long hold that swings far and comes back counts), plus the rounding
    /// floor of the positions themselves (see `tolerance::POSITION_FLOOR`).
    travel: R,
    pabs: R,
    /// Drift: the velocity carried into a segment is exact only to an ulp of the largest
    /// velocity before it, and that error grows linearly over the segment.
    vpeak: R,
    drift: R,
}

impl EndCheck {
    /// A check against bounds `b` of a profile towards target velocity `vf`, whose
    /// positions are at least `pabs` in magnitude (their rounding).
    #[inline(always)]
    fn new(b: &Limits, vf: R, pabs: R) -> Self {
        let vscale = (b.vmax - b.vmin).fmax(abs(vf));
        let ascale = b.amax - b.amin;
        Self {
            vscale,
            ascale,
            vtol: tolerance::LIMIT * vscale,
            atol: tolerance::LIMIT * ascale,
            travel: 0.0,
            pabs,
            vpeak: 0.0,
            drift: 0.0,
        }
    }

    /// Takes segment `s` into account; `false` if it leaves the bounds `b`.
    #[inline(always)]
    fn segment(&mut self, b: &Limits, s: &Segment) -> bool {
        let t = s.duration;
        // A segment of zero length ends where it starts (where the next one starts, or at
        // the end state, both checked).
        if !(t > 0.0) {
            return true;
        }
        self.vpeak = self.vpeak.fmax(abs(s.velocity));
        self.drift += t * self.vpeak;
        self.travel +=
            t * (abs(s.velocity) + t * (0.5 * abs(s.acceleration) + t * abs(s.jerk) * (1.0 / 6.0)));
        self.pabs = self.pabs.fmax(abs(s.position));
        // The state at the end of every segment, and any velocity extremum inside (the
        // start of the first is the caller's state, checked by validation).
        let a_end = s.acceleration + s.jerk * s.duration;
        if !(a_end <= b.amax + self.atol && a_end >= b.amin - self.atol) {
            return false;
        }
        if s.jerk != 0.0 && (s.acceleration < 0.0) != (a_end < 0.0) {
            let v_ext = s.velocity - s.acceleration * s.acceleration / (2.0 * s.jerk);
            if !(v_ext <= b.vmax + self.vtol && v_ext >= b.vmin - self.vtol) {
                return false;
            }
        }
        true
    }

    /// The end-state error of the end state `end` against `target` (see
    /// [`Profile::end_error`]).
    #[inline(always)]
    fn finish(&self, b: &Limits, end: (R, R, R), target: (R, R, R)) -> Option<R> {
        let (p, v, a) = end;
        let (pf, vf, af) = target;
        let pabs = self.pabs.fmax(abs(p));
        // (The constant factors are folded at compile time: no division at run time.)
        const SHARE: R = tolerance::FLOOR_SHARE / tolerance::END_POSITION;
        const ULPS: R = tolerance::POSITION_ULPS * R::EPSILON / tolerance::END_POSITION;
        const DRIFT: R = tolerance::DRIFT_ULPS * R::EPSILON / tolerance::END_POSITION;
        // (The ulp of a subnormal position is the least subnormal, not eps·|p|.)
        const LEAST: R = R::from_bits(1) / R::EPSILON;
        let floor = (tolerance::POSITION_FLOOR * pabs)
            .fmin(SHARE * self.travel)
            .fmax(ULPS * pabs.fmax(LEAST))
            .fmax(DRIFT * self.drift);
        let pscale = self.travel + floor;
        if !(v <= b.vmax + self.vtol && v >= b.vmin - self.vtol) {
            return None;
        }
        // (Less the rounding of the integration itself: see `tolerance::ROUNDING_ULPS`.)
        const ROUNDING: R = tolerance::ROUNDING_ULPS * R::EPSILON;
        let miss = (abs(p - pf) - ROUNDING * pabs.fmax(LEAST)).fmax(0.0);
        let ep = miss / (tolerance::END_POSITION * pscale);
        let ev = abs(v - vf) / (tolerance::END_VELOCITY * self.vscale);
        let ea = abs(a - af) / (tolerance::END_ACCELERATION * self.ascale);
        // NaN-safe: a NaN error compares false and yields None below.
        let err = ep.fmax(ev).fmax(ea);
        if err <= R::MAX { Some(err) } else { None }
    }
}

/// The end-state error ([`Profile::end_error`]) and the duration of the profile that
/// [`Profile::from_segments`] would build from `start` through `segments`, computed
/// without storing it: the same integration, bit for bit, so the profile built later from
/// the same segments has exactly this error and duration. `None` if it leaves the bounds.
pub(crate) fn check_segments(
    start: (R, R, R),
    segments: &[(R, R); 7],
    bounds: &Limits,
    target: (R, R, R),
) -> Option<(R, R)> {
    let (p, v, a) = start;
    let mut walk = Walk::new(p, v, a);
    let mut check = EndCheck::new(bounds, target.1, abs(target.0));
    for (k, &(t, j)) in segments.iter().enumerate() {
        let next_is_plateau = segments
            .get(k + 1)
            .is_some_and(|&(tn, jn)| jn == 0.0 && tn > 0.0);
        let seg = walk.step(t, j, next_is_plateau, bounds);
        if !check.segment(bounds, &seg) {
            return None;
        }
    }
    let err = check.finish(bounds, (walk.p, walk.v, walk.a), target)?;
    Some((err, walk.total))
}

impl Profile {
    /// Builds a profile from the start state and (duration, jerk) pairs by integration.
    /// Durations must be non-negative; at most [`MAX_SEGMENTS`] are used.
    ///
    /// A jerk ramp that leads into a zero-jerk segment and ends within rounding of zero or
    /// of an acceleration limit is adjusted to end exactly there (see
    /// [`tolerance::SNAP_ACCELERATION`]): over a long plateau, a residual acceleration of
    /// 1e-19 would otherwise integrate into a visible position error.
    #[must_use]
    pub(crate) fn from_segments(
        p: R,
        v: R,
        a: R,
        segments: impl IntoIterator<Item = (R, R)>,
        kind: ProfileKind,
        bounds: &Limits,
    ) -> Self {
        let mut prof = Self::idle(p, v, a);
        prof.append_segments(p, v, a, segments, kind, bounds);
        prof
    }

    /// [`Profile::from_segments`] of exactly seven segments (the basic profiles of steps 1
    /// and 2), from an array, in place (a loop of known length, without the iterator's
    /// look-ahead).
    pub(crate) fn set_seven(
        &mut self,
        p: R,
        v: R,
        a: R,
        segments: &[(R, R); 7],
        kind: ProfileKind,
        bounds: &Limits,
    ) {
        // The slots past the length read as in an idle profile (equality and serde see
        // them), and every profile keeps them so (only `idle` shortens one): of those only
        // the ones this profile used need clearing, not the whole 0.6 KB.
        if self.len > 7 {
            for slot in self.segments.iter_mut().take(self.len).skip(7) {
                *slot = Segment::ZERO;
            }
        }
        for slot in self.intermediate.iter_mut().take(self.n_intermediate) {
            *slot = Intermediate::NegLin;
        }
        self.n_intermediate = 0;
        self.kind = kind;
        let mut walk = Walk::new(p, v, a);
        for (k, (slot, &(t, j))) in self.segments.iter_mut().zip(segments).enumerate() {
            let next_is_plateau = segments
                .get(k + 1)
                .is_some_and(|&(tn, jn)| jn == 0.0 && tn > 0.0);
            *slot = walk.step(t, j, next_is_plateau, bounds);
        }
        self.len = segments.len();
        self.end_walk(&walk);
    }

    /// Takes the end state and the duration from the finished `walk`.
    #[inline(always)]
    fn end_walk(&mut self, walk: &Walk) {
        self.end = DofState {
            position: walk.p,
            velocity: walk.v,
            acceleration: walk.a,
            jerk: 0.0,
        };
        self.duration = walk.total;
    }

    /// The build of [`Profile::from_segments`] into this profile, which is idle at
    /// (p, v, a).
    fn append_segments(
        &mut self,
        p: R,
        v: R,
        a: R,
        segments: impl IntoIterator<Item = (R, R)>,
        kind: ProfileKind,
        bounds: &Limits,
    ) {
        self.kind = kind;
        let (walk, n) = walk_into(self.segments.iter_mut(), (p, v, a), segments, bounds);
        self.len += n;
        self.end_walk(&walk);
    }

    /// Makes this profile (`main`, a basic profile from the state the brake ends in, as the
    /// X.001–X.009 tree computed it) the profile that first runs `brake` (the tree's
    /// intermediate segments, from the state (p, v, a)) and then `main`, in place: `main`'s
    /// segments move up behind the brake's (no second 0.7 KB profile to build, fill and
    /// copy). They are kept
    /// as they are, so the basic profile stays exact; the junction carries only the
    /// rounding of integrating the brake (relative 1e-16 of the largest velocity the brake
    /// passes through).
    /// Segments beyond [`MAX_SEGMENTS`] would be dropped (the brake has at most five, a basic
    /// profile seven and a rest).
    pub(crate) fn prepend_brake(
        &mut self,
        (p, v, a): (R, R, R),
        brake: &[(R, R)],
        pieces: &[Intermediate],
        bounds: &Limits,
    ) {
        let k = brake.len();
        let main_len = self.len;
        // Main's segments up by k, from the last (the slots they leave are overwritten).
        for i in (0..main_len).rev() {
            if let Some(&seg) = self.segments.get(i)
                && let Some(slot) = self.segments.get_mut(i + k)
            {
                *slot = seg;
            }
        }
        self.len = (main_len + k).min(MAX_SEGMENTS);
        // The brake, integrated from (p, v, a) as `from_segments` would (a ramp into a
        // plateau is snapped onto it only where the next brake segment is one).
        let (walk, _) = walk_into(
            self.segments.iter_mut().take(k),
            (p, v, a),
            brake.iter().copied(),
            bounds,
        );
        // The duration summed segment by segment, the brake's first.
        let mut duration = walk.total;
        for seg in self.segments.iter().take(self.len).skip(k) {
            duration += seg.duration;
        }
        self.duration = duration;
        let old_n = self.n_intermediate;
        self.n_intermediate = 0;
        for (slot, &piece) in self.intermediate.iter_mut().zip(pieces) {
            *slot = piece;
            self.n_intermediate += 1;
        }
        // The pieces past the new count read as in an idle profile (see `set_seven`).
        for slot in self
            .intermediate
            .iter_mut()
            .take(old_n)
            .skip(self.n_intermediate)
        {
            *slot = Intermediate::NegLin;
        }
    }

    /// `None` if the profile leaves the bounds anywhere; otherwise its end-state error: the
    /// largest of the position, velocity and acceleration mismatches with the target, each
    /// relative to its scale and divided by its tolerance ([`tolerance::END_POSITION`] …),
    /// so that a value up to 1 is acceptable.
    #[must_use]
    pub(crate) fn end_error(&self, pf: R, vf: R, af: R, b: &Limits) -> Option<R> {
        let mut check = EndCheck::new(b, vf, abs(pf));
        for s in self.segments() {
            if !check.segment(b, s) {
                return None;
            }
        }
        let e = &self.end;
        check.finish(b, (e.position, e.velocity, e.acceleration), (pf, vf, af))
    }

    /// Makes sure the last segment ends on the target (what the snapped end state,
    /// [`Profile::snap_end`], may hide): `false` where it cannot within
    /// [`tolerance::LANDING`]. Every built profile passed the end check, so only the
    /// allowance that check makes for drift can leave it off: where that allowance,
    /// bounded by the duration and the largest velocity of the profile, stays below the
    /// allowance for the displacement (and the rounding of the positions), nothing is done.
    /// Otherwise the end is integrated, and a drift beyond the end tolerances is closed
    /// ([`Profile::close_drift`]).
    #[inline(always)]
    #[must_use]
    pub(crate) fn land(&mut self, pf: R, vf: R, af: R, b: &Limits, jmax: R) -> bool {
        let Some(first) = self.segments().first() else {
            return true;
        };
        // The largest |v| of the profile: inside the limits, but for the brake of a state
        // beyond them, which runs from v0 at most to its braking velocity, within
        // a0²/(2J) of v0. (Compared without a division.)
        let (v0, a0) = (abs(first.velocity), first.acceleration);
        let vm = if v0 > b.vmax { v0 } else { b.vmax };
        let vm = if vm > -b.vmin { vm } else { -b.vmin };
        let two_j = 2.0 * jmax;
        let p0 = first.position;
        let reach = abs(pf - p0) + tolerance::POSITION_FLOOR * abs(p0).fmax(abs(pf));
        tolerance::DRIFT_ULPS * R::EPSILON * self.duration * (two_j * vm + a0 * a0)
            <= tolerance::END_POSITION * two_j * reach
            || self.land_exactly(pf, vf, af, b)
    }

    /// The cold part of [`Profile::land`].
    #[cold]
    #[inline(never)]
    fn land_exactly(&mut self, pf: R, vf: R, af: R, b: &Limits) -> bool {
        let error = self.landing_error(pf, vf, af, b);
        if error <= 1.0 {
            return true;
        }
        // (Closed as far as it goes; the end decides.)
        let _ = self.close_drift(pf);
        self.landing_error(pf, vf, af, b) <= tolerance::LANDING
    }

    /// The end error of the integrated segments against the target, as
    /// [`Profile::end_error`] measures it, but without the limits (which the brake of a
    /// state beyond them does not keep) and without the allowance for drift; infinite
    /// where it is not a number.
    fn landing_error(&self, pf: R, vf: R, af: R, b: &Limits) -> R {
        let segments = self.segments();
        let Some(last) = segments.last() else {
            return 0.0;
        };
        let (p, v, a) = integrate(
            last.position,
            last.velocity,
            last.acceleration,
            last.jerk,
            last.duration,
        );
        let mut travel = 0.0;
        let mut pabs = abs(pf).fmax(abs(p));
        for s in segments {
            let t = s.duration.fmax(0.0);
            travel += t
                * (abs(s.velocity)
                    + t * (0.5 * abs(s.acceleration) + t * abs(s.jerk) * (1.0 / 6.0)));
            pabs = pabs.fmax(abs(s.position));
        }
        // (The ulp of a subnormal position is the least subnormal, not eps·|p|.)
        const LEAST: R = R::from_bits(1) / R::EPSILON;
        // (The floor of the rounding a state carries, not capped by the travel as the
        // candidates' is, which must not prefer a wrong candidate on it: the rest of a
        // motion replanned from its last ramp ends as far off as its state carries.)
        let floor = (tolerance::POSITION_FLOOR * pabs).fmax(
            tolerance::POSITION_ULPS * R::EPSILON / tolerance::END_POSITION * pabs.fmax(LEAST),
        );
        let ep = abs(p - pf) / (tolerance::END_POSITION * (travel + floor));
        let ev = abs(v - vf) / (tolerance::END_VELOCITY * (b.vmax - b.vmin).fmax(abs(vf)));
        let ea = abs(a - af) / (tolerance::END_ACCELERATION * (b.amax - b.amin));
        let error = ep.fmax(ev).fmax(ea);
        if error <= R::MAX { error } else { R::INFINITY }
    }

    /// Closes the drift of a long creep: a DOF that creeps for a long time carries the
    /// rounding of the velocity it creeps at (an ulp of the velocities before it) over
    /// that time, and ends that far off the target. The creep's velocity (the longest
    /// segment without jerk and acceleration) is moved by the drift over the time from
    /// the creep to the end, where that lies within its rounding (at most
    /// [`tolerance::DRIFT_ULPS`] of the largest velocity before it), and the segments
    /// after it are integrated anew: the end lands on the target position, and the
    /// velocity steps by that rounding where the creep starts. Nothing is done where there
    /// is no such creep, and nothing more once the drift would exceed that rounding.
    /// Returns whether the creep was moved.
    fn close_drift(&mut self, pf: R) -> bool {
        let Some(segments) = self.segments.get_mut(..self.len) else {
            return false;
        };
        let mut creep = None;
        let mut longest = 0.0;
        for (k, s) in segments.iter().enumerate() {
            if s.jerk == 0.0 && s.acceleration == 0.0 && s.duration > longest {
                longest = s.duration;
                creep = Some(k);
            }
        }
        let Some(k) = creep else {
            return false;
        };
        let Some((head, tail)) = segments.split_at_mut_checked(k) else {
            return false;
        };
        let vpeak = head.iter().fold(0.0, |m: R, s| m.fmax(abs(s.velocity)));
        let rest: R = tail.iter().map(|s| s.duration).sum();
        let bound = tolerance::DRIFT_ULPS * R::EPSILON * vpeak;
        let (mut moved, mut applied) = (0.0, false);
        for _ in 0..crate::bounds::DRIFT_CLOSURES {
            let Some(last) = tail.last() else {
                return false;
            };
            let (p_end, _, _) = integrate(
                last.position,
                last.velocity,
                last.acceleration,
                last.jerk,
                last.duration,
            );
            let dv = (pf - p_end) / rest;
            moved += dv;
            if !(abs(moved) <= bound) || dv == 0.0 {
                return applied;
            }
            applied = true;
            let mut state = None;
            for s in tail.iter_mut() {
                match state {
                    None => s.velocity += dv,
                    Some((p, v)) => {
                        s.position = p;
                        s.velocity = v;
                    }
                }
                let (p, v, _) =
                    integrate(s.position, s.velocity, s.acceleration, s.jerk, s.duration);
                state = Some((p, v));
            }
        }
        applied
    }

    /// Sets the end state to exactly `(pf, vf, af)`, once [`Profile::end_error`] has shown it
    /// is within rounding of it: a finished motion rests exactly on its target.
    pub(crate) fn snap_end(&mut self, pf: R, vf: R, af: R) {
        self.end = DofState {
            position: pf,
            velocity: vf,
            acceleration: af,
            jerk: 0.0,
        };
    }

    /// Writes the start states of the profile's last [`ANCHOR_SEGMENTS`] segments that last
    /// (and of the zero-length ones after them) anew, integrated
    /// backwards from its end state (the target), where that moves the first of them by no
    /// more than [`tolerance::ANCHOR`] (rounding): so that a state on its last segments is
    /// consistent with the target to the rounding of those, not of the whole walk, and a
    /// replan from there finds the rest exactly. The walk's rounding moves from the end to
    /// that segment's start.
    ///
    /// Where the tail would move by more, as a long creep's end does (a step-2 profile
    /// creeping 7170 s ends 1.1e-12 off, well within its end tolerances but 4e-5 of its
    /// last ramp's travel, so that a state on that ramp replanned to a profile 6 % longer),
    /// the creep's drift is closed first ([`Profile::close_drift`]), then it is anchored;
    /// only with `creeps`: a profile stretched to a longer duration than its minimum, of
    /// constant-jerk segments continuous in acceleration and velocity (not a lower
    /// order's pieces, which jump).
    pub(crate) fn anchor_tail(&mut self, b: &Limits, creeps: bool) {
        if !self.anchor_once(b) && creeps && self.close_drift(self.end.position) {
            self.anchor_once(b);
        }
    }

    /// [`Profile::anchor_tail`]'s anchoring: `false` where it would move the tail by more
    /// than [`tolerance::ANCHOR`] (the tail is then left as it is).
    fn anchor_once(&mut self, b: &Limits) -> bool {
        let e = self.end;
        let n = self.len;
        // (Counted from the last segment that lasts: zero-length ones after it, as a
        // profile whose last plateaus vanished has, move nothing.)
        let lasting = self
            .segments()
            .iter()
            .rposition(|s| s.duration > 0.0)
            .map_or(n, |k| k + 1);
        let first = lasting.saturating_sub(ANCHOR_SEGMENTS).max(1);
        let Some((head, rest)) = self.segments.split_at_mut_checked(first) else {
            return true;
        };
        let Some((tail, rest)) = rest.split_at_mut_checked(lasting.saturating_sub(first)) else {
            return true;
        };
        let trailing = rest
            .get_mut(..n.saturating_sub(lasting))
            .unwrap_or_default();
        // (Never a segment that starts at time 0: `at_time(0)` is the start, exactly.)
        let (Some(f), true) = (tail.first(), head.iter().any(|s| s.duration > 0.0)) else {
            return true;
        };
        let mut back = [(0.0, 0.0, 0.0); ANCHOR_SEGMENTS];
        let (mut p, mut v, mut a) = (e.position, e.velocity, e.acceleration);
        for (slot, s) in back.iter_mut().zip(tail.iter()).rev() {
            (p, v, a) = integrate(p, v, a, s.jerk, -s.duration);
            *slot = (p, v, a);
        }
        let near = |x: R, y: R, scale: R| abs(x - y) <= tolerance::ANCHOR * scale;
        // The walk's rounding is of the positions it passes and the distance it covers
        // (summed only where the move is not within the rounding of its ends' positions).
        let walk = || {
            head.iter()
                .chain(tail.iter())
                .fold(abs(e.position), |m, s| {
                    m.fmax(abs(s.position)) + s.duration * abs(s.velocity)
                })
        };
        let pscale = abs(f.position).fmax(abs(e.position));
        if (near(p, f.position, pscale) || near(p, f.position, walk()))
            && near(v, f.velocity, (b.vmax - b.vmin).fmax(abs(v)))
            && near(a, f.acceleration, (b.amax - b.amin).fmax(abs(a)))
        {
            for (s, &(p, v, a)) in tail.iter_mut().zip(&back) {
                (s.position, s.velocity, s.acceleration) = (p, v, a);
            }
            for s in trailing {
                (s.position, s.velocity, s.acceleration) = (e.position, e.velocity, e.acceleration);
            }
            return true;
        }
        false
    }

    /// Appends a rest of `t` \[s\] on the end state (a zero-jerk segment; for an end state
    /// at rest, it stays exactly there). No-op when the profile is full.
    pub(crate) fn append_rest(&mut self, t: R) {
        // Continuous: from where the last segment ends (the end state is the target it
        // reaches within the end tolerances).
        let (p, v, a) = match self.segments().last() {
            Some(s) => integrate(s.position, s.velocity, s.acceleration, s.jerk, s.duration),
            None => (self.end.position, self.end.velocity, self.end.acceleration),
        };
        if let Some(slot) = self.segments.get_mut(self.len) {
            *slot = Segment {
                duration: t,
                jerk: 0.0,
                position: p,
                velocity: v,
                acceleration: a,
            };
            self.len += 1;
            self.duration += t;
        }
    }

    /// Lets the profile end at `t` instead of its own end (synchronized DOFs whose segment
    /// sums differ in the last ulps): a later `t` rests on the end state between the two, an
    /// earlier one (within rounding, for whole cycles) cuts that rounding off, so that at `t`
    /// every synchronized DOF is exactly on its target, and the extrapolation past the end
    /// starts from `t`.
    pub(crate) fn end_at(&mut self, t: R) {
        self.duration = t;
    }
}

/// Whether zero-jerk segment `s` ends with velocity `v` and acceleration `a` (the next
/// one's start, or the target), to rounding: a hold does, a lower order's piece that jumps
/// does not.
fn joins(s: &Segment, v: R, a: R) -> bool {
    #[allow(clippy::float_cmp)] // exact: a hold keeps its acceleration
    let held = s.acceleration == a;
    let reached = s.velocity + s.acceleration * s.duration;
    held && abs(reached - v) <= tolerance::ANCHOR * abs(reached).fmax(abs(v)).fmax(abs(s.velocity))
}

/// [`Profile::at_time`] in this precision.
///
/// The second half of the motion is timed from its end: `duration − t` is exact there
/// (the two lie within a factor of two), so that every DOF of a synchronized trajectory is
/// evaluated at the same instant before its end, not each at its own rounding of `t`
/// within its segments (an ulp of a 6280 s motion is 9e-13 s, which spread the DOFs'
/// minima from a state 1.3 ms before the end over 1.4e-12 s, and one onto a moving target
/// took a loop of 152 s for it). The second half of a last ramp is integrated back from
/// the end state, the target: a late state is then consistent with the target to the
/// rounding of the short rest, not of the whole segment's terms. Both only where the
/// segments end at the duration to rounding (`SAME_DURATION`); where they end early
/// (within `tolerance::near_below`), the motion is timed from its start and waits on the
/// target.
pub(crate) fn at_time(prof: &Profile, t: R) -> DofState {
    let state = |(p, v, a): (R, R, R), j: R| DofState {
        position: p,
        velocity: v,
        acceleration: a,
        jerk: j,
    };
    let e = &prof.end;
    // From its duration on, the end state (the segments may sum a rounding past it).
    if !(t < prof.duration) {
        let tau = (t - prof.duration).fmax(0.0);
        return state(
            integrate(e.position, e.velocity, e.acceleration, 0.0, tau),
            0.0,
        );
    }
    // (The last ramp is the last segment that lasts: zero-length ones after it are never
    // reached.)
    let segments = prof.segments();
    let lasting = segments
        .iter()
        .rposition(|s| s.duration > 0.0)
        .map_or(0, |k| k + 1);
    let segments = segments.get(..lasting).unwrap_or(segments);
    // (The sum only for a late `t`: it costs what the walk from the start would.)
    let ends_at_duration = || {
        let sum = segments.iter().fold(0.0, |acc, s| acc + s.duration);
        abs(sum - prof.duration) <= tolerance::SAME_DURATION * prof.duration
    };
    if t >= 0.5 * prof.duration && ends_at_duration() {
        let before = prof.duration - t;
        let mut after = 0.0;
        // The state and jerk at the end of the segment reached (walking back): the target,
        // then each segment's start.
        let mut end = ((e.position, e.velocity, e.acceleration), None);
        for s in segments.iter().rev() {
            let end_of = after;
            after += s.duration;
            if before <= after {
                // `back`: how long before its own end the segment is at `t`.
                let back = (before - end_of).fmax(0.0);
                // Its second half back from its end (the start of the next segment, or
                // the target), where it runs on continuously into it: not a lower order's
                // pieces, of zero jerk, which may jump onto the next one's acceleration or
                // velocity.
                let ((p, v, a), next_jerk) = end;
                let continuous =
                    s.jerk != 0.0 || next_jerk.is_some_and(|j: R| j != 0.0) || joins(s, v, a);
                let moved = if continuous && back < 0.5 * s.duration {
                    // (A segment of zero jerk keeps its own acceleration: the next one's
                    // start may carry a rounding of it, which a long creep would turn
                    // into a velocity beyond the limit.)
                    let a = if s.jerk == 0.0 { s.acceleration } else { a };
                    integrate(p, v, a, s.jerk, -back)
                } else {
                    let tau = (s.duration - back).fmax(0.0);
                    integrate(s.position, s.velocity, s.acceleration, s.jerk, tau)
                };
                return state(moved, s.jerk);
            }
            end = ((s.position, s.velocity, s.acceleration), Some(s.jerk));
        }
    }
    let mut start = 0.0;
    for s in segments {
        let end = start + s.duration;
        if t < end {
            let tau = (t - start).fmax(0.0);
            let moved = integrate(s.position, s.velocity, s.acceleration, s.jerk, tau);
            return state(moved, s.jerk);
        }
        start = end;
    }
    // Between the end of the segments and the duration: on the target.
    state((e.position, e.velocity, e.acceleration), 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `check_segments` gives exactly the end error and the duration of the profile that
    /// `from_segments` builds from the same segments (bit for bit), and `set_seven` builds
    /// that same profile, over random seven-segment
    /// jerk patterns, including ramps that end within rounding of a plateau's level.
    #[test]
    fn check_segments_is_the_built_profile() {
        let mut next = super::super::math::xorshift(0x1234_5678_9abc_def0);
        let bounds = Limits {
            vmax: 2.0,
            vmin: -1.5,
            amax: 1.0,
            amin: -0.8,
        };
        let pattern = [1.0, 0.0, -1.0, 0.0, -1.0, 0.0, 1.0];
        let mut compared = 0;
        for k in 0..5000 {
            let j = if k % 2 == 0 { 3.0 } else { -3.0 };
            let (p, v, a) = (next() * 10.0 - 5.0, next() * 2.0 - 1.0, next() * 1.6 - 0.8);
            let mut segs = [(0.0, 0.0); 7];
            for (s, pj) in segs.iter_mut().zip(pattern) {
                // Some segments of zero length, some ramps that land on a level.
                let t = if next() < 0.2 { 0.0 } else { next() * 0.5 };
                *s = (t, pj * j);
            }
            if k % 3 == 0 {
                // The first ramp ends a rounding error off the acceleration limit.
                segs[0].0 = ((bounds.amax - a) / j).abs() * (1.0 + 1e-14);
            }
            let target = (next(), next() - 0.5, next() - 0.5);
            let prof = Profile::from_segments(p, v, a, segs, ProfileKind::Idle, &bounds);
            let mut seven = Profile::idle(0.0, 0.0, 0.0);
            seven.set_seven(p, v, a, &segs, ProfileKind::Idle, &bounds);
            assert_eq!(seven, prof, "case {k}: set_seven builds another profile");
            let built = prof
                .end_error(target.0, target.1, target.2, &bounds)
                .map(|e| (e.to_bits(), prof.duration().to_bits()));
            let checked = check_segments((p, v, a), &segs, &bounds, target)
                .map(|(e, d)| (e.to_bits(), d.to_bits()));
            assert_eq!(built, checked, "case {k}: {segs:?} from {:?}", (p, v, a));
            compared += usize::from(built.is_some());
        }
        assert!(compared > 100, "only {compared} profiles inside the bounds");
    }
}
