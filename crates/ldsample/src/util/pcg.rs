//! PCG64 (O'Neill 2014, XSL-RR 128/64) with O(log n) jump-ahead, and the LCG jump it uses.

use crate::util::hash::{mix64, u64_to_unit_f64};
use std::sync::OnceLock;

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

    /// Jump ahead by `delta` outputs: one composition of tabulated jumps per nonzero byte of
    /// delta (the same state as [`lcg_jump`], tested), so the per-sample jumps of the
    /// independent sampler, (index << 32) | dim, cost two or three compositions instead of a
    /// squaring per bit (36 for index 16).
    pub fn advance(&mut self, delta: u128) {
        let t = jumps();
        // the jump (m^delta, S(delta)), S(d) = 1 + m + ... + m^(d-1), byte by byte
        let (mut a, mut sum) = (1u128, 0u128);
        let (mut d, mut p) = (delta, 0usize);
        while d != 0 {
            let v = (d & 255) as usize;
            if v != 0 {
                let (a2, s2) = t[p * 256 + v];
                sum = sum.wrapping_add(a.wrapping_mul(s2));
                a = a.wrapping_mul(a2);
            }
            d >>= 8;
            p += 1;
        }
        self.state = a.wrapping_mul(self.state).wrapping_add(self.inc.wrapping_mul(sum));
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

/// PCG64's jumps of v 256^p steps, (m^(v 256^p), S(v 256^p)) at p 256 + v, for the 16 byte
/// positions of a 128-bit delta (128 KiB, built once on first use). They do not depend on the
/// stream: the increment only scales S, so one table serves every stream.
fn jumps() -> &'static [(u128, u128)] {
    static T: OnceLock<Vec<(u128, u128)>> = OnceLock::new();
    T.get_or_init(|| {
        let mut t = vec![(1u128, 0u128); 16 * 256];
        // the jump of one unit (256^p steps) at position p
        let mut unit = (PCG_MULT, 1u128);
        for p in 0..16 {
            for v in 1..256 {
                // (v - 1) units, then one: S(d1 + d2) = S(d1) + m^d1 S(d2)
                let (a, s) = t[p * 256 + v - 1];
                t[p * 256 + v] = (a.wrapping_mul(unit.0), s.wrapping_add(a.wrapping_mul(unit.1)));
            }
            let (a, s) = t[p * 256 + 255];
            unit = (a.wrapping_mul(unit.0), s.wrapping_add(a.wrapping_mul(unit.1)));
        }
        t
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tabulated jump lands where the bit-by-bit one does, for lengths of every size.
    #[test]
    fn tabulated_jumps_equal_lcg_jump() {
        let mut h = 0x0123_4567_89ab_cdefu64;
        for k in 0..3000 {
            h = mix64(h);
            let wide = ((mix64(h ^ 1) as u128) << 64) | h as u128;
            let delta = match k % 5 {
                0 => wide,
                1 => wide >> 64,
                2 => (((h >> 32) as u128) << 32) | (h & 7) as u128,
                3 => (h & 0xffff) as u128,
                _ => k as u128,
            };
            let g = Pcg64::new(h, h >> 17);
            let mut a = g.clone();
            a.advance(delta);
            let (mult, plus) = lcg_jump(PCG_MULT, g.inc, delta);
            assert_eq!(a.state, mult.wrapping_mul(g.state).wrapping_add(plus), "delta {delta}");
        }
    }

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
    fn below_is_in_range() {
        let mut g = Pcg64::new(1, 1);
        for n in 1..200u64 {
            assert!(g.below(n) < n);
        }
    }
}
