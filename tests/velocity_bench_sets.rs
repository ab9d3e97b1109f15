//! The feature sets of the worst-case benchmark (`examples/common/features.rs`, issue 21
//! item 7) are what they claim, at 1, 3, 6 and 7 DOFs: `velocity` all under velocity
//! control, a fifth of the inputs with accelerations beyond their limits, the rest
//! inside; `velocity_mixed` both interfaces from 2 DOFs on; `position_limits` limits that
//! the time-optimal trajectory crosses, and every answer a trajectory inside them or
//! `Error::PositionLimits`; `position_held` the time-optimal trajectory unchanged;
//! `lower_orders` DOFs of all three orders, every input solved onto its target; every
//! set the same from the same seed. `OTG_CASES` sets the inputs per set and DOF count
//! (default 24).

#[path = "../examples/common/features.rs"]
mod features;
#[path = "../examples/common/inputs.rs"]
mod inputs;

use otg::{ControlInterface, Error, Input, Otg, Trajectory};

fn cases() -> usize {
    std::env::var("OTG_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(24)
}

fn set<const N: usize>(name: &str) -> Vec<Input<N>> {
    let set = features::feature_set::<N>(name, cases(), inputs::SEED).unwrap();
    assert_eq!(
        features::feature_set::<N>(name, cases(), inputs::SEED),
        Some(set.clone())
    );
    set
}

/// Whether DOF `i` of `traj` leaves `input`'s position limits (beyond rounding).
fn leaves<const N: usize>(input: &Input<N>, traj: &Trajectory<N>, i: usize) -> bool {
    let e = traj.position_extrema(i).unwrap();
    let lo = input.min_position.map_or(f64::NEG_INFINITY, |m| m[i]);
    let hi = input.max_position.map_or(f64::INFINITY, |m| m[i]);
    let slack = 1e-12 * (1.0 + e.max.abs().max(e.min.abs()));
    e.min < lo - slack || e.max > hi + slack
}

fn free<const N: usize>(input: &Input<N>) -> Input<N> {
    let mut free = *input;
    free.min_position = None;
    free.max_position = None;
    free
}

fn velocity_sets<const N: usize>() {
    let otg = Otg::<N>::new(0.001);
    let mut beyond = 0;
    for (k, input) in set::<N>("velocity").iter().enumerate() {
        assert_eq!(input.control_interface, ControlInterface::Velocity);
        let over = (0..N)
            .filter(|&i| input.current_acceleration[i].abs() > input.max_acceleration[i])
            .count();
        assert!(over == 0 || k % 5 == 4, "{k}: {input:?}");
        beyond += over;
        let traj = otg.calculate(input).unwrap_or_else(|e| panic!("{k}: {e}"));
        let end = traj.at_time(traj.duration());
        assert_eq!(end.velocity, input.target_velocity, "{k}");
    }
    assert!(cases() < 5 || beyond > 0);
    for (k, input) in set::<N>("velocity_mixed").iter().enumerate() {
        let modes = input.per_dof_control_interface.unwrap();
        let velocity = modes
            .iter()
            .filter(|&&m| m == ControlInterface::Velocity)
            .count();
        assert!(velocity >= 1 && (N == 1 || velocity < N), "{k}: {modes:?}");
        otg.calculate(input)
            .unwrap_or_else(|e| panic!("{k}: {e} for {input:?}"));
    }
}

fn position_sets<const N: usize>() {
    let otg = Otg::<N>::new(0.001);
    for (k, input) in set::<N>("position_limits").iter().enumerate() {
        let free_traj = otg.calculate(&free(input)).unwrap();
        assert!(
            (0..N).any(|i| leaves(input, &free_traj, i)),
            "{k}: not crossed: {input:?}"
        );
        match otg.calculate(input) {
            Ok(traj) => {
                assert!((0..N).all(|i| !leaves(input, &traj, i)), "{k}");
                assert!(traj.duration() > free_traj.duration(), "{k}");
            }
            Err(Error::PositionLimits { .. }) => {}
            Err(e) => panic!("{k}: {e} for {input:?}"),
        }
    }
    for (k, input) in set::<N>("position_held").iter().enumerate() {
        let free_traj = otg.calculate(&free(input)).unwrap();
        let traj = otg.calculate(input).unwrap();
        assert_eq!(
            traj.duration().to_bits(),
            free_traj.duration().to_bits(),
            "{k}"
        );
    }
}

/// On a thread with a large stack: the position limits' search in an unoptimized build
/// needs more than a test thread's 2 MiB.
fn on_large_stack(f: fn()) {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(f)
        .unwrap()
        .join()
        .unwrap_or_else(|e| std::panic::resume_unwind(e));
}

#[test]
fn velocity_sets_are_as_claimed() {
    velocity_sets::<1>();
    velocity_sets::<3>();
    velocity_sets::<6>();
    velocity_sets::<7>();
}

#[test]
fn position_sets_are_as_claimed() {
    on_large_stack(|| {
        position_sets::<1>();
        position_sets::<3>();
        position_sets::<6>();
        position_sets::<7>();
    });
}

fn lower_sets<const N: usize>() {
    let otg = Otg::<N>::new(0.001);
    let mut seen = [false; 4];
    for input in set::<N>("lower_orders") {
        for i in 0..N {
            seen[usize::from(features::order(&input, i))] = true;
        }
        let traj = otg.calculate(&input).unwrap();
        let end = traj.at_time(traj.duration());
        for i in 0..N {
            let scale = 1.0 + input.target_position[i].abs() + input.current_position[i].abs();
            assert!(
                (end.position[i] - input.target_position[i]).abs() <= 1e-9 * scale,
                "{input:?}"
            );
            assert_eq!(end.velocity[i], input.target_velocity[i], "{input:?}");
        }
    }
    assert!(N < 3 || (seen[1] && seen[2] && seen[3]), "{seen:?}");
}

#[test]
fn lower_order_sets_are_as_claimed() {
    lower_sets::<1>();
    lower_sets::<3>();
    lower_sets::<6>();
    lower_sets::<7>();
}
