//! What a star discrepancy computation returns: the value and the box that attains it.

use crate::error::{Error, Result};

/// Where D* is attained: the box [0, x) x [0, y) (closed or open) and which side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StarResult {
    /// D*_N, in [0, 1].
    pub value: f64,
    /// The corner of the extremal box.
    pub corner: [f64; 2],
    /// True when the box is closed and holds too many points (count/N - vol).
    pub closed: bool,
}

pub(crate) fn check_unit(points: &[f64]) -> Result<()> {
    if let Some((i, x)) = points.iter().enumerate().find(|(_, x)| !(0.0..=1.0).contains(*x)) {
        return Err(Error::invalid(format!("point coordinate {i} is {x}; star discrepancy needs every coordinate in [0, 1]")));
    }
    Ok(())
}

/// D* in any dimension with the box that attains it.
#[derive(Debug, Clone, PartialEq)]
///
/// # Example
/// ```
/// let b = ldsample::metrics::star::star_exact(&[0.5, 0.5, 0.5], 3).unwrap();
/// assert_eq!(b.value, 0.875); // the closed box [0, 1/2]^3 holds the point: 1 - 1/8
/// ```
pub struct StarBox {
    /// D*_N, in [0, 1].
    pub value: f64,
    /// The upper corner of the extremal box.
    pub corner: Vec<f64>,
    /// True when the box is closed and holds too many points.
    pub closed: bool,
}
