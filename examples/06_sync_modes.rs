//! Synchronization modes: three axes, the same motion under `Time`, `TimeIfNecessary` and a
//! per-DOF array that leaves the third axis unsynchronized.
//!
//! Axis 0 goes to a target at rest, axis 1 (the slowest) too, axis 2 must pass its target
//! at 0.1 m/s. Under `Time` all three arrive together; under `TimeIfNecessary` axis 0
//! arrives on its own minimum time and waits, while axis 2, whose target moves, still
//! arrives with axis 1; with axis 2 in `None` it runs its own minimum time instead.
//!
//! Run with `cargo run --example 06_sync_modes`.

use otg::{Error, Input, Otg, Synchronization};

fn main() -> Result<(), Error> {
    let mut input = Input::<3>::new([1.0; 3], [1.0; 3], [1.0; 3]);
    input.target_position = [1.0, 3.0, 0.5];
    input.target_velocity = [0.0, 0.0, 0.1];
    let otg = Otg::<3>::new(0.001);

    let per_dof = [
        Synchronization::Time,
        Synchronization::Time,
        Synchronization::None,
    ];
    for (name, sync, modes) in [
        ("Time", Synchronization::Time, None),
        ("TimeIfNecessary", Synchronization::TimeIfNecessary, None),
        (
            "per DOF [Time, Time, None]",
            Synchronization::Time,
            Some(per_dof),
        ),
    ] {
        input.synchronization = sync;
        input.per_dof_synchronization = modes;
        let traj = otg.calculate(&input)?;
        let ends: Vec<String> = (0..3)
            .map(|i| format!("{:.4}", traj.dof_duration(i).unwrap_or(f64::NAN)))
            .collect();
        println!(
            "{name:28} duration {:.4} s, each axis arrives at [{}] s",
            traj.duration(),
            ends.join(", ")
        );
    }
    Ok(())
}
