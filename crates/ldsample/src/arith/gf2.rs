//! Polynomials over GF(2) and the primitivity test that every GFSR parameter goes through.
//!
//! A polynomial is a bit vector (bit i = coefficient of x^i). Arithmetic modulo f uses f's
//! nonzero terms only, so trinomials of degree several thousand cost little. Primitivity:
//! f of degree p is primitive iff it is irreducible (Ben-Or: x^(2^p) = x mod f and
//! gcd(x^(2^(p/r)) - x, f) = 1 for every prime r | p) and x has order 2^p - 1 modulo f
//! (x^((2^p-1)/r) != 1 for every prime r | 2^p - 1). The factors of 2^p - 1 come from
//! `factor::mersenne_factors`.

use crate::error::{Error, Result};
use crate::arith::factor;

/// A polynomial over GF(2).
#[derive(Clone, PartialEq, Eq, Debug, Default)]
///
/// # Example
/// ```
/// use ldsample::arith::gf2::Poly;
/// let f = Poly::from_exponents(&[4, 1, 0]); // x^4 + x + 1
/// assert_eq!(f.degree(), Some(4));
/// ```
pub struct Poly {
    w: Vec<u64>,
}

impl Poly {
    /// The zero polynomial.
    pub fn zero() -> Self {
        Poly { w: Vec::new() }
    }
    /// The polynomial 1.
    pub fn one() -> Self {
        Poly { w: vec![1] }
    }
    /// x^k.
    pub fn monomial(k: usize) -> Self {
        let mut p = Poly { w: vec![0; k / 64 + 1] };
        p.w[k / 64] = 1 << (k % 64);
        p
    }
    /// The sum of x^e over `exps`.
    pub fn from_exponents(exps: &[usize]) -> Self {
        let mut p = Poly::zero();
        for &e in exps {
            p.flip(e);
        }
        p.trim();
        p
    }
    /// From a bit mask (bit i = coefficient of x^i), degree <= 127.
    pub fn from_mask(mask: u128) -> Self {
        let mut p = Poly { w: vec![mask as u64, (mask >> 64) as u64] };
        p.trim();
        p
    }
    /// The low 128 coefficients as a mask.
    pub fn to_mask(&self) -> u128 {
        self.w.first().copied().unwrap_or(0) as u128 | (self.w.get(1).copied().unwrap_or(0) as u128) << 64
    }
    fn trim(&mut self) {
        while self.w.last() == Some(&0) {
            self.w.pop();
        }
    }
    /// Whether it is 0.
    pub fn is_zero(&self) -> bool {
        self.w.is_empty()
    }
    /// Degree; None for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        let last = *self.w.last()?;
        Some((self.w.len() - 1) * 64 + 63 - last.leading_zeros() as usize)
    }
    /// The coefficient of x^i.
    pub fn bit(&self, i: usize) -> bool {
        self.w.get(i / 64).is_some_and(|&x| x >> (i % 64) & 1 == 1)
    }
    fn flip(&mut self, i: usize) {
        if self.w.len() <= i / 64 {
            self.w.resize(i / 64 + 1, 0);
        }
        self.w[i / 64] ^= 1 << (i % 64);
    }
    /// Exponents of the nonzero terms, increasing.
    pub fn exponents(&self) -> Vec<usize> {
        let mut e = Vec::new();
        for (k, &x) in self.w.iter().enumerate() {
            let mut x = x;
            while x != 0 {
                e.push(k * 64 + x.trailing_zeros() as usize);
                x &= x - 1;
            }
        }
        e
    }
    /// The coefficient words (little end first); bits above the degree are zero.
    pub fn words(&self) -> &[u64] {
        &self.w
    }
    /// The sum (XOR of coefficients).
    pub fn add(&self, o: &Poly) -> Poly {
        let mut r = Poly { w: vec![0; self.w.len().max(o.w.len())] };
        for (i, x) in r.w.iter_mut().enumerate() {
            *x = self.w.get(i).copied().unwrap_or(0) ^ o.w.get(i).copied().unwrap_or(0);
        }
        r.trim();
        r
    }
    /// Carry-less product.
    pub fn mul(&self, o: &Poly) -> Poly {
        if self.is_zero() || o.is_zero() {
            return Poly::zero();
        }
        let mut r = vec![0u64; self.w.len() + o.w.len()];
        for (i, &a) in self.w.iter().enumerate() {
            let mut a = a;
            while a != 0 {
                let s = a.trailing_zeros();
                a &= a - 1;
                for (j, &b) in o.w.iter().enumerate() {
                    r[i + j] ^= b << s;
                    if s > 0 {
                        r[i + j + 1] ^= b >> (64 - s);
                    }
                }
            }
        }
        let mut p = Poly { w: r };
        p.trim();
        p
    }
    /// The square: coefficient i moves to 2i.
    pub fn square(&self) -> Poly {
        let mut r = vec![0u64; 2 * self.w.len()];
        for (i, &a) in self.w.iter().enumerate() {
            r[2 * i] = spread(a as u32);
            r[2 * i + 1] = spread((a >> 32) as u32);
        }
        let mut p = Poly { w: r };
        p.trim();
        p
    }
    /// Greatest common divisor.
    pub fn gcd(&self, o: &Poly) -> Poly {
        let (mut a, mut b) = (self.clone(), o.clone());
        while !b.is_zero() {
            let r = Modulus::new(&b).reduce(a);
            a = b;
            b = r;
        }
        a
    }
}

/// Spreads the 32 bits of x to the even positions of a u64.
#[inline]
fn spread(x: u32) -> u64 {
    let mut x = x as u64;
    x = (x | x << 16) & 0x0000_ffff_0000_ffff;
    x = (x | x << 8) & 0x00ff_00ff_00ff_00ff;
    x = (x | x << 4) & 0x0f0f_0f0f_0f0f_0f0f;
    x = (x | x << 2) & 0x3333_3333_3333_3333;
    (x | x << 1) & 0x5555_5555_5555_5555
}

/// Arithmetic modulo a fixed nonzero polynomial f.
#[derive(Clone, Debug)]
pub struct Modulus {
    f: Poly,
    deg: usize,
    /// Exponents of f below its degree.
    low: Vec<usize>,
}

impl Modulus {
    /// Arithmetic modulo f (f nonzero).
    pub fn new(f: &Poly) -> Self {
        let deg = f.degree().expect("modulus must be nonzero");
        let low = f.exponents().into_iter().filter(|&e| e < deg).collect();
        Modulus { f: f.clone(), deg, low }
    }
    /// The modulus f.
    pub fn poly(&self) -> &Poly {
        &self.f
    }
    /// The degree of f.
    pub fn degree(&self) -> usize {
        self.deg
    }
    /// a mod f: every term x^i with i >= deg becomes the sum of x^(i - deg + e), e in low.
    pub fn reduce(&self, mut a: Poly) -> Poly {
        let Some(top) = a.degree() else { return a };
        if top < self.deg {
            return a;
        }
        if self.deg == 0 {
            return Poly::zero();
        }
        // one word of terms at a time when f's low part lies well below its degree
        let gap = self.deg - self.low.last().copied().unwrap_or(0);
        let mut i = top;
        while i >= self.deg {
            let chunk = gap.min(64).min(i - self.deg + 1);
            let lo = i + 1 - chunk;
            let bits = get_bits(&a.w, lo, chunk);
            if bits != 0 {
                clear_bits(&mut a.w, lo, chunk);
                for &e in &self.low {
                    xor_bits(&mut a.w, lo - self.deg + e, bits, chunk);
                }
            }
            if lo == 0 {
                break;
            }
            i = lo - 1;
        }
        a.trim();
        a
    }
    /// a b mod f.
    pub fn mul(&self, a: &Poly, b: &Poly) -> Poly {
        self.reduce(a.mul(b))
    }
    /// a^2 mod f.
    pub fn square(&self, a: &Poly) -> Poly {
        self.reduce(a.square())
    }
    /// a * x mod f.
    pub fn times_x(&self, a: &Poly) -> Poly {
        let mut r = Poly { w: vec![0; a.w.len() + 1] };
        let mut carry = 0u64;
        for (i, &x) in a.w.iter().enumerate() {
            r.w[i] = x << 1 | carry;
            carry = x >> 63;
        }
        r.w[a.w.len()] = carry;
        r.trim();
        self.reduce(r)
    }
    /// x^e mod f for an exponent given as bits, most significant first.
    pub fn x_pow_bits(&self, bits_msb_first: &[bool]) -> Poly {
        let mut r = self.reduce(Poly::one());
        for &b in bits_msb_first {
            r = self.square(&r);
            if b {
                r = self.times_x(&r);
            }
        }
        r
    }
    /// x^e mod f.
    pub fn x_pow(&self, e: u128) -> Poly {
        let bits: Vec<bool> = (0..128 - e.leading_zeros()).rev().map(|i| e >> i & 1 == 1).collect();
        self.x_pow_bits(&bits)
    }
    /// x^(2^k) mod f.
    pub fn x_pow_2k(&self, k: usize) -> Poly {
        let mut r = self.reduce(Poly::monomial(1));
        for _ in 0..k {
            r = self.square(&r);
        }
        r
    }
}

fn get_bits(w: &[u64], lo: usize, len: usize) -> u64 {
    debug_assert!(len >= 1 && len <= 64);
    let (k, s) = (lo / 64, lo % 64);
    let mut x = w.get(k).copied().unwrap_or(0) >> s;
    if s > 0 && s + len > 64 {
        x |= w.get(k + 1).copied().unwrap_or(0) << (64 - s);
    }
    if len < 64 {
        x &= (1u64 << len) - 1;
    }
    x
}

fn xor_bits(w: &mut Vec<u64>, lo: usize, bits: u64, len: usize) {
    let (k, s) = (lo / 64, lo % 64);
    if w.len() < k + 2 {
        w.resize(k + 2, 0);
    }
    w[k] ^= bits << s;
    if s > 0 && s + len > 64 {
        w[k + 1] ^= bits >> (64 - s);
    }
}

fn clear_bits(w: &mut [u64], lo: usize, len: usize) {
    let mask = if len == 64 { u64::MAX } else { (1u64 << len) - 1 };
    let (k, s) = (lo / 64, lo % 64);
    w[k] &= !(mask << s);
    if s > 0 && s + len > 64 {
        w[k + 1] &= !(mask >> (64 - s));
    }
}

/// Ben-Or's irreducibility test.
pub fn is_irreducible(f: &Poly) -> bool {
    let Some(p) = f.degree() else { return false };
    if p == 0 {
        return false;
    }
    if !f.bit(0) {
        return p == 1; // x itself is irreducible; x * g is not
    }
    let m = Modulus::new(f);
    let x = m.reduce(Poly::monomial(1));
    if m.x_pow_2k(p) != x {
        return false;
    }
    for r in factor::distinct_prime_factors_u64(p as u64) {
        let h = m.x_pow_2k(p / r as usize).add(&x);
        if f.gcd(&h).degree() != Some(0) {
            return false;
        }
    }
    true
}

/// Whether f is primitive over GF(2); an error when 2^deg - 1 cannot be factored here.
pub fn is_primitive(f: &Poly) -> Result<bool> {
    let Some(p) = f.degree() else { return Ok(false) };
    if p == 0 {
        return Ok(false);
    }
    if p == 1 {
        return Ok(f.bit(0)); // x + 1: x = 1 generates the trivial group of order 1 = 2^1 - 1
    }
    if !is_irreducible(f) {
        return Ok(false);
    }
    let primes = factor::mersenne_factors(p).map_err(|e| {
        Error::invalid(format!("{}; the polynomial is irreducible, but its primitivity cannot be certified", e.message()))
    })?;
    let m = Modulus::new(f);
    let one = m.reduce(Poly::one());
    for r in primes {
        let e = factor::mersenne_quotient_bits(p, &r);
        if m.x_pow_bits(&e) == one {
            return Ok(false);
        }
    }
    Ok(true)
}

/// A readable form such as "x^4 + x + 1".
pub fn format_poly(f: &Poly) -> String {
    let e = f.exponents();
    if e.is_empty() {
        return "0".into();
    }
    e.iter()
        .rev()
        .map(|&k| match k {
            0 => "1".to_string(),
            1 => "x".to_string(),
            k => format!("x^{k}"),
        })
        .collect::<Vec<_>>()
        .join(" + ")
}

/// Every primitive polynomial of degree m (m <= 32), as bit masks including x^m, increasing.
pub fn primitive_polynomials(m: usize) -> Result<Vec<u64>> {
    if !(1..=32).contains(&m) {
        return Err(Error::invalid(format!("primitive polynomials are listed for degrees 1..=32; got {m}")));
    }
    let primes = factor::mersenne_factors(m)?;
    let exps: Vec<Vec<bool>> = primes.iter().map(|r| factor::mersenne_quotient_bits(m, r)).collect();
    let mut out = Vec::new();
    let lo = 1u64 << m;
    for mask in (lo | 1..lo << 1).step_by(2) {
        let f = Poly::from_mask(mask as u128);
        if !is_irreducible(&f) {
            continue;
        }
        let md = Modulus::new(&f);
        let one = md.reduce(Poly::one());
        if m == 1 || exps.iter().all(|e| md.x_pow_bits(e) != one) {
            out.push(mask);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Order of x modulo f by stepping (small degrees only).
    fn order_of_x(mask: u64, m: usize) -> u64 {
        let mut s = 1u64;
        for k in 1..=(1u64 << m) {
            s <<= 1;
            if s >> m & 1 == 1 {
                s ^= mask;
            }
            if s == 1 {
                return k;
            }
        }
        0
    }

    #[test]
    fn primitivity_matches_brute_force_order_for_small_degrees() {
        for m in 1..=10usize {
            let mut count = 0;
            for mask in (1u64 << m)..(1u64 << (m + 1)) {
                let f = Poly::from_mask(mask as u128);
                let brute = mask & 1 == 1 && order_of_x(mask, m) == (1u64 << m) - 1;
                assert_eq!(is_primitive(&f).unwrap(), brute, "{}", format_poly(&f));
                count += brute as usize;
            }
            // phi(2^m - 1) / m primitive polynomials
            let n = (1u64 << m) - 1;
            let phi = (1..=n).filter(|&k| crate::arith::intmath::gcd(k, n) == 1).count();
            assert_eq!(count, phi / m, "degree {m}");
            assert_eq!(primitive_polynomials(m).unwrap().len(), phi / m);
        }
    }


    #[test]
    fn known_trinomials() {
        for (p, q) in [(98, 27), (250, 103), (521, 32), (607, 273), (1279, 418), (2281, 715), (89, 38), (127, 1)] {
            assert!(is_primitive(&Poly::from_exponents(&[p, q, 0])).unwrap(), "x^{p}+x^{q}+1");
        }
        // reducible or not primitive
        assert!(!is_primitive(&Poly::from_exponents(&[8, 3, 0])).unwrap());
        assert!(!is_primitive(&Poly::from_exponents(&[250, 100, 0])).unwrap());
        assert!(!is_primitive(&Poly::from_exponents(&[1279, 417, 0])).unwrap());
        // irreducible but not primitive: x^6 + x^3 + 1 has order 9
        let f = Poly::from_exponents(&[6, 3, 0]);
        assert!(is_irreducible(&f));
        assert!(!is_primitive(&f).unwrap());
    }

    #[test]
    fn reduction_agrees_with_dense_long_division() {
        let f = Poly::from_exponents(&[61, 5, 2, 1, 0]);
        let m = Modulus::new(&f);
        let mut a = Poly::from_exponents(&[200, 150, 131, 70, 63, 62, 61, 3]);
        let got = m.reduce(a.clone());
        while let Some(d) = a.degree() {
            if d < 61 {
                break;
            }
            a = a.add(&f.mul(&Poly::monomial(d - 61)));
        }
        assert_eq!(got, a);
        assert_eq!(m.x_pow(1u128 << 61 | 12345), m.mul(&m.x_pow(1u128 << 61), &m.x_pow(12345)));
    }
}
