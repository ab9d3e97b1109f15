//! The input sets of the features beside the position interface (`worst_case --set NAME`,
//! `instructions --set NAME`; issue 21 item 7): velocity control and position limits. Each
//! is seeded like the fixed set (`inputs.rs`), whose generator draws every DOF first
//! (`random_dof`: a fifth of the inputs with DOFs beyond their limits), and salted by its
//! name, so that no set's draw depends on another's.
//!
//! * `velocity`: every DOF under velocity control (`ControlInterface::Velocity`): the
//!   fixed set's states and targets, the target velocity up to twice the (unused)
//!   velocity limit; in a fifth of the inputs each DOF's current acceleration beyond its
//!   limit (1 to 5 times) with probability 1/2, which the velocity interface brakes first.
//! * `velocity_mixed`: the same DOFs, each under velocity or position control
//!   (`per_dof_control_interface`, half and half, both kinds present from 2 DOFs on), time
//!   synchronized; a DOF beyond its limits as in the fixed set (velocity or acceleration).
//! * `position_limits`: fixed-set inputs with position limits that the time-optimal
//!   trajectory crosses, so that the search for a longer one runs: on at least one DOF, a
//!   limit between the farther of the hardest stop's peak (which every motion passes, so
//!   a limit before it is refused at once) and the start or target, and the free
//!   trajectory's extremum on that side; on the others, limits beyond their extrema (by up
//!   to a tenth of the span) or none.
//! * `position_held`: the same inputs with every limit beyond the extremum: the check runs
//!   and passes, the time-optimal trajectory is the answer.
//! * `lower_orders`: the fixed set's inputs with each DOF of third order (as drawn), second
//!   (`max_jerk` infinite) or first order (`max_acceleration` infinite too), a third each,
//!   time-synchronized; states beyond the limits as in the fixed set.
#![allow(dead_code)]

use otg::{ControlInterface, Input, Otg};

use super::inputs::{Rng, base};

/// The names `--set` accepts from this file.
pub const SETS: [&str; 5] = [
    "velocity",
    "velocity_mixed",
    "position_limits",
    "position_held",
    "lower_orders",
];

/// The set `name` of `count` inputs of `N` DOFs from `seed`; `None` for an unknown name.
pub fn feature_set<const N: usize>(name: &str, count: usize, seed: u64) -> Option<Vec<Input<N>>> {
    let salt = SETS.iter().position(|&s| s == name)? as u64 + 101;
    let mut rng = Rng((seed ^ (N as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
        .wrapping_add(salt.wrapping_mul(0xD1B5_4A32_D192_ED03))
        | 1);
    let make: fn(&mut Rng, usize) -> Input<N> = match name {
        "velocity" => velocity,
        "velocity_mixed" => velocity_mixed,
        "position_limits" => |rng, k| position_limited(rng, k, true),
        "lower_orders" => lower_orders,
        _ => |rng, k| position_limited(rng, k, false),
    };
    Some((0..count).map(|k| make(&mut rng, k)).collect())
}

/// DOF `i` made a velocity DOF's: a target velocity up to twice the velocity limit in a
/// third of the cases, and (with `beyond`) the current acceleration beyond its limit.
fn as_velocity_dof<const N: usize>(rng: &mut Rng, input: &mut Input<N>, i: usize, beyond: bool) {
    if rng.chance(1.0 / 3.0) {
        input.target_velocity[i] = 2.0 * rng.sym() * input.max_velocity[i];
    }
    if beyond {
        let s = if rng.chance(0.5) { 1.0 } else { -1.0 };
        input.current_acceleration[i] = s * rng.uniform(1.0, 5.0) * input.max_acceleration[i];
    }
}

fn velocity<const N: usize>(rng: &mut Rng, k: usize) -> Input<N> {
    let mut input = base::<N>(rng, k);
    input.control_interface = ControlInterface::Velocity;
    for i in 0..N {
        let beyond = k % 5 == 4 && rng.chance(0.5);
        as_velocity_dof(rng, &mut input, i, beyond);
    }
    input
}

fn velocity_mixed<const N: usize>(rng: &mut Rng, k: usize) -> Input<N> {
    let mut input = base::<N>(rng, k);
    let mut modes = [ControlInterface::Position; N];
    // One DOF of each kind where there are two, the others at random.
    let first = (rng.next_u64() % N as u64) as usize;
    for (i, mode) in modes.iter_mut().enumerate() {
        let velocity = if N == 1 || i == first {
            true
        } else if i == (first + 1) % N {
            false
        } else {
            rng.chance(0.5)
        };
        if velocity {
            *mode = ControlInterface::Velocity;
            as_velocity_dof(rng, &mut input, i, false);
        }
    }
    input.per_dof_control_interface = Some(modes);
    input
}

/// The order each DOF of a `lower_orders` input has: 3, 2 or 1.
pub fn order<const N: usize>(input: &Input<N>, i: usize) -> u8 {
    match (
        input.max_jerk[i].is_finite(),
        input.max_acceleration[i].is_finite(),
    ) {
        (true, _) => 3,
        (false, true) => 2,
        (false, false) => 1,
    }
}

fn lower_orders<const N: usize>(rng: &mut Rng, k: usize) -> Input<N> {
    let mut input = base::<N>(rng, k);
    for i in 0..N {
        let u = rng.unit();
        if u < 2.0 / 3.0 {
            input.max_jerk[i] = f64::INFINITY;
        }
        if u < 1.0 / 3.0 {
            input.max_acceleration[i] = f64::INFINITY;
            if let Some(m) = input.min_acceleration.as_mut() {
                m[i] = f64::NEG_INFINITY;
            }
        }
    }
    input
}

/// The extremal positions of DOF `i`'s hardest stop from its current state (to rest at
/// full jerk and acceleration, as a velocity DOF with a target at rest moves): every
/// motion from that state reaches as far.
fn stop_reach<const N: usize>(input: &Input<N>, i: usize) -> Option<(f64, f64)> {
    let mut stop = Input::<1>::new([1.0], [input.max_acceleration[i]], [input.max_jerk[i]]);
    stop.control_interface = ControlInterface::Velocity;
    stop.current_position = [input.current_position[i]];
    stop.current_velocity = [input.current_velocity[i]];
    stop.current_acceleration = [input.current_acceleration[i]];
    let e = Otg::<1>::new(0.001)
        .calculate(&stop)
        .ok()?
        .position_extrema(0)?;
    Some((e.min, e.max))
}

/// A `base` input with position limits placed on its free trajectory: with `crossed`, on
/// at least one DOF between the hardest stop's reach and the free extremum (redrawn up to
/// 16 times until some DOF's free motion passes its stop's reach); else, and on the other
/// DOFs, beyond the extrema or none.
fn position_limited<const N: usize>(rng: &mut Rng, k: usize, crossed: bool) -> Input<N> {
    let otg = Otg::<N>::new(0.001);
    let mut input = base::<N>(rng, k);
    for _ in 0..16 {
        let Ok(free) = otg.calculate(&input) else {
            input = base::<N>(rng, k);
            continue;
        };
        let mut lo = [f64::NEG_INFINITY; N];
        let mut hi = [f64::INFINITY; N];
        let mut any = false;
        for i in 0..N {
            let (Some(e), Some((stop_lo, stop_hi))) =
                (free.position_extrema(i), stop_reach(&input, i))
            else {
                continue;
            };
            let (p0, pf) = (input.current_position[i], input.target_position[i]);
            let span = (e.max - e.min).max(1e-9);
            // The reach every motion has on each side.
            let (reach_lo, reach_hi) = (p0.min(pf).min(stop_lo), p0.max(pf).max(stop_hi));
            let cross_hi = crossed && e.max > reach_hi + 1e-6 * span;
            let cross_lo = crossed && e.min < reach_lo - 1e-6 * span;
            if cross_hi && (!cross_lo || rng.chance(0.5)) {
                hi[i] = reach_hi + rng.uniform(0.05, 0.95) * (e.max - reach_hi);
                any = true;
            } else if cross_lo {
                lo[i] = reach_lo - rng.uniform(0.05, 0.95) * (reach_lo - e.min);
                any = true;
            }
            if rng.chance(0.8) && hi[i] == f64::INFINITY {
                hi[i] = e.max + rng.unit() * 0.1 * span;
            }
            if rng.chance(0.8) && lo[i] == f64::NEG_INFINITY {
                lo[i] = e.min - rng.unit() * 0.1 * span;
            }
            // (A motion that stays put leaves no room between limits on it.)
            if lo[i] >= hi[i] {
                hi[i] = f64::INFINITY;
            }
        }
        input.min_position = Some(lo);
        input.max_position = Some(hi);
        if any || !crossed {
            break;
        }
        input = base::<N>(rng, k);
    }
    input
}
