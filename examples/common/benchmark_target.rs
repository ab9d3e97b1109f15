//! The input distribution of Ruckig's own benchmark (`test/benchmark_target.cpp` of its
//! sources, `worst_case --set ruckig`), drawn by our generator: per DOF, positions N(0, 4),
//! velocities and accelerations N(0, 0.8), each nonzero with probability 0.9 (current
//! velocity), 0.8 (current acceleration), 0.7 (target velocity) and 0.6 (target
//! acceleration), else exactly 0; limits U(0.1, 12), the velocity and acceleration limits
//! raised by the magnitude of the target's velocity and acceleration. An input with a
//! target whose braking velocity lies beyond a velocity limit is drawn again, as Ruckig's
//! benchmark skips what its `validate_input` rejects; current states beyond the limits
//! stay.
#![allow(dead_code)]

use otg::Input;

use super::{Rng, set_dof};

/// Standard deviation of the positions.
const POSITION_SD: f64 = 4.0;
/// Standard deviation of the velocities and accelerations.
const DYNAMIC_SD: f64 = 0.8;
/// Range of the limits.
const LIMITS: (f64, f64) = (0.1, 12.0);
/// Probabilities that the current v, a and the target v, a are nonzero.
const NONZERO: [f64; 4] = [0.9, 0.8, 0.7, 0.6];

/// N(0, sd), by Box-Muller from two uniforms (the first moved off 0).
fn normal(rng: &mut Rng, sd: f64) -> f64 {
    let u = 1.0 - rng.unit();
    let w = rng.unit();
    sd * (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * w).cos()
}

/// N(0, `DYNAMIC_SD`) with probability `p`, else 0.
fn dynamic_or_zero(rng: &mut Rng, p: f64) -> f64 {
    if rng.chance(p) {
        normal(rng, DYNAMIC_SD)
    } else {
        0.0
    }
}

/// The velocity of target `(v, a)` under jerk `j`, its acceleration braked backwards, lies
/// within `vmax` (Ruckig's check of the target; `v` itself does by construction).
fn target_valid(v: f64, a: f64, vmax: f64, j: f64) -> bool {
    (v - a * a.abs() / (2.0 * j)).abs() <= vmax
}

/// `count` inputs of `N` DOFs of Ruckig's benchmark distribution, from `seed`.
pub fn ruckig_set<const N: usize>(count: usize, seed: u64) -> Vec<Input<N>> {
    let salt = 0x5255_434B_4947; // ("RUCKIG")
    let mut rng = Rng((seed ^ (N as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ salt) | 1);
    (0..count)
        .map(|_| {
            loop {
                let mut input = Input::<N>::new([1.0; N], [1.0; N], [1.0; N]);
                let mut valid = true;
                for i in 0..N {
                    let p0 = normal(&mut rng, POSITION_SD);
                    let v0 = dynamic_or_zero(&mut rng, NONZERO[0]);
                    let a0 = dynamic_or_zero(&mut rng, NONZERO[1]);
                    let pf = normal(&mut rng, POSITION_SD);
                    let vf = dynamic_or_zero(&mut rng, NONZERO[2]);
                    let af = dynamic_or_zero(&mut rng, NONZERO[3]);
                    let vmax = rng.uniform(LIMITS.0, LIMITS.1) + vf.abs();
                    let amax = rng.uniform(LIMITS.0, LIMITS.1) + af.abs();
                    let jmax = rng.uniform(LIMITS.0, LIMITS.1);
                    valid &= target_valid(vf, af, vmax, jmax);
                    set_dof(&mut input, i, [p0, v0, a0, pf, vf, af], [vmax, amax, jmax]);
                }
                if valid {
                    break input;
                }
            }
        })
        .collect()
}
