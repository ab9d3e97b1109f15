//! Multi-DOF synchronization over the whole state space: N = 2…7 DOFs, targets of Types
//! III–V, current states inside and beyond the limits. Every enabled DOF must reach its
//! target at the synchronization time, within its limits and continuously; the time is at
//! least every DOF's own minimum and `minimum_duration`; phase-synchronized motions stay
//! on the line; disabled DOFs keep their motion.
//!
//! `OTG_PROPTEST_CASES=<n>` sets the cases per property (default 300 per DOF count).

mod common;

use common::strategies::{self, dof};
use common::{Dof, input_of};
use otg::{DurationDiscretization, Input, Otg, Synchronization, Trajectory};
use proptest::prelude::*;

/// Default cases per property.
const DEFAULT_CASES: u32 = 300;

/// A state beyond the limits in (v0, a0) for `d`'s limits, as multiples of them (kind 0:
/// velocity beyond, 1: acceleration beyond, 2: both, 3: inside but braking overshoots).
fn beyond(d: &mut Dof, kind: u8, x: f64, y: f64, factor: f64) {
    let l = &d.lim;
    let sign = |s: f64| if s < 0.0 { -1.0 } else { 1.0 };
    let (vmax, amax) = (l.vmax, l.amax);
    (d.v0, d.a0) = match kind {
        0 => (sign(x) * vmax * factor.max(1.0 + 1e-6), y * amax),
        1 => (x * vmax, sign(y) * amax * factor.max(1.0 + 1e-6)),
        2 => (x * vmax * factor, y * amax * factor),
        _ => {
            let a = sign(y) * amax * (0.2 + 0.8 * y.abs());
            let b_excess = a * a / (2.0 * l.jmax);
            let v = sign(y) * (vmax - b_excess * x.abs().max(0.01) * 0.99).clamp(-vmax, vmax);
            (v, a)
        }
    };
}

/// One DOF, beyond the limits in a quarter of the cases.
fn any_dof() -> impl Strategy<Value = Dof> {
    (
        dof(1e-1, 1e1, 1e2),
        prop::bool::weighted(0.25),
        (
            0u8..4,
            -1.0f64..1.0,
            -1.0f64..1.0,
            strategies::log_uniform(1.0, 100.0),
        ),
    )
        .prop_map(|(mut d, out, (kind, x, y, f))| {
            if out {
                beyond(&mut d, kind, x, y, f);
            }
            d
        })
}

/// `N` independent DOFs. Drawn as a `Vec` (whose value tree lives on the heap): an array
/// strategy of this size overflows the 2 MiB test thread in debug builds.
fn dofs<const N: usize>(one: impl Strategy<Value = Dof>) -> impl Strategy<Value = [Dof; N]> {
    prop::collection::vec(one, N).prop_map(|v| {
        let arr: [Dof; N] = v.try_into().unwrap_or_else(|_| unreachable!("length N"));
        arr
    })
}

/// Checks a synchronized trajectory; returns it.
fn synchronized<const N: usize>(input: &Input<N>) -> Result<Trajectory<N>, TestCaseError> {
    let traj = Otg::<N>::new(0.001)
        .calculate(input)
        .map_err(|e| TestCaseError::fail(format!("error {e:?} ({e}) for {input:?}")))?;
    common::check_trajectory(input, &traj)
        .map_err(|e| TestCaseError::fail(format!("{e} for {input:?}")))?;
    let t = traj.duration();
    // Every DOF's own minimum, including those the calculation did not need (it reports
    // only those it computed, and those agree).
    let own = Otg::<N>::new(0.001)
        .min_durations(input)
        .map_err(|e| TestCaseError::fail(format!("min_durations: {e} for {input:?}")))?;
    for (i, (&m, &reported)) in own.iter().zip(traj.min_durations()).enumerate() {
        if let Some(r) = reported {
            // (Within the 1e-9 at which durations are compared with Ruckig's: the
            // calculation defers some checks, and a candidate of the precise tier may win
            // where the checked one of the loose tier did, `step1::Best`.)
            prop_assert!(
                (r - m).abs() <= 1e-9 * m,
                "dof {i}: reported minimum {r}, alone {m}, for {input:?}"
            );
        }
    }
    let lower = own
        .iter()
        .copied()
        .fold(input.minimum_duration.unwrap_or(0.0), f64::max);
    // (Below it by no more than rounding the states can move a minimum: a state a few
    // ulps of position behind its moving target coasts onto it in picoseconds, a duration
    // that the rounding of the displacement moves by a few parts in a million.)
    prop_assert!(
        t >= lower * (1.0 - 1e-12) || t >= lower * (1.0 - 1e-9) - sensitivity(input),
        "duration {t} below the lower bound {lower} for {input:?}"
    );
    for i in 0..N {
        let d = traj.dof_duration(i).unwrap_or(f64::NAN);
        if !input.enabled[i] {
            prop_assert!(d == 0.0, "disabled dof {i} has a profile of {d} s");
            continue;
        }
        let at_rest = d == 0.0 && traj.min_durations()[i] == Some(0.0);
        prop_assert!(
            at_rest || (d - t).abs() <= 1e-9 * t,
            "dof {i} ends at {d}, not at the synchronization time {t}, for {input:?}"
        );
    }
    if let Some(k) = traj.limiting_dof() {
        let tk = traj.min_durations()[k];
        prop_assert!(
            tk.is_some_and(|tk| tk <= t * (1.0 + 1e-12)),
            "limiting dof {k}: {tk:?} against {t}"
        );
    }
    Ok(traj)
}

/// Phase-synchronized motions stay on the line through the start along `dir` (the
/// direction every boundary vector is a multiple of), within 1e-9 of the motion's extent
/// along it (plus the rounding of the positions).
fn on_line<const N: usize>(
    input: &Input<N>,
    traj: &Trajectory<N>,
    dir: &[f64; N],
) -> Result<(), TestCaseError> {
    let norm = dir.iter().map(|x| x * x).sum::<f64>().sqrt();
    let u: Vec<f64> = dir.iter().map(|x| x / norm).collect();
    let floor = (0..N)
        .map(|i| {
            input.current_position[i]
                .abs()
                .max(input.target_position[i].abs())
        })
        .fold(0.0, f64::max)
        * 1e-12;
    let t = traj.duration();
    let mut extent: f64 = 0.0;
    let mut worst: f64 = 0.0;
    for k in 0..=100 {
        let s = traj.at_time(t * k as f64 / 100.0);
        let off: Vec<f64> = (0..N)
            .map(|i| s.position[i] - input.current_position[i])
            .collect();
        let along = off.iter().zip(&u).map(|(o, u)| o * u).sum::<f64>();
        let perp = off
            .iter()
            .zip(&u)
            .map(|(o, u)| (o - along * u).powi(2))
            .sum::<f64>()
            .sqrt();
        extent = extent.max(along.abs());
        worst = worst.max(perp);
    }
    prop_assert!(
        worst <= 1e-9 * extent + floor,
        "{worst} off the line, extent {extent}"
    );
    Ok(())
}

macro_rules! sync_props {
    ($($name:ident: $n:literal),*) => {
        proptest! {
            #![proptest_config(common::proptest_config(DEFAULT_CASES))]
            $(
                #[test]
                fn $name(dofs in dofs::<$n>(any_dof()), min_frac in 0.0f64..2.0, with_min in prop::bool::weighted(0.1)) {
                    let mut input = input_of(&dofs);
                    synchronized(&input)?;
                    if with_min {
                        let t = Otg::<$n>::new(0.001).calculate(&input).map(|t| t.duration()).unwrap_or(0.0);
                        input.minimum_duration = Some((t * min_frac).min(1e12));
                        synchronized(&input)?;
                    }
                }
            )*
        }
    };
}

sync_props!(two_dofs: 2, three_dofs: 3, four_dofs: 4, five_dofs: 5, six_dofs: 6, seven_dofs: 7);

proptest! {
    #![proptest_config(common::proptest_config(DEFAULT_CASES))]

    /// Collinear boundary states (a direction times per-DOF factors): phase synchronization
    /// succeeds where the scaled copies fit the limits, and the motion stays on the line.
    #[test]
    fn phase_on_the_line(
        lead in dof(1e-1, 1e1, 1e2),
        factors in prop::array::uniform3(-1.0f64..1.0),
        slack in prop::array::uniform3(strategies::log_uniform(1.0, 4.0)),
    ) {
        // Symmetric limits: a factor of either sign then keeps a copy within them.
        let mut lead = lead;
        lead.lim.vmin = -lead.lim.vmax;
        lead.lim.amin = -lead.lim.amax;
        prop_assume!(common::current_inside(lead.v0, lead.a0, &lead.lim));
        prop_assume!(common::target_valid(lead.vf, lead.af, &lead.lim));
        let mut dofs = [lead; 4];
        for (k, (&f, &s)) in factors.iter().zip(&slack).enumerate() {
            let d = &mut dofs[k + 1];
            d.p0 = lead.p0 * f;
            d.pf = lead.p0 * f + (lead.pf - lead.p0) * f;
            d.v0 = lead.v0 * f;
            d.a0 = lead.a0 * f;
            d.vf = lead.vf * f;
            d.af = lead.af * f;
            d.lim.vmax = lead.lim.vmax * s;
            d.lim.vmin = lead.lim.vmin * s;
            d.lim.amax = lead.lim.amax * s;
            d.lim.amin = lead.lim.amin * s;
            d.lim.jmax = lead.lim.jmax * s;
        }
        let mut input = input_of(&dofs);
        input.synchronization = Synchronization::Phase;
        let traj = synchronized(&input)?;
        prop_assert!(traj.phase_synchronized(), "not phase-synchronized: {input:?}");
        on_line(&input, &traj, &[1.0, factors[0], factors[1], factors[2]])?;
        // Time synchronization of the same input ends at the same time.
        input.synchronization = Synchronization::Time;
        let time = synchronized(&input)?;
        prop_assert!((time.duration() - traj.duration()).abs() <= 1e-12 * traj.duration());
    }

    /// A disabled DOF keeps its motion (constant acceleration) and does not count; the
    /// others synchronize as without it.
    #[test]
    fn disabled_dofs_keep_their_motion(dofs in dofs::<3>(any_dof()), off in 0usize..3) {
        let mut input = input_of(&dofs);
        input.enabled[off] = false;
        let traj = synchronized(&input)?;
        let (p, v, a) = (input.current_position[off], input.current_velocity[off], input.current_acceleration[off]);
        let t = 0.5;
        let s = traj.profiles()[off].at_time(t);
        prop_assert!((s.position - (p + v * t + 0.5 * a * t * t)).abs() <= 1e-12 * (1.0 + p.abs() + v.abs() + a.abs()));
        prop_assert!(s.acceleration == a && s.jerk == 0.0);
        prop_assert!(traj.min_durations()[off] == Some(0.0) && traj.limiting_dof() != Some(off));
    }

    /// Whole cycles: the synchronization time is a multiple of the cycle, every DOF ends
    /// there.
    #[test]
    fn discrete_durations(dofs in dofs::<3>(any_dof()), cycle in strategies::log_uniform(1e-4, 1e-1)) {
        let mut input = input_of(&dofs);
        input.duration_discretization = DurationDiscretization::Discrete;
        let traj = Otg::<3>::new(cycle).calculate(&input).map_err(|e| TestCaseError::fail(format!("{e} for cycle {cycle}, {input:?}")))?;
        common::check_trajectory(&input, &traj).map_err(|e| TestCaseError::fail(format!("{e} for {input:?}")))?;
        let n = traj.duration() / cycle;
        prop_assert!((n - n.round()).abs() <= 1e-9 * n.max(1.0), "{} s is {n} cycles", traj.duration());
        let own = Otg::<3>::new(cycle).min_durations(&input).map_err(|e| TestCaseError::fail(format!("{e} for {input:?}")))?;
        let cont = own.iter().copied().fold(0.0, f64::max);
        prop_assert!(traj.duration() >= cont * (1.0 - 1e-12));
    }
}

/// Each DOF of `input` alone, unsynchronized: what rounding a state of its profile to f64
/// can change its minimum time by ([`common::rounding_sensitivity`]).
fn sensitivity<const N: usize>(input: &Input<N>) -> f64 {
    (0..N)
        .map(|i| {
            let d = Dof::of(input, i);
            let one = input_of(&[d]);
            Otg::<1>::new(0.001)
                .calculate(&one)
                .map(|t| common::rounding_sensitivity(&one, &t))
                .unwrap_or(0.0)
        })
        .fold(0.0, f64::max)
}

proptest! {
    #![proptest_config(common::proptest_config(DEFAULT_CASES))]

    /// Step-through replanning: from the state at time t of a synchronized trajectory, the
    /// synchronization time of the same targets is the remaining duration (the limiting
    /// DOF's remainder is time-optimal, and every other DOF can take that duration). Targets
    /// at rest, states inside the limits.
    #[test]
    fn replanning_keeps_the_synchronization_time(
        dofs in dofs::<3>(dof(1e-1, 1e1, 1e2)),
        frac in 0.0..1.0f64,
    ) {
        let dofs = dofs.map(|d| Dof { vf: 0.0, af: 0.0, ..d });
        let input = input_of(&dofs);
        let traj = synchronized(&input)?;
        let full = traj.duration();
        let t = frac * full;
        let s = traj.at_time(t);
        let mut again = input;
        again.current_position = s.position;
        again.current_velocity = s.velocity;
        again.current_acceleration = s.acceleration;
        let rest = synchronized(&again)?;
        let tol = 1e-9 * full + sensitivity(&input);
        let diff = rest.duration() - (full - t);
        prop_assert!(
            diff.abs() <= tol,
            "replanned at {t} of {full}: {} instead of {} (diff {diff:e}, tolerance {tol:e}) for {again:?}; original {input:?}",
            rest.duration(),
            full - t
        );
    }
}
