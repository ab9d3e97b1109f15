#!/usr/bin/env python3
"""Generate reference cases of the velocity control interface for the `otg` crate's tests.

The PyPI package ``ruckig`` (pinned to 0.19.4) is the test oracle: for each random case of
N DOFs, offline, it records the trajectory duration or the failure and each DOF's own
minimum duration. Kinds, a quarter each:

``inlimit``  every DOF under velocity control, its current acceleration inside its limits.
``beyond``   every DOF under velocity control, about half of them with a current
             acceleration beyond a limit (the brake at full jerk first).
``mixed``    ``per_dof_control_interface``: each DOF velocity or position (the position
             DOFs drawn with the samplers of ``gen_reference_multi.py``, inside or beyond).
``phase``    every DOF under velocity control with collinear boundary vectors (the first
             DOF's v0, a0, vf, af scaled per DOF), ``Synchronization.Phase``.

Half the targets have af = 0; a fifth of the non-phase cases add a ``minimum_duration``.
Velocity DOFs: v0, vf in ±5, the velocity limits drawn but unused (Ruckig ignores them).

Output: ``tests/data/velocity_<N>dof.csv``, one line per case:

    id,kind,interfaces,sync,min_duration,result,duration,
    p0_0,v0_0,a0_0,pf_0,vf_0,af_0,vmax_0,vmin_0,amax_0,amin_0,jmax_0,tmin_0,p0_1,...

``interfaces`` holds one letter per DOF (``v`` velocity, ``p`` position), ``sync`` is
``time`` or ``phase``, ``min_duration`` ``nan`` where absent; ``result`` is
``int(ruckig.Result)``, negative = failure (``duration`` and ``tmin`` ``nan``). Floats are
written with ``repr`` and read back bit-identically.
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
    ControlInterface, Result, Ruckig, RuckigError, Synchronization, Trajectory,
)

KINDS = ["inlimit", "beyond", "mixed", "phase"]


def log_uniform(s: g.Sampler, lo: float, hi: float) -> float:
    return math.exp(math.log(lo) + (math.log(hi) - math.log(lo)) * s.rng.random())


def velocity_case(s: g.Sampler, beyond: bool) -> g.Case:
    amax = log_uniform(s, 0.1, 10.0)
    directional = s.chance(0.3)
    amin = -amax * log_uniform(s, 0.5, 2.0) if directional else -amax
    vmax = log_uniform(s, 0.1, 10.0)
    lim = g.Limits(vmax=vmax, vmin=-vmax, amax=amax, amin=amin, jmax=log_uniform(s, 0.1, 10.0),
                   directional=directional)
    c = g.Case.__new__(g.Case)
    c.kind = "velocity"
    c.lim = lim
    c.p0 = 10.0 * (2.0 * s.rng.random() - 1.0)
    c.pf = 10.0 * (2.0 * s.rng.random() - 1.0)
    c.v0 = 5.0 * (2.0 * s.rng.random() - 1.0)
    c.vf = 5.0 * (2.0 * s.rng.random() - 1.0)
    if beyond:
        c.a0 = amax * (1.0 + 2.0 * s.rng.random()) if s.chance(0.5) else amin * (
            1.0 + 2.0 * s.rng.random())
    else:
        c.a0 = amin + (amax - amin) * s.rng.random()
    c.af = 0.0 if s.chance(0.5) else amin + (amax - amin) * s.rng.random()
    return c


def phase_cases(s: g.Sampler, n: int) -> list[g.Case]:
    base = velocity_case(s, s.chance(0.25))
    out = [base]
    for _ in range(n - 1):
        c = velocity_case(s, False)
        lam = 2.0 * s.rng.random() - 1.0
        c.v0, c.a0, c.vf, c.af = lam * base.v0, lam * base.a0, lam * base.vf, lam * base.af
        # Limits at least the scaled ones, so that the scaled copy often fits.
        b, l = base.lim, c.lim
        c.lim = g.Limits(vmax=l.vmax, vmin=l.vmin,
                         amax=max(l.amax, lam * b.amax, lam * b.amin),
                         amin=min(l.amin, lam * b.amax, lam * b.amin),
                         jmax=max(l.jmax, abs(lam) * b.jmax), directional=True)
        out.append(c)
    return out


def solve(dofs, interfaces: str, sync: str, min_duration):
    n = len(dofs)
    inp = gm.ruckig_input(dofs)
    inp.min_velocity = [c.lim.vmin for c in dofs]
    inp.min_acceleration = [c.lim.amin for c in dofs]
    if interfaces == "v" * n:
        inp.control_interface = ControlInterface.Velocity
    else:
        inp.per_dof_control_interface = [
            ControlInterface.Velocity if x == "v" else ControlInterface.Position
            for x in interfaces]
    inp.synchronization = Synchronization.Phase if sync == "phase" else Synchronization.Time
    if min_duration is not None:
        inp.minimum_duration = min_duration
    nan = [math.nan] * n
    try:
        inp.validate(False, True)
    except RuckigError:
        return int(Result.ErrorInvalidInput), math.nan, nan
    otg = Ruckig(n, 0.01)
    traj = Trajectory(n)
    try:
        res = otg.calculate(inp, traj)
    except ValueError as e:
        return int(str(e).split()[0]), math.nan, nan
    except RuckigError as e:
        msg = str(e)
        if "step 1" in msg:
            return int(Result.ErrorExecutionTimeCalculation), math.nan, nan
        if "step 2" in msg or "synchronization" in msg:
            return int(Result.ErrorSynchronizationCalculation), math.nan, nan
        return int(Result.Error), math.nan, nan
    if res not in (Result.Working, Result.Finished):
        return int(res), math.nan, nan
    return int(res), traj.duration, list(traj.independent_min_durations)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dofs", type=int, required=True)
    ap.add_argument("--seed", type=int, default=20261221)
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    n = args.dofs
    out = args.out or f"tests/data/velocity_{n}dof.csv"

    version = metadata.version("ruckig")
    if version != g.RUCKIG_VERSION:
        print(f"error: ruckig {version} installed, {g.RUCKIG_VERSION} required",
              file=sys.stderr)
        return 2

    s = g.Sampler(args.seed + 7 * n)
    edge_i = [0]
    rows, values, stats = [], [], {}
    for i in range(args.count):
        kind = KINDS[i % len(KINDS)]
        sync = "time"
        if kind == "inlimit":
            dofs, interfaces = [velocity_case(s, False) for _ in range(n)], "v" * n
        elif kind == "beyond":
            dofs = [velocity_case(s, s.chance(0.5)) for _ in range(n)]
            interfaces = "v" * n
        elif kind == "mixed":
            interfaces = "".join(s.choice(["v", "p"]) for _ in range(n))
            pos = gm.draw_case(s, "beyond" if s.chance(0.25) else "inlimit", n, edge_i)
            dofs = [velocity_case(s, s.chance(0.25)) if x == "v" else pos[k]
                    for k, x in enumerate(interfaces)]
        else:
            dofs, interfaces, sync = phase_cases(s, n), "v" * n, "phase"
        min_duration = None
        if kind != "phase" and s.chance(0.2):
            min_duration = 10.0 * s.rng.random()
        result, duration, tmin = solve(dofs, interfaces, sync, min_duration)
        floats = []
        for k, c in enumerate(dofs):
            floats += [c.p0, c.v0, c.a0, c.pf, c.vf, c.af, c.lim.vmax, c.lim.vmin, c.lim.amax,
                       c.lim.amin, c.lim.jmax, tmin[k]]
        md = math.nan if min_duration is None else min_duration
        rows.append([str(i), kind, interfaces, sync, repr(md), str(result), repr(duration),
                     *map(repr, floats)])
        values.append([md, duration, *floats])
        stats[(kind, result)] = stats.get((kind, result), 0) + 1

    fields = gm.FIELDS + ["tmin"]
    header = (["id", "kind", "interfaces", "sync", "min_duration", "result", "duration"]
              + [f"{f}_{k}" for k in range(n) for f in fields])
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    with open(out, "w", newline="") as f:
        f.write(f"# generated by tools/gen_velocity.py --dofs {n} --seed {args.seed} "
                f"--count {args.count}\n")
        f.write(f"# oracle: ruckig {version} (PyPI), offline Ruckig({n}, 0.01); interfaces: "
                f"v velocity, p position\n")
        f.write("# result: int(ruckig.Result); negative = failure (duration nan)\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)

    with open(out, newline="") as f:
        parsed = list(csv.reader(ln for ln in f if not ln.startswith("#")))
    assert parsed[0] == header
    for got, want in zip(parsed[1:], values):
        back = [float(got[4]), float(got[6])] + [float(x) for x in got[7:]]
        for x, y in zip(back, want):
            assert (math.isnan(x) and math.isnan(y)) or x.hex() == y.hex(), (got, x, y)

    print(f"wrote {len(rows)} cases to {out} ({os.path.getsize(out)} bytes)")
    for (kind, result), count in sorted(stats.items()):
        print(f"  {kind:10s} result {result:5d}: {count}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
