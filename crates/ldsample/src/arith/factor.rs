//! Factoring 2^p - 1, as the primitivity test needs.
//!
//! 2^p - 1 is the product of the cyclotomic values Phi_d(2) over d | p. Each value below 2^127
//! is factored by trial division, Pollard-Brent rho and Miller-Rabin (deterministic below
//! 3.3e24, 24 bases above); Phi_p(2) = 2^p - 1 for a prime p is accepted as prime when the
//! Lucas-Lehmer test says so (the Mersenne exponents 521, 607, 1279, 2281, ...). Any other
//! value beyond 2^127 is reported as out of reach rather than guessed.

use crate::arith::intmath;
use crate::error::{Error, Result};
use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

/// A prime factor of 2^p - 1.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MersenneFactor {
    /// A prime below 2^127.
    Prime(u128),
    /// 2^p - 1 itself, a Mersenne prime.
    Whole,
}

/// Distinct prime factors of a u64, increasing.
pub fn distinct_prime_factors_u64(n: u64) -> Vec<u64> {
    let mut v: Vec<u64> = factor_u128(n as u128).into_iter().map(|x| x as u64).collect();
    v.sort_unstable();
    v.dedup();
    v
}

fn mul_mod(a: u128, b: u128, n: u128) -> u128 {
    if n <= u64::MAX as u128 {
        return a * b % n;
    }
    // n < 2^127, so 2r and r + a stay below 2^128
    let (mut r, a) = (0u128, a % n);
    for i in (0..128 - b.leading_zeros()).rev() {
        r <<= 1;
        if r >= n {
            r -= n;
        }
        if b >> i & 1 == 1 {
            r += a;
            if r >= n {
                r -= n;
            }
        }
    }
    r
}

fn pow_mod(mut a: u128, mut e: u128, n: u128) -> u128 {
    let mut r = 1 % n;
    a %= n;
    while e > 0 {
        if e & 1 == 1 {
            r = mul_mod(r, a, n);
        }
        a = mul_mod(a, a, n);
        e >>= 1;
    }
    r
}

/// Miller-Rabin; deterministic for n < 3.3e24 (the first 13 prime bases), 24 bases above.
pub fn is_prime(n: u128) -> bool {
    const BASES: [u128; 24] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71, 73, 79, 83, 89];
    if n < 2 {
        return false;
    }
    for &b in &BASES {
        if n == b {
            return true;
        }
        if n % b == 0 {
            return false;
        }
    }
    let (mut d, mut s) = (n - 1, 0);
    while d & 1 == 0 {
        d >>= 1;
        s += 1;
    }
    'bases: for &a in &BASES {
        let mut x = pow_mod(a, d, n);
        if x == 1 || x == n - 1 {
            continue;
        }
        for _ in 1..s {
            x = mul_mod(x, x, n);
            if x == n - 1 {
                continue 'bases;
            }
        }
        return false;
    }
    true
}

/// Full 128 x 128 -> 256-bit product as (high, low).
fn wide_mul(a: u128, b: u128) -> (u128, u128) {
    let (a1, a0) = (a >> 64, a & u64::MAX as u128);
    let (b1, b0) = (b >> 64, b & u64::MAX as u128);
    let (p00, p01, p10, p11) = (a0 * b0, a0 * b1, a1 * b0, a1 * b1);
    let mid = (p00 >> 64) + (p01 & u64::MAX as u128) + (p10 & u64::MAX as u128);
    let lo = (p00 & u64::MAX as u128) | mid << 64;
    let hi = p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64);
    (hi, lo)
}

/// Montgomery arithmetic modulo an odd n < 2^127 with R = 2^128.
struct Montgomery {
    n: u128,
    /// -n^-1 mod 2^128
    ninv: u128,
}

impl Montgomery {
    fn new(n: u128) -> Self {
        let mut inv: u128 = 1;
        for _ in 0..7 {
            inv = inv.wrapping_mul(2u128.wrapping_sub(n.wrapping_mul(inv)));
        }
        Montgomery { n, ninv: inv.wrapping_neg() }
    }
    /// a b / R mod n, for a, b < n.
    fn mul(&self, a: u128, b: u128) -> u128 {
        let (th, tl) = wide_mul(a, b);
        let m = tl.wrapping_mul(self.ninv);
        let (mh, ml) = wide_mul(m, self.n);
        let (_, carry) = tl.overflowing_add(ml);
        let t = th + mh + carry as u128;
        if t >= self.n {
            t - self.n
        } else {
            t
        }
    }
}

/// A nontrivial factor of an odd composite n (Pollard-Brent, Montgomery products above 2^64).
fn rho(n: u128) -> u128 {
    if n <= u64::MAX as u128 {
        rho_with(n, |a, b| a * b % n)
    } else {
        let m = Montgomery::new(n);
        rho_with(n, |a, b| m.mul(a, b))
    }
}

fn rho_with(n: u128, mul: impl Fn(u128, u128) -> u128) -> u128 {
    let mut c = 1u128;
    loop {
        let f = |x: u128| {
            let y = mul(x, x) + c;
            if y >= n {
                y - n
            } else {
                y
            }
        };
        let (mut y, mut r, mut q, mut g) = (2u128, 1u64, 1u128, 1u128);
        let (mut x, mut ys) = (0u128, 0u128);
        while g == 1 {
            x = y;
            for _ in 0..r {
                y = f(y);
            }
            let mut k = 0;
            while k < r && g == 1 {
                ys = y;
                for _ in 0..(128.min(r - k)) {
                    y = f(y);
                    q = mul(q, x.abs_diff(y));
                }
                g = intmath::gcd(q, n);
                k += 128;
            }
            r *= 2;
        }
        if g == n {
            loop {
                ys = f(ys);
                g = intmath::gcd(x.abs_diff(ys), n);
                if g > 1 {
                    break;
                }
            }
        }
        if g != n {
            return g;
        }
        c += 1;
    }
}

/// Prime factors of n (with multiplicity), n < 2^127.
pub fn factor_u128(mut n: u128) -> Vec<u128> {
    let mut out = Vec::new();
    for p in [2u128, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37] {
        while n % p == 0 {
            out.push(p);
            n /= p;
        }
    }
    let mut p = 41u128;
    while p < 1 << 16 && p * p <= n {
        while n % p == 0 {
            out.push(p);
            n /= p;
        }
        p += 2;
    }
    let mut stack = vec![n];
    while let Some(m) = stack.pop() {
        if m == 1 {
            continue;
        }
        if is_prime(m) {
            out.push(m);
            continue;
        }
        let f = rho(m);
        stack.push(f);
        stack.push(m / f);
    }
    out.sort_unstable();
    out
}

/// Integer coefficients of the cyclotomic polynomial Phi_d (increasing powers).
fn cyclotomic(d: usize, memo: &mut HashMap<usize, Vec<i64>>) -> Vec<i64> {
    if let Some(c) = memo.get(&d) {
        return c.clone();
    }
    // x^d - 1 divided by Phi_e for every proper divisor e
    let mut num = vec![0i64; d + 1];
    num[0] = -1;
    num[d] = 1;
    for e in 1..d {
        if d % e == 0 {
            let den = cyclotomic(e, memo);
            num = exact_div(&num, &den);
        }
    }
    memo.insert(d, num.clone());
    num
}

fn exact_div(num: &[i64], den: &[i64]) -> Vec<i64> {
    let (n, m) = (num.len() - 1, den.len() - 1);
    let mut r = num.to_vec();
    let mut q = vec![0i64; n - m + 1];
    for k in (0..=n - m).rev() {
        let c = r[k + m] / den[m]; // den is monic
        q[k] = c;
        for (j, &dj) in den.iter().enumerate() {
            r[k + j] -= c * dj;
        }
    }
    q
}

/// Phi_d(2) if it is below 2^127.
fn cyclotomic_at_2(d: usize, memo: &mut HashMap<usize, Vec<i64>>) -> Option<u128> {
    if d > 4096 {
        return None;
    }
    let c = cyclotomic(d, memo);
    let mut v: i128 = 0;
    for &k in c.iter().rev() {
        v = v.checked_mul(2)?.checked_add(k as i128)?;
        if v.unsigned_abs() >= 1 << 126 {
            return None;
        }
    }
    (v > 0).then_some(v as u128)
}

/// Lucas-Lehmer: whether 2^p - 1 is prime, for an odd prime p.
pub fn lucas_lehmer(p: usize) -> bool {
    let words = p.div_ceil(64);
    let top_mask = if p % 64 == 0 { u64::MAX } else { (1u64 << (p % 64)) - 1 };
    // s = 4
    let mut s = vec![0u64; words];
    s[0] = 4;
    for _ in 0..p - 2 {
        // square
        let mut sq = vec![0u64; 2 * words + 1];
        for i in 0..words {
            let mut carry = 0u128;
            for j in 0..words {
                let t = sq[i + j] as u128 + s[i] as u128 * s[j] as u128 + carry;
                sq[i + j] = t as u64;
                carry = t >> 64;
            }
            let mut k = i + words;
            while carry != 0 {
                let t = sq[k] as u128 + carry;
                sq[k] = t as u64;
                carry = t >> 64;
                k += 1;
            }
        }
        // reduce modulo 2^p - 1: low p bits plus the rest, folded until below 2^p
        let mut x = sq;
        loop {
            let hi = shr_bits(&x, p);
            if hi.iter().all(|&w| w == 0) {
                break;
            }
            let mut lo: Vec<u64> = x[..words].to_vec();
            lo[words - 1] &= top_mask;
            x = add_words(&lo, &hi);
        }
        x.resize(words, 0);
        // x == 2^p - 1 is 0
        if x[..words - 1].iter().all(|&w| w == u64::MAX) && x[words - 1] == top_mask {
            x.iter_mut().for_each(|w| *w = 0);
        }
        // subtract 2 modulo 2^p - 1
        let mut borrow = 2u64;
        let mut i = 0;
        let is_small = x.iter().skip(1).all(|&w| w == 0) && x[0] < 2;
        if is_small {
            // x - 2 + (2^p - 1)
            let v = x[0];
            x = vec![u64::MAX; words];
            x[words - 1] = top_mask;
            x[0] = x[0] - (2 - v);
        } else {
            while borrow > 0 {
                let (v, b) = x[i].overflowing_sub(borrow);
                x[i] = v;
                borrow = b as u64;
                i += 1;
            }
        }
        s = x;
    }
    s.iter().all(|&w| w == 0)
}

fn shr_bits(x: &[u64], k: usize) -> Vec<u64> {
    let (w, b) = (k / 64, k % 64);
    (0..x.len().saturating_sub(w))
        .map(|i| {
            let lo = x[i + w] >> b;
            let hi = if b > 0 { x.get(i + w + 1).copied().unwrap_or(0) << (64 - b) } else { 0 };
            lo | hi
        })
        .collect()
}

fn add_words(a: &[u64], b: &[u64]) -> Vec<u64> {
    let n = a.len().max(b.len()) + 1;
    let mut r = vec![0u64; n];
    let mut carry = 0u128;
    for (i, ri) in r.iter_mut().enumerate() {
        let t = a.get(i).copied().unwrap_or(0) as u128 + b.get(i).copied().unwrap_or(0) as u128 + carry;
        *ri = t as u64;
        carry = t >> 64;
    }
    r
}

fn is_small_prime(p: usize) -> bool {
    p >= 2 && (2..).take_while(|k| k * k <= p).all(|k| p % k != 0)
}

/// Distinct prime factors of 2^p - 1 (cached per p).
pub fn mersenne_factors(p: usize) -> Result<Vec<MersenneFactor>> {
    static CACHE: OnceLock<Mutex<HashMap<usize, Vec<MersenneFactor>>>> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(v) = cache.lock().map_err(|_| Error::failed("factor cache poisoned"))?.get(&p) {
        return Ok(v.clone());
    }
    if p == 0 {
        return Err(Error::invalid("2^0 - 1 = 0 has no factorization"));
    }
    let mut memo = HashMap::new();
    let mut out = Vec::new();
    for d in (1..=p).filter(|d| p % d == 0) {
        match cyclotomic_at_2(d, &mut memo) {
            Some(v) => out.extend(factor_u128(v).into_iter().map(MersenneFactor::Prime)),
            None if d == p && is_small_prime(p) && lucas_lehmer(p) => out.push(MersenneFactor::Whole),
            None => {
                return Err(Error::invalid(format!(
                    "2^{p} - 1 has the cyclotomic factor Phi_{d}(2) of about {} bits, beyond the factoring here (values below 2^127 and Mersenne primes)",
                    crate::arith::factor::phi_bits(d)
                )))
            }
        }
    }
    out.sort_by_key(|f| match f {
        MersenneFactor::Prime(r) => *r,
        MersenneFactor::Whole => u128::MAX,
    });
    out.dedup();
    cache.lock().map_err(|_| Error::failed("factor cache poisoned"))?.insert(p, out.clone());
    Ok(out)
}

/// Euler's phi of d, which is about the bit length of Phi_d(2).
fn phi_bits(d: usize) -> usize {
    (1..=d).filter(|&k| {
        let (mut a, mut b) = (k, d);
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a == 1
    }).count()
}

/// Bits (most significant first) of (2^p - 1) / r, by long division with a u128 remainder.
pub fn mersenne_quotient_bits(p: usize, r: &MersenneFactor) -> Vec<bool> {
    match r {
        MersenneFactor::Whole => vec![true],
        MersenneFactor::Prime(r) => {
            let mut rem = 0u128;
            let mut q = Vec::with_capacity(p);
            for _ in 0..p {
                rem = rem << 1 | 1;
                if rem >= *r {
                    rem -= r;
                    q.push(true);
                } else {
                    q.push(false);
                }
            }
            debug_assert_eq!(rem, 0, "r divides 2^p - 1");
            let first = q.iter().position(|&b| b).unwrap_or(q.len());
            q.split_off(first)
        }
    }
}

/// Whether n is prime (deterministic Miller-Rabin below 2^64).
pub fn is_prime_u64(n: u64) -> bool {
    is_prime(n as u128)
}

/// A primitive root modulo the prime n.
pub fn primitive_root(n: u64) -> u64 {
    if n == 2 {
        return 1;
    }
    let f = distinct_prime_factors_u64(n - 1);
    let pow = |b: u64, mut e: u64| {
        let (mut r, mut b) = (1u128, b as u128);
        while e > 0 {
            if e & 1 == 1 {
                r = r * b % n as u128;
            }
            b = b * b % n as u128;
            e >>= 1;
        }
        r as u64
    };
    (2..n).find(|&g| f.iter().all(|&q| pow(g, (n - 1) / q) != 1)).expect("a prime has a primitive root")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_multiply_back() {
        for p in [1usize, 2, 6, 12, 32, 49, 60, 64, 98, 125, 126] {
            let f = mersenne_factors(p).unwrap();
            // each prime divides 2^p - 1 (checked by exact long division) and is prime
            for r in &f {
                if let MersenneFactor::Prime(r) = r {
                    assert!(is_prime(*r));
                    assert_eq!(pow_mod(2, p as u128, *r), 1 % *r, "{r} | 2^{p}-1");
                }
            }
            if p <= 126 {
                // multiplicities recovered by division give back 2^p - 1 exactly
                let mut n = (1u128 << p) - 1;
                for r in &f {
                    let MersenneFactor::Prime(r) = r else { unreachable!() };
                    while n % r == 0 {
                        n /= r;
                    }
                }
                assert_eq!(n, 1, "2^{p}-1 fully factored");
            }
        }
        assert_eq!(mersenne_factors(64).unwrap().len(), 7);
        let f250 = mersenne_factors(250).unwrap();
        assert!(f250.contains(&MersenneFactor::Prime(5519485418336288303251)));
    }

    #[test]
    fn lucas_lehmer_knows_the_mersenne_primes() {
        let known = [3usize, 5, 7, 13, 17, 19, 31, 61, 89, 107, 127, 521, 607];
        for p in [3usize, 5, 7, 11, 13, 17, 19, 23, 29, 31, 61, 67, 89, 107, 127, 521, 523, 607] {
            assert_eq!(lucas_lehmer(p), known.contains(&p), "p = {p}");
        }
        assert_eq!(mersenne_factors(1279).unwrap(), vec![MersenneFactor::Whole]);
        assert!(mersenne_factors(1280).is_err());
    }
}
