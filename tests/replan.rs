//! Replanning from a state on our own trajectory (issue 19, class 2): a motion is solved,
//! its state at a time in the last 20 % taken with `Trajectory::at_time` (every DOF), and
//! the same input calculated from there must take the rest of the original, within 1e-6
//! of its duration. Regression tests with the campaign's failures (`tests/campaign.rs`,
//! seed 1; the replanned input and its expected remaining time), and a property generated
//! on the manifold that found most of them: a DOF whose moving target lies beyond its
//! velocity limit in the braking sense (v + a·|a|/(2J) beyond it, the target's
//! acceleration not yet braked), so that late on the trajectory the state is beyond it
//! too, synchronized with other DOFs.
//!
//! `OTG_PROPTEST_CASES=<n>` runs `n` cases per property instead of the default.

mod common;

use common::strategies::{self, fraction};
use common::{Dof, Limits, check_trajectory, input_of};
use otg::{Input, Otg, Synchronization};
use proptest::prelude::*;

/// One replanned input of the campaign: the original duration, the expected rest, and
/// the input (state, target and limits per DOF).
struct Case {
    id: u64,
    duration: f64,
    rest: f64,
    state: [&'static [f64]; 3],
    target: [&'static [f64]; 3],
    limits: [&'static [f64]; 3],
    min_velocity: Option<&'static [f64]>,
    min_acceleration: Option<&'static [f64]>,
    sync: Synchronization,
}

fn arr<const N: usize>(x: &[f64]) -> [f64; N] {
    x.try_into().expect("length")
}

/// The calculated duration of `c` (asserted valid by the oracle).
fn replanned<const N: usize>(c: &Case) -> f64 {
    let mut input = Input::<N>::new(arr(c.limits[0]), arr(c.limits[1]), arr(c.limits[2]));
    input.current_position = arr(c.state[0]);
    input.current_velocity = arr(c.state[1]);
    input.current_acceleration = arr(c.state[2]);
    input.target_position = arr(c.target[0]);
    input.target_velocity = arr(c.target[1]);
    input.target_acceleration = arr(c.target[2]);
    input.min_velocity = c.min_velocity.map(arr);
    input.min_acceleration = c.min_acceleration.map(arr);
    input.synchronization = c.sync;
    let traj = Otg::<N>::new(0.001)
        .calculate(&input)
        .unwrap_or_else(|e| panic!("case {}: {e:?} for {input:?}", c.id));
    check_trajectory(&input, &traj).unwrap_or_else(|e| panic!("case {}: {e}", c.id));
    traj.duration()
}

/// The cases of `cases` whose remaining time is off, as messages.
fn misses(cases: &[Case]) -> Vec<String> {
    cases
        .iter()
        .filter_map(|c| {
            let t = match c.state[0].len() {
                1 => replanned::<1>(c),
                2 => replanned::<2>(c),
                3 => replanned::<3>(c),
                4 => replanned::<4>(c),
                5 => replanned::<5>(c),
                6 => replanned::<6>(c),
                _ => replanned::<7>(c),
            };
            ((t - c.rest).abs() > 1e-6 * c.duration)
                .then(|| format!("case {}: {t} remaining, {} expected", c.id, c.rest))
        })
        .collect()
}

/// A DOF whose state is beyond its velocity limit only by its braking velocity, running
/// onto a target beyond it in the same sense (the remainder keeps the acceleration's sign
/// and ends before braking it): the brake turned that remainder into a loop of seconds.
#[test]
fn runs_onto_a_target_beyond_in_braking() {
    let misses = misses(RUNS_ON);
    assert!(misses.is_empty(), "{misses:#?}");
}

/// A synchronized motion replanned late: every DOF's own minimum is the rest to rounding,
/// and an inoperative interval of one DOF starting 3e-13 s below the largest of them
/// moved the time past it, to a loop.
#[test]
fn minima_tied_to_rounding() {
    let misses = misses(TIES);
    assert!(misses.is_empty(), "{misses:#?}");
}

/// The replans whose remaining time is still off. A DOF's profile ends off its target by
/// the rounding of its whole walk (3.2e-14 after 41 s of travel ~100; 1.7e-12 in case
/// 6571, phase-synchronized), and a state on its last ramp carries that: dozens of end
/// tolerances of the short rest from there. The exact optimum from that state is then a
/// little longer than the rest (a lobe of the cube root of the miss: +0.07 %, +0.6 %),
/// and a DOF onto a moving target synchronized with it cannot take that but by a loop.
/// Case 25632 (the campaign at 30,000 cases, seed 1, phase-synchronized, a rest of
/// 0.038 s answered by 7 s) is of the same kind: the third DOF's own minimum from the
/// replanned state, a remainder of 1e-6 carrying the rounding of its original, lies 4e-6 s
/// (1e-4) above the rest, and the two others, on their last ramps onto moving targets,
/// cannot take those 4e-6 s but by a loop.
/// Step 1 is right for the state it is given; the cure is a trajectory whose last
/// segments are consistent with its target to their own rounding (`profile.rs`). Today's
/// trajectories are (their tails anchored within `tolerance::ANCHOR` of the positions and
/// the distance of the whole walk), and the campaign's replans from their own states pass;
/// these states, recorded from earlier trajectories, lie off the rest by more than its end
/// tolerances, as a measured state may: for them the loop stays.
#[test]
#[ignore = "open: states off the rest by more than its end tolerances"]
fn open_replans() {
    let misses = misses(OPEN);
    assert!(misses.is_empty(), "{misses:#?}");
}

/// A target on the manifold: acceleration `af` of fraction `ua` of its limit (sign
/// `up`), velocity in the range where its braking velocity forwards lies beyond the
/// limit but backwards inside (a valid target the motion reaches still accelerating).
fn beyond_target(l: &Limits, ua: f64, uv: f64, up: bool) -> (f64, f64) {
    let af = if up { ua * l.amax } else { ua * l.amin };
    let h = af * af / (2.0 * l.jmax);
    if up {
        let lo = (l.vmax - h).max(l.vmin + h);
        (lo + uv * (l.vmax - lo).max(0.0), af)
    } else {
        let hi = (l.vmin + h).min(l.vmax - h);
        (hi - uv * (hi - l.vmin).max(0.0), af)
    }
}

/// One DOF of the property: a random DOF (`strategies::dof`), its target moved onto the
/// manifold of [`beyond_target`] where `on`.
fn dof_on() -> impl Strategy<Value = Dof> {
    (
        strategies::dof(0.1, 10.0, 2.0),
        (0.05..=1.0f64, fraction(), prop::bool::ANY, prop::bool::ANY),
    )
        .prop_map(|(mut d, (ua, uv, up, on))| {
            if on {
                let (vf, af) = beyond_target(&d.lim, ua, uv, up);
                d.vf = vf;
                d.af = af;
            }
            d
        })
}

/// Solves `dofs` in mode `sync`, replans from the state at fraction `u` of its last 20 %
/// and checks the rest.
fn replan_rest<const N: usize>(
    dofs: &[Dof; N],
    sync: Synchronization,
    u: f64,
) -> Result<(), TestCaseError> {
    replan_at(dofs, sync, 0.8 + 0.2 * u, 1e-6, true)
}

/// Solves `dofs` in mode `sync`, replans from the state a share `gap` of its duration
/// before the end, and checks the rest: within `tol` of the duration.
fn replan_at_end<const N: usize>(
    dofs: &[Dof; N],
    sync: Synchronization,
    gap: f64,
    tol: f64,
) -> Result<(), TestCaseError> {
    replan_at(dofs, sync, 1.0 - gap, tol, true)
}

/// Solves `dofs` in mode `sync`, replans from the state at the share `at` of its
/// duration, and checks the rest: within `tol` of the duration (and, with `ulp_slack`, the
/// time a DOF takes to move 16 ulps of its position).
fn replan_at<const N: usize>(
    dofs: &[Dof; N],
    sync: Synchronization,
    at: f64,
    tol: f64,
    ulp_slack: bool,
) -> Result<(), TestCaseError> {
    let mut input = input_of(dofs);
    input.synchronization = sync;
    let otg = Otg::<N>::new(0.001);
    // (A target that is no valid target, or a first motion the solver cannot solve, is
    // another property's business.)
    let Ok(traj) = otg.calculate(&input) else {
        return Ok(());
    };
    let duration = traj.duration();
    prop_assume!(duration > 0.0);
    let t = duration * at;
    let s = traj.at_time(t);
    input.current_position = s.position;
    input.current_velocity = s.velocity;
    input.current_acceleration = s.acceleration;
    let again = otg
        .calculate(&input)
        .map_err(|e| TestCaseError::fail(format!("{e:?} replanned at {t} for {input:?}")))?;
    check_trajectory(&input, &again).map_err(TestCaseError::fail)?;
    let rest = duration - t;
    // (The rest of a motion billionths of a second long is only known to the time a DOF
    // takes to move 16 ulps of its position.)
    let ulps = if ulp_slack {
        (0..N)
            .map(|i| {
                let p = input.current_position[i]
                    .abs()
                    .max(input.target_position[i].abs());
                16.0 * f64::EPSILON * p / input.current_velocity[i].abs().max(1e-300)
            })
            .fold(0.0, f64::max)
            .min(rest)
    } else {
        0.0
    };
    prop_assert!(
        (again.duration() - rest).abs() <= tol * duration + ulps,
        "replanned at {t} of {duration}: {} remaining, {rest} expected: {input:?}",
        again.duration()
    );
    Ok(())
}

fn sync_mode() -> impl Strategy<Value = Synchronization> {
    prop_oneof![Just(Synchronization::Time), Just(Synchronization::Phase)]
}

proptest! {
    #![proptest_config(strategies::proptest_config(300))]

    /// One DOF on the manifold, replanned late.
    #[test]
    fn replans_one_dof_onto_beyond_target(d in dof_on(), u in fraction()) {
        replan_rest(&[d], Synchronization::Time, u)?;
    }

    /// Three DOFs, each on the manifold or not, synchronized, replanned late (every DOF
    /// from `at_time`).
    #[test]
    fn replans_synchronized_onto_beyond_targets(
        a in dof_on(),
        b in dof_on(),
        c in dof_on(),
        sync in sync_mode(),
        u in fraction(),
    ) {
        replan_rest(&[a, b, c], sync, u)?;
    }

    /// One DOF replanned in the last 1e-9 to 1e-2 of its motion: the rest, within 1e-6 of
    /// the duration. Found failing: states on a long last segment evaluated forwards, whose
    /// terms' rounding put their own minimum a lobe above the rest (3.7e-5 s for 2.7e-5 s
    /// left of 8.25 s), now integrated back from the target; a last ramp between large
    /// accelerations, whose duration from their difference kept 8 digits, now refined on
    /// the position (`corners::ramp_on_position`); a last hold at an acceleration limit
    /// (`corners::hold_alone`); and a ramp onto the limit, where the plateau decision took
    /// a 40 s profile before the ramp of 2.8e-8 s was offered.
    #[test]
    fn replans_one_dof_at_its_end(
        d in strategies::dof(0.1, 10.0, 2.0),
        gap in strategies::log_uniform(1e-9, 1e-2),
    ) {
        replan_at_end(&[d], Synchronization::Time, gap, 1e-6)?;
    }

    /// Three DOFs, synchronized, replanned in the last 1e-9 to 1e-2 of the motion: the rest.
    /// It found: the DOFs' states, each evaluated at its own rounding of the time within
    /// its segments (an ulp of 6280 s is 9e-13 s), whose own minima from there spread
    /// beyond `tolerance::NEAR_DURATION` of rests of microseconds, where a DOF onto a
    /// moving target takes the longest only by a loop (now `at_time` times the second half
    /// from the end, and a DOF may arrive early by 1e-9 of the cycle time,
    /// `tolerance::near_below`); trailing zero-length segments that hid the last ramp from
    /// `at_time` and `Profile::anchor_tail`; a hold or cruise evaluated forwards over its
    /// whole length (its second half is now integrated back from its end); a long creep
    /// ending 1.1e-12 off its target, within its tolerances but not the last ramp's (its
    /// drift is now closed before the tail is anchored); and an unbraked DOF at its horizon.
    #[test]
    fn replans_synchronized_at_their_end(
        a in strategies::dof(0.1, 10.0, 2.0),
        b in strategies::dof(0.1, 10.0, 2.0),
        c in strategies::dof(0.1, 10.0, 2.0),
        sync in sync_mode(),
        gap in strategies::log_uniform(1e-9, 1e-2),
    ) {
        replan_at_end(&[a, b, c], sync, gap, 1e-6)?;
    }
}

/// The campaign's replans from states beyond by their braking velocity (seed 1, 20,000 cases).
const RUNS_ON: &[Case] = &[
    Case {
        id: 74,
        duration: 31.680239082639762,
        rest: 0.28801364015863484,
        state: [
            &[
                -2.459098723778421,
                1.3242744380707256,
                1.3375734107757289,
                0.0023792056301706332,
                0.1628068648760815,
            ],
            &[
                0.16965088041164572,
                -3.442887622299502,
                -4.869728830355975,
                -0.008281142827477828,
                0.004311413441490743,
            ],
            &[
                -0.051097305621705225,
                -1.6141522636601637,
                0.45081768423187263,
                0.05750521275948628,
                0.0,
            ],
        ],
        target: [
            &[
                -2.4131020660988547,
                0.26793340971328433,
                -0.046288573593261814,
                0.0015841782666921073,
                0.16395486012607918,
            ],
            &[
                0.14716575909668958,
                -3.884807077665449,
                -4.740460681579904,
                0.0,
                0.0,
            ],
            &[
                -0.1050419751607721,
                -1.4545875024325312,
                0.43214009182990276,
                0.0,
                0.0,
            ],
        ],
        limits: [
            &[
                0.26720656341696253,
                3.9017260786976116,
                6.340529442179266,
                2.9458055067655904,
                0.14808672712319582,
            ],
            &[
                0.16912373193935407,
                4.524617946583916,
                0.45081768423187263,
                0.48481651512602947,
                0.4724999060990443,
            ],
            &[
                0.1872990095516132,
                0.5540180706016179,
                0.304146824167555,
                0.19966142134036838,
                9.118231809243808,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 427,
        duration: 6.2192785907184405,
        rest: 0.07438127370996561,
        state: [
            &[0.009124269894197679, 0.03847014093649487],
            &[0.12184326438339793, -0.2847484522997132],
            &[0.3956467810072898, 0.9461128797537965],
        ],
        target: [
            &[0.019296481471516306, 0.019091969093445193],
            &[0.15187220183228575, -0.24726425316810355],
            &[0.41178594906343774, 0.061780566055473995],
        ],
        limits: [
            &[0.27631666145691525, 4.601681299020781],
            &[3.7260588251637476, 7.7839763510445765],
            &[0.216978914868805, 11.889179488194856],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 552,
        duration: 8.800506831351443,
        rest: 0.617684707541784,
        state: [
            &[
                -1.5168595805425733,
                -0.581335954969152,
                -0.03316682330582027,
                2.8520672662577145,
                0.600890746779615,
                -0.2989708372967796,
                1.2707654374889077,
            ],
            &[
                -3.755246946227876,
                0.7216898263695559,
                0.048920680756257606,
                -0.0003137157368876056,
                0.129540253217397,
                -0.01002056995013165,
                -1.7774577823560218,
            ],
            &[
                -1.0145411003148206,
                0.498938937312479,
                0.0,
                0.19641463143583368,
                0.0,
                0.0,
                -1.2625727098032355,
            ],
        ],
        target: [
            &[
                -4.037000070184972,
                -0.040517768681076434,
                -0.00831978049092676,
                2.911199650476779,
                0.6616028520039693,
                -0.27415469778499324,
                -0.059080649501302575,
            ],
            &[
                -4.416109138244093,
                1.0196492425889454,
                0.0,
                0.14960721873446942,
                0.05161656449625975,
                0.2375657478934461,
                -2.4049367908066066,
            ],
            &[
                -1.1252631847751229,
                0.0,
                0.0,
                -0.10841756678714765,
                0.0,
                -0.8704471356788095,
                0.47314753399446413,
            ],
        ],
        limits: [
            &[
                4.672497490088331,
                3.628756240124093,
                0.6752342920028815,
                4.864702281173238,
                0.4624468475829105,
                0.6099351701390979,
                3.1662687690551405,
            ],
            &[
                4.508111100422891,
                0.498938937312479,
                3.1431445162834963,
                0.39633122284803907,
                0.20502797749781881,
                1.184123987643584,
                1.2625727098032355,
            ],
            &[
                0.1792534008182689,
                12.170090569687202,
                4.059250368915828,
                1.5531031768585366,
                1.777166637702386,
                87.28813347623033,
                9.884731576467145,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 1026,
        duration: 18.601545867187426,
        rest: 0.3527336567411048,
        state: [
            &[
                -0.10040027988319394,
                -0.014513444240825901,
                3.296422458486129,
                0.6889568098359237,
                -4.941922703066336,
                -2.616463253712043,
            ],
            &[
                -0.003057561992188762,
                0.04020832718439321,
                -2.9742308228294223,
                -0.0033790860975419917,
                -0.2201804045223575,
                6.347296358896047,
            ],
            &[
                0.0,
                0.0,
                0.043537506946358995,
                0.0,
                0.08443607469280295,
                6.484866035634419,
            ],
        ],
        target: [
            &[
                -0.10138203244997988,
                -0.004009680652969715,
                2.249116804881074,
                0.7193853722571739,
                -4.979442594072392,
                0.022578548437687005,
            ],
            &[
                0.0,
                0.0,
                -2.9665522508141327,
                0.2389978639912379,
                0.0,
                8.56564526905199,
            ],
            &[0.0, 0.0, 0.0, -0.008511658557019006, 0.0, 5.517875651791875],
        ],
        limits: [
            &[
                0.3887475056658859,
                1.902525598549925,
                4.031484786430848,
                1.7501212634743435,
                2.316423673270632,
                9.106111309521909,
            ],
            &[
                5.261451629032949,
                2.1187826538839842,
                0.694627860035085,
                2.192320300811337,
                9.975841310319145,
                6.484866035634419,
            ],
            &[
                3.053527406304013,
                4.8025588429355235,
                0.12342884245467445,
                14.371522844725746,
                6.6084772346325895,
                6.767868734237999,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 1464,
        duration: 9.800896965330436,
        rest: 0.05636956727248332,
        state: [
            &[
                -0.2709642744861111,
                -0.036156825404409676,
                -0.13014611725974787,
                0.00772393882568978,
            ],
            &[
                0.17294072163818192,
                0.698286064797783,
                2.290686332399392,
                -0.39529633898215566,
            ],
            &[
                0.9980244786482065,
                0.8766220911820226,
                7.923555098321109,
                0.03314186577691969,
            ],
        ],
        target: [
            &[
                -0.25972118252293674,
                0.0037750785945813983,
                0.011547416960488334,
                -0.014502269327031818,
            ],
            &[
                0.21751900609829936,
                0.7039046357195161,
                2.7342853233023896,
                -0.3932248017890838,
            ],
            &[
                0.0,
                -0.6772744220905212,
                7.615688659303573,
                0.04035655875624386,
            ],
        ],
        limits: [
            &[
                0.22014748793457192,
                0.9526074619675073,
                3.710254707289794,
                0.46975321362956207,
            ],
            &[
                0.9980244786482065,
                1.5654386389810317,
                7.923555098321109,
                0.1491703208428788,
            ],
            &[
                42.63952831282298,
                27.56623100832391,
                15.546241846023884,
                0.12798914961417432,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 1469,
        duration: 46.89561020993469,
        rest: 1.0063795526322323,
        state: [
            &[-0.7436114888642079, -1.1966968438466765, 4.3518272931345905],
            &[
                0.05514838321898638,
                -0.09009029483976203,
                -3.602028817050222,
            ],
            &[0.7823556210147432, -0.1638490441188686, -1.7719044573509424],
        ],
        target: [
            &[
                -0.2919422114316649,
                -1.3728477770215048,
                -0.20097109135709815,
            ],
            &[0.839278671678431, -0.24737675659543712, -5.476151216110522],
            &[
                0.3441140189371893,
                -0.10899892311775483,
                -1.9525797974383843,
            ],
        ],
        limits: [
            &[2.826057195620664, 0.4763922195468708, 7.054885708070636],
            &[0.7823556210147432, 0.22080208403576584, 7.763109300945179],
            &[29.855587005451575, 0.10677760344501477, 0.17953001888291611],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 2326,
        duration: 20.899342782971527,
        rest: 0.3538962058890718,
        state: [
            &[
                -3.747966425845422,
                -0.505965189933113,
                1.3425024377331813,
                1.0700812535163684,
            ],
            &[
                -0.7600879696463755,
                0.9404927635094046,
                0.021999265860446572,
                0.5154220769379483,
            ],
            &[
                -0.4834703201457044,
                1.1022684832786813,
                -0.12432609049977898,
                0.5917349402991365,
            ],
        ],
        target: [
            &[
                -4.047233992044741,
                -0.1271114067377876,
                1.3450975899732984,
                1.2854464483486454,
            ],
            &[
                -0.9309603478447992,
                1.135537080561118,
                0.0,
                0.6901135322208122,
            ],
            &[-0.3167501366627326, 0.0, 0.0, 0.3955118986094529],
        ],
        limits: [
            &[
                1.3697280456991383,
                1.940907800337329,
                2.3881043098745565,
                0.745900377142708,
            ],
            &[
                0.4834703201457044,
                3.022688285114212,
                0.2251770644741058,
                2.5666713089511175,
            ],
            &[
                61.51276250893038,
                3.114666009231496,
                0.3513066498903051,
                0.5544649488307596,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 2658,
        duration: 5.9385271506893655,
        rest: 0.1479674716260977,
        state: [
            &[-0.6831524716302374],
            &[0.09308240594992911],
            &[0.2364867076635585],
        ],
        target: [
            &[-0.6667281676009804],
            &[0.12933238368525685],
            &[0.2520155487518574],
        ],
        limits: [
            &[0.14933315474877273],
            &[0.6907985757329298],
            &[0.11535142946343227],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 3105,
        duration: 8.591209442659274,
        rest: 0.9404744550268997,
        state: [
            &[0.15152103973471598, -1.4049213225526718, -0.405618823805175],
            &[-0.1385540996622707, -0.1940815724538381, 0.2874363306339382],
            &[0.0, 0.0, 0.6466700197133689],
        ],
        target: [
            &[0.03938432326425045, -1.5368990336212347, 0.0790927122336832],
            &[0.0, 0.04389234426640638, 0.6672103187504768],
            &[0.0, 0.0, 0.16095210353861603],
        ],
        limits: [
            &[0.15979631462002022, 0.1940815724538381, 0.6900761238286416],
            &[0.6285834113116651, 0.5828911042716272, 2.5802242537471587],
            &[15.017889839402418, 35.15520650371724, 0.5164605094572837],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 3169,
        duration: 258.80745875342984,
        rest: 0.27798847337669486,
        state: [
            &[
                -0.04194425670478019,
                -0.00741874103333906,
                0.07364354782926115,
                -0.03043603295367353,
                -0.05044328051065328,
                -2.286444432991921,
                0.0406810102504096,
            ],
            &[
                0.3964175246573208,
                -0.016204484147650966,
                -0.007196134558227917,
                -0.29047101144920384,
                0.18297693985938307,
                7.9600681293400894,
                0.0585298602945038,
            ],
            &[
                0.10308941099015449,
                0.0,
                0.051772898860291156,
                -0.35207928663370497,
                0.43329929213239216,
                1.91540493347628,
                0.0,
            ],
        ],
        target: [
            &[
                0.07200120047963109,
                -0.011051004955841954,
                0.0729767336759839,
                -0.12136357538219579,
                0.01819869595072361,
                0.0054532924506422,
                0.05316366006361844,
            ],
            &[
                0.41901763062933,
                0.0,
                0.0,
                -0.3458213133518079,
                0.3145914834604382,
                8.54736828879243,
                0.0,
            ],
            &[
                0.0,
                0.0,
                0.0,
                0.0,
                0.5136071892938477,
                2.309951264344413,
                0.0,
            ],
        ],
        limits: [
            &[
                0.4487483500796422,
                5.969304411981709,
                1.5995088477133685,
                0.5040138563650368,
                0.3246446332077404,
                9.849406366602619,
                2.138749437457014,
            ],
            &[
                0.10308941099015449,
                2.6019436199483383,
                3.380231355832434,
                0.35207928663370497,
                7.38110150255422,
                5.214275885350415,
                1.3241286147528804,
            ],
            &[
                0.8772032906946825,
                5.590857350792548,
                0.1862411711947002,
                1.4575387138998503,
                0.28888930604202784,
                1.4192902535695258,
                13.973907534763876,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 3194,
        duration: 5.5747952886639425,
        rest: 0.0044752596274424405,
        state: [
            &[
                -0.042852552864065356,
                -0.3860703395885256,
                0.030265281779452147,
            ],
            &[-0.07552254145272101, 0.1429009338038621, -1.017447117863016],
            &[
                -0.15658192345966346,
                0.4487644877843538,
                -0.9683696531233361,
            ],
        ],
        target: [
            &[
                -0.0431920772047355,
                -0.3854263227688129,
                0.02570240812238264,
            ],
            &[
                -0.07620542305544264,
                0.14491203583550624,
                -1.0216711663004625,
            ],
            &[
                -0.14859885243735713,
                0.4499999187820015,
                -0.9193637027447819,
            ],
        ],
        limits: [
            &[0.1387419924041399, 0.3791476125958632, 2.8111493383523145],
            &[0.1797035668142642, 1.775637177129946, 1.443393977466856],
            &[1.783822992828233, 0.27605794981638937, 10.950415050346553],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 3868,
        duration: 8.581645362259462,
        rest: 0.4395130687910562,
        state: [
            &[-1.6092394648457835, 1.886443775975663],
            &[-0.3519898909834032, -7.112645436795962],
            &[0.0, -1.768647825392821],
        ],
        target: [
            &[-1.6870072230823532, -1.4175589505572375],
            &[0.0, -7.938286240378207],
            &[0.0, -1.9884227247652981],
        ],
        limits: [
            &[4.167664830939803, 9.510499101735663],
            &[1.3465516085016571, 3.680211008654193],
            &[7.6617350271953955, 0.5000417848256484],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 4803,
        duration: 68.97424593904518,
        rest: 0.167946443517053,
        state: [
            &[
                0.28825989077734776,
                0.13118783539324724,
                -0.6800672413477931,
                -0.015509578738916188,
            ],
            &[
                -0.029275809914031947,
                -0.5207927691995784,
                0.026317251115885613,
                0.11394945956505838,
            ],
            &[
                -0.03693995493773214,
                -0.5260875170732039,
                0.03465898261872044,
                -0.051998472656118955,
            ],
        ],
        target: [
            &[
                0.28299581306772653,
                0.03616031243871596,
                -0.6750785280107138,
                0.0027558102524704786,
            ],
            &[
                -0.032377776941767945,
                -0.6116983818805843,
                0.03356764614039155,
                0.10273923239173527,
            ],
            &[
                0.0,
                -0.5564672638117473,
                0.05168276862854041,
                -0.08149917026580529,
            ],
        ],
        limits: [
            &[
                0.23749361206684563,
                0.6656411386362424,
                0.10993361934822227,
                0.19329613034226875,
            ],
            &[
                2.7243585161768182,
                0.9255359030230035,
                0.943633467673586,
                2.416922828616198,
            ],
            &[
                0.21995080195898029,
                0.18088949133036156,
                0.10136437338782396,
                0.17565538746696482,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 5246,
        duration: 8.428572544435717,
        rest: 0.25387332035729493,
        state: [
            &[
                0.17133069405494028,
                -0.17953931837168086,
                -0.19038602411263816,
                0.005572214959046806,
            ],
            &[
                0.09408400730998978,
                0.13095236104807279,
                1.1816165933965337,
                0.014654404899687681,
            ],
            &[0.0, -0.5212568371991402, 1.7255435071772538, 0.0],
        ],
        target: [
            &[
                0.23223995254942137,
                -0.16308950398461125,
                0.1684166453746063,
                0.009233244865517541,
            ],
            &[
                0.48316094578003893,
                0.0,
                1.6576735114716477,
                0.01227129961343352,
            ],
            &[0.0, 0.0, 2.0248066076368834, -0.02373410710531439],
        ],
        limits: [
            &[
                0.6814622697919824,
                1.2391541941041937,
                1.824441936780961,
                0.2920254505656692,
            ],
            &[
                7.701511477439882,
                0.5212568371991402,
                2.444002269200069,
                0.20596872292919133,
            ],
            &[
                42.967844563134285,
                98.38507929902144,
                1.178789090710495,
                2.087828726253794,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 5303,
        duration: 24.86083884071115,
        rest: 0.18689518647409997,
        state: [
            &[-0.0010893231550652138, -2.519010452996734],
            &[-0.01125831096466988, -0.30087038939631394],
            &[0.0, -0.5791722618410843],
        ],
        target: [
            &[-0.0028248991473048186, -2.5855048233352034],
            &[0.0, -0.41148982305308424],
            &[0.0, -0.6045867823984373],
        ],
        limits: [
            &[0.3612666908050328, 1.3702740826476778],
            &[1.2509423883887736, 0.8151070731146721],
            &[10.505852155684096, 0.13598274539229818],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 5738,
        duration: 29.042742345246815,
        rest: 0.153156198922062,
        state: [
            &[
                0.3170656522842106,
                1.3437194690376066,
                -8.940607259567209,
                -0.0190001266505604,
                0.6155965028830971,
                -0.4372809042670631,
                0.1251169375714484,
            ],
            &[
                -2.025872669032431,
                -0.1833519850611205,
                0.36372050304665493,
                -0.08421931423765322,
                0.06344574870712624,
                1.8700498913150856,
                0.20058843843938823,
            ],
            &[
                0.0640148486635298,
                -1.6916281976168261,
                0.17781118095683607,
                -0.1411987951743642,
                0.533222500816751,
                0.15537336135304725,
                0.5546972892422536,
            ],
        ],
        target: [
            &[
                0.007780088514809208,
                1.3164306046648768,
                -8.882823364129058,
                -0.033553353300641596,
                0.6310092953605708,
                -0.1496563160629312,
                0.16041274825464608,
            ],
            &[
                -2.0113947129140843,
                -0.03828442351001146,
                0.3906338404115258,
                -0.10527723564332202,
                0.12398288348874698,
                1.8819480880343737,
                0.24771435418591486,
            ],
            &[
                0.12504646547517073,
                3.586002210188579,
                0.16885038058553775,
                0.0,
                0.0,
                0.0,
                0.06069948970900231,
            ],
        ],
        limits: [
            &[
                2.6970200199796466,
                0.5134630485639936,
                0.4656484170732985,
                0.31685469123975446,
                0.39377753622128736,
                3.035642071350218,
                0.31055570070082533,
            ],
            &[
                0.5646657444321157,
                3.8516057572309217,
                0.17781118095683607,
                0.1411987951743642,
                0.533222500816751,
                1.2202148119428335,
                5.542250332149556,
            ],
            &[
                0.3984926319743686,
                34.45913678290745,
                0.12564017798895014,
                17.564199097019213,
                6.72827842080008,
                1.0144764785662734,
                3.225450899213319,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 5945,
        duration: 12.389439443588305,
        rest: 0.3237032692474351,
        state: [
            &[
                -3.139829390822329,
                -0.2960174203753695,
                0.41503081308819456,
                0.024311774991381853,
                -0.2219772638274643,
            ],
            &[
                0.18614841576811905,
                0.8303757588160201,
                -1.1873073926006266,
                0.0010686604954468215,
                0.019781285616816496,
            ],
            &[
                0.0,
                1.6722798270993562,
                -0.7440801225987492,
                0.0,
                0.14256535543992307,
            ],
        ],
        target: [
            &[
                -3.074632663287571,
                0.03934732120106197,
                -0.006049207979255134,
                0.02462625253857544,
                -0.20813045701837757,
            ],
            &[
                0.2626958618822167,
                1.141940698050287,
                -1.407417729475404,
                0.0,
                0.06382385117241175,
            ],
            &[
                -0.7324156375205411,
                0.0,
                -0.6158711524470853,
                0.0,
                0.02761603076167149,
            ],
        ],
        limits: [
            &[
                6.039673511806272,
                1.8969455062987852,
                1.6279876202878143,
                0.26036665833770783,
                0.11620774510319817,
            ],
            &[
                0.85022850286739,
                1.6722798270993562,
                6.920092431041946,
                0.8826659905255393,
                0.14256535543992307,
            ],
            &[
                77.93685725840723,
                6.085807262084379,
                0.3960694325075292,
                1.2337884871646667,
                3.1366161258792298,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 6346,
        duration: 6.384645108978586,
        rest: 0.11502792253846383,
        state: [
            &[-0.005459207908025399],
            &[-0.21338401748578145],
            &[-0.13664761420829413],
        ],
        target: [
            &[-0.030934759489847464],
            &[-0.22979110204962735],
            &[-0.14862372168599047],
        ],
        limits: [
            &[0.23714382471781853],
            &[0.35826415142734147],
            &[0.10411478546603935],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 6771,
        duration: 1.1002682020713763,
        rest: 0.04171345518352254,
        state: [
            &[-0.10073187805662698],
            &[1.583032000170882],
            &[5.144405332675479],
        ],
        target: [
            &[-0.030430619118542373],
            &[1.7826536620296185],
            &[4.426686823583535],
        ],
        limits: [
            &[2.171256126405236],
            &[5.368192806104282],
            &[17.205923267067416],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 7025,
        duration: 36.795400370206025,
        rest: 0.019286665063447117,
        state: [
            &[
                0.6273379174884575,
                -0.055772812967070484,
                0.30062932924637353,
                0.10305096376665404,
                0.20424169858974198,
            ],
            &[
                -2.3458615457550014e-5,
                -0.371863440653616,
                -0.3586986906738101,
                0.0006551388593710483,
                0.003540411596604223,
            ],
            &[
                0.002432625379280018,
                -0.14509624342701052,
                -0.5254446575586087,
                -0.06793697689217229,
                0.0,
            ],
        ],
        target: [
            &[
                0.6273377666756391,
                -0.06296930548152926,
                0.2936133042278534,
                0.10305517558123782,
                0.2042885500834452,
            ],
            &[0.0, -0.3738612714590149, -0.3688634486284796, 0.0, 0.0],
            &[0.0, 0.025875358397620278, -0.5286264243243696, 0.0, 0.0],
        ],
        limits: [
            &[
                0.14450217433795073,
                0.8972911650704871,
                1.1008466011015465,
                7.518442355901894,
                0.2711825404396942,
            ],
            &[
                0.19078017550572035,
                0.14509624342701052,
                5.817978129555481,
                0.4462044674369472,
                1.4091773817590765,
            ],
            &[
                0.12612991262501658,
                18.256049487827166,
                0.16497236589603465,
                3.522484404053266,
                96.61992740854825,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 7055,
        duration: 4.239321384777651,
        rest: 0.0009509622298367049,
        state: [
            &[
                0.008298889358730813,
                -0.3542540727849318,
                0.19917537257459522,
                -5.306760689186635,
                0.03126218988203766,
                -0.10399507331070416,
            ],
            &[
                -0.02085963616473698,
                -4.971090965394387e-7,
                -0.08691791684830057,
                -0.14250535434164147,
                -1.724389894028052,
                -1.4596943293640919e-6,
            ],
            &[
                -0.10339206793435846,
                0.0010454865208735509,
                -0.18030200376169453,
                2.330873075375065,
                -0.006731336926207199,
                0.0030699312412559854,
            ],
        ],
        target: [
            &[
                0.008279009915596146,
                -0.35425407294250916,
                0.19909263542585526,
                -5.306895150460323,
                0.029622358194192382,
                -0.10399507377340868,
            ],
            &[
                -0.020945234528203484,
                0.0,
                -0.0870892716910383,
                -0.14028248028530063,
                -1.7243930946516377,
                0.0,
            ],
            &[
                -0.076632670758572,
                0.0,
                -0.1800800121828444,
                2.344126596746909,
                0.0,
                0.0,
            ],
        ],
        limits: [
            &[
                0.10404474189760772,
                0.13092451090954307,
                0.10876644517391884,
                1.4547421999746315,
                2.602909265314411,
                0.407813332344993,
            ],
            &[
                0.5650086353681029,
                0.8128575106780219,
                1.0341692449113549,
                5.595721867196217,
                4.857615329163369,
                7.530877617378856,
            ],
            &[
                28.139284964462433,
                1.0993985755399922,
                0.23343890207754453,
                13.936958751911527,
                7.078448244330085,
                3.228236774223604,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 7378,
        duration: 31.041013258914525,
        rest: 0.06084037715886126,
        state: [
            &[-0.590656104863491, -0.07983427681560029, 1.6561353769037597],
            &[-0.58650627919911, -0.5049059429554766, -1.7429890721642591],
            &[
                -0.9142261765284084,
                -0.14972520157372712,
                -0.006673129238115472,
            ],
        ],
        target: [
            &[-0.6280236110796064, -0.1108255171906887, 1.5500830307256204],
            &[
                -0.6411524847836209,
                -0.5130638987854742,
                -1.7431920700141004,
            ],
            &[-0.8327057508683496, -0.016678741747545203, 0.0],
        ],
        limits: [
            &[0.6920137051192162, 0.5516956676705032, 3.8836899142282055],
            &[0.9142261765284084, 0.14972520157372712, 2.765099136293345],
            &[3.405684938887805, 9.302973074786717, 0.10968257512097633],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 7560,
        duration: 12.130440559412495,
        rest: 0.7107472470525558,
        state: [
            &[
                -0.3958758671993587,
                1.463365704886825,
                0.6594041672084295,
                0.25203759653944324,
            ],
            &[
                -0.024674617610144084,
                1.0254853114427336,
                -0.41107767788136806,
                0.2626408236474872,
            ],
            &[
                1.0583057580745558,
                0.6575499550137711,
                -1.0150917624805271,
                0.25873430880127385,
            ],
        ],
        target: [
            &[
                0.01026137226240287,
                2.3733905293549706,
                0.23702007516254084,
                0.4822763889561118,
            ],
            &[
                1.3133585356359776,
                1.5564861406637396,
                -0.5999529477458739,
                0.35458817249676267,
            ],
            &[
                1.9400854441164246,
                0.8366544374001205,
                0.48360811439672563,
                0.0,
            ],
        ],
        limits: [
            &[
                1.5221221651189887,
                1.7324753429907287,
                1.00341425081321,
                0.7556897735761257,
            ],
            &[
                7.182265291617401,
                8.987164168347489,
                2.4363139041384323,
                4.921872789406842,
            ],
            &[
                2.7228762808881504,
                0.25199461992865874,
                2.108625651512981,
                0.3640313907288933,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 7882,
        duration: 5.909653202758713,
        rest: 0.36399057264400536,
        state: [
            &[
                -0.5267959704707667,
                -0.49441989888187404,
                0.044453542157306555,
                1.5951718017826622,
                0.05222707057932008,
            ],
            &[
                0.2865080112272176,
                0.2003051125987409,
                0.026337682226084624,
                -0.13738078119099162,
                -0.11644480945611556,
            ],
            &[
                0.058616673118078916,
                0.0029844556354824683,
                0.0,
                -0.16628619107985748,
                0.0,
            ],
        ],
        target: [
            &[
                -0.42166930137387537,
                -0.43003121024596663,
                0.05906629731910511,
                1.5351797696949048,
                0.10080545800654235,
            ],
            &[
                0.2827670512970025,
                0.11264438998229513,
                0.05939772158024758,
                -0.18942776555183008,
                0.5625875608043994,
            ],
            &[
                -0.0791719303767547,
                -0.5853506837318642,
                0.0,
                -0.11969365714957719,
                -0.5855934577175022,
            ],
        ],
        limits: [
            &[
                0.977356543834626,
                1.7495537300179607,
                0.16921409930199363,
                0.20660125820165734,
                2.350388504197613,
            ],
            &[
                0.2819473188372646,
                0.6572996107599026,
                3.9510219084452105,
                5.397356581022004,
                3.423072257412319,
            ],
            &[
                0.37854992368056767,
                1.9165127015013508,
                1.430375534324463,
                0.12800478207947874,
                67.724585605675,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 8570,
        duration: 11.018880224717037,
        rest: 0.04117974012498493,
        state: [
            &[
                0.2606197387768181,
                0.005616677219066913,
                0.17356116355972018,
                -0.15952129922149538,
                0.01475502930814121,
            ],
            &[
                -0.6984198224758928,
                -0.010732407589969848,
                1.5659340012655367,
                4.225983626647811,
                1.9650922993801023,
            ],
            &[
                -0.02247442076081696,
                0.16292492250725757,
                1.0850183081191487,
                0.00993554020051679,
                1.6378319157048131,
            ],
        ],
        target: [
            &[
                0.2318462881654928,
                0.005429693322864638,
                0.2386592329773341,
                0.014509224429927947,
                0.09704429588267094,
            ],
            &[
                -0.698882567879088,
                0.0,
                1.5882743872451355,
                4.22618819812954,
                2.0309774932886846,
            ],
            &[0.0, 0.0, 0.0, 0.0, 1.5620519936456647],
        ],
        limits: [
            &[
                0.7513589281355858,
                1.1066114566003522,
                1.602438494903749,
                8.762614172188051,
                2.677354977000009,
            ],
            &[
                2.355579110200372,
                7.667964728656067,
                7.839557224173243,
                5.4064333183805795,
                5.232651124077054,
            ],
            &[
                0.5457640260139411,
                18.26007789287119,
                26.348352486587007,
                0.24127253281254038,
                1.8402234163973226,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 9885,
        duration: 32.710836649295565,
        rest: 0.011840182890367146,
        state: [
            &[
                -9.523977598965248,
                0.005820377776681497,
                -0.03782243172605789,
                0.00631089209256297,
            ],
            &[
                -0.285813010679298,
                0.05211996510020534,
                0.9957582680334885,
                -0.1470042408655765,
            ],
            &[
                -2.404236850947334,
                0.04623662700688318,
                0.46467307076764397,
                0.2710007019414672,
            ],
        ],
        target: [
            &[
                -9.527531943099278,
                0.006440628222565044,
                -0.0260107575560581,
                0.0045892818287093205,
            ],
            &[
                -0.314720718408684,
                0.0526419693512259,
                0.9985091751045463,
                -0.1438079459892064,
            ],
            &[
                -2.4787464605535208,
                0.04193840472261771,
                0.0,
                0.2689056332839783,
            ],
        ],
        limits: [
            &[
                0.4244558896035294,
                0.16484268097741456,
                1.5866140014320882,
                4.9446624965156545,
            ],
            &[
                4.923326349861501,
                0.15974791151117518,
                0.5180083913215003,
                1.7639007052297622,
            ],
            &[
                6.29294414588955,
                0.36301992326172294,
                39.245430165260395,
                0.17694563309442296,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 10595,
        duration: 24.203331943006713,
        rest: 0.8404406024000259,
        state: [
            &[-6.127314539360512, 4.274309242860152, 1.2176777064622613],
            &[6.352399878125876, -4.782636289369968, -0.12960650876797516],
            &[2.452175048211406, -0.5637248081150887, -3.0381774645594044],
        ],
        target: [
            &[
                0.017741136798771664,
                0.055698099465596375,
                0.039046545324902315,
            ],
            &[8.199868364896307, -5.255814394421631, -2.5461971457932453],
            &[1.9442534001397758, -0.39103524899259573, 0.7558792568678039],
        ],
        limits: [
            &[8.504188346129244, 7.452873766049152, 5.262609403330428],
            &[6.797751668969129, 0.5637248081150887, 3.0381774645594044],
            &[0.6043516301106502, 24.88822663287961, 52.60625483742288],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 10822,
        duration: 22.64097406225322,
        rest: 0.856476721923201,
        state: [
            &[-5.298450070552543, -3.4440800201147725, -0.1079495350769506],
            &[-0.5908640554485343, 3.521863792862939, 0.15480251122798533],
            &[-1.6051986696137217, 1.285851898496556, -0.14456550482377248],
        ],
        target: [
            &[
                -6.487783573714332,
                0.018812700479047213,
                -0.02838782654977977,
            ],
            &[
                -1.9758075220779745,
                4.5351724016158235,
                0.031127076428103924,
            ],
            &[
                -0.5639650482037597,
                1.0803737859038824,
                -0.05299515421075011,
            ],
        ],
        limits: [
            &[2.325995618531107, 6.021970284392423, 3.653734985272221],
            &[6.45778034985509, 1.8300484478304728, 0.14456550482377248],
            &[2.982251089377599, 0.23991091331855108, 29.61794542871347],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 11357,
        duration: 18.92636986003258,
        rest: 1.3443492840583602,
        state: [
            &[
                -0.0009485538625012791,
                0.08668987428134867,
                0.5083964452588581,
            ],
            &[
                0.06535170825791362,
                0.10969820247629847,
                -0.1596979656153089,
            ],
            &[0.27024457888886033, 0.0, 0.0],
        ],
        target: [
            &[0.2836957583233854, 0.22853840652216142, 0.32296987120565934],
            &[0.32284671994320424, 0.0, 0.0],
            &[0.11283296611931999, 0.0, 0.0],
        ],
        limits: [
            &[0.3601478457557802, 4.195688614125618, 2.633638958361237],
            &[1.6435266079847513, 3.9376023138908707, 5.472883146710649],
            &[0.11709130553805304, 41.733230764159565, 4.75611549561415],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 11376,
        duration: 8.69243118263299,
        rest: 0.24079183392249703,
        state: [
            &[0.870636208261542, -0.10170372485246303, -0.4044175049697256],
            &[-0.08055688917576599, 0.1068078780780608, 0.6379323039484757],
            &[-0.6623052513598444, 0.9208000839100045, 1.7357377370031646],
        ],
        target: [
            &[
                0.8334145579642362,
                -0.049320608006869916,
                -0.19829020816325071,
            ],
            &[-0.20305823317882632, 0.3221276496905052, 1.0832778527937283],
            &[0.0, 0.0, 1.963271000881152],
        ],
        limits: [
            &[0.39083536821049986, 3.6324536488837134, 1.3016587639761565],
            &[0.6623052513598444, 0.9208000839100045, 4.022259471280541],
            &[5.9314699964238216, 66.22589316446371, 0.9449376258798825],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 11832,
        duration: 13.352982770176737,
        rest: 1.2801085926091123,
        state: [
            &[
                -1.9239508034651884,
                0.45621028181787415,
                0.15340439690612803,
                0.8172801825217186,
                7.313761095620271,
            ],
            &[
                -0.1685632975995902,
                -0.4635263234388107,
                0.00111486751322281,
                0.06289067719909174,
                -1.4393651100637173,
            ],
            &[
                0.0,
                0.10591711865278791,
                -0.18447029682893315,
                0.0,
                -4.502862652461216,
            ],
        ],
        target: [
            &[
                -2.118443748299169,
                -0.010024045687048533,
                -0.004875995134689919,
                0.8394801375950153,
                1.8281639812706012,
            ],
            &[
                0.0,
                -0.23338406735202563,
                -0.23260317303841285,
                -0.2574687273239366,
                -6.96928224151,
            ],
            &[
                0.0,
                0.2536496515658397,
                0.0,
                0.9275979847772696,
                -3.7131469856021835,
            ],
        ],
        limits: [
            &[
                2.7075573233041177,
                0.7831760766435042,
                0.23770184703648306,
                0.3259394265051076,
                7.377496065786022,
            ],
            &[
                7.939338023748862,
                6.070654703020418,
                0.19628925830466673,
                0.9984950349578967,
                4.502862652461216,
            ],
            &[
                10.57025345867087,
                0.11540625050562646,
                1.1014642176998959,
                87.02352169699073,
                1.3312443956108637,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 12337,
        duration: 12.452613329118952,
        rest: 0.06361812854222748,
        state: [
            &[
                0.060258593439204505,
                -0.22657870703012442,
                -0.03451796217211317,
                -0.0018897009224073114,
                0.4215626657741179,
                0.04403854125881601,
                -0.6233550542709629,
            ],
            &[
                0.000992665364221254,
                -0.5528415198894362,
                0.0014081553132952035,
                0.001094399003563451,
                0.04313402332214423,
                -0.6866633411491123,
                -0.02083078781404868,
            ],
            &[
                -0.031206996715168966,
                -0.7942304267901448,
                0.0,
                -0.034405256131897266,
                0.03261492350839329,
                -0.32524375892550067,
                -0.2491177805083267,
            ],
        ],
        target: [
            &[
                0.06027964394345111,
                -0.26337488268841064,
                -0.034433675930117605,
                -0.0018664930502319051,
                0.42435077204107396,
                -0.0003038694774301689,
                -0.625184107924138,
            ],
            &[
                0.0,
                -0.6042273026877074,
                0.0,
                0.0,
                0.044171473520220106,
                -0.7073545866783122,
                -0.03635280896021163,
            ],
            &[
                0.0,
                -0.821214226353453,
                0.0,
                0.0,
                0.0,
                -0.3242085667727446,
                0.0,
            ],
        ],
        limits: [
            &[
                0.3600353753852014,
                0.8665340538097631,
                8.073179414420672,
                1.8591728441049993,
                0.13899864763668035,
                0.9355593146758011,
                2.9764646368633083,
            ],
            &[
                0.791131922430969,
                1.648146818554644,
                2.4561993754129072,
                0.6502568451747139,
                2.286620960543816,
                0.32524375892550067,
                0.2491177805083267,
            ],
            &[
                0.49053622654832674,
                0.42415267757204783,
                99.47952721528391,
                0.5408089945472158,
                0.5126671320855654,
                3.485322169653233,
                95.07101971039698,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 12406,
        duration: 8.624349430099299,
        rest: 0.9946795779998183,
        state: [
            &[
                -0.0066408000103482245,
                -10.635833645080176,
                1.7512870337533248,
            ],
            &[0.018514470580738268, 2.8772068919769755, 1.240470969178032],
            &[0.0, 1.682296683592094, 2.374270803972116],
        ],
        target: [
            &[0.009076667805664814, -6.900507611324997, 4.158757315550899],
            &[0.0, 4.674830675173485, 3.544319689907367],
            &[0.0, 1.932181431684591, 0.0],
        ],
        limits: [
            &[1.1333486574972433, 5.668496279236802, 4.02349043266019],
            &[0.6152894494532559, 3.1694265951488587, 2.374270803972116],
            &[0.8715447739986765, 0.2512213516989902, 48.772847306258676],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 12597,
        duration: 7.881325667743606,
        rest: 0.38188445053856324,
        state: [
            &[-1.8050811760341912, -0.01497300303968643],
            &[0.22359171879540196, -0.01833007754537498],
            &[0.7042663396621403, 0.09599803039649552],
        ],
        target: [
            &[-1.6682776173647238, -0.017306326903601316],
            &[0.4883289845518449, 0.0],
            &[0.6508235974008748, 0.0],
        ],
        limits: [
            &[0.7907440912211242, 1.3652002080344585],
            &[7.736335587408122, 0.22366055348145256],
            &[0.24449056825324356, 0.2513797832331528],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 14514,
        duration: 22.465557523925167,
        rest: 1.9738876649340646,
        state: [
            &[
                -2.8691417662666936,
                -0.038308547270058814,
                0.36066455737183123,
            ],
            &[
                2.0451141430059483,
                -0.00016925536900922258,
                -0.2109992033505824,
            ],
            &[2.3661117463725243, 0.0, 0.0],
        ],
        target: [
            &[5.700375156080575, -0.03518486250380781, 0.05387789531951667],
            &[
                6.4300378387057275,
                0.010172632679305016,
                0.30536251026707334,
            ],
            &[1.8716670661012706, -0.19795162157913246, 0.7097816664807468],
        ],
        limits: [
            &[7.014687544026644, 0.19452634549356018, 2.58479408646784],
            &[3.4881957314164795, 1.6987380326553816, 1.2402106425984907],
            &[0.3751320028557833, 2.1034499651123038, 27.54990866212449],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 15436,
        duration: 23.787120188546883,
        rest: 0.5344869402822638,
        state: [
            &[
                0.7154444093949571,
                2.223962819031855,
                0.26074060046668257,
                -3.0753775329874635,
                2.316145547433301,
            ],
            &[
                0.005890696702592443,
                -3.960946132375014,
                0.008614079324305367,
                5.391224645408129,
                0.14512509518323152,
            ],
            &[0.0, -2.352974852555809, 0.0, 0.33949310503734687, 0.0],
        ],
        target: [
            &[
                0.7175917754371024,
                -0.19587234254364613,
                0.21778902784827134,
                -0.18322461096877637,
                2.362462732001806,
            ],
            &[
                0.0,
                -5.031484891079332,
                -0.2149402073320409,
                5.360070854295493,
                0.0,
            ],
            &[
                0.0,
                -1.652880774670424,
                0.4484721448403699,
                -0.456067669408118,
                0.0,
            ],
        ],
        limits: [
            &[
                5.71090467209502,
                5.606937111798831,
                0.538679419835966,
                5.546392784427688,
                0.1451250951832315,
            ],
            &[
                0.22546849470775898,
                2.483794405192129,
                0.567856513250066,
                2.8228725929610996,
                0.3631290616845864,
            ],
            &[
                0.20394600671006333,
                1.309843188152855,
                57.58516810442272,
                1.4884569004161772,
                11.708066630411667,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 15798,
        duration: 23.364805763127002,
        rest: 0.2483945120306288,
        state: [
            &[
                -0.005479345644583911,
                0.8624734131517221,
                -0.3117444983610944,
                -0.010704648760980644,
            ],
            &[
                1.540868388223076,
                -0.5726811097255521,
                0.4488390000370577,
                -0.004055482440531055,
            ],
            &[
                0.0808996209400061,
                -0.5744415010364906,
                0.24170862716660557,
                0.03265355910948056,
            ],
        ],
        target: [
            &[
                0.37892773680179603,
                0.7031089611876657,
                -0.19279868772453027,
                -0.011040435288273712,
            ],
            &[
                1.550915899156504,
                -0.7080276948959849,
                0.5088172777323642,
                0.0,
            ],
            &[0.0, -0.5153296381402437, 0.14226196097845853, 0.0],
        ],
        limits: [
            &[
                1.7465953736227184,
                0.7107026701152362,
                3.0532102411679753,
                1.3770834834041359,
            ],
            &[
                0.15171747176543576,
                3.243053603776796,
                0.24170862716660557,
                0.18410149636391576,
            ],
            &[
                0.32569004958544456,
                0.23797572020817598,
                81.30412696251165,
                0.1314584563182875,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 16252,
        duration: 4.994764674387468,
        rest: 0.43875298415359065,
        state: [
            &[-0.029116195180078096],
            &[0.0039074619849294445],
            &[0.2472877144116735],
        ],
        target: [
            &[-0.0055336799620307985],
            &[0.09487631016318888],
            &[0.14567832935131694],
        ],
        limits: [
            &[0.10289630698033089],
            &[0.40161786724424575],
            &[0.28627835090182874],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 16281,
        duration: 31.665035760730127,
        rest: 1.4099379005691652,
        state: [
            &[
                0.40720861603477454,
                0.6022423768513294,
                -0.3520389357363082,
                1.790667263322348,
                0.5599022250419607,
                1.8220002570798322,
            ],
            &[
                -0.10046008919808146,
                0.02550129232664536,
                0.11222575958996821,
                0.16203695285251707,
                0.09053366119902409,
                -0.6466186690084754,
            ],
            &[
                -0.34933201525575913,
                0.0,
                0.18071486794432082,
                0.0,
                0.0,
                -0.8628355418311117,
            ],
        ],
        target: [
            &[
                -0.08163357533687449,
                0.5281227522157639,
                -0.015883779258387264,
                1.998585522228649,
                0.6812641913150851,
                -0.021899022723545856,
            ],
            &[
                -0.5895099782355991,
                -0.14245576482626993,
                0.3455557982425979,
                0.0,
                0.0,
                -2.021853146147501,
            ],
            &[0.0, 0.0, 0.0, 0.0, 0.0, -1.08793757602588],
        ],
        limits: [
            &[
                0.6262633041452815,
                0.23337784767512035,
                0.8158067199781495,
                3.4968437367242404,
                0.7438030466565233,
                2.5063279566700505,
            ],
            &[
                0.34933201525575913,
                1.3166424106829238,
                0.18071486794432082,
                3.4563017873478,
                1.848393599497908,
                1.24532804102315,
            ],
            &[
                17.500471309977637,
                0.3910375479433347,
                0.7606632399843214,
                10.080484307281043,
                18.78612078370589,
                0.15965386426160955,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 16653,
        duration: 20.55076552679606,
        rest: 0.529447058539219,
        state: [
            &[-6.599695084248867, -1.1395154575245647],
            &[-0.3208354369219265, -0.44557439333248355],
            &[0.0, -0.6434084191696983],
        ],
        target: [
            &[-6.757393377648119, -1.4704554077884806],
            &[-0.1256410448769297, -0.8137272382617112],
            &[0.0, -0.7472985041815731],
        ],
        limits: [
            &[0.468040203095596, 1.0413048967650516],
            &[1.9133181299423991, 1.7803136054251167],
            &[84.48233864927116, 0.1962237457669802],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 16942,
        duration: 4.34805111663937,
        rest: 0.3087700952028447,
        state: [
            &[2.560005799586239, -5.763879247911759, 2.4089863852719766],
            &[-7.314763538593003, 7.8406260817520765, -3.5818895746868082],
            &[-6.123981724986453, 1.5376297976949669, -2.6040039326794604],
        ],
        target: [
            &[0.011267134338598977, -3.351865990597913, 1.1786505175411408],
            &[-9.119035541507165, 7.516401564453977, -4.381107717695728],
            &[
                -3.2951130574752407,
                -3.6377328992281877,
                -2.5138556823481126,
            ],
        ],
        limits: [
            &[9.836376032193456, 7.979553859965166, 8.717351336011564],
            &[6.123981724986453, 5.1324392743684, 2.639123221480482],
            &[46.187575822861916, 16.761217414928844, 0.5402553800014864],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 17201,
        duration: 4.922890991283202,
        rest: 0.4259348552076654,
        state: [
            &[
                0.44348898722452335,
                -0.06766433011901528,
                0.21156163217646146,
            ],
            &[
                -0.13631866214263222,
                0.06395213483834147,
                -0.3893229250002578,
            ],
            &[-0.15197456901265685, 0.2738298373122308, 1.0540463901370567],
        ],
        target: [
            &[
                0.37164064413984305,
                -0.015421307484933075,
                0.1768911973387598,
            ],
            &[
                -0.20084863022776814,
                0.17695357093758893,
                0.30997296705249755,
            ],
            &[0.0, 0.22779132489550735, 2.229535047272249],
        ],
        limits: [
            &[0.2585095695813451, 0.25387175640639137, 1.1480787880471073],
            &[0.15197456901265685, 0.30688167417901585, 8.479922471388804],
            &[57.36836413477458, 0.19576952160888383, 2.7597850769035577],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 17245,
        duration: 52.96835287747126,
        rest: 1.895068363240945,
        state: [
            &[
                9.584546389386148,
                0.8590317876458169,
                0.04777089072926699,
                -0.8611850685313902,
                0.15138529579831933,
                -0.48551995141298654,
            ],
            &[
                -2.7044376358325666,
                0.2483085152160438,
                -0.013654502064646502,
                -0.022570833851540874,
                -0.0025113532941910357,
                -0.059927976302093657,
            ],
            &[
                -2.0462939215357077,
                0.11851489346558268,
                0.0,
                0.0,
                0.0,
                0.1507538523883348,
            ],
        ],
        target: [
            &[
                0.5627590262907913,
                1.5422098821936947,
                0.012529176329045499,
                -0.9311362617030429,
                0.1555198549185466,
                -0.005645128119580011,
            ],
            &[
                -6.934189036435017,
                0.46662825761900034,
                -0.13931436160056976,
                0.11215082700207517,
                0.06891679876856725,
                0.7366804091271585,
            ],
            &[
                -2.4176626117987916,
                -0.016866330155363714,
                0.0,
                4.571789473385002,
                -0.18067469944304398,
                0.6899634545766703,
            ],
        ],
        limits: [
            &[
                9.50209035067397,
                2.414471270774675,
                1.3450035748952156,
                0.2804554880699733,
                0.3003162914730956,
                0.7909129950234973,
            ],
            &[
                5.036558203943901,
                0.11851489346558268,
                1.1460100749093756,
                7.838411591784995,
                0.45878043193628526,
                2.7220633457149868,
            ],
            &[
                0.19596585403809433,
                1.4606179390585827,
                29.0782518766284,
                31.83346486266735,
                9.734208180454145,
                0.2845330609953197,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 17423,
        duration: 16.552340282693724,
        rest: 0.15041228775431748,
        state: [
            &[
                0.21921746278089915,
                5.285842049962552,
                -0.019922555857526003,
                3.0557129062498953,
                -1.9992373806941919,
            ],
            &[
                -1.6047433416658892,
                0.13772897186291738,
                0.002434548241282586,
                -0.5059833564018859,
                0.011419233346847545,
            ],
            &[
                -1.5914903713498378,
                -1.0477384104431664,
                -0.03237166693796423,
                -0.7178638481767947,
                0.26285357118673336,
            ],
        ],
        target: [
            &[
                -0.040081904823387304,
                5.294957298806857,
                -0.019800493867339952,
                2.9713051753330686,
                -1.995537533873947,
            ],
            &[
                -1.830602651446591,
                0.0,
                0.0,
                -0.6164157238850817,
                0.031187436840141625,
            ],
            &[0.0, 0.0, 0.0, -0.7191284551230496, 0.0],
        ],
        limits: [
            &[
                1.9080846024823208,
                0.47663106365320906,
                5.4075215379470585,
                0.7634980181693576,
                0.6102297405072297,
            ],
            &[
                1.5914903713498378,
                1.0477384104431664,
                7.125831949542276,
                2.057409051899005,
                1.6610724627765738,
            ],
            &[
                93.66742082588657,
                27.632125256653516,
                0.21521956364922035,
                0.41773155400500356,
                1.747553840920767,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 17854,
        duration: 7.875843035673614,
        rest: 0.9199703136535735,
        state: [
            &[-2.06046929827916, 2.86366739956916],
            &[1.2186685602356089, 0.16240861926758768],
            &[2.6714176098445055, -0.18305821267801048],
        ],
        target: [
            &[0.00898722023086398, 2.9357443559501606],
            &[3.082295966338627, 0.0],
            &[1.3800770491555316, 0.0],
        ],
        limits: [
            &[3.124872949599519, 1.128923558108117],
            &[7.483826998419142, 0.18305821267801048],
            &[1.4036763377293553, 2.7927575369185162],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 18325,
        duration: 122.89755702485326,
        rest: 0.1322229131322672,
        state: [
            &[
                0.91951581936107,
                -0.018937188818839528,
                0.29041939282334606,
                -0.038643953146252186,
                0.5358056694916715,
                0.029733893637563107,
            ],
            &[
                0.00501750220605187,
                0.002178307469318726,
                -2.2467657011048057,
                0.29190673077615203,
                -0.4550199731220629,
                0.08632404188546783,
            ],
            &[
                0.0,
                -0.032949016440740456,
                0.057719671133283766,
                -0.018383186524920297,
                -0.8460079455079503,
                0.41093257894420726,
            ],
        ],
        target: [
            &[
                0.9200081184312034,
                -0.018841181432392207,
                -0.006206440745095507,
                -0.0002571028270552777,
                0.46806076017827575,
                0.04354267415356958,
            ],
            &[
                0.0,
                0.0,
                -2.240415333619514,
                0.2883594767089017,
                -0.5710905754738196,
                0.11349139322994453,
            ],
            &[
                0.0,
                0.0,
                0.03833580571041977,
                -0.035272476978762984,
                -0.9096726638830694,
                0.0,
            ],
        ],
        limits: [
            &[
                0.14852854303664934,
                1.4195265285921292,
                7.094385396875001,
                0.30781123291497453,
                0.586592502139321,
                1.5321596052065807,
            ],
            &[
                0.1630733873643743,
                0.8236876119007823,
                0.10037772762447501,
                0.1267836475798963,
                2.2254551846282533,
                0.8468890996838048,
            ],
            &[
                4.313323169294561,
                0.24919293986345534,
                0.14659989682329494,
                0.1277334620282506,
                0.4814953540725084,
                3.107877214391533,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 18495,
        duration: 33.5319924641565,
        rest: 1.110240093771921,
        state: [
            &[
                -0.3945361615725717,
                -3.391287687568634,
                0.00047272476471844904,
                0.22376311981811448,
                -5.120564976985621,
            ],
            &[
                -0.013114015006516516,
                0.534013733004007,
                -0.002673969066069603,
                -0.2600975720898504,
                4.315932212844698,
            ],
            &[
                0.0,
                0.12198650322538389,
                0.0,
                0.13277007374747957,
                0.6293564996867379,
            ],
        ],
        target: [
            &[
                -0.4050577965454367,
                -2.7232220052413774,
                -0.002355761543097326,
                0.016820570060030664,
                0.015707003820310775,
            ],
            &[
                0.0,
                0.6693321423481695,
                -0.003818751694872633,
                -0.11281805240295213,
                4.897581331880877,
            ],
            &[
                0.0,
                0.0,
                -0.9197900409016179,
                0.07558848414911229,
                0.41843329334818685,
            ],
        ],
        limits: [
            &[
                0.9077347489982911,
                2.6570197785116005,
                0.12599102553993927,
                2.3554811719445943,
                5.307294691522101,
            ],
            &[
                1.1106866072141042,
                0.12198650322538389,
                1.77746602447279,
                0.13277007374747957,
                0.7105385155556367,
            ],
            &[
                0.13831181576970228,
                64.19774035450163,
                54.61169742883854,
                12.85885077574559,
                0.1899798138454562,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 19827,
        duration: 28.093770062809757,
        rest: 1.05010174911137,
        state: [
            &[
                -5.0253091958149465,
                -0.5063735410631839,
                0.2176965336186356,
                2.384730680835586,
            ],
            &[
                4.968367248442624,
                0.4203984893659427,
                -0.6897016190076117,
                -2.036480019921381,
            ],
            &[
                1.0120582573235075,
                0.10407019656538137,
                0.774867606611029,
                -0.5543620098732995,
            ],
        ],
        target: [
            &[
                0.7499055216721747,
                -0.007532605764299204,
                -0.09255819757752864,
                -0.020624858918591036,
            ],
            &[
                6.019997023357864,
                0.5295674336610496,
                0.0,
                -2.5077501991069413,
            ],
            &[0.0, -0.025227468935749255, 0.0, -0.343208496193113],
        ],
        limits: [
            &[
                6.257270417355694,
                0.7055949556820731,
                8.997845687781677,
                2.5616420294777096,
            ],
            &[
                1.0120582573235075,
                0.10407019656538137,
                0.774867606611029,
                5.0463808837992055,
            ],
            &[
                45.99549845985103,
                72.4651922075083,
                2.4212778281785687,
                0.20107909910527363,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
];

/// The campaign's replans of synchronized motions whose DOFs' minima tie to rounding, where
/// one DOF's inoperative interval starts a few ulps below the time (seed 1, 20,000 cases).
const TIES: &[Case] = &[
    Case {
        id: 39,
        duration: 13798.500519186822,
        rest: 0.59675887605772,
        state: [
            &[
                -0.21393259992779876,
                0.302519659481014,
                1.5962405013002678,
                0.19191788453183456,
                -0.06330976998836696,
            ],
            &[
                -0.0033018908379388867,
                0.0027540499993251727,
                -2.6510251940589917,
                -0.000237508931638597,
                -3.278127987860202e-5,
            ],
            &[0.08193711973741329, 0.0, -0.03242898429723648, 0.0, 0.0],
        ],
        target: [
            &[
                -0.20617651865594835,
                0.3038028096458576,
                0.016703689742365708,
                0.19177718046887043,
                0.04394166380227192,
            ],
            &[
                0.021146460902927676,
                0.0,
                -2.6288515236478305,
                0.0,
                0.6598048831355768,
            ],
            &[0.0, 0.0, 0.10674265201398138, 0.0, 1.5248962781492696],
        ],
        limits: [
            &[
                0.10017572563032626,
                6.28723730383342,
                3.4836443167420277,
                8.838620761880938,
                0.9645255581775446,
            ],
            &[
                5.387069728273883,
                0.18764634412307094,
                0.225296586961159,
                2.197317291437452,
                2.39829839852387,
            ],
            &[
                0.13730356267005409,
                0.1608635589885161,
                0.23321251161065348,
                12.592217743412949,
                9.508297197792965,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 5483,
        duration: 36.26976757794918,
        rest: 0.2855472684446454,
        state: [
            &[
                -0.17362775024394816,
                1.1953995675945461,
                -0.05855253430756102,
                0.30665997337626627,
                -0.0933320734714967,
                -4.807905961600485,
            ],
            &[
                -0.11116121530737641,
                0.8219068260729788,
                -4.6661825063897675,
                -0.8681685162148232,
                -0.0026605356262098803,
                0.013738972680569481,
            ],
            &[
                0.04153358233398316,
                1.8417994972475877,
                -0.5356463354159817,
                -1.2971579720275566,
                0.0,
                -0.04081282572297973,
            ],
        ],
        target: [
            &[
                -0.20424068704017712,
                1.5034858533662445,
                -1.412805411186433,
                0.013179672938689322,
                -0.09407370524646451,
                -4.806345406319372,
            ],
            &[
                -0.10523131481528182,
                1.2601635740933173,
                -4.819006000250308,
                -1.1618085661855473,
                0.0,
                0.0,
            ],
            &[
                0.0,
                -1.1815438647569394,
                -0.504418952004636,
                -0.7595246330638438,
                0.0,
                0.0,
            ],
        ],
        limits: [
            &[
                0.8187742859555694,
                1.4977119634152196,
                5.156433881454195,
                3.4440401022179854,
                0.138022117582542,
                2.9768124816805,
            ],
            &[
                0.37728436334568316,
                1.8417994972475877,
                0.5356463354159817,
                7.215598076902472,
                0.4322100009589268,
                2.21963448190166,
            ],
            &[
                0.14545256398429288,
                52.13427434612859,
                3.7839296642938756,
                1.882817306893443,
                57.63138431453637,
                0.43509268907558085,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 11501,
        duration: 79.7747828315831,
        rest: 0.5546316960349031,
        state: [
            &[
                -0.10085938396711328,
                1.5420435164082669,
                0.06618490670307331,
            ],
            &[
                0.07197618438889723,
                0.05530903576665258,
                -0.004309920286010066,
            ],
            &[0.4071698061054648, -0.10092261617968956, 0.0],
        ],
        target: [
            &[
                -0.007707941269820058,
                1.5571998675656598,
                -0.001478331953573731,
            ],
            &[0.22955198937820162, 0.0, -0.271451989992671],
            &[0.09131302991337599, 0.0, 0.0],
        ],
        limits: [
            &[4.046361858948643, 5.0883931101415785, 0.8884722882132705],
            &[0.6811657817650072, 0.10092261617968956, 0.6072578750680512],
            &[0.7089357225260888, 7.648445926005492, 12.454120271184014],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 13339,
        duration: 21.439128588316244,
        rest: 0.19587780869892413,
        state: [
            &[
                0.023828361706894067,
                -0.19966525491780102,
                0.6034188133018982,
                1.1308891125437563,
                0.3765810559284057,
                0.0848766407284792,
                -0.6866794805233715,
            ],
            &[
                0.001098956137654393,
                -0.013079601489426579,
                0.021244721280964732,
                -2.8276993433204973,
                -0.1040577573639907,
                -0.21142799696662737,
                -0.6821327466150211,
            ],
            &[
                0.0,
                0.13354857884416116,
                -0.10981611925019341,
                0.020426848969935386,
                0.6913401081627626,
                -1.901892945340094,
                -0.07111389007756796,
            ],
        ],
        target: [
            &[
                0.02403324234718828,
                -0.2005192561439053,
                0.605473892914655,
                0.5772668080846232,
                0.36851278228162493,
                0.012257879121236031,
                -0.8212985060703138,
            ],
            &[
                0.0,
                0.0,
                0.0,
                -2.82569876011307,
                0.0,
                -0.4612199475340103,
                -0.6905503448914794,
            ],
            &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.014833551670635325],
        ],
        limits: [
            &[
                0.36482977291199364,
                7.311468084589329,
                0.11399617145926738,
                5.091858158579523,
                5.952255035886123,
                1.2351688342262506,
                2.7039521004107145,
            ],
            &[
                0.6550247036223912,
                4.104301314839878,
                0.10981611925019341,
                0.5966106301816949,
                0.6913401081627626,
                1.901892945340094,
                0.4461623338923821,
            ],
            &[
                12.317036286114448,
                0.6817953484941935,
                22.683774609287447,
                0.1042836302162898,
                7.62029051076882,
                14.734398571443974,
                0.28732370849338384,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 13952,
        duration: 44.30075115078264,
        rest: 2.5435175743467795,
        state: [
            &[
                -6.455532802788712,
                0.1412623126754129,
                -0.16279908155552025,
                -6.72560764563889,
                -2.847397182968364,
                0.07631481313303556,
                -5.678771924636967,
            ],
            &[
                2.10126585246819,
                -0.07891799734298877,
                0.03482478266402615,
                0.6120302517120872,
                0.8736266449677059,
                -0.01944897505572293,
                1.743263522992343,
            ],
            &[
                0.340058188716032,
                0.0,
                0.0,
                -0.27221320383098346,
                0.25426247232462734,
                0.0,
                0.5830608436684726,
            ],
        ],
        target: [
            &[
                -0.010927154405564351,
                -0.008536191700815161,
                -0.05209725356764579,
                -6.033626137887036,
                -0.029972479974424596,
                0.02719508490218059,
                0.012616625990395139,
            ],
            &[
                2.9654669801214806,
                0.0,
                0.10860619174822515,
                0.0,
                1.2297380386270658,
                0.0,
                2.4847762743844473,
            ],
            &[
                0.0,
                0.0,
                -0.08381180145817357,
                0.0,
                0.006378633964928315,
                0.0,
                0.0,
            ],
        ],
        limits: [
            &[
                9.134625278416712,
                0.6500774583627656,
                0.8835236513173435,
                8.231270093304042,
                1.9932298624718385,
                2.273343270507733,
                5.195526179083504,
            ],
            &[
                0.340058188716032,
                1.1918495724377551,
                0.12375094957348487,
                0.27221320383098346,
                0.25426247232462734,
                0.8013829845955899,
                2.5379806483213825,
            ],
            &[
                77.83490301379591,
                0.18948159057445413,
                98.96751214331606,
                0.4611146239810365,
                0.10571980733529505,
                68.91891416833568,
                0.22923405348131598,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    Case {
        id: 17217,
        duration: 69.98044112939256,
        rest: 0.14203061833939046,
        state: [
            &[
                0.32916842142940106,
                0.027052962531033842,
                -6.060543348764121,
                -4.47270605280956,
            ],
            &[
                -1.9600960242203376,
                0.011144953452213002,
                0.028965016652143814,
                3.2256406863409732,
            ],
            &[
                -0.07551655556214933,
                -0.10892486507799282,
                1.8517979201013606,
                0.01684975955662793,
            ],
        ],
        target: [
            &[
                0.05007018260560924,
                0.027651757168998727,
                -6.038228658053884,
                -4.01445300989248,
            ],
            &[
                -1.9696156562099247,
                0.0,
                0.255572908281206,
                3.226837277225322,
            ],
            &[-0.058533864000764046, 0.0, 0.0, 0.0],
        ],
        limits: [
            &[
                2.9423425715977563,
                3.1506728825503236,
                0.2781270167502673,
                3.524730171260763,
            ],
            &[
                0.1610506002402817,
                0.10892486507799282,
                1.8517979201013606,
                0.5338136851516311,
            ],
            &[
                0.11957063737344946,
                1.3714071689880674,
                47.098464270393166,
                0.11863469830405053,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 18420,
        duration: 13.534556827056752,
        rest: 0.0010085265444921276,
        state: [
            &[
                -0.0290460496569854,
                1.1342156218432826,
                -0.3183926735066903,
                0.014826231624792685,
                0.07932429118507568,
                -0.441747460108849,
            ],
            &[
                -0.15254609837959615,
                -5.057534470594823,
                0.5573994430945937,
                -1.286374764232106,
                0.05489662107954123,
                0.013187970506413682,
            ],
            &[
                -0.00011102585657521424,
                -0.006211550671775479,
                0.003765736093308991,
                -1.3063237438552318,
                0.2835836488025029,
                -0.10213968821225253,
            ],
        ],
        target: [
            &[
                -0.029199896484099163,
                1.1291149619740297,
                -0.3178305200957032,
                0.013528224562285661,
                0.07937979988974696,
                -0.4417342116559316,
            ],
            &[
                -0.15254615436585764,
                -5.057537602851691,
                0.5574013420169985,
                -1.287691092579177,
                0.05518158341182557,
                0.013084897596720584,
            ],
            &[
                0.0,
                0.0,
                0.0,
                -1.3040752669871447,
                0.28023451432600005,
                -0.10226328017061115,
            ],
        ],
        limits: [
            &[
                0.20809169973925562,
                5.729374144751025,
                3.8975594665697884,
                2.5474871176438243,
                0.13490223964197692,
                0.10293185950261305,
            ],
            &[
                7.4131088316740605,
                1.9836747403064041,
                0.8092392914213316,
                3.224446163886129,
                0.2835836488025029,
                4.419088925076555,
            ],
            &[
                0.11008719322467042,
                6.159035382562433,
                3.7338988387446976,
                2.2294672166768645,
                5.3962506137673465,
                0.12254705543853972,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
];

/// The replans still off: the campaign's (seed 1, 20,000 cases) and the property's.
const OPEN: &[Case] = &[
    Case {
        id: 6571,
        duration: 23.974505973908187,
        rest: 0.06314558948235671,
        state: [
            &[
                0.21379806800863252,
                -0.020495290931454885,
                -1.4245644231198433,
                -1.623519486854511,
                -0.1972977312705637,
                0.025618421420102712,
            ],
            &[
                -1.9368672732172902,
                -0.34631397147686405,
                -1.5966723273885524,
                -0.10051552381960233,
                -0.004217812563052082,
                0.001959958206362772,
            ],
            &[
                -0.1519217617849645,
                -0.023570917613175646,
                -0.038647800154594236,
                0.03888003989319316,
                0.0,
                -0.06207743794713905,
            ],
        ],
        target: [
            &[
                0.09125721131193835,
                -0.0423948194273413,
                -1.5254568791543568,
                -1.6297820852766078,
                -0.19749293955561245,
                0.02565967566059714,
            ],
            &[
                -1.9432938368242376,
                -0.34705817122052607,
                -1.5987606867388904,
                -0.09772789792195073,
                0.0,
                0.0,
            ],
            &[
                -0.05162574357938652,
                0.0,
                -0.027496466371600706,
                0.04941198241600564,
                0.0,
                0.0,
            ],
        ],
        limits: [
            &[
                3.1165980054228974,
                0.49812007967923855,
                6.551827246824465,
                0.17647845861973882,
                0.4000507759921357,
                6.216938462856055,
            ],
            &[
                0.17927617646564556,
                0.22770589292600824,
                7.362495871069049,
                0.4839333065214379,
                0.24251147611577506,
                0.6219737967961579,
            ],
            &[
                1.588329747616143,
                0.37327892266746293,
                0.17659719189270703,
                0.16678825249950935,
                14.845939976059345,
                0.9830843049534768,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
    // The property's (seed 5, 3000 cases): DOF 0's step-2 profile ends 3.2e-14 off its
    // target, and its one-ramp rest from this state misses it by that much.
    Case {
        id: 0,
        duration: 41.04515592692244,
        rest: 0.017717692017114928,
        state: [
            &[-9.269793188604325e-8, 0.0, 0.17694750840776408],
            &[1.569583052152268e-5, 0.0, -9.986598419568624],
            &[-0.001771769201711404, 0.0, -0.05177176920171145],
        ],
        target: [&[0.0, 0.0, 0.0], &[0.0, 0.0, -9.9875], &[0.0, 0.0, -0.05]],
        limits: [&[10.0, 10.0, 10.0], &[1.0, 1.0, 1.0], &[0.1, 0.1, 0.1]],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    },
    Case {
        id: 25632,
        duration: 52.09558304809661,
        rest: 0.03806112401014872,
        state: [
            &[-0.05660150329687301, 4.58134592017153, 8.391367521182191e-5],
            &[
                0.2536220246269105,
                0.14807862602523197,
                -7.528844786799938e-5,
            ],
            &[
                0.31661870722201374,
                0.07807632819068018,
                0.0039561862570344775,
            ],
        ],
        target: [
            &[
                -0.04671988265314113,
                4.587037456467712,
                8.295848756961463e-5,
            ],
            &[0.2649960558409358, 0.15096712295101916, 0.0],
            &[-0.041246060127112946, 0.07370568040249328, 0.0],
        ],
        limits: [
            &[1.0219020432492474, 0.44794079218742666, 3.878407478068048],
            &[0.31661870722201374, 0.5278700217548534, 0.20459683759340283],
            &[94.60772081536686, 0.11483233619220769, 0.1039429696290667],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Phase,
    },
];

/// A DOF beyond its velocity limit only by its braking velocity that runs onto its target
/// unbraked in 1.21 s (braked first: 23.37 s), synchronized to a DOF of 21.67 s: without
/// its brake it takes no duration from |a0|/J = 4.54 s on, so it is planned braked, and
/// the motion lasts its braked 23.37 s (the `replan_slow` set's input 14 at 7 DOFs; the
/// unbraked plan failed its pass at the cost of ten calculations). Alone, and in
/// `min_durations`, it takes 1.21 s.
#[test]
fn unbraked_dof_stretched_beyond_its_horizon() {
    let mut input = Input::<7>::new(
        [
            4.178604147190023,
            3.2274009786487317,
            1.96968887651605,
            4.875843296744256,
            0.5514392992718805,
            0.16427847259549508,
            0.6947365092146796,
        ],
        [
            2.9230483939585072,
            1.9015355183222447,
            0.27231172401247405,
            2.9048997451312792,
            0.10897770100803476,
            0.1472621099794026,
            0.15323791411189777,
        ],
        [
            6.936021601300142,
            0.2125744028580247,
            0.7346656725968513,
            0.6379296322171959,
            0.9575120549752885,
            0.5663430257569727,
            3.6482266132640495,
        ],
    );
    input.current_position = [
        -1.7703637428659582,
        -2.1289246094743146,
        1.9743070436627823,
        -0.4614015676149208,
        0.0019200185795657798,
        -0.3826093649583693,
        0.2565555892215082,
    ];
    input.current_velocity = [
        1.6981050361238514,
        1.1403343924667586,
        -1.020482995987885,
        4.636481799283107,
        0.03966535374692677,
        -0.12158512748132577,
        -1.6962197114827486,
    ];
    input.current_acceleration = [
        2.9230483939585072,
        0.9652782855874997,
        0.27231172401247405,
        0.058644162367121666,
        -0.10897770100803476,
        0.1472621099794026,
        0.10209101220899323,
    ];
    input.target_position = [
        -0.7649759818467311,
        0.026622521527939643,
        0.06062788997885024,
        -0.035009747758948696,
        0.009197471033223662,
        -0.43321684934396393,
        -3.5062397847122173,
    ];
    input.target_velocity = [
        2.625008436017509,
        2.4571095353535,
        0.0,
        4.639177345630271,
        0.0,
        0.0,
        0.4775669194842729,
    ];
    input.target_acceleration = [
        0.6414089564430903,
        1.129288713202992,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.03693966261082978,
    ];
    let otg = Otg::<7>::new(0.001);
    let traj = otg.calculate(&input).expect("a trajectory");
    check_trajectory(&input, &traj).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        (traj.duration() - 23.372400134240724).abs() <= 1e-9 * 23.4,
        "{}",
        traj.duration()
    );
    let mins = otg.min_durations(&input).expect("minimum durations");
    assert!((mins[1] - 1.2128824284190332).abs() <= 1e-9, "{mins:?}");
    let mut alone = Input::<1>::new(
        [input.max_velocity[1]],
        [input.max_acceleration[1]],
        [input.max_jerk[1]],
    );
    alone.current_position = [input.current_position[1]];
    alone.current_velocity = [input.current_velocity[1]];
    alone.current_acceleration = [input.current_acceleration[1]];
    alone.target_position = [input.target_position[1]];
    alone.target_velocity = [input.target_velocity[1]];
    alone.target_acceleration = [input.target_acceleration[1]];
    let one = Otg::<1>::new(0.001)
        .calculate(&alone)
        .expect("a trajectory");
    check_trajectory(&alone, &one).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        (one.duration() - 1.2128824284190332).abs() <= 1e-9,
        "{}",
        one.duration()
    );
}

/// A DOF beyond its velocity limit only by its braking velocity whose durations without
/// the brake end at its last extremal, 0.9795602052261327 s: the original trajectory was
/// synchronized to that end (campaign seed 4, case 85368321, at 7.0978 s of 8.0774 s),
/// and the replanned time, the longest minimum, lies 3e-15 above it, where step 2's quick
/// stages find no profile. It took the extremal profile only planned with its brake (in
/// `Plan::profile_of`); unbraked it was braked again, to 33.19 s.
#[test]
fn unbraked_dof_at_its_last_extremal() {
    let c = Case {
        id: 85368321,
        duration: 8.07735730586262,
        rest: 0.9795602052261341,
        state: [
            &[-0.5644676359602037, -2.46090605073864, 2.0362791897361485],
            &[0.4571684361325933, 2.2350257391821007, -1.8725665164342895],
            &[0.1587009483349846, 0.6285515810905673, -0.619455175854255],
        ],
        target: [
            &[
                -0.05127124247675405,
                0.014486103126876692,
                0.019963804331159043,
            ],
            &[0.5503239607974634, 2.8168682022936116, -2.002455534153865],
            &[-0.08162210420697384, 0.6071183836937548, 0.0],
        ],
        limits: [
            &[0.5642880151746493, 3.261668723837287, 3.286370637992013],
            &[0.15870094833498458, 4.100468743549182, 0.619455175854255],
            &[0.4635126655944585, 0.12481309151192593, 3.775643311680639],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    };
    let misses = misses(&[c]);
    assert!(misses.is_empty(), "{misses:#?}");
}

/// Six DOFs replanned 7.2e-6 s before the end of a 42.66 s motion (campaign seed 4, case
/// 18153762): each DOF's state carries the rounding of the time it was evaluated at (an
/// ulp of 42.66 s is 7e-15 s), so that their own minima from there spread over 1e-14 s,
/// 1.4e-9 of the rest, beyond `tolerance::NEAR_DURATION`; DOF 4, onto a moving target,
/// found no profile 9e-15 s above its minimum (`NoProfile`). Now it arrives that much
/// early (`tolerance::near_below`: 1e-9 of the cycle time).
#[test]
fn minima_spread_over_a_rounding_of_the_original_time() {
    let c = Case {
        id: 18153762,
        duration: 42.65750568581364,
        rest: 42.65750568581364 - 42.65749844127661,
        state: [
            &[
                -0.060609828985033226,
                0.00028318594132119057,
                0.6432123441965888,
                0.09530142343827376,
                0.07329938903928428,
                -0.7013924329547254,
            ],
            &[
                -2.390886261012699e-10,
                -2.196442623419433e-9,
                1.5119370910291448,
                -1.915232500484285,
                -0.7100605756757201,
                -4.427806422382363e-10,
            ],
            &[
                6.600521893016648e-5,
                0.0006063721163145852,
                4.012309843006769e-6,
                0.5702890429633918,
                -0.060101729658036264,
                0.00012223849252425355,
            ],
        ],
        target: [
            &[
                -0.0606098289850338,
                0.0002831859413158865,
                0.6432232974808268,
                0.09528754848046692,
                0.07329424497758175,
                -0.7013924329547265,
            ],
            &[
                0.0,
                0.0,
                1.5119370910436785,
                -1.915228369000005,
                -0.7100610099151473,
                0.0,
            ],
            &[0.0, 0.0, 0.0, 0.5702901997168949, -0.0597787888328075, 0.0],
        ],
        limits: [
            &[
                0.11285090027177032,
                0.31636283063820114,
                3.537238779957088,
                3.4094250605175973,
                5.599310125336314,
                0.8496778552470396,
            ],
            &[
                2.161421487782685,
                0.12269751126260975,
                0.564476646048274,
                0.6048054699733335,
                0.15643347787868767,
                0.2994994412042308,
            ],
            &[
                9.111033421083487,
                83.70060285740851,
                0.5538393727865782,
                0.15967252264984044,
                44.57715161897099,
                16.87319592278198,
            ],
        ],
        min_velocity: None,
        min_acceleration: None,
        sync: Synchronization::Time,
    };
    let misses = misses(&[c]);
    assert!(misses.is_empty(), "{misses:#?}");
}
