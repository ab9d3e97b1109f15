#!/usr/bin/env bash
# Builds the bare-metal firmware image of firmware/ (thumbv7em-none-eabihf, release, LTO).
# Its panic handler calls a symbol that is defined nowhere, so the link fails if any panic
# path is reachable from Otg::step, Otg::calculate or Trajectory::at_time. Then checks the
# flash size against the budget: measured 90,880 bytes (2026-12-13, rustc 1.95), budget
# that plus 20 % headroom.
set -euo pipefail
FLASH_BUDGET=109056

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root/firmware"
if ! cargo build --release; then
    echo "firmware: the build or link failed; an undefined otg_firmware_panic_path_is_reachable"
    echo "means a panic path is reachable from the solver (see firmware/src/main.rs)"
    exit 1
fi
python3 "$root/tools/elf_size.py" target/thumbv7em-none-eabihf/release/otg-firmware "$FLASH_BUDGET"
echo "firmware: links without any panic path; flash budget $FLASH_BUDGET bytes"
