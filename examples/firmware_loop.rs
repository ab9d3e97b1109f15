//! The call pattern of a firmware control loop: a fixed cycle, one `step` per cycle, the
//! output fed back as the next current state, limits changed at run time, and errors
//! handled by holding the last safe state.
//!
//! ```text
//! cargo run --example firmware_loop
//! ```
//!
//! Three axes of a gantry run at 1 kHz (simulated: the "drive" applies the commanded state
//! exactly). Mid-motion the operator lowers the velocity limits (the state is then beyond
//! the new limits, and the generator brings it back inside first), and a corrupted
//! setpoint (NaN) arrives for 5 cycles: the generator rejects it, and the loop holds the
//! last safe state, commanding zero jerk, until a valid setpoint returns.

use otg::{Input, Otg, Status};

/// Control cycle [s].
const CYCLE: f64 = 0.001;

/// The state the loop last commanded: what it holds while the generator reports errors.
#[derive(Clone, Copy)]
struct Command {
    position: [f64; 3],
    velocity: [f64; 3],
    acceleration: [f64; 3],
}

fn main() {
    let mut otg = Otg::<3>::new(CYCLE);
    let mut input = Input::<3>::new([0.5, 0.5, 0.2], [2.0, 2.0, 1.0], [20.0, 20.0, 10.0]);
    input.target_position = [0.8, -0.4, 0.1];
    let mut last_safe = Command {
        position: input.current_position,
        velocity: input.current_velocity,
        acceleration: input.current_acceleration,
    };
    let mut errors = 0;
    let mut recalculations = 0;
    println!("cycle   time[s]   x[m]      y[m]      z[m]      vx[m/s]   event");
    for cycle in 1..=5000_u32 {
        let mut event = "";
        // Run-time limit change (e.g. a speed override from the operator panel).
        if cycle == 600 {
            input.max_velocity = [0.2, 0.2, 0.1];
            event = "velocity limits lowered";
        }
        // A corrupted setpoint for five cycles (e.g. a bad fieldbus frame).
        let mut setpoint = input;
        if (1200..1205).contains(&cycle) {
            setpoint.target_position[1] = f64::NAN;
            event = "corrupted setpoint";
        }
        match otg.step(&setpoint) {
            Ok(out) => {
                recalculations += u32::from(out.new_calculation);
                last_safe = Command {
                    position: out.new_position,
                    velocity: out.new_velocity,
                    acceleration: out.new_acceleration,
                };
                // Feed back: the drive reached the commanded state.
                input.current_position = out.new_position;
                input.current_velocity = out.new_velocity;
                input.current_acceleration = out.new_acceleration;
                if out.status == Status::Finished {
                    println!(
                        "{cycle:5} {:9.3} {:9.5} {:9.5} {:9.5} {:9.5}   finished, synchronized in {:.3} s",
                        f64::from(cycle) * CYCLE,
                        out.new_position[0],
                        out.new_position[1],
                        out.new_position[2],
                        out.new_velocity[0],
                        out.duration
                    );
                    break;
                }
            }
            Err(e) => {
                // Hold the last safe state: command it again (the simulated drive stays on
                // it). The generator keeps its trajectory, so once a valid setpoint returns
                // the motion resumes from exactly that state.
                errors += 1;
                input.current_position = last_safe.position;
                input.current_velocity = last_safe.velocity;
                input.current_acceleration = last_safe.acceleration;
                if errors == 1 {
                    println!("        error: {e}; holding the last safe state");
                }
            }
        }
        if !event.is_empty() || cycle % 250 == 0 {
            println!(
                "{cycle:5} {:9.3} {:9.5} {:9.5} {:9.5} {:9.5}   {event}",
                f64::from(cycle) * CYCLE,
                input.current_position[0],
                input.current_position[1],
                input.current_position[2],
                input.current_velocity[0],
            );
        }
    }
    println!("{errors} cycles rejected, {recalculations} calculations");
    assert_eq!(errors, 5, "the five corrupted setpoints are rejected");
    assert_eq!(input.current_position, input.target_position);
}
