//! The jog of `examples/c/jog.c` as an `otg::Input<3>`: its setup and its setpoint at each
//! cycle, shared by `ffi/examples/jog.rs` (the Rust twin of the C program) and the ffi tests (the same
//! run through the C ABI, bit for bit).

use otg::{ControlInterface, Input, Synchronization};

/// Control cycle [s].
pub const CYCLE: f64 = 0.001;

/// Cycles at most.
pub const CYCLES: u32 = 5000;

/// The cycle at which x is sent home (under position control again).
pub const HOME: u32 = 3000;

/// Three axes at rest at 0: x jogs by velocity on its own time (+0.25 m/s), y and z move
/// to 0.3 and 0.1 m by position inside position limits (x has none).
pub fn setup() -> Input<3> {
    let mut input = Input::<3>::new([0.5, 0.5, 0.2], [2.0, 2.0, 1.0], [20.0, 20.0, 10.0]);
    input.target_position = [0.0, 0.3, 0.1];
    input.per_dof_control_interface = Some([
        ControlInterface::Velocity,
        ControlInterface::Position,
        ControlInterface::Position,
    ]);
    input.per_dof_synchronization = Some([
        Synchronization::None,
        Synchronization::Time,
        Synchronization::Time,
    ]);
    input.target_velocity[0] = 0.25;
    input.min_position = Some([f64::NEG_INFINITY, -0.5, -0.05]);
    input.max_position = Some([f64::INFINITY, 0.5, 0.2]);
    input
}

/// The operator's command at `cycle`, applied to `input`; the event's name, or "".
pub fn command(cycle: u32, input: &mut Input<3>) -> &'static str {
    match cycle {
        1000 | 2500 => {
            input.target_velocity[0] = 0.0;
            "jog released"
        }
        1500 => {
            input.target_velocity[0] = -0.1;
            "jog-"
        }
        HOME => {
            input.per_dof_control_interface = Some([ControlInterface::Position; 3]);
            input.per_dof_synchronization = Some([Synchronization::Time; 3]);
            input.target_position[0] = 0.0;
            "home"
        }
        _ => "",
    }
}
