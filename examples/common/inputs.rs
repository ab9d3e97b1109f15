//! The fixed, seeded input set of the worst-case measurements, shared by the examples
//! `worst_case`, `stack_usage` and `instructions` (included with `#[path]`).
//!
//! Per DOF count, inputs of which 80 % have every DOF inside its limits (targets of Types
//! III, IV and V in equal shares) and 20 % have each DOF beyond its limits (velocity or
//! acceleration up to five times its limit, or an inevitable overshoot) with probability
//! 1/2; limits, states and positions log-uniform or uniform over a few decades.
#![allow(dead_code)]

use otg::Input;

/// Seed of the input generator.
pub const SEED: u64 = 0x0057_0C4A_5E00_2026;

#[path = "rng.rs"]
mod rng;

pub use rng::Rng;

/// A fixed-set input (the base of the manifold and feature sets) of every DOF (`random_dof`), a fifth of them with DOFs beyond.
pub fn base<const N: usize>(rng: &mut Rng, k: usize) -> Input<N> {
    let mut input = Input::<N>::new([1.0; N], [1.0; N], [1.0; N]);
    for i in 0..N {
        let beyond = k % 5 == 4 && rng.chance(0.5);
        random_dof(rng, &mut input, i, beyond);
    }
    input
}

/// Fills DOF `i` of `input`: inside the limits, or (with `beyond`) beyond them.
pub fn random_dof<const N: usize>(rng: &mut Rng, input: &mut Input<N>, i: usize, beyond: bool) {
    let vmax = rng.log_uniform(0.1, 10.0);
    let amax = rng.log_uniform(0.1, 10.0);
    let jmax = rng.log_uniform(0.1, 100.0);
    let braking = |v: f64, a: f64| v + a * a.abs() / (2.0 * jmax);
    let (v0, a0) = if beyond {
        match rng.next_u64() % 4 {
            0 => (
                rng.uniform(1.0, 5.0) * vmax * rng.sym().signum(),
                rng.sym() * amax,
            ),
            1 => (
                rng.sym() * vmax,
                rng.uniform(1.0, 5.0) * amax * rng.sym().signum(),
            ),
            2 => (
                rng.uniform(1.0, 5.0) * vmax * rng.sym().signum(),
                rng.uniform(1.0, 5.0) * amax * rng.sym().signum(),
            ),
            _ => {
                // Inside, but braking the acceleration overshoots the velocity limit.
                let a = rng.uniform(0.2, 1.0) * amax * rng.sym().signum();
                let v = a.signum() * (vmax - 0.5 * a * a / (2.0 * jmax));
                (v.clamp(-vmax, vmax), a)
            }
        }
    } else {
        loop {
            let (v, a) = (rng.sym() * vmax, rng.sym() * amax);
            if braking(v, a).abs() <= vmax {
                break (v, a);
            }
        }
    };
    let (vf, af) = match rng.next_u64() % 3 {
        0 => (0.0, 0.0),
        1 => (rng.sym() * vmax, 0.0),
        _ => loop {
            let (v, a) = (rng.sym() * vmax, rng.sym() * amax);
            if braking(v, -a).abs() <= vmax {
                break (v, a);
            }
        },
    };
    let p0 = rng.sym() * rng.log_uniform(0.01, 10.0);
    let pf = rng.sym() * rng.log_uniform(0.01, 10.0);
    set_dof(input, i, [p0, v0, a0, pf, vf, af], [vmax, amax, jmax]);
}

/// Sets DOF `i` of `input`: its state and target `[p0, v0, a0, pf, vf, af]` and its limits
/// `[vmax, amax, jmax]`.
pub fn set_dof<const N: usize>(input: &mut Input<N>, i: usize, s: [f64; 6], l: [f64; 3]) {
    let [p0, v0, a0, pf, vf, af] = s;
    let [vmax, amax, jmax] = l;
    input.max_velocity[i] = vmax;
    input.max_acceleration[i] = amax;
    input.max_jerk[i] = jmax;
    input.current_position[i] = p0;
    input.current_velocity[i] = v0;
    input.current_acceleration[i] = a0;
    input.target_position[i] = pf;
    input.target_velocity[i] = vf;
    input.target_acceleration[i] = af;
}

/// The seeded set of `count` inputs of `N` DOFs (time synchronization, the default).
#[allow(dead_code)] // (not every example that includes this file uses both)
pub fn inputs<const N: usize>(count: usize) -> Vec<Input<N>> {
    inputs_seeded::<N>(count, SEED)
}

/// [`inputs`] from another seed: a set of the same kinds that no tuning has seen.
#[allow(dead_code)] // (not every example that includes this file uses both)
pub fn inputs_seeded<const N: usize>(count: usize, seed: u64) -> Vec<Input<N>> {
    let mut rng = Rng(seed ^ (N as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    (0..count)
        .map(|k| {
            let mut input = Input::<N>::new([1.0; N], [1.0; N], [1.0; N]);
            let out_case = k % 5 == 4;
            for i in 0..N {
                let beyond = out_case && rng.chance(0.5);
                random_dof(&mut rng, &mut input, i, beyond);
            }
            input
        })
        .collect()
}
