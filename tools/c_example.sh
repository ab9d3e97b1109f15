#!/usr/bin/env bash
# The C ABI end to end (ffi/, include/otg.h, examples/c/firmware_loop.c, examples/c/jog.c):
#  1. include/otg.h is what cbindgen generates from ffi/src/lib.rs (checked only where
#     cbindgen is on PATH; `--regenerate` rewrites the header instead);
#  2. the host: the ffi staticlib built in release, the C example compiled with cc
#     against it and run; its output must be the Rust example's (`cargo run --example
#     firmware_loop`) line for line, but for the error line, which each prints in its own
#     words (the Rust test ffi/src/tests.rs checks the same run bit for bit); and the jog
#     example (velocity control per DOF, position limits) the same against
#     `cargo run -p otg-ffi --example jog` (the Rust API), line for line;
#  3. bare metal (skipped with `--host-only`): the staticlib built for
#     thumbv7em-none-eabihf with the features prove-no-panic (its panic handler calls a
#     symbol defined nowhere) and dofs-3, and the C example linked against it with
#     arm-none-eabi-gcc and newlib (nosys specs), and the jog example so too: the
#     staticlib must not reference that symbol (no panic path from any exported
#     function), and the links succeed only if none is reachable from the functions the
#     examples call.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
host_only=0
regenerate=0
for arg in "$@"; do
    case "$arg" in
        --host-only) host_only=1 ;;
        --regenerate) regenerate=1 ;;
        *) echo "usage: $0 [--host-only] [--regenerate]" >&2; exit 2 ;;
    esac
done
out="$root/target/c"
mkdir -p "$out"

# 1. The header.
if command -v cbindgen >/dev/null; then
    cbindgen --quiet --config ffi/cbindgen.toml --crate otg-ffi --output "$out/otg.h" ffi
    if ((regenerate)); then
        cp "$out/otg.h" include/otg.h
        echo "c_example: include/otg.h regenerated"
    elif ! diff -u include/otg.h "$out/otg.h"; then
        echo "c_example: include/otg.h is out of date: run bash tools/c_example.sh --regenerate"
        exit 1
    else
        echo "c_example: include/otg.h is up to date"
    fi
else
    ((regenerate)) && { echo "c_example: --regenerate needs cbindgen (cargo install cbindgen)"; exit 1; }
    echo "c_example: cbindgen is not installed: the check that include/otg.h is up to date is SKIPPED"
fi

# 2. The host.
log="$out/build-host.log"
if ! cargo rustc --quiet -p otg-ffi --release --crate-type staticlib -- --print native-static-libs 2>"$log"; then
    cat "$log"
    exit 1
fi
# The system libraries std needs (printed by rustc when it links; a fresh build prints
# nothing, then the usual set on Linux).
libs="$(sed -n 's/.*native-static-libs: //p' "$log" | tail -n 1)"
libs="${libs:--lgcc_s -lutil -lrt -lpthread -lm -ldl -lc}"
# shellcheck disable=SC2086 # $libs is a list of flags
cc -std=c99 -O2 -Wall -Wextra -Werror -pedantic -Iinclude examples/c/firmware_loop.c \
    target/release/libotg_ffi.a $libs -o "$out/firmware_loop"
"$out/firmware_loop" >"$out/c.txt"
cargo run --quiet --example firmware_loop >"$out/rust.txt"
if ! diff -u <(grep -v ' error: ' "$out/rust.txt") <(grep -v ' error: ' "$out/c.txt"); then
    echo "c_example: the C example's trajectory differs from examples/firmware_loop.rs's"
    exit 1
fi
echo "c_example: host run of the C example = the Rust example ($(wc -l <"$out/c.txt") lines):"
tail -n 2 "$out/c.txt"
# shellcheck disable=SC2086 # $libs is a list of flags
cc -std=c99 -O2 -Wall -Wextra -Werror -pedantic -Iinclude examples/c/jog.c \
    target/release/libotg_ffi.a $libs -o "$out/jog"
"$out/jog" >"$out/jog-c.txt"
cargo run --quiet -p otg-ffi --example jog >"$out/jog-rust.txt"
if ! diff -u "$out/jog-rust.txt" "$out/jog-c.txt"; then
    echo "c_example: the C jog example's trajectory differs from ffi/examples/jog.rs's"
    exit 1
fi
echo "c_example: host run of the C jog example = the Rust API's ($(wc -l <"$out/jog-c.txt") lines):"
tail -n 2 "$out/jog-c.txt"

# 3. Bare metal.
if ((host_only)); then
    echo "c_example: --host-only: the bare-metal link is SKIPPED"
    exit 0
fi
target=thumbv7em-none-eabihf
# With dofs-3 (the example's DOF count) both solvers are in the image and in the proof:
# Otg<3> for the example, Otg<8> with disabled DOFs for every other count.
cargo rustc --quiet -p otg-ffi --release --target "$target" --features prove-no-panic,dofs-3 \
    --crate-type staticlib
lib="target/$target/release/libotg_ffi.a"
# The link below keeps only the functions the example calls; the staticlib itself (one
# LTO object whose roots are all exported functions) must not reference the symbol either.
if arm-none-eabi-nm -u "$lib" 2>/dev/null | grep -q otg_ffi_panic_path_is_reachable; then
    echo "c_example: a panic path is reachable from an exported function of the C ABI"
    exit 1
fi
elf="$out/firmware_loop-$target.elf"
if ! arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -O2 \
    -std=c99 -Wall -Wextra -Werror -Iinclude --specs=nosys.specs -Wl,--gc-sections -Wl,--no-warn-execstack \
    examples/c/firmware_loop.c "$lib" -lm -o "$elf"; then
    echo "c_example: the bare-metal link failed; an undefined otg_ffi_panic_path_is_reachable"
    echo "means a panic path is reachable from the C ABI (see ffi/src/lib.rs)"
    exit 1
fi
arm-none-eabi-size "$elf"
jog_elf="$out/jog-$target.elf"
if ! arm-none-eabi-gcc -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -O2 \
    -std=c99 -Wall -Wextra -Werror -Iinclude --specs=nosys.specs -Wl,--gc-sections -Wl,--no-warn-execstack \
    examples/c/jog.c "$lib" -lm -o "$jog_elf"; then
    echo "c_example: the bare-metal link of the jog example failed (see above)"
    exit 1
fi
arm-none-eabi-size "$jog_elf"
echo "c_example: the C examples link bare-metal ($target, newlib nosys) without any panic path"
