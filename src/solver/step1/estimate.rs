//! A cheap estimate of a DOF's minimum duration, for synchronization to rank the DOFs by
//! before it solves any, and its refinement for the DOFs that may set the time.

use super::super::R;
use super::super::math::abs;
use super::super::problem::{DofProblem, Units};
use super::super::tolerance;
use super::crossing::{crossing_low, fit_below, plateau, sample};
use crate::float::sealed::Elementary as _;

/// A cheap estimate of the minimum duration \[s\] of problem `pr` (normalized by
/// `units`), or `None` where neither orientation has a crossing range, for
/// synchronization to rank the DOFs by (`sync`) before it solves any. It takes the first
/// orientation whose crossing equation D(vp) = d ([`crossing`](super::crossing::crossing)) has its root in the range
/// [lo, V] (D(lo) ≤ d): the plateau profile where D(V) ≤ d, else the crossing profile one
/// Newton step from the root of a quadratic that has D's value and slope at V and its
/// value at lo (D is convex for vp ≥ 0, so the quadratic is close; the lower end has no
/// finite slope where a ramp vanishes there), unless that step would be below
/// [`tolerance::ESTIMATE_STEP`]. That crossing profile is left to [`refine`], which
/// synchronization calls only for a DOF that may set the time: until then the estimate is
/// the duration of the crossing profile at vp = V, which bounds it (the durations grow
/// with vp). Where no orientation has the root in range (D(lo) > d in
/// each), the longest of the profiles at vp = lo. It is no bound: the true minimum may be
/// another family's, or the other orientation's, shorter or longer; where the estimate
/// misranks DOFs, synchronization finds out and solves more of them.
#[inline(never)]
pub(crate) fn estimate(pr: &DofProblem, units: &Units) -> Option<Estimate> {
    // The longest of the crossing profiles at the lower ends of their ranges, in the
    // orientations whose root lies below the range (see below).
    let mut longest_bottom = None;
    for up in [true, false] {
        let o = pr.oriented(units, up);
        let (v, lo) = (o.vmax, crossing_low(&o));
        if !(lo <= v) {
            continue;
        }
        let bottom = sample(&o, lo);
        if bottom.r > 0.0 {
            let t = bottom.t.iter().sum::<R>() * units.t;
            longest_bottom = Some(longest_bottom.map_or(t, |l: R| l.fmax(t)));
            continue;
        }
        let top = sample(&o, v);
        if top.r <= 0.0 {
            return Some(Estimate {
                value: plateau(&top).iter().sum::<R>() * units.t,
                refine: None,
            });
        }
        // The crossing profile: at most the top sample's duration (the durations grow
        // with vp), until refined.
        return Some(Estimate {
            value: top.t.iter().sum::<R>() * units.t,
            refine: Some(Bracket {
                up,
                lo,
                bottom_r: bottom.r,
                top_r: top.r,
                top_slope: top.slope,
            }),
        });
    }
    // No root in range: the minimum is a profile without a crossing (from a0 < 0 or
    // towards af > 0), and the lowest crossing profiles, which travel too far, bound it
    // (observed, not proven). Where it bounds, it ranks the DOF as slow as it is at most,
    // and cannot hide the DOF that sets the time.
    longest_bottom.map(|t| Estimate {
        value: t,
        refine: None,
    })
}

/// An estimate of a minimum duration ([`estimate`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Estimate {
    /// The estimate \[s\]; where `refine` is given, an upper bound on the refined one.
    pub(crate) value: R,
    /// The crossing root's bracket, where the estimate is a crossing profile still to be
    /// located ([`refine`]).
    pub(crate) refine: Option<Bracket>,
}

/// The bracket [lo, V] of a crossing root in one orientation, with the residuals of its
/// ends and the slope at V, for [`refine`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bracket {
    pub(super) up: bool,
    pub(super) lo: R,
    pub(super) bottom_r: R,
    pub(super) top_r: R,
    pub(super) top_slope: R,
}

/// The crossing estimate \[s\] of problem `pr` (normalized by `units`) from its bracket
/// `b` ([`estimate`]): the crossing profile one Newton step from the root of the quadratic
/// that has D's value and slope at V and its value at lo, unless that step would be below
/// [`tolerance::ESTIMATE_STEP`].
pub(crate) fn refine(pr: &DofProblem, units: &Units, b: &Bracket) -> R {
    let o = pr.oriented(units, b.up);
    let (v, lo) = (o.vmax, b.lo);
    // The quadratic r + s·(x − V) + c·(x − V)² through (lo, D(lo) − d); its root
    // V − y in [lo, V] (the stable form, no division by c).
    let w = v - lo;
    let y = fit_below(b.top_r, b.top_slope, b.bottom_r, w).fmin(w);
    let s = sample(&o, v - y);
    let step = s.r / s.slope;
    if abs(step) <= tolerance::ESTIMATE_STEP * abs(s.vp) {
        return s.t.iter().sum::<R>() * units.t;
    }
    // (Not `clamp`: its assertion that lo ≤ v would be a panic path.)
    let vp = (s.vp - step).fmax(lo).fmin(v);
    sample(&o, vp).t.iter().sum::<R>() * units.t
}
