#!/usr/bin/env python3
"""Time the same inputs with `otg` and with Ruckig, side by side in one run.

The inputs are the seeded set of ``examples/worst_case.rs`` (1, 3, 6 and 7 DOFs,
inside and beyond the limits), written by its ``--dump``. In one run this script

1. times every input with ours: the CLI (``examples/cli.rs --timing R``), whose
   ``calc_ns`` is the fastest of R full calculations (``Otg::calculate_into``, no cache,
   into a trajectory the CLI keeps, as Ruckig fills the one it is given) inside the
   process;
2. times every input with Ruckig 0.19.4 from PyPI: ``OutputParameter.calculation_duration``
   of the first ``update`` of a fresh ``Ruckig(N, 0.001)``, measured inside its C++ code,
   fastest of R;

and prints, per DOF count, mean, median, p99, p99.9 and max of each over the inputs that
both solve, with the ratio ours/Ruckig of each statistic. Inputs Ruckig rejects (its
7.6e3 s duration cap, its failures) are counted and left out of the ratios.

The two are timed in alternation, chunk by chunk (ours on a chunk of inputs, then Ruckig
on the same chunk), and the whole alternation is repeated ``--passes`` times, each input
keeping its fastest time of all passes: a burst of load on this shared machine then hits
both sides alike instead of one of them. The tail (``--tail``, the slowest 2 % of the
inputs of each DOF count by either side's time) then takes ``--tail-passes`` (10) more
such passes, so that the p99.9 and the maximum, which one input sets, are each input's
fastest of 65 calculations rather than of 15 (both sides alike).

``--seed S`` times the set ``worst_case --seed S`` draws instead of the fixed one: inputs
of the same kinds that no tuning of the solver has seen.

Run through ``tools/timing.sh`` (builds the examples, ensures the venv).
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


def ruckig_ns(inp: dict, reps: int) -> float | None:
    n = inp["dofs"]
    p = InputParameter(n)
    for key in ("current_position", "current_velocity", "current_acceleration",
                "target_position", "target_velocity", "target_acceleration",
                "max_velocity", "max_acceleration", "max_jerk"):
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


def quantile(xs: list[float], q: float) -> float:
    s = sorted(xs)
    return s[min(len(s) - 1, max(0, math.ceil(q * len(s)) - 1))]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=10000, help="inputs per DOF count")
    ap.add_argument("--reps", type=int, default=5, help="repetitions per input (fastest)")
    ap.add_argument("--passes", type=int, default=3, help="alternating passes (fastest)")
    ap.add_argument("--chunk", type=int, default=500, help="inputs per alternation")
    ap.add_argument("--bin", default=os.path.join(ROOT, "target", "release", "examples"))
    ap.add_argument("--tail", type=float, default=0.02,
                    help="share of the slowest inputs (either side) timed again")
    ap.add_argument("--tail-passes", type=int, default=10,
                    help="alternating passes over that tail")
    ap.add_argument("--seed", type=int, default=None,
                    help="draw the inputs from this seed (worst_case --seed): an unseen set")
    args = ap.parse_args(argv)

    dump = os.path.join(ROOT, "target", "worst_case_inputs.jsonl")
    seed = [] if args.seed is None else ["--seed", str(args.seed)]
    subprocess.run([os.path.join(args.bin, "worst_case"), "--count", str(args.count),
                    "--reps", "1", "--dump", dump, *seed], check=True, stdout=subprocess.DEVNULL)
    with open(dump) as f:
        inputs = [json.loads(line) for line in f if line.strip()]
    outs: list[dict] = [{} for _ in inputs]
    rk: list[float | None] = [math.inf for _ in inputs]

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
            for k in ks:
                r = rk[k]
                if r is None:
                    continue
                t = ruckig_ns(inputs[k], args.reps)
                rk[k] = None if t is None else min(r, t)

    for _ in range(args.passes):
        timing_pass(list(range(len(inputs))))
    # The tail again: the slowest share of the inputs on either side, per DOF count, in
    # more passes, so that a burst of load on one pass does not set the p99.9 or the
    # maximum (of either side: both are retimed alike).
    tail: set[int] = set()
    for n in (1, 3, 6, 7):
        ks = [k for k, inp in enumerate(inputs) if inp["dofs"] == n]
        m = max(1, int(len(ks) * args.tail))
        tail |= set(sorted(ks, key=lambda k: -outs[k].get("calc_ns", 0.0))[:m])
        tail |= set(sorted((k for k in ks if rk[k] is not None), key=lambda k: -rk[k])[:m])
    for _ in range(args.tail_passes):
        timing_pass(sorted(tail))

    which = "the fixed set" if args.seed is None else f"seed {args.seed}"
    print(f"timing: {args.count} inputs per DOF count (examples/worst_case.rs, {which}), fastest of "
          f"{args.reps} per input in each of {args.passes} alternating passes (the slowest "
          f"{100 * args.tail:g} % on either side in {args.tail_passes} more), "
          f"ours = CLI calc_ns, Ruckig = calculation_duration [ns]")
    head = (f"{'dofs':>4} {'both':>6} {'rk.fail':>7} {'ours.err':>8} | {'':6} {'mean':>8} "
            f"{'median':>8} {'p99':>8} {'p99.9':>8} {'max':>8}")
    print(head)
    print("-" * len(head))
    status = 0
    for n in (1, 3, 6, 7):
        ours, theirs = [], []
        rk_fail = ours_err = 0
        for inp, out, r in zip(inputs, outs, rk):
            if inp["dofs"] != n:
                continue
            if out.get("status") == "error" or "calc_ns" not in out:
                ours_err += 1
                continue
            if r is None:
                rk_fail += 1
                continue
            ours.append(float(out["calc_ns"]))
            theirs.append(r)
        if ours_err:
            status = 1
        stats = lambda xs: [sum(xs) / len(xs), quantile(xs, 0.5), quantile(xs, 0.99),
                            quantile(xs, 0.999), max(xs)]
        o, t = stats(ours), stats(theirs)
        fmt = lambda xs: " ".join(f"{x:8.0f}" for x in xs)
        print(f"{n:4d} {len(ours):6d} {rk_fail:7d} {ours_err:8d} | {'ours':6} {fmt(o)}")
        print(f"{'':4} {'':6} {'':7} {'':8} | {'ruckig':6} {fmt(t)}")
        print(f"{'':4} {'':6} {'':7} {'':8} | {'ratio':6} "
              + " ".join(f"{a / b:8.2f}" for a, b in zip(o, t)))
    return status


if __name__ == "__main__":
    sys.exit(main())
