//! Durations against the committed Ruckig reference data (`tools/gen_reference.py`).

mod common;

use otg::Otg;

#[test]
fn durations_equal_ruckig_in_limits() {
    let cases = common::read_reference(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/reference_1dof.csv"
    ));
    assert!(
        cases.len() >= 20_000,
        "reference data too small: {}",
        cases.len()
    );
    let otg = Otg::<1>::new(0.001);
    let mut failures = Vec::new();
    let mut ruckig_failed = 0;
    let mut worst: f64 = 0.0;
    let mut ruckig_slower = 0;
    for c in &cases {
        match otg.calculate(&c.input) {
            Err(e) => failures.push(format!("case {} ({}): error {e}", c.id, c.kind)),
            Ok(traj) => {
                if let Err(e) = common::check_trajectory(&c.input, &traj) {
                    failures.push(format!("case {} ({}): invalid: {e}", c.id, c.kind));
                    continue;
                }
                match c.duration {
                    None => ruckig_failed += 1,
                    Some(d) => {
                        let ours = traj.duration();
                        let rel = (ours - d).abs() / d.max(1e-300);
                        let rel = if d == 0.0 { ours } else { rel };
                        if ours < d && rel > 1e-9 && ruckig_suboptimal_class(&c.input) {
                            // Ruckig is slower on these, and our trajectory has been checked
                            // valid above: current state equal to the target (duration 0 is
                            // optimal), or a braking velocity exactly on the velocity limit
                            // (Ruckig brakes first, as if the state were beyond the limit).
                            ruckig_slower += 1;
                            continue;
                        }
                        worst = worst.max(rel);
                        if rel > 1e-9 {
                            failures.push(format!(
                                "case {} ({}): duration {} vs ruckig {d} (rel {rel:e}), profile {}",
                                c.id,
                                c.kind,
                                traj.duration(),
                                traj.profiles()[0].kind()
                            ));
                        }
                    }
                }
            }
        }
    }
    println!(
        "{} cases: {} where ruckig failed (ours valid), {} where ruckig is slower (ours valid), \
         worst relative difference elsewhere {worst:e}",
        cases.len(),
        ruckig_failed,
        ruckig_slower
    );
    assert!(
        ruckig_failed > 0,
        "the reference data should record Ruckig's failures"
    );
    common::report(&failures, cases.len(), 30);
}

/// At the target already, or braking velocity exactly on a velocity limit.
fn ruckig_suboptimal_class(input: &otg::Input<1>) -> bool {
    let (v, a, j) = (
        input.current_velocity[0],
        input.current_acceleration[0],
        input.max_jerk[0],
    );
    let at_target = input.current_position == input.target_position
        && input.current_velocity == input.target_velocity
        && input.current_acceleration == input.target_acceleration;
    let vmax = input.max_velocity[0];
    let vmin = input.min_velocity.map_or(-vmax, |m| m[0]);
    let b = v + a * a.abs() / (2.0 * j);
    let on_limit = (b - vmax).abs() <= 1e-12 * vmax || (b - vmin).abs() <= 1e-12 * vmin.abs();
    at_target || on_limit
}
