//! A radix-2 complex FFT, used for the cyclic convolutions of the fast CBC lattice search.

use std::f64::consts::PI;

/// In-place FFT of re/im (length a power of two); `inverse` uses e^{+i} and divides by n.
pub fn fft(re: &mut [f64], im: &mut [f64], inverse: bool) {
    let n = re.len();
    debug_assert!(n.is_power_of_two() && im.len() == n);
    let bits = n.trailing_zeros();
    for i in 0..n {
        let j = if bits == 0 { 0 } else { i.reverse_bits() >> (usize::BITS - bits) };
        if j > i {
            re.swap(i, j);
            im.swap(i, j);
        }
    }
    let sign = if inverse { 1.0 } else { -1.0 };
    let mut len = 2;
    while len <= n {
        let ang = sign * 2.0 * PI / len as f64;
        let half = len / 2;
        // twiddles computed directly (no recurrence drift)
        let tw: Vec<(f64, f64)> = (0..half).map(|k| ((ang * k as f64).cos(), (ang * k as f64).sin())).collect();
        for start in (0..n).step_by(len) {
            for (k, &(wr, wi)) in tw.iter().enumerate() {
                let (a, b) = (start + k, start + k + half);
                let (xr, xi) = (re[b] * wr - im[b] * wi, re[b] * wi + im[b] * wr);
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
        }
        len <<= 1;
    }
    if inverse {
        let s = 1.0 / n as f64;
        re.iter_mut().for_each(|x| *x *= s);
        im.iter_mut().for_each(|x| *x *= s);
    }
}

/// Cyclic convolution `c[i] = sum_k a[k] b[(i - k) mod n]` of two real sequences of length n.
pub fn cyclic_convolution(a: &[f64], b: &[f64]) -> Vec<f64> {
    let n = a.len();
    assert_eq!(b.len(), n);
    let size = (2 * n).next_power_of_two();
    let (mut ar, mut ai) = (vec![0.0; size], vec![0.0; size]);
    let (mut br, mut bi) = (vec![0.0; size], vec![0.0; size]);
    ar[..n].copy_from_slice(a);
    br[..n].copy_from_slice(b);
    fft(&mut ar, &mut ai, false);
    fft(&mut br, &mut bi, false);
    for k in 0..size {
        let (r, i) = (ar[k] * br[k] - ai[k] * bi[k], ar[k] * bi[k] + ai[k] * br[k]);
        ar[k] = r;
        ai[k] = i;
    }
    fft(&mut ar, &mut ai, true);
    (0..n).map(|i| ar[i] + if i + n < size { ar[i + n] } else { 0.0 }).collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn convolution_matches_direct_sum() {
        for n in [1usize, 2, 3, 7, 12, 100] {
            let a: Vec<f64> = (0..n).map(|i| ((i * 7 + 3) % 11) as f64 - 5.0).collect();
            let b: Vec<f64> = (0..n).map(|i| ((i * 5 + 1) % 13) as f64 * 0.25).collect();
            let c = super::cyclic_convolution(&a, &b);
            for i in 0..n {
                let direct: f64 = (0..n).map(|k| a[k] * b[(i + n - k) % n]).sum();
                assert!((c[i] - direct).abs() < 1e-9, "n={n} i={i}");
            }
        }
    }
}
