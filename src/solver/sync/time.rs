//! The synchronization time of one round: the largest minimum among the DOFs step 1 has
//! solved, or `minimum_duration` where that is larger, rounded up to whole cycles if asked,
//! then moved to the end of any inoperative interval that holds it, until none does.
//!
//! A DOF's inoperative intervals lie between its sorted extremal durations, read from the
//! top (`Plan::blocked_until`): [tn−1, ∞) is feasible, (tn−2, tn−1) is not, and so on
//! downward. Each pass of the loop moves the time past at least one interval, of at most
//! `MAX_EXTREMALS / 2` per DOF, so `N·MAX_EXTREMALS` passes bound it.

use super::super::Profile;
use super::super::R;
use super::super::step2::Stages;
use super::super::tolerance;
use super::plan::Plan;
use super::{Pass, same};
use crate::bounds::MAX_EXTREMALS;
use crate::float::sealed::Elementary as _;

/// The lower bound of the synchronization time that the solved DOFs set.
pub(super) struct Lower {
    /// The largest minimum, or the minimum duration where that is larger.
    pub(super) t: R,
    /// The DOF whose minimum it is (`None` where the minimum duration is larger).
    pub(super) limiting: Option<usize>,
    /// Whether some enabled DOF is not solved yet.
    pub(super) unsolved: bool,
}

/// The lower bound from the minima known so far, which are also written to
/// `min_durations` (0 for a disabled DOF, `None` for one that step 1 has not solved).
pub(super) fn largest_minimum<const N: usize>(
    plans: &[Option<Plan>; N],
    min_duration: R,
    min_durations: &mut [Option<R>; N],
) -> Lower {
    let mut lower = Lower {
        t: min_duration,
        limiting: None,
        unsolved: false,
    };
    for (i, (plan, t_min)) in plans.iter().zip(min_durations.iter_mut()).enumerate() {
        *t_min = match plan {
            None => Some(0.0),
            Some(p) if p.solved => Some(p.t_min),
            Some(_) => None,
        };
        match plan {
            Some(p) if p.solved && !p.own && p.t_min > lower.t => {
                lower.t = p.t_min;
                lower.limiting = Some(i);
            }
            Some(p) if !p.solved => lower.unsolved = true,
            _ => {}
        }
    }
    lower
}

/// The synchronization time from the lower bound `t` that DOF `limiting` sets, and the DOF
/// that sets the time in the end (`None` where the rounding to whole cycles moved it).
///
/// The intervals read from the sorted extremal durations are only presumed inoperative:
/// one extremal missed, or two merged, flips the pairing below it, and a feasible interval
/// reads as inoperative (seen from a state cruising on the velocity limit to a target
/// cruising there: everything from the minimum to the dip to rest and back, where only a
/// sliver next to that dip is). So where the time is stretched (a minimum duration or
/// whole cycles), a DOF moves it only where step 2's quick stages find no profile of it
/// either (written to its slot of `scratch`, which the fill overwrites). Elsewhere the
/// intervals are taken as read: a false one there is a known limit.
pub(super) fn sync_time<const N: usize>(
    pass: &Pass,
    plans: &mut [Option<Plan>; N],
    mut t: R,
    mut limiting: Option<usize>,
    scratch: &mut [Profile; N],
) -> (R, Option<usize>) {
    let (discrete, dt) = (pass.discrete, pass.cycle_time);
    if discrete {
        let r = whole_cycles(t, dt);
        if !same(r, t) {
            limiting = None;
        }
        t = r;
    }
    let mut tally = crate::stats::Tally::new(crate::stats::Loop::SyncPasses);
    // Step 2 is asked only where the time is stretched, by a minimum duration or whole
    // cycles (the false intervals seen all lay there); elsewhere its failures on the
    // genuine intervals of moving targets cost a third more at the p99 of 3 DOFs.
    let ask = discrete || pass.min_duration > 0.0;
    for _ in 0..N * MAX_EXTREMALS {
        tally.tick();
        let mut moved = false;
        for (i, (plan, out)) in plans.iter_mut().zip(scratch.iter_mut()).enumerate() {
            if let Some(p) = plan
                && let Some(r) = p.blocked_until(t)
                && !(ask && p.fixed_any(t, Stages::Quick, out))
            {
                t = if discrete { whole_cycles(r, dt) } else { r };
                limiting = Some(i);
                moved = true;
            }
        }
        if !moved {
            break;
        }
    }
    (t, limiting)
}

/// Rounds `t` up to whole cycles of `dt` (a duration within rounding of a whole number of
/// cycles stays there).
fn whole_cycles(t: R, dt: R) -> R {
    let n = super::super::math::ceil(t / dt).fmax(0.0);
    // One cycle less only where `t` exceeds it by rounding (of the division), a tiny
    // fraction of a cycle: the result is never shorter than `t` by more than that.
    if n >= 1.0 && t - (n - 1.0) * dt <= tolerance::SAME_DURATION * dt {
        (n - 1.0) * dt
    } else {
        n * dt
    }
}
