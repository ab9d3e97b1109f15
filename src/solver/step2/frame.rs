//! The frame step 2 solves in: one DOF's problem normalized and oriented as step 1 has it
//! (`problem::Oriented`, J = 1), with the prescribed duration in the same units.

use super::super::R;
use super::super::math::abs;
use super::super::problem::{DofProblem, Oriented, Units};
use super::super::tolerance;
use crate::float::sealed::Elementary as _;

/// The problem in normalized units and one orientation, with the target duration.
#[derive(Clone, Copy, Debug)]
pub(super) struct Frame {
    /// The state, target and limits, normalized and oriented.
    pub(super) o: Oriented,
    /// The prescribed duration (normalized).
    pub(super) t: R,
}

impl Frame {
    /// The problem in step 1's normalized frame of orientation `up`, with the duration
    /// `t` \[s\].
    pub(super) fn new(pr: &DofProblem, u: &Units, up: bool, t: R) -> Self {
        Self {
            o: pr.oriented(u, up),
            t: t / u.t,
        }
    }

    /// The largest displacement residual (normalized) that a profile of this frame's
    /// duration can have and still pass the end check of its build
    /// (`Profile::end_error`), twice over (for the rounding between the two
    /// computations). On such a profile |v| ≤ V and |a| ≤ A (the limits, or the larger
    /// |v0|, |vf|, |a0|, |af|), so over its duration T the check's travel is at most
    /// T·(V + T·(A/2 + T/6)), its drift T·V and its positions' magnitude p_abs plus the
    /// travel; the position error it accepts is at most END_POSITION of the travel plus
    /// its floor (FLOOR_SHARE of the travel, or POSITION_ULPS of the positions, or
    /// DRIFT_ULPS of the drift).
    pub(super) fn tolerable(&self) -> R {
        let (o, t) = (&self.o, self.t);
        let v = o.vmax.fmax(-o.vmin).fmax(abs(o.v0)).fmax(abs(o.vf));
        let a = o.amax.fmax(-o.amin).fmax(abs(o.a0)).fmax(abs(o.af));
        let travel = t * (v + t * (0.5 * a + t * (1.0 / 6.0)));
        let floor = tolerance::FLOOR_SHARE * travel
            + tolerance::POSITION_ULPS * R::EPSILON * (o.p_abs + travel)
            + tolerance::DRIFT_ULPS * R::EPSILON * t * v;
        2.0 * (tolerance::END_POSITION * travel + floor)
    }
}
