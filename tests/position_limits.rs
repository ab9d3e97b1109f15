//! Position limits (`Input::min_position` / `max_position`): the trajectory never leaves
//! them. Property tests on 1–3 DOFs, inside and beyond the velocity and acceleration
//! limits, with limits placed from the unconstrained trajectory's own extrema (between the
//! target and the overshoot, or just outside an extremum), so that the time-optimal
//! trajectory crosses them or only touches them; regressions with expected answers;
//! validation; `Otg::step`'s stop.
//!
//! `OTG_PROPTEST_CASES=<n>` runs `n` cases per property (default a few hundred).

mod common;

use common::strategies::dof;
use common::{Dof, check_trajectory, input_of};
use otg::{Error, Input, Otg, Synchronization, Trajectory};
use proptest::prelude::*;

/// Samples per trajectory.
const SAMPLES: usize = 2000;

/// The rounding within which a position counts as inside a limit `lim` (the library's
/// `POSITION_LIMIT`, 1e-13 of the limit's magnitude, the start and the span of the motion,
/// and a few ulps more for sampling).
fn slack(lim: f64, start: f64, span: f64) -> f64 {
    2e-13 * (lim.abs() + start.abs() + span) + 1e-300
}

/// DOF `i`'s limits of `input` (±∞ where none).
fn bounds<const N: usize>(input: &Input<N>, i: usize) -> (f64, f64) {
    (
        input.min_position.map_or(f64::NEG_INFINITY, |m| m[i]),
        input.max_position.map_or(f64::INFINITY, |m| m[i]),
    )
}

/// Whether `traj` stays inside `input`'s position limits: every sample of `at_time` on
/// `[0, duration]` (and the duration itself) and the exact extrema; the first violation.
fn inside<const N: usize>(input: &Input<N>, traj: &Trajectory<N>) -> Result<(), String> {
    let d = traj.duration();
    for i in 0..N {
        if !input.enabled[i] {
            continue;
        }
        let (lo, hi) = bounds(input, i);
        let e = traj.position_extrema(i).ok_or("no extrema")?;
        let span = e.max - e.min;
        let p0 = input.current_position[i];
        let (tlo, thi) = (slack(lo, p0, span), slack(hi, p0, span));
        if e.min < lo - tlo || e.max > hi + thi {
            return Err(format!("dof {i}: extrema {e:?} outside [{lo}, {hi}]"));
        }
        for k in 0..=SAMPLES {
            let t = if k == SAMPLES {
                d
            } else {
                d * k as f64 / SAMPLES as f64
            };
            let x = traj.at_time(t).position[i];
            if !(x >= lo - tlo && x <= hi + thi) {
                return Err(format!("dof {i}: {x} at {t} outside [{lo}, {hi}]"));
            }
        }
    }
    Ok(())
}

/// Places limits on `input` from its unconstrained trajectory `free`: per DOF, where the
/// motion passes beyond its start and target on a side, a limit between them and that
/// extremum at fraction `u` (0: on the larger of start and target, 1: on the extremum);
/// where it does not, a limit just beyond the extremum (`gap` of the span) or none.
fn place<const N: usize>(
    input: &mut Input<N>,
    free: &Trajectory<N>,
    u: &[(f64, f64, bool); N],
    gap: f64,
) {
    let mut lo = [f64::NEG_INFINITY; N];
    let mut hi = [f64::INFINITY; N];
    for i in 0..N {
        let e = free.position_extrema(i).unwrap();
        let (p0, pf) = (input.current_position[i], input.target_position[i]);
        let (a, b) = (p0.min(pf), p0.max(pf));
        let span = (e.max - e.min).max(1e-300);
        let (ulo, uhi, none) = u[i];
        hi[i] = if e.max > b {
            b + uhi * (e.max - b)
        } else if none {
            f64::INFINITY
        } else {
            e.max + gap * span
        };
        lo[i] = if e.min < a {
            a - ulo * (a - e.min)
        } else if none {
            f64::NEG_INFINITY
        } else {
            e.min - gap * span
        };
        // (A motion that stays put leaves no room between limits on it.)
        if lo[i] >= hi[i] {
            hi[i] = f64::INFINITY;
        }
    }
    input.min_position = Some(lo);
    input.max_position = Some(hi);
}

/// What one case gave.
#[derive(Debug, PartialEq, Eq)]
enum Outcome {
    /// The unconstrained optimum, inside.
    Optimal,
    /// A longer trajectory inside.
    Longer,
    /// `Error::PositionLimits`.
    Refused,
}

/// The checks of one case: the input with limits calculated, inside them where it
/// succeeds, the unconstrained optimum where that is inside, a valid trajectory, never
/// shorter than the optimum, an error only where the optimum leaves them.
fn check_case<const N: usize>(
    base: &Input<N>,
    u: &[(f64, f64, bool); N],
    gap: f64,
) -> Result<Option<Outcome>, TestCaseError> {
    // (On a thread with a stack of 64 MiB: the search's unoptimized debug frames overflow
    // the test thread's 2 MiB.)
    let (base, u) = (*base, *u);
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(move || case(&base, &u, gap))
        .expect("a thread")
        .join()
        .unwrap_or_else(|e| std::panic::resume_unwind(e))
}

fn case<const N: usize>(
    base: &Input<N>,
    u: &[(f64, f64, bool); N],
    gap: f64,
) -> Result<Option<Outcome>, TestCaseError> {
    let otg = Otg::<N>::new(0.001);
    let Ok(free) = otg.calculate(base) else {
        return Ok(None);
    };
    let mut input = *base;
    place(&mut input, &free, u, gap);
    let free_inside = inside(&input, &free).is_ok();
    match otg.calculate(&input) {
        Ok(traj) => {
            prop_assert!(
                inside(&input, &traj).is_ok(),
                "{:?} for {input:?}",
                inside(&input, &traj)
            );
            prop_assert!(
                check_trajectory(&input, &traj).is_ok(),
                "{:?} for {input:?}",
                check_trajectory(&input, &traj)
            );
            if free_inside {
                prop_assert_eq!(traj.duration(), free.duration(), "{:?}", input);
                Ok(Some(Outcome::Optimal))
            } else {
                prop_assert!(traj.duration() >= free.duration(), "{:?}", input);
                Ok(Some(Outcome::Longer))
            }
        }
        Err(Error::PositionLimits { dof }) => {
            prop_assert!(!free_inside, "refused an optimum inside: {input:?}");
            prop_assert!(dof < N);
            Ok(Some(Outcome::Refused))
        }
        Err(e) => Err(TestCaseError::fail(format!("{e} for {input:?}"))),
    }
}

/// A DOF, beyond its velocity and acceleration limits where `beyond` (its current
/// velocity and acceleration scaled up by 1.6).
fn dof_maybe_beyond() -> impl Strategy<Value = Dof> {
    (dof(0.1, 10.0, 5.0), prop::bool::weighted(0.25)).prop_map(|(mut d, beyond)| {
        if beyond {
            d.v0 *= 1.6;
            d.a0 *= 1.6;
        }
        d
    })
}

fn fractions() -> impl Strategy<Value = (f64, f64, bool)> {
    (0.0..1.0f64, 0.0..1.0f64, prop::bool::weighted(0.3))
}

fn mode() -> impl Strategy<Value = Synchronization> {
    prop_oneof![
        6 => Just(Synchronization::Time),
        1 => Just(Synchronization::Phase),
        1 => Just(Synchronization::None),
        1 => Just(Synchronization::TimeIfNecessary),
    ]
}

proptest! {
    #![proptest_config(common::proptest_config(300))]

    #[test]
    fn one_dof_never_leaves(d in dof_maybe_beyond(), u in fractions(), gap in 0.0..0.01f64) {
        check_case(&input_of(&[d]), &[u], gap)?;
    }

    #[test]
    fn two_dofs_never_leave(
        d in [dof_maybe_beyond(), dof_maybe_beyond()],
        u in [fractions(), fractions()],
        gap in 0.0..0.01f64,
        m in mode(),
    ) {
        let mut input = input_of(&d);
        input.synchronization = m;
        check_case(&input, &u, gap)?;
    }
}

/// Three DOFs in every mode, whole cycles at times (on a thread with a larger stack: the
/// strategy's unoptimized debug frames overflow the test thread's).
#[test]
fn three_dofs_never_leave() {
    let run = || {
        let strategy = (
            [dof_maybe_beyond(), dof_maybe_beyond(), dof_maybe_beyond()],
            [fractions(), fractions(), fractions()],
            0.0..0.01f64,
            mode(),
            prop::bool::weighted(0.2),
        );
        let mut runner = proptest::test_runner::TestRunner::new(common::proptest_config(200));
        let result = runner.run(&strategy, |(d, u, gap, m, discrete)| {
            let mut input = input_of(&d);
            input.synchronization = m;
            if discrete {
                input.duration_discretization = otg::DurationDiscretization::Discrete;
            }
            check_case(&input, &u, gap).map(|_| ())
        });
        if let Err(e) = result {
            panic!("{e}");
        }
    };
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(run)
        .expect("a thread")
        .join()
        .unwrap_or_else(|e| std::panic::resume_unwind(e));
}

/// The share of each outcome over a fixed stream of 2-DOF cases (a figure, and proof that
/// every outcome occurs: longer trajectories are found, not only refusals).
#[test]
fn outcomes_occur() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::new(common::proptest_config(1));
    let strat = (
        [dof_maybe_beyond(), dof_maybe_beyond()],
        [fractions(), fractions()],
    );
    let mut counts = [0usize; 3];
    let n: usize = std::env::var("OTG_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(300);
    for k in 0..n {
        let (d, u) = strat.new_tree(&mut runner).unwrap().current();
        let mut input = input_of(&d);
        if k % 2 == 1 {
            input.synchronization = Synchronization::None;
        }
        if let Ok(Some(o)) = check_case(&input, &u, 0.0) {
            counts[o as usize] += 1;
        }
    }
    eprintln!(
        "optimal {}, longer {}, refused {}",
        counts[0], counts[1], counts[2]
    );
    assert!(
        counts[0] > 0 && counts[1] > 0 && counts[2] > 0,
        "{counts:?}"
    );
}

/// Where the search refuses, no duration on a fine grid (steps of 0.5 % of the optimum up
/// to 5 times it) gives a trajectory inside either: the search misses nothing the solver
/// builds at that resolution.
#[test]
fn refusals_hold_on_a_fine_grid() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::new(common::proptest_config(1));
    let strat = (
        [dof_maybe_beyond(), dof_maybe_beyond()],
        [fractions(), fractions()],
    );
    let otg = Otg::<2>::new(0.001);
    let (mut refused, mut missed) = (0, 0);
    let n: usize = std::env::var("OTG_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10);
    for _ in 0..n {
        let (d, u) = strat.new_tree(&mut runner).unwrap().current();
        let base = input_of(&d);
        let Ok(free) = otg.calculate(&base) else {
            continue;
        };
        let mut input = base;
        place(&mut input, &free, &u, 0.0);
        if let Err(Error::PositionLimits { .. }) = otg.calculate(&input) {
            refused += 1;
            let t0 = free.duration();
            for k in 1..800 {
                let mut tr = input;
                tr.minimum_duration = Some(t0 * (1.0 + k as f64 * 0.005));
                if let Ok(t) = otg.calculate(&base_with(&tr))
                    && inside(&input, &t).is_ok()
                {
                    missed += 1;
                    eprintln!("missed: T={} t0={} {:?}", t.duration(), t0, input);
                    break;
                }
            }
        }
    }
    eprintln!("refused {refused}, feasible on a fine scan {missed}");
    assert_eq!(missed, 0);
}

fn base_with<const N: usize>(i: &Input<N>) -> Input<N> {
    let mut b = *i;
    b.min_position = None;
    b.max_position = None;
    b
}

/// A one-DOF input with limits 1, 1, 1.
fn one(p0: f64, v0: f64, pf: f64, vf: f64) -> Input<1> {
    let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    input.current_position = [p0];
    input.current_velocity = [v0];
    input.target_position = [pf];
    input.target_velocity = [vf];
    input
}

/// From v = 1 towards a target at 0.2 the hardest stop peaks at 23/24: a limit below it
/// is refused (no trajectory can stay inside), a limit on it keeps the optimum.
#[test]
fn overshoot_past_the_hardest_stop_is_refused() {
    let otg = Otg::<1>::new(0.001);
    let mut input = one(0.0, 1.0, 0.2, 0.0);
    let free = otg.calculate(&input).unwrap();
    assert_eq!(free.duration(), 3.9957282982931943);
    input.max_position = Some([0.95]);
    assert_eq!(
        otg.calculate(&input).err(),
        Some(Error::PositionLimits { dof: 0 })
    );
    input.max_position = Some([23.0 / 24.0]);
    let traj = otg.calculate(&input).unwrap();
    assert_eq!(traj.duration(), free.duration());
    inside(&input, &traj).unwrap();
}

/// Beyond the velocity limit towards a limit closer than the brake's stop: refused; the
/// same downwards, mirrored; a target velocity towards the limit needs no stop before it.
#[test]
fn brake_past_the_limit_is_refused() {
    let otg = Otg::<1>::new(0.001);
    let mut input = one(0.0, 1.5, 0.2, 0.0);
    input.max_position = Some([0.5]);
    assert_eq!(
        otg.calculate(&input).err(),
        Some(Error::PositionLimits { dof: 0 })
    );
    let mut input = one(0.0, -1.5, -0.2, 0.0);
    input.min_position = Some([-0.5]);
    assert_eq!(
        otg.calculate(&input).err(),
        Some(Error::PositionLimits { dof: 0 })
    );
    let mut input = one(0.0, 0.9, 0.6, 0.9);
    input.max_position = Some([0.6]);
    let traj = otg.calculate(&input).unwrap();
    inside(&input, &traj).unwrap();
}

/// Limits wide of the motion, or infinite, change nothing, bit for bit.
#[test]
fn limits_that_hold_change_nothing() {
    let otg = Otg::<1>::new(0.001);
    let mut input = one(0.0, 1.0, 0.2, 0.0);
    let free = otg.calculate(&input).unwrap();
    for (lo, hi) in [
        (-1.0, 1.0),
        (f64::NEG_INFINITY, f64::INFINITY),
        (0.0, 23.0 / 24.0),
    ] {
        input.min_position = Some([lo]);
        input.max_position = Some([hi]);
        let traj = otg.calculate(&input).unwrap();
        assert_eq!(traj.duration(), free.duration());
        for k in 0..=100 {
            let t = free.duration() * k as f64 / 100.0;
            assert_eq!(traj.at_time(t), free.at_time(t));
        }
    }
}

/// Unsynchronized, a DOF with a moving target ends early and runs on at its target
/// velocity past its limit while the other DOF is still moving: it is synchronized
/// instead and reaches its target when the other does (at 7 s), inside.
#[test]
fn a_dof_running_on_past_its_limit_is_synchronized() {
    let otg = Otg::<2>::new(0.001);
    let mut input = Input::<2>::new([1.0; 2], [1.0; 2], [1.0; 2]);
    input.target_position = [5.0, 0.5];
    input.target_velocity = [0.0, 0.5];
    input.synchronization = Synchronization::None;
    let free = otg.calculate(&input).unwrap();
    assert_eq!(free.duration(), 7.0);
    assert!(free.position_extrema(1).unwrap().max > 3.0);
    input.max_position = Some([f64::INFINITY, 1.0]);
    let traj = otg.calculate(&input).unwrap();
    inside(&input, &traj).unwrap();
    check_trajectory(&input, &traj).unwrap();
    assert!((traj.duration() - 7.0).abs() <= 1e-9, "{}", traj.duration());
    assert!((traj.profiles()[1].duration() - 7.0).abs() <= 1e-9);
    assert_eq!(traj.profiles()[0].duration(), 7.0);
}

/// The position limits are checked as every field: finite (or infinite on their own
/// side), min below max, current and target positions between them; a disabled DOF's not
/// at all.
#[test]
fn validation() {
    let otg = Otg::<2>::new(0.001);
    let mut input = Input::<2>::new([1.0; 2], [1.0; 2], [1.0; 2]);
    input.current_position = [0.0, 0.5];
    input.target_position = [0.0, 1.0];
    let with = |lo: [f64; 2], hi: [f64; 2]| {
        let mut i = input;
        i.min_position = Some(lo);
        i.max_position = Some(hi);
        i
    };
    let cases = [
        (
            with([-1.0, 0.6], [1.0, 2.0]),
            Error::PositionOutsideLimits {
                dof: 1,
                field: "current_position",
            },
        ),
        (
            with([-1.0, 0.0], [1.0, 0.9]),
            Error::PositionOutsideLimits {
                dof: 1,
                field: "target_position",
            },
        ),
        (
            with([-1.0, 2.0], [1.0, 2.0]),
            Error::InvalidPositionLimits { dof: 1 },
        ),
        (
            with([f64::NAN, 0.0], [1.0, 2.0]),
            Error::NonFinite {
                dof: 0,
                field: "min_position",
            },
        ),
        (
            with([-1.0, 0.0], [1.0, f64::NEG_INFINITY]),
            Error::NonFinite {
                dof: 1,
                field: "max_position",
            },
        ),
        (
            with([f64::INFINITY, 0.0], [1.0, 2.0]),
            Error::NonFinite {
                dof: 0,
                field: "min_position",
            },
        ),
        (
            with([-1e300, 0.0], [1.0, 2.0]),
            Error::MagnitudeOutOfRange {
                dof: 0,
                field: "min_position",
            },
        ),
    ];
    for (i, e) in cases {
        assert_eq!(i.validate(), Err(e), "{i:?}");
        assert_eq!(otg.calculate(&i).err(), Some(e), "{i:?}");
        assert_eq!(Otg::<2>::new(0.001).step(&i).err(), Some(e), "{i:?}");
    }
    let mut i = with([-1.0, 2.0], [1.0, 2.0]);
    i.enabled[1] = false;
    assert_eq!(i.validate(), Ok(()));
    assert!(
        otg.calculate(&with([f64::NEG_INFINITY, 0.5], [f64::INFINITY, 1.0]))
            .is_ok()
    );
    let mut only_max = input;
    only_max.max_position = Some([0.0, 1.0]);
    assert!(otg.calculate(&only_max).is_ok());
}

/// Where no trajectory stays inside, `step` stops inside the limits if the stop does
/// (a target passed at 1 needs a run-up far behind the limit; the stop from rest stays
/// put), else returns the error.
#[test]
fn step_stops_inside_or_fails() {
    let mut input = one(0.0, 0.0, 0.1, 1.0);
    input.min_position = Some([-0.3]);
    let otg = Otg::<1>::new(0.001);
    assert_eq!(
        otg.calculate(&input).err(),
        Some(Error::PositionLimits { dof: 0 })
    );
    let mut generator = Otg::<1>::new(0.001);
    let out = generator.step(&input).unwrap();
    let fb = out.fallback.unwrap();
    assert_eq!(fb.error, Error::PositionLimits { dof: 0 });
    assert_eq!(fb.stopped, [true]);
    assert_eq!(out.new_position, [0.0]);
    let mut input = one(0.0, 1.0, 0.2, 0.0);
    input.max_position = Some([0.95]);
    assert_eq!(
        generator.step(&input).err(),
        Some(Error::PositionLimits { dof: 0 })
    );
    assert!(generator.trajectory().is_none());
    // Moving: the step brakes to rest inside the limits, cycle after cycle.
    let mut input = one(0.0, 0.3, 0.1, 1.0);
    input.min_position = Some([-0.3]);
    input.max_position = Some([0.5]);
    assert_eq!(
        otg.calculate(&input).err(),
        Some(Error::PositionLimits { dof: 0 })
    );
    let mut generator = Otg::<1>::new(0.01);
    for _ in 0..300 {
        let out = generator.step(&input).unwrap();
        assert!(out.fallback.is_some_and(|f| f.stopped == [true]));
        assert!((-0.3..=0.5).contains(&out.new_position[0]), "{out:?}");
        input.set_current_from(&out);
    }
    assert_eq!(input.current_velocity, [0.0]);
    assert!(input.current_position[0] > 0.1);
}

/// A velocity-controlled DOF's target position is unused (`ControlInterface::Velocity`), so
/// position limits do not check it: only its current position must lie inside them.
#[test]
fn velocity_dof_target_position_is_not_checked() {
    let mut input = Input::<1>::new([1.0], [1.0], [10.0]);
    input.control_interface = otg::ControlInterface::Velocity;
    input.target_position = [5.0];
    input.target_velocity = [0.2];
    input.min_position = Some([-1.0]);
    input.max_position = Some([2.0]);
    assert_eq!(input.validate(), Ok(()));
    let traj = Otg::<1>::new(0.001).calculate(&input).unwrap();
    inside(&input, &traj).unwrap();
    input.current_position = [3.0];
    assert_eq!(
        input.validate(),
        Err(Error::PositionOutsideLimits {
            dof: 0,
            field: "current_position"
        })
    );
}
