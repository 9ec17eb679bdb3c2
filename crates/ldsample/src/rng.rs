//! Deterministic integer hashing and the PCG64 generator.
//!
//! Everything random in the crate is a pure function of (seed, stream, index), so output never
//! depends on how work is split over threads.

/// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
#[inline(always)]
pub fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Hash of a seed with one more word; used to derive per-dimension and per-purpose keys.
#[inline(always)]
pub fn hash2(a: u64, b: u64) -> u64 {
    mix64(a ^ mix64(b.wrapping_add(0x9e37_79b9_7f4a_7c15)))
}

/// Hash of a seed with two more words.
#[inline(always)]
pub fn hash3(a: u64, b: u64, c: u64) -> u64 {
    hash2(hash2(a, b), c)
}

/// A uniform double in [0, 1) from the top 53 bits of a 64-bit word.
#[inline(always)]
pub fn u64_to_unit_f64(x: u64) -> f64 {
    (x >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
}

/// Domains up to this size are permuted by an exact Fisher-Yates shuffle.
const SMALL_PERMUTATION: u32 = 64;

/// A pseudo-random permutation of [0, n) keyed by `key`, evaluated at `i` (n >= 1).
///
/// For n <= 64 it is a Fisher-Yates shuffle driven by a SplitMix64 stream of `key`, so every
/// one of the n! permutations is (up to 2^-64 bias) equally likely. Larger domains use cycle
/// walking over four keyed bijective rounds on the smallest power-of-two domain holding n.
#[inline]
pub fn permute(i: u32, n: u32, key: u64) -> u32 {
    debug_assert!(i < n);
    if n <= 1 {
        return 0;
    }
    if n <= SMALL_PERMUTATION {
        return shuffle_small(i, n, key);
    }
    let bits = 32 - (n - 1).leading_zeros();
    let mask: u64 = (1u64 << bits) - 1;
    let half = bits.div_ceil(2);
    let rk = [mix64(key), mix64(key ^ 0x9e37_79b9_7f4a_7c15), mix64(key ^ 0x3c6e_f372_fe94_f82a), mix64(key ^ 0xdaa6_6d2c_7ddf_743f)];
    let mut x = i as u64;
    loop {
        // each step is a bijection on [0, 2^bits): add, odd multiply, xor-shift
        for k in rk {
            x = x.wrapping_add(k) & mask;
            x = x.wrapping_mul((k >> 32) | 1) & mask;
            x ^= x >> half;
        }
        if x < n as u64 {
            return x as u32;
        }
    }
}

/// The image of i under a Fisher-Yates shuffle of [0, n) keyed by `key` (n <= 64).
#[inline]
fn shuffle_small(i: u32, n: u32, key: u64) -> u32 {
    let mut perm = [0u8; SMALL_PERMUTATION as usize];
    for (k, p) in perm.iter_mut().enumerate().take(n as usize) {
        *p = k as u8;
    }
    let mut state = key;
    for k in (1..n as usize).rev() {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let j = ((mix64(state) as u128 * (k as u128 + 1)) >> 64) as usize;
        perm.swap(k, j);
    }
    perm[i as usize] as u32
}

/// The affine map (A, C) with x_{k+delta} = A x_k + C (mod 2^128) for the LCG
/// x -> mult x + inc, in O(log delta) (Brown 1994, "Random number generation with arbitrary
/// strides"). Truncated, it is also the jump of the same LCG modulo 2^32 or 2^64.
pub fn lcg_jump(mult: u128, inc: u128, mut delta: u128) -> (u128, u128) {
    let (mut acc_mult, mut acc_plus) = (1u128, 0u128);
    let (mut cur_mult, mut cur_plus) = (mult, inc);
    while delta > 0 {
        if delta & 1 == 1 {
            acc_mult = acc_mult.wrapping_mul(cur_mult);
            acc_plus = acc_plus.wrapping_mul(cur_mult).wrapping_add(cur_plus);
        }
        cur_plus = cur_mult.wrapping_add(1).wrapping_mul(cur_plus);
        cur_mult = cur_mult.wrapping_mul(cur_mult);
        delta >>= 1;
    }
    (acc_mult, acc_plus)
}

/// PCG64 (O'Neill 2014, XSL-RR 128/64): a 128-bit LCG with a permuted output.
/// It can jump to any position in O(log n), which gives random access by index.
#[derive(Clone, Debug)]
pub struct Pcg64 {
    state: u128,
    inc: u128,
}

/// The 128-bit LCG multiplier used by PCG64 (O'Neill's reference constant).
const PCG_MULT: u128 = 0x2360_ed05_1fc6_5da4_4385_df64_9fcc_f645;

impl Pcg64 {
    /// A generator for (seed, stream); distinct streams are independent sequences.
    pub fn new(seed: u64, stream: u64) -> Self {
        let s = ((mix64(seed) as u128) << 64) | mix64(seed ^ 0x5851_f42d_4c95_7f2d) as u128;
        let inc = ((((mix64(stream ^ 0xda94_2042_e4dd_58b5) as u128) << 64) | stream as u128) << 1) | 1;
        let mut g = Pcg64 { state: 0, inc };
        g.step();
        g.state = g.state.wrapping_add(s);
        g.step();
        g
    }

    #[inline(always)]
    fn step(&mut self) {
        self.state = self.state.wrapping_mul(PCG_MULT).wrapping_add(self.inc);
    }

    #[inline(always)]
    pub fn next_u64(&mut self) -> u64 {
        self.step();
        let s = self.state;
        let rot = (s >> 122) as u32;
        (((s >> 64) as u64) ^ (s as u64)).rotate_right(rot)
    }

    #[inline(always)]
    pub fn next_f64(&mut self) -> f64 {
        u64_to_unit_f64(self.next_u64())
    }

    /// Jump ahead by `delta` outputs in O(log delta).
    pub fn advance(&mut self, delta: u128) {
        let (mult, plus) = lcg_jump(PCG_MULT, self.inc, delta);
        self.state = mult.wrapping_mul(self.state).wrapping_add(plus);
    }

    /// The generator positioned at output `index` of (seed, stream).
    pub fn at(seed: u64, stream: u64, index: u128) -> Self {
        let mut g = Pcg64::new(seed, stream);
        g.advance(index);
        g
    }

    /// Uniform integer in [0, n) without modulo bias (Lemire 2019).
    pub fn below(&mut self, n: u64) -> u64 {
        debug_assert!(n > 0);
        loop {
            let m = (self.next_u64() as u128) * (n as u128);
            let lo = m as u64;
            if lo >= n.wrapping_neg() % n {
                return (m >> 64) as u64;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn advance_equals_stepping() {
        let mut a = Pcg64::new(7, 3);
        for _ in 0..1000 {
            a.next_u64();
        }
        let mut b = Pcg64::new(7, 3);
        b.advance(1000);
        assert_eq!(a.next_u64(), b.next_u64());
        assert_eq!(Pcg64::at(7, 3, 1001).next_u64(), a.next_u64());
    }

    #[test]
    fn permute_is_a_bijection() {
        for &n in &[1u32, 2, 3, 5, 7, 10, 31, 64, 100, 7919] {
            for key in 0..5u64 {
                let mut seen = vec![false; n as usize];
                for i in 0..n {
                    let p = permute(i, n, mix64(key)) as usize;
                    assert!(!seen[p]);
                    seen[p] = true;
                }
            }
        }
    }

    /// Over many keys, every permutation of a tiny domain appears about equally often, and
    /// each element goes to each place about 1/n of the time in a larger one.
    #[test]
    fn permute_is_close_to_uniform() {
        let mut counts = std::collections::HashMap::new();
        let keys = 60_000u64;
        for key in 0..keys {
            let p: Vec<u32> = (0..3).map(|a| permute(a, 3, mix64(key))).collect();
            *counts.entry(p).or_insert(0u32) += 1;
        }
        assert_eq!(counts.len(), 6);
        assert!(counts.values().all(|&c| (c as f64 - keys as f64 / 6.0).abs() < 400.0), "{counts:?}");
        for &n in &[5u32, 131, 1031] {
            let mut at_zero = vec![0u32; n as usize];
            let trials = 200 * n as u64;
            for key in 0..trials {
                at_zero[permute(0, n, mix64(key + 17)) as usize] += 1;
            }
            let expect = trials as f64 / n as f64;
            let chi2: f64 = at_zero.iter().map(|&c| (c as f64 - expect).powi(2) / expect).sum();
            // chi-square with n-1 degrees of freedom: mean n-1, sd sqrt(2(n-1))
            assert!(chi2 < (n - 1) as f64 + 6.0 * (2.0 * (n - 1) as f64).sqrt(), "n={n} chi2={chi2}");
        }
    }

    #[test]
    fn below_is_in_range() {
        let mut g = Pcg64::new(1, 1);
        for n in 1..200u64 {
            assert!(g.below(n) < n);
        }
    }
}
