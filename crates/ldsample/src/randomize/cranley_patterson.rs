//! The Cranley-Patterson rotation (Cranley & Patterson 1976): a random toroidal shift of every
//! dimension, x -> {x + s_j}. It serves any unit-interval construction (lattices, Halton, the
//! pixel `shift` strategy); it keeps lattice structure but not digital-net structure.

use crate::util::hash::{hash3, purpose, u64_to_unit_f64};

/// Shifts x in [0,1) by s in [0,1) modulo 1, staying in [0,1).
#[inline(always)]
pub fn toroidal_shift(x: f64, s: f64) -> f64 {
    let y = x + s;
    if y >= 1.0 {
        y - 1.0
    } else {
        y
    }
}

/// One shift per dimension, `u64_to_unit_f64(hash3(seed, purpose, dim))`.
///
/// ```
/// use ldsample::randomize::CranleyPatterson;
/// let cp = CranleyPatterson::new(5, 2);
/// let y = cp.apply(0.25, 1);
/// assert!((0.0..1.0).contains(&y));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CranleyPatterson {
    shifts: Vec<f64>,
}

impl CranleyPatterson {
    /// Shifts for `d` dimensions under `seed`.
    pub fn new(seed: u64, d: usize) -> Self {
        Self::with_purpose(seed, d, purpose::CRANLEY_PATTERSON_LATTICE)
    }
    /// Shifts under another purpose key (the radical-inverse family keeps its own, so that
    /// seeded outputs released before the two were merged stay bit-identical).
    pub(crate) fn with_purpose(seed: u64, d: usize, purpose: u64) -> Self {
        CranleyPatterson { shifts: (0..d).map(|j| u64_to_unit_f64(hash3(seed, purpose, j as u64))).collect() }
    }
    /// Shifts given directly, each in [0, 1).
    pub(crate) fn from_shifts(shifts: Vec<f64>) -> Self {
        CranleyPatterson { shifts }
    }
    /// x of dimension `dim`, shifted.
    #[inline(always)]
    pub fn apply(&self, x: f64, dim: usize) -> f64 {
        toroidal_shift(x, self.shifts[dim])
    }
    /// The shift of every dimension.
    pub fn shifts(&self) -> &[f64] {
        &self.shifts
    }
}
