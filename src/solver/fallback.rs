//! The safety layer of [`crate::Otg::step`]: the trajectory it follows when the
//! synchronized calculation of a validated input fails.
//!
//! Each enabled DOF takes its own minimum-time profile to its target (unsynchronized, as
//! with [`crate::Synchronization::None`]: the minimum duration and whole cycles are not
//! kept), a calculation of that DOF alone with every candidate checked. Where even that fails, the DOF stops: a jerk-limited
//! motion to rest (zero velocity and acceleration) that keeps every limit, preceded by the
//! X.001–X.009 brake where its state lies beyond them. A disabled DOF continues at
//! constant acceleration as always.
//!
//! # The stop, from a state inside the limits
//! Let vb = v + a·|a|/(2J) be the braking velocity (inside the limits: eq. 11). Where
//! vb ≥ 0 the stop brings the acceleration down at −J to a trough `ap` ≤ 0, holds it if
//! it is the limit `amin`, and brings it back to zero at +J (vb < 0 is the same motion
//! mirrored). Its velocity change is (a² − 2ap²)/(2J) + ap·t_hold, so without a hold
//! ap = −√(a²/2 + J·v) (the root is real: a ≥ 0 gives J·v + a²/2 = J·vb ≥ 0, a < 0 gives
//! v ≥ a²/(2J)); where that trough lies below `amin`, the hold at `amin` lasts
//! t_hold = (v + (a² − 2amin²)/(2J))/(−amin) ≥ 0. The velocity stays inside: while the
//! acceleration is positive it rises to vb at most, then it falls monotonically to 0; the
//! acceleration stays between `amin` and the start's. The stop is the time-optimal
//! velocity control to rest, and it cannot fail: every quantity is finite for every
//! validated state.

use super::Input;
use super::Profile;
use super::R;
use super::Trajectory;
use super::brake;
use super::math::sqrt_pos;
use super::problem::{DofProblem, Limits};
use super::sync;
use super::validate;
use crate::float::sealed::Elementary as _;
use crate::output::Fallback;
use crate::profile::ProfileKind;

/// Writes the fallback trajectory of the validated `input` into `traj` (all of it: every
/// profile and every fact), after the synchronized calculation failed with `error`. The
/// DOFs marked in `stop` (the test hook, see [`crate::Otg::step_with_failure`]) stop
/// without trying their minimum. Returns what the step reports.
#[inline(never)]
#[cold]
pub(crate) fn trajectory<const N: usize>(
    input: &Input<N>,
    error: crate::error::Error,
    stop: &[bool; N],
    traj: &mut Trajectory<N>,
) -> Fallback<N> {
    let mut report = Fallback {
        error,
        stopped: [false; N],
    };
    traj.duration = 0.0;
    traj.limiting_dof = None;
    traj.phase_synchronized = false;
    let dofs = traj
        .profiles
        .iter_mut()
        .zip(traj.min_durations.iter_mut())
        .zip(report.stopped.iter_mut())
        .enumerate();
    for (i, ((prof, min), stopped)) in dofs {
        *min = None;
        if !input.enabled.get(i).copied().unwrap_or(true) {
            let (p, v, a) = validate::current_state(input, i).unwrap_or((0.0, 0.0, 0.0));
            *prof = Profile::idle(p, v, a);
            *min = Some(0.0);
            continue;
        }
        if !stop.get(i).copied().unwrap_or(false)
            && let Some(t) = own_minimum(input, i, prof)
        {
            *min = Some(t);
        } else {
            *stopped = true;
            stop_profile(input, i, prof);
        }
        traj.duration = traj.duration.fmax(prof.duration());
    }
    report
}

/// Writes DOF `i`'s own minimum-time profile to its target, calculated alone, to `out`,
/// and returns its duration; `None` where that fails.
fn own_minimum<const N: usize>(input: &Input<N>, i: usize, out: &mut Profile) -> Option<R> {
    let pr = validate::dof(input, i).ok()?;
    sync::own_minimum(&pr, out)
}

/// DOF `i`'s stop to rest (see the module documentation), after the brake where its state
/// lies beyond the limits.
fn stop_profile<const N: usize>(input: &Input<N>, i: usize, out: &mut Profile) {
    // (Validated before: the error is not reached; the DOF then holds its state.)
    let Ok(pr) = validate::dof(input, i) else {
        let (p, v, a) = validate::current_state(input, i).unwrap_or((0.0, 0.0, 0.0));
        *out = Profile::idle(p, v, a);
        return;
    };
    if pr.lower() {
        super::lower::stop(&pr, out);
        return;
    }
    if validate::state_inside(&pr) {
        *out = stop_from(pr.p0, pr.v0, pr.a0, &pr);
        return;
    }
    let br = brake::plan(pr.p0, pr.v0, pr.a0, &pr.limits, pr.jmax);
    *out = stop_from(br.p, br.v, br.a, &pr);
    out.prepend_brake((pr.p0, pr.v0, pr.a0), &br.segments, &br.pieces, &pr.limits);
}

/// The stop to rest from (p, v, a) inside the limits of `pr`: ending exactly at rest.
fn stop_from(p: R, v: R, a: R, pr: &DofProblem) -> Profile {
    let segments = stop_segments(v, a, &pr.limits, pr.jmax);
    let mut prof = Profile::from_segments(p, v, a, segments, ProfileKind::Stop, &pr.limits);
    let end = prof.end_state().position;
    prof.snap_end(end, 0.0, 0.0);
    prof
}

/// The stop's segments (duration, jerk) from (v, a) inside the limits `b` with jerk limit
/// `j`: ramp to the trough, hold, ramp back to zero acceleration.
fn stop_segments(v: R, a: R, b: &Limits, j: R) -> [(R, R); 3] {
    // In the frame in which the braking velocity is not negative (the motion slows down).
    let (s, v, a, floor) = if validate::braking_velocity(v, a, j) >= 0.0 {
        (1.0, v, a, b.amin)
    } else {
        (-1.0, -v, -a, -b.amax)
    };
    let free = -sqrt_pos(0.5 * a * a + j * v);
    let (trough, hold) = if free >= floor {
        (free, 0.0)
    } else {
        // (Below `floor` already, by the tolerance of a state on its limit: held there.)
        let l = floor.fmin(a);
        (l, ((v + (a * a - 2.0 * l * l) / (2.0 * j)) / -l).fmax(0.0))
    };
    [
        (((a - trough) / j).fmax(0.0), -s * j),
        (hold, 0.0),
        ((-trough / j).fmax(0.0), s * j),
    ]
}
