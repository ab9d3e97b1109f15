//! Synchronization of the DOFs: the common duration and one profile per DOF.
//!
//! # Time synchronization
//! Step 1 gives each enabled DOF its minimum duration and every other extremal profile
//! (`step1::min_time_all`): the durations at which its set of feasible durations begins or
//! ends. Sorted, t0 < t1 < … < tn−1, they bound the feasible set from the top: the last
//! interval [tn−1, ∞) is always feasible (wait long enough and any target is reachable),
//! the gap below it, (tn−2, tn−1), is inoperative, and so on downward; with a target at
//! rest n = 1 and every duration ≥ t0 is feasible. The synchronization time is the
//! smallest duration at least every DOF's minimum (and `minimum_duration`) that lies in no
//! DOF's inoperative interval: start from the largest minimum and move up to the end of
//! any interval it falls in, until none holds it. Step 2 (`step2`) then gives every other
//! DOF a profile of exactly that duration; a DOF whose own extremal profile has that
//! duration keeps it.
//!
//! # Which DOFs step 1 solves
//! Only those that may set the time. The time found from some of the DOFs alone (the
//! largest of their minima and `minimum_duration`, rounded to whole cycles if asked, moved
//! past their inoperative intervals) is at most the true one: every shorter duration lies
//! below one of those minima, inside one of those intervals or between whole cycles. So
//! where every other DOF reaches it, it is the synchronization time. Step 1 solves the
//! DOFs from the largest estimated minimum down (`step1::estimate`: the plateau or
//! crossing profile, two to four samples; a crossing profile is first bounded by the one
//! at the top of its range, two samples, and located, `step1::refine`, only where that
//! bound reaches the top of the ranking), until every DOF left is estimated below the
//! longest minimum so far by more than `tolerance::ESTIMATE_MARGIN`. The others get step
//! 2's profile of the time those set, from step 2's quick stages (`step2::Stages::Quick`;
//! the DOFs with a moving target first, as only they have inoperative intervals). Where
//! those find none, step 1 solves the DOF: if its minimum or an inoperative interval moves
//! the time, the round starts over (at most once per DOF); else it takes its profile as a
//! solved DOF does (from step 2's remaining stages). Every DOF's own minimum is then known
//! only where it was solved (`Trajectory::min_durations`; `Otg::min_durations` computes
//! them all).
//!
//! # Phase synchronization
//! When the displacement, current velocity and acceleration, and target velocity and
//! acceleration of every enabled DOF are the limiting DOF's scaled by one factor λᵢ per
//! DOF, the limiting DOF's profile scaled by λᵢ moves DOF i on the straight line; it is
//! used where it respects DOF i's limits (jerk, acceleration, velocity).
//!
//! # Guarantee
//! The synchronization time is the one solving every DOF would give: one solved DOF's
//! minimum, the minimum duration or the end of an inoperative interval, and every DOF
//! left unsolved reached it by a checked step-2 profile. Every enabled DOF's profile lasts
//! exactly that time (`Profile::end_at`) and ends exactly on its target; a disabled DOF
//! has an empty profile that continues its current state at constant acceleration; a DOF
//! at rest on a target at rest stays idle.
//!
//! # Where
//! [`solve_with`] runs the rounds; `plan` holds one DOF's problem, brake and step-1
//! results and gives its profile of a duration; `time` sets a round's synchronization
//! time (the interval loop); `fill` gives every DOF its profile of that time; `phase`
//! scales the leading DOF's profile onto the others.

mod fill;
mod phase;
mod plan;
mod time;

use super::Input;
use super::Profile;
use super::R;
use super::Trajectory;
use super::math::abs;
use super::problem::DofProblem;
use super::step1;
use super::tolerance;
use super::validate;
use crate::error::Error;
use crate::float::sealed::Elementary as _;
use crate::input::{DurationDiscretization, Synchronization};
use plan::Plan;

/// A validated input: the problem of every enabled DOF, the held state of every disabled
/// one, and the minimum duration.
pub(crate) struct Checked<const N: usize> {
    problems: [Option<DofProblem>; N],
    held: [(R, R, R); N],
    min_duration: R,
}

impl<const N: usize> Checked<N> {
    /// The validated problem of every DOF (`None`: disabled).
    pub(crate) fn problems(&self) -> &[Option<DofProblem>; N] {
        &self.problems
    }

    /// The same input with the minimum duration `t` (validated: finite, not negative).
    pub(crate) fn with_minimum_duration(&self, t: R) -> Self {
        Self {
            problems: self.problems,
            held: self.held,
            min_duration: t,
        }
    }
}

/// Validates every DOF of the input (so that an error never depends on the solver).
pub(crate) fn check<const N: usize>(input: &Input<N>) -> Result<Checked<N>, Error> {
    let min_duration = validate::minimum_duration(input)?;
    let mut c = Checked {
        problems: [None; N],
        held: [(0.0, 0.0, 0.0); N],
        min_duration,
    };
    for (i, (slot, held)) in c.problems.iter_mut().zip(c.held.iter_mut()).enumerate() {
        if input.enabled.get(i).copied().unwrap_or(true) {
            *slot = Some(validate::dof(input, i)?);
        } else {
            *held = validate::current_state(input, i)?;
        }
    }
    if super::limits::limited(input) {
        validate::positions(input)?;
    }
    Ok(c)
}

/// Calculates the trajectory of the validated input `c` (of `input`) into `traj`, in place
/// (a trajectory is some 600 bytes per DOF). On an error `traj` is unspecified.
/// (Inlined, as it was into its callers before the position-limit search called it too.)
#[inline(always)]
pub(crate) fn solve<const N: usize>(
    input: &Input<N>,
    c: &Checked<N>,
    cycle_time: R,
    traj: &mut Trajectory<N>,
) -> Result<(), Error> {
    // Step 1 defers the check of the candidates valid by construction to the profiles
    // that are built. Where anything fails in that pass, the whole calculation runs again
    // with every candidate checked: a deferred candidate that would fail its check, a
    // guard against rounding in extreme cases, can also have misled the synchronization
    // into a duration no DOF reaches.
    match solve_with(input, c, cycle_time, traj, false) {
        Ok(()) => {}
        Err(_) => match solve_with(input, c, cycle_time, traj, true) {
            Ok(()) => {}
            Err(Fail::Error(e)) => return Err(e),
            // (Not reached: with every candidate checked, no minimum is left to verify.)
            Err(Fail::Unverified) => return Err(Error::NoProfile { dof: 0 }),
        },
    }
    lands(c, traj)
}

/// The promise of [`tolerance::LANDING`]: every DOF's last segment ends on its target
/// (a long creep's drift closed where needed: [`Profile::land`]), or the motion
/// is beyond what `R` resolves ([`Error::BeyondPrecision`]). A DOF on its own
/// minimum-time profile has nothing to check: every segment of it runs at a limit, so its
/// duration times its largest velocity is of the order of the distance it covers, and the
/// end check's allowance for drift is a share of the travel's.
fn lands<const N: usize>(c: &Checked<N>, traj: &mut Trajectory<N>) -> Result<(), Error> {
    let owns = traj.min_durations;
    for (dof, ((pr, prof), own)) in c
        .problems
        .iter()
        .zip(&mut traj.profiles)
        .zip(owns)
        .enumerate()
    {
        if let Some(pr) = pr {
            let minimal =
                own.is_some_and(|t| prof.duration() <= t * (1.0 + tolerance::SAME_DURATION));
            // (A DOF under velocity control has no position to land on; one of a lower
            // order was checked onto it by its closed form, `lower`.)
            if !minimal
                && !pr.velocity()
                && !pr.lower()
                && !prof.land(pr.pf, pr.vf, pr.af, &pr.limits, pr.jmax)
            {
                return Err(Error::BeyondPrecision { dof });
            }
            // (A DOF under velocity control has no target position to anchor to. Only a
            // stretched profile creeps.)
            if !pr.velocity() {
                prof.anchor_tail(&pr.limits, !minimal && !pr.lower());
            }
        }
    }
    Ok(())
}

/// Each enabled DOF's own minimum duration for the validated input `c` (0 for a disabled
/// DOF).
pub(crate) fn min_durations<const N: usize>(c: &Checked<N>) -> Result<[R; N], Error> {
    let mut out = [0.0; N];
    for (i, (t, pr)) in out.iter_mut().zip(&c.problems).enumerate() {
        let mut slot = None;
        if let Some(pr) = pr {
            Plan::prepare(&mut slot, pr, 0.0);
            let Some(plan) = slot.as_mut() else {
                return Err(Error::NoProfile { dof: i });
            };
            if !plan.solved && !plan.solve(false, true, true) {
                return Err(Error::NoProfile { dof: i });
            }
            *t = plan.t_min;
        }
    }
    Ok(out)
}

/// The own minimum-time profile of DOF problem `pr` alone, written to `out` (the safety
/// layer's, `fallback.rs`), and its duration; `None` where step 1 finds none.
#[inline(never)]
#[cold]
pub(crate) fn own_minimum(pr: &DofProblem, out: &mut Profile) -> Option<R> {
    let mut slot = None;
    Plan::prepare(&mut slot, pr, 0.0);
    let plan = slot.as_mut()?;
    ((plan.solved || plan.solve(false, true, true)) && plan.min_profile(out)).then_some(plan.t_min)
}

/// Why [`solve_with`] gave up: an error to report, or a profile whose deferred check
/// failed (then every candidate is checked, see [`solve`]).
#[derive(Clone, Copy, Debug)]
enum Fail {
    Error(Error),
    Unverified,
}

/// What every round of one pass of [`solve_with`] shares: the input's modes, and how step 1
/// runs.
struct Pass {
    /// The mode of the synchronized DOFs: `Time` (also for `TimeIfNecessary`), `Phase`,
    /// or `None` where no DOF is synchronized.
    sync: Synchronization,
    /// Some DOF may keep its own minimum while others are synchronized (per-DOF modes, or
    /// `TimeIfNecessary`): see `Plan::own` and `Plan::early`.
    apart: bool,
    /// Whole cycles of `cycle_time`.
    discrete: bool,
    cycle_time: R,
    min_duration: R,
    /// Step 1 lists every extremal profile (`step1::min_time_all`), not only the minimum.
    all: bool,
    /// Step 1 checks every candidate (no check deferred to the build).
    verify: bool,
    /// Step 1 solves first only the DOFs that may set the time (see [`solve_leading`]).
    speculate: bool,
}

impl Pass {
    fn new<const N: usize>(input: &Input<N>, c: &Checked<N>, cycle_time: R, verify: bool) -> Self {
        // The mode of the synchronized DOFs (those not in `None`): phase where all of them
        // are in `Phase`, time otherwise; `None` where no DOF is synchronized.
        let n_enabled = c.problems.iter().filter(|p| p.is_some()).count();
        let (sync, n_sync) = match &input.per_dof_synchronization {
            None => match input.synchronization {
                Synchronization::None => (Synchronization::None, 0),
                Synchronization::Phase => (Synchronization::Phase, n_enabled),
                _ => (Synchronization::Time, n_enabled),
            },
            Some(modes) => {
                let (mut n_sync, mut all_phase) = (0, true);
                for (m, _) in modes.iter().zip(&c.problems).filter(|(_, p)| p.is_some()) {
                    if *m != Synchronization::None {
                        n_sync += 1;
                        all_phase &= *m == Synchronization::Phase;
                    }
                }
                let sync = match (n_sync, all_phase) {
                    (0, _) => Synchronization::None,
                    (_, true) => Synchronization::Phase,
                    _ => Synchronization::Time,
                };
                (sync, n_sync)
            }
        };
        // Whether some DOF may keep its own minimum while others are synchronized.
        let apart = sync != Synchronization::None
            && (input.per_dof_synchronization.is_some()
                || input.synchronization == Synchronization::TimeIfNecessary);
        let discrete = input.duration_discretization == DurationDiscretization::Discrete;
        // The extremal profiles matter only where a DOF may have to take a duration other
        // than its minimum: several synchronized DOFs, a minimum duration, or whole cycles.
        let all = sync != Synchronization::None
            && (n_sync > 1 || input.minimum_duration.is_some() || discrete);
        Self {
            sync,
            apart,
            discrete,
            cycle_time,
            min_duration: c.min_duration,
            all,
            verify,
            speculate: all && n_sync > 1 && !verify,
        }
    }
}

/// [`solve`], with every candidate of step 1 checked where `verify`.
///
/// Without `verify`, step 1 runs first only for the DOFs that may set the synchronization
/// time ([`solve_leading`]). The others are only given a profile of the synchronization
/// time those DOFs set, by step 2; that time is then the one solving every DOF gives (see
/// the module documentation). Where step 2 finds no profile for such a DOF, step 1 solves
/// it too, and where its minimum or an inoperative interval moves the time,
/// synchronization starts over, at most once per DOF.
fn solve_with<const N: usize>(
    input: &Input<N>,
    c: &Checked<N>,
    cycle_time: R,
    traj: &mut Trajectory<N>,
    verify: bool,
) -> Result<(), Fail> {
    let pass = Pass::new(input, c, cycle_time, verify);
    for ((prof, pr), &(p, v, a)) in traj.profiles.iter_mut().zip(&c.problems).zip(&c.held) {
        if pr.is_none() {
            *prof = Profile::idle(p, v, a);
        }
    }
    let mut plans: [Option<Plan>; N] = core::array::from_fn(|_| None);
    for (slot, pr) in plans.iter_mut().zip(&c.problems) {
        if let Some(pr) = pr {
            Plan::prepare(slot, pr, cycle_time);
        }
    }
    if pass.apart {
        for (i, plan) in plans.iter_mut().enumerate() {
            if let Some(plan) = plan {
                let mode = input.synchronization_of(i);
                plan.own = mode == Synchronization::None;
                plan.early = mode == Synchronization::TimeIfNecessary && !plan.moving_target();
            }
        }
        // The DOFs that take their own minimum whatever the time need it first.
        solve_remaining(&mut plans, pass.all, verify, |p| p.own || p.early)?;
    }
    solve_leading(&pass, &mut plans)?;
    solve_remaining(&mut plans, pass.all, verify, |p| p.resting)?;
    // Each round either ends or has solved at least one more DOF.
    let mut tally = crate::stats::Tally::new(crate::stats::Loop::SyncRounds);
    for _ in 0..=N {
        tally.tick();
        match synchronize(&pass, &mut plans, traj)? {
            Round::Done => return Ok(()),
            Round::Again => {}
            Round::SolveAll => solve_remaining(&mut plans, pass.all, verify, |_| true)?,
        }
    }
    // (Not reached: once every DOF is solved, a round ends.)
    Err(Fail::Error(Error::NoProfile { dof: 0 }))
}

/// Runs step 1 on the DOFs that may set the time, from the largest estimated minimum
/// (`step1::estimate`; an upper bound at the top of the ranking is refined,
/// `step1::refine`, and ranked again) down, until every DOF left is estimated below the
/// longest minimum so far by more than [`tolerance::ESTIMATE_MARGIN`] (a DOF without an
/// estimate counts as the largest; an estimate far above its DOF's minimum so hands over
/// to the next). Without `pass.speculate` (one DOF, a single pass with every candidate
/// checked, or no synchronization), on every DOF.
fn solve_leading<const N: usize>(pass: &Pass, plans: &mut [Option<Plan>; N]) -> Result<(), Fail> {
    if pass.speculate {
        // (A DOF solved in closed form, of velocity control or a lower order, needs none.)
        for plan in plans.iter_mut().flatten().filter(|p| !p.solved) {
            if let Some(e) = step1::estimate(&plan.inner, &plan.units) {
                plan.estimate = plan.t_brake + e.value;
                plan.refine = e.refine;
            }
        }
    }
    let mut longest = pass.min_duration;
    // (Each pass refines an estimate or solves a DOF, each at most once per DOF.)
    for _ in 0..2 * N {
        let next = plans
            .iter()
            .enumerate()
            .filter_map(|(i, p)| p.as_ref().filter(|p| !p.solved).map(|p| (i, p)))
            .fold(None, |best: Option<(usize, &Plan)>, (i, p)| match best {
                Some((_, b)) if b.estimate >= p.estimate => best,
                _ => Some((i, p)),
            })
            .map(|(i, _)| i);
        let Some(i) = next else { break };
        let Some(Some(plan)) = plans.get_mut(i) else {
            break;
        };
        if pass.speculate && plan.estimate < (1.0 - tolerance::ESTIMATE_MARGIN) * longest {
            break;
        }
        // An upper bound at the top is refined first (and ranked again).
        if let Some(b) = plan.refine.take() {
            plan.estimate = plan.t_brake + step1::refine(&plan.inner, &plan.units, &b);
            continue;
        }
        // (Whole cycles move the time above the minima, so that every DOF needs its
        // extremals. The pass that checks every candidate lists them all, as the
        // reference of `speculation_changes_nothing_in_any_mode`.)
        let solved = if pass.discrete || pass.verify {
            plan.solve(pass.all, pass.verify, !pass.verify)
        } else {
            plan.solve_deferring(pass.all, pass.verify, !pass.verify, longest)
        };
        if !solved {
            return Err(Fail::Error(Error::NoProfile { dof: i }));
        }
        longest = longest.fmax(plan.t_min);
    }
    Ok(())
}

/// Runs step 1 ([`Plan::solve`]) on every plan not solved yet that `pick` selects.
fn solve_remaining<const N: usize>(
    plans: &mut [Option<Plan>; N],
    all: bool,
    verify: bool,
    pick: impl Fn(&Plan) -> bool,
) -> Result<(), Fail> {
    for (i, plan) in plans.iter_mut().enumerate() {
        if let Some(plan) = plan
            && !plan.solved
            && pick(plan)
            && !plan.solve(all, verify, !verify)
        {
            return Err(Fail::Error(Error::NoProfile { dof: i }));
        }
    }
    Ok(())
}

/// What a round of [`synchronize`] leaves to do.
#[derive(Clone, Copy, Debug)]
enum Round {
    /// The trajectory is complete.
    Done,
    /// A DOF that step 2 found no profile for was solved, and moves the synchronization
    /// time: synchronize again.
    Again,
    /// The lead of a phase-synchronized motion is the slowest DOF, which only every DOF's
    /// minimum tells: solve them all.
    SolveAll,
}

/// One round of synchronization over the DOFs that step 1 has solved (see
/// [`solve_with`]): the synchronization time they set (`time`), and every DOF's profile of
/// it, into `traj`: all the leading DOF's profile scaled where phase synchronization
/// applies (`phase`), else each its own (`fill`). An unsolved DOF gets step 2's quick
/// profile of it; where that finds none, step 1 solves the DOF, which either gets its
/// profile as a solved one or moves the time.
#[inline(never)]
fn synchronize<const N: usize>(
    pass: &Pass,
    plans: &mut [Option<Plan>; N],
    traj: &mut Trajectory<N>,
) -> Result<Round, Fail> {
    let lower = time::largest_minimum(plans, pass.min_duration, &mut traj.min_durations);
    traj.duration = 0.0;
    traj.limiting_dof = lower.limiting;
    traj.phase_synchronized = false;
    if pass.sync == Synchronization::None {
        fill::minimum_profiles(plans, traj)?;
        return Ok(Round::Done);
    }
    let (t, limiting) = time::sync_time(pass, plans, lower.t, lower.limiting, &mut traj.profiles);
    traj.limiting_dof = limiting;
    let phased = pass.sync == Synchronization::Phase;
    // The leading DOF of a phase-synchronized motion where the minimum duration or the
    // cycle rounding set the time is the slowest, which only every DOF's minimum tells.
    if phased && limiting.is_none() && lower.unsolved {
        return Ok(Round::SolveAll);
    }
    let (t, built) = fill::limiting_first(pass, plans, &mut traj.profiles, limiting, t)?;
    let lead = if phased {
        phase::lead_dof(plans, &traj.min_durations, limiting)
    } else {
        None
    };
    if let Some(k) = lead
        && phase::phase_led_by(plans, &mut traj.profiles, t, k)
    {
        traj.phase_synchronized = true;
    } else if let Round::Again = fill::fill_profiles(pass, plans, &mut traj.profiles, t, built)? {
        // (A failed phase attempt leaves the leading DOF, the one built first, its own
        // profile of the time: `phase` writes no copy over it.)
        return Ok(Round::Again);
    }
    fill::end_together(plans, traj, t, pass.discrete, pass.apart);
    Ok(Round::Done)
}

/// Whether two durations are the same instant (see [`tolerance::SAME_DURATION`]).
fn same(a: R, b: R) -> bool {
    abs(a - b) <= tolerance::SAME_DURATION * a.fmax(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    use super::super::math::xorshift as uniform;

    /// `input` calculated both ways: as `solve` runs it first (`verify` off) and with every
    /// candidate checked and every DOF solved; `None` for an invalid input.
    fn both_passes<const N: usize>(input: &Input<N>) -> Option<(Trajectory<N>, Trajectory<N>)> {
        let c = check(input).ok()?;
        let (mut fast, mut full) = (Trajectory::idle(), Trajectory::idle());
        let (Ok(()), Ok(())) = (
            solve_with(input, &c, 0.001, &mut fast, false),
            solve_with(input, &c, 0.001, &mut full, true),
        ) else {
            panic!("one of the passes failed for {input:?}");
        };
        Some((fast, full))
    }

    /// The calculation as `solve` runs it first (step 1's checks deferred, and only the
    /// DOFs that may set the time solved) and with every candidate checked and every DOF
    /// solved give the same trajectory: the same synchronization time and, per DOF, the
    /// same duration within rounding and the same profile family (random 3-DOF inputs,
    /// inside and beyond the limits, targets of Types III to V).
    #[test]
    fn deferred_checks_change_nothing() {
        let mut next = uniform(0x2545_f491_4f6c_dd1d);
        let mut compared = 0;
        for _ in 0..3000 {
            let mut sym = |scale: R| (2.0 * next() - 1.0) * scale;
            let mut input = Input::<3>::new([1.0, 2.0, 0.5], [1.0, 3.0, 2.0], [2.0, 10.0, 5.0]);
            for i in 0..3 {
                let (v, a) = (input.max_velocity[i], input.max_acceleration[i]);
                input.current_position[i] = sym(3.0);
                input.current_velocity[i] = sym(1.3 * v);
                input.current_acceleration[i] = sym(1.3 * a);
                input.target_position[i] = sym(3.0);
                input.target_velocity[i] = sym(0.5 * v);
                input.target_acceleration[i] = sym(0.3 * a);
            }
            let Some((fast, full)) = both_passes(&input) else {
                continue;
            };
            let close = |a: R, b: R| (a - b).abs() <= 1e-12 * a.abs().fmax(b.abs());
            assert!(close(fast.duration, full.duration), "{input:?}");
            for (p, q) in fast.profiles.iter().zip(full.profiles.iter()) {
                assert!(close(p.duration(), q.duration()), "{input:?}");
                assert_eq!(p.kind(), q.kind(), "{input:?}");
            }
            compared += 1;
        }
        assert!(compared > 2000, "only {compared} valid inputs");
    }

    /// Solving only the DOFs that may set the time (deferring step 1's checks, and the
    /// extremals of a DOF decided one ramp from its target) gives the trajectory that
    /// solving every DOF (with every check and extremal) gives, in every mode: time or
    /// phase synchronization, whole cycles, a minimum duration, a disabled DOF, a DOF at
    /// rest on its target, targets one ramp away (random 4-DOF inputs, limits over two
    /// decades, inside and beyond them, targets of Types III to V).
    #[test]
    fn speculation_changes_nothing_in_any_mode() {
        let mut next = uniform(0x9e37_79b9_7f4a_7c15);
        let mut compared = 0;
        for _ in 0..2000 {
            let mut u = [0.0; 48];
            for x in &mut u {
                *x = next();
            }
            let sym = |x: R, scale: R| (2.0 * x - 1.0) * scale;
            let decades = |x: R| libm::pow(10.0, 2.0 * x - 1.0);
            let mut input = Input::<4>::new([1.0; 4], [1.0; 4], [1.0; 4]);
            for i in 0..4 {
                let k = 8 * i;
                let (v, a, j) = (decades(u[k]), decades(u[k + 1]), decades(u[k + 2]));
                input.max_velocity[i] = v;
                input.max_acceleration[i] = a;
                input.max_jerk[i] = 10.0 * j;
                input.current_position[i] = sym(u[k + 3], 3.0);
                input.current_velocity[i] = sym(u[k + 4], 1.3 * v);
                input.current_acceleration[i] = sym(u[k + 5], 1.3 * a);
                input.target_position[i] = sym(u[k + 6], 3.0);
                // Types III, IV and V.
                match (u[k + 7] * 3.0) as u32 {
                    0 => {}
                    1 => input.target_velocity[i] = sym(u[k + 7], 0.5 * v),
                    _ => {
                        input.target_velocity[i] = sym(u[k + 7], 0.5 * v);
                        input.target_acceleration[i] = sym(u[k + 6], 0.3 * a);
                    }
                }
            }
            let mode = u[32];
            if mode < 0.2 {
                input.synchronization = Synchronization::Phase;
            }
            if u[33] < 0.2 {
                input.duration_discretization = DurationDiscretization::Discrete;
            }
            if u[34] < 0.2 {
                input.minimum_duration = Some(10.0 * u[35]);
            }
            if u[36] < 0.15 {
                input.enabled[(u[37] * 4.0) as usize % 4] = false;
            }
            if u[38] < 0.15 {
                let i = (u[39] * 4.0) as usize % 4;
                input.current_position[i] = input.target_position[i];
                input.current_velocity[i] = 0.0;
                input.current_acceleration[i] = 0.0;
                input.target_velocity[i] = 0.0;
                input.target_acceleration[i] = 0.0;
            }
            // Targets one ramp away (valid ones) from states inside the limits, where step
            // 1 decides at once.
            for i in 0..4 {
                let (v0, a0, jmax) = (
                    input.current_velocity[i],
                    input.current_acceleration[i],
                    input.max_jerk[i],
                );
                let inside = v0.abs() <= input.max_velocity[i]
                    && a0.abs() <= input.max_acceleration[i]
                    && (v0 + a0 * a0.abs() / (2.0 * jmax)).abs() <= input.max_velocity[i];
                if inside && u[40 + i] < 0.4 {
                    let (v, a, jmax) = (
                        input.max_velocity[i],
                        input.max_acceleration[i],
                        input.max_jerk[i],
                    );
                    let j = if u[44 + i] < 0.5 { jmax } else { -jmax };
                    let t = (0.05 + u[44 + i]) * a / jmax;
                    let (p0, v0, a0) = (
                        input.current_position[i],
                        input.current_velocity[i],
                        input.current_acceleration[i],
                    );
                    let vf = v0 + t * (a0 + 0.5 * t * j);
                    let af = a0 + t * j;
                    if vf.abs() <= v
                        && af.abs() <= a
                        && (vf - af * af.abs() / (2.0 * jmax)).abs() <= v
                    {
                        input.target_position[i] = p0 + t * (v0 + t * (0.5 * a0 + t * j / 6.0));
                        input.target_velocity[i] = vf;
                        input.target_acceleration[i] = af;
                    }
                }
            }
            let Some((fast, full)) = both_passes(&input) else {
                continue;
            };
            let close = |a: R, b: R| (a - b).abs() <= 1e-12 * a.abs().fmax(b.abs());
            assert!(
                close(fast.duration, full.duration),
                "{} vs {} for {input:?}",
                fast.duration,
                full.duration
            );
            assert_eq!(
                fast.phase_synchronized, full.phase_synchronized,
                "{input:?}"
            );
            for (p, q) in fast.profiles.iter().zip(full.profiles.iter()) {
                assert!(close(p.duration(), q.duration()), "{input:?}");
            }
            for (m, n) in fast.min_durations.iter().zip(full.min_durations.iter()) {
                if let (Some(m), Some(n)) = (m, n) {
                    assert!(
                        (m - n).abs() <= 1e-9 * m.fmax(*n),
                        "{m} vs {n} for {input:?}"
                    );
                }
            }
            compared += 1;
        }
        assert!(compared > 1500, "only {compared} valid inputs");
    }
}
