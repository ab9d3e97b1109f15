//! A candidate of either family in normalized units ([`Shape`]), and its build in real
//! units, which is also its check ([`build`]).

use super::super::Profile;
use super::super::R;
use super::super::math::abs;
use super::super::problem::{DofProblem, Units};
use super::super::tolerance;
use super::frame::Frame;
use crate::profile::ProfileKind;

/// Up to seven normalized segments (duration, jerk), J = 1.
#[derive(Clone, Copy, Debug)]
pub(super) struct Shape {
    pub(super) t: [R; 7],
    pub(super) j: [R; 7],
    /// The acceleration each zero-jerk segment holds (exactly: over a long cruise, the
    /// rounding a ramp leaves in the acceleration would integrate into the displacement).
    pub(super) level: [R; 7],
    pub(super) first_up: bool,
    pub(super) second_up: bool,
}

impl Shape {
    /// End position reached from (0, v0, a0).
    pub(super) fn travel(&self, v0: R, a0: R) -> R {
        let (mut p, mut v, mut a) = (0.0, v0, a0);
        for ((&t, &j), &level) in self.t.iter().zip(self.j.iter()).zip(self.level.iter()) {
            if j == 0.0 && t > 0.0 {
                a = level;
            }
            (p, v, a) = super::super::profile::integrate(p, v, a, j, t);
        }
        p
    }
}

/// Builds the shape `sh` of frame `f` into `out`, in the real units `u` of DOF problem `pr`,
/// and checks it: `true` if it lasts `duration` \[s\] and ends on the target within the end
/// tolerances (it is then snapped onto it).
#[inline(always)]
pub(super) fn build(
    pr: &DofProblem,
    u: &Units,
    duration: R,
    f: &Frame,
    sh: Shape,
    out: &mut Profile,
) -> bool {
    let sgn = if f.o.up { 1.0 } else { -1.0 };
    let kind = ProfileKind::from_lobes(
        f.o.up == sh.first_up,
        f.o.up == sh.second_up,
        sh.t[1] > 0.0,
        sh.t[3] > 0.0,
        sh.t[5] > 0.0,
    );
    let mut segs = [(0.0, 0.0); 7];
    for (s, (&t, &j)) in segs.iter_mut().zip(sh.t.iter().zip(sh.j.iter())) {
        *s = (t * u.t, j * sgn * pr.jmax);
    }
    out.set_seven(pr.p0, pr.v0, pr.a0, &segs, kind, &pr.limits);
    // Clamped segments (a slightly negative one set to zero) shorten the profile.
    if !(abs(out.duration() - duration) <= tolerance::SAME_DURATION * duration) {
        return false;
    }
    match out.end_error(pr.pf, pr.vf, pr.af, &pr.limits) {
        Some(err) if err <= 1.0 => {
            out.snap_end(pr.pf, pr.vf, pr.af);
            true
        }
        _ => false,
    }
}
