//! The seeded random generator of the examples, tests and benches (xorshift64*), the one
//! source file they share: `examples/common/inputs.rs` includes it as `rng`, and a test or
//! bench with `#[path = "../examples/common/rng.rs"] mod rng;`. The crate's own unit tests
//! draw from `otg`'s private `math::xorshift`, the same algorithm with the same output:
//! `math::xorshift(s)()` gives `Rng(s).unit()`, call by call.
//!
//! Its sequence seeds the worst-case set (`inputs.rs`), and through it the instruction
//! counts of `tests/data/instruction_regressions.txt` and every figure measured on that
//! set: it must not change.
#![allow(dead_code)]

/// Xorshift64* generator (Vigna 2016): deterministic and tiny. The state must not be 0.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [0, 1), from the 53 high bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1_u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// Log-uniform in [lo, hi) (both positive).
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.unit()).exp()
    }
    /// Uniform in [-1, 1).
    pub fn sym(&mut self) -> f64 {
        self.uniform(-1.0, 1.0)
    }
    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}
