#!/usr/bin/env python3
"""Writes tests/data/regressions_1dof.csv: hand-picked hard single-DOF cases, with Ruckig
0.19.4's duration where it is meaningful (run with tools/.venv/bin/python)."""
import csv, math, sys
from pathlib import Path
# The repository's root, found from this script (tools/), not from one machine's checkout.
ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / 'tools'))
from gen_reference import solve, Case, Limits
from ruckig import Ruckig

otg = Ruckig(1)
rows = []
# (kind, p0, v0, a0, pf, vf, af, vmax, vmin, amax, amin, jmax, reference)
#   reference: 'ruckig' (Ruckig's duration, its result code), a float (exact duration,
#   result 0), or None (no reference: result -1, nan).
C = []
PENDING = []
def note(text):
    PENDING.append(text)
def add(kind, p0, v0, a0, pf, vf, af, vmax, vmin, amax, amin, jmax, ref='ruckig'):
    C.append((kind, p0, v0, a0, pf, vf, af, vmax, vmin, amax, amin, jmax, ref, list(PENDING)))
    PENDING.clear()
def sym(kind, p0, v0, a0, pf, vf, af, vmax, amax, jmax, ref='ruckig'):
    add(kind, p0, v0, a0, pf, vf, af, vmax, -vmax, amax, -amax, jmax, ref)

note('--- the cases of the issue --------------------------------------------------------------')
note('(a) Ruckig fails; a0 peaks exactly at amax: 4 ramps of 1.25 ms, duration exactly 5 ms.')
sym('issue_a_exact', 0.0049921875, 0.0, 0.0, 0.005, 0.0, 0.0, 0.1, 2.5, 2000.0, ref=0.005)
note('(b) the 4th DOF of a multi-DOF input, alone. Ruckig fails. vmax > amax^2/J, and the')
note('plateau is reached: d/vmax + amax/J + vmax/amax.')
sym('issue_b_exact', 0.0, 0.0, 0.0, 719.0, 0.0, 0.0, 546.454545454545, 27272.72727272725, 1363636.363636363,
    ref=719.0 / 546.454545454545 + 27272.72727272725 / 1363636.363636363 + 546.454545454545 / 27272.72727272725)
note('(c) near rest, the three DOFs.')
note("dof 0: Ruckig's 1.58e-14 s ends 8.3e-16 (120 ulp) short of the target; the exact optimum")
note('(a +J/-J/+J bang-bang, no limit active; 60-digit arithmetic) is 5.621476126063222e-06.')
sym('issue_c_dof0_exact', -0.04895883258572608, 1.425883388427091e-14, -2.370282711878416e-12, -0.04895883258572691, 0.0, 0.0, 5.0, 10.0, 150.0, ref=5.621476126063222e-06)
note('dofs 1, 2: Ruckig only stops the velocity (2 sqrt(|v0|/J)); the position moves by ~1e-30,')
note('below an ulp of p0, so its trajectory ends exactly on the target in f64 and is the optimum')
note('there. (In exact arithmetic the optimum would be 1.037024188242899e-10 and')
note('1.0444250983170307e-10: the near_rest_at_origin case below, where f64 resolves the motion.)')
sym('issue_c_dof1', 0.1992637939208025, -9.520201039439915e-20, 0.0, 0.1992637939208025, 0.0, 0.0, 5.0, 10.0, 150.0)
sym('issue_c_dof2', -0.2914660630142018, -9.656571194417352e-20, 3.469446951953614e-18, -0.2914660630142018, 0.0, 0.0, 5.0, 10.0, 150.0)

note('--- tiny displacements ------------------------------------------------------------------')
sym('tiny_disp_1e-12', 0.0, 0.0, 0.0, 1e-12, 0.0, 0.0, 1.0, 1.0, 1.0)
note('The near-rest state of issue (c) at position 0, where f64 resolves the ~1e-30 motion: the')
note('exact optimum (60-digit arithmetic; Ruckig stops only, ending 2.4e-30 off).')
sym('near_rest_at_origin_exact', 0.0, -9.520201039439915e-20, 0.0, 0.0, 0.0, 0.0, 5.0, 10.0, 150.0, ref=1.037024188242899e-10)
sym('tiny_disp_1e-12_of_1e3', 1000.0, 0.0, 0.0, 1000.000000001, 0.0, 0.0, 1.0, 1.0, 1.0)
sym('tiny_disp_1e-12_of_1', 1.0, 0.0, 0.0, 1.000000000001, 0.0, 0.0, 2.0, 3.0, 5.0)
sym('tiny_disp_back_1e-12', -0.5, 0.0, 0.0, -0.500000000001, 0.0, 0.0, 2.0, 3.0, 5.0)
sym('tiny_disp_moving', 1.0, 1e-6, 0.0, 1.000000000001, 0.0, 0.0, 2.0, 3.0, 5.0)
sym('tiny_disp_fast_limits', 0.0, 0.0, 0.0, 1e-9, 0.0, 0.0, 1e3, 1e3, 1e3)
sym('tiny_disp_slow_limits', 0.0, 0.0, 0.0, 1e-12, 0.0, 0.0, 1e-3, 1e-3, 1e-3)
note('--- huge durations ----------------------------------------------------------------------')
note('vmax < amax^2/J: ramps are triangles of 2 sqrt(vmax/J) each: d/vmax + 2 sqrt(vmax/J).')
sym('huge_duration_1e6_exact', 0.0, 0.0, 0.0, 1000.0, 0.0, 0.0, 1e-3, 1.0, 1.0, ref=1e6 + 2.0 * math.sqrt(1e-3))
sym('huge_duration_1e6', 0.0, 0.0, 0.0, 1000.0, 0.0, 0.0, 1e-3, 1.0, 1.0)
note('vmax = amax^2/J exactly: triangle ramps reaching amax, 2 s each: d/vmax + 2.')
sym('huge_duration_small_limits_exact', 0.0, 0.0, 0.0, 1000.0, 0.0, 0.0, 1e-3, 1e-3, 1e-3, ref=1e6 + 2.0)
sym('huge_duration_1e9', -500.0, 0.0, 0.0, 500.0, 0.0, 0.0, 1e-6, 1e-3, 1e-3)
sym('huge_duration_moving', 0.0, 1e-3, 0.0, -1000.0, -1e-3, 0.0, 1e-3, 1e-2, 1e-1)
sym('huge_duration_typeV', 0.0, 0.0, 0.0, 1000.0, 5e-4, 1e-3, 1e-3, 1e-2, 1e-1)
note('--- limits spanning 1e-3 .. 1e3 in one DOF ----------------------------------------------')
sym('wide_v1e3_a1e-3_j1e3', 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1e3, 1e-3, 1e3)
sym('wide_v1e-3_a1e3_j1e-3', 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1e-3, 1e3, 1e-3)
sym('wide_v1e3_a1e3_j1e-3', 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1e3, 1e3, 1e-3)
sym('wide_v1e-3_a1e-3_j1e3', 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1e-3, 1e-3, 1e3)
sym('wide_v1e3_a1e-3_j1e-3', 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1e3, 1e-3, 1e-3)
sym('wide_v1e-3_a1e3_j1e3', 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1e-3, 1e3, 1e3)
sym('wide_moving_v1e3_a1e-3', 0.0, 500.0, 0.0, 1.0, 0.0, 0.0, 1e3, 1e-3, 1e3)
sym('wide_moving_v1e-3_a1e3', 0.0, -1e-3, 1.0, 1.0, 5e-4, 0.0, 1e-3, 1e3, 1e3)
add('wide_directional', 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1e3, -1e-3, 1e-3, -1e3, 1.0)
note('--- states exactly on limits ------------------------------------------------------------')
note('vmax = amax = J = 1: a0 = amax with v0 = 0.5 brakes to exactly vmax (zero jerk headroom).')
sym('on_limit_a_max_brake_vmax_fwd', 0.0, 0.5, 1.0, 10.0, 0.0, 0.0, 1.0, 1.0, 1.0)
sym('on_limit_a_max_brake_vmax_back', 0.0, 0.5, 1.0, -10.0, 0.0, 0.0, 1.0, 1.0, 1.0)
sym('on_limit_a_max_brake_vmax_near', 0.0, 0.5, 1.0, 0.5, 0.0, 0.0, 1.0, 1.0, 1.0)
sym('on_limit_a_max_brake_vmax_to_vmax', 0.0, 0.5, 1.0, 10.0, 1.0, 0.0, 1.0, 1.0, 1.0)
sym('on_limit_a_min_brake_vmin', 0.0, -0.5, -1.0, 3.0, 0.0, 0.0, 1.0, 1.0, 1.0)
sym('on_limit_v_max', 0.0, 1.0, 0.0, 10.0, 0.0, 0.0, 1.0, 1.0, 1.0)
sym('on_limit_v_max_back', 0.0, 1.0, 0.0, -10.0, 0.0, 0.0, 1.0, 1.0, 1.0)
sym('on_limit_v_max_a_min', 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0)
sym('on_limit_v_min_a_max', 0.0, -1.0, 1.0, 2.0, 0.5, 0.0, 1.0, 1.0, 1.0)
note('Zero jerk headroom below amax: a0 = 0.5, v0 = 0.875 brakes to exactly 1.')
sym('zero_jerk_headroom_fwd', 0.0, 0.875, 0.5, 5.0, 0.0, 0.0, 1.0, 1.0, 1.0)
sym('zero_jerk_headroom_back', 0.0, 0.875, 0.5, -5.0, 0.0, 0.0, 1.0, 1.0, 1.0)
sym('zero_jerk_headroom_typeV', 0.0, 0.875, 0.5, 5.0, 0.5, -1.0, 1.0, 1.0, 1.0)
sym('zero_jerk_headroom_j4', 1.0, 1.5, 2.0, 2.0, 0.0, 0.0, 2.0, 3.0, 4.0)
note('Directional: a0 = -2 with v0 = 0 brakes to exactly vmin = -0.5 (J = 4).')
add('zero_jerk_headroom_directional', 0.0, 0.0, -2.0, 1.0, 0.0, 0.0, 2.0, -0.5, 1.0, -3.0, 4.0)
add('zero_jerk_headroom_directional_back', 0.0, 0.0, -2.0, -1.0, 0.0, 0.0, 2.0, -0.5, 1.0, -3.0, 4.0)
note('--- targets on limits -------------------------------------------------------------------')
sym('target_v_max', 0.0, 0.0, 0.0, 10.0, 1.0, 0.0, 1.0, 1.0, 1.0)
sym('target_v_max_close', 0.0, 0.0, 0.0, 0.1, 1.0, 0.0, 1.0, 1.0, 1.0)
sym('target_v_max_behind', 0.0, 0.0, 0.0, -1.0, 1.0, 0.0, 1.0, 1.0, 1.0)
add('target_v_min_directional', 0.0, 0.0, 0.0, -10.0, -0.5, 0.0, 2.0, -0.5, 1.0, -3.0, 4.0)
sym('target_v_max_from_v_max', 0.0, 1.0, 0.0, 10.0, 1.0, 0.0, 1.0, 1.0, 1.0)
sym('target_a_max', 0.0, 0.0, 0.0, 5.0, 0.0, 1.0, 1.0, 1.0, 1.0)
note('Arrival (braking) velocity exactly on the limit: vf - af|af|/(2J) = vmax or vmin.')
sym('target_brake_on_vmax', 0.0, 0.0, 0.0, 5.0, 0.5, -1.0, 1.0, 1.0, 1.0)
sym('target_brake_on_vmin', 0.0, 0.0, 0.0, -5.0, -0.5, 1.0, 1.0, 1.0, 1.0)
sym('target_brake_on_vmax_close', 0.0, 0.0, 0.0, 0.2, 0.5, -1.0, 1.0, 1.0, 1.0)
sym('target_brake_on_vmin_ahead', 0.0, 0.0, 0.0, 5.0, -0.5, 1.0, 1.0, 1.0, 1.0)
sym('target_brake_on_vmax_behind', 0.0, 0.0, 0.0, -5.0, 0.5, -1.0, 1.0, 1.0, 1.0)
add('target_brake_on_vmin_directional', 0.0, 0.0, 0.0, 3.0, 0.0, 1.0, 2.0, -0.125, 1.0, -3.0, 4.0)
sym('both_brake_on_limit', 0.0, 0.5, 1.0, 5.0, 0.5, -1.0, 1.0, 1.0, 1.0)
note('--- already at the target with v != 0: duration 0 (Ruckig returns a loop) ---------------')
sym('at_target_moving', 1.0, 0.5, 0.0, 1.0, 0.5, 0.0, 1.0, 1.0, 1.0, ref=0.0)
sym('at_target_moving_accelerating', 1.0, 0.3, 0.4, 1.0, 0.3, 0.4, 1.0, 1.0, 1.0, ref=0.0)
sym('at_target_on_limits', -2.0, 1.0, 0.0, -2.0, 1.0, 0.0, 1.0, 1.0, 1.0, ref=0.0)
sym('at_target_rest', 3.0, 0.0, 0.0, 3.0, 0.0, 0.0, 1.0, 1.0, 1.0, ref=0.0)
note('--- found by tests/properties.rs and tests/step_through.rs ------------------------------')
note('NoProfile: braking velocity on the limit, vmax >> amax^2/J.')
sym('found_noprofile_brake_on_vmax', -0.41846231182152877, 0.0014900224441767372, 0.0020934812433685574, 0.0, 0.0, 0.0, 0.0014900246355085953, 0.002859131824841165, 1000.0)
add('found_noprofile_brake_on_vmin', 0.11441248254280988, -19.243346237251743, -0.08037153271844324, 0.11441248254280988, 5.941036691140572, -0.0007249578986648028, 5.941036717418769, -19.243669216415316, 0.30069891357755557, -0.11707002079898227, 10.0)
note('NoProfile: amax at the top of the supported range.')
sym('found_noprofile_amax_1e12', 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1e12, 1.0)
note('Longer than Ruckig: braking velocity on one limit, arrival velocity on the other.')
sym('found_slow_brake_on_both_limits_1', -0.2777925565161627, -0.9053411810286849, 11.344018843571456, -0.2777925565186458, 0.9053411810286848, 11.344018843571456, 0.905341181028685, 13.58499194562188, 35.5354330002655)
sym('found_slow_brake_on_both_limits_2', -0.7031062617472637, 0.01, -0.26354798386178047, -0.7031062593140438, -0.01, -0.26354798386178047, 0.01, 8.247222947270354, 1.7364384949402325)
sym('found_slow_brake_on_both_limits_3', -0.3849991677739152, 0.09999999999999998, -0.7260137517454892, -0.38499916644155946, -0.09999999999999995, -0.7260137517454892, 0.1, 2.8717978597509877, 1.3177399193089023)
note('States of our own trajectories, replanned (principle of optimality).')
sym('found_replan_noprofile_1', 0.1397189104436407, -0.0028292798294593524, 0.18308002611205587, 0.1396897617172973, 0.0, 0.0, 10.0, 0.18308002611205587, 5.923467804805143)
sym('found_replan_noprofile_2', -7.619942124937751, 4.826773955558442, -1.9793627595122172, 0.22694250366149335, 0.0, 0.0, 10.0, 2.350428789473287, 0.4058483958247153)
sym('found_replan_slow_typeV', -3.622755626502972, 0.4051859098693642, 0.1, -0.9180816734636847, 0.8377402901547523, -0.05654580555215297, 3.2060263922323347, 0.1, 6.219294380366756)
add('found_replan_slow_typeV_directional', -2.565454249422767, 1.127873926240524, -0.022361055169317762, -0.011489597653407534, 1.0760904700961242, -0.007016537445237024, 1.4026487666683807, -3.143441150266513, 0.1050045166881321, -0.022361055169317762, 2.8216921192855007)
add('found_replan_slow_typeIV_directional', 64.78879402270567, -3.490067094980302, -0.02874037345175433, -0.0008944563961832173, -3.9880273105762183, 0.0, 4.000142261254129, -5.779114946394914, 0.1, -0.02874037345175433, 8.995885970066784)
add('found_replan_slow_typeV_directional_2', 0.24703561233294224, -0.008135417207350462, -0.15100897678347114, 0.05170203910510333, -0.3085061859912784, -0.28788515909295587, 0.10588313813860414, -0.30850618599127844, 5.354640819563314, -17.872350819859264, 0.1)
add('found_replan_slow_typeV_directional_3', -1.629613931597469, 0.34471797891735295, 0.5749468196052789, -0.5933413905432563, 1.3366313474556126, 0.9557029433740354, 1.3366313474556126, -0.21789062558855576, 1.5160746856606448, -1.4747563897623694, 0.29377780816606164)
sym('found_replan_noprofile_3', -9.533547803641795e-6, 0.00044979837850589455, -0.014147834344694842, 0.0, 0.0, 0.0, 3.738012179504698, 0.014147834344694842, 0.2225010429225361)
note('A 3.7e-12 motion at |p| = 10: the crate returned 5.09e-5 s, ending 4.3e-12 off (more')
note('than the motion), snapped onto the target. Exact optimum (60 digits; Ruckig 1.89e-4).')
sym('found_loose_end_tiny_motion_exact', 10.372510596378488, 3.7454851821957505e-8, -0.0010105187815872656, 10.372510596374818, 0.0, 0.0, 0.11881313007023751, 0.07121259002055082, 31.23519788655048, ref=0.00016664193358879048)
note("Zero displacement from a0 != 0: exact optimum (60 digits); Ruckig's 2.80e-4 is slower.")
sym('zero_disp_a0_exact', 10.372510596374818, 0.0, 0.001833294200307509, 10.372510596374818, 0.0, 0.0, 0.11881313007023751, 0.07121259002055082, 31.23519788655048, ref=0.0002576815687099189)
sym('found_replan_slow_typeIII', -0.19739793114854137, 0.0012847501590508847, -0.1, -0.19738692726206633, 0.0, 0.0, 4.332691616495845, 0.1, 3.891807262895081)
sym('found_replan_slow_typeIII_2', -0.0019953136368107685, -0.016378674515662182, 0.4792340198001203, -0.0023684938477397124, 0.0, 0.0, 0.14045180860895382, 3.153936674851398, 7.011105981566569)
note('A crossing root beside a square-root corner (trough 1.2e-5 deep, slope 4.7e4): a Newton')
note('step that looked final there left the root 1e-7 of the displacement short (NoProfile).')
sym('found_newton_crawl_sqrt_corner', 0.0, 9.601145042313375, 2.2051561198183243, 0.0, -10.0, -4.914738479291844, 10.0, 9.351480737682957, 6.095841883195021)

note('--- the orientation decision across a gap of the durations (step1::gap_decides) ---------')
note('Fastest motion to (vf, af) rises first; its durations have a gap (a0 + af > T*). The')
note('optimum is up although d lies below that motion\'s displacement (worst-case set, 1 DOF).')
sym('gap_up_below_fastest', 0.0, -0.10655140128933381, 0.6213012497659439, -0.03888704140943675, 0.27938005090967744, 1.0, 0.32435214189934725, 17.31690751954319, 1.0)
note('The same with the optimum down, d above that displacement.')
sym('gap_down_above_fastest', 0.0, -0.17887981712845927, 1.0, 0.004339183783417447, 0.12525415421663272, 0.9158599295601494, 0.3395817704923591, 3.4271877916905633, 1.0)
note('The mirrored gap, where neither end of the gap decides; d lies beyond the bound on the')
note('displacements before the gap (step1::lens_low), and the motion after it decides.')
sym('gap_mirrored_beyond_first_stretch', 0.0, 0.3491349832594892, -0.6665319331208596, 0.11141362225445656, -0.18216909601822895, -0.9793909897637322, 0.5, 4.73063975263433, 1.0)

for i, (kind, p0, v0, a0, pf, vf, af, vmax, vmin, amax, amin, jmax, ref, notes) in enumerate(C):
    lim = Limits(vmax, vmin, amax, amin, jmax, not (vmin == -vmax and amin == -amax))
    code, dur, msg = solve(otg, Case(kind, p0, v0, a0, pf, vf, af, lim))
    note = f'ruckig {code} {dur!r}'
    if ref == 'ruckig':
        result, d = code, dur
    elif ref is None:
        result, d = -1, math.nan
    else:
        result, d = 0, ref
    rows.extend(['# ' + n] for n in notes)
    rows.append([str(i), kind] + [repr(float(x)) for x in (p0, v0, a0, pf, vf, af, vmax, vmin, amax, amin, jmax)] + [str(result), repr(d)])
    print(f'{i:3d} {kind:40s} ref {d!r:24s} ({note})', file=sys.stderr)

out = sys.argv[1]
with open(out, 'w', newline='') as f:
    f.write('# Hard single-DOF cases (tests/regressions.rs). Columns as tests/data/reference_1dof.csv.\n')
    f.write('# duration: Ruckig 0.19.4 (offline Ruckig(1), tools/.venv) with its result code, or, where\n')
    f.write('# kind ends in _exact, a closed-form duration with result 0; kind at_target*: duration 0 (Ruckig\n')
    f.write('# returns a non-trivial loop there); result -1 / -110 and duration nan: no reference known.\n')
    f.write('# Written by a generator script run with tools/.venv/bin/python (ruckig 0.19.4); the notes\n')
    f.write('# before a case say how it was built.\n')
    w = csv.writer(f, lineterminator='\n')
    w.writerow(['id', 'kind', 'p0', 'v0', 'a0', 'pf', 'vf', 'af', 'vmax', 'vmin', 'amax', 'amin', 'jmax', 'result', 'duration'])
    for r in rows:
        if r and r[0].startswith('#'):
            f.write(r[0] + '\n')
        elif len(r) > 1:
            w.writerow(r)
