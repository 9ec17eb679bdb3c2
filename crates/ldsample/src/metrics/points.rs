//! The check every metric makes of its input: an (n, d) row-major buffer of finite
//! coordinates in [0, 1].

use crate::error::{Error, Result};

/// Checks an (n, d) row-major buffer: finite, in [0, 1].
pub fn check_points(x: &[f64], d: usize) -> Result<usize> {
    if d == 0 || x.len() % d != 0 || x.is_empty() {
        return Err(Error::invalid(format!("discrepancy needs an (n, d) array with n >= 1, d >= 1; got {} values for d = {d}", x.len())));
    }
    if let Some((i, v)) = x.iter().enumerate().find(|(_, v)| !(0.0..=1.0).contains(*v)) {
        return Err(Error::invalid(format!(
            "point {} coordinate {} is {v}; discrepancies need every coordinate in [0, 1] (scale the points first)",
            i / d,
            i % d
        )));
    }
    Ok(x.len() / d)
}

