//! Step 2 for one DOF: a profile of a *prescribed* duration, from a state inside the limits
//! to the target, for a DOF that synchronizes to a slower one.
//!
//! # Method
//! A duration longer than the minimum leaves freedom; one profile is enough. Two families
//! cover the feasible durations between them, each reduced to one scalar equation, in the
//! normalized units of step 1 (J = 1):
//!
//! * **Cruise** (`…Zero…`): a velocity ramp from the start to (vc, 0), a cruise at vc, a
//!   ramp from (vc, 0) to the target. Each ramp is the fastest change of velocity at full
//!   jerk (a triangle in acceleration, or a trapezoid held at the acceleration limit), in
//!   closed form given vc; the cruise takes the rest of the duration. One equation remains:
//!   the displacement as a function of vc, continuous and piecewise smooth (its pieces end
//!   where a ramp turns direction or reaches the acceleration limit). This covers every
//!   duration whose profile passes through zero acceleration, including very long ones
//!   (vc near zero, or a detour backwards).
//! * **Dip** (no cruise): jerk +J, −J, +J, −J with the peaks a1, a3 possibly held at the
//!   acceleration limit and a trough a2 between them (and the mirror image). For
//!   durations just above the minimum of a motion whose acceleration never changes sign:
//!   the trough rises from its optimal level until it touches zero, where the cruise family
//!   takes over. With the trough a2 as the variable (or the first hold, when both peaks are
//!   held), the duration and the velocity change are a pair of linear and quadratic
//!   equations in the peaks, solved in closed form; the displacement is the equation left.
//!
//! The displacement equation is solved by scanning its variable's interval at fixed points
//! (the breakpoints of the pieces, subdivided), refining the edge of the domain where the
//! family stops being realizable, and refining every sign change. The cruise family's
//! displacement grows strictly with vc and has a closed-form slope (`cruise_residual`):
//! Newton's method from a first guess (`cruise_guess`: d/T corrected for the ramps) finds
//! almost every root before any scan (`from_guess`);
//! otherwise its sign changes are refined by Newton's method (`roots::monotone_root`), its
//! domain edges by Newton steps on the cruise time (`cruise_margin`, whose slope is in
//! closed form too), and an edge is searched only where the root can lie beyond it. The
//! dip family's are refined by Illinois steps and bisection. The order: the guess, the
//! cruise family's ends and turning velocities, the dip family's ends and corners (in the
//! orientation the velocity changes in first), the cruise family's dense samples, the
//! dip family's dense spreads. A root is kept when the profile built from it in real
//! units meets the target within the end tolerances and stays inside the limits.

use crate::bounds::{
    CRUISE_SUBDIVISIONS, DIP_POINTS, DIP_SAMPLES, EDGE_BISECTIONS, GUESS_STEPS, MAX_CORNERS,
    MAX_POINTS, ROOT_BISECTIONS,
};
use crate::math::{abs, sort, sqrt_pos};
use crate::problem::{DofProblem, Units};
use crate::profile::{Profile, ProfileKind};
use crate::tolerance;

/// The problem in normalized units and one orientation, with the target duration.
#[derive(Clone, Copy, Debug)]
struct Frame {
    up: bool,
    v0: f64,
    a0: f64,
    d: f64,
    vf: f64,
    af: f64,
    vmax: f64,
    vmin: f64,
    amax: f64,
    amin: f64,
    t: f64,
    /// The larger of |p0| and |pf| (normalized): the rounding floor of the positions.
    p_abs: f64,
}

impl Frame {
    /// The problem in step 1's normalized frame of orientation `up`, with the duration.
    fn new(pr: &DofProblem, u: &Units, up: bool, t: f64) -> Self {
        let o = pr.oriented(u, up);
        Self {
            up,
            v0: o.v0,
            a0: o.a0,
            d: o.d,
            vf: o.vf,
            af: o.af,
            vmax: o.vmax,
            vmin: o.vmin,
            amax: o.amax,
            amin: o.amin,
            t: t / u.t,
            p_abs: o.p_abs,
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
    fn tolerable(&self) -> f64 {
        let t = self.t;
        let v = self
            .vmax
            .max(-self.vmin)
            .max(abs(self.v0))
            .max(abs(self.vf));
        let a = self
            .amax
            .max(-self.amin)
            .max(abs(self.a0))
            .max(abs(self.af));
        let travel = t * (v + t * (0.5 * a + t * (1.0 / 6.0)));
        let floor = tolerance::FLOOR_SHARE * travel
            + tolerance::POSITION_ULPS * f64::EPSILON * (self.p_abs + travel)
            + tolerance::DRIFT_ULPS * f64::EPSILON * t * v;
        2.0 * (tolerance::END_POSITION * travel + floor)
    }
}

/// A fastest change of velocity at full jerk: segments of jerk (s, 0, −s).
#[derive(Clone, Copy, Debug)]
struct Ramp {
    s: f64,
    t: [f64; 3],
}

impl Ramp {
    fn duration(&self) -> f64 {
        self.t[0] + self.t[1] + self.t[2]
    }

    /// The acceleration of its hold (the limit in its direction).
    fn level(&self, f: &Frame) -> f64 {
        if self.s > 0.0 { f.amax } else { f.amin }
    }
}

/// The ramp from (v, a) to (vc, 0). It rises (s = +1) when vc lies above the velocity at
/// which the acceleration can first be brought to zero, v + a·|a|/2, and falls otherwise.
/// Rising: peak ap with ap² = vc − v + a²/2, held at `amax` if it would exceed it.
fn ramp_to(v: f64, a: f64, vc: f64, amax: f64, amin: f64) -> Ramp {
    if vc >= v + 0.5 * a * abs(a) {
        let ap = sqrt_pos(vc - v + 0.5 * a * a).max(a);
        if ap > amax {
            let h = (vc - v - amax * amax + 0.5 * a * a) / amax;
            Ramp {
                s: 1.0,
                t: [amax - a, h.max(0.0), amax],
            }
        } else {
            Ramp {
                s: 1.0,
                t: [ap - a, 0.0, ap],
            }
        }
    } else {
        let am = (-sqrt_pos(v - vc + 0.5 * a * a)).min(a);
        if am < amin {
            let h = (vc - v - 0.5 * a * a + amin * amin) / amin;
            Ramp {
                s: -1.0,
                t: [a - amin, h.max(0.0), -amin],
            }
        } else {
            Ramp {
                s: -1.0,
                t: [a - am, 0.0, -am],
            }
        }
    }
}

/// The ramp from (vc, 0) to (vf, af): it rises when the velocity at which the target's
/// acceleration began, vf − af·|af|/2, lies above vc. Rising: peak ap with
/// ap² = vf − vc + af²/2, held at `amax` if it would exceed it.
fn ramp_from(vc: f64, vf: f64, af: f64, amax: f64, amin: f64) -> Ramp {
    if vf - 0.5 * af * abs(af) >= vc {
        let ap = sqrt_pos(vf - vc + 0.5 * af * af).max(af);
        if ap > amax {
            let h = (vf - vc - amax * amax + 0.5 * af * af) / amax;
            Ramp {
                s: 1.0,
                t: [amax, h.max(0.0), amax - af],
            }
        } else {
            Ramp {
                s: 1.0,
                t: [ap, 0.0, ap - af],
            }
        }
    } else {
        let am = (-sqrt_pos(vc - vf + 0.5 * af * af)).min(af);
        if am < amin {
            let h = (vf - vc + amin * amin - 0.5 * af * af) / amin;
            Ramp {
                s: -1.0,
                t: [-amin, h.max(0.0), af - amin],
            }
        } else {
            Ramp {
                s: -1.0,
                t: [-am, 0.0, af - am],
            }
        }
    }
}

/// Up to seven normalized segments (duration, jerk), J = 1.
#[derive(Clone, Copy, Debug)]
struct Shape {
    t: [f64; 7],
    j: [f64; 7],
    /// The acceleration each zero-jerk segment holds (exactly: over a long cruise, the
    /// rounding a ramp leaves in the acceleration would integrate into the displacement).
    level: [f64; 7],
    first_up: bool,
    second_up: bool,
}

impl Shape {
    /// End position reached from (0, v0, a0).
    fn travel(&self, v0: f64, a0: f64) -> f64 {
        let (mut p, mut v, mut a) = (0.0, v0, a0);
        for ((&t, &j), &level) in self.t.iter().zip(self.j.iter()).zip(self.level.iter()) {
            if j == 0.0 && t > 0.0 {
                a = level;
            }
            (p, v, a) = crate::profile::integrate(p, v, a, j, t);
        }
        p
    }
}

/// The two ramps of the cruise family at cruise velocity `vc`, the cruise time they leave,
/// and the magnitudes of their peak (or held) accelerations.
struct Ramps {
    r1: Ramp,
    r2: Ramp,
    t4: f64,
    p1: f64,
    p2: f64,
}

#[inline(always)]
fn ramps(f: &Frame, vc: f64) -> Ramps {
    let r1 = ramp_to(f.v0, f.a0, vc, f.amax, f.amin);
    let r2 = ramp_from(vc, f.vf, f.af, f.amax, f.amin);
    Ramps {
        t4: f.t - r1.duration() - r2.duration(),
        p1: abs(f.a0 + r1.s * r1.t[0]),
        p2: r2.t[0],
        r1,
        r2,
    }
}

/// The cruise family at cruise velocity `vc`: `None` where the ramps alone outlast the
/// duration.
fn cruise(f: &Frame, vc: f64) -> Option<Shape> {
    let Ramps { r1, r2, t4, .. } = ramps(f, vc);
    if !(t4 >= 0.0) {
        return None;
    }
    Some(Shape {
        t: [r1.t[0], r1.t[1], r1.t[2], t4, r2.t[0], r2.t[1], r2.t[2]],
        j: [r1.s, 0.0, -r1.s, 0.0, r2.s, 0.0, -r2.s],
        level: [0.0, r1.level(f), 0.0, 0.0, 0.0, r2.level(f), 0.0],
        first_up: r1.s > 0.0,
        second_up: r2.s > 0.0,
    })
}

/// The cruise family's displacement residual at `vc` and its slope; `None` where the ramps
/// alone outlast the duration.
///
/// The slope in closed form: with both ramps' durations τ1, τ2 and the deficits
/// Ek = ∫ (vc − v) dt over ramp k, the displacement is D = vc·T − E1 − E2. Raising vc
/// leaves the first segment of a ramp unchanged and shifts its last one, in which
/// v = vc ∓ s²/2 at time s before the ramp's end, so that ∂v/∂vc = 1 − s/|p| over
/// s ∈ [0, |p|] (p the ramp's peak or held acceleration): dEk/dvc = τk − |pk|/2, and
/// dD/dvc = T − τ1 − τ2 + (|p1| + |p2|)/2 = t_cruise + (|p1| + |p2|)/2 > 0. The
/// displacement grows strictly with vc wherever the family exists.
fn cruise_residual(f: &Frame, vc: f64) -> Option<(f64, f64)> {
    let Ramps { r1, r2, t4, p1, p2 } = ramps(f, vc);
    if !(t4 >= 0.0) {
        return None;
    }
    // The ramps integrated (their holds exactly at the limit), the cruise exactly at vc.
    let ramp = |v: f64, a: f64, r: &Ramp, level: f64| {
        let [t1, h, t3] = r.t;
        let (p, v, a) = crate::profile::integrate(0.0, v, a, r.s, t1);
        let a = if h > 0.0 { level } else { a };
        let (p, v, a) = crate::profile::integrate(p, v, a, 0.0, h);
        crate::profile::integrate(p, v, a, -r.s, t3).0
    };
    let d = ramp(f.v0, f.a0, &r1, r1.level(f)) + vc * t4 + ramp(vc, 0.0, &r2, r2.level(f));
    Some((d - f.d, t4 + 0.5 * (p1 + p2)))
}

/// The cruise time the ramps leave at cruise velocity `vc` (the family is realizable where
/// it is at least zero), continuous in `vc`, and its slope.
///
/// A ramp's duration moves with vc as 1/|p| (p its peak or held acceleration): a
/// triangle's peak grows as sqrt(|vc − v| + a²/2), so its two sloped segments lengthen by
/// 1/(2|p|) each; a held ramp's hold grows as |vc − v|/A. The first ramp lengthens with vc
/// where it rises (s = +1) and shortens where it falls; the second the other way round.
fn cruise_margin(f: &Frame, vc: f64) -> (f64, f64) {
    let Ramps { r1, r2, t4, p1, p2 } = ramps(f, vc);
    (t4, r2.s / p2 - r1.s / p1)
}

/// Variants of the dip family, by which peaks are held at the acceleration limit, each
/// with the variable that starts at a corner of the family (a zero-length first or last
/// ramp, or a zero hold), so that the scan starts on the family's edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Dip {
    /// No hold; the variable is the first peak a1 ∈ [a0, A].
    FirstPeak,
    /// No hold; the variable is the second peak a3 ∈ [af, A].
    SecondPeak,
    /// The first peak held at the limit A; the variable is the hold h1 ≥ 0.
    Acc0,
    /// The second peak held at the limit; the variable is the hold h3 ≥ 0.
    Acc1,
    /// Both peaks held; the variable is the first hold (the trough is fixed).
    Acc0Acc1,
}

/// The dip family (+1, hold, −1, +1, hold, −1) at variable `x`; `None` where it is not
/// realizable (a negative segment, a peak beyond the limit).
///
/// Duration and velocity change, with peaks a1, a3, trough a2 and holds h1, h3:
/// 2a1 + 2a3 − 2a2 − a0 − af + h1 + h3 = T and
/// a1² + a3² − a2² − (a0² + af²)/2 + a1·h1 + a3·h3 = Δv. Given one peak p and its hold,
/// the other peak q and the trough follow from q − a2 = m (duration) and
/// q² − a2² = n (velocity): q + a2 = n/m.
fn dip(f: &Frame, variant: Dip, x: f64) -> Option<Shape> {
    let (a0, af, big_a, tt) = (f.a0, f.af, f.amax, f.t);
    let dv = f.vf - f.v0;
    let ends = 0.5 * (a0 * a0 + af * af);
    // The other peak and the trough from the given peak p held for h.
    let pair = |p: f64, h: f64| -> Option<(f64, f64)> {
        let m = 0.5 * (tt - h + a0 + af) - p;
        if !(m > 0.0) {
            return None;
        }
        let n = dv + ends - p * p - p * h;
        let s = n / m;
        Some((0.5 * (s + m), 0.5 * (s - m)))
    };
    let (a1, h1, a2, a3, h3) = match variant {
        Dip::FirstPeak => {
            let (a3, a2) = pair(x, 0.0)?;
            (x, 0.0, a2, a3, 0.0)
        }
        Dip::SecondPeak => {
            let (a1, a2) = pair(x, 0.0)?;
            (a1, 0.0, a2, x, 0.0)
        }
        Dip::Acc0 => {
            let (a3, a2) = pair(big_a, x)?;
            (big_a, x, a2, a3, 0.0)
        }
        Dip::Acc1 => {
            let (a1, a2) = pair(big_a, x)?;
            (a1, 0.0, a2, big_a, x)
        }
        Dip::Acc0Acc1 => {
            // Trough: a2² − 2A·a2 − K = 0, a2 ≤ A; the holds share H = h1 + h3.
            let k = 2.0 * big_a * big_a - ends + big_a * (tt - 4.0 * big_a + a0 + af) - dv;
            let q = big_a * big_a + k;
            if q < 0.0 {
                return None;
            }
            let a2 = big_a - sqrt_pos(q);
            let hsum = tt - 4.0 * big_a + 2.0 * a2 + a0 + af;
            (big_a, x, a2, big_a, hsum - x)
        }
    };
    let t = [a1 - a0, h1, a1 - a2, 0.0, a3 - a2, h3, a3 - af];
    let slack = tolerance::NEGATIVE_DURATION * (1.0 + tt);
    let lim = tolerance::LIMIT * (f.amax - f.amin);
    if t.iter().any(|&ti| !(ti >= -slack))
        || a1 > big_a + lim
        || a3 > big_a + lim
        || a2 < f.amin - lim
    {
        return None;
    }
    Some(Shape {
        t: t.map(|ti| ti.max(0.0)),
        j: [1.0, 0.0, -1.0, 0.0, 1.0, 0.0, -1.0],
        level: [0.0, a1, 0.0, 0.0, 0.0, a3, 0.0],
        first_up: true,
        second_up: true,
    })
}

/// The real roots of c2·x² + c1·x + c0 (a degree drop handled).
fn quadratic(c2: f64, c1: f64, c0: f64) -> [Option<f64>; 2] {
    if c2 == 0.0 {
        return [if c1 == 0.0 { None } else { Some(-c0 / c1) }, None];
    }
    let disc = c1 * c1 - 4.0 * c2 * c0;
    if disc < 0.0 {
        return [None, None];
    }
    // The stable pair: q = −(c1 + sign(c1)·√disc)/2, roots q/c2 and c0/q.
    let r = sqrt_pos(disc);
    let q = -0.5 * (c1 + if c1 < 0.0 { -r } else { r });
    let x1 = q / c2;
    let x2 = if q == 0.0 { x1 } else { c0 / q };
    [Some(x1), Some(x2)]
}

/// The corners of a dip variant's domain: the values of its variable at which a segment
/// length or a peak reaches its bound (a ramp of zero length, a peak at the limit, the
/// trough at the minimum). The domain is an interval between such corners; near an
/// extremal duration it can be far narrower than any fixed sampling, so the scan samples
/// the corners themselves. With the given peak p, hold h and m = m0 + m1·x,
/// n = n0 + n1·x + n2·x² (see [`dip`]), the other peak q = (n/m + m)/2 and the trough
/// a2 = (n/m − m)/2 meet a level c where n − 2c·m ± m² = 0.
fn dip_corners(f: &Frame, variant: Dip, out: &mut [f64; MAX_CORNERS]) -> usize {
    let (a0, af, big_a) = (f.a0, f.af, f.amax);
    let dv = f.vf - f.v0;
    let ends = 0.5 * (a0 * a0 + af * af);
    let half = 0.5 * (f.t + a0 + af);
    // (m0, m1, n0, n1, n2, bound of the other peak at its own ramp's end)
    let (m0, m1, n0, n1, n2, other_end) = match variant {
        Dip::FirstPeak => (half, -1.0, dv + ends, 0.0, -1.0, af),
        Dip::SecondPeak => (half, -1.0, dv + ends, 0.0, -1.0, a0),
        Dip::Acc0 => (
            half - big_a,
            -0.5,
            dv + ends - big_a * big_a,
            -big_a,
            0.0,
            af,
        ),
        Dip::Acc1 => (
            half - big_a,
            -0.5,
            dv + ends - big_a * big_a,
            -big_a,
            0.0,
            a0,
        ),
        Dip::Acc0Acc1 => return 0,
    };
    let mut k = 0;
    let mut push = |x: Option<f64>| {
        if let Some(x) = x
            && x.is_finite()
            && let Some(slot) = out.get_mut(k)
        {
            *slot = x;
            k += 1;
        }
    };
    // The other peak at a level c: n − 2c·m + m² = 0.
    for c in [other_end, big_a] {
        for x in quadratic(
            n2 + m1 * m1,
            n1 - 2.0 * c * m1 + 2.0 * m0 * m1,
            n0 - 2.0 * c * m0 + m0 * m0,
        ) {
            push(x);
        }
    }
    // The trough at the minimum: n − 2c·m − m² = 0.
    let c = f.amin;
    for x in quadratic(
        n2 - m1 * m1,
        n1 - 2.0 * c * m1 - 2.0 * m0 * m1,
        n0 - 2.0 * c * m0 - m0 * m0,
    ) {
        push(x);
    }
    // The trough at the given peak (FirstPeak, SecondPeak: p = x): n − 2x·m − m² = 0.
    if matches!(variant, Dip::FirstPeak | Dip::SecondPeak) {
        for x in quadratic(
            n2 - 2.0 * m1 - m1 * m1,
            n1 - 2.0 * m0 - 2.0 * m0 * m1,
            n0 - m0 * m0,
        ) {
            push(x);
        }
    }
    // The other peak meeting the trough: m = 0.
    push(Some(-m0 / m1));
    k
}

/// Finds a root of `residual` on the sorted sample points `xs` for which `accept` (the
/// full check of the profile) holds; see the module documentation. Between a realizable
/// and an unrealizable sample at most `gap` apart the domain's edge is not searched: the
/// realizable one stands for it (see `dips`). Where no sign change holds such a root,
/// the sample closest to zero is offered (a tangency), if its residual is at most what
/// the check of a profile of `frame` tolerates ([`Frame::tolerable`]; beyond it no
/// profile passes; over the
/// 30,000 inputs of the 3-, 6- and 7-DOF worst-case sets each of the 314 offers of the
/// closest sample failed).
fn scan(
    xs: &[f64],
    sloped: &impl Fn(f64) -> Option<(f64, f64)>,
    margin: &impl Fn(f64) -> (f64, f64),
    increasing: bool,
    gap: f64,
    frame: &Frame,
    accept: &mut impl FnMut(f64) -> bool,
) -> bool {
    let residual = &|x: f64| sloped(x).map(|(r, _)| r);
    let mut prev: Option<(f64, Option<f64>)> = None;
    // The sample closest to a root: a tangency (a double root, as on the edge of the
    // feasible durations, just above an extremal one) shows no sign change.
    let mut closest: Option<(f64, f64)> = None;
    for &x in xs {
        let fx = residual(x);
        if let Some(v) = fx
            && closest.is_none_or(|(_, c)| abs(v) < c)
        {
            closest = Some((x, abs(v)));
        }
        if let Some((xp, fp)) = prev
            && xp < x
        {
            let hit = match (fp, fx) {
                (Some(a), Some(b)) => bracket(xp, a, x, b, sloped, increasing, accept),
                // A residual that grows over the domain has no root beyond its edge from
                // a sample already above zero (or before it from one below): the edge
                // search is spared.
                (Some(_), None) | (None, Some(_)) if x - xp <= gap => false,
                (Some(a), None) if !(increasing && a > 0.0) => {
                    let (xe, fe) = edge(xp, x, residual, margin);
                    bracket(xp, a, xe, fe, sloped, increasing, accept) || (xe > xp && accept(xe))
                }
                (None, Some(b)) if !(increasing && b < 0.0) => {
                    let (xe, fe) = edge(x, xp, residual, margin);
                    bracket(xe, fe, x, b, sloped, increasing, accept) || (xe < x && accept(xe))
                }
                (Some(_), None) | (None, Some(_)) => false,
                (None, None) => false,
            };
            if hit {
                return true;
            }
        }
        prev = Some((x, fx));
    }
    closest.is_some_and(|(x, r)| r <= frame.tolerable() && accept(x))
}

/// Whether `m` lies strictly between `a` and `b` (a bisection that can still shrink).
fn strictly_between(m: f64, a: f64, b: f64) -> bool {
    m > a.min(b) && m < a.max(b)
}

/// The last realizable point between `good` (realizable) and `bad`, and its residual.
/// Where the family has a continuous `margin` with a slope (its cruise time: realizable
/// where it is at least zero; NaN where there is none), the edge is its root, found by
/// Newton steps kept inside the bracket; otherwise by bisection. Either way
/// [`EDGE_BISECTIONS`] bounds the steps.
fn edge(
    good: f64,
    bad: f64,
    residual: &impl Fn(f64) -> Option<f64>,
    margin: &impl Fn(f64) -> (f64, f64),
) -> (f64, f64) {
    let (mut g, mut b) = (good, bad);
    let mut fg = residual(good).unwrap_or(0.0);
    let (mg, sg) = margin(good);
    let (mb, sb) = margin(bad);
    let sloped = mg >= 0.0 && mb < 0.0;
    // The Newton step from the last point evaluated (on either side), and the length of
    // the step before. The first from an end whose slope is finite (at a turning velocity
    // a vanishing ramp makes it infinite), else a bisection first.
    let first = if sg.is_finite() {
        g - mg / sg
    } else {
        b - mb / sb
    };
    let (mut x, mut newton) = (g, if sloped { first } else { f64::NAN });
    let mut last_step = f64::INFINITY;
    let mut tally = crate::stats::Tally::new(crate::stats::Loop::Step2Edge);
    for _ in 0..EDGE_BISECTIONS {
        tally.tick();
        // Newton while it stays in the bracket and at least halves its step; bisection
        // otherwise.
        let m = if strictly_between(newton, g, b) && 2.0 * abs(newton - x) <= last_step {
            newton
        } else {
            0.5 * (g + b)
        };
        last_step = abs(m - x);
        x = m;
        if !strictly_between(m, g, b) {
            break;
        }
        let (mm, sm) = if sloped {
            margin(m)
        } else {
            (f64::NAN, f64::NAN)
        };
        newton = m - mm / sm;
        match residual(m) {
            Some(fm) => {
                g = m;
                fg = fm;
                // On the edge: Newton would move by no more than rounding (the bad end of
                // the bracket may still lie far off; it need not come closer).
                if abs(newton - m) <= tolerance::EDGE_STEP * abs(m) {
                    break;
                }
            }
            None => b = m,
        }
        if abs(b - g) <= 4.0 * f64::EPSILON * abs(g).max(abs(b)) {
            break;
        }
    }
    (g, fg)
}

/// Bisects a sign change of `residual` on [lo, hi] and offers the root to `accept`.
fn bracket(
    lo: f64,
    flo: f64,
    hi: f64,
    fhi: f64,
    sloped: &impl Fn(f64) -> Option<(f64, f64)>,
    newton: bool,
    accept: &mut impl FnMut(f64) -> bool,
) -> bool {
    if flo == 0.0 {
        return accept(lo);
    }
    if fhi == 0.0 {
        return accept(hi);
    }
    if (flo < 0.0) == (fhi < 0.0) {
        return false;
    }
    // A residual that knows its slope (the cruise family) converges by Newton.
    // (Outside the family's domain the residual is NaN, which ends the search.)
    if newton {
        let f = |x: f64| sloped(x).unwrap_or((f64::NAN, f64::NAN));
        return accept(crate::roots::monotone_root(
            lo,
            flo,
            hi,
            fhi,
            tolerance::FIXED_NEWTON_STEP,
            &f,
        ));
    }
    illinois(lo, flo, hi, fhi, &|x| sloped(x).map(|(r, _)| r), accept)
}

/// Illinois search of a sign change (for residuals without a known slope).
fn illinois(
    mut lo: f64,
    mut flo: f64,
    mut hi: f64,
    fhi: f64,
    residual: &impl Fn(f64) -> Option<f64>,
    accept: &mut impl FnMut(f64) -> bool,
) -> bool {
    // Illinois (regula falsi that halves the weight of an end kept twice), with a
    // bisection step whenever an interpolation step fails to halve the interval: the
    // residual is smooth on most brackets (a few steps), merely continuous on some (the
    // bisection bound holds).
    let mut fhi = fhi;
    let mut side = 0_i8;
    let mut width = abs(hi - lo);
    // A residual this small is mostly the root to rounding (the residual of a linear
    // equation, as the held variant's is, comes out so at the first interpolation, after
    // which the far end of the bracket would only be bisected down to it). It is offered
    // once; should its profile miss the target, the search goes on.
    let mut zero = tolerance::BRACKET_RESIDUAL * abs(flo).max(abs(fhi));
    // The point offered for that residual, if its profile missed.
    let mut missed = f64::NAN;
    let mut tally = crate::stats::Tally::new(crate::stats::Loop::Step2Root);
    for k in 0..ROOT_BISECTIONS {
        tally.tick();
        let interpolated = hi - fhi * (hi - lo) / (fhi - flo);
        let bisect = k % 2 == 1 && abs(hi - lo) > 0.5 * width;
        if k % 2 == 1 {
            width = abs(hi - lo);
        }
        // Bisection steps are geometric across orders of magnitude (a root near zero in a
        // bracket reaching to 1).
        let m = if !bisect && strictly_between(interpolated, lo, hi) {
            interpolated
        } else {
            crate::roots::midpoint(lo.min(hi), lo.max(hi))
        };
        if !strictly_between(m, lo, hi) || abs(hi - lo) <= 2.0 * f64::EPSILON * abs(m) {
            break;
        }
        let Some(fm) = residual(m) else {
            break;
        };
        if fm == 0.0 {
            return accept(m);
        }
        if abs(fm) <= zero {
            if accept(m) {
                return true;
            }
            zero = -1.0;
            missed = m;
        }
        if (fm < 0.0) == (flo < 0.0) {
            lo = m;
            flo = fm;
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        } else {
            hi = m;
            fhi = fm;
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        }
    }
    let x = if abs(flo) <= abs(fhi) { lo } else { hi };
    // (Not the point that missed again, to rounding: the same profile.)
    !(abs(x - missed) <= 4.0 * f64::EPSILON * abs(x)) && accept(x)
}

/// Relative nudge (of the interval's width) of the points placed on both sides of each
/// corner, so that a domain narrower than the sampling still gets a point inside.
const CORNER_NUDGE: f64 = 1e-9;

/// Sample points over [lo, hi]: uniform, plus geometric toward `lo` (from 1e-12 of the
/// width), plus each corner inside and its two nudged neighbours, sorted. Unused slots
/// repeat `hi` (the scan skips repeated points).
fn spread(lo: f64, hi: f64, corners: &[f64], xs: &mut [f64; DIP_POINTS]) {
    let w = hi - lo;
    xs.fill(hi);
    let (uniform, rest) = xs.split_at_mut(DIP_SAMPLES + 1);
    for (k, x) in uniform.iter_mut().enumerate() {
        *x = lo + w * (k as f64) / (DIP_SAMPLES as f64);
    }
    let (geometric, near) = rest.split_at_mut(DIP_SAMPLES);
    let mut r = 1e-12;
    for x in geometric.iter_mut() {
        *x = lo + w * r;
        r *= GEOMETRIC_STEP;
    }
    let mut slots = near.iter_mut();
    for &c in corners {
        if !(c > lo && c < hi) {
            continue;
        }
        for x in [c - CORNER_NUDGE * w, c, c + CORNER_NUDGE * w] {
            if let Some(slot) = slots.next() {
                *slot = x.max(lo).min(hi);
            }
        }
    }
    sort(xs);
}

/// Ratio of consecutive geometric sample points: 10^(12 / [`DIP_SAMPLES`]), so that they
/// run from 1e-12 of the width to (nearly) all of it.
const GEOMETRIC_STEP: f64 = 3.162_277_660_168_379_5;

/// The ends of [lo, hi] and each corner inside with its two nudged neighbours, sorted: the
/// first, cheap pass of a dip scan (most roots lie between corners). Returns the count.
fn corner_points(lo: f64, hi: f64, corners: &[f64], xs: &mut [f64; DIP_POINTS]) -> usize {
    let w = hi - lo;
    let mut n = 0;
    let mut push = |x: f64| {
        if let Some(slot) = xs.get_mut(n) {
            *slot = x.max(lo).min(hi);
            n += 1;
        }
    };
    push(lo);
    push(hi);
    for &c in corners {
        if c > lo && c < hi {
            push(c - CORNER_NUDGE * w);
            push(c);
            push(c + CORNER_NUDGE * w);
        }
    }
    sort(xs.get_mut(..n).unwrap_or(&mut []));
    n
}

/// The cruise family's root by Newton's method from [`cruise_guess`] (the cruise velocity
/// that would cover the displacement in the whole duration, d/T, corrected for the
/// ramps; from d/T itself where the guess leaves the family's domain), with
/// a bracketed safeguarded search once a step crosses the root; `false` (the scans take
/// over) if a step leaves the family's domain or the velocity limits, or if no root is
/// found within [`GUESS_STEPS`]. A synchronized DOF mostly cruises, and this takes a
/// few evaluations where the scans' bracketing samples would take four more.
fn from_guess(
    f: &Frame,
    residual: &impl Fn(f64) -> Option<(f64, f64)>,
    accept: &mut impl FnMut(f64) -> bool,
) -> bool {
    let plain = (f.d / f.t).max(f.vmin).min(f.vmax);
    let mut x = cruise_guess(f, plain);
    let (mut r, mut slope) = match residual(x) {
        Some(v) => v,
        // The guess left the family's domain: from the plain one.
        None => {
            x = plain;
            let Some(v) = residual(x) else {
                return false;
            };
            v
        }
    };
    // The last step (0 before the first; see `roots::converged`).
    let mut last = 0.0;
    for _ in 0..GUESS_STEPS {
        if r == 0.0 {
            return accept(x);
        }
        let next = (x - r / slope).max(f.vmin).min(f.vmax);
        #[allow(clippy::float_cmp)] // exact: a step that the limits stop
        if !(next != x) {
            return false;
        }
        // Converged: the root lies within about the square of this step of `next`, which
        // the build's check measures (no residual is evaluated there).
        if crate::roots::converged(tolerance::FIXED_NEWTON_STEP, next - x, last, x) {
            return accept(next);
        }
        let Some((rn, sn)) = residual(next) else {
            return false;
        };
        if rn == 0.0 {
            return accept(next);
        }
        if (rn < 0.0) != (r < 0.0) {
            let (lo, flo, hi, fhi) = if x < next {
                (x, r, next, rn)
            } else {
                (next, rn, x, r)
            };
            let g = |v: f64| residual(v).unwrap_or((f64::NAN, f64::NAN));
            // From the Newton point of the newer iterate (the root of its tangent, mostly
            // far closer than the chord's), the secant point if it leaves the bracket.
            let newton = next - rn / sn;
            let start = if newton > lo && newton < hi {
                newton
            } else {
                lo - flo * (hi - lo) / (fhi - flo)
            };
            return accept(crate::roots::monotone_root_from(
                lo,
                flo,
                hi,
                start,
                tolerance::FIXED_NEWTON_STEP,
                &g,
            ));
        }
        last = abs(next - x);
        (x, r, slope) = (next, rn, sn);
    }
    false
}

/// A first guess for the cruise velocity of duration `f.t`, better than the mean velocity
/// d/T (`plain`): each ramp k, of duration τk from velocity vk to the cruise velocity vc,
/// covers about τk·(vk + vc)/2 (exactly so for a ramp that starts and ends at zero
/// acceleration, whose velocity is symmetric about its midpoint), so
/// d ≈ vc·T − τ1·(vc − v0)/2 − τ2·(vc − vf)/2, solved for vc with the ramps' durations
/// taken at `plain`. Measured on 500 6-DOF inputs: 15 % fewer residual evaluations than
/// from d/T (a second such step gained nothing more).
fn cruise_guess(f: &Frame, plain: f64) -> f64 {
    let r = ramps(f, plain);
    let (t1, t2) = (r.r1.duration(), r.r2.duration());
    let vc = (f.d - 0.5 * (t1 * f.v0 + t2 * f.vf)) / (f.t - 0.5 * (t1 + t2));
    if vc.is_finite() {
        vc.max(f.vmin).min(f.vmax)
    } else {
        plain
    }
}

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
    duration: f64,
    stages: Stages,
    out: &mut Profile,
) -> bool {
    if !(duration > 0.0) {
        return false;
    }
    let u = *units;
    // Builds the candidate in `out` and checks it.
    let mut build = |f: &Frame, shape: Option<Shape>| -> bool {
        let Some(sh) = shape else {
            return false;
        };
        let sgn = if f.up { 1.0 } else { -1.0 };
        let kind = ProfileKind::from_lobes(
            f.up == sh.first_up,
            f.up == sh.second_up,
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
    };

    // Cruise family, in the given orientation (its ramps turn either way by themselves).
    let f = Frame::new(pr, &u, true, duration);
    let residual = |vc: f64| cruise_residual(&f, vc);
    let first = stages != Stages::Rest;
    if first && from_guess(&f, &residual, &mut |vc| build(&f, cruise(&f, vc))) {
        return true;
    }
    let mut xs = [0.0; MAX_POINTS];
    let mut n = 0;
    {
        let mut push = |x: f64| {
            if let Some(slot) = xs.get_mut(n)
                && x >= f.vmin
                && x <= f.vmax
            {
                *slot = x;
                n += 1;
            }
        };
        let (v0, a0, vf, af) = (f.v0, f.a0, f.vf, f.af);
        // The ends, and the velocities at which a ramp turns direction: there the ramps'
        // time τ1 + τ2 is least (it falls below the lower one, rises above the upper
        // one, and is concave between them), so each of the at most two pieces of the
        // family's domain holds one of them. Then the kinks where a ramp reaches the
        // acceleration limit, and zero.
        for x in [
            f.vmin,
            f.vmax,
            v0 + 0.5 * a0 * abs(a0),
            vf - 0.5 * af * abs(af),
            0.0,
            v0 - 0.5 * a0 * a0 + f.amax * f.amax,
            v0 + 0.5 * a0 * a0 - f.amin * f.amin,
            vf + 0.5 * af * af - f.amax * f.amax,
            vf - 0.5 * af * af + f.amin * f.amin,
        ] {
            push(x);
        }
    }
    let breaks = n;
    // The displacement grows with vc on each piece of the domain (`cruise_residual`), so
    // the ends and the turning velocities bracket the root of either piece: they are
    // tried first. The kinks and the subdivisions between them only where that finds
    // none (a piece of the domain between two samples, a tangency).
    let mut few = [0.0; 4];
    for (slot, &x) in few.iter_mut().zip(xs.iter()) {
        *slot = x;
    }
    let few = few.get_mut(..breaks.min(4)).unwrap_or(&mut []);
    sort(few);
    // The cruise time less a few ulps of the duration: its root, where the edge search
    // aims, lies just inside the family's domain, so that Newton's iterates end on it from
    // either side.
    let aim = tolerance::EDGE_AIM * f.t;
    let margin = |vc: f64| {
        let (m, slope) = cruise_margin(&f, vc);
        (m - aim, slope)
    };
    if first
        && scan(few, &residual, &margin, true, 0.0, &f, &mut |vc| {
            build(&f, cruise(&f, vc))
        })
    {
        return true;
    }
    if stages == Stages::Quick {
        return false;
    }
    // The dip family's ends and corners (cheap, and where its roots mostly lie) before the
    // cruise family's dense samples: where neither the guess nor the ends bracket a cruise
    // root, the duration is mostly one only a dip profile takes.
    if dips(pr, &u, duration, false, &mut build) {
        return true;
    }
    sort(xs.get_mut(..breaks).unwrap_or(&mut []));
    for k in 1..breaks {
        let (Some(&lo), Some(&hi)) = (xs.get(k - 1), xs.get(k)) else {
            break;
        };
        for s in 1..CRUISE_SUBDIVISIONS {
            if let Some(slot) = xs.get_mut(n) {
                *slot = lo + (hi - lo) * (s as f64) / (CRUISE_SUBDIVISIONS as f64);
                n += 1;
            }
        }
    }
    let pts = xs.get_mut(..n).unwrap_or(&mut []);
    sort(pts);
    if scan(pts, &residual, &margin, true, 0.0, &f, &mut |vc| {
        build(&f, cruise(&f, vc))
    }) {
        return true;
    }
    dips(pr, &u, duration, true, &mut build)
}

/// The dip family, both orientations, every variant: at its ends and corners, or (with
/// `dense`) at the dense spreads; `build` checks a root's profile.
fn dips(
    pr: &DofProblem,
    u: &Units,
    duration: f64,
    dense: bool,
    build: &mut impl FnMut(&Frame, Option<Shape>) -> bool,
) -> bool {
    let mut xs = [0.0; DIP_POINTS];
    // The orientation whose lobes point the way the velocity changes first: a dip profile
    // keeps its acceleration's sign but for the dip, so that is where its roots mostly lie
    // (either orientation's root is a valid profile; the order only saves work).
    let rising = pr.vf >= pr.v0;
    for up in [rising, !rising] {
        let f = Frame::new(pr, u, up, duration);
        for variant in [
            Dip::FirstPeak,
            Dip::SecondPeak,
            Dip::Acc0,
            Dip::Acc1,
            Dip::Acc0Acc1,
        ] {
            // Peaks from their lower end (the corner of a zero-length ramp) to the
            // limit; holds from zero up to the whole duration (or both holds' sum).
            let (lo, hi) = match variant {
                Dip::FirstPeak => (f.a0, f.amax),
                Dip::SecondPeak => (f.af, f.amax),
                Dip::Acc0 | Dip::Acc1 => (0.0, f.t),
                Dip::Acc0Acc1 => match dip(&f, Dip::Acc0Acc1, 0.0) {
                    Some(sh) => (0.0, sh.t[5]),
                    None => continue,
                },
            };
            if !(hi > lo) {
                continue;
            }
            let mut corners = [0.0; MAX_CORNERS];
            let nc = dip_corners(&f, variant, &mut corners);
            let corners = corners.get(..nc).unwrap_or(&[]);
            let n = if dense {
                spread(lo, hi, corners, &mut xs);
                DIP_POINTS
            } else {
                corner_points(lo, hi, corners, &mut xs)
            };
            let residual =
                |x: f64| dip(&f, variant, x).map(|sh| (sh.travel(f.v0, f.a0) - f.d, f64::NAN));
            let no_margin = |_: f64| (f64::NAN, f64::NAN);
            // The domain's edges are corners (`dip_corners` has every bound of every
            // segment and level), each a sample with its nudged neighbours, so the last
            // realizable sample before an unrealizable one is the edge, to within the
            // nudge: a search beyond it would only chase the slack that `dip` allows past
            // a corner (whose clamped profiles come out short and fail the check).
            if scan(
                xs.get(..n).unwrap_or(&[]),
                &residual,
                &no_margin,
                false,
                f64::INFINITY,
                &f,
                &mut |x| build(&f, dip(&f, variant, x)),
            ) {
                return true;
            }
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Frame and cruise velocity number `k` of a fixed pseudo-random set: both ramps rising
    /// or falling, triangles and trapezoids.
    fn sample_frame(k: u32) -> (Frame, f64) {
        let h = |m: u32| (f64::from((k.wrapping_mul(m) >> 3) % 1000) / 500.0) - 1.0;
        let f = Frame {
            up: true,
            v0: 1.5 * h(2_654_435_761),
            a0: 0.9 * h(2_246_822_519),
            d: 0.0,
            vf: 1.5 * h(3_266_489_917),
            af: 0.9 * h(668_265_263),
            vmax: 2.0,
            vmin: -2.0,
            amax: 1.0,
            amin: -1.0,
            t: 20.0 + 10.0 * h(374_761_393),
            p_abs: 0.0,
        };
        (f, 1.9 * h(1_103_515_245))
    }

    /// The closed-form slope of the cruise margin (the cruise time) matches a central
    /// difference, on every piece.
    #[test]
    fn margin_slope_is_the_derivative() {
        let mut checked = 0;
        for k in 0..4000_u32 {
            let (f, vc) = sample_frame(k);
            let e = 1e-6;
            let (_, slope) = cruise_margin(&f, vc);
            let fd = (cruise_margin(&f, vc + e).0 - cruise_margin(&f, vc - e).0) / (2.0 * e);
            if (fd - slope).abs() > 1e-4 * (1.0 + slope.abs()) {
                // A kink between the two points (a ramp turning or reaching its limit).
                let left = (cruise_margin(&f, vc).0 - cruise_margin(&f, vc - e).0) / e;
                let right = (cruise_margin(&f, vc + e).0 - cruise_margin(&f, vc).0) / e;
                assert!(
                    (left - slope).abs() <= 1e-3 * (1.0 + slope.abs())
                        || (right - slope).abs() <= 1e-3 * (1.0 + slope.abs()),
                    "slope {slope}, difference {fd}, vc {vc}, {f:?}"
                );
            }
            checked += 1;
        }
        assert!(checked > 3000, "only {checked} points checked");
    }

    /// The closed-form slope of the cruise residual matches a central difference, on every
    /// piece (rising and falling ramps, triangles and trapezoids).
    #[test]
    fn cruise_slope_is_the_derivative() {
        let mut checked = 0;
        for k in 0..4000_u32 {
            let (f, vc) = sample_frame(k);
            let e = 1e-6;
            let (Some((_, slope)), Some((lo, _)), Some((hi, _))) = (
                cruise_residual(&f, vc),
                cruise_residual(&f, vc - e),
                cruise_residual(&f, vc + e),
            ) else {
                continue;
            };
            let fd = (hi - lo) / (2.0 * e);
            assert!(slope > 0.0, "slope {slope} at vc {vc} for {f:?}");
            assert!(
                (fd - slope).abs() <= 1e-4 * (1.0 + slope),
                "slope {slope}, difference {fd}, vc {vc}, {f:?}"
            );
            checked += 1;
        }
        assert!(checked > 3000, "only {checked} points checked");
    }
}
