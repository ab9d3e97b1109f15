//! What the caller gives each cycle: the current state, the target state and the limits.

use crate::error::Error;
use crate::float::Float;
use crate::output::Output;

/// How the degrees of freedom are coordinated in time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Synchronization {
    /// All enabled DOFs reach their targets at the same instant, the earliest one at which
    /// every DOF can (time synchronization). The DOF with the longest minimum time moves
    /// time-optimally; the others take profiles of that duration. A DOF with a moving
    /// target may be unable to take some durations longer than its minimum (an
    /// inoperative interval); the synchronization time then skips past them.
    #[default]
    Time,
    /// Time synchronization on a straight line: where the displacement, the current and the
    /// target velocity and acceleration of all enabled DOFs are collinear, every DOF's
    /// profile is a scaled copy of the limiting DOF's, so the motion follows the line
    /// between start and target. Where they are not collinear, or a scaled copy would
    /// exceed a DOF's limits, the trajectory falls back to [`Synchronization::Time`] and
    /// says so ([`crate::Output::phase_synchronized`] is `false`).
    Phase,
    /// Every DOF moves on its own minimum time; each reaches its target when its own
    /// profile ends.
    None,
    /// Time synchronization only where it is needed (Ruckig's `TimeIfNecessary`): the
    /// synchronization time is set as with [`Synchronization::Time`], from every DOF in
    /// this mode, but a DOF whose target is at rest (target velocity and acceleration
    /// exactly zero) moves on its own minimum-time profile and waits on its target; only
    /// the DOFs with a moving target take profiles of the synchronization time, so that
    /// they arrive together (and move on at their target velocities together).
    TimeIfNecessary,
}

/// What a DOF is driven to: its target position (with velocity and acceleration), or only
/// its target velocity and acceleration (Ruckig's `ControlInterface`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum ControlInterface {
    /// The DOF reaches its target position, velocity and acceleration.
    #[default]
    Position,
    /// The DOF reaches its target velocity and acceleration, its position free (jogging,
    /// teleoperation): jerk-limited and time-optimal within the acceleration limits. Its
    /// target position and velocity limits are unused and unchecked (as in Ruckig: the
    /// target velocity may lie anywhere); a current acceleration beyond its limit is first
    /// brought back to it at full jerk. Synchronized, it takes the common duration like a
    /// position DOF (with a target acceleration of the current one's sign, some durations
    /// are out of its reach and skipped); under [`Synchronization::Phase`] its boundary
    /// vector is (v0, a0, vf, af), its displacement taking no part.
    Velocity,
}

/// Whether the synchronization time may take any value or only whole control cycles.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum DurationDiscretization {
    /// The synchronization time is the earliest feasible one.
    #[default]
    Continuous,
    /// The synchronization time is rounded up to a whole number of control cycles (and on
    /// past any inoperative interval), so that the target is reached exactly at a cycle.
    /// Every synchronized DOF then takes a profile of that duration. Ignored with
    /// [`Synchronization::None`] and by the DOFs in it (`per_dof_synchronization`).
    Discrete,
}

/// Input of one calculation, for `N` degrees of freedom (DOFs). Plain data: the caller may
/// change any field, limits included, from one cycle to the next.
///
/// Units are the caller's: positions in \[unit\], velocities in \[unit/s\], accelerations in
/// \[unit/s²\], jerks in \[unit/s³\], times in \[s\].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "F: crate::Float"))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Input<const N: usize, F = f64> {
    /// Current position \[unit\].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub current_position: [F; N],
    /// Current velocity \[unit/s\].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub current_velocity: [F; N],
    /// Current acceleration \[unit/s²\].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub current_acceleration: [F; N],
    /// Target position \[unit\].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub target_position: [F; N],
    /// Target velocity \[unit/s\].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub target_velocity: [F; N],
    /// Target acceleration \[unit/s²\].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub target_acceleration: [F; N],
    /// Maximum velocity, positive \[unit/s\].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub max_velocity: [F; N],
    /// Maximum acceleration, positive \[unit/s²\].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub max_acceleration: [F; N],
    /// Maximum jerk, positive \[unit/s³\]; the jerk is limited to ±`max_jerk`.
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub max_jerk: [F; N],
    /// Minimum velocity, negative \[unit/s\]; `None` means `-max_velocity`.
    #[cfg_attr(feature = "serde", serde(with = "serde_option_arrays"))]
    pub min_velocity: Option<[F; N]>,
    /// Minimum acceleration, negative \[unit/s²\]; `None` means `-max_acceleration`.
    #[cfg_attr(feature = "serde", serde(with = "serde_option_arrays"))]
    pub min_acceleration: Option<[F; N]>,
    /// Lower position limit per DOF \[unit\]; `None`: none. See `max_position`.
    #[cfg_attr(feature = "serde", serde(with = "serde_option_arrays", default))]
    pub min_position: Option<[F; N]>,
    /// Upper position limit per DOF \[unit\]; `None`: none (use `F::INFINITY` entries
    /// for DOFs without one when the others have one). Where either is set, every enabled
    /// DOF's current and target positions must lie in `[min_position, max_position]`
    /// (min < max), and the returned trajectory never leaves it on `[0, duration]`, a DOF
    /// that ends early included (its target motion continued until the trajectory ends).
    /// After the trajectory's end a moving target carries the motion on, unbounded: the
    /// next input's concern. Where the time-optimal trajectory would leave the limits, the
    /// calculation returns the fastest one it finds that stays inside, of a longer
    /// duration, or [`crate::Error::PositionLimits`]: see [`crate::Otg::calculate`].
    #[cfg_attr(feature = "serde", serde(with = "serde_option_arrays", default))]
    pub max_position: Option<[F; N]>,
    /// How the DOFs are coordinated in time.
    pub synchronization: Synchronization,
    /// Each DOF's own synchronization mode, in place of `synchronization` for every DOF
    /// (`None`: `synchronization` for all; Ruckig's `per_dof_synchronization`). A DOF in
    /// [`Synchronization::None`] moves on its own minimum-time profile and takes no part in
    /// the synchronization time (nor in `minimum_duration` and whole cycles); the other
    /// DOFs are synchronized among themselves, each as its mode says: phase
    /// synchronization applies where every synchronized DOF is in
    /// [`Synchronization::Phase`] (else those DOFs are time-synchronized, as Ruckig ends
    /// up doing), and a DOF in [`Synchronization::TimeIfNecessary`] with a target at rest
    /// keeps its own minimum-time profile. The trajectory lasts the longest of all.
    #[cfg_attr(feature = "serde", serde(with = "serde_option_arrays"))]
    pub per_dof_synchronization: Option<[Synchronization; N]>,
    /// What every DOF is driven to (see [`ControlInterface`]).
    pub control_interface: ControlInterface,
    /// Each DOF's own control interface, in place of `control_interface` for every DOF
    /// (`None`: `control_interface` for all; Ruckig's `per_dof_control_interface`).
    #[cfg_attr(feature = "serde", serde(with = "serde_option_arrays"))]
    pub per_dof_control_interface: Option<[ControlInterface; N]>,
    /// Whether the synchronization time is rounded up to whole control cycles.
    pub duration_discretization: DurationDiscretization,
    /// A lower bound on the synchronization time \[s\] (ignored with
    /// [`Synchronization::None`] and by the DOFs in it): the synchronized DOFs take at
    /// least this long.
    pub minimum_duration: Option<F>,
    /// Which DOFs are controlled. A disabled DOF is left out of the synchronization and
    /// keeps its current motion: it continues at its current acceleration (zero jerk), its
    /// target and limits unused and unchecked.
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub enabled: [bool; N],
}

impl<const N: usize, F: Float> Input<N, F> {
    /// An input at rest at position zero with target zero and the given symmetric limits.
    #[must_use]
    pub const fn new(max_velocity: [F; N], max_acceleration: [F; N], max_jerk: [F; N]) -> Self {
        Self {
            current_position: [F::ZERO; N],
            current_velocity: [F::ZERO; N],
            current_acceleration: [F::ZERO; N],
            target_position: [F::ZERO; N],
            target_velocity: [F::ZERO; N],
            target_acceleration: [F::ZERO; N],
            max_velocity,
            max_acceleration,
            max_jerk,
            min_velocity: None,
            min_acceleration: None,
            min_position: None,
            max_position: None,
            synchronization: Synchronization::Time,
            per_dof_synchronization: None,
            control_interface: ControlInterface::Position,
            per_dof_control_interface: None,
            duration_discretization: DurationDiscretization::Continuous,
            minimum_duration: None,
            enabled: [true; N],
        }
    }

    /// The synchronization mode of DOF `i`: its entry of `per_dof_synchronization`, or
    /// `synchronization`.
    #[must_use]
    pub(crate) fn synchronization_of(&self, i: usize) -> Synchronization {
        self.per_dof_synchronization
            .as_ref()
            .and_then(|m| m.get(i).copied())
            .unwrap_or(self.synchronization)
    }

    /// The control interface of DOF `i`: its entry of `per_dof_control_interface`, or
    /// `control_interface`.
    #[must_use]
    pub(crate) fn control_interface_of(&self, i: usize) -> ControlInterface {
        self.per_dof_control_interface
            .as_ref()
            .and_then(|m| m.get(i).copied())
            .unwrap_or(self.control_interface)
    }

    /// Checks the input as [`Otg::calculate`](crate::Otg::calculate) does before it solves,
    /// without solving: the same error for the same input, in the same order (the
    /// minimum duration, then DOF by DOF, then the position limits DOF by DOF). A current state beyond the limits is valid (the
    /// X.001–X.009 tree brings it back). The cycle time, which the generator holds, is not
    /// part of the input: see [`Otg::new`](crate::Otg::new).
    ///
    /// # Errors
    /// The [`Error`] that `calculate` would report for an invalid input.
    ///
    /// ```
    /// use otg::{Error, Input};
    ///
    /// let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    /// assert_eq!(input.validate(), Ok(()));
    /// input.target_velocity = [2.0];
    /// assert!(matches!(input.validate(), Err(Error::TargetBeyondLimits { dof: 0, .. })));
    /// ```
    pub fn validate(&self) -> Result<(), Error> {
        F::validate(self)
    }

    /// Makes the output's new state (position, velocity, acceleration) the current state,
    /// as a closed loop feeds each cycle's output back (Ruckig's `pass_to_input`): the next
    /// [`Otg::step`](crate::Otg::step) on this input then continues the cached trajectory.
    ///
    /// ```
    /// use otg::{Input, Otg, Status};
    ///
    /// let mut otg = Otg::<1>::new(0.01);
    /// let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    /// input.target_position = [1.0];
    /// loop {
    ///     let out = otg.step(&input)?;
    ///     input.set_current_from(&out);
    ///     if out.status == Status::Finished {
    ///         break;
    ///     }
    /// }
    /// assert_eq!(input.current_position, [1.0]);
    /// # Ok::<(), otg::Error>(())
    /// ```
    pub fn set_current_from(&mut self, out: &Output<N, F>) {
        self.current_position = out.new_position;
        self.current_velocity = out.new_velocity;
        self.current_acceleration = out.new_acceleration;
    }
}

#[cfg(feature = "serde")]
pub(crate) mod serde_arrays {
    //! `[T; N]` as a sequence (serde derives arrays only up to 32 and not for a generic `N`).
    use serde::de::Error as _;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub(crate) fn serialize<S: Serializer, T: Serialize, const N: usize>(
        a: &[T; N],
        s: S,
    ) -> Result<S::Ok, S::Error> {
        a.as_slice().serialize(s)
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>, T: Deserialize<'de>, const N: usize>(
        d: D,
    ) -> Result<[T; N], D::Error> {
        let v: heapless::Vec<T, N> = heapless::Vec::deserialize(d)?;
        v.into_array()
            .map_err(|_| D::Error::custom("wrong array length"))
    }
}

#[cfg(feature = "serde")]
mod serde_option_arrays {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub(super) fn serialize<S: Serializer, T: Serialize, const N: usize>(
        a: &Option<[T; N]>,
        s: S,
    ) -> Result<S::Ok, S::Error> {
        a.as_ref().map(|x| x.as_slice()).serialize(s)
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>, T: Deserialize<'de>, const N: usize>(
        d: D,
    ) -> Result<Option<[T; N]>, D::Error> {
        let v: Option<heapless::Vec<T, N>> = Option::deserialize(d)?;
        match v {
            None => Ok(None),
            Some(v) => v
                .into_array()
                .map(Some)
                .map_err(|_| serde::de::Error::custom("wrong array length")),
        }
    }
}
