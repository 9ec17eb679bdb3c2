//! Randomizations, kept apart from the sequences they randomize (pbrt-v4's randomizer
//! functors are the model). Each is a small value built from a seed; every key it uses is a
//! pure function of (seed, purpose, dimension), so output never depends on threads or order.
//!
//! - Base 2 (Sobol, GFSR sets, lookup tables): [`NoRandomizer`], [`DigitalShift`], [`Owen`],
//!   all [`DigitalRandomizer`]s acting on one word of one dimension; [`Lms`] transforms the
//!   generator matrices and adds a digital shift; [`NestedShuffle`] permutes the index.
//! - Base b (Halton, Hammersley): [`DigitPermutation`] and [`owen::owen_radical`].
//! - Any unit-interval sequence: [`CranleyPatterson`].

pub mod cranley_patterson;
pub mod digit_permutation;
pub mod digital_shift;
pub mod lms;
pub mod owen;
pub mod shuffle;

pub use cranley_patterson::CranleyPatterson;
pub use digit_permutation::DigitPermutation;
pub use digital_shift::DigitalShift;
pub use lms::Lms;
pub use owen::Owen;
pub use shuffle::NestedShuffle;

use crate::error::{Error, Result};
use crate::util::word::{FromWord, Word};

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
    /// The names `parse` accepts, `none` first.
    pub const NAMES: [&'static str; 4] = ["none", "digital-shift", "owen", "lms"];

    /// The randomization by name.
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


/// The randomizations of a radical-inverse construction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RadicalKind {
    /// The construction as it is.
    None,
    /// One random permutation of the digits 0..b-1 per digit position and dimension.
    DigitPermutation,
    /// Nested uniform scrambling: the permutation of digit i depends on digits 0..i-1.
    Owen,
    /// A random toroidal shift per dimension (Cranley & Patterson 1976).
    CranleyPatterson,
}

impl RadicalKind {
    /// The names `parse` accepts, `none` first.
    pub const NAMES: [&'static str; 4] = ["none", "digit-permutation", "owen", "cranley-patterson"];

    /// The randomization by name (`who` names the generator in the error).
    pub fn parse(name: &str, who: &str) -> Result<Self> {
        match name {
            "none" => Ok(RadicalKind::None),
            "digit-permutation" => Ok(RadicalKind::DigitPermutation),
            "owen" => Ok(RadicalKind::Owen),
            "cranley-patterson" => Ok(RadicalKind::CranleyPatterson),
            _ => Err(Error::unknown(format!("unknown randomization '{name}' for {who}; allowed: {}", Self::NAMES.join(", ")))),
        }
    }
}

/// A randomization of base-2 digit words, one dimension at a time: the word `w` of dimension
/// `dim` becomes `apply(w, dim)`. Every implementation maps each dyadic interval of a
/// dimension onto one of the same length, so (t, m, s)-net properties are kept.
///
/// ```
/// use ldsample::randomize::{DigitalRandomizer, Owen};
/// let owen = Owen::new(7);
/// // the top digit of 0 and of 0x7fff_ffff (both in [0, 1/2)) land in the same half
/// assert_eq!(owen.apply(0u32, 0) >> 31, owen.apply(0x7fff_ffffu32, 0) >> 31);
/// ```
pub trait DigitalRandomizer: Clone + Send + Sync + std::fmt::Debug + 'static {
    /// The key of dimension `dim` (one 64-bit word of randomness per dimension).
    fn key(&self, dim: usize) -> u64;
    /// Randomizes word `w` under a dimension's key.
    fn apply_keyed<W: Word>(w: W, key: u64) -> W;
    /// Randomizes word `w` of dimension `dim`.
    #[inline(always)]
    fn apply<W: Word>(&self, w: W, dim: usize) -> W {
        Self::apply_keyed(w, self.key(dim))
    }
    /// The same randomization under another seed (for per-pixel randomization).
    fn reseeded(&self, seed: u64) -> Self;
}

/// The identity: the sequence as constructed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NoRandomizer;

impl DigitalRandomizer for NoRandomizer {
    #[inline(always)]
    fn key(&self, _dim: usize) -> u64 {
        0
    }
    #[inline(always)]
    fn apply_keyed<W: Word>(w: W, _key: u64) -> W {
        w
    }
    fn reseeded(&self, _seed: u64) -> Self {
        NoRandomizer
    }
}

/// Randomizes `words` (whole rows) with per-element `keys` and stores them. The bulk path of
/// every digital randomizer: one flat loop, compiled for AVX-512+GFNI, AVX2 or portable
/// (integer ops and exact conversions: identical results at every level).
pub(crate) fn store<R: DigitalRandomizer, W: Word, T: FromWord<W>>(words: &[W], keys: &[W], out: &mut [T]) {
    #[cfg(target_arch = "x86_64")]
    {
        let cpu = crate::util::simd::cpu();
        if cpu.avx512_gfni && std::any::TypeId::of::<R>() == std::any::TypeId::of::<Owen>() {
            // SAFETY: the CPU supports these features (checked by `cpu()`).
            return unsafe { store_avx512::<R, W, T>(words, keys, out) };
        }
        if cpu.avx2 {
            // SAFETY: the CPU supports AVX2 (checked by `cpu()`).
            return unsafe { store_avx2::<R, W, T>(words, keys, out) };
        }
    }
    store_portable::<R, W, T>(words, keys, out)
}

/// With GFNI the compiler reverses bits in a byte with one instruction, which is most of the
/// cost of the Owen hash.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512bw,avx512vl,avx512dq,gfni,avx2,bmi1,bmi2,popcnt")]
unsafe fn store_avx512<R: DigitalRandomizer, W: Word, T: FromWord<W>>(words: &[W], keys: &[W], out: &mut [T]) {
    store_portable::<R, W, T>(words, keys, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,bmi1,bmi2,popcnt")]
unsafe fn store_avx2<R: DigitalRandomizer, W: Word, T: FromWord<W>>(words: &[W], keys: &[W], out: &mut [T]) {
    store_portable::<R, W, T>(words, keys, out)
}

/// Eight words at a time: randomized together, then converted. One fused loop ran at the
/// width of the output (four f64 per AVX2 register), so the 32-bit words' hashing used half
/// of each register.
#[inline(always)]
fn store_portable<R: DigitalRandomizer, W: Word, T: FromWord<W>>(words: &[W], keys: &[W], out: &mut [T]) {
    let full = out.len() / 8 * 8;
    let (head, tail) = out.split_at_mut(full);
    for ((o, x), k) in head.chunks_exact_mut(8).zip(words.chunks_exact(8)).zip(keys.chunks_exact(8)) {
        let w: [W; 8] = std::array::from_fn(|j| R::apply_keyed(x[j], k[j].to_u64()));
        for (o, w) in o.iter_mut().zip(w) {
            *o = T::from_word(w);
        }
    }
    tail.iter_mut().zip(words[full..].iter().zip(&keys[full..])).for_each(|(o, (&x, &k))| *o = T::from_word(R::apply_keyed(x, k.to_u64())));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_names() {
        for n in Base2Kind::NAMES {
            assert!(Base2Kind::parse(n).is_ok());
        }
        let e = Base2Kind::parse("foo").unwrap_err();
        assert!(e.message().contains("owen"));
    }

    /// The SIMD builds chosen at run time give the same bits as the portable code.
    #[test]
    fn dispatched_kernels_equal_portable_code() {
        use crate::util::hash::mix64;
        let words: Vec<u32> = (0..4099u64).map(|i| mix64(i) as u32).collect();
        let keys: Vec<u32> = (0..4099u64).map(|i| mix64(i + 99) as u32).collect();
        let words64: Vec<u64> = (0..4099u64).map(mix64).collect();
        let keys64: Vec<u64> = (0..4099u64).map(|i| mix64(i ^ 5)).collect();
        fn check<R: DigitalRandomizer>(w: &[u32], k: &[u32], w64: &[u64], k64: &[u64]) {
            let (mut a, mut b) = (vec![0.0f64; w.len()], vec![0.0f64; w.len()]);
            store::<R, _, _>(w, k, &mut a);
            store_portable::<R, _, _>(w, k, &mut b);
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
            let (mut a, mut b) = (vec![0.0f32; w.len()], vec![0.0f32; w.len()]);
            store::<R, _, _>(w64, k64, &mut a);
            store_portable::<R, _, _>(w64, k64, &mut b);
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
        }
        check::<NoRandomizer>(&words, &keys, &words64, &keys64);
        check::<DigitalShift>(&words, &keys, &words64, &keys64);
        check::<Owen>(&words, &keys, &words64, &keys64);
    }
}
