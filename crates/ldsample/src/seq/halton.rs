//! Halton sequences and Hammersley point sets over prime-base radical inverses, with their
//! randomizations: random digit permutations, nested (Owen) scrambling and Cranley-Patterson
//! rotation.

use crate::error::{Error, Result};
use crate::util::parallel::par_rows;
use crate::arith::radical::{first_primes, numerator, zero_tails, Base, DigitPerm, LowTable, Odometer};
use crate::randomize::cranley_patterson::toroidal_shift;
use crate::randomize::owen::{owen64, owen_radical, owen_radical_keys, OWEN_CAPACITY};
use crate::randomize::{CranleyPatterson, DigitPermutation, RadicalKind};
use crate::util::hash::{hash2, hash3, purpose, u64_to_unit_f64};
use crate::util::word::FromUnit;

/// The Halton sequence (fraction = None) or the Hammersley set (fraction = Some(N): dimension
/// 0 is n/N), with one radical-inverse randomization.
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::randomize::RadicalKind;
/// use ldsample::seq::{halton::Halton, Sequence};
/// let h = Halton::halton(2, RadicalKind::None, 0).unwrap();
/// assert_eq!(h.value(3, 1), 1.0 / 9.0); // phi_3(3) = 1/9
/// let mut rows = vec![0.0f64; 4 * 2];
/// Sequence::fill(&h, 0, &mut rows).unwrap();
/// assert_eq!(rows[3 * 2 + 1], 1.0 / 9.0);
/// ```
pub struct Halton {
    name: &'static str,
    d: usize,
    fraction: Option<u64>,
    bases: Vec<Base>,
    kind: RadicalKind,
    perms: Vec<DigitPerm>,
    tables: Vec<LowTable>,
    /// Digit permutation, built for bulk fills: per radical dimension, what the digit 0 adds
    /// from each position on ([`zero_tails`]), so random access stops at an index's last digit.
    zeros: Vec<Vec<u64>>,
    /// Owen: per radical dimension, one key per digit position (the last is the tail's).
    owen_keys: Vec<Vec<u64>>,
    keys: Vec<u64>,
    shifts: CranleyPatterson,
}

impl Halton {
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
        let plain_tables = if kind == RadicalKind::Owen || kind == RadicalKind::DigitPermutation {
            Vec::new()
        } else {
            bases.iter().map(|b| LowTable::new(b, None)).collect()
        };
        let empty = CranleyPatterson::from_shifts(Vec::new());
        let h = Halton { name, d, fraction, bases, kind, perms: Vec::new(), tables: plain_tables, zeros: Vec::new(), owen_keys: Vec::new(), keys: Vec::new(), shifts: empty };
        let mut h = h.reseeded(seed);
        if kind == RadicalKind::DigitPermutation {
            // a generator built for bulk fills gets its permutations written out and its
            // permuted low-digit tables up front
            h.perms = std::mem::take(&mut h.perms).into_iter().zip(&h.bases).map(|(p, b)| p.tabulated(b.b)).collect();
            h.tables = h.bases.iter().enumerate().map(|(j, b)| LowTable::new(b, h.perms.get(j))).collect();
            h.zeros = h.perms.iter().zip(&h.bases).map(|(p, b)| zero_tails(b, p)).collect();
        }
        Ok(h)
    }

    /// The same construction under another seed: only the keyed parts are rebuilt (the bases
    /// and the unpermuted digit tables are kept; permuted ones are not rebuilt, the fill then
    /// steps an odometer instead), so a per-pixel reseeding is cheap. Bit-identical (tested).
    pub fn reseeded(&self, seed: u64) -> Self {
        let (d, fraction, kind) = (self.d, self.fraction, self.kind);
        let bases = &self.bases;
        let keys: Vec<u64> = (0..d).map(|j| hash3(seed, purpose::OWEN_RADICAL, j as u64)).collect();
        let perms: Vec<DigitPerm> = match kind {
            RadicalKind::DigitPermutation => {
                let dp = DigitPermutation::new(seed);
                bases.iter().enumerate().map(|(j, b)| dp.for_dim(j, b)).collect()
            }
            _ => Vec::new(),
        };
        let shifts = CranleyPatterson::with_purpose(seed, d, purpose::CRANLEY_PATTERSON_RADICAL);
        let tables = match kind {
            RadicalKind::Owen => Vec::new(),
            RadicalKind::DigitPermutation => Vec::new(),
            _ => self.tables.clone(),
        };
        let owen_keys = if kind == RadicalKind::Owen {
            bases.iter().enumerate().map(|(j, b)| owen_radical_keys(seed, j + fraction.is_some() as usize, b.b)).collect()
        } else {
            Vec::new()
        };
        Halton { name: self.name, d, fraction, bases: bases.clone(), kind, perms, tables, zeros: Vec::new(), owen_keys, keys, shifts }
    }

    /// Dimensions.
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
            .map(|b| if self.kind == RadicalKind::Owen { OWEN_CAPACITY.min(b.capacity) } else { b.capacity })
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
                        row[j + off] = T::from_unit(owen_radical(base, &self.owen_keys[j], idx));
                    }
                }
                return;
            }
            let m = rows.len() / d;
            let cp = self.kind == RadicalKind::CranleyPatterson;
            // rows in blocks: every column's values for the block into lanes (`values`, column
            // by column), then the block's rows written in order (3.3 to 2.3 ns per coordinate
            // at d = 32 against writing each column with stride d)
            let nr = self.bases.len();
            let block = (4096 / nr.max(1)).clamp(8, 256);
            let mut columns: Vec<Column> = self.bases.iter().enumerate().map(|(j, base)| Column::new(base, self.tables.get(j), self.perms.get(j), first)).collect();
            let shifts: Vec<f64> = (0..nr).map(|j| if cp { self.shifts.shifts()[j + off] } else { 0.0 }).collect();
            let mut values = vec![0.0f64; block * nr];
            let mut nums = vec![0u64; block];
            for r0 in (0..m).step_by(block) {
                let len = block.min(m - r0);
                for (column, lane) in columns.iter_mut().zip(values.chunks_exact_mut(block)) {
                    column.next(&mut lane[..len], &mut nums[..len]);
                }
                for (i, row) in rows[r0 * d..(r0 + len) * d].chunks_exact_mut(d).enumerate() {
                    if let Some(total) = self.fraction {
                        let x = self.fraction_value(first + (r0 + i) as u64, total);
                        row[0] = T::from_unit(if cp { self.shifts.apply(x, 0) } else { x });
                    }
                    let row = &mut row[off..off + nr];
                    debug_assert!(i < block && values.len() == nr * block);
                    // SAFETY (both loops): j < nr and i < block, so j * block + i < values.len()
                    if cp {
                        for (j, (o, &s)) in row.iter_mut().zip(&shifts).enumerate() {
                            let x = unsafe { *values.get_unchecked(j * block + i) };
                            *o = T::from_unit(toroidal_shift(x, s));
                        }
                    } else {
                        for (j, o) in row.iter_mut().enumerate() {
                            *o = T::from_unit(unsafe { *values.get_unchecked(j * block + i) });
                        }
                    }
                }
            }
        });
        Ok(())
    }
}

/// One radical dimension's values for consecutive indices: the low digits from a table, the
/// high digits from an odometer stepped once per table; without a table (a reseeded per-pixel
/// copy) one odometer stepped per index, which gives the same integer numerators.
struct Column<'a> {
    base: &'a Base,
    table: Option<&'a LowTable>,
    high: Odometer<'a>,
    low: usize,
    numerator: u64,
}

impl<'a> Column<'a> {
    fn new(base: &'a Base, table: Option<&'a LowTable>, perm: Option<&'a DigitPerm>, first: u64) -> Self {
        match table {
            Some(t) => {
                let high = Odometer::from_position(base, perm, first / t.size, t.k);
                let numerator = high.numerator();
                Column { base, table, high, low: (first % t.size) as usize, numerator }
            }
            None => Column { base, table, high: Odometer::new(base, perm, first), low: 0, numerator: 0 },
        }
    }

    /// The next out.len() values (`nums`: scratch of the same length).
    #[inline]
    fn next(&mut self, out: &mut [f64], nums: &mut [u64]) {
        let Some(table) = self.table else {
            for o in out.iter_mut() {
                *o = self.high.value();
                self.high.step();
            }
            return;
        };
        // the numerators first, run by run; then one pass of quotients over all of them
        let mut r = 0;
        while r < out.len() {
            let run = (out.len() - r).min(table.size as usize - self.low);
            for (o, &t) in nums[r..r + run].iter_mut().zip(&table.t[self.low..self.low + run]) {
                *o = self.numerator + t;
            }
            r += run;
            self.low += run;
            if self.low == table.size as usize {
                self.low = 0;
                self.high.step();
                self.numerator = self.high.numerator();
            }
        }
        quotients(&nums[..out.len()], self.base.scale, out);
    }
}

/// out[i] = nums[i] / scale, correctly rounded (numerators below 2^53 convert exactly).
/// With FMA (AVX2 or AVX-512, chosen at run time) by `exact_quotient` in four or eight lanes;
/// without it by IEEE division, since a software FMA would cost more. The same bits either way.
#[inline]
fn quotients(nums: &[u64], scale: f64, out: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    {
        let cpu = crate::util::simd::cpu();
        if cpu.avx512_gfni {
            // SAFETY: the CPU has AVX-512 F/DQ/VL.
            return unsafe { quotients_avx512(nums, scale, out) };
        }
        if cpu.fma {
            // SAFETY: the CPU has AVX2 and FMA.
            return unsafe { quotients_avx2(nums, scale, out) };
        }
    }
    for (o, &t) in out.iter_mut().zip(nums) {
        *o = t as i64 as f64 / scale;
    }
}

#[inline(always)]
fn quotients_body(nums: &[u64], scale: f64, out: &mut [f64]) {
    let inv = 1.0 / scale;
    if inv * scale == 1.0 && scale.to_bits() & ((1u64 << 52) - 1) == 0 {
        // a power of two: the product is the quotient
        for (o, &t) in out.iter_mut().zip(nums) {
            *o = exact_f64(t) * inv;
        }
        return;
    }
    for (o, &t) in out.iter_mut().zip(nums) {
        *o = exact_quotient(exact_f64(t), scale, inv);
    }
}

/// t < 2^53 as f64, exactly, by integer and float operations that vectorise: AVX2 has no
/// 64-bit integer to double conversion, so `as f64` ran lane by lane (a quarter of the
/// quotients' time). The high half enters as 2^84 + hi 2^32, the low as 2^52 + lo; removing
/// 2^84 + 2^52 from the first is exact (a multiple of 2^32 below 2^53), and so is the sum.
#[inline(always)]
fn exact_f64(t: u64) -> f64 {
    let hi = f64::from_bits((t >> 32) | 0x4530_0000_0000_0000) - f64::from_bits(0x4530_0000_0010_0000);
    hi + f64::from_bits((t & 0xffff_ffff) | 0x4330_0000_0000_0000)
}

/// n / scale correctly rounded, for integers 0 <= n < scale <= 2^53 with scale not a power of
/// two, without a division: q = n * RN(1/scale) is within 1.5 ulp of n / scale, so the
/// correctly rounded quotient is q or a neighbour, and the exact remainder r = n - q scale
/// (one FMA) decides: the quotient is q + r / scale, which rounds to q exactly when |r| is
/// below half an ulp of q times scale (a product of a power of two and an integer: exact). No
/// quotient of these integers lies halfway between two doubles (scale has an odd factor), so
/// there are no ties. Below a power of two the ulp halves. Tested equal to the division.
#[inline(always)]
fn exact_quotient(n: f64, scale: f64, inv: f64) -> f64 {
    let q = n * inv;
    let r = (-q).mul_add(scale, n);
    let bits = q.to_bits();
    let up = f64::from_bits(bits + 1);
    let down = f64::from_bits(bits.wrapping_sub(1));
    let half = 0.5 * (up - q) * scale;
    let half_below = if bits & ((1u64 << 52) - 1) == 0 { 0.5 * half } else { half };
    if r > half {
        up
    } else if r < -half_below {
        down
    } else {
        q
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn quotients_avx2(nums: &[u64], scale: f64, out: &mut [f64]) {
    quotients_body(nums, scale, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,fma")]
unsafe fn quotients_avx512(nums: &[u64], scale: f64, out: &mut [f64]) {
    quotients_body(nums, scale, out)
}

impl crate::seq::Sequence for Halton {
    fn dims(&self) -> usize {
        self.d
    }
    fn capacity(&self) -> u128 {
        Halton::capacity(self) as u128
    }
    /// Random access: the low digits from the fill's table, then one digit per division (the
    /// bulk fill adds the same table to an odometer of the high digits: the same integer
    /// numerator, tested).
    fn value(&self, index: u64, dim: usize) -> f64 {
        let cp = self.kind == RadicalKind::CranleyPatterson;
        if let Some(total) = self.fraction {
            if dim == 0 {
                let x = self.fraction_value(index, total);
                return if cp { self.shifts.apply(x, 0) } else { x };
            }
        }
        let off = self.fraction.is_some() as usize;
        let (j, base) = (dim - off, &self.bases[dim - off]);
        if self.kind == RadicalKind::Owen {
            return owen_radical(base, &self.owen_keys[j], index);
        }
        let r = numerator(base, self.tables.get(j), self.perms.get(j), self.zeros.get(j).map(|z| z.as_slice()), index);
        let x = r as i64 as f64 / base.scale;
        if cp {
            self.shifts.apply(x, dim)
        } else {
            x
        }
    }
    fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        Halton::fill(self, start, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::randomize::RadicalKind;

    fn pts(r: &Halton, n: usize) -> Vec<f64> {
        let mut out = vec![0.0; n * r.dim()];
        r.fill(0, &mut out).unwrap();
        out
    }

    /// The vectorisable conversion equals `as f64` below 2^53, at its edges and on random words.
    #[test]
    fn exact_f64_equals_the_conversion() {
        let mut t = 0x0123_4567_89ab_cdefu64;
        for _ in 0..100_000 {
            t = crate::util::hash::mix64(t);
            for v in [t >> 11, t >> 12, t >> 40, t & 0xffff_ffff, (t >> 11) | 0xffff_ffff, 0, 1, (1 << 53) - 1, 1 << 52, 1 << 32] {
                assert_eq!(exact_f64(v).to_bits(), (v as f64).to_bits(), "{v}");
            }
        }
    }

    /// The division-free quotient equals IEEE division for every base of the first 64 primes,
    /// on random numerators, the extremes, and numerators whose quotients sit next to powers of
    /// two (where the ulp changes).
    #[test]
    fn exact_quotient_equals_division() {
        let mut g = crate::util::pcg::Pcg64::new(17, 0);
        for &p in first_primes(64, "test").unwrap().iter().skip(1) {
            let base = Base::new(p);
            let scale = base.scale;
            let cap = base.capacity;
            let inv = 1.0 / scale;
            let check = |n: u64| {
                let nf = n as f64;
                assert_eq!(exact_quotient(nf, scale, inv).to_bits(), (nf / scale).to_bits(), "base {p}, n = {n}");
            };
            for n in [0, 1, 2, cap - 1, cap - 2, cap / 2, cap / 2 + 1, cap / 4, cap / 4 + 1] {
                check(n);
            }
            for k in 1..60 {
                // around scale / 2^k: quotients next to 2^-k
                let c = (scale / (1u64 << k) as f64) as u64;
                for n in c.saturating_sub(3)..c + 3 {
                    check(n);
                }
            }
            for _ in 0..20_000 {
                check(g.next_u64() % cap);
                check(g.next_u64() % (cap >> (g.next_u64() % 50)).max(1));
            }
        }
    }

    #[test]
    fn golden_halton() {
        let h = Halton::halton(2, RadicalKind::None, 0).unwrap();
        let p = pts(&h, 4);
        assert_eq!(p, vec![0.0, 0.0, 0.5, 1.0 / 3.0, 0.25, 2.0 / 3.0, 0.75, 1.0 / 9.0]);
    }

    #[test]
    fn golden_hammersley() {
        let h = Halton::hammersley(4, 3, RadicalKind::None, 0).unwrap();
        let p = pts(&h, 4);
        assert_eq!(p, vec![0.0, 0.0, 0.0, 0.25, 0.5, 1.0 / 3.0, 0.5, 0.25, 2.0 / 3.0, 0.75, 0.75, 1.0 / 9.0]);
    }

    #[test]
    fn randomized_points_stay_in_unit_cube_and_strata() {
        for kind in [RadicalKind::DigitPermutation, RadicalKind::Owen, RadicalKind::CranleyPatterson] {
            let h = Halton::halton(5, kind, 7).unwrap();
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
    fn owen_digit_split_is_exact() {
        // the reciprocal trick must equal true division for every base and edge index
        for &b in &[3u64, 5, 7, 1031, 65537, 1_299_709] {
            let magic = (u64::MAX / b).wrapping_add(1);
            for n in [0u64, 1, b - 1, b, b + 1, (1 << 32) - 1, (1 << 32) - b, 123_456_789] {
                let q = ((n as u128 * magic as u128) >> 64) as u64;
                assert_eq!(q, n / b, "b={b} n={n}");
            }
        }
    }

    #[test]
    fn hammersley_range_is_checked() {
        let h = Halton::hammersley(10, 2, RadicalKind::None, 0).unwrap();
        let mut out = vec![0.0; 22];
        assert!(h.fill(0, &mut out).is_err());
        let mut out = vec![0.0; 10];
        assert!(h.fill(5, &mut out).is_ok());
    }

    /// A reseeded copy (odometer path, no permuted tables) equals a fresh build (tables) over
    /// long runs from any start, in every randomization.
    #[test]
    fn reseeded_equals_fresh_over_long_runs() {
        for kind in [RadicalKind::None, RadicalKind::DigitPermutation, RadicalKind::Owen, RadicalKind::CranleyPatterson] {
            let template = Halton::halton(6, kind, 1).unwrap();
            let fresh = Halton::halton(6, kind, 99).unwrap();
            let again = template.reseeded(99);
            for start in [0u64, 1, 1023, 1024, 59_048, 1 << 31] {
                let (mut a, mut b) = (vec![0.0f64; 3000 * 6], vec![0.0f64; 3000 * 6]);
                fresh.fill(start, &mut a).unwrap();
                again.fill(start, &mut b).unwrap();
                assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "{kind:?} start={start}");
            }
        }
        let h = Halton::hammersley(4096, 3, RadicalKind::DigitPermutation, 3).unwrap();
        let (mut a, mut b) = (vec![0.0f64; 4096 * 3], vec![0.0f64; 4096 * 3]);
        Halton::hammersley(4096, 3, RadicalKind::DigitPermutation, 8).unwrap().fill(0, &mut a).unwrap();
        h.reseeded(8).fill(0, &mut b).unwrap();
        assert_eq!(a, b);
    }
}
