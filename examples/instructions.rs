//! One full calculation of one input of the worst-case set, for instruction counting under
//! callgrind (`tools/instructions.sh`): the calculation runs inside
//! `measured_calculation`, which the script passes to `--toggle-collect`, so the count
//! is that of the calculation alone.
//!
//! ```text
//! cargo run --release --example instructions -- --dofs N --index K
//! ```
//!
//! (`--help` lists the options.)
//!
//! `K` indexes the seeded set of `examples/common/inputs.rs` for `N` DOFs (1, 3, 6 or 7);
//! with `--all`, every input from 0 to `K` is calculated (a profile of the whole set), and
//! with `--indices K1,K2,…` in place of `--index`, the listed ones (a profile of a chosen
//! set, such as the slowest that `worst_case --top` names); `--seed S` takes the set of
//! `worst_case --seed S`, `--set NAME` the manifold or feature set of `worst_case --set
//! NAME` (`examples/common/manifolds.rs`, `examples/common/features.rs`). Built
//! with `--features stats`, it also prints the mean and largest iteration counts of the
//! solver's bounded loops.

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

use std::hint::black_box;
use std::process::ExitCode;

use otg::{Input, Otg, Trajectory};
use sets::{input_set, known_set, set_names};

/// The measured work: one calculation, no cache.
#[inline(never)]
fn measured_calculation<const N: usize>(
    otg: &Otg<N>,
    input: &Input<N>,
    traj: &mut Trajectory<N>,
) -> bool {
    otg.calculate_into(input, traj).is_ok()
}

fn run<const N: usize>(index: usize, all: bool, list: &[usize], seed: u64, name: &str) {
    let last = list.iter().copied().max().unwrap_or(index);
    let set = input_set::<N>(name, last + 1, seed).unwrap_or_default();
    let otg = Otg::<N>::new(0.001);
    let mut traj = Trajectory::idle();
    // How many of `inputs` solve.
    let mut solved = |inputs: &mut dyn Iterator<Item = &Input<N>>| {
        inputs
            .filter(|i| {
                black_box(measured_calculation(
                    black_box(&otg),
                    black_box(i),
                    black_box(&mut traj),
                ))
            })
            .count()
    };
    if !list.is_empty() {
        // The listed inputs only (the profile of a chosen set, e.g. the slowest).
        let ok = solved(&mut list.iter().filter_map(|&k| set.get(k)));
        println!("dofs {N}: {ok} of {} listed inputs solved", list.len());
        return;
    }
    if all {
        // Every input up to `index`: the profile of the whole set.
        let ok = solved(&mut set.iter());
        println!("dofs {N}: {ok} of {} inputs solved", set.len());
        return;
    }
    let input = set[index];
    let ok = black_box(measured_calculation(
        black_box(&otg),
        black_box(&input),
        black_box(&mut traj),
    ));
    println!(
        "dofs {N} input {index}: {}",
        if ok {
            format!("duration {} s", traj.duration())
        } else {
            "error".to_string()
        }
    );
}

const USAGE: &str = "\
usage: instructions [--dofs N] [--index K [--all] | --indices K1,K2,...] [--seed S] [--set NAME]
  --dofs N         DOF count of the set: 1, 3, 6 or 7 (default 1)
  --index K        calculate input K of the set (default 0)
  --all            calculate every input from 0 to K
  --indices K1,..  calculate the listed inputs
  --seed S         take the set of `worst_case --seed S`
  --set NAME       take the manifold or feature set NAME of `worst_case --set NAME`
                   (default fixed)
  -h, --help       print this text";

/// The command line.
struct Options {
    dofs: usize,
    index: usize,
    all: bool,
    list: Vec<usize>,
    seed: u64,
    set: String,
}

/// Reads the command line; `Ok(None)` for `--help`.
fn parse_args() -> Result<Option<Options>, String> {
    let mut opts = Options {
        dofs: 1,
        index: 0,
        all: false,
        list: Vec::new(),
        seed: inputs::SEED,
        set: "fixed".to_string(),
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "-h" | "--help" => return Ok(None),
            "--all" => {
                opts.all = true;
                continue;
            }
            "--dofs" | "--index" | "--indices" | "--seed" | "--set" => {}
            _ => return Err(format!("unknown argument {a:?}")),
        }
        let value = args.next().ok_or_else(|| format!("{a} needs a value"))?;
        let bad = |what: &str| format!("{a}: expected {what}, got {value:?}");
        match a.as_str() {
            "--dofs" => {
                opts.dofs = match value.parse() {
                    Ok(n @ (1 | 3 | 6 | 7)) => n,
                    _ => return Err(bad("1, 3, 6 or 7")),
                };
            }
            "--index" => opts.index = value.parse().map_err(|_| bad("an integer"))?,
            "--seed" => opts.seed = value.parse().map_err(|_| bad("an integer"))?,
            "--set" if known_set(&value) => opts.set = value,
            "--set" => return Err(bad(&set_names())),
            _ => {
                opts.list = value
                    .split(',')
                    .map(|k| k.trim().parse())
                    .collect::<Result<_, _>>()
                    .map_err(|_| bad("integers, comma-separated"))?;
            }
        }
    }
    Ok(Some(opts))
}

fn main() -> ExitCode {
    let Options {
        dofs,
        index,
        all,
        list,
        seed,
        set,
    } = match usage::options_or_exit("instructions", USAGE, parse_args) {
        Ok(opts) => opts,
        Err(code) => return code,
    };
    match dofs {
        1 => run::<1>(index, all, &list, seed, &set),
        3 => run::<3>(index, all, &list, seed, &set),
        6 => run::<6>(index, all, &list, seed, &set),
        _ => run::<7>(index, all, &list, seed, &set),
    }
    // With `--features stats`: the mean and largest iteration counts of the bounded loops.
    for l in otg::stats::LOOPS {
        let (total, runs) = otg::stats::total(l);
        if runs > 0 {
            println!(
                "{l:?}: {runs} runs, mean {:.2}, max {} iterations",
                total as f64 / runs as f64,
                otg::stats::max(l)
            );
        }
    }
    ExitCode::SUCCESS
}
