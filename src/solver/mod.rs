//! The solver, one source for both precisions: compiled once with `R = f64` (`crate::double`)
//! and once with `R = f32` (`crate::single`). Every stage lives here; the public types it
//! fills are defined once, generic over [`crate::Float`], beside `lib.rs`.

pub(crate) use super::R;

pub(crate) mod brake;
pub(crate) mod fallback;
pub(crate) mod limits;
pub(crate) mod lower;
pub(crate) mod math;
pub(crate) mod otg;
pub(crate) mod problem;
pub(crate) mod profile;
pub(crate) mod queries;
pub(crate) mod roots;
pub(crate) mod step1;
pub(crate) mod step2;
pub(crate) mod sync;
pub(crate) mod tolerance;
pub(crate) mod validate;
pub(crate) mod velocity;

/// The public types in this precision (as the public names, so that the stages read the
/// same in both).
pub(crate) type DofState = crate::profile::DofState<R>;
pub(crate) type Extrema = crate::trajectory::Extrema<R>;
pub(crate) type Input<const N: usize> = crate::input::Input<N, R>;
pub(crate) type Otg<const N: usize> = crate::otg::Otg<N, R>;
pub(crate) type Output<const N: usize> = crate::output::Output<N, R>;
pub(crate) type Profile = crate::profile::Profile<R>;
pub(crate) type Segment = crate::profile::Segment<R>;
pub(crate) type Trajectory<const N: usize> = crate::trajectory::Trajectory<N, R>;

impl crate::float::sealed::Solve for R {
    #[inline]
    fn calculate_into<const N: usize>(
        otg: &Otg<N>,
        input: &Input<N>,
        out: &mut Trajectory<N>,
    ) -> Result<(), crate::Error> {
        otg::calculate_into(otg, input, out)
    }

    #[inline]
    fn min_durations<const N: usize>(input: &Input<N>) -> Result<[R; N], crate::Error> {
        otg::min_durations(input)
    }

    #[inline]
    fn step<const N: usize>(
        otg: &mut Otg<N>,
        input: &Input<N>,
        forced: Option<&[bool; N]>,
    ) -> Result<Output<N>, crate::Error> {
        otg::step(otg, input, forced)
    }

    #[inline]
    fn validate<const N: usize>(input: &Input<N>) -> Result<(), crate::Error> {
        validate::validate(input)
    }

    #[inline]
    fn at_time(profile: &Profile, t: R) -> DofState {
        profile::at_time(profile, t)
    }

    #[inline]
    fn extrema(profile: &Profile, total: R, q: crate::trajectory::Quantity) -> Extrema {
        queries::extrema(profile, total, q)
    }

    #[inline]
    fn first_time_at(profile: &Profile, total: R, x: R) -> Option<R> {
        queries::first_time_at(profile, total, x)
    }
}
