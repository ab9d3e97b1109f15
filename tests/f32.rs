//! The single-precision solver (`Otg<N, f32>`) through the public API: valid trajectories
//! over the state space inside and beyond the limits, replanning from its own states, every
//! synchronization mode, `minimum_duration` and whole cycles; and its durations beside the
//! f64 solver's on the same inputs (rounded to f32, given exactly to both).
//!
//! The check (`check32`) evaluates the f32 segments in f64, so that it measures the f32
//! solver's own rounding, with tolerances relative to f32's epsilon (1.19e-7); the limits
//! within `LIMIT_TOL` of their range, the end within `END_TOL` of the position scale.
//!
//! Default size: a few seconds. `OTG_CASES=<n>` runs `n` inputs per property instead, e.g.
//! `OTG_CASES=100000 cargo test --release --test f32`.

mod common;

use common::strategies::{dof, fraction, log_uniform, nonzero_fraction};
use common::{Dof, Limits, input_of};
use otg::{DurationDiscretization, Float, Input, Otg, Synchronization, Trajectory};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::{Config, RngSeed, TestRunner};

/// How far a velocity or acceleration may pass its limit, relative to the limit's range
/// (plus the largest magnitude the profile passes through, for the brake's swings): a few
/// hundred ulps of f32, the rounding of integrating a dozen segments.
const LIMIT_TOL: f64 = 1e-5;

/// How far the integrated end of the last segment may lie off the target, relative to the
/// position scale (the largest |position| the profile passes through, and its travel).
const END_TOL: f64 = 1e-4;

/// Relative agreement of the f32 duration with the f64 solver's on the same input.
const DURATION_TOL: f64 = 1e-4;

/// Runs `f` on a thread with a large stack: the debug build's frames of an f32 calculation
/// are larger than the test thread's default stack.
fn on_a_big_stack(f: impl FnOnce() + Send + 'static) {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(f)
        .expect("a thread")
        .join()
        .expect("the test passes");
}

fn cases(default: u32) -> u32 {
    std::env::var("OTG_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn runner(default: u32) -> TestRunner {
    let seed = std::env::var("PROPTEST_RNG_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_261_221);
    TestRunner::new(Config {
        cases: cases(default),
        max_global_rejects: 100 * cases(default),
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(seed),
        ..Config::default()
    })
}

/// Every field of `i` converted by `f` (the modes and flags as they are).
fn convert<const N: usize, A: Float, B: Float>(i: &Input<N, A>, f: fn(A) -> B) -> Input<N, B> {
    let r = |a: [A; N]| a.map(f);
    let mut o = Input::<N, B>::new(r(i.max_velocity), r(i.max_acceleration), r(i.max_jerk));
    o.current_position = r(i.current_position);
    o.current_velocity = r(i.current_velocity);
    o.current_acceleration = r(i.current_acceleration);
    o.target_position = r(i.target_position);
    o.target_velocity = r(i.target_velocity);
    o.target_acceleration = r(i.target_acceleration);
    o.min_velocity = i.min_velocity.map(r);
    o.min_acceleration = i.min_acceleration.map(r);
    o.min_position = i.min_position.map(r);
    o.max_position = i.max_position.map(r);
    o.synchronization = i.synchronization;
    o.per_dof_synchronization = i.per_dof_synchronization;
    o.control_interface = i.control_interface;
    o.per_dof_control_interface = i.per_dof_control_interface;
    o.duration_discretization = i.duration_discretization;
    o.minimum_duration = i.minimum_duration.map(f);
    o.enabled = i.enabled;
    o
}

/// Every field of a f64 input rounded to f32.
fn to32<const N: usize>(i: &Input<N>) -> Input<N, f32> {
    convert(i, |x| x as f32)
}

/// The f32 input given exactly in f64.
fn to64<const N: usize>(i: &Input<N, f32>) -> Input<N> {
    convert(i, f64::from)
}

/// Checks an f32 trajectory against its input, evaluating its segments in f64: starts
/// exactly at the current state, continuous, jerk within ±J, velocity and acceleration
/// within `LIMIT_TOL` of their limits after the brake's segments, the last segment ending
/// within `END_TOL` of the target, and `at_time(duration)` exactly the target.
fn check32<const N: usize>(input: &Input<N, f32>, traj: &Trajectory<N, f32>) -> Result<(), String> {
    let d = traj.duration();
    if !(d.is_finite() && d >= 0.0) {
        return Err(format!("duration {d}"));
    }
    let w = to64(input);
    for i in 0..N {
        if !input.enabled[i] {
            continue;
        }
        let l = Limits::of(&w, i);
        let prof = &traj.profiles()[i];
        let (p0, v0, a0) = (
            w.current_position[i],
            w.current_velocity[i],
            w.current_acceleration[i],
        );
        let (pf, vf, af) = (
            w.target_position[i],
            w.target_velocity[i],
            w.target_acceleration[i],
        );
        let s0 = prof.at_time(0.0);
        if f64::from(s0.position) != p0
            || f64::from(s0.velocity) != v0
            || f64::from(s0.acceleration) != a0
        {
            return Err(format!(
                "dof {i}: does not start at the current state: {s0:?}"
            ));
        }
        let segs: Vec<[f64; 5]> = prof
            .segments()
            .iter()
            .map(|s| [s.duration, s.jerk, s.position, s.velocity, s.acceleration].map(f64::from))
            .collect();
        let vs = segs
            .iter()
            .fold((l.vmax - l.vmin).max(v0.abs()), |m, s| m.max(s[3].abs()));
        let as_ = segs
            .iter()
            .fold((l.amax - l.amin).max(a0.abs()), |m, s| m.max(s[4].abs()));
        // Continuity scale: the positions the whole walk passes and the distance it
        // covers (the last segments are integrated back from the target, so their starts
        // carry the rounding of the walk after them too).
        let walk = segs
            .iter()
            .fold(p0.abs().max(pf.abs()).max((pf - p0).abs()), |m, s| {
                let t = s[0];
                m.max(s[2].abs()) + t * (s[3].abs() + t * (0.5 * s[4].abs() + t * s[1].abs() / 6.0))
            });
        let (mut p, mut v, mut a) = (p0, v0, a0);
        let mut pscale = p0.abs().max(pf.abs()).max((pf - p0).abs());
        let mut total = 0.0;
        for (k, &[t, j, sp, sv, sa]) in segs.iter().enumerate() {
            if !(t >= 0.0 && t.is_finite()) {
                return Err(format!("dof {i}: segment {k} lasts {t}"));
            }
            if j.abs() > l.jmax * (1.0 + 1e-6) {
                return Err(format!("dof {i}: jerk {j} beyond {}", l.jmax));
            }
            let cp = (sp - p).abs() / walk.max(f64::MIN_POSITIVE);
            let cv = (sv - v).abs() / vs;
            let ca = (sa - a).abs() / as_;
            if cp > 1e-5 || cv > 1e-5 || ca > 1e-5 {
                return Err(format!(
                    "dof {i}: discontinuity at segment {k}: {cp:e} {cv:e} {ca:e}"
                ));
            }
            p = sp + t * (sv + t * (0.5 * sa + t * j / 6.0));
            v = sv + t * (sa + 0.5 * t * j);
            a = sa + t * j;
            pscale = pscale
                .max(p.abs())
                .max(sp.abs() + t * (sv.abs() + t * sa.abs()));
            total += t;
        }
        let pe = (p - pf).abs() / pscale.max(f64::MIN_POSITIVE);
        let ve = (v - vf).abs() / vs;
        let ae = (a - af).abs() / as_;
        if pe > END_TOL || ve > 1e-4 || ae > 1e-4 {
            return Err(format!(
                "dof {i}: ends at ({p}, {v}, {a}) for ({pf}, {vf}, {af}): {pe:e} {ve:e} {ae:e}"
            ));
        }
        let dur = f64::from(prof.duration());
        if total > dur * (1.0 + 1e-5) + 1e-30 || total < dur * (1.0 - 1e-4) {
            return Err(format!("dof {i}: segments last {total}, the profile {dur}"));
        }
        // Limits after the brake's segments: at every segment start and end, and at the
        // velocity's extremum inside a segment.
        let n_brake: usize = prof
            .intermediate()
            .iter()
            .map(|&p| common::piece_len(p))
            .sum();
        let (vtol, atol) = (LIMIT_TOL * vs, LIMIT_TOL * as_);
        for &[t, j, _, sv, sa] in segs.iter().skip(n_brake) {
            let (ve, ae) = (sv + t * (sa + 0.5 * t * j), sa + t * j);
            let mut vx = [sv, ve, sv];
            if j != 0.0 && (sa < 0.0) != (ae < 0.0) {
                vx[2] = sv - sa * sa / (2.0 * j);
            }
            for x in vx {
                if x > l.vmax + vtol || x < l.vmin - vtol {
                    return Err(format!("dof {i}: velocity {x} beyond the limits"));
                }
            }
            for x in [sa, ae] {
                if x > l.amax + atol || x < l.amin - atol {
                    return Err(format!("dof {i}: acceleration {x} beyond the limits"));
                }
            }
        }
        let e = prof.at_time(prof.duration());
        if e.position != input.target_position[i]
            || e.velocity != input.target_velocity[i]
            || e.acceleration != input.target_acceleration[i]
        {
            return Err(format!(
                "dof {i}: end state {e:?} is not exactly the target"
            ));
        }
    }
    Ok(())
}

/// The f32 calculation of an input: a valid trajectory, or the error as text.
fn solve32<const N: usize>(input: &Input<N, f32>) -> Result<Trajectory<N, f32>, String> {
    let traj = Otg::<N, f32>::new(0.001)
        .calculate(input)
        .map_err(|e| format!("error {e:?} ({e})"))?;
    check32(input, &traj)?;
    Ok(traj)
}

/// An input of f64 DOFs rounded to f32, if the rounded one is still valid (rounding can put
/// a target on a boundary beyond it).
fn rounded<const N: usize>(dofs: &[Dof; N]) -> Option<Input<N, f32>> {
    let i = to32(&input_of(dofs));
    (i.validate().is_ok() && to64(&i).validate().is_ok()).then_some(i)
}

/// Runs `check` on `cases(default)` values drawn from `strategy`; prints the first
/// failures and their count, and fails if there is any.
fn campaign<S: Strategy>(
    name: &str,
    default: u32,
    strategy: S,
    check: impl Fn(&S::Value) -> Result<(), String>,
) where
    S::Value: std::fmt::Debug,
{
    let mut runner = runner(default);
    let n = cases(default);
    let mut failures = 0;
    for _ in 0..n {
        let Ok(tree) = strategy.new_tree(&mut runner) else {
            continue;
        };
        let v = tree.current();
        if let Err(e) = check(&v) {
            failures += 1;
            if failures
                <= std::env::var("OTG_SHOW")
                    .ok()
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(5)
            {
                eprintln!("{name}: {e}\n  for {v:?}");
            }
        }
    }
    eprintln!("{name}: {failures} failures in {n}");
    assert_eq!(failures, 0, "{name}: {failures} failures in {n}");
}

/// The f32 trajectory valid and its duration within `DURATION_TOL` of the f64 solver's on
/// the same (rounded) input.
fn valid_and_close<const N: usize>(input: &Input<N, f32>) -> Result<(), String> {
    let t32 = solve32(input)?;
    let t64 = Otg::<N>::new(0.001)
        .calculate(&to64(input))
        .map_err(|e| format!("f64: {e}"))?;
    let (a, b) = (f64::from(t32.duration()), t64.duration());
    if resolvable(&t64) && (a - b).abs() > DURATION_TOL * b.max(1e-30) && !ill_posed(input, a) {
        return Err(format!("duration {a} against f64's {b}: {:e}", (a - b) / b));
    }
    Ok(())
}

/// Whether the f64 minimum time of `input` jumps, within f32's end tolerances, across the
/// f32 duration `d`: some boundary value moved by `NUDGE` of its scale (the velocity range,
/// the acceleration range, the position scale) gives the f64 solver a duration within
/// `DURATION_TOL` of `d`, or durations on both sides of it. There the f64 optimum hinges on
/// a feature of the input below what f32 resolves (a dip of a velocity on its limit smaller
/// than an ulp of it, a target a few ulps off a short profile's end), and the f32 answer is
/// right to f32 accuracy.
fn ill_posed<const N: usize>(input: &Input<N, f32>, d: f64) -> bool {
    let base = to64(input);
    let otg = Otg::<N>::new(0.001);
    let (mut below, mut above) = (false, false);
    for i in 0..N {
        let l = Limits::of(&base, i);
        let ps = base.current_position[i]
            .abs()
            .max(base.target_position[i].abs())
            .max((base.target_position[i] - base.current_position[i]).abs());
        let nudges = [
            (l.vmax - l.vmin) * NUDGE,
            (l.amax - l.amin) * NUDGE,
            ps * NUDGE,
        ];
        for field in 0..5 {
            for sign in [-1.0, 1.0] {
                let mut w = base;
                match field {
                    0 => w.current_velocity[i] += sign * nudges[0],
                    1 => w.current_acceleration[i] += sign * nudges[1],
                    2 => w.target_position[i] += sign * nudges[2],
                    3 => w.target_velocity[i] += sign * nudges[0],
                    _ => w.target_acceleration[i] += sign * nudges[1],
                }
                if w.validate().is_err() {
                    continue;
                }
                if let Ok(t) = otg.calculate(&w) {
                    let e = t.duration();
                    if (e - d).abs() <= DURATION_TOL * d.max(e) {
                        return true;
                    }
                    below |= e < d;
                    above |= e > d;
                }
            }
        }
    }
    below && above
}

/// See [`ill_posed`]: 4e-6 of the scale, twice f32's end tolerances of velocity and position
/// (2e-6), some 34 ulps.
const NUDGE: f64 = 4e-6;

/// Whether f32 resolves every DOF's motion: its extent (the span of the positions the f64
/// trajectory passes through) at least `RESOLVED` of its largest |position|. Below that the
/// ulps of the positions (6e-8 of |p|) are a large share of the motion, the end check
/// cannot tell the target from a point a few ulps off it, and a shorter profile ending
/// there is as valid in f32 as the f64 optimum: the durations are not compared.
fn resolvable<const N: usize>(t: &Trajectory<N>) -> bool {
    t.profiles().iter().all(|p| {
        let mut xs: Vec<f64> = p.segments().iter().map(|s| s.position).collect();
        xs.push(p.end_state().position);
        let (lo, hi) = xs
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
        let big = lo.abs().max(hi.abs());
        hi - lo >= RESOLVED * big
    })
}

/// See [`resolvable`]: 1e-3, the extent of about 1.7e4 ulps of |p|, so that a miss of the
/// end check's 8 ulps is below 5e-4 of the motion.
const RESOLVED: f64 = 1e-3;

/// One DOF inside the limits, limits in [0.01, 100], positions up to ±100.
#[test]
fn one_dof_inside() {
    on_a_big_stack(|| {
        campaign("one_dof_inside", 1500, dof(1e-2, 1e2, 1e2), |d| {
            rounded(&[*d]).map_or(Ok(()), |i| valid_and_close(&i))
        });
    });
}

/// One DOF whose current state lies beyond the limits: from an in-limit DOF, the velocity,
/// the acceleration or both scaled out by `factor`, or a state inside whose braking
/// velocity passes the limit.
fn beyond() -> impl Strategy<Value = Dof> {
    (
        dof(1e-1, 1e1, 1e1),
        0u8..4,
        log_uniform(1.001, 30.0),
        nonzero_fraction(),
        fraction(),
    )
        .prop_map(|(mut d, kind, factor, x, y)| {
            let l = d.lim;
            let sign = |s: f64| if s < 0.0 { -1.0 } else { 1.0 };
            (d.v0, d.a0) = match kind {
                0 => (if x > 0.0 { l.vmax } else { l.vmin } * factor, y * l.amax),
                1 => (y * l.vmax, if x > 0.0 { l.amax } else { l.amin } * factor),
                2 => (
                    if x > 0.0 { l.vmax } else { l.vmin } * factor,
                    if y > 0.0 { l.amax } else { l.amin } * factor,
                ),
                _ => {
                    let a = sign(x) * l.amax.min(-l.amin) * (0.2 + 0.8 * x.abs());
                    let excess = a * a / (2.0 * l.jmax);
                    let v = (sign(x) * l.vmax.min(-l.vmin)
                        - sign(x) * excess * (0.01 + 0.98 * y.abs()))
                    .clamp(l.vmin, l.vmax);
                    (v, a)
                }
            };
            d
        })
}

/// A current state beyond the limits: the X.001–X.009 tree, then inside.
#[test]
fn one_dof_beyond() {
    on_a_big_stack(|| {
        campaign("one_dof_beyond", 1000, beyond(), |d| {
            rounded(&[*d]).map_or(Ok(()), |i| valid_and_close(&i))
        });
    });
}

/// Limits in [1e-3, 1e3] (the supported range's), positions up to ±1e3.
#[test]
fn one_dof_wide() {
    on_a_big_stack(|| {
        campaign("one_dof_wide", 1000, dof(1e-3, 1e3, 1e3), |d| {
            rounded(&[*d]).map_or(Ok(()), |i| valid_and_close(&i))
        });
    });
}

/// Synchronization modes, drawn per input.
fn mode() -> impl Strategy<Value = Synchronization> {
    prop_oneof![
        4 => Just(Synchronization::Time),
        2 => Just(Synchronization::Phase),
        1 => Just(Synchronization::None),
        1 => Just(Synchronization::TimeIfNecessary),
    ]
}

/// Three DOFs (inside or beyond), every synchronization mode, now and then whole cycles or
/// a minimum duration; with `Phase`, the second DOF a scaled copy of the first (so that the
/// boundary vectors are collinear).
fn three() -> impl Strategy<Value = Input<3, f32>> {
    (
        prop_oneof![3 => dof(1e-2, 1e2, 1e2), 1 => beyond()],
        dof(1e-2, 1e2, 1e2),
        dof(1e-2, 1e2, 1e2),
        mode(),
        0u8..6,
        log_uniform(0.1, 3.0),
        log_uniform(0.5, 4.0),
    )
        .prop_filter_map(
            "rounded input invalid",
            |(a, b, c, m, opt, lambda, stretch)| {
                let mut dofs = [a, b, c];
                if m == Synchronization::Phase {
                    let s = lambda;
                    dofs[1] = Dof {
                        p0: a.p0 * s,
                        v0: a.v0 * s,
                        a0: a.a0 * s,
                        pf: a.pf * s,
                        vf: a.vf * s,
                        af: a.af * s,
                        lim: Limits {
                            vmax: a.lim.vmax * s * 1.5,
                            vmin: a.lim.vmin * s * 1.5,
                            amax: a.lim.amax * s * 1.5,
                            amin: a.lim.amin * s * 1.5,
                            jmax: a.lim.jmax * s * 1.5,
                        },
                    };
                }
                let mut i = rounded(&dofs)?;
                i.synchronization = m;
                match opt {
                    0 => i.duration_discretization = DurationDiscretization::Discrete,
                    1 => {
                        let t = Otg::<3, f32>::new(0.001).calculate(&i).ok()?.duration();
                        i.minimum_duration = Some(t * stretch as f32);
                    }
                    _ => {}
                }
                (i.validate().is_ok() && to64(&i).validate().is_ok()).then_some(i)
            },
        )
}

#[test]
fn three_dofs_synchronized() {
    on_a_big_stack(|| {
        campaign("three_dofs_synchronized", 500, three(), valid_and_close);
    });
}

/// Replanning from a state on its own trajectory (rounded as the controller gets it): a
/// valid trajectory again, and no longer than the rest of the first (to f32's rounding of
/// the state, `REPLAN_TOL` of the whole duration).
#[test]
fn replanning_from_own_states() {
    on_a_big_stack(|| {
        let s = (
            prop_oneof![3 => dof(1e-2, 1e2, 1e2), 1 => beyond()],
            0.0..1.0f64,
        );
        campaign("replanning_from_own_states", 500, s, |(d, u)| {
            let Some(mut i) = rounded(&[*d]) else {
                return Ok(());
            };
            let t = solve32(&i)?;
            let at = (t.duration() * *u as f32).min(t.duration());
            let st = t.at_time(at);
            i.current_position = st.position;
            i.current_velocity = st.velocity;
            i.current_acceleration = st.acceleration;
            // (A long motion's states may lie beyond the supported magnitudes: rejected.)
            if i.validate().is_err() {
                return Ok(());
            }
            // (Not compared with f64: f32 counts a state within `STATE_ON_LIMIT` of a limit as
            // on it, where the f64 solver brakes a state an f32 ulp beyond.)
            let r = solve32(&i)?;
            let rest = f64::from(t.duration() - at);
            let d1 = f64::from(r.duration());
            if d1 > rest + sensitivity(&i, &t) {
                return Err(format!("replanned at {at}: {d1} after {rest} remaining"));
            }
            Ok(())
        });
    });
}

/// How much the minimum duration may grow when a state on the trajectory `t` is rounded
/// to f32 (the bound of the principle-of-optimality test, as `common::rounding_sensitivity`
/// with f32's epsilon): near a switching surface a position error δp moves the time by up
/// to T·(δp/P)^(1/3), a velocity error by T·(δv/V)^(1/2), an acceleration error by T·δa/A
/// (T, V, P the DOF's time, velocity and position units), and a state evaluated on a
/// trajectory carries some 64 ulps of the largest values before it.
fn sensitivity(input: &Input<1, f32>, t: &Trajectory<1, f32>) -> f64 {
    let w = to64(input);
    let l = Limits::of(&w, 0);
    let (mut p, mut v, mut a) = (
        w.target_position[0].abs(),
        w.target_velocity[0].abs().max(l.vmax - l.vmin),
        l.amax - l.amin,
    );
    for s in t.profiles()[0].segments() {
        let [d, j, sp, sv, sa] =
            [s.duration, s.jerk, s.position, s.velocity, s.acceleration].map(f64::from);
        p = p.max(sp.abs() + d * (sv.abs() + d * (0.5 * sa.abs() + d * j.abs() / 6.0)));
        v = v.max(sv.abs());
        a = a.max(sa.abs());
    }
    let ulps = 64.0 * f64::from(f32::EPSILON);
    let (tu, vu, pu) = (
        l.amax / l.jmax,
        l.amax * l.amax / l.jmax,
        l.amax.powi(3) / l.jmax.powi(2),
    );
    2.0 * tu * ((ulps * p / pu).cbrt() + (ulps * v / vu).sqrt() + ulps * a / l.amax)
}

/// The corners of the supported range: every limit at 1e-3 or 1e3, positions and states at
/// up to ±1e3 (inside or beyond); each input is solved to a valid trajectory or rejected
/// with a validation error, never `NoProfile`; and just past the range it is rejected.
/// (Not here: an acceleration a million times beyond its limit at the least jerk, whose
/// brake swings to positions of 1e20, far past what f32 resolves: see the README.)
#[test]
fn corners_of_the_range() {
    on_a_big_stack(|| {
        let (big, small) = (
            <f32 as otg::Float>::MAX_MAGNITUDE,
            <f32 as otg::Float>::MIN_LIMIT,
        );
        let ends = [small, big];
        let mut solved = 0;
        let mut failures = Vec::new();
        for &v in &ends {
            for &a in &ends {
                for &j in &ends {
                    for (p0, v0, a0, pf) in [
                        (0.0, 0.0, 0.0, big),
                        (-big, 0.0, 0.0, big),
                        (big, -v, a, -big),
                        (0.0, v, -a, small),
                        (0.0, big, big, 0.0),
                    ] {
                        let mut i = Input::<1, f32>::new([v], [a], [j]);
                        i.current_position = [p0];
                        i.current_velocity = [v0];
                        i.current_acceleration = [a0];
                        i.target_position = [pf];
                        match Otg::<1, f32>::new(0.001).calculate(&i) {
                            Ok(t) => match check32(&i, &t) {
                                Ok(()) => solved += 1,
                                Err(e) => failures.push(format!("{e} for {i:?}")),
                            },
                            Err(e @ otg::Error::NoProfile { .. }) => {
                                failures.push(format!("{e} for {i:?}"))
                            }
                            Err(_) => {}
                        }
                    }
                }
            }
        }
        for f in &failures {
            eprintln!("{f}");
        }
        assert!(failures.is_empty(), "{} of 40 failed", failures.len());
        assert!(solved > 20, "only {solved} solved");
        let mut i = Input::<1, f32>::new([1.0], [1.0], [1.0]);
        i.target_position = [big * 1.01];
        assert!(matches!(
            i.validate(),
            Err(otg::Error::MagnitudeOutOfRange { .. })
        ));
        i.target_position = [1.0];
        i.max_jerk = [small * 0.99];
        assert!(matches!(
            i.validate(),
            Err(otg::Error::MagnitudeOutOfRange { .. })
        ));
        i.max_jerk = [1.0];
        assert!(Otg::<1, f32>::new(1e-6).min_durations(&i).is_ok());
        let mut otg = Otg::<1, f32>::new(0.9e-6);
        assert_eq!(otg.step(&i).err(), Some(otg::Error::InvalidCycleTime));
    });
}

/// Regression: phase synchronization of a DOF beyond its limits (a scaled copy of the
/// leading DOF, also beyond): f32 takes the rounded boundary vectors as collinear, and the
/// copy of the leading brake carries its brake pieces (it had none, so the part beyond the
/// limits was taken for a motion inside them).
#[test]
fn phase_copy_of_a_brake() {
    on_a_big_stack(|| {
        let mut i = Input::<3, f32>::new(
            [0.87736887, 2.7952945, 0.3662508],
            [1.7038116, 5.4283385, 0.16035476],
            [0.50862586, 1.6204804, 1.9219747],
        );
        i.current_position = [-0.008252878, -0.017529095, -10.986234];
        i.current_velocity = [26.321066, 55.905888, 0.0];
        i.current_acceleration = [-0.4912012, -1.0433103, 0.0];
        i.target_position = [-8.794468e-5, -0.00018679432, -10.986234];
        i.min_velocity = Some([-0.87736887, -2.7952945, -0.052921545]);
        i.min_acceleration = Some([-1.7038116, -5.4283385, -0.07212355]);
        i.synchronization = Synchronization::Phase;
        let t = solve32(&i).expect("valid");
        assert!(t.phase_synchronized());
        assert_eq!(
            t.profiles()[1].intermediate(),
            t.profiles()[0].intermediate()
        );
        assert_eq!(
            t.profiles()[1].intermediate(),
            &[otg::Intermediate::PosLinHldNegLin]
        );
    });
}

/// Known open class: velocities of some 1e5 of the velocity unit A²/J beside small
/// accelerations (a long motion near a velocity limit): the candidates' equations in v²
/// cancel to about 1e-3 in f32, no candidate ends within the end tolerances, and the
/// calculation returns `NoProfile` (4 of 3·10^5 one-DOF inputs). `step` falls back to its
/// safety layer there: jerk within ±J and the state finite. (When the class is fixed, the
/// calculation succeeds and this test says so.)
#[test]
fn no_profile_class_falls_back() {
    on_a_big_stack(|| {
        let cases: [[f64; 11]; 3] = [
            [
                6.354145113977413,
                -6.785562448882143,
                0.007799282664359202,
                2.337085940082162,
                -6.785562448882143,
                -0.001270208587032482,
                6.785562448882143,
                -6.785562448882143,
                0.011219487107252513,
                -0.011219487107252513,
                0.035517897709159925,
            ],
            [
                0.02619754184174382,
                -1.6127046606462319,
                -0.06557373696862985,
                -0.09006305584732788,
                -1.612706810603722,
                -0.19833669864149286,
                1.612706810603722,
                -1.612706810603722,
                0.19833669864149286,
                -0.19833669864149286,
                10.0,
            ],
            [
                -0.5623968304304734,
                919.9856681383685,
                -0.004679819519052902,
                0.358370993150039,
                919.9856681383685,
                0.0033145395266681865,
                919.9856681383685,
                -919.9856681383685,
                0.007074384676870195,
                -0.007074384676870195,
                12.29083526187732,
            ],
        ];
        for c in cases {
            let lim = Limits {
                vmax: c[6],
                vmin: c[7],
                amax: c[8],
                amin: c[9],
                jmax: c[10],
            };
            let d = Dof {
                p0: c[0],
                v0: c[1],
                a0: c[2],
                pf: c[3],
                vf: c[4],
                af: c[5],
                lim,
            };
            let i = rounded(&[d]).expect("a valid input");
            match solve32(&i) {
                Ok(_) => eprintln!("solved now: {d:?}"),
                Err(e) => {
                    assert!(e.contains("NoProfile"), "{e}");
                    let out = Otg::<1, f32>::new(0.001).step(&i).expect("step falls back");
                    assert!(out.fallback.is_some());
                    assert!(out.new_jerk[0].abs() <= i.max_jerk[0]);
                    assert!(out.new_position[0].is_finite() && out.new_velocity[0].is_finite());
                }
            }
        }
    });
}
