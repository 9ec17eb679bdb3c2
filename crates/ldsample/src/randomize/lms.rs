//! Linear matrix scrambling (Matousek 1998): random nonsingular lower-triangular binary
//! matrices applied to a digital sequence's generator matrices, plus a digital shift; SciPy's
//! `scramble=True` for Sobol. It keeps the t-value of every projection.

use crate::randomize::DigitalShift;
use crate::util::hash::{hash2, hash3, purpose};
use crate::util::word::Word;

/// LMS under `seed`: `scramble_matrices` transforms the direction numbers, `shift` is the
/// digital shift added after them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
///
/// # Example
/// ```
/// use ldsample::randomize::{Lms, Owen};
/// use ldsample::seq::{sobol::Sobol, Scrambled};
/// let lms = Lms::new(4);
/// let s = Scrambled::new(Sobol::<u32>::new(2).unwrap().with_lms(&lms), lms.shift());
/// let mut rows = vec![0u32; 2 * 2];
/// s.fill(0, &mut rows).unwrap();
/// let _ = Owen::new(0);
/// ```
pub struct Lms {
    seed: u64,
}

impl Lms {
    /// LMS under `seed`.
    pub fn new(seed: u64) -> Self {
        Lms { seed }
    }
    /// The digital shift that follows the matrices.
    pub fn shift(&self) -> DigitalShift {
        DigitalShift::new(self.seed)
    }
    /// Applies the random matrices to generator words `v[k * d + j]` in place.
    pub fn scramble_matrices<W: Word>(&self, v: &mut [W], d: usize) {
        lms_matrices(v, d, self.seed)
    }
}

/// Applies random lower-triangular (unit diagonal) matrices to the direction numbers in place,
/// `v[k * d + j]`; output digit i becomes digit i XOR a random combination of digits above it.
fn lms_matrices<W: Word>(v: &mut [W], d: usize, seed: u64) {
    let bits = W::BITS;
    for j in 0..d {
        let key = hash3(seed, purpose::LMS, j as u64);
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

