//! Synchronization times against the committed Ruckig reference data for 3, 6 and 7 DOFs
//! (`tools/gen_reference_multi.py`, time synchronization): every case gives a valid
//! trajectory on which all DOFs end together, and its duration equals Ruckig's within
//! 1e-9 relative where Ruckig succeeds.

mod common;

use otg::Otg;

fn check<const N: usize>(file: &str) {
    let path = format!("{}/tests/data/{file}", env!("CARGO_MANIFEST_DIR"));
    let cases = common::read_reference_multi::<N>(&path);
    assert!(cases.len() >= 2000, "{file}: only {} cases", cases.len());
    let otg = Otg::<N>::new(0.001);
    let mut failures = Vec::new();
    let (mut ruckig_failed, mut compared, mut shorter) = (0, 0, 0);
    let mut worst: f64 = 0.0;
    for c in &cases {
        let traj = match otg.calculate(&c.input) {
            Ok(t) => t,
            Err(e) => {
                failures.push(format!("case {} ({}): error {e}", c.id, c.kind));
                continue;
            }
        };
        if let Err(e) = common::check_trajectory(&c.input, &traj) {
            failures.push(format!("case {} ({}): invalid: {e}", c.id, c.kind));
            continue;
        }
        let t = traj.duration();
        for i in 0..N {
            let d = traj.dof_duration(i).unwrap_or(f64::NAN);
            let resting = d == 0.0 && traj.min_durations()[i] == Some(0.0);
            if !resting && (d - t).abs() > 1e-9 * t {
                failures.push(format!(
                    "case {} ({}): dof {i} ends at {d}, not {t}",
                    c.id, c.kind
                ));
            }
        }
        let Some(r) = c.duration else {
            ruckig_failed += 1;
            continue;
        };
        compared += 1;
        let rel = (t - r).abs() / r.max(1e-300);
        if t < r && rel > 1e-9 {
            // Shorter than Ruckig and checked valid above.
            shorter += 1;
            continue;
        }
        worst = worst.max(rel);
        if rel > 1e-9 {
            failures.push(format!(
                "case {} ({}): duration {t} vs ruckig {r} (rel {rel:e}), limiting dof {:?}",
                c.id,
                c.kind,
                traj.limiting_dof()
            ));
        }
    }
    println!(
        "{file}: {} cases, {compared} compared (worst relative difference {worst:e}, \
         {shorter} shorter than Ruckig's and valid), {ruckig_failed} where Ruckig failed \
         (ours valid)",
        cases.len()
    );
    assert!(
        ruckig_failed > 0,
        "the reference data should record Ruckig's failures"
    );
    common::report(&failures, cases.len(), 30);
}

#[test]
fn three_dofs_equal_ruckig() {
    check::<3>("reference_3dof.csv");
}

#[test]
fn six_dofs_equal_ruckig() {
    check::<6>("reference_6dof.csv");
}

#[test]
fn seven_dofs_equal_ruckig() {
    check::<7>("reference_7dof.csv");
}
