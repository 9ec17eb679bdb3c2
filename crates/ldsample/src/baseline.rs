//! The comparison patterns of the paper: pseudo-random points (a modern PCG64 and the ANSI C
//! `rand()` of the paper's era), jittered (stratified) sampling and N-rooks (Latin hypercube).

use crate::error::{Error, Result};
use crate::parallel::par_rows;
use crate::rng::{u64_to_unit_f64, Pcg64};
use crate::word::FromUnit;

/// Streams of the PCG64 generator, one per purpose.
const STREAM_RANDOM: u64 = 0;
const STREAM_JITTER: u64 = 1;
const STREAM_ROOKS_PERM: u64 = 1 << 32;

/// Independent uniform points from PCG64: coordinate j of point i is output i*d + j.
#[derive(Debug, Clone)]
pub struct Random {
    pub d: usize,
    pub seed: u64,
}

impl Random {
    pub fn fill_words(&self, start: u64, out: &mut [u64]) {
        let d = self.d as u128;
        par_rows(out, self.d, |first, rows| {
            let mut g = Pcg64::at(self.seed, STREAM_RANDOM, (start + first) as u128 * d);
            rows.iter_mut().for_each(|o| *o = g.next_u64());
        });
    }

    pub fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) {
        let d = self.d as u128;
        par_rows(out, self.d, |first, rows| {
            let mut g = Pcg64::at(self.seed, STREAM_RANDOM, (start + first) as u128 * d);
            rows.iter_mut().for_each(|o| *o = T::from_unit(g.next_f64()));
        });
    }
}

/// The ANSI C (X3.159-1989) example `rand()`: next = next * 1103515245 + 12345 (mod 2^32),
/// output (next / 65536) mod 32768. `srand(seed)` sets next = seed; C's default seed is 1.
#[derive(Debug, Clone)]
pub struct AnsiRand {
    pub d: usize,
    pub seed: u32,
}

const ANSI_A: u32 = 1_103_515_245;
const ANSI_C: u32 = 12_345;

impl AnsiRand {
    /// The LCG state after `k` calls from `seed` (O(log k) affine powering).
    pub fn state_after(seed: u32, k: u64) -> u32 {
        let (mult, plus) = crate::rng::lcg_jump(ANSI_A as u128, ANSI_C as u128, k as u128);
        (mult as u32).wrapping_mul(seed).wrapping_add(plus as u32)
    }

    /// Raw `rand()` values 0..=32767, call i*d + j for coordinate j of point i.
    pub fn fill_words(&self, start: u64, out: &mut [u32]) {
        let d = self.d as u64;
        par_rows(out, self.d, |first, rows| {
            let mut next = Self::state_after(self.seed, (start + first) * d);
            for o in rows.iter_mut() {
                next = next.wrapping_mul(ANSI_A).wrapping_add(ANSI_C);
                *o = (next >> 16) & 0x7fff;
            }
        });
    }

    /// Points rand() / 32768.0, as a program of the paper's era computed them.
    pub fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) {
        let d = self.d as u64;
        par_rows(out, self.d, |first, rows| {
            let mut next = Self::state_after(self.seed, (start + first) * d);
            for o in rows.iter_mut() {
                next = next.wrapping_mul(ANSI_A).wrapping_add(ANSI_C);
                *o = T::from_unit(((next >> 16) & 0x7fff) as f64 / 32768.0);
            }
        });
    }
}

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
pub struct Jittered {
    pub d: usize,
    pub k: u64,
    pub seed: u64,
}

impl Jittered {
    /// Checks that n = k^d for an integer k, or says which sizes near n are allowed.
    pub fn new(n: u64, d: usize, seed: u64) -> Result<Self> {
        if d == 0 {
            return Err(Error::invalid("jittered: d must be >= 1"));
        }
        let root = (n as f64).powf(1.0 / d as f64).round() as u64;
        for k in [root.saturating_sub(1), root, root + 1] {
            if (k as u128).checked_pow(d as u32) == Some(n as u128) {
                return Ok(Jittered { d, k, seed });
            }
        }
        let lo = (n as f64).powf(1.0 / d as f64).floor().max(1.0) as u64;
        let sizes = |k: u64| (k as u128).checked_pow(d as u32).map_or("too large".into(), |v| v.to_string());
        Err(Error::invalid(format!(
            "jittered needs N = k^d points (one per cell of a k^{d} grid); N={n} is not of the form k^{d}; nearest valid sizes: {} ({lo}^{d}) and {} ({}^{d})",
            sizes(lo),
            sizes(lo + 1),
            lo + 1
        )))
    }

    pub fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) {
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
pub struct NRooks {
    pub d: usize,
    pub n: u64,
    perms: Vec<Vec<u32>>,
    seed: u64,
}

impl NRooks {
    pub fn new(n: u64, d: usize, seed: u64) -> Result<Self> {
        if n > u32::MAX as u64 {
            return Err(Error::too_large(format!("n-rooks: N={n} exceeds the limit of {} points", u32::MAX)));
        }
        let perms = (0..d)
            .map(|j| {
                let mut g = Pcg64::new(seed, STREAM_ROOKS_PERM + j as u64);
                let mut p: Vec<u32> = (0..n as u32).collect();
                for i in (1..p.len()).rev() {
                    let k = g.below(i as u64 + 1) as usize;
                    p.swap(i, k);
                }
                p
            })
            .collect();
        Ok(NRooks { d, n, perms, seed })
    }

    pub fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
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
                    *o = T::from_unit(in_stratum(self.perms[j][i] as u64, u64_to_unit_f64(g.next_u64()), self.n));
                }
            }
        });
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ansi_rand_golden() {
        // NOTES 1.1: with seed 1 the first outputs are 16838, 5758, 10113, 17515, 31051, ...
        let g = AnsiRand { d: 1, seed: 1 };
        let mut out = vec![0u32; 10];
        g.fill_words(0, &mut out);
        assert_eq!(out, vec![16838, 5758, 10113, 17515, 31051, 5627, 23010, 7419, 16212, 4086]);
        let mut tail = vec![0u32; 3];
        g.fill_words(7, &mut tail);
        assert_eq!(tail, vec![7419, 16212, 4086]);
    }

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
        j.fill(0, &mut out);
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
        r.fill(0, &mut out).unwrap();
        for j in 0..4 {
            let mut seen = vec![false; 100];
            for row in out.chunks(4) {
                let s = (row[j] * 100.0) as usize;
                assert!(!seen[s]);
                seen[s] = true;
            }
        }
    }
}
