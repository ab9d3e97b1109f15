//! Worst-case cycle time: full calculations (no cache) over a fixed, seeded set of inputs
//! for 1, 3, 6 and 7 DOFs, and the cost of a cached `step`.
//!
//! ```text
//! cargo run --release --example worst_case -- [--count N] [--reps R] [--dump FILE] [--top K]
//!     [--seed S] [--set NAME] [--help]
//! ```
//!
//! Per DOF count, `N` inputs (default 10,000; 200 in a debug build, which only shows that
//! the program runs): 80 % with every DOF inside its limits, targets of Types III, IV and V
//! in equal shares, and 20 % with each DOF beyond its limits (velocity or acceleration up to
//! five times its limit, or an inevitable overshoot) with probability 1/2. Limits,
//! states and positions are log-uniform or uniform over a few decades, drawn by a fixed
//! xorshift generator, so every run times the same inputs. Each input is timed as the
//! fastest of `R` calculations (default 5), so that machine noise does not pose as a worst
//! case; the table gives mean, median, p99, p99.9 and maximum over the inputs, in
//! nanoseconds, and the input with the maximum.
//!
//! `--seed S` draws the set from another seed: inputs of the same kinds that no tuning of the
//! solver has seen (the fixed set is the one its thresholds were measured on).
//!
//! `--set NAME` times a manifold set of `examples/common/manifolds.rs` in place of the
//! fixed one (`fixed`, the default): states at the extremes of the accepted range or exactly
//! on a limit, targets one or two segments away, states late on the solver's own
//! trajectories replanned alone or synchronized with a slower DOF, and such states
//! stretched by a minimum duration or whole cycles. A feature set of
//! `examples/common/features.rs` likewise: velocity control (`velocity`, `velocity_mixed`)
//! and position limits (`position_limits`, crossed by the time-optimal trajectory so that
//! the search runs; `position_held`, not crossed). An input that fails counts with the
//! cost of its failure. `--set ruckig` times the input distribution of Ruckig's own
//! benchmark (`examples/common/benchmark_target.rs`) instead.
//!
//! `--top K` lists the K slowest inputs per DOF count on standard error
//! (`slowest <dofs> <index> <ns>`), for `tools/instructions.sh`.
//!
//! `--dump FILE` also writes every input as a JSON line in the CLI's format
//! (`examples/cli.rs`), for `tools/timing.py`, which times the same inputs with Ruckig side
//! by side.

use std::hint::black_box;
use std::io::Write;
use std::process::ExitCode;
use std::time::Instant;

use otg::{
    ControlInterface, DurationDiscretization, Input, Otg, Status, Synchronization, Trajectory,
};
use sets::{input_set, known_set, set_names};

/// Control cycle [s].
const CYCLE: f64 = 0.001;

#[path = "common/features.rs"]
mod features;
#[path = "common/inputs.rs"]
mod inputs;
#[path = "common/manifolds.rs"]
mod manifolds;
#[path = "common/sets.rs"]
mod sets;
#[path = "common/usage.rs"]
mod usage;

/// Fastest of `reps` full calculations of `input`, in nanoseconds, and whether it succeeded.
fn time_one<const N: usize>(otg: &Otg<N>, input: &Input<N>, reps: u32) -> (u64, bool) {
    let mut best = u128::MAX;
    let mut ok = true;
    let mut traj = Trajectory::idle();
    for _ in 0..reps {
        let start = Instant::now();
        let r = black_box(otg).calculate_into(black_box(input), black_box(&mut traj));
        best = best.min(start.elapsed().as_nanos());
        ok = black_box(r).is_ok();
    }
    (u64::try_from(best).unwrap_or(u64::MAX), ok)
}

/// The value at quantile `q` of sorted `xs`.
fn quantile(xs: &[u64], q: f64) -> u64 {
    let k = ((q * xs.len() as f64).ceil() as usize).clamp(1, xs.len()) - 1;
    xs[k]
}

/// Mean cost of a cached step along the trajectory of the first input of the set whose
/// motion lasts a few seconds, in nanoseconds per step.
fn cached_step<const N: usize>(set: &[Input<N>]) -> Option<f64> {
    let probe = Otg::<N>::new(CYCLE);
    let input = set.iter().find(|i| {
        probe
            .calculate(i)
            .is_ok_and(|t| t.duration() > 1.0 && t.duration() < 100.0)
    })?;
    let mut otg = Otg::<N>::new(CYCLE);
    let mut cur = *input;
    let out = otg.step(&cur).ok()?;
    let feed = |cur: &mut Input<N>, out: &otg::Output<N>| {
        cur.current_position = out.new_position;
        cur.current_velocity = out.new_velocity;
        cur.current_acceleration = out.new_acceleration;
    };
    feed(&mut cur, &out);
    let start = Instant::now();
    let mut steps = 0_u32;
    loop {
        let out = otg.step(black_box(&cur)).ok()?;
        steps += 1;
        if out.new_calculation {
            return None;
        }
        feed(&mut cur, &out);
        if out.status == Status::Finished {
            break;
        }
    }
    Some(start.elapsed().as_nanos() as f64 / f64::from(steps))
}

/// Times the set for `N` DOFs and prints one table row; dumps the inputs if asked.
fn run<const N: usize>(
    count: usize,
    seed: u64,
    set_name: &str,
    reps: u32,
    dump: &mut Option<std::fs::File>,
    top: Option<usize>,
) {
    let set = input_set::<N>(set_name, count, seed).unwrap_or_default();
    if let Some(f) = dump.as_mut() {
        for input in &set {
            let _ = writeln!(f, "{}", json(input));
        }
    }
    let otg = Otg::<N>::new(CYCLE);
    let mut times = Vec::with_capacity(set.len());
    let mut errors = 0;
    let mut worst = (0, 0);
    for (k, input) in set.iter().enumerate() {
        let (ns, ok) = time_one(&otg, input, reps);
        errors += usize::from(!ok);
        if ns > worst.1 {
            worst = (k, ns);
        }
        times.push(ns);
    }
    if let Some(k) = top {
        let mut order: Vec<usize> = (0..times.len()).collect();
        order.sort_unstable_by_key(|&i| std::cmp::Reverse(times[i]));
        for &i in order.iter().take(k) {
            eprintln!("slowest {N} {i} {}", times[i]);
        }
    }
    times.sort_unstable();
    let mean = times.iter().sum::<u64>() as f64 / times.len() as f64;
    let step = cached_step(&set).map_or("n/a".to_string(), |ns| format!("{ns:.0}"));
    println!(
        "{N:>4} {:>7} {:>9.0} {:>9} {:>9} {:>9} {:>9} {:>7} {:>12} {:>10}",
        set.len(),
        mean,
        quantile(&times, 0.5),
        quantile(&times, 0.99),
        quantile(&times, 0.999),
        times.last().copied().unwrap_or(0),
        errors,
        worst.0,
        step
    );
}

/// One input as a JSON line of the CLI, every field that differs from its default (an
/// infinite limit as `"inf"` or `"-inf"`, a position limit that is absent on a DOF as
/// `null`), so that `cli` solves the very input that was timed.
fn json<const N: usize>(i: &Input<N>) -> String {
    let num = |x: f64| {
        if x.is_finite() {
            format!("{x:?}")
        } else if x > 0.0 {
            "\"inf\"".to_string()
        } else {
            "\"-inf\"".to_string()
        }
    };
    let list = |items: Vec<String>| format!("[{}]", items.join(","));
    let arr = |a: &[f64; N]| list(a.iter().map(|&x| num(x)).collect());
    let position_limit = |a: &[f64; N]| {
        list(
            a.iter()
                .map(|&x| {
                    if x.is_finite() {
                        num(x)
                    } else {
                        "null".to_string()
                    }
                })
                .collect(),
        )
    };
    let mode = |c: ControlInterface| {
        if c == ControlInterface::Velocity {
            "\"velocity\"".to_string()
        } else {
            "\"position\"".to_string()
        }
    };
    let sync = |s: Synchronization| {
        match s {
            Synchronization::Phase => "\"phase\"",
            Synchronization::None => "\"none\"",
            Synchronization::TimeIfNecessary => "\"time_if_necessary\"",
            _ => "\"time\"",
        }
        .to_string()
    };
    let mut fields = vec![
        format!("\"dofs\":{N}"),
        format!("\"current_position\":{}", arr(&i.current_position)),
        format!("\"current_velocity\":{}", arr(&i.current_velocity)),
        format!("\"current_acceleration\":{}", arr(&i.current_acceleration)),
        format!("\"target_position\":{}", arr(&i.target_position)),
        format!("\"target_velocity\":{}", arr(&i.target_velocity)),
        format!("\"target_acceleration\":{}", arr(&i.target_acceleration)),
        format!("\"max_velocity\":{}", arr(&i.max_velocity)),
        format!("\"max_acceleration\":{}", arr(&i.max_acceleration)),
        format!("\"max_jerk\":{}", arr(&i.max_jerk)),
        format!("\"cycle_time\":{CYCLE:?}"),
    ];
    if let Some(m) = i.min_velocity {
        fields.push(format!("\"min_velocity\":{}", arr(&m)));
    }
    if let Some(m) = i.min_acceleration {
        fields.push(format!("\"min_acceleration\":{}", arr(&m)));
    }
    if let Some(m) = i.min_position {
        fields.push(format!("\"min_position\":{}", position_limit(&m)));
    }
    if let Some(m) = i.max_position {
        fields.push(format!("\"max_position\":{}", position_limit(&m)));
    }
    if i.synchronization != Synchronization::Time {
        fields.push(format!("\"synchronization\":{}", sync(i.synchronization)));
    }
    if let Some(m) = i.per_dof_synchronization {
        let items = m.iter().map(|&s| sync(s)).collect();
        fields.push(format!("\"per_dof_synchronization\":{}", list(items)));
    }
    if let Some(m) = i.per_dof_control_interface {
        let items = m.iter().map(|&c| mode(c)).collect();
        fields.push(format!("\"control_interface\":{}", list(items)));
    } else if i.control_interface != ControlInterface::Position {
        fields.push(format!(
            "\"control_interface\":{}",
            mode(i.control_interface)
        ));
    }
    if i.duration_discretization == DurationDiscretization::Discrete {
        fields.push("\"discretization\":\"discrete\"".to_string());
    }
    if let Some(t) = i.minimum_duration {
        fields.push(format!("\"minimum_duration\":{}", num(t)));
    }
    if i.enabled.iter().any(|&e| !e) {
        let items = i.enabled.iter().map(|e| e.to_string()).collect();
        fields.push(format!("\"enabled\":{}", list(items)));
    }
    format!("{{{}}}", fields.join(","))
}

const USAGE: &str = "\
usage: worst_case [--count N] [--reps R] [--dump FILE] [--top K] [--seed S] [--set NAME]
  --count N    inputs per DOF count (default 10000; 200 in a debug build)
  --reps R     calculations per input, of which the fastest is timed (default 5)
  --dump FILE  also write every input to FILE as a JSON line of the CLI
  --top K      list the K slowest inputs per DOF count on standard error
  --seed S     draw the set from seed S instead of the fixed one
  --set NAME   time a manifold set: fixed (default), extreme, on_limit, ramp, replan,
               replan_slow, stretch; ruckig, the distribution of Ruckig's benchmark; or
               a feature set: velocity, velocity_mixed, position_limits, position_held,
               lower_orders
  -h, --help   print this text";

/// The command line.
struct Options {
    count: usize,
    reps: u32,
    dump: Option<std::fs::File>,
    top: Option<usize>,
    seed: u64,
    set: String,
}

/// Reads the command line; `Ok(None)` for `--help`.
fn parse_args() -> Result<Option<Options>, String> {
    let mut opts = Options {
        count: if cfg!(debug_assertions) { 200 } else { 10_000 },
        reps: 5,
        dump: None,
        top: None,
        seed: inputs::SEED,
        set: "fixed".to_string(),
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "-h" || a == "--help" {
            return Ok(None);
        }
        if !["--count", "--reps", "--dump", "--top", "--seed", "--set"].contains(&a.as_str()) {
            return Err(format!("unknown argument {a:?}"));
        }
        let value = args.next().ok_or_else(|| format!("{a} needs a value"))?;
        let bad = |what: &str| format!("{a}: expected {what}, got {value:?}");
        let positive = || match value.parse::<usize>() {
            Ok(n) if n >= 1 => Ok(n),
            _ => Err(bad("a positive integer")),
        };
        match a.as_str() {
            "--count" => opts.count = positive()?,
            "--reps" => {
                opts.reps =
                    u32::try_from(positive()?).map_err(|_| bad("a positive integer below 2^32"))?
            }
            "--top" => opts.top = Some(value.parse().map_err(|_| bad("an integer"))?),
            "--seed" => opts.seed = value.parse().map_err(|_| bad("an integer"))?,
            "--set" if known_set(&value) => opts.set = value,
            "--set" => return Err(bad(&set_names())),
            _ => {
                let file = std::fs::File::create(&value).map_err(|e| format!("{value}: {e}"))?;
                opts.dump = Some(file);
            }
        }
    }
    Ok(Some(opts))
}

fn main() -> ExitCode {
    let Options {
        count,
        reps,
        mut dump,
        top,
        seed,
        set,
    } = match usage::options_or_exit("worst_case", USAGE, parse_args) {
        Ok(opts) => opts,
        Err(code) => return code,
    };
    if cfg!(debug_assertions) {
        println!("(debug build: timings are not meaningful; use --release)");
    }
    println!(
        "set {set}: full calculation [ns], fastest of {reps} per input; cached step [ns per cycle]"
    );
    println!(
        "{:>4} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>7} {:>12} {:>10}",
        "dofs",
        "inputs",
        "mean",
        "median",
        "p99",
        "p99.9",
        "max",
        "errors",
        "worst input",
        "cached"
    );
    run::<1>(count, seed, &set, reps, &mut dump, top);
    run::<3>(count, seed, &set, reps, &mut dump, top);
    run::<6>(count, seed, &set, reps, &mut dump, top);
    run::<7>(count, seed, &set, reps, &mut dump, top);
    ExitCode::SUCCESS
}
