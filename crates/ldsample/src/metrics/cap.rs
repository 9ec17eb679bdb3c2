//! L2 spherical-cap discrepancy on the unit sphere S^2 by Stolarsky's invariance principle:
//! (1/N^2) sum_{i,j} |x_i - x_j| + 4 D^2 = 4/3, so D^2 = 1/3 - (1/(4 N^2)) sum_{i,j} |x_i - x_j|
//! (Stolarsky 1973; Brauchart & Dick 2013). O(N^2), double-double sum, parallel rows.

use crate::util::dd::DD;
use crate::error::{Error, Result};

/// The squared L2 spherical-cap discrepancy of (n, 3) unit vectors, by Stolarsky's invariance.
pub fn cap_discrepancy_squared(x: &[f64]) -> Result<f64> {
    use rayon::prelude::*;
    if x.len() % 3 != 0 || x.is_empty() {
        return Err(Error::invalid(format!("spherical cap discrepancy needs (n, 3) unit vectors; got {} values", x.len())));
    }
    let n = x.len() / 3;
    for (i, p) in x.chunks_exact(3).enumerate() {
        let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        if !r.is_finite() || (r - 1.0).abs() > 1e-9 {
            return Err(Error::invalid(format!("point {i} has norm {r}; spherical cap discrepancy needs unit vectors (|x| = 1 within 1e-9)")));
        }
    }
    if n > 1 << 18 {
        return Err(Error::too_large(format!("spherical cap discrepancy is O(N^2); n = {n} is above 2^18")));
    }
    let rows: Vec<DD> = (0..n)
        .into_par_iter()
        .map(|i| {
            let p = &x[3 * i..3 * i + 3];
            let mut s = DD::ZERO;
            for q in x[..3 * i].chunks_exact(3) {
                let d2 = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2);
                s = s + d2.sqrt();
            }
            s
        })
        .collect();
    let sum = rows.into_iter().fold(DD::ZERO, |a, b| a + b).scale(2.0);
    let nf = n as f64;
    Ok((DD::ratio(1.0, 3.0) - sum * DD::ratio(1.0, 4.0 * nf * nf)).to_f64())
}
