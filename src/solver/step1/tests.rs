//! Step 1's decisions against the exhaustive search, and its polish.

use super::super::Profile;
use super::super::R;
use super::super::problem::{Limits, Oriented};
use super::super::tolerance;
use super::decide::orientation_decides;
use super::polish::{Affine, polish, residual};
use super::select::Minimum;
use super::shape::{build, kind_of};
use super::*;
use crate::float::sealed::Elementary as _;

/// Uniform, symmetric and log-uniform draws from the unit tests' generator.
struct Rng(Box<dyn FnMut() -> R>);
impl Rng {
    fn next(&mut self) -> R {
        (self.0)()
    }
    fn sym(&mut self) -> R {
        2.0 * self.next() - 1.0
    }
    fn log(&mut self, lo: R, hi: R) -> R {
        (lo.ln() + (hi.ln() - lo.ln()) * self.next()).exp()
    }
}

/// Whether `pr` is a problem step 1 takes: the state inside the limits, and the target's
/// braking velocity within them.
fn takes(pr: &DofProblem) -> bool {
    let b = &pr.limits;
    let bf = pr.vf - pr.af * pr.af.abs() / (2.0 * pr.jmax);
    super::super::validate::state_inside(pr) && (b.vmin..=b.vmax).contains(&bf)
}

/// Step 1 with its decisions and exhaustively: (decided, exhaustive), asserted to have
/// the same duration to 1e-12.
fn decided_and_exhaustive(pr: &DofProblem) -> (Minimum, Minimum) {
    let u = pr.units();
    let (Some(fast), Some(full)) = (
        solve(pr, &u, true, None, false),
        solve(pr, &u, false, None, false),
    ) else {
        panic!("no profile for {pr:?}");
    };
    let rel = (fast.duration() - full.duration()).abs() / full.duration().fmax(1e-300);
    assert!(
        rel <= 1e-12,
        "{pr:?}: decided {} ({}) vs exhaustive {} ({})",
        fast.duration(),
        kind_of(fast.up, &fast.t),
        full.duration(),
        kind_of(full.up, &full.t)
    );
    (fast, full)
}

/// The polish takes a root pair of a quartic family that misses its target back onto
/// it, within its iteration cap: random `PosTrapNegTri` profiles (peak held at A, a
/// trough above zero) define their own targets, and their pairs, moved by 1e-6 of
/// their size, are polished back to them. (Few inputs need the polish: most root
/// pairs end on their target to its rounding floor already, `polish_floor`.)
#[test]
fn polish_restores_a_perturbed_root() {
    let mut rng = Rng(Box::new(super::super::math::xorshift(0x005e_ed0f_b01d)));
    for _ in 0..2000 {
        let (a0, af) = (rng.next(), 0.1 + 0.9 * rng.next());
        let (h1, a2) = (2.0 * rng.next(), af * rng.next());
        let fam = Affine {
            base: [1.0 - a0, 0.0, 1.0, 0.0, 0.0, 0.0, af],
            dx: [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            dy: [0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0],
        };
        let mut o = Oriented {
            up: true,
            v0: rng.sym(),
            a0,
            d: 0.0,
            vf: 0.0,
            af,
            dv: 0.0,
            vmax: 10.0,
            vmin: -10.0,
            amax: 1.0,
            amin: -1.0,
            p_abs: 0.0,
        };
        let (rv, rp, _, _) = residual(&o, &fam.at(h1, a2));
        (o.vf, o.d, o.dv) = (rv, rp, rv - o.v0);
        let (x, y) = polish(&o, &fam, h1 * (1.0 + 1e-6), a2 - 1e-6 * af);
        let (rv, rp, _, _) = residual(&o, &fam.at(x, y));
        let scale = 1.0 + o.d.abs() + o.vf.abs();
        assert!(
            rv.abs() + rp.abs() <= 1e-13 * scale,
            "{o:?} ({h1}, {a2}): polished to ({x}, {y}), residuals {rv:e}, {rp:e}"
        );
    }
}

/// The minimum's profile, built from its shape, is the candidate that was checked: the
/// same duration bit for bit, and an end within the tolerances (random in-limit
/// problems of Types III to V). With the checks deferred (`Best::defer`), the same
/// shape, its duration within rounding, and a build that passes the check.
#[test]
fn minimum_profile_is_the_checked_candidate() {
    let mut rng = Rng(Box::new(super::super::math::xorshift(0x0dd_ba11_cafe_f00d)));
    let mut built = 0;
    for _ in 0..5000 {
        let (vmax, amax, jmax) = (rng.log(0.1, 10.0), rng.log(0.1, 10.0), rng.log(0.1, 100.0));
        let pr = DofProblem {
            p0: rng.sym() * 10.0,
            v0: rng.sym() * vmax * 0.7,
            a0: rng.sym() * amax * 0.5,
            pf: rng.sym() * 10.0,
            vf: if rng.next() < 0.3 {
                0.0
            } else {
                rng.sym() * vmax * 0.7
            },
            af: if rng.next() < 0.5 {
                0.0
            } else {
                rng.sym() * amax * 0.3
            },
            limits: Limits {
                vmax,
                vmin: -vmax,
                amax,
                amin: -amax,
            },
            jmax,
        };
        let bf = pr.vf - pr.af * pr.af.abs() / (2.0 * jmax);
        if !super::super::validate::state_inside(&pr) || bf.abs() > vmax {
            continue;
        }
        let u = pr.units();
        let Some(m) = min_time(&pr, &u, true) else {
            panic!("no profile for {pr:?}");
        };
        if !(m.duration() > 0.0) {
            continue;
        }
        let prof = build(&pr, &u, m.up, &m.t);
        assert_eq!(prof.duration().to_bits(), m.duration().to_bits(), "{pr:?}");
        let err = prof.end_error(pr.pf, pr.vf, pr.af, &pr.limits);
        assert!(
            err.is_some_and(|e| e <= tolerance::LAST_RESORT),
            "{pr:?}: end error {err:?}"
        );
        // With the checks of the candidates valid by construction deferred: the same
        // profile, its duration to rounding, which passes the check when built.
        let Some(d) = min_time(&pr, &u, false) else {
            panic!("no deferred profile for {pr:?}");
        };
        assert_eq!((d.up, d.t), (m.up, m.t), "{pr:?}");
        assert!(
            (d.duration() - m.duration()).abs() <= 4.0 * R::EPSILON * m.duration(),
            "{pr:?}: {} against {}",
            d.duration(),
            m.duration()
        );
        let mut out = Profile::idle(0.0, 0.0, 0.0);
        assert!(d.profile(&pr, &mut out), "{pr:?}: the deferred check fails");
        built += 1;
    }
    assert!(built > 2000, "only {built} problems built");
}

/// Step 1's decisions lose nothing against the exhaustive search: where the orientation
/// is decided (`orientation_decides`), the exhaustive search finds nothing shorter in
/// the other one, and where `free_lobes` solves one trough sign on its monotone pieces
/// (`free_lobes_monotone`), it finds what the quartic and its polish find, to 1e-12. Random
/// in-limit problems over the whole state space (targets at rest and moving,
/// accelerations at zero, on a limit or anywhere), symmetric and directional limits.
/// `OTG_DECISION_CASES` sets the count (default 20,000).
#[test]
fn orientation_decision_is_exact() {
    let cases = std::env::var("OTG_DECISION_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000);
    let mut rng = Rng(Box::new(super::super::math::xorshift(
        0x0de0_c1de_5eed_0001,
    )));
    let (mut decided, mut away, mut tried) = (0, 0, 0);
    while tried < cases {
        let (vmax, amax, jmax) = (rng.log(0.1, 10.0), rng.log(0.1, 10.0), rng.log(0.1, 100.0));
        let directional = rng.next() < 0.33;
        let vmin = -vmax * if directional { rng.log(0.1, 10.0) } else { 1.0 };
        let amin = -amax * if directional { rng.log(0.1, 10.0) } else { 1.0 };
        // An acceleration anywhere in its range, at zero or on a limit.
        let acc = |rng: &mut Rng| match rng.next() {
            x if x < 0.15 => 0.0,
            x if x < 0.2 => amax,
            x if x < 0.25 => amin,
            _ => amin + (amax - amin) * rng.next(),
        };
        let (a0, af) = (acc(&mut rng), acc(&mut rng));
        let v0 = vmin + (vmax - vmin) * rng.next();
        let vf = if rng.next() < 0.2 {
            0.0
        } else {
            vmin + (vmax - vmin) * rng.next()
        };
        let pr = DofProblem {
            p0: rng.sym() * 10.0,
            v0,
            a0,
            pf: rng.sym() * 10.0 * rng.log(1e-3, 10.0),
            vf,
            af,
            limits: Limits {
                vmax,
                vmin,
                amax,
                amin,
            },
            jmax,
        };
        if !takes(&pr) {
            continue;
        }
        tried += 1;
        let u = pr.units();
        let (o, m) = (pr.oriented(&u, true), pr.oriented(&u, false));
        let (Some(up), _) = orientation_decides(&o, &m) else {
            continue;
        };
        let _ = decided_and_exhaustive(&pr);
        decided += 1;
        if up != (pr.pf >= pr.p0) {
            away += 1;
        }
    }
    // Decided often, and often away from the target's side (solved first otherwise).
    assert!(
        decided > cases / 2 && away > cases / 20,
        "the decision was exercised only {decided} times ({away} away from the target)"
    );
    println!("{decided} of {cases} decided, {away} away from the target");
}

/// Where the plateau decision ends the search, the exhaustive search finds nothing
/// shorter: random in-limit problems, forward at both ends (in either orientation),
/// symmetric and directional limits.
#[test]
fn plateau_decision_is_exact() {
    let mut rng = Rng(Box::new(super::super::math::xorshift(
        0x5eed_1234_abcd_ef01,
    )));
    let mut decided = 0;
    for _ in 0..20_000 {
        let (vmax, amax, jmax) = (rng.log(0.1, 10.0), rng.log(0.1, 10.0), rng.log(0.1, 100.0));
        let directional = rng.next() < 0.33;
        let vmin = -vmax * if directional { rng.log(0.1, 10.0) } else { 1.0 };
        let amin = -amax * if directional { rng.log(0.1, 10.0) } else { 1.0 };
        let s = if rng.next() < 0.5 { 1.0 } else { -1.0 };
        // Forward at both ends in orientation s (the decision's condition), sometimes
        // exactly on its boundary.
        let (up_a, dn_a, up_v) = if s > 0.0 {
            (amax, -amin, vmax)
        } else {
            (-amin, amax, -vmin)
        };
        // Half the starts brake a negative acceleration first, from a velocity that
        // stays forward (at least a0²/(2J)).
        let braking_start = rng.next() < 0.5;
        let mut draw = |range: R| {
            let x = rng.next() * range;
            if rng.next() < 0.1 { 0.0 } else { x }
        };
        let (a0, v0) = if !braking_start {
            (s * draw(up_a), s * draw(up_v))
        } else {
            let a = -s * draw(dn_a);
            (a, s * (a * a / (2.0 * jmax) + draw(up_v)))
        };
        let af = -s * draw(dn_a);
        let vf = s * draw(up_v);
        let pr = DofProblem {
            p0: rng.sym() * 10.0,
            v0,
            a0,
            pf: rng.sym() * 100.0,
            vf,
            af,
            limits: Limits {
                vmax,
                vmin,
                amax,
                amin,
            },
            jmax,
        };
        if !takes(&pr) {
            continue;
        }
        let (fast, full) = decided_and_exhaustive(&pr);
        if kind_of(fast.up, &fast.t) == kind_of(full.up, &full.t) {
            decided += 1;
        }
    }
    assert!(
        decided > 1000,
        "the decision was exercised only {decided} times"
    );
}
