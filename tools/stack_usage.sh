#!/usr/bin/env bash
# Stack used by Otg::<6>::step (a full calculation per call) on x86-64, release build,
# measured by valgrind's massif (--stacks=yes): the peak stack of examples/stack_usage over
# 2000 inputs of the worst-case set minus that of the same program with none. With
# --peak-inaccuracy=0.0 massif records every new peak of the stack; without it (until
# 2026-12-14) it recorded the stack only at its snapshots, tens of thousands of
# instructions apart, and read 10.5 to 13.9 KB for the same code depending on the count of
# inputs: the figures and the budget set on them were too low. Measured so, the code of
# 2026-12-13's end used 13,808 bytes, over the budget of 12,298 set on the sampled 10,248.
# Fails above the budget, re-picked on 2026-12-14 on the exact measurement: 13,896 bytes,
# plus 20 % headroom. (The Cortex-M build differs in detail: 32-bit pointers, soft calls
# for f64.)
# Then the same for otg_step of the C ABI (ffi/examples/otg_step_stack: Otg<8> with two
# DOFs disabled, on 2000 inputs of the 6-DOF set and 500 of each feature set of
# examples/common/features.rs, velocity control and position limits among them):
# 13,800 bytes on 2026-12-21 (11,528 on the fixed set alone), budget plus 20 % (16,560).
# Re-picked the same day at 16,744 bytes plus 20 %: measured on main, 16,232 before the
# lower orders (the cause of the 2.4 KB between the two measurements not isolated: the
# first was taken on the code before the two-precision restructure and the position-limit
# stall rule) and 17,064 with them (their set among the feature sets).
set -euo pipefail
STACK_BUDGET=16675
FFI_STACK_BUDGET=20100

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
cargo build --quiet --release --example stack_usage
cargo build --quiet --release -p otg-ffi --example otg_step_stack
bin=target/release/examples/stack_usage
peak() {
    local out
    out="$(mktemp)"
    valgrind --tool=massif --stacks=yes --depth=1 --peak-inaccuracy=0.0 --massif-out-file="$out" "$bin" --count "$1" >/dev/null 2>&1
    grep '^mem_stacks_B=' "$out" | sed 's/mem_stacks_B=//' | sort -n | tail -1
    rm -f "$out"
}
base="$(peak 0)"
full="$(peak 2000)"
used=$((full - base))
"$bin" --count 1
echo "stack of Otg::<6>::step: $used bytes (peak $full, baseline $base); budget $STACK_BUDGET"
if ((used > STACK_BUDGET)); then
    echo "stack usage $used exceeds the budget of $STACK_BUDGET bytes"
    exit 1
fi
bin=target/release/examples/otg_step_stack
base="$(peak 0)"
full="$(peak 2000)"
used=$((full - base))
"$bin" --count 2000
echo "stack of otg_step (C ABI, 6 of 8 DOFs): $used bytes (peak $full, baseline $base); budget $FFI_STACK_BUDGET"
if ((used > FFI_STACK_BUDGET)); then
    echo "stack usage of otg_step $used exceeds the budget of $FFI_STACK_BUDGET bytes"
    exit 1
fi
