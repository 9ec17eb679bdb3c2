//! Radical inverses in prime bases, exact to the last bit of a double.
//!
//! phi_b(n) = sum_i a_i b^{-i-1} for n = sum_i a_i b^i. We keep the first K digits, with K the
//! largest count such that b^K <= 2^53, as an integer R = sum_i a_i b^{K-1-i}; then
//! phi_b(n) = R / b^K is one correctly rounded division. A sequential run updates R by an
//! odometer (amortised O(1) per point); a permuted run applies one permutation per digit.

use crate::error::{Error, Result};
use crate::util::hash::permute;
use std::sync::OnceLock;

/// The most prime bases (dimensions) supported; the 100000th prime is 1299709.
pub const MAX_PRIMES: usize = 100_000;

/// The first `MAX_PRIMES` primes, by a sieve of Eratosthenes.
pub fn primes() -> &'static [u32] {
    static P: OnceLock<Vec<u32>> = OnceLock::new();
    P.get_or_init(|| {
        let limit = 1_299_710usize;
        let mut composite = vec![false; limit];
        let mut out = Vec::with_capacity(MAX_PRIMES);
        for i in 2..limit {
            if !composite[i] {
                out.push(i as u32);
                let mut j = i * i;
                while j < limit {
                    composite[j] = true;
                    j += i;
                }
            }
        }
        out.truncate(MAX_PRIMES);
        out
    })
}

/// The first d primes, or an error naming the limit.
pub fn first_primes(d: usize, who: &str) -> Result<&'static [u32]> {
    if d > MAX_PRIMES {
        return Err(Error::invalid(format!("{who}: d={d} needs more than {MAX_PRIMES} prime bases; allowed d <= {MAX_PRIMES}")));
    }
    Ok(&primes()[..d])
}

/// The digit layout of one base: K digits and their integer weights b^{K-1-i}.
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::arith::radical::{radical_inverse, Base};
/// assert_eq!(radical_inverse(&Base::new(3), 5), 7.0 / 9.0); // 5 = 12_3 -> 0.21_3
/// ```
pub struct Base {
    /// The base.
    pub b: u32,
    /// Digits kept: the largest K with b^K <= 2^53.
    pub k: usize,
    /// The integer weight b^(K-1-i) of digit i.
    pub weights: Vec<u64>,
    /// b^K as a double (exact, <= 2^53).
    pub scale: f64,
    /// b^K: indices at or past it would lose digits.
    pub capacity: u64,
    /// ceil(2^64 / b): x / b = mulhi(x, magic) for x < 2^32 ([`div_small`]).
    pub magic: u64,
}

/// (x / d, x % d) for d in 2..2^32 with `magic` = ceil(2^64 / d): one multiply when x < 2^32
/// (exact there: Lemire, Kaser, Kurz 2019, "Faster remainder by direct computation", where a
/// divide by a run-time base took 10-18 cycles per digit), the division otherwise.
#[inline(always)]
pub fn div_small(x: u64, d: u64, magic: u64) -> (u64, u64) {
    if x >> 32 == 0 {
        let q = ((x as u128 * magic as u128) >> 64) as u64;
        (q, x - q * d)
    } else {
        (x / d, x % d)
    }
}

/// ceil(2^64 / d) for d >= 2 (the magic of [`div_small`]).
fn magic_of(d: u64) -> u64 {
    (u64::MAX / d).wrapping_add(1)
}

impl Base {
    /// The layout of base b >= 2.
    pub fn new(b: u32) -> Self {
        assert!(b >= 2);
        let mut k = 0usize;
        let mut p: u64 = 1;
        while let Some(next) = p.checked_mul(b as u64).filter(|&x| x <= 1u64 << 53) {
            p = next;
            k += 1;
        }
        let mut weights = vec![1u64; k];
        for i in (0..k.saturating_sub(1)).rev() {
            weights[i] = weights[i + 1] * b as u64;
        }
        Base { b, k, weights, scale: p as f64, capacity: p, magic: magic_of(b as u64) }
    }

    /// The digits of n, least significant first (K of them).
    pub fn digits(&self, mut n: u64, out: &mut [u32]) {
        for o in out.iter_mut().take(self.k) {
            *o = (n % self.b as u64) as u32;
            n /= self.b as u64;
        }
    }
}

/// A per-digit permutation: digit position i of a base uses `permute(a, b, keys[i])`.
#[derive(Debug, Clone)]
pub struct DigitPerm {
    /// One permutation key per digit position.
    pub keys: Vec<u64>,
    /// Every position's permutation written out (`tabulated`), entry i * b + a, for bulk fills
    /// whose odometers apply it at every carry; empty for cheap per-pixel copies.
    pub table: Vec<u32>,
}

impl DigitPerm {
    /// The permutation of each digit position from its key.
    pub fn new(keys: Vec<u64>) -> Self {
        DigitPerm { keys, table: Vec::new() }
    }

    /// The same permutation with its values written out for base b (the same digits; a
    /// lookup instead of a keyed shuffle per call), for the bases whose keyed permutation is
    /// a shuffle of O(b) work per call (`hash::permute`, b <= 64): at most 53 x 64 entries.
    /// Larger bases permute in O(1) and are left as they are, which keeps the memory of a
    /// many-dimensional Halton set bounded.
    pub fn tabulated(self, b: u32) -> Self {
        if b > crate::util::hash::SMALL_PERMUTATION {
            return self;
        }
        let table = (0..self.keys.len()).flat_map(|i| (0..b).map(move |a| (i, a))).map(|(i, a)| permute(a, b, self.keys[i])).collect();
        DigitPerm { table, ..self }
    }

    #[inline(always)]
    /// Digit a of position i, permuted (base b).
    pub fn apply(&self, i: usize, a: u32, b: u32) -> u32 {
        if self.table.is_empty() {
            permute(a, b, self.keys[i])
        } else {
            self.table[i * b as usize + a as usize]
        }
    }
}

/// The radical inverse of index n in one base, advanced one index at a time. It may cover
/// only the digit positions lo..K (the index then counts in units of b^lo).
pub struct Odometer<'a> {
    base: &'a Base,
    perm: Option<&'a DigitPerm>,
    lo: usize,
    digits: Vec<u32>,
    vals: Vec<u32>,
    r: u64,
}

impl<'a> Odometer<'a> {
    /// Positioned at index n (n < base.capacity).
    pub fn new(base: &'a Base, perm: Option<&'a DigitPerm>, n: u64) -> Self {
        Self::from_position(base, perm, n, 0)
    }

    /// Covers digit positions lo..K; `high` is the index divided by b^lo.
    pub fn from_position(base: &'a Base, perm: Option<&'a DigitPerm>, high: u64, lo: usize) -> Self {
        let mut all = vec![0u32; base.k];
        base.digits(high, &mut all);
        let digits: Vec<u32> = all[..base.k - lo].to_vec();
        let vals: Vec<u32> = match perm {
            None => digits.clone(),
            Some(p) => digits.iter().enumerate().map(|(i, &a)| p.apply(i + lo, a, base.b)).collect(),
        };
        let r = vals.iter().zip(&base.weights[lo..]).map(|(&v, &w)| v as u64 * w).sum();
        Odometer { base, perm, lo, digits, vals, r }
    }

    /// phi_b of the current index, correctly rounded, in [0, 1).
    #[inline(always)]
    pub fn value(&self) -> f64 {
        self.r as i64 as f64 / self.base.scale
    }

    /// The integer numerator R of the covered positions.
    #[inline(always)]
    pub fn numerator(&self) -> u64 {
        self.r
    }

    /// Moves to the next index.
    #[inline(always)]
    pub fn step(&mut self) {
        let b = self.base.b;
        for i in 0..self.digits.len() {
            let a = self.digits[i] + 1;
            let carry = a == b;
            let a = if carry { 0 } else { a };
            self.digits[i] = a;
            let v = match self.perm {
                None => a,
                Some(p) => p.apply(i + self.lo, a, b),
            };
            let w = self.base.weights[i + self.lo];
            self.r = self.r.wrapping_add((v as u64).wrapping_sub(self.vals[i] as u64).wrapping_mul(w));
            self.vals[i] = v;
            if !carry {
                return;
            }
        }
    }
}

/// The combined contribution of the lowest `k` digit positions for every low index a < b^k:
/// `t[a] = sum_i val_i(digit_i(a)) * b^{K-1-i}`. A column fill then adds `t[a]` to the
/// numerator of the higher positions and carries only once every b^k points.
#[derive(Debug, Clone)]
pub struct LowTable {
    /// Low digit positions the table covers.
    pub k: usize,
    /// Entries: b^k.
    pub size: u64,
    /// The numerator contribution of every low index.
    pub t: Vec<u64>,
    /// ceil(2^64 / size) ([`div_small`]; 0 when size is 1).
    pub magic: u64,
}

/// Low tables hold at most this many entries per base.
pub const LOW_TABLE_MAX: u64 = 1024;

impl LowTable {
    /// The table of `base`'s low digits, permuted by `perm` if given.
    pub fn new(base: &Base, perm: Option<&DigitPerm>) -> Self {
        let b = base.b as u64;
        let mut k = 0usize;
        let mut size = 1u64;
        while size * b <= LOW_TABLE_MAX && k < base.k {
            size *= b;
            k += 1;
        }
        // each digit position's b values once (a permutation costs a shuffle), then every entry
        // as a sum of looked-up digit values
        let digit_value: Vec<Vec<u64>> = (0..k)
            .map(|i| (0..base.b).map(|dgt| perm.map_or(dgt, |p| p.apply(i, dgt, base.b)) as u64 * base.weights[i]).collect())
            .collect();
        let t = (0..size)
            .map(|a| {
                let mut rest = a;
                digit_value
                    .iter()
                    .map(|dv| {
                        let dgt = (rest % b) as usize;
                        rest /= b;
                        dv[dgt]
                    })
                    .sum()
            })
            .collect();
        LowTable { k, size, t, magic: if size > 1 { magic_of(size) } else { 0 } }
    }
}

/// phi_b(n) directly (no state): random access, as the per-sample samplers use it.
pub fn radical_inverse(base: &Base, n: u64) -> f64 {
    numerator(base, None, None, None, n) as i64 as f64 / base.scale
}

/// The integer numerator R of the (digit-permuted) radical inverse of n, sum over all K
/// positions of val_i(digit_i(n)) b^(K-1-i), as an [`Odometer`] at n holds it, but without
/// state or allocation (random access: one digit per division, where the odometer built
/// three vectors and divided K times, 53 in base 2). The positions `low` covers come from one
/// lookup; past n's last digit every digit is 0, whose permuted values `zeros` sums
/// ([`zero_tails`]; needed with `perm`, whose 0 may map elsewhere; without it, they add 0).
#[inline]
pub fn numerator(base: &Base, low: Option<&LowTable>, perm: Option<&DigitPerm>, zeros: Option<&[u64]>, n: u64) -> u64 {
    let b = base.b as u64;
    let (mut r, mut rest, mut i) = match low {
        Some(t) if t.size > 1 => {
            let (q, a) = div_small(n, t.size, t.magic);
            (t.t[a as usize], q, t.k)
        }
        _ => (0, n, 0),
    };
    while rest != 0 && i < base.k {
        let (q, a) = div_small(rest, b, base.magic);
        let a = a as u32;
        let v = perm.map_or(a, |p| p.apply(i, a, base.b));
        r += v as u64 * base.weights[i];
        rest = q;
        i += 1;
    }
    match (perm, zeros) {
        (None, _) => r,
        (Some(_), Some(z)) => r + z[i],
        (Some(p), None) => r + (i..base.k).map(|m| p.apply(m, 0, base.b) as u64 * base.weights[m]).sum::<u64>(),
    }
}

/// `zeros[i]`: what the digit 0 adds in every position from i on under `perm` (K + 1 entries),
/// so that [`numerator`] stops at an index's last digit.
pub fn zero_tails(base: &Base, perm: &DigitPerm) -> Vec<u64> {
    let mut z = vec![0u64; base.k + 1];
    for i in (0..base.k).rev() {
        z[i] = z[i + 1] + perm.apply(i, 0, base.b) as u64 * base.weights[i];
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The multiply-by-magic digit split equals division, at the edges of both of its paths.
    #[test]
    fn div_small_equals_division() {
        let mut g = crate::util::pcg::Pcg64::new(2, 3);
        for d in [2u64, 3, 5, 7, 8, 131, 729, 1024, 1000, 7919, (1 << 31) + 11, u32::MAX as u64] {
            let m = magic_of(d);
            let mut xs: Vec<u64> = vec![0, 1, d - 1, d, d + 1, u32::MAX as u64, (u32::MAX as u64) - d, 1 << 32, u64::MAX];
            xs.extend((0..20_000).map(|_| g.next_u64() >> 32));
            xs.extend((0..2000).map(|_| g.next_u64()));
            for x in xs {
                assert_eq!(div_small(x, d, m), (x / d, x % d), "{x} / {d}");
            }
        }
    }

    /// Random access equals the odometer's numerator: with and without a low table and a
    /// permutation, with and without the zero tails, at both ends of the range.
    #[test]
    fn numerator_equals_the_odometer() {
        let mut g = crate::util::pcg::Pcg64::new(5, 1);
        for b in [2u32, 3, 5, 7, 61, 67, 131, 7919] {
            let base = Base::new(b);
            let perm = crate::randomize::DigitPermutation::new(9).for_dim(3, &base);
            let tab = perm.clone().tabulated(b);
            let zeros = zero_tails(&base, &perm);
            let (plain_low, perm_low) = (LowTable::new(&base, None), LowTable::new(&base, Some(&perm)));
            let mut ns: Vec<u64> = vec![0, 1, b as u64 - 1, b as u64, 1023, 1024, (1 << 32) - 1, 1 << 32, base.capacity - 1];
            ns.extend((0..200).map(|_| g.next_u64() % base.capacity));
            ns.extend((0..200).map(|_| g.next_u64() % (1 << 20)));
            for n in ns {
                let plain = Odometer::new(&base, None, n).numerator();
                assert_eq!(numerator(&base, None, None, None, n), plain, "b {b} n {n}");
                assert_eq!(numerator(&base, Some(&plain_low), None, None, n), plain, "b {b} n {n}");
                let want = Odometer::new(&base, Some(&perm), n).numerator();
                for p in [&perm, &tab] {
                    assert_eq!(numerator(&base, None, Some(p), None, n), want, "b {b} n {n}");
                    assert_eq!(numerator(&base, None, Some(p), Some(&zeros), n), want, "b {b} n {n}");
                    assert_eq!(numerator(&base, Some(&perm_low), Some(p), Some(&zeros), n), want, "b {b} n {n}");
                }
                assert_eq!(radical_inverse(&base, n), Odometer::new(&base, None, n).value());
            }
        }
    }

    #[test]
    fn primes_are_right() {
        let p = primes();
        assert_eq!(&p[..10], &[2, 3, 5, 7, 11, 13, 17, 19, 23, 29]);
        assert_eq!(p[999], 7919);
        assert_eq!(p[MAX_PRIMES - 1], 1_299_709);
    }

    #[test]
    fn base_layout() {
        let b2 = Base::new(2);
        assert_eq!(b2.k, 53);
        let b3 = Base::new(3);
        assert_eq!(b3.capacity, 3u64.pow(33));
    }

    #[test]
    fn odometer_matches_direct() {
        for &b in &[2u32, 3, 5, 7919] {
            let base = Base::new(b);
            let mut o = Odometer::new(&base, None, 0);
            for n in 0..5000u64 {
                assert_eq!(o.value(), radical_inverse(&base, n));
                o.step();
            }
        }
    }

    #[test]
    fn low_table_plus_high_odometer_equals_odometer() {
        for &b in &[2u32, 3, 7, 1031] {
            let base = Base::new(b);
            let perm = DigitPerm::new((0..base.k as u64).map(|i| crate::util::hash::mix64(i + 3)).collect());
            for p in [None, Some(&perm)] {
                let table = LowTable::new(&base, p);
                let mut o = Odometer::new(&base, p, 0);
                for n in 0..4000u64 {
                    let high = Odometer::from_position(&base, p, n / table.size, table.k);
                    let r = high.numerator() + table.t[(n % table.size) as usize];
                    assert_eq!(r, o.numerator(), "b={b} n={n}");
                    o.step();
                }
            }
        }
    }

    #[test]
    fn golden_base3() {
        let base = Base::new(3);
        let got: Vec<f64> = (0..5).map(|n| radical_inverse(&base, n)).collect();
        assert_eq!(got, vec![0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0 / 9.0, 4.0 / 9.0]);
    }

    #[test]
    fn permuted_odometer_matches_fresh_start() {
        let base = Base::new(5);
        let perm = DigitPerm::new((0..base.k as u64).map(|i| crate::util::hash::mix64(i + 11)).collect());
        let mut o = Odometer::new(&base, Some(&perm), 0);
        for n in 0..3000u64 {
            let fresh = Odometer::new(&base, Some(&perm), n);
            assert_eq!(o.value(), fresh.value());
            assert!(o.value() < 1.0);
            o.step();
        }
    }
}
