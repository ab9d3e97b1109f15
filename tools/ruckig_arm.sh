#!/usr/bin/env bash
# Ruckig 0.19.4 on the on-target benchmark's boards, side by side with otg (issue 20).
# Downloads Ruckig's C++ sources from its PyPI sdist (pip download, into target/ruckig:
# never into the repository), builds tools/ruckig_arm/bench.cpp with arm-none-eabi-g++
# (-O3, fixed-DOF templates Ruckig<1>, <3>, <6>, <7>) for the Cortex-M4F and the Cortex-M7
# (fpv5-d16: double precision in hardware), on the input set tools/qemu_bench.sh wrote,
# runs both in QEMU (mps2-an386, mps2-an500, -icount shift=0) and prints the table beside
# otg's figures of that run. Run tools/qemu_bench.sh first.
#
# usage: tools/ruckig_arm.sh
# Results: target/ruckig/{an386,an500}.txt. Exits 1 when the download, build or run fails
# (not on the ratios: they are reported).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="$root/target/ruckig"
inputs="$root/firmware/bench/target/qemu/inputs"
ours="$root/firmware/bench/target/qemu"
[[ -f "$inputs/inputs.h" && -f "$ours/an500.txt" ]] || { echo "run tools/qemu_bench.sh first"; exit 1; }

apt_install() { (apt-get install -y "$@" || sudo apt-get install -y "$@") >/dev/null; }
command -v qemu-system-arm >/dev/null || apt_install qemu-system-arm
command -v arm-none-eabi-g++ >/dev/null ||
    apt_install gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib libnewlib-arm-none-eabi
ruckig_work="$work"
source "$root/tools/ruckig_sdist.sh"
src="$ruckig_src"

build() { # NAME CPU-FLAGS...
    local name="$1"; shift
    local dir="$work/$name" flags=("$@" -mthumb -mfloat-abi=hard -O3 -ffunction-sections -fdata-sections)
    local cxx=(-Wno-psabi -std=gnu++17 -fno-rtti -fno-threadsafe-statics -I"$src/include" -I"$inputs")
    mkdir -p "$dir"
    local pids=()
    for f in "$src"/src/ruckig/brake.cpp "$src"/src/ruckig/position_*.cpp "$src"/src/ruckig/velocity_*.cpp; do
        arm-none-eabi-g++ "${flags[@]}" "${cxx[@]}" -c "$f" -o "$dir/$(basename "$f" .cpp).o" &
        pids+=($!)
    done
    arm-none-eabi-g++ "${flags[@]}" "${cxx[@]}" -c "$root/tools/ruckig_arm/bench.cpp" -o "$dir/bench.o" &
    pids+=($!)
    arm-none-eabi-gcc "${flags[@]}" -c "$root/tools/ruckig_arm/startup.c" -o "$dir/startup.o" &
    pids+=($!)
    for p in "${pids[@]}"; do wait "$p"; done
    arm-none-eabi-g++ "${flags[@]}" -nostartfiles --specs=nano.specs --specs=nosys.specs \
        -T "$root/tools/ruckig_arm/mps2.ld" -Wl,--gc-sections "$dir"/*.o -o "$dir/bench.elf"
}
build m4 -mcpu=cortex-m4 -mfpu=fpv4-sp-d16
build m7 -mcpu=cortex-m7 -mfpu=fpv5-d16

for b in an386:m4 an500:m7; do
    timeout 600 qemu-system-arm -M "mps2-${b%%:*}" -nographic -monitor none -serial none \
        -icount shift=0 -semihosting-config enable=on,target=native \
        -kernel "$work/${b##*:}/bench.elf" >"$work/${b%%:*}.txt" 2>&1  # (SYS_WRITE0 writes to stderr)
done

python3 - "$root" "$work" "$ours" <<'PY'
import os, sys
sys.path.insert(0, os.path.join(sys.argv[1], "tools"))
from elf_size import sizes
root, work, ours = sys.argv[1:4]
blob = sum(os.path.getsize(os.path.join(ours, "inputs", f"inputs_{n}.bin")) for n in (1, 3, 6, 7))

def parse(path):
    each, rows = {}, {}
    for l in open(path):
        w = l.split()
        if w and w[0] == "each":
            each.setdefault(w[1], []).extend(int(x) for x in w[2:])
        elif w and w[0] == "dofs":
            rows[w[1]] = {k: int(v) for k, v in zip(w[0::2], w[1::2]) if k != "digest"}
    return each, rows

def stats(xs):
    xs = sorted(xs)
    return sum(xs) / len(xs), xs[-(-len(xs) * 99 // 100) - 1], xs[-1]

for board, build in (("an386", "m4"), ("an500", "m7")):
    oe, orow = parse(os.path.join(ours, f"{board}.txt"))
    re, rrow = parse(os.path.join(work, f"{board}.txt"))
    print(f"\n{board}: instructions per calculation, mean / p99 / max; otg | Ruckig 0.19.4 | ratio")
    print("  (over the inputs both solve; Ruckig fails on the rest: count in brackets)")
    for d in ("1", "3", "6", "7"):
        both = [k for k, r in enumerate(re[d]) if r >= 0 and oe[d][k] >= 0]
        o = stats([oe[d][k] for k in both])
        r = stats([re[d][k] for k in both])
        fails = len(re[d]) - len(both)
        print(f"  {d} DOF: {o[0]:9,.0f} / {o[1]:9,} / {o[2]:9,} | {r[0]:9,.0f} / {r[1]:9,} / {r[2]:9,}"
              f" [{fails}] | {o[0]/r[0]:.2f} / {o[1]/r[1]:.2f} / {o[2]/r[2]:.2f}")
    for d in ("1", "3", "6", "7"):
        o, r = orow[d], rrow[d]
        print(f"  {d} DOF cached step mean / max: {o['step_mean']:,} / {o['step_max']:,} | "
              f"{r['step_mean']:,} / {r['step_max']:,}; stack of a full step: {o['stack']:,} | {r['stack']:,} B")
    of = sizes(os.path.join(root, "firmware", "bench", "target", build, "thumbv7em-none-eabihf", "release", "otg-bench"))[0]
    rf = sizes(os.path.join(work, build, "bench.elf"))[0]
    print(f"  flash of the image without the input set: {of - blob:,} | {rf - blob:,} B")
PY
