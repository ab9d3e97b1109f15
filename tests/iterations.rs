//! Bounded iterations: over a random campaign (the worst-case input set of
//! `examples/worst_case.rs` for 1, 3, 6 and 7 DOFs, and the committed reference data), the
//! largest iteration count of every bounded loop of the solver stays within its documented
//! bound, and below it for the loops that must converge before it (a root search that
//! reached its bound would have stopped without converging).
//!
//! Needs the `stats` feature: `cargo test --features stats --test iterations`
//! (`OTG_ITERATION_CASES=<n>` sets the inputs per DOF count, default 2000).
#![cfg(feature = "stats")]

mod common;

#[path = "../examples/common/inputs.rs"]
mod inputs;

use otg::Otg;
use otg::stats::{self, LOOPS, Loop};

fn campaign<const N: usize>(count: usize) {
    let otg = Otg::<N>::new(0.001);
    for input in inputs::inputs::<N>(count) {
        assert!(otg.calculate(&input).is_ok(), "no trajectory for {input:?}");
    }
}

#[test]
fn iterations_stay_under_their_bounds() {
    let count = std::env::var("OTG_ITERATION_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2000);
    stats::reset();
    campaign::<1>(count);
    campaign::<3>(count);
    campaign::<6>(count);
    campaign::<7>(count);
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");
    for file in ["reference_1dof.csv", "reference_beyond_1dof.csv"] {
        let otg = Otg::<1>::new(0.001);
        for c in common::read_reference(&format!("{dir}/{file}")) {
            let _ = otg.calculate(&c.input);
        }
    }
    let otg7 = Otg::<7>::new(0.001);
    for c in common::read_reference_multi::<7>(&format!("{dir}/reference_7dof.csv")) {
        let _ = otg7.calculate(&c.input);
    }
    for l in LOOPS {
        // The synchronization passes and rounds are bounded per DOF.
        let bound = if matches!(l, Loop::SyncPasses | Loop::SyncRounds) {
            7 * l.bound()
        } else {
            l.bound()
        };
        let seen = stats::max(l);
        println!("{l:?}: at most {seen} iterations (bound {bound})");
        // The polish and the edge search are capped by design (the polish hands its
        // candidate to the end-state check; the edge search stops at 1e-18 of its
        // interval): they may reach the cap, never pass it. The others must converge first.
        if matches!(l, Loop::Polish | Loop::Step2Edge) {
            assert!(
                seen <= bound,
                "{l:?} passed its bound of {bound} iterations"
            );
        } else {
            assert!(
                seen < bound,
                "{l:?} reached its bound of {bound} iterations"
            );
        }
        assert!(
            seen > 0 || l == Loop::SyncPasses,
            "{l:?} never ran: the campaign misses it"
        );
    }
}
