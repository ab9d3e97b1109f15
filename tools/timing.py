#!/usr/bin/env python3
"""Time the same inputs with `otg`, the Ruckig wheel and a native Ruckig build, in one run.

The inputs are seeded sets of ``examples/worst_case.rs``, written by its ``--dump``: by
default two, ``fixed`` (1, 3, 6 and 7 DOFs, inside and beyond the limits) and ``ruckig``
(the input distribution of Ruckig's own benchmark, ``test/benchmark_target.cpp``). In one
run this script times every input

1. with ours: the CLI (``examples/cli.rs --timing R``), whose ``calc_ns`` is the fastest
   of R full calculations (``Otg::calculate_into``, no cache, into a trajectory the CLI
   keeps, as Ruckig fills the one it is given) inside the process;
2. with Ruckig 0.19.4 built natively (``tools/ruckig_native.sh``: C++17, -O3, LTO,
   fixed-DOF templates ``Ruckig<N>``): the fastest of R ``calculate`` calls on one
   instance, timed around the call inside the process (``tools/ruckig_native/timing.cpp``);
3. with Ruckig 0.19.4 from PyPI (the wheel): ``OutputParameter.calculation_duration`` of
   the first ``update`` of a fresh ``Ruckig(N, 0.001)``, measured inside its C++ code,
   fastest of R;

and prints, per set and DOF count, mean, median, p99, p99.9 and max of each over the
inputs that all three solve, with the ratios ours/native and ours/wheel of each statistic.
Inputs Ruckig rejects (its 7.6e3 s duration cap, its failures) are counted and left out.
Where the native build and ours both succeed, their durations are compared (``dur.diff``:
more than 1e-9 apart, relative), a check that the native build computes what ours does.

The three are timed in alternation, chunk by chunk (ours on a chunk of inputs, then the
native build, then the wheel, on the same chunk), and the whole alternation is repeated
``--passes`` times, each input keeping its fastest time of all passes: a burst of load on
this shared machine then hits all sides alike instead of one of them. The tail (``--tail``,
the slowest 2 % of the inputs of each set and DOF count by any side's time) then takes
``--tail-passes`` (10) more such passes, so that the p99.9 and the maximum, which one
input sets, are each input's fastest of 65 calculations rather than of 15 (all sides
alike).

``--seed S`` times the sets ``worst_case --seed S`` draws instead of the fixed ones: inputs
of the same kinds that no tuning of the solver has seen.

Run through ``tools/timing.sh`` (builds the examples and the native Ruckig, ensures the
venv).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

from ruckig import InputParameter, OutputParameter, Ruckig, RuckigError  # noqa: E402

CYCLE = 0.001
FIELDS = ("current_position", "current_velocity", "current_acceleration",
          "target_position", "target_velocity", "target_acceleration",
          "max_velocity", "max_acceleration", "max_jerk")
DOFS = (1, 3, 6, 7)


def ruckig_ns(inp: dict, reps: int) -> float | None:
    n = inp["dofs"]
    p = InputParameter(n)
    for key in FIELDS:
        setattr(p, key, inp[key])
    best = math.inf
    for _ in range(reps):
        otg = Ruckig(n, CYCLE)
        out = OutputParameter(n)
        try:
            res = otg.update(p, out)
        except (RuckigError, ValueError):
            return None
        if int(res) < 0:
            return None
        best = min(best, out.calculation_duration * 1e3)
    return best


def native_line(inp: dict) -> str:
    """One input in the native driver's format (repr: shortest round-trip decimals)."""
    return " ".join([str(inp["dofs"])] + [repr(float(x)) for key in FIELDS for x in inp[key]])


def quantile(xs: list[float], q: float) -> float:
    s = sorted(xs)
    return s[min(len(s) - 1, max(0, math.ceil(q * len(s)) - 1))]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=10000, help="inputs per set and DOF count")
    ap.add_argument("--reps", type=int, default=5, help="repetitions per input (fastest)")
    ap.add_argument("--passes", type=int, default=3, help="alternating passes (fastest)")
    ap.add_argument("--chunk", type=int, default=500, help="inputs per alternation")
    ap.add_argument("--bin", default=os.path.join(ROOT, "target", "release", "examples"))
    ap.add_argument("--native", default=os.path.join(ROOT, "target", "ruckig", "native", "timing"),
                    help="the native Ruckig driver (tools/ruckig_native.sh builds it)")
    ap.add_argument("--sets", default="fixed,ruckig",
                    help="comma-separated sets of worst_case --set (fixed: ours; ruckig: "
                         "the distribution of Ruckig's benchmark)")
    ap.add_argument("--tail", type=float, default=0.02,
                    help="share of the slowest inputs (any side) timed again")
    ap.add_argument("--tail-passes", type=int, default=10,
                    help="alternating passes over that tail")
    ap.add_argument("--seed", type=int, default=None,
                    help="draw the inputs from this seed (worst_case --seed): an unseen set")
    ap.add_argument("--dump-native", metavar="FILE", default=None,
                    help="only write the inputs in the native driver's format to FILE "
                         "(e.g. for callgrind on target/ruckig/native/timing)")
    args = ap.parse_args(argv)

    sets = [s for s in args.sets.split(",") if s]
    seed = [] if args.seed is None else ["--seed", str(args.seed)]
    inputs: list[dict] = []
    set_of: list[str] = []
    for name in sets:
        dump = os.path.join(ROOT, "target", f"worst_case_inputs_{name}.jsonl")
        subprocess.run([os.path.join(args.bin, "worst_case"), "--count", str(args.count),
                        "--reps", "1", "--set", name, "--dump", dump, *seed],
                       check=True, stdout=subprocess.DEVNULL)
        with open(dump) as f:
            got = [json.loads(line) for line in f if line.strip()]
        inputs += got
        set_of += [name] * len(got)
    if args.dump_native is not None:
        with open(args.dump_native, "w") as f:
            f.writelines(native_line(inp) + "\n" for inp in inputs)
        return 0
    outs: list[dict] = [{} for _ in inputs]
    rk: list[float | None] = [math.inf for _ in inputs]
    nat: list[float | None] = [math.inf for _ in inputs]
    nat_dur: list[float] = [math.nan for _ in inputs]

    def timing_pass(which: list[int]) -> None:
        """Times the inputs `which` once on each side, chunk by chunk in alternation,
        keeping each input's fastest time."""
        for start in range(0, len(which), args.chunk):
            ks = which[start:start + args.chunk]
            payload = "".join(json.dumps(inputs[k]) + "\n" for k in ks)
            proc = subprocess.run([os.path.join(args.bin, "cli"), "--timing", str(args.reps)],
                                  input=payload, capture_output=True, text=True, check=True)
            got = [json.loads(line) for line in proc.stdout.splitlines()]
            assert len(got) == len(ks)
            for k, out in zip(ks, got):
                best = outs[k].get("calc_ns")
                if not outs[k] or ("calc_ns" in out and best is not None
                                   and out["calc_ns"] < best):
                    outs[k] = out
            payload = "".join(native_line(inputs[k]) + "\n" for k in ks)
            proc = subprocess.run([args.native, str(args.reps)], input=payload,
                                  capture_output=True, text=True, check=True)
            lines = proc.stdout.splitlines()
            assert len(lines) == len(ks)
            for k, line in zip(ks, lines):
                ns, dur = line.split()
                r = nat[k]
                if r is not None:
                    nat[k] = None if ns == "-1" else min(r, float(ns))
                    nat_dur[k] = float(dur) if ns != "-1" else math.nan
            for k in ks:
                r = rk[k]
                if r is None:
                    continue
                t = ruckig_ns(inputs[k], args.reps)
                rk[k] = None if t is None else min(r, t)

    for _ in range(args.passes):
        timing_pass(list(range(len(inputs))))
    # The tail again: the slowest share of the inputs on any side, per set and DOF count,
    # in more passes, so that a burst of load on one pass does not set the p99.9 or the
    # maximum (of any side: all are retimed alike).
    tail: set[int] = set()
    for name in sets:
        for n in DOFS:
            ks = [k for k, inp in enumerate(inputs) if inp["dofs"] == n and set_of[k] == name]
            m = max(1, int(len(ks) * args.tail))
            tail |= set(sorted(ks, key=lambda k: -outs[k].get("calc_ns", 0.0))[:m])
            for side in (rk, nat):
                tail |= set(sorted((k for k in ks if side[k] is not None),
                                   key=lambda k: -side[k])[:m])
    for _ in range(args.tail_passes):
        timing_pass(sorted(tail))

    seeded = "" if args.seed is None else f", seed {args.seed}"
    print(f"timing: {args.count} inputs per set and DOF count (examples/worst_case.rs{seeded}), "
          f"fastest of {args.reps} per input in each of {args.passes} alternating passes "
          f"(the slowest {100 * args.tail:g} % on any side in {args.tail_passes} more); "
          f"ours = CLI calc_ns, native = Ruckig<N>::calculate (tools/ruckig_native.sh), "
          f"wheel = PyPI calculation_duration [ns]")
    status = 0
    for name in sets:
        print(f"\nset {name}")
        head = (f"{'dofs':>4} {'all':>6} {'rk.fail':>7} {'ours.err':>8} {'dur.diff':>8} | "
                f"{'':9} {'mean':>8} {'median':>8} {'p99':>8} {'p99.9':>8} {'max':>8}")
        print(head)
        print("-" * len(head))
        for n in DOFS:
            ours, native, wheel = [], [], []
            rk_fail = ours_err = dur_diff = 0
            for k, inp in enumerate(inputs):
                if inp["dofs"] != n or set_of[k] != name:
                    continue
                out = outs[k]
                if out.get("status") == "error" or "calc_ns" not in out:
                    ours_err += 1
                    continue
                if rk[k] is None or nat[k] is None:
                    rk_fail += 1
                    continue
                d = out["duration"]
                if abs(d - nat_dur[k]) > 1e-9 * max(1.0, abs(d)):
                    dur_diff += 1
                ours.append(float(out["calc_ns"]))
                native.append(nat[k])
                wheel.append(rk[k])
            if ours_err:
                status = 1
            stats = lambda xs: [sum(xs) / len(xs), quantile(xs, 0.5), quantile(xs, 0.99),
                                quantile(xs, 0.999), max(xs)]
            o, nv, w = stats(ours), stats(native), stats(wheel)
            pad = f"{'':4} {'':6} {'':7} {'':8} {'':8} |"
            fmt = lambda xs: " ".join(f"{x:8.0f}" for x in xs)
            ratio = lambda xs: " ".join(f"{a / b:8.2f}" for a, b in zip(o, xs))
            print(f"{n:4d} {len(ours):6d} {rk_fail:7d} {ours_err:8d} {dur_diff:8d} | "
                  f"{'ours':9} {fmt(o)}")
            print(f"{pad} {'native':9} {fmt(nv)}")
            print(f"{pad} {'wheel':9} {fmt(w)}")
            print(f"{pad} {'ours/nat.':9} {ratio(nv)}")
            print(f"{pad} {'ours/whl.':9} {ratio(w)}")
    return status


if __name__ == "__main__":
    sys.exit(main())
