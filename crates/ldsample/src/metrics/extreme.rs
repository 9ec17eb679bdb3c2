//! Exact extreme (unanchored box) discrepancy in 2D: sup over boxes [a, b) x [c, e) in
//! `[0,1]^2` of |count/N - area|, as in Dobkin, Eppstein & Mitchell 1996. For every x-slab
//! (closed [a, b] between point coordinates for the excess; open (a, b) with a in {0} u x's,
//! b in x's u {1} for the deficit) the best y-interval is a maximum-difference scan over the
//! slab's sorted y's: O(N^3) in all, parallel over the left edge.

use crate::error::{Error, Result};

/// Inserts the y's of the points sharing x = pts[k].0 into the sorted `ys`; returns the next k.
fn add_column(pts: &[(f64, f64)], mut k: usize, ys: &mut Vec<f64>) -> usize {
    let b = pts[k].0;
    while k < pts.len() && pts[k].0 == b {
        let y = pts[k].1;
        let at = ys.partition_point(|&v| v <= y);
        ys.insert(at, y);
        k += 1;
    }
    k
}

/// (value, box [a, b] x [c, e], closed?) with box = [a, b, c, e].
pub fn extreme_2d(xy: &[f64]) -> Result<(f64, [f64; 4], bool)> {
    use rayon::prelude::*;
    let n = crate::metrics::points::check_points(xy, 2)?;
    if n > 3000 {
        return Err(Error::too_large(format!("extreme discrepancy is O(N^3) here; n = {n} is above 3000")));
    }
    let inv_n = 1.0 / n as f64;
    let mut pts: Vec<(f64, f64)> = xy.chunks_exact(2).map(|p| (p[0], p[1])).collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut xs: Vec<f64> = pts.iter().map(|p| p.0).collect();
    xs.dedup();
    // closed slabs [a, b], a <= b point coordinates: excess
    let excess = xs
        .par_iter()
        .map(|&a| {
            let mut ys: Vec<f64> = Vec::new();
            let mut best = (f64::NEG_INFINITY, [0.0; 4]);
            let start = pts.partition_point(|p| p.0 < a);
            let mut k = start;
            while k < n {
                let b = pts[k].0;
                k = add_column(&pts, k, &mut ys);
                let w = b - a;
                // max over i <= j of (j - i + 1)/N - w (y_j - y_i)
                let (mut min_b, mut arg) = (f64::INFINITY, 0.0);
                for (j, &y) in ys.iter().enumerate() {
                    let bi = j as f64 * inv_n - w * y;
                    if bi < min_b {
                        min_b = bi;
                        arg = y;
                    }
                    let v = (j + 1) as f64 * inv_n - w * y - min_b;
                    if v > best.0 {
                        best = (v, [a, b, arg, y]);
                    }
                }
            }
            best
        })
        .reduce(|| (f64::NEG_INFINITY, [0.0; 4]), |p, q| if q.0 > p.0 || (q.0 == p.0 && q.1 < p.1) { q } else { p });
    // open slabs (a, b): deficit
    let mut lefts = vec![0.0];
    lefts.extend(xs.iter().copied().filter(|&v| v > 0.0));
    let deficit = lefts
        .par_iter()
        .map(|&a| {
            let mut ys: Vec<f64> = Vec::new();
            let mut best = (f64::NEG_INFINITY, [0.0; 4]);
            let mut k = pts.partition_point(|p| p.0 <= a);
            let mut rights: Vec<f64> = Vec::new();
            loop {
                let b = if k < n { pts[k].0 } else { 1.0 };
                if b > a {
                    rights.push(b);
                    let w = b - a;
                    // boundaries 0, ys..., 1: max over i < j of w (Y_j - Y_i) - (j - i - 1)/N
                    let (mut min_b, mut arg) = (w * 0.0 - 0.0, 0.0);
                    let m = ys.len();
                    for j in 1..=m + 1 {
                        let yj = if j <= m { ys[j - 1] } else { 1.0 };
                        let v = (w * yj - (j as f64 - 1.0) * inv_n) - min_b;
                        if v > best.0 {
                            best = (v, [a, b, arg, yj]);
                        }
                        let bj = w * yj - j as f64 * inv_n;
                        if bj < min_b {
                            min_b = bj;
                            arg = yj;
                        }
                    }
                }
                if k >= n {
                    break;
                }
                k = add_column(&pts, k, &mut ys);
            }
            best
        })
        .reduce(|| (f64::NEG_INFINITY, [0.0; 4]), |p, q| if q.0 > p.0 || (q.0 == p.0 && q.1 < p.1) { q } else { p });
    Ok(if deficit.0 >= excess.0 { (deficit.0.max(0.0), deficit.1, false) } else { (excess.0, excess.1, true) })
}

#[cfg(test)]
mod tests {
    fn brute(xy: &[f64]) -> f64 {
        let n = xy.len() / 2;
        let mut xs: Vec<f64> = xy.chunks(2).map(|p| p[0]).chain([0.0, 1.0]).collect();
        let mut ys: Vec<f64> = xy.chunks(2).map(|p| p[1]).chain([0.0, 1.0]).collect();
        xs.sort_by(f64::total_cmp);
        ys.sort_by(f64::total_cmp);
        let mut best: f64 = 0.0;
        for &a in &xs {
            for &b in xs.iter().filter(|&&b| b >= a) {
                for &c in &ys {
                    for &e in ys.iter().filter(|&&e| e >= c) {
                        let area = (b - a) * (e - c);
                        let closed = xy.chunks(2).filter(|p| a <= p[0] && p[0] <= b && c <= p[1] && p[1] <= e).count() as f64 / n as f64;
                        let open = xy.chunks(2).filter(|p| a < p[0] && p[0] < b && c < p[1] && p[1] < e).count() as f64 / n as f64;
                        best = best.max(closed - area).max(area - open);
                    }
                }
            }
        }
        best
    }

    #[test]
    fn matches_brute_force() {
        let mut g = crate::util::pcg::Pcg64::new(5, 0);
        for trial in 0..60 {
            let n = 1 + trial % 11;
            let grid = [0u64, 4, 8][trial % 3];
            let xy: Vec<f64> = (0..2 * n).map(|_| if grid == 0 { g.next_f64() } else { g.below(grid + 1) as f64 / grid as f64 }).collect();
            let (v, bx, closed) = super::extreme_2d(&xy).unwrap();
            let b = brute(&xy);
            assert!((v - b).abs() < 1e-15, "trial {trial}: {v} vs {b}");
            let area = (bx[1] - bx[0]) * (bx[3] - bx[2]);
            let cnt = xy
                .chunks(2)
                .filter(|p| if closed { bx[0] <= p[0] && p[0] <= bx[1] && bx[2] <= p[1] && p[1] <= bx[3] } else { bx[0] < p[0] && p[0] < bx[1] && bx[2] < p[1] && p[1] < bx[3] })
                .count() as f64
                / n as f64;
            assert!(((if closed { cnt - area } else { area - cnt }) - v).abs() < 1e-15, "box attains");
        }
    }
}
