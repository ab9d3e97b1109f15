//! The synchronization modes `TimeIfNecessary` and per-DOF synchronization: against the
//! committed Ruckig reference data (`tools/gen_sync_modes.py`, 3 and 6 DOFs, inside and
//! beyond the limits, with minimum durations and whole cycles) the durations equal
//! Ruckig's within 1e-9 where it succeeds, and each DOF behaves as documented: a DOF in
//! `None`, or in `TimeIfNecessary` with a target at rest, moves on its own minimum-time
//! profile (the same as Ruckig's, sampled at half the duration), the other DOFs end
//! together; the trajectory lasts the longest of all. Properties: a per-DOF array of one mode is that global mode, bit
//! for bit; `TimeIfNecessary` with every target moving is `Time`.

#![allow(clippy::needless_range_loop)]

mod common;

use common::strategies::dof;
use common::{Dof, input_of};
use otg::{DurationDiscretization, Input, Otg, Synchronization};
use proptest::prelude::*;

/// One case of `tests/data/sync_modes_<N>dof.csv`.
struct Case<const N: usize> {
    id: usize,
    kind: String,
    input: Input<N>,
    /// Ruckig's duration, `None` where it failed.
    duration: Option<f64>,
    /// Ruckig's own minimum duration of each DOF.
    tmin: [f64; N],
    /// Ruckig's position of each DOF at half its duration.
    half: [f64; N],
}

fn mode(c: char) -> Synchronization {
    match c {
        't' => Synchronization::Time,
        'i' => Synchronization::TimeIfNecessary,
        'p' => Synchronization::Phase,
        'n' => Synchronization::None,
        _ => panic!("unknown mode {c}"),
    }
}

fn read<const N: usize>(file: &str) -> Vec<Case<N>> {
    let path = format!("{}/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut out = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 7 + 13 * N, "bad line {line}");
        let x = |k: usize| -> f64 { f[k].parse().unwrap_or_else(|_| panic!("bad {}", f[k])) };
        let col = |field: usize| -> [f64; N] { std::array::from_fn(|i| x(7 + 13 * i + field)) };
        let mut input = common::input_of_columns(col);
        let modes: Vec<Synchronization> = f[2].chars().map(mode).collect();
        if modes.iter().all(|&m| m == Synchronization::TimeIfNecessary) {
            input.synchronization = Synchronization::TimeIfNecessary;
        } else {
            input.per_dof_synchronization = Some(modes.try_into().unwrap());
        }
        let md = x(3);
        input.minimum_duration = md.is_finite().then_some(md);
        if f[4] == "1" {
            input.duration_discretization = DurationDiscretization::Discrete;
        }
        let result: i64 = f[5].parse().unwrap();
        let d = x(6);
        out.push(Case {
            id: f[0].parse().unwrap(),
            kind: f[1].to_string(),
            input,
            duration: (result >= 0 && d.is_finite()).then_some(d),
            tmin: col(11),
            half: col(12),
        });
    }
    out
}

/// Whether DOF `i` moves on its own minimum-time profile (as documented).
fn on_its_own<const N: usize>(input: &Input<N>, i: usize) -> bool {
    let m = input
        .per_dof_synchronization
        .map_or(input.synchronization, |m| m[i]);
    m == Synchronization::None
        || (m == Synchronization::TimeIfNecessary
            && input.target_velocity[i] == 0.0
            && input.target_acceleration[i] == 0.0)
}

fn check<const N: usize>(file: &str) {
    let cases = read::<N>(file);
    assert!(cases.len() >= 1000, "{file}: only {} cases", cases.len());
    let otg = Otg::<N>::new(0.01);
    let mut failures = Vec::new();
    let (mut compared, mut own_compared, mut ruckig_failed, mut shorter) = (0, 0, 0, 0);
    let mut worst: f64 = 0.0;
    for c in &cases {
        let at = format!("case {} ({})", c.id, c.kind);
        let traj = match otg.calculate(&c.input) {
            Ok(t) => t,
            Err(e) => {
                failures.push(format!("{at}: error {e}"));
                continue;
            }
        };
        if let Err(e) = common::check_trajectory(&c.input, &traj) {
            failures.push(format!("{at}: invalid: {e}"));
            continue;
        }
        let t = traj.duration();
        let mins = otg.min_durations(&c.input).unwrap();
        // The synchronized DOFs end together, at the synchronization time.
        let t_sync = (0..N)
            .filter(|&i| !on_its_own(&c.input, i))
            .map(|i| traj.dof_duration(i).unwrap())
            .fold(0.0, f64::max);
        for i in 0..N {
            let d = traj.dof_duration(i).unwrap();
            if on_its_own(&c.input, i) {
                if (d - mins[i]).abs() > 1e-9 * mins[i] {
                    failures.push(format!("{at}: dof {i} (own) lasts {d}, not {}", mins[i]));
                }
            } else if !(d == 0.0 && mins[i] == 0.0) && (d - t_sync).abs() > 1e-9 * t_sync {
                failures.push(format!("{at}: dof {i} ends at {d}, not {t_sync}"));
            }
        }
        let Some(r) = c.duration else {
            ruckig_failed += 1;
            continue;
        };
        compared += 1;
        let rel = (t - r).abs() / r.max(1e-300);
        if t < r && rel > 1e-9 {
            shorter += 1;
            continue;
        }
        worst = worst.max(rel);
        if rel > 1e-9 {
            failures.push(format!("{at}: duration {t} vs ruckig {r} (rel {rel:e})"));
            continue;
        }
        // A DOF on its own minimum-time profile is where Ruckig's is at half the duration.
        // (Not an unsynchronized DOF in whole cycles: Ruckig then stretches it to the
        // trajectory's duration, which otg's `None` does not.)
        let s = traj.at_time(0.5 * r);
        let discrete = c.input.duration_discretization == DurationDiscretization::Discrete;
        // (Nor where Ruckig's own minimum is not otg's: it takes 2.3 s where the current
        // state is the moving target, which otg's Idle profile reaches in 0 s.)
        let compared_own = |i: usize| {
            on_its_own(&c.input, i)
                && (mins[i] - c.tmin[i]).abs() <= 1e-9 * c.tmin[i]
                && !(discrete
                    && c.input
                        .per_dof_synchronization
                        .is_some_and(|m| m[i] == Synchronization::None))
        };
        for i in (0..N).filter(|&i| compared_own(i)) {
            let inp = &c.input;
            let scale = (inp.target_position[i] - inp.current_position[i]).abs()
                + inp.max_velocity[i] * r
                + 1e-12 * inp.current_position[i].abs();
            own_compared += 1;
            if (s.position[i] - c.half[i]).abs() > 1e-7 * scale {
                failures.push(format!(
                    "{at}: dof {i} (own) at {}: {} vs ruckig {}",
                    0.5 * r,
                    s.position[i],
                    c.half[i]
                ));
            }
        }
    }
    println!(
        "{file}: {} cases, {compared} compared (worst relative difference {worst:e}, \
         {shorter} shorter than Ruckig's and valid), {own_compared} own DOFs sampled, \
         {ruckig_failed} where Ruckig failed (ours valid)",
        cases.len()
    );
    common::report(&failures, cases.len(), 30);
}

#[test]
fn three_dofs_equal_ruckig() {
    check::<3>("sync_modes_3dof.csv");
}

#[test]
fn six_dofs_equal_ruckig() {
    check::<6>("sync_modes_6dof.csv");
}

/// Ruckig's `TimeIfNecessary` by hand: DOF 0 moves to a target at rest and keeps its own
/// minimum (3.1748 s, Ruckig 0.19.4), DOF 1 (5 s) sets the time, and DOF 2, whose target
/// moves, is synchronized to it; its position at 2.5 s is Ruckig's.
#[test]
fn time_if_necessary_by_hand() {
    let mut input = Input::<3>::new([1.0; 3], [1.0; 3], [1.0; 3]);
    input.target_position = [1.0, 3.0, 0.5];
    input.target_velocity = [0.0, 0.0, 0.1];
    input.synchronization = Synchronization::TimeIfNecessary;
    let traj = Otg::<3>::new(0.001).calculate(&input).unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
    assert!(close(traj.duration(), 5.0));
    assert!(close(traj.dof_duration(0).unwrap(), 3.1748021039363987));
    assert!(close(traj.dof_duration(2).unwrap(), 5.0));
    assert_eq!(traj.limiting_dof(), Some(1));
    let s = traj.at_time(2.5);
    assert!(close(s.position[0], 0.9487872574808182), "{s:?}");
    assert!(close(s.position[2], 0.23276813165588484), "{s:?}");
}

/// Per-DOF: DOF 0 unsynchronized, the others synchronized among themselves at the minimum
/// duration 20 s (Ruckig 0.19.4: the same duration, DOF 0 at its target at 10 s and DOF
/// 1 half-way).
#[test]
fn per_dof_none_with_a_minimum_duration() {
    let mut input = Input::<3>::new([1.0; 3], [1.0; 3], [1.0; 3]);
    input.target_position = [1.0, 3.0, 0.5];
    input.per_dof_synchronization = Some([
        Synchronization::None,
        Synchronization::Time,
        Synchronization::Time,
    ]);
    input.minimum_duration = Some(20.0);
    let traj = Otg::<3>::new(0.001).calculate(&input).unwrap();
    assert!((traj.duration() - 20.0).abs() < 1e-12);
    assert!((traj.dof_duration(0).unwrap() - 3.1748021039363987).abs() < 1e-12);
    let s = traj.at_time(10.0);
    assert_eq!(s.position[0], 1.0);
    assert!((s.position[1] - 1.5).abs() < 1e-9, "{s:?}");
    assert_eq!(traj.limiting_dof(), None);
    // Without it, DOF 1 (5 s) sets the time, DOF 0 still on its own.
    input.minimum_duration = None;
    let traj = Otg::<3>::new(0.001).calculate(&input).unwrap();
    assert!((traj.duration() - 5.0).abs() < 1e-12);
    assert_eq!(traj.limiting_dof(), Some(1));
    // An unsynchronized DOF slower than the rest sets the duration and is the limiting one.
    input.target_position = [9.0, 3.0, 0.5];
    let traj = Otg::<3>::new(0.001).calculate(&input).unwrap();
    assert_eq!(traj.limiting_dof(), Some(0));
    assert!(traj.dof_duration(1).unwrap() < traj.duration());
}

fn modes_input(ds: [Dof; 3], k: u8) -> Input<3> {
    let mut input = input_of(&ds);
    input.synchronization = [
        Synchronization::Time,
        Synchronization::Phase,
        Synchronization::None,
        Synchronization::TimeIfNecessary,
    ][usize::from(k % 4)];
    input
}

proptest! {
    #![proptest_config(common::proptest_config(150))]

    /// A per-DOF array holding one mode for every DOF gives the trajectory of that global
    /// mode, bit for bit.
    #[test]
    fn uniform_per_dof_is_global(
        ds in prop::array::uniform3(dof(1e-1, 1e1, 1e1)),
        k in 0u8..4,
        min_duration in prop::option::weighted(0.2, 0.0..10.0f64),
    ) {
        let mut global = modes_input(ds, k);
        global.minimum_duration = min_duration;
        let mut per_dof = global;
        per_dof.per_dof_synchronization = Some([global.synchronization; 3]);
        per_dof.synchronization = Synchronization::Time;
        let otg = Otg::<3>::new(0.001);
        prop_assert_eq!(otg.calculate(&global), otg.calculate(&per_dof));
    }

    /// `TimeIfNecessary` with every target moving is `Time`; with every target at rest
    /// each DOF keeps its own minimum (the profiles of `None`), and the duration is the
    /// longest of them.
    #[test]
    fn time_if_necessary_extremes(
        ds in prop::array::uniform3(dof(1e-1, 1e1, 1e1)),
        v in prop::array::uniform3(0.05..0.5f64),
    ) {
        let otg = Otg::<3>::new(0.001);
        let mut moving = input_of(&ds);
        for i in 0..3 {
            moving.target_velocity[i] = v[i] * moving.max_velocity[i];
            moving.target_acceleration[i] = 0.0;
        }
        let mut tin = moving;
        tin.synchronization = Synchronization::TimeIfNecessary;
        let (a, b) = (otg.calculate(&moving), otg.calculate(&tin));
        prop_assert_eq!(a.map(|t| *t.profiles()), b.map(|t| *t.profiles()));

        let mut rest = input_of(&ds);
        rest.target_velocity = [0.0; 3];
        rest.target_acceleration = [0.0; 3];
        let mut none = rest;
        none.synchronization = Synchronization::None;
        rest.synchronization = Synchronization::TimeIfNecessary;
        let (a, b) = (otg.calculate(&none).unwrap(), otg.calculate(&rest).unwrap());
        prop_assert_eq!(a.profiles(), b.profiles());
        prop_assert_eq!(a.duration(), b.duration());
    }
}
