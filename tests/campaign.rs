//! The large random campaign: every distribution at once, checked by the trajectory oracle.
//! Opt-in (it is `#[ignore]`d), sized by `OTG_CAMPAIGN` (cases, default 20,000), seeded by
//! `OTG_CAMPAIGN_SEED` (default 1), spread over every core:
//!
//! ```text
//! OTG_CAMPAIGN=100000000 cargo test --release --test campaign -- --ignored --nocapture
//! ```
//!
//! Each case draws 1 to 7 DOFs, a synchronization mode (time, phase, none), whole cycles
//! or not, and sometimes a minimum duration; each DOF a state inside or beyond its limits
//! (the worst-case set's generator), or on one of the degenerate manifolds closed-loop use
//! lands on: the velocity, the acceleration or the braking velocity exactly on a limit, or a
//! target one jerk ramp away. A share of the cases is replanned from a state late on its own
//! trajectory (its last 20 %), whose remaining time must be the rest of the original.
//! Every case must calculate without error, and every trajectory pass the oracle
//! (`common::check_trajectory`). A failure prints its seed, case index and input, so that
//! it can be replayed alone with `OTG_CAMPAIGN_SEED` and `OTG_CAMPAIGN_CASE`.
//! `OTG_CAMPAIGN_REPLANS=0` leaves the replans out.

mod common;
#[path = "../examples/common/inputs.rs"]
mod inputs;

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use inputs::Rng;
use otg::{DurationDiscretization, Input, Otg, Synchronization, Trajectory};

/// The counts of one run, by what was checked.
#[derive(Default)]
struct Tally {
    cases: AtomicUsize,
    replanned: AtomicUsize,
    failures: AtomicUsize,
    shown: Mutex<Vec<String>>,
}

/// Failures printed in full (the count covers all of them).
const SHOWN: usize = 20;

impl Tally {
    fn fail(&self, what: String) {
        self.failures.fetch_add(1, Ordering::Relaxed);
        if let Ok(mut shown) = self.shown.lock()
            && shown.len() < SHOWN
        {
            shown.push(what);
        }
    }
}

/// The braking velocity of (v, a) at jerk j: where full jerk brings the acceleration to 0.
fn braking(v: f64, a: f64, j: f64) -> f64 {
    v + a * a.abs() / (2.0 * j)
}

/// Puts DOF `i` of `input` on a degenerate manifold (its limits as drawn).
fn manifold<const N: usize>(rng: &mut Rng, input: &mut Input<N>, i: usize) {
    let (vmax, amax, jmax) = (
        input.max_velocity[i],
        input.max_acceleration[i],
        input.max_jerk[i],
    );
    let sign = if rng.chance(0.5) { 1.0 } else { -1.0 };
    match rng.next_u64() % 4 {
        // The velocity on its limit, at rest in acceleration.
        0 => {
            input.current_velocity[i] = sign * vmax;
            input.current_acceleration[i] = 0.0;
        }
        // The acceleration on its limit, where braking it stays within the velocity limit.
        1 => {
            let a = sign * amax;
            let v = rng.sym() * vmax;
            input.current_acceleration[i] = a;
            input.current_velocity[i] = if braking(v, a, jmax).abs() > vmax {
                sign * vmax - a * a.abs() / (2.0 * jmax)
            } else {
                v
            };
        }
        // The braking velocity exactly on the limit.
        2 => {
            let a = sign * rng.unit() * amax;
            input.current_acceleration[i] = a;
            input.current_velocity[i] = sign * vmax - a * a.abs() / (2.0 * jmax);
        }
        // A target one jerk ramp away, where its end is a valid target.
        _ => {
            let (p, v, a) = (
                input.current_position[i],
                input.current_velocity[i],
                input.current_acceleration[i],
            );
            let t = rng.log_uniform(1e-4, 1.0) * amax / jmax;
            let j = sign * jmax;
            let (pf, vf, af) = (
                p + t * (v + t * (0.5 * a + t * j / 6.0)),
                v + t * (a + 0.5 * t * j),
                a + t * j,
            );
            let inside = vf.abs() <= vmax && af.abs() <= amax;
            if inside && braking(vf, -af, jmax).abs() <= vmax {
                input.target_position[i] = pf;
                input.target_velocity[i] = vf;
                input.target_acceleration[i] = af;
            }
        }
    }
}

/// One case of `N` DOFs from `rng`, its description for a failure, into `tally`.
fn case<const N: usize>(rng: &mut Rng, id: &str, tally: &Tally) {
    let mut input = Input::<N>::new([1.0; N], [1.0; N], [1.0; N]);
    let beyond = rng.chance(0.2);
    for i in 0..N {
        let this_beyond = beyond && rng.chance(0.5);
        inputs::random_dof(rng, &mut input, i, this_beyond);
        if rng.chance(0.3) {
            manifold(rng, &mut input, i);
        }
    }
    input.synchronization = match rng.next_u64() % 10 {
        0..=5 => Synchronization::Time,
        6..=8 => Synchronization::Phase,
        _ => Synchronization::None,
    };
    if rng.chance(0.25) {
        input.duration_discretization = DurationDiscretization::Discrete;
    }
    let cycle = rng.log_uniform(1e-4, 1e-2);
    let otg = Otg::<N>::new(cycle);
    if rng.chance(0.15) {
        let Ok(minimum) = otg.calculate(&input) else {
            tally.fail(format!(
                "{id}: no trajectory (before a minimum duration): {input:?}"
            ));
            return;
        };
        input.minimum_duration = Some(minimum.duration() * rng.uniform(0.5, 3.0));
    }
    tally.cases.fetch_add(1, Ordering::Relaxed);
    let traj = match otg.calculate(&input) {
        Ok(t) => t,
        Err(e) => return tally.fail(format!("{id}: {e}: {input:?}")),
    };
    if let Err(e) = common::check_trajectory(&input, &traj) {
        return tally.fail(format!("{id}: {e}: {input:?}"));
    }
    // Replanned late on its own trajectory: the rest of the original.
    // (Not unsynchronized: a DOF whose own motion ended earlier has carried on along its
    // target's motion, past the target, and needs a loop back.)
    let continuous = input.duration_discretization == DurationDiscretization::Continuous;
    let together = N == 1 || input.synchronization != Synchronization::None;
    let replans = std::env::var("OTG_CAMPAIGN_REPLANS").map_or(true, |v| v != "0");
    if continuous && together && input.minimum_duration.is_none() && rng.chance(0.2) && replans {
        replan(rng, id, &otg, input, &traj, tally);
    }
}

/// Replans `input` from the state of `traj` at a time in its last 20 %, alone or for every
/// DOF, and checks the remaining time.
fn replan<const N: usize>(
    rng: &mut Rng,
    id: &str,
    otg: &Otg<N>,
    mut input: Input<N>,
    traj: &Trajectory<N>,
    tally: &Tally,
) {
    let duration = traj.duration();
    if duration <= 0.0 {
        return;
    }
    let t = duration * rng.uniform(0.8, 1.0);
    let s = traj.at_time(t);
    input.current_position = s.position;
    input.current_velocity = s.velocity;
    input.current_acceleration = s.acceleration;
    tally.replanned.fetch_add(1, Ordering::Relaxed);
    let again = match otg.calculate(&input) {
        Ok(a) => a,
        Err(e) => {
            return tally.fail(format!(
                "{id}: replanned at {t} of {duration}: {e}: {input:?}"
            ));
        }
    };
    if let Err(e) = common::check_trajectory(&input, &again) {
        return tally.fail(format!("{id}: replanned at {t}: {e}: {input:?}"));
    }
    let rest = duration - t;
    if (again.duration() - rest).abs() > 1e-6 * duration {
        tally.fail(format!(
            "{id}: replanned at {t} of {duration}: {} remaining, {rest} expected: {input:?}",
            again.duration()
        ));
    }
}

#[test]
#[ignore = "a large campaign: OTG_CAMPAIGN=N cargo test --release --test campaign -- --ignored"]
fn campaign() {
    let env = |name: &str, default: u64| {
        std::env::var(name)
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(default)
    };
    let total = env("OTG_CAMPAIGN", 20_000);
    // `OTG_CAMPAIGN_CASE=k`: case k alone.
    let (first, last) = std::env::var("OTG_CAMPAIGN_CASE")
        .ok()
        .and_then(|s| s.parse::<u64>().ok())
        .map_or((0, total), |k| (k, k + 1));
    let seed = env("OTG_CAMPAIGN_SEED", 1);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
    let tally = Tally::default();
    let started = std::time::Instant::now();
    std::thread::scope(|scope| {
        for thread in 0..threads {
            let tally = &tally;
            scope.spawn(move || {
                // Case k draws from its own generator: any case replays alone.
                for k in (first + thread..last).step_by(threads as usize) {
                    let mut rng = Rng((seed << 40) ^ k.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
                    let id = format!("seed {seed} case {k}");
                    match 1 + rng.next_u64() % 7 {
                        1 => case::<1>(&mut rng, &id, tally),
                        2 => case::<2>(&mut rng, &id, tally),
                        3 => case::<3>(&mut rng, &id, tally),
                        4 => case::<4>(&mut rng, &id, tally),
                        5 => case::<5>(&mut rng, &id, tally),
                        6 => case::<6>(&mut rng, &id, tally),
                        _ => case::<7>(&mut rng, &id, tally),
                    }
                }
            });
        }
    });
    let failures = tally.failures.load(Ordering::Relaxed);
    println!(
        "campaign: seed {seed}, {} cases ({} replanned), {failures} failures, {:.0} s",
        tally.cases.load(Ordering::Relaxed),
        tally.replanned.load(Ordering::Relaxed),
        started.elapsed().as_secs_f64()
    );
    for f in tally.shown.lock().map(|s| s.clone()).unwrap_or_default() {
        println!("  {f}");
    }
    assert_eq!(failures, 0, "the campaign found {failures} failures");
}
