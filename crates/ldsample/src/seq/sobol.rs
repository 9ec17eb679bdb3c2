//! The Sobol sequence (Sobol 1967) with Joe-Kuo direction numbers, in Gray-code order
//! (Antonov & Saleev 1979), the order SciPy uses: point i is the XOR of the direction numbers
//! selected by the bits of gray(i) = i ^ (i >> 1).
//!
//! Sequential runs step by one XOR per dimension; any index can be reached directly, so a
//! chunk of points can start anywhere (fast_forward, parallel chunks, random access).

use crate::arith::directions::{direction_matrix, direction_matrix_from, PolyRow};
use crate::error::{Error, Result};
use crate::randomize::{self, DigitalRandomizer, Lms, NestedShuffle};
use crate::seq::DigitalSequence;
use crate::util::parallel::par_rows;
use crate::util::word::{FromWord, Word};

/// A d-dimensional Sobol sequence with W-bit words (unrandomized: compose it with a
/// [`DigitalRandomizer`] through [`crate::seq::Scrambled`]).
///
/// ```
/// use ldsample::seq::{sobol::Sobol, DigitalSequence};
/// let s = Sobol::<u32>::new(2).unwrap();
/// assert_eq!(s.word(1, 0), 1 << 31); // the second point is (1/2, 1/2)
/// ```
#[derive(Debug, Clone)]
pub struct Sobol<W: Word> {
    d: usize,
    v: Vec<W>,
    shuffle: Option<NestedShuffle>,
    /// LMS-scrambled matrices (seed-dependent).
    lms: bool,
}

impl<W: Word> Sobol<W> {
    /// The first `d` dimensions of the Joe-Kuo Sobol sequence.
    pub fn new(d: usize) -> Result<Self> {
        Ok(Sobol { d, v: direction_matrix::<W>(d)?, shuffle: None, lms: false })
    }

    /// The first `d` dimensions of the Sobol sequence of another direction table (for example
    /// Joe & Kuo's older `new-joe-kuo-5.21201`, read by `arith::directions::read_table`).
    pub fn from_table(rows: &[PolyRow], d: usize) -> Result<Self> {
        Ok(Sobol { d, v: direction_matrix_from::<W>(rows, d)?, shuffle: None, lms: false })
    }

    /// The sequence with LMS-scrambled generator matrices (add `lms.shift()` as randomizer).
    pub fn with_lms(mut self, lms: &Lms) -> Self {
        lms.scramble_matrices(&mut self.v, self.d);
        self.lms = true;
        self
    }

    /// The sequence in Burley's nested shuffled order.
    pub fn with_shuffle(mut self, shuffle: NestedShuffle) -> Self {
        self.shuffle = Some(shuffle);
        self
    }

    /// Dimensions.
    pub fn dim(&self) -> usize {
        self.d
    }

    /// Number of points before the sequence runs out of index bits.
    pub fn capacity(&self) -> u128 {
        1u128 << W::BITS
    }

    /// The unscrambled word of every dimension at Gray-code index `i`, into `state`.
    fn state_at(&self, i: u64, state: &mut [W]) {
        state.iter_mut().for_each(|s| *s = W::default());
        let mut g = i ^ (i >> 1);
        while g != 0 {
            let k = g.trailing_zeros() as usize;
            let row = &self.v[k * self.d..(k + 1) * self.d];
            state.iter_mut().zip(row).for_each(|(s, &r)| *s ^= r);
            g &= g - 1;
        }
    }

    #[inline(always)]
    fn shuffle_index(&self, i: u64) -> u64 {
        match &self.shuffle {
            None => i,
            Some(s) => s.apply::<W>(i),
        }
    }

    /// Checks that points start..start+n exist.
    pub fn check_range(&self, start: u64, n: u64) -> Result<()> {
        let end = start as u128 + n as u128;
        if end > self.capacity() {
            return Err(Error::too_large(format!(
                "sobol with {}-bit words has 2^{} points; start={start} + n={n} goes past it (use bits=64)",
                W::BITS,
                W::BITS
            )));
        }
        Ok(())
    }

    /// Points start..start+n into `out` (row-major, n x d) randomized by `rand`, in parallel.
    pub fn fill_with<R: DigitalRandomizer, T: FromWord<W>>(&self, rand: &R, start: u64, out: &mut [T]) -> Result<()> {
        let n = (out.len() / self.d) as u64;
        self.check_range(start, n)?;
        let d = self.d;
        // Keys repeated over a block of whole rows, so the scramble pass is one flat loop.
        let rows_per_block = (BLOCK / d).max(1);
        let dim_keys: Vec<u64> = (0..d).map(|j| rand.key(j)).collect();
        let block_keys: Vec<W> = (0..rows_per_block * d).map(|k| W::from_u64(dim_keys[k % d])).collect();
        par_rows(out, d, |first, rows| {
            let mut words = vec![W::default(); rows_per_block * d];
            let mut state = vec![W::default(); d];
            let mut next = start + first;
            if self.shuffle.is_none() {
                self.state_at(next, &mut state);
            }
            for block in rows.chunks_mut(rows_per_block * d) {
                let words = &mut words[..block.len()];
                if self.shuffle.is_some() {
                    for row in words.chunks_exact_mut(d) {
                        self.state_at(self.shuffle_index(next), row);
                        next += 1;
                    }
                } else {
                    next = self.gray_run(next, &mut state, words);
                }
                randomize::store::<R, W, T>(words, &block_keys[..block.len()], block);
            }
        });
        Ok(())
    }

    /// Writes the unscrambled words of consecutive points into `words` (whole rows), stepping
    /// `state` from index `i`; returns the next index.
    #[inline]
    fn gray_run(&self, i: u64, state: &mut [W], words: &mut [W]) -> u64 {
        match self.d {
            1 => self.gray_run_fixed::<1>(i, state, words),
            2 => self.gray_run_fixed::<2>(i, state, words),
            3 => self.gray_run_fixed::<3>(i, state, words),
            4 => self.gray_run_fixed::<4>(i, state, words),
            _ => self.gray_run_any(i, state, words),
        }
    }

    /// `gray_run` for a dimension known at compile time: the state lives in registers.
    #[inline(always)]
    fn gray_run_fixed<const D: usize>(&self, mut i: u64, state: &mut [W], words: &mut [W]) -> u64 {
        let mut st: [W; D] = state.try_into().expect("state has D words");
        for row in words.chunks_exact_mut(D) {
            let row: &mut [W; D] = row.try_into().expect("row has D words");
            *row = st;
            i += 1;
            let k = (i.trailing_zeros() as usize).min(W::BITS as usize - 1);
            let dirs: &[W; D] = self.v[k * D..(k + 1) * D].try_into().expect("D directions");
            for j in 0..D {
                st[j] ^= dirs[j];
            }
        }
        state.copy_from_slice(&st);
        i
    }

    fn gray_run_any(&self, mut i: u64, state: &mut [W], words: &mut [W]) -> u64 {
        let d = self.d;
        for row in words.chunks_exact_mut(d) {
            i += 1;
            // gray(i) differs from gray(i-1) in bit trailing_zeros(i)
            let k = (i.trailing_zeros() as usize).min(W::BITS as usize - 1);
            let dirs = &self.v[k * d..(k + 1) * d];
            // one pass that stores and steps (a separate copy became a memmove call per row,
            // 9% of an Owen-scrambled fill at d = 32)
            for ((r, s), &v) in row.iter_mut().zip(state.iter_mut()).zip(dirs) {
                *r = *s;
                *s ^= v;
            }
        }
        i
    }
}

/// Words per scramble block (whole rows of points).
const BLOCK: usize = 512;

impl<W: Word> DigitalSequence for Sobol<W> {
    type Word = W;
    fn seeded(&self) -> bool {
        self.lms || self.shuffle.is_some()
    }
    fn dims(&self) -> usize {
        self.d
    }
    fn capacity(&self) -> u128 {
        1u128 << W::BITS
    }
    /// O(log index): the XOR of the direction numbers that gray(index) selects.
    fn word(&self, index: u64, dim: usize) -> W {
        let mut g = self.shuffle_index(index);
        g ^= g >> 1;
        let mut w = W::default();
        while g != 0 {
            w ^= self.v[g.trailing_zeros() as usize * self.d + dim];
            g &= g - 1;
        }
        w
    }
    fn fill_with<R: DigitalRandomizer, T: FromWord<W>>(&self, rand: &R, start: u64, out: &mut [T]) -> Result<()> {
        Sobol::fill_with(self, rand, start, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::randomize::{Base2Kind, DigitalShift, NoRandomizer, Owen};

    fn pts(d: usize, n: usize, kind: Base2Kind, seed: u64, shuffle: bool) -> Vec<u32> {
        let mut s = Sobol::<u32>::new(d).unwrap();
        if shuffle {
            s = s.with_shuffle(NestedShuffle::new(seed));
        }
        let mut out = vec![0u32; n * d];
        match kind {
            Base2Kind::None => s.fill_with(&NoRandomizer, 0, &mut out),
            Base2Kind::DigitalShift => s.fill_with(&DigitalShift::new(seed), 0, &mut out),
            Base2Kind::Owen => s.fill_with(&Owen::new(seed), 0, &mut out),
            Base2Kind::Lms => s.with_lms(&Lms::new(seed)).fill_with(&DigitalShift::new(seed), 0, &mut out),
        }
        .unwrap();
        out
    }

    #[test]
    fn golden_first_points() {
        // SciPy Sobol(2, scramble=False): (0,0), (.5,.5), (.75,.25), (.25,.75), (.375,.375)
        let p = pts(2, 5, Base2Kind::None, 0, false);
        let f: Vec<f64> = p.iter().map(|&x| x as f64 / 4294967296.0).collect();
        assert_eq!(f, vec![0.0, 0.0, 0.5, 0.5, 0.75, 0.25, 0.25, 0.75, 0.375, 0.375]);
    }

    #[test]
    fn random_access_equals_sequential() {
        let s = Sobol::<u32>::new(5).unwrap();
        let mut all = vec![0u32; 100 * 5];
        s.fill_with(&Owen::new(3), 0, &mut all).unwrap();
        let mut tail = vec![0u32; 37 * 5];
        s.fill_with(&Owen::new(3), 63, &mut tail).unwrap();
        assert_eq!(&all[63 * 5..], &tail[..]);
    }

    /// Every elementary interval of volume 2^-m holds exactly one of the first 2^m points.
    fn is_0m2_net(p: &[u32], d: usize, j0: usize, j1: usize, m: u32) -> bool {
        (0..=m).all(|a| {
            let b = m - a;
            let mut count = vec![0u32; 1 << m];
            for r in 0..(1usize << m) {
                let x = if a == 0 { 0 } else { p[r * d + j0] >> (32 - a) };
                let y = if b == 0 { 0 } else { p[r * d + j1] >> (32 - b) };
                count[((x << b) | y) as usize] += 1;
            }
            count.iter().all(|&c| c == 1)
        })
    }

    #[test]
    fn first_two_dims_are_0m2_nets_scrambled_or_not() {
        for kind in [Base2Kind::None, Base2Kind::DigitalShift, Base2Kind::Owen, Base2Kind::Lms] {
            for shuffle in [false, true] {
                let p = pts(2, 1 << 10, kind, 42, shuffle);
                for m in 1..=10 {
                    let rows = &p[..(1 << m) * 2];
                    assert!(is_0m2_net(rows, 2, 0, 1, m), "{kind:?} shuffle={shuffle} m={m}");
                }
            }
        }
    }

    #[test]
    fn bits64_matches_bits32_in_the_top_half() {
        let a = Sobol::<u32>::new(8).unwrap();
        let b = Sobol::<u64>::new(8).unwrap();
        let mut pa = vec![0u32; 1000 * 8];
        let mut pb = vec![0u64; 1000 * 8];
        a.fill_with(&NoRandomizer, 0, &mut pa).unwrap();
        b.fill_with(&NoRandomizer, 0, &mut pb).unwrap();
        assert!(pa.iter().zip(&pb).all(|(&x, &y)| x as u64 == y >> 32));
    }

    #[test]
    fn past_capacity_is_refused() {
        let s = Sobol::<u32>::new(2).unwrap();
        assert!(s.check_range(u32::MAX as u64, 2).is_err());
        assert!(s.check_range(u32::MAX as u64, 1).is_ok());
    }
}
