//! Stratified baselines of the paper: jittered sampling (one uniform point per cell of a k^d
//! grid) and N-rooks (Latin hypercube: one point per 1/N stratum in every dimension).

use crate::error::{Error, Result};
use crate::seq::Sequence;
use crate::util::hash::purpose::{STREAM_JITTER, STREAM_OA_PERM, STREAM_ROOKS_PERM};
use crate::util::hash::u64_to_unit_f64;
use crate::util::parallel::par_rows;
use crate::util::pcg::Pcg64;
use crate::util::word::FromUnit;

/// (a + u) / k for a stratum a of k and u in [0,1), kept inside [a/k, (a+1)/k).
#[inline(always)]
pub fn in_stratum(a: u64, u: f64, k: u64) -> f64 {
    let x = (a as f64 + u) / k as f64;
    let hi = (a + 1) as f64 / k as f64;
    if x >= hi {
        hi.next_down()
    } else {
        x
    }
}

/// One uniform point in each cell of a k^d grid (N = k^d); cell n has digits n = sum a_j k^j.
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::seq::{stratified::Jittered, Sequence};
/// let j = Jittered::new(16, 2, 7).unwrap(); // a 4 x 4 grid
/// let x = j.value(5, 0);
/// assert!((0.25..0.5).contains(&x)); // cell 5 has column 1
/// ```
pub struct Jittered {
    /// Dimensions.
    pub d: usize,
    /// Cells per side (N = k^d).
    pub k: u64,
    /// The PCG64 seed of the jitter.
    pub seed: u64,
}

impl Jittered {
    /// Checks that n = k^d for an integer k, or says which sizes near n are allowed.
    pub fn new(n: u64, d: usize, seed: u64) -> Result<Self> {
        if d == 0 {
            return Err(Error::invalid("jittered: d must be >= 1"));
        }
        let root = (n as f64).powf(1.0 / d as f64).round() as u64;
        for k in [root.saturating_sub(1), root, root.saturating_add(1)] {
            if (k as u128).checked_pow(d as u32) == Some(n as u128) {
                return Ok(Jittered { d, k, seed });
            }
        }
        let lo = (n as f64).powf(1.0 / d as f64).floor().max(1.0) as u64;
        let sizes = |k: u64| (k as u128).checked_pow(d as u32).map_or("too large".into(), |v| v.to_string());
        Err(Error::invalid(format!(
            "jittered needs N = k^d points (one per cell of a k^{d} grid); N={n} is not of the form k^{d}; nearest valid sizes: {} ({lo}^{d}) and {} ({}^{d})",
            sizes(lo),
            sizes(lo.saturating_add(1)),
            lo.saturating_add(1)
        )))
    }

    /// Cells start.. (cell n has base-k digits a_j, one per dimension).
    pub fn fill_units<T: FromUnit>(&self, start: u64, out: &mut [T]) {
        let d = self.d;
        par_rows(out, d, |first, rows| {
            let first = start + first;
            let mut g = Pcg64::at(self.seed, STREAM_JITTER, first as u128 * d as u128);
            for (r, row) in rows.chunks_exact_mut(d).enumerate() {
                let mut cell = first + r as u64;
                for o in row.iter_mut() {
                    let a = cell % self.k;
                    cell /= self.k;
                    *o = T::from_unit(in_stratum(a, g.next_f64(), self.k));
                }
            }
        });
    }
}

/// N-rooks / Latin hypercube: in every dimension one point per 1/N stratum, strata paired by
/// an independent random permutation per dimension (Shirley 1991; McKay et al. 1979).
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::seq::{stratified::NRooks, Sequence};
/// let r = NRooks::new(10, 2, 3).unwrap();
/// let mut strata: Vec<usize> = (0..10).map(|i| (r.value(i, 1) * 10.0) as usize).collect();
/// strata.sort();
/// assert_eq!(strata, (0..10).collect::<Vec<_>>()); // one point per stratum
/// ```
pub struct NRooks {
    /// Dimensions.
    pub d: usize,
    /// Points (and strata per dimension).
    pub n: u64,
    perms: Vec<Vec<u32>>,
    seed: u64,
    /// Each point at the centre of its stratum instead of uniform in it.
    pub centered: bool,
}

/// A seeded permutation of 0..n (Fisher-Yates on PCG64 stream `stream`).
fn permutation(n: u32, seed: u64, stream: u64) -> Vec<u32> {
    let mut g = Pcg64::new(seed, stream);
    let mut p: Vec<u32> = (0..n).collect();
    for i in (1..p.len()).rev() {
        let k = g.below(i as u64 + 1) as usize;
        p.swap(i, k);
    }
    p
}

impl NRooks {
    /// N points in d dimensions, the strata paired by seeded permutations.
    pub fn new(n: u64, d: usize, seed: u64) -> Result<Self> {
        if n > u32::MAX as u64 {
            return Err(Error::too_large(format!("n-rooks: N={n} exceeds the limit of {} points", u32::MAX)));
        }
        crate::util::limits::check_table(&format!("n-rooks with N={n} in d={d} (one permutation per dimension)"), n.saturating_mul(d as u64), 4)?;
        let perms = (0..d).map(|j| permutation(n as u32, seed, STREAM_ROOKS_PERM + j as u64)).collect();
        Ok(NRooks { d, n, perms, seed, centered: false })
    }

    /// A Latin hypercube of strength 2 (Tang 1993): N = p^2 points (p prime), d <= p + 1, whose
    /// every 2D projection has one point in each cell of the p x p grid, and every 1D
    /// projection one point per 1/N stratum. Built on Bose's orthogonal array OA(p^2, p + 1,
    /// p, 2): row (i, j) has symbols i, j, j + i, j + 2 i, ... (mod p); each column's symbols
    /// are permuted, and the p rows holding a symbol s take the strata s p .. s p + p - 1 in
    /// a seeded order.
    pub fn orthogonal(n: u64, d: usize, seed: u64) -> Result<Self> {
        let p = (n as f64).sqrt().round() as u64;
        if p * p != n || !crate::arith::factor::is_prime_u64(p) {
            return Err(Error::invalid(format!("n-rooks strength 2: n is not the square of a prime number (N = {n}; the Bose orthogonal array needs N = p^2, p prime)")));
        }
        if d as u64 > p + 1 {
            return Err(Error::invalid(format!("n-rooks strength 2: n is too small for d: N = {n} = {p}^2 allows d <= p + 1 = {}; got d = {d}", p + 1)));
        }
        crate::util::limits::check_table(&format!("n-rooks strength 2 with N={n} in d={d}"), n.saturating_mul(d as u64), 4)?;
        let (pu, nu) = (p as u32, n as u32);
        let perms = (0..d)
            .map(|k| {
                let stream = STREAM_OA_PERM + k as u64 * (p + 1);
                let symbols = permutation(pu, seed, stream);
                let levels: Vec<Vec<u32>> = (0..pu).map(|s| permutation(pu, seed, stream + 1 + s as u64)).collect();
                let mut seen = vec![0u32; p as usize];
                (0..nu)
                    .map(|r| {
                        let (i, j) = (r / pu, r % pu);
                        let sym = if k == 0 { i } else { (j as u64 + (k as u64 - 1) * i as u64) as u32 % pu };
                        let s = symbols[sym as usize];
                        let rank = seen[s as usize];
                        seen[s as usize] += 1;
                        s * pu + levels[s as usize][rank as usize]
                    })
                    .collect()
            })
            .collect();
        Ok(NRooks { d, n, perms, seed, centered: false })
    }

    /// The same strata with each point at its stratum's centre, (a + 1/2) / N.
    pub fn with_centering(mut self, centered: bool) -> Self {
        self.centered = centered;
        self
    }

    fn unit(&self, index: u64, dim: usize, u: f64) -> f64 {
        in_stratum(self.perms[dim][index as usize] as u64, if self.centered { 0.5 } else { u }, self.n)
    }

    /// Rows start.. of the set.
    pub fn fill_units<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        let rows = (out.len() / self.d.max(1)) as u64;
        if start + rows > self.n {
            return Err(Error::too_large(format!("n-rooks: rows {start}..{} exceed the N={} points of the set", start + rows, self.n)));
        }
        let d = self.d;
        par_rows(out, d, |first, chunk| {
            let first = start + first;
            let mut g = Pcg64::at(self.seed, STREAM_JITTER, first as u128 * d as u128);
            for (r, row) in chunk.chunks_exact_mut(d).enumerate() {
                let i = (first + r as u64) as usize;
                for (j, o) in row.iter_mut().enumerate() {
                    *o = T::from_unit(self.unit(i as u64, j, u64_to_unit_f64(g.next_u64())));
                }
            }
        });
        Ok(())
    }
}

impl Sequence for Jittered {
    fn dims(&self) -> usize {
        self.d
    }
    fn capacity(&self) -> u128 {
        (self.k as u128).pow(self.d as u32)
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        let a = (0..dim).fold(index, |c, _| c / self.k) % self.k;
        let u = Pcg64::at(self.seed, STREAM_JITTER, index as u128 * self.d as u128 + dim as u128).next_f64();
        in_stratum(a, u, self.k)
    }
    fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        crate::seq::check_range(self.capacity(), start, out.len() / self.d, "jittered")?;
        self.fill_units(start, out);
        Ok(())
    }
}

impl Sequence for NRooks {
    fn dims(&self) -> usize {
        self.d
    }
    fn capacity(&self) -> u128 {
        self.n as u128
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        let u = u64_to_unit_f64(Pcg64::at(self.seed, STREAM_JITTER, index as u128 * self.d as u128 + dim as u128).next_u64());
        self.unit(index, dim, u)
    }
    fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        self.fill_units(start, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jittered_sizes() {
        assert!(Jittered::new(64, 2, 0).is_ok());
        assert!(Jittered::new(64, 3, 0).is_ok());
        let e = Jittered::new(50, 2, 0).unwrap_err();
        assert!(e.message().contains("49") && e.message().contains("64"), "{e}");
    }

    #[test]
    fn jittered_one_per_cell() {
        let j = Jittered::new(27, 3, 5).unwrap();
        let mut out = vec![0.0f64; 81];
        j.fill_units(0, &mut out);
        let mut seen = [false; 27];
        for r in out.chunks(3) {
            let c = (r[0] * 3.0) as usize + 3 * (r[1] * 3.0) as usize + 9 * (r[2] * 3.0) as usize;
            assert!(!seen[c]);
            seen[c] = true;
        }
    }

    #[test]
    fn nrooks_one_per_row_and_column() {
        let r = NRooks::new(100, 4, 9).unwrap();
        let mut out = vec![0.0f64; 400];
        r.fill_units(0, &mut out).unwrap();
        for j in 0..4 {
            let mut seen = vec![false; 100];
            for row in out.chunks(4) {
                let s = (row[j] * 100.0) as usize;
                assert!(!seen[s]);
                seen[s] = true;
            }
        }
    }

    #[test]
    fn strength_two_stratifies_every_pair_of_dimensions() {
        for (p, d) in [(2u64, 3usize), (5, 6), (7, 4), (11, 12)] {
            let n = p * p;
            for centered in [false, true] {
                let r = NRooks::orthogonal(n, d, 3).unwrap().with_centering(centered);
                let mut out = vec![0.0f64; (n as usize) * d];
                r.fill_units(0, &mut out).unwrap();
                for j in 0..d {
                    // a Latin hypercube in every column
                    let mut s: Vec<usize> = out.chunks(d).map(|row| (row[j] * n as f64) as usize).collect();
                    s.sort();
                    assert_eq!(s, (0..n as usize).collect::<Vec<_>>(), "p={p} column {j}");
                    if centered {
                        assert!(out.chunks(d).all(|row| ((row[j] * n as f64).fract() - 0.5).abs() < 1e-9));
                    }
                    // every 2D projection covers the p x p grid once
                    for k in 0..j {
                        let mut cells: Vec<usize> = out.chunks(d).map(|row| (row[j] * p as f64) as usize * p as usize + (row[k] * p as f64) as usize).collect();
                        cells.sort();
                        assert_eq!(cells, (0..n as usize).collect::<Vec<_>>(), "p={p} columns {k},{j}");
                    }
                }
                // random access equals the bulk fill
                for (i, row) in out.chunks(d).enumerate() {
                    for (j, &v) in row.iter().enumerate() {
                        assert_eq!(r.value(i as u64, j).to_bits(), v.to_bits());
                    }
                }
            }
        }
        assert!(NRooks::orthogonal(16, 2, 1).unwrap_err().message().contains("not the square of a prime"));
        assert!(NRooks::orthogonal(5, 2, 1).unwrap_err().message().contains("not the square of a prime"));
        assert!(NRooks::orthogonal(9, 5, 1).unwrap_err().message().contains("too small for d"));
    }
}
