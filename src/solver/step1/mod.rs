//! Step 1 for one DOF: the time-optimal profile from a state inside the limits to a valid
//! target, and (for synchronization) every extremal profile, whose durations bound the
//! intervals of durations the DOF cannot take.
//!
//! # Method
//! The problem is solved normalized and in an orientation ([`super::problem`]): jerk 1,
//! "up" as given or "down" mirrored. In an orientation every time-optimal profile has the
//! jerk pattern (+J, 0, −J, 0, −J, 0, +J) (`shape.rs`): an acceleration lobe up (a
//! triangle, or a trapezoid held at the maximum acceleration A), an optional plateau at
//! the maximum velocity V, and a lobe down (held at the minimum acceleration Am if it
//! reaches it) ending on a +J ramp to the target acceleration. Pontryagin's principle
//! allows at most two jerk switches on unconstrained arcs; the holds and the plateau are
//! the constrained arcs. The plateau-free profiles split by whether the acceleration
//! crosses zero between the lobes (peak a1 ≥ 0 ≥ trough a2):
//!
//! | profiles | free variable | equation |
//! |---|---|---|
//! | plateau (`…Zero…`) | none | closed form: both lobes are fixed by V |
//! | crossing (every family, held or not) | velocity vp at the crossing | D(vp) = d, monotone between closed-form turning points |
//! | `PosTrapNegTri`, trough above zero; `PosTriNegTrap`, peak below zero | the free lobe's level | quartic |
//! | `PosTriNegTri`, no crossing | peak a1 | quartic (resultant), or D monotone on pieces |
//! | corners, coast, loop back | none | closed form: a ramp of zero length fixes a variable |
//!
//! Which function produces each [`crate::ProfileKind`] (the `Neg…` kinds are the same
//! functions in the down orientation; the kinds with two lobes of one sign are step 2's):
//!
//! | kind | function | file |
//! |---|---|---|
//! | `Idle` | [`solve`] (the state exactly on the target) | `mod.rs` |
//! | `PosTriZeroNegTri`, `PosTrapZeroNegTri`, `PosTriZeroNegTrap`, `PosTrapZeroNegTrap` | `plateau` | `crossing.rs` |
//! | `PosTriNegTri`, `PosTrapNegTri`, `PosTriNegTrap`, `PosTrapNegTrap` crossing zero | `crossing` | `crossing.rs` |
//! | `PosTrapNegTri` with its trough above zero | `held_lobe(…, false)` | `held_lobe.rs` |
//! | `PosTriNegTrap` with its peak below zero | `held_lobe(…, true)`, the time reversal of the above | `held_lobe.rs` |
//! | `PosTriNegTri` without a crossing | `free_lobes`, `free_lobes_monotone` | `free_lobes.rs` |
//! | plateau-free kinds with a first or last ramp of zero length | `corners` | `corners.rs` |
//! | `PosTriNegTri` with one lobe of zero length (two ramps) | `two_ramps` | `corners.rs` |
//! | `PosTriZeroNegTri` with every ramp of zero length | `coast` | `corners.rs` |
//! | `PosTriNegTri` leaving a moving target and returning to it | `loop_back` | `corners.rs` |
//!
//! Every candidate is offered to the selection (`select.rs`): integrated in real units
//! exactly as its profile would be built and kept if it ends on the target inside the
//! limits (or, where it meets all of that by construction, checked when built), the
//! shortest winning. The winner is returned as its shape ([`Minimum`]), built only where it
//! is output.
//!
//! # Kröger's decision trees and this selection
//! Kröger's step 1 picks the family of the minimum-time profile with decision tree 1A, a
//! sequence of comparisons of the target with the positions of boundary profiles, and the
//! ends of an inoperative interval with trees 1B and 1C. Here:
//! * the tree's first question, which way the motion must run, is
//!   `decide::orientation_decides`: the displacement of the fastest motion to the target
//!   velocity and acceleration against the target's (with `decide::gap_decides` where the
//!   feasible durations from that motion on have a gap), proven by continuity and
//!   Pontryagin's principle, and compared with the exhaustive search in the test
//!   `orientation_decision_is_exact`; undecided, both orientations are solved;
//! * the question whether the velocity-plateau profile is the answer is
//!   `decide::plateau_decides`, proven where the motion runs forward at both ends;
//! * a target one ramp away ends the search at that ramp (`corners::one_ramp`): no
//!   profile changes the acceleration from a0 to af faster than at full jerk (so the
//!   ramp wins even where it only meets the end tolerances, `select::Best::proven`);
//! * the deeper questions, which lobe is a triangle and which is held, are no decisions:
//!   the crossing equation covers every such family at once (its kinks, where a ramp
//!   reaches its limit, tell the family of a root), and the quartic families are solved
//!   on the narrow intervals their constraints leave, shortest first, each only while it
//!   may still win;
//! * trees 1B and 1C are replaced by collecting every valid extremal profile
//!   ([`min_time_all`], [`Extremals`]); synchronization reads the inoperative intervals
//!   from their sorted durations. A DOF one ramp from its target that may set the time
//!   ends the search at the ramp before any is collected ([`min_time_all_or_decided`]),
//!   and lists them only if a longer duration is asked of it.
//!
//! # Work skipped where it cannot win
//! The closed-form candidates come first (the plateau, the corners), so their durations
//! bound the rest. The velocity limit caps the peak and the trough (`prune::Caps`); the
//! quartic families are not solved where their profiles are too short to cover the
//! displacement (`prune::out_of_reach`) or where their duration, a convex quadratic in
//! their variable, cannot beat the best so far (`Best::shorter_where`); a candidate that
//! fails a cheap normalized check (`select::plausible`) is not integrated in real units;
//! root pairs are polished only while they may still win (`polish::Pairs`). For
//! synchronization ([`min_time_all`]) nothing is pruned. If no candidate meets the end
//! tolerances, the nearest within `tolerance::LAST_RESORT` of them is returned. A broader
//! decision once tried (a valid plateau profile excludes the plateau-free families of its
//! orientation) is false where the acceleration of the faster profile never changes sign;
//! see `tests/data/regressions_1dof.csv`, `found_slow_brake_on_both_limits_*`.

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

use self::corners::{coast, corners, loop_back, one_ramp, ramp_alone, two_ramps};
use self::crossing::{Sample, crossing, plateau, sample};
use self::decide::{orientation_decides, plateau_decides};
use self::free_lobes::free_lobes;
use self::held_lobe::held_lobe;
use self::prune::caps;
use self::select::{Best, Trust};
use super::R;
use super::problem::{DofProblem, Oriented, Units};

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

/// [`min_time_all`], but ending where a decision proves a minimum of at least `floor`
/// \[s\] (a target one ramp away) with the extremals only begun:
/// `Some((min, true))` then, and `all` is to be listed again by [`min_time_all`] if it is
/// needed (a DOF that sets the synchronization time, or ties with it, needs none; one
/// whose minimum lies below `floor`, the longest minimum so far, does).
#[must_use]
pub(crate) fn min_time_all_or_decided(
    pr: &DofProblem,
    units: &Units,
    all: &mut Extremals,
    verify: bool,
    floor: R,
) -> Option<(Minimum, bool)> {
    let mut decided = (floor, false);
    let min = run(pr, units, false, Some(all), !verify, Some(&mut decided))?;
    Some((min, decided.1))
}

/// The solver; without `decide`, every family runs even where a decision would end the
/// search (the tests compare both).
pub(super) fn solve(
    pr: &DofProblem,
    units: &Units,
    decide: bool,
    all: Option<&mut Extremals>,
    defer: bool,
) -> Option<Minimum> {
    run(pr, units, decide, all, defer, None)
}

/// [`solve`]; with `decided` (a floor \[s\] and a flag), collecting extremals, the search
/// ends at a decision that proves a minimum of at least the floor, and sets the flag.
fn run(
    pr: &DofProblem,
    units: &Units,
    decide: bool,
    mut all: Option<&mut Extremals>,
    defer: bool,
    mut decided: Option<&mut (R, bool)>,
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
        proven: None,
        all,
        defer,
    };
    let orient = [pr.oriented(&units, true), pr.oriented(&units, false)];
    // Decision: a target one ramp away is reached fastest by that ramp, before any other
    // decision (the plateau's fails there: from a state a rounding below the acceleration
    // limit, onto a target on it, the plateau profile was taken for 40 s against a ramp
    // of 2.8e-8 s). Where synchronization may not need the extremals, a ramp that may set
    // the time (at least the floor) ends the search before any extremal is listed.
    // (Either orientation holds the same ramp: the first is enough.)
    let floor = match decided.as_deref() {
        Some(d) => Some(d.0),
        None if decide && best.all.is_none() => Some(0.0),
        None => None,
    };
    if let Some(floor) = floor
        && ramp_alone(&orient[0], &mut best, floor)
        && best.minimum_at_least(floor)
    {
        if let Some(d) = decided.as_mut() {
            d.1 = true;
        }
        return best.winner();
    }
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
    // and bound the other's.
    let ([o_up, o_down], [top_up, top_down]) = (&orient, &tops);
    let (first, second) = if pr.pf >= pr.p0 {
        ((o_up, top_up), (o_down, top_down))
    } else {
        ((o_down, top_down), (o_up, top_up))
    };
    // The two-ramp profiles are the same motions in either orientation: offered in the
    // first searched, before any family that holds them as a corner.
    let mut two = true;
    for (o, top) in [first, second] {
        if only.is_some_and(|up| up != o.up) {
            continue;
        }
        if families(o, top, &mut best, at_target, cornerless, decide, two) {
            return best.winner();
        }
        two = false;
    }
    if at_target {
        return Some(Minimum::IDLE);
    }
    best.winner()
}

/// Every family of orientation `o` but the plateau (whose ramps `top` holds), offered to
/// `best`: the closed-form edges first (the loop back where the state lies `at_target`,
/// the coast, the ramp, the two ramps where `two`, the corners unless the orientation was
/// decided `cornerless`), then the quartic families, then the crossing. Returns whether
/// the search ended early, on a target one ramp away (a decision).
fn families(
    o: &Oriented,
    top: &Sample,
    best: &mut Best<'_>,
    at_target: bool,
    cornerless: bool,
    decide: bool,
    two: bool,
) -> bool {
    if at_target {
        loop_back(o, best);
    }
    coast(o, best);
    // Decision: a target one ramp away. That ramp, where it meets the target, is the
    // minimum (`one_ramp`), in either orientation.
    if one_ramp(o, best) && decide && best.all.is_none() {
        return true;
    }
    if two {
        two_ramps(o, best);
    }
    if !cornerless {
        corners(o, best);
    }
    // The profiles without a crossing exist only from a0 < 0 or towards af > 0. They
    // come before the crossing's: where one of them wins, mostly by far, its duration
    // spares the refinement of the crossing's brackets.
    if o.a0 < 0.0 || o.af > 0.0 {
        let caps = caps(o);
        held_lobe(o, &caps, best, false);
        held_lobe(o, &caps, best, true);
        free_lobes(o, &caps, best, decide);
    }
    crossing(o, top, best);
    false
}
