#!/usr/bin/env bash
# Builds the bare-metal firmware image of firmware/ (thumbv7em-none-eabihf, release, LTO).
# Its panic handler calls a symbol that is defined nowhere, so the link fails if any panic
# path is reachable from Otg::step, Otg::calculate or Trajectory::at_time. Then checks the
# flash size against the budget: re-picked on purpose at 113,272 bytes measured plus 20 %
# headroom (2026-12-13, sixth session, rustc 1.95), when synchronization stopped solving
# every DOF with step 1 (which cut the 6-DOF cycle time by a third and added 4.5 KB: the
# estimates, the rounds, step 2's stages). The first budget was 90,880 bytes plus 20 %
# (109,056), and the image had grown by 19 % within it.
set -euo pipefail
FLASH_BUDGET=135926

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root/firmware"
if ! cargo build --release; then
    echo "firmware: the build or link failed; an undefined otg_firmware_panic_path_is_reachable"
    echo "means a panic path is reachable from the solver (see firmware/src/main.rs)"
    exit 1
fi
python3 "$root/tools/elf_size.py" target/thumbv7em-none-eabihf/release/otg-firmware "$FLASH_BUDGET"
echo "firmware: links without any panic path; flash budget $FLASH_BUDGET bytes"
