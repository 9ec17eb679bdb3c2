//! Halton sequences and Hammersley point sets over prime-base radical inverses, with their
//! randomizations: random digit permutations, nested (Owen) scrambling and Cranley-Patterson
//! rotation.

use crate::error::{Error, Result};
use crate::parallel::par_rows;
use crate::radical::{first_primes, Base, DigitPerm, Odometer};
use crate::rng::{hash2, hash3, permute, u64_to_unit_f64};
use crate::scramble::owen64;
use crate::word::FromUnit;

/// The randomizations of a radical-inverse construction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RadicalKind {
    None,
    /// One random permutation of the digits 0..b-1 per digit position and dimension.
    DigitPermutation,
    /// Nested uniform scrambling: the permutation of digit i depends on digits 0..i-1.
    Owen,
    /// A random toroidal shift per dimension (Cranley & Patterson 1976).
    CranleyPatterson,
}

impl RadicalKind {
    pub const NAMES: [&'static str; 4] = ["none", "digit-permutation", "owen", "cranley-patterson"];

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

const PURPOSE_PERM: u64 = 0x5045_524d;
const PURPOSE_OWEN_RAD: u64 = 0x4f57_4e52;
const PURPOSE_CP: u64 = 0x4350;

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

/// Halton (fraction = None) or Hammersley (fraction = Some(N): dimension 0 is n/N).
#[derive(Debug, Clone)]
pub struct Radical {
    name: &'static str,
    d: usize,
    fraction: Option<u64>,
    bases: Vec<Base>,
    kind: RadicalKind,
    perms: Vec<DigitPerm>,
    keys: Vec<u64>,
    shifts: Vec<f64>,
}

impl Radical {
    /// The Halton sequence in bases 2, 3, 5, ... (one prime per dimension).
    pub fn halton(d: usize, kind: RadicalKind, seed: u64) -> Result<Self> {
        Self::build("halton", d, None, kind, seed)
    }

    /// The n_total-point Hammersley set: (n/N, phi_2(n), phi_3(n), ...).
    pub fn hammersley(n_total: u64, d: usize, kind: RadicalKind, seed: u64) -> Result<Self> {
        if n_total == 0 {
            return Err(Error::invalid("hammersley: the set size N must be >= 1"));
        }
        Self::build("hammersley", d, Some(n_total), kind, seed)
    }

    fn build(name: &'static str, d: usize, fraction: Option<u64>, kind: RadicalKind, seed: u64) -> Result<Self> {
        if d == 0 {
            return Err(Error::invalid(format!("{name}: d must be >= 1")));
        }
        let radical_dims = if fraction.is_some() { d - 1 } else { d };
        let bases: Vec<Base> = first_primes(radical_dims, name)?.iter().map(|&p| Base::new(p)).collect();
        let keys: Vec<u64> = (0..d).map(|j| hash3(seed, PURPOSE_OWEN_RAD, j as u64)).collect();
        let perms = match kind {
            RadicalKind::DigitPermutation => bases
                .iter()
                .enumerate()
                .map(|(j, b)| DigitPerm { keys: (0..b.k).map(|i| hash3(seed, PURPOSE_PERM, ((j as u64) << 8) | i as u64)).collect() })
                .collect(),
            _ => Vec::new(),
        };
        let shifts = (0..d).map(|j| u64_to_unit_f64(hash3(seed, PURPOSE_CP, j as u64))).collect();
        Ok(Radical { name, d, fraction, bases, kind, perms, keys, shifts })
    }

    pub fn dim(&self) -> usize {
        self.d
    }

    /// How many points exist: N for Hammersley; for Halton the index where some base runs out
    /// of exact digits (at least 2^32 for every supported base).
    pub fn capacity(&self) -> u64 {
        if let Some(n) = self.fraction {
            return n;
        }
        self.bases
            .iter()
            .map(|b| if b.b == 2 && self.kind == RadicalKind::Owen { u64::MAX } else { b.capacity })
            .min()
            .unwrap_or(u64::MAX)
    }

    fn check_range(&self, start: u64, n: u64) -> Result<()> {
        let cap = self.capacity();
        if start as u128 + n as u128 > cap as u128 {
            let what = if self.fraction.is_some() { "points in the set" } else { "exactly representable points" };
            return Err(Error::too_large(format!("{}: start={start} + n={n} exceeds the {cap} {what}", self.name)));
        }
        Ok(())
    }

    /// The fraction coordinate n/N, randomized as the rest of the point.
    #[inline]
    fn fraction_value(&self, n: u64, total: u64) -> f64 {
        match self.kind {
            RadicalKind::None | RadicalKind::CranleyPatterson => n as f64 / total as f64,
            RadicalKind::DigitPermutation | RadicalKind::Owen if total.is_power_of_two() => {
                // n/N is the m-digit binary fraction of n: scramble its digits like a base-2 word.
                let m = total.trailing_zeros();
                let w = if m == 0 { 0 } else { n << (64 - m) };
                let s = if self.kind == RadicalKind::Owen { owen64(w, self.keys[0]) } else { w ^ self.keys[0] };
                u64_to_unit_f64(s)
            }
            _ => {
                // Not a digit expansion: jitter within the point's stratum [n/N, (n+1)/N).
                let x = (n as f64 + u64_to_unit_f64(hash2(self.keys[0], n))) / total as f64;
                if x >= 1.0 {
                    1.0f64.next_down()
                } else {
                    x
                }
            }
        }
    }

    /// Owen-scrambled radical inverse of n in one base.
    #[inline]
    fn owen_value(base: &Base, key: u64, n: u64) -> f64 {
        if base.b == 2 {
            return u64_to_unit_f64(owen64(n.reverse_bits(), key));
        }
        let b = base.b as u64;
        let (mut rest, mut prefix, mut pw, mut r) = (n, 0u64, 1u64, 0u64);
        for i in 0..base.k {
            let a = (rest % b) as u32;
            rest /= b;
            let v = permute(a, base.b, hash3(key, i as u64, prefix));
            r += v as u64 * base.weights[i];
            prefix += a as u64 * pw;
            pw *= b;
        }
        r as f64 / base.scale
    }

    /// Points start..start+n into `out` (row-major n x d), in parallel.
    pub fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        let d = self.d;
        let n = (out.len() / d) as u64;
        self.check_range(start, n)?;
        let off = self.fraction.is_some() as usize;
        par_rows(out, d, |first, rows| {
            let first = start + first;
            if self.kind == RadicalKind::Owen {
                for (r, row) in rows.chunks_exact_mut(d).enumerate() {
                    let idx = first + r as u64;
                    if let Some(total) = self.fraction {
                        row[0] = T::from_unit(self.fraction_value(idx, total));
                    }
                    for (j, base) in self.bases.iter().enumerate() {
                        row[j + off] = T::from_unit(Self::owen_value(base, self.keys[j + off], idx));
                    }
                }
                return;
            }
            let mut odo: Vec<Odometer> = self
                .bases
                .iter()
                .enumerate()
                .map(|(j, b)| Odometer::new(b, self.perms.get(j), first))
                .collect();
            let cp = self.kind == RadicalKind::CranleyPatterson;
            for (r, row) in rows.chunks_exact_mut(d).enumerate() {
                if let Some(total) = self.fraction {
                    let x = self.fraction_value(first + r as u64, total);
                    row[0] = T::from_unit(if cp { toroidal_shift(x, self.shifts[0]) } else { x });
                }
                for (j, o) in odo.iter_mut().enumerate() {
                    let x = o.value();
                    row[j + off] = T::from_unit(if cp { toroidal_shift(x, self.shifts[j + off]) } else { x });
                    o.step();
                }
            }
        });
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(r: &Radical, n: usize) -> Vec<f64> {
        let mut out = vec![0.0; n * r.dim()];
        r.fill(0, &mut out).unwrap();
        out
    }

    #[test]
    fn golden_halton() {
        let h = Radical::halton(2, RadicalKind::None, 0).unwrap();
        let p = pts(&h, 4);
        assert_eq!(p, vec![0.0, 0.0, 0.5, 1.0 / 3.0, 0.25, 2.0 / 3.0, 0.75, 1.0 / 9.0]);
    }

    #[test]
    fn golden_hammersley() {
        let h = Radical::hammersley(4, 3, RadicalKind::None, 0).unwrap();
        let p = pts(&h, 4);
        assert_eq!(p, vec![0.0, 0.0, 0.0, 0.25, 0.5, 1.0 / 3.0, 0.5, 0.25, 2.0 / 3.0, 0.75, 0.75, 1.0 / 9.0]);
    }

    #[test]
    fn randomized_points_stay_in_unit_cube_and_strata() {
        for kind in [RadicalKind::DigitPermutation, RadicalKind::Owen, RadicalKind::CranleyPatterson] {
            let h = Radical::halton(5, kind, 7).unwrap();
            let p = pts(&h, 3 * 3 * 3 * 9);
            assert!(p.iter().all(|&x| (0.0..1.0).contains(&x)));
            if kind != RadicalKind::CranleyPatterson {
                // the first 3^3 points hit each third-width stratum of base 3 nine... exactly once per 1/27
                let mut c = [0u32; 27];
                for r in 0..27 {
                    c[(p[r * 5 + 1] * 27.0) as usize] += 1;
                }
                assert!(c.iter().all(|&x| x == 1), "{kind:?}");
            }
        }
    }

    #[test]
    fn hammersley_range_is_checked() {
        let h = Radical::hammersley(10, 2, RadicalKind::None, 0).unwrap();
        let mut out = vec![0.0; 22];
        assert!(h.fill(0, &mut out).is_err());
        let mut out = vec![0.0; 10];
        assert!(h.fill(5, &mut out).is_ok());
    }
}
