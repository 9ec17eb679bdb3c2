//! The sequences and point sets. Every one answers one coordinate of one point by random
//! access (`word(index, dim)` or `value(index, dim)`) and fills whole rows in bulk; the bulk
//! fills are optimisations, tested bit-equal to the per-coordinate answer.
//!
//! - [`DigitalSequence`]: base-2 constructions whose coordinates are W-bit words (Sobol, the
//!   full-period GFSR sets). They compose with any [`DigitalRandomizer`] through [`Scrambled`].
//! - [`Sequence`]: everything else, with values in [0, 1) as f64 (Halton and Hammersley with
//!   their base-b randomizations, lattices, GFSR streams, pseudo-random and stratified sets).

pub mod gfsr;
pub mod gfsr_set;
pub mod halton;
pub mod lattice;
pub mod poisson;
pub mod random;
pub mod sobol;
pub mod stratified;

use crate::error::{Error, Result};
use crate::randomize::DigitalRandomizer;
use crate::util::parallel::par_rows;
use crate::util::word::{FromUnit, FromWord, Word};

/// A base-2 digital sequence or net: coordinate `dim` of point `index` is a W-bit word whose
/// digits are the binary expansion, most significant first (value = word / 2^W).
pub trait DigitalSequence: Clone + Send + Sync + std::fmt::Debug {
    /// The word type (u32 or u64).
    type Word: Word;
    /// Dimensions per point.
    fn dims(&self) -> usize;
    /// Points that exist (index limit).
    fn capacity(&self) -> u128;
    /// Whether the construction itself depends on a seed (LMS matrices, an index shuffle), so a
    /// new seed needs a new construction, not just a new randomizer.
    fn seeded(&self) -> bool {
        false
    }
    /// The unrandomized word of coordinate `dim` of point `index` (index < capacity).
    fn word(&self, index: u64, dim: usize) -> Self::Word;
    /// Rows start..start + out.len()/d randomized by `rand`; equal to `rand.apply(word(i, j), j)`.
    fn fill_with<R: DigitalRandomizer, T: FromWord<Self::Word>>(&self, rand: &R, start: u64, out: &mut [T]) -> Result<()> {
        let d = self.dims();
        check_range(self.capacity(), start, out.len() / d, "digital sequence")?;
        par_rows(out, d, |first, rows| {
            for (r, row) in rows.chunks_exact_mut(d).enumerate() {
                let i = start + first + r as u64;
                for (j, o) in row.iter_mut().enumerate() {
                    *o = T::from_word(rand.apply(self.word(i, j), j));
                }
            }
        });
        Ok(())
    }
}

/// A sequence whose coordinates are values in [0, 1).
pub trait Sequence: Send + Sync + std::fmt::Debug {
    /// Dimensions per point.
    fn dims(&self) -> usize;
    /// Points that exist (point sets: N; sequences: their index limit).
    fn capacity(&self) -> u128;
    /// Coordinate `dim` of point `index` (index < capacity), exactly as `fill` stores it in f64.
    fn value(&self, index: u64, dim: usize) -> f64;
    /// Rows start..start + out.len()/d, in parallel; equal to `value` (f32: rounded toward 0).
    fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        let d = self.dims();
        check_range(self.capacity(), start, out.len() / d, "sequence")?;
        par_rows(out, d, |first, rows| {
            for (r, row) in rows.chunks_exact_mut(d).enumerate() {
                let i = start + first + r as u64;
                for (j, o) in row.iter_mut().enumerate() {
                    *o = T::from_unit(self.value(i, j));
                }
            }
        });
        Ok(())
    }
}

/// A digital sequence composed with a randomizer: pbrt-v4's sequence-plus-functor idiom.
///
/// ```
/// use ldsample::randomize::Owen;
/// use ldsample::seq::{sobol::Sobol, DigitalSequence, Scrambled};
/// let s = Scrambled::new(Sobol::<u32>::new(3).unwrap(), Owen::new(7));
/// let mut rows = vec![0u32; 8 * 3];
/// s.fill(0, &mut rows).unwrap();
/// assert_eq!(rows[5 * 3 + 2], s.word(5, 2)); // bulk equals random access
/// ```
#[derive(Debug, Clone)]
pub struct Scrambled<S, R> {
    /// The sequence.
    pub seq: S,
    /// Its randomizer.
    pub rand: R,
}

impl<S: DigitalSequence, R: DigitalRandomizer> Scrambled<S, R> {
    /// `seq` randomized by `rand`.
    pub fn new(seq: S, rand: R) -> Self {
        Scrambled { seq, rand }
    }
    /// The randomized word of coordinate `dim` of point `index`.
    #[inline]
    pub fn word(&self, index: u64, dim: usize) -> S::Word {
        self.rand.apply(self.seq.word(index, dim), dim)
    }
    /// Rows start.. in bulk.
    pub fn fill<T: FromWord<S::Word>>(&self, start: u64, out: &mut [T]) -> Result<()> {
        self.seq.fill_with(&self.rand, start, out)
    }
    /// The same sequence under a randomizer reseeded with `seed`; None when the construction
    /// itself is seeded (then only a full build gives the seed's points).
    pub fn reseeded(&self, seed: u64) -> Option<Self> {
        (!self.seq.seeded()).then(|| Scrambled { seq: self.seq.clone(), rand: self.rand.reseeded(seed) })
    }
}

/// Checks that rows start..start+n exist.
pub(crate) fn check_range(capacity: u128, start: u64, n: usize, who: &str) -> Result<()> {
    if start as u128 + n as u128 > capacity {
        return Err(Error::too_large(format!("{who}: start={start} + n={n} goes past its {capacity} points")));
    }
    Ok(())
}
