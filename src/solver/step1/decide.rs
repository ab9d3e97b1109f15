//! The decisions that end or narrow step 1's search before any equation is solved:
//! whether the plateau profile is provably optimal ([`plateau_decides`]), and which
//! orientation holds the optimum ([`orientation_decides`], with [`gap_decides`] where the
//! feasible durations have a gap).

use super::super::R;
use super::super::math::{abs, sqrt_pos};
use super::super::problem::Oriented;
use super::super::tolerance;
use crate::float::sealed::Elementary as _;

/// Whether a valid plateau profile in orientation `o` is the optimum, without looking at
/// any other family: the motion never runs backward on its fastest rise (v0 ≥ 0 where
/// a0 ≥ 0; the velocity at which a0 < 0 is braked to zero, v0 − a0²/2, at least 0) and
/// arrives forward and slowing down (vf ≥ 0, af ≤ 0).
///
/// Proof. Let R(t) be the velocity of the rise (full jerk up, hold, full jerk down onto V,
/// then V) and F(τ) that of the fall read backward from the end. Every trajectory inside the
/// limits has v(t) ≤ R(t): while R ramps up or holds, its acceleration is the largest
/// possible; while it ramps down it brakes exactly onto V, and a trajectory above it would
/// need less acceleration there, so the gap could only have opened earlier. Likewise
/// v(t) ≤ F(T − t) for a trajectory of duration T. Hence its displacement is at most
/// Φ(T) = ∫₀ᵀ min(R(t), F(T − t)) dt, and
/// Φ′(T) = min(R(T), F(0)) + ∫ F′(T − t) dt over the t where F(T − t) < R(t). Under the
/// conditions R ≥ 0 (its least value is v0, or v0 − a0²/2 where it first brakes a0 < 0),
/// F(0) = vf ≥ 0 and F is non-decreasing (af ≤ 0: read backward, the fall never
/// decelerates), so Φ′ ≥ 0; the plateau profile's velocity is min(R(t), F(T − t)), so it
/// attains Φ at its own duration, and no shorter trajectory covers the displacement.
pub(super) fn plateau_decides(o: &Oriented) -> bool {
    let rise_forward = if o.a0 >= 0.0 {
        o.v0 >= 0.0
    } else {
        o.v0 - 0.5 * o.a0 * o.a0 >= 0.0
    };
    rise_forward && o.vf >= 0.0 && o.af <= 0.0
}

/// The orientation of the optimum, where it is decided: `Some(true)` for up, `Some(false)`
/// for down, from the problem in the up orientation `up` and its mirror `down`.
///
/// Let P* be the fastest motion from (v0, a0) to (vf, af) with no regard to position
/// (two ramps, held at an acceleration limit where the peak or trough would pass it), T*
/// its duration and d* its displacement. At each duration T the displacements that
/// end on (vf, af) inside the limits form an interval [dmin(T), dmax(T)] (the motion is
/// linear in the jerk and the limits are convex), which at T* is the single point d*.
/// Where every duration from T* on is feasible for the velocity and the acceleration, the
/// interval moves continuously with T, so a displacement d > d* is first reached at its
/// upper end: the optimum maximizes the displacement for its duration. By Pontryagin's
/// principle its jerk then follows the sign of the acceleration's adjoint, a convex
/// quadratic in time on the unconstrained arcs: +, −, + with the holds between, the up
/// orientation. Likewise d < d* decides down.
///
/// The durations from T* on have a gap where the least velocity gain a motion of duration
/// T can have (its acceleration at least the V of full jerk down from a0 and up to af,
/// trough (a0 + af − T)/2) exceeds vf − v0 at its largest, (a0² + af²)/2 where the trough
/// touches zero, after T*: a0 + af > T* and vf − v0 < (a0² + af²)/2 (mirrored:
/// T* < −(a0 + af) and vf − v0 > −(a0² + af²)/2, decided as that in the mirror,
/// `gap_decides`). Where d lies within [`tolerance::ORIENTATION_BAND`] of a displacement
/// the rule compares it with, nothing is decided. The continuity under the velocity limit
/// is not proven here; the test `orientation_decision_is_exact` compares the decision with
/// the exhaustive search on random problems, directional limits among them.
///
/// The second value says whether it was decided without a gap. Then P* is the
/// only motion of two ramps (held or not) that reaches the target velocity and
/// acceleration (the other kind needs a trough or peak beyond a0 and af, which the single
/// ramp's velocity gain rules out), and its displacement lies off the target's by more than
/// the band: every corner ([`corners`](super::corners::corners)) misses the target, and none is offered.
pub(super) fn orientation_decides(up: &Oriented, down: &Oriented) -> (Option<bool>, bool) {
    let (v0, a0, vf, af) = (up.v0, up.a0, up.vf, up.af);
    let dv = up.dv;
    let spread = 0.5 * (a0 * a0 + af * af);
    // The velocity gain of the single ramp from a0 to af; above it the fastest motion
    // rises first, below it falls first.
    let ramp = 0.5 * abs(af - a0) * (a0 + af);
    // A ramp that does not cross zero acceleration and meets the target velocity (within
    // the band) is the fastest motion, and a discontinuity of P*: just past it the gain
    // needs a lobe beyond |a0| or |af| on the other side of zero, the branch taken below.
    // Rounding picks either branch there, and the target is the ramp's end: undecided.
    let band = tolerance::ORIENTATION_BAND * (abs(v0) + abs(vf) + spread);
    if a0 * af > 0.0 && abs(dv - ramp) <= band {
        return (None, false);
    }
    let fastest = if dv >= ramp {
        two_ramps(up, 1.0, sqrt_pos(dv + spread), dv + spread)
    } else {
        {
            let trough = -sqrt_pos(spread - dv);
            two_ramps(up, -1.0, trough, trough * trough)
        }
    };
    if a0 + af > fastest.duration && dv < spread {
        return (gap_decides(up, &fastest), false);
    }
    if -(a0 + af) > fastest.duration && dv > -spread {
        // (In the mirror the same gap, below the V of the acceleration.)
        let mirrored = two_ramps(down, 1.0, sqrt_pos(-dv + spread), -dv + spread);
        return (gap_decides(down, &mirrored).map(|u| !u), false);
    }
    let side = fastest.side(up);
    (side, side.is_some())
}

/// The orientation of the optimum where the durations of `o` have the gap of
/// [`orientation_decides`] (a0 + af > T*, vf − v0 < (a0² + af²)/2), `fastest` its P*.
/// With S = (a0² + af²)/2 − (vf − v0), the durations up to the V of trough +√S (a
/// motion whose acceleration stays positive, the only one of its duration, displacement
/// d₁) are feasible, then none until the V of trough −√S (held at Am where it passes it;
/// again the only one, displacement d₂), then every one. Within each of the two stretches
/// the interval moves continuously from a single point, so the optimum is up where d lies
/// above that point and down below it: above or below both d* and d₂ decides either
/// way; between d* and d₁ the first stretch holds d (its interval passes through every
/// displacement between them), and d* decides; beyond the bounds that [`jerk_bounds`]
/// (else [`lens_low`]) puts on the first stretch's displacements, only the second holds
/// d, and d₂ decides.
pub(super) fn gap_decides(o: &Oriented, fastest: &Fastest) -> Option<bool> {
    let s = 0.5 * (o.a0 * o.a0 + o.af * o.af) - o.dv;
    let root = sqrt_pos(s);
    let first_end = Fastest::of(o, -1.0, [o.a0 - root, 0.0, o.af - root]);
    let second = two_ramps(o, -1.0, -root, root * root);
    let (near, far) = (fastest.side(o)?, second.side(o)?);
    if near == far {
        return Some(near);
    }
    let band = first_end.band(o);
    let (lo, hi) = if fastest.p <= first_end.p {
        (fastest.p, first_end.p)
    } else {
        (first_end.p, fastest.p)
    };
    if o.d > lo + band && o.d < hi - band {
        return Some(near);
    }
    // Outside the first stretch's displacements altogether: the second's decides.
    let (t_lo, t_hi) = (fastest.duration, first_end.duration);
    // (The jerk's bounds first: the cheaper, and mostly the tighter.)
    let (least, most) = jerk_bounds(o, t_lo, t_hi);
    if o.d < least - band || o.d > most + band {
        return Some(far);
    }
    let least = lens_low(o.v0, o.a0, o.vf, o.af, t_lo, t_hi);
    let most = -lens_low(-o.vf, o.af, -o.v0, o.a0, t_lo, t_hi);
    (o.d < least - band || o.d > most + band).then_some(far)
}

/// Bounds on the displacement of every motion of `o` from (v0, a0) to (vf, af) whose
/// duration T lies in [lo, hi] (at least |af − a0|): [`gap_decides`]'s first stretch,
/// where they are mostly far tighter than [`lens_low`]'s. The jerk limits keep the acceleration at least
/// L(t) = max(a0 − t, af − (T − t)), whose two ramps meet at tc = (a0 − af + T)/2; with
/// D = vf·T − ∫ t·a dt = v0·T + ∫ (T − t)·a dt, every such motion covers at most
/// U(T) = vf·T − ∫ t·L dt and at least B(T) = v0·T + ∫ (T − t)·L dt. With e = a0 − af
/// (integrated with sympy):
/// U = (3T³ − 3T²(a0 + 3af) − 3T·e² + 24T·vf − e³)/24,
/// B = (−3T³ + 3T²(3a0 + af) + 3T·e² + 24T·v0 − e³)/24,
/// whose slopes are quadratics in T: the extremes over [lo, hi] lie at an end or at one of
/// their roots. Returns (least, most); NaN-safe (a bound that comes out NaN is none).
pub(super) fn jerk_bounds(o: &Oriented, lo: R, hi: R) -> (R, R) {
    let (v0, a0, vf, af) = (o.v0, o.a0, o.vf, o.af);
    let e = a0 - af;
    let (e2, e3) = (e * e, e * e * e);
    let most_at = |t: R| {
        (t * (t * (3.0 * t - 3.0 * (a0 + 3.0 * af)) - 3.0 * e2 + 24.0 * vf) - e3) * (1.0 / 24.0)
    };
    let least_at = |t: R| {
        (t * (t * (-3.0 * t + 3.0 * (3.0 * a0 + af)) + 3.0 * e2 + 24.0 * v0) - e3) * (1.0 / 24.0)
    };
    // The roots in (lo, hi) of the slope c2·T² + c1·T + c0, and the bound's extreme.
    let extreme = |c2: R, c1: R, c0: R, at: &dyn Fn(R) -> R, most: bool| {
        let pick = |x: R, y: R| if most { x.fmax(y) } else { x.fmin(y) };
        let mut best = pick(at(lo), at(hi));
        let disc = c1 * c1 - 4.0 * c2 * c0;
        if disc >= 0.0 {
            let r = sqrt_pos(disc);
            for t in [(-c1 - r) / (2.0 * c2), (-c1 + r) / (2.0 * c2)] {
                if t > lo && t < hi {
                    best = pick(best, at(t));
                }
            }
        }
        best
    };
    let most = extreme(
        3.0 / 8.0,
        -0.25 * (a0 + 3.0 * af),
        vf - 0.125 * e2,
        &most_at,
        true,
    );
    let least = extreme(
        -3.0 / 8.0,
        0.25 * (3.0 * a0 + af),
        v0 + 0.125 * e2,
        &least_at,
        false,
    );
    (
        if least.is_nan() {
            R::NEG_INFINITY
        } else {
            least
        },
        if most.is_nan() { R::INFINITY } else { most },
    )
}

/// A lower bound on the displacement of every motion from (v0, a0) to (vf, af) whose
/// acceleration stays positive, over the durations [lo, hi] (at least |af − a0|; a0, af >
/// 0): the first stretch of [`gap_decides`]. Such a motion's velocity is at least
/// g1(t) = v0 + the least gain from a0 (full jerk down, no lower than zero) and at least
/// g2(T − t) = vf − the most gain into af (full jerk up, read backward): its displacement
/// is at least L(T) = ∫ max(g1(t), g2(T − t)) dt. The two curves cross once (their
/// difference falls, since T ≥ a0 − af), at a value c(T) that grows with T, and
/// L′(T) = c(T): L is convex, least at an end or where c = 0. (The largest displacement is
/// bounded by the same function of the motion reversed and mirrored.) NaN-safe: a bound
/// that comes out NaN is −∞.
pub(super) fn lens_low(v0: R, a0: R, vf: R, af: R, lo: R, hi: R) -> R {
    let b0 = v0 + 0.5 * a0 * a0;
    let g1 = |t: R| {
        if t <= a0 { v0 + t * (a0 - 0.5 * t) } else { b0 }
    };
    // ∫₀ᵗ g1 and ∫₀^τ g2.
    let int1 = |t: R| {
        if t <= a0 {
            t * (v0 + t * (0.5 * a0 - t * (1.0 / 6.0)))
        } else {
            a0 * (v0 + a0 * a0 * (1.0 / 3.0)) + b0 * (t - a0)
        }
    };
    let int2 = |tau: R| tau * (vf - tau * (0.5 * af + tau * (1.0 / 6.0)));
    // Where the curves cross for duration T (on g1's ramp the equation is linear in t,
    // on its plateau quadratic in τ = T − t).
    let cross = |t_total: R| {
        let t = (vf - v0 - af * t_total - 0.5 * t_total * t_total) / (a0 - af - t_total);
        let t = if t >= 0.0 && t <= a0 {
            t
        } else {
            t_total - (sqrt_pos(af * af + 2.0 * (vf - b0)) - af)
        };
        t.fmax(0.0).fmin(t_total)
    };
    let at = |t_total: R| {
        let t = cross(t_total);
        (int1(t) + int2(t_total - t), g1(t))
    };
    let (low_end, low_slope) = at(lo);
    let (high_end, high_slope) = at(hi);
    let least = if low_slope >= 0.0 {
        low_end
    } else if high_slope <= 0.0 {
        high_end
    } else {
        // Both curves at zero: g1 on its ramp (b0 > 0 > v0), g2 at τ with vf = af·τ + τ²/2.
        let t0 = a0 - sqrt_pos(a0 * a0 + 2.0 * v0);
        let tau0 = sqrt_pos(af * af + 2.0 * vf) - af;
        int1(t0) + int2(tau0)
    };
    if least.is_nan() {
        R::NEG_INFINITY
    } else {
        least
    }
}

/// A two-ramp motion of [`orientation_decides`]: its displacement, duration and travel
/// (the scale of its displacement's rounding).
pub(super) struct Fastest {
    pub(super) p: R,
    pub(super) duration: R,
    pub(super) travel: R,
}

impl Fastest {
    /// The motion of `o` with jerk (j, 0, −j) for the normalized durations `t`.
    pub(super) fn of(o: &Oriented, j: R, t: [R; 3]) -> Self {
        let (mut p, mut v, mut a) = (0.0, o.v0, o.a0);
        let (mut duration, mut travel) = (0.0, 0.0);
        for (&ti, jerk) in t.iter().zip([j, 0.0, -j]) {
            let ti = ti.fmax(0.0);
            travel += ti * (abs(v) + ti * (0.5 * abs(a) + ti * (1.0 / 6.0)));
            (p, v, a) = super::super::profile::integrate(p, v, a, jerk, ti);
            duration += ti;
        }
        Self {
            p,
            duration,
            travel,
        }
    }

    /// [`tolerance::ORIENTATION_BAND`] of the displacements and travel.
    pub(super) fn band(&self, o: &Oriented) -> R {
        tolerance::ORIENTATION_BAND * (abs(o.d) + abs(self.p) + o.p_abs + self.travel)
    }

    /// Up where the displacement of `o` lies above this motion's, down below; `None`
    /// within the band.
    pub(super) fn side(&self, o: &Oriented) -> Option<bool> {
        (abs(o.d - self.p) > self.band(o)).then_some(o.d > self.p)
    }
}

/// The motion of `o` with jerk (j, 0, −j), j = ±1, whose extreme acceleration is `level`
/// (a peak where j = 1, a trough ≤ 0 where j = −1) of square `level_sq`, held at the limit
/// in that direction where `level` passes it (the hold makes up the velocity of the part
/// of the lobe beyond the limit), ending on the target acceleration.
pub(super) fn two_ramps(o: &Oriented, j: R, level: R, level_sq: R) -> Fastest {
    let lim = if j > 0.0 { o.amax } else { o.amin };
    if j * level <= j * lim {
        Fastest::of(o, j, [j * (level - o.a0), 0.0, j * (level - o.af)])
    } else {
        let hold = j * (level_sq - lim * lim) / lim;
        Fastest::of(o, j, [j * (lim - o.a0), hold, j * (lim - o.af)])
    }
}
