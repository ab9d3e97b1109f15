//! Building inputs: one DOF's limits and problem, inputs made of them, and the library's
//! formulas for the braking and arrival velocities and the validity of states.

use otg::Input;

/// Limits of one DOF, in the form the tests use (`vmin`, `amin` negative).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    pub vmax: f64,
    pub vmin: f64,
    pub amax: f64,
    pub amin: f64,
    pub jmax: f64,
}

impl Limits {
    /// Symmetric limits.
    pub fn symmetric(vmax: f64, amax: f64, jmax: f64) -> Self {
        Self {
            vmax,
            vmin: -vmax,
            amax,
            amin: -amax,
            jmax,
        }
    }

    /// Whether the minimum limits differ from the negated maximum limits.
    pub fn directional(&self) -> bool {
        self.vmin != -self.vmax || self.amin != -self.amax
    }

    /// The limits of DOF `i` of `input`.
    pub fn of<const N: usize>(input: &Input<N>, i: usize) -> Self {
        let vmax = input.max_velocity[i];
        let amax = input.max_acceleration[i];
        Self {
            vmax,
            vmin: input.min_velocity.map_or(-vmax, |m| m[i]),
            amax,
            amin: input.min_acceleration.map_or(-amax, |m| m[i]),
            jmax: input.max_jerk[i],
        }
    }
}

/// One DOF's problem: current state, target state and limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dof {
    pub p0: f64,
    pub v0: f64,
    pub a0: f64,
    pub pf: f64,
    pub vf: f64,
    pub af: f64,
    pub lim: Limits,
}

impl Dof {
    /// The DOF `i` of `input`.
    pub fn of<const N: usize>(input: &Input<N>, i: usize) -> Self {
        Self {
            p0: input.current_position[i],
            v0: input.current_velocity[i],
            a0: input.current_acceleration[i],
            pf: input.target_position[i],
            vf: input.target_velocity[i],
            af: input.target_acceleration[i],
            lim: Limits::of(input, i),
        }
    }
}

/// The input made of the DOFs `dofs`. `min_velocity` / `min_acceleration` are `None` when
/// every DOF's limits are symmetric (so both code paths are exercised).
pub fn input_of<const N: usize>(dofs: &[Dof; N]) -> Input<N> {
    let mut input = Input::new(
        dofs.map(|d| d.lim.vmax),
        dofs.map(|d| d.lim.amax),
        dofs.map(|d| d.lim.jmax),
    );
    input.current_position = dofs.map(|d| d.p0);
    input.current_velocity = dofs.map(|d| d.v0);
    input.current_acceleration = dofs.map(|d| d.a0);
    input.target_position = dofs.map(|d| d.pf);
    input.target_velocity = dofs.map(|d| d.vf);
    input.target_acceleration = dofs.map(|d| d.af);
    if dofs.iter().any(|d| d.lim.directional()) {
        input.min_velocity = Some(dofs.map(|d| d.lim.vmin));
        input.min_acceleration = Some(dofs.map(|d| d.lim.amin));
    }
    input
}

/// A one-DOF input.
#[allow(clippy::too_many_arguments)]
pub fn input1(p0: f64, v0: f64, a0: f64, pf: f64, vf: f64, af: f64, lim: Limits) -> Input<1> {
    input_of(&[Dof {
        p0,
        v0,
        a0,
        pf,
        vf,
        af,
        lim,
    }])
}

/// Braking velocity of a current state, with the library's formula.
pub fn braking_velocity(v: f64, a: f64, j: f64) -> f64 {
    v + a * a.abs() / (2.0 * j)
}

/// The velocity a target state (v, a) is reached from, with the library's formula.
pub fn arrival_velocity(v: f64, a: f64, j: f64) -> f64 {
    v - a * a.abs() / (2.0 * j)
}

/// Whether (v, a) is a current state inside the limits, exactly (no tolerance).
pub fn current_inside(v: f64, a: f64, l: &Limits) -> bool {
    let b = braking_velocity(v, a, l.jmax);
    (l.vmin..=l.vmax).contains(&v)
        && (l.amin..=l.amax).contains(&a)
        && (l.vmin..=l.vmax).contains(&b)
}

/// Whether (v, a) is a valid target state, exactly as the library checks it.
pub fn target_valid(v: f64, a: f64, l: &Limits) -> bool {
    let b = arrival_velocity(v, a, l.jmax);
    (l.vmin..=l.vmax).contains(&v)
        && (l.amin..=l.amax).contains(&a)
        && (l.vmin..=l.vmax).contains(&b)
}

/// Kröger's example of a state beyond its limits (ICRA 2012, eq. 13; the paper's Fig. 3):
/// one DOF in mm, from (−100, −270, −450) to (300, −100, 0), limits 300, 300, 900.
pub fn paper_input() -> Input<1> {
    let mut input = Input::<1>::new([300.0], [300.0], [900.0]);
    input.current_position = [-100.0];
    input.current_velocity = [-270.0];
    input.current_acceleration = [-450.0];
    input.target_position = [300.0];
    input.target_velocity = [-100.0];
    input
}
