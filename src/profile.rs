//! The motion of one degree of freedom: a sequence of constant-jerk segments, with the
//! name of the profile family it belongs to.

use crate::float::Float;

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
#[cfg_attr(feature = "serde", serde(bound = "F: crate::Float"))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct DofState<F = f64> {
    /// Position \[unit\].
    pub position: F,
    /// Velocity \[unit/s\].
    pub velocity: F,
    /// Acceleration \[unit/s²\].
    pub acceleration: F,
    /// Jerk of the segment in force at that instant \[unit/s³\].
    pub jerk: F,
}

/// One constant-jerk segment of a profile, with the state at its start.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "F: crate::Float"))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Segment<F = f64> {
    /// Duration \[s\] (may be zero).
    pub duration: F,
    /// Jerk \[unit/s³\].
    pub jerk: F,
    /// Position at the start of the segment \[unit\].
    pub position: F,
    /// Velocity at the start of the segment \[unit/s\].
    pub velocity: F,
    /// Acceleration at the start of the segment \[unit/s²\].
    pub acceleration: F,
}

impl<F: Float> Segment<F> {
    /// An unused slot.
    pub(crate) const ZERO: Self = Self {
        duration: F::ZERO,
        jerk: F::ZERO,
        position: F::ZERO,
        velocity: F::ZERO,
        acceleration: F::ZERO,
    };
}

/// The trajectory of one DOF: up to [`MAX_SEGMENTS`] constant-jerk segments. After its end
/// the DOF keeps the end state's acceleration (zero jerk).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "F: crate::Float"))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Profile<F = f64> {
    pub(crate) len: usize,
    pub(crate) segments: [Segment<F>; MAX_SEGMENTS],
    pub(crate) end: DofState<F>,
    pub(crate) duration: F,
    pub(crate) kind: ProfileKind,
    pub(crate) intermediate: [Intermediate; MAX_INTERMEDIATE],
    pub(crate) n_intermediate: usize,
}

impl<F: Float> Profile<F> {
    /// A profile that stays at `(p, v, a)`: no segments.
    #[must_use]
    pub(crate) const fn idle(p: F, v: F, a: F) -> Self {
        Self {
            len: 0,
            segments: [Segment::ZERO; MAX_SEGMENTS],
            end: DofState {
                position: p,
                velocity: v,
                acceleration: a,
                jerk: F::ZERO,
            },
            duration: F::ZERO,
            kind: ProfileKind::Idle,
            intermediate: [Intermediate::NegLin; MAX_INTERMEDIATE],
            n_intermediate: 0,
        }
    }

    /// Duration of the profile \[s\].
    #[must_use]
    pub fn duration(&self) -> F {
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
    pub fn segments(&self) -> &[Segment<F>] {
        self.segments.get(..self.len).unwrap_or(&[])
    }

    /// The state at the end of the profile (exactly the target).
    #[must_use]
    pub fn end_state(&self) -> DofState<F> {
        self.end
    }

    /// The state at time `t` \[s\] after the start. Before 0 it is the start state; after the
    /// end, the end state advanced at constant acceleration. The second half of the motion
    /// is timed from its end (`duration − t`, the same instant for every DOF of a
    /// trajectory), and the second half of each segment is integrated back from its end
    /// (the next segment's start, or the target), so that a state late in the motion is
    /// consistent with the target to the rounding of the short rest (a replan from it
    /// finds that rest).
    #[must_use]
    pub fn at_time(&self, t: F) -> DofState<F> {
        F::at_time(self, t)
    }
}
