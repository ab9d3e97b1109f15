//! The input distribution of Ruckig's benchmark (`worst_case --set ruckig`,
//! `examples/common/benchmark_target.rs`), which `tools/timing.sh` times ours and Ruckig
//! on: the generator draws what it claims, and ours solves every input of it validly.
//! `OTG_CASES` sets the inputs per DOF count (default 300).

mod common;

#[path = "../examples/common/inputs.rs"]
mod inputs;
#[path = "../examples/common/manifolds.rs"]
mod manifolds;

use otg::{Input, Otg};

fn cases() -> usize {
    std::env::var("OTG_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(300)
}

fn set<const N: usize>(count: usize) -> Vec<Input<N>> {
    manifolds::manifold_set::<N>("ruckig", count, inputs::SEED).unwrap_or_default()
}

/// Mean and standard deviation of `xs`.
fn moments(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n;
    (mean, var.sqrt())
}

/// The parts of the distribution that the redraw of invalid targets leaves alone: the
/// current state and both positions (independent of the target's velocity and
/// acceleration), and the ranges of the limits; every target valid.
#[test]
fn draws_ruckigs_distribution() {
    let n = 20_000;
    let set = set::<1>(n);
    assert_eq!(set.len(), n);
    let col = |f: fn(&Input<1>) -> f64| set.iter().map(f).collect::<Vec<f64>>();
    let sigma = |p: f64| (p * (1.0 - p) / n as f64).sqrt();
    for (name, xs) in [
        ("p0", col(|i| i.current_position[0])),
        ("pf", col(|i| i.target_position[0])),
    ] {
        let (mean, sd) = moments(&xs);
        assert!(
            mean.abs() < 5.0 * 4.0 / (n as f64).sqrt(),
            "{name} mean {mean}"
        );
        assert!((sd / 4.0 - 1.0).abs() < 0.03, "{name} sd {sd}");
    }
    for (name, xs, p_nonzero) in [
        ("v0", col(|i| i.current_velocity[0]), 0.9),
        ("a0", col(|i| i.current_acceleration[0]), 0.8),
    ] {
        let nonzero: Vec<f64> = xs.iter().copied().filter(|&x| x != 0.0).collect();
        let share = nonzero.len() as f64 / n as f64;
        assert!(
            (share - p_nonzero).abs() < 5.0 * sigma(p_nonzero),
            "{name} nonzero share {share}"
        );
        let (mean, sd) = moments(&nonzero);
        assert!(mean.abs() < 0.05, "{name} mean {mean}");
        assert!((sd / 0.8 - 1.0).abs() < 0.03, "{name} sd {sd}");
    }
    // (Some targets are redrawn, so their zero shares only bound Ruckig's from above.)
    let zero = |f: fn(&Input<1>) -> f64| set.iter().filter(|i| f(i) == 0.0).count() as f64;
    assert!(zero(|i| i.target_velocity[0]) / n as f64 > 0.3 - 5.0 * sigma(0.3));
    assert!(zero(|i| i.target_acceleration[0]) / n as f64 > 0.4 - 5.0 * sigma(0.4));
    for i in &set {
        let (vf, af, j) = (
            i.target_velocity[0],
            i.target_acceleration[0],
            i.max_jerk[0],
        );
        let (vmax, amax) = (i.max_velocity[0], i.max_acceleration[0]);
        assert!((0.1..12.0).contains(&j), "jerk {j}");
        assert!(
            (0.1..12.0).contains(&(vmax - vf.abs())),
            "vmax {vmax}, vf {vf}"
        );
        assert!(
            (0.1..12.0).contains(&(amax - af.abs())),
            "amax {amax}, af {af}"
        );
        assert!(common::target_valid(
            vf,
            af,
            &common::Limits::symmetric(vmax, amax, j)
        ));
    }
}

fn solves_all<const N: usize>() {
    let otg = Otg::<N>::new(0.001);
    for (k, input) in set::<N>(cases()).iter().enumerate() {
        let traj = otg
            .calculate(input)
            .unwrap_or_else(|e| panic!("{N} DOFs, input {k}: {e}"));
        if let Err(e) = common::check_trajectory(input, &traj) {
            panic!("{N} DOFs, input {k}: {e}");
        }
    }
}

/// Every input is solved and the trajectory valid (the timing's `ours.err` stays 0).
#[test]
fn solves_every_input() {
    solves_all::<1>();
    solves_all::<3>();
    solves_all::<6>();
    solves_all::<7>();
}
