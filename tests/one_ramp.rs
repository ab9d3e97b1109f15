//! Issue 19, classes 1 and 2: targets a few segments away, and replanning late on a
//! trajectory. Generated on those manifolds directly:
//! * targets that are the end state of one, two or three segments from a random state
//!   inside the limits (jerk ±J ramps of random durations, holds at zero jerk where the
//!   acceleration is on a limit or zero): the answer is valid and no longer than the
//!   construction;
//! * states evaluated on the solver's own trajectory (`at_time`) in the last 20 % of a
//!   motion to a moving target, and the same states moved by far less than the end
//!   tolerances, replanned alone: the remaining time is the rest of the original.
//!
//! `OTG_CASES=<n>` runs `n` cases per property instead of the default; `OTG_REPORT=1`
//! prints the miss rates instead of failing on the first misses.

mod common;

use common::{Limits, check_trajectory, current_inside, input1, target_valid};
use otg::{Input, Otg, Synchronization};

fn cases(default: usize) -> usize {
    std::env::var("OTG_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn report_only() -> bool {
    std::env::var("OTG_REPORT").is_ok_and(|s| s == "1")
}

/// The tests' generator: xorshift64*, uniform in [0, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        let s = &mut self.0;
        *s ^= *s >> 12;
        *s ^= *s << 25;
        *s ^= *s >> 27;
        (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn log(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.next()).exp()
    }
    fn limits(&mut self) -> Limits {
        let (vmax, amax, jmax) = (
            self.log(1e-2, 1e2),
            self.log(1e-2, 1e2),
            self.log(1e-1, 1e3),
        );
        if self.next() < 0.3 {
            Limits {
                vmax,
                vmin: -vmax * self.log(0.2, 5.0),
                amax,
                amin: -amax * self.log(0.2, 5.0),
                jmax,
            }
        } else {
            Limits::symmetric(vmax, amax, jmax)
        }
    }
    /// A current state inside `l`.
    fn state(&mut self, l: &Limits) -> (f64, f64) {
        loop {
            let v = l.vmin + (l.vmax - l.vmin) * self.next();
            let a = l.amin + (l.amax - l.amin) * self.next();
            if current_inside(v, a, l) {
                return (v, a);
            }
        }
    }
}

fn integrate(p: f64, v: f64, a: f64, j: f64, t: f64) -> (f64, f64, f64) {
    (
        p + t * (v + t * (a / 2.0 + t * j / 6.0)),
        v + t * (a + t * j / 2.0),
        a + t * j,
    )
}

/// A motion of up to `n` segments from (p, v, a): each a ±J ramp of random length within
/// the acceleration limits, or a ramp onto a limit or onto zero acceleration followed by
/// a hold there. `None` if it leaves the velocity limits or ends on an invalid target.
/// Returns the end state and the duration.
fn segments(
    rng: &mut Rng,
    l: &Limits,
    start: (f64, f64, f64),
    n: usize,
) -> Option<((f64, f64, f64), f64)> {
    let (mut p, mut v, mut a) = start;
    let mut total = 0.0;
    let scale = (l.amax - l.amin) / l.jmax;
    for _ in 0..n {
        let up = rng.next() < 0.5;
        let j = if up { l.jmax } else { -l.jmax };
        let room = if up { l.amax - a } else { a - l.amin } / l.jmax;
        let hold = rng.next() < 0.4;
        let (t, h, level) = if hold {
            // Onto a limit or onto zero acceleration, then hold there.
            let level = if rng.next() < 0.5 {
                0.0
            } else if up {
                l.amax
            } else {
                l.amin
            };
            let t = (level - a) / j;
            if t.is_nan() || t < 0.0 {
                continue;
            }
            (t, rng.next() * scale, Some(level))
        } else {
            (rng.next() * room, 0.0, None)
        };
        // The velocity extremum inside the ramp, where the acceleration crosses zero.
        let a_end = a + j * t;
        if (a < 0.0) != (a_end < 0.0) {
            let ext = v - a * a / (2.0 * j);
            if !(l.vmin..=l.vmax).contains(&ext) {
                return None;
            }
        }
        (p, v, a) = integrate(p, v, a, j, t);
        total += t;
        if let Some(level) = level {
            a = level;
            (p, v, a) = integrate(p, v, a, 0.0, h);
            total += h;
        }
        if !(l.vmin..=l.vmax).contains(&v) {
            return None;
        }
    }
    (total > 0.0 && target_valid(v, a, l)).then_some(((p, v, a), total))
}

fn solve<const N: usize>(otg: &Otg<N>, input: &Input<N>) -> Result<f64, String> {
    let traj = otg
        .calculate(input)
        .map_err(|e| format!("error {e:?} for {input:?}"))?;
    check_trajectory(input, &traj).map_err(|e| format!("{e} for {input:?}"))?;
    Ok(traj.duration())
}

/// Fails with the first misses unless `OTG_REPORT=1`; prints the miss rate.
fn conclude(name: &str, misses: &[String], tried: usize) {
    println!(
        "{name}: {} of {tried} missed ({:.3} %)",
        misses.len(),
        100.0 * misses.len() as f64 / tried.max(1) as f64
    );
    if report_only() {
        for m in misses {
            eprintln!("{name}: {m}");
        }
    } else {
        assert!(
            misses.is_empty(),
            "{name}: {} of {tried} missed; first:\n{}",
            misses.len(),
            misses
                .iter()
                .take(5)
                .cloned()
                .collect::<Vec<_>>()
                .join("\n")
        );
    }
}

/// Targets `n` segments (at most) away: never an error, a valid trajectory, and no
/// longer than the construction (1e-9 relative), or than the time in which the end
/// velocity moves the position by 8 of its ulps (the solver's rounding floor on positions,
/// `tolerance::POSITION_ULPS`): a target known to an ulp of |p| fixes the duration to no
/// better (a 9 µs motion at 9 mm/s, 1.5 m from the origin, to 3e-13 s), capped at 1e-5 of
/// it.
fn few_segments_away(seed: u64, n: usize, count: usize, name: &str) {
    let mut rng = Rng(seed);
    let otg = Otg::<1>::new(0.001);
    let (mut misses, mut tried) = (Vec::new(), 0);
    while tried < count {
        let l = rng.limits();
        let (v0, a0) = rng.state(&l);
        let p0 = (rng.next() - 0.5) * 10.0;
        let Some(((pf, vf, af), t)) = segments(&mut rng, &l, (p0, v0, a0), n) else {
            continue;
        };
        tried += 1;
        let input = input1(p0, v0, a0, pf, vf, af, l);
        let unresolved = 8.0 * f64::EPSILON * p0.abs().max(pf.abs()) / vf.abs();
        match solve(&otg, &input) {
            Ok(d) if d <= t * (1.0 + 1e-9) + unresolved.min(1e-5 * t) => {}
            Ok(d) => misses.push(format!("{d} vs {t} ({}x) for {input:?}", d / t)),
            Err(e) => misses.push(format!("{e} (construction {t})")),
        }
    }
    conclude(name, &misses, tried);
}

#[test]
fn one_segment_away() {
    few_segments_away(0x0e0e_1234_5678_9abc, 1, cases(3000), "one segment");
}

#[test]
fn two_segments_away() {
    few_segments_away(0x7a0b_c0de_2222_0001, 2, cases(2000), "two segments");
}

#[test]
fn three_segments_away() {
    few_segments_away(0x3333_0bad_cafe_0003, 3, cases(2000), "three segments");
}

/// Targets two or three segments away from states fast against their lobes (|v| some 1e4
/// to 4e8 lobe velocities A²/J): the crossing root's velocity vp resolves the lobes only
/// to its rounding over their levels, and the two ramps' level from the velocity equation
/// only to the rounding of vf − v0, which the velocity carried to the end beyond its
/// tolerance. They were `NoProfile`, a velocity 3.6e-7 off the target hidden by the
/// snapped end, or loops of an hour; each is the end of its construction
/// (`few_segments_away`, seeds of `two_segments_away` and `three_segments_away` at 20,000
/// cases; the last six at 10⁶ and 10⁷), with its duration.
#[test]
fn fast_against_their_lobes() {
    // (p0, v0, a0, pf, vf, af, vmax, vmin, amax, amin, jmax, construction)
    let cases: [[f64; 12]; 11] = [
        // Two segments: NoProfile.
        [
            -4.867390387727109,
            -16.78272330623398,
            0.010219935138605876,
            -4.869679787941516,
            -16.782724144499998,
            -0.022580057489404327,
            23.428967224008996,
            -23.428967224008996,
            0.08249898984076556,
            -0.08249898984076556,
            241.8157910215061,
            0.00013641410671176417,
        ],
        // Three segments: the end velocity 3.6e-7 off, snapped.
        [
            -1.715976649000629,
            -76.64954665645215,
            -0.00149951519117832,
            -1.72295658245035,
            -76.64954629573523,
            0.0,
            67.12894930272172,
            -85.99688952897273,
            0.01570034332382232,
            -0.004806604033955975,
            355.7309747811652,
            0.00009106294523418731,
        ],
        // Three segments: a loop of 3239 s.
        [
            -3.3436405327468197,
            27.942056569217762,
            -0.010611299123019016,
            -3.3423436281765277,
            27.94205625446105,
            -0.022382519240468596,
            40.93009239752843,
            -40.93009239752843,
            0.034501748057905075,
            -0.034501748057905075,
            974.6842791012242,
            0.00004641407018548566,
        ],
        // Three segments: 2.6e-9 longer (the root passed as exact).
        [
            4.07982757420598,
            -6.781761618765971,
            -0.00712553809431893,
            4.079461335416957,
            -6.781761873764526,
            -0.007150005580096966,
            16.526084021018935,
            -16.526084021018935,
            0.013278618842403674,
            -0.013278618842403674,
            551.9016986408005,
            0.00005400348766627694,
        ],
        // Two segments (two ramps) from 1.5e4 lobe velocities: a loop of 1.7 s.
        [
            -1.509864672922585,
            -0.009323668360169415,
            -0.019042031343265892,
            -1.5098647551815645,
            -0.009323809549937313,
            -0.01534276704051088,
            0.09375503711144195,
            -0.09375503711144195,
            0.021557193063489462,
            -0.021557193063489462,
            768.0220841171628,
            0.000008822527879270458,
        ],
        // Two segments, down to the minimum, held and up, from a0 > 0 at 3.5e7 lobe
        // velocities: a loop of 13,067 s.
        [
            -3.2395937059967794,
            77.85171515262219,
            0.004395754409086711,
            -3.2085672162063164,
            77.85170862280502,
            0.00264741551058734,
            88.15685606446236,
            -88.15685606446236,
            0.023831232807164923,
            -0.023831232807164923,
            252.36238436213748,
            0.0003985331730113468,
        ],
        // Three segments: the crossing profile split its ramp at zero acceleration, the
        // split snapped 1.7e-13 off the ramp's end (a discontinuity).
        [
            2.300680139455805,
            -19.906805313669565,
            -0.11037528667940233,
            2.2842049595224627,
            -19.906843058642135,
            -0.1193014576114653,
            42.90790622621541,
            -88.23948989806962,
            0.045282318406344696,
            -0.12381599481375305,
            334.9543609066688,
            0.000827614718613887,
        ],
        [
            -1.8950946558513626,
            36.29073338659158,
            0.009462886014093008,
            -1.8244043213680388,
            36.290738094508626,
            0.010692272836514014,
            59.979710577785625,
            -126.03425063728913,
            0.010792303834709825,
            -0.0052920889788428925,
            15.756455901516471,
            0.0019478892787258483,
        ],
        // Three segments from 4e5 lobe velocities: NoProfile (the crossing's tangency at
        // a lobe of 2.6e-6, 49 tolerances off, was not polished).
        [
            -4.19942219801414,
            -1.1270077477083515,
            0.01114279418062674,
            -4.19952021897277,
            -1.1270066614295078,
            0.0,
            4.9477163787226,
            -4.9477163787226,
            0.046473637631081754,
            -0.046473637631081754,
            766.3856146874879,
            0.00008697457877410581,
        ],
        // Two segments from 4e8 and 4e7 lobe velocities: loops of 76,094 s and 24,077 s
        // (vf − v0 normalized from both, each an ulp of |v| off).
        [
            0.20426306381758463,
            -151.2604412074684,
            0.005471898888301592,
            0.1606632450921055,
            -151.26043990433118,
            0.010891007839872822,
            70.3894465136693,
            -294.12300770221555,
            0.014409836468110025,
            -0.0067271593566246455,
            56.99841620800481,
            0.0002882433669438314,
        ],
        [
            3.0451920398771892,
            63.24478609755356,
            0.0016972603440024246,
            3.0460265134471345,
            63.244786145844174,
            0.0082846595614837,
            73.16660273386391,
            -73.16660273386391,
            0.010506913413684472,
            -0.010506913413684472,
            740.2387932920642,
            0.000013194345672401611,
        ],
    ];
    within_construction(&cases);
}

/// Asserts that each case (p0, v0, a0, pf, vf, af, vmax, vmin, amax, amin, jmax,
/// construction) is solved, valid, in at most its construction's time (and the time in
/// which the end velocity moves the position by 8 ulps of it, which the rounded target
/// cannot resolve).
fn within_construction(cases: &[[f64; 12]]) {
    let otg = Otg::<1>::new(0.001);
    for &[p0, v0, a0, pf, vf, af, vmax, vmin, amax, amin, jmax, t] in cases {
        let lim = Limits {
            vmax,
            vmin,
            amax,
            amin,
            jmax,
        };
        let input = input1(p0, v0, a0, pf, vf, af, lim);
        let d = solve(&otg, &input).unwrap_or_else(|e| panic!("{e}"));
        let unresolved = (8.0 * f64::EPSILON * p0.abs().max(pf.abs()) / vf.abs()).min(1e-5 * t);
        assert!(
            d <= t * (1.0 + 1e-9) + unresolved,
            "{d} vs {t} for {input:?}"
        );
    }
}

/// Misses of `two_segments_away` and `three_segments_away` at 10⁷ cases (18 in all),
/// still open: loops of hours from states of 1e6 to 1e8 lobe velocities.
#[test]
#[ignore = "open: targets a few segments away at 10⁷ cases (issue 19); run with --ignored"]
fn segments_away_open() {
    within_construction(&[
        [
            -1.9164559183623808,
            -24.83201575765638,
            -0.00038181702411284324,
            -1.9170240318032026,
            -24.832015921678497,
            -0.014645196362531955,
            26.792343276465797,
            -26.792343276465797,
            0.02200320566572572,
            -0.02200320566572572,
            654.2588159753925,
            0.00002287826510504185,
        ],
        [
            -3.085046098189652,
            -250.06063135837445,
            0.005560709656515444,
            -3.096070412983803,
            -250.06063114747025,
            0.011397490940823637,
            55.400208899404035,
            -258.1734206829821,
            0.013340189958738211,
            -0.0027577849754260196,
            381.24647870338663,
            0.0000440865670759632,
        ],
        [
            1.6859136275150954,
            79.06180480846066,
            -0.0039692886233525,
            1.6887697453158887,
            79.06180466862135,
            -0.00923179935081185,
            91.02900099604804,
            -91.02900099604804,
            0.010114544385535117,
            -0.010114544385535117,
            361.01676905399796,
            0.00003612512779624398,
        ],
    ]);
}

/// Targets two ramps away from slow states (below `tolerance::FAST_STATE`), which
/// `free_lobes` misses: its root at its corner (a ramp of zero length) misses the end
/// acceleration by some 30 tolerances, and the polish in its levels cannot hold the ramp at
/// zero; `corners::two_ramps` holds them. The first is of `two_segments_away` at 10⁵ cases
/// (its construction's time), the second DOF 0 of the campaign's seed 7 case 8159049
/// (phase-synchronized, replanned 1.5 ms before its end; the rest of its original), the
/// third of `two_segments_away` at 10⁷.
#[test]
fn slow_two_ramps_away() {
    // (p0, v0, a0, pf, vf, af, vmax, amax, jmax, expected)
    let cases: [[f64; 10]; 3] = [
        [
            -2.085871703084389,
            -0.0002648478873629907,
            0.12958898144706307,
            -2.085871736936996,
            -0.0002499644036058305,
            0.11135388707934618,
            0.018349375377774212,
            0.2140542089693456,
            291.3772992005994,
            0.0001316562987743253,
        ],
        // A displacement of a few ulps of the positions (3.8e-10 at 3.9): the level from
        // the velocity equation meets it to its rounding, and its Newton step on the
        // position, beyond rounding, was taken for another motion's: 6.4 times as long
        // (Ruckig's answer too).
        [
            -3.9246603431462015,
            8.535469021549516e-6,
            -0.11375450690899662,
            -3.924660342765758,
            -8.771844050022471e-7,
            -0.11648459480993674,
            0.010370924071954944,
            0.11729111708305902,
            794.9701579879552,
            0.00009849056923138798,
        ],
        [
            0.09036989964531535,
            1.3678246002067125,
            0.00013953876131482044,
            0.09246656967657169,
            1.367824591093567,
            0.0,
            2.0441871832400427,
            0.5909465047921334,
            0.23312546241741158,
            0.0015328500446605275,
        ],
    ];
    for [p0, v0, a0, pf, vf, af, vmax, amax, jmax, expected] in cases {
        let input = input1(p0, v0, a0, pf, vf, af, Limits::symmetric(vmax, amax, jmax));
        let d = solve(&Otg::<1>::new(0.001), &input).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            d <= expected * (1.0 + 1e-6),
            "{d} vs {expected} for {input:?}"
        );
    }
}

/// States on the solver's own trajectories to a moving target, in the last 20 % of the
/// motion, replanned alone (and moved by `nudge` of their scales, far below the end
/// tolerances): the remaining time is the rest of the original within 1e-6 of its
/// duration.
fn replan_late(seed: u64, nudge: f64, count: usize, name: &str) {
    let mut rng = Rng(seed);
    let otg = Otg::<1>::new(0.001);
    let (mut misses, mut tried) = (Vec::new(), 0);
    while tried < count {
        let l = rng.limits();
        let (v0, a0) = rng.state(&l);
        let (vf, af) = loop {
            let (v, a) = (
                l.vmin + (l.vmax - l.vmin) * rng.next(),
                l.amin + (l.amax - l.amin) * rng.next(),
            );
            if target_valid(v, a, &l) {
                break (v, a);
            }
        };
        let (p0, pf) = ((rng.next() - 0.5) * 10.0, (rng.next() - 0.5) * 10.0);
        let input = input1(p0, v0, a0, pf, vf, af, l);
        let Ok(traj) = otg.calculate(&input) else {
            continue;
        };
        let total = traj.duration();
        let t = total * (0.8 + 0.2 * rng.next());
        if t.is_nan() || t >= total {
            continue;
        }
        tried += 1;
        let s = traj.at_time(t);
        let mut state = (s.position[0], s.velocity[0], s.acceleration[0]);
        if nudge > 0.0 {
            let mut wiggle = |x: f64, scale: f64| x + (2.0 * rng.next() - 1.0) * nudge * scale;
            state = (
                wiggle(state.0, state.0.abs().max(pf.abs())),
                wiggle(state.1, l.vmax - l.vmin),
                wiggle(state.2, l.amax - l.amin),
            );
        }
        if !current_inside(state.1, state.2, &l) {
            continue;
        }
        let replan = input1(state.0, state.1, state.2, pf, vf, af, l);
        let rest = total - t;
        match solve(&otg, &replan) {
            Ok(d) if (d - rest).abs() <= 1e-6 * total => {}
            Ok(d) => misses.push(format!(
                "{d} vs the rest {rest} of {total} (at {t}) for {replan:?}"
            )),
            Err(e) => misses.push(e),
        }
    }
    conclude(name, &misses, tried);
}

#[test]
fn replanned_late_on_own_trajectory() {
    replan_late(0x1a7e_0000_0000_0019, 0.0, cases(2000), "replanned late");
}

#[test]
fn replanned_late_nudged() {
    replan_late(
        0x1a7e_0000_0000_0119,
        1e-14,
        cases(2000),
        "replanned late, nudged",
    );
}

fn expect(input: &Input<1>, cycle: f64, expected: f64) {
    let d = solve(&Otg::<1>::new(cycle), input).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        (d - expected).abs() <= 1e-9 * expected,
        "{d} vs {expected} for {input:?}"
    );
}

/// Issue 19's reproducers: the target is one −J ramp away (the fastest motion to the
/// target velocity and acceleration is that ramp; the decision took the other branch).
#[test]
fn one_negative_ramp_away() {
    let l = Limits::symmetric(0.9099909325416569, 0.6212522396883209, 5.238024958113916);
    let input = input1(
        0.0,
        0.47131256272920863,
        -0.12736980541140486,
        0.03582556721178793,
        0.44560588263860773,
        -0.5343477623609688,
        l,
    );
    expect(&input, 0.001, 0.07769683424649176);
    let l = Limits::symmetric(0.04086871224439469, 1.5841432711443606, 18.0061705276124);
    let input = input1(
        0.0,
        0.026067001891523816,
        -0.583636525263698,
        0.00034662441722396417,
        0.013373394444515189,
        -0.8931730595045393,
        l,
    );
    expect(
        &input,
        0.001,
        (-0.583636525263698 + 0.8931730595045393) / 18.0061705276124,
    );
}

/// Issue 19's phase-synchronized reproducer: one +J ramp of 0.010864735421 s.
#[test]
fn one_positive_ramp_away_phase() {
    let l = Limits {
        vmax: 2523.828474238688,
        vmin: -5685.56974574566,
        amax: 536404.8593774535,
        amin: -536404.8593774535,
        jmax: 5771063.0053681685,
    };
    let mut input = input1(
        141.10885610434565,
        -4664.461811720662,
        25548.39168734639,
        93.17217531666634,
        -4046.27001311774,
        88249.46433882054,
        l,
    );
    input.synchronization = Synchronization::Phase;
    expect(
        &input,
        0.0005,
        (88249.46433882054 - 25548.39168734639) / 5771063.0053681685,
    );
}
