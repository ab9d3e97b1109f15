//! Memory footprint budgets: the generator's own size (the state a firmware keeps between
//! cycles). Measured 4,168 bytes for `Otg<6>` on x86-64 (2026-12-13, rustc 1.95); the
//! budget is that plus 20 % headroom. Stack and flash budgets are checked by
//! `tools/stack_usage.sh` and `tools/firmware_check.sh` (both run by `.ci/run`).

use otg::Otg;

#[test]
fn generator_size_within_budget() {
    let size = std::mem::size_of::<Otg<6>>();
    println!("size_of::<Otg<6>>() = {size} bytes");
    assert!(
        size <= 5001,
        "Otg<6> takes {size} bytes, over the budget of 5001"
    );
}
