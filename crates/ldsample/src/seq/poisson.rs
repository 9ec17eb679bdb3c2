//! Poisson-disk point sets: no two points closer than a radius r.
//!
//! `dart` is classic dart throwing (Cook 1986): uniform candidates, kept when they are at least
//! r from every kept point, until N are kept or the attempt budget is spent. `bridson` is
//! Bridson's 2007 algorithm ("Fast Poisson disk sampling in arbitrary dimensions"): grow a
//! maximal set from active points by trying candidates in the annulus [r, 2r).
//! Both use a background grid of cell side r/sqrt(d), so a cell holds at most one point.

use crate::error::{Error, Result};
use crate::util::pcg::Pcg64;

/// The largest dimension each method supports (the neighbour search grows as 5^d).
pub const MAX_DART_DIM: usize = 4;
/// Most dimensions for Bridson's algorithm.
pub const MAX_BRIDSON_DIM: usize = 3;

use crate::util::hash::purpose::STREAM_POISSON;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
/// How a Poisson-disk set is built.
pub enum PoissonMethod {
    /// Dart throwing (Cook 1986).
    Dart,
    /// Bridson 2007, thinned to N.
    Bridson,
}

/// The default radius for N points in d dimensions: a packing well below jamming
/// (random sequential packing jams near 0.547 area fraction in 2D).
pub fn default_radius(n: u64, d: usize) -> f64 {
    let c = if d == 1 { 0.5 } else { 0.7 };
    c * (1.0 / n.max(1) as f64).powf(1.0 / d as f64)
}

struct Grid {
    d: usize,
    cells_per_side: usize,
    cell: f64,
    slots: Vec<u32>,
    reach: i64,
}

const EMPTY: u32 = u32::MAX;

impl Grid {
    fn new(d: usize, r: f64) -> Result<Self> {
        let cell = r / (d as f64).sqrt();
        let side = (1.0 / cell).ceil() as usize;
        let total = (side as u128).checked_pow(d as u32).unwrap_or(u128::MAX);
        if total > (1u128 << 31) {
            let cells = if total == u128::MAX { "more than 2^128".to_string() } else { total.to_string() };
            return Err(Error::too_large(format!("poisson-disk: radius {r} is too small for d={d} (grid of {cells} cells); use a radius >= {:.3e}", (d as f64).sqrt() / (1u128 << (31 / d)) as f64)));
        }
        crate::util::limits::check_table(&format!("poisson-disk with radius {r} in d={d} (a grid of {total} cells)"), total as u64, 4)?;
        Ok(Grid { d, cells_per_side: side, cell, slots: vec![EMPTY; total as usize], reach: (d as f64).sqrt().ceil() as i64 })
    }

    fn cell_of(&self, p: &[f64]) -> Vec<i64> {
        p.iter().map(|&x| ((x / self.cell) as i64).min(self.cells_per_side as i64 - 1)).collect()
    }

    fn index(&self, c: &[i64]) -> usize {
        c.iter().rev().fold(0usize, |acc, &v| acc * self.cells_per_side + v as usize)
    }

    /// True if no stored point lies within distance r of p.
    fn is_free(&self, p: &[f64], r2: f64, pts: &[f64]) -> bool {
        let c = self.cell_of(p);
        let side = self.cells_per_side as i64;
        let span = (2 * self.reach + 1) as usize;
        let mut off = vec![0i64; self.d];
        for combo in 0..span.pow(self.d as u32) {
            let mut t = combo;
            let mut inside = true;
            for k in 0..self.d {
                off[k] = c[k] + (t % span) as i64 - self.reach;
                t /= span;
                inside &= off[k] >= 0 && off[k] < side;
            }
            if !inside {
                continue;
            }
            let s = self.slots[self.index(&off)];
            if s != EMPTY {
                let q = &pts[s as usize * self.d..(s as usize + 1) * self.d];
                let dist2: f64 = p.iter().zip(q).map(|(a, b)| (a - b) * (a - b)).sum();
                if dist2 < r2 {
                    return false;
                }
            }
        }
        true
    }

    fn insert(&mut self, p: &[f64], id: u32) {
        let i = self.index(&self.cell_of(p));
        self.slots[i] = id;
    }
}

fn check_common(n: u64, d: usize, r: f64, max_d: usize, who: &str) -> Result<()> {
    if d == 0 || d > max_d {
        return Err(Error::invalid(format!("poisson-disk ({who}): d={d} is not supported; allowed 1..={max_d}")));
    }
    if !(r.is_finite() && r > 0.0 && r < 1.0) {
        return Err(Error::invalid(format!("poisson-disk: radius must be in (0, 1); got {r}")));
    }
    if n > u32::MAX as u64 - 1 {
        return Err(Error::too_large(format!("poisson-disk: N={n} is too large")));
    }
    crate::util::limits::check_table(&format!("poisson-disk with N={n} in d={d}"), n.saturating_mul(d as u64), 8)
}

/// N points by dart throwing with radius r and at most `max_attempts` candidates.
pub fn dart(n: u64, d: usize, r: f64, max_attempts: u64, seed: u64) -> Result<Vec<f64>> {
    check_common(n, d, r, MAX_DART_DIM, "dart")?;
    let mut grid = Grid::new(d, r)?;
    let mut g = Pcg64::new(seed, STREAM_POISSON);
    let mut pts = Vec::with_capacity(n as usize * d);
    let mut cand = vec![0.0; d];
    let mut kept = 0u64;
    let mut attempts = 0u64;
    while kept < n {
        if attempts >= max_attempts {
            return Err(Error::failed(format!(
                "poisson-disk (dart): placed only {kept} of {n} points with radius {r} after {attempts} attempts; \
                 use a smaller radius (default for this N: {:.4}) or a larger max_attempts",
                default_radius(n, d)
            )));
        }
        attempts += 1;
        if attempts % 4096 == 0 && crate::util::cancel::requested() {
            return Err(Error::Interrupted("poisson-disk: interrupted".into()));
        }
        cand.iter_mut().for_each(|c| *c = g.next_f64());
        if grid.is_free(&cand, r * r, &pts) {
            grid.insert(&cand, kept as u32);
            pts.extend_from_slice(&cand);
            kept += 1;
        }
    }
    Ok(pts)
}

/// A maximal Poisson-disk set of radius r by Bridson's algorithm (k candidates per active point).
pub fn bridson_maximal(d: usize, r: f64, k: u32, seed: u64) -> Result<Vec<f64>> {
    check_common(0, d, r, MAX_BRIDSON_DIM, "bridson")?;
    if d < 2 {
        return Err(Error::invalid("poisson-disk (bridson): d must be 2 or 3"));
    }
    let mut grid = Grid::new(d, r)?;
    let mut g = Pcg64::new(seed, STREAM_POISSON);
    let mut pts: Vec<f64> = (0..d).map(|_| g.next_f64()).collect();
    grid.insert(&pts[..d], 0);
    let mut active = vec![0u32];
    let mut cand = vec![0.0; d];
    let mut dir = vec![0.0; d];
    while !active.is_empty() {
        let a = g.below(active.len() as u64) as usize;
        let base = active[a] as usize;
        let mut found = false;
        for _ in 0..k {
            // uniform direction by rejection in the unit ball, radius uniform by volume in [r, 2r)
            loop {
                dir.iter_mut().for_each(|x| *x = 2.0 * g.next_f64() - 1.0);
                let l2: f64 = dir.iter().map(|x| x * x).sum();
                if l2 > 1e-12 && l2 <= 1.0 {
                    let l = l2.sqrt();
                    dir.iter_mut().for_each(|x| *x /= l);
                    break;
                }
            }
            let u = g.next_f64();
            let dd = d as f64;
            let rad = r * (1.0 + u * (2f64.powf(dd) - 1.0)).powf(1.0 / dd);
            let mut inside = true;
            for c in 0..d {
                cand[c] = pts[base * d + c] + rad * dir[c];
                inside &= (0.0..1.0).contains(&cand[c]);
            }
            if inside && grid.is_free(&cand, r * r, &pts) {
                let id = (pts.len() / d) as u32;
                grid.insert(&cand, id);
                pts.extend_from_slice(&cand);
                active.push(id);
                found = true;
                break;
            }
        }
        if !found {
            active.swap_remove(a);
        }
    }
    Ok(pts)
}

/// N points by Bridson's algorithm: a maximal set of radius r, thinned to N points chosen
/// uniformly at random (order of generation kept). Fewer than N in the maximal set is an error.
pub fn bridson(n: u64, d: usize, r: f64, k: u32, seed: u64) -> Result<Vec<f64>> {
    check_common(n, d, r, MAX_BRIDSON_DIM, "bridson")?;
    let all = bridson_maximal(d, r, k, seed)?;
    let m = (all.len() / d) as u64;
    if m < n {
        return Err(Error::failed(format!(
            "poisson-disk (bridson): radius {r} admits only {m} points, fewer than n={n}; use a radius of at most about {:.4}",
            r * (m as f64 / n as f64).powf(1.0 / d as f64)
        )));
    }
    let mut keep: Vec<u32> = (0..m as u32).collect();
    let mut g = Pcg64::new(seed, STREAM_POISSON + 1);
    for i in 0..n as usize {
        let j = i + g.below(m - i as u64) as usize;
        keep.swap(i, j);
    }
    let mut chosen = keep[..n as usize].to_vec();
    chosen.sort_unstable();
    Ok(chosen.iter().flat_map(|&i| all[i as usize * d..(i as usize + 1) * d].iter().copied()).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn min_dist(p: &[f64], d: usize) -> f64 {
        let n = p.len() / d;
        let mut best = f64::INFINITY;
        for i in 0..n {
            for j in 0..i {
                let s: f64 = (0..d).map(|k| (p[i * d + k] - p[j * d + k]).powi(2)).sum();
                best = best.min(s.sqrt());
            }
        }
        best
    }

    #[test]
    fn dart_respects_radius() {
        for d in 1..=3 {
            let r = default_radius(200, d);
            let p = dart(200, d, r, 1_000_000, 4).unwrap();
            assert_eq!(p.len(), 200 * d);
            assert!(min_dist(&p, d) >= r);
        }
    }

    #[test]
    fn dart_reports_jamming() {
        let e = dart(100, 2, 0.2, 10_000, 1).unwrap_err();
        assert!(e.message().contains("placed only"), "{e}");
    }

    #[test]
    fn bridson_respects_radius() {
        for d in 2..=3 {
            let r = default_radius(300, d);
            let p = bridson(300, d, r, 30, 8).unwrap();
            assert_eq!(p.len(), 300 * d);
            assert!(min_dist(&p, d) >= r);
        }
    }
}
