//! The generator: validation → per-DOF profiles → trajectory, and the cycle-by-cycle
//! `step` that caches the trajectory while the input stays consistent with it.

use super::Input;
use super::Otg;
use super::Output;
use super::R;
use super::Trajectory;
use super::fallback;
use super::limits;
use super::sync;
use super::tolerance::{MAX_CYCLE_TIME, MIN_CYCLE_TIME};
use crate::error::Error;
use crate::input::DurationDiscretization;
use crate::output::Status;

/// Rejects a cycle time outside [`MIN_CYCLE_TIME`] to [`MAX_CYCLE_TIME`] (and NaN): the
/// range in which rounding a duration to whole cycles, the state past the end of a motion
/// and the time accumulated cycle by cycle stay finite.
fn check_cycle_time(cycle_time: R) -> Result<(), Error> {
    if (MIN_CYCLE_TIME..=MAX_CYCLE_TIME).contains(&cycle_time) {
        Ok(())
    } else {
        Err(Error::InvalidCycleTime)
    }
}

/// [`crate::Otg::calculate_into`] in this precision.
pub(crate) fn calculate_into<const N: usize>(
    otg: &Otg<N>,
    input: &Input<N>,
    out: &mut Trajectory<N>,
) -> Result<(), Error> {
    if input.duration_discretization == DurationDiscretization::Discrete {
        check_cycle_time(otg.cycle_time)?;
    }
    let checked = sync::check(input)?;
    limits::solve(input, &checked, otg.cycle_time, out)
}

/// [`crate::Otg::min_durations`] in this precision.
pub(crate) fn min_durations<const N: usize>(input: &Input<N>) -> Result<[R; N], Error> {
    let checked = sync::check(input)?;
    sync::min_durations(&checked)
}

/// [`crate::Otg::step`] in this precision; `forced` marks the DOFs the test hook fails
/// ([`crate::Otg::step_with_failure`]).
pub(crate) fn step<const N: usize>(
    otg: &mut Otg<N>,
    input: &Input<N>,
    forced: Option<&[bool; N]>,
) -> Result<Output<N>, Error> {
    check_cycle_time(otg.cycle_time)?;
    // The cached trajectory is advanced in place, and calculated in place (a trajectory
    // is some 600 bytes per DOF; neither a cycle on the cache nor a new calculation
    // copies it). An invalid input is rejected before anything is written, so the
    // cache survives it. A fallback trajectory serves one cycle only.
    let cache = &mut otg.cache;
    let new_calculation =
        cache.fallback.is_some() || !matches!(&cache.expected, Some(e) if e == input);
    if new_calculation {
        let checked = sync::check(input)?;
        cache.expected = None;
        cache.fallback = None;
        let solved = match forced {
            None => limits::solve(input, &checked, otg.cycle_time, &mut cache.trajectory),
            Some(_) => Err(Error::NoProfile { dof: 0 }),
        };
        if let Err(error) = solved {
            let stop = forced.copied().unwrap_or([false; N]);
            cache.fallback = Some(fallback::trajectory(
                input,
                error,
                &stop,
                &mut cache.trajectory,
            ));
            if limits::limited(input) && limits::outside(input, &cache.trajectory).is_some() {
                cache.fallback = Some(fallback::trajectory(
                    input,
                    error,
                    &[true; N],
                    &mut cache.trajectory,
                ));
                if let Some(dof) = limits::outside(input, &cache.trajectory) {
                    cache.fallback = None;
                    return Err(Error::PositionLimits { dof });
                }
            }
        }
        cache.cycles = 0.0;
    }
    cache.cycles += 1.0;
    let time = cache.cycles * otg.cycle_time;
    let trajectory = &cache.trajectory;
    let s = trajectory.at_time(time);
    // (The cached input equals `input` but for the current state: only that is
    // written on a cycle on the cache, not a copy of the whole input.)
    let expected = match &mut cache.expected {
        Some(e) if !new_calculation => e,
        slot => slot.insert(*input),
    };
    expected.current_position = s.position;
    expected.current_velocity = s.velocity;
    expected.current_acceleration = s.acceleration;
    let duration = trajectory.duration();
    Ok(Output {
        new_position: s.position,
        new_velocity: s.velocity,
        new_acceleration: s.acceleration,
        new_jerk: s.jerk,
        status: if time >= duration {
            Status::Finished
        } else {
            Status::Working
        },
        new_calculation,
        duration,
        time,
        limiting_dof: trajectory.limiting_dof(),
        min_durations: *trajectory.min_durations(),
        phase_synchronized: trajectory.phase_synchronized(),
        fallback: cache.fallback,
    })
}
