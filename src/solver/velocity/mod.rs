//! Velocity control (`ControlInterface::Velocity`): one DOF reaches its target velocity
//! `vf` and acceleration `af`, its position free, with |jerk| ≤ J and the acceleration
//! within [amin, amax]; the velocity limits are not used (as in Ruckig).
//!
//! # Brake
//! A current acceleration beyond its limit is brought back to it first at full jerk (the
//! X-tree idea one order down): a0 > amax ramps at −J for (a0 − amax)/J, a0 < amin at +J.
//! From there (state v1, a1) the motion stays inside.
//!
//! # The profiles
//! The acceleration is a ramp from a1 to a level c, a hold of length h at c, and a ramp
//! from c to af, each ramp at ±J (a trapezoid or triangle in the acceleration). With
//! s = a1 + af, q = (a1² + af²)/2, m = min(a1, af), M = max(a1, af), the velocity gained,
//! A(c) = ∫a, is
//! * c ≥ M: (2c² − 2q)/(2J) + c·h,
//! * c ≤ m: (2q − 2c²)/(2J) + c·h,
//! * m ≤ c ≤ M: dv₁ + c·h, with dv₁ = (a1 + af)/2 · |af − a1|/J the direct ramp's gain,
//!
//! and it lasts τ = |c − a1|/J + h + |af − c|/J.
//!
//! # Minimum time (`mod.rs`)
//! With dv = vf − v1: where dv ≥ dv₁ the level is a peak c = √(J·dv + q) (h = 0), held at
//! amax where that exceeds it, h = (dv − (amax² − q)/J)/amax; otherwise a trough
//! c = −√(q − J·dv), held at amin likewise.
//!
//! # A prescribed duration τ (`fixed.rs`)
//! For fixed τ the hold is h = τ − |c − a1|/J − |af − c|/J, and A is increasing in c on
//! the levels with h ≥ 0 (dA/dc = h in every region), so the level is unique: in the
//! middle region c = (dv − dv₁)/(τ − |af − a1|/J); above, the smaller root of
//! c² − (Jτ + s)·c + q + J·dv = 0; below, the larger root of
//! c² + (Jτ − s)·c + q − J·dv = 0; a level beyond the acceleration limits means τ is
//! infeasible.
//!
//! # Inoperative interval
//! The least gain over durations τ, minA(τ), is the trough with h = 0 at c = (s − Jτ)/2,
//! minA = (q − c²)/J (then held at amin). Where m > 0 it first rises, from dv₁ at
//! τ = |af − a1|/J to q/J at c = 0, then falls without bound. So for dv₁ ≤ dv < q/J the
//! durations whose trough level lies strictly between ±√(q − J·dv) gain more than dv
//! whatever the level: the interval (τ₂, τ₃), c = ±√(q − J·dv), is inoperative, above the
//! minimum (which the peak sets). The maximum gain rises for m > 0, so nothing else is.
//! Mirrored (M < 0) likewise; with m ≤ 0 ≤ M there is none. So a velocity DOF has at
//! most one inoperative interval, and only with a1 and af of the same sign, af ≠ 0.

mod fixed;

use super::Profile;
use super::R;
use super::math::{abs, sqrt_pos};
use super::problem::{DofProblem, Limits};
use super::tolerance;
use crate::float::sealed::Elementary as _;
use crate::profile::ProfileKind;

/// One velocity-controlled DOF, planned: its brake, minimum and inoperative interval.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Velocity {
    /// The start state, and the state after the brake.
    p0: R,
    v0: R,
    a0: R,
    /// The brake's one segment (duration, jerk), zero-length where none.
    brake: (R, R),
    v1: R,
    a1: R,
    vf: R,
    af: R,
    limits: Limits,
    j: R,
    /// The brake's duration, and with it the minimum duration.
    pub(crate) t_brake: R,
    pub(crate) t_min: R,
    /// The inoperative interval (with the brake's duration), if any.
    pub(crate) blocked: Option<(R, R)>,
}

/// The three segments (duration, jerk) from acceleration `a1` to level `c`, held for `h`,
/// and on to `af`, at jerk `j`.
fn segments(a1: R, c: R, h: R, af: R, j: R) -> [(R, R); 3] {
    let ramp = |from: R, to: R| {
        let jerk = if to >= from { j } else { -j };
        (abs(to - from) / j, jerk)
    };
    [ramp(a1, c), (h.fmax(0.0), 0.0), ramp(c, af)]
}

impl Velocity {
    #[inline(never)]
    pub(crate) fn new(pr: &DofProblem) -> Self {
        let (b, j) = (pr.limits, pr.jmax);
        let (p0, v0, a0) = (pr.p0, pr.v0, pr.a0);
        let brake = if a0 > b.amax {
            ((a0 - b.amax) / j, -j)
        } else if a0 < b.amin {
            ((b.amin - a0) / j, j)
        } else {
            (0.0, 0.0)
        };
        let (_, v1, mut a1) = super::profile::integrate(p0, v0, a0, brake.1, brake.0);
        if a0 > b.amax {
            a1 = b.amax;
        } else if a0 < b.amin {
            a1 = b.amin;
        }
        let mut plan = Self {
            p0,
            v0,
            a0,
            brake,
            v1,
            a1,
            vf: pr.vf,
            af: pr.af,
            limits: b,
            j,
            t_brake: brake.0,
            t_min: 0.0,
            blocked: None,
        };
        let [r1, h, r2] = plan.min_segments();
        plan.t_min = plan.t_brake + r1.0 + h.0 + r2.0;
        plan.blocked = plan.inoperative();
        plan
    }

    /// The minimum-time segments after the brake (see the module doc).
    fn min_segments(&self) -> [(R, R); 3] {
        let (a1, af, j, b) = (self.a1, self.af, self.j, &self.limits);
        let dv = self.vf - self.v1;
        let q = 0.5 * (a1 * a1 + af * af);
        let direct = 0.5 * (a1 + af) * abs(af - a1) / j;
        let (c, h) = if dv >= direct {
            let c = sqrt_pos(j * dv + q).fmax(a1.fmax(af));
            if c > b.amax {
                (b.amax, (dv - (b.amax * b.amax - q) / j) / b.amax)
            } else {
                (c, 0.0)
            }
        } else {
            let c = (-sqrt_pos(q - j * dv)).fmin(a1.fmin(af));
            if c < b.amin {
                (b.amin, (dv - (q - b.amin * b.amin) / j) / b.amin)
            } else {
                (c, 0.0)
            }
        };
        segments(a1, c, h, af, j)
    }

    /// The inoperative interval after the brake, shifted by it (see the module doc).
    fn inoperative(&self) -> Option<(R, R)> {
        let (j, b) = (self.j, &self.limits);
        let dv = self.vf - self.v1;
        // In the frame where both accelerations are positive (mirrored where negative).
        let (a1, af, dv, floor) = if self.a1 > 0.0 && self.af > 0.0 {
            (self.a1, self.af, dv, b.amin)
        } else if self.a1 < 0.0 && self.af < 0.0 {
            (-self.a1, -self.af, -dv, -b.amax)
        } else {
            return None;
        };
        let (s, q) = (a1 + af, 0.5 * (a1 * a1 + af * af));
        let direct = 0.5 * (a1 + af) * abs(af - a1) / j;
        if !(dv >= direct && dv < q / j) {
            return None;
        }
        let r = sqrt_pos(q - j * dv);
        let t2 = (s - 2.0 * r) / j;
        let t3 = if -r >= floor {
            (s + 2.0 * r) / j
        } else {
            (s - 2.0 * floor) / j + (dv - (q - floor * floor) / j) / floor
        };
        (t3 > t2).then_some((self.t_brake + t2, self.t_brake + t3))
    }

    /// Writes the profile of the segments after the brake (with the brake first) to
    /// `out`; `false` where it misses the target or leaves the acceleration limits.
    #[inline(never)]
    fn build(&self, main: [(R, R); 3], out: &mut Profile) -> bool {
        let [r1, h, r2] = main;
        // Named as a position profile's first lobe: up where the level lies above a1 (or,
        // with no first ramp, above af), a trapezoid where it is held.
        let up = if r1.0 > 0.0 { r1.1 > 0.0 } else { r2.1 < 0.0 };
        let kind = ProfileKind::from_shape(up, h.0 > 0.0, false, false);
        // Seven segments, as steps 1 and 2 build them (one build for all); the unused
        // ones last zero.
        let z = (0.0, 0.0);
        let segs = if self.brake.0 > 0.0 {
            [self.brake, r1, h, r2, z, z, z]
        } else {
            [r1, h, r2, z, z, z, z]
        };
        out.set_seven(self.p0, self.v0, self.a0, &segs, kind, &self.limits);
        end_ok(out, self.vf, self.af, &self.limits, self.v0)
    }

    /// The minimum-time profile (with the brake first).
    #[inline(never)]
    pub(crate) fn min_profile(&self, out: &mut Profile) -> bool {
        self.build(self.min_segments(), out)
    }

    /// The profile of duration `t` (with the brake first); `false` where there is none.
    #[inline(never)]
    pub(crate) fn profile_of(&self, t: R, out: &mut Profile) -> bool {
        let tau = t - self.t_brake;
        let Some(main) = fixed::segments_of(
            self.a1,
            self.af,
            self.vf - self.v1,
            tau,
            &self.limits,
            self.j,
        ) else {
            return false;
        };
        self.build(main, out)
    }
}

/// Whether `prof` ends on velocity `vf` and acceleration `af` (within
/// [`tolerance::VELOCITY_END`] and [`tolerance::END_ACCELERATION`]) and keeps the
/// acceleration limits after its first segment's start (a brake may start beyond them);
/// then its end state is snapped onto the target (its position where it arrives).
#[inline(never)]
pub(crate) fn end_ok(prof: &mut Profile, vf: R, af: R, b: &Limits, v0: R) -> bool {
    let ascale = b.amax - b.amin;
    let atol = tolerance::LIMIT * ascale;
    let mut vscale = abs(v0).fmax(abs(vf));
    for s in prof.segments() {
        let a_end = s.acceleration + s.jerk * s.duration;
        if !(a_end <= b.amax + atol && a_end >= b.amin - atol) {
            return false;
        }
        vscale = vscale.fmax(abs(s.velocity)) + ascale * s.duration;
    }
    let e = prof.end_state();
    let ok = abs(e.velocity - vf) <= tolerance::VELOCITY_END * vscale
        && abs(e.acceleration - af) <= tolerance::END_ACCELERATION * ascale;
    if ok {
        prof.snap_end(e.position, vf, af);
    }
    ok
}
