//! Every valid extremal profile of one DOF, one per distinct duration: the ends of the
//! intervals of feasible durations, which time synchronization needs to find the
//! inoperative ones.

use super::super::Profile;
use super::super::R;
use super::super::math::abs;
use super::super::problem::DofProblem;
use super::super::tolerance;
use super::shape::build;
use crate::bounds::MAX_EXTREMALS;
use crate::float::sealed::Elementary as _;

/// The valid profiles step 1 found for one DOF, one per distinct duration: the ends of the
/// intervals of feasible durations. Each is kept as its orientation and normalized segment
/// durations (64 bytes, not a 600-byte profile), from which [`Extremals::profile`] builds
/// it again exactly. The shapes stay where they were found (storage that is never
/// initialized or moved as a whole: a plan of every DOF holds one); the durations are
/// kept sorted, with the index of each one's shape.
#[derive(Clone, Debug)]
pub(crate) struct Extremals {
    /// (orientation, normalized segments), in the order found.
    shapes: heapless::Vec<(bool, [R; 7]), MAX_EXTREMALS>,
    /// The durations, increasing (the first `len`).
    durations: [R; MAX_EXTREMALS],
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
    pub(crate) fn durations(&self) -> &[R] {
        self.durations.get(..self.len).unwrap_or(&[])
    }

    /// Whether a profile of duration `t` would not be inserted: one of the same duration
    /// is there already, within half the window of [`Extremals::insert`] (which leaves
    /// the rest of the window to the rounding between a candidate's segments and its
    /// built duration).
    pub(crate) fn holds(&self, t: R) -> bool {
        let window = 0.5 * tolerance::PRECISE_WINDOW;
        self.durations()
            .iter()
            .any(|&d| abs(d - t) <= window * t.fmax(d))
    }

    /// Inserts the profile of duration `t` (orientation `up`, normalized segments `shape`;
    /// all zero for the empty profile at the target) in order, unless one of the same
    /// duration within [`tolerance::PRECISE_WINDOW`] is there already. When full, the
    /// longest is dropped.
    pub(crate) fn insert(&mut self, t: R, up: bool, shape: [R; 7]) {
        let same = |&d: &R| abs(d - t) <= tolerance::PRECISE_WINDOW * t.fmax(d);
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
    pub(crate) fn profile(&self, pr: &DofProblem, d: R, out: &mut Profile) -> bool {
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
