//! What the caller gives each cycle: the current state, the target state and the limits.

/// How the degrees of freedom are coordinated in time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum Synchronization {
    /// Every degree of freedom moves on its own minimum time; each reaches its target when
    /// its own profile ends.
    #[default]
    None,
}

/// Input of one calculation, for `N` degrees of freedom (DOFs). Plain data: the caller may
/// change any field, limits included, from one cycle to the next.
///
/// Units are the caller's: positions in [unit], velocities in [unit/s], accelerations in
/// [unit/s²], jerks in [unit/s³], times in \[s\].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Input<const N: usize> {
    /// Current position [unit].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub current_position: [f64; N],
    /// Current velocity [unit/s].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub current_velocity: [f64; N],
    /// Current acceleration [unit/s²].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub current_acceleration: [f64; N],
    /// Target position [unit].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub target_position: [f64; N],
    /// Target velocity [unit/s].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub target_velocity: [f64; N],
    /// Target acceleration [unit/s²].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub target_acceleration: [f64; N],
    /// Maximum velocity, positive [unit/s].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub max_velocity: [f64; N],
    /// Maximum acceleration, positive [unit/s²].
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub max_acceleration: [f64; N],
    /// Maximum jerk, positive [unit/s³]; the jerk is limited to ±`max_jerk`.
    #[cfg_attr(feature = "serde", serde(with = "serde_arrays"))]
    pub max_jerk: [f64; N],
    /// Minimum velocity, negative [unit/s]; `None` means `-max_velocity`.
    #[cfg_attr(feature = "serde", serde(with = "serde_option_arrays"))]
    pub min_velocity: Option<[f64; N]>,
    /// Minimum acceleration, negative [unit/s²]; `None` means `-max_acceleration`.
    #[cfg_attr(feature = "serde", serde(with = "serde_option_arrays"))]
    pub min_acceleration: Option<[f64; N]>,
    /// How the DOFs are coordinated in time.
    pub synchronization: Synchronization,
}

impl<const N: usize> Input<N> {
    /// An input at rest at position zero with target zero and the given symmetric limits.
    #[must_use]
    pub const fn new(
        max_velocity: [f64; N],
        max_acceleration: [f64; N],
        max_jerk: [f64; N],
    ) -> Self {
        Self {
            current_position: [0.0; N],
            current_velocity: [0.0; N],
            current_acceleration: [0.0; N],
            target_position: [0.0; N],
            target_velocity: [0.0; N],
            target_acceleration: [0.0; N],
            max_velocity,
            max_acceleration,
            max_jerk,
            min_velocity: None,
            min_acceleration: None,
            synchronization: Synchronization::None,
        }
    }
}

#[cfg(feature = "serde")]
mod serde_arrays {
    use serde::de::Error as _;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub(super) fn serialize<S: Serializer, const N: usize>(
        a: &[f64; N],
        s: S,
    ) -> Result<S::Ok, S::Error> {
        a.as_slice().serialize(s)
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>, const N: usize>(
        d: D,
    ) -> Result<[f64; N], D::Error> {
        let v: heapless::Vec<f64, N> = heapless::Vec::deserialize(d)?;
        v.into_array()
            .map_err(|_| D::Error::custom("wrong array length"))
    }
}

#[cfg(feature = "serde")]
mod serde_option_arrays {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub(super) fn serialize<S: Serializer, const N: usize>(
        a: &Option<[f64; N]>,
        s: S,
    ) -> Result<S::Ok, S::Error> {
        a.as_ref().map(|x| x.as_slice()).serialize(s)
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>, const N: usize>(
        d: D,
    ) -> Result<Option<[f64; N]>, D::Error> {
        let v: Option<heapless::Vec<f64, N>> = Option::deserialize(d)?;
        match v {
            None => Ok(None),
            Some(v) => v
                .into_array()
                .map(Some)
                .map_err(|_| serde::de::Error::custom("wrong array length")),
        }
    }
}
