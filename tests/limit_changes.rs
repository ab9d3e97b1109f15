//! Abrupt limit changes in closed loop (Kröger 2012's time-variant constraints): the
//! controller steps cycle by cycle and, at random cycles, cuts or raises the velocity,
//! acceleration and jerk limits (to between 10 % and 10×). The output must stay continuous
//! (every cycle's change within what the jerk limit in force allows), once inside the new
//! limits (eqs. 10 and 11) it must never leave them, and the target must be reached.
//!
//! `OTG_LIMIT_CHANGE_RUNS` scales the number of random runs (default 200).

use otg::{Input, Otg, Status};

#[path = "../examples/common/rng.rs"]
mod rng;

use rng::Rng;

fn inside(v: f64, a: f64, vmax: f64, amax: f64, jmax: f64, tol: f64) -> bool {
    let b = v + a * a.abs() / (2.0 * jmax);
    v.abs() <= vmax * (1.0 + tol) && a.abs() <= amax * (1.0 + tol) && b.abs() <= vmax * (1.0 + tol)
}

fn run(seed: u64) -> Result<(), String> {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let dt = 0.001;
    let (vmax0, amax0, jmax0) = (
        rng.log_uniform(0.5, 2.0),
        rng.log_uniform(1.0, 4.0),
        rng.log_uniform(5.0, 40.0),
    );
    let mut input = Input::<1>::new([vmax0], [amax0], [jmax0]);
    input.current_position = [rng.uniform(-1.0, 1.0)];
    input.target_position = [rng.uniform(-2.0, 2.0)];
    // Target velocity: a fraction of the smallest velocity limit the run may set, and zero
    // acceleration, so that the target stays valid under every limit change.
    input.target_velocity = [rng.uniform(-0.05, 0.05) * vmax0];
    let mut otg = Otg::<1>::new(dt);
    let changes: Vec<usize> = (0..rng.uniform(1.0, 4.0) as usize)
        .map(|_| rng.uniform(0.0, 3000.0) as usize)
        .collect();
    let (mut p, mut v, mut a) = (input.current_position[0], 0.0, 0.0);
    let mut was_inside = true;
    // A cut of the jerk limit while the acceleration is far above the new acceleration limit
    // can force a long excursion (the acceleration cannot fall faster than the jerk allows),
    // and a cut velocity limit makes the way back slow: allow up to 5000 s.
    for cycle in 0..5_000_000 {
        if changes.contains(&cycle) {
            input.max_velocity = [vmax0 * rng.log_uniform(0.1, 10.0)];
            input.max_acceleration = [amax0 * rng.log_uniform(0.1, 10.0)];
            input.max_jerk = [jmax0 * rng.log_uniform(0.1, 10.0)];
            // Keep the target valid: |vf| <= vmax.
            input.target_velocity[0] =
                input.target_velocity[0].clamp(-input.max_velocity[0], input.max_velocity[0]);
            was_inside = false;
        }
        let (vmax, amax, jmax) = (
            input.max_velocity[0],
            input.max_acceleration[0],
            input.max_jerk[0],
        );
        input.current_position = [p];
        input.current_velocity = [v];
        input.current_acceleration = [a];
        let out = otg
            .step(&input)
            .map_err(|e| format!("cycle {cycle}: {e}"))?;
        // (The safety layer would hide a solver failure, which this test exists to find.)
        if let Some(f) = out.fallback {
            return Err(format!("cycle {cycle}: {}", f.error));
        }
        let (np, nv, na) = (
            out.new_position[0],
            out.new_velocity[0],
            out.new_acceleration[0],
        );
        // Continuity: one cycle of motion with |jerk| <= jmax.
        let da_max = jmax * dt * (1.0 + 1e-9) + 1e-12 * amax;
        if (na - a).abs() > da_max {
            return Err(format!(
                "cycle {cycle}: acceleration jumps {a} -> {na} (limit {da_max})"
            ));
        }
        let dv_max = (a.abs() + jmax * dt) * dt * (1.0 + 1e-9) + 1e-12 * vmax;
        if (nv - v).abs() > dv_max {
            return Err(format!("cycle {cycle}: velocity jumps {v} -> {nv}"));
        }
        let dp_max =
            (v.abs() + (a.abs() + jmax * dt) * dt) * dt * (1.0 + 1e-9) + 1e-12 * (1.0 + p.abs());
        if (np - p).abs() > dp_max {
            return Err(format!("cycle {cycle}: position jumps {p} -> {np}"));
        }
        let now_inside = inside(nv, na, vmax, amax, jmax, 1e-9);
        if was_inside && !now_inside {
            return Err(format!(
                "cycle {cycle}: left the limits: v {nv} a {na} (vmax {vmax}, amax {amax}, jmax {jmax})"
            ));
        }
        was_inside |= now_inside;
        (p, v, a) = (np, nv, na);
        if out.status == Status::Finished && !changes.iter().any(|&c| c > cycle) {
            // Past the end the motion continues at the target velocity (zero acceleration).
            let (pf, vf) = (input.target_position[0], input.target_velocity[0]);
            let expect = pf + vf * (out.time - out.duration);
            if (p - expect).abs() > 1e-12 * (1.0 + pf.abs()) || v != vf || a != 0.0 {
                return Err(format!(
                    "finished at ({p}, {v}, {a}), expected ({expect}, {vf}, 0)"
                ));
            }
            return Ok(());
        }
    }
    let tr = otg.trajectory().map(|t| {
        (
            t.duration(),
            t.profiles()[0].kind(),
            t.profiles()[0].intermediate().len(),
        )
    });
    Err(format!(
        "target not reached in 5000 s: state ({p}, {v}, {a}), limits {:?} {:?} {:?}, target {:?} {:?}, trajectory {tr:?}",
        input.max_velocity,
        input.max_acceleration,
        input.max_jerk,
        input.target_position,
        input.target_velocity
    ))
}

#[test]
fn abrupt_limit_changes_in_closed_loop() {
    let runs: u64 = std::env::var("OTG_LIMIT_CHANGE_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    let failures: Vec<String> = (0..runs)
        .filter_map(|s| run(s).err().map(|e| format!("seed {s}: {e}")))
        .collect();
    for f in failures.iter().take(10) {
        println!("{f}");
    }
    assert!(
        failures.is_empty(),
        "{} of {runs} runs failed",
        failures.len()
    );
}
