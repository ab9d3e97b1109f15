//! The motion of one degree of freedom: a sequence of constant-jerk segments, with the
//! name of the profile family it belongs to.

use crate::problem::Limits;
use crate::tolerance;

/// Most segments a profile can hold: the seven of a basic profile, plus room for the
/// intermediate segments the X.001–X.009 tree may place before it (at most five), plus a
/// final rest on a target at rest (see [`crate::Trajectory`]).
pub const MAX_SEGMENTS: usize = 13;

/// Name of the acceleration profile that moves a DOF to its target, in the vocabulary of
/// Kröger's decision trees: the first acceleration lobe (`Pos`/`Neg`, a `Tri`angle or a
/// `Trap`ezoid that reaches the acceleration limit), an optional velocity plateau
/// (`Zero`: zero acceleration at the velocity limit), then the second lobe of the opposite
/// sign. A seven-segment profile with jerk (+J, 0, −J, 0, −J, 0, +J) is `PosTrapZeroNegTrap`
/// when all its zero-jerk segments have positive length.
///
/// Profiles of a prescribed duration (a DOF synchronized to a slower one) use the same
/// names, with two differences: their plateau (`Zero`) may lie at any velocity, and their
/// lobes may have the same sign (`PosTriZeroPosTri`: speed up, cruise, speed up again; a
/// `PosTriPosTri` without plateau dips between its two positive lobes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
#[allow(missing_docs)] // the names are the documentation; see the enum's description
pub enum ProfileKind {
    /// Already at the target: no motion.
    Idle,
    /// The safety layer's stop to rest, short of the target (see [`crate::Fallback`]).
    Stop,
    PosTriNegTri,
    PosTrapNegTri,
    PosTriNegTrap,
    PosTrapNegTrap,
    PosTriZeroNegTri,
    PosTrapZeroNegTri,
    PosTriZeroNegTrap,
    PosTrapZeroNegTrap,
    NegTriPosTri,
    NegTrapPosTri,
    NegTriPosTrap,
    NegTrapPosTrap,
    NegTriZeroPosTri,
    NegTrapZeroPosTri,
    NegTriZeroPosTrap,
    NegTrapZeroPosTrap,
    PosTriPosTri,
    PosTrapPosTri,
    PosTriPosTrap,
    PosTrapPosTrap,
    PosTriZeroPosTri,
    PosTrapZeroPosTri,
    PosTriZeroPosTrap,
    PosTrapZeroPosTrap,
    NegTriNegTri,
    NegTrapNegTri,
    NegTriNegTrap,
    NegTrapNegTrap,
    NegTriZeroNegTri,
    NegTrapZeroNegTri,
    NegTriZeroNegTrap,
    NegTrapZeroNegTrap,
}

impl ProfileKind {
    /// The kind of a profile with the given first-lobe sign (`up`: positive), and which of
    /// its plateaus (first acceleration limit, velocity limit, second acceleration limit)
    /// have positive length.
    #[must_use]
    pub(crate) const fn from_shape(up: bool, acc0: bool, vel: bool, acc1: bool) -> Self {
        use ProfileKind::*;
        match (up, acc0, vel, acc1) {
            (true, false, false, false) => PosTriNegTri,
            (true, true, false, false) => PosTrapNegTri,
            (true, false, false, true) => PosTriNegTrap,
            (true, true, false, true) => PosTrapNegTrap,
            (true, false, true, false) => PosTriZeroNegTri,
            (true, true, true, false) => PosTrapZeroNegTri,
            (true, false, true, true) => PosTriZeroNegTrap,
            (true, true, true, true) => PosTrapZeroNegTrap,
            (false, false, false, false) => NegTriPosTri,
            (false, true, false, false) => NegTrapPosTri,
            (false, false, false, true) => NegTriPosTrap,
            (false, true, false, true) => NegTrapPosTrap,
            (false, false, true, false) => NegTriZeroPosTri,
            (false, true, true, false) => NegTrapZeroPosTri,
            (false, false, true, true) => NegTriZeroPosTrap,
            (false, true, true, true) => NegTrapZeroPosTrap,
        }
    }

    /// The kind of a profile of prescribed duration (step 2 of synchronization), whose two
    /// lobes may have the same sign (`first_up`, `second_up`: positive lobes). Its plateau,
    /// if any, lies at zero acceleration but at whatever velocity the duration needs.
    #[must_use]
    pub(crate) const fn from_lobes(
        first_up: bool,
        second_up: bool,
        acc0: bool,
        vel: bool,
        acc1: bool,
    ) -> Self {
        use ProfileKind::*;
        if first_up != second_up {
            return Self::from_shape(first_up, acc0, vel, acc1);
        }
        match (first_up, acc0, vel, acc1) {
            (true, false, false, false) => PosTriPosTri,
            (true, true, false, false) => PosTrapPosTri,
            (true, false, false, true) => PosTriPosTrap,
            (true, true, false, true) => PosTrapPosTrap,
            (true, false, true, false) => PosTriZeroPosTri,
            (true, true, true, false) => PosTrapZeroPosTri,
            (true, false, true, true) => PosTriZeroPosTrap,
            (true, true, true, true) => PosTrapZeroPosTrap,
            (false, false, false, false) => NegTriNegTri,
            (false, true, false, false) => NegTrapNegTri,
            (false, false, false, true) => NegTriNegTrap,
            (false, true, false, true) => NegTrapNegTrap,
            (false, false, true, false) => NegTriZeroNegTri,
            (false, true, true, false) => NegTrapZeroNegTri,
            (false, false, true, true) => NegTriZeroNegTrap,
            (false, true, true, true) => NegTrapZeroNegTrap,
        }
    }

    /// The name, as printed by the CLI.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        use ProfileKind::*;
        match self {
            Idle => "Idle",
            Stop => "Stop",
            PosTriNegTri => "PosTriNegTri",
            PosTrapNegTri => "PosTrapNegTri",
            PosTriNegTrap => "PosTriNegTrap",
            PosTrapNegTrap => "PosTrapNegTrap",
            PosTriZeroNegTri => "PosTriZeroNegTri",
            PosTrapZeroNegTri => "PosTrapZeroNegTri",
            PosTriZeroNegTrap => "PosTriZeroNegTrap",
            PosTrapZeroNegTrap => "PosTrapZeroNegTrap",
            NegTriPosTri => "NegTriPosTri",
            NegTrapPosTri => "NegTrapPosTri",
            NegTriPosTrap => "NegTriPosTrap",
            NegTrapPosTrap => "NegTrapPosTrap",
            NegTriZeroPosTri => "NegTriZeroPosTri",
            NegTrapZeroPosTri => "NegTrapZeroPosTri",
            NegTriZeroPosTrap => "NegTriZeroPosTrap",
            NegTrapZeroPosTrap => "NegTrapZeroPosTrap",
            PosTriPosTri => "PosTriPosTri",
            PosTrapPosTri => "PosTrapPosTri",
            PosTriPosTrap => "PosTriPosTrap",
            PosTrapPosTrap => "PosTrapPosTrap",
            PosTriZeroPosTri => "PosTriZeroPosTri",
            PosTrapZeroPosTri => "PosTrapZeroPosTri",
            PosTriZeroPosTrap => "PosTriZeroPosTrap",
            PosTrapZeroPosTrap => "PosTrapZeroPosTrap",
            NegTriNegTri => "NegTriNegTri",
            NegTrapNegTri => "NegTrapNegTri",
            NegTriNegTrap => "NegTriNegTrap",
            NegTrapNegTrap => "NegTrapNegTrap",
            NegTriZeroNegTri => "NegTriZeroNegTri",
            NegTrapZeroNegTri => "NegTrapZeroNegTri",
            NegTriZeroNegTrap => "NegTriZeroNegTrap",
            NegTrapZeroNegTrap => "NegTrapZeroNegTrap",
        }
    }
}

impl core::fmt::Display for ProfileKind {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A piece of the intermediate motion that the upstream X.001–X.009 decision tree places
/// before the basic profile, to bring a state from beyond the limits (or from an inevitable
/// overshoot) back inside them. Named as in Kröger (2012), in the tree's sign-switched frame
/// (acceleration ≥ 0 when the piece starts): `Neg`/`Pos` a jerk ramp down or up at full
/// jerk (`Lin`: the acceleration changes linearly), `Hld` a hold at the acceleration limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Intermediate {
    /// One ramp at −J (X.002: acceleration down to its limit; X.003: down to zero).
    NegLin,
    /// One ramp at +J until the velocity is back inside its limit (X.006).
    PosLin,
    /// A ramp at +J and a ramp at −J: the velocity lands on its limit with zero
    /// acceleration (X.006).
    PosLinNegLin,
    /// A ramp at +J to the acceleration limit, then a hold there until the velocity is back
    /// inside (X.008).
    PosLinHld,
    /// Ramp up, hold, ramp down: the velocity lands on its limit with zero acceleration
    /// (X.008).
    PosLinHldNegLin,
}

impl Intermediate {
    /// The name, as printed by the CLI.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        match self {
            Intermediate::NegLin => "NegLin",
            Intermediate::PosLin => "PosLin",
            Intermediate::PosLinNegLin => "PosLinNegLin",
            Intermediate::PosLinHld => "PosLinHld",
            Intermediate::PosLinHldNegLin => "PosLinHldNegLin",
        }
    }
}

impl core::fmt::Display for Intermediate {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Most intermediate pieces: X.002, X.003 and one of X.006/X.008.
pub const MAX_INTERMEDIATE: usize = 3;

/// The state of one DOF at an instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct DofState {
    /// Position \[unit\].
    pub position: f64,
    /// Velocity \[unit/s\].
    pub velocity: f64,
    /// Acceleration \[unit/s²\].
    pub acceleration: f64,
    /// Jerk of the segment in force at that instant \[unit/s³\].
    pub jerk: f64,
}

/// One constant-jerk segment of a profile, with the state at its start.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Segment {
    /// Duration \[s\] (may be zero).
    pub duration: f64,
    /// Jerk \[unit/s³\].
    pub jerk: f64,
    /// Position at the start of the segment \[unit\].
    pub position: f64,
    /// Velocity at the start of the segment \[unit/s\].
    pub velocity: f64,
    /// Acceleration at the start of the segment \[unit/s²\].
    pub acceleration: f64,
}

impl Segment {
    /// An unused slot.
    const ZERO: Self = Self {
        duration: 0.0,
        jerk: 0.0,
        position: 0.0,
        velocity: 0.0,
        acceleration: 0.0,
    };
}

/// Advances the state (p, v, a) by `t` under constant jerk `j`.
#[inline]
#[must_use]
pub(crate) fn integrate(p: f64, v: f64, a: f64, j: f64, t: f64) -> (f64, f64, f64) {
    (
        p + t * (v + t * (0.5 * a + t * (j * (1.0 / 6.0)))),
        v + t * (a + t * (0.5 * j)),
        a + t * j,
    )
}

/// The trajectory of one DOF: up to [`MAX_SEGMENTS`] constant-jerk segments. After its end
/// the DOF keeps the end state's acceleration (zero jerk).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Profile {
    len: usize,
    segments: [Segment; MAX_SEGMENTS],
    end: DofState,
    duration: f64,
    kind: ProfileKind,
    intermediate: [Intermediate; MAX_INTERMEDIATE],
    n_intermediate: usize,
}

/// The integration of a profile under construction, segment by segment (shared by
/// [`Profile::from_segments`] and [`check_segments`], so that a candidate checked without
/// being stored is exactly the profile that would be built).
struct Walk {
    p: f64,
    v: f64,
    a: f64,
    total: f64,
    /// Rounding scale of the acceleration reached: the magnitudes that produced it, summed
    /// over every segment since the start (a bound on the rounding each one added).
    a_terms: f64,
}

impl Walk {
    #[inline(always)]
    fn new(p: f64, v: f64, a: f64) -> Self {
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
    fn step(&mut self, mut t: f64, j: f64, next_is_plateau: bool, bounds: &Limits) -> Segment {
        let mut a = self.a;
        if j != 0.0 && next_is_plateau {
            // A ramp into a plateau ends exactly on the plateau's level (zero or a limit)
            // when it ends within rounding of it: its duration is adjusted, so the
            // motion stays continuous and the plateau exact.
            // (Relative to every magnitude the acceleration carries the rounding of: a
            // tiny ramp after a large one ends within the large one's rounding of zero.)
            let a_end = a + j * t;
            let snap = tolerance::SNAP_ACCELERATION
                * (self.a_terms + crate::math::abs(a) + crate::math::abs(j * t));
            for level in [0.0, bounds.amax, bounds.amin] {
                if crate::math::abs(a_end - level) <= snap {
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
                if crate::math::abs(a - level) <= snap {
                    a = level;
                }
            }
        }
        // (A ramp of zero length rounds nothing; one that follows others adds its terms to
        // the rounding they left.)
        if t > 0.0 {
            self.a_terms += crate::math::abs(a) + crate::math::abs(j * t);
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
    (p, v, a): (f64, f64, f64),
    segments: impl IntoIterator<Item = (f64, f64)>,
    bounds: &Limits,
) -> (Walk, usize) {
    let mut walk = Walk::new(p, v, a);
    let mut list = segments.into_iter().peekable();
    let mut n = 0;
    for slot in slots {
        let Some((t, j)) = list.next() else {
            break;
        };
        let next_is_plateau = list.peek().is_some_and(|&(_, jn)| jn == 0.0);
        *slot = walk.step(t, j, next_is_plateau, bounds);
        n += 1;
    }
    (walk, n)
}

/// The end-state check of a profile, segment by segment (see [`Profile::end_error`]).
struct EndCheck {
    vscale: f64,
    ascale: f64,
    vtol: f64,
    atol: f64,
    /// Position scale: the distance the motion covers (a bound on the excursion of every
    /// segment, so a long hold that swings far and comes back counts), plus the rounding
    /// floor of the positions themselves (see `tolerance::POSITION_FLOOR`).
    travel: f64,
    pabs: f64,
    /// Drift: the velocity carried into a segment is exact only to an ulp of the largest
    /// velocity before it, and that error grows linearly over the segment.
    vpeak: f64,
    drift: f64,
}

impl EndCheck {
    /// A check against bounds `b` of a profile towards target velocity `vf`, whose
    /// positions are at least `pabs` in magnitude (their rounding).
    #[inline(always)]
    fn new(b: &Limits, vf: f64, pabs: f64) -> Self {
        let vscale = (b.vmax - b.vmin).max(crate::math::abs(vf));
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
        self.vpeak = self.vpeak.max(crate::math::abs(s.velocity));
        self.drift += t * self.vpeak;
        self.travel += t
            * (crate::math::abs(s.velocity)
                + t * (0.5 * crate::math::abs(s.acceleration)
                    + t * crate::math::abs(s.jerk) * (1.0 / 6.0)));
        self.pabs = self.pabs.max(crate::math::abs(s.position));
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
    fn finish(&self, b: &Limits, end: (f64, f64, f64), target: (f64, f64, f64)) -> Option<f64> {
        let (p, v, a) = end;
        let (pf, vf, af) = target;
        let pabs = self.pabs.max(crate::math::abs(p));
        // (The constant factors are folded at compile time: no division at run time.)
        const SHARE: f64 = tolerance::FLOOR_SHARE / tolerance::END_POSITION;
        const ULPS: f64 = tolerance::POSITION_ULPS * f64::EPSILON / tolerance::END_POSITION;
        const DRIFT: f64 = tolerance::DRIFT_ULPS * f64::EPSILON / tolerance::END_POSITION;
        // (The ulp of a subnormal position is the least subnormal, not eps·|p|.)
        const LEAST: f64 = f64::from_bits(1) / f64::EPSILON;
        let floor = (tolerance::POSITION_FLOOR * pabs)
            .min(SHARE * self.travel)
            .max(ULPS * pabs.max(LEAST))
            .max(DRIFT * self.drift);
        let pscale = self.travel + floor;
        if !(v <= b.vmax + self.vtol && v >= b.vmin - self.vtol) {
            return None;
        }
        let ep = crate::math::abs(p - pf) / (tolerance::END_POSITION * pscale);
        let ev = crate::math::abs(v - vf) / (tolerance::END_VELOCITY * self.vscale);
        let ea = crate::math::abs(a - af) / (tolerance::END_ACCELERATION * self.ascale);
        // NaN-safe: a NaN error compares false and yields None below.
        let err = ep.max(ev).max(ea);
        if err <= f64::MAX { Some(err) } else { None }
    }
}

/// The end-state error ([`Profile::end_error`]) and the duration of the profile that
/// [`Profile::from_segments`] would build from `start` through `segments`, computed
/// without storing it: the same integration, bit for bit, so the profile built later from
/// the same segments has exactly this error and duration. `None` if it leaves the bounds.
pub(crate) fn check_segments(
    start: (f64, f64, f64),
    segments: &[(f64, f64); 7],
    bounds: &Limits,
    target: (f64, f64, f64),
) -> Option<(f64, f64)> {
    let (p, v, a) = start;
    let mut walk = Walk::new(p, v, a);
    let mut check = EndCheck::new(bounds, target.1, crate::math::abs(target.0));
    for (k, &(t, j)) in segments.iter().enumerate() {
        let next_is_plateau = segments.get(k + 1).is_some_and(|&(_, jn)| jn == 0.0);
        let seg = walk.step(t, j, next_is_plateau, bounds);
        if !check.segment(bounds, &seg) {
            return None;
        }
    }
    let err = check.finish(bounds, (walk.p, walk.v, walk.a), target)?;
    Some((err, walk.total))
}

impl Profile {
    /// A profile that stays at `(p, v, a)`: no segments.
    #[must_use]
    pub(crate) const fn idle(p: f64, v: f64, a: f64) -> Self {
        Self {
            len: 0,
            segments: [Segment::ZERO; MAX_SEGMENTS],
            end: DofState {
                position: p,
                velocity: v,
                acceleration: a,
                jerk: 0.0,
            },
            duration: 0.0,
            kind: ProfileKind::Idle,
            intermediate: [Intermediate::NegLin; MAX_INTERMEDIATE],
            n_intermediate: 0,
        }
    }

    /// Builds a profile from the start state and (duration, jerk) pairs by integration.
    /// Durations must be non-negative; at most [`MAX_SEGMENTS`] are used.
    ///
    /// A jerk ramp that leads into a zero-jerk segment and ends within rounding of zero or
    /// of an acceleration limit is adjusted to end exactly there (see
    /// [`tolerance::SNAP_ACCELERATION`]): over a long plateau, a residual acceleration of
    /// 1e-19 would otherwise integrate into a visible position error.
    #[must_use]
    pub(crate) fn from_segments(
        p: f64,
        v: f64,
        a: f64,
        segments: impl IntoIterator<Item = (f64, f64)>,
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
        p: f64,
        v: f64,
        a: f64,
        segments: &[(f64, f64); 7],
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
            let next_is_plateau = segments.get(k + 1).is_some_and(|&(_, jn)| jn == 0.0);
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
        p: f64,
        v: f64,
        a: f64,
        segments: impl IntoIterator<Item = (f64, f64)>,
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
        (p, v, a): (f64, f64, f64),
        brake: &[(f64, f64)],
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
    pub(crate) fn end_error(&self, pf: f64, vf: f64, af: f64, b: &Limits) -> Option<f64> {
        let mut check = EndCheck::new(b, vf, crate::math::abs(pf));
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
    /// allowance for the displacement (and the rounding of the positions), nothing is done. Otherwise the end is integrated,
    /// and a drift beyond the end tolerances is closed ([`Profile::close_drift`]).
    #[inline(always)]
    #[must_use]
    pub(crate) fn land(&mut self, pf: f64, vf: f64, af: f64, b: &Limits, jmax: f64) -> bool {
        let Some(first) = self.segments().first() else {
            return true;
        };
        // The largest |v| of the profile: inside the limits, but for the brake of a state
        // beyond them, which runs from v0 at most to its braking velocity, within
        // a0²/(2J) of v0. (Compared without a division.)
        let (v0, a0) = (crate::math::abs(first.velocity), first.acceleration);
        let vm = if v0 > b.vmax { v0 } else { b.vmax };
        let vm = if vm > -b.vmin { vm } else { -b.vmin };
        let two_j = 2.0 * jmax;
        let p0 = first.position;
        let reach = crate::math::abs(pf - p0)
            + tolerance::POSITION_FLOOR * crate::math::abs(p0).max(crate::math::abs(pf));
        tolerance::DRIFT_ULPS * f64::EPSILON * self.duration * (two_j * vm + a0 * a0)
            <= tolerance::END_POSITION * two_j * reach
            || self.land_exactly(pf, vf, af, b)
    }

    /// The cold part of [`Profile::land`].
    #[cold]
    #[inline(never)]
    fn land_exactly(&mut self, pf: f64, vf: f64, af: f64, b: &Limits) -> bool {
        let error = self.landing_error(pf, vf, af, b);
        if error <= 1.0 {
            return true;
        }
        // (Closed as far as it goes; the end decides.)
        self.close_drift(pf);
        self.landing_error(pf, vf, af, b) <= tolerance::LANDING
    }

    /// The end error of the integrated segments against the target, as
    /// [`Profile::end_error`] measures it, but without the limits (which the brake of a
    /// state beyond them does not keep) and without the allowance for drift; infinite
    /// where it is not a number.
    fn landing_error(&self, pf: f64, vf: f64, af: f64, b: &Limits) -> f64 {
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
        let mut pabs = crate::math::abs(pf).max(crate::math::abs(p));
        for s in segments {
            let t = s.duration.max(0.0);
            travel += t
                * (crate::math::abs(s.velocity)
                    + t * (0.5 * crate::math::abs(s.acceleration)
                        + t * crate::math::abs(s.jerk) * (1.0 / 6.0)));
            pabs = pabs.max(crate::math::abs(s.position));
        }
        // (The ulp of a subnormal position is the least subnormal, not eps·|p|.)
        const LEAST: f64 = f64::from_bits(1) / f64::EPSILON;
        // (The floor of the rounding a state carries, not capped by the travel as the
        // candidates' is, which must not prefer a wrong candidate on it: the rest of a
        // motion replanned from its last ramp ends as far off as its state carries.)
        let floor = (tolerance::POSITION_FLOOR * pabs).max(
            tolerance::POSITION_ULPS * f64::EPSILON / tolerance::END_POSITION * pabs.max(LEAST),
        );
        let ep = crate::math::abs(p - pf) / (tolerance::END_POSITION * (travel + floor));
        let ev = crate::math::abs(v - vf)
            / (tolerance::END_VELOCITY * (b.vmax - b.vmin).max(crate::math::abs(vf)));
        let ea = crate::math::abs(a - af) / (tolerance::END_ACCELERATION * (b.amax - b.amin));
        let error = ep.max(ev).max(ea);
        if error <= f64::MAX {
            error
        } else {
            f64::INFINITY
        }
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
    fn close_drift(&mut self, pf: f64) {
        let Some(segments) = self.segments.get_mut(..self.len) else {
            return;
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
            return;
        };
        let Some((head, tail)) = segments.split_at_mut_checked(k) else {
            return;
        };
        let vpeak = head
            .iter()
            .fold(0.0, |m: f64, s| m.max(crate::math::abs(s.velocity)));
        let rest: f64 = tail.iter().map(|s| s.duration).sum();
        let bound = tolerance::DRIFT_ULPS * f64::EPSILON * vpeak;
        let mut moved = 0.0;
        for _ in 0..crate::bounds::DRIFT_CLOSURES {
            let Some(last) = tail.last() else {
                return;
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
            if !(crate::math::abs(moved) <= bound) || dv == 0.0 {
                return;
            }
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
    }

    /// Sets the end state to exactly `(pf, vf, af)`, once [`Profile::end_error`] has shown it
    /// is within rounding of it: a finished motion rests exactly on its target.
    pub(crate) fn snap_end(&mut self, pf: f64, vf: f64, af: f64) {
        self.end = DofState {
            position: pf,
            velocity: vf,
            acceleration: af,
            jerk: 0.0,
        };
    }

    /// Appends a rest of `t` \[s\] on the end state (a zero-jerk segment; for an end state
    /// at rest, it stays exactly there). No-op when the profile is full.
    pub(crate) fn append_rest(&mut self, t: f64) {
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
    pub(crate) fn end_at(&mut self, t: f64) {
        self.duration = t;
    }

    /// Duration of the profile \[s\].
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The profile family, by name.
    #[must_use]
    pub fn kind(&self) -> ProfileKind {
        self.kind
    }

    /// The intermediate pieces placed before the basic profile by the X.001–X.009 tree, in
    /// order (empty for a state inside the limits). Their segments come first in
    /// [`Profile::segments`].
    #[must_use]
    pub fn intermediate(&self) -> &[Intermediate] {
        self.intermediate.get(..self.n_intermediate).unwrap_or(&[])
    }

    /// The segments, in order (zero-length ones included: their positions in the sequence
    /// carry the family's structure).
    #[must_use]
    pub fn segments(&self) -> &[Segment] {
        self.segments.get(..self.len).unwrap_or(&[])
    }

    /// The state at the end of the profile (exactly the target).
    #[must_use]
    pub fn end_state(&self) -> DofState {
        self.end
    }

    /// The state at time `t` \[s\] after the start. Before 0 it is the start state; after the
    /// end, the end state advanced at constant acceleration.
    #[must_use]
    pub fn at_time(&self, t: f64) -> DofState {
        let mut start = 0.0;
        // From its duration on, the end state (the segments may sum a rounding past it).
        let segments = if t < self.duration {
            self.segments()
        } else {
            &[]
        };
        for s in segments {
            let end = start + s.duration;
            if t < end {
                let tau = (t - start).max(0.0);
                let (p, v, a) = integrate(s.position, s.velocity, s.acceleration, s.jerk, tau);
                return DofState {
                    position: p,
                    velocity: v,
                    acceleration: a,
                    jerk: s.jerk,
                };
            }
            start = end;
        }
        let tau = (t - self.duration).max(0.0);
        let e = &self.end;
        let (p, v, a) = integrate(e.position, e.velocity, e.acceleration, 0.0, tau);
        DofState {
            position: p,
            velocity: v,
            acceleration: a,
            jerk: 0.0,
        }
    }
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
        let mut next = crate::math::xorshift(0x1234_5678_9abc_def0);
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
