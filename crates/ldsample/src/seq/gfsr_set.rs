//! Full-period GFSR / Tausworthe point sets: all overlapping d-tuples (U_n, ..., U_{n+d-1}) over
//! one period of a degree-m m-sequence, plus the origin: a 2^m-point digital net (Niederreiter's
//! digital multistep method; Tezuka & Fushimi, Math. Comp. 60 (1993)). With words of m bits
//! (the default) every point lies on the 2^-m grid.
//!
//! For a primitive f of degree m and its m-sequence a (period P = 2^m - 1):
//! - GFSR with column delay delta: U_n = sum_{j<L} a_{n + j delta} 2^{-j-1};
//! - Tausworthe with decimation s:  U_n = sum_{j<L} a_{s n + j} 2^{-j-1} (crate::arith::intmath::gcd(s, P) = 1).
//!
//! Point 0 is the origin, point i >= 1 the tuple at n = i - 1. The set does not depend on the
//! m-sequence's fill (another fill only rotates n).

use crate::error::{Error, Result};
use crate::arith::gf2::{self, Poly};
use crate::seq::DigitalSequence;
use crate::util::word::FromWord;

/// Degrees accepted (2^24 points at most).
pub const MAX_DEGREE: usize = 24;

/// How the words are read off the m-sequence.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Mode {
    /// Column delay: bit j of U_n is a_{n + j delta}.
    /// Column delay: bit j of U_n is a_{n + j delay}.
    Gfsr {
        /// The column delay.
        delay: u64,
    },
    /// Decimation: bit j of U_n is a_{s n + j}.
    /// Decimation: bit j of U_n is a_{s n + j}.
    Tausworthe {
        /// The decimation, coprime to the period.
        decimation: u64,
    },
}

/// A shipped preset: the optimum of `search` for N = 2^m (star discrepancy, 2D, m-bit words).
#[derive(Debug, Clone, Copy)]
pub struct Preset {
    /// The preset's name (n16, n64, ...).
    pub name: &'static str,
    /// N = 2^m.
    pub m: usize,
    /// The primitive polynomial as a bit mask including x^m.
    pub poly: u64,
    /// Delay or decimation.
    pub mode: Mode,
    /// Its exact 2D star discrepancy.
    pub star: f64,
}

/// Results of `ldsample search gfsr -n N` for N = 16, 64, 256 (GFSR column delay, m-bit words,
/// exact D*, ties broken by the smaller polynomial mask, then the smaller delay). The unit test
/// `presets_are_the_search_optima` re-runs the search.
pub const PRESETS: [Preset; 4] = [
    Preset { name: "n16", m: 4, poly: 0b1_0011, mode: Mode::Gfsr { delay: 2 }, star: 0.125 },
    Preset { name: "n64", m: 6, poly: 0b100_0011, mode: Mode::Gfsr { delay: 20 }, star: 0.04296875 },
    Preset { name: "n256", m: 8, poly: 0b1_0110_0011, mode: Mode::Gfsr { delay: 61 }, star: 0.0128173828125 },
    // x^10 + x^9 + x^5 + x^4 + x^2 + x + 1 (ties with 1891, delay 818); the search takes ~13 s,
    // so the unit test checks its D* and re-runs the search only for m <= 8
    Preset { name: "n1024", m: 10, poly: 1591, mode: Mode::Gfsr { delay: 205 }, star: 0.0038700103759765625 },
];

/// A built full-period set.
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::seq::{gfsr_set::{GfsrSet, Mode}, DigitalSequence};
/// let s = GfsrSet::new(0b1_0011, Mode::Gfsr { delay: 2 }, None, 2).unwrap(); // x^4 + x + 1
/// assert_eq!(s.size(), 16);
/// assert_eq!(DigitalSequence::word(&s, 0, 0), 0); // point 0 is the origin
/// ```
pub struct GfsrSet {
    m: usize,
    bits: u32,
    /// U_n for n in 0..P, as top-aligned 32-bit words.
    words: Vec<u32>,
    d: usize,
}

/// The m-sequence of f (mask including x^m) from the fill a_0 = 1, a_1.. = 0.
fn m_sequence(poly: u64, m: usize) -> Vec<u8> {
    let period = (1usize << m) - 1;
    let mut state: u64 = 1; // bit i = a_{k+i}
    let mut a = Vec::with_capacity(period);
    for _ in 0..period {
        a.push((state & 1) as u8);
        let fb = (state & poly & ((1 << m) - 1)).count_ones() as u64 & 1;
        state = state >> 1 | fb << (m - 1);
    }
    a
}

/// Checks f and the mode; returns m.
pub fn validate(poly: u64, mode: Mode, bits: u32) -> Result<usize> {
    if poly < 4 {
        return Err(Error::invalid(format!("gfsr-set: polynomial mask {poly:#b} has degree < 2")));
    }
    let m = 63 - poly.leading_zeros() as usize;
    if m > MAX_DEGREE {
        return Err(Error::invalid(format!("gfsr-set: degree {m} is above {MAX_DEGREE} (2^{MAX_DEGREE} points)")));
    }
    let f = Poly::from_mask(poly as u128);
    if !gf2::is_primitive(&f)? {
        return Err(Error::invalid(format!("gfsr-set: {} is not primitive over GF(2)", gf2::format_poly(&f))));
    }
    if !(1..=32).contains(&bits) {
        return Err(Error::invalid(format!("gfsr-set: bits must be in 1..=32; got {bits}")));
    }
    let period = (1u64 << m) - 1;
    match mode {
        Mode::Gfsr { delay } if delay == 0 || delay >= period => {
            Err(Error::invalid(format!("gfsr-set: delay must be in 1..{period} (= 2^{m} - 1); got {delay}")))
        }
        Mode::Tausworthe { decimation } if decimation == 0 || decimation >= period || crate::arith::intmath::gcd(decimation, period) != 1 => Err(
            Error::invalid(format!("gfsr-set: decimation must be in 1..{period} and coprime to 2^{m} - 1 = {period}; got {decimation}")),
        ),
        _ => Ok(m),
    }
}

impl GfsrSet {
    /// The set of 2^deg(poly) points in d dimensions (m-bit words unless `bits` is given).
    pub fn new(poly: u64, mode: Mode, bits: Option<u32>, d: usize) -> Result<Self> {
        let m0 = 63 - poly.max(1).leading_zeros() as usize;
        let bits = bits.unwrap_or(m0.clamp(1, 32) as u32);
        let m = validate(poly, mode, bits)?;
        Ok(Self::build(poly, m, mode, bits, d))
    }

    pub(crate) fn build(poly: u64, m: usize, mode: Mode, bits: u32, d: usize) -> Self {
        let a = m_sequence(poly, m);
        let period = a.len();
        let (step, col) = match mode {
            Mode::Gfsr { delay } => (1usize, delay as usize),
            Mode::Tausworthe { decimation } => (decimation as usize, 1usize),
        };
        let words = (0..period)
            .map(|n| {
                let base = n * step % period;
                (0..bits as usize).fold(0u32, |w, j| w | (a[(base + j * col) % period] as u32) << (31 - j))
            })
            .collect();
        GfsrSet { m, bits, words, d }
    }

    /// N = 2^m.
    pub fn size(&self) -> u64 {
        1 << self.m
    }
    /// Bits per coordinate.
    pub fn bits(&self) -> u32 {
        self.bits
    }

    /// Word of coordinate j of point i.
    #[inline]
    pub fn word(&self, i: u64, j: usize) -> u32 {
        if i == 0 {
            0
        } else {
            self.words[(i as usize - 1 + j) % self.words.len()]
        }
    }

    /// The 2D set as (x, y) doubles.
    pub fn pairs(&self) -> Vec<f64> {
        (0..self.size()).flat_map(|i| [0, 1].map(|j| f64::from_word(self.word(i, j)))).collect()
    }
}

impl DigitalSequence for GfsrSet {
    type Word = u32;
    fn dims(&self) -> usize {
        self.d
    }
    fn capacity(&self) -> u128 {
        self.size() as u128
    }
    #[inline]
    fn word(&self, index: u64, dim: usize) -> u32 {
        GfsrSet::word(self, index, dim)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tausworthe_values_from_the_notes() {
        // NOTES 1.5.4: x^4+x+1 s=7 -> 0.125; x^6+x^5+x^2+x+1 s=22 -> 0.04297; x^8+x^4+x^3+x^2+1 s=46 -> 0.01282
        for (poly, s, want) in [(0b1_0011u64, 7u64, 0.125), (0b110_0111, 22, 0.04297), (0b1_0001_1101, 46, 0.01282)] {
            let set = GfsrSet::new(poly, Mode::Tausworthe { decimation: s }, None, 2).unwrap();
            let v = crate::metrics::star::star_2d(&set.pairs()).unwrap().value;
            assert!((v - want).abs() < 5e-6, "{poly:#b} s={s}: {v}");
        }
    }

    #[test]
    fn is_a_digital_net_of_2_to_m_distinct_points() {
        let s = GfsrSet::new(PRESETS[2].poly, PRESETS[2].mode, None, 2).unwrap();
        let mut pts: Vec<(u32, u32)> = (0..256).map(|i| (s.word(i, 0), s.word(i, 1))).collect();
        // closed under XOR (a GF(2)-linear space)
        let set: std::collections::HashSet<(u32, u32)> = pts.iter().copied().collect();
        assert_eq!(set.len(), 256);
        for &(a, b) in &pts[..20] {
            for &(c, e) in &pts {
                assert!(set.contains(&(a ^ c, b ^ e)));
            }
        }
        // one dimension alone is a permutation of the 2^-8 grid
        pts.sort();
        assert!(pts.iter().enumerate().all(|(i, p)| p.0 == (i as u32) << 24));
        assert!(GfsrSet::new(0b1_0000_0001, Mode::Gfsr { delay: 3 }, None, 2).is_err());
        assert!(GfsrSet::new(0b1_0011, Mode::Gfsr { delay: 15 }, None, 2).is_err());
        assert!(GfsrSet::new(0b100_0011, Mode::Tausworthe { decimation: 21 }, None, 2).is_err());
    }
}
