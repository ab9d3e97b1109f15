//! Stack used by `otg_step` of the C ABI (a full calculation per call, behind it `Otg<8>`
//! with DOFs 6 and 7 disabled), for measurement under valgrind's massif
//! (`tools/stack_usage.sh`): runs a fresh generator's first `otg_step` on each of the
//! first `--count` inputs of the worst-case set (`examples/common/inputs.rs`, 6 DOFs) and
//! the first quarter as many of each feature set (`examples/common/features.rs`: velocity
//! control, position limits crossed and held), or on none (`--count 0`, the baseline of
//! the program itself). The generator lives on the heap, as a C firmware's `static` lies
//! outside the stack. Alone it prints how many steps succeeded.

#[path = "../../examples/common/features.rs"]
mod features;
#[path = "../../examples/common/inputs.rs"]
mod inputs;

use std::hint::black_box;

use otg::ControlInterface;
use otg_ffi::OtgStatus::OTG_OK;
use otg_ffi::{
    OTG_CONTROL_POSITION, OTG_CONTROL_VELOCITY, OtgGenerator, OtgInput, OtgOutput, otg_init,
    otg_input_init, otg_step,
};

/// One step, kept out of `main` (inlined, its frame would count in the baseline, which runs
/// no step).
#[inline(never)]
fn measured_step(g: &mut OtgGenerator, input: &OtgInput, out: &mut OtgOutput) -> bool {
    // SAFETY: every pointer is to a live value of its type, not shared.
    let code = unsafe { otg_step(g, black_box(input), out) };
    black_box(code) as i32 >= 0
}

/// The C input of a 6-DOF input of the set.
fn c_input(input: &otg::Input<6>) -> OtgInput {
    // SAFETY: plain numbers and flags: all zero is an `OtgInput`.
    let mut c: OtgInput = unsafe { std::mem::zeroed() };
    // SAFETY: a live `OtgInput`.
    assert_eq!(unsafe { otg_input_init(&mut c, 6) }, OTG_OK);
    c.current_position[..6].copy_from_slice(&input.current_position);
    c.current_velocity[..6].copy_from_slice(&input.current_velocity);
    c.current_acceleration[..6].copy_from_slice(&input.current_acceleration);
    c.target_position[..6].copy_from_slice(&input.target_position);
    c.target_velocity[..6].copy_from_slice(&input.target_velocity);
    c.target_acceleration[..6].copy_from_slice(&input.target_acceleration);
    c.max_velocity[..6].copy_from_slice(&input.max_velocity);
    c.max_acceleration[..6].copy_from_slice(&input.max_acceleration);
    c.max_jerk[..6].copy_from_slice(&input.max_jerk);
    let code = |m: ControlInterface| {
        if m == ControlInterface::Velocity {
            OTG_CONTROL_VELOCITY
        } else {
            OTG_CONTROL_POSITION
        }
    };
    c.control_interface = code(input.control_interface);
    if let Some(m) = input.per_dof_control_interface {
        c.has_per_dof_control_interface = 1;
        for (c, &m) in c.per_dof_control_interface.iter_mut().zip(&m) {
            *c = code(m);
        }
    }
    if let Some(m) = input.min_position {
        c.has_min_position = 1;
        c.min_position[..6].copy_from_slice(&m);
    }
    if let Some(m) = input.max_position {
        c.has_max_position = 1;
        c.max_position[..6].copy_from_slice(&m);
    }
    c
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
    let mut set = inputs::inputs::<6>(count);
    for name in features::SETS {
        set.extend(features::feature_set::<6>(name, count / 4, inputs::SEED).unwrap_or_default());
    }
    let set: Vec<OtgInput> = set.iter().map(c_input).collect();
    // SAFETY: all zero is valid storage (not yet a generator); `otg_init` sets it up.
    let mut g: Box<OtgGenerator> = Box::new(unsafe { std::mem::zeroed() });
    // SAFETY: as in `measured_step`.
    let mut out: Box<OtgOutput> = Box::new(unsafe { std::mem::zeroed() });
    let mut ok = 0;
    for input in &set {
        // SAFETY: a live generator.
        assert_eq!(unsafe { otg_init(&mut *g, 6, 0.001) }, OTG_OK);
        ok += usize::from(measured_step(&mut g, input, &mut out));
    }
    println!("otg_step: {ok} of {} steps succeeded", set.len());
}
