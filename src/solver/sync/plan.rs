//! One enabled DOF's plan ([`Plan`]): its problem, the brake in front where its state is
//! beyond the limits, step 1's results once it has run, and the profile of a given
//! duration ([`Plan::profile_of`]) by step 1's minimum or extremal profiles or by step 2.

use super::super::Profile;
use super::super::R;
use super::super::brake::{self, Brake};
use super::super::lower::{self, Lower};
use super::super::problem::{DofProblem, Units};
use super::super::step1::{self, Extremals, Minimum};
use super::super::step2::{self, Stages};
use super::super::tolerance;
use super::super::validate;
use super::super::velocity::Velocity;
use super::{Fail, same};
use crate::error::Error;
use crate::float::sealed::Elementary as _;

/// One enabled DOF, planned: its problem, the intermediate motion the X.001–X.009 tree
/// placed first (if its state is beyond the limits), and step 1's results from there.
pub(super) struct Plan {
    pub(super) problem: DofProblem,
    pub(super) inner: DofProblem,
    /// The normalization of `inner` (`DofProblem::units`), for step 1 and step 2.
    pub(super) units: Units,
    pub(super) brake: Option<Brake>,
    pub(super) t_brake: R,
    /// Step 1's minimum from the state after the brake, as a shape (built only where a
    /// DOF takes it), and the duration of brake and minimum together.
    pub(super) min: Minimum,
    pub(super) t_min: R,
    /// Step 1's extremal profiles, for a DOF solved with them (`None` before: an empty
    /// list is 600 bytes to write).
    pub(super) extremals: Option<Extremals>,
    /// Where step 1 ended at a decision before it listed the extremals
    /// ([`Plan::solve_deferring`]): whether to check every candidate when they are listed
    /// (`Plan::blocked_until`, at the first duration above the minimum asked about).
    pub(super) deferred: Option<bool>,
    /// At rest on a target at rest: stays idle for any duration.
    pub(super) resting: bool,
    /// Takes no part in the synchronization (its mode is `Synchronization::None`): moves on
    /// its own minimum-time profile, and its minimum does not set the time.
    pub(super) own: bool,
    /// Sets the synchronization time with the others but keeps its own minimum-time
    /// profile (`Synchronization::TimeIfNecessary` with a target at rest).
    pub(super) early: bool,
    /// Whether step 1 has run (`Plan::solve`); until then `min`, `t_min` and `extremals`
    /// are unset, and the DOF can take a duration only by step 2.
    pub(super) solved: bool,
    /// Under velocity control (`DofProblem::velocity`, kept as a flag beside the others).
    pub(super) velocity: bool,
    /// Of a lower order (`DofProblem::lower`, solved by `lower`, under either interface).
    pub(super) lower: bool,
    /// The estimate of `t_min` that synchronization ranks the DOFs by before it solves
    /// them (`step1::estimate`, after the brake); infinite where there is none.
    pub(super) estimate: R,
    /// Where `estimate` is an upper bound still to be refined, what refines it
    /// (`step1::refine`).
    pub(super) refine: Option<step1::Bracket>,
    /// The duration at which step 2's quick stages found no profile (NaN before), so that
    /// the profile of that duration runs only the rest.
    pub(super) quick_missed: R,
    /// Where the plan dropped its brake ([`Plan::solve_unbraked`]), the time from which no
    /// profile without it exists ([`unbraked_horizon`]; infinite otherwise).
    pub(super) horizon: R,
    /// The cycle time, the floor of the durations a profile may arrive early by
    /// ([`tolerance::near_below`]; 0 where nothing is synchronized).
    pub(super) cycle: R,
}

impl Plan {
    /// Prepares DOF problem `pr` in `slot`: the brake of a state beyond the limits, and the
    /// normalization; step 1 is left to [`Plan::solve`]. `cycle` is the cycle time
    /// ([`Plan::near`]).
    pub(super) fn prepare(slot: &mut Option<Self>, pr: &DofProblem, cycle: R) {
        if pr.lower() {
            Self::prepare_lower(slot, pr, cycle);
            return;
        }
        if pr.velocity() {
            Self::prepare_velocity(slot, pr, cycle);
            return;
        }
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
        // built beside it and copied in.)
        let units = inner.units();
        let (inner, units) = match inner.capped_to_motion(&units) {
            Some(capped) => (capped, capped.units()),
            None => (inner, units),
        };
        *slot = Some(Self {
            problem: *pr,
            inner,
            units,
            brake,
            t_brake,
            min: Minimum::IDLE,
            t_min: 0.0,
            extremals: None,
            deferred: None,
            resting,
            own: false,
            early: false,
            solved: false,
            velocity: false,
            lower: false,
            estimate: R::INFINITY,
            refine: None,
            quick_missed: R::NAN,
            horizon: R::INFINITY,
            cycle,
        });
    }

    /// [`Plan::prepare`] of a DOF under velocity control.
    #[cold]
    #[inline(never)]
    fn prepare_velocity(slot: &mut Option<Self>, pr: &DofProblem, cycle: R) {
        let v = Velocity::new(pr);
        #[allow(clippy::float_cmp)] // exact: a state at rest on a target at rest
        let resting = pr.v0 == 0.0 && pr.a0 == 0.0 && pr.vf == 0.0 && pr.af == 0.0;
        *slot = Some(Self::closed_form(
            pr,
            (v.t_brake, v.t_min),
            v.blocked,
            resting,
            false,
            cycle,
        ));
    }

    /// [`Plan::prepare`] of a DOF of a lower order: solved in closed form at once.
    #[cold]
    #[inline(never)]
    fn prepare_lower(slot: &mut Option<Self>, pr: &DofProblem, cycle: R) {
        let l = Lower::new(pr);
        // At rest on a target at rest: no motion whatever the duration (a current
        // acceleration, or in the first order velocity, is replaced: the end state is the
        // target's).
        #[allow(clippy::float_cmp)] // exact: a state at rest on a target at rest
        let resting = pr.vf == 0.0
            && pr.af == 0.0
            && (pr.velocity() || pr.p0 == pr.pf)
            && (pr.v0 == 0.0 || pr.limits.amax == R::INFINITY);
        *slot = Some(Self::closed_form(
            pr,
            (l.t_brake, l.t_min),
            l.blocked,
            resting,
            true,
            cycle,
        ));
    }

    /// The plan of a DOF solved in closed form (velocity control, a lower order): its brake
    /// and minimum times `(t_brake, t_min)`, and its inoperative interval `blocked`, if any,
    /// as the ends of an extremal list (only their durations are read:
    /// `Plan::blocked_until`), after the brake as step 1's are. One narrower than
    /// `tolerance::PRECISE_WINDOW` would merge there, and is left out.
    fn closed_form(
        pr: &DofProblem,
        (t_brake, t_min): (R, R),
        blocked: Option<(R, R)>,
        resting: bool,
        lower: bool,
        cycle: R,
    ) -> Self {
        let extremals = blocked.and_then(|(l, r)| {
            let mut e = Extremals::new();
            e.insert(l - t_brake, true, [0.0; 7]);
            e.insert(r - t_brake, true, [0.0; 7]);
            (e.durations().len() == 2).then_some(e)
        });
        Self {
            problem: *pr,
            inner: *pr,
            units: Units {
                a: 1.0,
                t: 1.0,
                v: 1.0,
                p: 1.0,
            },
            brake: None,
            t_brake,
            min: Minimum::IDLE,
            t_min,
            extremals,
            deferred: None,
            resting,
            own: false,
            early: false,
            solved: true,
            velocity: pr.velocity(),
            lower,
            estimate: t_min,
            refine: None,
            quick_missed: R::NAN,
            horizon: R::INFINITY,
            cycle,
        }
    }

    /// Whether the target moves (a target exactly at rest does not: it can be reached
    /// early and held, and it has no inoperative interval).
    #[allow(clippy::float_cmp)] // exact zero: a target at rest
    pub(super) fn moving_target(&self) -> bool {
        self.problem.vf != 0.0 || self.problem.af != 0.0
    }

    /// Whether duration `d` lies at or just below `t`, near enough that the DOF may take
    /// its profile of `d` for `t` and arrive early ([`tolerance::near_below`], with the
    /// cycle time as its floor).
    fn near(&self, d: R, t: R) -> bool {
        tolerance::near_below(d, t, self.cycle)
    }

    /// The durations of step 1's extremal profiles, increasing (none before it ran, or
    /// without them).
    pub(super) fn extremal_durations(&self) -> &[R] {
        self.extremals.as_ref().map_or(&[], Extremals::durations)
    }

    /// Runs step 1: the minimum, and with `all` the extremal profiles; `false` if step 1
    /// finds no profile. Without `verify`, step 1 defers the check of the candidates that
    /// are valid by construction to their build (`step1::min_time`). With `unbraked`, a
    /// state that may run onto its target is solved without the brake first
    /// ([`Plan::solve_unbraked`]).
    #[inline(never)]
    /// (Not for a DOF under velocity control, solved from the start: the callers that may
    /// meet one ask `solved` first.)
    pub(super) fn solve(&mut self, all: bool, verify: bool, unbraked: bool) -> bool {
        self.solve_as(all, None, verify, unbraked)
    }

    /// [`Plan::solve`], where `all` asks for the extremals, ending step 1 at a decision
    /// that proves a minimum of at least `longest` \[s\], the longest so far
    /// (`step1::min_time_all_or_decided`): the extremals are then listed only where a
    /// duration above the minimum is asked about (`Plan::blocked_until`). A DOF that sets
    /// the synchronization time, or ties with it, never needs them.
    pub(super) fn solve_deferring(
        &mut self,
        all: bool,
        verify: bool,
        unbraked: bool,
        longest: R,
    ) -> bool {
        // (A tie to rounding counts: the DOF takes its minimum that near below the time,
        // `tolerance::near_below`.)
        let floor = tolerance::near_floor(longest, self.cycle) - self.t_brake;
        self.solve_as(all, Some(floor), verify, unbraked)
    }

    fn solve_as(&mut self, all: bool, defer: Option<R>, verify: bool, unbraked: bool) -> bool {
        // (A DOF on its own minimum needs no extremal: it takes no other duration.)
        let all = all && !self.own;
        // (A state beyond the limits that may run onto its target: the first pass tries
        // that before the brake.)
        if unbraked
            && self.brake.is_some()
            && runs_onto_target(&self.problem)
            && self.solve_unbraked(all)
        {
            return true;
        }
        // A target at rest has no inoperative interval (the DOF can always come to rest on
        // it later: every duration from the minimum on is feasible), so its minimum alone
        // matters and the decisions of step 1 may end the search early.
        let min = if all && self.moving_target() {
            let extremals = self.extremals.insert(Extremals::new());
            if let Some(floor) = defer {
                step1::min_time_all_or_decided(&self.inner, &self.units, extremals, verify, floor)
                    .map(|(min, decided)| {
                        if decided {
                            self.extremals = None;
                            self.deferred = Some(verify);
                        }
                        min
                    })
            } else {
                step1::min_time_all(&self.inner, &self.units, extremals, verify)
            }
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

    /// Lists the extremals [`Plan::solve_deferring`] left out, for a duration `t` above the
    /// minimum (not within rounding of it or [`tolerance::near_below`], where the DOF
    /// takes its minimum).
    #[inline(never)]
    fn list_deferred(&mut self, t: R) {
        let Some(verify) = self.deferred else {
            return;
        };
        if !(t > self.t_min) || same(t, self.t_min) || self.near(self.t_min, t) {
            return;
        }
        self.deferred = None;
        let extremals = self.extremals.insert(Extremals::new());
        // (The minimum stays the one found: the same to rounding.)
        let _ = step1::min_time_all(&self.inner, &self.units, extremals, verify);
    }

    /// [`Plan::solve`] without the brake, for a state that may run onto its target
    /// ([`runs_onto_target`]), every candidate checked (the state is not inside the limits,
    /// which the candidates valid by construction assume); where a profile is found the
    /// plan drops its brake, otherwise it keeps it.
    #[cold]
    #[inline(never)]
    fn solve_unbraked(&mut self, all: bool) -> bool {
        let units = self.problem.units();
        let (inner, units) = match self.problem.capped_to_motion(&units) {
            Some(capped) => (capped, capped.units()),
            None => (self.problem, units),
        };
        let min = if all && self.moving_target() {
            let extremals = self.extremals.insert(Extremals::new());
            step1::min_time_all(&inner, &units, extremals, true)
        } else {
            step1::min_time(&inner, &units, true)
        };
        let Some(min) = min else {
            self.extremals = None;
            return false;
        };
        self.inner = inner;
        self.units = units;
        self.brake = None;
        self.t_brake = 0.0;
        self.min = min;
        self.t_min = min.duration();
        self.solved = true;
        // (Its own minimum lies below the horizon but for rounding.)
        self.horizon =
            unbraked_horizon(&self.problem).fmax(self.t_min * (1.0 + tolerance::SAME_DURATION));
        true
    }

    /// Writes the minimum profile (the brake, if any, then step 1's) to `out`; `false` if
    /// its deferred check fails (see `step1::Minimum::profile`).
    #[must_use]
    pub(super) fn min_profile(&self, out: &mut Profile) -> bool {
        if self.lower {
            return lower::min_profile(&self.problem, out);
        }
        if self.velocity {
            return velocity_min_profile(&self.problem, out);
        }
        after_brake(&self.problem, self.brake.as_ref(), out, |m| {
            self.min.profile(&self.inner, m)
        })
    }

    /// The profile of duration `t` of a plan that dropped its brake, written to `out`: an
    /// extremal one ([`Plan::extremal_at`]: its durations without the brake end at its
    /// last extremal or at its horizon, where a state replanned from a trajectory
    /// synchronized to that end lies), or below the horizon step 2's quick stages'; `false`
    /// where neither gives one.
    #[must_use]
    pub(super) fn unbraked_profile(&self, t: R, out: &mut Profile) -> bool {
        match self.extremal_at(t, out) {
            Some(built) => built,
            None => t <= self.horizon && self.fixed(t, Stages::Quick, out),
        }
    }

    /// The extremal profile (the minimum among them) of duration `t` to rounding, or just
    /// below `t` ([`Plan::near`]), written to `out`: `Some` of
    /// whether it was built (its deferred check may fail); `None` where no extremal lies
    /// there. Just above an extremal duration the step-2 equation has a near-double root
    /// that rounding can lift off zero, and that step 2 would search for at its full cost.
    fn extremal_at(&self, t: R, out: &mut Profile) -> Option<bool> {
        if same(t, self.t_min) {
            return Some(self.min_profile(out));
        }
        let (pr, brake) = (&self.problem, self.brake.as_ref());
        let extremal = |out: &mut Profile, d: R| {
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
            return Some(true);
        }
        if self.near(self.t_min, t) {
            return Some(self.min_profile(out));
        }
        if let Some(&d) = self
            .extremal_durations()
            .iter()
            .find(|&&d| self.near(self.t_brake + d, t))
            && extremal(out, d)
        {
            return Some(true);
        }
        None
    }

    /// The end of the inoperative interval that holds duration `t`, if one does.
    #[inline(never)]
    pub(super) fn blocked_until(&mut self, t: R) -> Option<R> {
        self.list_deferred(t);
        let ext = self.extremal_durations();
        let mut k = ext.len();
        while k >= 2 {
            let (Some(&l), Some(&r)) = (ext.get(k - 2), ext.get(k - 1)) else {
                break;
            };
            let (l, r) = (self.t_brake + l, self.t_brake + r);
            // Just above its lower end (`Plan::near`) the DOF takes that extremal profile
            // (`Plan::profile_of`): DOFs whose minima tie to rounding (a synchronized
            // motion replanned from its own last segments) keep their time.
            if t > l && t < r && !same(t, l) && !same(t, r) && !self.near(l, t) {
                return Some(r);
            }
            k -= 2;
        }
        None
    }

    /// Writes step 2's profile of duration `t` (after the brake, if any) to `out`; `false`
    /// if step 2 finds none. `stages` picks step 2's stages (`step2::fixed_duration`).
    #[inline(never)]
    /// (Not for a DOF under velocity control: see [`Plan::fixed_any`].)
    pub(super) fn fixed(&self, t: R, stages: Stages, out: &mut Profile) -> bool {
        after_brake(&self.problem, self.brake.as_ref(), out, |m| {
            step2::fixed_duration(&self.inner, &self.units, t - self.t_brake, stages, m)
        })
    }

    /// [`Plan::fixed`] for any DOF, under velocity control too (the others call `fixed` on
    /// unsolved DOFs or after the velocity branch of `profile_of`).
    pub(super) fn fixed_any(&self, t: R, stages: Stages, out: &mut Profile) -> bool {
        if self.lower {
            return lower::profile_of(&self.problem, t, self.cycle, out);
        }
        if self.velocity {
            return velocity_fixed(&self.problem, t, out);
        }
        self.fixed(t, stages, out)
    }

    /// Writes the profile of duration `t` (at least the minimum, outside the inoperative
    /// intervals) to `out`.
    pub(super) fn profile_of(&self, t: R, dof: usize, out: &mut Profile) -> Result<(), Fail> {
        if self.resting || self.own || self.early || same(t, self.t_min) {
            return self.min_profile(out).then_some(()).ok_or(Fail::Unverified);
        }
        if self.lower {
            return lower::profile_of(&self.problem, t, self.cycle, out)
                .then_some(())
                .ok_or(Fail::Error(Error::NoProfile { dof }));
        }
        if self.velocity {
            return velocity_profile_of(&self.problem, t, self.cycle, dof, out);
        }
        if let Some(built) = self.extremal_at(t, out) {
            return built.then_some(()).ok_or(Fail::Unverified);
        }
        // Without its brake the DOF takes no duration from `horizon` on; with it, it may:
        // the calculation runs again braked (the verified pass).
        if t > self.horizon {
            return Err(Fail::Unverified);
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
        // A target at rest can be reached early and held: the last resort just above the
        // minimum (see `tolerance::REST_PAD`).
        let d = self.t_min;
        if !self.moving_target() && d <= t && t - d <= tolerance::REST_PAD * t {
            if !self.min_profile(out) {
                return Err(Fail::Unverified);
            }
            out.append_rest(t - d);
            return Ok(());
        }
        Err(Fail::Error(Error::NoProfile { dof }))
    }
}

// A DOF under velocity control keeps no plan of its own in `Plan` (which every DOF's
// calculation copies and initializes): its closed forms are recomputed from the problem
// where they are asked for, a few square roots.

/// [`Plan::min_profile`] of a DOF under velocity control.
#[cold]
#[inline(never)]
fn velocity_min_profile(pr: &DofProblem, out: &mut Profile) -> bool {
    Velocity::new(pr).min_profile(out)
}

/// [`Plan::fixed`] of a DOF under velocity control.
#[cold]
#[inline(never)]
fn velocity_fixed(pr: &DofProblem, t: R, out: &mut Profile) -> bool {
    Velocity::new(pr).profile_of(t, out)
}

/// [`Plan::profile_of`] of a DOF under velocity control: its fixed-duration profile, or
/// just above its minimum or an end of its inoperative interval (where the quadratic's double root
/// can round off), the extremal profile, ending early within [`tolerance::near_below`].
#[cold]
#[inline(never)]
fn velocity_profile_of(
    pr: &DofProblem,
    t: R,
    cycle: R,
    dof: usize,
    out: &mut Profile,
) -> Result<(), Fail> {
    let v = Velocity::new(pr);
    if v.profile_of(t, out) {
        return Ok(());
    }
    let near = |d: R| tolerance::near_below(d, t, cycle);
    if near(v.t_min) && v.min_profile(out) {
        return Ok(());
    }
    // (Just above either end of the interval, where `Plan::blocked_until` lets it be.)
    if let Some((l, r)) = v.blocked
        && let Some(d) = [l, r].into_iter().find(|&d| near(d))
        && v.profile_of(d, out)
    {
        return Ok(());
    }
    Err(Fail::Error(Error::NoProfile { dof }))
}

/// Whether the state of `pr`, beyond the limits only by its braking velocity, may reach its
/// target without the brake (mirrored for a < 0): along any profile whose acceleration
/// keeps the sign of a0 > 0 the braking velocity v + a²/(2J) only grows (its rate is
/// a·(1 + j/J) ≥ 0), and where the acceleration reached zero it would be v, inside; so a
/// profile without the brake must end with an acceleration of that sign and a braking
/// velocity at least the state's: the remainder of a trajectory onto a moving target near
/// its velocity limit, replanned from a state on it, where braking first turns a short
/// rest into a loop. And it must end before the fastest fall of the acceleration,
/// a(t) ≥ a0 − J·t, would bring the velocity to the braking velocity beyond the limit
/// (t = a0/J), so within vmax·a0/J of the state; most states beyond fail there.
pub(super) fn runs_onto_target(pr: &DofProblem) -> bool {
    // (The signs first: most states fail there, before any division.)
    if !(pr.a0 * pr.af > 0.0) {
        return false;
    }
    let b = &pr.limits;
    let vt = tolerance::STATE_ON_LIMIT * (b.vmax - b.vmin);
    let at = tolerance::STATE_ON_LIMIT * (b.amax - b.amin);
    let within = pr.v0 <= b.vmax + vt
        && pr.v0 >= b.vmin - vt
        && pr.a0 <= b.amax + at
        && pr.a0 >= b.amin - at;
    if !within {
        return false;
    }
    let b0 = validate::braking_velocity(pr.v0, pr.a0, pr.jmax);
    let bf = validate::braking_velocity(pr.vf, pr.af, pr.jmax);
    let horizon = super::super::math::abs(pr.a0) / pr.jmax;
    let d = pr.pf - pr.p0;
    (pr.a0 > 0.0 && b0 > b.vmax && bf >= b0 - vt && d <= b.vmax * horizon)
        || (pr.a0 < 0.0 && b0 < b.vmin && bf <= b0 + vt && d >= b.vmin * horizon)
}

/// The time from which a state that [`runs_onto_target`] takes no profile without the
/// brake (mirrored for a0 < 0): before a0/J, since a(t) ≥ a0 − J·t would otherwise bring
/// the velocity to the braking velocity beyond the limit; and before the velocity gain
/// over a_lo, since the braking velocity never falls below b0 while v stays at most vmax,
/// so a(t)²/(2J) ≥ b0 − vmax throughout: a(t) ≥ a_lo = sqrt(2J·(b0 − vmax)).
fn unbraked_horizon(pr: &DofProblem) -> R {
    let b = &pr.limits;
    let b0 = validate::braking_velocity(pr.v0, pr.a0, pr.jmax);
    let (over, gain) = if pr.a0 > 0.0 {
        (b0 - b.vmax, pr.vf - pr.v0)
    } else {
        (b.vmin - b0, pr.v0 - pr.vf)
    };
    let a_lo = super::super::math::sqrt_pos(2.0 * pr.jmax * over);
    let by_gain = if a_lo > 0.0 { gain / a_lo } else { R::INFINITY };
    (super::super::math::abs(pr.a0) / pr.jmax).fmin(by_gain.fmax(0.0))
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
