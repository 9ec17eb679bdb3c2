//! Exact star discrepancy in one and two dimensions (anchored boxes [0, x)).
//!
//! D*_N = sup over boxes B = [0, x) of |#(P in B)/N - vol(B)|. The supremum is attained on the
//! critical grid ({x_k} u {1}) x ({y_k} u {1}): closed boxes [0, x] give the excess
//! count/N - xy, open boxes [0, x) the deficit xy - count/N. The 2D routine sweeps x over the
//! distinct point coordinates and keeps, for every critical y, the count of points already
//! passed below it: O(N * distinct x) time, O(N) memory, and vectorised inner loops.

use crate::error::{Error, Result};

/// Where D* is attained: the box [0, x) x [0, y) (closed or open) and which side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StarResult {
    /// D*_N, in [0, 1].
    pub value: f64,
    /// The corner of the extremal box.
    pub corner: [f64; 2],
    /// True when the box is closed and holds too many points (count/N - vol).
    pub closed: bool,
}

fn check_unit(points: &[f64]) -> Result<()> {
    if let Some((i, x)) = points.iter().enumerate().find(|(_, x)| !(0.0..=1.0).contains(*x)) {
        return Err(Error::invalid(format!("point coordinate {i} is {x}; star discrepancy needs every coordinate in [0, 1]")));
    }
    Ok(())
}

/// Exact D* of n points in [0,1] (closed form over the sorted coordinates).
pub fn star_1d(x: &[f64]) -> Result<StarResult> {
    check_unit(x)?;
    if x.is_empty() {
        return Err(Error::invalid("star discrepancy needs at least one point"));
    }
    let mut s = x.to_vec();
    s.sort_by(|a, b| a.total_cmp(b));
    let n = s.len() as f64;
    let mut best = StarResult { value: 0.0, corner: [0.0, 1.0], closed: false };
    let mut i = 0;
    while i < s.len() {
        let v = s[i];
        let below = i; // points < v
        let mut j = i;
        while j < s.len() && s[j] == v {
            j += 1;
        }
        let open = v - below as f64 / n;
        let closed = j as f64 / n - v;
        if open > best.value {
            best = StarResult { value: open, corner: [v, 1.0], closed: false };
        }
        if closed > best.value {
            best = StarResult { value: closed, corner: [v, 1.0], closed: true };
        }
        i = j;
    }
    // the box [0, 1) itself
    let below_one = s.iter().filter(|&&v| v < 1.0).count() as f64;
    if 1.0 - below_one / n > best.value {
        best = StarResult { value: 1.0 - below_one / n, corner: [1.0, 1.0], closed: false };
    }
    Ok(best)
}

/// Exact D* of n points in [0,1]^2 given as row-major (x, y) pairs.
pub fn star_2d(xy: &[f64]) -> Result<StarResult> {
    if xy.len() % 2 != 0 || xy.is_empty() {
        return Err(Error::invalid(format!("2D star discrepancy needs (n, 2) points, n >= 1; got {} values", xy.len())));
    }
    check_unit(xy)?;
    if xy.len() / 2 < 256 {
        return star_2d_strided(xy, 1);
    }
    let (value, corner, closed) = crate::star2d_blocked::star_2d_blocked(xy);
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

/// D* in any dimension with the box that attains it.
#[derive(Debug, Clone, PartialEq)]
pub struct StarBox {
    pub value: f64,
    pub corner: Vec<f64>,
    pub closed: bool,
}

/// Elementary operations an exact star discrepancy costs, roughly (N^(d - 1/2) for d >= 2).
pub fn exact_star_cost(n: usize, d: usize) -> f64 {
    match d {
        1 => n as f64 * (n as f64).log2().max(1.0),
        _ => 2.0 * (n as f64).powf(d as f64 - 0.5),
    }
}

/// Work above which `star_exact` refuses and points to the threshold-accepting bound.
pub const MAX_EXACT_STAR_COST: f64 = 2e11;

/// Exact star discrepancy of n points in [0,1]^d. d = 1: the closed form; d = 2: the blocked
/// sweep, O(N^1.5); d >= 3: a sweep over the last coordinate whose every stop is a weighted
/// (d-1)-dimensional problem on the points below it, O(N^(d-1/2)) (3D: O(N^2.5), the class of
/// Dobkin, Eppstein & Mitchell 1996).
pub fn star_exact(x: &[f64], d: usize) -> Result<StarBox> {
    let n = crate::l2::check_points(x, d)?;
    let cost = exact_star_cost(n, d);
    if cost > MAX_EXACT_STAR_COST {
        return Err(Error::too_large(format!(
            "exact star discrepancy of n = {n} points in d = {d} costs about {cost:.1e} operations (limit {MAX_EXACT_STAR_COST:.0e}); use method 'star-bound' (threshold accepting: a certified lower bound)"
        )));
    }
    match d {
        1 => star_1d(x).map(|r| StarBox { value: r.value, corner: vec![r.corner[0]], closed: r.closed }),
        2 => star_2d(x).map(|r| StarBox { value: r.value, corner: r.corner.to_vec(), closed: r.closed }),
        _ => {
            let inv_n = 1.0 / n as f64;
            let (c, o) = rayon::join(|| weighted_max(x, d, inv_n, 1.0, true, true), || weighted_max(x, d, inv_n, 1.0, false, true));
            Ok(if o.0 >= c.0 {
                StarBox { value: o.0.max(0.0), corner: o.1, closed: false }
            } else {
                StarBox { value: c.0, corner: c.1, closed: true }
            })
        }
    }
}

/// max over critical boxes of count/N - w vol (closed) or w vol - count/N (open) for the rows
/// of `x` (d columns); N is fixed by inv_n, so subsets keep the full point count.
fn weighted_max(x: &[f64], d: usize, inv_n: f64, w: f64, closed: bool, parallel: bool) -> (f64, Vec<f64>) {
    let k = x.len() / d;
    if d == 2 {
        let (pts, ys) = crate::star2d_blocked::prepare(x);
        let (v, c) = crate::star2d_blocked::sweep_2d(&pts, &ys, inv_n, w, closed);
        return (v, c.to_vec());
    }
    // sort rows by the last coordinate; stop at each distinct value and at 1
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&a, &b| x[a * d + d - 1].total_cmp(&x[b * d + d - 1]));
    let mut stops: Vec<(f64, usize, usize)> = Vec::new(); // (z, #rows < z, #rows <= z)
    let mut i = 0;
    while i < k {
        let z = x[order[i] * d + d - 1];
        let mut j = i;
        while j < k && x[order[j] * d + d - 1] == z {
            j += 1;
        }
        stops.push((z, i, j));
        i = j;
    }
    if stops.last().map(|s| s.0) != Some(1.0) {
        stops.push((1.0, k, k));
    }
    let sub: Vec<f64> = order.iter().flat_map(|&r| x[r * d..r * d + d - 1].iter().copied()).collect();
    let solve = |&(z, lt, le): &(f64, usize, usize)| {
        let rows = if closed { le } else { lt };
        let (v, mut c) = weighted_max(&sub[..rows * (d - 1)], d - 1, inv_n, w * z, closed, false);
        c.push(z);
        (v, c)
    };
    let run = |idx: &[usize]| -> Vec<(f64, Vec<f64>)> {
        if parallel {
            use rayon::prelude::*;
            idx.par_iter().map(|&i| solve(&stops[i])).collect()
        } else {
            idx.iter().map(|&i| solve(&stops[i])).collect()
        }
    };
    // Exact values at every r-th stop bound all the others (the value moves by at most the
    // points added over N one way and by w times the z step the other way), so only stops
    // whose bound beats the best value found need their own sweep.
    let l = stops.len();
    let r = ((l as f64).sqrt() as usize / 4).max(1);
    let sample: Vec<usize> = (0..l).step_by(r).chain(std::iter::once(l - 1)).collect::<std::collections::BTreeSet<_>>().into_iter().collect();
    let mut value: Vec<Option<(f64, Vec<f64>)>> = vec![None; l];
    for (&i, v) in sample.iter().zip(run(&sample)) {
        value[i] = Some(v);
    }
    let best_of = |value: &[Option<(f64, Vec<f64>)>]| {
        value.iter().flatten().fold((f64::NEG_INFINITY, Vec::new()), |a, b| if b.0 > a.0 { b.clone() } else { a })
    };
    let mut best = best_of(&value);
    // bound from stop a (earlier) and stop b (later) onto stop i
    let count = |i: usize| if closed { stops[i].2 } else { stops[i].1 } as f64;
    let bound = |a: usize, va: f64, i: usize, forward: bool| -> f64 {
        // forward: from an earlier stop a to a later i; else from a later a to an earlier i
        let (dz, dc) = if forward { (stops[i].0 - stops[a].0, count(i) - count(a)) } else { (stops[a].0 - stops[i].0, count(a) - count(i)) };
        match (closed, forward) {
            (true, true) => va + dc * inv_n,
            (true, false) => va + w * dz,
            (false, true) => va + w * dz,
            (false, false) => va + dc * inv_n,
        }
    };
    // Sweep the stop of highest bound, re-deriving every bound from its nearest exact
    // neighbours after each batch: evaluations cluster where the maximum can still be.
    let batch = if parallel { rayon::current_num_threads().max(1) * 2 } else { 1 };
    let mut ub = vec![f64::INFINITY; l];
    loop {
        let mut prev: Option<usize> = None;
        for i in 0..l {
            match &value[i] {
                Some(_) => prev = Some(i),
                None => ub[i] = prev.map_or(f64::INFINITY, |a| bound(a, value[a].as_ref().unwrap().0, i, true)),
            }
        }
        let mut next: Option<usize> = None;
        for i in (0..l).rev() {
            match &value[i] {
                Some(_) => next = Some(i),
                None => {
                    if let Some(b) = next {
                        ub[i] = ub[i].min(bound(b, value[b].as_ref().unwrap().0, i, false));
                    }
                }
            }
        }
        let mut cands: Vec<(f64, usize)> = (0..l).filter(|&i| value[i].is_none() && ub[i] > best.0).map(|i| (ub[i], i)).collect();
        if cands.is_empty() {
            break;
        }
        let take = batch.min(cands.len());
        cands.select_nth_unstable_by(take - 1, |p, q| q.0.total_cmp(&p.0).then(p.1.cmp(&q.1)));
        let idx: Vec<usize> = cands[..take].iter().map(|c| c.1).collect();
        for (&i, v) in idx.iter().zip(run(&idx)) {
            value[i] = Some(v);
        }
        best = best_of(&value);
    }
    best
}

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
    while next < bounded.len() {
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

/// below[j] += sum_{r <= j} added[r]; added is cleared.
fn flush(below: &mut [f64], added: &mut [u32]) {
    let mut run = 0u32;
    for (b, a) in below.iter_mut().zip(added.iter_mut()) {
        run += *a;
        *a = 0;
        *b += run as f64;
    }
}

/// Eight independent running maxima, so the loop vectorises without reassociating anything.
#[inline(always)]
pub(crate) fn lane_max(n: usize, f: impl Fn(usize) -> f64) -> f64 {
    let mut acc = [f64::NEG_INFINITY; 8];
    let full = n / 8 * 8;
    for base in (0..full).step_by(8) {
        for (l, a) in acc.iter_mut().enumerate() {
            let d = f(base + l);
            *a = if d > *a { d } else { *a };
        }
    }
    for j in full..n {
        let d = f(j);
        acc[0] = if d > acc[0] { d } else { acc[0] };
    }
    acc.iter().copied().fold(f64::NEG_INFINITY, |a, b| if b > a { b } else { a })
}

/// max_j x ys[j] - below[j - 1] / N (below[-1] = 0).
fn max_open(below: &[f64], ys: &[f64], x: f64, inv_n: f64) -> f64 {
    let m = ys.len();
    let first = x * ys[0];
    let (ys1, b0) = (&ys[1..], &below[..m - 1]);
    first.max(lane_max(m - 1, |j| x * ys1[j] - b0[j] * inv_n))
}

/// max_j below[j] / N - x ys[j].
fn max_closed(below: &[f64], ys: &[f64], x: f64, inv_n: f64) -> f64 {
    let m = ys.len();
    let (ys, below) = (&ys[..m], &below[..m]);
    lane_max(m, |j| below[j] * inv_n - x * ys[j])
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// O(n^3) reference over the critical grid.
    pub fn brute_2d(xy: &[f64]) -> f64 {
        let n = xy.len() / 2;
        let mut xs: Vec<f64> = xy.chunks(2).map(|p| p[0]).chain([1.0]).collect();
        let mut ys: Vec<f64> = xy.chunks(2).map(|p| p[1]).chain([1.0]).collect();
        xs.sort_by(f64::total_cmp);
        ys.sort_by(f64::total_cmp);
        let mut best: f64 = 0.0;
        for &a in &xs {
            for &b in &ys {
                let c = xy.chunks(2).filter(|p| p[0] <= a && p[1] <= b).count() as f64 / n as f64;
                let o = xy.chunks(2).filter(|p| p[0] < a && p[1] < b).count() as f64 / n as f64;
                best = best.max(c - a * b).max(a * b - o);
            }
        }
        best
    }

    #[test]
    fn matches_brute_force_with_ties_duplicates_and_zeros() {
        let mut g = crate::rng::Pcg64::new(4, 0);
        for trial in 0..300 {
            let n = 1 + trial % 23;
            let grid = [0u64, 4, 16, 1 << 30][trial % 4];
            let xy: Vec<f64> = (0..2 * n)
                .map(|_| if grid == 0 { g.next_f64() } else { g.below(grid + 1) as f64 / grid as f64 })
                .collect();
            let r = star_2d(&xy).unwrap();
            let b = brute_2d(&xy);
            assert!((r.value - b).abs() < 1e-15, "trial {trial}: {} vs {b}", r.value);
            for s in [2, 3, 7] {
                assert!(star_2d_strided(&xy, s).unwrap().value <= r.value + 1e-15);
            }
        }
    }

    #[test]
    fn blocked_sweep_equals_the_plain_sweep() {
        let mut g = crate::rng::Pcg64::new(9, 0);
        for trial in 0..60 {
            let n = [1usize, 2, 5, 17, 100, 300, 1000, 3000][trial % 8];
            let grid = [0u64, 8, 64, 1 << 20][trial % 4];
            let xy: Vec<f64> = (0..2 * n)
                .map(|_| if grid == 0 { g.next_f64() } else { g.below(grid + 1) as f64 / grid as f64 })
                .collect();
            let (v, corner, closed) = crate::star2d_blocked::star_2d_blocked(&xy);
            let plain = star_2d_strided(&xy, 1).unwrap();
            assert!((v - plain.value).abs() <= 4e-16, "trial {trial} n={n}: {v} vs {}", plain.value);
            // the reported box attains the value
            let cnt = xy.chunks(2).filter(|p| if closed { p[0] <= corner[0] && p[1] <= corner[1] } else { p[0] < corner[0] && p[1] < corner[1] }).count();
            let local = cnt as f64 / n as f64 - corner[0] * corner[1];
            assert!((if closed { local } else { -local } - v).abs() <= 4e-16);
        }
    }

    /// Brute force over the critical grid in d dims (tiny n only).
    fn brute_nd(x: &[f64], d: usize) -> f64 {
        let n = x.len() / d;
        let grids: Vec<Vec<f64>> = (0..d)
            .map(|k| {
                let mut g: Vec<f64> = x.chunks(d).map(|p| p[k]).chain([1.0]).collect();
                g.sort_by(f64::total_cmp);
                g.dedup();
                g
            })
            .collect();
        let mut best: f64 = 0.0;
        let mut idx = vec![0usize; d];
        loop {
            let c: Vec<f64> = (0..d).map(|k| grids[k][idx[k]]).collect();
            let vol: f64 = c.iter().product();
            let le = x.chunks(d).filter(|p| p.iter().zip(&c).all(|(a, b)| a <= b)).count() as f64 / n as f64;
            let lt = x.chunks(d).filter(|p| p.iter().zip(&c).all(|(a, b)| a < b)).count() as f64 / n as f64;
            best = best.max(le - vol).max(vol - lt);
            let mut k = 0;
            loop {
                if k == d {
                    return best;
                }
                idx[k] += 1;
                if idx[k] < grids[k].len() {
                    break;
                }
                idx[k] = 0;
                k += 1;
            }
        }
    }

    #[test]
    fn higher_dimensions_match_brute_force() {
        let mut g = crate::rng::Pcg64::new(21, 0);
        for trial in 0..80 {
            let d = 3 + trial % 2;
            let n = 1 + trial % 13;
            let grid = [0u64, 4, 8][trial % 3];
            let x: Vec<f64> = (0..d * n).map(|_| if grid == 0 { g.next_f64() } else { g.below(grid + 1) as f64 / grid as f64 }).collect();
            let r = star_exact(&x, d).unwrap();
            let b = brute_nd(&x, d);
            assert!((r.value - b).abs() < 1e-15, "trial {trial} d={d} n={n}: {} vs {b}", r.value);
            // the reported box attains the value
            let cnt = x.chunks(d).filter(|p| p.iter().zip(&r.corner).all(|(a, c)| if r.closed { a <= c } else { a < c })).count() as f64 / n as f64;
            let vol: f64 = r.corner.iter().product();
            assert!(((if r.closed { cnt - vol } else { vol - cnt }) - r.value).abs() < 1e-15);
        }
        for d in [1usize, 2] {
            let x: Vec<f64> = (0..d * 9).map(|_| g.next_f64()).collect();
            assert!((star_exact(&x, d).unwrap().value - brute_nd(&x, d)).abs() < 1e-15);
        }
        assert!(star_exact(&vec![0.5; 6 * 100_000], 6).unwrap_err().message().contains("star-bound"));
    }

    /// The d >= 3 recursion without any pruning: every stop swept.
    fn unpruned(x: &[f64], d: usize, inv_n: f64, w: f64, closed: bool) -> f64 {
        if d == 2 {
            let (pts, ys) = crate::star2d_blocked::prepare(x);
            return crate::star2d_blocked::sweep_2d(&pts, &ys, inv_n, w, closed).0;
        }
        let mut zs: Vec<f64> = x.chunks(d).map(|p| p[d - 1]).chain([1.0]).collect();
        zs.sort_by(f64::total_cmp);
        zs.dedup();
        zs.iter()
            .map(|&z| {
                let sub: Vec<f64> = x.chunks(d).filter(|p| if closed { p[d - 1] <= z } else { p[d - 1] < z }).flat_map(|p| p[..d - 1].to_vec()).collect();
                unpruned(&sub, d - 1, inv_n, w * z, closed)
            })
            .fold(f64::NEG_INFINITY, f64::max)
    }

    #[test]
    fn pruned_sweep_equals_the_full_sweep() {
        let mut g = crate::rng::Pcg64::new(77, 0);
        for (trial, (n, d)) in [(300usize, 3usize), (500, 3), (256, 3), (60, 4), (90, 4)].into_iter().enumerate() {
            let x: Vec<f64> = match trial {
                2 => {
                    // a low-discrepancy set, whose stops all lie near the maximum
                    let gen = crate::generator::Generator::new("sobol", 3, "owen", Some(5), None, &Default::default()).unwrap();
                    let mut b = vec![0.0; n * d];
                    gen.fill(0, crate::generator::Output::F64(&mut b)).unwrap();
                    b
                }
                _ => (0..n * d).map(|_| if trial % 2 == 0 { g.next_f64() } else { g.below(33) as f64 / 32.0 }).collect(),
            };
            let inv_n = 1.0 / n as f64;
            let want = unpruned(&x, d, inv_n, 1.0, true).max(unpruned(&x, d, inv_n, 1.0, false)).max(0.0);
            assert_eq!(star_exact(&x, d).unwrap().value, want, "trial {trial}");
        }
    }

    #[test]
    fn one_dimension_closed_form() {
        // n equispaced midpoints: D* = 1/(2n)
        let x: Vec<f64> = (0..10).map(|i| (i as f64 + 0.5) / 10.0).collect();
        assert!((star_1d(&x).unwrap().value - 0.05).abs() < 1e-15);
        assert_eq!(star_1d(&[0.0]).unwrap().value, 1.0);
        assert!(star_1d(&[1.5]).is_err());
        assert!(star_2d(&[0.5, f64::NAN]).is_err());
    }
}

/// What `evaluate` returns: the value, whether it is exact, and the extremal box if any.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// D* or extreme discrepancy in [0, 1]; for the L2 kinds the squared discrepancy.
    pub value: f64,
    pub exact: bool,
    /// Anchored: the corner; extreme: [a1, b1, a2, b2].
    pub corner: Vec<f64>,
    pub closed: Option<bool>,
}

/// Every method `evaluate` knows.
pub const METHODS: [&str; 8] = ["star", "star-bound", "extreme", "l2-star", "centered", "wraparound", "mixture", "symmetric"];

/// One entry point by method name (the Python API and the CLI use it).
pub fn evaluate(x: &[f64], d: usize, method: &str, iterations: Option<usize>, seed: u64) -> Result<Evaluation> {
    match method {
        "star" => star_exact(x, d).map(|b| Evaluation { value: b.value, exact: true, corner: b.corner, closed: Some(b.closed) }),
        "star-bound" => {
            let n = crate::l2::check_points(x, d)?;
            let it = iterations.unwrap_or_else(|| ((2e8 / (n * d) as f64) as usize).clamp(500, 50_000));
            crate::star_bound::star_lower_bound(x, d, it, seed).map(|b| Evaluation { value: b.value, exact: false, corner: b.corner, closed: Some(b.closed) })
        }
        "extreme" => {
            if d != 2 {
                return Err(Error::invalid(format!("extreme discrepancy is implemented for d = 2; got d = {d}")));
            }
            crate::extreme::extreme_2d(x).map(|(v, b, c)| Evaluation { value: v, exact: true, corner: b.to_vec(), closed: Some(c) })
        }
        m => {
            let kind = crate::l2::L2Kind::parse(m).map_err(|_| {
                Error::unknown(format!("unknown discrepancy method '{m}'; allowed: {}", METHODS.join(", ")))
            })?;
            crate::l2::l2_squared(x, d, kind).map(|v| Evaluation { value: v, exact: true, corner: Vec::new(), closed: None })
        }
    }
}
