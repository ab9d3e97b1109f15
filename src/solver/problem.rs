//! One DOF's problem: its limits, its state and target in real units ([`DofProblem`]),
//! the units that normalize it ([`Units`]), and the problem in those units in one
//! orientation ([`Oriented`]), the frame steps 1 and 2 solve in.
//!
//! Normalized, the jerk limit and the acceleration scale of the motion are 1, so the
//! solver's equations have coefficients of order one whatever the user's units. An
//! orientation is "up" as given, or "down" with every sign mirrored (the limits
//! swapped), so that one piece of code treats both directions.

use super::R;
use super::math::{abs, cbrt, sqrt_pos};
use super::tolerance;
use crate::float::sealed::Elementary as _;

/// Limits of one DOF in the form the checks use.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Limits {
    pub vmax: R,
    pub vmin: R,
    pub amax: R,
    pub amin: R,
}

/// One DOF's problem in real units, inside the limits.
#[derive(Clone, Copy, Debug)]
pub(crate) struct DofProblem {
    pub p0: R,
    pub v0: R,
    pub a0: R,
    pub pf: R,
    pub vf: R,
    pub af: R,
    pub limits: Limits,
    pub jmax: R,
}

/// The problem in normalized units and one orientation (J = 1).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Oriented {
    pub up: bool,
    pub v0: R,
    pub a0: R,
    pub d: R,
    pub vf: R,
    pub af: R,
    /// vf − v0, taken in real units, where it is exact wherever the two are close
    /// (Sterbenz): normalized apart, each carries an ulp of |v|, which in states fast
    /// against their lobes (|v| ~ 1e8 A²/J) is a fair part of the difference itself.
    pub dv: R,
    pub vmax: R,
    pub vmin: R,
    pub amax: R,
    pub amin: R,
    /// The larger |position| of start and target.
    pub p_abs: R,
}

/// Normalization of a DOF problem: time, velocity and position units.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Units {
    pub a: R,
    pub t: R,
    pub v: R,
    pub p: R,
}

impl DofProblem {
    /// Whether the DOF is under velocity control (`ControlInterface::Velocity`, solved by
    /// `velocity`, not steps 1 and 2): validation marks it by infinite velocity limits,
    /// which it never lets a position DOF have (no field: the problem is copied often).
    #[allow(clippy::float_cmp)] // exact: the mark
    #[inline(always)]
    pub(crate) fn velocity(&self) -> bool {
        self.limits.vmax == R::INFINITY
    }

    /// Whether the DOF is of a lower order (`max_jerk = ∞`, solved by `lower`, not steps 1
    /// and 2): the jerk limit is its mark.
    #[allow(clippy::float_cmp)] // exact: the mark
    #[inline(always)]
    pub(crate) fn lower(&self) -> bool {
        self.jmax == R::INFINITY
    }

    /// The acceleration unit is the largest acceleration the motion can use: the limit,
    /// unless the velocity range caps it lower (a triangle that sweeps the whole range peaks
    /// at sqrt(J·(vmax − vmin))), but no lower than the accelerations of the state and the
    /// target. With the limit alone, a motion whose accelerations are 1e-12 of it (vmax 1,
    /// J 1, amax 1e12) would be computed among terms of order 1 and lose every digit.
    pub(crate) fn units(&self) -> Units {
        let b = &self.limits;
        let reachable = sqrt_pos(self.jmax * (b.vmax - b.vmin));
        let a = b
            .amax
            .fmax(-b.amin)
            .fmin(reachable)
            .fmax(abs(self.a0))
            .fmax(abs(self.af));
        let t = a / self.jmax;
        let v = a * t;
        Units { a, t, v, p: v * t }
    }

    /// The problem with its limits lowered where they lie far beyond the motion. Where
    /// the motion's own acceleration scale, m = the largest of cbrt(J²·|d|),
    /// sqrt(J·|v0|), sqrt(J·|vf|), |a0| and |af|, lies more than
    /// [`tolerance::TINY_MOTION`] below its limits' (the unit of [`DofProblem::units`]),
    /// the acceleration limits are lowered to at most [`tolerance::TINY_MOTION_CAP`]·m and
    /// the velocity limits to the cap times m²/J. In the limits' units such a motion's
    /// extent is below 1e-18, and at 1e-102 the cubes of the solver's equations underflow
    /// (a displacement of 1e-103 with limits 1, 2, 10); with the limits lowered, the units
    /// they set keep it near 1e-10. No profile of the motion, time-optimal or stretched to
    /// a longer duration, comes near the lowered limits (its accelerations are a few m,
    /// its velocities a few m²/J), so the answer stays, and a profile inside the lowered
    /// limits is inside the true ones. A displacement below
    /// [`tolerance::TINY_MOTION_FLOOR`] counts as that large for m, so that every unit
    /// stays a normal number. `None` for every other problem; `u` are its units.
    #[must_use]
    #[inline(always)]
    pub(crate) fn capped_to_motion(&self, u: &Units) -> Option<Self> {
        let j = self.jmax;
        // m < a·ε with a the acceleration unit `u.a` (ε = 1/TINY_MOTION), compared in
        // powers, without roots: an ordinary motion pays a few products.
        let small = u.a * (1.0 / tolerance::TINY_MOTION);
        let d = abs(self.pf - self.p0);
        let tiny = abs(self.a0).fmax(abs(self.af)) < small
            && j * abs(self.v0).fmax(abs(self.vf)) < small * small
            && j * j * d < small * small * small;
        if !tiny {
            return None;
        }
        let cj = cbrt(j);
        let m = (cj * cj * cbrt(d.fmax(tolerance::TINY_MOTION_FLOOR)))
            .fmax(sqrt_pos(j * abs(self.v0)))
            .fmax(sqrt_pos(j * abs(self.vf)))
            .fmax(abs(self.a0))
            .fmax(abs(self.af));
        let cap = tolerance::TINY_MOTION_CAP;
        let (a_cap, v_cap) = (cap * m, cap * m * m / j);
        let mut capped = *self;
        let l = &mut capped.limits;
        (l.vmax, l.vmin) = (l.vmax.fmin(v_cap), l.vmin.fmax(-v_cap));
        (l.amax, l.amin) = (l.amax.fmin(a_cap), l.amin.fmax(-a_cap));
        Some(capped)
    }

    pub(crate) fn oriented(&self, u: &Units, up: bool) -> Oriented {
        let s = if up { 1.0 } else { -1.0 };
        let b = &self.limits;
        let (vmax, vmin, amax, amin) = if up {
            (b.vmax, b.vmin, b.amax, b.amin)
        } else {
            (-b.vmin, -b.vmax, -b.amin, -b.amax)
        };
        // Three divisions, then products (a division costs several multiplications).
        let (iv, ia, ip) = (1.0 / u.v, 1.0 / u.a, 1.0 / u.p);
        Oriented {
            up,
            v0: s * self.v0 * iv,
            a0: s * self.a0 * ia,
            d: s * (self.pf - self.p0) * ip,
            vf: s * self.vf * iv,
            af: s * self.af * ia,
            dv: s * (self.vf - self.v0) * iv,
            vmax: vmax * iv,
            vmin: vmin * iv,
            amax: amax * ia,
            amin: amin * ia,
            p_abs: abs(self.p0).fmax(abs(self.pf)) * ip,
        }
    }
}

impl Oriented {
    /// The problem run backward in time and mirrored in sign: the state (v0, a0) becomes
    /// (vf, −af), the target (vf, af) becomes (v0, −a0), the acceleration limits
    /// (amax, amin) become (−amin, −amax); the displacement and the velocity limits stay.
    /// A profile of one, its segments in reverse order, is a profile of the other with the
    /// same jerks: the step-1 pattern (+J, 0, −J, 0, −J, 0, +J) is its own reverse. So a
    /// family solved for a lobe held at the maximum solves the mirrored family too.
    pub(crate) fn reversed(&self) -> Self {
        Self {
            v0: self.vf,
            a0: -self.af,
            vf: self.v0,
            af: -self.a0,
            dv: -self.dv,
            amax: -self.amin,
            amin: -self.amax,
            ..*self
        }
    }
}
