//! Local discrepancy of one box at a time: the points as columns with their critical grids,
//! shared by the searches that test boxes one by one (threshold accepting, bracketing).
//!
//! For a corner y, the closed box [0, y] gives the excess count/N - vol and the open box
//! [0, y) the deficit vol - count/N; D* is the largest of either over the critical grid
//! ({x_ik} u {1} in each coordinate).

/// Points (n rows, d columns) stored by column, and each column's sorted distinct values with
/// 1 appended (the critical grid).
pub(crate) struct Columns {
    pub n: usize,
    pub d: usize,
    pub cols: Vec<Vec<f64>>,
    pub grid: Vec<Vec<f64>>,
}

/// Points per block of the counting loops (the masks stay in registers or L1).
const BLOCK: usize = 256;

impl Columns {
    pub fn new(x: &[f64], d: usize) -> Columns {
        let n = x.len() / d;
        let cols: Vec<Vec<f64>> = (0..d).map(|k| x.chunks_exact(d).map(|p| p[k]).collect()).collect();
        let grid = cols
            .iter()
            .map(|c| {
                let mut g: Vec<f64> = c.iter().copied().chain([1.0]).collect();
                g.sort_by(f64::total_cmp);
                g.dedup();
                g
            })
            .collect();
        Columns { n, d, cols, grid }
    }

    /// (#points in [0, y], #points in [0, y)).
    pub fn counts(&self, y: &[f64]) -> (usize, usize) {
        let (mut closed, mut open) = (0usize, 0usize);
        let mut le = [true; BLOCK];
        let mut lt = [true; BLOCK];
        let mut start = 0;
        while start < self.n {
            let len = BLOCK.min(self.n - start);
            le[..len].fill(true);
            lt[..len].fill(true);
            for (c, &yk) in self.cols.iter().zip(y) {
                let col = &c[start..start + len];
                for i in 0..len {
                    le[i] &= col[i] <= yk;
                    lt[i] &= col[i] < yk;
                }
            }
            closed += le[..len].iter().filter(|&&b| b).count();
            open += lt[..len].iter().filter(|&&b| b).count();
            start += len;
        }
        (closed, open)
    }

    /// The volume of [0, y].
    pub fn volume(y: &[f64]) -> f64 {
        y.iter().product()
    }

    /// The closed excess count/N - vol at y.
    #[cfg(test)]
    pub fn excess(&self, y: &[f64]) -> f64 {
        self.counts(y).0 as f64 / self.n as f64 - Self::volume(y)
    }

    /// The open deficit vol - count/N at y.
    pub fn deficit(&self, y: &[f64]) -> f64 {
        Self::volume(y) - self.counts(y).1 as f64 / self.n as f64
    }
}

impl Columns {
    /// The best value of coordinate j with the others fixed, exactly: among the points inside
    /// the box in every other coordinate, the excess (closed) or deficit (open) as a function of
    /// y_j changes only at their j-th coordinates, so one sort of those finds the maximum. Sets
    /// y_j and returns the box's value (the box is then critical in coordinate j); `fails`
    /// (from `fails`) is kept up to date, so a step costs O(N), not O(N d).
    pub fn line_max(&self, y: &mut [f64], j: usize, closed: bool, fails: &mut [u32], buf: &mut Vec<f64>) -> f64 {
        let n = self.n as f64;
        let v_rest: f64 = y.iter().enumerate().filter(|&(k, _)| k != j).map(|(_, &v)| v).product();
        let out = |v: f64, t: f64| if closed { v > t } else { v >= t };
        let col = &self.cols[j];
        buf.clear();
        for i in 0..self.n {
            // inside in every other coordinate: no failure but perhaps the one in j
            if fails[i] == out(col[i], y[j]) as u32 {
                buf.push(col[i]);
            }
        }
        let old = y[j];
        let v = self.line_best(y, j, closed, v_rest, n, buf);
        for i in 0..self.n {
            fails[i] = fails[i] - out(col[i], old) as u32 + out(col[i], y[j]) as u32;
        }
        v
    }

    /// For each point, in how many coordinates it is outside [0, y] (closed) or [0, y).
    pub fn fails(&self, y: &[f64], closed: bool, fails: &mut Vec<u32>) {
        fails.clear();
        fails.resize(self.n, 0);
        for (c, &yk) in self.cols.iter().zip(y) {
            for (f, &v) in fails.iter_mut().zip(c) {
                *f += if closed { v > yk } else { v >= yk } as u32;
            }
        }
    }

    fn line_best(&self, y: &mut [f64], j: usize, closed: bool, v_rest: f64, n: f64, buf: &mut [f64]) -> f64 {
        buf.sort_unstable_by(f64::total_cmp);
        if closed {
            // at t = v_r (the last of equal values) the box holds r + 1 of them
            // below every point the box is empty: best at the smallest grid value
            let g0 = self.grid[j][0];
            let mut best = (-v_rest * g0, g0);
            for r in 0..buf.len() {
                if r + 1 < buf.len() && buf[r + 1] == buf[r] {
                    continue;
                }
                let v = (r + 1) as f64 / n - v_rest * buf[r];
                if v > best.0 {
                    best = (v, buf[r]);
                }
            }
            y[j] = best.1;
            best.0
        } else {
            // at t = v_r (the first of equal values) the open box holds the r before it; t = 1
            // holds those below 1
            let below_one = buf.iter().filter(|&&v| v < 1.0).count();
            let mut best = (v_rest - below_one as f64 / n, 1.0);
            for r in 0..buf.len() {
                if r > 0 && buf[r - 1] == buf[r] {
                    continue;
                }
                let v = v_rest * buf[r] - r as f64 / n;
                if v > best.0 {
                    best = (v, buf[r]);
                }
            }
            y[j] = best.1;
            best.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_line_search_finds_the_best_coordinate() {
        let mut g = crate::util::pcg::Pcg64::new(6, 0);
        let mut buf = Vec::new();
        for trial in 0..200 {
            let d = 1 + trial % 4;
            let n = 1 + trial % 30;
            let x: Vec<f64> = (0..n * d).map(|_| if trial % 2 == 0 { g.next_f64() } else { g.below(5) as f64 / 4.0 }).collect();
            let c = Columns::new(&x, d);
            let y: Vec<f64> = (0..d).map(|_| g.next_f64()).collect();
            let j = trial % d;
            for closed in [true, false] {
                let mut z = y.clone();
                let mut fails = Vec::new();
                c.fails(&z, closed, &mut fails);
                let v = c.line_max(&mut z, j, closed, &mut fails, &mut buf);
                let mut want = Vec::new();
                c.fails(&z, closed, &mut want);
                assert_eq!(fails, want);
                let val = |z: &[f64]| if closed { c.excess(z) } else { c.deficit(z) };
                assert!((v - val(&z)).abs() < 1e-14, "trial {trial}");
                // no grid value of coordinate j does better
                for &t in &c.grid[j] {
                    let mut w = y.clone();
                    w[j] = t;
                    assert!(val(&w) <= v + 1e-14, "trial {trial} closed={closed}: {t} gives {} > {v}", val(&w));
                }
            }
        }
    }
}
