//! Rank-1 lattices: good lattice points, Korobov and CBC generating vectors, Fibonacci
//! lattices and the extensible lattice sequence.
//!
//! Point n of the N-point lattice with generating vector z is ({n z_1 / N}, ..., {n z_d / N}),
//! computed as the integer (n z_j mod N) divided by N once, so every coordinate is the correctly
//! rounded rational. Figures of merit (NOTES 1.6; Niederreiter 1992 ch. 5; Sloan & Joe 1994):
//! - Zaremba index rho(g) = min over nonzero (h1, h2), h1 + g h2 = 0 mod N, of
//!   max(1,|h1|) max(1,|h2|); larger is better. The minimum is attained at a convergent
//!   denominator of g/N, so it costs O(log N).
//! - P_2 = -1 + (1/N) sum_k prod_j [1 + 2 pi^2 B_2({k z_j / N})], B_2(x) = x^2 - x + 1/6;
//!   smaller is better.
//! - Minimum toroidal distance between points (the shortest vector of the lattice (1, g)/N + Z^2,
//!   by Lagrange-Gauss reduction); larger is better.
//! - Exact star discrepancy (`discrepancy::star_2d`); smaller is better.

use crate::error::{Error, Result};
use crate::arith::intmath;
use crate::randomize::CranleyPatterson;
use crate::util::word::FromUnit;
use std::sync::OnceLock;

/// The largest N for lattice point sets (n z mod N is computed in u128).
pub const MAX_N: u64 = 1 << 53;

/// An N-point rank-1 lattice, optionally shifted modulo 1.
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::seq::{lattice::Lattice, Sequence};
/// let l = Lattice::new(8, vec![1, 3], None).unwrap();
/// assert_eq!(l.value(3, 1), 1.0 / 8.0); // 3 * 3 mod 8 = 1
/// ```
pub struct Lattice {
    n: u64,
    z: Vec<u64>,
    shift: Option<CranleyPatterson>,
}

/// Checks a generating vector for N points.
pub fn check_vector(n: u64, z: &[u64]) -> Result<()> {
    if !(1..=MAX_N).contains(&n) {
        return Err(Error::invalid(format!("lattice: N must be in 1..=2^53; got {n}")));
    }
    for (j, &zj) in z.iter().enumerate() {
        if n > 1 && (zj == 0 || zj >= n) {
            return Err(Error::invalid(format!("lattice: component {j} of the generating vector is {zj}; allowed 1..{n} (1..N-1)")));
        }
        if intmath::gcd(zj, n) != 1 {
            return Err(Error::invalid(format!(
                "lattice: component {j} = {zj} shares the factor {} with N = {n}; every component must be coprime to N, or the points repeat",
                intmath::gcd(zj, n)
            )));
        }
    }
    Ok(())
}

impl Lattice {
    /// The lattice of N points with generating vector z, optionally shifted.
    pub fn new(n: u64, z: Vec<u64>, shift: Option<CranleyPatterson>) -> Result<Self> {
        check_vector(n, &z)?;
        Ok(Lattice { n, z, shift })
    }
    /// The same lattice under another shift.
    pub fn with_shift(&self, shift: Option<CranleyPatterson>) -> Self {
        Lattice { n: self.n, z: self.z.clone(), shift }
    }
    /// The generating vector.
    pub fn vector(&self) -> &[u64] {
        &self.z
    }
    /// N.
    pub fn size(&self) -> u64 {
        self.n
    }

    /// Rows start.. into `out` (row-major n x d), in parallel.
    pub fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) {
        let d = self.z.len();
        let nf = self.n as f64;
        crate::util::parallel::par_rows(out, d, |first, rows| {
            // residues r_j = i z_j mod N, stepped by one addition per row
            let i0 = (start + first) as u128;
            let mut r: Vec<u64> = self.z.iter().map(|&zj| ((i0 * zj as u128) % self.n as u128) as u64).collect();
            let z: Vec<u64> = self.z.iter().map(|&zj| zj % self.n).collect();
            for row in rows.chunks_exact_mut(d) {
                for (j, o) in row.iter_mut().enumerate() {
                    let x = r[j] as f64 / nf;
                    *o = T::from_unit(match &self.shift {
                        None => x,
                        Some(s) => s.apply(x, j),
                    });
                    r[j] += z[j];
                    if r[j] >= self.n {
                        r[j] -= self.n;
                    }
                }
            }
        });
    }
}

/// The Fibonacci numbers up to 2^53 (F_1 = F_2 = 1).
pub fn fibonacci_numbers() -> Vec<u64> {
    let mut f = vec![1u64, 1];
    while *f.last().unwrap() < MAX_N {
        let k = f.len();
        f.push(f[k - 1] + f[k - 2]);
    }
    f
}

/// The Fibonacci lattice generator for N = F_k: g = F_{k-1}; an error naming the nearest F_k.
pub fn fibonacci_generator(n: u64) -> Result<u64> {
    let f = fibonacci_numbers();
    match f.iter().position(|&x| x == n) {
        Some(k) if n >= 2 => Ok(f[k - 1]),
        _ => {
            let above = f.iter().copied().find(|&x| x > n).unwrap_or(n);
            let below = f.iter().copied().rev().find(|&x| x < n && x >= 2).unwrap_or(2);
            Err(Error::invalid(format!("fibonacci: N must be a Fibonacci number >= 2; nearest: {below}, {above}")))
        }
    }
}

/// Korobov vector (1, a, a^2, ...) mod N.
pub fn korobov_vector(n: u64, a: u64, d: usize) -> Vec<u64> {
    let mut z = Vec::with_capacity(d);
    let mut x = 1 % n.max(1);
    for _ in 0..d {
        z.push(x);
        x = (x as u128 * a as u128 % n as u128) as u64;
    }
    z
}

/// The shipped embedded lattice vector (Kuo's lattice-33002-1024-1048576.9125; see
/// data/lattice/README.md), for N = 2^10 .. 2^20.
pub fn kuo_vector() -> &'static [u64] {
    static V: OnceLock<Vec<u64>> = OnceLock::new();
    V.get_or_init(|| {
        include_str!("../../data/lattice/kuo-lattice-33002-1024-1048576.9125.txt")
            .lines()
            .filter(|l| !l.trim().is_empty())
            .map(|l| l.trim().parse().expect("shipped vector parses"))
            .collect()
    })
}

/// Bits of the shipped vector's index range (2^20 points).
pub const KUO_BITS: u32 = 20;

/// An extensible rank-1 lattice sequence: point i is {phi_2(i) z}, phi_2 the base-2 radical
/// inverse with `bits` digits, so the first 2^k points are the 2^k-point lattice for each k.
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::seq::{lattice::LatticeSequence, Sequence};
/// let s = LatticeSequence::new(vec![1, 5], 4, None).unwrap();
/// assert_eq!(s.value(1, 0), 0.5); // phi_2(1) = 1/2
/// ```
pub struct LatticeSequence {
    z: Vec<u64>,
    bits: u32,
    shift: Option<CranleyPatterson>,
}

impl LatticeSequence {
    /// The sequence {phi_2(i) z} with `bits` index bits, optionally shifted.
    pub fn new(z: Vec<u64>, bits: u32, shift: Option<CranleyPatterson>) -> Result<Self> {
        if !(1..=52).contains(&bits) {
            return Err(Error::invalid(format!("lattice-sequence: bits must be in 1..=52; got {bits}")));
        }
        let n = 1u64 << bits;
        for (j, &zj) in z.iter().enumerate() {
            if zj % 2 == 0 || zj >= n {
                return Err(Error::invalid(format!("lattice-sequence: component {j} = {zj} must be odd and below 2^{bits}")));
            }
        }
        Ok(LatticeSequence { z, bits, shift })
    }
    /// Points in the sequence (2^bits).
    pub fn capacity(&self) -> u64 {
        1 << self.bits
    }
    /// Dimensions.
    pub fn dims(&self) -> usize {
        self.z.len()
    }
    /// The same sequence under another shift.
    pub fn with_shift(&self, shift: Option<CranleyPatterson>) -> Self {
        LatticeSequence { z: self.z.clone(), bits: self.bits, shift }
    }
    /// Rows start.. into `out` (row-major n x d), in parallel.
    pub fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) {
        let d = self.z.len();
        let scale = 1.0 / (1u64 << self.bits) as f64;
        let bits = self.bits;
        crate::util::parallel::par_rows(out, d, |first, rows| {
            for (r, row) in rows.chunks_exact_mut(d).enumerate() {
                let i = start + first + r as u64;
                let rev = i.reverse_bits() >> (64 - bits);
                for (j, o) in row.iter_mut().enumerate() {
                    // the low `bits` bits of rev * z: wrapping u64 arithmetic keeps them exactly
                    let k = rev.wrapping_mul(self.z[j]) & ((1u64 << bits) - 1);
                    let x = k as f64 * scale;
                    *o = T::from_unit(match &self.shift {
                        None => x,
                        Some(s) => s.apply(x, j),
                    });
                }
            }
        });
    }
}

impl crate::seq::Sequence for Lattice {
    fn dims(&self) -> usize {
        self.z.len()
    }
    fn capacity(&self) -> u128 {
        self.n as u128
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        let r = (index as u128 * self.z[dim] as u128 % self.n as u128) as u64;
        let x = r as f64 / self.n as f64;
        self.shift.as_ref().map_or(x, |s| s.apply(x, dim))
    }
    fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        Lattice::fill(self, start, out);
        Ok(())
    }
}

impl crate::seq::Sequence for LatticeSequence {
    fn dims(&self) -> usize {
        self.z.len()
    }
    fn capacity(&self) -> u128 {
        1u128 << self.bits
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        let rev = index.reverse_bits() >> (64 - self.bits);
        let k = rev.wrapping_mul(self.z[dim]) & ((1u64 << self.bits) - 1);
        let x = k as f64 * (1.0 / (1u64 << self.bits) as f64);
        self.shift.as_ref().map_or(x, |s| s.apply(x, dim))
    }
    fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        LatticeSequence::fill(self, start, out);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_lie_on_the_lattice() {
        let l = Lattice::new(64, vec![1, 19, 27], None).unwrap();
        let mut out = vec![0.0f64; 64 * 3];
        l.fill(0, &mut out);
        for (i, row) in out.chunks(3).enumerate() {
            for (j, &x) in row.iter().enumerate() {
                let k = (x * 64.0).round() as u64;
                assert_eq!(x * 64.0, k as f64);
                assert_eq!(k, i as u64 * [1, 19, 27][j] % 64);
            }
        }
        assert!(Lattice::new(64, vec![1, 18], None).unwrap_err().message().contains("coprime"));
        assert!(Lattice::new(64, vec![1, 65], None).is_err());
    }

    #[test]
    fn lattice_sequence_prefixes_are_lattices() {
        let z: Vec<u64> = kuo_vector()[..4].to_vec();
        let s = LatticeSequence::new(z.clone(), KUO_BITS, None).unwrap();
        let mut out = vec![0.0f64; 1024 * 4];
        s.fill(0, &mut out);
        for k in [1u32, 4, 10] {
            let n = 1usize << k;
            let mut got: Vec<Vec<u64>> = out[..n * 4].chunks(4).map(|r| r.iter().map(|&x| (x * n as f64) as u64).collect()).collect();
            let mut want: Vec<Vec<u64>> = (0..n as u64).map(|i| z.iter().map(|&zj| i * zj % n as u64).collect()).collect();
            got.sort();
            want.sort();
            assert_eq!(got, want, "first 2^{k} points");
        }
    }
}
