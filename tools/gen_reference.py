#!/usr/bin/env python3
"""Generate single-DOF reference cases for the `otg` crate's tests.

The PyPI package ``ruckig`` (pinned to 0.19.4) is used purely as a test
oracle: for each randomly drawn case we record the minimum trajectory
duration it computes (offline, no cycle time).  The Rust implementation is
then checked against these numbers.

Two kinds of files can be produced:

``--kind inlimit`` (default, 20000 cases, ``tests/data/reference_1dof.csv``)
    Current state within the kinematic limits.  Case labels:
    ``type3`` (target v=a=0), ``type4`` (target a=0, v!=0),
    ``type5`` (target v!=0, a!=0), each ~25 %, and ~25 % edge cases cycling
    through ``zero_disp``, ``at_target``, ``on_limit``, ``tiny_disp``,
    ``huge_disp``, ``wide_limits``, ``directional``.

``--kind beyond`` (5000 cases, ``tests/data/reference_beyond_1dof.csv``)
    Current state outside the limits (``beyond_v``, ``beyond_a``,
    ``beyond_va``) or inside them but with an inevitable velocity overshoot
    (``overshoot``).

Output columns (floats are written with ``repr`` so they round-trip):

    id,kind,p0,v0,a0,pf,vf,af,vmax,vmin,amax,amin,jmax,result,duration

``result`` is the integer value of ruckig's ``Result`` enum; ``duration`` is
``nan`` when the calculation failed.  Lines starting with ``#`` are comments.

Braking-velocity conventions used for validity (j = jmax):

* current state (v, a) is reachable-safe iff v and
  b = v + a*|a|/(2j) both lie in [vmin, vmax]
  (ramping a to zero at full jerk moves v by a*|a|/(2j));
* target state (v, a) is reachable iff v and
  b = v - a*|a|/(2j) both lie in [vmin, vmax]
  (the velocity the profile must have passed through just before).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import random
import sys
from dataclasses import dataclass
from importlib import metadata

from ruckig import InputParameter, Result, Ruckig, RuckigError, Trajectory

RUCKIG_VERSION = "0.19.4"

COLUMNS = [
    "id", "kind", "p0", "v0", "a0", "pf", "vf", "af",
    "vmax", "vmin", "amax", "amin", "jmax", "result", "duration",
]

EDGE_KINDS = [
    "zero_disp", "at_target", "on_limit", "tiny_disp",
    "huge_disp", "wide_limits", "directional",
]
BEYOND_KINDS = ["beyond_v", "beyond_a", "beyond_va", "overshoot"]

DEFAULTS = {
    "inlimit": (20000, "tests/data/reference_1dof.csv"),
    "beyond": (5000, "tests/data/reference_beyond_1dof.csv"),
}

# Probability that a drawn velocity/acceleration fraction is exactly zero.
P_ZERO = 0.10
# After this many rejected draws of a state, accelerations are drawn as
# fractions of the largest acceleration for which a valid state exists at
# all (see `Sampler.state`).  Only matters for extreme limit ratios.
FALLBACK_AFTER = 50


# ---------------------------------------------------------------------------
# Limits and validity
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Limits:
    vmax: float
    vmin: float  # negative
    amax: float
    amin: float  # negative
    jmax: float
    directional: bool  # True when vmin/amin are not simply -vmax/-amax


def brake_velocity(v: float, a: float, jmax: float, direction: int) -> float:
    """Velocity after (direction=+1) / before (direction=-1) ramping `a` to 0."""
    return v + direction * a * abs(a) / (2.0 * jmax)


def state_ok(v: float, a: float, lim: Limits, direction: int) -> bool:
    """Validity of a current (direction=+1) or target (direction=-1) state."""
    if not (lim.vmin <= v <= lim.vmax and lim.amin <= a <= lim.amax):
        return False
    b = brake_velocity(v, a, lim.jmax, direction)
    return lim.vmin <= b <= lim.vmax


def current_ok(v: float, a: float, lim: Limits) -> bool:
    return state_ok(v, a, lim, +1)


def target_ok(v: float, a: float, lim: Limits) -> bool:
    return state_ok(v, a, lim, -1)


# ---------------------------------------------------------------------------
# Random drawing
# ---------------------------------------------------------------------------

class Sampler:
    """All random draws go through one seeded `random.Random`."""

    def __init__(self, seed: int):
        self.rng = random.Random(seed)

    # -- primitives --------------------------------------------------------

    def uniform(self, lo: float, hi: float) -> float:
        return self.rng.uniform(lo, hi)

    def loguniform(self, lo: float, hi: float) -> float:
        return math.exp(self.rng.uniform(math.log(lo), math.log(hi)))

    def sign(self) -> float:
        return 1.0 if self.rng.random() < 0.5 else -1.0

    def chance(self, p: float) -> bool:
        return self.rng.random() < p

    def choice(self, seq):
        return self.rng.choice(seq)

    def fraction(self, allow_zero: bool = True) -> float:
        """Uniform in [-1, 1], exactly 0 with probability P_ZERO."""
        if allow_zero and self.rng.random() < P_ZERO:
            return 0.0
        while True:
            u = self.rng.uniform(-1.0, 1.0)
            if u != 0.0:
                return u

    @staticmethod
    def scaled(u: float, lo: float, hi: float) -> float:
        """Map u in [-1, 1] onto [lo, hi] (lo < 0 < hi), 0 -> 0."""
        return u * hi if u >= 0.0 else u * -lo

    # -- limits ------------------------------------------------------------

    def limits(self, wide: bool | None = None, directional: bool = False) -> Limits:
        """vmax, amax, jmax independently log-uniform.

        Half of the cases use [0.1, 10] for all three, the other half
        [1e-3, 1e3]; `wide=True` forces the latter.  With `directional`,
        vmin/amin get magnitudes differing from vmax/amax by a factor in
        [0.1, 1) or (1, 10].
        """
        if wide is None:
            wide = self.chance(0.5)
        lo, hi = (1e-3, 1e3) if wide else (0.1, 10.0)
        vmax = self.loguniform(lo, hi)
        amax = self.loguniform(lo, hi)
        jmax = self.loguniform(lo, hi)
        vmin, amin = -vmax, -amax
        if directional:
            vmin = -self._ratio() * vmax
            amin = -self._ratio() * amax
        return Limits(vmax, vmin, amax, amin, jmax, directional)

    def _ratio(self) -> float:
        r = self.uniform(0.1, 1.0)
        return r if self.chance(0.5) else 1.0 / r

    # -- kinematic states --------------------------------------------------

    def state(self, lim: Limits, direction: int, v_nonzero: bool | None = None,
              a_nonzero: bool | None = None) -> tuple[float, float]:
        """Draw (v, a) as fractions of the limits until `state_ok` holds.

        `v_nonzero` / `a_nonzero`: True forces a non-zero value, False forces
        exactly zero, None allows either (zero with probability P_ZERO).
        """
        attempts = 0
        while True:
            a_hi, a_lo = lim.amax, lim.amin
            if attempts >= FALLBACK_AFTER:
                # Largest |a| for which some v in [vmin, vmax] is valid.
                a_feas = math.sqrt(2.0 * lim.jmax * (lim.vmax - lim.vmin))
                a_hi, a_lo = min(a_hi, a_feas), max(a_lo, -a_feas)
            v = self._component(v_nonzero, lim.vmin, lim.vmax)
            a = self._component(a_nonzero, a_lo, a_hi)
            if state_ok(v, a, lim, direction):
                return v, a
            attempts += 1

    def _component(self, nonzero: bool | None, lo: float, hi: float) -> float:
        if nonzero is False:
            return 0.0
        return self.scaled(self.fraction(allow_zero=nonzero is None), lo, hi)

    def target(self, lim: Limits, ttype: str) -> tuple[float, float]:
        if ttype == "type3":
            return 0.0, 0.0
        if ttype == "type4":
            return self.state(lim, -1, v_nonzero=True, a_nonzero=False)
        if ttype == "type5":
            return self.state(lim, -1, v_nonzero=True, a_nonzero=True)
        raise ValueError(ttype)

    def state_on_limit(self, lim: Limits,
                       direction: int) -> tuple[float, float] | None:
        """A valid state with v and/or a exactly on a limit.

        Modes: `v` (v = vmax or vmin, a drawn), `a` (a = amax or amin, v
        drawn inside the interval that keeps the braking velocity valid),
        `va` (both on a limit), `brake` (a on a limit and the braking
        velocity exactly on a velocity limit).  Returns None if no valid
        state was found in 100 tries (caller redraws the limits).
        """
        for _ in range(100):
            mode = self.choice(["v", "a", "va", "brake"])
            if mode == "v":
                v = lim.vmax if self.chance(0.5) else lim.vmin
                a = self._component(None, lim.amin, lim.amax)
            elif mode == "va":
                v = lim.vmax if self.chance(0.5) else lim.vmin
                a = lim.amax if self.chance(0.5) else lim.amin
            else:
                a = lim.amax if self.chance(0.5) else lim.amin
                shift = direction * a * abs(a) / (2.0 * lim.jmax)
                v_lo = max(lim.vmin, lim.vmin - shift)
                v_hi = min(lim.vmax, lim.vmax - shift)
                if v_lo > v_hi:
                    continue
                if mode == "a":
                    v = self.uniform(v_lo, v_hi)
                else:  # brake: braking velocity lands on the limit
                    v = v_hi if shift > 0 else v_lo
            if state_ok(v, a, lim, direction):
                return v, a
        return None


# ---------------------------------------------------------------------------
# Case construction
# ---------------------------------------------------------------------------

@dataclass
class Case:
    kind: str
    p0: float
    v0: float
    a0: float
    pf: float
    vf: float
    af: float
    lim: Limits


def positions(s: Sampler, scale_range=(1e-3, 1e3)) -> tuple[float, float]:
    scale = s.loguniform(*scale_range)
    return s.uniform(-scale, scale), s.uniform(-scale, scale)


def make_inlimit_case(s: Sampler, kind: str) -> Case:
    ttype = kind if kind in ("type3", "type4", "type5") else \
        s.choice(["type3", "type4", "type5"])

    if kind == "on_limit":
        while True:
            lim = s.limits()
            cur = s.state_on_limit(lim, +1)
            if cur is None:
                continue
            tgt = s.state_on_limit(lim, -1) if s.chance(0.5) else s.target(lim, ttype)
            if tgt is not None:
                break
        p0, pf = positions(s)
        return Case(kind, p0, *cur, pf, *tgt, lim)

    lim = s.limits(wide=True if kind == "wide_limits" else None,
                   directional=(kind == "directional"))

    if kind == "at_target":
        # State valid both as a current and as a target state.
        while True:
            v, a = s.state(lim, +1)
            if target_ok(v, a, lim):
                break
        p0, _ = positions(s)
        return Case(kind, p0, v, a, p0, v, a, lim)

    v0, a0 = s.state(lim, +1)
    vf, af = s.target(lim, ttype)

    if kind == "zero_disp":
        p0, _ = positions(s)
        pf = p0
    elif kind == "tiny_disp":
        scale = s.loguniform(1e-3, 1e3)
        p0 = s.uniform(-scale, scale)
        pf = p0 + s.sign() * scale * s.loguniform(1e-9, 1e-4)
    elif kind == "huge_disp":
        scale = s.loguniform(1e3, 1e6)
        p0 = s.uniform(-scale, scale)
        pf = p0 + s.sign() * s.loguniform(1e3, 1e6)
    else:
        p0, pf = positions(s)
    return Case(kind, p0, v0, a0, pf, vf, af, lim)


def make_beyond_case(s: Sampler, kind: str) -> Case:
    """Current state outside the limits, or inside with inevitable overshoot."""
    lim = s.limits(directional=s.chance(0.25))

    def beyond(lo: float, hi: float) -> float:
        # 1x .. 5x the limit on a random side, strictly outside [lo, hi].
        while True:
            x = (hi if s.chance(0.5) else lo) * s.uniform(1.0, 5.0)
            if not lo <= x <= hi:
                return x

    if kind == "overshoot":
        # v0, a0 inside the limits, but ramping a0 to zero at full jerk
        # carries v past a velocity limit.  Draw a0 first, then v0 from the
        # interval of velocities that overshoot (plain rejection would almost
        # never hit it when a0^2/(2 jmax) is small compared to vmax).
        while True:
            a0 = s.scaled(s.fraction(allow_zero=False), lim.amin, lim.amax)
            shift = a0 * abs(a0) / (2.0 * lim.jmax)
            if shift > 0:
                v0 = s.uniform(max(lim.vmin, lim.vmax - shift), lim.vmax)
            else:
                v0 = s.uniform(lim.vmin, min(lim.vmax, lim.vmin - shift))
            if lim.vmin <= v0 <= lim.vmax and not current_ok(v0, a0, lim):
                break
    else:
        v0 = beyond(lim.vmin, lim.vmax) if kind in ("beyond_v", "beyond_va") \
            else s.scaled(s.fraction(), lim.vmin, lim.vmax)
        a0 = beyond(lim.amin, lim.amax) if kind in ("beyond_a", "beyond_va") \
            else s.scaled(s.fraction(), lim.amin, lim.amax)

    vf, af = s.target(lim, s.choice(["type3", "type4", "type5"]))
    p0, pf = positions(s)
    return Case(kind, p0, v0, a0, pf, vf, af, lim)


def generate(s: Sampler, kind: str, count: int) -> list[Case]:
    cases = []
    edge_i = 0
    for i in range(count):
        if kind == "inlimit":
            r = s.rng.random()
            if r < 0.75:
                k = ("type3", "type4", "type5")[int(r / 0.25)]
            else:
                k = EDGE_KINDS[edge_i % len(EDGE_KINDS)]
                edge_i += 1
            cases.append(make_inlimit_case(s, k))
        else:
            cases.append(make_beyond_case(s, BEYOND_KINDS[i % len(BEYOND_KINDS)]))
    return cases


# ---------------------------------------------------------------------------
# Oracle
# ---------------------------------------------------------------------------

def ruckig_input(c: Case) -> InputParameter:
    """The case as Ruckig's one-DOF input (directional limits only where the case has them)."""
    inp = InputParameter(1)
    inp.current_position = [c.p0]
    inp.current_velocity = [c.v0]
    inp.current_acceleration = [c.a0]
    inp.target_position = [c.pf]
    inp.target_velocity = [c.vf]
    inp.target_acceleration = [c.af]
    inp.max_velocity = [c.lim.vmax]
    inp.max_acceleration = [c.lim.amax]
    inp.max_jerk = [c.lim.jmax]
    if c.lim.directional:
        inp.min_velocity = [c.lim.vmin]
        inp.min_acceleration = [c.lim.amin]
    return inp


def solve(otg: Ruckig, c: Case) -> tuple[int, float, str]:
    """Return (result code, duration or nan, error message or '')."""
    inp = ruckig_input(c)

    # The Python bindings raise RuckigError instead of returning error codes,
    # so map the failure back onto the Result value the C++ API returns.
    try:
        inp.validate(False, True)
    except RuckigError as e:
        return int(Result.ErrorInvalidInput), math.nan, str(e).strip()
    traj = Trajectory(1)
    try:
        res = otg.calculate(inp, traj)
    except RuckigError as e:
        msg = str(e).strip()
        if "step 1" in msg:
            code = Result.ErrorExecutionTimeCalculation
        elif "step 2" in msg or "synchronization" in msg:
            code = Result.ErrorSynchronizationCalculation
        else:
            code = Result.Error
        return int(code), math.nan, msg
    if res in (Result.Working, Result.Finished):
        return int(res), traj.duration, ""
    return int(res), math.nan, ""


# ---------------------------------------------------------------------------
# Output
# ---------------------------------------------------------------------------

def row(i: int, c: Case, result: int, duration: float) -> list[str]:
    L = c.lim
    floats = [c.p0, c.v0, c.a0, c.pf, c.vf, c.af,
              L.vmax, L.vmin, L.amax, L.amin, L.jmax]
    return [str(i), c.kind, *map(repr, floats), str(result), repr(duration)]


def check_round_trip(path: str, rows: list[list[str]], values: list[list[float]]) -> None:
    """Re-read the file and assert every float parses back bit-identically."""
    with open(path, newline="") as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    parsed = list(csv.reader(lines))
    assert parsed[0] == COLUMNS, parsed[0]
    assert len(parsed) - 1 == len(rows)
    for got, want_row, want in zip(parsed[1:], rows, values):
        assert got == want_row
        back = [float(x) for x in got[2:13]] + [float(got[14])]
        for x, y in zip(back, want):
            same = (math.isnan(x) and math.isnan(y)) or x.hex() == y.hex()
            assert same, (got, x, y)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=20261213)
    ap.add_argument("--count", type=int, default=None,
                    help="number of cases (default 20000 inlimit, 5000 beyond)")
    ap.add_argument("--out", default=None,
                    help="output CSV (default tests/data/reference_1dof.csv "
                         "or tests/data/reference_beyond_1dof.csv)")
    ap.add_argument("--kind", choices=sorted(DEFAULTS), default="inlimit")
    args = ap.parse_args(argv)

    count = args.count if args.count is not None else DEFAULTS[args.kind][0]
    out = args.out if args.out is not None else DEFAULTS[args.kind][1]

    version = metadata.version("ruckig")
    if version != RUCKIG_VERSION:
        print(f"error: ruckig {version} installed, {RUCKIG_VERSION} required",
              file=sys.stderr)
        return 2

    s = Sampler(args.seed)
    cases = generate(s, args.kind, count)

    otg = Ruckig(1)  # offline: no cycle time
    rows, values = [], []
    stats: dict[str, list[int]] = {}  # kind -> [total, failures]
    codes: dict[tuple[str, int], int] = {}
    for i, c in enumerate(cases):
        result, duration, _msg = solve(otg, c)
        rows.append(row(i, c, result, duration))
        L = c.lim
        values.append([c.p0, c.v0, c.a0, c.pf, c.vf, c.af,
                       L.vmax, L.vmin, L.amax, L.amin, L.jmax, duration])
        st = stats.setdefault(c.kind, [0, 0])
        st[0] += 1
        if math.isnan(duration):
            st[1] += 1
            codes[(c.kind, result)] = codes.get((c.kind, result), 0) + 1

    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    with open(out, "w", newline="") as f:
        f.write(f"# generated by tools/gen_reference.py --kind {args.kind} "
                f"--seed {args.seed} --count {count}\n")
        f.write(f"# oracle: ruckig {version} (PyPI), offline Ruckig(1), "
                f"duration in seconds\n")
        f.write("# result: int(ruckig.Result); 0=Working 1=Finished "
                "-100=ErrorInvalidInput -110=ErrorExecutionTimeCalculation "
                "-111=ErrorSynchronizationCalculation; duration=nan on failure\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(COLUMNS)
        w.writerows(rows)

    check_round_trip(out, rows, values)

    print(f"wrote {count} cases to {out} ({os.path.getsize(out)} bytes)")
    for k in sorted(stats):
        total, fails = stats[k]
        detail = ", ".join(f"{code}: {n}" for (kk, code), n in sorted(codes.items())
                           if kk == k)
        print(f"  {k:12s} {total:6d} cases, {fails:5d} failures"
              + (f" ({detail})" if detail else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
