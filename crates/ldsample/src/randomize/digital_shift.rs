//! The digital shift: each dimension's word XOR one random word (base-2 addition of digits
//! without carry). It keeps every net property and is the cheapest randomization.

use crate::randomize::DigitalRandomizer;
use crate::util::hash::{hash3, purpose};
use crate::util::word::Word;

/// XOR with `hash3(seed, SHIFT, dim)` in every dimension.
///
/// ```
/// use ldsample::randomize::{DigitalRandomizer, DigitalShift};
/// let s = DigitalShift::new(3);
/// assert_eq!(s.apply(s.apply(12345u32, 2), 2), 12345); // a shift is its own inverse
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DigitalShift {
    seed: u64,
}

impl DigitalShift {
    /// The digital shift under `seed`.
    pub fn new(seed: u64) -> Self {
        DigitalShift { seed }
    }
}

impl DigitalRandomizer for DigitalShift {
    #[inline(always)]
    fn key(&self, dim: usize) -> u64 {
        hash3(self.seed, purpose::SHIFT, dim as u64)
    }
    #[inline(always)]
    fn apply_keyed<W: Word>(w: W, key: u64) -> W {
        w ^ W::from_u64(key)
    }
    fn reseeded(&self, seed: u64) -> Self {
        DigitalShift { seed }
    }
}
