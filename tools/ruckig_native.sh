#!/usr/bin/env bash
# Ruckig 0.19.4 built natively on this machine (issue 20), for tools/timing.py's third
# column: downloads Ruckig's C++ sources from its PyPI sdist into target/ruckig (never into
# the repository; tools/ruckig_sdist.sh) and builds tools/ruckig_native/timing.cpp with its
# sources into target/ruckig/native/timing. Flags: C++17, -O3 -DNDEBUG (Ruckig's Release
# build) and -flto (whole-program, as our release profile's fat LTO), for the default
# target of the compiler (x86-64 baseline, no -march=native: our Rust build gets none
# either). Needs g++ (Debian: g++), python3-venv and network access on the first run.
#
# usage: tools/ruckig_native.sh          # build (again only when a source changed)
#        target/ruckig/native/timing R < inputs > outputs   # see timing.cpp
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ruckig_work="$root/target/ruckig"
source "$root/tools/ruckig_sdist.sh"
out="$ruckig_work/native"
bin="$out/timing"
driver="$root/tools/ruckig_native/timing.cpp"
flags=(-std=c++17 -O3 -DNDEBUG -flto=auto -Wno-stringop-overflow)
mkdir -p "$out"

if [[ -x "$bin" && "$bin" -nt "$driver" && "$bin" -nt "${BASH_SOURCE[0]}" ]]; then
    exit 0
fi
pids=()
for f in "$ruckig_src"/src/ruckig/brake.cpp "$ruckig_src"/src/ruckig/position_*.cpp \
    "$ruckig_src"/src/ruckig/velocity_*.cpp "$driver"; do
    g++ "${flags[@]}" -I"$ruckig_src/include" -c "$f" -o "$out/$(basename "$f" .cpp).o" &
    pids+=($!)
done
for p in "${pids[@]}"; do wait "$p"; done
g++ "${flags[@]}" "$out"/*.o -o "$bin"
