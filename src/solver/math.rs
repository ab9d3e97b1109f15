//! Elementary functions routed to `libm`, so that the solver builds identically with and
//! without `std` (the results do not depend on the platform's C library).

use super::R;

/// Square root of `max(x, 0)`: for quantities that are non-negative in exact arithmetic
/// but may come out a few ulp below zero after cancellation.
#[inline]
pub(crate) fn sqrt_pos(x: R) -> R {
    if x > 0.0 {
        crate::float::sealed::Elementary::sqrt(x)
    } else {
        0.0
    }
}

/// The real cube root of `x` (see `Elementary::cbrt`).
#[inline]
pub(crate) fn cbrt(x: R) -> R {
    crate::float::sealed::Elementary::cbrt(x)
}

/// Arc cosine.
#[inline]
pub(crate) fn acos(x: R) -> R {
    crate::float::sealed::Elementary::acos(x)
}

/// The smallest integer not below `x`.
#[inline]
pub(crate) fn ceil(x: R) -> R {
    crate::float::sealed::Elementary::ceil(x)
}

/// |x| (core's, one instruction; exact, so identical everywhere).
#[inline]
pub(crate) fn abs(x: R) -> R {
    x.abs()
}

/// Sorts a few points in place (insertion sort: at most a few dozen points; a NaN stops
/// where it stands).
pub(crate) fn sort(xs: &mut [R]) {
    sort_by_key(xs, |&x| x);
}

/// [`sort`] of a few items by a key of each (a NaN key stops where it stands).
pub(crate) fn sort_by_key<T: Copy>(xs: &mut [T], key: impl Fn(&T) -> R) {
    for i in 1..xs.len() {
        let mut k = i;
        while k > 0 {
            let (Some(a), Some(b)) = (xs.get(k - 1), xs.get(k)) else {
                break;
            };
            if !(key(b) < key(a)) {
                break;
            }
            xs.swap(k - 1, k);
            k -= 1;
        }
    }
}

/// A seeded xorshift64* generator of uniform numbers in [0, 1), for the unit tests' random
/// cases (the seed must not be 0). The examples, tests and benches share the same
/// algorithm in `examples/common/rng.rs` (which the crate cannot include): from the same
/// seed, each call here returns what `Rng(seed).unit()` returns there.
#[cfg(test)]
pub(crate) fn xorshift(seed: u64) -> impl FnMut() -> R {
    let mut state = seed;
    move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as R / (1u64 << 53) as R
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `xorshift` gives the numbers of the shared generator of the examples, tests and
    /// benches, as pinned in `tests/rng.rs` (the first three from the worst-case set's seed).
    #[test]
    fn xorshift_is_the_shared_generator() {
        let mut uniform = xorshift(0x0057_0C4A_5E00_2026);
        for k in [
            0xb_5ea4_8be8_fb3d_u64,
            0xd_ef9c_a171_f031,
            0x1e_d310_333f_3e4c,
        ] {
            let expected = k as R / (1_u64 << 53) as R;
            assert_eq!(uniform().to_bits(), expected.to_bits());
        }
    }

    /// `cbrt` agrees with libm's to a few ulps over thirty decades either side of one,
    /// subnormals, both signs, and the exact cases.
    #[test]
    fn cube_root_matches_libm() {
        let mut uniform = xorshift(0x0bad_5eed);
        for k in 0..100_000 {
            let u = uniform();
            let x = libm::pow(10.0, 60.0 * u - 30.0) * if k % 2 == 0 { 1.0 } else { -1.0 };
            let (ours, theirs) = (cbrt(x), libm::cbrt(x));
            assert!(
                (ours - theirs).abs() <= 4.0 * R::EPSILON * theirs.abs(),
                "{x}: {ours} vs {theirs}"
            );
        }
        for x in [0.0, -0.0, 8.0, -27.0, 1e-310, -5e-320, R::MAX, R::INFINITY] {
            let (ours, theirs) = (cbrt(x), libm::cbrt(x));
            assert!(
                ours.to_bits() == theirs.to_bits()
                    || (ours - theirs).abs() <= 4.0 * R::EPSILON * theirs.abs(),
                "{x}: {ours} vs {theirs}"
            );
        }
        assert!(cbrt(R::NAN).is_nan());
    }
}
