//! The error type of the crate.

use core::fmt;

/// Why an input was rejected. A variant about one degree of freedom names it (`dof`,
/// counted from 0) and, where it applies, the input field (as spelled in
/// [`crate::Input`]); [`Error::InvalidCycleTime`] and [`Error::InvalidMinimumDuration`]
/// concern the whole motion and name no DOF.
///
/// On a rejected input (every error but [`Error::NoProfile`], [`Error::BeyondPrecision`]
/// and [`Error::PositionLimits`]) the generator's state is untouched: the next valid input
/// continues from the trajectory it had.
/// [`Error::NoProfile`], a failure of the solver after validation, is returned by the
/// calculations; [`crate::Otg::step`] never returns it but falls back to its safety layer
/// (see [`crate::Fallback`]).
///
/// ```
/// use otg::{Error, Input, Otg};
///
/// let otg = Otg::<2>::new(0.001);
/// let mut input = Input::<2>::new([1.0; 2], [1.0; 2], [1.0; 2]);
/// input.max_jerk[1] = 0.0;
/// let e = otg.calculate(&input).err();
/// assert_eq!(e, Some(Error::NonPositiveLimit { dof: 1, field: "max_jerk" }));
/// assert_eq!(e.map(|e| e.to_string()).as_deref(), Some("dof 1: max_jerk must be positive"));
/// input.max_jerk[1] = 1.0;
/// input.minimum_duration = Some(-1.0);
/// assert_eq!(otg.calculate(&input).err(), Some(Error::InvalidMinimumDuration));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Error {
    /// A number is NaN or infinite.
    NonFinite {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        #[cfg_attr(feature = "serde", serde(deserialize_with = "field_name"))]
        field: FieldName,
    },
    /// A limit is infinite where it may not be. `max_jerk` may be infinite (the second
    /// order: acceleration-limited), and with it `max_acceleration` (the first order:
    /// velocity-limited; `min_acceleration` then absent or −∞); `field` names the limit
    /// infinite without the one it needs (`max_acceleration` with a finite `max_jerk`,
    /// `min_acceleration` with a finite `max_acceleration` and an infinite `max_jerk`), or
    /// `max_acceleration` where it is infinite and `min_acceleration` finite. (With a
    /// finite `max_jerk`, an infinite `min_acceleration` is [`Error::NonFinite`].)
    InfiniteLimit {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        #[cfg_attr(feature = "serde", serde(deserialize_with = "field_name"))]
        field: FieldName,
    },
    /// The control cycle time is not between [`crate::MIN_CYCLE_TIME`] and
    /// [`crate::MAX_CYCLE_TIME`] (1e-12 and 1e12 s; in f32 1e-6 and 1e3 s, see
    /// [`crate::Float::MIN_CYCLE_TIME`]), or is NaN; reported by the calls that
    /// use it (see [`crate::Otg::new`]).
    InvalidCycleTime,
    /// A maximum limit (`max_velocity`, `max_acceleration`, `max_jerk`) is not positive.
    NonPositiveLimit {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        #[cfg_attr(feature = "serde", serde(deserialize_with = "field_name"))]
        field: FieldName,
    },
    /// A minimum limit (`min_velocity`, `min_acceleration`) is not negative.
    NonNegativeMinLimit {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        #[cfg_attr(feature = "serde", serde(deserialize_with = "field_name"))]
        field: FieldName,
    },
    /// A value lies outside the numerically supported range: magnitudes above
    /// [`crate::MAX_MAGNITUDE`] anywhere, or a limit below [`crate::MIN_LIMIT`] (1e12 and
    /// 1e-12; in f32 1e3 and 1e-3, see [`crate::Float::MAX_MAGNITUDE`]). Beyond it the
    /// solver's polynomial coefficients could overflow or lose the accuracy it guarantees.
    MagnitudeOutOfRange {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        #[cfg_attr(feature = "serde", serde(deserialize_with = "field_name"))]
        field: FieldName,
    },
    /// The target velocity or acceleration lies beyond its limit.
    TargetBeyondLimits {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        #[cfg_attr(feature = "serde", serde(deserialize_with = "field_name"))]
        field: FieldName,
    },
    /// The target state cannot be reached without crossing a limit: arriving with the target
    /// acceleration means arriving from a velocity beyond the velocity limit
    /// (|target_velocity − a·|a|/(2·max_jerk)| beyond the limit, `a` the target acceleration).
    TargetUnreachable {
        /// Degree of freedom.
        dof: usize,
    },
    /// A current or target position (`field`) lies outside `[min_position, max_position]`.
    PositionOutsideLimits {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        #[cfg_attr(feature = "serde", serde(deserialize_with = "field_name"))]
        field: FieldName,
    },
    /// `min_position` is not below `max_position`.
    InvalidPositionLimits {
        /// Degree of freedom.
        dof: usize,
    },
    /// No trajectory the solver builds stays inside the position limits: the time-optimal
    /// one leaves them on DOF `dof`, and so does every longer one searched (see
    /// [`crate::Otg::calculate`]), for example where even the hardest stop from the current
    /// velocity passes the limit.
    PositionLimits {
        /// Degree of freedom.
        dof: usize,
    },
    /// `minimum_duration` is not a finite number in [0, [`crate::MAX_MAGNITUDE`]].
    InvalidMinimumDuration,
    /// The motion lies outside what its precision resolves at its scale: its segments would end
    /// more than 1e-8 (in f32 2e-5) of the distance it covers off the target (a DOF stretched, by a slower DOF or
    /// `minimum_duration`, over some 1e8 of its own time unit carries the rounding of its
    /// velocity over that time). Returned by the calculations; [`crate::Otg::step`] falls
    /// back instead, as for [`Error::NoProfile`].
    BeyondPrecision {
        /// Degree of freedom.
        dof: usize,
    },
    /// The solver found no profile: a numerical failure that tests have not produced; please
    /// report the input. ([`crate::Otg::step`] falls back instead, see [`crate::Fallback`].)
    NoProfile {
        /// Degree of freedom.
        dof: usize,
    },
}

/// An input field's name. Spelled through this alias because serde's derive borrows every
/// field written `&str` from the input, which would tie a deserialized [`Error`] to
/// `'de: 'static`; `field_name` reads it back as the `'static` name instead.
type FieldName = &'static str;

/// Every input field an [`Error`] may name, as spelled in [`crate::Input`].
#[cfg(feature = "serde")]
const FIELDS: [&str; 13] = [
    "current_position",
    "current_velocity",
    "current_acceleration",
    "target_position",
    "target_velocity",
    "target_acceleration",
    "max_velocity",
    "max_acceleration",
    "max_jerk",
    "min_velocity",
    "min_acceleration",
    "min_position",
    "max_position",
];

/// A field name read back as the `'static` name it spells (no allocation); an unknown name
/// is an error.
#[cfg(feature = "serde")]
fn field_name<'de, D: serde::Deserializer<'de>>(d: D) -> Result<&'static str, D::Error> {
    struct Name;
    impl serde::de::Visitor<'_> for Name {
        type Value = &'static str;
        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str("the name of an input field")
        }
        fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<&'static str, E> {
            FIELDS
                .iter()
                .find(|&&f| f == v)
                .copied()
                .ok_or_else(|| E::unknown_variant(v, &FIELDS))
        }
    }
    d.deserialize_str(Name)
}

/// The accepted ranges of both precisions (an error does not know which precision raised it).
use crate::double::solver::tolerance::{CYCLE_RANGE as CYCLES, RANGE};

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NonFinite { dof, field } => write!(f, "dof {dof}: {field} is not finite"),
            Error::InfiniteLimit { dof, field } => write!(
                f,
                "dof {dof}: {field} is infinite without its pair (max_jerk may be infinite, \
                 and with it both acceleration limits)"
            ),
            Error::InvalidCycleTime => write!(
                f,
                "cycle time must lie in [{:e}, {:e}] s (f64), [{:e}, {:e}] s (f32)",
                CYCLES.0, CYCLES.1, CYCLES.2, CYCLES.3
            ),
            Error::NonPositiveLimit { dof, field } => {
                write!(f, "dof {dof}: {field} must be positive")
            }
            Error::NonNegativeMinLimit { dof, field } => {
                write!(f, "dof {dof}: {field} must be negative")
            }
            Error::MagnitudeOutOfRange { dof, field } => write!(
                f,
                "dof {dof}: {field} is outside the supported range (|x| <= {:e}, limits >= {:e} in f64; |x| <= {:e}, limits >= {:e} in f32)",
                RANGE.0, RANGE.1, RANGE.2, RANGE.3
            ),
            Error::TargetBeyondLimits { dof, field } => {
                write!(f, "dof {dof}: {field} lies beyond its limit")
            }
            Error::TargetUnreachable { dof } => write!(
                f,
                "dof {dof}: the target acceleration cannot be reached without crossing the velocity limit"
            ),
            Error::PositionOutsideLimits { dof, field } => {
                write!(f, "dof {dof}: {field} lies outside the position limits")
            }
            Error::InvalidPositionLimits { dof } => {
                write!(f, "dof {dof}: min_position must be below max_position")
            }
            Error::PositionLimits { dof } => write!(
                f,
                "dof {dof}: no trajectory found that stays inside the position limits"
            ),
            Error::InvalidMinimumDuration => write!(
                f,
                "minimum_duration must be finite, non-negative and at most {:e} (f64), {:e} (f32)",
                RANGE.0, RANGE.2
            ),
            Error::BeyondPrecision { dof } => write!(
                f,
                "dof {dof}: the motion is too long for its scale: its segments would end more than 1e-8 (f64) or 2e-5 (f32) of its travel off the target"
            ),
            Error::NoProfile { dof } => {
                write!(f, "dof {dof}: no profile found (numerical failure)")
            }
        }
    }
}

impl core::error::Error for Error {}
