//! The periodogram of a 2D point set: P(k) = |sum_j exp(-2 pi i k . x_j)|^2 / N for integer
//! frequencies k in [-K/2, K/2)^2, computed exactly (no binning). The exponential separates,
//! exp(-2 pi i (k1 x + k2 y)) = a_j(k1) b_j(k2), so F = A^T B is a complex matrix product,
//! accumulated over blocks of points with rows in parallel. Phases are reduced modulo 1
//! before sin/cos, so large k lose no accuracy.

use crate::error::{Error, Result};

/// K x K periodogram, row k1 + K/2, column k2 + K/2 (k1 along x).
pub fn periodogram(xy: &[f64], k: usize) -> Result<Vec<f64>> {
    use rayon::prelude::*;
    let n = crate::metrics::points::check_points(xy, 2)?;
    if !(2..=2048).contains(&k) || k % 2 != 0 {
        return Err(Error::invalid(format!("periodogram size K must be even and in 2..=2048; got {k}")));
    }
    let half = (k / 2) as i64;
    let cols = k / 2 + 1; // k2 in 0..=K/2 (the other half by symmetry P(-k) = P(k))
    let rows = k + 1; // k1 in -K/2..=K/2, so that every k2 < 0 entry has its mirror
    let mut fr = vec![0.0f64; rows * cols];
    let mut fi = vec![0.0f64; rows * cols];
    const BLOCK: usize = 512;
    let tau = std::f64::consts::TAU;
    crate::util::progress::expect(n.div_ceil(BLOCK) as u64);
    for start in (0..n).step_by(BLOCK) {
        if crate::util::cancel::requested() {
            break; // interrupted: the caller discards the result
        }
        crate::util::progress::advance(1);
        let end = (start + BLOCK).min(n);
        let m = end - start;
        // a[j][r] for k1 = r - K/2, b[j][c] for k2 = c
        let mut ar = vec![0.0; m * rows];
        let mut ai = vec![0.0; m * rows];
        let mut br = vec![0.0; m * cols];
        let mut bi = vec![0.0; m * cols];
        for j in 0..m {
            let (x, y) = (xy[2 * (start + j)], xy[2 * (start + j) + 1]);
            for r in 0..rows {
                let f = ((r as i64 - half) as f64 * x).rem_euclid(1.0);
                let (s, c) = (tau * f).sin_cos();
                ar[j * rows + r] = c;
                ai[j * rows + r] = -s;
            }
            for c2 in 0..cols {
                let f = (c2 as f64 * y).rem_euclid(1.0);
                let (s, c) = (tau * f).sin_cos();
                br[j * cols + c2] = c;
                bi[j * cols + c2] = -s;
            }
        }
        fr.par_chunks_mut(cols).zip(fi.par_chunks_mut(cols)).enumerate().for_each(|(r, (rr, ri))| {
            for j in 0..m {
                let (xr, xi) = (ar[j * rows + r], ai[j * rows + r]);
                let (yr, yi) = (&br[j * cols..(j + 1) * cols], &bi[j * cols..(j + 1) * cols]);
                for c2 in 0..cols {
                    rr[c2] += xr * yr[c2] - xi * yi[c2];
                    ri[c2] += xr * yi[c2] + xi * yr[c2];
                }
            }
        });
    }
    let mut p = vec![0.0; k * k];
    for r in 0..k {
        for c in 0..k {
            let k1 = r as i64 - half;
            let k2 = c as i64 - half;
            // P(k1, k2) = P(-k1, -k2)
            let (rr, cc) = if k2 >= 0 { (r, k2 as usize) } else { ((-k1 + half) as usize, (-k2) as usize) };
            let (re, im) = (fr[rr * cols + cc], fi[rr * cols + cc]);
            p[r * k + c] = (re * re + im * im) / n as f64;
        }
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    #[test]
    fn matches_the_direct_sum() {
        let mut g = crate::util::pcg::Pcg64::new(2, 0);
        let xy: Vec<f64> = (0..2 * 700).map(|_| g.next_f64()).collect();
        let k = 8;
        let p = super::periodogram(&xy, k).unwrap();
        for r in 0..k {
            for c in 0..k {
                let (k1, k2) = (r as f64 - 4.0, c as f64 - 4.0);
                let (mut re, mut im) = (0.0, 0.0);
                for q in xy.chunks(2) {
                    let ph = -std::f64::consts::TAU * (k1 * q[0] + k2 * q[1]);
                    re += ph.cos();
                    im += ph.sin();
                }
                let want = (re * re + im * im) / 700.0;
                assert!((p[r * k + c] - want).abs() < 1e-9 * want.max(1.0), "{k1} {k2}");
            }
        }
        // DC term is N
        assert!((p[4 * k + 4] - 700.0).abs() < 1e-9);
    }
}
