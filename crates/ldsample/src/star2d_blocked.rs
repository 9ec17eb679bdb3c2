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
/// hull order, maximised at non-decreasing X.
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

    /// max_j value_j(x) and its j.
    fn query(&mut self, x: f64) -> (f64, usize) {
        let (mut best, mut at) = (f64::NEG_INFINITY, 0usize);
        for k in 0..self.hull.len() {
            let h = &self.hull[k];
            let mut p = self.ptr[k];
            let val = |j: u32| self.sign * self.cnt[j as usize] as f64 * self.inv_n + x * self.slope[j as usize];
            let mut v = val(h[p]);
            while p + 1 < h.len() {
                let w = val(h[p + 1]);
                if w >= v {
                    p += 1;
                    v = w;
                } else {
                    break;
                }
            }
            self.ptr[k] = p;
            // the block's lazy count shifts every intercept by the same amount
            let j = h[p] as usize;
            let full = self.sign * (self.cnt[j] + self.lazy[k]) as f64 * self.inv_n + x * self.slope[j];
            if full > best {
                best = full;
                at = j;
            }
        }
        (best, at)
    }
}

/// Exact D* of (x, y) pairs in [0, 1]^2 (validated by the caller): (value, corner, closed).
pub(crate) fn star_2d_blocked(xy: &[f64]) -> (f64, [f64; 2], bool) {
    let n = xy.len() / 2;
    let inv_n = 1.0 / n as f64;
    let mut ys: Vec<f64> = xy.chunks_exact(2).map(|p| p[1]).collect();
    ys.push(1.0);
    ys.sort_by(|a, b| a.total_cmp(b));
    ys.dedup();
    let mut pts: Vec<(f64, usize)> = xy.chunks_exact(2).map(|p| (p[0], ys.partition_point(|&v| v < p[1]))).collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut stops: Vec<f64> = Vec::with_capacity(n + 1);
    for p in &pts {
        if stops.last() != Some(&p.0) {
            stops.push(p.0);
        }
    }
    if stops.last() != Some(&1.0) {
        stops.push(1.0);
    }
    // the closed and the open maxima are independent sweeps
    let closed_sweep = || {
        // cnt_j = #(passed, y <= ys[j]), slope -ys[j] (decreasing in j); query after passing
        let mut lines = Blocked::new(ys.iter().map(|&y| -y).collect(), 1.0, inv_n, false);
        let (mut best, mut i) = ((f64::NEG_INFINITY, [0.0, 0.0]), 0);
        for &x in &stops {
            while i < n && pts[i].0 == x {
                lines.suffix_add(pts[i].1);
                i += 1;
            }
            let (v, j) = lines.query(x);
            if v > best.0 {
                best = (v, [x, ys[j]]);
            }
        }
        best
    };
    let open_sweep = || {
        // o_j = #(passed, y < ys[j]) = #(rank <= j - 1), slope ys[j]; query before passing
        let mut lines = Blocked::new(ys.clone(), -1.0, inv_n, true);
        let (mut best, mut i) = ((f64::NEG_INFINITY, [0.0, 0.0]), 0);
        for &x in &stops {
            let (v, j) = lines.query(x);
            if v > best.0 {
                best = (v, [x, ys[j]]);
            }
            while i < n && pts[i].0 == x {
                lines.suffix_add(pts[i].1 + 1);
                i += 1;
            }
        }
        best
    };
    let (c, o) = if n >= 4096 { rayon::join(closed_sweep, open_sweep) } else { (closed_sweep(), open_sweep()) };
    // the plain sweep scans open boxes first at each x; on an exact tie prefer the open box
    if o.0 >= c.0 {
        (o.0.max(0.0), o.1, false)
    } else {
        (c.0, c.1, true)
    }
}
