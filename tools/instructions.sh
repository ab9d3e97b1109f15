#!/usr/bin/env bash
# Instruction counts of full calculations under valgrind's callgrind (repeatable from run to
# run, unlike times), for the regression set tests/data/instruction_regressions.txt: the 10
# inputs of the worst-case set (examples/common/inputs.rs) with the highest counts, and the
# costliest input of each manifold set (examples/common/manifolds.rs) per DOF count.
#
#   tools/instructions.sh            # check: fails if any count grew more than 10 % over
#                                    # the recorded one (prints every change)
#   tools/instructions.sh --select   # re-select the fixed set's rows: the 20 slowest
#                                    # inputs per DOF count of 10,000 (by time), counted,
#                                    # the 10 highest recorded (the manifold rows kept)
#   tools/instructions.sh --select-manifolds
#                                    # re-select the manifold rows: per set and DOF count,
#                                    # the costliest of 10,000 by count (--sweep; about
#                                    # 40 minutes), the fixed set's rows kept
#   tools/instructions.sh --select-features
#                                    # (re-)select the feature sets' rows
#                                    # (examples/common/features.rs: velocity control,
#                                    # position limits): per set and DOF count, the
#                                    # highest count of the 10 slowest of 10,000 (by
#                                    # time), appended (the other rows kept)
#   tools/instructions.sh --record   # re-record every row's count (the rows kept)
#   tools/instructions.sh --sweep SET DOFS [COUNT]
#                                    # count every input of a set (default 10,000), not
#                                    # only the slowest by time: one callgrind dump per
#                                    # calculation; prints the mean, the maximum and the
#                                    # 5 costliest ("index count")
#
# A row is "dofs index instructions [set]"; without a set it is the fixed set's.
#
# Counting: examples/instructions runs one calculation inside `measured_calculation`,
# and callgrind counts only there (--toggle-collect).
set -euo pipefail
# 10 %: the counts include libc's memcpy (a tenth of the total), whose variant the dynamic
# loader picks by CPU, so another machine may count a few per cent differently.
GROWTH=1.10

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
data=tests/data/instruction_regressions.txt
cargo build --quiet --release --example instructions --example worst_case
# count DOFS INDEX [SET]
count() {
    local out
    out="$(mktemp)"
    valgrind --tool=callgrind --toggle-collect='*measured_calculation*' \
        --callgrind-out-file="$out" target/release/examples/instructions \
        --dofs "$1" --index "$2" --set "${3:-fixed}" >/dev/null 2>&1
    grep '^summary:' "$out" | awk '{print $2}'
    rm -f "$out"
}

# sweep SET DOFS COUNT LIST: the count of every input of a set, one callgrind dump per
# calculation (dump k, cg.k, is input k - 1), written to LIST as "index count" lines.
sweep() {
    local dir
    dir="$(mktemp -d)"
    valgrind --tool=callgrind --toggle-collect='*measured_calculation*' \
        --dump-after='instructions::measured_calculation' --dump-instr=no --dump-line=no \
        --callgrind-out-file="$dir/cg" target/release/examples/instructions \
        --dofs "$2" --set "$1" --index "$(($3 - 1))" --all >/dev/null 2>&1
    (cd "$dir" && grep -m1 '^summary' cg.[0-9]* | sed 's/^cg\.\([0-9]*\):summary: /\1 /' |
        awk '{print $1 - 1, $2}') >"$4"
    rm -rf "$dir"
}

if [[ "${1:-}" == --sweep ]]; then
    list="$(mktemp)"
    sweep "${2:?--sweep SET DOFS [COUNT]}" "${3:?--sweep SET DOFS [COUNT]}" "${4:-10000}" "$list"
    awk -v s="$2" -v n="$3" '{t += $2; if ($2 > m) m = $2}
        END {printf "%s %s DOFs: %d inputs, mean %.0f, max %d\n", s, n, NR, t / NR, m}' "$list"
    echo "costliest: $(sort -k2,2nr "$list" | head -5 | tr '\n' ';')"
    rm -f "$list"
    exit 0
fi

if [[ "${1:-}" == --record ]]; then
    while IFS= read -r line; do
        if [[ "$line" == \#* || -z "$line" ]]; then
            echo "$line"
            continue
        fi
        read -r dofs index _ set <<<"$line"
        echo "$dofs $index $(count "$dofs" "$index" "${set:-fixed}")${set:+ $set}"
    done <"$data" >"$data.new"
    mv "$data.new" "$data"
    cat "$data"
    exit 0
fi

if [[ "${1:-}" == --select ]]; then
    candidates="$(target/release/examples/worst_case --count 10000 --reps 5 --top 5 2>&1 >/dev/null \
        | awk '$1 == "slowest" {print $2, $3}')"
    rows="$(while read -r dofs index; do
        echo "$dofs $index $(count "$dofs" "$index")"
    done <<<"$candidates" | sort -k3,3nr | head -10)"
    {
        echo "# The 10 inputs of the worst-case set (examples/common/inputs.rs) with the highest"
        echo "# instruction counts of one full calculation (callgrind, x86-64 release, rustc $(rustc --version | awk '{print $2}')),"
        echo "# chosen among the 20 slowest by time per DOF count of 10,000 by tools/instructions.sh --select."
        echo "# tools/instructions.sh (run by .ci/run) fails when a count grows more than 10 %."
        echo "# Then, with a fourth column naming the set, the costliest input per DOF count of each manifold"
        echo "# set (examples/common/manifolds.rs: the highest count of all 10,000, counted one by one),"
        echo "# selected by tools/instructions.sh --select-manifolds."
        echo "# dofs index instructions [set]"
        echo "$rows"
        grep -E '^[0-9]+ [0-9]+ [0-9]+ [a-z_]+$' "$data" || true
    } >"$data.new"
    mv "$data.new" "$data"
    cat "$data"
    exit 0
fi

if [[ "${1:-}" == --select-features ]]; then
    features="velocity velocity_mixed position_limits position_held"
    rows="$(for set in $features; do
        target/release/examples/worst_case --set "$set" --count 10000 --reps 5 --top 10 2>&1 >/dev/null \
            | awk '$1 == "slowest" {print $2, $3}' \
            | while read -r dofs index; do
                echo "$dofs $index $(count "$dofs" "$index" "$set") $set"
            done | sort -k1,1n -k3,3nr | awk '!seen[$1]++'
    done)"
    {
        grep -vE " (${features// /|})$" "$data"
        echo "$rows"
    } >"$data.new"
    mv "$data.new" "$data"
    cat "$data"
    exit 0
fi

if [[ "${1:-}" == --select-manifolds ]]; then
    # By count over every input (--sweep), not by time: the slowest by time missed the
    # costliest by far (1-DOF replan: 3,867 against 32,355).
    manifolds="extreme on_limit ramp replan replan_slow stretch"
    list="$(mktemp)"
    rows="$(for set in $manifolds; do
        for dofs in 1 3 6 7; do
            sweep "$set" "$dofs" 10000 "$list"
            sort -k2,2nr "$list" | head -1 | awk -v d="$dofs" -v s="$set" '{print d, $1, $2, s}'
        done
    done)"
    rm -f "$list"
    {
        grep -vE " (${manifolds// /|})$" "$data"
        echo "$rows"
    } >"$data.new"
    mv "$data.new" "$data"
    cat "$data"
    exit 0
fi

status=0
printf '%4s %6s %12s %12s %8s %s\n' dofs index recorded now change set
while read -r dofs index recorded set; do
    [[ "$dofs" == \#* || -z "$dofs" ]] && continue
    set="${set:-fixed}"
    now="$(count "$dofs" "$index" "$set")"
    change="$(awk -v a="$now" -v b="$recorded" 'BEGIN {printf "%+.1f%%", 100 * (a - b) / b}')"
    printf '%4s %6s %12s %12s %8s %s\n' "$dofs" "$index" "$recorded" "$now" "$change" "$set"
    if awk -v a="$now" -v b="$recorded" -v g="$GROWTH" 'BEGIN {exit !(a > b * g)}'; then
        echo "  ^ grew more than 10 %"
        status=1
    fi
done <"$data"
exit $status
