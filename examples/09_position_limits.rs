//! Position limits: a workspace the motion must not leave.
//!
//! Two axes move unsynchronized (`Synchronization::None`). The second has a moving
//! target: it reaches it early and runs on at its target velocity while the first is still
//! moving, past the end of its travel. With `max_position` the calculation finds the
//! fastest trajectory that stays inside: the second axis is synchronized with the first
//! and reaches its target when the first does. An axis whose velocity towards a limit is
//! too high for any stop to stay inside is refused with `Error::PositionLimits`.
//!
//! Run with `cargo run --example 09_position_limits`.

use otg::{Error, Input, Otg, Synchronization};

fn main() -> Result<(), Error> {
    let otg = Otg::<2>::new(0.001);
    let mut input = Input::<2>::new([1.0; 2], [1.0; 2], [1.0; 2]);
    input.target_position = [5.0, 0.5];
    input.target_velocity = [0.0, 0.5];
    input.synchronization = Synchronization::None;

    let free = otg.calculate(&input)?;
    if let Some(p) = free.position_extrema(1) {
        println!(
            "without limits: {:.4} s, axis 1 reaches {:.4}",
            free.duration(),
            p.max
        );
    }

    input.max_position = Some([f64::INFINITY, 1.0]);
    let traj = otg.calculate(&input)?;
    if let Some(p) = traj.position_extrema(1) {
        println!(
            "max_position 1: {:.4} s, axis 1 reaches {:.4}",
            traj.duration(),
            p.max
        );
    }

    // From 1 unit/s towards a limit 0.95 ahead, the hardest stop passes it.
    let mut fast = Input::<1>::new([1.0], [1.0], [1.0]);
    fast.current_velocity = [1.0];
    fast.target_position = [0.2];
    fast.max_position = Some([0.95]);
    match Otg::<1>::new(0.001).calculate(&fast) {
        Err(e) => println!("too fast: {e}"),
        Ok(t) => println!("unexpected: {:.4} s", t.duration()),
    }
    Ok(())
}
