//! cos(t) for 0 <= t < 2^20 in straight-line code the compiler vectorises: Cody-Waite reduction
//! by pi/2 in three parts (the split constants of fdlibm's __ieee754_rem_pio2, facts) and
//! Taylor polynomials on [-pi/4, pi/4] to degree 18 / 17. Error below 4e-16 absolute (tested
//! against the standard library).

const TWO_OVER_PI: f64 = 0.636_619_772_367_581_3;
const PIO2_1: f64 = 1.570_796_326_734_125_6e0; // first 33 bits of pi/2
const PIO2_2: f64 = 6.077_100_506_506_192_2e-11; // next 33 bits
const PIO2_3: f64 = 2.022_266_248_795_950_6e-21; // the rest

/// 1.5 * 2^52: adding and subtracting it rounds to the nearest integer (|x| < 2^51) without
/// a libm call, so the loop vectorises on any x86-64.
const ROUND: f64 = 6_755_399_441_055_744.0;

#[inline(always)]
fn round(x: f64) -> f64 {
    (x + ROUND) - ROUND
}

#[inline(always)]
/// cos(t) for 0 <= t < 2^20, error below 4e-16.
pub fn cos(t: f64) -> f64 {
    let k = round(t * TWO_OVER_PI);
    let r = ((t - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let r2 = r * r;
    // cos r and sin r by Horner in r^2 (1/n! coefficients)
    let c = 1.0
        + r2 * (-0.5
            + r2 * (1.0 / 24.0
                + r2 * (-1.0 / 720.0
                    + r2 * (1.0 / 40320.0
                        + r2 * (-1.0 / 3628800.0
                            + r2 * (1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0 + r2 * (1.0 / 20922789888000.0 + r2 * (-1.0 / 6402373705728000.0)))))))));
    let s = r
        * (1.0
            + r2 * (-1.0 / 6.0
                + r2 * (1.0 / 120.0
                    + r2 * (-1.0 / 5040.0
                        + r2 * (1.0 / 362880.0
                            + r2 * (-1.0 / 39916800.0 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0 + r2 * (1.0 / 355687428096000.0)))))))));
    // k mod 4: k/4 has fraction 0, 1/4, 1/2 or 3/4, so floor(k/4) = round(k/4 - 3/8)
    let q = k - 4.0 * round(k * 0.25 - 0.375);
    let v0 = if q == 0.0 { c } else { 0.0 };
    let v1 = if q == 1.0 { -s } else { 0.0 };
    let v2 = if q == 2.0 { -c } else { 0.0 };
    let v3 = if q == 3.0 { s } else { 0.0 };
    v0 + v1 + v2 + v3
}

#[cfg(test)]
mod tests {
    #[test]
    fn agrees_with_the_standard_library() {
        let mut g = crate::util::pcg::Pcg64::new(1, 0);
        let mut worst: f64 = 0.0;
        for i in 0..2_000_000 {
            let t = if i % 2 == 0 { g.next_f64() * 1000.0 } else { g.next_f64() * 8.0 };
            worst = worst.max((super::cos(t) - t.cos()).abs());
        }
        assert!(worst < 4e-16, "worst {worst:e}");
    }
}
