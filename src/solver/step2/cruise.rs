//! The cruise family: a velocity ramp from the start to (vc, 0), a cruise at vc, a ramp
//! from (vc, 0) to the target.
//!
//! Each ramp is the fastest change of velocity at full jerk (a triangle in acceleration,
//! or a trapezoid held at the acceleration limit), in closed form given vc ([`ramp_to`],
//! [`ramp_from`]); the cruise takes the rest of the duration. One equation remains: the
//! displacement D(vc), continuous and piecewise smooth (its pieces end where a ramp turns
//! direction or reaches the acceleration limit), which grows strictly with vc and has a
//! closed-form slope ([`cruise_residual`]). It is solved by Newton's method from a first
//! guess ([`from_guess`]), else by scanning the breakpoints of its pieces
//! ([`Samples`]).

use super::super::R;
use super::super::math::{abs, sort, sqrt_pos};
use super::super::roots::scan;
use super::super::tolerance;
use super::frame::Frame;
use super::shape::Shape;
use crate::bounds::{CRUISE_SUBDIVISIONS, GUESS_STEPS, MAX_POINTS};
use crate::float::sealed::Elementary as _;

/// A fastest change of velocity at full jerk: segments of jerk (s, 0, −s).
#[derive(Clone, Copy, Debug)]
struct Ramp {
    s: R,
    t: [R; 3],
}

impl Ramp {
    fn duration(&self) -> R {
        self.t[0] + self.t[1] + self.t[2]
    }

    /// The acceleration of its hold (the limit in its direction).
    fn level(&self, f: &Frame) -> R {
        if self.s > 0.0 { f.o.amax } else { f.o.amin }
    }
}

/// The ramp from (v, a) to (vc, 0). It rises when vc lies at or above the velocity at
/// which the acceleration can first be brought to zero, v + a·|a|/2, and falls otherwise.
/// Rising, its peak ap has ap² = vc − v + a²/2 (at least a), held at `amax` where it would
/// exceed it, for h = (vc − v − amax² + a²/2)/amax; falling, it is the rising ramp of the
/// problem mirrored (every sign flipped, the limits (amax, amin) → (−amin, −amax)).
//
// The mirrored branches are written out: as two inlined calls of one rising ramp (and
// `ramp_from` as this ramp time-reversed), LLVM merges them into one ramp that selects
// between their arguments, which costs more on step 2's hottest path than the branches.
fn ramp_to(v: R, a: R, vc: R, amax: R, amin: R) -> Ramp {
    if vc >= v + 0.5 * a * abs(a) {
        let ap = sqrt_pos(vc - v + 0.5 * a * a).fmax(a);
        if ap > amax {
            let h = (vc - v - amax * amax + 0.5 * a * a) / amax;
            Ramp {
                s: 1.0,
                t: [amax - a, h.fmax(0.0), amax],
            }
        } else {
            Ramp {
                s: 1.0,
                t: [ap - a, 0.0, ap],
            }
        }
    } else {
        let am = (-sqrt_pos(v - vc + 0.5 * a * a)).fmin(a);
        if am < amin {
            let h = (vc - v + amin * amin - 0.5 * a * a) / amin;
            Ramp {
                s: -1.0,
                t: [a - amin, h.fmax(0.0), -amin],
            }
        } else {
            Ramp {
                s: -1.0,
                t: [a - am, 0.0, -am],
            }
        }
    }
}

/// The ramp from (vc, 0) to (vf, af), by time reversal: a motion run backwards with its
/// signs flipped keeps its velocity and jerk and flips its acceleration, so this ramp is
/// [`ramp_to`]'s from (vf, −af) to (vc, 0) under the limits (−amin, −amax), its segments
/// reversed (and so its jerk's sign at each end), here with the reversal worked into each
/// branch. It rises when the velocity at which the target's acceleration began,
/// vf − af·|af|/2, lies at or above vc, that is where the reversed ramp falls; at the tie,
/// where either is a single segment, it rises (the direction names the zero-length lobe in
/// the profile's kind).
fn ramp_from(vc: R, vf: R, af: R, amax: R, amin: R) -> Ramp {
    if vf - 0.5 * af * abs(af) >= vc {
        let ap = sqrt_pos(vf - vc + 0.5 * af * af).fmax(af);
        if ap > amax {
            let h = (vf - vc - amax * amax + 0.5 * af * af) / amax;
            Ramp {
                s: 1.0,
                t: [amax, h.fmax(0.0), amax - af],
            }
        } else {
            Ramp {
                s: 1.0,
                t: [ap, 0.0, ap - af],
            }
        }
    } else {
        let am = (-sqrt_pos(vc - vf + 0.5 * af * af)).fmin(af);
        if am < amin {
            let h = (vf - vc + amin * amin - 0.5 * af * af) / amin;
            Ramp {
                s: -1.0,
                t: [-amin, h.fmax(0.0), af - amin],
            }
        } else {
            Ramp {
                s: -1.0,
                t: [-am, 0.0, af - am],
            }
        }
    }
}

/// The two ramps of the cruise family at cruise velocity `vc`, the cruise time they leave,
/// and the magnitudes of their peak (or held) accelerations.
struct Ramps {
    r1: Ramp,
    r2: Ramp,
    t4: R,
    p1: R,
    p2: R,
}

#[inline(always)]
fn ramps(f: &Frame, vc: R) -> Ramps {
    let r1 = ramp_to(f.o.v0, f.o.a0, vc, f.o.amax, f.o.amin);
    let r2 = ramp_from(vc, f.o.vf, f.o.af, f.o.amax, f.o.amin);
    Ramps {
        t4: f.t - r1.duration() - r2.duration(),
        p1: abs(f.o.a0 + r1.s * r1.t[0]),
        p2: r2.t[0],
        r1,
        r2,
    }
}

/// The cruise family at cruise velocity `vc`: `None` where the ramps alone outlast the
/// duration.
fn cruise(f: &Frame, vc: R) -> Option<Shape> {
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
fn cruise_residual(f: &Frame, vc: R) -> Option<(R, R)> {
    let Ramps { r1, r2, t4, p1, p2 } = ramps(f, vc);
    if !(t4 >= 0.0) {
        return None;
    }
    // The ramps integrated (their holds exactly at the limit), the cruise exactly at vc.
    let ramp = |v: R, a: R, r: &Ramp, level: R| {
        let [t1, h, t3] = r.t;
        let (p, v, a) = super::super::profile::integrate(0.0, v, a, r.s, t1);
        let a = if h > 0.0 { level } else { a };
        let (p, v, a) = super::super::profile::integrate(p, v, a, 0.0, h);
        super::super::profile::integrate(p, v, a, -r.s, t3).0
    };
    let (d1, cruise, d2) = (
        ramp(f.o.v0, f.o.a0, &r1, r1.level(f)),
        vc * t4,
        ramp(vc, 0.0, &r2, r2.level(f)),
    );
    let r = d1 + cruise + d2 - f.o.d;
    // Zero where it is its terms' rounding: no search can get it closer (a cruise
    // velocity near zero would otherwise be bisected down to the smallest numbers while
    // the residual flips by an ulp), and every root search takes a zero as it is.
    let rounding = tolerance::CRUISE_RESIDUAL_ULPS
        * R::EPSILON
        * (abs(d1) + abs(cruise) + abs(d2) + abs(f.o.d));
    let r = if abs(r) <= rounding { 0.0 } else { r };
    Some((r, t4 + 0.5 * (p1 + p2)))
}

/// [`cruise_residual`] of frame `f`, as the one function of `vc` that both the guess and
/// the scans search (one closure, so that the residual is compiled into it once, inline).
fn residual_of(f: &Frame) -> impl Fn(R) -> Option<(R, R)> + '_ {
    move |vc| cruise_residual(f, vc)
}

/// The cruise time the ramps leave at cruise velocity `vc` (the family is realizable where
/// it is at least zero), continuous in `vc`, and its slope.
///
/// A ramp's duration moves with vc as 1/|p| (p its peak or held acceleration): a
/// triangle's peak grows as sqrt(|vc − v| + a²/2), so its two sloped segments lengthen by
/// 1/(2|p|) each; a held ramp's hold grows as |vc − v|/A. The first ramp lengthens with vc
/// where it rises (s = +1) and shortens where it falls; the second the other way round.
fn cruise_margin(f: &Frame, vc: R) -> (R, R) {
    let Ramps { r1, r2, t4, p1, p2 } = ramps(f, vc);
    (t4, r2.s / p2 - r1.s / p1)
}

/// The cruise family's root by Newton's method from [`cruise_guess`] (the cruise velocity
/// that would cover the displacement in the whole duration, d/T, corrected for the
/// ramps; from d/T itself where the guess leaves the family's domain), with
/// a bracketed safeguarded search once a step crosses the root; `false` (the scans take
/// over) if a step leaves the family's domain or the velocity limits, or if no root is
/// found within [`GUESS_STEPS`]. A synchronized DOF mostly cruises, and Newton's method
/// from a close guess reaches the root in fewer evaluations than bracketing it between
/// samples would.
pub(super) fn from_guess(f: &Frame, build: &mut impl FnMut(&Frame, Option<Shape>) -> bool) -> bool {
    let residual = residual_of(f);
    let mut accept = |vc: R| build(f, cruise(f, vc));
    let plain = (f.o.d / f.t).fmax(f.o.vmin).fmin(f.o.vmax);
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
        let next = (x - r / slope).fmax(f.o.vmin).fmin(f.o.vmax);
        #[allow(clippy::float_cmp)] // exact: a step that the limits stop
        if !(next != x) {
            return false;
        }
        // Converged: the root lies within about the square of this step of `next`, which
        // the build's check measures (no residual is evaluated there).
        if super::super::roots::converged(tolerance::FIXED_NEWTON_STEP, next - x, last, x) {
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
            let g = |v: R| residual(v).unwrap_or((R::NAN, R::NAN));
            // From the Newton point of the newer iterate (the root of its tangent, mostly
            // far closer than the chord's), the secant point if it leaves the bracket.
            let newton = next - rn / sn;
            let start = if newton > lo && newton < hi {
                newton
            } else {
                lo - flo * (hi - lo) / (fhi - flo)
            };
            return accept(super::super::roots::monotone_root_from(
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
/// taken at `plain`. One step only: a second did not pay for its evaluation.
fn cruise_guess(f: &Frame, plain: R) -> R {
    let r = ramps(f, plain);
    let (t1, t2) = (r.r1.duration(), r.r2.duration());
    let vc = (f.o.d - 0.5 * (t1 * f.o.v0 + t2 * f.o.vf)) / (f.t - 0.5 * (t1 + t2));
    if vc.is_finite() {
        vc.fmax(f.o.vmin).fmin(f.o.vmax)
    } else {
        plain
    }
}

/// The cruise family's sample points: the breakpoints of its pieces (see
/// [`Samples::breakpoints`]), then those with [`CRUISE_SUBDIVISIONS`] points between each
/// two ([`Samples::dense`]).
pub(super) struct Samples {
    xs: [R; MAX_POINTS],
    /// Points held.
    n: usize,
    /// Breakpoints among them (the first ones).
    breaks: usize,
}

impl Samples {
    /// No points yet (see [`Samples::breakpoints`]).
    pub(super) fn new() -> Self {
        Self {
            xs: [0.0; MAX_POINTS],
            n: 0,
            breaks: 0,
        }
    }

    /// Sets the points to the breakpoints: the ends, and the velocities at which a ramp
    /// turns direction (there the ramps' time τ1 + τ2 is least: it falls below the lower
    /// one, rises above the upper one, and is concave between them, so each of the at
    /// most two pieces of the family's domain holds one of them); then the kinks where a
    /// ramp reaches the acceleration limit, and zero. Only those within the velocity
    /// limits, in this order. (Filled in place: returned, the points were copied.)
    pub(super) fn breakpoints(&mut self, f: &Frame) {
        self.n = 0;
        let (v0, a0, vf, af) = (f.o.v0, f.o.a0, f.o.vf, f.o.af);
        for x in [
            f.o.vmin,
            f.o.vmax,
            v0 + 0.5 * a0 * abs(a0),
            vf - 0.5 * af * abs(af),
            0.0,
            v0 - 0.5 * a0 * a0 + f.o.amax * f.o.amax,
            v0 + 0.5 * a0 * a0 - f.o.amin * f.o.amin,
            vf + 0.5 * af * af - f.o.amax * f.o.amax,
            vf - 0.5 * af * af + f.o.amin * f.o.amin,
        ] {
            if let Some(slot) = self.xs.get_mut(self.n)
                && x >= f.o.vmin
                && x <= f.o.vmax
            {
                *slot = x;
                self.n += 1;
            }
        }
        self.breaks = self.n;
    }

    /// The first (at most) four breakpoints, sorted, in `buf`: the ends and the turning
    /// velocities where those lie within the limits. The displacement grows with vc on
    /// each piece of the domain (`cruise_residual`), so these bracket the root of either
    /// piece: they are tried first. The kinks and the subdivisions between them only where
    /// that finds none (a piece of the domain between two samples, a tangency).
    pub(super) fn first<'a>(&self, buf: &'a mut [R; 4]) -> &'a [R] {
        for (slot, &x) in buf.iter_mut().zip(self.xs.iter()) {
            *slot = x;
        }
        let few = buf.get_mut(..self.breaks.min(4)).unwrap_or(&mut []);
        sort(few);
        few
    }

    /// Every breakpoint and [`CRUISE_SUBDIVISIONS`] − 1 points between each two, sorted.
    pub(super) fn dense(&mut self) -> &[R] {
        let breaks = self.breaks;
        let xs = &mut self.xs;
        sort(xs.get_mut(..breaks).unwrap_or(&mut []));
        let mut n = self.n;
        for k in 1..breaks {
            let (Some(&lo), Some(&hi)) = (xs.get(k - 1), xs.get(k)) else {
                break;
            };
            for s in 1..CRUISE_SUBDIVISIONS {
                if let Some(slot) = xs.get_mut(n) {
                    *slot = lo + (hi - lo) * (s as R) / (CRUISE_SUBDIVISIONS as R);
                    n += 1;
                }
            }
        }
        self.n = n;
        let pts = xs.get_mut(..n).unwrap_or(&mut []);
        sort(pts);
        pts
    }
}

/// Scans the cruise family's residual at the sorted points `pts` (see `roots::scan`);
/// `build` checks a root's profile.
pub(super) fn scan_at(
    f: &Frame,
    pts: &[R],
    build: &mut impl FnMut(&Frame, Option<Shape>) -> bool,
) -> bool {
    // The cruise time less a few ulps of the duration: its root, where the edge search
    // aims, lies just inside the family's domain, so that Newton's iterates end on it from
    // either side.
    let aim = tolerance::EDGE_AIM * f.t;
    let margin = |vc: R| {
        let (m, slope) = cruise_margin(f, vc);
        (m - aim, slope)
    };
    scan(
        pts,
        &residual_of(f),
        &margin,
        true,
        0.0,
        &|| f.tolerable(),
        &mut |vc| build(f, cruise(f, vc)),
    )
}

#[cfg(test)]
mod tests {
    use super::super::super::problem::Oriented;
    use super::*;

    /// Frame and cruise velocity number `k` of a fixed pseudo-random set: both ramps rising
    /// or falling, triangles and trapezoids.
    fn sample_frame(k: u32) -> (Frame, R) {
        let h = |m: u32| (R::from((k.wrapping_mul(m) >> 3) % 1000) / 500.0) - 1.0;
        let f = Frame {
            o: Oriented {
                up: true,
                v0: 1.5 * h(2_654_435_761),
                a0: 0.9 * h(2_246_822_519),
                d: 0.0,
                vf: 1.5 * h(3_266_489_917),
                af: 0.9 * h(668_265_263),
                dv: 1.5 * h(3_266_489_917) - 1.5 * h(2_654_435_761),
                vmax: 2.0,
                vmin: -2.0,
                amax: 1.0,
                amin: -1.0,
                p_abs: 0.0,
            },
            t: 20.0 + 10.0 * h(374_761_393),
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
