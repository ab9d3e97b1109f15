//! The generator: validation → per-DOF profiles → trajectory, and the cycle-by-cycle
//! `step` that caches the trajectory while the input stays consistent with it.

use crate::error::Error;
use crate::float::Float;
use crate::input::Input;
use crate::output::{Fallback, Output};
use crate::trajectory::Trajectory;

/// The cached trajectory and what it was calculated for. The trajectory's storage is kept
/// whether or not it holds a calculation, so that a new one is calculated into it in place
/// (a fresh `Trajectory` built for it was a 2.2 KB temporary in the frame of `step`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cache<const N: usize, F> {
    /// The input of the calculation, with `current_*` replaced each cycle by the state the
    /// generator last returned: the input a caller in closed loop sends next; `None` while
    /// the trajectory holds no calculation.
    pub(crate) expected: Option<Input<N, F>>,
    pub(crate) trajectory: Trajectory<N, F>,
    /// Cycles along the trajectory up to the last returned state, a whole number: its time
    /// is `cycles · cycle_time`, one rounding, so that it equals a duration of whole cycles
    /// (`n · cycle_time`) at its last cycle exactly (a time accumulated cycle by cycle fell
    /// short of it by rounding: the state one J·ε off the target, the status one cycle late).
    pub(crate) cycles: F,
    /// Whether `trajectory` is the safety layer's (then the next step calculates anew).
    pub(crate) fallback: Option<Fallback<N>>,
}

/// On-line trajectory generator for `N` degrees of freedom.
///
/// Call [`Otg::step`] once per control cycle. The call is memoryless in effect: it returns
/// the same as a fresh calculation from the given input would, and only skips the work when
/// the input is exactly the previous one with the current state replaced by the previous
/// output.
#[derive(Clone, Copy, Debug)]
pub struct Otg<const N: usize, F = f64> {
    pub(crate) cycle_time: F,
    pub(crate) cache: Cache<N, F>,
}

impl<const N: usize, F: Float> Otg<N, F> {
    /// A generator for the control cycle `cycle_time` \[s\], which must lie between
    /// [`MIN_CYCLE_TIME`](crate::MIN_CYCLE_TIME) and [`MAX_CYCLE_TIME`](crate::MAX_CYCLE_TIME) (1e-12 and 1e12 s, both included). A
    /// cycle time outside them (NaN included) is reported as [`Error::InvalidCycleTime`](crate::Error::InvalidCycleTime)
    /// by every call that uses it: every [`Otg::step`], and [`Otg::calculate`] /
    /// [`Otg::calculate_into`] of an input with [`DurationDiscretization::Discrete`](crate::DurationDiscretization::Discrete). A
    /// calculation with [`DurationDiscretization::Continuous`](crate::DurationDiscretization::Continuous) and [`Otg::min_durations`]
    /// do not use it, so a generator for offline calculations only may be given any.
    ///
    /// ```
    /// use otg::{DurationDiscretization, Error, Input, Otg};
    ///
    /// let mut otg = Otg::<1>::new(0.0);
    /// let mut input = Input::<1>::new([1.0], [2.0], [10.0]);
    /// input.target_position = [1.0];
    /// assert!(otg.calculate(&input).is_ok());
    /// assert_eq!(otg.step(&input), Err(Error::InvalidCycleTime));
    /// input.duration_discretization = DurationDiscretization::Discrete;
    /// assert_eq!(otg.calculate(&input).err(), Some(Error::InvalidCycleTime));
    /// ```
    #[must_use]
    pub const fn new(cycle_time: F) -> Self {
        Self {
            cycle_time,
            cache: Cache {
                expected: None,
                trajectory: Trajectory::idle(),
                cycles: F::ZERO,
                fallback: None,
            },
        }
    }

    /// The control cycle time \[s\].
    #[must_use]
    pub const fn cycle_time(&self) -> F {
        self.cycle_time
    }

    /// Forgets the cached trajectory: the next [`Otg::step`] calculates anew.
    pub fn reset(&mut self) {
        self.cache.expected = None;
        self.cache.fallback = None;
    }

    /// The cached trajectory, if any (after a step on the safety layer, its trajectory:
    /// see [`Fallback`]).
    #[must_use]
    pub fn trajectory(&self) -> Option<&Trajectory<N, F>> {
        self.cache.expected.as_ref().map(|_| &self.cache.trajectory)
    }

    /// Calculates the trajectory from `input`'s current state to its target (offline use;
    /// the generator is not changed).
    ///
    /// # Errors
    /// Any [`Error`] describing an invalid input: non-finite or out-of-range numbers,
    /// limits of the wrong sign, a target beyond the limits or unreachable. A current state
    /// beyond the limits is not an error: the X.001–X.009 tree brings it back inside.
    /// With [`DurationDiscretization::Discrete`](crate::DurationDiscretization::Discrete) (whatever the synchronization), a cycle
    /// time not between [`MIN_CYCLE_TIME`](crate::MIN_CYCLE_TIME) and [`MAX_CYCLE_TIME`](crate::MAX_CYCLE_TIME) is
    /// [`Error::InvalidCycleTime`], checked before the input; with
    /// [`DurationDiscretization::Continuous`](crate::DurationDiscretization::Continuous) the cycle time is not used.
    /// [`Error::NoProfile`] is a numerical failure of the solver.
    ///
    /// # Position limits
    /// With [`Input::min_position`] / [`Input::max_position`], the trajectory never leaves
    /// them on `[0, duration]` (to 1e-13 of the magnitudes: rounding): where the
    /// time-optimal one would, the calculation searches longer synchronization times (step
    /// 2's profiles of them, the extremal profiles and the ends of inoperative intervals
    /// included) and returns the shortest it finds inside, within 2^-40 of a 25 % growth
    /// step of it; else [`Error::PositionLimits`] (at once where even the hardest braking
    /// passes a limit: no motion stays inside). Step 2 gives one profile per duration, so a trajectory inside that it does
    /// not build (stop short of the limit, then creep back) is not found: the error can
    /// then come where such a trajectory exists. A current or target position outside the
    /// limits is [`Error::PositionOutsideLimits`]. Without position limits nothing of
    /// this runs.
    pub fn calculate(&self, input: &Input<N, F>) -> Result<Trajectory<N, F>, Error> {
        let mut traj = Trajectory::idle();
        self.calculate_into(input, &mut traj)?;
        Ok(traj)
    }

    /// [`Otg::calculate`] into storage the caller owns: no trajectory (some 600 bytes per
    /// DOF) is returned by value and copied, so a firmware that keeps its own trajectory
    /// (or a benchmark that times the calculation alone) calls this.
    ///
    /// # Errors
    /// As [`Otg::calculate`]. A rejected input leaves `out` unchanged; after a solver
    /// failure ([`Error::NoProfile`]) its contents are unspecified (partly written).
    ///
    /// ```
    /// use otg::{Input, Otg, Trajectory};
    ///
    /// let otg = Otg::<1>::new(0.001);
    /// let mut input = Input::<1>::new([1.0], [2.0], [10.0]);
    /// input.target_position = [1.0];
    /// let mut traj = Trajectory::idle();
    /// otg.calculate_into(&input, &mut traj)?;
    /// assert_eq!(traj.duration(), otg.calculate(&input)?.duration());
    /// # Ok::<(), otg::Error>(())
    /// ```
    pub fn calculate_into(
        &self,
        input: &Input<N, F>,
        out: &mut Trajectory<N, F>,
    ) -> Result<(), Error> {
        F::calculate_into(self, input, out)
    }

    /// Each enabled DOF's own minimum duration \[s\] from `input`'s current state to its
    /// target, unsynchronized (0 for a disabled DOF): what a trajectory reports only for
    /// the DOFs its calculation needed ([`Trajectory::min_durations`]). It costs a
    /// calculation of every DOF alone.
    ///
    /// # Errors
    /// As [`Otg::calculate`], but the cycle time is not used (so never
    /// [`Error::InvalidCycleTime`]).
    ///
    /// ```
    /// use otg::{Input, Otg};
    ///
    /// let otg = Otg::<2>::new(0.001);
    /// let mut input = Input::<2>::new([1.0, 1.0], [2.0, 2.0], [10.0, 10.0]);
    /// input.target_position = [1.0, 0.1];
    /// let t = otg.min_durations(&input)?;
    /// assert!(t[1] < t[0]);
    /// assert_eq!(otg.calculate(&input)?.duration(), t[0]);
    /// # Ok::<(), otg::Error>(())
    /// ```
    pub fn min_durations(&self, input: &Input<N, F>) -> Result<[F; N], Error> {
        F::min_durations(input)
    }

    /// Advances one control cycle: returns the state `cycle_time` after the input's current
    /// state on the time-optimal trajectory to the target.
    ///
    /// Where the synchronized calculation of a valid input fails (a numerical failure of
    /// the solver, which [`Otg::calculate`] reports as [`Error::NoProfile`]), the step does
    /// not fail: the safety layer gives a jerk-limited next state inside the limits, each
    /// DOF on its own minimum-time profile or stopping, and says so in
    /// [`Output::fallback`] (see [`Fallback`](crate::Fallback)). The step after it calculates anew.
    ///
    /// With position limits, where no trajectory inside them is found
    /// ([`Error::PositionLimits`] from [`Otg::calculate`]), the safety layer runs too, as
    /// what a firmware expects of a step: each DOF on its own minimum-time profile where
    /// those stay inside the limits, else every DOF stops (a jerk-limited stop to rest,
    /// after the brake where beyond the limits), reported in [`Output::fallback`] with
    /// that error. Where even the stop leaves the limits, the step returns
    /// [`Error::PositionLimits`] and holds no trajectory (the next step calculates anew).
    ///
    /// # Errors
    /// The rejected inputs of [`Otg::calculate`] (never [`Error::NoProfile`]), and
    /// [`Error::InvalidCycleTime`] for a cycle time not between [`MIN_CYCLE_TIME`](crate::MIN_CYCLE_TIME) and
    /// [`MAX_CYCLE_TIME`](crate::MAX_CYCLE_TIME) whatever the discretization (checked first: a step advances by
    /// the cycle time). A rejected input leaves the cached trajectory unchanged (not so
    /// [`Error::PositionLimits`], see above).
    pub fn step(&mut self, input: &Input<N, F>) -> Result<Output<N, F>, Error> {
        F::step(self, input, None)
    }

    /// Test hook, not part of the API: [`Otg::step`] with its synchronized calculation
    /// failing (where the step calculates), and the own minimum-time calculation of every
    /// DOF `i` with `stop[i]` failing too, so that the safety layer runs. Nothing else
    /// calls it, so [`Otg::step`] is what it always is.
    ///
    /// # Errors
    /// As [`Otg::step`].
    #[doc(hidden)]
    pub fn step_with_failure(
        &mut self,
        input: &Input<N, F>,
        stop: [bool; N],
    ) -> Result<Output<N, F>, Error> {
        F::step(self, input, Some(&stop))
    }
}
