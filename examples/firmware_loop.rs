//! The call pattern of a firmware control loop: a fixed cycle, one `step` per cycle, the
//! output fed back as the next current state, limits changed at run time, and a rejected
//! setpoint handled by following the last valid trajectory.
//!
//! ```text
//! cargo run --example firmware_loop
//! ```
//!
//! Three axes of a gantry run at 1 kHz (simulated: the "drive" applies the commanded state
//! exactly). Mid-motion the operator lowers the velocity limits (the state is then beyond
//! the new limits, and the generator brings it back inside first), and a corrupted
//! setpoint (NaN) arrives for 5 cycles: the generator rejects it and keeps its trajectory,
//! and the loop steps on with the last setpoint it accepted, so that the axes keep moving
//! along the trajectory they were on (a drive cannot stop dead: commanding the last
//! position again with a non-zero velocity would be a step in the motion). Once a valid
//! setpoint returns, the motion goes on from where it is.
//!
//! The loop checks what a drive would: every commanded state follows from the one before
//! within the jerk limit (no jump in position, velocity or acceleration).

use otg::{Input, Otg, Output, Status};

/// Control cycle [s].
const CYCLE: f64 = 0.001;

/// The state the loop last commanded, per axis: position, velocity, acceleration.
#[derive(Clone, Copy)]
struct Command {
    position: [f64; 3],
    velocity: [f64; 3],
    acceleration: [f64; 3],
}

impl Command {
    fn of(out: &Output<3>) -> Self {
        Self {
            position: out.new_position,
            velocity: out.new_velocity,
            acceleration: out.new_acceleration,
        }
    }

    /// Whether `next`, one cycle later, follows from this state with a jerk of at most
    /// `max_jerk` (per axis, up to rounding): the acceleration moves by at most J·dt, the
    /// velocity and position deviate from the constant-acceleration extrapolation by at
    /// most J·dt²/2 and J·dt³/6.
    fn reaches(&self, next: &Command, max_jerk: &[f64; 3]) -> bool {
        (0..3).all(|i| {
            let (p, v, a, j) = (
                self.position[i],
                self.velocity[i],
                self.acceleration[i],
                max_jerk[i],
            );
            let slack = 1.0 + 1e-6;
            let dp = next.position[i] - (p + v * CYCLE + a * CYCLE * CYCLE / 2.0);
            let dv = next.velocity[i] - (v + a * CYCLE);
            let da = next.acceleration[i] - a;
            dp.abs() <= slack * j * CYCLE.powi(3) / 6.0 + 1e-15 * p.abs().max(1.0)
                && dv.abs() <= slack * j * CYCLE * CYCLE / 2.0 + 1e-15
                && da.abs() <= slack * j * CYCLE + 1e-12
        })
    }
}

fn main() {
    let mut otg = Otg::<3>::new(CYCLE);
    let mut input = Input::<3>::new([0.5, 0.5, 0.2], [2.0, 2.0, 1.0], [20.0, 20.0, 10.0]);
    input.target_position = [0.8, -0.4, 0.1];
    let mut commanded = Command {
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
        let out = match otg.step(&setpoint) {
            Ok(out) => {
                // Accepted: it is the setpoint from now on.
                input = setpoint;
                out
            }
            Err(e) => {
                // Rejected. The generator keeps its trajectory, and `input` is the last
                // accepted setpoint with the state fed back: stepping with it is a cached
                // step along that trajectory (no calculation), so the axes move on as
                // planned instead of stopping dead.
                errors += 1;
                if errors == 1 {
                    println!("        error: {e}; following the last valid trajectory");
                }
                match otg.step(&input) {
                    Ok(out) => out,
                    // (Not reached: a cached step cannot fail, and `input` was accepted
                    // before; a solver failure does not fail a step either, its safety
                    // layer answers and says so in `out.fallback`.)
                    Err(e) => {
                        eprintln!("cycle {cycle}: {e}; quick stop");
                        std::process::exit(1);
                    }
                }
            }
        };
        recalculations += u32::from(out.new_calculation);
        let next = Command::of(&out);
        assert!(
            commanded.reaches(&next, &input.max_jerk),
            "cycle {cycle}: the commanded state jumps"
        );
        commanded = next;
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
