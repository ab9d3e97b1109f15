//! The example of Kröger, "On-line trajectory generation: nonconstant motion constraints"
//! (ICRA 2012), eq. 13: a state beyond both its velocity and acceleration limits. The
//! upstream X.001–X.009 tree guides it back inside with intermediate pieces, then a basic
//! profile reaches the target; the program prints both as the calculation found them
//! (three pieces, NegLin, NegLin and PosLinHld, of four segments, then
//! `PosTrapZeroNegTrap`), and every segment with the piece it belongs to. Run with
//! `cargo run --example paper_example`.

use otg::{Input, Intermediate, Otg};

/// The number of segments of an intermediate piece (see [`Intermediate`]: a ramp, a hold).
fn segments_of(piece: Intermediate) -> usize {
    match piece {
        Intermediate::NegLin | Intermediate::PosLin => 1,
        Intermediate::PosLinNegLin | Intermediate::PosLinHld => 2,
        // PosLinHldNegLin, and any piece a later version adds (at most ramp, hold, ramp).
        _ => 3,
    }
}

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
    let pieces = prof.intermediate();
    // The piece each segment belongs to: the pieces' segments first, then the profile's.
    let mut owner: Vec<&str> = pieces
        .iter()
        .flat_map(|p| std::iter::repeat_n(p.as_str(), segments_of(*p)))
        .collect();
    let n_intermediate = owner.len();
    let main = prof.kind();
    owner.resize(prof.segments().len(), main.as_str());
    let names: Vec<&str> = pieces.iter().map(|p| p.as_str()).collect();
    println!(
        "intermediate: {} pieces of {n_intermediate} segments: {}",
        pieces.len(),
        names.join(" → ")
    );
    println!(
        "main profile: {main}, {} segments",
        prof.segments().len() - n_intermediate
    );
    println!("duration:     {:.9} s", traj.duration());
    println!();
    println!(
        "{:>3} {:>10} {:>10} {:>12} {:>12} {:>12}   piece",
        "seg", "t [s]", "jerk", "p [mm]", "v [mm/s]", "a [mm/s²]"
    );
    let mut t = 0.0;
    for (k, (s, piece)) in prof.segments().iter().zip(&owner).enumerate() {
        println!(
            "{:>3} {:>10.6} {:>10.1} {:>12.4} {:>12.4} {:>12.4}   {piece}",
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
