//! The two precisions the solver is built in: `f64` (the default everywhere) and `f32`, for
//! cores whose FPU has single precision only (Cortex-M4F). The solver (`src/solver/`) is
//! one source compiled once per precision, with its real type `R` set to each; this trait
//! names the precisions in the public types (`Otg<N, F = f64>`, `Input<N, F>`, …) and
//! routes the elementary functions each needs.

/// A floating-point type the solver is built for: `f64` or `f32` (sealed).
///
/// Every public type takes it as a parameter that defaults to `f64`, so `Otg<6>` is the
/// double-precision generator and `Otg<6, f32>` the single-precision one. The two compute
/// in their own type end to end; see the README for the range each supports.
pub trait Float:
    Copy
    + PartialOrd
    + Default
    + core::fmt::Debug
    + core::fmt::Display
    + sealed::Elementary
    + sealed::Solve
    + 'static
{
    /// Zero.
    #[doc(hidden)]
    const ZERO: Self;
    /// Largest magnitude accepted in any input field (f64: [`crate::MAX_MAGNITUDE`],
    /// 1e12; f32: 1e3).
    const MAX_MAGNITUDE: Self;
    /// Smallest limit accepted (f64: [`crate::MIN_LIMIT`], 1e-12; f32: 1e-3).
    const MIN_LIMIT: Self;
    /// Smallest cycle time accepted \[s\] (f64: [`crate::MIN_CYCLE_TIME`], 1e-12; f32: 1e-6).
    const MIN_CYCLE_TIME: Self;
    /// Largest cycle time accepted \[s\] (f64: [`crate::MAX_CYCLE_TIME`], 1e12; f32: 1e3).
    const MAX_CYCLE_TIME: Self;
}

impl Float for f64 {
    const ZERO: Self = 0.0;
    const MAX_MAGNITUDE: Self = crate::double::solver::tolerance::MAX_MAGNITUDE;
    const MIN_LIMIT: Self = crate::double::solver::tolerance::MIN_LIMIT;
    const MIN_CYCLE_TIME: Self = crate::double::solver::tolerance::MIN_CYCLE_TIME;
    const MAX_CYCLE_TIME: Self = crate::double::solver::tolerance::MAX_CYCLE_TIME;
}

#[cfg(not(test))]
impl Float for f32 {
    const ZERO: Self = 0.0;
    const MAX_MAGNITUDE: Self = crate::single::solver::tolerance::MAX_MAGNITUDE;
    const MIN_LIMIT: Self = crate::single::solver::tolerance::MIN_LIMIT;
    const MIN_CYCLE_TIME: Self = crate::single::solver::tolerance::MIN_CYCLE_TIME;
    const MAX_CYCLE_TIME: Self = crate::single::solver::tolerance::MAX_CYCLE_TIME;
}

pub(crate) mod sealed {
    use crate::error::Error;
    use crate::input::Input;
    use crate::otg::Otg;
    use crate::output::Output;
    use crate::profile::{DofState, Profile};
    use crate::trajectory::{Extrema, Quantity, Trajectory};

    /// The entry points of the solver of one precision, which the public types' methods
    /// call (implemented in `src/solver/mod.rs`, once per precision).
    pub trait Solve: Sized {
        fn calculate_into<const N: usize>(
            otg: &Otg<N, Self>,
            input: &Input<N, Self>,
            out: &mut Trajectory<N, Self>,
        ) -> Result<(), Error>;
        fn min_durations<const N: usize>(input: &Input<N, Self>) -> Result<[Self; N], Error>;
        fn step<const N: usize>(
            otg: &mut Otg<N, Self>,
            input: &Input<N, Self>,
            forced: Option<&[bool; N]>,
        ) -> Result<Output<N, Self>, Error>;
        fn validate<const N: usize>(input: &Input<N, Self>) -> Result<(), Error>;
        fn at_time(profile: &Profile<Self>, t: Self) -> DofState<Self>;
        fn extrema(profile: &Profile<Self>, total: Self, q: Quantity) -> Extrema<Self>;
        fn first_time_at(profile: &Profile<Self>, total: Self, x: Self) -> Option<Self>;
    }

    /// With the `serde` feature, what the public types need of their float to derive
    /// serde (fields under `serde(with = …)` get no inferred bounds).
    #[cfg(feature = "serde")]
    pub trait Serde: serde::Serialize + for<'de> serde::Deserialize<'de> {}
    #[cfg(feature = "serde")]
    impl<T: serde::Serialize + for<'de> serde::Deserialize<'de>> Serde for T {}
    #[cfg(not(feature = "serde"))]
    pub trait Serde {}
    #[cfg(not(feature = "serde"))]
    impl<T> Serde for T {}

    /// With the `defmt` feature, `defmt::Format`.
    #[cfg(feature = "defmt")]
    pub trait Defmt: defmt::Format {}
    #[cfg(feature = "defmt")]
    impl<T: defmt::Format> Defmt for T {}
    #[cfg(not(feature = "defmt"))]
    pub trait Defmt {}
    #[cfg(not(feature = "defmt"))]
    impl<T> Defmt for T {}

    /// The elementary functions of one precision (routed to `libm`, so that the solver
    /// builds identically with and without `std`); not nameable outside the crate.
    pub trait Elementary: Serde + Defmt {
        /// Square root (`libm`, or the FPU's instruction with the feature `vsqrt-f32` /
        /// `vsqrt-f64`: the same bits).
        fn sqrt(self) -> Self;
        /// The real cube root: a first guess from the bits (the exponent divided by
        /// three), then four Newton steps y ← (2y + x/y²)/3, from a guess within a few per
        /// cent to a relative error of about 1e-20 in exact arithmetic, so to rounding.
        /// (Not `libm::cbrt`: it brings `fma` along, 3.4 KB of flash on a target without
        /// one.)
        fn cbrt(self) -> Self;
        /// The larger of two (the other where one is NaN), as `f64::max`.
        fn fmax(self, other: Self) -> Self;
        /// The smaller of two (the other where one is NaN), as `f64::min`.
        fn fmin(self, other: Self) -> Self;
        /// Arc cosine (`libm`).
        fn acos(self) -> Self;
        /// The smallest integer not below (`libm`).
        fn ceil(self) -> Self;
    }

    impl Elementary for f64 {
        #[inline]
        fn sqrt(self) -> Self {
            #[cfg(feature = "vsqrt-f64")]
            return otg_vsqrt::sqrt_f64(self);
            #[cfg(not(feature = "vsqrt-f64"))]
            return libm::sqrt(self);
        }

        #[inline(always)]
        fn fmax(self, other: Self) -> Self {
            self.max(other)
        }

        #[inline(always)]
        fn fmin(self, other: Self) -> Self {
            self.min(other)
        }

        fn acos(self) -> Self {
            libm::acos(self)
        }

        fn ceil(self) -> Self {
            libm::ceil(self)
        }

        fn cbrt(self) -> Self {
            let a = self.abs();
            if !(a > 0.0) || a == f64::INFINITY {
                return self;
            }
            // Subnormal: scale by 2^54 first (its cube root, 2^18, after).
            let (a, scale) = if a < f64::MIN_POSITIVE {
                (a * 18_014_398_509_481_984.0, 1.0 / 262_144.0)
            } else {
                (a, 1.0)
            };
            let mut y = f64::from_bits(a.to_bits() / 3 + 0x2a9f_7893_0000_0000);
            for _ in 0..4 {
                y = (2.0 * y + a / (y * y)) * (1.0 / 3.0);
            }
            let y = y * scale;
            if self < 0.0 { -y } else { y }
        }
    }

    impl Elementary for f32 {
        /// The square root: with the feature `vsqrt-f32`, the FPU's (correctly rounded);
        /// otherwise a first guess from the bits (the exponent halved, within 3.5 %), then
        /// three Newton steps y ← (y + x/y)/2, to an error of about 1e-14 in exact
        /// arithmetic, so to within an ulp (f32's tolerances are tens of ulps). Not
        /// `libm::sqrtf`: on a core whose FPU has single precision (`thumbv7em`) it is a
        /// routine of integer steps, and the solver takes some hundred roots per calculation,
        /// where these are four FPU operations each. (Not inlined: a copy at each of some
        /// 140 call sites cost 12 KB of flash, for 2 % of the instructions.) The two differ
        /// in the last ulp of some roots, so `vsqrt-f32` can move f32 results by rounding
        /// (never f64's).
        #[cfg_attr(feature = "vsqrt-f32", inline)]
        #[cfg_attr(not(feature = "vsqrt-f32"), inline(never))]
        fn sqrt(self) -> Self {
            #[cfg(feature = "vsqrt-f32")]
            return otg_vsqrt::sqrt_f32(self);
            #[cfg(not(feature = "vsqrt-f32"))]
            {
                if !(self > 0.0) || self == f32::INFINITY {
                    // 0 (of either sign) and +inf are their own roots; below zero and NaN: NaN.
                    return if self == 0.0 || self == f32::INFINITY {
                        self
                    } else {
                        f32::NAN
                    };
                }
                // Subnormal: scale by 2^24 first (its root, 2^12, after).
                let (a, scale) = if self < f32::MIN_POSITIVE {
                    (self * 16_777_216.0, 1.0 / 4096.0)
                } else {
                    (self, 1.0)
                };
                let mut y = f32::from_bits((a.to_bits() >> 1) + 0x1fbd_1df5);
                for _ in 0..3 {
                    y = 0.5 * (y + a / y);
                }
                y * scale
            }
        }

        /// By comparisons, not `f32::max`: a single-precision FPU without `vmaxnm` (the
        /// Cortex-M4F's) makes that a call of `fmaxf`.
        #[inline(always)]
        fn fmax(self, other: Self) -> Self {
            if self > other || other.is_nan() {
                self
            } else {
                other
            }
        }

        /// By comparisons (see `fmax`).
        #[inline(always)]
        fn fmin(self, other: Self) -> Self {
            if self < other || other.is_nan() {
                self
            } else {
                other
            }
        }

        fn acos(self) -> Self {
            libm::acosf(self)
        }

        fn ceil(self) -> Self {
            libm::ceilf(self)
        }

        fn cbrt(self) -> Self {
            let a = self.abs();
            if !(a > 0.0) || a == f32::INFINITY {
                return self;
            }
            // Subnormal: scale by 2^24 first (its cube root, 2^8, after).
            let (a, scale) = if a < f32::MIN_POSITIVE {
                (a * 16_777_216.0, 1.0 / 256.0)
            } else {
                (a, 1.0)
            };
            // The exponent bias times 2/3 in the exponent field, as for f64.
            let mut y = f32::from_bits(a.to_bits() / 3 + 0x2a51_19f2);
            for _ in 0..4 {
                y = (2.0 * y + a / (y * y)) * (1.0 / 3.0);
            }
            let y = y * scale;
            if self < 0.0 { -y } else { y }
        }
    }
}
