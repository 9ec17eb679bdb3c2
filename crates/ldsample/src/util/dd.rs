//! Double-double arithmetic (about 106 bits): the accumulator that keeps L2 discrepancies
//! exact to far below 1e-12 relative although their terms cancel to O(1/N^2).
//! Error-free transformations: Knuth's two-sum and the FMA product (Dekker; Shewchuk 1997).

use std::ops::{Add, Mul, Neg, Sub};

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DD {
    pub hi: f64,
    pub lo: f64,
}

#[inline(always)]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// a + b as (sum, error) when |a| >= |b| (Dekker's fast two-sum).
#[inline(always)]
pub fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

#[inline(always)]
pub fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

impl DD {
    pub const ZERO: DD = DD { hi: 0.0, lo: 0.0 };
    pub const ONE: DD = DD { hi: 1.0, lo: 0.0 };

    #[inline(always)]
    pub fn new(x: f64) -> DD {
        DD { hi: x, lo: 0.0 }
    }
    /// p / q to double-double precision.
    pub fn ratio(p: f64, q: f64) -> DD {
        let hi = p / q;
        let r = (-q).mul_add(hi, p);
        let (h, l) = quick_two_sum(hi, r / q);
        DD { hi: h, lo: l }
    }
    /// a - b exactly.
    #[inline(always)]
    pub fn diff(a: f64, b: f64) -> DD {
        let (s, e) = two_sum(a, -b);
        DD { hi: s, lo: e }
    }
    /// a * b exactly.
    #[inline(always)]
    pub fn prod(a: f64, b: f64) -> DD {
        let (p, e) = two_prod(a, b);
        DD { hi: p, lo: e }
    }
    #[inline(always)]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
    #[inline(always)]
    pub fn abs(self) -> DD {
        if self.hi < 0.0 || (self.hi == 0.0 && self.lo < 0.0) {
            -self
        } else {
            self
        }
    }
    #[inline(always)]
    pub fn scale(self, s: f64) -> DD {
        // exact for powers of two
        DD { hi: self.hi * s, lo: self.lo * s }
    }
    pub fn powi(self, k: u32) -> DD {
        let mut r = DD::ONE;
        for _ in 0..k {
            r = r * self;
        }
        r
    }
}

impl Add for DD {
    type Output = DD;
    #[inline(always)]
    fn add(self, o: DD) -> DD {
        let (s, e) = two_sum(self.hi, o.hi);
        let (t, f) = two_sum(self.lo, o.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (h, l) = quick_two_sum(s, e + f);
        DD { hi: h, lo: l }
    }
}

impl DD {
    /// a + b with one two-sum ("sloppy" addition, Hida, Li & Bailey's QD): the error is about
    /// 1e-32 of the larger operand rather than of the sum, which is all a long sum of terms of
    /// one size needs, at half the cost of `+`.
    #[inline(always)]
    pub fn add_fast(self, o: DD) -> DD {
        let (s, e) = two_sum(self.hi, o.hi);
        let (h, l) = quick_two_sum(s, e + (self.lo + o.lo));
        DD { hi: h, lo: l }
    }
}

impl Add<f64> for DD {
    type Output = DD;
    #[inline(always)]
    fn add(self, o: f64) -> DD {
        let (s, e) = two_sum(self.hi, o);
        let (h, l) = quick_two_sum(s, e + self.lo);
        DD { hi: h, lo: l }
    }
}

impl Neg for DD {
    type Output = DD;
    #[inline(always)]
    fn neg(self) -> DD {
        DD { hi: -self.hi, lo: -self.lo }
    }
}

impl Sub for DD {
    type Output = DD;
    #[inline(always)]
    fn sub(self, o: DD) -> DD {
        self + (-o)
    }
}

impl Mul for DD {
    type Output = DD;
    #[inline(always)]
    fn mul(self, o: DD) -> DD {
        let (p, e) = two_prod(self.hi, o.hi);
        let e = e + (self.hi * o.lo + self.lo * o.hi);
        let (h, l) = quick_two_sum(p, e);
        DD { hi: h, lo: l }
    }
}

impl Mul<f64> for DD {
    type Output = DD;
    #[inline(always)]
    fn mul(self, o: f64) -> DD {
        let (p, e) = two_prod(self.hi, o);
        let (h, l) = quick_two_sum(p, e + self.lo * o);
        DD { hi: h, lo: l }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_what_double_loses() {
        let third = DD::ratio(1.0, 3.0);
        let back = third * 3.0 - DD::ONE;
        assert!(back.to_f64().abs() < 1e-31);
        // 1 + 2^-80 - 1 survives
        let tiny = (DD::ONE + 2f64.powi(-80)) - DD::ONE;
        assert_eq!(tiny.to_f64(), 2f64.powi(-80));
        let p = DD::prod(1.0 + 2f64.powi(-30), 1.0 - 2f64.powi(-30));
        assert_eq!((p - DD::ONE).to_f64(), -(2f64.powi(-60)));
    }
}
