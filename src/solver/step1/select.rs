//! Candidate selection. Every family offers its candidates to [`Best`], which checks each
//! in real units exactly as its profile would be built (or trusts what it meets by
//! construction, [`Trust`]), keeps the shortest valid one, and tells the families which
//! work can no longer win. The winner is a [`Minimum`], kept as its shape.

use super::super::Profile;
use super::super::R;
use super::super::math::{abs, sqrt_pos};
use super::super::problem::{DofProblem, Oriented, Units};
use super::super::tolerance;
use super::extremals::Extremals;
use super::shape::{PATTERN, build_into, check};
use crate::float::sealed::Elementary as _;

/// A candidate profile: its orientation, its normalized segment durations, and its
/// duration in seconds (as built).
#[derive(Clone, Copy, Debug)]
pub(super) struct Candidate {
    pub(super) up: bool,
    pub(super) t: [R; 7],
    pub(super) duration: R,
    /// Whether it was checked in real units (see `Best::defer`).
    pub(super) checked: bool,
}

/// Keeps the shortest valid candidate, in two tiers: candidates that end on the target to
/// rounding precision ([`tolerance::PRECISE_END`]) win over shorter ones that merely meet
/// the end tolerances, as long as the difference lies within
/// [`tolerance::PRECISE_WINDOW`]. Near a tangency a root that did not polish can pass the
/// tolerances with a duration slightly off the true one; a precise candidate is then the
/// true optimum. Above both tiers, a candidate that is the minimum by a bound wins within
/// the end tolerances (`proven`).
///
/// Candidates are checked in real units by the integration and the check of a built
/// profile, without storing one (`profile::check_segments`), unless deferred (`defer`);
/// only the winner is built.
pub(super) struct Best<'a> {
    pub(super) problem: &'a DofProblem,
    pub(super) units: Units,
    pub(super) precise: Option<Candidate>,
    pub(super) loose: Option<Candidate>,
    /// The candidate nearest to the target among those beyond the end tolerances but
    /// within [`tolerance::LAST_RESORT`] of them: (error, candidate), built only if
    /// nothing better turns up.
    pub(super) rescue: Option<(R, Candidate)>,
    /// A candidate within the end tolerances that is the minimum by a bound (a ramp at
    /// full jerk from a0 to af, or a hold at an acceleration limit: no profile changes the
    /// acceleration, or the velocity, faster): feasible and no longer than any other, it
    /// wins over longer precise ones.
    pub(super) proven: Option<Candidate>,
    /// Where given, the duration of every valid candidate is also collected here
    /// (synchronization needs those of all extremal profiles, not only the shortest).
    pub(super) all: Option<&'a mut Extremals>,
    /// Whether the candidates that are valid by construction (the plateau and the
    /// crossing profiles: inside the limits, on the target velocity and acceleration, and
    /// on the displacement to rounding) skip the check in real units. Their profile is
    /// checked where it is built ([`Minimum::profile`], [`Extremals::profile`]), and a
    /// caller whose built profile fails that check solves again with every candidate
    /// checked.
    pub(super) defer: bool,
}

impl Best<'_> {
    /// The duration of the best candidate so far \[s\], if any.
    pub(super) fn best_duration(&self) -> Option<R> {
        match (&self.precise, &self.loose) {
            (Some(p), Some(l)) => Some(p.duration.fmin(l.duration)),
            (Some(p), None) => Some(p.duration),
            (None, Some(l)) => Some(l.duration),
            (None, None) => None,
        }
    }

    /// Whether no candidate of normalized duration `t` or longer, unpolished, can change
    /// the result: a precise best is at most that long (never while collecting every
    /// candidate).
    pub(super) fn settled_at(&self, t: R) -> bool {
        self.all.is_none()
            && self
                .precise
                .as_ref()
                .is_some_and(|b| b.duration <= t * self.units.t)
    }

    /// Whether a candidate of normalized duration `t`, before its polish (which moves it
    /// by at most [`POLISH_REACH`](super::super::tolerance::POLISH_REACH) of itself), can still beat the best so far; always
    /// while collecting every candidate or before any.
    pub(super) fn may_win(&self, t: R) -> bool {
        self.all.is_some() || self.may_beat(t)
    }

    /// [`Best::may_win`], even while collecting: whether a candidate of normalized
    /// duration `t` can still beat the best so far.
    pub(super) fn may_beat(&self, t: R) -> bool {
        let Some(best) = self.best_duration() else {
            return true;
        };
        t * (1.0 - 2.0 * tolerance::POLISH_REACH)
            <= best * (1.0 + tolerance::PRUNE_MARGIN) / self.units.t
    }

    /// The part of [lo, hi] where a family's normalized duration
    /// T(x) = c2·x² + c1·x + c0 (c2 > 0) is shorter than the best candidate so far (with
    /// [`PRUNE_MARGIN`](super::super::tolerance::PRUNE_MARGIN)); the whole of it while collecting every candidate or before any;
    /// `None` where no such x exists.
    pub(super) fn shorter_where(&self, c2: R, c1: R, c0: R, lo: R, hi: R) -> Option<(R, R)> {
        let collecting = self.all.is_some();
        let Some(best) = self.best_duration() else {
            return Some((lo, hi));
        };
        if collecting || !(c2 > 0.0) {
            return Some((lo, hi));
        }
        let bound = best * (1.0 + tolerance::PRUNE_MARGIN) / self.units.t;
        // c2·x² + c1·x + (c0 − bound) < 0 between the roots.
        let q = c0 - bound;
        let disc = c1 * c1 - 4.0 * c2 * q;
        if !(disc > 0.0) {
            return if disc.is_nan() { Some((lo, hi)) } else { None };
        }
        let r = sqrt_pos(disc);
        let (x1, x2) = ((-c1 - r) / (2.0 * c2), (-c1 + r) / (2.0 * c2));
        let (a, b) = (lo.fmax(x1), hi.fmin(x2));
        if a <= b { Some((a, b)) } else { None }
    }
}

impl Best<'_> {
    /// The winner, if any (see [`Best`]).
    pub(super) fn winner(&self) -> Option<Minimum> {
        let proven = self.proven.as_ref().filter(|m| {
            self.precise
                .as_ref()
                .is_none_or(|p| p.duration > m.duration)
        });
        let chosen = proven.or(match (&self.precise, &self.loose) {
            // A merely tolerable candidate that is clearly shorter is a real solution the
            // polish could not take further (a state within rounding of a limit, say); only
            // within the near-tangency window does the exact candidate win.
            (Some(p), Some(l)) if l.duration < p.duration * (1.0 - tolerance::PRECISE_WINDOW) => {
                Some(l)
            }
            (p, l) => p.as_ref().or(l.as_ref()),
        });
        chosen
            .or(self.rescue.as_ref().map(|(_, c)| c))
            .map(|c| Minimum {
                duration: c.duration,
                up: c.up,
                t: c.t,
                ts: self.units.t,
                checked: c.checked,
            })
    }
}

impl Best<'_> {
    /// Whether the winner so far, where it is exact or proven, lasts at least `t` \[s\].
    pub(super) fn minimum_at_least(&self, t: R) -> bool {
        (self.precise.is_some() || self.proven.is_some())
            && self.winner().is_some_and(|m| m.duration >= t)
    }

    /// Checks the candidate with normalized segment durations `t` in orientation `up`, and
    /// keeps it if valid and shorter than the best so far; `true` if it is the new exact
    /// best.
    pub(super) fn offer(&mut self, o: &Oriented, t: [R; 7]) -> bool {
        self.offer_checked(o, t, Trust::Nothing)
    }

    /// [`Best::offer`], trusting what `trust` says the candidate meets by construction.
    pub(super) fn offer_checked(&mut self, o: &Oriented, t: [R; 7], trust: Trust) -> bool {
        self.offer_tiered(o, t, trust) == Some(true)
    }

    /// [`Best::offer`], telling where the candidate was taken as the best whether it is
    /// precise (`Some(true)`) or merely tolerable (`Some(false)`).
    pub(super) fn offer_tier(&mut self, o: &Oriented, t: [R; 7]) -> Option<bool> {
        self.offer_tiered(o, t, Trust::Nothing)
    }

    /// Whether a candidate that is the minimum by a bound was taken, given its
    /// [`Best::offer_tier`]: where merely tolerable, it is kept as the winner (see
    /// [`Best::proven`]).
    pub(super) fn take_minimum(&mut self, tier: Option<bool>) -> bool {
        if tier == Some(false) {
            self.proven = self.loose;
        }
        tier.is_some()
    }

    /// [`Best::offer_checked`], with [`Best::offer_tier`]'s answer.
    fn offer_tiered(&mut self, o: &Oriented, mut t: [R; 7], trust: Trust) -> Option<bool> {
        let up = o.up;
        let mut clamped = false;
        // Negative durations: a segment of exact length zero comes out a little negative by
        // rounding (relative to the whole profile: a cruise of a 1e11-unit motion is the
        // difference of 1e11-sized terms), and from a state within rounding of a limit the
        // exact solution may need a segment slightly below zero. Such segments are clamped
        // to zero and the end-state check decides whether the profile still meets the
        // target; anything more negative is another family's business.
        let scale = t.iter().map(|x| abs(*x)).sum::<R>();
        for ti in t.iter_mut() {
            if !(*ti >= -tolerance::NEGATIVE_DURATION * scale) {
                return None; // negative or NaN
            }
            clamped |= *ti < 0.0;
            *ti = ti.fmax(0.0);
        }
        let pr = self.problem;
        let ts = self.units.t;
        // Not shorter than the best exact candidate beyond a tie (the same optimum, or
        // another of its duration), and while collecting, of a duration collected
        // already: nothing its check could change.
        let sum = t.iter().sum::<R>() * ts;
        if self
            .precise
            .as_ref()
            .is_some_and(|b| sum >= b.duration * (1.0 - tolerance::TIED))
            && self.all.as_deref().is_none_or(|all| all.holds(sum))
        {
            return None;
        }
        // A cheap look in normalized units first: most candidates that fail, fail grossly
        // (a root outside its family's realm overshoots a limit, or misses the target by
        // far), and are rejected before the exact check.
        if trust == Trust::Nothing && !plausible(o, &t) {
            return None;
        }
        // On the target by construction, and not changed by the clamping: its check is
        // deferred (see `Best::defer`); its duration is the sum of its segments in seconds
        // (the build's snapping of ramps onto plateaus may move it by rounding).
        let deferred = self.defer && trust == Trust::Exact && !clamped;
        let (err, duration) = if deferred {
            (0.0, t.iter().fold(0.0, |sum, &ti| sum + ti * ts))
        } else {
            check(pr, &self.units, up, &t)?
        };
        // A profile of zero duration would have to start and end on the same state; only
        // the exact case qualifies (handled before the families). Within tolerance it
        // would let the snapped end contradict the start.
        if !(duration > 0.0) {
            return None;
        }
        let cand = Candidate {
            up,
            t,
            duration,
            checked: !deferred,
        };
        let shorter = |b: &Option<Candidate>| b.as_ref().is_none_or(|b| duration < b.duration);
        if err <= 1.0
            && let Some(all) = self.all.as_deref_mut()
        {
            all.insert(duration, up, t);
        }
        if !shorter(&self.precise) {
            return None;
        }
        if err <= tolerance::PRECISE_END {
            self.precise = Some(cand);
            return Some(true);
        } else if err <= 1.0 && shorter(&self.loose) {
            self.loose = Some(cand);
            return Some(false);
        } else if err > 1.0
            && err <= tolerance::LAST_RESORT
            && self.rescue.is_none_or(|(e, _)| err < e)
        {
            self.rescue = Some((err, cand));
        }
        None
    }
}

/// What a candidate meets by construction, so that [`Best::offer_checked`] need not check
/// it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Trust {
    /// Nothing: the normalized pre-check ([`plausible`]) first, then the check in real
    /// units.
    Nothing,
    /// Nothing, but the candidate mostly passes: the check in real units only (a polished
    /// root pair of a quartic family that may still win, outside synchronization, which
    /// mostly passes the pre-check).
    Likely,
    /// The limits and the target velocity and acceleration (a [`crossing`](super::crossing::crossing) profile, or the
    /// plateau's): the check in real units only.
    Valid,
    /// All of that and the target position to rounding (the plateau, a converged
    /// [`crossing`](super::crossing::crossing) root): its check may be deferred to its build (`Best::defer`).
    Exact,
}

/// Whether the normalized candidate `t` (J = 1) can pass the exact check: every segment end
/// within the acceleration limits, every velocity extremum within the velocity limits, and
/// the end near the target, each with [`PLAUSIBLE`](super::super::tolerance::PLAUSIBLE) slack.
pub(super) fn plausible(o: &Oriented, t: &[R; 7]) -> bool {
    let (vr, ar) = (
        (o.vmax - o.vmin).fmax(abs(o.v0)),
        (o.amax - o.amin).fmax(abs(o.a0)),
    );
    let (vs, as_) = (tolerance::PLAUSIBLE * vr, tolerance::PLAUSIBLE * ar);
    let (mut p, mut v, mut a) = (0.0, o.v0, o.a0);
    // Position scale: the travel, the magnitude of the positions (their rounding), and the
    // drift of a velocity's rounding over long segments (see `tolerance::DRIFT_ULPS`).
    let mut travel = abs(o.d) + o.p_abs;
    let mut vpeak = abs(o.v0);
    // The levels of the zero-jerk segments 1, 3, 5, onto which a ramp that ends within
    // rounding of them is snapped when the profile is built.
    let levels = [0.0, o.amax, 0.0, 0.0, 0.0, o.amin, 0.0];
    for ((&ti, &j), &level) in t.iter().zip(PATTERN.iter()).zip(levels.iter()) {
        if ti > 0.0 {
            if j == 0.0 && abs(a - level) <= as_ {
                a = level;
            }
            vpeak = vpeak.fmax(abs(v));
            travel += ti * vpeak;
            let a_end = a + j * ti;
            if j != 0.0 && (a < 0.0) != (a_end < 0.0) {
                let v_ext = v - a * a / (2.0 * j);
                if v_ext > o.vmax + vs || v_ext < o.vmin - vs {
                    return false;
                }
            }
            (p, v, a) = super::super::profile::integrate(p, v, a, j, ti);
            if a > o.amax + as_ || a < o.amin - as_ || v > o.vmax + vs || v < o.vmin - vs {
                return false;
            }
            travel += ti * (abs(v) + ti * (abs(a) + ti));
        }
    }
    abs(v - o.vf) <= vs
        && abs(a - o.af) <= as_
        && abs(p - o.d) <= tolerance::PLAUSIBLE * travel + vs
}

/// Whether the normalized candidate `t` may end near the target position, a cheaper test
/// than [`plausible`] (no limits, no snapping): its end position within twice
/// [`plausible`]'s slack, taken over a bound on that check's position scale (the
/// displacement, the positions, and the duration T times twice the largest velocity, plus
/// T² times the largest acceleration, plus T³: each segment's terms), and over what its
/// snapping of a hold onto its level can move the position (the acceleration slack times
/// T²). It never rejects a candidate that [`plausible`] would pass (nor one with a segment
/// that `Best::offer` would keep).
pub(super) fn may_reach(o: &Oriented, t: &[R; 7]) -> bool {
    // A segment clearly negative: `Best::offer` rejects it as well.
    if clearly_negative(t) {
        return false;
    }
    let (miss, scale) = end_miss(o, t, true);
    miss <= 2.0 * tolerance::PLAUSIBLE * scale
}

/// Whether a segment of `t` lies below zero beyond [`tolerance::NEGATIVE_DURATION`] of the
/// whole (or is NaN): a candidate `Best::offer` rejects.
pub(super) fn clearly_negative(t: &[R; 7]) -> bool {
    let scale = t.iter().map(|x| abs(*x)).sum::<R>();
    t.iter()
        .any(|&ti| !(ti >= -tolerance::NEGATIVE_DURATION * scale))
}

/// How far the normalized candidate `t` ends from the target position, and the scale of
/// [`may_reach`] to measure it against. Its segments of negative duration are integrated
/// as they are (the algebra of a family holds for them too) unless `clamp`, where they
/// count as zero (as `Best::offer` clamps them).
pub(super) fn end_miss(o: &Oriented, t: &[R; 7], clamp: bool) -> (R, R) {
    let (mut p, mut v, mut a) = (0.0, o.v0, o.a0);
    let (mut w, mut aa, mut total) = (abs(v), abs(a), 0.0);
    for (&ti, &j) in t.iter().zip(PATTERN.iter()) {
        if ti > 0.0 || (!clamp && ti < 0.0) {
            (p, v, a) = super::super::profile::integrate(p, v, a, j, ti);
            w = w.fmax(abs(v));
            aa = aa.fmax(abs(a));
            total += abs(ti);
        }
    }
    let (vr, ar) = (
        (o.vmax - o.vmin).fmax(abs(o.v0)),
        (o.amax - o.amin).fmax(abs(o.a0)),
    );
    let scale = abs(o.d) + o.p_abs + total * (2.0 * w + total * (aa + total));
    (abs(p - o.d), scale + vr + ar * total * total)
}

/// The time-optimal profile of one DOF, as its shape: built in real units only where it
/// is wanted ([`Minimum::profile`]; a synchronized DOF mostly takes a step-2 profile
/// instead).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Minimum {
    /// Duration \[s\], that of the profile [`Minimum::profile`] builds: bit for bit where
    /// `checked`, else to rounding (the sum of its segments).
    pub(super) duration: R,
    pub(super) up: bool,
    /// Normalized segment durations; all zero for the empty profile at the target.
    pub(super) t: [R; 7],
    /// The time unit of the normalization \[s\].
    pub(super) ts: R,
    /// Whether the candidate was checked in real units (else its build is checked).
    pub(super) checked: bool,
}

impl Minimum {
    /// The empty profile (already at the target).
    pub(crate) const IDLE: Self = Self {
        duration: 0.0,
        up: true,
        t: [0.0; 7],
        ts: 0.0,
        checked: true,
    };

    /// Duration \[s\].
    pub(crate) fn duration(&self) -> R {
        self.duration
    }

    /// Writes the profile to `out`, for problem `pr` (the one it was found for), ending
    /// exactly on the target; `false` if it was not checked before and its build fails the
    /// check (`out` is then unspecified: solve again with every candidate checked).
    #[must_use]
    pub(crate) fn profile(&self, pr: &DofProblem, out: &mut Profile) -> bool {
        if self.duration > 0.0 {
            build_into(out, pr, self.ts, self.up, &self.t);
            if !self.checked
                && !out
                    .end_error(pr.pf, pr.vf, pr.af, &pr.limits)
                    .is_some_and(|e| e <= 1.0)
            {
                return false;
            }
        } else {
            *out = Profile::idle(pr.pf, pr.vf, pr.af);
        }
        out.snap_end(pr.pf, pr.vf, pr.af);
        true
    }
}
