//! The seven-segment shape every step-1 profile has in its orientation: jerk
//! (+J, 0, −J, 0, −J, 0, +J), segment 1 the hold at the maximum acceleration, 3 the
//! velocity plateau, 5 the hold at the minimum acceleration. A shape is kept as its
//! normalized durations; here it is taken to real units, built into a `Profile`, or checked
//! without storing one.

use super::super::Profile;
use super::super::R;
use super::super::problem::{DofProblem, Units};
use crate::profile::ProfileKind;

/// Jerk pattern of the seven segments, in units of the oriented jerk.
pub(super) const PATTERN: [R; 7] = [1.0, 0.0, -1.0, 0.0, -1.0, 0.0, 1.0];

/// Which plateaus a family has (for the name), by segment index 1 (acc0), 3 (vel), 5 (acc1).
pub(super) fn kind_of(up: bool, t: &[R; 7]) -> ProfileKind {
    ProfileKind::from_shape(up, t[1] > 0.0, t[3] > 0.0, t[5] > 0.0)
}

/// The segments (duration, jerk) in real units of normalized durations `t` in orientation
/// `up`.
pub(super) fn segments(pr: &DofProblem, u: &Units, up: bool, t: &[R; 7]) -> [(R, R); 7] {
    let j = if up { pr.jmax } else { -pr.jmax };
    let mut segs = [(0.0, 0.0); 7];
    for ((s, &ti), pj) in segs.iter_mut().zip(t).zip(PATTERN) {
        *s = (ti * u.t, pj * j);
    }
    segs
}

/// The profile of normalized segment durations `t` in orientation `up`, in real units.
pub(super) fn build(pr: &DofProblem, u: &Units, up: bool, t: &[R; 7]) -> Profile {
    let mut prof = Profile::idle(pr.p0, pr.v0, pr.a0);
    build_into(&mut prof, pr, u.t, up, t);
    prof
}

/// [`build`] into `out`, with `ts` the time unit.
pub(super) fn build_into(out: &mut Profile, pr: &DofProblem, ts: R, up: bool, t: &[R; 7]) {
    let j = if up { pr.jmax } else { -pr.jmax };
    let mut segs = [(0.0, 0.0); 7];
    for ((s, &ti), pj) in segs.iter_mut().zip(t).zip(PATTERN) {
        *s = (ti * ts, pj * j);
    }
    out.set_seven(pr.p0, pr.v0, pr.a0, &segs, kind_of(up, t), &pr.limits);
}

/// The end error and the duration of the profile [`build`] would build, without building
/// it (`None` if it leaves the limits).
pub(super) fn check(pr: &DofProblem, u: &Units, up: bool, t: &[R; 7]) -> Option<(R, R)> {
    super::super::profile::check_segments(
        (pr.p0, pr.v0, pr.a0),
        &segments(pr, u, up, t),
        &pr.limits,
        (pr.pf, pr.vf, pr.af),
    )
}
