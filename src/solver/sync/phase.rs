//! Phase synchronization: when the displacement, current velocity and acceleration, and
//! target velocity and acceleration of every enabled DOF are the leading DOF's scaled by
//! one factor λᵢ per DOF, the leading DOF's profile scaled by λᵢ moves DOF i on the
//! straight line; it is used where it respects DOF i's limits (jerk, acceleration,
//! velocity) and ends on its target.

use super::super::Profile;
use super::super::R;
use super::super::math::abs;
use super::super::problem::DofProblem;
use super::super::tolerance;
use super::plan::Plan;

/// The leading DOF of a phase-synchronized motion: the limiting one, or (where the minimum
/// duration or the cycle rounding set the time) the slowest of those whose minimum
/// `min_durations` holds.
pub(super) fn lead_dof<const N: usize>(
    plans: &[Option<Plan>; N],
    min_durations: &[Option<R>; N],
    limiting: Option<usize>,
) -> Option<usize> {
    limiting.or_else(|| {
        min_durations
            .iter()
            .zip(plans.iter())
            .enumerate()
            .filter_map(|(i, (t, plan))| plan.as_ref().filter(|p| !p.own).and(t.map(|t| (i, t))))
            .fold(None, |best: Option<(usize, R)>, (i, ti)| match best {
                Some((_, tb)) if tb >= ti => best,
                _ => Some((i, ti)),
            })
            .map(|(i, _)| i)
    })
}

/// The boundary vector of a DOF problem: displacement, current velocity and acceleration,
/// target velocity and acceleration.
fn boundary(p: &DofProblem) -> [R; 5] {
    [p.pf - p.p0, p.v0, p.a0, p.vf, p.af]
}

/// [`phase`], led by DOF `k`'s profile of duration `t`: `false` also where it has none.
#[inline(never)]
pub(super) fn phase_led_by<const N: usize>(
    plans: &[Option<Plan>; N],
    out: &mut [Profile; N],
    t: R,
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
    let lead_vec = boundary(l);
    // The factor from the leading DOF's largest component; between a DOF under velocity
    // control and another, positions are free and the displacement takes no part (from 1).
    let largest = |from: usize| {
        lead_vec
            .iter()
            .enumerate()
            .skip(from)
            .fold(
                (from, 0.0),
                |(k, m), (i, &x)| {
                    if abs(x) > m { (i, abs(x)) } else { (k, m) }
                },
            )
            .0
    };
    let (kmax, kmax_free) = (largest(0), largest(1));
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
        if plan.own {
            // Not synchronized: its own minimum, off the line.
            if !plan.min_profile(prof) {
                return false;
            }
            continue;
        }
        let p = &plan.problem;
        let vec = boundary(p);
        let free = p.velocity() || l.velocity();
        let k = if free { kmax_free } else { kmax };
        let lead_k = lead_vec.get(k).copied().unwrap_or(0.0);
        let lambda = if abs(lead_k) > 0.0 {
            vec.get(k).copied().unwrap_or(0.0) / lead_k
        } else {
            0.0
        };
        // The displacement carries the rounding of the positions it is the difference of.
        let rounding = [
            4.0 * R::EPSILON * (abs(p.p0) + abs(p.pf) + abs(lambda) * (abs(l.p0) + abs(l.pf))),
            0.0,
            0.0,
            0.0,
            0.0,
        ];
        let collinear = vec
            .iter()
            .zip(lead_vec.iter())
            .zip(rounding)
            .enumerate()
            .all(|(i, ((&x, &y), r))| {
                (free && i == 0)
                    || abs(x - lambda * y) <= tolerance::COLLINEAR * (abs(x) + abs(lambda * y)) + r
            });
        if !collinear || abs(lambda) * lead.problem.jmax > p.jmax * (1.0 + tolerance::LIMIT) {
            return false;
        }
        if core::ptr::eq(plan, lead) {
            // The leading DOF keeps its own profile, with the brake's pieces and their
            // right to start beyond the limits (a copy is checked as a motion inside them).
            *prof = *lead_profile;
            continue;
        }
        if plan.resting {
            // λ = 0: it stays where it is, as its own (idle) profile.
            if !plan.min_profile(prof) {
                return false;
            }
            continue;
        }
        if lead.lower {
            // (Its pieces carry the jumps in their start states: scaled as values.)
            if !super::super::lower::scaled(lead_profile, l, lambda, p, prof) {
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
        // A copy of the leading DOF's brake is this DOF's brake (its state lies beyond its
        // limits by the same factor): the pieces go with it, so that the profile says where
        // the motion inside the limits begins.
        prof.intermediate = lead_profile.intermediate;
        prof.n_intermediate = lead_profile.n_intermediate;
        if p.velocity() {
            if !super::super::velocity::end_ok(prof, p.vf, p.af, &p.limits, p.v0) {
                return false;
            }
            continue;
        }
        match prof.end_error(p.pf, p.vf, p.af, &p.limits) {
            Some(err) if err <= 1.0 => prof.snap_end(p.pf, p.vf, p.af),
            _ => return false,
        }
    }
    true
}
