#!/usr/bin/env bash
# The on-target benchmark (issue 20): builds firmware/bench for thumbv7em-none-eabihf
# (release, LTO) three times, as shipped for the Cortex-M4F, with -C target-cpu=cortex-m7
# (double-precision FPU), and for the M4F with the bench's feature f32 (Otg<N, f32>),
# runs each in QEMU (mps2-an386, mps2-an500, mps2-an386 as "an386-f32") with -icount shift=0
# (instructions counted deterministically, see docs/PERFORMANCE.md "On target"), prints
# the table and checks every figure against firmware/budgets.txt (measured + 10 %).
#
# usage: tools/qemu_bench.sh [--update-budgets]
#   --update-budgets  rewrite firmware/budgets.txt from this run (measured + 10 %)
# Results: firmware/bench/target/qemu/{an386,an500,an386-f32}.txt; exits 1 on an overrun, a failed
# calculation, a missing DP FPU on the an500, or a QEMU run that does not finish.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bench="$root/firmware/bench"
out="$bench/target/qemu"
update=0
[[ "${1:-}" == --update-budgets ]] && update=1

if ! command -v qemu-system-arm >/dev/null; then
    (apt-get install -y qemu-system-arm || sudo apt-get install -y qemu-system-arm) >/dev/null
fi
rustup target list --installed | grep -q thumbv7em-none-eabihf || rustup target add thumbv7em-none-eabihf
mkdir -p "$out"

# The input set, written once for this image and for tools/ruckig_arm.sh.
host="$(rustc -vV | sed -n 's/^host: //p')"
cargo run --quiet --release --manifest-path "$root/firmware/bench-inputs/Cargo.toml" \
    --target "$host" --target-dir "$bench/target/host" -- "$out/inputs"
export OTG_BENCH_INPUTS="$out/inputs"

cd "$bench"
# (firmware/.cargo/config.toml passes -Tlink.x; RUSTFLAGS replaces it, so it is repeated.)
RUSTFLAGS="-C link-arg=-Tlink.x" CARGO_TARGET_DIR=target/m4 cargo build --quiet --release
# The M7 image as a firmware for it is built: its double-precision FPU's square root
# (feature vsqrt-f64; the same bits as the software one, which the digests check).
RUSTFLAGS="-C link-arg=-Tlink.x -C target-cpu=cortex-m7" CARGO_TARGET_DIR=target/m7 \
    cargo build --quiet --release --features otg/vsqrt-f64
# The f32 image for the M4F, with its single-precision FPU's square root (vsqrt-f32).
RUSTFLAGS="-C link-arg=-Tlink.x" CARGO_TARGET_DIR=target/m4f32 \
    cargo build --quiet --release --features f32,otg/vsqrt-f32

run_board() { # BOARD IMAGE [NAME]
    timeout 600 qemu-system-arm -M "mps2-$1" -nographic -monitor none -serial none \
        -icount shift=0 -semihosting-config enable=on,target=native -kernel "$2" \
        >"$out/${3:-$1}.txt"
}
run_board an386 target/m4/thumbv7em-none-eabihf/release/otg-bench
run_board an500 target/m7/thumbv7em-none-eabihf/release/otg-bench
run_board an386 target/m4f32/thumbv7em-none-eabihf/release/otg-bench an386-f32

python3 - "$root" "$out" "$update" <<'PY'
import os, sys
sys.path.insert(0, os.path.join(sys.argv[1], "tools"))
from elf_size import sizes

root, out, update = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
budgets_path = os.path.join(root, "firmware", "budgets.txt")
blob = sum(os.path.getsize(os.path.join(out, "inputs", f"inputs_{n}.bin")) for n in (1, 3, 6, 7))
images = {"an386": "m4", "an500": "m7", "an386-f32": "m4f32"}
metrics = ["calc_mean", "calc_p99", "calc_max", "step_mean", "step_p99", "step_max", "stack"]
measured, errors, digests = {}, [], {}
for board, build in images.items():
    text = open(os.path.join(out, f"{board}.txt")).read()
    print(f"--- {board}"); print(text.rstrip())
    if board == "an500" and "double precision true" not in text:
        errors.append("an500: the FPU does not report double precision")
    rows = [l.split() for l in text.splitlines() if l.startswith("dofs ")]
    if len(rows) != 4:
        errors.append(f"{board}: {len(rows)} result lines of 4 (the run did not finish)")
    for r in rows:
        kv = dict(zip(r[0::2], r[1::2]))
        if kv["failed"] != "0":
            errors.append(f"{board} {kv['dofs']} DOFs: {kv['failed']} calculations failed")
        # (f32's range is narrower: the inputs outside it are skipped, and said so.)
        if kv.get("rejected", "0") != "0":
            print(f"{board} {kv['dofs']} DOFs: {kv['rejected']} inputs outside the range, skipped")
        for m in metrics:
            measured[(board, kv["dofs"], m)] = int(kv[m])
        if board in ("an386", "an500"):
            digests.setdefault(kv["dofs"], set()).add(kv["digest"])
    elf = os.path.join(root, "firmware", "bench", "target", build, "thumbv7em-none-eabihf", "release", "otg-bench")
    measured[(board, "-", "flash")] = sizes(elf)[0] - blob

for d, ds in sorted(digests.items()):
    if len(ds) != 1:
        errors.append(f"{d} DOFs: the boards' trajectories differ (digests {sorted(ds)})")
print()
print("instructions per calculation (mean / p99 / max) and per cached step (mean / max); stack of step [B]")
for board in images:
    for d in ("1", "3", "6", "7"):
        g = lambda m: measured.get((board, d, m), 0)
        print(f"{board} {d} DOFs: calc {g('calc_mean'):>9,} / {g('calc_p99'):>9,} / {g('calc_max'):>9,}"
              f"   step {g('step_mean'):>7,} / {g('step_max'):>7,}   stack {g('stack'):>6,}")
    print(f"{board} flash (image without its input set): {measured[(board, '-', 'flash')]:,} B")

if update:
    with open(budgets_path, "w") as f:
        f.write("# Budgets of the on-target benchmark (tools/qemu_bench.sh): measured + 10 %.\n"
                "# board  dofs  metric  budget   (instructions; stack and flash in bytes)\n")
        for (board, d, m), v in measured.items():
            f.write(f"{board} {d} {m} {v + v // 10}\n")
    print(f"wrote {budgets_path}")
else:
    budgets = {}
    for line in open(budgets_path):
        if line.strip() and not line.startswith("#"):
            b, d, m, v = line.split()
            budgets[(b, d, m)] = int(v)
    for key, v in measured.items():
        if key not in budgets:
            errors.append(f"{' '.join(key)}: no budget")
        elif v > budgets[key]:
            errors.append(f"{' '.join(key)}: {v:,} over its budget {budgets[key]:,}")
for e in errors:
    print("ERROR:", e)
if errors:
    sys.exit(1)
print("on target: every figure within its budget" if not update else "")
PY
