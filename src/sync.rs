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
//! # Phase synchronization
//! When the displacement, current velocity and acceleration, and target velocity and
//! acceleration of every enabled DOF are the limiting DOF's scaled by one factor λᵢ per
//! DOF, the limiting DOF's profile scaled by λᵢ moves DOF i on the straight line; it is
//! used where it respects DOF i's limits (jerk, acceleration, velocity).

use crate::brake::{self, Brake};
use crate::error::Error;
use crate::input::{DurationDiscretization, Input, Synchronization};
use crate::math::abs;
use crate::profile::Profile;
use crate::step1::{self, DofProblem, Extremals};
use crate::step2;
use crate::tolerance;
use crate::trajectory::Trajectory;
use crate::validate;

/// One enabled DOF, planned: its problem, the intermediate motion the X.001–X.009 tree
/// placed first (if its state is beyond the limits), and step 1's results from there.
struct Plan {
    problem: DofProblem,
    inner: DofProblem,
    brake: Option<Brake>,
    t_brake: f64,
    min: Profile,
    extremals: Extremals,
    /// At rest on a target at rest: stays idle for any duration.
    resting: bool,
}

impl Plan {
    fn new(pr: &DofProblem, all: bool) -> Option<Self> {
        let (inner, brake) = if validate::state_inside(pr) {
            (*pr, None)
        } else {
            let br = brake::plan(pr.p0, pr.v0, pr.a0, &pr.bounds, pr.jmax);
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
        let mut extremals = Extremals::new();
        // A target at rest has no inoperative interval (the DOF can always come to rest on
        // it later: every duration from the minimum on is feasible), so its minimum alone
        // matters and the decisions of step 1 may end the search early.
        #[allow(clippy::float_cmp)] // exact zero: a target at rest
        let moving_target = pr.vf != 0.0 || pr.af != 0.0;
        let main = if all && moving_target {
            step1::min_time_all(&inner, &mut extremals)?
        } else {
            step1::min_time(&inner)?
        };
        #[allow(clippy::float_cmp)] // exact: a bit-identical state needs no motion
        let resting = brake.is_none()
            && pr.p0 == pr.pf
            && pr.v0 == 0.0
            && pr.a0 == 0.0
            && pr.vf == 0.0
            && pr.af == 0.0;
        let mut plan = Self {
            problem: *pr,
            inner,
            brake,
            t_brake,
            min: main,
            extremals,
            resting,
        };
        if plan.brake.is_some() {
            plan.min = plan.compose(&main);
        }
        Some(plan)
    }

    /// `main` (from the state after the brake) preceded by the brake.
    fn compose(&self, main: &Profile) -> Profile {
        let pr = &self.problem;
        match &self.brake {
            None => *main,
            Some(br) => Profile::compose(
                pr.p0,
                pr.v0,
                pr.a0,
                &br.segments,
                &br.pieces,
                main,
                &pr.bounds,
            ),
        }
    }

    /// The end of the inoperative interval that holds duration `t`, if one does.
    fn blocked_until(&self, t: f64) -> Option<f64> {
        let ext = self.extremals.durations();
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

    /// The profile of duration `t` (at least the minimum, outside the inoperative
    /// intervals).
    fn profile_of(&self, t: f64, dof: usize) -> Result<Profile, Error> {
        if self.resting {
            return Ok(self.min);
        }
        if same(t, self.min.duration()) {
            return Ok(self.min);
        }
        // The end of an inoperative interval: that extremal profile.
        if let Some(&d) = self
            .extremals
            .durations()
            .iter()
            .find(|&&d| same(t, self.t_brake + d))
            && let Some(p) = self.extremals.profile(&self.inner, d)
        {
            return Ok(self.compose(&p));
        }
        if let Some(p) = step2::fixed_duration(&self.inner, t - self.t_brake) {
            return Ok(self.compose(&p));
        }
        // Just above an extremal duration the step-2 equation has a near-double root that
        // rounding can lift off zero; the extremal profile itself ends within
        // [`tolerance::NEAR_DURATION`] of `t`.
        let near = |d: f64| d <= t && t - d <= tolerance::NEAR_DURATION * t;
        if near(self.min.duration()) {
            return Ok(self.min);
        }
        if let Some(&d) = self
            .extremals
            .durations()
            .iter()
            .find(|&&d| near(self.t_brake + d))
            && let Some(p) = self.extremals.profile(&self.inner, d)
        {
            return Ok(self.compose(&p));
        }
        // A target at rest can be reached early and held: the last resort just above the
        // minimum (see `tolerance::REST_PAD`).
        let pr = &self.problem;
        #[allow(clippy::float_cmp)] // exact: only a target exactly at rest can be held
        let at_rest = pr.vf == 0.0 && pr.af == 0.0;
        let d = self.min.duration();
        if at_rest && d <= t && t - d <= tolerance::REST_PAD * t {
            let mut p = self.min;
            p.append_rest(t - d);
            return Ok(p);
        }
        Err(Error::NoProfile { dof })
    }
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

/// Validates the input and calculates the trajectory of all DOFs.
pub(crate) fn calculate<const N: usize>(
    input: &Input<N>,
    cycle_time: f64,
) -> Result<Trajectory<N>, Error> {
    let min_duration = match input.minimum_duration {
        None => 0.0,
        Some(t) if (0.0..=tolerance::MAX_MAGNITUDE).contains(&t) => t,
        Some(_) => return Err(Error::InvalidMinimumDuration),
    };
    let sync = input.synchronization;
    let enabled = |i: usize| input.enabled.get(i).copied().unwrap_or(true);
    let discrete = input.duration_discretization == DurationDiscretization::Discrete;
    // The extremal profiles matter only where a DOF may have to take a duration other than
    // its minimum: several DOFs, a minimum duration, or whole cycles.
    let n_enabled = (0..N).filter(|&i| enabled(i)).count();
    let all = sync != Synchronization::None
        && (n_enabled > 1 || input.minimum_duration.is_some() || discrete);
    // Validation first, of every DOF, so that an error never depends on the solver.
    let mut problems: [Option<DofProblem>; N] = [None; N];
    let mut profiles = [Profile::idle(0.0, 0.0, 0.0); N];
    for (i, (slot, prof)) in problems.iter_mut().zip(profiles.iter_mut()).enumerate() {
        if enabled(i) {
            *slot = Some(validate::dof(input, i)?);
        } else {
            let (p, v, a) = validate::current_state(input, i)?;
            *prof = Profile::idle(p, v, a);
        }
    }
    let mut plans: [Option<Plan>; N] = [const { None }; N];
    let mut min_durations = [0.0; N];
    let mut lower = min_duration;
    let mut limiting = None;
    for (i, ((slot, pr), t_min)) in plans
        .iter_mut()
        .zip(problems.iter())
        .zip(min_durations.iter_mut())
        .enumerate()
    {
        let Some(pr) = pr else { continue };
        let plan = Plan::new(pr, all).ok_or(Error::NoProfile { dof: i })?;
        *t_min = plan.min.duration();
        if *t_min > lower {
            lower = *t_min;
            limiting = Some(i);
        }
        *slot = Some(plan);
    }
    let mut traj = Trajectory {
        profiles,
        duration: 0.0,
        min_durations,
        limiting_dof: limiting,
        phase_synchronized: false,
    };
    if sync == Synchronization::None {
        for (prof, plan) in traj.profiles.iter_mut().zip(plans.iter()) {
            if let Some(plan) = plan {
                *prof = plan.min;
                traj.duration = traj.duration.max(prof.duration());
            }
        }
        return Ok(traj);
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
    for _ in 0..N * step1::MAX_EXTREMALS {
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
    let slowest = plans
        .iter()
        .zip(min_durations.iter())
        .enumerate()
        .filter(|(_, (plan, _))| plan.is_some())
        .fold(
            None,
            |best: Option<(usize, f64)>, (i, (_, &ti))| match best {
                Some((_, tb)) if tb >= ti => best,
                _ => Some((i, ti)),
            },
        )
        .map(|(i, _)| i);
    if sync == Synchronization::Phase
        && let Some(k) = limiting.or(slowest)
        && let Some(lead) = plans.get(k).and_then(Option::as_ref)
        && let Ok(lead_profile) = lead.profile_of(t, k)
        && let Some(scaled) = phase(&plans, &traj.profiles, &lead_profile, lead)
    {
        traj.profiles = scaled;
        traj.phase_synchronized = true;
    } else {
        for (i, (prof, plan)) in traj.profiles.iter_mut().zip(plans.iter()).enumerate() {
            if let Some(plan) = plan {
                *prof = plan.profile_of(t, i)?;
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
    Ok(traj)
}

/// The phase-synchronized profiles: every enabled DOF's as the leading profile scaled, if
/// the boundary states are collinear and every scaled copy respects its DOF's limits.
fn phase<const N: usize>(
    plans: &[Option<Plan>; N],
    base: &[Profile; N],
    lead_profile: &Profile,
    lead: &Plan,
) -> Option<[Profile; N]> {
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
        let mut out = *base;
        for (prof, plan) in out.iter_mut().zip(plans.iter()) {
            if let Some(plan) = plan {
                *prof = plan.min;
            }
        }
        return Some(out);
    }
    let mut out = *base;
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
            return None;
        }
        if plan.resting {
            // λ = 0: it stays where it is, as its own (idle) profile.
            *prof = plan.min;
            continue;
        }
        let scaled = Profile::from_segments(
            p.p0,
            p.v0,
            p.a0,
            lead_profile
                .segments()
                .iter()
                .map(|s| (s.duration, lambda * s.jerk)),
            lead_profile.kind(),
            &p.bounds,
        );
        match scaled.end_error(p.pf, p.vf, p.af, &p.bounds) {
            Some(err) if err <= 1.0 => {
                let mut s = scaled;
                s.snap_end(p.pf, p.vf, p.af);
                *prof = s;
            }
            _ => return None,
        }
    }
    Some(out)
}
