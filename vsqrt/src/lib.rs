//! Square roots for `otg` on cores whose FPU has a square-root instruction that Rust's
//! `no_std` cannot reach without `asm!` (`f64::sqrt` is in `std` only, and `libm` computes
//! it in software on Arm): on Arm, with the feature `f32` or `f64`, one `vsqrt`; everywhere
//! else, and without the feature, `libm`. IEEE 754 square root is correctly rounded, so
//! both give the same bits: only the cost changes (some 15 cycles on a Cortex-M4F or M7,
//! against some hundred instructions in software).
//!
//! The one `unsafe` of otg's build lives here, so that `otg` itself keeps
//! `unsafe_code = "forbid"`.

#![no_std]
#![deny(missing_docs, unsafe_op_in_unsafe_fn)]

/// √x in single precision.
#[inline]
#[must_use]
pub fn sqrt_f32(x: f32) -> f32 {
    #[cfg(all(target_arch = "arm", feature = "f32"))]
    {
        let y: u32;
        // SAFETY: FPU instructions on registers: s0 saved and restored on the stack, no
        // other memory, no status flags (APSR) written; defined for every input (NaN for
        // x < 0, as libm). (The value travels in a core register: Rust's `sreg` operands
        // need a target feature that stable Rust does not name for Cortex-M.)
        unsafe {
            core::arch::asm!(
                "vpush {{s0}}",
                "vmov s0, {x}",
                "vsqrt.f32 s0, s0",
                "vmov {y}, s0",
                "vpop {{s0}}",
                x = in(reg) x.to_bits(),
                y = lateout(reg) y,
                options(pure, nomem, preserves_flags)
            );
        }
        f32::from_bits(y)
    }
    #[cfg(not(all(target_arch = "arm", feature = "f32")))]
    {
        libm::sqrtf(x)
    }
}

/// √x in double precision.
#[inline]
#[must_use]
pub fn sqrt_f64(x: f64) -> f64 {
    #[cfg(all(target_arch = "arm", feature = "f64"))]
    {
        let bits = x.to_bits();
        let (lo, hi): (u32, u32);
        // SAFETY: as in `sqrt_f32`, with d0.
        unsafe {
            core::arch::asm!(
                "vpush {{d0}}",
                "vmov d0, {lo}, {hi}",
                "vsqrt.f64 d0, d0",
                "vmov {lo}, {hi}, d0",
                "vpop {{d0}}",
                lo = inout(reg) bits as u32 => lo,
                hi = inout(reg) (bits >> 32) as u32 => hi,
                options(pure, nomem, preserves_flags)
            );
        }
        f64::from_bits(u64::from(hi) << 32 | u64::from(lo))
    }
    #[cfg(not(all(target_arch = "arm", feature = "f64")))]
    {
        libm::sqrt(x)
    }
}

#[cfg(test)]
mod tests {
    /// The same bits as libm's over many decades (on the host this compares libm with
    /// itself; tools/qemu_bench.sh runs the Arm build, whose results it checks).
    #[test]
    fn same_as_libm() {
        for k in 0..2000 {
            let x = 1.37_f64.powi(k - 1000);
            assert_eq!(super::sqrt_f64(x).to_bits(), libm::sqrt(x).to_bits());
            let y = x as f32;
            assert_eq!(super::sqrt_f32(y).to_bits(), libm::sqrtf(y).to_bits());
        }
    }
}
