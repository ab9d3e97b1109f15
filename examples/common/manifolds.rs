//! The manifold input sets of the worst-case measurements (`worst_case --set NAME`,
//! `instructions --set NAME`): where closed-loop use lands all the time and random inputs
//! almost never do (issue 19). Each is seeded like the fixed set (`inputs.rs`), whose
//! generator it reuses for the DOFs it does not place on its manifold; `fixed` is that set,
//! bit for bit.
//!
//! * `extreme`: limits log-uniform over the whole accepted range (`MIN_LIMIT` to
//!   `MAX_MAGNITUDE`), positions up to `MAX_MAGNITUDE`, states and targets at fractions of
//!   the limits, a fifth of the states beyond them up to `MAX_MAGNITUDE`.
//! * `on_limit`: states exactly on a limit: v on vmax or vmin, a on amax or amin, the
//!   braking velocity on a velocity limit (and targets on a limit now and then).
//! * `ramp`: targets one constant-jerk ramp (±J) away from a state inside, or two segments
//!   (a ramp and a hold, or a ramp and a ramp of the other sign), ending inside.
//! * `replan`: the state of the solver's own trajectory of a fixed-set-like input (every DOF)
//!   at 80–100 % of its duration, replanned to the same target.
//! * `replan_slow`: every DOF but the last at 80–100 % of its own (1-DOF) trajectory,
//!   synchronized with a slower DOF (the last, with a ten times longer way); with 1 DOF, a
//!   `minimum_duration` of 2 to 10⁴ times the remaining time in its place.
//! * `stretch`: `replan`, `on_limit` and `ramp` inputs stretched by a `minimum_duration`
//!   1 to 10⁴ times their minimum, half of them with `Discrete` durations (cycle 1 ms).
//!
//! * `ruckig`: not a manifold but the input distribution of Ruckig's own benchmark
//!   (`benchmark_target.rs`), for timing against Ruckig on its own ground.
//!
//! The sets that take states from the solver's trajectories are defined by the
//! time-optimal trajectory, which is unique: they change with the solver only where it
//! was wrong.
#![allow(dead_code)]

use otg::{DurationDiscretization, Input, Otg};

use super::inputs::{Rng, base, inputs_seeded, set_dof};

#[path = "benchmark_target.rs"]
mod benchmark_target;
use benchmark_target::ruckig_set;

/// The names `--set` accepts, the fixed set first.
pub const SETS: [&str; 8] = [
    "fixed",
    "extreme",
    "on_limit",
    "ramp",
    "replan",
    "replan_slow",
    "stretch",
    "ruckig",
];

/// The set `name` of `count` inputs of `N` DOFs from `seed`; `None` for an unknown name.
pub fn manifold_set<const N: usize>(name: &str, count: usize, seed: u64) -> Option<Vec<Input<N>>> {
    if name == "fixed" {
        return Some(inputs_seeded::<N>(count, seed));
    }
    if name == "ruckig" {
        return Some(ruckig_set::<N>(count, seed));
    }
    let salt = SETS.iter().position(|&s| s == name)? as u64;
    let mut rng = Rng((seed ^ (N as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
        .wrapping_add(salt.wrapping_mul(0xD1B5_4A32_D192_ED03))
        | 1);
    let make: fn(&mut Rng, usize) -> Input<N> = match name {
        "extreme" => extreme,
        "on_limit" => on_limit,
        "ramp" => ramp,
        "replan" => replan,
        "replan_slow" => replan_slow,
        _ => stretch,
    };
    Some((0..count).map(|k| make(&mut rng, k)).collect())
}

fn braking(v: f64, a: f64, j: f64) -> f64 {
    v + a * a.abs() / (2.0 * j)
}

/// Whether (v, a) is a valid target for the limits (the library's test).
fn target_ok(v: f64, a: f64, vmax: f64, amax: f64, j: f64) -> bool {
    v.abs() <= vmax && a.abs() <= amax && braking(v, -a, j).abs() <= vmax
}

/// A state (v, a) strictly inside symmetric limits, uniformly over its region.
fn inside_state(rng: &mut Rng, vmax: f64, amax: f64, j: f64) -> (f64, f64) {
    for _ in 0..64 {
        let (v, a) = (rng.sym() * vmax, rng.sym() * amax);
        if braking(v, a, j).abs() <= vmax {
            return (v, a);
        }
    }
    (0.0, 0.0)
}

fn extreme<const N: usize>(rng: &mut Rng, _k: usize) -> Input<N> {
    let mut input = Input::<N>::new([1.0; N], [1.0; N], [1.0; N]);
    let (lo, hi) = (otg::MIN_LIMIT, otg::MAX_MAGNITUDE);
    for i in 0..N {
        let (vmax, amax, jmax) = (
            rng.log_uniform(lo, hi),
            rng.log_uniform(lo, hi),
            rng.log_uniform(lo, hi),
        );
        let big = |rng: &mut Rng| rng.sym() * rng.log_uniform(1e-3 * hi, hi);
        let (v0, a0) = if rng.chance(0.2) {
            (big(rng), big(rng))
        } else {
            inside_state(rng, vmax, amax, jmax)
        };
        let (vf, af) = match rng.next_u64() % 3 {
            0 => (0.0, 0.0),
            1 => (rng.sym() * vmax, 0.0),
            _ => {
                let (v, a) = inside_state(rng, vmax, amax, jmax);
                if target_ok(v, a, vmax, amax, jmax) {
                    (v, a)
                } else {
                    (v, 0.0)
                }
            }
        };
        let p = |rng: &mut Rng| rng.sym() * rng.log_uniform(1.0, hi);
        set_dof(
            &mut input,
            i,
            [p(rng), v0, a0, p(rng), vf, af],
            [vmax, amax, jmax],
        );
    }
    input
}

fn on_limit<const N: usize>(rng: &mut Rng, k: usize) -> Input<N> {
    let mut input = base::<N>(rng, k);
    for i in 0..N {
        let (vmax, amax, j) = (
            input.max_velocity[i],
            input.max_acceleration[i],
            input.max_jerk[i],
        );
        let s = if rng.chance(0.5) { 1.0 } else { -1.0 };
        // (The largest acceleration from which a velocity inside can still brake.)
        let a_feas = (2.0 * j * vmax).sqrt().min(amax);
        let (v, a) = match rng.next_u64() % 5 {
            // On the velocity limit, at rest acceleration or braking away from it.
            0 => (s * vmax, -s * rng.unit() * a_feas),
            1 => (s * vmax, 0.0),
            // On the acceleration limit.
            2 => {
                let hi = vmax - a_feas * a_feas / (2.0 * j);
                (s * (-vmax + rng.unit() * (hi + vmax)), s * a_feas)
            }
            // The braking velocity on the velocity limit.
            3 => {
                let a = s * rng.unit() * a_feas;
                (s * vmax - a * a.abs() / (2.0 * j), a)
            }
            // Both limits at once where they meet.
            _ => (s * (vmax - a_feas * a_feas / (2.0 * j)), s * a_feas),
        };
        input.current_velocity[i] = v;
        input.current_acceleration[i] = a;
        if rng.chance(0.25) {
            input.target_velocity[i] = s * vmax;
            input.target_acceleration[i] = 0.0;
        }
    }
    input
}

/// The state after `t` at jerk `j` from (p, v, a).
fn integrate(p: f64, v: f64, a: f64, j: f64, t: f64) -> (f64, f64, f64) {
    (
        p + t * (v + t * (0.5 * a + t * j / 6.0)),
        v + t * (a + 0.5 * t * j),
        a + t * j,
    )
}

fn ramp<const N: usize>(rng: &mut Rng, k: usize) -> Input<N> {
    let mut input = base::<N>(rng, k);
    for i in 0..N {
        let (vmax, amax, jmax) = (
            input.max_velocity[i],
            input.max_acceleration[i],
            input.max_jerk[i],
        );
        let (v0, a0) = inside_state(rng, vmax, amax, jmax);
        let p0 = input.current_position[i];
        // The first segment's jerk and duration, then (in half the cases) a second one:
        // a hold or a ramp of the other sign. The whole is kept where it ends inside.
        let mut target = (p0, v0, 0.0);
        for _ in 0..16 {
            let j = if rng.chance(0.5) { jmax } else { -jmax };
            let t1 = rng.unit() * 2.0 * amax / jmax;
            let (mut p, mut v, mut a) = integrate(p0, v0, a0, j, t1);
            match rng.next_u64() % 4 {
                0 => (p, v, a) = integrate(p, v, a, 0.0, rng.unit() * 2.0 * vmax / amax),
                1 => (p, v, a) = integrate(p, v, a, -j, rng.unit() * 2.0 * amax / jmax),
                _ => {}
            }
            if target_ok(v, a, vmax, amax, jmax) {
                target = (p, v, a);
                break;
            }
        }
        input.current_velocity[i] = v0;
        input.current_acceleration[i] = a0;
        input.target_position[i] = target.0;
        input.target_velocity[i] = target.1;
        input.target_acceleration[i] = target.2;
    }
    input
}

/// `input` with its current state replaced by its trajectory's at `f` of its duration
/// (unchanged where it has none).
fn late<const N: usize>(input: &mut Input<N>, f: f64) -> Option<f64> {
    let traj = Otg::<N>::new(0.001).calculate(input).ok()?;
    let d = traj.duration();
    let s = traj.at_time(f * d);
    input.current_position = s.position;
    input.current_velocity = s.velocity;
    input.current_acceleration = s.acceleration;
    Some((1.0 - f) * d)
}

fn replan<const N: usize>(rng: &mut Rng, k: usize) -> Input<N> {
    let mut input = base::<N>(rng, k);
    let f = rng.uniform(0.8, 1.0);
    late(&mut input, f);
    input
}

fn replan_slow<const N: usize>(rng: &mut Rng, k: usize) -> Input<N> {
    let mut input = base::<N>(rng, k);
    let late_dofs = if N == 1 { 1 } else { N - 1 };
    let mut remaining: f64 = 0.0;
    for i in 0..late_dofs {
        let mut one = Input::<1>::new(
            [input.max_velocity[i]],
            [input.max_acceleration[i]],
            [input.max_jerk[i]],
        );
        one.current_position = [input.current_position[i]];
        one.current_velocity = [input.current_velocity[i]];
        one.current_acceleration = [input.current_acceleration[i]];
        one.target_position = [input.target_position[i]];
        one.target_velocity = [input.target_velocity[i]];
        one.target_acceleration = [input.target_acceleration[i]];
        let f = rng.uniform(0.8, 1.0);
        if let Some(r) = late(&mut one, f) {
            remaining = remaining.max(r);
            input.current_position[i] = one.current_position[0];
            input.current_velocity[i] = one.current_velocity[0];
            input.current_acceleration[i] = one.current_acceleration[0];
        }
    }
    if N == 1 {
        input.minimum_duration = Some(remaining.max(1e-3) * rng.log_uniform(2.0, 1e4));
    } else {
        // The slower DOF: ten times the way.
        let i = N - 1;
        let d = input.target_position[i] - input.current_position[i];
        input.target_position[i] = input.current_position[i] + 10.0 * d + d.signum();
    }
    input
}

fn stretch<const N: usize>(rng: &mut Rng, k: usize) -> Input<N> {
    let mut input = match rng.next_u64() % 3 {
        0 => replan::<N>(rng, k),
        1 => on_limit::<N>(rng, k),
        _ => ramp::<N>(rng, k),
    };
    let t = Otg::<N>::new(0.001)
        .calculate(&input)
        .map_or(1.0, |t| t.duration().max(1e-3));
    input.minimum_duration = Some(t * rng.log_uniform(1.0, 1e4));
    if rng.chance(0.5) {
        input.duration_discretization = DurationDiscretization::Discrete;
    }
    input
}
