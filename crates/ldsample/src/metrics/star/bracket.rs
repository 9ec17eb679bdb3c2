//! A certified upper bound on the star discrepancy in any dimension, by bracketing (after
//! Thiemard, J. Complexity 17 (2001), here as a best-first branch and bound on the critical
//! grid). With a lower bound it gives an interval that must hold D*; run to the end it closes
//! on the exact value.
//!
//! A cell is a product of index ranges [lo_k, hi_k] on the critical grids, corners a = g(lo)
//! and b = g(hi). Every corner y in it has [0, a) in [0, y) and [0, y] in [0, b], so its
//! excess is at most C[0, b]/N - vol(a) and its deficit at most vol(b) - C[0, a)/N: one count
//! at each corner bounds the whole cell, and the corners' own values are lower bounds. The cell
//! of highest bound is split in half along the coordinate where its volume gap is widest,
//! until no cell can beat the best box found.

use crate::metrics::star::local::Columns;
use crate::metrics::star::StarBox;
use std::collections::BinaryHeap;
use std::time::Instant;

/// What bracketing establishes: D* lies in [lower.value, upper].
#[derive(Debug, Clone, PartialEq)]
pub struct Bracket {
    /// The best box found (a lower bound, attained).
    pub lower: StarBox,
    /// No corner on the critical grid exceeds this.
    pub upper: f64,
    /// Whether the search ran to the end, so that upper == lower.value is D* exactly.
    pub exact: bool,
    /// Cells evaluated.
    pub cells: usize,
}

#[derive(Clone)]
struct Cell {
    ub: f64,
    lo: Vec<u32>,
    hi: Vec<u32>,
}

impl PartialEq for Cell {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == std::cmp::Ordering::Equal
    }
}
impl Eq for Cell {}
impl PartialOrd for Cell {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Cell {
    /// By bound, then by position, so that the order (and the result) is deterministic.
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.ub.total_cmp(&o.ub).then_with(|| o.lo.cmp(&self.lo)).then_with(|| o.hi.cmp(&self.hi))
    }
}

/// Cells split per round; fixed, so that the result does not depend on the thread count.
const BATCH: usize = 64;

/// Bound of a cell and the best of its corners: (ub, (value, corner, closed)).
fn evaluate(c: &Columns, lo: &[u32], hi: &[u32]) -> (f64, (f64, Vec<f64>, bool)) {
    let a: Vec<f64> = lo.iter().enumerate().map(|(k, &i)| c.grid[k][i as usize]).collect();
    let b: Vec<f64> = hi.iter().enumerate().map(|(k, &i)| c.grid[k][i as usize]).collect();
    let n = c.n as f64;
    let (va, vb) = (Columns::volume(&a), Columns::volume(&b));
    let (ca, oa) = c.counts(&a);
    let (cb, ob) = if lo == hi { (ca, oa) } else { c.counts(&b) };
    let ub = (cb as f64 / n - va).max(vb - oa as f64 / n);
    let mut best = (va - oa as f64 / n, a.clone(), false);
    for (v, y, closed) in [(ca as f64 / n - va, &a, true), (vb - ob as f64 / n, &b, false), (cb as f64 / n - vb, &b, true)] {
        if v > best.0 {
            best = (v, y.clone(), closed);
        }
    }
    (ub, best)
}

/// Brackets D* starting from the lower bound `start` (for example threshold accepting's
/// box), until the bound closes, the deadline passes, or `max_cells` cells are open.
pub fn star_bracket(x: &[f64], d: usize, start: StarBox, deadline: Option<Instant>, max_cells: usize) -> crate::error::Result<Bracket> {
    use rayon::prelude::*;
    crate::metrics::points::check_points(x, d)?;
    let c = Columns::new(x, d);
    let mut lower = start;
    let root_lo = vec![0u32; d];
    let root_hi: Vec<u32> = c.grid.iter().map(|g| g.len() as u32 - 1).collect();
    let (ub, corner) = evaluate(&c, &root_lo, &root_hi);
    if corner.0 > lower.value {
        lower = StarBox { value: corner.0, corner: corner.1, closed: corner.2 };
    }
    let mut heap = BinaryHeap::new();
    heap.push(Cell { ub, lo: root_lo, hi: root_hi });
    let mut cells = 1usize;
    // progress: tenths of a second of the budget, or rounds up to the cell limit
    let t0 = Instant::now();
    let total = match deadline {
        Some(t) => (t.saturating_duration_since(t0).as_secs_f64() * 10.0).ceil() as u64,
        None => (max_cells / (2 * BATCH)).clamp(1, 1 << 20) as u64,
    };
    crate::util::progress::expect(total);
    let mut reported = 0u64;
    loop {
        let top = heap.peek().map_or(f64::NEG_INFINITY, |t| t.ub);
        let out_of_time = deadline.is_some_and(|t| Instant::now() >= t) || crate::util::cancel::requested();
        if top <= lower.value || out_of_time || heap.len() >= max_cells {
            let upper = top.max(lower.value);
            return Ok(Bracket { exact: top <= lower.value, upper, lower, cells });
        }
        // split the BATCH cells of highest bound, each in half along its widest volume gap
        let mut batch = Vec::with_capacity(BATCH);
        while batch.len() < BATCH {
            match heap.pop() {
                Some(cell) if cell.ub > lower.value => batch.push(cell),
                Some(_) | None => break,
            }
        }
        let children: Vec<(Vec<u32>, Vec<u32>)> = batch
            .iter()
            .filter(|cell| cell.lo != cell.hi)
            .flat_map(|cell| {
                let gap = |k: usize| {
                    let (a, b) = (c.grid[k][cell.lo[k] as usize], c.grid[k][cell.hi[k] as usize]);
                    if cell.lo[k] == cell.hi[k] {
                        f64::NEG_INFINITY
                    } else {
                        1.0 - a / b
                    }
                };
                let k = (0..d).max_by(|&i, &j| gap(i).total_cmp(&gap(j)).then(j.cmp(&i))).unwrap_or(0);
                let mid = (cell.lo[k] + cell.hi[k]) / 2;
                let (mut hi1, mut lo2) = (cell.hi.clone(), cell.lo.clone());
                hi1[k] = mid;
                lo2[k] = mid + 1;
                [(cell.lo.clone(), hi1), (lo2, cell.hi.clone())]
            })
            .collect();
        let evaluated: Vec<(f64, (f64, Vec<f64>, bool))> = children.par_iter().map(|(lo, hi)| evaluate(&c, lo, hi)).collect();
        cells += evaluated.len();
        for ((lo, hi), (ub, corner)) in children.into_iter().zip(evaluated) {
            if corner.0 > lower.value {
                lower = StarBox { value: corner.0, corner: corner.1, closed: corner.2 };
            }
            if lo != hi {
                heap.push(Cell { ub, lo, hi });
            }
        }
        let now = if deadline.is_some() { (t0.elapsed().as_secs_f64() * 10.0) as u64 } else { reported + 1 }.min(total);
        crate::util::progress::advance(now.saturating_sub(reported));
        reported = reported.max(now);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn run_to_the_end_it_is_exact_and_cut_short_it_brackets() {
        let mut g = crate::util::pcg::Pcg64::new(13, 0);
        for trial in 0..30 {
            let d = 2 + trial % 4;
            let n = 5 + trial * 3;
            let grid = [0u64, 4, 16][trial % 3];
            let x: Vec<f64> = (0..n * d).map(|_| if grid == 0 { g.next_f64() } else { g.below(grid + 1) as f64 / grid as f64 }).collect();
            let exact = crate::metrics::star::star_exact(&x, d).unwrap().value;
            let zero = StarBox { value: 0.0, corner: vec![1.0; d], closed: false };
            let full = star_bracket(&x, d, zero.clone(), None, usize::MAX).unwrap();
            assert!(full.exact, "trial {trial}");
            // equal up to the rounding of the volume products, formed in another order
            assert!((full.lower.value - exact).abs() < 1e-15, "trial {trial}");
            assert_eq!(full.upper, full.lower.value);
            let short = star_bracket(&x, d, zero, None, 8).unwrap();
            assert!(short.lower.value <= exact && exact <= short.upper, "trial {trial}: {} {exact} {}", short.lower.value, short.upper);
        }
    }
}
