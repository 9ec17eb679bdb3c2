//! Pseudo-random points, the paper's baseline: a modern PCG64 with random access, and the ANSI
//! C `rand()` of the paper's era.

use crate::error::Result;
use crate::util::parallel::par_rows;
use crate::util::pcg::Pcg64;
use crate::util::word::FromUnit;

use crate::util::hash::purpose::STREAM_RANDOM;
use crate::seq::Sequence;

/// Independent uniform points from PCG64: coordinate j of point i is output i*d + j.
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::seq::{random::Random, Sequence};
/// let r = Random { d: 3, seed: 1 };
/// assert!((0.0..1.0).contains(&r.value(1_000_000_000, 2))); // any index, O(log n)
/// ```
pub struct Random {
    /// Dimensions.
    pub d: usize,
    /// The PCG64 seed.
    pub seed: u64,
}

impl Random {
    /// The raw 64-bit outputs, output i*d + j for coordinate j of point i.
    pub fn fill_words(&self, start: u64, out: &mut [u64]) {
        let d = self.d as u128;
        par_rows(out, self.d, |first, rows| {
            let mut g = Pcg64::at(self.seed, STREAM_RANDOM, (start + first) as u128 * d);
            rows.iter_mut().for_each(|o| *o = g.next_u64());
        });
    }

    /// Points in [0, 1): the top 53 bits of each output.
    pub fn fill_units<T: FromUnit>(&self, start: u64, out: &mut [T]) {
        let d = self.d as u128;
        par_rows(out, self.d, |first, rows| {
            let mut g = Pcg64::at(self.seed, STREAM_RANDOM, (start + first) as u128 * d);
            rows.iter_mut().for_each(|o| *o = T::from_unit(g.next_f64()));
        });
    }
}

/// The ANSI C (X3.159-1989) example `rand()`: next = next * 1103515245 + 12345 (mod 2^32),
/// output (next / 65536) mod 32768. `srand(seed)` sets next = seed; C's default seed is 1.
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::seq::random::AnsiRand;
/// assert_eq!(AnsiRand { d: 1, seed: 1 }.word(0, 0), 16838); // the C standard's first rand()
/// ```
pub struct AnsiRand {
    /// Dimensions.
    pub d: usize,
    /// `srand()`'s argument.
    pub seed: u32,
}

const ANSI_A: u32 = 1_103_515_245;
const ANSI_C: u32 = 12_345;

impl AnsiRand {
    /// The LCG state after `k` calls from `seed` (O(log k) affine powering).
    pub fn state_after(seed: u32, k: u64) -> u32 {
        let (mult, plus) = crate::util::pcg::lcg_jump(ANSI_A as u128, ANSI_C as u128, k as u128);
        (mult as u32).wrapping_mul(seed).wrapping_add(plus as u32)
    }

    /// Raw `rand()` values 0..=32767, call i*d + j for coordinate j of point i.
    pub fn fill_words(&self, start: u64, out: &mut [u32]) {
        let d = self.d as u64;
        par_rows(out, self.d, |first, rows| {
            let mut next = Self::state_after(self.seed, (start + first) * d);
            for o in rows.iter_mut() {
                next = next.wrapping_mul(ANSI_A).wrapping_add(ANSI_C);
                *o = (next >> 16) & 0x7fff;
            }
        });
    }

    /// Points rand() / 32768.0, as a program of the paper's era computed them.
    pub fn fill_units<T: FromUnit>(&self, start: u64, out: &mut [T]) {
        let d = self.d as u64;
        par_rows(out, self.d, |first, rows| {
            let mut next = Self::state_after(self.seed, (start + first) * d);
            for o in rows.iter_mut() {
                next = next.wrapping_mul(ANSI_A).wrapping_add(ANSI_C);
                *o = T::from_unit(((next >> 16) & 0x7fff) as f64 / 32768.0);
            }
        });
    }
}

impl Random {
    /// The raw 64-bit output of coordinate `dim` of point `index`.
    pub fn word(&self, index: u64, dim: usize) -> u64 {
        Pcg64::at(self.seed, STREAM_RANDOM, index as u128 * self.d as u128 + dim as u128).next_u64()
    }
}

impl Sequence for Random {
    fn dims(&self) -> usize {
        self.d
    }
    fn capacity(&self) -> u128 {
        u64::MAX as u128
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        crate::util::hash::u64_to_unit_f64(self.word(index, dim))
    }
    fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        self.fill_units(start, out);
        Ok(())
    }
}

impl AnsiRand {
    /// The raw `rand()` value of coordinate `dim` of point `index`.
    pub fn word(&self, index: u64, dim: usize) -> u32 {
        let next = Self::state_after(self.seed, index * self.d as u64 + dim as u64 + 1);
        (next >> 16) & 0x7fff
    }
}

impl Sequence for AnsiRand {
    fn dims(&self) -> usize {
        self.d
    }
    fn capacity(&self) -> u128 {
        u64::MAX as u128
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        self.word(index, dim) as f64 / 32768.0
    }
    fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        self.fill_units(start, out);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ansi_rand_golden() {
        // NOTES 1.1: with seed 1 the first outputs are 16838, 5758, 10113, 17515, 31051, ...
        let g = AnsiRand { d: 1, seed: 1 };
        let mut out = vec![0u32; 10];
        g.fill_words(0, &mut out);
        assert_eq!(out, vec![16838, 5758, 10113, 17515, 31051, 5627, 23010, 7419, 16212, 4086]);
        let mut tail = vec![0u32; 3];
        g.fill_words(7, &mut tail);
        assert_eq!(tail, vec![7419, 16212, 4086]);
    }
}
