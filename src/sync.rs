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
//! solved DOF does (from step 2's remaining stages). On the 10,000 6-DOF inputs of the
//! worst-case set, 1.03 DOFs per input are solved and 0.5 % of the inputs take a second
//! round. Every DOF's own minimum is then known only where it was solved
//! (`Trajectory::min_durations`; `Otg::min_durations` computes them all).
//!
//! # Phase synchronization
//! When the displacement, current velocity and acceleration, and target velocity and
//! acceleration of every enabled DOF are the limiting DOF's scaled by one factor λᵢ per
//! DOF, the limiting DOF's profile scaled by λᵢ moves DOF i on the straight line; it is
//! used where it respects DOF i's limits (jerk, acceleration, velocity).

use crate::brake::{self, Brake};
use crate::error::Error;
use crate::input::{DurationDiscretization, Input, Synchronization};
use crate::math::abs;
use crate::problem::{DofProblem, Units};
use crate::profile::Profile;
use crate::step1::{self, Extremals, Minimum};
use crate::step2::{self, Stages};
use crate::tolerance;
use crate::trajectory::Trajectory;
use crate::validate;

/// One enabled DOF, planned: its problem, the intermediate motion the X.001–X.009 tree
/// placed first (if its state is beyond the limits), and step 1's results from there.
struct Plan {
    problem: DofProblem,
    inner: DofProblem,
    /// The normalization of `inner` (`DofProblem::units`), for step 1 and step 2.
    units: Units,
    brake: Option<Brake>,
    t_brake: f64,
    /// Step 1's minimum from the state after the brake, as a shape (built only where a
    /// DOF takes it), and the duration of brake and minimum together.
    min: Minimum,
    t_min: f64,
    /// Step 1's extremal profiles, for a DOF solved with them (`None` before: an empty
    /// list is 600 bytes to write).
    extremals: Option<Extremals>,
    /// At rest on a target at rest: stays idle for any duration.
    resting: bool,
    /// Whether step 1 has run (`Plan::solve`); until then `min`, `t_min` and `extremals`
    /// are unset, and the DOF can take a duration only by step 2.
    solved: bool,
    /// The estimate of `t_min` that synchronization ranks the DOFs by before it solves
    /// them (`step1::estimate`, after the brake); infinite where there is none.
    estimate: f64,
    /// Where `estimate` is an upper bound still to be refined, what refines it
    /// (`step1::refine`).
    refine: Option<step1::Bracket>,
    /// The duration at which step 2's quick stages found no profile (NaN before), so that
    /// the profile of that duration runs only the rest.
    quick_missed: f64,
}

impl Plan {
    /// Prepares DOF problem `pr` in `slot`: the brake of a state beyond the limits, and the
    /// normalization; step 1 is left to [`Plan::solve`].
    fn prepare(slot: &mut Option<Self>, pr: &DofProblem) {
        let (inner, brake) = if validate::state_inside(pr) {
            (*pr, None)
        } else {
            let br = brake::plan(pr.p0, pr.v0, pr.a0, &pr.limits, pr.jmax);
            let inner = DofProblem {
                p0: br.p,
                v0: br.v,
                a0: br.a,
                ..*pr
            };
            (inner, Some(br))
        };
        let t_brake = brake
            .as_ref()
            .map_or(0.0, |b| b.segments.iter().map(|s| s.0).sum());
        #[allow(clippy::float_cmp)] // exact: a bit-identical state needs no motion
        let resting = brake.is_none()
            && pr.p0 == pr.pf
            && pr.v0 == 0.0
            && pr.a0 == 0.0
            && pr.vf == 0.0
            && pr.af == 0.0;
        // (Assigned, not `insert`ed: the plan, 1.3 KB, is then built in its slot rather than
        // built beside it and moved in; 2.9 % fewer instructions at 6 DOFs.)
        *slot = Some(Self {
            problem: *pr,
            inner,
            units: inner.units(),
            brake,
            t_brake,
            min: Minimum::IDLE,
            t_min: 0.0,
            extremals: None,
            resting,
            solved: false,
            estimate: f64::INFINITY,
            refine: None,
            quick_missed: f64::NAN,
        });
    }

    /// The durations of step 1's extremal profiles, increasing (none before it ran, or
    /// without them).
    fn extremal_durations(&self) -> &[f64] {
        self.extremals.as_ref().map_or(&[], Extremals::durations)
    }

    /// Runs step 1: the minimum, and with `all` the extremal profiles; `false` if step 1
    /// finds no profile. Without `verify`, step 1 defers the check of the candidates that
    /// are valid by construction to their build (`step1::min_time`).
    #[inline(never)]
    fn solve(&mut self, all: bool, verify: bool) -> bool {
        // A target at rest has no inoperative interval (the DOF can always come to rest on
        // it later: every duration from the minimum on is feasible), so its minimum alone
        // matters and the decisions of step 1 may end the search early.
        let pr = &self.problem;
        #[allow(clippy::float_cmp)] // exact zero: a target at rest
        let moving_target = pr.vf != 0.0 || pr.af != 0.0;
        let min = if all && moving_target {
            let extremals = self.extremals.insert(Extremals::new());
            step1::min_time_all(&self.inner, &self.units, extremals, verify)
        } else {
            step1::min_time(&self.inner, &self.units, verify)
        };
        let Some(min) = min else {
            return false;
        };
        self.min = min;
        self.t_min = self.t_brake + min.duration();
        self.solved = true;
        true
    }

    /// Writes the minimum profile (the brake, if any, then step 1's) to `out`; `false` if
    /// its deferred check fails (see `step1::Minimum::profile`).
    #[must_use]
    fn min_profile(&self, out: &mut Profile) -> bool {
        after_brake(&self.problem, self.brake.as_ref(), out, |m| {
            self.min.profile(&self.inner, m)
        })
    }

    /// The end of the inoperative interval that holds duration `t`, if one does.
    #[inline(never)]
    fn blocked_until(&self, t: f64) -> Option<f64> {
        let ext = self.extremal_durations();
        let mut k = ext.len();
        while k >= 2 {
            let (Some(&l), Some(&r)) = (ext.get(k - 2), ext.get(k - 1)) else {
                break;
            };
            let (l, r) = (self.t_brake + l, self.t_brake + r);
            if t > l && t < r && !same(t, l) && !same(t, r) {
                return Some(r);
            }
            k -= 2;
        }
        None
    }

    /// Writes step 2's profile of duration `t` (after the brake, if any) to `out`; `false`
    /// if step 2 finds none. `stages` picks step 2's stages (`step2::fixed_duration`).
    #[inline(never)]
    fn fixed(&self, t: f64, stages: Stages, out: &mut Profile) -> bool {
        after_brake(&self.problem, self.brake.as_ref(), out, |m| {
            step2::fixed_duration(&self.inner, &self.units, t - self.t_brake, stages, m)
        })
    }

    /// Writes the profile of duration `t` (at least the minimum, outside the inoperative
    /// intervals) to `out`.
    fn profile_of(&self, t: f64, dof: usize, out: &mut Profile) -> Result<(), Fail> {
        if self.resting || same(t, self.t_min) {
            return self.min_profile(out).then_some(()).ok_or(Fail::Unverified);
        }
        let (pr, brake) = (&self.problem, self.brake.as_ref());
        let extremal = |out: &mut Profile, d: f64| {
            after_brake(pr, brake, out, |m| {
                self.extremals
                    .as_ref()
                    .is_some_and(|e| e.profile(&self.inner, d, m))
            })
        };
        // The end of an inoperative interval: that extremal profile.
        if let Some(&d) = self
            .extremal_durations()
            .iter()
            .find(|&&d| same(t, self.t_brake + d))
            && extremal(out, d)
        {
            return Ok(());
        }
        // (Where the quick stages found nothing at this very duration, the rest.)
        #[allow(clippy::float_cmp)] // exact: the duration the quick stages were given
        let stages = if self.quick_missed == t {
            Stages::Rest
        } else {
            Stages::All
        };
        if self.fixed(t, stages, out) {
            return Ok(());
        }
        // Just above an extremal duration the step-2 equation has a near-double root that
        // rounding can lift off zero; the extremal profile itself ends within
        // [`tolerance::NEAR_DURATION`] of `t`.
        let near = |d: f64| d <= t && t - d <= tolerance::NEAR_DURATION * t;
        if near(self.t_min) {
            return self.min_profile(out).then_some(()).ok_or(Fail::Unverified);
        }
        if let Some(&d) = self
            .extremal_durations()
            .iter()
            .find(|&&d| near(self.t_brake + d))
            && extremal(out, d)
        {
            return Ok(());
        }
        // A target at rest can be reached early and held: the last resort just above the
        // minimum (see `tolerance::REST_PAD`).
        #[allow(clippy::float_cmp)] // exact: only a target exactly at rest can be held
        let at_rest = pr.vf == 0.0 && pr.af == 0.0;
        let d = self.t_min;
        if at_rest && d <= t && t - d <= tolerance::REST_PAD * t {
            if !self.min_profile(out) {
                return Err(Fail::Unverified);
            }
            out.append_rest(t - d);
            return Ok(());
        }
        Err(Fail::Error(Error::NoProfile { dof }))
    }
}

/// Writes to `out` the profile that `solve` finds from the state after the brake (if
/// any), preceded by the brake (`solve` writes to `out`, and the brake goes in front);
/// `false` if `solve` finds none.
fn after_brake(
    pr: &DofProblem,
    brake: Option<&Brake>,
    out: &mut Profile,
    solve: impl FnOnce(&mut Profile) -> bool,
) -> bool {
    let Some(br) = brake else {
        return solve(out);
    };
    if !solve(out) {
        return false;
    }
    out.prepend_brake((pr.p0, pr.v0, pr.a0), &br.segments, &br.pieces, &pr.limits);
    true
}

/// Whether two durations are the same instant (see [`tolerance::SAME_DURATION`]).
fn same(a: f64, b: f64) -> bool {
    abs(a - b) <= tolerance::SAME_DURATION * a.max(b)
}

/// Rounds `t` up to whole cycles of `dt` (a duration within rounding of a whole number of
/// cycles stays there).
fn whole_cycles(t: f64, dt: f64) -> f64 {
    let n = libm::ceil(t / dt).max(0.0);
    // One cycle less only where `t` exceeds it by rounding (of the division), a tiny
    // fraction of a cycle: the result is never shorter than `t` by more than that.
    if n >= 1.0 && t - (n - 1.0) * dt <= tolerance::SAME_DURATION * dt {
        (n - 1.0) * dt
    } else {
        n * dt
    }
}

/// A validated input: the problem of every enabled DOF, the held state of every disabled
/// one, and the minimum duration.
pub(crate) struct Checked<const N: usize> {
    problems: [Option<DofProblem>; N],
    held: [(f64, f64, f64); N],
    min_duration: f64,
}

/// Validates every DOF of the input (so that an error never depends on the solver).
pub(crate) fn check<const N: usize>(input: &Input<N>) -> Result<Checked<N>, Error> {
    let min_duration = match input.minimum_duration {
        None => 0.0,
        Some(t) if (0.0..=tolerance::MAX_MAGNITUDE).contains(&t) => t,
        Some(_) => return Err(Error::InvalidMinimumDuration),
    };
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
    Ok(c)
}

/// Calculates the trajectory of the validated input `c` (of `input`) into `traj`, in place
/// (a trajectory is some 600 bytes per DOF). On an error `traj` is unspecified.
pub(crate) fn solve<const N: usize>(
    input: &Input<N>,
    c: &Checked<N>,
    cycle_time: f64,
    traj: &mut Trajectory<N>,
) -> Result<(), Error> {
    // Step 1 defers the check of the candidates valid by construction to the profiles
    // that are built; should one of those fail it, the whole calculation runs again with
    // every candidate checked (seen in no test: it guards rounding in extreme cases).
    // (Any failure is retried so: a deferred candidate that would fail its check can also
    // have misled the synchronization into a duration no DOF reaches.)
    match solve_with(input, c, cycle_time, traj, false) {
        Ok(()) => Ok(()),
        Err(_) => match solve_with(input, c, cycle_time, traj, true) {
            Ok(()) => Ok(()),
            Err(Fail::Error(e)) => Err(e),
            // (Not reached: with every candidate checked, no minimum is left to verify.)
            Err(Fail::Unverified) => Err(Error::NoProfile { dof: 0 }),
        },
    }
}

/// Each enabled DOF's own minimum duration for the validated input `c` (0 for a disabled
/// DOF).
pub(crate) fn min_durations<const N: usize>(c: &Checked<N>) -> Result<[f64; N], Error> {
    let mut out = [0.0; N];
    for (i, (t, pr)) in out.iter_mut().zip(&c.problems).enumerate() {
        let mut slot = None;
        if let Some(pr) = pr {
            Plan::prepare(&mut slot, pr);
            let Some(plan) = slot.as_mut() else {
                return Err(Error::NoProfile { dof: i });
            };
            if !plan.solve(false, true) {
                return Err(Error::NoProfile { dof: i });
            }
            *t = plan.t_min;
        }
    }
    Ok(out)
}

/// Why [`solve_with`] gave up: an error to report, or a profile whose deferred check
/// failed (then every candidate is checked, see [`solve`]).
#[derive(Clone, Copy, Debug)]
enum Fail {
    Error(Error),
    Unverified,
}

/// [`solve`], with every candidate of step 1 checked where `verify`.
///
/// Without `verify`, step 1 runs first only for the DOFs that may set the synchronization
/// time: from the largest estimated minimum (`step1::estimate`; an upper bound at the top
/// of the ranking is refined, `step1::refine`, and ranked again) down, until every DOF
/// left is estimated below the longest minimum so far by more than
/// [`tolerance::ESTIMATE_MARGIN`] (a DOF without an estimate counts as the largest). The
/// others are only given a profile of the synchronization time those DOFs set, by step 2;
/// that time is then the one solving every DOF gives (see the module documentation).
/// Where step 2 finds no profile for such a DOF, step 1 solves it too, and where its
/// minimum or an inoperative interval moves the time, synchronization starts over, at most
/// once per DOF.
fn solve_with<const N: usize>(
    input: &Input<N>,
    c: &Checked<N>,
    cycle_time: f64,
    traj: &mut Trajectory<N>,
    verify: bool,
) -> Result<(), Fail> {
    let sync = input.synchronization;
    let discrete = input.duration_discretization == DurationDiscretization::Discrete;
    // The extremal profiles matter only where a DOF may have to take a duration other than
    // its minimum: several DOFs, a minimum duration, or whole cycles.
    let n_enabled = c.problems.iter().filter(|p| p.is_some()).count();
    let all = sync != Synchronization::None
        && (n_enabled > 1 || input.minimum_duration.is_some() || discrete);
    for ((prof, pr), &(p, v, a)) in traj.profiles.iter_mut().zip(&c.problems).zip(&c.held) {
        if pr.is_none() {
            *prof = Profile::idle(p, v, a);
        }
    }
    let mut plans: [Option<Plan>; N] = core::array::from_fn(|_| None);
    for (slot, pr) in plans.iter_mut().zip(&c.problems) {
        if let Some(pr) = pr {
            Plan::prepare(slot, pr);
        }
    }
    // The DOFs step 1 solves first: with several DOFs to synchronize, those that may set
    // the time. From the largest estimate down, until every DOF left is estimated below
    // the largest minimum so far by more than the margin (an estimate far above its DOF's
    // minimum so hands over to the next); else all (a resting DOF costs nothing).
    let speculate = all && n_enabled > 1 && !verify;
    if speculate {
        for plan in plans.iter_mut().flatten() {
            if let Some(e) = step1::estimate(&plan.inner, &plan.units) {
                plan.estimate = plan.t_brake + e.value;
                plan.refine = e.refine;
            }
        }
    }
    let mut longest = c.min_duration;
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
        if speculate && plan.estimate < (1.0 - tolerance::ESTIMATE_MARGIN) * longest {
            break;
        }
        // An upper bound at the top is refined first (and ranked again).
        if let Some(b) = plan.refine.take() {
            plan.estimate = plan.t_brake + step1::refine(&plan.inner, &plan.units, &b);
            continue;
        }
        if !plan.solve(all, verify) {
            return Err(Fail::Error(Error::NoProfile { dof: i }));
        }
        longest = longest.max(plan.t_min);
    }
    solve_remaining(&mut plans, all, verify, |p| p.resting)?;
    // Each round either ends or has solved at least one more DOF.
    let mut tally = crate::stats::Tally::new(crate::stats::Loop::SyncRounds);
    for _ in 0..=N {
        tally.tick();
        match synchronize(input, c, cycle_time, traj, &mut plans, all, verify)? {
            Round::Done => return Ok(()),
            Round::Again => {}
            Round::SolveAll => solve_remaining(&mut plans, all, verify, |_| true)?,
        }
    }
    // (Not reached: once every DOF is solved, a round ends.)
    Err(Fail::Error(Error::NoProfile { dof: 0 }))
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
            && !plan.solve(all, verify)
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
/// [`solve_with`]): the synchronization time they set, and every DOF's profile of it,
/// into `traj`. An unsolved DOF gets step 2's quick profile of it; where that finds none,
/// step 1 solves the DOF (with `all`, `verify`), which either gets its profile as a solved
/// one or moves the time.
#[inline(never)]
fn synchronize<const N: usize>(
    input: &Input<N>,
    c: &Checked<N>,
    cycle_time: f64,
    traj: &mut Trajectory<N>,
    plans: &mut [Option<Plan>; N],
    all: bool,
    verify: bool,
) -> Result<Round, Fail> {
    let sync = input.synchronization;
    let discrete = input.duration_discretization == DurationDiscretization::Discrete;
    let mut lower = c.min_duration;
    let mut limiting = None;
    let mut unsolved = false;
    for (i, (plan, t_min)) in plans.iter().zip(traj.min_durations.iter_mut()).enumerate() {
        *t_min = match plan {
            None => Some(0.0),
            Some(p) if p.solved => Some(p.t_min),
            Some(_) => None,
        };
        match plan {
            Some(p) if p.solved && p.t_min > lower => {
                lower = p.t_min;
                limiting = Some(i);
            }
            Some(p) if !p.solved => unsolved = true,
            _ => {}
        }
    }
    traj.duration = 0.0;
    traj.limiting_dof = limiting;
    traj.phase_synchronized = false;
    if sync == Synchronization::None {
        // (Every DOF is solved: none is left to step 2 without synchronization.)
        for (prof, plan) in traj.profiles.iter_mut().zip(plans.iter()) {
            if let Some(plan) = plan {
                if !plan.min_profile(prof) {
                    return Err(Fail::Unverified);
                }
                traj.duration = traj.duration.max(prof.duration());
            }
        }
        return Ok(Round::Done);
    }
    // The synchronization time: up from the largest minimum past every inoperative
    // interval (each pass moves past at least one interval, of at most MAX_EXTREMALS / 2
    // per DOF).
    let mut t = lower;
    if discrete {
        let r = whole_cycles(t, cycle_time);
        if !same(r, t) {
            limiting = None;
        }
        t = r;
    }
    let mut tally = crate::stats::Tally::new(crate::stats::Loop::SyncPasses);
    for _ in 0..N * crate::bounds::MAX_EXTREMALS {
        tally.tick();
        let mut moved = false;
        for (i, plan) in plans.iter().enumerate() {
            if let Some(r) = plan.as_ref().and_then(|p| p.blocked_until(t)) {
                t = if discrete {
                    whole_cycles(r, cycle_time)
                } else {
                    r
                };
                limiting = Some(i);
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
    traj.limiting_dof = limiting;
    // The leading DOF of a phase-synchronized motion: the limiting one, or (where the
    // minimum duration or the cycle rounding set the time) the slowest.
    if sync == Synchronization::Phase && limiting.is_none() && unsolved {
        return Ok(Round::SolveAll);
    }
    // The limiting DOF at its own minimum takes its minimum profile, built first: the
    // synchronization time is then its duration bit for bit (a minimum whose check was
    // deferred carries the sum of its segments, which the build's snapping of ramps onto
    // plateaus may move by rounding). Not in whole cycles, which set the time themselves.
    let mut built = None;
    if let Some(k) = limiting
        && !discrete
        && let (Some(Some(plan)), Some(prof)) = (plans.get(k), traj.profiles.get_mut(k))
        && !plan.resting
        && same(t, plan.t_min)
    {
        if !plan.min_profile(prof) {
            return Err(Fail::Unverified);
        }
        t = prof.duration();
        built = Some(k);
    }
    let slowest = || {
        traj.min_durations
            .iter()
            .zip(plans.iter())
            .enumerate()
            .filter_map(|(i, (t, plan))| plan.as_ref().and(t.map(|t| (i, t))))
            .fold(None, |best: Option<(usize, f64)>, (i, ti)| match best {
                Some((_, tb)) if tb >= ti => best,
                _ => Some((i, ti)),
            })
            .map(|(i, _)| i)
    };
    let lead = if sync == Synchronization::Phase {
        limiting.or_else(slowest)
    } else {
        None
    };
    if let Some(k) = lead
        && phase_led_by(plans, &mut traj.profiles, t, k)
    {
        traj.phase_synchronized = true;
    } else {
        // The unsolved DOFs first: one that moves the time leaves the rest of the round
        // undone. (Step 2's quick stages find almost every profile; where they find none,
        // the time may lie in an inoperative interval of the DOF or below its minimum, and
        // only step 1 tells.)
        for moving in [true, false] {
            for (i, (plan, prof)) in plans.iter_mut().zip(traj.profiles.iter_mut()).enumerate() {
                if let Some(plan) = plan
                    && !plan.solved
                    && (plan.problem.vf != 0.0 || plan.problem.af != 0.0) == moving
                    && !plan.fixed(t, Stages::Quick, prof)
                {
                    plan.quick_missed = t;
                    if !plan.solve(all, verify) {
                        return Err(Fail::Error(Error::NoProfile { dof: i }));
                    }
                    if (plan.t_min > t && !same(plan.t_min, t)) || plan.blocked_until(t).is_some() {
                        return Ok(Round::Again);
                    }
                }
            }
        }
        for (i, (prof, plan)) in traj.profiles.iter_mut().zip(plans.iter()).enumerate() {
            if let Some(plan) = plan
                && plan.solved
                && built != Some(i)
            {
                plan.profile_of(t, i, prof)?;
            }
        }
    }
    traj.duration = traj
        .profiles
        .iter()
        .map(Profile::duration)
        .fold(t, f64::max);
    // Every moving DOF ends at the same instant (their segment sums may differ in the last
    // ulps, or by up to `NEAR_DURATION` where an extremal profile stood in).
    for (prof, plan) in traj.profiles.iter_mut().zip(plans.iter()) {
        if let Some(plan) = plan
            && !plan.resting
        {
            prof.end_at(traj.duration);
        }
    }
    Ok(Round::Done)
}

/// [`phase`], led by DOF `k`'s profile of duration `t`: `false` also where it has none.
#[inline(never)]
fn phase_led_by<const N: usize>(
    plans: &[Option<Plan>; N],
    out: &mut [Profile; N],
    t: f64,
    k: usize,
) -> bool {
    let mut lead_profile = Profile::idle(0.0, 0.0, 0.0);
    plans.get(k).and_then(Option::as_ref).is_some_and(|lead| {
        lead.profile_of(t, k, &mut lead_profile).is_ok() && phase(plans, out, &lead_profile, lead)
    })
}

/// Writes the phase-synchronized profiles to `out` (every enabled DOF's as the leading
/// profile scaled) and returns `true` if the boundary states are collinear and every
/// scaled copy respects its DOF's limits; on `false` the enabled DOFs' entries of `out`
/// are unspecified.
#[inline(never)]
fn phase<const N: usize>(
    plans: &[Option<Plan>; N],
    out: &mut [Profile; N],
    lead_profile: &Profile,
    lead: &Plan,
) -> bool {
    let l = &lead.problem;
    let lead_vec = [l.pf - l.p0, l.v0, l.a0, l.vf, l.af];
    // The factor from the leading DOF's largest component.
    let (kmax, _) =
        lead_vec.iter().enumerate().fold(
            (0, 0.0),
            |(k, m), (i, &x)| if abs(x) > m { (i, abs(x)) } else { (k, m) },
        );
    let lead_ref = lead_vec.get(kmax).copied().unwrap_or(0.0);
    if !(abs(lead_ref) > 0.0) {
        // The slowest DOF does not move at all, so none does: trivially on the line.
        // (A failed deferred check leaves it to the per-DOF profiles, which report it.)
        return out
            .iter_mut()
            .zip(plans.iter())
            .all(|(prof, plan)| plan.as_ref().is_none_or(|plan| plan.min_profile(prof)));
    }
    for (prof, plan) in out.iter_mut().zip(plans.iter()) {
        let Some(plan) = plan else {
            continue;
        };
        let p = &plan.problem;
        let vec = [p.pf - p.p0, p.v0, p.a0, p.vf, p.af];
        let lambda = vec.get(kmax).copied().unwrap_or(0.0) / lead_ref;
        // The displacement carries the rounding of the positions it is the difference of.
        let rounding = [
            4.0 * f64::EPSILON * (abs(p.p0) + abs(p.pf) + abs(lambda) * (abs(l.p0) + abs(l.pf))),
            0.0,
            0.0,
            0.0,
            0.0,
        ];
        let collinear = vec
            .iter()
            .zip(lead_vec.iter())
            .zip(rounding)
            .all(|((&x, &y), r)| {
                abs(x - lambda * y) <= tolerance::COLLINEAR * (abs(x) + abs(lambda * y)) + r
            });
        if !collinear || abs(lambda) * lead.problem.jmax > p.jmax * (1.0 + tolerance::LIMIT) {
            return false;
        }
        if plan.resting {
            // λ = 0: it stays where it is, as its own (idle) profile.
            if !plan.min_profile(prof) {
                return false;
            }
            continue;
        }
        *prof = Profile::from_segments(
            p.p0,
            p.v0,
            p.a0,
            lead_profile
                .segments()
                .iter()
                .map(|s| (s.duration, lambda * s.jerk)),
            lead_profile.kind(),
            &p.limits,
        );
        match prof.end_error(p.pf, p.vf, p.af, &p.limits) {
            Some(err) if err <= 1.0 => prof.snap_end(p.pf, p.vf, p.af),
            _ => return false,
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::math::xorshift as uniform;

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
            let mut sym = |scale: f64| (2.0 * next() - 1.0) * scale;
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
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
            assert!(close(fast.duration, full.duration), "{input:?}");
            for (p, q) in fast.profiles.iter().zip(full.profiles.iter()) {
                assert!(close(p.duration(), q.duration()), "{input:?}");
                assert_eq!(p.kind(), q.kind(), "{input:?}");
            }
            compared += 1;
        }
        assert!(compared > 2000, "only {compared} valid inputs");
    }

    /// Solving only the DOFs that may set the time (and deferring step 1's checks) gives
    /// the trajectory that solving every DOF (with every check) gives, in every mode: time
    /// or phase synchronization, whole cycles, a minimum duration, a disabled DOF, a DOF at
    /// rest on its target (random 4-DOF inputs, limits over two decades, inside and beyond
    /// them, targets of Types III to V).
    #[test]
    fn speculation_changes_nothing_in_any_mode() {
        let mut next = uniform(0x9e37_79b9_7f4a_7c15);
        let mut compared = 0;
        for _ in 0..2000 {
            let mut u = [0.0; 40];
            for x in &mut u {
                *x = next();
            }
            let sym = |x: f64, scale: f64| (2.0 * x - 1.0) * scale;
            let decades = |x: f64| libm::pow(10.0, 2.0 * x - 1.0);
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
            let Some((fast, full)) = both_passes(&input) else {
                continue;
            };
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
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
                    assert!((m - n).abs() <= 1e-9 * m.max(*n), "{input:?}");
                }
            }
            compared += 1;
        }
        assert!(compared > 1500, "only {compared} valid inputs");
    }
}
