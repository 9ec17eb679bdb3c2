//! Exact star discrepancy in one dimension: a closed form over the sorted coordinates.

use crate::error::{Error, Result};
use crate::metrics::star::boxes::{check_unit, StarResult};

/// Exact D* of n points in `[0,1]` (closed form over the sorted coordinates).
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
