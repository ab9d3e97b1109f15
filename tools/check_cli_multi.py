#!/usr/bin/env python3
"""Check the `otg` CLI (examples/cli.rs) on synchronized multi-DOF cases against Ruckig.

Draws unseen random N-DOF cases with the samplers of ``gen_reference_multi.py`` (another
seed than the committed reference data), sends them as JSON lines (time synchronization,
the default) to ``target/release/examples/cli --sample K`` in one subprocess call, and
checks every answer:

* no error;
* every DOF's samples pass the single-DOF checks of ``check_cli.py`` (start, end at the
  target, limits once inside them, jerk-consistent continuity, the step output);
* every DOF ends at the synchronization time (``dof_durations`` equal to ``duration``
  within 1e-9, or 0 for a DOF at rest on a target at rest), and the duration is at least
  every DOF's own minimum (``min_durations``);
* the synchronization time equals Ruckig's (offline ``Ruckig(N).calculate``, time
  synchronization) within 1e-9 relative where Ruckig succeeds; where it fails, ours must
  still be valid; where ours is shorter (and valid) it is counted separately.

With ``--timing R``, calculation times side by side: ours (``calc_ns``, min over R
in-process calculations) and Ruckig's (``calculation_duration`` of the first ``update`` of
a fresh ``Ruckig(N, 0.001)``, min over R), with the ratio ours/Ruckig.

Run through ``tools/check_cli_multi.sh`` (builds the CLI, ensures the venv). Exit code 1 on
any error, invalid trajectory or duration mismatch.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True

import check_cli as cc  # noqa: E402
import gen_reference as gr  # noqa: E402
import gen_reference_multi as gm  # noqa: E402
from ruckig import OutputParameter, Ruckig, RuckigError  # noqa: E402

SYNC_TOL = 1e-9  # every DOF's end vs the synchronization time, relative


def case_json(dofs: list[gr.Case]) -> dict:
    inp = gm.ruckig_input(dofs)
    d = {
        "dofs": len(dofs),
        "current_position": list(inp.current_position),
        "current_velocity": list(inp.current_velocity),
        "current_acceleration": list(inp.current_acceleration),
        "target_position": list(inp.target_position),
        "target_velocity": list(inp.target_velocity),
        "target_acceleration": list(inp.target_acceleration),
        "max_velocity": list(inp.max_velocity),
        "max_acceleration": list(inp.max_acceleration),
        "max_jerk": list(inp.max_jerk),
        "min_velocity": [c.lim.vmin for c in dofs],
        "min_acceleration": [c.lim.amin for c in dofs],
    }
    return d


def dof_view(o: dict, i: int) -> dict:
    """The answer as a one-DOF answer for DOF i (for check_cli.check_answer)."""
    S = o["samples"]
    d = o["duration"]
    return {
        "status": o["status"],
        "duration": d,
        "dof_durations": [d],
        "profiles": [o["profiles"][i]],
        "new_position": [o["new_position"][i]],
        "new_velocity": [o["new_velocity"][i]],
        "new_acceleration": [o["new_acceleration"][i]],
        "new_jerk": [o["new_jerk"][i]],
        "samples": {"t": S["t"], **{k: [S[k][i]] for k in
                                    ("position", "velocity", "acceleration", "jerk")}},
    }


def ruckig_update_ns(dofs: list[gr.Case], reps: int) -> float | None:
    best = math.inf
    inp = gm.ruckig_input(dofs)
    for _ in range(reps):
        otg = Ruckig(len(dofs), cc.CYCLE_TIME)
        out = OutputParameter(len(dofs))
        try:
            otg.update(inp, out)
        except (RuckigError, ValueError):
            return None
        best = min(best, out.calculation_duration * 1e3)
    return best


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dofs", type=int, required=True)
    ap.add_argument("--count", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=777)
    ap.add_argument("--kind", choices=["inlimit", "beyond"], default="inlimit")
    ap.add_argument("--sample", type=int, default=100, metavar="K")
    ap.add_argument("--timing", type=int, default=None, metavar="R")
    ap.add_argument("--cli", default=cc.DEFAULT_CLI)
    ap.add_argument("--show", type=int, default=5)
    args = ap.parse_args(argv)
    n = args.dofs

    s = gr.Sampler(args.seed * 1000 + n)
    edge_i = [0]
    cases = [gm.draw_case(s, args.kind, n, edge_i) for _ in range(args.count)]
    inputs = [case_json(c) for c in cases]
    lines = cc.run_cli(args.cli, inputs, args.sample, args.timing)
    if lines is None:
        return 1

    otg = Ruckig(n)
    classes = ["error", "invalid", "mismatch", "ruckig_failed_ours_valid", "ours_shorter"]
    found: dict[str, list] = {k: [] for k in classes}
    ok_match, worst = 0, 0.0
    calc_ours, calc_ruckig, ratios = [], [], []
    for i, (dofs, inp, line) in enumerate(zip(cases, inputs, lines)):
        rec = {"id": i, "input": inp}
        o = json.loads(line)
        code, r_dur = gm.solve(otg, dofs)
        r_ok = not math.isnan(r_dur)
        if o.get("status") == "error":
            found["error"].append({**rec, "error": o.get("error"), "ruckig": r_dur})
            continue
        d = o["duration"]
        probs = []
        for k, c in enumerate(dofs):
            strict = args.kind == "inlimit" or gr.current_ok(c.v0, c.a0, c.lim)
            probs += [f"dof {k}: {p}" for p in cc.check_answer(c, dof_view(o, k), args.sample,
                                                                strict_start=strict)]
            dk, mk = o["dof_durations"][k], o["min_durations"][k]
            if not (abs(dk - d) <= SYNC_TOL * d or (dk == 0.0 and mk == 0.0)):
                probs.append(f"dof {k} ends at {dk}, not at the synchronization time {d}")
            if mk > d * (1 + 1e-12):
                probs.append(f"dof {k}: minimum {mk} above the synchronization time {d}")
        if probs:
            found["invalid"].append({**rec, "problems": probs[:3], "ours": d})
            continue
        if not r_ok:
            found["ruckig_failed_ours_valid"].append({**rec, "ruckig": code, "ours": d})
        else:
            rel = abs(d - r_dur) / r_dur if r_dur > 0 else abs(d)
            if rel <= cc.DURATION_TOL:
                ok_match += 1
                worst = max(worst, rel)
            elif d < r_dur:
                found["ours_shorter"].append({**rec, "ours": d, "ruckig": r_dur, "rel": rel})
            else:
                found["mismatch"].append({**rec, "ours": d, "ruckig": r_dur, "rel": rel,
                                          "limiting": o.get("limiting_dof")})
        if args.timing is not None and "calc_ns" in o and r_ok:
            rn = ruckig_update_ns(dofs, args.timing)
            if rn:
                calc_ours.append(float(o["calc_ns"]))
                calc_ruckig.append(rn)
                ratios.append(o["calc_ns"] / rn)

    print(f"check_cli_multi: dofs={n} kind={args.kind} seed={args.seed} count={args.count} "
          f"sample={args.sample}")
    for k in classes:
        print(f"  {k:26s} {len(found[k]):6d}")
    print(f"  synchronization time equal to Ruckig's within {cc.DURATION_TOL:g}: {ok_match} "
          f"(worst relative difference {worst:.3e})")
    for k in classes:
        if found[k] and args.show > 0 and k != "ruckig_failed_ours_valid":
            print(f"\nfirst {min(args.show, len(found[k]))} of {len(found[k])} {k}:")
            for r in found[k][: args.show]:
                print(json.dumps(r))
    if args.timing is not None:
        print(f"\ntiming (min over {args.timing} runs, {len(ratios)} cases where both succeed):")
        print(f"  ours   calculate [ns]      {cc.stats(calc_ours)}")
        print(f"  ruckig update    [ns]      {cc.stats(calc_ruckig)}")
        print(f"  ratio ours/ruckig          {cc.stats(ratios)}")
    return 1 if found["error"] or found["invalid"] or found["mismatch"] else 0


if __name__ == "__main__":
    sys.exit(main())
