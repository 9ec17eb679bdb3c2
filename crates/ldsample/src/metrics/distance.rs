//! The minimum toroidal distance between the points of a set (a blue-noise and
//! Poisson-disk figure), by a cell grid in O(n).

use crate::error::{Error, Result};

/// Minimum toroidal distance between points of an (n, d) set, d = 2 or 3 (cell grid, O(n)).
pub fn min_toroidal_distance(x: &[f64], d: usize) -> Result<f64> {
    let n = crate::metrics::points::check_points(x, d)?;
    if !(2..=3).contains(&d) {
        return Err(Error::invalid(format!("minimum distance is implemented for d = 2, 3; got {d}")));
    }
    if n < 2 {
        return Err(Error::invalid("minimum distance needs at least 2 points"));
    }
    let g = ((n as f64).powf(1.0 / d as f64) as usize).clamp(1, 1024);
    let cell = |v: f64| ((v * g as f64) as usize).min(g - 1);
    let mut cells: Vec<Vec<usize>> = vec![Vec::new(); g.pow(d as u32)];
    let key = |p: &[f64]| p.iter().fold(0usize, |k, &v| k * g + cell(v));
    for (i, p) in x.chunks_exact(d).enumerate() {
        cells[key(p)].push(i);
    }
    let dist2 = |a: &[f64], b: &[f64]| -> f64 {
        a.iter().zip(b).map(|(u, v)| {
            let t = (u - v).abs();
            let t = t.min(1.0 - t);
            t * t
        }).sum()
    };
    // search rings of cells until the ring is farther than the best distance
    let mut best = f64::INFINITY;
    for (i, p) in x.chunks_exact(d).enumerate() {
        let c: Vec<i64> = p.iter().map(|&v| cell(v) as i64).collect();
        let mut ring = 1i64;
        loop {
            let reach = ring.min(g as i64 / 2 + 1);
            let mut idx = vec![-reach; d];
            loop {
                let key: usize = idx.iter().zip(&c).fold(0usize, |k, (&o, &ci)| k * g + (ci + o).rem_euclid(g as i64) as usize);
                for &j in &cells[key] {
                    if j > i {
                        best = best.min(dist2(p, &x[j * d..(j + 1) * d]));
                    }
                }
                let mut t = 0;
                loop {
                    if t == d {
                        break;
                    }
                    idx[t] += 1;
                    if idx[t] <= reach {
                        break;
                    }
                    idx[t] = -reach;
                    t += 1;
                }
                if t == d {
                    break;
                }
            }
            // every point within (ring - 1) / g has been seen
            let covered = (ring - 1) as f64 / g as f64;
            if best.sqrt() <= covered || reach >= g as i64 / 2 + 1 {
                break;
            }
            ring += 1;
        }
    }
    Ok(best.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_distance_matches_brute_force() {
        let mut g = crate::util::pcg::Pcg64::new(1, 0);
        for d in [2usize, 3] {
            for n in [2usize, 10, 300] {
                let x: Vec<f64> = (0..n * d).map(|_| g.next_f64()).collect();
                let mut b = f64::INFINITY;
                for i in 0..n {
                    for j in i + 1..n {
                        let s: f64 = (0..d).map(|k| { let t = (x[i * d + k] - x[j * d + k]).abs(); let t = t.min(1.0 - t); t * t }).sum();
                        b = b.min(s);
                    }
                }
                assert_eq!(min_toroidal_distance(&x, d).unwrap(), b.sqrt());
            }
        }
    }
}
