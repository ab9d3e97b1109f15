//! The root pairs of the quartic families (`held_lobe`, `free_lobes`): the families are
//! affine in two free variables ([`Affine`]); a pair that may win and ends near the target
//! is kept ([`Pairs`]) and polished by Newton's method on the exact end-state equations,
//! shortest first.

use super::super::R;
use super::super::math::abs;
use super::super::problem::Oriented;
use super::super::tolerance;
use super::select::{Best, Trust, end_miss};
use super::shape::PATTERN;
use crate::bounds::{POLISH_HALVINGS, POLISH_ITERATIONS};

/// The normalized duration of the root pair of a quartic family with normalized
/// durations `t`, its end miss relative to its scale ([`end_miss`]), and whether it
/// already ends on the target position to the polish's rounding floor
/// ([`polish_floor`]; the velocity equation holds by the family's algebra), if it is
/// worth the polish: no segment clearly negative, a duration that may still win
/// ([`Best::may_win`], asked again before the polish: [`Pairs::polish_shortest_first`]),
/// and an end near the target position. The polish moves the pair by at most
/// [`POLISH_REACH`](super::super::tolerance::POLISH_REACH) of the duration, and a true root misses the target only by its
/// conditioning; a spurious one (the other sign of a squared variable, which the
/// eliminated polynomial cannot tell apart) misses it by far.
pub(super) fn worth_polishing(o: &Oriented, t: &[R; 7], best: &Best<'_>) -> Option<(R, R, bool)> {
    let duration = t.iter().map(|x| abs(*x)).sum::<R>();
    if t.iter().any(|&ti| ti < -tolerance::POLISH_REACH * duration) || !best.may_win(duration) {
        return None;
    }
    let (miss, scale) = end_miss(o, t, false);
    let relative = miss / scale;
    (relative <= tolerance::POLISH_REACH).then_some((duration, relative, miss <= polish_floor(o)))
}

/// The end miss of `t` relative to its scale ([`end_miss`], negative segments as they
/// are).
pub(super) fn relative_miss(o: &Oriented, t: &[R; 7]) -> R {
    let (miss, scale) = end_miss(o, t, false);
    miss / scale
}

/// The root pairs of one quartic family that are worth the polish ([`worth_polishing`]),
/// with their normalized durations and whether they already end on the target: at most
/// two per root (the two signs of `free_lobes`'s trough).
pub(super) struct Pairs {
    pub(super) kept: heapless::Vec<(R, bool, R, R), { 2 * crate::bounds::MAX_ROOTS }>,
}

impl Pairs {
    pub(super) fn new() -> Self {
        Self {
            kept: heapless::Vec::new(),
        }
    }

    /// Keeps the pair (x, y) of normalized duration `duration`, `settled` if it already
    /// ends on the target.
    pub(super) fn keep(&mut self, duration: R, settled: bool, x: R, y: R) {
        let _ = self.kept.push((duration, settled, x, y));
    }

    /// Keeps the pair (x, y) of family `fam` if it is worth the polish.
    pub(super) fn keep_worth(&mut self, o: &Oriented, fam: &Affine, x: R, y: R, best: &Best<'_>) {
        if let Some((duration, _, settled)) = worth_polishing(o, &fam.at(x, y), best) {
            self.keep(duration, settled, x, y);
        }
    }

    /// Polishes and offers the pairs kept, shortest first, each only while its duration
    /// may still beat the best so far ([`Best::may_win`]): a short valid candidate spares
    /// the polish and the check of every longer one. (A quartic's roots come in the order
    /// of its variable, not of the duration.) A pair that already ends on the target to
    /// the polish's rounding floor is offered as it is. (By reference: moved, the pairs
    /// were copied into the call.)
    pub(super) fn polish_shortest_first(
        &mut self,
        o: &Oriented,
        fam: &Affine,
        best: &mut Best<'_>,
    ) {
        super::super::math::sort_by_key(&mut self.kept, |p| p.0);
        for &(duration, settled, x, y) in self.kept.iter() {
            if best.may_win(duration) {
                let (x, y) = if settled {
                    (x, y)
                } else {
                    polish(o, fam, x, y)
                };
                // (Collecting every extremal profile, most pairs fail: the pre-check first.)
                let trust = if best.all.is_some() {
                    Trust::Nothing
                } else {
                    Trust::Likely
                };
                let _ = best.offer_checked(o, fam.at(x, y), trust);
            }
        }
    }
}

/// A plateau-free family: segment durations affine in two free variables,
/// `t = base + x·dx + y·dy` (normalized).
#[derive(Clone, Copy, Debug)]
pub(super) struct Affine {
    pub(super) base: [R; 7],
    pub(super) dx: [R; 7],
    pub(super) dy: [R; 7],
}

impl Affine {
    pub(super) fn at(&self, x: R, y: R) -> [R; 7] {
        let mut t = self.base;
        for ((ti, dx), dy) in t.iter_mut().zip(self.dx).zip(self.dy) {
            *ti += x * dx + y * dy;
        }
        t
    }
}

/// End velocity and position residuals of normalized durations `t` (J = 1), and their
/// derivatives with respect to each segment duration: lengthening segment k by δ shifts
/// the end state by (v_k, a_k, j_k)·δ at its end, which the remaining time R propagates to
/// Δv = (a_k + j_k R)δ and Δp = (v_k + a_k R + j_k R²/2)δ.
pub(super) fn residual(o: &Oriented, t: &[R; 7]) -> (R, R, [R; 7], [R; 7]) {
    let (mut p, mut v, mut a) = (0.0, o.v0, o.a0);
    let mut ends = [(0.0, 0.0); 7];
    for ((&ti, &j), e) in t.iter().zip(PATTERN.iter()).zip(ends.iter_mut()) {
        (p, v, a) = super::super::profile::integrate(p, v, a, j, ti);
        *e = (v, a);
    }
    let (mut dv, mut dp) = ([0.0; 7], [0.0; 7]);
    let mut rem = 0.0;
    for k in (0..7).rev() {
        let (Some(&(vk, ak)), Some(&j), Some(&tk)) = (ends.get(k), PATTERN.get(k), t.get(k)) else {
            continue;
        };
        if let (Some(x), Some(y)) = (dv.get_mut(k), dp.get_mut(k)) {
            *x = ak + j * rem;
            *y = vk + ak * rem + 0.5 * j * rem * rem;
        }
        rem += tk;
    }
    (v - o.vf, p - o.d, dv, dp)
}

/// The rounding level of [`polish`]'s residuals (the end velocity's and position's, in
/// normalized units): further steps cannot improve on it (each would try every halving in
/// vain).
pub(super) fn polish_floor(o: &Oriented) -> R {
    4.0 * R::EPSILON * (1.0 + abs(o.d) + abs(o.v0) + abs(o.vf) + o.vmax)
}

/// Newton polish of (x, y) on the exact end-state equations: the eliminated polynomial's
/// root can be off by cancellation in its coefficients (and the second variable, recovered
/// from the first, more so); two steps on the unreduced system restore full precision.
pub(super) fn polish(o: &Oriented, f: &Affine, mut x: R, mut y: R) -> (R, R) {
    let dot = |a: &[R; 7], b: &[R; 7]| a.iter().zip(b).map(|(p, q)| p * q).sum::<R>();
    let (rv, rp, dv, dp) = residual(o, &f.at(x, y));
    let mut err = abs(rv) + abs(rp);
    let (mut rv, mut rp, mut dv, mut dp) = (rv, rp, dv, dp);
    let floor = polish_floor(o);
    let mut tally = crate::stats::Tally::new(crate::stats::Loop::Polish);
    for _ in 0..POLISH_ITERATIONS {
        tally.tick();
        if err <= floor {
            break;
        }
        let (j11, j12, j21, j22) = (
            dot(&dv, &f.dx),
            dot(&dv, &f.dy),
            dot(&dp, &f.dx),
            dot(&dp, &f.dy),
        );
        let det = j11 * j22 - j12 * j21;
        if !(abs(det) > 0.0) {
            break;
        }
        let sx = (j22 * rv - j12 * rp) / det;
        let sy = (-j21 * rv + j11 * rp) / det;
        // Damped: near a tangency the full step can overshoot; halve it until it helps.
        let mut step = 1.0;
        let mut accepted = None;
        for _ in 0..POLISH_HALVINGS {
            let (nx, ny) = (x - step * sx, y - step * sy);
            let (nrv, nrp, ndv, ndp) = residual(o, &f.at(nx, ny));
            let nerr = abs(nrv) + abs(nrp);
            if nerr < err {
                accepted = Some((nx, ny, nerr, nrv, nrp, ndv, ndp));
                break;
            }
            step *= 0.5;
        }
        let Some((nx, ny, nerr, nrv, nrp, ndv, ndp)) = accepted else {
            break;
        };
        // A damped step that did not halve the error: the Jacobian is near singular (a
        // tangency, two roots about to meet), where each further step gains a few per
        // cent at the cost of every halving; the pair stands as it is.
        let crawling = step < 1.0 && nerr > 0.5 * err;
        (x, y, err, rv, rp, dv, dp) = (nx, ny, nerr, nrv, nrp, ndv, ndp);
        if crawling {
            break;
        }
    }
    (x, y)
}
