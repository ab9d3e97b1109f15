//! Queries on a trajectory: where an axis turns (its position extrema), its largest speed
//! and acceleration, and when it first passes a position, exactly from the segments.
//!
//! The axis starts beyond its velocity limit, moving away from its target: the brake
//! first brings it back inside the limits, so it overshoots before it turns back. A
//! controller checks such a look ahead against its workspace before it commits.
//!
//! Run with `cargo run --example 07_queries`.

use otg::{Error, Input, Otg};

fn main() -> Result<(), Error> {
    let mut input = Input::<1>::new([1.0], [2.0], [5.0]);
    input.current_position = [0.2];
    input.current_velocity = [-1.5]; // beyond |v| <= 1
    input.target_position = [1.0];
    input.validate()?;
    let traj = Otg::<1>::new(0.001).calculate(&input)?;
    println!("duration {:.4} s", traj.duration());

    if let (Some(p), Some(v), Some(a)) = (
        traj.position_extrema(0),
        traj.velocity_extrema(0),
        traj.acceleration_extrema(0),
    ) {
        println!(
            "position     min {:+.4} at {:.4} s, max {:+.4} at {:.4} s",
            p.min, p.t_min, p.max, p.t_max
        );
        println!(
            "velocity     min {:+.4} at {:.4} s, max {:+.4} at {:.4} s",
            v.min, v.t_min, v.max, v.t_max
        );
        println!(
            "acceleration min {:+.4} at {:.4} s, max {:+.4} at {:.4} s",
            a.min, a.t_min, a.max, a.t_max
        );
    }
    for x in [0.0, 0.5, 2.0] {
        match traj.first_time_at_position(0, x) {
            Some(t) => println!("first at {x:+.1} at {t:.4} s"),
            None => println!("never at {x:+.1}"),
        }
    }
    Ok(())
}
