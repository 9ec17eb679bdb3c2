//! Quality metrics of point sets: exact and bounded star discrepancy, extreme discrepancy,
//! the L2 family, the spherical-cap discrepancy, periodograms, t-values and minimum distance.
//! `evaluate` is the one entry point by method name (Python API and CLI); `METHODS` lists them.

pub mod cap;
pub mod distance;
pub mod extreme;
pub mod l2;
pub mod net;
pub mod points;
pub mod spectrum;
pub mod star;

use crate::error::{Error, Result};
pub use points::check_points;

/// What `evaluate` returns: the value, whether it is exact, and the extremal box if any.
#[derive(Debug, Clone, PartialEq)]
///
/// # Example
/// ```
/// let e = ldsample::metrics::evaluate(&[0.25, 0.75], 1, "star", None, 0).unwrap();
/// assert_eq!(e.value, 0.25);
/// assert!(e.exact);
/// ```
pub struct Evaluation {
    /// D* or extreme discrepancy in [0, 1]; for the L2 kinds the squared discrepancy.
    pub value: f64,
    /// False for the certified lower bound (`star-bound`).
    pub exact: bool,
    /// Anchored: the corner; extreme: [a1, b1, a2, b2].
    pub corner: Vec<f64>,
    /// Whether the extremal box is closed (holds too many points); None for the L2 kinds.
    pub closed: Option<bool>,
}

/// Whether a method is a sup-norm discrepancy ("sup": star, star-bound, extreme) or an L2 one
/// ("l2": its value is squared unless the caller asks for the root).
pub fn method_family(method: &str) -> Result<&'static str> {
    match method {
        "star" | "star-bound" | "extreme" => Ok("sup"),
        m if l2::L2Kind::parse(m).is_ok() => Ok("l2"),
        m => Err(Error::unknown(format!("unknown discrepancy method '{m}'; allowed: {}", METHODS.join(", ")))),
    }
}

/// Every method `evaluate` knows.
pub const METHODS: [&str; 8] = ["star", "star-bound", "extreme", "l2-star", "centered", "wraparound", "mixture", "symmetric"];

/// One entry point by method name (the Python API and the CLI use it).
pub fn evaluate(x: &[f64], d: usize, method: &str, iterations: Option<usize>, seed: u64) -> Result<Evaluation> {
    match method {
        "star" => star::star_exact(x, d).map(|b| Evaluation { value: b.value, exact: true, corner: b.corner, closed: Some(b.closed) }),
        "star-bound" => {
            let n = check_points(x, d)?;
            let it = iterations.unwrap_or_else(|| ((2e8 / (n * d) as f64) as usize).clamp(500, 50_000));
            star::bound::star_lower_bound(x, d, it, seed).map(|b| Evaluation { value: b.value, exact: false, corner: b.corner, closed: Some(b.closed) })
        }
        "extreme" => {
            if d != 2 {
                return Err(Error::invalid(format!("extreme discrepancy is implemented for d = 2; got d = {d}")));
            }
            extreme::extreme_2d(x).map(|(v, b, c)| Evaluation { value: v, exact: true, corner: b.to_vec(), closed: Some(c) })
        }
        m => {
            let kind = l2::L2Kind::parse(m).map_err(|_| {
                Error::unknown(format!("unknown discrepancy method '{m}'; allowed: {}", METHODS.join(", ")))
            })?;
            l2::l2_squared(x, d, kind).map(|v| Evaluation { value: v, exact: true, corner: Vec::new(), closed: None })
        }
    }
}
