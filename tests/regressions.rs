//! Hard cases, kept as regressions: the cases of the issue (one Ruckig fails, a DOF with
//! large limits, near-rest states), tiny displacements, huge durations, limits spanning six
//! orders of magnitude, states and targets exactly on the limits, and the failures that
//! `tests/properties.rs` and `tests/step_through.rs` found. The single-DOF cases are in
//! `tests/data/regressions_1dof.csv` with Ruckig 0.19.4's duration (or a closed-form one)
//! where it is known; every trajectory must be valid, and equal that duration within 1e-9.

mod common;

use otg::{Input, Otg, ProfileKind};

const DATA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/regressions_1dof.csv"
);

#[test]
fn regressions_1dof() {
    let cases = common::read_reference(DATA);
    assert!(cases.len() >= 60, "{} cases", cases.len());
    let otg = Otg::<1>::new(0.001);
    let mut failures = Vec::new();
    for c in &cases {
        let id = format!("case {} ({})", c.id, c.kind);
        let traj = match otg.calculate(&c.input) {
            Ok(t) => t,
            Err(e) => {
                failures.push(format!("{id}: error {e:?} for {:?}", c.input));
                continue;
            }
        };
        if let Err(e) = common::check_trajectory(&c.input, &traj) {
            failures.push(format!("{id}: invalid: {e} for {:?}", c.input));
            continue;
        }
        let ours = traj.duration();
        if !(ours.is_finite() && ours >= 0.0) {
            failures.push(format!("{id}: duration {ours}"));
            continue;
        }
        if c.kind.starts_with("at_target") {
            // Already there: no motion, whatever the velocity.
            if ours != 0.0 || traj.profiles()[0].kind() != ProfileKind::Idle {
                failures.push(format!(
                    "{id}: duration {ours} ({}) instead of 0",
                    traj.profiles()[0].kind()
                ));
            }
            continue;
        }
        if let Some(d) = c.duration {
            let rel = (ours - d).abs() / d;
            // States found by replanning sit within rounding of a limit or a braking
            // boundary; Ruckig's duration from them is not the optimum (several are longer
            // than the remaining time of the trajectory they came from), so there ours must
            // only be valid and not slower.
            let replan = c.kind.starts_with("found_replan");
            if replan && ours <= d * (1.0 + 1e-9) {
                continue;
            }
            if rel.is_nan() || rel > 1e-9 {
                failures.push(format!(
                    "{id}: duration {ours:?} vs reference {d:?} (rel {rel:e}, {}) for {:?}",
                    traj.profiles()[0].kind(),
                    c.input
                ));
            }
        }
    }
    for f in &failures {
        println!("{f}");
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

/// The near-rest case of the issue as the three-DOF input it came in, unsynchronized: each
/// DOF as alone (see the CSV), and the duration the largest; then in full form, time- and
/// phase-synchronized.
#[test]
fn near_rest_three_dofs() {
    let mut input = Input::<3>::new([5.0; 3], [10.0; 3], [150.0; 3]);
    input.current_position = [
        -0.04895883258572608,
        0.1992637939208025,
        -0.2914660630142018,
    ];
    input.current_velocity = [
        1.425883388427091e-14,
        -9.520201039439915e-20,
        -9.656571194417352e-20,
    ];
    input.current_acceleration = [-2.370282711878416e-12, 0.0, 3.469446951953614e-18];
    input.target_position = [
        -0.04895883258572691,
        0.1992637939208025,
        -0.2914660630142018,
    ];
    input.synchronization = otg::Synchronization::None;
    let otg = Otg::<3>::new(0.001);
    let traj = otg.calculate(&input).unwrap_or_else(|e| panic!("{e}"));
    common::check_trajectory(&input, &traj).unwrap_or_else(|e| panic!("{e}"));
    // Each DOF alone: dof 0 the exact optimum (Ruckig's 1.58e-14 s ends 120 ulp short of
    // the target), dofs 1 and 2 Ruckig 0.19.4, which only stops the velocity: the position
    // then moves ~1e-30, below an ulp (see the CSV).
    let reference = [
        5.621476126063222e-06,
        5.0385715011141575e-11,
        5.07453017480159e-11,
    ];
    let mut failures = Vec::new();
    for (i, r) in reference.iter().enumerate() {
        let d = traj.dof_duration(i).unwrap();
        if (d - r).abs() > 1e-9 * r {
            failures.push(format!(
                "dof {i}: {d:?} vs reference {r:?} ({})",
                traj.profiles()[i].kind()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(
        traj.duration(),
        (0..3)
            .map(|i| traj.dof_duration(i).unwrap())
            .fold(0.0, f64::max)
    );
    // In closed loop: finished in the first cycle, on the target.
    let mut step = Otg::<3>::new(0.001);
    let out = step.step(&input).unwrap();
    assert_eq!(out.status, otg::Status::Finished);
    assert_eq!(out.new_position, input.target_position);
    assert_eq!(out.new_velocity, [0.0; 3]);
    // Full form: synchronized to dof 0, the slowest; every DOF ends at that instant.
    for sync in [otg::Synchronization::Time, otg::Synchronization::Phase] {
        input.synchronization = sync;
        let traj = otg.calculate(&input).unwrap_or_else(|e| panic!("{e}"));
        common::check_trajectory(&input, &traj).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(traj.limiting_dof(), Some(0));
        let t = traj.duration();
        assert!((t - reference[0]).abs() <= 1e-9 * reference[0], "{t}");
        for i in 0..3 {
            let d = traj.dof_duration(i).unwrap();
            assert!((d - t).abs() <= 1e-12 * t, "dof {i}: {d} vs {t} ({sync:?})");
        }
        let out = Otg::<3>::new(0.001).step(&input).unwrap();
        assert_eq!(out.status, otg::Status::Finished);
        assert_eq!(out.new_position, input.target_position);
    }
}

/// Replanning from the start of the last segment of a motion to a moving target (found by
/// `tests/step_through.rs`): from rest at 0 to v = vmax = 100 at position 0, the motion
/// goes back and returns in 24142 s and ends with a 0.01 s ramp of the acceleration to
/// zero. Replanned from the state where that ramp starts (as `at_time` gives it, rounded),
/// the remaining 0.01 s profile ends within ~1e-16 of the target; the crate (and Ruckig)
/// instead return a 40000 s detour: the rounded state lies a rounding error "ahead" of the
/// target, which is exactly unreachable from there without coming round again.
#[test]
fn replanning_at_the_last_segment_of_a_moving_target() {
    let mut input = Input::<1>::new([100.0], [0.01], [1.0]);
    input.target_velocity = [100.0];
    let otg = Otg::<1>::new(0.001);
    let traj = otg.calculate(&input).unwrap();
    common::check_trajectory(&input, &traj).unwrap();
    let full = traj.duration();
    let segs = traj.profiles()[0].segments();
    let last = segs.last().unwrap().duration;
    let t: f64 = segs[..segs.len() - 1].iter().map(|s| s.duration).sum();
    let s = traj.at_time(t);
    let mut again = input;
    again.current_position = s.position;
    again.current_velocity = s.velocity;
    again.current_acceleration = s.acceleration;
    let rest = otg.calculate(&again).unwrap();
    common::check_trajectory(&again, &rest).unwrap();
    assert!(
        (rest.duration() - (full - t)).abs() <= 1e-9 * full,
        "remaining {} instead of {} (last segment {last}) from {again:?}",
        rest.duration(),
        full - t
    );
}

/// A state moving at its target's velocity, with no acceleration, a few ulps of position
/// behind the target (found by the synchronization campaign, where it was one DOF of a
/// phase-synchronized motion): coasting reaches it in 1e-12 s, as Ruckig 0.19.4 finds.
/// Step 1 had only the crossing family's limit for it, whose ramps shrink below rounding
/// there, and returned a 3.1 s loop; a second DOF that coasts at its velocity limit (the
/// plateau family) had long been right. Synchronized, the two had taken 6 s.
#[test]
fn coast_onto_a_moving_target_a_few_ulps_ahead() {
    let mut input = Input::<2>::new([0.1; 2], [0.1; 2], [0.1; 2]);
    input.current_velocity = [0.030239341794984505, -0.1];
    input.target_velocity = input.current_velocity;
    input.target_position = [3.02393417949845e-14, -1e-13];
    let otg = Otg::<2>::new(0.001);
    let own = otg.min_durations(&input).unwrap();
    for t in own {
        assert!((t - 1e-12).abs() <= 1e-9 * 1e-12, "own minimum {t}");
    }
    let traj = otg.calculate(&input).unwrap();
    common::check_trajectory(&input, &traj).unwrap();
    assert!(
        (traj.duration() - 1e-12).abs() <= 1e-9 * 1e-12,
        "{}",
        traj.duration()
    );
}

/// The four-DOF case of the issue (Ruckig 0.19.4 fails it), as the input it came in
/// (time-synchronized, the default): three DOFs already at rest on their targets, which
/// stay there, the fourth moving 719 with limits six orders of magnitude apart from the
/// third's; the same unsynchronized and phase-synchronized.
#[test]
fn huge_limits_four_dofs() {
    let mut input = Input::<4>::new(
        [225.0, 600.0, 12499.99999999999, 546.454545454545],
        [11250.0, 30000.0, 624999.9999999997, 27272.72727272725],
        [562500.0, 1500000.0, 31249999.99999998, 1363636.363636363],
    );
    input.current_position = [2.990056872367862, 2.51504516601562, 0.0, 0.0];
    input.target_position = [2.990056872367862, 2.51504516601562, 0.0, 719.0];
    let otg = Otg::<4>::new(0.001);
    let traj = otg.calculate(&input).unwrap_or_else(|e| panic!("{e}"));
    common::check_trajectory(&input, &traj).unwrap_or_else(|e| panic!("{e}"));
    for i in 0..3 {
        assert_eq!(traj.dof_duration(i), Some(0.0));
        assert_eq!(traj.profiles()[i].kind(), ProfileKind::Idle);
    }
    // Closed form: accelerate to vmax (trapezoid, amax reached), cruise, brake.
    let (v, a, j) = (546.454545454545, 27272.72727272725, 1363636.363636363);
    let exact = 719.0 / v + a / j + v / a;
    let d = traj.duration();
    assert!((d - exact).abs() <= 1e-9 * exact, "{d} vs {exact}");
    assert_eq!(traj.profiles()[3].kind(), ProfileKind::PosTrapZeroNegTrap);
    assert_eq!(traj.limiting_dof(), Some(3));
    for sync in [otg::Synchronization::None, otg::Synchronization::Phase] {
        input.synchronization = sync;
        let other = otg.calculate(&input).unwrap_or_else(|e| panic!("{e}"));
        common::check_trajectory(&input, &other).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(other.profiles(), traj.profiles(), "{sync:?}");
    }
}

/// Hard synchronization cases found while building it, each as the input that showed it;
/// every one must give a valid trajectory on which all DOFs end together.
mod synchronization {
    use super::common;
    use otg::{DurationDiscretization, Input, Otg, Synchronization};

    fn check<const N: usize>(input: &Input<N>, cycle: f64) -> otg::Trajectory<N> {
        let traj = Otg::<N>::new(cycle)
            .calculate(input)
            .unwrap_or_else(|e| panic!("{e} for {input:?}"));
        common::check_trajectory(input, &traj).unwrap_or_else(|e| panic!("{e} for {input:?}"));
        let t = traj.duration();
        for i in 0..N {
            let d = traj.dof_duration(i).unwrap();
            let resting = d == 0.0 && traj.min_durations()[i] == Some(0.0);
            assert!(resting || (d - t).abs() <= 1e-9 * t, "dof {i}: {d} vs {t}");
        }
        traj
    }

    /// A DOF exactly on a moving target must leave and come back (its resultant vanishes
    /// identically; the loop is solved in closed form), to meet the slower DOF.
    #[test]
    fn dof_on_a_moving_target_loops() {
        let mut i = Input::<2>::new([0.1, 1.0], [0.1, 0.1], [0.12914349852323737, 0.1]);
        i.min_velocity = Some([-0.1, -0.1322467139605355]);
        i.min_acceleration = Some([-0.1, -1.0]);
        i.current_velocity = [0.03846774980055743, 0.0];
        i.target_velocity = [0.03846774980055743, 0.0];
        i.target_position = [0.0, -0.05506683891075078];
        // DOF 1 alone takes 2.60 s, which DOF 0 cannot take (it needs 3.09 s to loop back),
        // so DOF 0's inoperative interval sets the time.
        let traj = check(&i, 0.001);
        assert_eq!(traj.limiting_dof(), Some(0));
        assert!(
            (traj.duration() - 3.0873588178154012).abs() < 1e-9,
            "{}",
            traj.duration()
        );
    }

    /// A 7.8e6 s brake of one DOF (acceleration 100 times its limit) and a small motion of
    /// the other, which must creep back at 1e-7 of its velocity limit: the rounding of the
    /// velocity it carries into the creep drifts over the whole duration
    /// (`tolerance::DRIFT_ULPS`).
    #[test]
    fn creep_over_a_very_long_synchronization_time() {
        let mut i = Input::<2>::new(
            [0.1, 1.0],
            [0.1, 5.52127642686475],
            [0.12849465380517244, 0.1],
        );
        i.current_acceleration = [10.0, -0.6324555320336759];
        i.current_velocity = [0.0, 1.0];
        let traj = check(&i, 0.001);
        assert!(traj.duration() > 7e6, "{}", traj.duration());
    }

    /// Whole cycles of 0.13 ms on a 5.2e10 s motion: the rounded time lies 1e-12 above the
    /// minimum, where step 2 has a near-double root; the extremal profile stands in
    /// (`tolerance::NEAR_DURATION`).
    #[test]
    fn whole_cycles_on_a_very_long_motion() {
        let mut i = Input::<3>::new(
            [0.1, 0.1, 7.386422193933595],
            [0.1, 0.1, 10.0],
            [0.1, 0.1, 0.1823676645138103],
        );
        i.current_velocity = [0.0, 0.0, -4.095203051329067];
        i.current_acceleration = [0.0, 0.0, -1000.0];
        i.target_velocity = [0.0, 0.0, 5.142988615753983];
        i.target_acceleration = [0.0, 0.0, 2.137736834643971];
        i.duration_discretization = DurationDiscretization::Discrete;
        let cycle = 0.00013139429546663473;
        let traj = check(&i, cycle);
        let n = traj.duration() / cycle;
        assert!((n - n.round()).abs() <= 1e-3, "{n} cycles");
    }

    /// Replanned in the last 4 ms of a synchronized motion to targets at rest: one DOF's
    /// state lies within rounding of its braking curve, and the duration asked of it is 1e-8
    /// above its minimum; it arrives that much early and rests (`tolerance::REST_PAD`).
    #[test]
    fn replanning_in_the_last_milliseconds() {
        let mut i = Input::<3>::new(
            [6.3577634635872755, 10.0, 0.1],
            [3.5026493071649245, 10.0, 0.12372227983297585],
            [1.3284207056145192, 10.0, 0.1],
        );
        i.min_velocity = Some([-6.3577634635872755, -3.521976505973149, -0.1]);
        i.min_acceleration = Some([-3.5026493071649245, -100.0, -0.12372227983297585]);
        i.current_position = [-1.257328133018731, -0.8432417609856144, -0.5534620662299671];
        i.current_velocity = [
            -9.001603605618413e-6,
            -6.776169304215096e-5,
            -6.776169303611065e-7,
        ];
        i.current_acceleration = [
            0.004890381706414981,
            0.036813501067449295,
            0.0003681350106742934,
        ];
        i.target_position = [
            -1.2573281440647561,
            -0.8432418441371191,
            -0.5534620670614825,
        ];
        check(&i, 0.001);
    }

    /// Phase synchronization falls back to time synchronization when the boundary states
    /// are not collinear (a current velocity off the line), or when a DOF's scaled copy
    /// would exceed its limits, and says so; on the line it holds.
    #[test]
    fn phase_falls_back_off_the_line() {
        let mut i = Input::<2>::new([0.1, 0.1], [0.1, 0.1], [0.1, 0.1]);
        i.target_position = [0.5, 0.25];
        i.synchronization = Synchronization::Phase;
        assert!(check(&i, 0.001).phase_synchronized());
        i.current_velocity = [0.05, 0.0];
        assert!(!check(&i, 0.001).phase_synchronized());
        i.current_velocity = [0.0, 0.0];
        // DOF 1 now leads (its jerk limit makes it slower); DOF 0, twice as far, would
        // need twice its velocity, beyond DOF 0's limit.
        i.max_jerk = [0.1, 0.01];
        assert!(!check(&i, 0.001).phase_synchronized());
    }
}

/// Replanned from the last seconds of a 2450 s motion with limits of 1000 and a jerk limit
/// of 0.007 (found by `tests/step_through.rs` at 20,000 cases): the state carries the
/// rounding of the whole trajectory, and the remaining ramp (4.414 s) ends 1.2 tolerances
/// off. It must not fail: the nearest candidate within `tolerance::LAST_RESORT` was taken
/// while no family found an exact profile; the crossing family now finds one that dips
/// through a small negative acceleration around that rounding, 0.36 % longer (4.430 s).
/// Either is a valid answer within 0.5 % of the ramp.
#[test]
fn replanning_near_the_end_with_wide_limits() {
    let mut input = Input::<1>::new([1000.0], [1000.0], [0.007295622046014856]);
    input.current_position = [-0.10458212244702736];
    input.current_velocity = [0.0710771347132777];
    input.current_acceleration = [-0.032204096353862344];
    let traj = Otg::<1>::new(0.001)
        .calculate(&input)
        .unwrap_or_else(|e| panic!("{e}"));
    common::check_trajectory(&input, &traj).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        traj.duration() > 4.413 && traj.duration() < 4.414 * 1.005,
        "{}",
        traj.duration()
    );
}
