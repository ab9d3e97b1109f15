//! A firmware image for a Cortex-M4F/M7F (`thumbv7em-none-eabihf`) that uses `otg` the way a
//! controller does: one `Otg::step` per cycle for six DOFs, the output fed back, the limits
//! changed at run time, and `Otg::calculate` plus `Trajectory::at_time` for a look ahead,
//! with the trajectory's queries (extrema, first time at a position) and `Input::validate`.
//!
//! Its purpose is the proof that those calls cannot panic: the panic handler calls a
//! function that exists nowhere, so the image links only if the optimizer has removed
//! every path to a panic from the code that is reachable from `main`. All inputs pass
//! through `black_box`, so nothing is folded away at compile time. `.ci/run` builds it in
//! release and reports the flash size.
#![no_std]
#![no_main]

use core::hint::black_box;
use core::panic::PanicInfo;

use cortex_m_rt::entry;
use otg::{Input, Otg};

/// The precision linked: `f64`, or `f32` with the feature `f32`.
#[cfg(not(feature = "f32"))]
type F = f64;
#[cfg(feature = "f32")]
type F = f32;

unsafe extern "C" {
    /// Not defined anywhere: a reachable panic makes the link fail with this name.
    fn otg_firmware_panic_path_is_reachable() -> !;
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    // SAFETY: never linked; the call only names the symbol whose absence fails the link.
    unsafe { otg_firmware_panic_path_is_reachable() }
}

#[entry]
fn main() -> ! {
    let mut otg = Otg::<6, F>::new(black_box(0.001));
    let mut input = Input::<6, F>::new(
        black_box([1.0, 1.5, 2.0, 1.0, 3.0, 2.5]),
        black_box([2.0, 3.0, 4.0, 2.0, 5.0, 4.0]),
        black_box([10.0, 20.0, 30.0, 10.0, 40.0, 30.0]),
    );
    input.target_position = black_box([0.5, -0.3, 1.2, 0.0, 2.0, -1.0]);
    input.target_velocity = black_box([0.0, 0.1, 0.0, -0.2, 0.0, 0.3]);
    input.current_acceleration = black_box([0.0, 4.0, 0.0, 0.0, -1.0, 0.0]);
    input.synchronization = black_box(input.synchronization);
    input.per_dof_synchronization = black_box(input.per_dof_synchronization);
    // Velocity control, per DOF or for all, reachable from the step (the link check).
    input.control_interface = black_box(input.control_interface);
    input.per_dof_control_interface = black_box(input.per_dof_control_interface);
    let mut cycle: u32 = 0;
    loop {
        // Limits change at run time.
        if cycle % 1000 == 999 {
            input.max_velocity = black_box(input.max_velocity);
        }
        match otg.step(&input) {
            Ok(out) => {
                input.current_position = out.new_position;
                input.current_velocity = out.new_velocity;
                input.current_acceleration = out.new_acceleration;
                black_box(&out);
            }
            // Hold the last safe state: keep the input as it is.
            Err(e) => {
                black_box(e);
            }
        }
        // A look ahead on the whole trajectory.
        if let Ok(traj) = otg.calculate(black_box(&input)) {
            black_box(traj.at_time(black_box(0.5) * traj.duration()));
            let dof = black_box(2);
            black_box(traj.position_extrema(dof));
            black_box(traj.velocity_extrema(dof));
            black_box(traj.acceleration_extrema(dof));
            black_box(traj.first_time_at_position(dof, black_box(0.7)));
        }
        // The same with position limits (the search for a trajectory inside them).
        let mut limited = input;
        limited.min_position = black_box(Some([-2.0; 6]));
        limited.max_position = black_box(Some([2.5; 6]));
        if let Ok(traj) = otg.calculate(black_box(&limited)) {
            black_box(traj.duration());
        }
        if black_box(&input).validate().is_err() {
            black_box(cycle);
        }
        cycle = cycle.wrapping_add(1);
    }
}
