#!/usr/bin/env python3
"""Generate reference cases of the synchronization modes for the `otg` crate's tests.

The PyPI package ``ruckig`` (pinned to 0.19.4) is the test oracle: for each random case
of N DOFs (drawn with the samplers of ``gen_reference_multi.py``: inside the limits, or
some DOFs beyond them) and a mode, offline, it records the trajectory duration or the
failure, each DOF's own minimum duration, and each DOF's position at half the duration
(which shows whether a DOF moved on its own minimum-time profile: that profile is unique,
a synchronized one need not be). Modes, about a quarter each:

``time_if_necessary``  ``Synchronization.TimeIfNecessary`` for every DOF; about half the
                       DOFs get a target at rest (so both behaviours show).
``per_dof``            ``per_dof_synchronization``: each DOF ``Time``, ``TimeIfNecessary``
                       or ``No`` (a third each), the global mode ``Time``.
``per_dof_phase``      each DOF ``Phase`` or ``No``.
``mixed``              each DOF any of the four.

A fifth of the cases add a ``minimum_duration`` (not where every DOF is ``No``: Ruckig's
trajectory then still lasts the minimum duration, otg's documented ``None`` ignores it)
and a tenth whole cycles of 0.01 s.

Output: ``tests/data/sync_modes_<N>dof.csv``, one line per case:

    id,kind,modes,min_duration,discrete,result,duration,
    p0_0,v0_0,a0_0,pf_0,vf_0,af_0,vmax_0,vmin_0,amax_0,amin_0,jmax_0,tmin_0,half_0,p0_1,...

``modes`` holds one letter per DOF: ``t`` time, ``i`` time if necessary, ``p`` phase,
``n`` none. ``min_duration`` is ``nan`` where absent, ``discrete`` 0 or 1. ``result`` is
``int(ruckig.Result)``; negative = failure (then ``duration``, ``tmin``, ``half`` are
``nan``). Floats are written with ``repr`` and read back bit-identically.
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
import gen_reference_multi as gm  # noqa: E402
from ruckig import (  # noqa: E402
    DurationDiscretization, Result, Ruckig, RuckigError, Synchronization, Trajectory,
)

MODES = {"t": Synchronization.Time, "i": Synchronization.TimeIfNecessary,
         "p": Synchronization.Phase, "n": Synchronization.No}
KINDS = ["time_if_necessary", "per_dof", "per_dof_phase", "mixed"]
CYCLE = 0.01


def draw_modes(s: g.Sampler, kind: str, n: int) -> str:
    if kind == "time_if_necessary":
        return "i" * n
    letters = {"per_dof": "tin", "per_dof_phase": "pn", "mixed": "tipn"}[kind]
    return "".join(s.choice(list(letters)) for _ in range(n))


def solve(n: int, dofs, modes: str, min_duration, discrete: bool):
    inp = gm.ruckig_input(dofs)
    if modes == "i" * n:
        inp.synchronization = Synchronization.TimeIfNecessary
    else:
        inp.per_dof_synchronization = [MODES[m] for m in modes]
    if min_duration is not None:
        inp.minimum_duration = min_duration
    if discrete:
        inp.duration_discretization = DurationDiscretization.Discrete
    nan = [math.nan] * n
    try:
        inp.validate(False, True)
    except RuckigError:
        return int(Result.ErrorInvalidInput), math.nan, nan, nan
    otg = Ruckig(n, CYCLE)
    traj = Trajectory(n)
    try:
        res = otg.calculate(inp, traj)
    except ValueError as e:
        return int(str(e).split()[0]), math.nan, nan, nan
    except RuckigError as e:
        msg = str(e)
        if "step 1" in msg:
            return int(Result.ErrorExecutionTimeCalculation), math.nan, nan, nan
        if "step 2" in msg or "synchronization" in msg:
            return int(Result.ErrorSynchronizationCalculation), math.nan, nan, nan
        return int(Result.Error), math.nan, nan, nan
    if res not in (Result.Working, Result.Finished):
        return int(res), math.nan, nan, nan
    half = traj.at_time(0.5 * traj.duration)[0]
    return int(res), traj.duration, list(traj.independent_min_durations), list(half)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dofs", type=int, required=True)
    ap.add_argument("--seed", type=int, default=20261221)
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    n = args.dofs
    out = args.out or f"tests/data/sync_modes_{n}dof.csv"

    version = metadata.version("ruckig")
    if version != g.RUCKIG_VERSION:
        print(f"error: ruckig {version} installed, {g.RUCKIG_VERSION} required",
              file=sys.stderr)
        return 2

    s = g.Sampler(args.seed + n)
    edge_i = [0]
    rows, values, stats = [], [], {}
    for i in range(args.count):
        kind = KINDS[i % len(KINDS)]
        dofs = gm.draw_case(s, "beyond" if s.chance(0.25) else "inlimit", n, edge_i)
        if kind == "time_if_necessary":
            # About half the targets at rest.
            for c in dofs:
                if s.chance(0.5):
                    c.vf, c.af = 0.0, 0.0
        modes = draw_modes(s, kind, n)
        min_duration = None
        if s.chance(0.2) and modes != "n" * n:
            min_duration = 10.0 * s.rng.random()
        discrete = s.chance(0.1)
        result, duration, tmin, half = solve(n, dofs, modes, min_duration, discrete)
        floats = []
        for k, c in enumerate(dofs):
            floats += [c.p0, c.v0, c.a0, c.pf, c.vf, c.af, c.lim.vmax, c.lim.vmin, c.lim.amax,
                       c.lim.amin, c.lim.jmax, tmin[k], half[k]]
        md = math.nan if min_duration is None else min_duration
        rows.append([str(i), kind, modes, repr(md), str(int(discrete)), str(result),
                     repr(duration), *map(repr, floats)])
        values.append([md, duration, *floats])
        stats[(kind, result)] = stats.get((kind, result), 0) + 1

    fields = gm.FIELDS + ["tmin", "half"]
    header = (["id", "kind", "modes", "min_duration", "discrete", "result", "duration"]
              + [f"{f}_{k}" for k in range(n) for f in fields])
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    with open(out, "w", newline="") as f:
        f.write(f"# generated by tools/gen_sync_modes.py --dofs {n} --seed {args.seed} "
                f"--count {args.count}\n")
        f.write(f"# oracle: ruckig {version} (PyPI), offline Ruckig({n}, {CYCLE}); modes: "
                f"t time, i time_if_necessary, p phase, n none\n")
        f.write("# result: int(ruckig.Result); negative = failure (duration nan)\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)

    with open(out, newline="") as f:
        parsed = list(csv.reader(ln for ln in f if not ln.startswith("#")))
    assert parsed[0] == header
    for got, want in zip(parsed[1:], values):
        back = [float(got[3]), float(got[6])] + [float(x) for x in got[7:]]
        for x, y in zip(back, want):
            assert (math.isnan(x) and math.isnan(y)) or x.hex() == y.hex(), (got, x, y)

    print(f"wrote {len(rows)} cases to {out} ({os.path.getsize(out)} bytes)")
    for (kind, result), count in sorted(stats.items()):
        print(f"  {kind:18s} result {result:5d}: {count}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
