#!/usr/bin/env bash
# Builds the bare-metal firmware image of firmware/ (thumbv7em-none-eabihf, release, LTO).
# Its panic handler calls a symbol that is defined nowhere, so the link fails if any panic
# path is reachable from Otg::step, Otg::calculate or Trajectory::at_time. Then checks the
# flash size against the budget: re-picked on purpose at 145,128 bytes measured plus 20 %
# headroom (2026-12-18, tenth session, rustc 1.95), when the work on the 1-DOF tail of
# the cycle time (the closed-form quartics and their critical points, the orientation
# decision, the peak-and-trough family on its monotone pieces, the crossing root at a
# square-root corner) had filled the budget before it: 31.9 KB over three sessions, all
# of it soft-float f64 on this target, for 1-DOF cycle times down by a third at the
# tail. Built for size the same image takes 107,540 bytes (opt-level "s") or 89,372
# ("z"). Earlier budgets: 113,272 bytes plus 20 % (135,926; 2026-12-13, when
# synchronization stopped solving every DOF with step 1, which cut the 6-DOF cycle time by
# a third and added 4.5 KB), and first 90,880 bytes plus 20 % (109,056), within which the
# image had grown by 19 %.
# Raised to 188,000 (2026-12-21) for the position limits (their search, the bound that
# refuses at once, validation and the step's stop inside them: +5,568 bytes) and velocity
# control (issue 21 item 1, its closed forms in soft-float f64: +7,208): 185,512 bytes
# with both, the 2.5 KB of headroom kept.
# Raised to 209,500 (2026-12-21, later) for the lower orders (issue 21 item 4, closed forms
# in soft-float f64: +16,944) and the anchored tail of a profile (issue 19: +4,152):
# 206,776 bytes, the headroom kept.
# Raised to 214,000 (2026-12-21, a later session) for issue 19's replans: the deferred
# extremals, the one-ramp and one-hold remainders refined on the position, the last
# segment evaluated from its end and the anchoring's walk scale (+4,224 bytes, 211,728).
# Raised to 216,400 (a later session) for the second half of a motion timed from its end
# in `at_time` and a creep's drift closed before its tail is anchored (+2,480 bytes,
# 214,208).
# Raised to 218,500 for the proven ramp, the two-ramp profiles from every state and the
# checks spared on ties (+456 bytes, 216,392).
set -euo pipefail
FLASH_BUDGET=218500
# f32's image (Otg<6, f32>, the same calls): 116,736 bytes at its introduction, plus 10 %
# (128,300); raised to 131,500 for the lower orders and the anchored tail (129,636 bytes),
# then to 142,000 for f32's min/max as comparisons, inlined (138,564 bytes: 8.9 KB for 12 %
# of the M4F's instructions), then to 146,500 for issue 19's replans (143,924 bytes: +5.0
# KB, the same code as f64's above); lowered to 141,000 when the same changes as f64's
# last left 139,620 bytes (-4.3 KB: the compiler inlined less); raised to 143,500 for the
# proven ramp and its siblings above (142,040 bytes).
FLASH_BUDGET_F32=143500

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root/firmware"
if ! cargo build --release; then
    echo "firmware: the build or link failed; an undefined otg_firmware_panic_path_is_reachable"
    echo "means a panic path is reachable from the solver (see firmware/src/main.rs)"
    exit 1
fi
python3 "$root/tools/elf_size.py" target/thumbv7em-none-eabihf/release/otg-firmware "$FLASH_BUDGET"
echo "firmware: links without any panic path; flash budget $FLASH_BUDGET bytes"
# The same calls on Otg<6, f32>, in their own image (its own flash budget).
if ! CARGO_TARGET_DIR=target/f32 cargo build --release --features f32; then
    echo "firmware (f32): the build or link failed; a panic path is reachable from the f32 solver"
    exit 1
fi
python3 "$root/tools/elf_size.py" target/f32/thumbv7em-none-eabihf/release/otg-firmware "$FLASH_BUDGET_F32"
echo "firmware (f32): links without any panic path; flash budget $FLASH_BUDGET_F32 bytes"
