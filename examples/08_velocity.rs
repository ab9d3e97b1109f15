//! Velocity control: jogging a two-axis table with a joystick. The X axis follows the
//! stick's velocity command (`ControlInterface::Velocity`: target velocity and
//! acceleration, position free), the Z axis holds a position (`per_dof_control_interface`);
//! both are jerk-limited and time-optimal, and a new command is taken every cycle from
//! whatever state the axis is in, even an acceleration beyond its limit after the limit
//! was lowered.
//!
//! Run with `cargo run --example 08_velocity`.

use otg::{ControlInterface, Error, Input, Otg, Status, Synchronization};

fn main() -> Result<(), Error> {
    let mut otg = Otg::<2>::new(0.01);
    let mut input = Input::<2>::new([1.0, 0.5], [2.0, 1.0], [10.0, 5.0]);
    input.per_dof_control_interface =
        Some([ControlInterface::Velocity, ControlInterface::Position]);
    input.target_position = [0.0, 0.2]; // X: unused
    // Each axis on its own time: the jog does not wait for Z (synchronized, X would take
    // Z's duration, as every synchronized DOF does).
    input.synchronization = Synchronization::None;
    // The stick: forward, then back, then released.
    let commands = [(0.0, 0.8), (1.0, -0.5), (2.0, 0.0)];
    let mut t = 0.0;
    for &(from, v) in &commands {
        input.target_velocity[0] = v;
        if from == 1.0 {
            // The acceleration limit lowered mid-motion: braked back to it at full jerk.
            input.max_acceleration[0] = 1.0;
        }
        while t < from + 1.0 {
            let out = otg.step(&input)?;
            input.set_current_from(&out);
            t += 0.01;
            if out.status == Status::Finished && from == 2.0 {
                break;
            }
        }
        println!(
            "t {t:.2} s: x {:+.4} (v {:+.4}, a {:+.4}), z {:+.4}",
            input.current_position[0],
            input.current_velocity[0],
            input.current_acceleration[0],
            input.current_position[1],
        );
    }
    let traj = otg.calculate(&input)?;
    println!("at rest in {:.4} s", traj.duration());
    Ok(())
}
