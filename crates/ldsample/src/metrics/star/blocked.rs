//! Exact 2D star discrepancy in O(N^1.5) time: the sweep of `discrepancy::star_2d_strided`
//! with the per-y counts held in blocks of lines.
//!
//! At sweep position X the candidates are lines in X: c_j / N - X y_j (closed boxes) and
//! X y_j - o_j / N (open boxes), one per critical y. Passing a point adds 1 to the counts of a
//! suffix of the y's. Blocks of about sqrt(N) lines keep their upper envelope (convex hull) and a
//! lazy count for whole-block additions; a query walks each block's pointer forward along its
//! hull, since X only grows. A point costs one hull rebuild plus O(N / block) lazy additions, a
//! query O(N / block) plus pointer moves: O(N^1.5) in all.

/// Lines value_j(X) = sign * cnt_j * inv_n + X * slope_j, slopes strictly increasing in the
/// hull order, maximised at non-decreasing X. Each block caches its current envelope line and
/// the step to the next one in flat arrays, so a query is two vectorised passes over blocks.
struct Blocked {
    sign: f64,
    inv_n: f64,
    slope: Vec<f64>,
    cnt: Vec<u32>,
    size: usize,
    lazy: Vec<u32>,
    /// per block: indices of its upper-envelope lines, by increasing slope
    hull: Vec<Vec<u32>>,
    ptr: Vec<usize>,
    /// whether lines run in increasing slope order with j (else decreasing)
    ascending: bool,
    cur_j: Vec<u32>,
    cur_cnt: Vec<u32>,
    cur_sl: Vec<f64>,
    /// value(next) - value(current) = step_c + X * step_s (step_c = -inf: no next line)
    step_c: Vec<f64>,
    step_s: Vec<f64>,
}

impl Blocked {
    fn new(slope: Vec<f64>, sign: f64, inv_n: f64, ascending: bool) -> Self {
        let m = slope.len();
        let size = ((m as f64).sqrt() as usize / 2).clamp(8, 4096);
        let blocks = m.div_ceil(size);
        let mut b = Blocked {
            sign,
            inv_n,
            cnt: vec![0; m],
            slope,
            size,
            lazy: vec![0; blocks],
            hull: vec![Vec::new(); blocks],
            ptr: vec![0; blocks],
            ascending,
            cur_j: vec![0; blocks],
            cur_cnt: vec![0; blocks],
            cur_sl: vec![0.0; blocks],
            step_c: vec![f64::NEG_INFINITY; blocks],
            step_s: vec![0.0; blocks],
        };
        for k in 0..blocks {
            b.rebuild(k);
        }
        b
    }

    #[inline]
    fn intercept(&self, j: usize) -> f64 {
        self.sign * self.cnt[j] as f64 * self.inv_n
    }

    /// Refreshes block k's cached current line and step after its pointer moved.
    #[inline]
    fn cache(&mut self, k: usize) {
        let h = &self.hull[k];
        let p = self.ptr[k];
        let j = h[p] as usize;
        self.cur_j[k] = j as u32;
        self.cur_cnt[k] = self.cnt[j];
        self.cur_sl[k] = self.slope[j];
        if p + 1 < h.len() {
            let q = h[p + 1] as usize;
            self.step_c[k] = self.sign * (self.cnt[q] as f64 - self.cnt[j] as f64) * self.inv_n;
            self.step_s[k] = self.slope[q] - self.slope[j];
        } else {
            self.step_c[k] = f64::NEG_INFINITY;
            self.step_s[k] = 0.0;
        }
    }

    fn rebuild(&mut self, k: usize) {
        let lo = k * self.size;
        let hi = (lo + self.size).min(self.slope.len());
        let mut h = std::mem::take(&mut self.hull[k]);
        h.clear();
        for t in 0..hi - lo {
            let j = if self.ascending { lo + t } else { hi - 1 - t };
            let (bj, sj) = (self.intercept(j), self.slope[j]);
            while h.len() >= 2 {
                let (a, b) = (h[h.len() - 2] as usize, h[h.len() - 1] as usize);
                let (ba, sa, bb, sb) = (self.intercept(a), self.slope[a], self.intercept(b), self.slope[b]);
                // b is never strictly above both a and j: intersect(a, j) <= intersect(a, b)
                if (bj - ba) * (sb - sa) >= (bb - ba) * (sj - sa) {
                    h.pop();
                } else {
                    break;
                }
            }
            h.push(j as u32);
        }
        self.hull[k] = h;
        self.ptr[k] = 0;
        self.cache(k);
    }

    /// cnt_j += 1 for every j >= r.
    fn suffix_add(&mut self, r: usize) {
        if r >= self.slope.len() {
            return;
        }
        let k = r / self.size;
        let hi = ((k + 1) * self.size).min(self.slope.len());
        if r == k * self.size {
            self.lazy[k] += 1;
        } else {
            for c in &mut self.cnt[r..hi] {
                *c += 1;
            }
            self.rebuild(k);
        }
        for l in &mut self.lazy[k + 1..] {
            *l += 1;
        }
    }

    /// max_j value_j(x), and the j of a maximum when it exceeds `above`.
    fn query(&mut self, x: f64, above: f64) -> (f64, Option<usize>) {
        let nb = self.hull.len();
        // pass 1: which pointers must move (rare); vectorised test, scalar moves
        let moves = (0..nb).filter(|&b| self.step_c[b] + x * self.step_s[b] >= 0.0).count();
        if moves > 0 {
            for b in 0..nb {
                while self.step_c[b] + x * self.step_s[b] >= 0.0 {
                    self.ptr[b] += 1;
                    self.cache(b);
                }
            }
        }
        // pass 2: the best current line over all blocks
        let (sign, inv_n) = (self.sign, self.inv_n);
        let (cc, lz, sl) = (&self.cur_cnt[..nb], &self.lazy[..nb], &self.cur_sl[..nb]);
        let val = |b: usize| sign * (cc[b] + lz[b]) as f64 * inv_n + x * sl[b];
        let best = crate::util::simd::lane_max(nb, val);
        if best > above {
            let b = (0..nb).find(|&b| val(b) == best).unwrap_or(0);
            (best, Some(self.cur_j[b] as usize))
        } else {
            (best, None)
        }
    }
}

/// Points sorted by x with the rank of their y in `ys` (the critical y values, ending with 1).
pub(crate) fn prepare(xy: &[f64]) -> (Vec<(f64, usize)>, Vec<f64>) {
    let mut ys: Vec<f64> = xy.chunks_exact(2).map(|p| p[1]).collect();
    ys.push(1.0);
    ys.sort_by(|a, b| a.total_cmp(b));
    ys.dedup();
    let mut pts: Vec<(f64, usize)> = xy.chunks_exact(2).map(|p| (p[0], ys.partition_point(|&v| v < p[1]))).collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    (pts, ys)
}

/// The row indices of (x, y) pairs in x order (ties by y) and in y order.
pub(crate) fn orders(xy: &[f64]) -> (Vec<u32>, Vec<u32>) {
    let n = xy.len() / 2;
    let mut by_x: Vec<u32> = (0..n as u32).collect();
    by_x.sort_by(|&a, &b| xy[2 * a as usize].total_cmp(&xy[2 * b as usize]).then(xy[2 * a as usize + 1].total_cmp(&xy[2 * b as usize + 1])));
    let mut by_y: Vec<u32> = (0..n as u32).collect();
    by_y.sort_by(|&a, &b| xy[2 * a as usize + 1].total_cmp(&xy[2 * b as usize + 1]));
    (by_x, by_y)
}

/// `prepare` for the first `rows` rows, in O(n) from the whole set's `orders`: the same
/// points and critical y values as `prepare(&xy[..2 * rows])`.
pub(crate) fn prepare_prefix(xy: &[f64], by_x: &[u32], by_y: &[u32], rows: usize) -> (Vec<(f64, usize)>, Vec<f64>) {
    let mut rank = vec![0usize; rows];
    let mut ys: Vec<f64> = Vec::with_capacity(rows + 1);
    for &i in by_y.iter().filter(|&&i| (i as usize) < rows) {
        let y = xy[2 * i as usize + 1];
        if ys.last() != Some(&y) {
            ys.push(y);
        }
        rank[i as usize] = ys.len() - 1;
    }
    if ys.last() != Some(&1.0) {
        ys.push(1.0);
    }
    let pts = by_x.iter().filter(|&&i| (i as usize) < rows).map(|&i| (xy[2 * i as usize], rank[i as usize])).collect();
    (pts, ys)
}

/// One sweep over the critical boxes [0, x] x [0, y] (closed: count/N - w x y) or
/// [0, x) x [0, y) (open: w x y - count/N). `pts` sorted by x; `ys` any sorted set of
/// critical y values that contains every point's y and 1. Returns the maximum and its corner.
/// `report`: count the points off for a progress bar and stop early on Ctrl-C (the caller
/// discards an interrupted result); only a top-level sweep reports.
pub(crate) fn sweep_2d(pts: &[(f64, usize)], ys: &[f64], inv_n: f64, w: f64, closed: bool, report: bool) -> (f64, [f64; 2]) {
    let n = pts.len();
    const STEP: usize = 4096;
    let mut next_report = STEP;
    let (slopes, sign): (Vec<f64>, f64) = if closed { (ys.iter().map(|&y| -w * y).collect(), 1.0) } else { (ys.iter().map(|&y| w * y).collect(), -1.0) };
    let mut lines = Blocked::new(slopes, sign, inv_n, !closed);
    let (mut best, mut i) = ((f64::NEG_INFINITY, [0.0, 0.0]), 0);
    let mut visit = |x: f64, lines: &mut Blocked| {
        if let (v, Some(j)) = lines.query(x, best.0) {
            best = (v, [x, ys[j]]);
        }
    };
    let mut k = 0;
    while k <= n {
        let x = if k < n { pts[k].0 } else { 1.0 };
        if k == n && n > 0 && pts[n - 1].0 == 1.0 {
            break;
        }
        if !closed {
            visit(x, &mut lines);
        }
        while i < n && pts[i].0 == x {
            // closed: y <= ys[j] from rank r; open: y < ys[j] from r + 1
            lines.suffix_add(if closed { pts[i].1 } else { pts[i].1 + 1 });
            i += 1;
        }
        if closed {
            visit(x, &mut lines);
        }
        if k == n {
            break;
        }
        k = i;
        if report && k >= next_report {
            crate::util::progress::advance(1); // one block of STEP points
            next_report += STEP;
            if crate::util::cancel::requested() {
                break;
            }
        }
    }
    best
}

/// Exact D* of (x, y) pairs in [0, 1]^2 (validated by the caller): (value, corner, closed).
pub(crate) fn star_2d_blocked(xy: &[f64]) -> (f64, [f64; 2], bool) {
    let n = xy.len() / 2;
    let inv_n = 1.0 / n as f64;
    let (pts, ys) = prepare(xy);
    let report = n >= 1 << 16; // about 0.1 s and more: worth a bar
    if report {
        crate::util::progress::expect(2 * (n / 4096) as u64); // blocks of 4096 points, two sweeps
    }
    let run = |closed: bool| sweep_2d(&pts, &ys, inv_n, 1.0, closed, report);
    let (c, o) = if n >= 4096 { rayon::join(|| run(true), || run(false)) } else { (run(true), run(false)) };
    // the plain sweep scans open boxes first at each x; on an exact tie prefer the open box
    if o.0 >= c.0 {
        (o.0.max(0.0), o.1, false)
    } else {
        (c.0, c.1, true)
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn prefix_preparation_equals_preparing_the_prefix() {
        let mut g = crate::util::pcg::Pcg64::new(17, 0);
        for trial in 0..50 {
            let n = 1 + trial * 7;
            let xy: Vec<f64> = (0..2 * n).map(|_| if trial % 2 == 0 { g.next_f64() } else { g.below(9) as f64 / 8.0 }).collect();
            let (bx, by) = super::orders(&xy);
            for rows in [0, 1, n / 3, n / 2, n] {
                let want = super::prepare(&xy[..2 * rows]);
                assert_eq!(super::prepare_prefix(&xy, &bx, &by, rows), want, "trial {trial} rows {rows}");
            }
        }
    }
}
