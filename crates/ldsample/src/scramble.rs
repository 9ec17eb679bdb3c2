//! Randomizations of base-2 digital sequences, kept apart from the sequences themselves.
//!
//! A scrambler maps the W-bit output word of dimension j to another word; each keeps the
//! (t, m, s)-net structure of its input. Keys are pure functions of (seed, dimension).

use crate::error::{Error, Result};
use crate::rng::{hash2, hash3};
use crate::word::Word;

/// The randomizations of a base-2 sequence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Base2Kind {
    /// The sequence as constructed.
    None,
    /// XOR with one random word per dimension (a digital shift).
    DigitalShift,
    /// Nested uniform (Owen) scrambling by Burley's hash (JCGT 9(4), 2020).
    Owen,
    /// Random lower-triangular linear matrix scrambling plus a digital shift (SciPy's `scramble=True`).
    Lms,
}

impl Base2Kind {
    pub const NAMES: [&'static str; 4] = ["none", "digital-shift", "owen", "lms"];

    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "none" => Ok(Base2Kind::None),
            "digital-shift" => Ok(Base2Kind::DigitalShift),
            "owen" => Ok(Base2Kind::Owen),
            "lms" => Ok(Base2Kind::Lms),
            _ => Err(Error::unknown(format!(
                "unknown randomization '{name}' for a base-2 sequence; allowed: {}",
                Self::NAMES.join(", ")
            ))),
        }
    }
}

/// Key purposes, so that the same seed gives unrelated keys for unrelated jobs.
pub(crate) const PURPOSE_SHIFT: u64 = 0x5348_4946_54;
pub(crate) const PURPOSE_OWEN: u64 = 0x4f57_454e;
pub(crate) const PURPOSE_LMS: u64 = 0x4c4d_53;
pub(crate) const PURPOSE_SHUFFLE: u64 = 0x5348_5546;

/// One key per dimension for a purpose.
pub fn dimension_keys(seed: u64, purpose: u64, d: usize) -> Vec<u64> {
    (0..d).map(|j| hash3(seed, purpose, j as u64)).collect()
}

/// Laine-Karras style hash with Vegdahl's constants, as given in Burley 2020 (listing 2): every
/// output bit depends only on itself and lower input bits, so after bit reversal it is a nested
/// (Owen) scramble of the high digits.
#[inline(always)]
fn lk_hash(mut x: u32, seed: u32) -> u32 {
    x ^= x.wrapping_mul(0x3d20_adea);
    x = x.wrapping_add(seed);
    x = x.wrapping_mul((seed >> 16) | 1);
    x ^= x.wrapping_mul(0x0552_6c56);
    x ^= x.wrapping_mul(0x53a2_2864);
    x
}

/// Nested uniform scramble of a 32-bit word (digits most significant first).
#[inline(always)]
pub fn owen32(x: u32, seed: u32) -> u32 {
    lk_hash(x.reverse_bits(), seed).reverse_bits()
}

/// Nested uniform scramble of a 64-bit word: the high half by its own key, the low half by a
/// key that depends on the whole unscrambled high half, so each digit's flip depends only on
/// the digits above it.
#[inline(always)]
pub fn owen64(x: u64, seed: u64) -> u64 {
    let hi = (x >> 32) as u32;
    let lo = x as u32;
    let hi_s = owen32(hi, seed as u32);
    let lo_key = hash2(seed, hi as u64) as u32;
    ((hi_s as u64) << 32) | owen32(lo, lo_key) as u64
}

/// Owen scramble of a word of either width.
#[inline(always)]
pub fn owen_word<W: Word>(x: W, seed: u64) -> W {
    if W::BITS == 32 {
        W::from_u64(owen32(x.to_u64() as u32, seed as u32) as u64)
    } else {
        W::from_u64(owen64(x.to_u64(), seed))
    }
}

/// Applies random lower-triangular (unit diagonal) matrices to the direction numbers in place,
/// `v[k * d + j]`; output digit i becomes digit i XOR a random combination of digits above it.
pub fn lms_matrices<W: Word>(v: &mut [W], d: usize, seed: u64) {
    let bits = W::BITS;
    for j in 0..d {
        let key = hash3(seed, PURPOSE_LMS, j as u64);
        // Row i (digit i, counted from the most significant) as a mask of the digits above it.
        let rows: Vec<u64> = (0..bits)
            .map(|i| {
                if i == 0 {
                    0
                } else {
                    let r = hash2(key, i as u64);
                    // keep only digits 0..i-1, i.e. word bits (bits-1) down to (bits-i)
                    let above = if i >= 64 { u64::MAX } else { ((1u64 << i) - 1) << (64 - i) };
                    (r & above) >> (64 - bits)
                }
            })
            .collect();
        let k_max = v.len() / d;
        for k in 0..k_max {
            let x = v[k * d + j].to_u64();
            let mut y = x;
            for (i, &mask) in rows.iter().enumerate() {
                if (x & mask).count_ones() & 1 == 1 {
                    y ^= 1u64 << (bits - 1 - i as u32);
                }
            }
            v[k * d + j] = W::from_u64(y);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A nested scramble maps every dyadic interval of length 2^-k onto one of that length.
    #[test]
    fn owen32_is_nested() {
        for seed in [1u32, 0xdead_beef, 12345] {
            for k in 1..8u32 {
                let shift = 32 - k;
                for prefix in 0..(1u32 << k) {
                    let a = owen32(prefix << shift, seed) >> shift;
                    let b = owen32((prefix << shift) | ((1 << shift) - 1), seed) >> shift;
                    let c = owen32((prefix << shift) | 0x5a5a_5a5a >> k, seed) >> shift;
                    assert_eq!(a, b);
                    assert_eq!(a, c);
                }
                // and it is a permutation of the 2^k intervals
                let mut seen: Vec<u32> = (0..(1u32 << k)).map(|p| owen32(p << shift, seed) >> shift).collect();
                seen.sort();
                assert_eq!(seen, (0..(1u32 << k)).collect::<Vec<_>>());
            }
        }
    }

    #[test]
    fn owen64_is_nested_across_halves() {
        let seed = 99;
        // two words with the same top 40 bits get the same scrambled top 40 bits
        let a = 0x1234_5678_9a00_0000u64;
        let b = 0x1234_5678_9aff_ffffu64;
        assert_eq!(owen64(a, seed) >> 24, owen64(b, seed) >> 24);
    }

    #[test]
    fn parse_names() {
        for n in Base2Kind::NAMES {
            assert!(Base2Kind::parse(n).is_ok());
        }
        let e = Base2Kind::parse("foo").unwrap_err();
        assert!(e.message().contains("owen"));
    }
}
