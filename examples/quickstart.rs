//! Quickstart: one axis, driven in closed loop at 1 kHz.
//!
//! The axis starts while it is moving and accelerating, and must arrive at its target with a
//! given velocity and acceleration (a Type V motion in Kröger's terms). The trajectory is
//! first calculated offline to plan the printout; then every control cycle calls
//! [`Otg::step`] and feeds the state it returned back as the current state, as a controller
//! that follows the trajectory exactly would. The generator caches the trajectory, so only
//! the first cycle runs the solver.
//!
//! Run with `cargo run --example quickstart`.

use otg::{Error, Input, Otg, Status};

/// Control cycle [s].
const CYCLE: f64 = 0.001;

/// About how many rows the table has (the last cycle is always printed).
const ROWS: f64 = 25.0;

/// Bound on the control loop: it ends even if the motion never reported `Finished`.
const MAX_CYCLES: u64 = 1_000_000;

fn main() -> Result<(), Error> {
    // Limits: |v| <= 1 m/s, |a| <= 2 m/s², |j| <= 10 m/s³.
    let mut input = Input::<1>::new([1.0], [2.0], [10.0]);
    input.current_position = [0.0];
    input.current_velocity = [0.4];
    input.current_acceleration = [-1.0];
    input.target_position = [1.5];
    input.target_velocity = [0.3];
    input.target_acceleration = [-0.5];

    let mut otg = Otg::<1>::new(CYCLE);

    // Offline: the whole trajectory at once (the generator is not changed).
    let traj = otg.calculate(&input)?;
    let every = ((traj.duration() / CYCLE / ROWS).ceil() as u64).max(1);

    let s = traj.at_time(0.0);
    println!(
        "{:>7} {:>10} {:>10} {:>10} {:>8}",
        "t [s]", "p [m]", "v [m/s]", "a [m/s²]", "j [m/s³]"
    );
    println!(
        "{:7.3} {:10.5} {:10.5} {:10.5} {:8.2}",
        0.0, s.position[0], s.velocity[0], s.acceleration[0], s.jerk[0]
    );

    // On line: one step per control cycle.
    let mut finished = false;
    for cycle in 1..=MAX_CYCLES {
        let out = otg.step(&input)?;
        // Closed loop: the new state is the next cycle's current state.
        input.current_position = out.new_position;
        input.current_velocity = out.new_velocity;
        input.current_acceleration = out.new_acceleration;

        finished = out.status == Status::Finished;
        if cycle % every == 0 || finished {
            println!(
                "{:7.3} {:10.5} {:10.5} {:10.5} {:8.2}",
                out.time,
                out.new_position[0],
                out.new_velocity[0],
                out.new_acceleration[0],
                out.new_jerk[0]
            );
        }
        if finished {
            break;
        }
    }
    if !finished {
        println!("not finished after {MAX_CYCLES} cycles");
    }

    for (i, prof) in traj.profiles().iter().enumerate() {
        let end = prof.end_state();
        println!(
            "dof {i}: {} ({} segments), ends at p = {}, v = {}, a = {}",
            prof.kind(),
            prof.segments().len(),
            end.position,
            end.velocity,
            end.acceleration
        );
    }
    println!("duration: {:.6} s", traj.duration());
    // The state printed for the last cycle lies up to one cycle past the end: a moving
    // target is carried on at its velocity and acceleration.
    Ok(())
}
