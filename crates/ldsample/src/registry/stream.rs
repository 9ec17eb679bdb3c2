//! The one interface the registry holds its built generators by: fill rows into a typed
//! buffer, answer one coordinate, and re-randomize cheaply under another seed. Adapters map
//! the sequence traits onto it, so no generator needs a match arm of its own anywhere.

use crate::error::{Error, Result};
use crate::randomize::DigitalRandomizer;
use crate::seq::{DigitalSequence, Scrambled, Sequence};
use crate::util::word::Word;
use std::sync::Arc;

/// A buffer to fill, row-major n x d.
pub enum Output<'a> {
    /// Doubles in [0, 1).
    F64(&'a mut [f64]),
    /// Floats in [0, 1) (rounded toward zero, never 1.0).
    F32(&'a mut [f32]),
    /// 32-bit integer words.
    U32(&'a mut [u32]),
    /// 64-bit integer words.
    U64(&'a mut [u64]),
}

impl Output<'_> {
    pub(crate) fn len(&self) -> usize {
        match self {
            Output::F64(b) => b.len(),
            Output::F32(b) => b.len(),
            Output::U32(b) => b.len(),
            Output::U64(b) => b.len(),
        }
    }
    pub(crate) fn type_name(&self) -> &'static str {
        match self {
            Output::F64(_) => "float64",
            Output::F32(_) => "float32",
            Output::U32(_) => "uint32",
            Output::U64(_) => "uint64",
        }
    }
}

/// A built generator behind the registry. `value` equals what `fill` stores in f64.
pub(crate) trait Stream: Send + Sync + std::fmt::Debug {
    /// Rows start.. into `out` (range checked by the caller).
    fn fill(&self, start: u64, out: Output) -> Result<()>;
    /// Coordinate `dim` of point `index` as f64.
    fn value(&self, index: u64, dim: usize) -> f64;
    /// The integer word of coordinate `dim` of point `index`, for integer constructions.
    fn word(&self, _index: u64, _dim: usize) -> Option<u64> {
        None
    }
    /// The integer output type, for the error message of a mismatched buffer.
    fn integer(&self) -> Option<&'static str> {
        None
    }
    /// The same construction under another seed, if that costs only new keys.
    fn reseeded(&self, _seed: u64) -> Option<Arc<dyn Stream>> {
        None
    }
    /// GFSR streams: the k-distribution diagnostic.
    fn k_distribution(&self, _v: usize) -> Option<Option<usize>> {
        None
    }
}

/// The error for an integer buffer the construction cannot fill.
pub(crate) fn no_integer(name: &str, tname: &str, integer: Option<&str>) -> Error {
    match integer {
        Some(i) => Error::invalid(format!("{name}: {tname} output is not available; its integer output is {i} (or use float64, float32)")),
        None => Error::invalid(format!("{name}: {tname} output is not available; the construction is not integer (use float64 or float32)")),
    }
}

/// Integer words that an `Output` may hold.
pub(crate) trait OutWord: Word + crate::util::word::FromWord<Self> {
    /// The NumPy name of the type.
    const NAME: &'static str;
    /// The buffer, when `out` holds this type.
    fn slot<'a>(out: Output<'a>) -> std::result::Result<&'a mut [Self], Output<'a>>;
}

impl OutWord for u32 {
    const NAME: &'static str = "uint32";
    fn slot<'a>(out: Output<'a>) -> std::result::Result<&'a mut [u32], Output<'a>> {
        match out {
            Output::U32(b) => Ok(b),
            o => Err(o),
        }
    }
}

impl OutWord for u64 {
    const NAME: &'static str = "uint64";
    fn slot<'a>(out: Output<'a>) -> std::result::Result<&'a mut [u64], Output<'a>> {
        match out {
            Output::U64(b) => Ok(b),
            o => Err(o),
        }
    }
}

/// A digital sequence with its randomizer.
impl<S, R> Stream for Scrambled<S, R>
where
    S: DigitalSequence + 'static,
    S::Word: OutWord,
    f64: crate::util::word::FromWord<S::Word>,
    f32: crate::util::word::FromWord<S::Word>,
    R: DigitalRandomizer,
{
    fn fill(&self, start: u64, out: Output) -> Result<()> {
        match out {
            Output::F64(b) => Scrambled::fill(self, start, b),
            Output::F32(b) => Scrambled::fill(self, start, b),
            other => {
                let tname = other.type_name();
                match S::Word::slot(other) {
                    Ok(b) => Scrambled::fill(self, start, b),
                    Err(_) => Err(no_integer("digital sequence", tname, Some(S::Word::NAME))),
                }
            }
        }
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        <f64 as crate::util::word::FromWord<S::Word>>::from_word(Scrambled::word(self, index, dim))
    }
    fn word(&self, index: u64, dim: usize) -> Option<u64> {
        Some(Scrambled::word(self, index, dim).to_u64())
    }
    fn integer(&self) -> Option<&'static str> {
        Some(S::Word::NAME)
    }
    fn reseeded(&self, seed: u64) -> Option<Arc<dyn Stream>> {
        Scrambled::reseeded(self, seed).map(|s| Arc::new(s) as Arc<dyn Stream>)
    }
}

/// A unit-valued sequence (floats only), optionally with a cheap reseeding.
#[derive(Debug, Clone)]
pub(crate) struct Unit<S> {
    pub seq: S,
    /// Rebuilds the sequence under another seed when that needs no expensive construction.
    pub reseed: Option<fn(&S, u64) -> S>,
}

impl<S: Sequence + Clone + 'static> Stream for Unit<S> {
    fn fill(&self, start: u64, out: Output) -> Result<()> {
        match out {
            Output::F64(b) => self.seq.fill(start, b),
            Output::F32(b) => self.seq.fill(start, b),
            other => Err(no_integer("sequence", other.type_name(), None)),
        }
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        self.seq.value(index, dim)
    }
    fn reseeded(&self, seed: u64) -> Option<Arc<dyn Stream>> {
        self.reseed.map(|f| Arc::new(Unit { seq: f(&self.seq, seed), reseed: self.reseed }) as Arc<dyn Stream>)
    }
}
