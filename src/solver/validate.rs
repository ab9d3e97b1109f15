//! Input validation: the first stage of every calculation. What passes is finite, inside
//! the supported magnitudes, with positive maximum and negative minimum limits, and a target
//! that can be reached inside the limits.

use super::Input;
use super::R;
use super::math::abs;
use super::problem::{DofProblem, Limits};
use super::tolerance;
use crate::error::Error;
use crate::input::ControlInterface;

fn finite(dof: usize, field: &'static str, x: R) -> Result<R, Error> {
    if !x.is_finite() {
        return Err(Error::NonFinite { dof, field });
    }
    if abs(x) > tolerance::MAX_MAGNITUDE {
        return Err(Error::MagnitudeOutOfRange { dof, field });
    }
    Ok(x)
}

fn limit(dof: usize, field: &'static str, x: R, sign: R) -> Result<R, Error> {
    let x = finite(dof, field, x)?;
    if !(x * sign > 0.0) {
        return Err(if sign > 0.0 {
            Error::NonPositiveLimit { dof, field }
        } else {
            Error::NonNegativeMinLimit { dof, field }
        });
    }
    if abs(x) < tolerance::MIN_LIMIT {
        return Err(Error::MagnitudeOutOfRange { dof, field });
    }
    Ok(x)
}

/// The input's `minimum_duration` as a number of seconds (0 where absent); it must lie in
/// `[0, MAX_MAGNITUDE]`.
pub(crate) fn minimum_duration<const N: usize>(input: &Input<N>) -> Result<R, Error> {
    match input.minimum_duration {
        None => Ok(0.0),
        Some(t) if (0.0..=tolerance::MAX_MAGNITUDE).contains(&t) => Ok(t),
        Some(_) => Err(Error::InvalidMinimumDuration),
    }
}

/// [`crate::Input::validate`] in this precision.
pub(crate) fn validate<const N: usize>(input: &Input<N>) -> Result<(), Error> {
    minimum_duration(input)?;
    for i in 0..N {
        if input.enabled.get(i).copied().unwrap_or(true) {
            dof(input, i)?;
        } else {
            current_state(input, i)?;
        }
    }
    if super::limits::limited(input) {
        positions(input)?;
    }
    Ok(())
}

/// Braking velocity: the velocity at which the acceleration reaches zero when it is driven
/// there at full jerk `j`.
#[must_use]
pub(crate) fn braking_velocity(v: R, a: R, j: R) -> R {
    v + a * abs(a) / (2.0 * j)
}

/// Checks the current state of a disabled DOF (all that is used of it).
pub(crate) fn current_state<const N: usize>(
    input: &Input<N>,
    i: usize,
) -> Result<(R, R, R), Error> {
    let get = |a: &[R; N]| a.get(i).copied().unwrap_or(R::NAN);
    Ok((
        finite(i, "current_position", get(&input.current_position))?,
        finite(i, "current_velocity", get(&input.current_velocity))?,
        finite(i, "current_acceleration", get(&input.current_acceleration))?,
    ))
}

/// Checks one DOF and returns its problem (the current state not yet checked against the
/// limits: see [`state_inside`]).
pub(crate) fn dof<const N: usize>(input: &Input<N>, i: usize) -> Result<DofProblem, Error> {
    // Under velocity control, as Ruckig: the target position and the velocity limits are
    // neither used nor checked (the problem's velocity limits are infinite), the target
    // velocity may be anything finite, the target acceleration within its limits.
    let velocity = input.control_interface_of(i) == ControlInterface::Velocity;
    let get = |a: &[R; N]| a.get(i).copied().unwrap_or(R::NAN);
    let p0 = finite(i, "current_position", get(&input.current_position))?;
    let v0 = finite(i, "current_velocity", get(&input.current_velocity))?;
    let a0 = finite(i, "current_acceleration", get(&input.current_acceleration))?;
    let pf = if velocity {
        p0
    } else {
        finite(i, "target_position", get(&input.target_position))?
    };
    let vf = finite(i, "target_velocity", get(&input.target_velocity))?;
    let af = finite(i, "target_acceleration", get(&input.target_acceleration))?;
    let vmax = if velocity {
        R::INFINITY
    } else {
        limit(i, "max_velocity", get(&input.max_velocity), 1.0)?
    };
    // The lower orders: an infinite jerk limit (second order), and with it infinite
    // acceleration limits (first order), both sides together; met where a limit fails its
    // check (the ordinary path pays one match for them).
    let (amax, jmax, lower) = match (
        limit(i, "max_acceleration", get(&input.max_acceleration), 1.0),
        limit(i, "max_jerk", get(&input.max_jerk), 1.0),
    ) {
        (Ok(amax), Ok(jmax)) => (amax, jmax, None),
        (a, j) => {
            let (jmax, amax, amin) = lower_limits(input, i, a.and(j))?;
            (amax, jmax, Some(amin))
        }
    };
    let vmin = match &input.min_velocity {
        _ if velocity => R::NEG_INFINITY,
        Some(m) => limit(i, "min_velocity", get(m), -1.0)?,
        None => -vmax,
    };
    let amin = match (lower, &input.min_acceleration) {
        (Some(amin), _) => amin,
        (None, Some(m)) => limit(i, "min_acceleration", get(m), -1.0)?,
        (None, None) => -amax,
    };
    if vf > vmax || vf < vmin {
        return Err(Error::TargetBeyondLimits {
            dof: i,
            field: "target_velocity",
        });
    }
    if af > amax || af < amin {
        return Err(Error::TargetBeyondLimits {
            dof: i,
            field: "target_acceleration",
        });
    }
    // Arriving with acceleration af means coming from the velocity vf − af·|af|/(2J).
    let bf = vf - af * abs(af) / (2.0 * jmax);
    if bf > vmax || bf < vmin {
        return Err(Error::TargetUnreachable { dof: i });
    }
    Ok(DofProblem {
        p0,
        v0,
        a0,
        pf,
        vf,
        af,
        limits: Limits {
            vmax,
            vmin,
            amax,
            amin,
        },
        jmax,
    })
}

/// DOF `i`'s jerk and acceleration limits (jmax, amax, amin) where the ordinary check of
/// `max_acceleration` or `max_jerk` failed with `first` (its first error): `max_jerk` = +∞
/// is the second order, with `max_acceleration` = +∞ (and `min_acceleration` absent or
/// −∞) the first, the finite limits beside them checked as [`limit`] does; an infinite
/// `max_acceleration` beside a finite `max_jerk`, or an infinite `min_acceleration`
/// beside an infinite `max_jerk` and a finite `max_acceleration`, is
/// [`Error::InfiniteLimit`]; anything else is `first`, as without the lower orders.
#[cold]
#[inline(never)]
fn lower_limits<const N: usize>(
    input: &Input<N>,
    i: usize,
    first: Result<R, Error>,
) -> Result<(R, R, R), Error> {
    let get = |a: &[R; N]| a.get(i).copied().unwrap_or(R::NAN);
    let (j, a) = (get(&input.max_jerk), get(&input.max_acceleration));
    let m = input.min_acceleration.as_ref().map(get);
    let infinite = |field| Err(Error::InfiniteLimit { dof: i, field });
    #[allow(clippy::float_cmp)] // exact: the infinities themselves
    let (j_inf, a_inf) = (j == R::INFINITY, a == R::INFINITY);
    if !j_inf {
        // (`first` is an error: the one of a finite jerk limit, or of an infinite
        // acceleration limit beside a valid one.)
        return match first {
            Err(e) if !(a_inf && limit(i, "max_jerk", j, 1.0).is_ok()) => Err(e),
            _ => infinite("max_acceleration"),
        };
    }
    if !a_inf {
        let amax = limit(i, "max_acceleration", a, 1.0)?;
        let amin = match m {
            #[allow(clippy::float_cmp)] // exact: −∞
            Some(m) if m == R::NEG_INFINITY => return infinite("min_acceleration"),
            Some(m) => limit(i, "min_acceleration", m, -1.0)?,
            None => -amax,
        };
        return Ok((j, amax, amin));
    }
    #[allow(clippy::float_cmp)] // exact: −∞
    match m {
        None => Ok((j, a, -a)),
        Some(m) if m == R::NEG_INFINITY => Ok((j, a, m)),
        Some(_) => infinite("max_acceleration"),
    }
}

/// Checks the position limits of every enabled DOF, after every other field of every DOF
/// (a check apart, so that the inputs without position limits pay one test: inside
/// [`dof`] it cost 1-DOF calculations 1 %): see [`check_positions`].
#[inline(never)]
#[cold]
pub(crate) fn positions<const N: usize>(input: &Input<N>) -> Result<(), Error> {
    // A velocity-controlled DOF's target position is unused: its current one stands in.
    let targets: [R; N] = core::array::from_fn(|i| {
        let velocity = input.control_interface_of(i) == ControlInterface::Velocity;
        let at = |a: &[R; N]| a.get(i).copied().unwrap_or(R::NAN);
        at(if velocity {
            &input.current_position
        } else {
            &input.target_position
        })
    });
    positions_of(
        &input.enabled,
        &input.current_position,
        &targets,
        input.min_position.as_ref().map(|a| a.as_slice()),
        input.max_position.as_ref().map(|a| a.as_slice()),
    )
}

/// [`positions`] on slices: one copy in the flash whatever `N`, its loop not unrolled.
#[inline(never)]
fn positions_of(
    enabled: &[bool],
    p0: &[R],
    pf: &[R],
    lo: Option<&[R]>,
    hi: Option<&[R]>,
) -> Result<(), Error> {
    let at = |a: Option<&[R]>, i: usize, none: R| {
        a.map_or(none, |a| a.get(i).copied().unwrap_or(R::NAN))
    };
    for (i, ((&on, &p0), &pf)) in enabled.iter().zip(p0).zip(pf).enumerate() {
        if on {
            let limits = (at(lo, i, R::NEG_INFINITY), at(hi, i, R::INFINITY));
            check_positions(i, limits, p0, pf)?;
        }
    }
    Ok(())
}

/// Checks DOF `i`'s position limits (each finite within `MAX_MAGNITUDE`, or infinite on
/// its own side: −∞ for `min_position`, +∞ for `max_position`; min < max) and that the
/// current position `p0` and the target `pf` lie between them. (Not inlined: the loop
/// over the DOFs would copy it N times into the flash.)
#[inline(never)]
fn check_positions(i: usize, (lo, hi): (R, R), p0: R, pf: R) -> Result<(), Error> {
    let lo = if lo.is_infinite() && lo < 0.0 {
        lo
    } else {
        finite(i, "min_position", lo)?
    };
    let hi = if hi.is_infinite() && hi > 0.0 {
        hi
    } else {
        finite(i, "max_position", hi)?
    };
    if !(lo < hi) {
        return Err(Error::InvalidPositionLimits { dof: i });
    }
    if !(lo..=hi).contains(&p0) {
        return Err(Error::PositionOutsideLimits {
            dof: i,
            field: "current_position",
        });
    }
    if !(lo..=hi).contains(&pf) {
        return Err(Error::PositionOutsideLimits {
            dof: i,
            field: "target_position",
        });
    }
    Ok(())
}

/// Whether the current state is inside the limits (eqs. 10 and 11 of Kröger 2012): |v| and
/// |a| within their limits, and braking the acceleration to zero keeps v within its limit.
/// States within [`tolerance::STATE_ON_LIMIT`] of a limit count as inside.
#[must_use]
pub(crate) fn state_inside(pr: &DofProblem) -> bool {
    let b = &pr.limits;
    let vt = tolerance::STATE_ON_LIMIT * (b.vmax - b.vmin);
    let at = tolerance::STATE_ON_LIMIT * (b.amax - b.amin);
    let bv = braking_velocity(pr.v0, pr.a0, pr.jmax);
    pr.v0 <= b.vmax + vt
        && pr.v0 >= b.vmin - vt
        && pr.a0 <= b.amax + at
        && pr.a0 >= b.amin - at
        && bv <= b.vmax + vt
        && bv >= b.vmin - vt
}
