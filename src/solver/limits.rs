//! Position limits: a trajectory that never leaves `[min_position, max_position]`.
//!
//! The synchronized calculation (`sync`) knows nothing of them. Where they are set, its
//! time-optimal trajectory is checked on every enabled DOF with the exact position extrema
//! (`queries::extrema`) over `[0, duration]`: a DOF whose profile ends early continues at
//! its target velocity and acceleration until the trajectory's end, and is checked so.
//! Where a DOF leaves its limits, it is first refused at once if no motion at all can
//! stay inside: with a target velocity not away from the limit, the motion must come to
//! rest towards it, and the hardest braking (the jerk at its limit down to the
//! acceleration limit, held) bounds every motion's velocity from below, so its peak
//! (`least_peak`, closed form) bounds every motion's excursion. Otherwise no shorter
//! trajectory exists among those the solver builds; the longer ones are step 2's profiles of a longer synchronization time (the
//! extremal profiles where that time is one of their durations, and past every
//! inoperative interval: `sync` does that for any time it is given). The search gives the
//! calculation that time as its `minimum_duration` (so the synchronization runs again for
//! every DOF in time synchronization, whole cycles included), grows it by
//! `POSITION_GROWTH` up to `POSITION_GROWTHS` times until a trajectory stays inside (and
//! gives up after `POSITION_STALLS` growths in a row that bring the motion no nearer
//! inside: the excursion of a long step-2 profile settles as its duration grows), then
//! bisects `POSITION_BISECTIONS` times between the last duration outside and the first
//! inside, and returns the trajectory of the shortest duration found inside. A DOF that
//! keeps its own minimum (`Synchronization::None`, or `TimeIfNecessary` with a target at
//! rest) and leaves its limits is moved into time synchronization for the search (so the
//! minimum duration applies to it): with the others where they are synchronized, alone
//! where nothing else is.
//!
//! # How far from optimal
//! Inside the limits, the result is the time-optimal trajectory itself. Otherwise its
//! duration is within 2^-40 of a growth step of the shortest duration inside on the grid
//! `t0·1.25^k` (t0 the unconstrained optimum), where feasibility holds from that duration
//! up to the grid point; a window of feasible durations between two grid points, or a
//! trajectory the solver does not build (step 2 gives one profile per duration, e.g. not
//! "stop short, then creep"), is missed, so the result can be up to 25 % longer than the
//! shortest the solver reaches, or an error where only such a trajectory fits (or where
//! only a time past a stall of `POSITION_STALLS` growths would; on the property tests'
//! inputs the refusals hold on a fine grid of durations up to 5 times the optimum). A DOF moved
//! into time synchronization also takes the longer time of the DOFs it joins. Where even
//! the hardest stop passes a limit (a velocity towards it too high, or a brake from beyond
//! the limits that crosses it), no trajectory stays inside: [`Error::PositionLimits`].

use super::Input;
use super::Profile;
use super::R;
use super::Trajectory;
use super::math::{abs, sqrt_pos};
use super::problem::DofProblem;
use super::profile::integrate;
use super::queries::extrema;
use super::sync;
use super::tolerance;
use crate::bounds::{POSITION_BISECTIONS, POSITION_GROWTH, POSITION_GROWTHS, POSITION_STALLS};
use crate::error::Error;
use crate::float::sealed::Elementary as _;
use crate::input::Synchronization;
use crate::trajectory::Quantity;

/// Whether `input` has position limits at all.
#[inline]
pub(crate) fn limited<const N: usize>(input: &Input<N>) -> bool {
    input.min_position.is_some() || input.max_position.is_some()
}

/// [`sync::solve`], then, where `input` has position limits and its trajectory leaves
/// them, the search of the module documentation. On an error `traj` is unspecified.
#[inline]
pub(crate) fn solve<const N: usize>(
    input: &Input<N>,
    c: &sync::Checked<N>,
    cycle_time: R,
    traj: &mut Trajectory<N>,
) -> Result<(), Error> {
    sync::solve(input, c, cycle_time, traj)?;
    if limited(input) {
        fit(input, c, cycle_time, traj)
    } else {
        Ok(())
    }
}

/// DOF `i`'s position limits (lo, hi) from the optional arrays: ∓∞ where an array is
/// absent, NaN past its end (no DOF lies there: the arrays have N entries).
fn limit_pair(lo: Option<&[R]>, hi: Option<&[R]>, i: usize) -> (R, R) {
    let at = |a: Option<&[R]>, none: R| a.map_or(none, |a| a.get(i).copied().unwrap_or(R::NAN));
    (at(lo, R::NEG_INFINITY), at(hi, R::INFINITY))
}

/// The first enabled DOF of `traj` that leaves its position limits on `[0, duration]`
/// (to [`tolerance::POSITION_LIMIT`]).
pub(crate) fn outside<const N: usize>(input: &Input<N>, traj: &Trajectory<N>) -> Option<usize> {
    first_leaving(
        &input.enabled,
        &traj.profiles,
        &input.current_position,
        input.min_position.as_ref().map(|a| a.as_slice()),
        input.max_position.as_ref().map(|a| a.as_slice()),
        traj.duration,
    )
}

/// [`outside`] on slices: one copy in the flash whatever `N`, its loop not unrolled.
#[inline(never)]
fn first_leaving(
    enabled: &[bool],
    profiles: &[Profile],
    start: &[R],
    lo: Option<&[R]>,
    hi: Option<&[R]>,
    total: R,
) -> Option<usize> {
    let dofs = enabled.iter().zip(profiles).zip(start).enumerate();
    for (i, ((&on, prof), &p0)) in dofs {
        if on && leaves(prof, total, limit_pair(lo, hi, i), p0) {
            return Some(i);
        }
    }
    None
}

/// How far the enabled DOFs of `traj` pass their position limits at most, each relative to
/// its scale (the limit's magnitude, the start's and the span of its motion); 0 inside,
/// +∞ where the calculation failed (a trajectory not finite).
fn excess<const N: usize>(input: &Input<N>, traj: &Trajectory<N>) -> R {
    excess_of(
        &input.enabled,
        &traj.profiles,
        &input.current_position,
        input.min_position.as_ref().map(|a| a.as_slice()),
        input.max_position.as_ref().map(|a| a.as_slice()),
        traj.duration,
    )
}

/// [`excess`] on slices: one copy in the flash whatever `N`.
#[inline(never)]
fn excess_of(
    enabled: &[bool],
    profiles: &[Profile],
    start: &[R],
    lo: Option<&[R]>,
    hi: Option<&[R]>,
    total: R,
) -> R {
    let mut most: R = 0.0;
    let dofs = enabled.iter().zip(profiles).zip(start).enumerate();
    for (i, ((&on, prof), &p0)) in dofs {
        if !on {
            continue;
        }
        let (lo, hi) = limit_pair(lo, hi, i);
        let e = extrema(prof, total, Quantity::Position);
        let scale = |lim: R| abs(lim) + abs(p0) + (e.max - e.min);
        let below = if lo > R::NEG_INFINITY {
            (lo - e.min) / scale(lo)
        } else {
            0.0
        };
        let above = if hi < R::INFINITY {
            (e.max - hi) / scale(hi)
        } else {
            0.0
        };
        let worst = below.fmax(above);
        if worst.is_nan() {
            return R::INFINITY;
        }
        most = most.fmax(worst);
    }
    most
}

/// Whether the DOF with profile `prof`, starting at `start`, leaves `[lo, hi]` on
/// `[0, total]`. (Not inlined: the search over the DOFs would copy it N times.)
#[inline(never)]
fn leaves(prof: &Profile, total: R, (lo, hi): (R, R), start: R) -> bool {
    let e = extrema(prof, total, Quantity::Position);
    let slack = |lim: R| tolerance::POSITION_LIMIT * (abs(lim) + abs(start) + (e.max - e.min));
    !(e.min >= lo - slack(lo) && e.max <= hi + slack(hi))
}

/// The first DOF of `problems` (`None`: disabled) that no motion keeps inside its limits
/// ([`beyond_reach`]); on slices, one copy in the flash whatever `N`.
#[inline(never)]
fn first_beyond_reach(
    problems: &[Option<DofProblem>],
    lo: Option<&[R]>,
    hi: Option<&[R]>,
) -> Option<usize> {
    problems.iter().enumerate().position(|(i, pr)| {
        pr.as_ref()
            .is_some_and(|pr| beyond_reach(pr, limit_pair(lo, hi, i)))
    })
}

/// Whether every motion of the DOF `pr` to its target leaves its position limits
/// `(lo, hi)`: the bound of [`least_peak`] passes one by more than
/// [`tolerance::POSITION_BOUND`] of the excursion (rounding).
fn beyond_reach(pr: &DofProblem, (lo, hi): (R, R)) -> bool {
    let b = &pr.limits;
    let over = |peak: Option<R>, lim: R, p0: R| {
        peak.is_some_and(|x| {
            x - lim
                > tolerance::POSITION_BOUND * abs(x - p0)
                    + tolerance::POSITION_LIMIT * (abs(lim) + abs(p0))
        })
    };
    // Upwards: where the target velocity is not positive the motion must come to v <= 0
    // (downwards the same, mirrored).
    (pr.vf <= 0.0 && over(least_peak(pr.p0, pr.v0, pr.a0, pr.jmax, b.amin), hi, pr.p0))
        || (pr.vf >= 0.0
            && over(
                least_peak(-pr.p0, -pr.v0, -pr.a0, pr.jmax, -b.amax),
                -lo,
                -pr.p0,
            ))
}

/// A lower bound on the highest position that every motion from (p, v, a) with jerk at
/// least −j and acceleration at least `floor` (< 0) reaches before its velocity first
/// turns non-positive, where that motion must pass the velocity's last zero under the
/// hardest braking (the jerk −j down to `floor`, held there), which bounds every such
/// motion's velocity from below: v ≥ 0 or a ≤ 0 (else the velocity may be negative
/// first and the motion end there), and a ≥ `floor` (a state beyond the acceleration
/// limit brakes otherwise). `None` where the bound does not apply.
fn least_peak(p: R, v: R, a: R, j: R, floor: R) -> Option<R> {
    // A DOF of lower order (`lower/`): the acceleration jumps to `floor` at once (the
    // current one is replaced), and with an infinite `floor` the velocity too.
    if j == R::INFINITY {
        return Some(if v > 0.0 {
            p + v * v / (-2.0 * floor)
        } else {
            p
        });
    }
    if a < floor || (v < 0.0 && a > 0.0) {
        return None;
    }
    let d = a * a + 2.0 * j * v;
    if d < 0.0 {
        return Some(p);
    }
    // The later zero of v + a·t − j·t²/2, and the end of the ramp to `floor`.
    let tp = (a + sqrt_pos(d)) / j;
    let t1 = (a - floor) / j;
    if tp <= 0.0 {
        return Some(p);
    }
    if tp <= t1 {
        let (x, _, _) = integrate(p, v, a, -j, tp);
        return Some(x.fmax(p));
    }
    let (x1, v1, _) = integrate(p, v, a, -j, t1);
    Some((x1 + v1 * v1 / (-2.0 * floor)).fmax(p))
}

/// Whether DOF `i` keeps its own minimum whatever the synchronization time.
fn own<const N: usize>(input: &Input<N>, i: usize) -> bool {
    let at_rest = |a: &[R; N]| a.get(i).copied() == Some(0.0);
    match input.synchronization_of(i) {
        Synchronization::None => true,
        Synchronization::TimeIfNecessary => {
            at_rest(&input.target_velocity) && at_rest(&input.target_acceleration)
        }
        _ => false,
    }
}

/// Moves DOF `i` of `input` into time synchronization.
fn synchronize<const N: usize>(input: &mut Input<N>, i: usize) {
    let mut modes: [Synchronization; N] = core::array::from_fn(|j| input.synchronization_of(j));
    if let Some(m) = modes.get_mut(i) {
        *m = Synchronization::Time;
    }
    input.per_dof_synchronization = Some(modes);
}

/// The search of the module documentation, from the time-optimal `traj` of `input`.
#[inline(never)]
#[cold]
fn fit<const N: usize>(
    input: &Input<N>,
    c: &sync::Checked<N>,
    cycle_time: R,
    traj: &mut Trajectory<N>,
) -> Result<(), Error> {
    let Some(mut dof) = outside(input, traj) else {
        return Ok(());
    };
    // Refused at once where no motion at all stays inside.
    if let Some(i) = first_beyond_reach(
        c.problems(),
        input.min_position.as_ref().map(|a| a.as_slice()),
        input.max_position.as_ref().map(|a| a.as_slice()),
    ) {
        return Err(Error::PositionLimits { dof: i });
    }
    let mut trial = *input;
    let mut lo = traj.duration;
    let mut hi = None;
    let mut t = lo;
    // The least excess past the limits so far, and the growths since it last shrank.
    let (mut least, mut stalled) = (excess(input, traj), 0);
    for _ in 0..POSITION_GROWTHS {
        t *= POSITION_GROWTH as R;
        if attempt(input, c, &mut trial, cycle_time, traj, t, &mut dof) {
            hi = Some(t);
            break;
        }
        lo = t;
        // A longer time that brings the motion no nearer inside: the excursion has
        // settled (a long step-2 profile's shape no longer changes with its duration).
        let e = excess(input, traj);
        if e < least * (1.0 - tolerance::POSITION_PROGRESS) {
            (least, stalled) = (e, 0);
        } else {
            stalled += 1;
            if stalled >= POSITION_STALLS {
                break;
            }
        }
    }
    let Some(mut hi) = hi else {
        return Err(Error::PositionLimits { dof });
    };
    let mut last_inside = true;
    for _ in 0..POSITION_BISECTIONS {
        if hi - lo <= tolerance::SAME_DURATION * hi {
            break;
        }
        let mid = 0.5 * (lo + hi);
        last_inside = attempt(input, c, &mut trial, cycle_time, traj, mid, &mut dof);
        if last_inside {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    // The trajectory of `hi` again where the last attempt was another duration (the same
    // calculation: the same trajectory).
    if last_inside || attempt(input, c, &mut trial, cycle_time, traj, hi, &mut dof) {
        Ok(())
    } else {
        Err(Error::PositionLimits { dof })
    }
}

/// Calculates `trial` (of `input`, validated as `c`) with the synchronization time at
/// least `t` into `traj`, and tells whether it stays inside the position limits; a DOF on its own minimum
/// that leaves them is moved into time synchronization (for this and every later attempt)
/// and the calculation runs again. `dof` is set to the last DOF found outside.
fn attempt<const N: usize>(
    input: &Input<N>,
    c: &sync::Checked<N>,
    trial: &mut Input<N>,
    cycle_time: R,
    traj: &mut Trajectory<N>,
    t: R,
    dof: &mut usize,
) -> bool {
    if !(t <= tolerance::MAX_MAGNITUDE) {
        return false;
    }
    trial.minimum_duration = Some(t);
    // (Only the minimum duration and the modes differ from `input`: its checks hold.)
    let c = c.with_minimum_duration(t);
    // (Each round but the last moves one more DOF into synchronization.)
    for _ in 0..=N {
        if sync::solve(trial, &c, cycle_time, traj).is_err() {
            return false;
        }
        match outside(input, traj) {
            None => return true,
            Some(i) => {
                *dof = i;
                if !own(trial, i) {
                    return false;
                }
                synchronize(trial, i);
            }
        }
    }
    false
}
