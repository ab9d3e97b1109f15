//! Phase synchronization led by a DOF that brakes first (its state bound to overshoot the
//! velocity limit, or beyond a limit): the leading DOF keeps its own profile, with the
//! brake's intermediate pieces, as with time synchronization.

mod common;

use otg::{Input, Otg, Synchronization};

/// A state inside the limits whose braking velocity overshoots the velocity limit, so the
/// X.001–X.009 tree puts two pieces first; found by the campaign (`tests/campaign.rs`,
/// seed 1, case 502), where the phase-synchronized copy lost them.
fn braking_input(sync: Synchronization) -> Input<1> {
    let mut input = Input::<1>::new(
        [0.3575657822654668],
        [2.1278007164826307],
        [0.4278928664270252],
    );
    input.current_position = [0.017730821437763507];
    input.current_velocity = [0.09234724034928055];
    input.current_acceleration = [0.6737510582703765];
    input.target_position = [1.8219745904511282];
    input.target_velocity = [-0.3570515355204073];
    input.target_acceleration = [-0.4731546032153429];
    input.synchronization = sync;
    input
}

#[test]
fn the_leading_dof_keeps_its_brake() {
    let otg = Otg::<1>::new(0.001);
    let time = otg
        .calculate(&braking_input(Synchronization::Time))
        .unwrap();
    let input = braking_input(Synchronization::Phase);
    let phase = otg.calculate(&input).unwrap();
    assert!(!time.profiles()[0].intermediate().is_empty());
    assert_eq!(
        phase.profiles()[0].intermediate(),
        time.profiles()[0].intermediate()
    );
    assert_eq!(phase.duration(), time.duration());
    assert!(phase.phase_synchronized());
    common::check_trajectory(&input, &phase).unwrap();
}

#[test]
fn a_braking_lead_with_followers() {
    // Three collinear DOFs (the second and third a half and a quarter of the first), the
    // first braking: every copy is checked inside its limits, or the motion falls back to
    // time synchronization; either way each DOF is valid.
    let base = braking_input(Synchronization::Phase);
    let mut input = Input::<3>::new(
        [0.3575657822654668; 3],
        [2.1278007164826307; 3],
        [0.4278928664270252; 3],
    );
    for (i, k) in [1.0, 0.5, 0.25].into_iter().enumerate() {
        input.current_position[i] = k * base.current_position[0];
        input.current_velocity[i] = k * base.current_velocity[0];
        input.current_acceleration[i] = k * base.current_acceleration[0];
        input.target_position[i] = k * base.target_position[0];
        input.target_velocity[i] = k * base.target_velocity[0];
        input.target_acceleration[i] = k * base.target_acceleration[0];
    }
    input.synchronization = Synchronization::Phase;
    let traj = Otg::<3>::new(0.001).calculate(&input).unwrap();
    common::check_trajectory(&input, &traj).unwrap();
    assert!(!traj.profiles()[0].intermediate().is_empty());
}
