//! Step 1 for one DOF: the time-optimal profile from a state inside the limits to a valid
//! target.
//!
//! # Method
//! Work in normalized units, in which the jerk limit and the acceleration scale of the
//! motion `a` are 1 (`a` the acceleration limit, or less where the velocity range caps the
//! usable acceleration; time unit `a/J`, velocity unit `a²/J`, position unit `a³/J²`), and in an
//! *orientation*: "up" as given, "down" with all signs mirrored (limits swapped), so that
//! one piece of code treats both directions.
//!
//! In an orientation, every time-optimal profile has the jerk pattern
//! (+J, 0, −J, 0, −J, 0, +J): an acceleration lobe up (a triangle, or a trapezoid held at
//! the maximum acceleration `A`), an optional plateau at the maximum velocity `V` (zero
//! acceleration), and a lobe down (held at the minimum acceleration `Am` if it reaches it)
//! ending on a +J ramp to the target acceleration. Pontryagin's principle allows at most
//! two jerk switches on unconstrained arcs; the holds and the plateau are the constrained
//! arcs. The plateau-free profiles split by whether the acceleration crosses zero between
//! the lobes (peak a1 ≥ 0 ≥ trough a2), and the equations they need:
//!
//! | profiles | free variable | equation |
//! |---|---|---|
//! | plateau (`…Zero…`) | none | closed form: both lobes are fixed by `V` |
//! | crossing (every family, held or not) | velocity vp at the crossing | D(vp) = d, monotone between closed-form turning points ([`crossing`]) |
//! | `PosTrapNegTri`, trough above zero | trough a2 | quartic in a2 |
//! | `PosTriNegTrap`, peak below zero | peak a1 | quartic in a1 |
//! | `PosTriNegTri`, no crossing | peak a1 | quartic in a1 (resultant) |
//! | corners | none | closed form: a ramp of zero length fixes one variable |
//!
//! A crossing profile is a rise to (vp, 0) and a fall from there, so one scalar equation in
//! vp covers every family at once; its displacement has a closed-form slope, and the
//! kinks where a ramp reaches its limit mark which family a root belongs to. The profiles
//! without a crossing exist only from a0 < 0 or towards af > 0 (in the orientation's
//! frame); for them the velocity equation, linear in the hold times and in the squares
//! of the acceleration levels, is eliminated, leaving one polynomial per family whose real
//! roots in the (narrow) interval the variable must lie in are the candidates. Each
//! candidate is integrated in real units, exactly as its profile would be built, and kept
//! if it ends on the target and stays inside the limits (`profile::check_segments`, which
//! stores no profile). The candidates that meet all of it by construction (the plateau
//! with a cruise of at least zero, a converged crossing root: `Trust::Exact`) skip that
//! integration in a calculation (`Best::defer`): their profile is checked where it is
//! built, and should that check fail, the calculation runs again with every candidate
//! checked (`sync::solve`). The shortest one wins, and is returned as its shape ([`Minimum`]),
//! built only where it is wanted (a synchronized DOF mostly takes a step-2 profile).
//!
//! # Selection
//! Two decisions are taken first. Where the motion runs forward at both ends of an
//! orientation (its fastest rise never runs backward, and it arrives forward, slowing
//! down) and the plateau profile fits, it is the optimum (`plateau_decides`, proven), and
//! nothing else is solved. Otherwise the displacement of the fastest motion to the target
//! velocity and acceleration (two ramps, no regard to position) decides the orientation
//! (`orientation_decides`: a larger displacement is up, a smaller one down; where the
//! durations from that motion's on have a gap, the same against the motions at the gap's
//! ends and bounds on the first stretch's displacements, `gap_decides`; argued by
//! continuity and Pontryagin's principle, and compared with the exhaustive search on 20
//! million random problems, 99.98 % of them decided; all 10,000 of the 1-DOF worst-case
//! set, 9,998 of the unseen one).
//! Every family is then solved in the orientation decided, or in both where none is
//! (the one towards the target first), the closed-form ones first (the plateau, and the
//! corners of the plateau-free families: a first or last ramp of zero length, not where
//! the orientation was decided without a gap, since the fastest motion is then the only
//! corner and misses), so that their durations are an early bound that spares the work on
//! longer candidates, then the quartic families, then the crossing; every valid candidate
//! competes. Work is skipped
//! where it provably cannot win: the velocity limit caps the peak and the trough (`Caps`),
//! which excludes the held lobes where they cannot fit and narrows the root intervals;
//! a candidate that fails a cheap normalized check (`plausible`) is not integrated in real
//! units; the `PosTrapNegTri` and `PosTriNegTrap` roots are searched only where the
//! family's duration, a convex quadratic in its variable, beats the best so far
//! (`Best::shorter_where`); the quartic families are not solved where their profiles are
//! too short to cover the displacement (`out_of_reach`: the velocity drifts by at most
//! A·T from either end); `roots.rs` proves most intervals root-free by a Taylor bound
//! before solving the quartic. The root pairs of a quartic family are polished and
//! checked shortest first, each only while it may still win (`Pairs`); a pair of `none`
//! whose trough's other sign is the one that lands on the target is that sign's root and
//! is not polished (`tolerance::SIGN_DOUBT`, `tolerance::SIGN_SEPARATION`). The crossing
//! equation is sampled only at its ends and turning points (it is continuously
//! differentiable across the kinks where a ramp reaches its limit), and a sign change is
//! refined only where the profile at its lower end may still win (the durations grow with
//! vp). For synchronization
//! (`min_time_all`) nothing is pruned: every valid candidate's duration is wanted. If no candidate meets the end
//! tolerances, the nearest within `tolerance::LAST_RESORT` of them is returned. A broader
//! decision that was tried (a valid plateau profile excludes the plateau-free families of
//! its orientation) is false where the acceleration of the faster profile never changes
//! sign; see `tests/data/regressions_1dof.csv`, `found_slow_brake_on_both_limits_*`.

use crate::bounds::{CROSSING_SAMPLES, MAX_EXTREMALS, POLISH_HALVINGS, POLISH_ITERATIONS};
use crate::math::{abs, sort, sqrt_pos};
use crate::problem::{DofProblem, Oriented, Units};
use crate::profile::{Profile, ProfileKind};
use crate::roots::{self, roots_in};
use crate::tolerance;

/// Jerk pattern of the seven segments, in units of the oriented jerk.
const PATTERN: [f64; 7] = [1.0, 0.0, -1.0, 0.0, -1.0, 0.0, 1.0];

/// Which plateaus a family has (for the name), by segment index 1 (acc0), 3 (vel), 5 (acc1).
fn kind_of(up: bool, t: &[f64; 7]) -> ProfileKind {
    ProfileKind::from_shape(up, t[1] > 0.0, t[3] > 0.0, t[5] > 0.0)
}

/// A candidate profile: its orientation, its normalized segment durations, and its
/// duration in seconds (as built).
#[derive(Clone, Copy, Debug)]
struct Candidate {
    up: bool,
    t: [f64; 7],
    duration: f64,
    /// Whether it was checked in real units (see `Best::defer`).
    checked: bool,
}

/// Keeps the shortest valid candidate, in two tiers: candidates that end on the target to
/// rounding precision ([`tolerance::PRECISE_END`]) win over shorter ones that merely meet
/// the end tolerances, as long as the difference lies within
/// [`tolerance::PRECISE_WINDOW`]. Near a tangency a root that did not polish can pass the
/// tolerances with a duration slightly off the true one; a precise candidate is then the
/// true optimum.
///
/// Candidates are checked in real units by the integration and the check of a built
/// profile, without storing one (`profile::check_segments`), unless deferred (`defer`);
/// only the winner is built.
struct Best<'a> {
    problem: &'a DofProblem,
    units: Units,
    precise: Option<Candidate>,
    loose: Option<Candidate>,
    /// The candidate nearest to the target among those beyond the end tolerances but
    /// within [`tolerance::LAST_RESORT`] of them: (error, candidate), built only if
    /// nothing better turns up.
    rescue: Option<(f64, Candidate)>,
    /// Where given, the duration of every valid candidate is also collected here
    /// (synchronization needs those of all extremal profiles, not only the shortest).
    all: Option<&'a mut Extremals>,
    /// Whether the candidates that are valid by construction (the plateau and the
    /// crossing profiles: inside the limits, on the target velocity and acceleration, and
    /// on the displacement to rounding) skip the check in real units. Their profile is
    /// checked where it is built ([`Minimum::profile`], [`Extremals::profile`]), and a
    /// caller whose built profile fails that check solves again with every candidate
    /// checked.
    defer: bool,
}

/// The valid profiles step 1 found for one DOF, one per distinct duration: the ends of the
/// intervals of feasible durations. Each is kept as its orientation and normalized segment
/// durations (64 bytes, not a 600-byte profile), from which [`Extremals::profile`] builds
/// it again exactly. The shapes stay where they were found (storage that is never
/// initialized or moved as a whole: a plan of every DOF holds one); the durations are
/// kept sorted, with the index of each one's shape.
#[derive(Clone, Debug)]
pub(crate) struct Extremals {
    /// (orientation, normalized segments), in the order found.
    shapes: heapless::Vec<(bool, [f64; 7]), MAX_EXTREMALS>,
    /// The durations, increasing (the first `len`).
    durations: [f64; MAX_EXTREMALS],
    /// For each duration, the index of its shape in `shapes`.
    order: [u8; MAX_EXTREMALS],
    len: usize,
}

impl Extremals {
    pub(crate) const fn new() -> Self {
        Self {
            shapes: heapless::Vec::new(),
            durations: [0.0; MAX_EXTREMALS],
            order: [0; MAX_EXTREMALS],
            len: 0,
        }
    }

    /// The durations, increasing.
    pub(crate) fn durations(&self) -> &[f64] {
        self.durations.get(..self.len).unwrap_or(&[])
    }

    /// Inserts the profile of duration `t` (orientation `up`, normalized segments `shape`;
    /// all zero for the empty profile at the target) in order, unless one of the same
    /// duration within [`tolerance::PRECISE_WINDOW`] is there already. When full, the
    /// longest is dropped.
    pub(crate) fn insert(&mut self, t: f64, up: bool, shape: [f64; 7]) {
        let same = |&d: &f64| abs(d - t) <= tolerance::PRECISE_WINDOW * t.max(d);
        if self.durations().iter().any(same) {
            return;
        }
        let at = self
            .durations()
            .iter()
            .position(|&d| d > t)
            .unwrap_or(self.len);
        // The shape's slot: a new one, or (when full) that of the longest, which falls
        // off; when full and longest itself, it is dropped.
        let slot = if self.shapes.push((up, shape)).is_ok() {
            self.shapes.len() - 1
        } else if at < self.len {
            let last = self.order.get(self.len - 1).map_or(0, |&k| usize::from(k));
            if let Some(s) = self.shapes.get_mut(last) {
                *s = (up, shape);
            }
            self.len -= 1;
            last
        } else {
            return;
        };
        // Shift the longer durations up by one.
        let end = (self.len + 1).min(MAX_EXTREMALS);
        // (Never empty, at ≤ len < end; the filter spares `rotate_right` its panic path.)
        if let (Some(d), Some(o)) = (
            self.durations.get_mut(at..end).filter(|d| !d.is_empty()),
            self.order.get_mut(at..end).filter(|o| !o.is_empty()),
        ) {
            d.rotate_right(1);
            o.rotate_right(1);
            if let (Some(d0), Some(o0)) = (d.first_mut(), o.first_mut()) {
                *d0 = t;
                // At most MAX_EXTREMALS (8) shapes: the index fits.
                *o0 = u8::try_from(slot).unwrap_or(u8::MAX);
            }
        }
        self.len = end;
    }

    /// Writes to `out` the extremal profile of problem `pr` (the one these were found for)
    /// whose duration is `d` (one of [`Extremals::durations`]), ending exactly on the
    /// target; `false` if none has that duration, or if its build fails the check (which
    /// may have been deferred, see `Best::defer`; `out` is then unspecified).
    pub(crate) fn profile(&self, pr: &DofProblem, d: f64, out: &mut Profile) -> bool {
        let Some(k) = self
            .durations()
            .iter()
            .position(|&x| x.to_bits() == d.to_bits())
        else {
            return false;
        };
        let Some(&(up, t)) = self
            .order
            .get(k)
            .and_then(|&i| self.shapes.get(usize::from(i)))
        else {
            return false;
        };
        *out = if d > 0.0 {
            build(pr, &pr.units(), up, &t)
        } else {
            Profile::idle(pr.pf, pr.vf, pr.af)
        };
        // (Its check may have been deferred: see `Best::defer`.)
        if d > 0.0
            && !out
                .end_error(pr.pf, pr.vf, pr.af, &pr.limits)
                .is_some_and(|e| e <= 1.0)
        {
            return false;
        }
        out.snap_end(pr.pf, pr.vf, pr.af);
        true
    }
}

/// The segments (duration, jerk) in real units of normalized durations `t` in orientation
/// `up`.
fn segments(pr: &DofProblem, u: &Units, up: bool, t: &[f64; 7]) -> [(f64, f64); 7] {
    let j = if up { pr.jmax } else { -pr.jmax };
    let mut segs = [(0.0, 0.0); 7];
    for ((s, &ti), pj) in segs.iter_mut().zip(t).zip(PATTERN) {
        *s = (ti * u.t, pj * j);
    }
    segs
}

/// The profile of normalized segment durations `t` in orientation `up`, in real units.
fn build(pr: &DofProblem, u: &Units, up: bool, t: &[f64; 7]) -> Profile {
    let mut prof = Profile::idle(pr.p0, pr.v0, pr.a0);
    build_into(&mut prof, pr, u.t, up, t);
    prof
}

/// [`build`] into `out`, with `ts` the time unit.
fn build_into(out: &mut Profile, pr: &DofProblem, ts: f64, up: bool, t: &[f64; 7]) {
    let j = if up { pr.jmax } else { -pr.jmax };
    let mut segs = [(0.0, 0.0); 7];
    for ((s, &ti), pj) in segs.iter_mut().zip(t).zip(PATTERN) {
        *s = (ti * ts, pj * j);
    }
    out.set_seven(pr.p0, pr.v0, pr.a0, &segs, kind_of(up, t), &pr.limits);
}

/// The end error and the duration of the profile [`build`] would build, without building
/// it (`None` if it leaves the limits).
fn check(pr: &DofProblem, u: &Units, up: bool, t: &[f64; 7]) -> Option<(f64, f64)> {
    crate::profile::check_segments(
        (pr.p0, pr.v0, pr.a0),
        &segments(pr, u, up, t),
        &pr.limits,
        (pr.pf, pr.vf, pr.af),
    )
}

/// Relative margin on the best duration within which a family is still searched: the
/// pruning by duration must never drop a candidate that the tiers of [`Best`] would keep
/// (a precise one within [`tolerance::PRECISE_WINDOW`] of a loose best), nor one that the
/// snapping of ramps into plateaus makes a little shorter when built.
const PRUNE_MARGIN: f64 = 1e-6;

impl Best<'_> {
    /// The duration of the best candidate so far \[s\], if any.
    fn best_duration(&self) -> Option<f64> {
        match (&self.precise, &self.loose) {
            (Some(p), Some(l)) => Some(p.duration.min(l.duration)),
            (Some(p), None) => Some(p.duration),
            (None, Some(l)) => Some(l.duration),
            (None, None) => None,
        }
    }

    /// Whether a candidate of normalized duration `t`, before its polish (which moves it
    /// by at most [`POLISH_REACH`] of itself), can still beat the best so far; always
    /// while collecting every candidate or before any.
    fn may_win(&self, t: f64) -> bool {
        if self.all.is_some() {
            return true;
        }
        let Some(best) = self.best_duration() else {
            return true;
        };
        t * (1.0 - 2.0 * POLISH_REACH) <= best * (1.0 + PRUNE_MARGIN) / self.units.t
    }

    /// The part of [lo, hi] where a family's normalized duration
    /// T(x) = c2·x² + c1·x + c0 (c2 > 0) is shorter than the best candidate so far (with
    /// [`PRUNE_MARGIN`]); the whole of it while collecting every candidate or before any;
    /// `None` where no such x exists.
    fn shorter_where(&self, c2: f64, c1: f64, c0: f64, lo: f64, hi: f64) -> Option<(f64, f64)> {
        let collecting = self.all.is_some();
        let Some(best) = self.best_duration() else {
            return Some((lo, hi));
        };
        if collecting || !(c2 > 0.0) {
            return Some((lo, hi));
        }
        let bound = best * (1.0 + PRUNE_MARGIN) / self.units.t;
        // c2·x² + c1·x + (c0 − bound) < 0 between the roots.
        let q = c0 - bound;
        let disc = c1 * c1 - 4.0 * c2 * q;
        if !(disc > 0.0) {
            return if disc.is_nan() { Some((lo, hi)) } else { None };
        }
        let r = sqrt_pos(disc);
        let (x1, x2) = ((-c1 - r) / (2.0 * c2), (-c1 + r) / (2.0 * c2));
        let (a, b) = (lo.max(x1), hi.min(x2));
        if a <= b { Some((a, b)) } else { None }
    }
}

impl Best<'_> {
    /// The winner, if any (see [`Best`]).
    fn winner(&self) -> Option<Minimum> {
        let chosen = match (&self.precise, &self.loose) {
            // A merely tolerable candidate that is clearly shorter is a real solution the
            // polish could not take further (a state within rounding of a limit, say); only
            // within the near-tangency window does the exact candidate win.
            (Some(p), Some(l)) if l.duration < p.duration * (1.0 - tolerance::PRECISE_WINDOW) => {
                Some(l)
            }
            (p, l) => p.as_ref().or(l.as_ref()),
        };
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
    /// Checks the candidate with normalized segment durations `t` in orientation `up`, and
    /// keeps it if valid and shorter than the best so far; `true` if it is the new exact
    /// best.
    fn offer(&mut self, o: &Oriented, t: [f64; 7]) -> bool {
        self.offer_checked(o, t, Trust::Nothing)
    }

    /// [`Best::offer`], trusting what `trust` says the candidate meets by construction.
    fn offer_checked(&mut self, o: &Oriented, mut t: [f64; 7], trust: Trust) -> bool {
        let up = o.up;
        let mut clamped = false;
        // Negative durations: a segment of exact length zero comes out a little negative by
        // rounding (relative to the whole profile: a cruise of a 1e11-unit motion is the
        // difference of 1e11-sized terms), and from a state within rounding of a limit the
        // exact solution may need a segment slightly below zero. Such segments are clamped
        // to zero and the end-state check decides whether the profile still meets the
        // target; anything more negative is another family's business.
        let scale = t.iter().map(|x| abs(*x)).sum::<f64>();
        for ti in t.iter_mut() {
            if !(*ti >= -tolerance::NEGATIVE_DURATION * scale) {
                return false; // negative or NaN
            }
            clamped |= *ti < 0.0;
            *ti = ti.max(0.0);
        }
        let pr = self.problem;
        let ts = self.units.t;
        let collecting = self.all.is_some();
        // Clearly longer than the best exact candidate: not worth checking (the ramps into
        // plateaus may still be adjusted by rounding when built, hence the margin).
        if !collecting
            && self
                .precise
                .as_ref()
                .is_some_and(|b| scale * ts > b.duration * (1.0 + 1e-9))
        {
            return false;
        }
        // A cheap look in normalized units first: most candidates that fail, fail grossly
        // (a root outside its family's realm overshoots a limit, or misses the target by
        // far), and are rejected before the exact check.
        if trust == Trust::Nothing && !plausible(o, &t) {
            return false;
        }
        // On the target by construction, and not changed by the clamping: its check is
        // deferred (see `Best::defer`); its duration is the sum of its segments in seconds
        // (the build's snapping of ramps onto plateaus may move it by rounding).
        let deferred = self.defer && trust == Trust::Exact && !clamped;
        let Some((err, duration)) = (if deferred {
            Some((0.0, t.iter().fold(0.0, |sum, &ti| sum + ti * ts)))
        } else {
            check(pr, &self.units, up, &t)
        }) else {
            return false;
        };
        // A profile of zero duration would have to start and end on the same state; only
        // the exact case qualifies (handled before the families). Within tolerance it
        // would let the snapped end contradict the start.
        if !(duration > 0.0) {
            return false;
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
            return false;
        }
        if err <= tolerance::PRECISE_END {
            self.precise = Some(cand);
            return true;
        } else if err <= 1.0 && shorter(&self.loose) {
            self.loose = Some(cand);
        } else if err > 1.0
            && err <= tolerance::LAST_RESORT
            && self.rescue.is_none_or(|(e, _)| err < e)
        {
            self.rescue = Some((err, cand));
        }
        false
    }
}

/// What a candidate meets by construction, so that [`Best::offer_checked`] need not check
/// it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Trust {
    /// Nothing: the normalized pre-check ([`plausible`]) first, then the check in real
    /// units.
    Nothing,
    /// Nothing, but the candidate mostly passes: the check in real units only (a polished
    /// root pair of a quartic family that may still win, outside synchronization: each of
    /// the 145 such pairs of the 10,000 1-DOF worst-case inputs passed the pre-check).
    Likely,
    /// The limits and the target velocity and acceleration (a [`crossing`] profile, or the
    /// plateau's): the check in real units only.
    Valid,
    /// All of that and the target position to rounding (the plateau, a converged
    /// [`crossing`] root): its check may be deferred to its build (`Best::defer`).
    Exact,
}

/// Slack of the normalized pre-check of a candidate ([`plausible`]), relative to the scale
/// of each quantity: a thousand times the end tolerances and the limit slack, so that the
/// pre-check never rejects what the exact check in real units would accept; it only
/// spares building the profiles of candidates that are far off.
const PLAUSIBLE: f64 = 1e-6;

/// Whether the normalized candidate `t` (J = 1) can pass the exact check: every segment end
/// within the acceleration limits, every velocity extremum within the velocity limits, and
/// the end near the target, each with [`PLAUSIBLE`] slack.
fn plausible(o: &Oriented, t: &[f64; 7]) -> bool {
    let (vr, ar) = (
        (o.vmax - o.vmin).max(abs(o.v0)),
        (o.amax - o.amin).max(abs(o.a0)),
    );
    let (vs, as_) = (PLAUSIBLE * vr, PLAUSIBLE * ar);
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
            vpeak = vpeak.max(abs(v));
            travel += ti * vpeak;
            let a_end = a + j * ti;
            if j != 0.0 && (a < 0.0) != (a_end < 0.0) {
                let v_ext = v - a * a / (2.0 * j);
                if v_ext > o.vmax + vs || v_ext < o.vmin - vs {
                    return false;
                }
            }
            (p, v, a) = crate::profile::integrate(p, v, a, j, ti);
            if a > o.amax + as_ || a < o.amin - as_ || v > o.vmax + vs || v < o.vmin - vs {
                return false;
            }
            travel += ti * (abs(v) + ti * (abs(a) + ti));
        }
    }
    abs(v - o.vf) <= vs && abs(a - o.af) <= as_ && abs(p - o.d) <= PLAUSIBLE * travel + vs
}

/// Whether the normalized candidate `t` may end near the target position, a cheaper test
/// than [`plausible`] (no limits, no snapping): its end position within twice
/// [`plausible`]'s slack, taken over a bound on that check's position scale (the
/// displacement, the positions, and the duration T times twice the largest velocity, plus
/// T² times the largest acceleration, plus T³: each segment's terms), and over what its
/// snapping of a hold onto its level can move the position (the acceleration slack times
/// T²). It never rejects a candidate that [`plausible`] would pass (nor one with a segment
/// that `Best::offer` would keep).
fn may_reach(o: &Oriented, t: &[f64; 7]) -> bool {
    // A segment clearly negative: `Best::offer` rejects it as well.
    let scale = t.iter().map(|x| abs(*x)).sum::<f64>();
    if t.iter()
        .any(|&ti| !(ti >= -tolerance::NEGATIVE_DURATION * scale))
    {
        return false;
    }
    let (miss, scale) = end_miss(o, t, true);
    miss <= 2.0 * PLAUSIBLE * scale
}

/// The normalized duration of the root pair of a quartic family with normalized
/// durations `t`, its end miss relative to its scale ([`end_miss`]), and whether it
/// already ends on the target position to the polish's rounding floor
/// ([`polish_floor`]; the velocity equation holds by the family's algebra), if it is
/// worth the polish: no segment clearly negative, a duration that may still win
/// ([`Best::may_win`], asked again before the polish: [`Pairs::polish_shortest_first`]),
/// and an end near the target position. The polish moves the pair by at most
/// [`POLISH_REACH`] of the duration, and a true root misses the target only by its
/// conditioning; a spurious one (the other sign of a squared variable, which the
/// eliminated polynomial cannot tell apart) misses it by far.
fn worth_polishing(o: &Oriented, t: &[f64; 7], best: &Best<'_>) -> Option<(f64, f64, bool)> {
    let duration = t.iter().map(|x| abs(*x)).sum::<f64>();
    if t.iter().any(|&ti| ti < -POLISH_REACH * duration) || !best.may_win(duration) {
        return None;
    }
    let (miss, scale) = end_miss(o, t, false);
    let relative = miss / scale;
    (relative <= POLISH_REACH).then_some((duration, relative, miss <= polish_floor(o)))
}

/// The end miss of `t` relative to its scale ([`end_miss`], negative segments as they
/// are).
fn relative_miss(o: &Oriented, t: &[f64; 7]) -> f64 {
    let (miss, scale) = end_miss(o, t, false);
    miss / scale
}

/// The root pairs of one quartic family that are worth the polish ([`worth_polishing`]),
/// with their normalized durations and whether they already end on the target: at most
/// two per root (the two signs of `none`'s trough).
struct Pairs {
    kept: heapless::Vec<(f64, bool, f64, f64), { 2 * crate::bounds::MAX_ROOTS }>,
}

impl Pairs {
    fn new() -> Self {
        Self {
            kept: heapless::Vec::new(),
        }
    }

    /// Keeps the pair (x, y) of normalized duration `duration`, `settled` if it already
    /// ends on the target.
    fn keep(&mut self, duration: f64, settled: bool, x: f64, y: f64) {
        let _ = self.kept.push((duration, settled, x, y));
    }

    /// Keeps the pair (x, y) of family `fam` if it is worth the polish.
    fn keep_worth(&mut self, o: &Oriented, fam: &Affine, x: f64, y: f64, best: &Best<'_>) {
        if let Some((duration, _, settled)) = worth_polishing(o, &fam.at(x, y), best) {
            self.keep(duration, settled, x, y);
        }
    }

    /// Polishes and offers the pairs kept, shortest first, each only while its duration
    /// may still beat the best so far ([`Best::may_win`]): a short valid candidate spares
    /// the polish and the check of every longer one. (A quartic's roots come in the order
    /// of its variable, not of the duration.) A pair that already ends on the target to
    /// the polish's rounding floor is offered as it is.
    fn polish_shortest_first(mut self, o: &Oriented, fam: &Affine, best: &mut Best<'_>) {
        crate::math::sort_by_key(&mut self.kept, |p| p.0);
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

/// How far the normalized candidate `t` ends from the target position, and the scale of
/// [`may_reach`] to measure it against. Its segments of negative duration are integrated
/// as they are (the algebra of a family holds for them too) unless `clamp`, where they
/// count as zero (as `Best::offer` clamps them).
fn end_miss(o: &Oriented, t: &[f64; 7], clamp: bool) -> (f64, f64) {
    let (mut p, mut v, mut a) = (0.0, o.v0, o.a0);
    let (mut w, mut aa, mut total) = (abs(v), abs(a), 0.0);
    for (&ti, &j) in t.iter().zip(PATTERN.iter()) {
        if ti > 0.0 || (!clamp && ti < 0.0) {
            (p, v, a) = crate::profile::integrate(p, v, a, j, ti);
            w = w.max(abs(v));
            aa = aa.max(abs(a));
            total += abs(ti);
        }
    }
    let (vr, ar) = (
        (o.vmax - o.vmin).max(abs(o.v0)),
        (o.amax - o.amin).max(abs(o.a0)),
    );
    let scale = abs(o.d) + o.p_abs + total * (2.0 * w + total * (aa + total));
    (abs(p - o.d), scale + vr + ar * total * total)
}

/// Bounds on the acceleration levels of a plateau-free profile in orientation `o`, from the
/// velocity limit alone (with [`PLAUSIBLE`] slack, so they only ever widen an interval).
///
/// Up, the velocity rises while the acceleration is positive. With peak a1 ≥ 0 reached
/// from a0 and the acceleration back at zero, the velocity is v0 + a1² − a0²/2 ≤ V. If
/// the trough a2 stays positive instead (only where af > a2), the velocity at a2 is
/// a2²/2 lower and still at most vf − (af² − a2²)/2 ≤ V. Either way
/// a1² ≤ V − v0 + a0²/2 + max(af, 0)²/2. Mirrored in time, the trough obeys
/// a2² ≤ V − vf + af²/2 + max(−a0, 0)²/2. A peak held at the limit A (the `…Trap…`
/// first lobe) is therefore impossible where A exceeds the peak bound, and likewise a
/// trough held at Am.
#[derive(Clone, Copy, Debug)]
struct Caps {
    /// Largest peak a1.
    peak: f64,
    /// Lowest trough a2 (negative).
    trough: f64,
}

fn caps(o: &Oriented) -> Caps {
    let slack = PLAUSIBLE * (o.vmax - o.vmin).max(abs(o.v0)).max(abs(o.vf));
    let (a0, af) = (o.a0, o.af);
    let over_start = 0.5 * a0 * a0 + 0.5 * af.max(0.0) * af.max(0.0);
    let over_end = 0.5 * af * af + 0.5 * (-a0).max(0.0) * (-a0).max(0.0);
    Caps {
        peak: sqrt_pos(o.vmax - o.v0 + over_start + slack),
        trough: -sqrt_pos(o.vmax - o.vf + over_end + slack),
    }
}

/// A plateau-free family: segment durations affine in two free variables,
/// `t = base + x·dx + y·dy` (normalized).
#[derive(Clone, Copy, Debug)]
struct Affine {
    base: [f64; 7],
    dx: [f64; 7],
    dy: [f64; 7],
}

impl Affine {
    fn at(&self, x: f64, y: f64) -> [f64; 7] {
        let mut t = self.base;
        for ((ti, dx), dy) in t.iter_mut().zip(self.dx).zip(self.dy) {
            *ti += x * dx + y * dy;
        }
        t
    }
}

/// How far (relative to the candidate's total duration) the polish can move a segment
/// duration of a root pair of the quartic families (`acc0`, `acc1`, `none`): the pair
/// comes from the quartic root, accurate to far better than this except at a tangency,
/// where (in `none`) both signs of the trough meet, and both stay in.
const POLISH_REACH: f64 = 1e-3;

/// End velocity and position residuals of normalized durations `t` (J = 1), and their
/// derivatives with respect to each segment duration: lengthening segment k by δ shifts
/// the end state by (v_k, a_k, j_k)·δ at its end, which the remaining time R propagates to
/// Δv = (a_k + j_k R)δ and Δp = (v_k + a_k R + j_k R²/2)δ.
fn residual(o: &Oriented, t: &[f64; 7]) -> (f64, f64, [f64; 7], [f64; 7]) {
    let (mut p, mut v, mut a) = (0.0, o.v0, o.a0);
    let mut ends = [(0.0, 0.0); 7];
    for ((&ti, &j), e) in t.iter().zip(PATTERN.iter()).zip(ends.iter_mut()) {
        (p, v, a) = crate::profile::integrate(p, v, a, j, ti);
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
fn polish_floor(o: &Oriented) -> f64 {
    4.0 * f64::EPSILON * (1.0 + abs(o.d) + abs(o.v0) + abs(o.vf) + o.vmax)
}

/// Newton polish of (x, y) on the exact end-state equations: the eliminated polynomial's
/// root can be off by cancellation in its coefficients (and the second variable, recovered
/// from the first, more so); two steps on the unreduced system restore full precision.
fn polish(o: &Oriented, f: &Affine, mut x: f64, mut y: f64) -> (f64, f64) {
    let dot = |a: &[f64; 7], b: &[f64; 7]| a.iter().zip(b).map(|(p, q)| p * q).sum::<f64>();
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
        (x, y, err, rv, rp, dv, dp) = (nx, ny, nerr, nrv, nrp, ndv, ndp);
    }
    (x, y)
}

/// The plateau family: rise to (V, 0), cruise, fall to (vf, af); closed form: the
/// profile [`through_peak`] gives at vp = V, with the cruise that covers the rest of the
/// displacement ([`peak_travel`] covers the ramps).
fn plateau(top: &Sample) -> [f64; 7] {
    let mut t = top.t;
    t[3] = -top.r / top.vp;
    t
}

/// The crossing profile of one velocity vp ([`through_peak`]): its durations, its
/// displacement less the target's, `r`, and the slope of `r` in vp.
#[derive(Clone, Copy, Debug)]
struct Sample {
    vp: f64,
    t: [f64; 7],
    r: f64,
    slope: f64,
}

impl Sample {
    /// A placeholder, before the sample is taken.
    const NONE: Self = Self {
        vp: 0.0,
        t: [0.0; 7],
        r: 0.0,
        slope: 0.0,
    };
}

/// The [`Sample`] of orientation `o` at `vp`.
fn sample(o: &Oriented, vp: f64) -> Sample {
    let (t, p1, p2) = through_peak(o, vp);
    Sample {
        vp,
        t,
        r: peak_travel(o, vp, &t, p1, p2) - o.d,
        slope: (p1 + p2) * (vp / (p1 * p2) + 0.5),
    }
}

/// The profile of orientation `o` that rises to (vp, 0) and falls from there to the target
/// with no cruise between: its normalized durations, and the magnitudes of its peak and
/// trough accelerations (either held at its limit where the ramp needs it). Defined for
/// vp ≥ max(b0, bf), where the rise ramps up first and the fall down first.
fn through_peak(o: &Oriented, vp: f64) -> ([f64; 7], f64, f64) {
    let (a, am, a0, af, v0, vf) = (o.amax, o.amin, o.a0, o.af, o.v0, o.vf);
    // Rise: peak p1 with p1² = vp − v0 + a0²/2 (at least a0: rounding at vp = b0).
    let p1 = sqrt_pos(vp - v0 + 0.5 * a0 * a0).max(a0);
    let (t1, h1, t3, p1) = if p1 > a {
        (
            a - a0,
            ((vp - v0 - a * a + 0.5 * a0 * a0) / a).max(0.0),
            a,
            a,
        )
    } else {
        (p1 - a0, 0.0, p1, p1)
    };
    // Fall: trough p2 with p2² = vp − vf + af²/2 (at most af).
    let p2 = (-sqrt_pos(vp - vf + 0.5 * af * af)).min(af);
    let (t5, h2, t7, p2) = if p2 < am {
        (
            -am,
            ((vp - vf - am * am + 0.5 * af * af) / -am).max(0.0),
            af - am,
            am,
        )
    } else {
        (-p2, 0.0, af - p2, p2)
    };
    ([t1, h1, t3, 0.0, t5, h2, t7], p1, -p2)
}

/// The displacement of the profile [`through_peak`] gives for `vp` (durations `t`, peak
/// and trough magnitudes `p1`, `p2`), in closed form: with J = 1, a ramp of duration τ
/// from (v, a) at jerk s covers v·τ + a·τ²/2 + s·τ³/6, and the holds move at constant
/// acceleration; the rise ends at vp, the fall starts there.
fn peak_travel(o: &Oriented, vp: f64, t: &[f64; 7], p1: f64, p2: f64) -> f64 {
    let [t1, h1, t3, _, t5, h2, t7] = *t;
    let (v0, a0) = (o.v0, o.a0);
    // Rise: +J from a0 to p1, hold at p1, −J from p1 to zero (ending at vp, so the last
    // ramp covers vp·t3 − t3³/6 backwards from its end).
    let rise = t1 * (v0 + t1 * (0.5 * a0 + t1 * (1.0 / 6.0)))
        + h1 * (v0 + 0.5 * (p1 * p1 - a0 * a0) + 0.5 * p1 * h1)
        + t3 * (vp - t3 * t3 * (1.0 / 6.0));
    // Fall: −J from zero to −p2 (starting at vp), hold, +J from −p2 to af.
    let v5 = vp - 0.5 * t5 * t5;
    let v6 = v5 - p2 * h2;
    let fall = t5 * (vp - t5 * t5 * (1.0 / 6.0))
        + h2 * (v5 - 0.5 * p2 * h2)
        + t7 * (v6 + t7 * (-0.5 * p2 + t7 * (1.0 / 6.0)));
    rise + fall
}

/// The plateau-free profiles of orientation `o` whose acceleration crosses zero once, from
/// the peak down to the trough (peak a1 ≥ 0 ≥ trough a2; every family, held or not): the
/// roots of one equation in the velocity vp at the crossing.
///
/// Such a profile is a rise to (vp, 0) and a fall from there ([`through_peak`]), one for
/// every vp in [max(b0, bf), V], and its displacement D(vp) is continuously
/// differentiable: with the ramps' durations τk and their deficits Ek = ∫ (vp − v) dt,
/// D = vp·(τ1 + τ2) − E1 − E2, dEk/dvp = τk − pk/2 (see `step2::cruise_residual`) and
/// dτk/dvp = 1/pk (a triangle's peak grows as the square root of the velocity change,
/// a hold linearly), so D′(vp) = vp·(1/p1 + 1/p2) + (p1 + p2)/2 (p1, p2 the peak and
/// trough magnitudes). D grows wherever vp ≥ 0; for vp < 0 it turns where
/// vp = −p1·p2/2, which on each piece (each ramp a triangle or held) is a quadratic
/// equation in vp (its roots that lie off the piece are no turning points, and are not
/// sampled). D′ is continuous across the kinks where a ramp reaches its limit, so between
/// the ends and those turning points D is monotone: each sign change of D − d holds one
/// root, found by a safeguarded iteration of Halley's steps; a sample within rounding of d (a
/// tangency) is offered as it is. The candidates meet the target velocity and acceleration
/// by construction.
///
/// `top` is the sample at vp = V, which the plateau profile is built from. Where the whole
/// range is vp ≥ 0 (D grows) and D(V) falls short of d by more than rounding, there is no
/// root and no tangency (the plateau covers the rest), and nothing else is sampled.
fn crossing(o: &Oriented, top: &Sample, best: &mut Best<'_>) {
    let (a, am, a0, af, v0, vf) = (o.amax, o.amin, o.a0, o.af, o.v0, o.vf);
    let lo = crossing_low(o);
    let hi = o.vmax;
    if !(lo <= hi) {
        return;
    }
    let (c1, c2) = (v0 - 0.5 * a0 * a0, vf - 0.5 * af * af);
    let mut xs = [0.0; CROSSING_SAMPLES];
    let mut n = 0;
    let mut push = |x: f64| {
        if x >= lo
            && x <= hi
            && let Some(slot) = xs.get_mut(n)
        {
            *slot = x;
            n += 1;
        }
    };
    push(lo);
    push(hi);
    // The turning points vp = −p1·p2/2 < 0, squared: triangle and triangle
    // (p1² = vp − c1, p2² = vp − c2), held and triangle, triangle and held, held and held.
    // (D is continuously differentiable across the kinks where a ramp reaches its limit,
    // so only the turning points split it into monotone pieces; there are none where
    // every vp of the range is at least zero.)
    // Each candidate is a turning point only on its own piece (the rise held where
    // vp − c1 ≥ A², the fall where vp − c2 ≥ Am²); one off its piece is no turning point
    // and is not sampled. (Membership with slack: on a kink, where two pieces' candidates
    // meet, rounding may put both a hair outside.)
    if lo < 0.0 {
        let slack = PLAUSIBLE * (abs(c1) + abs(c2) + a * a + am * am);
        let on = |x: f64, c: f64, lim: f64, held: bool| {
            if held {
                x - c >= lim * lim - slack
            } else {
                x - c <= lim * lim + slack
            }
        };
        for (q2, q1, q0, held1, held2) in [
            (3.0, c1 + c2, -c1 * c2, false, false),
            (4.0, -a * a, a * a * c2, true, false),
            (4.0, -am * am, am * am * c1, false, true),
        ] {
            let disc = q1 * q1 - 4.0 * q2 * q0;
            if disc >= 0.0 {
                let r = sqrt_pos(disc);
                for x in [(-q1 - r) / (2.0 * q2), (-q1 + r) / (2.0 * q2)] {
                    if x < 0.0 && on(x, c1, a, held1) && on(x, c2, am, held2) {
                        push(x);
                    }
                }
            }
        }
        let x = 0.5 * a * am;
        if on(x, c1, a, true) && on(x, c2, am, true) {
            push(x);
        }
    }
    // The scale of the displacement's rounding: its terms (velocities over the duration),
    // and the magnitude of the positions it is the difference of (a state at rest a
    // rounding error off its target needs a profile whose travel is below an ulp of them).
    let scale =
        |s: &Sample| abs(o.d) + o.p_abs + (abs(v0) + abs(s.vp) + abs(vf)) * s.t.iter().sum::<f64>();
    let tangent = |s: &Sample| abs(s.r) <= PLAUSIBLE * scale(s);
    if lo >= 0.0 && top.r < 0.0 && !tangent(top) {
        return;
    }
    let pts = xs.get_mut(..n).unwrap_or(&mut []);
    sort(pts);
    // The residual with the slope whose Newton step is Halley's, f/(f′ − f·f″/(2f′)): with
    // qk = 1/pk and p′k = qk/2 on a triangle (pk² = vp − ck), 0 on a held ramp,
    // D″ = q1 + q2 − vp·(p′1·q1² + p′2·q2²) + (p′1 + p′2)/2.
    let residual = |vp: f64| {
        let s = sample(o, vp);
        let (q1, q2) = (1.0 / s.t[2], 1.0 / s.t[4]);
        let d1 = if s.t[1] > 0.0 { 0.0 } else { 0.5 * q1 };
        let d2 = if s.t[5] > 0.0 { 0.0 } else { 0.5 * q2 };
        let f2 = q1 + q2 - vp * (d1 * q1 * q1 + d2 * q2 * q2) + 0.5 * (d1 + d2);
        (s.r, s.slope - s.r * f2 / (2.0 * s.slope))
    };
    let mut prev: Option<Sample> = None;
    let mut prev_duration = 0.0;
    for &x in pts.iter() {
        #[allow(clippy::float_cmp)] // exact: the top sample is this one, already computed
        let s = if x == top.vp { *top } else { sample(o, x) };
        if tangent(&s) {
            let _ = best.offer(o, s.t);
        }
        // (The durations grow with vp, both ramps lengthening: a bracket whose lower end
        // is already too long to beat the best so far holds no root that could.)
        if let Some(p) = prev
            && p.vp < x
            && p.r != 0.0
            && s.r != 0.0
            && (p.r < 0.0) != (s.r < 0.0)
            && best.may_win(prev_duration)
        {
            // From Newton's first step off the upper end (on 500 6-DOF inputs 6 % fewer
            // evaluations than from the chord's root), the chord's root where that step
            // leaves the bracket.
            // The root of the quadratic with the upper end's value and slope and the lower
            // end's value (D is convex where vp ≥ 0), else Newton's first step, else the chord's.
            let fit = x - fit_below(s.r, s.slope, p.r, x - p.vp);
            let newton = x - s.r / s.slope;
            let start = if fit > p.vp && fit < x {
                fit
            } else if newton > p.vp && newton < x {
                newton
            } else {
                p.vp - p.r * (x - p.vp) / (s.r - p.r)
            };
            // (A corner: the slope at the lower end is infinite, or finite only by the
            // rounding of a ramp that vanishes there.)
            let corner = !(abs(p.slope) * (x - p.vp) <= CORNER_STEEP * abs(s.r - p.r));
            let root = if !corner || start - p.vp > CORNER_SHARE * (x - p.vp) {
                roots::monotone_root_from(
                    p.vp,
                    p.r,
                    x,
                    start,
                    tolerance::FINAL_HALLEY_STEP,
                    &residual,
                )
            } else {
                corner_root(o, p.vp, p.r, &s, start)
            };
            // Exact where the displacement is met to well within the end tolerance.
            let s = sample(o, root);
            let trust = if abs(s.r) <= tolerance::DEFER_RESIDUAL * scale(&s) {
                Trust::Exact
            } else {
                Trust::Valid
            };
            let _ = best.offer_checked(o, s.t, trust);
        }
        prev_duration = s.t.iter().sum::<f64>();
        prev = Some(s);
    }
}

/// The root of a [`crossing`] bracket from `lo` (residual `r_lo`) to the sample `top`
/// where a ramp vanishes at `lo` and the first guess lies near it ([`CORNER_SHARE`]):
/// there D has a square-root corner (an infinite slope), along which Newton's steps in vp
/// crawl (seen: 14 evaluations for a root 3e-5 of the bracket above the corner). In
/// z = √(vp − lo) D is smooth, and the root is solved there, from the first `guess` in vp
/// (a fit in z, with D's curvature in z, lay three times too far on the slowest inputs).
/// Its steps end where they move vp by [`tolerance::FINAL_NEWTON_STEP`] of the bracket's
/// velocities (a step δz moves vp by 2z·δz; at the guess's z, capped at 1e-6 of z), not
/// of z: the residual is only as fine as vp, whose rounding, seen from z, lies far above
/// z's own.
#[cold]
#[inline(never)]
fn corner_root(o: &Oriented, lo: f64, r_lo: f64, top: &Sample, guess: f64) -> f64 {
    let width = sqrt_pos(top.vp - lo);
    let in_z = |z: f64| {
        let s = sample(o, lo + z * z);
        (s.r, 2.0 * z * s.slope)
    };
    let z = sqrt_pos(guess - lo);
    let z = if z > 0.0 && z < width { z } else { 0.5 * width };
    let scale = abs(lo).max(abs(top.vp));
    let within = (tolerance::FINAL_NEWTON_STEP * scale / (2.0 * z * z)).min(1e-6);
    let z = roots::monotone_root_from(0.0, r_lo, width, z, within, &in_z);
    lo + z * z
}

/// How far below the upper end of a bracket of width `w` the root lies of the quadratic
/// that has the residual `r` and slope `slope` at that end and the residual `r_lo` at the
/// lower one (convex: its curvature is clamped at zero), in the stable form (no division
/// by the curvature): the first guess of a crossing root ([`crossing`], [`refine`]).
fn fit_below(r: f64, slope: f64, r_lo: f64, w: f64) -> f64 {
    let c = ((r_lo - r + slope * w) / (w * w)).max(0.0);
    let disc = (slope * slope - 4.0 * c * r).max(0.0);
    2.0 * r / (slope + sqrt_pos(disc))
}

/// The lower end of [`crossing`]'s range: the larger of the velocities at which the rise
/// and the fall vanish.
fn crossing_low(o: &Oriented) -> f64 {
    (o.v0 + 0.5 * o.a0 * abs(o.a0)).max(o.vf - 0.5 * o.af * abs(o.af))
}

/// The share of a [`crossing`] bracket with a square-root corner at its lower end within
/// which a first guess of its root sends the search to [`corner_root`] (above it, the
/// guess from the fit in vp converges faster).
const CORNER_SHARE: f64 = 1.0 / 16.0;

/// How much steeper than the chord a [`crossing`] bracket's lower end must be to count as
/// a square-root corner (see [`corner_root`]). There D′ grows as 1/√(vp − lo), and where
/// the ramp vanishes exactly at lo its rounding leaves D′ finite but near 1e8 (a chord ratio
/// of 1e7); at a smooth end the ratio is of the order of one.
const CORNER_STEEP: f64 = 1e3;

/// `PosTrapNegTri`: peak held at A for h1, trough a2 free.
fn acc0(o: &Oriented, caps: &Caps, best: &mut Best<'_>) {
    let (a, a0, af, v0, vf, d) = (o.amax, o.a0, o.af, o.v0, o.vf, o.d);
    // Crossing profiles (a2 ≤ 0) are `crossing`'s; here a trough above zero (af > 0).
    if a > caps.peak || !(af > 0.0) {
        return;
    }
    let s = tolerance::ROOT_INTERVAL;
    let fam = Affine {
        base: [a - a0, 0.0, a, 0.0, 0.0, 0.0, af],
        dx: [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        dy: [0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0],
    };
    // Only troughs whose profile would beat the best so far: the duration
    // T(a2) = 2A − a0 + af − 2a2 + h1(a2) is a convex quadratic in a2.
    let c0 = 2.0 * a - a0 + af + (-a * a + 0.5 * a0 * a0 - 0.5 * af * af - v0 + vf) / a;
    // (A hold of at least zero: a2² ≥ A² − a0²/2 + af²/2 + v0 − vf, from h1 below.)
    let held = a * a - 0.5 * a0 * a0 + 0.5 * af * af + v0 - vf;
    let lowest = o.amin.max(caps.trough).max(0.0).max(sqrt_pos(held));
    let Some((lo, hi)) = best.shorter_where(1.0 / a, -2.0, c0, lowest - s, a.min(af) + s) else {
        return;
    };
    let longest = |x: f64| (x / a - 2.0) * x + c0;
    if out_of_reach(o, longest(lo).max(longest(hi))) {
        return;
    }
    // With u0 = v0 − a0²/2 and uf = vf − af²/2 (factored with sympy from its 15 monomials):
    // A²(u0 + uf) + A(af³/3 − a0³/3 + 2(af·uf − a0·u0) − 2d) + (uf − u0)(uf + u0).
    let (u0, uf) = (v0 - 0.5 * a0 * a0, vf - 0.5 * af * af);
    let c0 = a * a * (u0 + uf)
        + a * ((af * af * af - a0 * a0 * a0) * (1.0 / 3.0) + 2.0 * (af * uf - a0 * u0) - 2.0 * d)
        + (uf - u0) * (uf + u0);
    let c = [
        c0,
        2.0 * a * af * af - 4.0 * a * vf,
        a * a - af * af + 2.0 * vf,
        -2.0 * a,
        1.0,
    ];
    let mut pairs = Pairs::new();
    for a2 in roots_in(c, lo, hi) {
        let h1 = (-a * a + 0.5 * a0 * a0 + a2 * a2 - 0.5 * af * af - v0 + vf) / a;
        pairs.keep_worth(o, &fam, h1, a2, best);
    }
    pairs.polish_shortest_first(o, &fam, best);
}

/// `PosTriNegTrap`: peak a1 free, trough held at Am for h2.
fn acc1(o: &Oriented, caps: &Caps, best: &mut Best<'_>) {
    let (am, a0, af, v0, vf, d) = (o.amin, o.a0, o.af, o.v0, o.vf, o.d);
    // Crossing profiles (a1 ≥ 0) are `crossing`'s; here a peak below zero (a0 < 0).
    if am < caps.trough || !(a0 < 0.0) {
        return;
    }
    let s = tolerance::ROOT_INTERVAL;
    let fam = Affine {
        base: [-a0, 0.0, -am, 0.0, 0.0, 0.0, af - am],
        dx: [1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
        dy: [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
    };
    // Only peaks whose profile would beat the best so far: the duration
    // T(a1) = 2a1 − a0 − 2Am + af + h2(a1) is a convex quadratic in a1 (Am < 0).
    let c0 = -a0 - 2.0 * am + af + (am * am + 0.5 * a0 * a0 - 0.5 * af * af - v0 + vf) / am;
    // (A hold of at least zero: a1² ≥ Am² + a0²/2 − af²/2 − v0 + vf, from h2 below.)
    let held = am * am + 0.5 * a0 * a0 - 0.5 * af * af - v0 + vf;
    let highest = o.amax.min(caps.peak).min(0.0).min(-sqrt_pos(held));
    let Some((lo, hi)) = best.shorter_where(-1.0 / am, 2.0, c0, a0.max(am) - s, highest + s) else {
        return;
    };
    let longest = |x: f64| (2.0 - x / am) * x + c0;
    if out_of_reach(o, longest(lo).max(longest(hi))) {
        return;
    }
    // With u0 = v0 − a0²/2 and uf = vf − af²/2, as in `acc0`:
    // Am²(u0 + uf) + Am(a0³/3 − af³/3 + 2(a0·u0 − af·uf) + 2d) + (u0 − uf)(u0 + uf).
    let (u0, uf) = (v0 - 0.5 * a0 * a0, vf - 0.5 * af * af);
    let c0 = am * am * (u0 + uf)
        + am * ((a0 * a0 * a0 - af * af * af) * (1.0 / 3.0) + 2.0 * (a0 * u0 - af * uf) + 2.0 * d)
        + (u0 - uf) * (u0 + uf);
    let c = [
        c0,
        2.0 * am * a0 * a0 - 4.0 * am * v0,
        am * am - a0 * a0 + 2.0 * v0,
        -2.0 * am,
        1.0,
    ];
    let mut pairs = Pairs::new();
    for a1 in roots_in(c, lo, hi) {
        let h2 = (am * am + 0.5 * a0 * a0 - a1 * a1 - 0.5 * af * af - v0 + vf) / am;
        pairs.keep_worth(o, &fam, a1, h2, best);
    }
    pairs.polish_shortest_first(o, &fam, best);
}

/// `PosTriNegTri`: peak a1 and trough a2 free; the resultant of the velocity and position
/// equations in a1, then a2 = ±sqrt(a1² − k) from the velocity equation.
fn none(o: &Oriented, caps: &Caps, best: &mut Best<'_>, decide: bool) {
    let (a0, af, v0, vf, d) = (o.a0, o.af, o.v0, o.vf, o.d);
    // a2² = a1² + (v0 − vf) − a0²/2 + af²/2
    let k = v0 - vf - 0.5 * a0 * a0 + 0.5 * af * af;
    // The crossing profiles (a1 ≥ 0 ≥ a2) are `crossing`'s; here the others: a peak
    // below zero (from a0 < 0), or a trough above it (up to af > 0, so that
    // a1² = a2² − k ≤ af² − k). The middle ramp falls (a1 ≥ a2): a trough above zero
    // needs a1 ≥ a2 = √(a1² + k), so k ≤ 0, and a peak below zero needs
    // a2 = −√(a1² + k) ≤ a1, so k ≥ 0. Where k lies clearly beyond rounding, it leaves one
    // of the two (on the 1-DOF worst-case set, 909 of the 1,110 root pairs the polish
    // check turned down were of the other kind, with a negative ramp).
    let k_slack = PLAUSIBLE * (abs(v0) + abs(vf) + 0.5 * (a0 * a0 + af * af));
    let peak_below = a0 < 0.0 && k >= -k_slack;
    let trough_above = af > 0.0 && k <= k_slack;
    // (A peak below zero towards af < 0 rises to af at the end, from a trough at most af:
    // a1² + k = a2² ≥ af², so a1 ≤ −√(af² − k). Above it the last ramp is negative.)
    let mut top = f64::NEG_INFINITY;
    if peak_below {
        top = if af < 0.0 {
            -sqrt_pos(af * af - k)
        } else {
            0.0
        };
    }
    if trough_above && af * af - k >= 0.0 {
        top = top.max(sqrt_pos(af * af - k));
    }
    if top == f64::NEG_INFINITY {
        return;
    }
    // The trough within the limits (this family holds no acceleration): below zero
    // (from a0 < 0) a2 ≥ amin, so a1² = a2² − k ≤ amin² − k; above zero a2 ≤ af.
    let mut widest_sq = f64::NEG_INFINITY;
    if peak_below {
        widest_sq = o.amin * o.amin - k;
    }
    if trough_above {
        widest_sq = widest_sq.max(af * af - k);
    }
    if !(widest_sq >= 0.0) {
        return;
    }
    let s = tolerance::ROOT_INTERVAL;
    // (A trough above zero alone: the peak lies above it, a1 ≥ √(−k).)
    let floor = if peak_below {
        f64::NEG_INFINITY
    } else {
        sqrt_pos(-k)
    };
    let lo = a0.max(o.amin).max(-sqrt_pos(widest_sq)).max(floor) - s;
    let hi = o.amax.min(caps.peak).min(top) + s;
    // The duration T = 2(a1 − a2) + af − a0, with |a2| = sqrt(a1² + k), is at most:
    let widest = abs(lo).max(abs(hi));
    let reach = sqrt_pos(widest * widest + k);
    if out_of_reach(o, 2.0 * (hi + reach) + af - a0) {
        return;
    }
    let fam = Affine {
        base: [-a0, 0.0, 0.0, 0.0, 0.0, 0.0, af],
        dx: [1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
        dy: [0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0],
    };
    // Decision: with one sign of the trough alone, the one k admits beyond rounding, the
    // displacement is solved on its monotone pieces, not through the quartic, whose roots
    // hold the other sign's too ([`none_monotone`]).
    let sigma = if peak_below { -1.0 } else { 1.0 };
    if decide && peak_below != trough_above && sigma * k < -k_slack {
        none_monotone(o, &fam, k, sigma, (lo, hi), best);
        return;
    }
    let q = -a0 * a0 + af * af + 2.0 * v0 - 2.0 * vf;
    let r = -a0 * a0 * a0 + 3.0 * a0 * v0 + af * af * af - 3.0 * af * vf + 3.0 * d;
    // The resultant's constant term, 8r² − 9q(q + 2a0² − 4v0)² (factored: a tenth of the
    // operations of its 28 monomials, and fewer roundings).
    let a02 = a0 * a0;
    let g = q + 2.0 * a02 - 4.0 * v0;
    let c0 = 8.0 * r * r - 9.0 * q * g * g;
    let c = [
        c0,
        -48.0 * (2.0 * v0 - a02) * r,
        18.0 * q * q,
        -48.0 * r,
        36.0 * q,
    ];
    let mut pairs = Pairs::new();
    for a1 in roots_in(c, lo, hi) {
        let m = sqrt_pos(a1 * a1 + k);
        // Both signs where both kinds may hold (k within rounding of zero): the root a1
        // carries the quartic's conditioning, which the square root can amplify; the
        // polish restores the pair, and `offer` rejects what then lies outside the family
        // (a negative duration). Otherwise the sign of the kind that may.
        for a2 in [-m, m] {
            if (a2.is_sign_negative() && !peak_below) || (a2.is_sign_positive() && !trough_above) {
                continue;
            }
            // A sign whose segments come out clearly negative before the polish lies
            // outside the family (the polish only moves the pair by the conditioning of
            // the root, far less than POLISH_REACH of the profile); so does a peak or a
            // trough clearly beyond the acceleration limits (this family holds neither),
            // and a pair that clearly crosses zero between them is `crossing`'s.
            // (Both signs of the trough meet the velocity equation, which holds a2²; only
            // the true one the displacement.)
            let t = fam.at(a1, a2);
            let reach = POLISH_REACH * t.iter().map(|x| abs(*x)).sum::<f64>();
            if a1 > o.amax + reach || a2 < o.amin - reach || (a1 > reach && a2 < -reach) {
                continue;
            }
            let Some((duration, miss, settled)) = worth_polishing(o, &t, best) else {
                continue;
            };
            // A root of the resultant is a root of one sign of the trough; the other sign
            // meets the velocity equation only. Where this sign misses the target by far
            // more than rounding and the other sign lands on it, the root is the other
            // sign's (mostly a crossing profile, `crossing`'s), and a polish from here
            // would walk up to a tenth of the variable to some other root (a neighbour's, or
            // a crossing profile).
            if miss > tolerance::SIGN_DOUBT
                && miss > tolerance::SIGN_SEPARATION * relative_miss(o, &fam.at(a1, -a2))
            {
                continue;
            }
            pairs.keep(duration, settled, a1, a2);
        }
    }
    pairs.polish_shortest_first(o, &fam, best);
}

/// [`none`]'s profiles with the trough of sign `sigma` alone (a2 = σ·√(a1² + k), for k of
/// the opposite sign, beyond rounding) and the peak a1 in `range`, solved on the monotone
/// pieces of their displacement and offered to `best`.
///
/// With J = 1, from p = 0, the three ramps (a0 to a1, a1 to a2, a2 to af) cover
/// D = a0³/3 − a0²·af/2 − a0·v0 + af³/6 + af·v0 + a1³ + a1²·af + a1·(2v0 − a0²)
///     + a2³ − a2²·af + a2·(a0² − 2a1² − 2v0),
/// and along a2² = a1² + k its slope is dD/da1 = (a1 − a2)·(a1·a2 − 2a2² + af² − 2vf)/a2
/// (derived with sympy), or dD/da2 = (a1 − a2)·(a1·a2 − 2a2² + af² − 2vf)/a1. The
/// variable is the one the other is a smooth function of: the peak below zero (σ < 0,
/// k > 0, |a2| ≥ √k), the trough above it (σ > 0, k < 0, a1 ≥ √−k; in a1 the trough
/// would have a square-root corner where it vanishes, along which Newton's iterates
/// resolved the position only to about 3e-11). The first factor vanishes only where k = 0; the
/// second where a1·a2 = 2a2² + w (w = 2vf − af²), which squared with u = a1² reads
/// 3u² + (7k + 4w)·u + (2k + w)² = 0: for each of its roots u ≥ 0 with u + k > 0 the one
/// turning point a2 = σ·√(u + k), a1 = (2a2² + w)/a2 (a1 > 0 where σ > 0). So D is
/// monotone between the range's ends and the turning points (checked numerically on
/// 10⁵ pieces): each sign change of D − d between them holds one root, found by a
/// safeguarded Newton iteration, and none lies elsewhere, except at a sample within
/// rounding of the target (a tangency), which is offered as it is. The duration
/// 2(a1 − a2) + af − a0 grows with the variable where σ < 0 and falls where σ > 0
/// (|a1| < |a2| in the one, a1 > a2 > 0 in the other), so the pieces are taken shortest
/// first, each only while its shorter end may still win. Each root meets the target
/// velocity and acceleration by construction, and the position to rounding.
fn none_monotone(
    o: &Oriented,
    fam: &Affine,
    k: f64,
    sigma: f64,
    range: (f64, f64),
    best: &mut Best<'_>,
) {
    let (a0, af, v0, vf) = (o.a0, o.af, o.v0, o.vf);
    let (lo, hi) = range;
    let peak_below = sigma < 0.0;
    // The pair (a1, a2) of the variable x, and the variable's range.
    let pair = |x: f64| {
        if peak_below {
            (x, -sqrt_pos(x * x + k))
        } else {
            (sqrt_pos(x * x - k), x)
        }
    };
    let (x_lo, x_hi) = if peak_below {
        (lo, hi)
    } else {
        let s = tolerance::ROOT_INTERVAL;
        let below = if lo > 0.0 { sqrt_pos(lo * lo + k) } else { 0.0 };
        (below - s, sqrt_pos(hi * hi + k) + s)
    };
    let a02 = a0 * a0;
    let lin = 2.0 * v0 - a02;
    let c = a0 * (a02 * (1.0 / 3.0) - 0.5 * a0 * af - v0) + af * (af * af * (1.0 / 6.0) + v0) - o.d;
    let w = 2.0 * vf - af * af;
    let value = |(a1, a2): (f64, f64)| {
        c + a1 * (a1 * (a1 + af) + lin) + a2 * (a2 * (a2 - af) - 2.0 * a1 * a1 - lin)
    };
    let residual = |x: f64| {
        let (a1, a2) = pair(x);
        let slope = (a1 - a2) * (a1 * a2 - 2.0 * a2 * a2 - w);
        (value((a1, a2)), slope / if peak_below { a2 } else { a1 })
    };
    // The rounding of D − d, over the magnitude of D's terms on the range (a bound).
    let m = abs(a0)
        .max(abs(af))
        .max(abs(lo))
        .max(abs(hi))
        .max(sqrt_pos(abs(k)));
    let tangent = PLAUSIBLE * (abs(o.d) + o.p_abs + 8.0 * m * (m * m + abs(v0) + abs(vf)));
    // The samples (variable, residual): the ends and the turning points.
    let mut pts = [(0.0, 0.0); 4];
    let mut n = 0;
    let mut signs = [false; 2];
    let mut push = |x: f64| {
        let r = value(pair(x));
        if let (Some(slot), Some(s)) = (pts.get_mut(n), signs.get_mut(usize::from(r < 0.0))) {
            *slot = (x, r);
            *s = true;
            n += 1;
        }
    };
    push(x_lo);
    push(x_hi);
    let (b, c0) = (7.0 * k + 4.0 * w, (2.0 * k + w) * (2.0 * k + w));
    let disc = b * b - 12.0 * c0;
    if disc >= 0.0 {
        let root = sqrt_pos(disc);
        for u in [(-b - root) * (1.0 / 6.0), (-b + root) * (1.0 / 6.0)] {
            if u >= 0.0 && u + k > 0.0 {
                let a2 = sigma * sqrt_pos(u + k);
                let a1 = (2.0 * (u + k) + w) / a2;
                let x = if peak_below { a1 } else { a2 };
                if x > x_lo && x < x_hi && (peak_below || a1 > 0.0) {
                    push(x);
                }
            }
        }
    }
    let pts = pts.get_mut(..n).unwrap_or(&mut []);
    for &(x, r) in pts.iter() {
        if abs(r) <= tangent {
            let (a1, a2) = pair(x);
            let _ = best.offer(o, fam.at(a1, a2));
        }
    }
    // One sign at every sample (or NaN): no root, the most common case.
    if signs != [true; 2] {
        return;
    }
    // Shortest first: by the duration, which is monotone in the variable.
    crate::math::sort_by_key(pts, |&(x, _)| -sigma * x);
    for piece in pts.windows(2) {
        let [(x0, r0), (x1, r1)] = *piece else {
            continue;
        };
        if r0 == 0.0 || r1 == 0.0 || (r0 < 0.0) == (r1 < 0.0) {
            continue;
        }
        let (a1, a2) = pair(x0);
        if !best.may_win(fam.at(a1, a2).iter().sum::<f64>()) {
            break;
        }
        let (l, rl, h, rh) = if x0 < x1 {
            (x0, r0, x1, r1)
        } else {
            (x1, r1, x0, r0)
        };
        let x = roots::monotone_root(l, rl, h, rh, tolerance::FINAL_NEWTON_STEP, &residual);
        let (a1, a2) = pair(x);
        let _ = best.offer_checked(o, fam.at(a1, a2), Trust::Likely);
    }
}

/// Whether no profile of normalized duration at most `t` can cover the displacement of
/// `o` inside the limits. On a profile of duration T ≤ t the velocity is at most vmax and
/// at most min(v0 + A·s, vf + A·(T − s)) at time s (A the larger acceleration limit), so
/// its displacement is at most min(vmax·T, max(v0, vf)·T + A·T²/4); likewise from below.
/// Both bounds are convex or linear in T, so their extremes over T ∈ [0, t] lie at an
/// end. The profiles without a crossing are short, and most motions are far longer:
/// their quartics are then not solved at all.
fn out_of_reach(o: &Oriented, t: f64) -> bool {
    let am = o.amax.max(-o.amin);
    let swing = 0.25 * am * t * t;
    let most = (t * o.vmax).min((t * o.v0.max(o.vf) + swing).max(0.0));
    let least = (t * o.vmin).max((t * o.v0.min(o.vf) - swing).min(0.0));
    let slack = PLAUSIBLE * (abs(o.d) + o.p_abs + t * (o.vmax - o.vmin));
    o.d > most + slack || o.d < least - slack
}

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
fn plateau_decides(o: &Oriented) -> bool {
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
/// the band: every corner ([`corners`]) misses the target, and none is offered.
fn orientation_decides(up: &Oriented, down: &Oriented) -> (Option<bool>, bool) {
    let (v0, a0, vf, af) = (up.v0, up.a0, up.vf, up.af);
    let dv = vf - v0;
    let spread = 0.5 * (a0 * a0 + af * af);
    // The velocity gain of the single ramp from a0 to af; above it the fastest motion
    // rises first, below it falls first.
    let ramp = 0.5 * abs(af - a0) * (a0 + af);
    let fastest = if dv >= ramp {
        rise_first(up, dv + spread)
    } else {
        fall_first(up, -sqrt_pos(spread - dv))
    };
    if a0 + af > fastest.duration && dv < spread {
        return (gap_decides(up, &fastest), false);
    }
    if -(a0 + af) > fastest.duration && dv > -spread {
        // (In the mirror the same gap, below the V of the acceleration.)
        let mirrored = rise_first(down, -dv + spread);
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
fn gap_decides(o: &Oriented, fastest: &Fastest) -> Option<bool> {
    let s = 0.5 * (o.a0 * o.a0 + o.af * o.af) - (o.vf - o.v0);
    let root = sqrt_pos(s);
    let first_end = Fastest::of(o, -1.0, [o.a0 - root, 0.0, o.af - root]);
    let second = fall_first(o, -root);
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
/// where they are far tighter than [`lens_low`]'s (seen deciding an input that it left
/// to the exhaustive search). The jerk limits keep the acceleration at least
/// L(t) = max(a0 − t, af − (T − t)), whose two ramps meet at tc = (a0 − af + T)/2; with
/// D = vf·T − ∫ t·a dt = v0·T + ∫ (T − t)·a dt, every such motion covers at most
/// U(T) = vf·T − ∫ t·L dt and at least B(T) = v0·T + ∫ (T − t)·L dt. With e = a0 − af
/// (integrated with sympy):
/// U = (3T³ − 3T²(a0 + 3af) − 3T·e² + 24T·vf − e³)/24,
/// B = (−3T³ + 3T²(3a0 + af) + 3T·e² + 24T·v0 − e³)/24,
/// whose slopes are quadratics in T: the extremes over [lo, hi] lie at an end or at one of
/// their roots. Returns (least, most); NaN-safe (a bound that comes out NaN is none).
fn jerk_bounds(o: &Oriented, lo: f64, hi: f64) -> (f64, f64) {
    let (v0, a0, vf, af) = (o.v0, o.a0, o.vf, o.af);
    let e = a0 - af;
    let (e2, e3) = (e * e, e * e * e);
    let most_at = |t: f64| {
        (t * (t * (3.0 * t - 3.0 * (a0 + 3.0 * af)) - 3.0 * e2 + 24.0 * vf) - e3) * (1.0 / 24.0)
    };
    let least_at = |t: f64| {
        (t * (t * (-3.0 * t + 3.0 * (3.0 * a0 + af)) + 3.0 * e2 + 24.0 * v0) - e3) * (1.0 / 24.0)
    };
    // The roots in (lo, hi) of the slope c2·T² + c1·T + c0, and the bound's extreme.
    let extreme = |c2: f64, c1: f64, c0: f64, at: &dyn Fn(f64) -> f64, most: bool| {
        let pick = |x: f64, y: f64| if most { x.max(y) } else { x.min(y) };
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
            f64::NEG_INFINITY
        } else {
            least
        },
        if most.is_nan() { f64::INFINITY } else { most },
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
fn lens_low(v0: f64, a0: f64, vf: f64, af: f64, lo: f64, hi: f64) -> f64 {
    let b0 = v0 + 0.5 * a0 * a0;
    let g1 = |t: f64| {
        if t <= a0 { v0 + t * (a0 - 0.5 * t) } else { b0 }
    };
    // ∫₀ᵗ g1 and ∫₀^τ g2.
    let int1 = |t: f64| {
        if t <= a0 {
            t * (v0 + t * (0.5 * a0 - t * (1.0 / 6.0)))
        } else {
            a0 * (v0 + a0 * a0 * (1.0 / 3.0)) + b0 * (t - a0)
        }
    };
    let int2 = |tau: f64| tau * (vf - tau * (0.5 * af + tau * (1.0 / 6.0)));
    // Where the curves cross for duration T (on g1's ramp the equation is linear in t,
    // on its plateau quadratic in τ = T − t).
    let cross = |t_total: f64| {
        let t = (vf - v0 - af * t_total - 0.5 * t_total * t_total) / (a0 - af - t_total);
        let t = if t >= 0.0 && t <= a0 {
            t
        } else {
            t_total - (sqrt_pos(af * af + 2.0 * (vf - b0)) - af)
        };
        t.max(0.0).min(t_total)
    };
    let at = |t_total: f64| {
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
        f64::NEG_INFINITY
    } else {
        least
    }
}

/// A two-ramp motion of [`orientation_decides`]: its displacement, duration and travel
/// (the scale of its displacement's rounding).
struct Fastest {
    p: f64,
    duration: f64,
    travel: f64,
}

impl Fastest {
    /// The motion of `o` with jerk (j, 0, −j) for the normalized durations `t`.
    fn of(o: &Oriented, j: f64, t: [f64; 3]) -> Self {
        let (mut p, mut v, mut a) = (0.0, o.v0, o.a0);
        let (mut duration, mut travel) = (0.0, 0.0);
        for (&ti, jerk) in t.iter().zip([j, 0.0, -j]) {
            let ti = ti.max(0.0);
            travel += ti * (abs(v) + ti * (0.5 * abs(a) + ti * (1.0 / 6.0)));
            (p, v, a) = crate::profile::integrate(p, v, a, jerk, ti);
            duration += ti;
        }
        Self {
            p,
            duration,
            travel,
        }
    }

    /// [`tolerance::ORIENTATION_BAND`] of the displacements and travel.
    fn band(&self, o: &Oriented) -> f64 {
        tolerance::ORIENTATION_BAND * (abs(o.d) + abs(self.p) + o.p_abs + self.travel)
    }

    /// Up where the displacement of `o` lies above this motion's, down below; `None`
    /// within the band.
    fn side(&self, o: &Oriented) -> Option<bool> {
        (abs(o.d - self.p) > self.band(o)).then_some(o.d > self.p)
    }
}

/// The motion of `o` that rises to a peak of √`peak_sq` (held at the limit where it
/// passes it) and falls to the target acceleration.
fn rise_first(o: &Oriented, peak_sq: f64) -> Fastest {
    let (a0, af, a) = (o.a0, o.af, o.amax);
    let peak = sqrt_pos(peak_sq);
    if peak <= a {
        Fastest::of(o, 1.0, [peak - a0, 0.0, peak - af])
    } else {
        Fastest::of(o, 1.0, [a - a0, (peak_sq - a * a) / a, a - af])
    }
}

/// The motion of `o` that falls to the trough `trough` ≤ 0 (held at the limit where it
/// passes it) and rises to the target acceleration; the velocity it gains is the same
/// either way (the hold makes up the trough's square).
fn fall_first(o: &Oriented, trough: f64) -> Fastest {
    let (a0, af, am) = (o.a0, o.af, o.amin);
    if trough >= am {
        Fastest::of(o, -1.0, [a0 - trough, 0.0, af - trough])
    } else {
        Fastest::of(
            o,
            -1.0,
            [a0 - am, (am * am - trough * trough) / am, af - am],
        )
    }
}

/// The corners of the plateau-free families, in closed form: the profiles whose first or
/// last ramp has zero length, so that the acceleration reaches the target acceleration
/// with the last ramp exactly. They are roots on an interval end of the families above;
/// from a state evaluated on a trajectory (replanning near its end) rounding can move that
/// root a hair outside, where the polynomial route loses it.
///
/// A corner that crosses zero acceleration (ending on the −J ramp into af ≤ 0, or
/// starting on the −J ramp from a0 ≥ 0) is the crossing profile at vp = bf or vp = b0,
/// which [`crossing`] samples and offers within rounding where it is the lower end of its
/// velocity range, max(b0, bf). The others are offered here, and those two also where the
/// other braking velocity lies above by no more than rounding (the corner then needs a
/// ramp a rounding error below zero, which `Best::offer` clamps).
fn corners(o: &Oriented, best: &mut Best<'_>) {
    let (a, am, a0, af, v0, vf) = (o.amax, o.amin, o.a0, o.af, o.v0, o.vf);
    let (b0, bf) = (v0 + 0.5 * a0 * abs(a0), vf - 0.5 * af * abs(af));
    let rounding = PLAUSIBLE * (o.vmax - o.vmin).max(abs(v0)).max(abs(vf));
    // Most corners miss the displacement by far: they are not offered then.
    let offer = |best: &mut Best<'_>, t: [f64; 7]| {
        if may_reach(o, &t) {
            let _ = best.offer(o, t);
        }
    };
    if af > 0.0 || (b0 >= bf && b0 - bf <= rounding) {
        // Up, then down to af (no final +J): a1² = (vf − v0) + (a0² + af²)/2.
        // A square a rounding error below zero is a peak of zero (a state on the braking
        // curve of its target, replanned from the last ramp of a trajectory).
        let a1_sq = vf - v0 + 0.5 * (a0 * a0 + af * af);
        let slack = 8.0 * f64::EPSILON * (abs(vf) + abs(v0) + 0.5 * (a0 * a0 + af * af));
        if a1_sq >= -slack {
            let a1 = sqrt_pos(a1_sq);
            offer(best, [a1 - a0, 0.0, a1 - af, 0.0, 0.0, 0.0, 0.0]);
        }
        // Up to the limit, hold, down to af.
        let h1 = (vf - v0 - 0.5 * (a * a - a0 * a0) - 0.5 * (a * a - af * af)) / a;
        offer(best, [a - a0, h1, a - af, 0.0, 0.0, 0.0, 0.0]);
    }
    if a0 < 0.0 || (bf >= b0 && bf - b0 <= rounding) {
        // Down to the minimum, hold, up to af.
        let h2 = (vf - v0 - 0.5 * (a0 * a0 - am * am) - 0.5 * (af * af - am * am)) / am;
        offer(best, [0.0, 0.0, a0 - am, 0.0, 0.0, h2, af - am]);
    }
}

/// The coast: where the state moves at the target's velocity with the target's
/// acceleration zero, and the target lies ahead, holding that velocity until it is reached
/// (no jerk at all). It is the limit of the crossing family as its peak velocity falls to
/// the state's, where that family's ramps shrink below rounding: a state a few ulps of
/// position behind its moving target would otherwise be given a loop of seconds instead
/// of a coast of picoseconds. Mostly far slower than a profile that speeds up, against
/// which it competes as any candidate.
fn coast(o: &Oriented, best: &mut Best<'_>) {
    #[allow(clippy::float_cmp)] // exact: only the very velocity of the target coasts onto it
    let on_course = o.a0 == 0.0 && o.af == 0.0 && o.v0 == o.vf && o.v0 > 0.0;
    if on_course && o.d > 0.0 {
        let _ = best.offer(o, [0.0, 0.0, 0.0, o.d / o.v0, 0.0, 0.0, 0.0]);
    }
}

/// The shortest loop that leaves a state lying exactly on a moving target and returns to
/// it (asked for by synchronization: a later arrival). There the resultant of `none`
/// vanishes identically (displacement 0, equal velocities and accelerations), so it is
/// solved directly: the velocity equation gives the trough a2 = −a1, and the
/// displacement 2a1³ + (4v0 − 2a0²)·a1 = 0 gives a1² = a0² − 2v0.
fn loop_back(o: &Oriented, best: &mut Best<'_>) {
    let sq = o.a0 * o.a0 - 2.0 * o.v0;
    if sq > 0.0 {
        let a1 = sqrt_pos(sq);
        let _ = best.offer(o, [a1 - o.a0, 0.0, a1, 0.0, a1, 0.0, a1 + o.a0]);
    }
}

/// The time-optimal profile of one DOF, as its shape: built in real units only where it
/// is wanted ([`Minimum::profile`]; a synchronized DOF mostly takes a step-2 profile
/// instead).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Minimum {
    /// Duration \[s\], that of the profile [`Minimum::profile`] builds: bit for bit where
    /// `checked`, else to rounding (the sum of its segments).
    duration: f64,
    up: bool,
    /// Normalized segment durations; all zero for the empty profile at the target.
    t: [f64; 7],
    /// The time unit of the normalization \[s\].
    ts: f64,
    /// Whether the candidate was checked in real units (else its build is checked).
    checked: bool,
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
    pub(crate) fn duration(&self) -> f64 {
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

/// The time-optimal profile of one DOF whose state is inside the limits; `None` if no
/// candidate passed the checks (a numerical failure).
#[must_use]
pub(crate) fn min_time(pr: &DofProblem, units: &Units, verify: bool) -> Option<Minimum> {
    solve(pr, units, true, None, !verify)
}

/// The time-optimal profile, and in `all` every extremal profile (all families solved):
/// what time synchronization needs to know the durations a DOF cannot take.
#[must_use]
pub(crate) fn min_time_all(
    pr: &DofProblem,
    units: &Units,
    all: &mut Extremals,
    verify: bool,
) -> Option<Minimum> {
    solve(pr, units, false, Some(all), !verify)
}

/// The solver; without `decide`, every family runs even where a decision would end the
/// search (the tests compare both).
fn solve(
    pr: &DofProblem,
    units: &Units,
    decide: bool,
    mut all: Option<&mut Extremals>,
    defer: bool,
) -> Option<Minimum> {
    // Exactly at the target: no motion.
    #[allow(clippy::float_cmp)] // exact: only a bit-identical state needs no motion
    let at_target = pr.p0 == pr.pf && pr.v0 == pr.vf && pr.a0 == pr.af;
    if at_target {
        match all.as_deref_mut() {
            // At rest on a resting target every duration is feasible.
            None => return Some(Minimum::IDLE),
            Some(_) if pr.vf == 0.0 && pr.af == 0.0 => return Some(Minimum::IDLE),
            // A moving target: later arrivals need a loop away and back, whose durations
            // the families give.
            Some(a) => a.insert(0.0, true, [0.0; 7]),
        }
    }
    let units = *units;
    let mut best = Best {
        problem: pr,
        units,
        precise: None,
        loose: None,
        rescue: None,
        all,
        defer,
    };
    let orient = [pr.oriented(&units, true), pr.oriented(&units, false)];
    // Decision: the orientation (`orientation_decides`); the other one is not solved, not
    // even its plateau.
    let (only, cornerless) = if decide {
        orientation_decides(&orient[0], &orient[1])
    } else {
        (None, false)
    };
    // Decision: the closed-form plateau profile, in each orientation. Where it fits and
    // `plateau_decides`, it is optimal and the search ends; otherwise it is one candidate
    // among all, and an early bound on the others.
    // The crossing profile at vp = V of each orientation: the plateau's ramps, and the
    // upper end of `crossing`'s range.
    let mut tops = [Sample::NONE; 2];
    for (o, top) in orient.iter().zip(tops.iter_mut()) {
        if only.is_some_and(|up| up != o.up) {
            continue;
        }
        *top = sample(o, o.vmax);
        // (No normalized pre-check: the plateau meets the limits and the end velocity and
        // acceleration by construction, and its cruise time is the displacement's.)
        // (Exact where its cruise time comes out at least zero: the displacement is then
        // met by construction.)
        let t = plateau(top);
        let trust = if t[3] >= 0.0 {
            Trust::Exact
        } else {
            Trust::Valid
        };
        let exact = best.offer_checked(o, t, trust);
        if decide && exact && plateau_decides(o) {
            return best.winner();
        }
    }
    // The orientation towards the target first: its candidates are mostly the shorter,
    // and bound the other's (on the 100 slowest 1-DOF inputs 5 % fewer instructions).
    let ([o_up, o_down], [top_up, top_down]) = (&orient, &tops);
    let (first, second) = if pr.pf >= pr.p0 {
        ((o_up, top_up), (o_down, top_down))
    } else {
        ((o_down, top_down), (o_up, top_up))
    };
    for (o, top) in [first, second] {
        if only.is_some_and(|up| up != o.up) {
            continue;
        }
        if at_target {
            loop_back(o, &mut best);
        }
        coast(o, &mut best);
        if !cornerless {
            corners(o, &mut best);
        }
        // The profiles without a crossing exist only from a0 < 0 or towards af > 0. They
        // come before the crossing's: where one of them wins, mostly by far (seen: a
        // crossing root 3.4 times longer), its duration spares the refinement of the
        // crossing's brackets; the two slowest 1-DOF inputs take 11 % and 16 % fewer
        // instructions, the mean 0.2 %.
        if o.a0 < 0.0 || o.af > 0.0 {
            let caps = caps(o);
            acc0(o, &caps, &mut best);
            acc1(o, &caps, &mut best);
            none(o, &caps, &mut best, decide);
        }
        crossing(o, top, &mut best);
    }
    if at_target {
        return Some(Minimum::IDLE);
    }
    best.winner()
}

/// A cheap estimate of the minimum duration \[s\] of problem `pr` (normalized by
/// `units`), or `None` where neither orientation has a crossing range, for
/// synchronization to rank the DOFs by (`sync`) before it solves any. It takes the first
/// orientation whose crossing equation D(vp) = d ([`crossing`]) has its root in the range
/// [lo, V] (D(lo) ≤ d): the plateau profile where D(V) ≤ d, else the crossing profile one
/// Newton step from the root of a quadratic that has D's value and slope at V and its
/// value at lo (D is convex for vp ≥ 0, so the quadratic is close; the lower end has no
/// finite slope where a ramp vanishes there), unless that step would be below
/// [`tolerance::ESTIMATE_STEP`]. That crossing profile is left to [`refine`], which
/// synchronization calls only for a DOF that may set the time: until then the estimate is
/// the duration of the crossing profile at vp = V, which bounds it (the durations grow
/// with vp). Where no orientation has the root in range (D(lo) > d in
/// each), the longest of the profiles at vp = lo. It is no bound: the true minimum may be
/// another family's, or the other orientation's, shorter or longer; where the estimate
/// misranks DOFs, synchronization finds out and solves more of them. On the 10,000
/// 6-DOF inputs of the worst-case set (with the Newton step always taken) the estimate
/// lies between 1.5 % below and 0.6 % above the minimum for 98 % of the DOFs.
#[inline(never)]
pub(crate) fn estimate(pr: &DofProblem, units: &Units) -> Option<Estimate> {
    // The longest of the crossing profiles at the lower ends of their ranges, in the
    // orientations whose root lies below the range (see below).
    let mut longest_bottom = None;
    for up in [true, false] {
        let o = pr.oriented(units, up);
        let (v, lo) = (o.vmax, crossing_low(&o));
        if !(lo <= v) {
            continue;
        }
        let bottom = sample(&o, lo);
        if bottom.r > 0.0 {
            let t = bottom.t.iter().sum::<f64>() * units.t;
            longest_bottom = Some(longest_bottom.map_or(t, |l: f64| l.max(t)));
            continue;
        }
        let top = sample(&o, v);
        if top.r <= 0.0 {
            return Some(Estimate {
                value: plateau(&top).iter().sum::<f64>() * units.t,
                refine: None,
            });
        }
        // The crossing profile: at most the top sample's duration (the durations grow
        // with vp), until refined.
        return Some(Estimate {
            value: top.t.iter().sum::<f64>() * units.t,
            refine: Some(Bracket {
                up,
                lo,
                bottom_r: bottom.r,
                top_r: top.r,
                top_slope: top.slope,
            }),
        });
    }
    // No root in range: the minimum is a profile without a crossing (from a0 < 0 or
    // towards af > 0), and the lowest crossing profiles, which travel too far, bound it
    // (seen, not proven: on the 3- and 7-DOF worst-case sets, 1,332 such DOFs had minima
    // between 0.44 and 1.00 of that bound, median 0.88). Where it bounds, it ranks the DOF
    // as slow as it is at most, and cannot hide the DOF that sets the time. (The factor
    // 1.15 it had came from minima that included their brakes, which the bound does not.)
    longest_bottom.map(|t| Estimate {
        value: t,
        refine: None,
    })
}

/// An estimate of a minimum duration ([`estimate`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Estimate {
    /// The estimate \[s\]; where `refine` is given, an upper bound on the refined one.
    pub(crate) value: f64,
    /// The crossing root's bracket, where the estimate is a crossing profile still to be
    /// located ([`refine`]).
    pub(crate) refine: Option<Bracket>,
}

/// The bracket [lo, V] of a crossing root in one orientation, with the residuals of its
/// ends and the slope at V, for [`refine`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bracket {
    up: bool,
    lo: f64,
    bottom_r: f64,
    top_r: f64,
    top_slope: f64,
}

/// The crossing estimate \[s\] of problem `pr` (normalized by `units`) from its bracket
/// `b` ([`estimate`]): the crossing profile one Newton step from the root of the quadratic
/// that has D's value and slope at V and its value at lo, unless that step would be below
/// [`tolerance::ESTIMATE_STEP`].
pub(crate) fn refine(pr: &DofProblem, units: &Units, b: &Bracket) -> f64 {
    let o = pr.oriented(units, b.up);
    let (v, lo) = (o.vmax, b.lo);
    // The quadratic r + s·(x − V) + c·(x − V)² through (lo, D(lo) − d); its root
    // V − y in [lo, V] (the stable form, no division by c).
    let w = v - lo;
    let y = fit_below(b.top_r, b.top_slope, b.bottom_r, w).min(w);
    let s = sample(&o, v - y);
    let step = s.r / s.slope;
    if abs(step) <= tolerance::ESTIMATE_STEP * abs(s.vp) {
        return s.t.iter().sum::<f64>() * units.t;
    }
    // (Not `clamp`: its assertion that lo ≤ v would be a panic path.)
    let vp = (s.vp - step).max(lo).min(v);
    sample(&o, vp).t.iter().sum::<f64>() * units.t
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problem::Limits;

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn sym(&mut self) -> f64 {
            2.0 * self.next() - 1.0
        }
        fn log(&mut self, lo: f64, hi: f64) -> f64 {
            (lo.ln() + (hi.ln() - lo.ln()) * self.next()).exp()
        }
    }

    /// Whether `pr` is a problem step 1 takes: the state inside the limits, and the target's
    /// braking velocity within them.
    fn takes(pr: &DofProblem) -> bool {
        let b = &pr.limits;
        let bf = pr.vf - pr.af * pr.af.abs() / (2.0 * pr.jmax);
        crate::validate::state_inside(pr) && (b.vmin..=b.vmax).contains(&bf)
    }

    /// Step 1 with its decisions and exhaustively: (decided, exhaustive), asserted to have
    /// the same duration to 1e-12.
    fn decided_and_exhaustive(pr: &DofProblem) -> (Minimum, Minimum) {
        let u = pr.units();
        let (Some(fast), Some(full)) = (
            solve(pr, &u, true, None, false),
            solve(pr, &u, false, None, false),
        ) else {
            panic!("no profile for {pr:?}");
        };
        let rel = (fast.duration() - full.duration()).abs() / full.duration().max(1e-300);
        assert!(
            rel <= 1e-12,
            "{pr:?}: decided {} ({}) vs exhaustive {} ({})",
            fast.duration(),
            kind_of(fast.up, &fast.t),
            full.duration(),
            kind_of(full.up, &full.t)
        );
        (fast, full)
    }

    /// The polish takes a root pair of a quartic family that misses its target back onto
    /// it, within its iteration cap: random `PosTrapNegTri` profiles (peak held at A, a
    /// trough above zero) define their own targets, and their pairs, moved by 1e-6 of
    /// their size, are polished back to them. (Few inputs need the polish: most root
    /// pairs end on their target to its rounding floor already, `polish_floor`.)
    #[test]
    fn polish_restores_a_perturbed_root() {
        let mut rng = Rng(0x005e_ed0f_b01d);
        for _ in 0..2000 {
            let (a0, af) = (rng.next(), 0.1 + 0.9 * rng.next());
            let (h1, a2) = (2.0 * rng.next(), af * rng.next());
            let fam = Affine {
                base: [1.0 - a0, 0.0, 1.0, 0.0, 0.0, 0.0, af],
                dx: [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                dy: [0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0],
            };
            let mut o = Oriented {
                up: true,
                v0: rng.sym(),
                a0,
                d: 0.0,
                vf: 0.0,
                af,
                vmax: 10.0,
                vmin: -10.0,
                amax: 1.0,
                amin: -1.0,
                p_abs: 0.0,
            };
            let (rv, rp, _, _) = residual(&o, &fam.at(h1, a2));
            (o.vf, o.d) = (rv, rp);
            let (x, y) = polish(&o, &fam, h1 * (1.0 + 1e-6), a2 - 1e-6 * af);
            let (rv, rp, _, _) = residual(&o, &fam.at(x, y));
            let scale = 1.0 + o.d.abs() + o.vf.abs();
            assert!(
                rv.abs() + rp.abs() <= 1e-13 * scale,
                "{o:?} ({h1}, {a2}): polished to ({x}, {y}), residuals {rv:e}, {rp:e}"
            );
        }
    }

    /// The minimum's profile, built from its shape, is the candidate that was checked: the
    /// same duration bit for bit, and an end within the tolerances (random in-limit
    /// problems of Types III to V). With the checks deferred (`Best::defer`), the same
    /// shape, its duration within rounding, and a build that passes the check.
    #[test]
    fn minimum_profile_is_the_checked_candidate() {
        let mut rng = Rng(0x0dd_ba11_cafe_f00d);
        let mut built = 0;
        for _ in 0..5000 {
            let (vmax, amax, jmax) = (rng.log(0.1, 10.0), rng.log(0.1, 10.0), rng.log(0.1, 100.0));
            let pr = DofProblem {
                p0: rng.sym() * 10.0,
                v0: rng.sym() * vmax * 0.7,
                a0: rng.sym() * amax * 0.5,
                pf: rng.sym() * 10.0,
                vf: if rng.next() < 0.3 {
                    0.0
                } else {
                    rng.sym() * vmax * 0.7
                },
                af: if rng.next() < 0.5 {
                    0.0
                } else {
                    rng.sym() * amax * 0.3
                },
                limits: Limits {
                    vmax,
                    vmin: -vmax,
                    amax,
                    amin: -amax,
                },
                jmax,
            };
            let bf = pr.vf - pr.af * pr.af.abs() / (2.0 * jmax);
            if !crate::validate::state_inside(&pr) || bf.abs() > vmax {
                continue;
            }
            let u = pr.units();
            let Some(m) = min_time(&pr, &u, true) else {
                panic!("no profile for {pr:?}");
            };
            if !(m.duration() > 0.0) {
                continue;
            }
            let prof = build(&pr, &u, m.up, &m.t);
            assert_eq!(prof.duration().to_bits(), m.duration().to_bits(), "{pr:?}");
            let err = prof.end_error(pr.pf, pr.vf, pr.af, &pr.limits);
            assert!(
                err.is_some_and(|e| e <= tolerance::LAST_RESORT),
                "{pr:?}: end error {err:?}"
            );
            // With the checks of the candidates valid by construction deferred: the same
            // profile, its duration to rounding, which passes the check when built.
            let Some(d) = min_time(&pr, &u, false) else {
                panic!("no deferred profile for {pr:?}");
            };
            assert_eq!((d.up, d.t), (m.up, m.t), "{pr:?}");
            assert!(
                (d.duration() - m.duration()).abs() <= 4.0 * f64::EPSILON * m.duration(),
                "{pr:?}: {} against {}",
                d.duration(),
                m.duration()
            );
            let mut out = Profile::idle(0.0, 0.0, 0.0);
            assert!(d.profile(&pr, &mut out), "{pr:?}: the deferred check fails");
            built += 1;
        }
        assert!(built > 2000, "only {built} problems built");
    }

    /// Step 1's decisions lose nothing against the exhaustive search: where the orientation
    /// is decided (`orientation_decides`), the exhaustive search finds nothing shorter in
    /// the other one, and where `none` solves one trough sign on its monotone pieces
    /// (`none_monotone`), it finds what the quartic and its polish find, to 1e-12. Random
    /// in-limit problems over the whole state space (targets at rest and moving,
    /// accelerations at zero, on a limit or anywhere), symmetric and directional limits.
    /// `OTG_DECISION_CASES` sets the count (default 20,000).
    #[test]
    fn orientation_decision_is_exact() {
        let cases = std::env::var("OTG_DECISION_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(20_000);
        let mut rng = Rng(0x0de0_c1de_5eed_0001);
        let (mut decided, mut away, mut tried) = (0, 0, 0);
        while tried < cases {
            let (vmax, amax, jmax) = (rng.log(0.1, 10.0), rng.log(0.1, 10.0), rng.log(0.1, 100.0));
            let directional = rng.next() < 0.33;
            let vmin = -vmax * if directional { rng.log(0.1, 10.0) } else { 1.0 };
            let amin = -amax * if directional { rng.log(0.1, 10.0) } else { 1.0 };
            // An acceleration anywhere in its range, at zero or on a limit.
            let acc = |rng: &mut Rng| match rng.next() {
                x if x < 0.15 => 0.0,
                x if x < 0.2 => amax,
                x if x < 0.25 => amin,
                _ => amin + (amax - amin) * rng.next(),
            };
            let (a0, af) = (acc(&mut rng), acc(&mut rng));
            let v0 = vmin + (vmax - vmin) * rng.next();
            let vf = if rng.next() < 0.2 {
                0.0
            } else {
                vmin + (vmax - vmin) * rng.next()
            };
            let pr = DofProblem {
                p0: rng.sym() * 10.0,
                v0,
                a0,
                pf: rng.sym() * 10.0 * rng.log(1e-3, 10.0),
                vf,
                af,
                limits: Limits {
                    vmax,
                    vmin,
                    amax,
                    amin,
                },
                jmax,
            };
            if !takes(&pr) {
                continue;
            }
            tried += 1;
            let u = pr.units();
            let (o, m) = (pr.oriented(&u, true), pr.oriented(&u, false));
            let (Some(up), _) = orientation_decides(&o, &m) else {
                continue;
            };
            let _ = decided_and_exhaustive(&pr);
            decided += 1;
            if up != (pr.pf >= pr.p0) {
                away += 1;
            }
        }
        // Decided often, and often away from the target's side (solved first otherwise).
        assert!(
            decided > cases / 2 && away > cases / 20,
            "the decision was exercised only {decided} times ({away} away from the target)"
        );
        println!("{decided} of {cases} decided, {away} away from the target");
    }

    /// Where the plateau decision ends the search, the exhaustive search finds nothing
    /// shorter: random in-limit problems, forward at both ends (in either orientation),
    /// symmetric and directional limits.
    #[test]
    fn plateau_decision_is_exact() {
        let mut rng = Rng(0x5eed_1234_abcd_ef01);
        let mut decided = 0;
        for _ in 0..20_000 {
            let (vmax, amax, jmax) = (rng.log(0.1, 10.0), rng.log(0.1, 10.0), rng.log(0.1, 100.0));
            let directional = rng.next() < 0.33;
            let vmin = -vmax * if directional { rng.log(0.1, 10.0) } else { 1.0 };
            let amin = -amax * if directional { rng.log(0.1, 10.0) } else { 1.0 };
            let s = if rng.next() < 0.5 { 1.0 } else { -1.0 };
            // Forward at both ends in orientation s (the decision's condition), sometimes
            // exactly on its boundary.
            let (up_a, dn_a, up_v) = if s > 0.0 {
                (amax, -amin, vmax)
            } else {
                (-amin, amax, -vmin)
            };
            // Half the starts brake a negative acceleration first, from a velocity that
            // stays forward (at least a0²/(2J)).
            let braking_start = rng.next() < 0.5;
            let mut draw = |range: f64| {
                let x = rng.next() * range;
                if rng.next() < 0.1 { 0.0 } else { x }
            };
            let (a0, v0) = if !braking_start {
                (s * draw(up_a), s * draw(up_v))
            } else {
                let a = -s * draw(dn_a);
                (a, s * (a * a / (2.0 * jmax) + draw(up_v)))
            };
            let af = -s * draw(dn_a);
            let vf = s * draw(up_v);
            let pr = DofProblem {
                p0: rng.sym() * 10.0,
                v0,
                a0,
                pf: rng.sym() * 100.0,
                vf,
                af,
                limits: Limits {
                    vmax,
                    vmin,
                    amax,
                    amin,
                },
                jmax,
            };
            if !takes(&pr) {
                continue;
            }
            let (fast, full) = decided_and_exhaustive(&pr);
            if kind_of(fast.up, &fast.t) == kind_of(full.up, &full.t) {
                decided += 1;
            }
        }
        assert!(
            decided > 1000,
            "the decision was exercised only {decided} times"
        );
    }
}
