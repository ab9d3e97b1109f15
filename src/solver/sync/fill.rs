//! Every DOF's profile of the synchronization time, once a round has set it (phase
//! synchronization aside, `phase`): the limiting DOF's minimum first, then the DOFs step 1
//! has not solved by step 2's quick stages (where those find none, step 1 solves the DOF,
//! which may move the time), then the solved ones ([`Plan::profile_of`]); at the end every
//! moving DOF is made to end at the same instant.

use super::super::Profile;
use super::super::R;
use super::super::Trajectory;
use super::super::step2::Stages;
use super::plan::Plan;
use super::{Fail, Pass, Round, same};
use crate::error::Error;
use crate::float::sealed::Elementary as _;

/// Without synchronization: every DOF's minimum profile, and the longest as the
/// trajectory's duration. (Every DOF is solved then: none is left to step 2.)
pub(super) fn minimum_profiles<const N: usize>(
    plans: &[Option<Plan>; N],
    traj: &mut Trajectory<N>,
) -> Result<(), Fail> {
    for (prof, plan) in traj.profiles.iter_mut().zip(plans.iter()) {
        if let Some(plan) = plan {
            if !plan.min_profile(prof) {
                return Err(Fail::Unverified);
            }
            traj.duration = traj.duration.fmax(prof.duration());
        }
    }
    Ok(())
}

/// The limiting DOF at its own minimum takes its minimum profile, built first: the
/// synchronization time `t` is then its duration bit for bit (a minimum whose check was
/// deferred carries the sum of its segments, which the build's snapping of ramps onto
/// plateaus may move by rounding). Not in whole cycles, which set the time themselves.
/// Returns the synchronization time and the DOF so built, if any.
pub(super) fn limiting_first<const N: usize>(
    pass: &Pass,
    plans: &[Option<Plan>; N],
    profiles: &mut [Profile; N],
    limiting: Option<usize>,
    t: R,
) -> Result<(R, Option<usize>), Fail> {
    if let Some(k) = limiting
        && !pass.discrete
        && let (Some(Some(plan)), Some(prof)) = (plans.get(k), profiles.get_mut(k))
        && !plan.resting
        && same(t, plan.t_min)
    {
        if !plan.min_profile(prof) {
            return Err(Fail::Unverified);
        }
        return Ok((prof.duration(), Some(k)));
    }
    Ok((t, None))
}

/// Every enabled DOF's profile of duration `t` but DOF `built`'s: the unsolved DOFs first,
/// as one that moves the time leaves the rest of the round undone (`Round::Again`).
pub(super) fn fill_profiles<const N: usize>(
    pass: &Pass,
    plans: &mut [Option<Plan>; N],
    profiles: &mut [Profile; N],
    t: R,
    built: Option<usize>,
) -> Result<Round, Fail> {
    if let Round::Again = unsolved_profiles(pass, plans, profiles, t)? {
        return Ok(Round::Again);
    }
    for (i, (prof, slot)) in profiles.iter_mut().zip(plans.iter_mut()).enumerate() {
        // A DOF that dropped its brake takes an extremal profile (its minimum among them)
        // or what step 2's quick stages find (from a state beyond the limits, the rest of
        // step 2 is no cheaper than braking again); otherwise it is planned braked again.
        if let Some(p) = slot.as_ref()
            && p.horizon < R::INFINITY
            && built != Some(i)
        {
            if p.unbraked_profile(t, prof) {
                continue;
            }
            if let Round::Again = braked_again(pass, slot, i, t)? {
                return Ok(Round::Again);
            }
        }
        if let Some(plan) = slot
            && plan.solved
            && built != Some(i)
        {
            plan.profile_of(t, i, prof)?;
        }
    }
    Ok(Round::Done)
}

/// A DOF that dropped its brake (`Plan::solve_unbraked`) takes no duration from its
/// horizon on: where `t` lies there (or step 2's quick stages find no profile of it), DOF
/// `i` is planned again with the brake in `slot`, and where that minimum or an inoperative
/// interval moves the time, the round starts again.
#[cold]
#[inline(never)]
fn braked_again(pass: &Pass, slot: &mut Option<Plan>, i: usize, t: R) -> Result<Round, Fail> {
    let Some((pr, cycle)) = slot.as_ref().map(|p| (p.problem, p.cycle)) else {
        return Ok(Round::Done);
    };
    Plan::prepare(slot, &pr, cycle);
    let Some(plan) = slot.as_mut() else {
        return Ok(Round::Done);
    };
    if !plan.solve(pass.all, pass.verify, false) {
        return Err(Fail::Error(Error::NoProfile { dof: i }));
    }
    if (plan.t_min > t && !same(plan.t_min, t)) || plan.blocked_until(t).is_some() {
        return Ok(Round::Again);
    }
    Ok(Round::Done)
}

/// Step 2's quick profile of duration `t` for every DOF that step 1 has not solved, those
/// with a moving target first (only they have inoperative intervals). Step 2's quick
/// stages find almost every profile; where they find none, the time may lie in an
/// inoperative interval of the DOF or below its minimum, and only step 1 tells: it solves
/// the DOF, which then either takes its profile with the solved ones or moves the time
/// (`Round::Again`).
fn unsolved_profiles<const N: usize>(
    pass: &Pass,
    plans: &mut [Option<Plan>; N],
    profiles: &mut [Profile; N],
    t: R,
) -> Result<Round, Fail> {
    for moving in [true, false] {
        for (i, (plan, prof)) in plans.iter_mut().zip(profiles.iter_mut()).enumerate() {
            if let Some(plan) = plan
                && !plan.solved
                && plan.moving_target() == moving
                && !plan.fixed(t, Stages::Quick, prof)
            {
                plan.quick_missed = t;
                if !plan.solve(pass.all, pass.verify, !pass.verify) {
                    return Err(Fail::Error(Error::NoProfile { dof: i }));
                }
                if (plan.t_min > t && !same(plan.t_min, t)) || plan.blocked_until(t).is_some() {
                    return Ok(Round::Again);
                }
            }
        }
    }
    Ok(Round::Done)
}

/// Sets the trajectory's duration (the longest profile, at least `t`) and makes every
/// moving synchronized DOF end at the same instant, the end of the longest of them (their
/// segment sums may differ in the last ulps, or by up to `tolerance::near_below` where an
/// extremal profile stood in). In whole cycles (`discrete`) that end is `t` itself where
/// the longest lies within rounding of it, so that the last cycle (`n · cycle_time`, the
/// same product) lands on the target exactly: a brake's segments summed a few ulps past it.
///
/// With `apart` (see `Pass::apart`), a DOF on its own minimum (`Plan::own`,
/// `Plan::early`) keeps its own end; one not synchronized (`Plan::own`) whose minimum
/// outlasts the synchronized DOFs sets the duration, and is then the limiting DOF.
pub(super) fn end_together<const N: usize>(
    plans: &[Option<Plan>; N],
    traj: &mut Trajectory<N>,
    t: R,
    discrete: bool,
    apart: bool,
) {
    let own = |plan: &Option<Plan>| apart && plan.as_ref().is_some_and(|p| p.own);
    let mut end = traj
        .profiles
        .iter()
        .zip(plans.iter())
        .filter(|(_, plan)| !own(plan))
        .map(|(prof, _)| prof.duration())
        .fold(t, R::max);
    if discrete && same(end, t) {
        end = t;
    }
    traj.duration = end;
    if apart {
        for (i, (prof, plan)) in traj.profiles.iter().zip(plans.iter()).enumerate() {
            if own(plan) && prof.duration() > traj.duration {
                traj.duration = prof.duration();
                if !same(traj.duration, end) {
                    traj.limiting_dof = Some(i);
                }
            }
        }
    }
    for (prof, plan) in traj.profiles.iter_mut().zip(plans.iter()) {
        if let Some(plan) = plan
            && !plan.resting
            && !(apart && (plan.own || plan.early))
        {
            prof.end_at(end);
        }
    }
}
