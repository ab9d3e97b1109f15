//! What [`crate::Otg::step`] returns each cycle.

use crate::error::Error;

/// Whether the motion is still under way.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Status {
    /// The trajectory has not ended at the new state.
    Working,
    /// The trajectory has ended at or before the new state: the new state is the target,
    /// carried on past the end at the target velocity and acceleration (exactly the target
    /// when those are zero).
    Finished,
}

/// What [`crate::Otg::step`] did when the synchronized calculation of a valid input failed
/// (a solver failure after validation, which [`crate::Otg::calculate`] reports as an
/// error): instead of the synchronized trajectory, each enabled DOF moves on its own
/// minimum-time profile to its target (unsynchronized; `minimum_duration` and whole
/// cycles not kept), and a DOF whose own calculation fails too stops: a jerk-limited
/// motion to rest (zero velocity and acceleration) inside its limits, after the
/// X.001–X.009 brake where its state lies beyond them ([`crate::ProfileKind::Stop`]).
/// The motion keeps every limit and the jerk bound.
///
/// The fallback trajectory is the cached one ([`crate::Otg::trajectory`]) for that cycle
/// only: every step after a fallback calculates anew (so `step` stays a function of its
/// input, and returns to the synchronized trajectory as soon as its calculation
/// succeeds). [`Status::Finished`] on a fallback means every DOF has reached its target or,
/// for a stopped DOF, rest.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Fallback<const N: usize> {
    /// The error of the synchronized calculation.
    pub error: Error,
    /// The DOFs that stop (their own minimum-time calculation failed too); the other
    /// enabled DOFs move on their own minimum-time profiles.
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub stopped: [bool; N],
}

/// The state for the next control cycle, and facts about the trajectory it lies on.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "F: crate::Float"))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Output<const N: usize, F = f64> {
    /// Position one cycle later \[unit\].
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub new_position: [F; N],
    /// Velocity one cycle later \[unit/s\].
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub new_velocity: [F; N],
    /// Acceleration one cycle later \[unit/s²\].
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub new_acceleration: [F; N],
    /// Jerk in force at the new state \[unit/s³\].
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub new_jerk: [F; N],
    /// Whether the motion has ended.
    pub status: Status,
    /// Whether this call calculated a new trajectory (otherwise it advanced along the cached
    /// one).
    pub new_calculation: bool,
    /// Duration of the trajectory \[s\], from its start.
    pub duration: F,
    /// Time since the trajectory started, at the new state \[s\].
    pub time: F,
    /// The DOF that set the synchronization time (see [`crate::Trajectory::limiting_dof`]).
    pub limiting_dof: Option<usize>,
    /// Each DOF's own minimum duration \[s\] (0 for a disabled DOF), where the calculation
    /// computed it (see [`crate::Trajectory::min_durations`]).
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub min_durations: [Option<F>; N],
    /// Whether the motion is phase-synchronized (see
    /// [`crate::Trajectory::phase_synchronized`]).
    pub phase_synchronized: bool,
    /// `Some` where the synchronized calculation failed and the safety layer gave the new
    /// state (see [`Fallback`]); log it, and please report the input.
    pub fallback: Option<Fallback<N>>,
}
