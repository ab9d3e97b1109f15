#!/usr/bin/env python3
"""Generate multi-DOF (time-synchronized) reference cases for the `otg` crate's tests.

The PyPI package ``ruckig`` (pinned to 0.19.4) is the test oracle: for each random case
of N DOFs it computes the time-synchronized trajectory (its default), offline, and we
record the synchronization time (the trajectory duration) or the failure.  The DOFs of a
case are drawn independently with the single-DOF samplers of ``gen_reference.py``:

``inlimit``  every DOF inside its limits; each DOF a Type III/IV/V target (~25 % each)
             or one of that script's edge kinds (~25 %).
``beyond``   every DOF beyond its limits (or inside with an inevitable overshoot) with
             probability 1/2, at least one; the others inside.

Output: ``tests/data/reference_<N>dof.csv`` (default 1500 inlimit + 500 beyond cases),
one line per case:

    id,kind,result,duration,p0_0,v0_0,a0_0,pf_0,vf_0,af_0,vmax_0,vmin_0,amax_0,amin_0,jmax_0,p0_1,...

``result`` is the integer value of ruckig's ``Result`` (negative: failure, ``duration``
``nan``).  Floats are written with ``repr`` and read back bit-identically.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys
from importlib import metadata

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gen_reference as g  # noqa: E402
from ruckig import InputParameter, Result, Ruckig, RuckigError, Trajectory  # noqa: E402

FIELDS = ["p0", "v0", "a0", "pf", "vf", "af", "vmax", "vmin", "amax", "amin", "jmax"]


def draw_inlimit(s: g.Sampler, edge_i: list[int]) -> g.Case:
    r = s.rng.random()
    if r < 0.75:
        k = ("type3", "type4", "type5")[int(r / 0.25)]
    else:
        k = g.EDGE_KINDS[edge_i[0] % len(g.EDGE_KINDS)]
        edge_i[0] += 1
    return g.make_inlimit_case(s, k)


def draw_case(s: g.Sampler, kind: str, n: int, edge_i: list[int]) -> list[g.Case]:
    if kind == "inlimit":
        return [draw_inlimit(s, edge_i) for _ in range(n)]
    out = [s.chance(0.5) for _ in range(n)]
    if not any(out):
        out[int(s.rng.random() * n) % n] = True
    return [g.make_beyond_case(s, s.choice(g.BEYOND_KINDS)) if o else draw_inlimit(s, edge_i)
            for o in out]


def ruckig_input(dofs: list[g.Case]) -> InputParameter:
    n = len(dofs)
    inp = InputParameter(n)
    inp.current_position = [c.p0 for c in dofs]
    inp.current_velocity = [c.v0 for c in dofs]
    inp.current_acceleration = [c.a0 for c in dofs]
    inp.target_position = [c.pf for c in dofs]
    inp.target_velocity = [c.vf for c in dofs]
    inp.target_acceleration = [c.af for c in dofs]
    inp.max_velocity = [c.lim.vmax for c in dofs]
    inp.max_acceleration = [c.lim.amax for c in dofs]
    inp.max_jerk = [c.lim.jmax for c in dofs]
    if any(c.lim.directional for c in dofs):
        inp.min_velocity = [c.lim.vmin for c in dofs]
        inp.min_acceleration = [c.lim.amin for c in dofs]
    return inp


def solve(otg: Ruckig, dofs: list[g.Case]) -> tuple[int, float]:
    inp = ruckig_input(dofs)
    try:
        inp.validate(False, True)
    except RuckigError:
        return int(Result.ErrorInvalidInput), math.nan
    traj = Trajectory(len(dofs))
    try:
        res = otg.calculate(inp, traj)
    except ValueError as e:
        # A C++ result code the Python enum lacks (-101: the duration exceeds Ruckig's
        # cap of about 7.6e3 s): "<code> is not a valid Result".
        return int(str(e).split()[0]), math.nan
    except RuckigError as e:
        msg = str(e)
        if "step 1" in msg:
            return int(Result.ErrorExecutionTimeCalculation), math.nan
        if "step 2" in msg or "synchronization" in msg:
            return int(Result.ErrorSynchronizationCalculation), math.nan
        return int(Result.Error), math.nan
    if res in (Result.Working, Result.Finished):
        return int(res), traj.duration
    return int(res), math.nan


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dofs", type=int, required=True)
    ap.add_argument("--seed", type=int, default=20261213)
    ap.add_argument("--inlimit", type=int, default=1500)
    ap.add_argument("--beyond", type=int, default=500)
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    n = args.dofs
    out = args.out or f"tests/data/reference_{n}dof.csv"

    version = metadata.version("ruckig")
    if version != g.RUCKIG_VERSION:
        print(f"error: ruckig {version} installed, {g.RUCKIG_VERSION} required",
              file=sys.stderr)
        return 2

    s = g.Sampler(args.seed + n)
    otg = Ruckig(n)
    edge_i = [0]
    rows, values, stats = [], [], {}
    kinds = ["inlimit"] * args.inlimit + ["beyond"] * args.beyond
    for i, kind in enumerate(kinds):
        dofs = draw_case(s, kind, n, edge_i)
        result, duration = solve(otg, dofs)
        floats = [x for c in dofs for x in (c.p0, c.v0, c.a0, c.pf, c.vf, c.af, c.lim.vmax,
                                            c.lim.vmin, c.lim.amax, c.lim.amin, c.lim.jmax)]
        rows.append([str(i), kind, str(result), repr(duration), *map(repr, floats)])
        values.append([duration, *floats])
        st = stats.setdefault((kind, result), 0)
        stats[(kind, result)] = st + 1

    header = ["id", "kind", "result", "duration"] + [f"{f}_{k}" for k in range(n) for f in FIELDS]
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    with open(out, "w", newline="") as f:
        f.write(f"# generated by tools/gen_reference_multi.py --dofs {n} --seed {args.seed} "
                f"--inlimit {args.inlimit} --beyond {args.beyond}\n")
        f.write(f"# oracle: ruckig {version} (PyPI), offline Ruckig({n}), time synchronization, "
                f"duration in seconds\n")
        f.write("# result: int(ruckig.Result); negative = failure (duration nan)\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)

    # Round trip: every float reads back bit-identically.
    with open(out, newline="") as f:
        parsed = list(csv.reader(ln for ln in f if not ln.startswith("#")))
    assert parsed[0] == header
    for got, want in zip(parsed[1:], values):
        back = [float(got[3])] + [float(x) for x in got[4:]]
        for x, y in zip(back, want):
            assert (math.isnan(x) and math.isnan(y)) or x.hex() == y.hex(), (got, x, y)

    print(f"wrote {len(rows)} cases to {out} ({os.path.getsize(out)} bytes)")
    for (kind, result), count in sorted(stats.items()):
        print(f"  {kind:8s} result {result:5d}: {count}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
