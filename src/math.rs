//! Elementary functions routed to `libm`, so that the solver builds identically with and
//! without `std` (the results do not depend on the platform's C library).

/// Square root of `max(x, 0)`: for quantities that are non-negative in exact arithmetic
/// but may come out a few ulp below zero after cancellation.
#[inline]
pub(crate) fn sqrt_pos(x: f64) -> f64 {
    if x > 0.0 { libm::sqrt(x) } else { 0.0 }
}

#[inline]
pub(crate) fn abs(x: f64) -> f64 {
    libm::fabs(x)
}
