//! Cost of a calculation and of a cached step, over a fixed, seeded set of inputs.
//!
//! `cargo bench --bench calculate` (add `-- --warm-up-time 1 --measurement-time 2` for a
//! quick look). The inputs are random Type V problems inside the limits (current state with
//! velocity and acceleration, target with non-zero velocity and acceleration), drawn by the
//! shared xorshift64* generator (`examples/common/rng.rs`, through `inputs.rs`) with a
//! fixed seed, so every run times the same work:
//!
//! * `calculate/1dof`: mean time of one 1-DOF calculation over [`SET`] inputs;
//! * `calculate/1dof_slowest`: the one input of that set that a pre-pass found slowest
//!   (the worst case over a fixed set, rather than a single lucky or unlucky run);
//! * `calculate/6dof_unsynchronized`: mean time of one 6-DOF calculation with
//!   [`Synchronization::None`] over [`SET`] inputs;
//! * `calculate/3dof`, `calculate/6dof`, `calculate/7dof`: mean time of one
//!   time-synchronized calculation (the default) of 3, 6 and 7 DOFs over [`SET`] inputs;
//! * `step/cached_1dof`, `step/cached_6dof`: one [`Otg::step`] along a trajectory already
//!   cached, in closed loop (the cost of every cycle but the first).

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use otg::{Input, Otg, Status, Synchronization};

/// Inputs in each set.
const SET: usize = 256;

/// Seed of the input generator.
const SEED: u64 = 0x5EED_07C0_2026_0001;

/// Control cycle of the generators [s].
const CYCLE: f64 = 0.001;

#[path = "../examples/common/inputs.rs"]
mod inputs;

use inputs::Rng;

/// Uniform in ±[0.05, 1): a non-zero fraction.
fn fraction(rng: &mut Rng) -> f64 {
    let m = rng.uniform(0.05, 1.0);
    if rng.next_u64() & 1 == 0 { m } else { -m }
}

/// Fills DOF `i` of `input` with a random Type V problem inside the limits.
fn random_dof<const N: usize>(rng: &mut Rng, input: &mut Input<N>, i: usize) {
    let vmax = rng.log_uniform(0.3, 3.0);
    let amax = rng.log_uniform(0.3, 10.0);
    let jmax = rng.log_uniform(1.0, 100.0);
    let braking = |v: f64, a: f64| v + a * a.abs() / (2.0 * jmax);
    // Current state: |v|, |a| and the braking velocity inside the limits (with a margin, so
    // that no case sits on the border of the supported states by chance).
    let (v0, a0) = loop {
        let (v, a) = (fraction(rng) * vmax, fraction(rng) * amax);
        if braking(v, a).abs() < 0.99 * vmax {
            break (v, a);
        }
    };
    // Target: reachable, i.e. arriving with `af` means coming from a velocity inside the limit.
    let (vf, af) = loop {
        let (v, a) = (fraction(rng) * vmax, fraction(rng) * amax);
        if braking(v, -a).abs() < 0.99 * vmax {
            break (v, a);
        }
    };
    // Displacements from short (no velocity plateau) to long (plateau at the limit).
    let p0 = rng.uniform(-1.0, 1.0);
    let pf = p0 + fraction(rng) * rng.log_uniform(0.01, 10.0);
    inputs::set_dof(input, i, [p0, v0, a0, pf, vf, af], [vmax, amax, jmax]);
}

/// [`SET`] random inputs of `N` DOFs, each of which the generator accepts (a rejected one,
/// which would time the error path, is replaced and reported).
fn inputs<const N: usize>(seed: u64) -> Vec<Input<N>> {
    let mut rng = Rng(seed);
    let otg = Otg::<N>::new(CYCLE);
    let mut set = Vec::with_capacity(SET);
    let mut rejected = 0;
    while set.len() < SET {
        let mut input = Input::<N>::new([1.0; N], [1.0; N], [1.0; N]);
        for i in 0..N {
            random_dof(&mut rng, &mut input, i);
        }
        match otg.calculate(&input) {
            Ok(_) => set.push(input),
            Err(e) => {
                rejected += 1;
                eprintln!("bench input rejected ({e}): {input:?}");
            }
        }
    }
    if rejected > 0 {
        eprintln!("{rejected} bench inputs rejected and replaced");
    }
    set
}

/// The input of `set` whose calculation takes longest: for each, the fastest of a few
/// timed batches (the least disturbed measurement), then the largest of those.
fn slowest<const N: usize>(set: &[Input<N>]) -> (usize, Duration) {
    const BATCH: u32 = 32;
    const BATCHES: usize = 5;
    let otg = Otg::<N>::new(CYCLE);
    let mut worst = (0, Duration::ZERO);
    for (k, input) in set.iter().enumerate() {
        let mut best = Duration::MAX;
        for _ in 0..BATCHES {
            let start = Instant::now();
            for _ in 0..BATCH {
                let _ = black_box(otg.calculate(black_box(input)));
            }
            best = best.min(start.elapsed() / BATCH);
        }
        if best > worst.1 {
            worst = (k, best);
        }
    }
    worst
}

/// Times one calculation per input of `set`, per iteration.
fn bench_set<const N: usize>(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    set: &[Input<N>],
) {
    let otg = Otg::<N>::new(CYCLE);
    g.bench_function(name, |b| {
        b.iter(|| {
            for input in set {
                let _ = black_box(otg.calculate(black_box(input)));
            }
        });
    });
}

fn bench_calculate(c: &mut Criterion) {
    let set1 = inputs::<1>(SEED);
    let otg1 = Otg::<1>::new(CYCLE);
    let mut unsync6 = inputs::<6>(SEED ^ 0x6D0F);
    for input in &mut unsync6 {
        input.synchronization = Synchronization::None;
    }

    let mut g = c.benchmark_group("calculate");
    g.throughput(Throughput::Elements(SET as u64));
    bench_set(&mut g, "1dof", &set1);
    bench_set(&mut g, "6dof_unsynchronized", &unsync6);
    bench_set(&mut g, "3dof", &inputs::<3>(SEED ^ 0x3D0F));
    bench_set(&mut g, "6dof", &inputs::<6>(SEED ^ 0x6D0F));
    bench_set(&mut g, "7dof", &inputs::<7>(SEED ^ 0x7D0F));

    let (k, pre) = slowest(&set1);
    eprintln!(
        "calculate/1dof_slowest: input {k} of {SET} ({:?}, pre-pass {pre:?})",
        set1.get(k)
            .and_then(|i| otg1.calculate(i).ok())
            .map(|t| t.profiles()[0].kind())
    );
    g.throughput(Throughput::Elements(1));
    if let Some(input) = set1.get(k) {
        g.bench_function("1dof_slowest", |b| {
            b.iter(|| black_box(otg1.calculate(black_box(input))));
        });
    }
    g.finish();
}

/// One cached step per iteration, in closed loop along the trajectory of `input`; at the
/// end of the trajectory the generator and the input are rewound to just after the first
/// (calculating) step, so that every timed step reuses the cache.
fn bench_step_cached<const N: usize>(c: &mut Criterion, name: &str, input: Input<N>) {
    let mut otg = Otg::<N>::new(CYCLE);
    let mut input = input;
    let close_loop = |input: &mut Input<N>, out: &otg::Output<N>| {
        input.current_position = out.new_position;
        input.current_velocity = out.new_velocity;
        input.current_acceleration = out.new_acceleration;
    };
    let Ok(first) = otg.step(&input) else {
        eprintln!("{name}: input rejected, bench skipped");
        return;
    };
    close_loop(&mut input, &first);
    let (otg_start, input_start) = (otg, input);
    let mut recalculations = 0_u64;

    let mut g = c.benchmark_group("step");
    g.bench_function(name, |b| {
        b.iter(|| match otg.step(black_box(&input)) {
            Ok(out) => {
                recalculations += u64::from(out.new_calculation);
                if out.status == Status::Finished {
                    (otg, input) = (otg_start, input_start);
                } else {
                    close_loop(&mut input, &out);
                }
                black_box(out.new_position);
            }
            Err(_) => (otg, input) = (otg_start, input_start),
        });
    });
    g.finish();
    if recalculations > 0 {
        eprintln!("{name}: {recalculations} steps recalculated instead of using the cache");
    }
}

fn bench_step(c: &mut Criterion) {
    // Long motions (several seconds, thousands of cycles) from the seeded sets: the rewind
    // at the end of the trajectory is rare.
    let pick = |d: f64| d > 2.0;
    let set1 = inputs::<1>(SEED ^ 0x57E9);
    let otg1 = Otg::<1>::new(CYCLE);
    if let Some(input) = set1
        .iter()
        .find(|i| otg1.calculate(i).is_ok_and(|t| pick(t.duration())))
    {
        bench_step_cached(c, "cached_1dof", *input);
    }
    let set6 = inputs::<6>(SEED ^ 0x57E6);
    let otg6 = Otg::<6>::new(CYCLE);
    if let Some(input) = set6
        .iter()
        .find(|i| otg6.calculate(i).is_ok_and(|t| pick(t.duration())))
    {
        bench_step_cached(c, "cached_6dof", *input);
    }
}

criterion_group!(benches, bench_calculate, bench_step);
criterion_main!(benches);
