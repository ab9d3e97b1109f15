#!/usr/bin/env python3
"""Check the `otg` CLI (examples/cli.rs) from outside against Ruckig.

Draws unseen random single-DOF cases with the sampling functions of
``gen_reference.py`` (same generator, different seed), sends them as JSON
lines to ``target/release/examples/cli --sample K`` in one subprocess call,
and checks every answer:

* no error (``inlimit``; for ``beyond`` errors are only counted);
* the samples start at the given state and end at the target;
* they respect every limit (for ``beyond``: inside an envelope set by the
  start state until the state is back inside the limits, then the limits);
* consecutive samples are consistent with |jerk| <= J (Taylor bounds on
  position, velocity and acceleration), and so is the step output
  ``new_*`` one cycle after the start;
* the duration equals Ruckig's (offline ``Ruckig(1).calculate``) within
  1e-9 relative.  Where Ruckig fails, ours must still be valid.  A
  difference counts as legitimate (reported separately, with its reason)
  when ours is valid and either shorter in a known class where Ruckig is not
  time-optimal (current state exactly at the target; braking velocity of the
  current state, or of the target state, exactly on a velocity limit), or
  Ruckig's own trajectory fails the standard ours is held to (misses the
  target, also in exact arithmetic relative to the extent of the motion, its brake ends slightly beyond a limit it should end on, it
  crosses a limit, or it holds an acceleration that is neither zero nor a
  limit) and ours is shorter, or longer by at most 1e-6 relative.

With ``--timing R`` it also compares calculation times: ours (``calc_ns`` of
the CLI, min over R in-process calculations) against Ruckig
(``OutputParameter.calculation_duration`` of the first ``update`` of a fresh
``Ruckig(1, 0.001)``, min over R).

Run through ``tools/check_cli.sh`` (builds the CLI, ensures the venv).
Exit code 1 on any invalid trajectory or duration mismatch, and on any
error for ``--kind inlimit``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no tools/__pycache__ from importing gen_reference

import gen_reference as gr  # noqa: E402  (needs the sys.path entry above)
from ruckig import (  # noqa: E402
    OutputParameter, Ruckig, RuckigError, Trajectory)

DEFAULT_CLI = os.path.join(ROOT, "target", "release", "examples", "cli")
CYCLE_TIME = 0.001

# Tolerances (relative to the scale named in each use).
START_TOL = 1e-12      # sample 0 vs the current state
END_POS_TOL = 1e-8     # last sample vs target position, relative to the position scale
END_VA_TOL = 1e-9      # last sample vs target velocity/acceleration, relative to the range
LIMIT_TOL = 1e-9       # limits, relative to the limit range
JERK_TOL = 1e-9        # relative slack on the jerk bound
ROUND_TOL = 1e-11      # rounding slack of the continuity checks between interior samples
DURATION_TOL = 1e-9    # duration vs Ruckig, relative
LEGIT_BRAKE_TOL = 1e-12  # braking velocity "exactly" on a velocity limit
RUCKIG_MISS = 1e-3     # Ruckig's exact end-position miss, relative to its motion's extent


# ---------------------------------------------------------------------------
# Cases
# ---------------------------------------------------------------------------

def case_json(c: gr.Case) -> dict:
    L = c.lim
    d = {
        "dofs": 1,
        "current_position": [c.p0], "current_velocity": [c.v0],
        "current_acceleration": [c.a0],
        "target_position": [c.pf], "target_velocity": [c.vf],
        "target_acceleration": [c.af],
        "max_velocity": [L.vmax], "max_acceleration": [L.amax], "max_jerk": [L.jmax],
    }
    # Like gen_reference.solve: explicit minimum limits only when directional.
    if L.directional:
        d["min_velocity"] = [L.vmin]
        d["min_acceleration"] = [L.amin]
    return d


ruckig_input = gr.ruckig_input


def at_target(c: gr.Case) -> bool:
    return c.p0 == c.pf and c.v0 == c.vf and c.a0 == c.af


def on_velocity_limit(v: float, a: float, L: gr.Limits, direction: int) -> bool:
    """Braking velocity (direction +1: of a current state, -1: of a target state)
    exactly on a velocity limit."""
    b = gr.brake_velocity(v, a, L.jmax, direction)
    return (abs(b - L.vmax) <= LEGIT_BRAKE_TOL * L.vmax
            or abs(b - L.vmin) <= LEGIT_BRAKE_TOL * abs(L.vmin))


def ruckig_flaws(c: gr.Case) -> list[str]:
    """Where Ruckig's own trajectory falls short of the standard we hold ours to, judged
    from its segments (brake pre-trajectory, then the 7-segment profile):

    * its end state misses the target by more than our end tolerances;
    * the brake ends slightly (LIMIT_TOL .. 1e-6 of the range) beyond a limit it was meant
      to end on, or the profile after it crosses a limit (at a segment boundary or a
      velocity extremum);
    * a zero-jerk segment of the profile holds an acceleration that is neither zero nor a
      limit: never time-optimal, so Ruckig's duration is not the minimum there.
    """
    L = c.lim
    traj = Trajectory(1)
    try:
        Ruckig(1).calculate(ruckig_input(c), traj)
    except RuckigError:
        return []
    prof = traj.profiles[0][0]
    vr, ar = L.vmax - L.vmin, L.amax - L.amin
    vs, as_ = max(vr, abs(c.v0)), max(ar, abs(c.a0))
    vtol, atol = LIMIT_TOL * vr, LIMIT_TOL * ar
    flaws: list[str] = []
    p, v, a = c.p0, c.v0, c.a0
    ps = max(abs(c.p0), abs(c.pf))
    segs = [(t, j, "brake") for t, j in zip(prof.brake.t, prof.brake.j)]
    segs += [(t, j, "profile") for t, j in zip(prof.t, prof.j)]
    was_brake = True
    is_in = False  # inside the limits (from then on the profile must stay inside)
    for n, (t, j, part) in enumerate(segs):
        if part == "profile" and was_brake:
            was_brake = False
            # A brake that is meant to end on a limit but ends a little beyond it (a brake
            # may also end far outside by design, when the profile can continue from there).
            b = v + a * abs(a) / (2.0 * L.jmax)
            over = max(v - L.vmax, L.vmin - v, b - L.vmax, L.vmin - b) / vr
            over = max(over, (a - L.amax) / ar, (L.amin - a) / ar)
            if LIMIT_TOL < over <= 1e-6:
                flaws.append(f"brake ends {over:.1e} (of the range) beyond a limit, "
                             f"at v={v!r}, a={a!r}")
        if part == "profile":
            is_in = is_in or inside(v, a, L, vtol, atol)
            if j == 0.0 and t > 0.0 and min(abs(a), abs(a - L.amax), abs(a - L.amin)) > atol:
                flaws.append(f"holds a={a!r} (not 0 or a limit) for {t!r} s")
        a1 = a + j * t
        if is_in and j != 0.0 and (a < 0.0) != (a1 < 0.0):
            v_ext = v - a * a / (2.0 * j)
            if not L.vmin - vtol <= v_ext <= L.vmax + vtol:
                flaws.append(f"velocity extremum {v_ext!r} beyond the limits")
        p, v, a = p + t * (v + t * (0.5 * a + t * j / 6.0)), v + t * (a + 0.5 * t * j), a1
        ps = max(ps, abs(p))
        if is_in and not (L.vmin - vtol <= v <= L.vmax + vtol
                          and L.amin - atol <= a <= L.amax + atol):
            flaws.append(f"segment {n} ends beyond the limits at v={v!r}, a={a!r}")
    if (abs(p - c.pf) > END_POS_TOL * ps or abs(v - c.vf) > END_VA_TOL * vs
            or abs(a - c.af) > END_VA_TOL * as_):
        flaws.append(f"ends at ({p!r}, {v!r}, {a!r}), target ({c.pf!r}, {c.vf!r}, {c.af!r})")
    # The same end, integrated exactly and compared with the extent of the motion itself:
    # for motions far below the magnitude of the positions, a profile can meet the
    # tolerance above and still not be a solution (Ruckig's position check is absolute).
    pe, ve, ae = Fraction(c.p0), Fraction(c.v0), Fraction(c.a0)
    extent = Fraction(0)
    for t, j, _ in segs:
        t, j = Fraction(t), Fraction(j)
        pe, ve, ae = (pe + t * (ve + t * (ae / 2 + t * j / 6)), ve + t * (ae + t * j / 2),
                      ae + t * j)
        extent = max(extent, abs(pe - Fraction(c.p0)))
    miss = abs(pe - Fraction(c.pf))
    if extent > 0 and miss > RUCKIG_MISS * extent:
        flaws.append(f"misses the target position by {float(miss / extent):.2e} of the "
                     f"motion's extent (exact integration of its segments)")
    return flaws


def legit_reason(c: gr.Case, ours: float, theirs: float, rel: float) -> str | None:
    """Why our (valid) duration may legitimately differ from Ruckig's; None if not."""
    if ours < theirs:
        if at_target(c):
            return "current state equals the target"
        if on_velocity_limit(c.v0, c.a0, c.lim, +1):
            return "braking velocity on a velocity limit"
        if on_velocity_limit(c.vf, c.af, c.lim, -1):
            return "target braking velocity on a velocity limit"
    flaws = ruckig_flaws(c)
    # Shorter than a flawed Ruckig trajectory: fine at any size. Longer: only by about the
    # size of the slack Ruckig took.
    if flaws and (ours < theirs or rel <= 1e-6):
        return "ruckig flawed: " + "; ".join(flaws)
    return None


# ---------------------------------------------------------------------------
# Validity of one answer
# ---------------------------------------------------------------------------

def inside(v: float, a: float, L: gr.Limits, vtol: float, atol: float) -> bool:
    """Current-state validity (v, a and the braking velocity), with tolerance."""
    if not (L.vmin - vtol <= v <= L.vmax + vtol and L.amin - atol <= a <= L.amax + atol):
        return False
    b = v + a * abs(a) / (2.0 * L.jmax)
    return L.vmin - vtol <= b <= L.vmax + vtol


def taylor_problem(name: str, s0: tuple, s1: tuple, dt: float, J: float,
                   tols: tuple) -> str | None:
    """Whether state s1 = (p, v, a) can follow s0 after dt with |jerk| <= J."""
    p0, v0, a0 = s0
    p1, v1, a1 = s1
    tp, tv, ta = tols
    slack = 1.0 + JERK_TOL
    ep = abs(p1 - (p0 + dt * (v0 + dt * 0.5 * a0))) - (J * dt ** 3 / 6.0 * slack + tp)
    ev = abs(v1 - (v0 + dt * a0)) - (J * dt * dt / 2.0 * slack + tv)
    ea = abs(a1 - a0) - (J * dt * slack + ta)
    bad = [f"{n} off by {e:.3e} beyond the jerk bound"
           for n, e in (("position", ep), ("velocity", ev), ("acceleration", ea)) if e > 0]
    return f"{name}: " + ", ".join(bad) if bad else None


def check_answer(c: gr.Case, o: dict, k: int, strict_start: bool) -> list[str]:
    """Problems with one successful answer (empty list: valid)."""
    L = c.lim
    J = L.jmax
    probs: list[str] = []
    S = o.get("samples")
    if not isinstance(S, dict):
        return ["no samples in the output"]
    try:
        t = S["t"]
        p, v, a, j = (S[x][0] for x in ("position", "velocity", "acceleration", "jerk"))
    except (KeyError, IndexError, TypeError) as e:
        return [f"malformed samples: {e!r}"]
    d = o.get("duration")
    if not all(len(x) == k + 1 for x in (t, p, v, a, j)):
        return [f"expected {k + 1} samples"]
    if not isinstance(d, (int, float)) or not d >= 0.0:
        return [f"bad duration {d!r}"]
    if o.get("dof_durations") != [d]:
        probs.append(f"dof_durations {o.get('dof_durations')} != [duration {d}]")
    if t[0] != 0.0 or t[-1] != d or any(t2 < t1 for t1, t2 in zip(t, t[1:])):
        probs.append("sample times are not 0 .. duration, increasing")
    profs = o.get("profiles")
    if not (isinstance(profs, list) and len(profs) == 1 and isinstance(profs[0].get("main"), str)
            and isinstance(profs[0].get("intermediate"), list)):
        probs.append(f"bad profiles {profs!r}")

    vr, ar = L.vmax - L.vmin, L.amax - L.amin
    vs, as_ = max(vr, abs(c.v0)), max(ar, abs(c.a0))
    ps = max(abs(c.p0), abs(c.pf), max(abs(x) for x in p), 1e-300)

    # Start and end.
    if (abs(p[0] - c.p0) > START_TOL * ps or abs(v[0] - c.v0) > START_TOL * vs
            or abs(a[0] - c.a0) > START_TOL * as_):
        probs.append(f"starts at ({p[0]!r}, {v[0]!r}, {a[0]!r}), not at the current state")
    if (abs(p[-1] - c.pf) > END_POS_TOL * ps or abs(v[-1] - c.vf) > END_VA_TOL * vs
            or abs(a[-1] - c.af) > END_VA_TOL * as_):
        probs.append(f"ends at ({p[-1]!r}, {v[-1]!r}, {a[-1]!r}), not at the target")

    # Limits: strict once the state is inside (from the start for in-limit cases);
    # before that, no worse than the start state and its braking velocity.
    vtol, atol = LIMIT_TOL * vr, LIMIT_TOL * ar
    b0 = c.v0 + c.a0 * abs(c.a0) / (2.0 * J)
    env_v = (min(L.vmin, c.v0, b0) - LIMIT_TOL * vs, max(L.vmax, c.v0, b0) + LIMIT_TOL * vs)
    env_a = (min(L.amin, c.a0) - LIMIT_TOL * as_, max(L.amax, c.a0) + LIMIT_TOL * as_)
    is_in = strict_start
    for i in range(k + 1):
        if not is_in:
            is_in = inside(v[i], a[i], L, vtol, atol)
        lo_v, hi_v = (L.vmin - vtol, L.vmax + vtol) if is_in else env_v
        lo_a, hi_a = (L.amin - atol, L.amax + atol) if is_in else env_a
        if not lo_v <= v[i] <= hi_v:
            probs.append(f"velocity {v[i]!r} beyond [{lo_v!r}, {hi_v!r}] at t={t[i]!r}")
            break
        if not lo_a <= a[i] <= hi_a:
            probs.append(f"acceleration {a[i]!r} beyond [{lo_a!r}, {hi_a!r}] at t={t[i]!r}")
            break
        if abs(j[i]) > J * (1.0 + JERK_TOL):
            probs.append(f"jerk {j[i]!r} beyond {J!r} at t={t[i]!r}")
            break

    # Continuity: consecutive samples consistent with |jerk| <= J. The last interval may
    # carry the end-state rounding (the end is the target exactly), up to the end tolerances.
    interior = (ROUND_TOL * ps, ROUND_TOL * vs, ROUND_TOL * as_)
    final = (END_POS_TOL * ps, END_VA_TOL * vs, END_VA_TOL * as_)
    for i in range(k):
        pr = taylor_problem(f"samples {i}->{i + 1} (t={t[i]!r})", (p[i], v[i], a[i]),
                            (p[i + 1], v[i + 1], a[i + 1]), t[i + 1] - t[i], J,
                            final if i == k - 1 else interior)
        if pr:
            probs.append(pr)
            break

    # The step output: one cycle after the start, on the same jerk-limited motion.
    try:
        new = (o["new_position"][0], o["new_velocity"][0], o["new_acceleration"][0])
        new_j = o["new_jerk"][0]
    except (KeyError, IndexError, TypeError):
        probs.append("missing new_* fields")
    else:
        pr = taylor_problem("new state", (c.p0, c.v0, c.a0), new, CYCLE_TIME, J, final)
        if pr:
            probs.append(pr)
        if abs(new_j) > J * (1.0 + JERK_TOL):
            probs.append(f"new_jerk {new_j!r} beyond {J!r}")
        want = "finished" if CYCLE_TIME >= d else "working"
        if o.get("status") != want:
            probs.append(f"status {o.get('status')!r}, expected {want!r}")
    return probs


# ---------------------------------------------------------------------------
# Timing of Ruckig
# ---------------------------------------------------------------------------

def ruckig_update_ns(c: gr.Case, reps: int) -> float | None:
    """Min over `reps` of the first online update of a fresh Ruckig(1, 0.001) [ns]."""
    best = math.inf
    inp = ruckig_input(c)
    for _ in range(reps):
        otg = Ruckig(1, CYCLE_TIME)
        out = OutputParameter(1)
        try:
            otg.update(inp, out)
        except RuckigError:
            return None
        best = min(best, out.calculation_duration * 1e3)
    return best


def stats(xs: list[float]) -> str:
    if not xs:
        return "n/a"
    s = sorted(xs)
    p99 = s[min(len(s) - 1, math.ceil(0.99 * len(s)) - 1)]
    return f"mean {sum(s) / len(s):10.3f}  p99 {p99:10.3f}  max {s[-1]:10.3f}"


# ---------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------

def run_cli(cli: str, inputs: list[dict], sample: int, timing: int | None) -> list[str] | None:
    """The CLI's output lines for `inputs` (one subprocess call), or None (reported) when
    it fails or answers with the wrong number of lines."""
    cmd = [cli, "--sample", str(sample)]
    if timing is not None:
        cmd += ["--timing", str(timing)]
    payload = "".join(json.dumps(x) + "\n" for x in inputs)
    proc = subprocess.run(cmd, input=payload, capture_output=True, text=True, check=False)
    lines = proc.stdout.splitlines()
    if proc.returncode != 0 or len(lines) != len(inputs):
        print(f"error: {' '.join(cmd)} exited with {proc.returncode} and {len(lines)} lines "
              f"for {len(inputs)} inputs\n{proc.stderr}", file=sys.stderr)
        return None
    return lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=777,
                    help="random seed (default 777; the reference data uses 20261213)")
    ap.add_argument("--kind", choices=["inlimit", "beyond"], default="inlimit")
    ap.add_argument("--sample", type=int, default=200, metavar="K",
                    help="sample intervals per trajectory (default 200)")
    ap.add_argument("--timing", type=int, default=None, metavar="R",
                    help="also compare calculation times, min over R repetitions")
    ap.add_argument("--cli", default=DEFAULT_CLI, help=f"CLI binary (default {DEFAULT_CLI})")
    ap.add_argument("--show", type=int, default=5, help="list this many cases per failure class")
    ap.add_argument("--dump", default=None, metavar="FILE",
                    help="write every failing case as a JSON line to FILE")
    args = ap.parse_args(argv)
    if args.sample < 1 or args.count < 1 or (args.timing is not None and args.timing < 1):
        ap.error("--count, --sample and --timing must be positive")

    version = gr.metadata.version("ruckig")
    if version != gr.RUCKIG_VERSION:
        print(f"error: ruckig {version} installed, {gr.RUCKIG_VERSION} required", file=sys.stderr)
        return 2

    cases = gr.generate(gr.Sampler(args.seed), args.kind, args.count)
    inputs = [case_json(c) for c in cases]

    lines = run_cli(args.cli, inputs, args.sample, args.timing)
    if lines is None:
        return 1

    otg = Ruckig(1)
    classes = ["error", "invalid", "mismatch", "ruckig_failed_ours_valid", "legit_difference"]
    found: dict[str, list[dict]] = {k: [] for k in classes}
    per_kind: dict[str, dict[str, int]] = {}
    ok_match = 0
    worst_rel = 0.0
    calc_ours: list[float] = []
    calc_ruckig: list[float] = []
    ratios: list[float] = []

    for i, (c, inp, line) in enumerate(zip(cases, inputs, lines)):
        pk = per_kind.setdefault(c.kind, {"cases": 0, **{k: 0 for k in classes}})
        pk["cases"] += 1
        rec = {"id": i, "kind": c.kind, "input": inp}

        def note(cls: str, **extra) -> None:
            pk[cls] += 1
            found[cls].append({**rec, **extra})

        try:
            o = json.loads(line)
        except json.JSONDecodeError as e:
            note("invalid", problems=[f"unparsable output line: {e}"])
            continue
        code, r_dur, r_msg = gr.solve(otg, c)
        r_ok = not math.isnan(r_dur)
        if o.get("status") == "error":
            note("error", error=o.get("error"), ruckig=r_dur if r_ok else r_msg)
            continue
        probs = check_answer(c, o, args.sample, strict_start=(args.kind == "inlimit"))
        ours = o.get("duration")
        prof = o.get("profiles", [{}])[0]
        info = {"ours": ours, "ruckig": r_dur if r_ok else None,
                "profile": prof.get("main"), "intermediate": prof.get("intermediate")}
        if probs:
            note("invalid", problems=probs, **info)
            continue
        if not r_ok:
            first = r_msg.splitlines()[0] if r_msg else ""
            note("ruckig_failed_ours_valid", ruckig_error=f"{code}: {first}", **info)
        else:
            rel = abs(ours - r_dur) / r_dur if r_dur > 0 else abs(ours)
            if rel > DURATION_TOL:
                why = legit_reason(c, ours, r_dur, rel)
                if why:
                    note("legit_difference", why=why, rel=rel, **info)
                else:
                    note("mismatch", rel=rel, **info)
            else:
                ok_match += 1
                worst_rel = max(worst_rel, rel)
        if args.timing is not None and "calc_ns" in o:
            rn = ruckig_update_ns(c, args.timing)
            if rn is not None and rn > 0:
                calc_ours.append(float(o["calc_ns"]))
                calc_ruckig.append(rn)
                ratios.append(o["calc_ns"] / rn)

    # Summary.
    short = {"error": "errors", "invalid": "invalid", "mismatch": "dur.mism.",
             "ruckig_failed_ours_valid": "rk.fail(ok)", "legit_difference": "legit.diff"}
    print(f"check_cli: kind={args.kind} seed={args.seed} count={args.count} "
          f"sample={args.sample} cli={os.path.relpath(args.cli, ROOT)}")
    head = f"{'case kind':14s} {'cases':>6s} " + " ".join(f"{short[k]:>14s}" for k in classes)
    print(head)
    print("-" * len(head))
    total = {"cases": 0, **{k: 0 for k in classes}}
    for kind in sorted(per_kind):
        row = per_kind[kind]
        for key, n in row.items():
            total[key] += n
        print(f"{kind:14s} {row['cases']:6d} " + " ".join(f"{row[k]:14d}" for k in classes))
    print("-" * len(head))
    print(f"{'total':14s} {total['cases']:6d} " + " ".join(f"{total[k]:14d}" for k in classes))
    print(f"durations equal to Ruckig's within {DURATION_TOL:g}: {ok_match} "
          f"(worst relative difference {worst_rel:.3e})")

    reasons: dict[str, int] = {}
    for r in found["legit_difference"]:
        key = r["why"].split(":")[0] + (" (ours longer)" if r["ours"] > r["ruckig"] else "")
        reasons[key] = reasons.get(key, 0) + 1
    for why, n in sorted(reasons.items()):
        print(f"  legitimate difference (ours valid), {why}: {n}")

    for cls in classes:
        if found[cls] and args.show > 0:
            print(f"\nfirst {min(args.show, len(found[cls]))} of {len(found[cls])} {cls}:")
            for r in found[cls][: args.show]:
                print(json.dumps(r))
    if args.dump:
        with open(args.dump, "w") as f:
            for cls in ("error", "invalid", "mismatch"):
                for r in found[cls]:
                    f.write(json.dumps({"class": cls, **r}) + "\n")

    if args.timing is not None:
        print(f"\ntiming (min over {args.timing} runs, {len(ratios)} cases where both succeed):")
        print(f"  ours   calculate [ns]      {stats(calc_ours)}")
        print(f"  ruckig update    [ns]      {stats(calc_ruckig)}")
        print(f"  ratio ours/ruckig          {stats(ratios)}")

    bad = total["invalid"] + total["mismatch"]
    if args.kind == "inlimit":
        bad += total["error"]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
