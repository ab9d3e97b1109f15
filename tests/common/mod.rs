//! Helpers shared by the integration tests.
#![allow(dead_code)]

use otg::{Input, Trajectory};

/// One row of a reference file written by `tools/gen_reference.py`.
#[derive(Clone, Debug)]
pub struct Case {
    pub id: usize,
    pub kind: String,
    pub input: Input<1>,
    /// Ruckig's duration, `None` where Ruckig failed.
    pub duration: Option<f64>,
    pub result: i64,
}

pub fn read_reference(path: &str) -> Vec<Case> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut out = Vec::new();
    let mut header = true;
    for line in text.lines() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        if header {
            header = false;
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 15, "bad line {line}");
        let x = |k: usize| -> f64 {
            f[k].parse()
                .unwrap_or_else(|_| panic!("bad float {}", f[k]))
        };
        let mut input = Input::new([x(8)], [x(10)], [x(12)]);
        input.current_position = [x(2)];
        input.current_velocity = [x(3)];
        input.current_acceleration = [x(4)];
        input.target_position = [x(5)];
        input.target_velocity = [x(6)];
        input.target_acceleration = [x(7)];
        input.min_velocity = Some([x(9)]);
        input.min_acceleration = Some([x(11)]);
        let result: i64 = f[13].parse().unwrap_or(-1);
        let d = x(14);
        out.push(Case {
            id: f[0].parse().unwrap_or(0),
            kind: f[1].to_string(),
            input,
            duration: if result >= 0 && d.is_finite() {
                Some(d)
            } else {
                None
            },
            result,
        });
    }
    out
}

/// Checks a trajectory against its input by dense sampling: starts at the current state,
/// ends at the target, stays inside the limits, continuous, and `at_time` agrees with the
/// segment integration. Returns a description of the first violation.
pub fn check_trajectory<const N: usize>(
    input: &Input<N>,
    traj: &Trajectory<N>,
) -> Result<(), String> {
    let rel = |x: f64, s: f64| x.abs() / s.max(1e-300);
    for i in 0..N {
        let prof = &traj.profiles()[i];
        if !input.enabled[i] {
            continue;
        }
        let vmax = input.max_velocity[i];
        let vmin = input.min_velocity.map_or(-vmax, |m| m[i]);
        let amax = input.max_acceleration[i];
        let amin = input.min_acceleration.map_or(-amax, |m| m[i]);
        let jmax = input.max_jerk[i];
        let (p0, v0, a0) = (
            input.current_position[i],
            input.current_velocity[i],
            input.current_acceleration[i],
        );
        let (pf, vf, af) = (
            input.target_position[i],
            input.target_velocity[i],
            input.target_acceleration[i],
        );
        let s0 = prof.at_time(0.0);
        if s0.position != p0 || s0.velocity != v0 || s0.acceleration != a0 {
            return Err(format!(
                "dof {i}: does not start at the current state: {s0:?}"
            ));
        }
        // Rounding scale: the largest velocity and acceleration the trajectory passes
        // through (a brake from far beyond the limits swings far; f64 keeps 1e-16 of that).
        let vs = prof
            .segments()
            .iter()
            .fold((vmax - vmin).max(v0.abs()), |m, s| m.max(s.velocity.abs()));
        let as_ = prof
            .segments()
            .iter()
            .fold((amax - amin).max(a0.abs()), |m, s| {
                m.max(s.acceleration.abs())
            });
        // End: integrate the segments exactly and compare with the target.
        let (mut p, mut v, mut a) = (p0, v0, a0);
        let mut pscale = p0.abs().max(pf.abs());
        let mut t_acc = 0.0;
        for s in prof.segments() {
            if s.duration < 0.0 || !s.duration.is_finite() {
                return Err(format!("dof {i}: bad segment duration {}", s.duration));
            }
            if s.jerk.abs() > jmax * (1.0 + 1e-12) {
                return Err(format!("dof {i}: jerk {} beyond {jmax}", s.jerk));
            }
            // continuity: the segment starts where the previous ended
            let cont_p = rel(s.position - p, pscale.max(1.0));
            let cont_v = rel(s.velocity - v, vs);
            let cont_a = rel(s.acceleration - a, as_);
            if cont_p > 1e-12 || cont_v > 1e-12 || cont_a > 1e-12 {
                return Err(format!("dof {i}: discontinuity at t={t_acc}"));
            }
            let t = s.duration;
            p = s.position + t * (s.velocity + t * (0.5 * s.acceleration + t * s.jerk / 6.0));
            v = s.velocity + t * (s.acceleration + 0.5 * t * s.jerk);
            a = s.acceleration + t * s.jerk;
            pscale = pscale.max(p.abs()).max(
                s.position.abs()
                    + t * (s.velocity.abs()
                        + t * (0.5 * s.acceleration.abs() + t * s.jerk.abs() / 6.0)),
            );
            t_acc += t;
        }
        // Drift: a velocity rounded to an ulp of the largest before it, over each segment.
        let mut vpeak: f64 = 0.0;
        let drift: f64 = prof
            .segments()
            .iter()
            .map(|s| {
                vpeak = vpeak.max(s.velocity.abs());
                s.duration * vpeak
            })
            .sum();
        let pscale = pscale.max(1e-5 * drift);
        if rel(p - pf, pscale) > 1e-8 || rel(v - vf, vs) > 1e-9 || rel(a - af, as_) > 1e-9 {
            return Err(format!(
                "dof {i}: ends at ({p}, {v}, {a}), target ({pf}, {vf}, {af})"
            ));
        }
        // A synchronized profile may rest on its end state for up to 1e-9 of its duration
        // (its segment sum a rounding error short of the synchronization time).
        if t_acc > prof.duration() * (1.0 + 1e-12) + 1e-300
            || t_acc < prof.duration() * (1.0 - 2e-9)
        {
            return Err(format!("dof {i}: segment durations do not add up"));
        }
        // Limits, by dense sampling plus the analytic extrema, after the intermediate
        // segments that bring a state beyond the limits back inside.
        let n_brake: usize = prof.intermediate().iter().map(|&p| piece_len(p)).sum();
        let t_brake: f64 = prof
            .segments()
            .iter()
            .take(n_brake)
            .map(|s| s.duration)
            .sum();
        let d = prof.duration();
        let n = 200;
        let vtol = 1e-9 * vs;
        let atol = 1e-9 * as_;
        for k in 0..=n {
            // Clamped: d * k / n may round one ulp beyond the end, where the state is
            // extrapolated at constant acceleration (and may leave the limits).
            let t = (t_brake + (d - t_brake) * k as f64 / n as f64).min(d);
            let s = prof.at_time(t);
            if s.velocity > vmax + vtol || s.velocity < vmin - vtol {
                return Err(format!(
                    "dof {i}: velocity {} beyond limits at t={t}",
                    s.velocity
                ));
            }
            if s.acceleration > amax + atol || s.acceleration < amin - atol {
                return Err(format!(
                    "dof {i}: acceleration {} beyond limits at t={t}",
                    s.acceleration
                ));
            }
            if s.jerk.abs() > jmax * (1.0 + 1e-12) {
                return Err(format!("dof {i}: jerk beyond limit at t={t}"));
            }
        }
        for s in prof.segments().iter().skip(n_brake) {
            let a_end = s.acceleration + s.jerk * s.duration;
            if s.jerk != 0.0 && (s.acceleration < 0.0) != (a_end < 0.0) {
                let v_ext = s.velocity - s.acceleration * s.acceleration / (2.0 * s.jerk);
                if v_ext > vmax + vtol || v_ext < vmin - vtol {
                    return Err(format!("dof {i}: velocity extremum {v_ext} beyond limits"));
                }
            }
        }
        let e = prof.at_time(d);
        if e.position != pf || e.velocity != vf || e.acceleration != af {
            return Err(format!("dof {i}: end state is not exactly the target"));
        }
    }
    Ok(())
}

/// Number of segments each intermediate piece consists of.
pub fn piece_len(p: otg::Intermediate) -> usize {
    use otg::Intermediate;
    match p {
        Intermediate::NegLin | Intermediate::PosLin => 1,
        Intermediate::PosLinNegLin | Intermediate::PosLinHld => 2,
        Intermediate::PosLinHldNegLin => 3,
        _ => unreachable!("unknown piece"),
    }
}

/// Limits of one DOF, in the form the tests use (`vmin`, `amin` negative).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    pub vmax: f64,
    pub vmin: f64,
    pub amax: f64,
    pub amin: f64,
    pub jmax: f64,
}

impl Limits {
    /// Symmetric limits.
    pub fn symmetric(vmax: f64, amax: f64, jmax: f64) -> Self {
        Self {
            vmax,
            vmin: -vmax,
            amax,
            amin: -amax,
            jmax,
        }
    }

    /// Whether the minimum limits differ from the negated maximum limits.
    pub fn directional(&self) -> bool {
        self.vmin != -self.vmax || self.amin != -self.amax
    }

    /// The limits of DOF `i` of `input`.
    pub fn of<const N: usize>(input: &Input<N>, i: usize) -> Self {
        let vmax = input.max_velocity[i];
        let amax = input.max_acceleration[i];
        Self {
            vmax,
            vmin: input.min_velocity.map_or(-vmax, |m| m[i]),
            amax,
            amin: input.min_acceleration.map_or(-amax, |m| m[i]),
            jmax: input.max_jerk[i],
        }
    }
}

/// One DOF's problem: current state, target state and limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dof {
    pub p0: f64,
    pub v0: f64,
    pub a0: f64,
    pub pf: f64,
    pub vf: f64,
    pub af: f64,
    pub lim: Limits,
}

impl Dof {
    /// The DOF `i` of `input`.
    pub fn of<const N: usize>(input: &Input<N>, i: usize) -> Self {
        Self {
            p0: input.current_position[i],
            v0: input.current_velocity[i],
            a0: input.current_acceleration[i],
            pf: input.target_position[i],
            vf: input.target_velocity[i],
            af: input.target_acceleration[i],
            lim: Limits::of(input, i),
        }
    }
}

/// The input made of the DOFs `dofs`. `min_velocity` / `min_acceleration` are `None` when
/// every DOF's limits are symmetric (so both code paths are exercised).
pub fn input_of<const N: usize>(dofs: &[Dof; N]) -> Input<N> {
    let mut input = Input::new(
        dofs.map(|d| d.lim.vmax),
        dofs.map(|d| d.lim.amax),
        dofs.map(|d| d.lim.jmax),
    );
    input.current_position = dofs.map(|d| d.p0);
    input.current_velocity = dofs.map(|d| d.v0);
    input.current_acceleration = dofs.map(|d| d.a0);
    input.target_position = dofs.map(|d| d.pf);
    input.target_velocity = dofs.map(|d| d.vf);
    input.target_acceleration = dofs.map(|d| d.af);
    if dofs.iter().any(|d| d.lim.directional()) {
        input.min_velocity = Some(dofs.map(|d| d.lim.vmin));
        input.min_acceleration = Some(dofs.map(|d| d.lim.amin));
    }
    input
}

/// A one-DOF input.
#[allow(clippy::too_many_arguments)]
pub fn input1(p0: f64, v0: f64, a0: f64, pf: f64, vf: f64, af: f64, lim: Limits) -> Input<1> {
    input_of(&[Dof {
        p0,
        v0,
        a0,
        pf,
        vf,
        af,
        lim,
    }])
}

/// Braking velocity of a current state, with the library's formula.
pub fn braking_velocity(v: f64, a: f64, j: f64) -> f64 {
    v + a * a.abs() / (2.0 * j)
}

/// The velocity a target state (v, a) is reached from, with the library's formula.
pub fn arrival_velocity(v: f64, a: f64, j: f64) -> f64 {
    v - a * a.abs() / (2.0 * j)
}

/// Whether (v, a) is a current state inside the limits, exactly (no tolerance).
pub fn current_inside(v: f64, a: f64, l: &Limits) -> bool {
    let b = braking_velocity(v, a, l.jmax);
    (l.vmin..=l.vmax).contains(&v)
        && (l.amin..=l.amax).contains(&a)
        && (l.vmin..=l.vmax).contains(&b)
}

/// Whether (v, a) is a valid target state, exactly as the library checks it.
pub fn target_valid(v: f64, a: f64, l: &Limits) -> bool {
    let b = arrival_velocity(v, a, l.jmax);
    (l.vmin..=l.vmax).contains(&v)
        && (l.amin..=l.amax).contains(&a)
        && (l.vmin..=l.vmax).contains(&b)
}

/// Proptest strategies for the in-limit state space.
pub mod strategies {
    use super::{Dof, Limits, current_inside, target_valid};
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
                move |(
                    lim,
                    (uv0, ua0),
                    tt,
                    (uvf, uaf, uv4),
                    pos,
                    (scale, x0, xf),
                    (tiny, sign),
                )| {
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
}

/// How much the minimum duration from a state may change when the state is rounded to
/// `f64`: the bound used by the principle-of-optimality tests.
///
/// The minimum time is not Lipschitz in the state. Near a switching surface, or at an
/// active acceleration limit, a position error δp changes it by up to about
/// `T·(δp/P)^(1/3)`, a velocity error δv by `T·(δv/V)^(1/2)` and an acceleration error
/// δa by `T·δa/A` (T = amax/J, V = amax²/J, P = amax³/J², the time, velocity and position
/// units of the DOF). A state returned by `at_time` carries rounding errors of a few ulp
/// of the largest position, velocity and acceleration the trajectory passes through; Ruckig
/// gives the same (longer or shorter) durations from such states as this crate does.
pub fn rounding_sensitivity(input: &Input<1>, traj: &Trajectory<1>) -> f64 {
    let l = Limits::of(input, 0);
    let prof = &traj.profiles()[0];
    let (mut p, mut v, mut a) = (
        input.target_position[0].abs(),
        input.target_velocity[0].abs().max(l.vmax - l.vmin),
        l.amax - l.amin,
    );
    for s in prof.segments() {
        // The excursion inside the segment, not only its start: a long hold can swing far
        // out and back between two starts near zero.
        let t = s.duration;
        let reach =
            t * (s.velocity.abs() + t * (0.5 * s.acceleration.abs() + t * s.jerk.abs() / 6.0));
        p = p.max(s.position.abs() + reach);
        v = v.max(s.velocity.abs());
        a = a.max(s.acceleration.abs());
    }
    let e = p.max(prof.end_state().position.abs());
    // Some ulp: at_time rounds p + t (v + t (a/2 + t j/6)), and the segment starts carry
    // the rounding of integrating up to twelve segments one after another (seen: 40 ulp of
    // the largest position after a 1.1e3 s motion).
    let ulps = 64.0 * f64::EPSILON;
    let (tu, vu, pu) = (
        l.amax / l.jmax,
        l.amax * l.amax / l.jmax,
        l.amax.powi(3) / l.jmax.powi(2),
    );
    2.0 * tu * ((ulps * e / pu).cbrt() + (ulps * v / vu).sqrt() + ulps * a / l.amax)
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

/// Ends a campaign over reference cases: writes the failures to the file named by
/// `OTG_FAILURES_OUT` if set, prints the first `show`, and fails if there are any.
pub fn report(failures: &[String], cases: usize, show: usize) {
    if let Ok(path) = std::env::var("OTG_FAILURES_OUT") {
        let _ = std::fs::write(path, failures.join("\n"));
    }
    for f in failures.iter().take(show) {
        println!("{f}");
    }
    assert!(
        failures.is_empty(),
        "{} of {cases} cases failed",
        failures.len()
    );
}

/// One case of a multi-DOF reference file written by `tools/gen_reference_multi.py`.
#[derive(Clone, Debug)]
pub struct MultiCase<const N: usize> {
    pub id: usize,
    pub kind: String,
    pub input: Input<N>,
    /// Ruckig's synchronization time, `None` where Ruckig failed.
    pub duration: Option<f64>,
    pub result: i64,
}

pub fn read_reference_multi<const N: usize>(path: &str) -> Vec<MultiCase<N>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut out = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 4 + 11 * N, "bad line {line}");
        let x = |k: usize| -> f64 {
            f[k].parse()
                .unwrap_or_else(|_| panic!("bad float {}", f[k]))
        };
        let col = |field: usize| -> [f64; N] { std::array::from_fn(|i| x(4 + 11 * i + field)) };
        let mut input = Input::new(col(6), col(8), col(10));
        input.current_position = col(0);
        input.current_velocity = col(1);
        input.current_acceleration = col(2);
        input.target_position = col(3);
        input.target_velocity = col(4);
        input.target_acceleration = col(5);
        input.min_velocity = Some(col(7));
        input.min_acceleration = Some(col(9));
        let result: i64 = f[2].parse().unwrap_or(-1);
        let d = x(3);
        out.push(MultiCase {
            id: f[0].parse().unwrap_or(0),
            kind: f[1].to_string(),
            input,
            duration: (result >= 0 && d.is_finite()).then_some(d),
            result,
        });
    }
    out
}
