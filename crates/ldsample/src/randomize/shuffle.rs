//! Burley's nested index shuffle ("Practical hash-based Owen scrambling", JCGT 9(4), 2020):
//! the point index is Owen-scrambled as a base-2 word before the sequence is evaluated. Any
//! power-of-two-aligned block of indices maps onto a block of the same size, so every prefix
//! of 2^m points is still a permutation of a (t, m, s)-net.

use crate::randomize::owen::owen_word;
use crate::util::hash::{hash2, purpose};
use crate::util::word::Word;

/// The index shuffle under `seed`, keyed by `hash2(seed, SHUFFLE)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
///
/// # Example
/// ```
/// use ldsample::randomize::NestedShuffle;
/// let s = NestedShuffle::new(3);
/// // the first 4 indices map onto a 4-aligned block of the same size
/// let mut b: Vec<u64> = (0..4).map(|i| s.apply::<u32>(i) >> 2).collect();
/// b.dedup();
/// assert_eq!(b.len(), 1);
/// ```
pub struct NestedShuffle {
    key: u64,
}

impl NestedShuffle {
    /// The shuffle under `seed`.
    pub fn new(seed: u64) -> Self {
        NestedShuffle { key: hash2(seed, purpose::SHUFFLE) }
    }
    /// The shuffled index of `i`, as a W-bit word.
    #[inline(always)]
    pub fn apply<W: Word>(&self, i: u64) -> u64 {
        owen_word::<W>(W::from_u64(i), self.key).to_u64()
    }
}
