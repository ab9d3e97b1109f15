//! Stack used by `Otg::<6>::step` (a full calculation each call), for measurement under
//! valgrind's massif (`tools/stack_usage.sh`): runs a fresh `step` on each of the first
//! `--count` inputs of the worst-case set (`examples/common/inputs.rs`, 6 DOFs), or on none
//! (`--count 0`, the baseline of the program itself). Alone it prints `size_of::<Otg<6>>()`
//! and how many steps succeeded.

#[path = "common/inputs.rs"]
mod inputs;

use std::hint::black_box;

use otg::Otg;

/// One step, kept out of `main` (inlined, its frame would count in the baseline, which runs
/// no step).
#[inline(never)]
fn measured_step(otg: &mut Otg<6>, input: &otg::Input<6>) -> bool {
    black_box(otg.step(black_box(input))).is_ok()
}

fn main() {
    let mut count = 2000;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--count" => {
                count = args
                    .next()
                    .and_then(|v| v.parse().ok())
                    .unwrap_or_else(|| panic!("--count needs a number"))
            }
            _ => panic!("unknown argument {a:?} (--count N)"),
        }
    }
    let set = inputs::inputs::<6>(count);
    let mut ok = 0;
    for input in &set {
        let mut otg = Otg::<6>::new(0.001);
        ok += usize::from(measured_step(&mut otg, input));
    }
    println!(
        "size_of::<Otg<6>>() = {} bytes; {ok} of {count} steps succeeded",
        std::mem::size_of::<Otg<6>>()
    );
}
