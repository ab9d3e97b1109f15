//! Iteration counts of the solver's bounded loops, for tests that check the worst case over
//! a campaign stays under the documented bounds (feature `stats`; without it every call
//! here compiles to nothing).
//!
//! Each bounded loop holds a `Tally` that counts its iterations and, when the loop is
//! left by any path, records the count if it is the largest seen for that loop.

/// The bounded loops of the solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Loop {
    /// Safeguarded Newton on one monotone piece of a polynomial, or of step 1's crossing
    /// or step 2's cruise equation (`roots/monotone.rs`).
    RootRefine,
    /// Newton polish of a step-1 root pair (`step1/polish.rs`).
    Polish,
    /// Illinois refinement of a sign change of step 2's dip family (`roots/sampled.rs`).
    Step2Root,
    /// Edge search of a step-2 family's domain (`roots/sampled.rs`).
    Step2Edge,
    /// Passes moving the synchronization time past inoperative intervals (`sync/time.rs`).
    SyncPasses,
    /// Rounds of synchronization, each of which solves one more DOF or ends (`sync/mod.rs`;
    /// the bound is per DOF, for N + 1 rounds at most).
    SyncRounds,
}

/// All loops, in the order of [`Loop`].
pub const LOOPS: [Loop; 6] = [
    Loop::RootRefine,
    Loop::Polish,
    Loop::Step2Root,
    Loop::Step2Edge,
    Loop::SyncPasses,
    Loop::SyncRounds,
];

impl Loop {
    /// The documented maximum number of iterations (for `SyncPasses`, per DOF).
    #[must_use]
    pub const fn bound(self) -> usize {
        match self {
            Loop::RootRefine => crate::bounds::MAX_ITERATIONS,
            Loop::Polish => crate::bounds::POLISH_ITERATIONS,
            Loop::Step2Root => crate::bounds::ROOT_BISECTIONS,
            Loop::Step2Edge => crate::bounds::EDGE_BISECTIONS,
            Loop::SyncPasses => crate::bounds::MAX_EXTREMALS,
            Loop::SyncRounds => crate::bounds::SYNC_ROUNDS_PER_DOF,
        }
    }

    const fn index(self) -> usize {
        match self {
            Loop::RootRefine => 0,
            Loop::Polish => 1,
            Loop::Step2Root => 2,
            Loop::Step2Edge => 3,
            Loop::SyncPasses => 4,
            Loop::SyncRounds => 5,
        }
    }
}

#[cfg(feature = "stats")]
static MAX: [core::sync::atomic::AtomicUsize; 6] =
    [const { core::sync::atomic::AtomicUsize::new(0) }; 6];
#[cfg(feature = "stats")]
static TOTAL: [core::sync::atomic::AtomicUsize; 6] =
    [const { core::sync::atomic::AtomicUsize::new(0) }; 6];
#[cfg(feature = "stats")]
static RUNS: [core::sync::atomic::AtomicUsize; 6] =
    [const { core::sync::atomic::AtomicUsize::new(0) }; 6];

/// The iterations of `l` summed over all its runs, and the number of runs, since the last
/// [`reset`] (their ratio is the mean; always (0, 0) without the `stats` feature).
#[must_use]
pub fn total(l: Loop) -> (usize, usize) {
    #[cfg(feature = "stats")]
    {
        let load = |a: &[core::sync::atomic::AtomicUsize; 6]| {
            a.get(l.index())
                .map_or(0, |m| m.load(core::sync::atomic::Ordering::Relaxed))
        };
        (load(&TOTAL), load(&RUNS))
    }
    #[cfg(not(feature = "stats"))]
    {
        let _ = l.index();
        (0, 0)
    }
}

/// The largest iteration count recorded for `l` since the last [`reset`] (always 0 without
/// the `stats` feature).
#[must_use]
pub fn max(l: Loop) -> usize {
    #[cfg(feature = "stats")]
    {
        MAX.get(l.index())
            .map_or(0, |m| m.load(core::sync::atomic::Ordering::Relaxed))
    }
    #[cfg(not(feature = "stats"))]
    {
        let _ = l.index();
        0
    }
}

/// Forgets the recorded counts.
pub fn reset() {
    #[cfg(feature = "stats")]
    for m in MAX.iter().chain(&TOTAL).chain(&RUNS) {
        m.store(0, core::sync::atomic::Ordering::Relaxed);
    }
}

/// Counts the iterations of one run of a loop; records them when dropped.
pub(crate) struct Tally {
    #[cfg(feature = "stats")]
    which: Loop,
    #[cfg(feature = "stats")]
    n: usize,
}

impl Tally {
    #[inline]
    pub(crate) fn new(which: Loop) -> Self {
        let _ = which;
        Self {
            #[cfg(feature = "stats")]
            which,
            #[cfg(feature = "stats")]
            n: 0,
        }
    }

    /// One iteration.
    #[inline]
    pub(crate) fn tick(&mut self) {
        #[cfg(feature = "stats")]
        {
            self.n += 1;
        }
    }
}

#[cfg(feature = "stats")]
impl Drop for Tally {
    fn drop(&mut self) {
        let i = self.which.index();
        if let (Some(m), Some(t), Some(r)) = (MAX.get(i), TOTAL.get(i), RUNS.get(i)) {
            m.fetch_max(self.n, core::sync::atomic::Ordering::Relaxed);
            t.fetch_add(self.n, core::sync::atomic::Ordering::Relaxed);
            r.fetch_add(1, core::sync::atomic::Ordering::Relaxed);
        }
    }
}
