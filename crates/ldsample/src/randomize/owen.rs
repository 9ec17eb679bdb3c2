//! Nested uniform (Owen) scrambling: digit i of a point is permuted by a random permutation
//! that depends on digits 0..i-1 (Owen 1995). Base 2 uses the hash of Burley 2020 ("Practical
//! hash-based Owen scrambling", JCGT 9(4)) with Vegdahl's constants; base b keys one
//! permutation per (digit position, prefix).

use crate::arith::radical::{div_small, Base};
use crate::randomize::DigitalRandomizer;
use crate::util::hash::{hash2, hash3, mix64, permute, purpose, u64_to_unit_f64};
use crate::util::word::Word;

/// Laine-Karras style hash with Vegdahl's constants, as given in Burley 2020 (listing 2): every
/// output bit depends only on itself and lower input bits, so after bit reversal it is a nested
/// (Owen) scramble of the high digits.
#[inline(always)]
pub fn lk_hash(mut x: u32, seed: u32) -> u32 {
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


/// Base-2 nested uniform scrambling of every dimension, keyed by `hash3(seed, OWEN, dim)`.
///
/// ```
/// use ldsample::randomize::{DigitalRandomizer, Owen};
/// let o = Owen::new(1);
/// assert_ne!(o.apply(0u32, 0), o.apply(0u32, 1)); // each dimension has its own scramble
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Owen {
    seed: u64,
}

impl Owen {
    /// Owen scrambling under `seed`.
    pub fn new(seed: u64) -> Self {
        Owen { seed }
    }
}

impl DigitalRandomizer for Owen {
    #[inline(always)]
    fn key(&self, dim: usize) -> u64 {
        hash3(self.seed, purpose::OWEN, dim as u64)
    }
    #[inline(always)]
    fn apply_keyed<W: Word>(w: W, key: u64) -> W {
        owen_word(w, key)
    }
    fn reseeded(&self, seed: u64) -> Self {
        Owen { seed }
    }
}

/// Owen-scrambled Halton and Hammersley points exist for indices below 2^32.
pub const OWEN_CAPACITY: u64 = 1 << 32;

/// Base-b digits in which indices below 2^32 can differ.
pub(crate) fn owen_digits(b: u32) -> usize {
    let (mut p, mut l) = (1u128, 0usize);
    while p < OWEN_CAPACITY as u128 {
        p *= b as u128;
        l += 1;
    }
    l
}


/// The keys of base-b Owen scrambling of dimension `dim` (one per digit position that indices
/// below 2^32 can differ in, then the tail's): `hash2(hash3(seed, OWEN_RADICAL, dim), i)`.
pub fn owen_radical_keys(seed: u64, dim: usize, b: u32) -> Vec<u64> {
    let k = hash3(seed, purpose::OWEN_RADICAL, dim as u64);
    (0..=owen_digits(b)).map(|i| hash2(k, i as u64)).collect()
}

/// Owen-scrambled radical inverse of n in one base. Digit i is permuted by a permutation
/// keyed by (i, n mod b^i). Past the digits that indices below 2^32 can differ in, every
/// point's prefix is unique, so those digits are i.i.d. uniform: one hashed integer
/// supplies them exactly (in distribution).
#[inline]
pub fn owen_radical(base: &Base, keys: &[u64], n: u64) -> f64 {
    if base.b == 2 {
        return u64_to_unit_f64(owen64(n.reverse_bits(), keys[0]));
    }
    let b = base.b as u64;
    let l = keys.len() - 1;
    let (mut rest, mut prefix, mut pw, mut r) = (n, 0u64, 1u64, 0u64);
    for (i, &key) in keys[..l].iter().enumerate() {
        // n < 2^32 here: one multiply per digit (the base's own magic, not one divide per call)
        let (q, a) = div_small(rest, b, base.magic);
        let a = a as u32;
        rest = q;
        let v = permute(a, base.b, mix64(key ^ prefix));
        r += v as u64 * base.weights[i];
        prefix += a as u64 * pw;
        pw *= b;
    }
    if l < base.k {
        // positions l..K together are worth < b^(K-l) = weights[l-1] in the numerator
        let span = base.weights[l - 1] as u128;
        r += ((mix64(keys[l] ^ n) as u128 * span) >> 64) as u64;
    }
    r as f64 / base.scale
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


}
