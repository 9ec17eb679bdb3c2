//! Exact 2D star discrepancy by a sweep over x (anchored boxes [0, x)); `star_2d` hands large
//! sets to the blocked O(N^1.5) sweep.
//!
//! D*_N = sup over boxes B = [0, x) of |#(P in B)/N - vol(B)|. The supremum is attained on the
//! critical grid ({x_k} u {1}) x ({y_k} u {1}): closed boxes [0, x] give the excess
//! count/N - xy, open boxes [0, x) the deficit xy - count/N. The 2D routine sweeps x over the
//! distinct point coordinates and keeps, for every critical y, the count of points already
//! passed below it: O(N * distinct x) time, O(N) memory, and vectorised inner loops.

use crate::error::{Error, Result};
use crate::metrics::star::boxes::{check_unit, StarResult};

/// Exact D* of n points in `[0,1]^2` given as row-major (x, y) pairs.
pub fn star_2d(xy: &[f64]) -> Result<StarResult> {
    if xy.len() % 2 != 0 || xy.is_empty() {
        return Err(Error::invalid(format!("2D star discrepancy needs (n, 2) points, n >= 1; got {} values", xy.len())));
    }
    check_unit(xy)?;
    if xy.len() / 2 < 256 {
        return star_2d_strided(xy, 1);
    }
    let (value, corner, closed) = crate::metrics::star::blocked::star_2d_blocked(xy);
    Ok(StarResult { value, corner, closed })
}

/// Exact D* in 2D, or a lower bound evaluating only every `stride`-th distinct x (stride 1:
/// exact). The bound is the maximum over a subset of the critical boxes, so it never exceeds D*.
pub fn star_2d_strided(xy: &[f64], stride: usize) -> Result<StarResult> {
    if xy.len() % 2 != 0 || xy.is_empty() {
        return Err(Error::invalid(format!("2D star discrepancy needs (n, 2) points, n >= 1; got {} values", xy.len())));
    }
    check_unit(xy)?;
    let n = xy.len() / 2;
    let inv_n = 1.0 / n as f64;
    // critical y values: distinct point y's plus 1
    let mut ys: Vec<f64> = xy.chunks_exact(2).map(|p| p[1]).collect();
    ys.push(1.0);
    ys.sort_by(|a, b| a.total_cmp(b));
    ys.dedup();
    let m = ys.len();
    // points by x, each with the rank of its y
    let mut pts: Vec<(f64, usize)> = xy
        .chunks_exact(2)
        .map(|p| (p[0], ys.partition_point(|&v| v < p[1])))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    // below[j] = #(points passed with y <= ys[j]); added[j] collects a group's increments
    let mut below = vec![0f64; m];
    let mut added = vec![0u32; m];
    let mut best = StarResult { value: 0.0, corner: [0.0, 0.0], closed: false };
    let mut i = 0;
    let mut group = 0usize;
    let mut pending = false;
    let mut xs_stops: Vec<f64> = Vec::new();
    {
        let mut k = 0;
        while k < n {
            let v = pts[k].0;
            xs_stops.push(v);
            while k < n && pts[k].0 == v {
                k += 1;
            }
        }
        if xs_stops.last() != Some(&1.0) {
            xs_stops.push(1.0);
        }
    }
    for &x in &xs_stops {
        let evaluate = stride <= 1 || group % stride == 0 || x == 1.0;
        group += 1;
        // points with coordinate < x are all in `below` (after flushing pending additions)
        if evaluate && pending {
            flush(&mut below, &mut added);
            pending = false;
        }
        if evaluate {
            // open boxes [0, x) x [0, ys[j]): count = below[j - 1]
            let v = max_open(&below, &ys, x, inv_n);
            if v > best.value {
                let at = (0..m).find(|&j| x * ys[j] - if j == 0 { 0.0 } else { below[j - 1] } * inv_n == v).unwrap_or(0);
                best = StarResult { value: v, corner: [x, ys[at]], closed: false };
            }
        }
        // pass the points with coordinate x
        while i < n && pts[i].0 == x {
            added[pts[i].1] += 1;
            pending = true;
            i += 1;
        }
        if evaluate {
            if pending {
                flush(&mut below, &mut added);
                pending = false;
            }
            let v = max_closed(&below, &ys, x, inv_n);
            if v > best.value {
                let at = (0..m).find(|&j| below[j] * inv_n - x * ys[j] == v).unwrap_or(0);
                best = StarResult { value: v, corner: [x, ys[at]], closed: true };
            }
        }
    }
    Ok(best)
}

/// below[j] += sum_{r <= j} added[r]; added is cleared.
fn flush(below: &mut [f64], added: &mut [u32]) {
    let mut run = 0u32;
    for (b, a) in below.iter_mut().zip(added.iter_mut()) {
        run += *a;
        *a = 0;
        *b += run as f64;
    }
}

/// max_j x ys[j] - below[j - 1] / N (below[-1] = 0).
fn max_open(below: &[f64], ys: &[f64], x: f64, inv_n: f64) -> f64 {
    let m = ys.len();
    let first = x * ys[0];
    let (ys1, b0) = (&ys[1..], &below[..m - 1]);
    first.max(crate::util::simd::lane_max(m - 1, |j| x * ys1[j] - b0[j] * inv_n))
}

/// max_j below[j] / N - x ys[j].
fn max_closed(below: &[f64], ys: &[f64], x: f64, inv_n: f64) -> f64 {
    let m = ys.len();
    let (ys, below) = (&ys[..m], &below[..m]);
    crate::util::simd::lane_max(m, |j| below[j] * inv_n - x * ys[j])
}
