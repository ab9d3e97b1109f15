//! Step 1 for one DOF: the time-optimal profile from a state inside the limits to a valid
//! target.
//!
//! # Method
//! Work in normalized units, in which the jerk limit and the acceleration scale of the
//! motion `a` are 1 (`a` the acceleration limit, or less where the velocity range caps the
//! usable acceleration; time unit `a/J`, velocity unit `a²/J`, position unit `a³/J²`), and in an
//! *orientation*: "up" as given, "down" with all signs mirrored (limits swapped), so that
//! one piece of code treats both directions.
//!
//! In an orientation, every time-optimal profile has the jerk pattern
//! (+J, 0, −J, 0, −J, 0, +J): an acceleration lobe up (a triangle, or a trapezoid held at
//! the maximum acceleration `A`), an optional plateau at the maximum velocity `V` (zero
//! acceleration), and a lobe down (held at the minimum acceleration `Am` if it reaches it)
//! ending on a +J ramp to the target acceleration. Pontryagin's principle allows at most
//! two jerk switches on unconstrained arcs; the holds and the plateau are the constrained
//! arcs. The plateau-free profiles split by whether the acceleration crosses zero between
//! the lobes (peak a1 ≥ 0 ≥ trough a2), and the equations they need:
//!
//! | profiles | free variable | equation |
//! |---|---|---|
//! | plateau (`…Zero…`) | none | closed form: both lobes are fixed by `V` |
//! | crossing (every family, held or not) | velocity vp at the crossing | D(vp) = d, monotone between closed-form turning points ([`crossing`]) |
//! | `PosTrapNegTri`, trough above zero | trough a2 | quartic in a2 |
//! | `PosTriNegTrap`, peak below zero | peak a1 | quartic in a1 |
//! | `PosTriNegTri`, no crossing | peak a1 | quartic in a1 (resultant) |
//! | corners | none | closed form: a ramp of zero length fixes one variable |
//!
//! A crossing profile is a rise to (vp, 0) and a fall from there, so one scalar equation in
//! vp covers every family at once; its displacement has a closed-form slope, and the
//! kinks where a ramp reaches its limit mark which family a root belongs to. The profiles
//! without a crossing exist only from a0 < 0 or towards af > 0 (in the orientation's
//! frame); for them the velocity equation, linear in the hold times and in the squares
//! of the acceleration levels, is eliminated, leaving one polynomial per family whose real
//! roots in the (narrow) interval the variable must lie in are the candidates. Each
//! candidate is integrated in real units, exactly as its profile would be built, and kept
//! if it ends on the target and stays inside the limits (`profile::check_segments`, which
//! stores no profile). The candidates that meet all of it by construction (the plateau
//! with a cruise of at least zero, a converged crossing root: `Trust::Exact`) skip that
//! integration in a calculation (`Best::defer`): their profile is checked where it is
//! built, and should that check fail, the calculation runs again with every candidate
//! checked (`sync::solve`). The shortest one wins, and is returned as its shape ([`Minimum`]),
//! built only where it is wanted (a synchronized DOF mostly takes a step-2 profile).
//!
//! # Selection
//! Two decisions are taken first. Where the motion runs forward at both ends of an
//! orientation (its fastest rise never runs backward, and it arrives forward, slowing
//! down) and the plateau profile fits, it is the optimum (`plateau_decides`, proven), and
//! nothing else is solved. Otherwise the displacement of the fastest motion to the target
//! velocity and acceleration (two ramps, no regard to position) decides the orientation
//! (`orientation_decides`: a larger displacement is up, a smaller one down; where the
//! durations from that motion's on have a gap, the same against the motions at the gap's
//! ends and bounds on the first stretch's displacements, `gap_decides`; argued by
//! continuity and Pontryagin's principle, and compared with the exhaustive search on 20
//! million random problems, 99.98 % of them decided; all 10,000 of the 1-DOF worst-case
//! set, 9,998 of the unseen one).
//! Every family is then solved in the orientation decided, or in both where none is
//! (the one towards the target first), the closed-form ones first (the plateau, and the
//! corners of the plateau-free families: a first or last ramp of zero length, not where
//! the orientation was decided without a gap, since the fastest motion is then the only
//! corner and misses), so that their durations are an early bound that spares the work on
//! longer candidates, then the quartic families, then the crossing; every valid candidate
//! competes. Work is skipped
//! where it provably cannot win: the velocity limit caps the peak and the trough (`Caps`),
//! which excludes the held lobes where they cannot fit and narrows the root intervals;
//! a candidate that fails a cheap normalized check (`plausible`) is not integrated in real
//! units; the `PosTrapNegTri` and `PosTriNegTrap` roots are searched only where the
//! family's duration, a convex quadratic in its variable, beats the best so far
//! (`Best::shorter_where`); the quartic families are not solved where their profiles are
//! too short to cover the displacement (`out_of_reach`: the velocity drifts by at most
//! A·T from either end); `roots.rs` proves most intervals root-free by a Taylor bound
//! before solving the quartic. The root pairs of a quartic family are polished and
//! checked shortest first, each only while it may still win (`Pairs`); a pair of `none`
//! whose trough's other sign is the one that lands on the target is that sign's root and
//! is not polished (`tolerance::SIGN_DOUBT`, `tolerance::SIGN_SEPARATION`). The crossing
//! equation is sampled only at its ends and turning points (it is continuously
//! differentiable across the kinks where a ramp reaches its limit), and a sign change is
//! refined only where the profile at its lower end may still win (the durations grow with
//! vp). For synchronization
//! (`min_time_all`) nothing is pruned: every valid candidate's duration is wanted. If no candidate meets the end
//! tolerances, the nearest within `tolerance::LAST_RESORT` of them is returned. A broader
//! decision that was tried (a valid plateau profile excludes the plateau-free families of
//! its orientation) is false where the acceleration of the faster profile never changes
//! sign; see `tests/data/regressions_1dof.csv`, `found_slow_brake_on_both_limits_*`.

mod corners;
mod crossing;
mod decide;
mod estimate;
mod extremals;
mod free_lobes;
mod held_lobe;
mod polish;
mod prune;
mod select;
mod shape;
#[cfg(test)]
mod tests;

pub(crate) use estimate::{Bracket, estimate, refine};
pub(crate) use extremals::Extremals;
pub(crate) use select::Minimum;

use self::corners::{coast, corners, loop_back};
use self::crossing::{Sample, crossing, plateau, sample};
use self::decide::{orientation_decides, plateau_decides};
use self::free_lobes::none;
use self::held_lobe::held_lobe;
use self::prune::caps;
use self::select::{Best, Trust};
use crate::problem::{DofProblem, Units};

/// The time-optimal profile of one DOF whose state is inside the limits; `None` if no
/// candidate passed the checks (a numerical failure).
#[must_use]
pub(crate) fn min_time(pr: &DofProblem, units: &Units, verify: bool) -> Option<Minimum> {
    solve(pr, units, true, None, !verify)
}

/// The time-optimal profile, and in `all` every extremal profile (all families solved):
/// what time synchronization needs to know the durations a DOF cannot take.
#[must_use]
pub(crate) fn min_time_all(
    pr: &DofProblem,
    units: &Units,
    all: &mut Extremals,
    verify: bool,
) -> Option<Minimum> {
    solve(pr, units, false, Some(all), !verify)
}

/// The solver; without `decide`, every family runs even where a decision would end the
/// search (the tests compare both).
pub(super) fn solve(
    pr: &DofProblem,
    units: &Units,
    decide: bool,
    mut all: Option<&mut Extremals>,
    defer: bool,
) -> Option<Minimum> {
    // Exactly at the target: no motion.
    #[allow(clippy::float_cmp)] // exact: only a bit-identical state needs no motion
    let at_target = pr.p0 == pr.pf && pr.v0 == pr.vf && pr.a0 == pr.af;
    if at_target {
        match all.as_deref_mut() {
            // At rest on a resting target every duration is feasible.
            None => return Some(Minimum::IDLE),
            Some(_) if pr.vf == 0.0 && pr.af == 0.0 => return Some(Minimum::IDLE),
            // A moving target: later arrivals need a loop away and back, whose durations
            // the families give.
            Some(a) => a.insert(0.0, true, [0.0; 7]),
        }
    }
    let units = *units;
    let mut best = Best {
        problem: pr,
        units,
        precise: None,
        loose: None,
        rescue: None,
        all,
        defer,
    };
    let orient = [pr.oriented(&units, true), pr.oriented(&units, false)];
    // Decision: the orientation (`orientation_decides`); the other one is not solved, not
    // even its plateau.
    let (only, cornerless) = if decide {
        orientation_decides(&orient[0], &orient[1])
    } else {
        (None, false)
    };
    // Decision: the closed-form plateau profile, in each orientation. Where it fits and
    // `plateau_decides`, it is optimal and the search ends; otherwise it is one candidate
    // among all, and an early bound on the others.
    // The crossing profile at vp = V of each orientation: the plateau's ramps, and the
    // upper end of `crossing`'s range.
    let mut tops = [Sample::NONE; 2];
    for (o, top) in orient.iter().zip(tops.iter_mut()) {
        if only.is_some_and(|up| up != o.up) {
            continue;
        }
        *top = sample(o, o.vmax);
        // (No normalized pre-check: the plateau meets the limits and the end velocity and
        // acceleration by construction, and its cruise time is the displacement's.)
        // (Exact where its cruise time comes out at least zero: the displacement is then
        // met by construction.)
        let t = plateau(top);
        let trust = if t[3] >= 0.0 {
            Trust::Exact
        } else {
            Trust::Valid
        };
        let exact = best.offer_checked(o, t, trust);
        if decide && exact && plateau_decides(o) {
            return best.winner();
        }
    }
    // The orientation towards the target first: its candidates are mostly the shorter,
    // and bound the other's (on the 100 slowest 1-DOF inputs 5 % fewer instructions).
    let ([o_up, o_down], [top_up, top_down]) = (&orient, &tops);
    let (first, second) = if pr.pf >= pr.p0 {
        ((o_up, top_up), (o_down, top_down))
    } else {
        ((o_down, top_down), (o_up, top_up))
    };
    for (o, top) in [first, second] {
        if only.is_some_and(|up| up != o.up) {
            continue;
        }
        if at_target {
            loop_back(o, &mut best);
        }
        coast(o, &mut best);
        if !cornerless {
            corners(o, &mut best);
        }
        // The profiles without a crossing exist only from a0 < 0 or towards af > 0. They
        // come before the crossing's: where one of them wins, mostly by far (seen: a
        // crossing root 3.4 times longer), its duration spares the refinement of the
        // crossing's brackets; the two slowest 1-DOF inputs take 11 % and 16 % fewer
        // instructions, the mean 0.2 %.
        if o.a0 < 0.0 || o.af > 0.0 {
            let caps = caps(o);
            held_lobe(o, &caps, &mut best, false);
            held_lobe(o, &caps, &mut best, true);
            none(o, &caps, &mut best, decide);
        }
        crossing(o, top, &mut best);
    }
    if at_target {
        return Some(Minimum::IDLE);
    }
    best.winner()
}
