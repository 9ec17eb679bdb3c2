//! A certified lower bound on the star discrepancy in any dimension by threshold accepting
//! (after Winker & Fang 1997 and Gnewuch, Wahlstrom & Winzen, SIAM J. Numer. Anal. 50 (2012)):
//! a random walk over corners on the critical grid that accepts moves losing less than a
//! shrinking threshold. Every value it reports is the local discrepancy of an actual box, so
//! it never exceeds D*; it is exact only by luck, and says so.

use crate::util::hash::purpose;
use crate::metrics::star::StarBox;
use crate::error::{Error, Result};
use crate::util::pcg::Pcg64;

/// Local discrepancy of the corner c: max(closed excess, open deficit), and which.
fn local(x: &[f64], d: usize, c: &[f64]) -> (f64, bool) {
    let n = x.len() / d;
    let (mut le, mut lt) = (0usize, 0usize);
    for p in x.chunks_exact(d) {
        let mut in_le = true;
        let mut in_lt = true;
        for (a, b) in p.iter().zip(c) {
            in_le &= a <= b;
            in_lt &= a < b;
        }
        le += in_le as usize;
        lt += in_lt as usize;
    }
    let vol: f64 = c.iter().product();
    let (ex, de) = (le as f64 / n as f64 - vol, vol - lt as f64 / n as f64);
    if ex >= de {
        (ex, true)
    } else {
        (de, false)
    }
}

/// Threshold-accepting search with `iterations` box evaluations (each O(N d)), seeded.
pub fn star_lower_bound(x: &[f64], d: usize, iterations: usize, seed: u64) -> Result<StarBox> {
    crate::metrics::points::check_points(x, d)?;
    if iterations == 0 {
        return Err(Error::invalid("star-bound: iterations must be >= 1"));
    }
    let grids: Vec<Vec<f64>> = (0..d)
        .map(|k| {
            let mut g: Vec<f64> = x.chunks_exact(d).map(|p| p[k]).chain([1.0]).collect();
            g.sort_by(f64::total_cmp);
            g.dedup();
            g
        })
        .collect();
    let mut rng = Pcg64::new(seed, purpose::STREAM_STAR_BOUND);
    let restarts = (iterations / 2000).clamp(1, 16);
    let per = (iterations / restarts).max(1);
    let mut best = StarBox { value: 0.0, corner: vec![1.0; d], closed: false };
    // the whole cube's corner is a box too
    let (v, cl) = local(x, d, &best.corner);
    best = StarBox { value: v, corner: best.corner.clone(), closed: cl };
    for _ in 0..restarts {
        // start near the top of each axis, where large boxes hold most of the discrepancy
        let mut idx: Vec<usize> = grids.iter().map(|g| g.len() - 1 - rng.below((g.len() as u64).min(8)) as usize).collect();
        let corner = |idx: &[usize]| -> Vec<f64> { idx.iter().zip(&grids).map(|(&i, g)| g[i]).collect() };
        let mut cur = local(x, d, &corner(&idx)).0;
        let t0 = 0.2 / (x.len() / d) as f64;
        for it in 0..per {
            let frac = it as f64 / per as f64;
            let thresh = t0 * (1.0 - frac);
            let mut cand = idx.clone();
            let moves = 1 + rng.below(d.min(3) as u64) as usize;
            for _ in 0..moves {
                let k = rng.below(d as u64) as usize;
                let len = grids[k].len();
                let range = (((len as f64) * (1.0 - frac) / 8.0) as usize).max(1);
                let step = rng.below(2 * range as u64 + 1) as i64 - range as i64;
                cand[k] = (cand[k] as i64 + step).clamp(0, len as i64 - 1) as usize;
            }
            let c = corner(&cand);
            let (v, cl) = local(x, d, &c);
            if v > best.value {
                best = StarBox { value: v, corner: c, closed: cl };
            }
            if v >= cur - thresh {
                idx = cand;
                cur = v;
            }
        }
    }
    Ok(best)
}

#[cfg(test)]
mod tests {
    #[test]
    fn bound_never_exceeds_the_exact_value_and_is_often_tight() {
        let mut g = crate::util::pcg::Pcg64::new(8, 0);
        let mut tight = 0;
        for trial in 0..20 {
            let d = 2 + trial % 2;
            let n = 30;
            let x: Vec<f64> = (0..n * d).map(|_| g.next_f64()).collect();
            let exact = crate::metrics::star::star_exact(&x, d).unwrap().value;
            let lb = super::star_lower_bound(&x, d, 4000, trial as u64).unwrap().value;
            assert!(lb <= exact + 1e-15);
            tight += ((exact - lb) < 1e-12) as usize;
        }
        assert!(tight >= 10, "threshold accepting found the optimum in {tight}/20");
    }
}
