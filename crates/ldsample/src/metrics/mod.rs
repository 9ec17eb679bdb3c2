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
    /// False for `star-ta` unless its bracket closed.
    pub exact: bool,
    /// Anchored: the corner; extreme: [a1, b1, a2, b2].
    pub corner: Vec<f64>,
    /// Whether the extremal box is closed (holds too many points); None for the L2 kinds.
    pub closed: Option<bool>,
    /// `star-ta`: the certified upper bound (D* lies in [value, upper]).
    pub upper: Option<f64>,
}

/// Settings of the methods that have them (`evaluate_with`).
#[derive(Debug, Clone, Default)]
pub struct EvalOptions {
    /// `star-ta`: threshold-accepting box evaluations per trial (default 1e5 up to N d = 200,
    /// 2e8 / (N d trials) above).
    pub iterations: Option<usize>,
    /// `star-ta`: independent trials (default 10).
    pub trials: Option<usize>,
    /// The random stream of the search.
    pub seed: u64,
    /// `star-ta`: seconds for the search (half threshold accepting, half bracketing).
    pub budget: Option<f64>,
    /// L2 kinds: SciPy's `iterative` normalisation (by N + 1, the form `update_discrepancy` extends).
    pub iterative: bool,
}

/// The canonical name of a method: ours, or SciPy's `CD`, `WD`, `MD`, `L2-star` (and the old
/// name `star-bound` of `star-ta`).
///
/// # Example
/// ```
/// assert_eq!(ldsample::metrics::canonical("CD").unwrap(), "centered");
/// ```
pub fn canonical(method: &str) -> Result<&'static str> {
    if let Some(&m) = METHODS.iter().find(|&&m| m == method) {
        return Ok(m);
    }
    ALIASES.iter().find(|(a, _)| *a == method).map(|(_, m)| *m).ok_or_else(|| {
        let aliases: Vec<&str> = ALIASES.iter().map(|(a, _)| *a).collect();
        Error::unknown(format!("unknown discrepancy method '{method}'; allowed: {} (and SciPy's names {})", METHODS.join(", "), aliases.join(", ")))
    })
}

/// Other names accepted for methods: SciPy's `qmc.discrepancy` names, and `star-bound`.
pub const ALIASES: [(&str, &str); 5] = [("CD", "centered"), ("WD", "wraparound"), ("MD", "mixture"), ("L2-star", "l2-star"), ("star-bound", "star-ta")];

/// Whether a method is a sup-norm discrepancy ("sup": star, star-ta, extreme) or an L2 one
/// ("l2": its value is squared unless the caller asks for the root).
pub fn method_family(method: &str) -> Result<&'static str> {
    match canonical(method)? {
        "star" | "star-ta" | "extreme" => Ok("sup"),
        _ => Ok("l2"),
    }
}

/// Every method `evaluate` knows.
pub const METHODS: [&str; 8] = ["star", "star-ta", "extreme", "l2-star", "centered", "wraparound", "mixture", "symmetric"];

/// One entry point by method name with default settings.
pub fn evaluate(x: &[f64], d: usize, method: &str, iterations: Option<usize>, seed: u64) -> Result<Evaluation> {
    evaluate_with(x, d, method, &EvalOptions { iterations, seed, ..Default::default() })
}

/// One entry point by method name (the Python API and the CLI use it).
pub fn evaluate_with(x: &[f64], d: usize, method: &str, o: &EvalOptions) -> Result<Evaluation> {
    let method = canonical(method)?;
    if o.iterative && method_family(method)? != "l2" {
        return Err(Error::invalid(format!("iterative applies to the L2 discrepancies (as in SciPy); {method} is a sup-norm discrepancy")));
    }
    match method {
        "star" => star::star_exact(x, d).map(|b| Evaluation { value: b.value, exact: true, corner: b.corner, closed: Some(b.closed), upper: None }),
        "star-ta" => star_ta(x, d, o),
        "extreme" => {
            if d != 2 {
                return Err(Error::invalid(format!("extreme discrepancy is implemented for d = 2; got d = {d}")));
            }
            extreme::extreme_2d(x).map(|(v, b, c)| Evaluation { value: v, exact: true, corner: b.to_vec(), closed: Some(c), upper: None })
        }
        m => {
            let kind = l2::L2Kind::parse(m)?;
            l2::l2_squared_with(x, d, kind, o.iterative).map(|v| Evaluation { value: v, exact: true, corner: Vec::new(), closed: None, upper: None })
        }
    }
}

/// Threshold accepting for the lower bound, then bracketing from it for the upper one.
fn star_ta(x: &[f64], d: usize, o: &EvalOptions) -> Result<Evaluation> {
    use std::time::{Duration, Instant};
    let n = check_points(x, d)?;
    if let Some(b) = o.budget {
        if !(b.is_finite() && b > 0.0) {
            return Err(Error::invalid(format!("star-ta: budget must be a positive number of seconds; got {b}")));
        }
    }
    let start = Instant::now();
    let trials = o.trials.unwrap_or(star::ta::DEFAULT_TRIALS);
    let work = (n * d) as f64;
    // the published defaults up to N d = 200, fewer iterations above (an iteration costs about
    // N d), so that a call with the defaults takes seconds
    let iterations = o.iterations.unwrap_or_else(|| ((2e8 / (work * trials.max(1) as f64)) as usize).clamp(1000, star::ta::DEFAULT_ITERATIONS));
    let half = o.budget.map(|b| start + Duration::from_secs_f64(b / 2.0));
    let lower = star::ta::star_ta(x, d, &star::ta::TaOptions { iterations, trials, seed: o.seed, deadline: half })?;
    let end = o.budget.map(|b| start + Duration::from_secs_f64(b));
    let max_cells = o.budget.map_or(((5e8 / work) as usize).clamp(1000, 1_000_000), |_| 50_000_000);
    let br = star::bracket::star_bracket(x, d, lower, end, max_cells)?;
    Ok(Evaluation { value: br.lower.value, exact: br.exact, corner: br.lower.corner, closed: Some(br.lower.closed), upper: Some(br.upper) })
}
