//! The trajectory oracle: what every trajectory must satisfy, checked by sampling and by
//! integrating its segments, and the rounding bound of the principle-of-optimality tests.

use otg::{Input, Trajectory};

use super::inputs::Limits;

/// Checks a trajectory against its input by dense sampling: starts at the current state,
/// ends at the target, stays inside the limits, continuous, and `at_time` agrees with the
/// segment integration. Returns a description of the first violation.
pub fn check_trajectory<const N: usize>(
    input: &Input<N>,
    traj: &Trajectory<N>,
) -> Result<(), String> {
    let rel = |x: f64, s: f64| x.abs() / s.max(1e-300);
    for i in 0..N {
        let prof = &traj.profiles()[i];
        if !input.enabled[i] {
            continue;
        }
        let vmax = input.max_velocity[i];
        let vmin = input.min_velocity.map_or(-vmax, |m| m[i]);
        let amax = input.max_acceleration[i];
        let amin = input.min_acceleration.map_or(-amax, |m| m[i]);
        let jmax = input.max_jerk[i];
        let (p0, v0, a0) = (
            input.current_position[i],
            input.current_velocity[i],
            input.current_acceleration[i],
        );
        let (pf, vf, af) = (
            input.target_position[i],
            input.target_velocity[i],
            input.target_acceleration[i],
        );
        let s0 = prof.at_time(0.0);
        if s0.position != p0 || s0.velocity != v0 || s0.acceleration != a0 {
            return Err(format!(
                "dof {i}: does not start at the current state: {s0:?}"
            ));
        }
        // Rounding scale: the largest velocity and acceleration the trajectory passes
        // through (a brake from far beyond the limits swings far; f64 keeps 1e-16 of that).
        let vs = prof
            .segments()
            .iter()
            .fold((vmax - vmin).max(v0.abs()), |m, s| m.max(s.velocity.abs()));
        let as_ = prof
            .segments()
            .iter()
            .fold((amax - amin).max(a0.abs()), |m, s| {
                m.max(s.acceleration.abs())
            });
        // Continuity scale: the positions the whole walk passes and the distance it
        // covers (a profile's last segments are integrated back from the target, so their
        // starts carry the rounding of the walk after them too).
        let walk = prof
            .segments()
            .iter()
            .fold(p0.abs().max(pf.abs()).max(1.0), |m, s| {
                let t = s.duration;
                m.max(s.position.abs())
                    + t * (s.velocity.abs()
                        + t * (0.5 * s.acceleration.abs() + t * s.jerk.abs() / 6.0))
            });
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
            let cont_p = rel(s.position - p, walk);
            let cont_v = rel(s.velocity - v, vs);
            let cont_a = rel(s.acceleration - a, as_);
            if cont_p > 1e-12 || cont_v > 1e-12 || cont_a > 1e-12 {
                return Err(format!("dof {i}: discontinuity at t={t_acc}"));
            }
            let t = s.duration;
            p = s.position + t * (s.velocity + t * (0.5 * s.acceleration + t * s.jerk / 6.0));
            v = s.velocity + t * (s.acceleration + 0.5 * t * s.jerk);
            a = s.acceleration + t * s.jerk;
            pscale = pscale.max(p.abs()).max(
                s.position.abs()
                    + t * (s.velocity.abs()
                        + t * (0.5 * s.acceleration.abs() + t * s.jerk.abs() / 6.0)),
            );
            t_acc += t;
        }
        // Drift: a velocity rounded to an ulp of the largest before it, over each segment.
        let mut vpeak: f64 = 0.0;
        let drift: f64 = prof
            .segments()
            .iter()
            .map(|s| {
                vpeak = vpeak.max(s.velocity.abs());
                s.duration * vpeak
            })
            .sum();
        let pscale = pscale.max(1e-5 * drift);
        if rel(p - pf, pscale) > 1e-8 || rel(v - vf, vs) > 1e-9 || rel(a - af, as_) > 1e-9 {
            return Err(format!(
                "dof {i}: ends at ({p}, {v}, {a}), target ({pf}, {vf}, {af})"
            ));
        }
        // A synchronized profile may rest on its end state for up to 1e-9 of its duration,
        // or of the cycle time (1 ms here) where that is longer (its segment sum a
        // rounding error short of the synchronization time, `tolerance::near_below`).
        if t_acc > prof.duration() * (1.0 + 1e-12) + 1e-300
            || t_acc < prof.duration() - 2e-9 * prof.duration().max(1e-3)
        {
            return Err(format!("dof {i}: segment durations do not add up"));
        }
        // Limits, by dense sampling plus the analytic extrema, after the intermediate
        // segments that bring a state beyond the limits back inside.
        let n_brake: usize = prof.intermediate().iter().map(|&p| piece_len(p)).sum();
        let t_brake: f64 = prof
            .segments()
            .iter()
            .take(n_brake)
            .map(|s| s.duration)
            .sum();
        let d = prof.duration();
        let n = 200;
        let vtol = 1e-9 * vs;
        let atol = 1e-9 * as_;
        for k in 0..=n {
            // Clamped: d * k / n may round one ulp beyond the end, where the state is
            // extrapolated at constant acceleration (and may leave the limits).
            let t = (t_brake + (d - t_brake) * k as f64 / n as f64).min(d);
            let s = prof.at_time(t);
            if s.velocity > vmax + vtol || s.velocity < vmin - vtol {
                return Err(format!(
                    "dof {i}: velocity {} beyond limits at t={t}",
                    s.velocity
                ));
            }
            if s.acceleration > amax + atol || s.acceleration < amin - atol {
                return Err(format!(
                    "dof {i}: acceleration {} beyond limits at t={t}",
                    s.acceleration
                ));
            }
            if s.jerk.abs() > jmax * (1.0 + 1e-12) {
                return Err(format!("dof {i}: jerk beyond limit at t={t}"));
            }
        }
        for s in prof.segments().iter().skip(n_brake) {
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

/// Number of segments each intermediate piece consists of.
pub fn piece_len(p: otg::Intermediate) -> usize {
    use otg::Intermediate;
    match p {
        Intermediate::NegLin | Intermediate::PosLin => 1,
        Intermediate::PosLinNegLin | Intermediate::PosLinHld => 2,
        Intermediate::PosLinHldNegLin => 3,
        _ => unreachable!("unknown piece"),
    }
}

/// How much the minimum duration from a state may change when the state is rounded to
/// `f64`: the bound used by the principle-of-optimality tests.
///
/// The minimum time is not Lipschitz in the state. Near a switching surface, or at an
/// active acceleration limit, a position error δp changes it by up to about
/// `T·(δp/P)^(1/3)`, a velocity error δv by `T·(δv/V)^(1/2)` and an acceleration error
/// δa by `T·δa/A` (T = amax/J, V = amax²/J, P = amax³/J², the time, velocity and position
/// units of the DOF). A state returned by `at_time` carries rounding errors of a few ulp
/// of the largest position, velocity and acceleration the trajectory passes through; Ruckig
/// gives the same (longer or shorter) durations from such states as this crate does.
pub fn rounding_sensitivity(input: &Input<1>, traj: &Trajectory<1>) -> f64 {
    let l = Limits::of(input, 0);
    let prof = &traj.profiles()[0];
    let (mut p, mut v, mut a) = (
        input.target_position[0].abs(),
        input.target_velocity[0].abs().max(l.vmax - l.vmin),
        l.amax - l.amin,
    );
    for s in prof.segments() {
        // The excursion inside the segment, not only its start: a long hold can swing far
        // out and back between two starts near zero.
        let t = s.duration;
        let reach =
            t * (s.velocity.abs() + t * (0.5 * s.acceleration.abs() + t * s.jerk.abs() / 6.0));
        p = p.max(s.position.abs() + reach);
        v = v.max(s.velocity.abs());
        a = a.max(s.acceleration.abs());
    }
    let e = p.max(prof.end_state().position.abs());
    // Some ulp: at_time rounds p + t (v + t (a/2 + t j/6)), and the segment starts carry
    // the rounding of integrating up to twelve segments one after another (seen: 40 ulp of
    // the largest position after a 1.1e3 s motion).
    let ulps = 64.0 * f64::EPSILON;
    let (tu, vu, pu) = (
        l.amax / l.jmax,
        l.amax * l.amax / l.jmax,
        l.amax.powi(3) / l.jmax.powi(2),
    );
    2.0 * tu * ((ulps * e / pu).cbrt() + (ulps * v / vu).sqrt() + ulps * a / l.amax)
}
