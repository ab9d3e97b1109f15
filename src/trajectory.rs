//! A calculated trajectory of all DOFs, and its evaluation at any time.

use crate::float::Float;
use crate::profile::{DofState, Profile};

/// The state of every DOF at an instant.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "F: crate::Float"))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct State<const N: usize, F = f64> {
    /// Position of each DOF \[unit\].
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub position: [F; N],
    /// Velocity of each DOF \[unit/s\].
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub velocity: [F; N],
    /// Acceleration of each DOF \[unit/s²\].
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub acceleration: [F; N],
    /// Jerk in force at that instant \[unit/s³\].
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub jerk: [F; N],
}

/// A trajectory for `N` DOFs: one [`Profile`] per DOF, all starting at time 0.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "F: crate::Float"))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Trajectory<const N: usize, F = f64> {
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub(crate) profiles: [Profile<F>; N],
    pub(crate) duration: F,
    #[cfg_attr(feature = "serde", serde(with = "crate::input::serde_arrays"))]
    pub(crate) min_durations: [Option<F>; N],
    pub(crate) limiting_dof: Option<usize>,
    pub(crate) phase_synchronized: bool,
}

impl<const N: usize, F: Float> Default for Trajectory<N, F> {
    fn default() -> Self {
        Self::idle()
    }
}

impl<const N: usize, F: Float> Trajectory<N, F> {
    /// Every DOF idle at the origin, for zero time: the storage that
    /// [`Otg::calculate_into`](crate::Otg::calculate_into) fills in place.
    #[must_use]
    pub const fn idle() -> Self {
        Self {
            profiles: [Profile::idle(F::ZERO, F::ZERO, F::ZERO); N],
            duration: F::ZERO,
            min_durations: [None; N],
            limiting_dof: None,
            phase_synchronized: false,
        }
    }

    /// Duration until every DOF has reached its target \[s\].
    #[must_use]
    pub fn duration(&self) -> F {
        self.duration
    }

    /// Each DOF's own minimum duration \[s\] (0 for a disabled DOF): what it would take
    /// unsynchronized, where the calculation computed it. That is every DOF without
    /// synchronization, and the DOFs that may set the synchronization time; a DOF that
    /// synchronization could show to reach the time without its own minimum (it found the
    /// DOF a profile of that duration, so the minimum is at most the duration) has `None`.
    /// [`Otg::min_durations`](crate::Otg::min_durations) computes them all.
    #[must_use]
    pub fn min_durations(&self) -> &[Option<F>; N] {
        &self.min_durations
    }

    /// The DOF that set the synchronization time: the one with the longest minimum
    /// duration, or the one whose inoperative interval the time had to skip (or a DOF left
    /// unsynchronized by `per_dof_synchronization` that outlasts the others). `None` when
    /// `minimum_duration` or the rounding to whole cycles set it, or nothing moves.
    #[must_use]
    pub fn limiting_dof(&self) -> Option<usize> {
        self.limiting_dof
    }

    /// Whether the DOFs move phase-synchronized (on a straight line); `false` when
    /// [`crate::Synchronization::Phase`] had to fall back to time synchronization.
    #[must_use]
    pub fn phase_synchronized(&self) -> bool {
        self.phase_synchronized
    }

    /// Duration of DOF `dof`'s own profile \[s\], `None` if `dof >= N`.
    #[must_use]
    pub fn dof_duration(&self, dof: usize) -> Option<F> {
        self.profiles.get(dof).map(Profile::duration)
    }

    /// The profile of every DOF.
    #[must_use]
    pub fn profiles(&self) -> &[Profile<F>; N] {
        &self.profiles
    }

    /// The smallest and largest position of DOF `dof` on `[0, duration()]`, with the first
    /// times at which they are reached; `None` if `dof >= N`. Exact from the segments (the
    /// brake's included), not sampled: a position extremum lies at a segment boundary or
    /// where the velocity crosses zero inside a segment. A DOF whose profile ends before
    /// the trajectory continues from its end state at constant acceleration, as
    /// [`Trajectory::at_time`] continues it, and that motion counts.
    ///
    /// ```
    /// use otg::{Input, Otg};
    ///
    /// let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    /// input.current_velocity = [0.8]; // towards +, then back to the target at 0
    /// let traj = Otg::<1>::new(0.001).calculate(&input)?;
    /// let ext = traj.position_extrema(0).unwrap();
    /// assert!(ext.max > 0.0 && ext.t_max > 0.0 && ext.t_max < traj.duration());
    /// assert!((traj.at_time(ext.t_max).position[0] - ext.max).abs() < 1e-12);
    /// # Ok::<(), otg::Error>(())
    /// ```
    #[must_use]
    pub fn position_extrema(&self, dof: usize) -> Option<Extrema<F>> {
        self.extrema(dof, Quantity::Position)
    }

    /// The smallest and largest velocity of DOF `dof` on `[0, duration()]` and their first
    /// times, as [`Trajectory::position_extrema`] (an extremum lies at a segment boundary
    /// or where the acceleration crosses zero inside a segment).
    #[must_use]
    pub fn velocity_extrema(&self, dof: usize) -> Option<Extrema<F>> {
        self.extrema(dof, Quantity::Velocity)
    }

    /// The smallest and largest acceleration of DOF `dof` on `[0, duration()]` and their
    /// first times, as [`Trajectory::position_extrema`] (the jerk is constant on each
    /// segment, so the extrema lie at segment boundaries).
    #[must_use]
    pub fn acceleration_extrema(&self, dof: usize) -> Option<Extrema<F>> {
        self.extrema(dof, Quantity::Acceleration)
    }

    fn extrema(&self, dof: usize, q: Quantity) -> Option<Extrema<F>> {
        let prof = self.profiles.get(dof)?;
        Some(F::extrema(prof, self.duration, q))
    }

    /// The first time in `[0, duration()]` at which DOF `dof` is at `position` \[s\], or
    /// `None` if it never is there (or `dof >= N`). Exact from the segments: the first
    /// root of each segment's cubic, in order, with the motion after the end of a DOF's
    /// own profile as in [`Trajectory::position_extrema`]. A position the DOF only touches
    /// (an extremum) counts, to within a few ulps of the rounding of the positions.
    ///
    /// ```
    /// use otg::{Input, Otg};
    ///
    /// let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    /// input.target_position = [2.0];
    /// let traj = Otg::<1>::new(0.001).calculate(&input)?;
    /// let t = traj.first_time_at_position(0, 1.0).unwrap();
    /// assert!((traj.at_time(t).position[0] - 1.0).abs() < 1e-12);
    /// assert_eq!(traj.first_time_at_position(0, 3.0), None);
    /// # Ok::<(), otg::Error>(())
    /// ```
    #[must_use]
    pub fn first_time_at_position(&self, dof: usize, position: F) -> Option<F> {
        let prof = self.profiles.get(dof)?;
        F::first_time_at(prof, self.duration, position)
    }

    /// The state of every DOF at time `t` \[s\] after the start (see [`Profile::at_time`]
    /// for times outside the profile).
    #[must_use]
    pub fn at_time(&self, t: F) -> State<N, F> {
        let mut s = State {
            position: [F::ZERO; N],
            velocity: [F::ZERO; N],
            acceleration: [F::ZERO; N],
            jerk: [F::ZERO; N],
        };
        for (i, prof) in self.profiles.iter().enumerate() {
            let DofState {
                position,
                velocity,
                acceleration,
                jerk,
            } = prof.at_time(t);
            if let Some(x) = s.position.get_mut(i) {
                *x = position;
            }
            if let Some(x) = s.velocity.get_mut(i) {
                *x = velocity;
            }
            if let Some(x) = s.acceleration.get_mut(i) {
                *x = acceleration;
            }
            if let Some(x) = s.jerk.get_mut(i) {
                *x = jerk;
            }
        }
        s
    }
}

/// The smallest and the largest value of a quantity (position, velocity or acceleration)
/// of one DOF over a trajectory, and the first times at which they are taken \[s\].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(bound = "F: crate::Float"))]
pub struct Extrema<F = f64> {
    /// The smallest value.
    pub min: F,
    /// The first time at which it is taken \[s\].
    pub t_min: F,
    /// The largest value.
    pub max: F,
    /// The first time at which it is taken \[s\].
    pub t_max: F,
}

impl<F: Float> Extrema<F> {
    /// The extrema of one value `x` taken at `t`.
    pub(crate) const fn at(x: F, t: F) -> Self {
        Self {
            min: x,
            t_min: t,
            max: x,
            t_max: t,
        }
    }

    /// Takes the value `x` at `t` into account (a later equal value keeps the first time).
    pub(crate) fn add(&mut self, x: F, t: F) {
        if x < self.min {
            self.min = x;
            self.t_min = t;
        }
        if x > self.max {
            self.max = x;
            self.t_max = t;
        }
    }
}

/// Which quantity an extrema query bounds (`pub` for the sealed `Solve`, unnameable outside).
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Position.
    Position,
    /// Velocity.
    Velocity,
    /// Acceleration.
    Acceleration,
}
