//! Step 2 for one DOF: a profile of a *prescribed* duration, from a state inside the limits
//! to the target, for a DOF that synchronizes to a slower one ([`fixed_duration`]).
//!
//! # Method
//! A duration longer than the minimum leaves freedom; one profile is enough. Two families
//! cover the feasible durations between them, each reduced to one scalar equation in the
//! normalized frame of step 1, in one orientation (J = 1; `Frame`):
//!
//! * **Cruise** (`cruise`; the kinds `…Zero…`): a velocity ramp from the start to
//!   (vc, 0), a cruise at vc, a ramp from (vc, 0) to the target. The displacement D(vc)
//!   grows strictly with vc and has a closed-form slope. This covers every duration whose
//!   profile passes through zero acceleration, including very long ones (vc near zero, or
//!   a detour backwards).
//! * **Dip** (`dip`; no cruise): jerk +J, −J, +J, −J with the peaks a1, a3 possibly held
//!   at the acceleration limit and a trough a2 between them (and the mirror image). For
//!   durations just above the minimum of a motion whose acceleration never changes sign:
//!   the trough rises from its optimal level until it touches zero, where the cruise
//!   family takes over. The variable is the trough or a peak's hold; the duration and the
//!   velocity change fix the peaks in closed form, the displacement is the equation left.
//!
//! Each equation is solved over fixed sample points (`roots::scan`): the breakpoints of
//! its pieces, subdivided, or the corners of the dip variants' domains. Sign changes are
//! refined (the cruise family's by Newton's method, the dip family's by Illinois steps and
//! bisection), the edge of the cruise family's domain by Newton steps on the cruise time,
//! and the sample nearest to zero is tried for a tangency. The stages, in order: the
//! cruise family by Newton's method from its first guess, then at its ends and turning
//! velocities (the [`Stages::Quick`] ones); the dip family at its ends and corners (the
//! orientation the velocity changes in first); the cruise family at its dense samples; the
//! dip family at its dense spreads.
//!
//! # Guarantee
//! A root is kept only where the profile built from it in real units
//! (`Shape::build`) lasts the duration within `tolerance::SAME_DURATION` and passes the
//! end check (`Profile::end_error`: on the target within the end tolerances, inside the
//! limits); it is then snapped onto the target. Where no root passes,
//! [`fixed_duration`] returns `false`, and synchronization falls back to another profile
//! (`sync`).

mod cruise;
mod dip;
mod frame;
mod shape;

use super::Profile;
use super::R;
use super::problem::{DofProblem, Units};
use frame::Frame;
use shape::Shape;

/// Which stages of [`fixed_duration`] run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Stages {
    /// The first stages: the cruise family from the guess and from its ends and turning
    /// velocities. They find almost every profile of a duration well above the minimum,
    /// and cost little where there is none.
    Quick,
    /// The stages after those (the dip family, the dense samples), for a duration known
    /// to be feasible where the quick ones found nothing.
    Rest,
    /// All of them.
    All,
}

/// Writes to `out` a profile of DOF problem `pr` (its state inside the limits) that lasts
/// exactly `duration` \[s\]; `false` if neither family finds one (`out` is then
/// unspecified). `stages` picks the stages that run (see [`Stages`]).
#[must_use]
pub(crate) fn fixed_duration(
    pr: &DofProblem,
    units: &Units,
    duration: R,
    stages: Stages,
    out: &mut Profile,
) -> bool {
    if !(duration > 0.0) {
        return false;
    }
    // Builds the candidate in `out` and checks it. (The units copied: a local that `out`
    // cannot alias, so the build's writes to `out` do not make it reload them.)
    let u = *units;
    let mut build = |f: &Frame, shape: Option<Shape>| {
        let Some(sh) = shape else {
            return false;
        };
        shape::build(pr, &u, duration, f, sh, out)
    };
    // The cruise family, in the given orientation (its ramps turn either way by
    // themselves).
    let f = Frame::new(pr, units, true, duration);
    let first = stages != Stages::Rest;
    if first && cruise::from_guess(&f, &mut build) {
        return true;
    }
    let mut samples = cruise::Samples::new();
    samples.breakpoints(&f);
    let mut few = [0.0; 4];
    if first && cruise::scan_at(&f, samples.first(&mut few), &mut build) {
        return true;
    }
    if stages == Stages::Quick {
        return false;
    }
    // The dip family's ends and corners (cheap, and where its roots mostly lie) before the
    // cruise family's dense samples: where neither the guess nor the ends bracket a cruise
    // root, the duration is mostly one only a dip profile takes.
    if dip::dips(pr, units, duration, false, &mut build) {
        return true;
    }
    if cruise::scan_at(&f, samples.dense(), &mut build) {
        return true;
    }
    dip::dips(pr, units, duration, true, &mut build)
}
