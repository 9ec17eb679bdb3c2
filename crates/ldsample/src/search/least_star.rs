//! The least-star driver every parameter search shares: candidates ranked by exact 2D star
//! discrepancy, by branch and bound over a cheap lower bound.

use crate::metrics::star::{star_2d, star_2d_strided};

/// The `keep` candidates of least exact 2D star discrepancy, best first (ties by `tie`).
///
/// Branch and bound: a lower bound (the discrepancy over every `stride`-th critical x) is
/// computed for all, then exact values in increasing bound order until the next bound exceeds
/// the keep-th best exact value, so the result equals an exhaustive exact search.
pub fn least_star<C, P, T>(cands: &[C], points: P, stride: usize, keep: usize, tie: T, progress: &(dyn Fn(usize, usize) + Sync)) -> Vec<(C, f64)>
where
    C: Copy + Send + Sync,
    P: Fn(C) -> Vec<f64> + Sync,
    T: Fn(&C, &C) -> std::cmp::Ordering,
{
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let keep = keep.max(1);
    let total = cands.len();
    let done = AtomicUsize::new(0);
    let mut bounded: Vec<(f64, C)> = cands
        .par_iter()
        .map(|&c| {
            if crate::util::cancel::requested() {
                return (f64::INFINITY, c); // interrupted: the caller discards the result
            }
            let lb = star_2d_strided(&points(c), stride).map(|r| r.value).unwrap_or(f64::INFINITY);
            let k = done.fetch_add(1, Ordering::Relaxed) + 1;
            if k % 256 == 0 || k == total {
                progress(k, total);
            }
            (lb, c)
        })
        .collect();
    bounded.sort_by(|a, b| a.0.total_cmp(&b.0).then(tie(&a.1, &b.1)));
    let mut exact: Vec<(C, f64)> = Vec::new();
    let batch = rayon::current_num_threads().max(1) * 4;
    let mut next = 0;
    while next < bounded.len() && !crate::util::cancel::requested() {
        if exact.len() >= keep && bounded[next].0 > exact[keep - 1].1 {
            break;
        }
        let end = (next + batch).min(bounded.len());
        let new: Vec<(C, f64)> = bounded[next..end]
            .par_iter()
            .map(|&(lb, c)| {
                let v = if stride <= 1 { lb } else { star_2d(&points(c)).map(|r| r.value).unwrap_or(f64::INFINITY) };
                (c, v)
            })
            .collect();
        exact.extend(new);
        exact.sort_by(|a, b| a.1.total_cmp(&b.1).then(tie(&a.0, &b.0)));
        exact.truncate(keep);
        next = end;
    }
    exact
}

