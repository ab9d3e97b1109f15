//! Every numerical tolerance of the crate, in one place, with the reason for its value.
//!
//! All tolerances are *relative*: each is multiplied by the natural scale of the quantity
//! it bounds (the limit it guards, or the extent of the motion), so that the crate behaves
//! the same in millimetres and in metres.

use super::R;
use crate::float::sealed::Elementary as _;

/// A tolerance's value in each precision: `double` where `R` is `f64` (exactly the value
/// written, so that the f64 solver computes bit for bit as before), `single` where `R` is
/// `f32` (relative to its epsilon, 1.19e-7, in place of f64's 2.2e-16; each reason below
/// says why). Chosen by the type, never by a feature.
#[allow(clippy::unnecessary_cast)]
pub(crate) const fn by_precision(double: f64, single: f64) -> R {
    if R::MANTISSA_DIGITS == f64::MANTISSA_DIGITS {
        double as R
    } else {
        single as R
    }
}

/// Accepted mismatch between the integrated end position of a candidate profile and the
/// target, relative to the position scale of the motion: the distance it covers, plus
/// [`POSITION_FLOOR`] of the largest |position|. Polished candidates land some 1e-13 off;
/// 1e-9 accepts roots the quartic's conditioning leaves less exact, and stays below the
/// 1e-8 of the motion's extent that the crate promises (the travel counts both ways of a
/// motion that turns back, so it can be twice the extent). Candidates that end more
/// exactly win within [`PRECISE_WINDOW`].
///
/// In f32: 2e-6, some 17 ulps: a polished f32 candidate lands a few ulps of its travel off,
/// and the quartic's conditioning costs a few more.
pub(crate) const END_POSITION: R = by_precision(1e-9, 2e-6);

/// Share of the largest |position| added to the position scale (but see
/// [`FLOOR_SHARE`]). Positions carry the rounding of their own magnitude, and a state
/// evaluated on a long trajectory carries the rounding of that trajectory's whole
/// excursion: replanned from the last 0.2 ms of a 1.9e4 s motion at p = 918, the remaining
/// ramp ends 1.5e-10 off the target, 1300 ulp of p. With [`END_POSITION`] this floor
/// accepts 1e-12·|p|.
///
/// In f32: 10: with END_POSITION 2e-5·|p|, some 170 ulps of |p|. A state evaluated near the
/// end of an f32 trajectory carries some ten ulps of the trajectory's whole excursion, which
/// can be tens of times its own |p|; with 4 (67 ulps) 165 of 10^5 replans from such states
/// (tests/f32.rs) found no profile near the rest of the motion and took a detour of half
/// its duration, with 10 111, with 25 67 but more shorter, wrong candidates accepted far from
/// the target on motions small beside |p|.
pub(crate) const POSITION_FLOOR: R = by_precision(1e-3, 10.0);

/// The floor of [`POSITION_FLOOR`] never admits an error above this share of the distance
/// the motion covers: the rounding of |p| cannot stand for a motion it swamps. A motion of
/// 3.7e-12 at p = 10 must not take a candidate that ends 4.3e-12 off (and lasts a third
/// of the optimum), nor a stop 8e-16 short of a target 8e-16 away for the motion there.
///
/// In f32: 1e-3: the floor then admits at most 2e-9 of the distance, as f64's 1e-13 stays
/// far below the promise.
pub(crate) const FLOOR_SHARE: R = by_precision(1e-4, 1e-3);

/// Whatever the travel, an end position this many ulp of |p| off the target is accepted:
/// the integration of a few segments rounds that much, and no profile can do better. The
/// stop 8e-16 short of its target at p = 0.049 of the case above is 120 ulp off.
pub(crate) const POSITION_ULPS: R = 8.0;

/// Ulp of |p| of end-position error that counts as none: the rounding of integrating the
/// profile from a state that itself carries a few ulps. Without it, a motion small beside
/// its position (the last ramp of a trajectory, a few 1e-7 from a target at 0.008) could
/// count as exact ([`PRECISE_END`]) only below an ulp, and its ramp, landing 6 ulps off,
/// would lose to a lobed profile 1e-9 longer, which the DOFs onto moving targets that it is
/// synchronized with can only meet by a loop. Half of [`POSITION_ULPS`].
pub(crate) const ROUNDING_ULPS: R = 4.0;

/// Ulps of a piece's position scale (|position| at its start, |x| and the piece's travel)
/// within which a trajectory counts as at position x (`Trajectory::first_time_at_position`):
/// the integration of one cubic rounds a few ulps of its terms, so a position the motion
/// only touches (an extremum, a target reached at the end of a segment whose integration
/// stops an ulp short) is found, and a miss by more is a real miss.
pub(crate) const AT_POSITION_ULPS: R = 8.0;

/// Ulp of the *drift* accepted as end-position error: the drift is the sum over segments of
/// the segment's duration times the largest |v| before it. A velocity is exact only to a
/// few ulp of the velocities that produced it, and that error grows linearly over the
/// segment: a DOF synchronized to a 6.7e9 s motion brakes from 0.05 and creeps back at
/// 5e-11, and the rounding it carries into the creep puts the end 7.5e-7 off (13 ulp of
/// the drift), a fifth of the distance. 64 ulp of 1 m/s over 1000 s is 1.4e-11 m.
pub(crate) const DRIFT_ULPS: R = 64.0;

/// The promise every returned trajectory keeps, as a multiple of the end tolerances
/// ([`END_POSITION`] …): its last segment ends on the target within what the candidates'
/// end check accepts at its last resort ([`LAST_RESORT`]: 1e-8 of the distance covered),
/// plus the rounding a state carries ([`POSITION_FLOOR`] of the largest |position|, here
/// not capped by [`FLOOR_SHARE`]: 1e-11·|p|, and [`POSITION_ULPS`]), without the
/// candidates' allowance for [`DRIFT_ULPS`], before the end state is snapped onto the
/// target. A profile whose drift allowance could matter is integrated, a drift beyond
/// the end tolerances closed where it can be (`Profile::land`), and what still breaks the
/// promise refused ([`crate::Error::BeyondPrecision`]): never a hidden jump at the end.
pub(crate) const LANDING: R = LAST_RESORT;

/// Accepted mismatch of the integrated end velocity, relative to the velocity scale
/// (the width of the velocity range, or |v| where larger). Polished candidates land at
/// 1e-15; 1e-9 accepts roots that the quartic's conditioning leaves less exact.
///
/// In f32: 2e-6, some 17 ulps of the velocity range, as END_POSITION.
pub(crate) const END_VELOCITY: R = by_precision(1e-9, 2e-6);

/// Accepted mismatch of the integrated end acceleration, relative to the width of the
/// acceleration range. The last segment's duration is computed from the acceleration it
/// must reach, so this error is pure rounding; 1e-10 is generous.
///
/// In f32: 1e-6, some 8 ulps: the same pure rounding.
pub(crate) const END_ACCELERATION: R = by_precision(1e-10, 1e-6);

/// Velocity control (`velocity`): accepted mismatch of the integrated end velocity,
/// relative to the velocity scale of the motion (|v0|, |vf| and the largest acceleration
/// times the duration). The profile is a closed form of three segments, so the mismatch is
/// the rounding of one quadratic's root: 1e-9, as [`END_VELOCITY`], is generous.
///
/// In f32: 2e-6, as END_VELOCITY.
pub(crate) const VELOCITY_END: R = by_precision(1e-9, 2e-6);

/// Velocity control: a discriminant of the fixed-duration quadratic this far below zero,
/// relative to its terms, is rounding of a double root (a duration at an extremal one,
/// where the plateau level touches the vertex) and counts as zero. The end check
/// ([`VELOCITY_END`]) then says whether the profile reaches the target.
///
/// In f32: 1e-5, some 80 ulps of the terms.
pub(crate) const VELOCITY_DISCRIMINANT: R = by_precision(1e-12, 1e-5);

/// Lower orders (`lower`): accepted mismatch of the integrated end position (relative to
/// the travel plus [`POSITION_FLOOR`] of |p|) and end velocity (relative to the largest
/// |v|). The profile is a closed form of at most four pieces, so the mismatch is the
/// rounding of one quadratic's root and of integrating the pieces: 1e-9, as
/// [`END_POSITION`], is generous, and stays within the 1e-8 the crate promises.
pub(crate) const LOWER_END: R = 1e-9;

/// Lower orders: a discriminant of the fixed-duration quadratic this far below zero,
/// relative to its terms, is rounding of a double root (a duration at an extremal one)
/// and counts as zero, as [`VELOCITY_DISCRIMINANT`]; the end check ([`LOWER_END`]) then
/// says whether the profile reaches the target.
pub(crate) const LOWER_DISCRIMINANT: R = 1e-12;

/// End error, as a fraction of the end tolerances above, below which a candidate counts as
/// exact (polished to rounding): 1e-12 of the travel in position and of the range in
/// velocity; far above the rounding of the integration, far below a loosely converged
/// root.
///
/// In f32: 0.25: 5e-7 of the travel, 4 ulps; f32 has no room for f64's factor of a thousand
/// between rounding and the tolerance.
pub(crate) const PRECISE_END: R = by_precision(1e-3, 0.25);

/// End error, as a multiple of the end tolerances, up to which the candidate nearest to
/// the target is accepted when no candidate meets the tolerances themselves: at 10 the
/// position may be off by 1e-8 of the travel, the precision the crate promises. Seen
/// needed when replanning from the last seconds of a 2450 s motion with limits of 1000
/// and a jerk limit of 0.007: the state carries the rounding of the whole trajectory, and
/// the remaining ramp ends 1.2 tolerances off; every other family is worse.
pub(crate) const LAST_RESORT: R = 10.0;

/// Relative duration window within which a precise candidate beats a shorter merely
/// tolerable one. Near-tangency roots that fail to polish were seen off by up to 5e-10
/// relative; a tolerable candidate shorter by more than 1e-8 is a genuine solution (seen:
/// 4.3 s against a precise 20.6 s from a state on the acceleration limit, and 1e-7 shorter
/// on the continuation of a replanned trajectory).
///
/// In f32: 3e-5: near-tangency roots are off by about the square root of epsilon times a
/// small factor, and a window below the 1e-4 to which f32 durations are compared with
/// f64's.
pub(crate) const PRECISE_WINDOW: R = by_precision(1e-8, 3e-5);

/// How far a candidate profile may exceed a velocity or acceleration limit, relative to
/// the limit range, and still count as inside it. Profiles that run along a limit compute
/// it by integration, which rounds a few ulp either way; 1e-11 is far above that rounding
/// (about 1e-15) and far below anything a drive could notice.
///
/// In f32: 4e-6, some 34 ulps of the range: integration along a limit rounds a few ulps.
pub(crate) const LIMIT: R = by_precision(1e-11, 4e-6);

/// A current state this close to a limit (relative to the limit range) counts as inside.
/// A controller feeds our own output back; that output may sit a rounding error beyond a
/// limit it runs along, and must not be reported as a state beyond the limits.
///
/// In f32: 4e-6, as LIMIT: an f32 output fed back sits within that of a limit it runs
/// along.
pub(crate) const STATE_ON_LIMIT: R = by_precision(1e-11, 4e-6);

/// How far a trajectory's position may pass a position limit and still count as inside,
/// relative to the limit's magnitude plus the DOF's start and the span of its motion: the
/// rounding of positions integrated over a few segments (a few ulp of those), never a
/// motion a drive could notice. A profile ending on a target on the limit reaches it by
/// such rounding.
///
/// In f32: 2e-6, some 17 ulps.
pub(crate) const POSITION_LIMIT: R = by_precision(1e-13, 2e-6);

/// How far the least peak that every motion reaches (`limits::least_peak`) must pass a
/// position limit, relative to the DOF's excursion to it, before an input is refused
/// without a search: the bound is computed in closed form (a few ulp), but the profiles
/// keep the acceleration limit only within `LIMIT` of its range; 1e-9 is far above both.
///
/// In f32: 1e-4, far above LIMIT and the closed form's rounding.
pub(crate) const POSITION_BOUND: R = by_precision(1e-9, 1e-4);

/// The least relative shrinking of the excess past the position limits per growth of the
/// search's time that counts as progress (`bounds::POSITION_STALLS`): an excursion that
/// settles shrinks by less, one that is still moving (a cruise velocity falling with the
/// duration) by far more.
pub(crate) const POSITION_PROGRESS: R = 0.01;

/// A zero-jerk segment (a plateau) whose start acceleration lies this close to zero or to
/// an acceleration limit starts exactly there; relative to the magnitudes that produced
/// that acceleration (|a| at the start of the ramp before plus |j·t|), so that a profile
/// whose accelerations are far below the limit (amax 1e12, |a| ~ 1) is not snapped. The
/// acceleration at the end of a jerk ramp carries rounding of about 1e-16 of those
/// magnitudes; a plateau is meant to be exact, and over a plateau of 1e5 s a residual of
/// 1e-19 integrates to position errors of 1e-9.
///
/// In f32: 1e-6, some 8 ulps of the magnitudes.
pub(crate) const SNAP_ACCELERATION: R = by_precision(1e-12, 1e-6);

/// Segment durations computed this much below zero (relative to one time unit plus the
/// total duration of the candidate, in normalized units) are clamped to zero, and the
/// candidate is then judged by its end state. Rounding of an exact zero is some 1e-16;
/// states produced by evaluating a trajectory sit within rounding of a limit or a braking
/// boundary, where the exact solution can need a segment of -1e-7 (seen: the last ramp of
/// a trajectory, replanned). 1e-6 covers those; the end check rejects a clamped profile
/// that no longer meets the target.
///
/// In f32: 1e-3: the segment a state within rounding of a boundary needs grows as the
/// square root of that rounding (3.5e-4 from one ulp).
pub(crate) const NEGATIVE_DURATION: R = by_precision(1e-6, 1e-3);

/// Relative distance (to the displacements and the travel of the fastest motion to the
/// target velocity and acceleration) within which the displacement counts as that
/// motion's, and the orientation is not decided (`step1::orientation_decides`): there
/// the optimum is that motion's corner, which both orientations hold, and the end
/// tolerances ([`END_POSITION`], with [`LAST_RESORT`]) accept candidates of either; 1e-6
/// lies a hundred times above them.
///
/// In f32: 2e-3, a hundred times the end tolerances of f32 with LAST_RESORT.
pub(crate) const ORIENTATION_BAND: R = by_precision(1e-6, 2e-3);

/// Normalized velocity (in units of the lobes' own, A²/J, plus the levels' squares) beyond
/// which step 1 offers both holds at an acceleration limit as corners and refines their
/// holds on the end position (`step1::corners`): there the crossing family's variable vp,
/// resolved to ε·|vp|, can no longer resolve the lobes of the holds that cross zero
/// acceleration (`crossing::coarse`), and the rounding of a hold taken from the velocity
/// equation, times |v|, approaches the end tolerance (1e-9 of the travel). Misses were
/// seen from 4e5 lobe velocities on; 1e3 leaves a margin below that.
///
/// In f32: 1: with END_POSITION of 17 ulps the refinement is needed from |v| ~ 20 on, so
/// f32 refines wherever the level's velocity is above one unit.
pub(crate) const FAST_STATE: R = by_precision(1e3, 1.0);

/// Slack when a polynomial root is tested against the interval its variable must lie in
/// (relative to the acceleration range, in normalized units): roots on an interval end
/// are common (a segment of zero length) and must not be lost to rounding.
///
/// In f32: 1e-4, some 800 ulps.
pub(crate) const ROOT_INTERVAL: R = by_precision(1e-6, 1e-4);

/// Slack of the normalized pre-check of a candidate (`step1::plausible`), relative to the scale
/// of each quantity: a thousand times the end tolerances and the limit slack, so that the
/// pre-check never rejects what the exact check in real units would accept; it only
/// spares building the profiles of candidates that are far off.
///
/// In f32: 2e-3, a thousand times f32's end tolerances.
pub(crate) const PLAUSIBLE: R = by_precision(1e-6, 2e-3);

/// Relative margin on the best duration within which a family is still searched: the
/// pruning by duration must never drop a candidate that the tiers of `step1::Best` would keep
/// (a precise one within [`PRECISE_WINDOW`] of a loose best), nor one that the
/// snapping of ramps into plateaus makes a little shorter when built.
///
/// In f32: 3e-3, a hundred times f32's PRECISE_WINDOW.
pub(crate) const PRUNE_MARGIN: R = by_precision(1e-6, 3e-3);

/// Relative margin below the best precise candidate's duration within which a candidate
/// ties with it and is not checked (`step1::Best`): the same optimum offered again (by
/// both orientations, or by a family and a corner), or another motion of the same
/// duration. What a skipped tie could still gain is below this, or the snapping of its
/// ramps onto plateaus when built (an absolute rounding, some 1e-12·A/J, which for very
/// short profiles is more relative to them). Some 4,500 ulps in f64; 1e-6 in f32, some 8
/// ulps.
pub(crate) const TIED: R = by_precision(1e-12, 1e-6);

/// How far (relative to the candidate's total duration) the polish can move a segment
/// duration of a root pair of the quartic families (`held_lobe`, `free_lobes`): the pair
/// comes from the quartic root, accurate to far better than this except at a tangency,
/// where (in `free_lobes`) both signs of the trough meet, and both stay in.
///
/// In f32: 1e-2: an f32 quartic root near a tangency is off by about the square root of
/// epsilon.
pub(crate) const POLISH_REACH: R = by_precision(1e-3, 1e-2);

/// How much steeper than the chord a `step1::crossing` bracket's lower end must be to count as
/// a square-root corner (see `step1::corner_root`). There D′ grows as 1/√(vp − lo), and where
/// the ramp vanishes exactly at lo its rounding leaves D′ finite but near 1e8 (a chord ratio
/// of 1e7); at a smooth end the ratio is of the order of one.
///
/// In f32: 30: the rounding of a vanishing ramp leaves D′ near 1/√ε ≈ 3e3 times the chord's
/// slope in f32.
pub(crate) const CORNER_STEEP: R = by_precision(1e3, 30.0);

/// A polynomial value at a critical point this small relative to the magnitude of its
/// terms counts as a double root (a tangency) and is reported as a candidate. The rounding
/// of a Horner evaluation is about 1e-15, but the coefficients carry the rounding of the
/// state they come from: a state evaluated on a trajectory (replanning) sits on a tangency
/// that rounding lifts off zero by far more (seen: a hold at the acceleration limit, whose
/// exact solution vanished). 1e-7 reports those; a false candidate costs one polish and is
/// rejected by the end-state check.
///
/// In f32: 3e-3: the state's rounding lifts a tangency by about √ε ≈ 3.5e-4 of the terms in
/// f32.
pub(crate) const DOUBLE_ROOT: R = by_precision(1e-7, 3e-3);

/// Two durations this close, relative to the larger, are the same instant for
/// synchronization: a DOF whose extremal profile lasts within this of the synchronization
/// time keeps it rather than solving step 2 at the edge of its feasible set (where the
/// step-2 equation has a double root), and an inoperative interval is not entered within
/// this of its ends. 1e-12 is a few thousand ulp: above the rounding of summed segment
/// durations, far below the 1e-9 to which durations are compared with the oracle.
///
/// In f32: 1e-5, some 80 ulps: above the rounding of summed f32 segment durations, below
/// the 1e-4 of the comparison.
pub(crate) const SAME_DURATION: R = by_precision(1e-12, 1e-5);

/// When step 2 finds no profile of a duration this close above (relative) one of the
/// DOF's extremal durations, the extremal profile is used and the DOF arrives that much
/// early. There the step-2 equation has a near-double root that rounding can lift off zero
/// (seen: a 5.2e10 s motion rounded up to whole cycles of 0.05 s, 1e-12 longer). 1e-9 is
/// the precision to which durations are promised.
///
/// In f32: 3e-5, above f32's SAME_DURATION and below the 1e-4 of the comparison.
pub(crate) const NEAR_DURATION: R = by_precision(1e-9, 3e-5);

/// Whether duration `d` lies at or below `t` by at most [`NEAR_DURATION`] of `t`, or of
/// the cycle time `cycle` where that is longer. The floor is the resolution of the
/// controller, which samples the motion once per cycle: a DOF that arrives 1e-9 of a
/// cycle early (1e-12 s at 1 ms) and waits on its target is off its target's motion by
/// |vf|·1e-12 s in between. Durations far below a cycle need the floor: a
/// synchronized motion replanned from its own state 7e-6 s before its end carries the
/// rounding of the time it was evaluated at, an ulp of 42.66 s (7e-15 s), into every
/// DOF's state, so that the DOFs' own minima from there spread over 1.4e-9 of that rest,
/// and a DOF onto a moving target can take a duration that much above its minimum only
/// by a loop, or not at all.
#[inline(always)]
pub(crate) fn near_below(d: R, t: R, cycle: R) -> bool {
    d <= t && d >= near_floor(t, cycle)
}

/// The shortest duration [`near_below`] `t` (of cycle time `cycle`).
#[inline(always)]
pub(crate) fn near_floor(t: R, cycle: R) -> R {
    t - NEAR_DURATION * t.fmax(cycle)
}

/// How far (relative to the positions the profile passes plus the distance it covers, and
/// to the velocity and acceleration ranges) the start of a profile's late segments may move
/// when they are integrated anew backwards from the target (`Profile::anchor_tail`): in f64
/// some two thousand ulps, the rounding of an ordinary walk (a step-2 profile 1.9 s long
/// through |p| ≤ 0.14 ended 7.3e-14 off, 5e-13 of its largest |p| but 1.4e-13 of that plus
/// its travel); in f32 17 ulps (2e-6, as `POSITION_LIMIT`), where the end check's allowance
/// is far wider; a long creep's drift, which can reach the landing allowance, stays where
/// it is (at the end).
pub(crate) const ANCHOR: R = by_precision(5e-13, 2e-6);

/// Where step 2 finds no profile of a duration this close above (relative) a DOF's minimum
/// and the target is at rest, the DOF takes its minimum-time profile and rests on the
/// target for the difference. Seen only when replanning from the last milliseconds of a
/// motion, where the state lies within rounding of the braking curve: the exact profiles
/// there have lobes of the square root of that rounding (1e-17 → 3e-9 of the duration),
/// so the minimum time itself is only known to ~1e-8, and a duration 1e-8 above it falls
/// between the solutions the families can resolve.
///
/// In f32: 1e-3: the lobes of the square root of f32's rounding reach some 3e-4 of the
/// duration.
pub(crate) const REST_PAD: R = by_precision(1e-6, 1e-3);

/// Relative mismatch within which a DOF's boundary vector (displacement, velocities and
/// accelerations) counts as a multiple of the leading DOF's for phase synchronization.
/// Inputs a controller computes as multiples of one direction carry rounding of a few ulp;
/// 1e-12 accepts those, and a scaled copy then deviates from the exact line by that share
/// of its length, far inside the 1e-9 promised.
///
/// In f32: 1e-5, some 80 ulps of the vector's length.
pub(crate) const COLLINEAR: R = by_precision(1e-12, 1e-5);

/// Largest magnitude accepted in any input field. Beyond it the sixth powers that the
/// quartic coefficients contain approach the range of `R` in the normalized units
/// (1e12 in a value, 1e-12 in a limit: 1e72 for a normalized displacement, squared 1e144),
/// and the relative accuracy of the result can no longer be guaranteed.
///
/// In f32: 1e3: the sixth powers then reach 1e36 (1e3 in a value, 1e-3 in a limit: 1e18 for
/// a normalized displacement, squared), below f32's 3.4e38; and a position of 1e3 still
/// resolves 6e-5 in f32.
pub const MAX_MAGNITUDE: R = by_precision(RANGE.0, RANGE.2);

/// The accepted input range of both precisions, in f64 (for the error messages, which
/// name both): (f64's [`MAX_MAGNITUDE`], f64's [`MIN_LIMIT`], f32's, f32's).
pub(crate) const RANGE: (f64, f64, f64, f64) = (1e12, 1e-12, 1e3, 1e-3);

/// The accepted cycle times of both precisions, in f64 (for the error messages): (f64's
/// [`MIN_CYCLE_TIME`], f64's [`MAX_CYCLE_TIME`], f32's, f32's).
pub(crate) const CYCLE_RANGE: (f64, f64, f64, f64) = (RANGE.1, RANGE.0, 1e-6, RANGE.2);

/// Smallest limit accepted (see [`MAX_MAGNITUDE`]).
///
/// In f32: 1e-3, see MAX_MAGNITUDE.
pub const MIN_LIMIT: R = by_precision(RANGE.1, RANGE.3);

/// A motion whose own acceleration scale (`DofProblem::units`: the largest of
/// cbrt(J²·|d|), sqrt(J·|v|) at both ends and |a| at both ends) lies this far below the
/// limits' is normalized by that scale instead of the limits'. In the limits' units its
/// extent would be below 1e-18, and at 1e-102 the cubes of the solver's equations
/// underflow (every displacement, velocity or acceleration alone below 1e-103, 1e-68.5
/// or 1e-34 with limits 1, 2, 10 failed); above 1e-18 the limits' units stay, so that
/// every ordinary input is computed bit for bit as before.
///
/// In f32: 1e4: f32's cubes underflow near 1e-38, so its normalized extents must stay above
/// some 1e-6.
pub(crate) const TINY_MOTION: R = by_precision(1e12, 1e4);

/// The limits of a motion far smaller than them ([`TINY_MOTION`]) are lowered to this
/// multiple of the motion's own scale (`DofProblem::capped_to_motion`): every boundary
/// value of such a motion is at most one in that scale, so a profile of it that is
/// time-optimal, or stretched to any longer duration, runs at accelerations and
/// velocities of a few units (the brake to rest, the move and the ramp to the target each
/// take a few time units at jerk 1; a longer duration only slows it down). A million is
/// far beyond that, so the lowered limits change no answer, and the units they set keep
/// the motion's normalized extent near 1e-10 rather than 1e-102.
///
/// In f32: 100: keeps an f32 motion's normalized extent near 1e-3.
pub(crate) const TINY_MOTION_CAP: R = by_precision(1e6, 100.0);

/// The smallest displacement \[unit\] from which `DofProblem::capped_to_motion` takes a
/// tiny motion's scale: a displacement below it (down to the least subnormal, 5e-324)
/// counts as this large, so that the time, velocity and position units the lowered limits
/// set stay normal numbers (from 5e-324 itself the position unit would be subnormal, its
/// inverse infinite). Normalized, such a displacement is then at least 1e-54, far above
/// where the equations underflow.
///
/// In f32: 1e-30, so that f32's units stay normal (its least normal is 1.2e-38).
pub(crate) const TINY_MOTION_FLOOR: R = by_precision(1e-280, 1e-30);

/// Relative size of a Newton step (of the iterate) below which the step is the last one
/// (`roots::converged`, which also asks that the step before was a thousand times longer:
/// beside a square-root corner, where the slope grows without bound, every step looks
/// small; taking such a step as the last once cost a profile its root, 1e-7 of its
/// displacement short): on a smooth piece the error after it is of the order of its
/// square, 1e-20, below rounding. Near a double root Newton converges only linearly (the
/// steps shrink by halves), so the rule does not fire there; were it to, the error would
/// be of the order of the step, and 1e-10 keeps the duration of a crossing profile (which
/// moves with its velocity at the crossing) well within the 1e-9 at which durations are
/// compared with Ruckig's (1e-7 would not).
///
/// In f32: 1e-5: the error after the step is 1e-10, below f32's rounding, and a linear
/// error of that size stays below the 1e-4 of the comparison.
pub(crate) const FINAL_NEWTON_STEP: R = by_precision(1e-10, 1e-5);

/// Share of the end-position tolerance ([`END_POSITION`] of the displacement) beyond which
/// the rounding of a crossing root's velocity vp may move the end (`step1::crossing`):
/// its lobes' durations are resolved to ε·|vp|/(2·level), which the velocity carries to
/// the end position. Beyond it the root is polished in the lobes' levels themselves,
/// which are as fine as the lobes. A thousandth leaves the polish to states fast against
/// their lobes (|v| some 1e4 lobe velocities and up, or lobes of 1e-4 of the acceleration
/// limit), and the end well inside its tolerance elsewhere.
///
/// In f32: 0.1: with END_POSITION of 17 ulps, a thousandth would polish nearly every
/// root; a tenth keeps the end within its tolerance.
pub(crate) const CROSSING_RESOLUTION: R = by_precision(1e-3, 0.1);

/// [`FINAL_NEWTON_STEP`] for the crossing equation (`step1::crossing`), whose search takes
/// Halley's steps: the error after one of relative size δ is of the order of δ³ (times
/// D″²/D′² and D‴/D′, of the order of the inverse square of the accelerations at the
/// crossing), so 1e-7 leaves 1e-21 where those are of order one and 1e-11 of the
/// duration where they are 1e-5 (a ramp a hair above a corner), below the 1e-9 at which
/// durations are compared with Ruckig's.
///
/// In f32: 1e-3: δ³ is 1e-9, below f32's rounding.
pub(crate) const FINAL_HALLEY_STEP: R = by_precision(1e-7, 1e-3);

/// The rounding of step 2's cruise residual (`step2::cruise`), in ulps of the sum of its
/// terms (the ramps' displacements, the cruise's, the target's): a residual within it is
/// zero. Seen: a DOF stretched a thousand times its minimum, its cruise velocity near
/// −4e-19, bisected for 60 steps while the residual flipped by one ulp of its terms.
pub(crate) const CRUISE_RESIDUAL_ULPS: R = 8.0;

/// How many ulps of the lower end lo of a square-root corner's bracket the corner's search
/// (`step1::corner_root`, in z² = vp − lo) resolves: below z² = 2 ulps of lo, vp rounds
/// onto lo or next to it, and a root there is lo itself to rounding.
///
/// In f32: 0, the search to the last bit: f32's vp is coarse enough that its jump at lo
/// can hold the root that passes the end check (2 ulps failed one more of 20,000 f32
/// replans, `tests/f32.rs`).
pub(crate) const CORNER_RESOLUTION_ULPS: R = by_precision(2.0, 0.0);

/// Cap of the relative step at which the square-root corner's search (`step1::corner_root`,
/// in the variable z² = vp − lo) stops: 1e-6 in f64, whatever the corner's own scale says;
/// in f32 1e-4, some 800 ulps (the cap must stay above the rounding of the steps).
pub(crate) const CORNER_WITHIN: R = by_precision(1e-6, 1e-4);

/// The rounding of a Newton step of the bracketed root search
/// (`roots::monotone_root_from`), in ulps of the iterate and the step: a step this small
/// ends the search (near the root the residual sits at its own rounding, where the steps
/// no longer shrink: 2 ulps let one search bisect 20 times away from a root it held to 4
/// ulps), and a step that lands beyond an end of the bracket by at most this much lands
/// on that end, once (the root lies at the end and rounding carried the step over;
/// rejected, such a step became a bisection, after which every Newton step overshot
/// again: seen crawling 50 bisections along a linear residual, a 7-DOF input of the
/// worst-case set). A step that overshoots by more is a real miss, and is bisected (a
/// thousandth of the step, tried first, took one onto a corner of infinite slope that was
/// no root). 8 ulps are 2e-15 of the iterate, far below any tolerance on a root.
pub(crate) const NEWTON_ROUNDING_ULPS: R = 8.0;

/// [`FINAL_NEWTON_STEP`] for step 2's Newton solves of the cruise family (`step2`): there
/// the duration is given, so the root's error moves only the end position, which the end
/// check of the built profile then measures (one that misses is not taken, and the scans
/// go on). On a smooth piece the error after such a step is of the order of its square,
/// 1e-12 of the iterate, within the 1e-9 end tolerance, and it spares a residual evaluation in
/// most solves.
///
/// In f32: 1e-4: its square, 1e-8, lies within f32's END_POSITION.
pub(crate) const FIXED_NEWTON_STEP: R = by_precision(1e-6, 1e-4);

/// A crossing root's displacement residual (normalized, relative to the displacement's
/// scale) up to which its profile counts as on the target by construction, and its check
/// in real units is deferred to its build (`step1::Best::defer`): a thousandth of
/// [`END_POSITION`], so that the check of the build passes unless rounding in real units
/// adds far more, which that check then reports (and the calculation is redone with every
/// candidate checked). A converged Newton root lies at rounding level, 1e-16.
///
/// In f32: 5e-7, a quarter of f32's END_POSITION (a thousandth would lie below its
/// rounding).
pub(crate) const DEFER_RESIDUAL: R = by_precision(1e-12, 5e-7);

/// The relative Newton step of the crossing velocity below which `step1::estimate` keeps
/// the quadratic fit's root as it is: a thousandth, far below [`ESTIMATE_MARGIN`] (an
/// estimate only ranks the DOFs): a step below it does not change which DOFs
/// synchronization solves first.
pub(crate) const ESTIMATE_STEP: R = 1e-3;

/// The share of the largest estimated minimum duration within which a DOF's estimate
/// makes synchronization solve it with step 1 before any step 2 (`sync::solve_with`): 2 %.
/// The estimates miss the DOF that sets the time mostly where another family than the
/// estimate's is the minimum, which no margin of a few per cent catches (30 % catches
/// hardly more); 2 % covers the estimate's error where it has stopped early
/// ([`ESTIMATE_STEP`]), for 0.02 more DOFs solved per input.
pub(crate) const ESTIMATE_MARGIN: R = 0.02;

/// How far inside the cruise family's domain (a cruise time of at least zero) step 2's
/// edge search aims, relative to the duration: eight ulps. Aiming at the edge itself, the
/// Newton iterates may approach it from outside and never yield a realizable point
/// (`roots::sampled::edge`); eight ulps of the duration is a cruise the end check cannot
/// tell from none.
pub(crate) const EDGE_AIM: R = 8.0 * R::EPSILON;

/// The relative Newton step at a realizable point at which step 2's edge search takes it
/// for the edge of the cruise family's domain (`roots::sampled::edge`): 1e-12. The cruise
/// time's rounding is a few ulps of the duration, which moves the Newton point by more
/// than a few ulps of the velocity where the slope is small, so that a threshold at
/// rounding level never fired there and the search bisected on for 30 more steps. Newton
/// converges quadratically here, so the point is then within far less than the step of
/// the edge; and a root that close to the edge is a profile whose cruise lasts next to
/// nothing, in reach of the end check from the edge itself.
///
/// In f32: 1e-5, some 80 ulps.
pub(crate) const EDGE_STEP: R = by_precision(1e-12, 1e-5);

/// The residual, relative to the larger of its values at a bracket's ends, at which step
/// 2's Illinois search of the dip family takes a point for the root
/// (`roots::sampled::illinois`): 1e-12, a thousandth of [`END_POSITION`] (the residual is
/// a displacement, and its values at the bracket's ends are at most of the order of the
/// motion's). On a linear residual (the variant with both peaks held) the first
/// interpolation lands there; before, the search went on bisecting the far end of the
/// bracket for up to 50 steps. The point is offered to the end check once: where the
/// ends' residuals are far larger than the motion and its profile misses the target, the
/// search goes on to the bracket's end.
///
/// In f32: 4e-7, a fifth of f32's END_POSITION (a thousandth would lie below its rounding).
pub(crate) const BRACKET_RESIDUAL: R = by_precision(1e-12, 4e-7);

/// End miss of a root pair of the `free_lobes` family (relative to its scale, see
/// `step1::end_miss`) up to which the pair is polished whatever the other sign of its
/// trough gives: a true root misses only by its conditioning. Over the 80,000 inputs of
/// the worst-case sets (fixed and `--seed 20261214`, 1/3/6/7 DOFs) the pairs that
/// polished onto themselves missed by at most 2.9e-15, the spurious ones (the other
/// sign's root) by at least 3.9e-7.
///
/// In f32: 1e-4: true f32 pairs miss by some 13 ulps, 1.5e-6; a spurious pair polished
/// costs one polish, then the end check.
pub(crate) const SIGN_DOUBT: R = by_precision(1e-10, 1e-4);

/// Factor by which a root pair of the `free_lobes` family must miss the target worse than the
/// pair of the other sign of its trough (same peak) to count as that sign's root and not
/// be polished (above [`SIGN_DOUBT`] only). Over the same 80,000 inputs, pairs with both
/// signs near the root (a trough near zero, a tangency) missed within a factor 5 of each
/// other, the spurious ones by more than 9e7 times their other sign.
pub(crate) const SIGN_SEPARATION: R = 1e3;

/// Relative size below which a discriminant, a resolvent root or a leading term counts as
/// degenerate in `roots::quartic_in` (Ferrari's closed form), which then leaves the quartic
/// to the search over monotone pieces: the closed form separates roots only where they are
/// well apart (a pair of roots δ apart has a discriminant of δ², so 1e-5 means roots
/// closer than about 3e-3 of the scale); rounding in the closed form is far below it.
///
/// In f32: 1e-3: f32's closed form loses ε/δ on roots δ apart, so pairs closer than 3e-2 go
/// to the search.
pub(crate) const QUARTIC_DEGENERATE: R = by_precision(1e-5, 1e-3);

/// Margin of `roots::quartic_in` on the near-double test of the search over monotone
/// pieces ([`DOUBLE_ROOT`] of the terms' magnitude, applied there at a critical point, here
/// at the midpoint of two roots or at a complex pair's real part, near the critical point
/// but not on it, so the value there may exceed the critical one by a small factor): where
/// the quartic comes within 100 times that threshold, the search runs, and reports what it
/// would. Without this test, the unit test of 50,000 random quartics found such a point
/// (between two roots 3e-3 apart) that the search reports and the closed form did not.
pub(crate) const QUARTIC_NEAR: R = 100.0;

/// Margin of the same test at the critical point itself, which `roots::quartic_in` finds
/// where [`QUARTIC_NEAR`] flags a point (Newton's method on the slope): there the value is
/// the search's own up to the square of the point's error, and a factor of 2 covers the
/// rest (rounding, and the one Newton step of the search's critical point).
pub(crate) const QUARTIC_CRITICAL_NEAR: R = 2.0;

/// A Newton step on a root of the closed-form quartic that is below this (relative to the
/// variable's magnitude) and no shorter than half the step before it is rounding noise:
/// the root is settled. In a cluster of roots the slope is small, and the rounding of the
/// quartic's value (an ulp of its terms) moves x by tens of ulps, back and forth (seen:
/// steps of ±5.7e-15 on x ≈ 0.45 with three roots within 0.09); 1e-12 lies far above that
/// and far below what the end-state checks can tell (the roots are polished again in the
/// family's own equations).
///
/// In f32: 3e-5, tens of f32 ulps above the steps' noise.
pub(crate) const QUARTIC_SETTLE: R = by_precision(1e-12, 3e-5);

/// Smallest control cycle time accepted \[s\], by every call that uses the cycle time
/// (`Otg::step`, and `Otg::calculate` with whole cycles). Rounding a duration up to whole
/// cycles divides it by the cycle time, and the quotient must be a finite number: with
/// every input within [`MAX_MAGNITUDE`] and every limit at least [`MIN_LIMIT`], the
/// longest time-optimal motion is below 1e96 s (braking an acceleration of 1e12 at a jerk
/// of 1e-12 takes 1e24 s and gains a velocity of 5e35; braking that at 1e-12 covers 1.3e83,
/// which the way back at a velocity of 1e-12 takes 1.3e95 s to cover; `tests/cycle_time.rs`
/// calculates it), so cycles of 1e-12 s number at most 1e108, far inside the range of
/// `R` (a cycle time of 5e-324 made the quotient of a 1 s motion infinite). The value
/// mirrors [`MIN_LIMIT`]: no drive has a cycle below a picosecond.
///
/// In f32: 1e-6 s: f32 controllers run at 1e-3 to 1e-5 s, and the longest f32 motion (some
/// 1e23 s) is 1e29 such cycles, finite.
pub const MIN_CYCLE_TIME: R = by_precision(CYCLE_RANGE.0, CYCLE_RANGE.2);

/// Largest control cycle time accepted \[s\] (see [`MIN_CYCLE_TIME`]): a time is an input
/// magnitude like any other, bounded by [`MAX_MAGNITUDE`] as `minimum_duration` is. Past
/// the end of its motion a DOF continues from the target (a disabled DOF from its current
/// state) as p + v·t + a·t²/2: one cycle of 1e12 s moves it at most 1e12 + 1e24 + 5e35,
/// and the time the generator accumulates cycle by cycle (k·1e12 after k cycles) reaches
/// the 1e148 s at which a·t² overflows only after 1e136 cycles (a cycle time of 1e308
/// overflowed in the first). A whole number of such cycles is a duration of at most
/// 1e96 + 1e12 s.
pub const MAX_CYCLE_TIME: R = by_precision(CYCLE_RANGE.1, CYCLE_RANGE.3);
