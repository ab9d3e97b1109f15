//! Lower orders: a pick-and-place cell with three axes of different drives. The gantry's
//! X axis is jerk-limited (third order); the belt conveyor under it is
//! acceleration-limited only (`max_jerk = ∞`: the second order, its acceleration
//! switching between the limits at once); the stepper that indexes the tray is
//! velocity-limited only (`max_acceleration = max_jerk = ∞`: the first order, its velocity
//! switching at once). All three are time-synchronized: they arrive together.
//!
//! Run with `cargo run --example 10_lower_orders`.

use otg::{Error, Input, Otg};

fn main() -> Result<(), Error> {
    const INF: f64 = f64::INFINITY;
    let otg = Otg::<3>::new(0.001);
    let mut input = Input::<3>::new([1.0, 0.5, 0.2], [2.0, 1.0, INF], [10.0, INF, INF]);
    input.current_position = [0.0, 0.0, 0.0];
    // The conveyor already runs at 0.3 m/s (its current acceleration is irrelevant: it
    // is replaced, as an infinite jerk would).
    input.current_velocity = [0.0, 0.3, 0.0];
    input.current_acceleration = [0.0, 0.7, 0.0];
    input.target_position = [0.8, 1.2, 0.05];
    // The conveyor keeps running at 0.3 m/s when the gantry arrives over the part.
    input.target_velocity = [0.0, 0.3, 0.0];
    let traj = otg.calculate(&input)?;
    let own = otg.min_durations(&input)?;
    println!(
        "synchronized in {:.6} s (own minima: X {:.6}, conveyor {:.6}, tray {:.6})",
        traj.duration(),
        own[0],
        own[1],
        own[2]
    );
    for k in 0..=8 {
        let t = traj.duration() * k as f64 / 8.0;
        let s = traj.at_time(t);
        println!(
            "t {t:.3}: X {:+.4} ({:+.3} m/s)  conveyor {:+.4} ({:+.3} m/s, {:+.2} m/s²)  tray {:+.4} ({:+.3} m/s)",
            s.position[0],
            s.velocity[0],
            s.position[1],
            s.velocity[1],
            s.acceleration[1],
            s.position[2],
            s.velocity[2],
        );
    }
    Ok(())
}
