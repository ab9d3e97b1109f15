//! Proptest strategies for the in-limit state space, and the configuration shared by the
//! property tests.

use super::inputs::{Dof, Limits, current_inside, target_valid};
use proptest::prelude::*;

/// Log-uniform in `[lo, hi]`, with the ends themselves drawn now and then.
pub fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(lo),
        1 => Just(hi),
        18 => (lo.ln()..=hi.ln()).prop_map(move |x| x.exp().clamp(lo, hi)),
    ]
}

/// A fraction in `[-1, 1]`, biased to the boundary values 0, 1 and -1.
pub fn fraction() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => Just(0.0),
        1 => Just(1.0),
        1 => Just(-1.0),
        6 => -1.0..=1.0f64,
    ]
}

/// A non-zero fraction in `[-1, 1]`, biased to ±1.
pub fn nonzero_fraction() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(1.0),
        1 => Just(-1.0),
        6 => (-1.0..=1.0f64).prop_filter("non-zero", |x| *x != 0.0),
    ]
}

/// Maps `u` in `[-1, 1]` onto `[lo, hi]`: onto `[lo, 0]` / `[0, hi]` by sign when the
/// interval contains 0 (so 0 maps to exactly 0), linearly otherwise; ±1 map exactly
/// onto the ends.
pub fn scaled(u: f64, lo: f64, hi: f64) -> f64 {
    if u >= 1.0 {
        hi
    } else if u <= -1.0 {
        lo
    } else if lo <= 0.0 && hi >= 0.0 {
        if u >= 0.0 { u * hi } else { -u * lo }
    } else {
        (lo + 0.5 * (u + 1.0) * (hi - lo)).clamp(lo, hi)
    }
}

/// Limits with each of vmax, amax, jmax log-uniform in `[lo, hi]`; with `directional`,
/// vmin and amin are -vmax, -amax scaled by factors log-uniform in [0.1, 10].
pub fn limits(lo: f64, hi: f64) -> impl Strategy<Value = Limits> {
    (
        log_uniform(lo, hi),
        log_uniform(lo, hi),
        log_uniform(lo, hi),
        prop::bool::weighted(0.3),
        log_uniform(0.1, 10.0),
        log_uniform(0.1, 10.0),
    )
        .prop_map(|(vmax, amax, jmax, directional, rv, ra)| {
            let mut l = Limits::symmetric(vmax, amax, jmax);
            if directional {
                l.vmin = -rv * vmax;
                l.amin = -ra * amax;
            }
            l
        })
}

/// The state (v, a) from fractions `(uv, ua)`: `a` in the accelerations for which some
/// valid velocity exists, then `v` in the velocities that make the state valid, as a
/// current state (`current`) or as a target. ±1 give states exactly on a boundary:
/// the acceleration limit, the velocity limit, or the braking (arrival) velocity on the
/// velocity limit. A value constructed on a boundary may round beyond it; it is then
/// moved inside by a few ulps (of v, or failing that of a).
pub fn state(l: &Limits, uv: f64, ua: f64, current: bool) -> (f64, f64) {
    let ok = |v: f64, a: f64| {
        if current {
            current_inside(v, a, l)
        } else {
            target_valid(v, a, l)
        }
    };
    // |a| beyond sqrt(2 J (vmax - vmin)) moves v by more than the velocity range.
    let a_feas = (2.0 * l.jmax * (l.vmax - l.vmin)).sqrt();
    let mut a = scaled(ua, l.amin.max(-a_feas), l.amax.min(a_feas));
    let dir = if current { 1.0 } else { -1.0 };
    for _ in 0..16 {
        let shift = dir * a * a.abs() / (2.0 * l.jmax);
        let v_lo = l.vmin.max(l.vmin - shift);
        let v_hi = l.vmax.min(l.vmax - shift).max(v_lo);
        let v = scaled(uv, v_lo, v_hi);
        let (mut up, mut down) = (v, v);
        for _ in 0..16 {
            if ok(up, a) {
                return (up, a);
            }
            if ok(down, a) {
                return (down, a);
            }
            (up, down) = (up.next_up(), down.next_down());
        }
        a = if a > 0.0 { a.next_down() } else { a.next_up() };
    }
    panic!("no valid state near ({uv}, {ua}) for {l:?}");
}

/// Target type (Kröger's naming of the target state).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(clippy::upper_case_acronyms)]
pub enum TargetType {
    /// vf = af = 0.
    III,
    /// af = 0.
    IV,
    /// vf and af non-zero (up to rounding of the construction).
    V,
}

pub fn target_type() -> impl Strategy<Value = TargetType> {
    prop_oneof![
        Just(TargetType::III),
        Just(TargetType::IV),
        Just(TargetType::V)
    ]
}

/// How the positions are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Positions {
    /// p0 and pf independent, uniform in ±scale.
    Independent,
    /// pf = p0.
    ZeroDisplacement,
    /// |pf - p0| a tiny fraction (1e-12 .. 1e-4) of the scale.
    Tiny,
    /// The target state equals the current state exactly (when valid as a target).
    AtTarget,
}

pub fn positions_mode() -> impl Strategy<Value = Positions> {
    prop_oneof![
        12 => Just(Positions::Independent),
        2 => Just(Positions::ZeroDisplacement),
        2 => Just(Positions::Tiny),
        1 => Just(Positions::AtTarget),
    ]
}

/// One DOF inside the limits: limits log-uniform in `[lim_lo, lim_hi]`, positions
/// with magnitude up to `p_max` (scale log-uniform in `[1e-3 p_max, p_max]`).
pub fn dof(lim_lo: f64, lim_hi: f64, p_max: f64) -> impl Strategy<Value = Dof> {
    (
        limits(lim_lo, lim_hi),
        (fraction(), fraction()),
        target_type(),
        (nonzero_fraction(), nonzero_fraction(), fraction()),
        positions_mode(),
        (
            log_uniform(1e-3 * p_max, p_max),
            -1.0..=1.0f64,
            -1.0..=1.0f64,
        ),
        (log_uniform(1e-12, 1e-4), prop::bool::ANY),
    )
        .prop_map(
            move |(lim, (uv0, ua0), tt, (uvf, uaf, uv4), pos, (scale, x0, xf), (tiny, sign))| {
                let (v0, a0) = state(&lim, uv0, ua0, true);
                let (mut vf, mut af) = match tt {
                    TargetType::III => (0.0, 0.0),
                    TargetType::IV => (scaled(uv4, lim.vmin, lim.vmax), 0.0),
                    TargetType::V => state(&lim, uvf, uaf, false),
                };
                let p0 = x0 * scale;
                let mut pf = match pos {
                    Positions::Independent | Positions::AtTarget => xf * scale,
                    Positions::ZeroDisplacement => p0,
                    Positions::Tiny => p0 + if sign { 1.0 } else { -1.0 } * tiny * scale,
                };
                if pos == Positions::AtTarget && target_valid(v0, a0, &lim) {
                    (pf, vf, af) = (p0, v0, a0);
                }
                Dof {
                    p0,
                    v0,
                    a0,
                    pf,
                    vf,
                    af,
                    lim,
                }
            },
        )
}

/// Proptest configuration shared by the property tests: `default` cases, or
/// `OTG_PROPTEST_CASES` if set; a fixed seed, so that the default run is the same on every
/// machine (`PROPTEST_RNG_SEED` picks another); no failure persistence files.
pub fn proptest_config(default: u32) -> proptest::test_runner::Config {
    use proptest::test_runner::{Config, RngSeed};
    let cases = std::env::var("OTG_PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default);
    let seed = std::env::var("PROPTEST_RNG_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_261_213);
    Config {
        cases,
        max_global_rejects: 4 * cases,
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(seed),
        ..Config::default()
    }
}
