#!/usr/bin/env python3
"""Generate reference cases of the lower orders for the `otg` crate's tests.

The PyPI package ``ruckig`` (pinned to 0.19.4) is the test oracle: for each random case of
N DOFs, offline, it records the trajectory duration (or the failure) and each DOF's own
minimum duration, with ``max_jerk = inf`` (second order, acceleration-limited) and
``max_acceleration = max_jerk = inf`` (first order, velocity-limited). Kinds, in turn:

``second``   every DOF of the second order, its velocity inside the limits, its current
             acceleration anything within ±2 amax (replaced: an infinite jerk).
``beyond``   every DOF of the second order, about half with a velocity beyond a limit (up
             to 3 times it: braked at the full acceleration first).
``first``    every DOF of the first order (current velocity and acceleration anything).
``mixed``    each DOF of the first, second or third order (a third-order DOF with a
             current acceleration or not, its velocity drawn inside a margin that leaves
             some states beyond the limits by their braking velocity; its target at rest
             or moving).
``phase``    every DOF of the second order with collinear boundary vectors (the first
             DOF's displacement, v0, vf scaled per DOF, a0 = af = 0), phase synchronized.
``velocity`` every DOF of the second order under velocity control.

Half the targets move (vf ≠ 0; af ≠ 0 in a fifth of those), a fifth of the cases add a
``minimum_duration``, a third of the limits are asymmetric (``min_velocity``,
``min_acceleration`` given).

Output: ``tests/data/lower_<N>dof.csv``, one line per case:

    id,kind,sync,interface,min_duration,result,duration,
    p0_0,v0_0,a0_0,pf_0,vf_0,af_0,vmax_0,vmin_0,amax_0,amin_0,jmax_0,tmin_0,p0_1,...

``sync`` is ``time`` or ``phase``, ``interface`` ``position`` or ``velocity``,
``min_duration`` ``nan`` where absent; infinite limits are written ``inf`` / ``-inf``;
``result`` is ``int(ruckig.Result)``, negative = failure (``duration`` and ``tmin``
``nan``). Floats are written with ``repr`` and read back bit-identically.
"""

from __future__ import annotations

import argparse
import csv
import math
import random
import sys
from importlib import metadata

from ruckig import (
    ControlInterface, InputParameter, Result, Ruckig, RuckigError, Synchronization, Trajectory,
)

KINDS = ["second", "beyond", "first", "mixed", "phase", "velocity"]
INF = math.inf


class S:
    def __init__(self, seed: int):
        self.rng = random.Random(seed)

    def u(self, lo: float, hi: float) -> float:
        return lo + (hi - lo) * self.rng.random()

    def log(self, lo: float, hi: float) -> float:
        return math.exp(self.u(math.log(lo), math.log(hi)))

    def chance(self, p: float) -> bool:
        return self.rng.random() < p


def limits(s: S, order: int) -> dict:
    vmax = s.log(0.1, 10.0)
    asym = s.chance(1 / 3)
    vmin = -vmax * s.log(0.5, 2.0) if asym else -vmax
    if order == 1:
        amax, amin, jmax = INF, -INF, INF
    else:
        amax = s.log(0.1, 10.0)
        amin = -amax * s.log(0.5, 2.0) if asym else -amax
        jmax = INF if order == 2 else s.log(0.1, 10.0)
    return dict(vmax=vmax, vmin=vmin, amax=amax, amin=amin, jmax=jmax, asym=asym)


def target(s: S, lim: dict, order: int) -> tuple[float, float]:
    if s.chance(0.5):
        return 0.0, 0.0
    vf = s.u(0.9 * lim["vmin"], 0.9 * lim["vmax"])
    af = 0.0
    if order == 2 and s.chance(0.2):
        af = s.u(lim["amin"], lim["amax"])
    return vf, af


def dof(s: S, order: int, beyond: bool) -> dict:
    lim = limits(s, order)
    p0, pf = s.u(-3.0, 3.0), s.u(-3.0, 3.0)
    if order == 3:
        # Inside: a current state at rest, or with v0 such that braking keeps it inside.
        a0 = s.u(0.5 * lim["amin"], 0.5 * lim["amax"]) if s.chance(0.5) else 0.0
        room = a0 * abs(a0) / (2 * lim["jmax"])
        v0 = s.u(lim["vmin"] - min(room, 0), lim["vmax"] - max(room, 0)) * 0.9
        vf, af = (0.0, 0.0) if s.chance(0.5) else (s.u(0.5 * lim["vmin"], 0.5 * lim["vmax"]), 0.0)
    else:
        if beyond and s.chance(0.5):
            v0 = lim["vmax"] * s.u(1.0, 3.0) if s.chance(0.5) else lim["vmin"] * s.u(1.0, 3.0)
        elif order == 1:
            v0 = s.u(-3 * lim["vmax"], 3 * lim["vmax"])
        else:
            v0 = s.u(lim["vmin"], lim["vmax"])
        a0 = s.u(-2.0, 2.0) * (lim["amax"] if order == 2 else 1.0)
        vf, af = target(s, lim, order)
    return dict(p0=p0, v0=v0, a0=a0, pf=pf, vf=vf, af=af, **lim)


def case(s: S, kind: str, n: int) -> dict:
    sync, interface = "time", "position"
    if kind == "second":
        dofs = [dof(s, 2, False) for _ in range(n)]
    elif kind == "beyond":
        dofs = [dof(s, 2, True) for _ in range(n)]
    elif kind == "first":
        dofs = [dof(s, 1, False) for _ in range(n)]
    elif kind == "mixed":
        dofs = [dof(s, s.rng.choice([1, 2, 3]), False) for _ in range(n)]
    elif kind == "phase":
        sync = "phase"
        lead = dof(s, 2, False)
        lead["a0"], lead["af"] = 0.0, 0.0
        dofs = [lead]
        for _ in range(n - 1):
            d = dof(s, 2, False)
            lam = s.u(-1.5, 1.5)
            d["pf"] = d["p0"] + lam * (lead["pf"] - lead["p0"])
            d["v0"], d["vf"], d["a0"], d["af"] = lam * lead["v0"], lam * lead["vf"], 0.0, 0.0
            dofs.append(d)
    else:
        interface = "velocity"
        dofs = [dof(s, 2, False) for _ in range(n)]
        for d in dofs:
            d["vf"] = s.u(-5.0, 5.0)
            d["v0"] = s.u(-5.0, 5.0)
    min_duration = s.u(0.0, 10.0) if kind != "phase" and s.chance(0.2) else math.nan
    return dict(kind=kind, sync=sync, interface=interface, min_duration=min_duration, dofs=dofs)


def valid(c: dict) -> bool:
    # The targets inside the limits (Ruckig and otg both reject the others).
    for d in c["dofs"]:
        if c["interface"] == "position" and not (d["vmin"] <= d["vf"] <= d["vmax"]):
            return False
    return True


def ruckig_input(c: dict, only: int | None = None) -> InputParameter:
    dofs = c["dofs"] if only is None else [c["dofs"][only]]
    inp = InputParameter(len(dofs))
    col = lambda k: [d[k] for d in dofs]  # noqa: E731
    inp.current_position, inp.current_velocity = col("p0"), col("v0")
    inp.current_acceleration = col("a0")
    inp.target_position, inp.target_velocity = col("pf"), col("vf")
    inp.target_acceleration = col("af")
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = col("vmax"), col("amax"), col("jmax")
    if any(d["asym"] for d in dofs):
        inp.min_velocity, inp.min_acceleration = col("vmin"), col("amin")
    if c["interface"] == "velocity":
        inp.control_interface = ControlInterface.Velocity
    if c["sync"] == "phase" and only is None:
        inp.synchronization = Synchronization.Phase
    if not math.isnan(c["min_duration"]) and only is None:
        inp.minimum_duration = c["min_duration"]
    return inp


def solve(inp: InputParameter) -> tuple[int, float]:
    n = len(inp.current_position)
    otg, traj = Ruckig(n), Trajectory(n)
    try:
        r = otg.calculate(inp, traj)
    except RuckigError as e:
        text = str(e)
        code = -100 if "input" in text and "step" not in text else (-110 if "step 1" in text else -111)
        return code, math.nan
    if int(r) < 0:
        return int(r), math.nan
    return int(r), traj.duration


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--dofs", type=int, default=1)
    ap.add_argument("--seed", type=int, default=20261221)
    ap.add_argument("--count", type=int, default=None)
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    count = a.count or {1: 3000, 3: 1200}.get(a.dofs, 600)
    out = a.out or f"tests/data/lower_{a.dofs}dof.csv"
    s = S(a.seed + a.dofs)
    rows, fails = [], {}
    i = 0
    while len(rows) < count:
        kind = KINDS[i % len(KINDS)]
        i += 1
        c = case(s, kind, a.dofs)
        if not valid(c):
            continue
        result, duration = solve(ruckig_input(c))
        tmins = [solve(ruckig_input(c, k))[1] for k in range(a.dofs)]
        if result < 0:
            fails[kind] = fails.get(kind, 0) + 1
        row = [len(rows), kind, c["sync"], c["interface"], repr(c["min_duration"]), result,
               repr(duration)]
        for d, tm in zip(c["dofs"], tmins):
            row += [repr(d[k]) for k in ("p0", "v0", "a0", "pf", "vf", "af", "vmax", "vmin",
                                         "amax", "amin", "jmax")]
            row.append(repr(tm))
        rows.append(row)
    header = ["id", "kind", "sync", "interface", "min_duration", "result", "duration"]
    for k in range(a.dofs):
        header += [f"{x}_{k}" for x in ("p0", "v0", "a0", "pf", "vf", "af", "vmax", "vmin",
                                         "amax", "amin", "jmax", "tmin")]
    with open(out, "w", newline="") as f:
        f.write(f"# tools/gen_lower.py, ruckig {metadata.version('ruckig')}, seed {a.seed}, "
                f"dofs {a.dofs}, count {count}\n")
        f.write(f"# ruckig failures per kind: {fails}\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)
    # Every float reads back bit-identically.
    with open(out) as f:
        lines = [l for l in f if not l.startswith("#")][1:]
    for line, row in zip(lines, rows):
        for x, y in zip(line.strip().split(","), row):
            if isinstance(y, str) and y not in KINDS and y not in ("time", "phase", "position", "velocity"):
                v = float(x)
                assert (math.isnan(v) and math.isnan(float(y))) or v == float(y), (x, y)
    print(f"{out}: {count} cases, ruckig failures {fails}", file=sys.stderr)


if __name__ == "__main__":
    main()
