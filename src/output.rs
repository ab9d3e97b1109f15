//! What [`crate::Otg::step`] returns each cycle.

/// Whether the motion is still under way.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Status {
    /// The trajectory has not ended at the new state.
    Working,
    /// The trajectory has ended at or before the new state: the new state is the target,
    /// carried on past the end at the target velocity and acceleration (exactly the target
    /// when those are zero).
    Finished,
}

/// The state for the next control cycle, and facts about the trajectory it lies on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Output<const N: usize> {
    /// Position one cycle later \[unit\].
    pub new_position: [f64; N],
    /// Velocity one cycle later \[unit/s\].
    pub new_velocity: [f64; N],
    /// Acceleration one cycle later \[unit/s²\].
    pub new_acceleration: [f64; N],
    /// Jerk in force at the new state \[unit/s³\].
    pub new_jerk: [f64; N],
    /// Whether the motion has ended.
    pub status: Status,
    /// Whether this call calculated a new trajectory (otherwise it advanced along the cached
    /// one).
    pub new_calculation: bool,
    /// Duration of the trajectory \[s\], from its start.
    pub duration: f64,
    /// Time since the trajectory started, at the new state \[s\].
    pub time: f64,
    /// The DOF that set the synchronization time (see [`crate::Trajectory::limiting_dof`]).
    pub limiting_dof: Option<usize>,
    /// Each DOF's own minimum duration \[s\] (0 for a disabled DOF), where the calculation
    /// computed it (see [`crate::Trajectory::min_durations`]).
    pub min_durations: [Option<f64>; N],
    /// Whether the motion is phase-synchronized (see
    /// [`crate::Trajectory::phase_synchronized`]).
    pub phase_synchronized: bool,
}
