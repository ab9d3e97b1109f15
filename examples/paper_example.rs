//! The example of Kröger, "On-line trajectory generation: nonconstant motion constraints"
//! (ICRA 2012), eq. 13: a state beyond both its velocity and acceleration limits. The
//! upstream X.001–X.009 tree guides it back inside with four intermediate segments
//! (NegLin, NegLin, PosLinHld), then the basic profile `PosTrapZeroNegTrap` reaches the
//! target. Run with `cargo run --example paper_example`.

use otg::{Input, Otg};

fn main() -> Result<(), otg::Error> {
    // Units: mm, mm/s, mm/s², mm/s³.
    let mut input = Input::<1>::new([300.0], [300.0], [900.0]);
    input.current_position = [-100.0];
    input.current_velocity = [-270.0];
    input.current_acceleration = [-450.0];
    input.target_position = [300.0];
    input.target_velocity = [-100.0];
    input.target_acceleration = [0.0];

    let traj = Otg::<1>::new(0.001).calculate(&input)?;
    let prof = &traj.profiles()[0];
    let names: Vec<&str> = prof.intermediate().iter().map(|p| p.as_str()).collect();
    println!("intermediate pieces: {}", names.join(" → "));
    println!("main profile:        {}", prof.kind());
    println!("duration:            {:.9} s", traj.duration());
    println!();
    println!(
        "{:>3} {:>10} {:>10} {:>12} {:>12} {:>12}",
        "seg", "t [s]", "jerk", "p [mm]", "v [mm/s]", "a [mm/s²]"
    );
    let mut t = 0.0;
    for (k, s) in prof.segments().iter().enumerate() {
        println!(
            "{:>3} {:>10.6} {:>10.1} {:>12.4} {:>12.4} {:>12.4}",
            k + 1,
            t,
            s.jerk,
            s.position,
            s.velocity,
            s.acceleration
        );
        t += s.duration;
    }
    let end = prof.end_state();
    println!(
        "end {:>10.6} {:>10} {:>12.4} {:>12.4} {:>12.4}",
        t, "", end.position, end.velocity, end.acceleration
    );
    Ok(())
}
