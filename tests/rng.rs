//! The shared generator (`examples/common/rng.rs`) draws the seeded worst-case set, so its
//! sequence is pinned: the first numbers from the set's seed. `otg`'s unit tests pin the
//! same numbers for `math::xorshift`, the crate's copy of the algorithm.

#[path = "../examples/common/rng.rs"]
mod rng;

/// The seed of the worst-case set (`examples/common/inputs.rs`, `SEED`).
const SEED: u64 = 0x0057_0C4A_5E00_2026;

/// The first three numbers from [`SEED`], as multiples of 2^-53.
const FIRST: [u64; 3] = [0xb_5ea4_8be8_fb3d, 0xd_ef9c_a171_f031, 0x1e_d310_333f_3e4c];

#[test]
fn sequence_is_pinned() {
    let mut rng = rng::Rng(SEED);
    for k in FIRST {
        let expected = k as f64 / (1_u64 << 53) as f64;
        assert_eq!(rng.unit().to_bits(), expected.to_bits());
    }
}
