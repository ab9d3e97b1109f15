//! The velocity control interface (`ControlInterface::Velocity`, globally and per DOF):
//! against the committed Ruckig reference data (`tools/gen_velocity.py`: 1, 3, 6 DOFs,
//! accelerations inside and beyond the limits, mixed position and velocity DOFs, time and
//! phase synchronization, minimum durations) the durations equal Ruckig's within 1e-9
//! where it succeeds, and every trajectory is valid: a velocity DOF by the check below
//! (starts at its state, ends on its target velocity and acceleration, jerk within ±J,
//! acceleration within its limits once inside, continuous), a position DOF by the
//! oracle. Properties on the manifold: the inoperative interval of a velocity DOF (its
//! accelerations of one sign, dv between the direct ramp's gain and q/J) is skipped, and
//! every duration outside it is taken exactly; the position interface is untouched by the
//! new fields.

#![allow(clippy::needless_range_loop)]

mod common;

use common::strategies::log_uniform;
use otg::{ControlInterface, Input, Otg, Synchronization, Trajectory};
use proptest::prelude::*;

/// One case of `tests/data/velocity_<N>dof.csv`.
struct Case<const N: usize> {
    id: usize,
    kind: String,
    input: Input<N>,
    duration: Option<f64>,
}

fn read<const N: usize>(file: &str) -> Vec<Case<N>> {
    let path = format!("{}/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut out = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 7 + 12 * N, "bad line {line}");
        let x = |k: usize| -> f64 { f[k].parse().unwrap_or_else(|_| panic!("bad {}", f[k])) };
        let col = |field: usize| -> [f64; N] { std::array::from_fn(|i| x(7 + 12 * i + field)) };
        let mut input = common::input_of_columns(col);
        let ci: Vec<ControlInterface> = f[2]
            .chars()
            .map(|c| match c {
                'v' => ControlInterface::Velocity,
                'p' => ControlInterface::Position,
                _ => panic!("unknown interface {c}"),
            })
            .collect();
        if ci.iter().all(|&c| c == ControlInterface::Velocity) {
            input.control_interface = ControlInterface::Velocity;
        } else {
            input.per_dof_control_interface = Some(ci.try_into().unwrap());
        }
        if f[3] == "phase" {
            input.synchronization = Synchronization::Phase;
        }
        let md = x(4);
        input.minimum_duration = md.is_finite().then_some(md);
        let result: i64 = f[5].parse().unwrap();
        let d = x(6);
        out.push(Case {
            id: f[0].parse().unwrap(),
            kind: f[1].to_string(),
            input,
            duration: (result >= 0 && d.is_finite()).then_some(d),
        });
    }
    out
}

fn is_velocity<const N: usize>(input: &Input<N>, i: usize) -> bool {
    input
        .per_dof_control_interface
        .map_or(input.control_interface, |c| c[i])
        == ControlInterface::Velocity
}

/// The check a velocity DOF needs, by dense sampling and the segments: starts at its
/// state, ends on its target velocity and acceleration, every segment's jerk within ±J,
/// the acceleration within its limits once inside (before: moving towards them at full
/// jerk), continuous (`at_time` agrees with the segments' integration).
fn check_velocity_dof<const N: usize>(
    input: &Input<N>,
    traj: &Trajectory<N>,
    i: usize,
) -> Result<(), String> {
    let prof = &traj.profiles()[i];
    let amax = input.max_acceleration[i];
    let amin = input.min_acceleration.map_or(-amax, |m| m[i]);
    let jmax = input.max_jerk[i];
    let (p0, v0, a0) = (
        input.current_position[i],
        input.current_velocity[i],
        input.current_acceleration[i],
    );
    let (vf, af) = (input.target_velocity[i], input.target_acceleration[i]);
    let atol = 1e-9 * (amax - amin);
    let s0 = prof.at_time(0.0);
    if s0.position != p0
        || (s0.velocity - v0).abs() > 1e-12 * (1.0 + v0.abs())
        || s0.acceleration != a0
    {
        return Err(format!("dof {i}: starts at {s0:?}"));
    }
    let d = traj.duration();
    let mut vscale = v0.abs().max(vf.abs());
    let mut inside = a0 <= amax + atol && a0 >= amin - atol;
    for s in prof.segments() {
        if s.jerk.abs() > jmax * (1.0 + 1e-12) {
            return Err(format!("dof {i}: jerk {} beyond {jmax}", s.jerk));
        }
        let a_end = s.acceleration + s.jerk * s.duration;
        let ok = |a: f64| a <= amax + atol && a >= amin - atol;
        if inside && !ok(a_end) {
            return Err(format!(
                "dof {i}: acceleration {a_end} beyond [{amin}, {amax}]"
            ));
        }
        if !inside {
            // Beyond: towards the limits (at full jerk, or a phase-synchronized DOF at the
            // leading DOF's jerk scaled).
            if s.jerk == 0.0 || (s.acceleration > amax) != (s.jerk < 0.0) {
                return Err(format!("dof {i}: beyond the limits, not braking: {s:?}"));
            }
            inside = ok(a_end);
        }
        vscale = vscale.max(s.velocity.abs()) + (amax - amin) * s.duration;
    }
    let e = prof.at_time(prof.duration());
    if (e.velocity - vf).abs() > 1e-9 * vscale || (e.acceleration - af).abs() > 1e-9 * (amax - amin)
    {
        return Err(format!("dof {i}: ends at {e:?}, not v {vf}, a {af}"));
    }
    // Continuity: sampled against the integration from the previous sample.
    let k = 200;
    let mut prev = prof.at_time(0.0);
    for n in 1..=k {
        let t = d * n as f64 / k as f64;
        let dt = d / k as f64;
        let s = prof.at_time(t);
        let v_pred = prev.velocity + dt * prev.acceleration;
        let vt = 1e-9 * vscale + (amax - amin) * dt + jmax * dt * dt;
        if (s.velocity - v_pred).abs() > vt
            || (s.acceleration - prev.acceleration).abs() > jmax * dt * (1.0 + 1e-9) + atol
        {
            return Err(format!("dof {i}: jump at {t}: {prev:?} -> {s:?}"));
        }
        prev = s;
    }
    Ok(())
}

/// Every DOF's check: the velocity DOFs by [`check_velocity_dof`], the others by the oracle
/// (with the velocity DOFs left out as disabled).
fn check_all<const N: usize>(input: &Input<N>, traj: &Trajectory<N>) -> Result<(), String> {
    let mut positions = *input;
    for i in 0..N {
        if is_velocity(input, i) {
            check_velocity_dof(input, traj, i)?;
            positions.enabled[i] = false;
        }
    }
    common::check_trajectory(&positions, traj)
}

fn check<const N: usize>(file: &str) {
    let cases = read::<N>(file);
    assert!(cases.len() >= 500, "{file}: only {} cases", cases.len());
    let otg = Otg::<N>::new(0.01);
    let (mut failures, mut compared, mut shorter, mut worst) = (Vec::new(), 0, 0, 0.0f64);
    for c in &cases {
        let at = format!("case {} ({})", c.id, c.kind);
        let traj = match otg.calculate(&c.input) {
            Ok(t) => t,
            Err(e) => {
                if c.duration.is_some() {
                    failures.push(format!("{at}: error {e}"));
                }
                continue;
            }
        };
        if let Err(e) = check_all(&c.input, &traj) {
            failures.push(format!("{at}: invalid: {e}"));
            continue;
        }
        let Some(r) = c.duration else { continue };
        compared += 1;
        let rel = (traj.duration() - r).abs() / r.max(1e-300);
        // Shorter and valid beside a position DOF: Ruckig's known suboptimal classes of the
        // position interface (at the target already, a braking velocity on its limit; see
        // tests/reference.rs). Velocity DOFs alone must match.
        if c.kind == "mixed" && traj.duration() < r && rel > 1e-9 {
            shorter += 1;
            continue;
        }
        worst = worst.max(rel);
        if rel > 1e-9 {
            failures.push(format!(
                "{at}: duration {} vs ruckig {r} (rel {rel:e})",
                traj.duration()
            ));
        }
    }
    eprintln!("{file}: {compared} compared ({shorter} shorter than Ruckig), worst rel {worst:e}");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures[..failures.len().min(20)].join("\n")
    );
}

#[test]
fn reference_1dof() {
    check::<1>("velocity_1dof.csv");
}

#[test]
fn reference_3dof() {
    check::<3>("velocity_3dof.csv");
}

#[test]
fn reference_6dof() {
    check::<6>("velocity_6dof.csv");
}

/// A velocity DOF with both accelerations of one sign (`sign`) and dv between the direct
/// ramp's gain and q/J (u in [0, 1) places it): its inoperative interval (t2, t3), from the
/// closed form of the trough levels ±√(q − J·dv) (held at the limit where beyond it).
fn blocked_case(j: f64, amax: f64, u1: f64, uf: f64, u: f64, sign: f64) -> (Input<1>, f64, f64) {
    let (a1, af) = (u1 * amax, uf * amax);
    let (s, q) = (a1 + af, 0.5 * (a1 * a1 + af * af));
    let direct = 0.5 * (a1 + af) * (af - a1).abs() / j;
    let dv = direct + u * (q / j - direct);
    let r = (q - j * dv).max(0.0).sqrt();
    let amin = -amax;
    let t2 = (s - 2.0 * r) / j;
    let t3 = if -r >= amin {
        (s + 2.0 * r) / j
    } else {
        (s - 2.0 * amin) / j + (dv - (q - amin * amin) / j) / amin
    };
    let mut input = Input::<1>::new([1.0], [amax], [j]);
    input.control_interface = ControlInterface::Velocity;
    input.current_velocity = [sign * 0.3];
    input.current_acceleration = [sign * a1];
    input.target_velocity = [sign * (0.3 + dv)];
    input.target_acceleration = [sign * af];
    (input, t2, t3)
}

proptest! {
    #![proptest_config(common::proptest_config(256))]

    /// A minimum duration inside the inoperative interval gives its end; one outside it
    /// (above the minimum) is taken exactly; every trajectory valid.
    #[test]
    fn inoperative_interval_is_skipped(
        j in log_uniform(0.1, 10.0),
        amax in log_uniform(0.1, 10.0),
        u1 in 0.05f64..1.0,
        uf in 0.05f64..1.0,
        u in 0.0f64..0.95,
        w in 0.02f64..0.98,
        up in any::<bool>(),
    ) {
        let sign = if up { 1.0 } else { -1.0 };
        let (mut input, t2, t3) = blocked_case(j, amax, u1, uf, u, sign);
        prop_assume!(t3 - t2 > 1e-6 * t3);
        let otg = Otg::<1>::new(0.01);
        let t_min = otg.min_durations(&input).unwrap()[0];
        prop_assert!(t_min <= t2 * (1.0 + 1e-9), "minimum {t_min} above t2 {t2}");
        // Inside: the end of the interval.
        input.minimum_duration = Some(t2 + w * (t3 - t2));
        let traj = otg.calculate(&input).unwrap();
        prop_assert!((traj.duration() - t3).abs() <= 1e-9 * t3, "{} vs t3 {t3}", traj.duration());
        check_all(&input, &traj).map_err(TestCaseError::fail)?;
        // Outside, between the minimum and t2, and beyond t3: exactly that duration.
        for md in [t_min + w * (t2 - t_min), t3 * (1.0 + 2.0 * w)] {
            input.minimum_duration = Some(md);
            let traj = otg.calculate(&input).unwrap();
            prop_assert!((traj.duration() - md).abs() <= 1e-9 * md, "{} vs {md}", traj.duration());
            check_all(&input, &traj).map_err(TestCaseError::fail)?;
        }
    }

    /// Synchronized with a position DOF of any duration, a velocity DOF from any state
    /// (beyond its acceleration limits too) lasts the position DOF's time or its own
    /// minimum or the end of its interval, and is valid.
    #[test]
    fn any_state_synchronizes(
        j in log_uniform(0.1, 10.0),
        amax in log_uniform(0.1, 10.0),
        ua0 in -3.0f64..3.0,
        uaf in -1.0f64..1.0,
        v0 in -5.0f64..5.0,
        vf in -5.0f64..5.0,
        pf in -20.0f64..20.0,
    ) {
        let mut input = Input::<2>::new([1.0, 2.0], [1.0, amax], [1.0, j]);
        input.per_dof_control_interface =
            Some([ControlInterface::Position, ControlInterface::Velocity]);
        input.target_position = [pf, 1e9];
        input.current_velocity = [0.0, v0];
        input.current_acceleration = [0.0, ua0 * amax];
        input.target_velocity = [0.0, vf];
        input.target_acceleration = [0.0, uaf * amax];
        let otg = Otg::<2>::new(0.01);
        let traj = otg.calculate(&input).unwrap();
        check_all(&input, &traj).map_err(TestCaseError::fail)?;
        let mins = otg.min_durations(&input).unwrap();
        prop_assert!(traj.duration() >= mins[0].max(mins[1]) * (1.0 - 1e-12));
    }
}

/// The new fields leave the position interface bit for bit: a per-DOF array of
/// `Position` is the default.
#[test]
fn position_interface_unchanged() {
    let mut input = Input::<2>::new([1.0, 2.0], [1.0, 3.0], [1.0, 5.0]);
    input.target_position = [3.0, -1.5];
    input.current_velocity = [0.4, -1.0];
    input.target_acceleration = [0.2, 0.0];
    let otg = Otg::<2>::new(0.01);
    let a = otg.calculate(&input).unwrap();
    input.per_dof_control_interface = Some([ControlInterface::Position; 2]);
    let b = otg.calculate(&input).unwrap();
    assert_eq!(a, b);
}

/// Ruckig's validation of a velocity DOF: target position and velocity limits unused (a
/// NaN target position, a target velocity beyond the limit pass), the target acceleration
/// within its limits.
#[test]
fn validation() {
    let mut input = Input::<1>::new([1.0], [1.0], [1.0]);
    input.control_interface = ControlInterface::Velocity;
    input.target_position = [f64::NAN];
    input.target_velocity = [3.0];
    assert_eq!(input.validate(), Ok(()));
    let traj = Otg::<1>::new(0.01).calculate(&input).unwrap();
    assert_eq!(traj.duration(), 4.0); // as Ruckig: 1 s up, 2 s at amax, 1 s down
    input.target_acceleration = [1.5];
    assert!(input.validate().is_err());
}

proptest! {
    #![proptest_config(common::proptest_config(128))]

    /// In whole cycles, velocity DOFs (some with an inoperative interval) beside a position
    /// DOF end on a whole number of cycles, on target.
    #[test]
    fn whole_cycles(
        j in log_uniform(0.1, 10.0),
        amax in log_uniform(0.1, 10.0),
        u1 in 0.05f64..1.0,
        uf in 0.05f64..1.0,
        u in 0.0f64..0.95,
        pf in -5.0f64..5.0,
        vf in -3.0f64..3.0,
    ) {
        let (one, _, _) = blocked_case(j, amax, u1, uf, u, 1.0);
        let mut input = Input::<3>::new([1.0, 1.0, 1.0], [1.0, amax, 2.0], [1.0, j, 3.0]);
        input.per_dof_control_interface = Some([
            ControlInterface::Position,
            ControlInterface::Velocity,
            ControlInterface::Velocity,
        ]);
        input.target_position = [pf, 0.0, 0.0];
        input.current_velocity = [0.0, one.current_velocity[0], 0.5];
        input.current_acceleration = [0.0, one.current_acceleration[0], -1.0];
        input.target_velocity = [0.0, one.target_velocity[0], vf];
        input.target_acceleration = [0.0, one.target_acceleration[0], 0.0];
        input.duration_discretization = otg::DurationDiscretization::Discrete;
        let otg = Otg::<3>::new(0.01);
        let traj = otg.calculate(&input).unwrap();
        let cycles = traj.duration() / 0.01;
        prop_assert!((cycles - cycles.round()).abs() <= 1e-6 * cycles.max(1.0), "{cycles}");
        check_all(&input, &traj).map_err(TestCaseError::fail)?;
    }
}

/// In closed loop (`Otg::step`, the output fed back) a velocity DOF from beyond its
/// acceleration limit, beside a position DOF, finishes on its target velocity and
/// acceleration, every cycle's jerk within the limit.
#[test]
fn closed_loop() {
    let mut input = Input::<2>::new([1.0, 1.0], [1.0, 2.0], [1.0, 5.0]);
    input.per_dof_control_interface =
        Some([ControlInterface::Position, ControlInterface::Velocity]);
    input.target_position = [0.7, 0.0];
    input.current_acceleration = [0.0, -3.0]; // beyond |a| <= 2
    input.target_velocity = [0.0, 1.5];
    // (At rest in acceleration: once finished the state is past the end, where a target
    // acceleration would have moved the velocity on.)
    let mut otg = Otg::<2>::new(0.001);
    for _ in 0..100_000 {
        let out = otg.step(&input).unwrap();
        assert!(out.new_jerk[1].abs() <= 5.0 * (1.0 + 1e-12));
        input.set_current_from(&out);
        if out.status == otg::Status::Finished {
            assert!((input.current_velocity[1] - 1.5).abs() < 1e-9);
            assert!(input.current_acceleration[1].abs() < 1e-9);
            assert!((input.current_position[0] - 0.7).abs() < 1e-9);
            return;
        }
    }
    panic!("not finished");
}
