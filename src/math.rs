//! Elementary functions routed to `libm`, so that the solver builds identically with and
//! without `std` (the results do not depend on the platform's C library).

/// Square root of `max(x, 0)`: for quantities that are non-negative in exact arithmetic
/// but may come out a few ulp below zero after cancellation.
#[inline]
pub(crate) fn sqrt_pos(x: f64) -> f64 {
    if x > 0.0 { libm::sqrt(x) } else { 0.0 }
}

/// |x| (core's, one instruction; exact, so identical everywhere).
#[inline]
pub(crate) fn abs(x: f64) -> f64 {
    x.abs()
}

/// Sorts a few points in place (insertion sort: at most a few dozen points; a NaN stops
/// where it stands).
pub(crate) fn sort(xs: &mut [f64]) {
    for i in 1..xs.len() {
        let mut k = i;
        while k > 0 {
            let (Some(&a), Some(&b)) = (xs.get(k - 1), xs.get(k)) else {
                break;
            };
            if !(b < a) {
                break;
            }
            xs.swap(k - 1, k);
            k -= 1;
        }
    }
}
