//! Every loop bound and fixed capacity of the solver, each with the reason for its value
//! (as `tolerance.rs` holds the tolerances). Together they bound the cost of one
//! calculation for every input: see ARCHITECTURE.md, "Bounds". The `stats` feature counts
//! the iterations of each bounded loop against these (`tests/iterations.rs`).
//!
//! This module imports nothing, so that every module may use it without a cycle.

// Roots (`roots/`): polynomials of degree at most four, monotone and sampled functions.

/// Highest degree handled; coefficient arrays have `MAX_DEGREE + 1` entries.
pub(crate) const MAX_DEGREE: usize = 4;

/// Iteration cap of the safeguarded Newton search on one monotone piece. Bisection alone
/// (geometric across orders of magnitude) narrows any bracket of normalized values to an
/// ulp in about 70 steps; Newton normally converges in under ten.
pub(crate) const MAX_ITERATIONS: usize = 100;

/// Most roots reported: each of the `MAX_DEGREE` monotone pieces gives at most one refined
/// root and each of its `MAX_DEGREE + 1` ends at most one near-zero point. (A derivative
/// with near-zero values at its own critical points reports those twice over, and can
/// split the interval finer; roots beyond the capacity are then dropped, never written out
/// of bounds.)
pub(crate) const MAX_ROOTS: usize = 2 * MAX_DEGREE + 1;

/// Newton steps on each root of `roots::quartic_in`'s closed form: from its error (a few ulps
/// of the coefficients' magnitude, amplified by the conditioning of a simple, separated
/// root) two steps reach rounding and one more proves it; the fourth spares a root that
/// starts further off the fallback to the monotone search.
pub(crate) const QUARTIC_POLISH: usize = 4;

/// Newton steps on the slope of `roots::quartic_in`'s quartic, from the midpoint of two roots
/// or a complex pair's real part to the critical point near it: the midpoint of a close
/// pair lies within a few percent of the pair's width from it, and three steps reach it
/// to far below that width (the value there moves by the square of the error).
pub(crate) const QUARTIC_CRITICAL: usize = 3;

// Step 1 (`step1/`): extremal profiles and the polish of their roots.

/// Most distinct extremal durations kept per DOF. The families give at most five distinct
/// valid durations (the minimum and the ends of two blocked intervals); the rest is room
/// for the same profile found twice with durations apart by more than rounding.
pub(crate) const MAX_EXTREMALS: usize = 8;

/// Iteration cap of the Newton polish of a root pair. Quadratic convergence from a root of
/// the eliminated polynomial reaches machine precision in one or two steps; the cap only
/// stops a pathological case.
pub(crate) const POLISH_ITERATIONS: usize = 6;

/// Step halvings tried per polish iteration before giving up (a step of 1/16 that still
/// does not reduce the residual means the residual is at rounding level).
pub(crate) const POLISH_HALVINGS: usize = 5;

/// Sample points of `step1::crossing`: two ends and seven turning-point candidates (room to
/// spare).
pub(crate) const CROSSING_SAMPLES: usize = 12;

// Step 2 (`step2/`): profiles of a prescribed duration.

/// Steps on a sign change: Illinois interpolation, with every other step checked to have
/// halved the interval or followed by a (geometric) bisection, so at most two steps per
/// halving. Where the residual has a square-root corner next to the root (a ramp that just
/// vanishes), interpolation gains little and the bisections carry the search: from one
/// normalized unit down to 2⁻⁵² of the root, about 110 steps (see `tests/iterations.rs`). 240 allows 120 halvings (a bracket of 1 around a root of 1e-20
/// to full precision); the loop also stops once the bracket is two ulp wide.
pub(crate) const ROOT_BISECTIONS: usize = 240;

/// Bisection steps locating the edge of a family's domain between a realizable and an
/// unrealizable sample: 60 steps pin it to 1e-18 of the interval.
pub(crate) const EDGE_BISECTIONS: usize = 60;

/// Samples per smooth piece of the cruise family's equation (between breakpoints): the
/// displacement is monotone or has one turn on most pieces; four samples separate the
/// roots of a turn.
pub(crate) const CRUISE_SUBDIVISIONS: usize = 4;

/// Samples of the trough (or hold) over its interval in the dip family.
pub(crate) const DIP_SAMPLES: usize = 24;

/// Most corners of one dip variant.
pub(crate) const MAX_CORNERS: usize = 12;

/// Sample points of a dip scan: uniform, geometric toward the lower end, and the corners.
pub(crate) const DIP_POINTS: usize = 2 * DIP_SAMPLES + 1 + 3 * MAX_CORNERS;

/// Newton steps of `step2::cruise::from_guess` before it leaves the root to the scans.
pub(crate) const GUESS_STEPS: usize = 6;

/// Most sample points of a scan.
pub(crate) const MAX_POINTS: usize = 64;

// Profiles (`profile.rs`).

/// Rounds of `Profile::close_drift`: the first moves the creep's velocity by the drift,
/// which swamps the ulp of the end position it is computed from (a creep that should
/// move 1e-226 drifted 5e-192, an ulp of 1e-207); the second, from an end within that
/// ulp, leaves rounding; the third proves it (its step is zero or an ulp).
pub(crate) const DRIFT_CLOSURES: usize = 3;

// The brake (`brake.rs`) and synchronization (`sync/`).

/// The last segments of a profile whose start states `Profile::anchor_tail` integrates
/// anew backwards from the target: the last ramp, the hold before it and the ramp before
/// that (a state on any of them replans onto the rest; fewer left 33 of 53 replan
/// failures of a campaign, these three 10).
pub(crate) const ANCHOR_SEGMENTS: usize = 3;

/// Most intermediate segments: NegLin (X.002) + NegLin (X.003) + up to three (X.008).
pub(crate) const MAX_BRAKE_SEGMENTS: usize = 5;

/// Longer synchronization times tried, each `POSITION_GROWTH` times the last, where the
/// time-optimal trajectory leaves its position limits (`limits.rs`): up to 1.25^64 ≈ 1.6e6
/// times the optimum, beyond which a step-2 profile only creeps from a stop that a shorter
/// one already had.
pub(crate) const POSITION_GROWTHS: usize = 64;

/// Growths of the upward search (`limits.rs`) in a row after which it gives up where the
/// excess past the limits has stopped shrinking (by `tolerance::POSITION_PROGRESS` per
/// growth): four growths make the time 2.4 times longer, and a step-2 profile that long
/// keeps the shape it settled into (its stop, then a creep ever slower), so that its
/// excursion does not change any more. A refused search costs some six calculations, not
/// 64.
pub(crate) const POSITION_STALLS: usize = 4;

/// The factor between two synchronization times of the upward search (`limits.rs`): a
/// window of feasible durations narrower than a quarter of its start can be missed.
pub(crate) const POSITION_GROWTH: f64 = 1.25;

/// Bisections between the last duration found outside the position limits and the first
/// inside (`limits.rs`): 2^-40 of a step of 25 % is below `SAME_DURATION`.
pub(crate) const POSITION_BISECTIONS: usize = 40;

/// Rounds of synchronization per DOF (`sync::solve_with`): each round but the last solves
/// one more DOF, so a calculation takes at most N + 1 rounds, at most two per DOF.
pub(crate) const SYNC_ROUNDS_PER_DOF: usize = 2;
