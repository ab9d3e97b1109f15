//! Helpers shared by the integration tests.
#![allow(dead_code)]

use otg::{Input, Trajectory};

/// One row of a reference file written by `tools/gen_reference.py`.
#[derive(Clone, Debug)]
pub struct Case {
    pub id: usize,
    pub kind: String,
    pub input: Input<1>,
    /// Ruckig's duration, `None` where Ruckig failed.
    pub duration: Option<f64>,
    pub result: i64,
}

pub fn read_reference(path: &str) -> Vec<Case> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut out = Vec::new();
    let mut header = true;
    for line in text.lines() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        if header {
            header = false;
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 15, "bad line {line}");
        let x = |k: usize| -> f64 { f[k].parse().unwrap_or_else(|_| panic!("bad float {}", f[k])) };
        let mut input = Input::new([x(8)], [x(10)], [x(12)]);
        input.current_position = [x(2)];
        input.current_velocity = [x(3)];
        input.current_acceleration = [x(4)];
        input.target_position = [x(5)];
        input.target_velocity = [x(6)];
        input.target_acceleration = [x(7)];
        input.min_velocity = Some([x(9)]);
        input.min_acceleration = Some([x(11)]);
        let result: i64 = f[13].parse().unwrap_or(-1);
        let d = x(14);
        out.push(Case {
            id: f[0].parse().unwrap_or(0),
            kind: f[1].to_string(),
            input,
            duration: if result >= 0 && d.is_finite() { Some(d) } else { None },
            result,
        });
    }
    out
}

/// Checks a trajectory against its input by dense sampling: starts at the current state,
/// ends at the target, stays inside the limits, continuous, and `at_time` agrees with the
/// segment integration. Returns a description of the first violation.
pub fn check_trajectory<const N: usize>(input: &Input<N>, traj: &Trajectory<N>) -> Result<(), String> {
    let rel = |x: f64, s: f64| x.abs() / s.max(1e-300);
    for i in 0..N {
        let prof = &traj.profiles()[i];
        let vmax = input.max_velocity[i];
        let vmin = input.min_velocity.map_or(-vmax, |m| m[i]);
        let amax = input.max_acceleration[i];
        let amin = input.min_acceleration.map_or(-amax, |m| m[i]);
        let jmax = input.max_jerk[i];
        let (p0, v0, a0) = (input.current_position[i], input.current_velocity[i], input.current_acceleration[i]);
        let (pf, vf, af) = (input.target_position[i], input.target_velocity[i], input.target_acceleration[i]);
        let s0 = prof.at_time(0.0);
        if s0.position != p0 || s0.velocity != v0 || s0.acceleration != a0 {
            return Err(format!("dof {i}: does not start at the current state: {s0:?}"));
        }
        let vs = (vmax - vmin).max(v0.abs());
        let as_ = amax - amin;
        // End: integrate the segments exactly and compare with the target.
        let (mut p, mut v, mut a) = (p0, v0, a0);
        let mut pscale = p0.abs().max(pf.abs());
        let mut t_acc = 0.0;
        for s in prof.segments() {
            if s.duration < 0.0 || !s.duration.is_finite() {
                return Err(format!("dof {i}: bad segment duration {}", s.duration));
            }
            if s.jerk.abs() > jmax * (1.0 + 1e-12) {
                return Err(format!("dof {i}: jerk {} beyond {jmax}", s.jerk));
            }
            // continuity: the segment starts where the previous ended
            let cont_p = rel(s.position - p, pscale.max(1.0));
            let cont_v = rel(s.velocity - v, vs);
            let cont_a = rel(s.acceleration - a, as_);
            if cont_p > 1e-12 || cont_v > 1e-12 || cont_a > 1e-12 {
                return Err(format!("dof {i}: discontinuity at t={t_acc}"));
            }
            let t = s.duration;
            p = s.position + t * (s.velocity + t * (0.5 * s.acceleration + t * s.jerk / 6.0));
            v = s.velocity + t * (s.acceleration + 0.5 * t * s.jerk);
            a = s.acceleration + t * s.jerk;
            pscale = pscale.max(p.abs()).max(s.position.abs() + t * (s.velocity.abs() + t * (0.5 * s.acceleration.abs() + t * s.jerk.abs() / 6.0)));
            t_acc += t;
        }
        if rel(p - pf, pscale) > 1e-8 || rel(v - vf, vs) > 1e-9 || rel(a - af, as_) > 1e-9 {
            return Err(format!("dof {i}: ends at ({p}, {v}, {a}), target ({pf}, {vf}, {af})"));
        }
        if (t_acc - prof.duration()).abs() > 1e-12 * prof.duration().max(1.0) {
            return Err(format!("dof {i}: segment durations do not add up"));
        }
        // Limits, by dense sampling plus the analytic extrema.
        let d = prof.duration();
        let n = 200;
        let vtol = 1e-9 * vs;
        let atol = 1e-9 * as_;
        for k in 0..=n {
            let t = d * k as f64 / n as f64;
            let s = prof.at_time(t);
            if s.velocity > vmax + vtol || s.velocity < vmin - vtol {
                return Err(format!("dof {i}: velocity {} beyond limits at t={t}", s.velocity));
            }
            if s.acceleration > amax + atol || s.acceleration < amin - atol {
                return Err(format!("dof {i}: acceleration {} beyond limits at t={t}", s.acceleration));
            }
            if s.jerk.abs() > jmax * (1.0 + 1e-12) {
                return Err(format!("dof {i}: jerk beyond limit at t={t}"));
            }
        }
        for s in prof.segments() {
            let a_end = s.acceleration + s.jerk * s.duration;
            if s.jerk != 0.0 && (s.acceleration < 0.0) != (a_end < 0.0) {
                let v_ext = s.velocity - s.acceleration * s.acceleration / (2.0 * s.jerk);
                if v_ext > vmax + vtol || v_ext < vmin - vtol {
                    return Err(format!("dof {i}: velocity extremum {v_ext} beyond limits"));
                }
            }
        }
        let e = prof.at_time(d);
        if e.position != pf || e.velocity != vf || e.acceleration != af {
            return Err(format!("dof {i}: end state is not exactly the target"));
        }
    }
    Ok(())
}
