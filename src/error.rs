//! The error type of the crate.

use core::fmt;

/// Why an input was rejected. Every variant names the degree of freedom (`dof`, counted
/// from 0) and, where it applies, the input field (as spelled in [`crate::Input`]).
///
/// On an error the generator's state is untouched: the next valid input continues from the
/// trajectory it had.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Error {
    /// A number is NaN or infinite.
    NonFinite {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        field: &'static str,
    },
    /// The control cycle time is not between [`crate::MIN_CYCLE_TIME`] and
    /// [`crate::MAX_CYCLE_TIME`] (1e-12 and 1e12 s), or is NaN; reported by the calls that
    /// use it (see [`crate::Otg::new`]).
    InvalidCycleTime,
    /// A maximum limit (`max_velocity`, `max_acceleration`, `max_jerk`) is not positive.
    NonPositiveLimit {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        field: &'static str,
    },
    /// A minimum limit (`min_velocity`, `min_acceleration`) is not negative.
    NonNegativeMinLimit {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        field: &'static str,
    },
    /// A value lies outside the numerically supported range: magnitudes above
    /// [`crate::MAX_MAGNITUDE`] anywhere, or a limit below [`crate::MIN_LIMIT`]. Beyond it the
    /// solver's polynomial coefficients could overflow or lose the accuracy it guarantees.
    MagnitudeOutOfRange {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        field: &'static str,
    },
    /// The target velocity or acceleration lies beyond its limit.
    TargetBeyondLimits {
        /// Degree of freedom.
        dof: usize,
        /// Input field.
        field: &'static str,
    },
    /// The target state cannot be reached without crossing a limit: arriving with the target
    /// acceleration means arriving from a velocity beyond the velocity limit
    /// (|target_velocity − a·|a|/(2·max_jerk)| beyond the limit, `a` the target acceleration).
    TargetUnreachable {
        /// Degree of freedom.
        dof: usize,
    },
    /// `minimum_duration` is not a finite number in [0, [`crate::MAX_MAGNITUDE`]].
    InvalidMinimumDuration,
    /// The solver found no profile: a numerical failure that tests have not produced; please
    /// report the input.
    NoProfile {
        /// Degree of freedom.
        dof: usize,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NonFinite { dof, field } => write!(f, "dof {dof}: {field} is not finite"),
            Error::InvalidCycleTime => write!(
                f,
                "cycle time must lie in [{:e}, {:e}] s",
                crate::tolerance::MIN_CYCLE_TIME,
                crate::tolerance::MAX_CYCLE_TIME
            ),
            Error::NonPositiveLimit { dof, field } => {
                write!(f, "dof {dof}: {field} must be positive")
            }
            Error::NonNegativeMinLimit { dof, field } => {
                write!(f, "dof {dof}: {field} must be negative")
            }
            Error::MagnitudeOutOfRange { dof, field } => write!(
                f,
                "dof {dof}: {field} is outside the supported range (|x| <= {:e}, limits >= {:e})",
                crate::tolerance::MAX_MAGNITUDE,
                crate::tolerance::MIN_LIMIT
            ),
            Error::TargetBeyondLimits { dof, field } => {
                write!(f, "dof {dof}: {field} lies beyond its limit")
            }
            Error::TargetUnreachable { dof } => write!(
                f,
                "dof {dof}: the target acceleration cannot be reached without crossing the velocity limit"
            ),
            Error::InvalidMinimumDuration => write!(
                f,
                "minimum_duration must be finite, non-negative and at most {:e}",
                crate::tolerance::MAX_MAGNITUDE
            ),
            Error::NoProfile { dof } => {
                write!(f, "dof {dof}: no profile found (numerical failure)")
            }
        }
    }
}

impl core::error::Error for Error {}
