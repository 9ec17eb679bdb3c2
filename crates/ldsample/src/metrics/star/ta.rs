//! A lower bound on the star discrepancy in any dimension by threshold accepting, after
//! Gnewuch, Wahlstrom & Winzen (SIAM J. Numer. Anal. 50 (2012); the successor of Winker & Fang
//! 1997). Every value it reports is the local discrepancy of an actual box, so it never exceeds
//! D*; `bracket` turns it into a certified interval.
//!
//! Their refinements, which make it work past 2D: the closed excess and the open deficit are
//! searched by separate walks; moves are drawn in the volume scale u = y^d (in high d the boxes
//! that matter have every coordinate near 1, where a uniform step in y would jump over them);
//! every tested box is first made critical (their delta and delta-bar rounding), here by the
//! stronger step of setting each coordinate in turn to its exact best value with the others
//! fixed (`Columns::line_max`), which can only raise the box's value; thresholds are drawn from the differences between random boxes and
//! their neighbours and fall to 0; the neighbourhood shrinks as the walk goes on.

use crate::error::{Error, Result};
use crate::metrics::star::local::Columns;
use crate::metrics::star::StarBox;
use crate::util::hash::purpose;
use crate::util::pcg::Pcg64;
use std::time::Instant;

/// Gnewuch, Wahlstrom & Winzen's defaults: iterations per trial and independent trials.
pub const DEFAULT_ITERATIONS: usize = 100_000;
/// See `DEFAULT_ITERATIONS`.
pub const DEFAULT_TRIALS: usize = 10;

/// Steps of one walk before a restart.
const WALK: usize = 1000;

/// How long the search runs.
#[derive(Debug, Clone, Copy)]
pub struct TaOptions {
    /// Box evaluations per trial (half for the closed walks, half for the open ones; a step
    /// of a walk costs d of them).
    pub iterations: usize,
    /// Independent trials; the best box over all of them is returned.
    pub trials: usize,
    /// The random stream of the search.
    pub seed: u64,
    /// Stop here (the result is still a valid lower bound, from fewer iterations).
    pub deadline: Option<Instant>,
}

impl Default for TaOptions {
    fn default() -> Self {
        TaOptions { iterations: DEFAULT_ITERATIONS, trials: DEFAULT_TRIALS, seed: 0, deadline: None }
    }
}

/// One walk over closed (excess) or open (deficit) boxes.
struct Walk<'a> {
    c: &'a Columns,
    closed: bool,
    rng: Pcg64,
    order: Vec<usize>,
    buf: Vec<f64>,
    fails: Vec<u32>,
}

impl Walk<'_> {
    /// Makes y critical and locally best: every coordinate, in a random order, set to its best
    /// value with the others fixed (`line_max`); returns the box's value.
    fn snap(&mut self, y: &mut [f64]) -> f64 {
        for i in (1..self.order.len()).rev() {
            let j = self.rng.below(i as u64 + 1) as usize;
            self.order.swap(i, j);
        }
        let mut v = f64::NEG_INFINITY;
        self.c.fails(y, self.closed, &mut self.fails);
        for t in 0..self.order.len() {
            v = self.c.line_max(y, self.order[t], self.closed, &mut self.fails, &mut self.buf);
        }
        v
    }

    /// A random box, in the volume scale, snapped.
    fn random(&mut self) -> (f64, Vec<f64>) {
        let d = self.c.d as f64;
        let volume_scale = self.rng.below(2) == 0;
        let mut y: Vec<f64> = (0..self.c.d).map(|_| if volume_scale { self.rng.next_f64().powf(1.0 / d) } else { self.rng.next_f64() }).collect();
        (self.snap(&mut y), y)
    }

    /// A neighbour: up to two coordinates moved by at most `w` in the volume scale, snapped.
    fn neighbour(&mut self, y: &[f64], w: f64) -> (f64, Vec<f64>) {
        let d = self.c.d;
        let df = d as f64;
        let mut z = y.to_vec();
        let moves = if d == 1 { 1 } else { 1 + self.rng.below(2) as usize };
        // half the moves in the volume scale, half in the coordinate itself (a box whose
        // corner has a small coordinate is out of reach in the volume scale alone)
        let volume_scale = self.rng.below(2) == 0;
        for _ in 0..moves {
            let j = self.rng.below(d as u64) as usize;
            let step = (2.0 * self.rng.next_f64() - 1.0) * w;
            z[j] = if volume_scale { (z[j].powf(df) + step).clamp(0.0, 1.0).powf(1.0 / df) } else { (z[j] + step).clamp(0.0, 1.0) };
        }
        (self.snap(&mut z), z)
    }

    /// `iterations` evaluations; the best box found, as (value, corner).
    fn run(&mut self, iterations: usize, deadline: Option<Instant>) -> (f64, Vec<f64>) {
        let levels = ((iterations as f64).sqrt() as usize).max(1);
        let per = (iterations / levels).max(1);
        let n = self.c.n as f64;
        let (w0, w1) = (0.5, (0.5 / n).min(0.05));
        // thresholds: differences between random boxes and their neighbours at the start width
        let mut thresholds: Vec<f64> = (0..levels)
            .map(|_| {
                let (vy, y) = self.random();
                let (vz, _) = self.neighbour(&y, w0);
                (vy - vz).abs()
            })
            .collect();
        thresholds.sort_by(|a, b| b.total_cmp(a));
        let (mut cur_v, mut cur) = self.random();
        let mut best = (cur_v, cur.clone());
        let mut done = 0usize;
        'levels: for (l, &t) in thresholds.iter().enumerate() {
            let frac = l as f64 / levels as f64;
            let thresh = t * (1.0 - frac); // the last level accepts only improvements
            let w = w0 * (1.0 - frac) + w1 * frac;
            for _ in 0..per {
                done += 1;
                if done % 64 == 0 && (crate::util::cancel::requested() || deadline.is_some_and(|t| Instant::now() >= t)) {
                    break 'levels;
                }
                let (v, z) = self.neighbour(&cur, w);
                if v > best.0 {
                    best = (v, z.clone());
                }
                if v >= cur_v - thresh {
                    cur = z;
                    cur_v = v;
                }
            }
        }
        best
    }
}

/// The best box that `opts.trials` independent pairs of walks (closed and open) find; trials
/// run in parallel, each from its own random stream, so the result does not depend on the
/// thread count (unless a deadline cuts it short).
pub fn star_ta(x: &[f64], d: usize, opts: &TaOptions) -> Result<StarBox> {
    crate::metrics::points::check_points(x, d)?;
    if opts.iterations < 2 || opts.trials == 0 {
        return Err(Error::invalid(format!(
            "star-ta: iterations must be >= 2 and trials >= 1; got iterations = {}, trials = {}",
            opts.iterations, opts.trials
        )));
    }
    use rayon::prelude::*;
    let c = Columns::new(x, d);
    crate::util::progress::expect(2 * opts.trials as u64);
    let walks: Vec<(f64, Vec<f64>, bool)> = (0..2 * opts.trials)
        .into_par_iter()
        .map(|w| {
            let closed = w % 2 == 0;
            let stream = purpose::STREAM_STAR_BOUND + (w as u64) * 0x1_0000;
            let mut walk = Walk { c: &c, closed, rng: Pcg64::new(opts.seed, stream), order: (0..d).collect(), buf: Vec::new(), fails: Vec::new() };
            // each step sets every coordinate by a line search, about d box evaluations; the
            // steps are spent as restarts of at most WALK steps (many short walks find the
            // maximum of rugged landscapes, such as those of unscrambled nets, more often than
            // one long one)
            let mut steps = (opts.iterations / (2 * d)).max(1);
            let mut best = (f64::NEG_INFINITY, vec![1.0; d]);
            while steps > 0 && !crate::util::cancel::requested() && !opts.deadline.is_some_and(|t| Instant::now() >= t) {
                let len = steps.min(WALK);
                steps -= len;
                let (v, y) = walk.run(len, opts.deadline);
                if v > best.0 {
                    best = (v, y);
                }
            }
            let (v, y) = best;
            crate::util::progress::advance(1);
            (v, y, closed)
        })
        .collect();
    // the whole cube is a box too: 1 - (points with every coordinate < 1)/N
    let ones = vec![1.0; d];
    let mut best = StarBox { value: c.deficit(&ones).max(0.0), corner: ones, closed: false };
    for (v, y, closed) in walks {
        if v > best.value {
            best = StarBox { value: v, corner: y, closed };
        }
    }
    Ok(best)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The target: within 1% of the exact value wherever that is computable, on random
    /// sets, Owen-scrambled Sobol and unscrambled Halton (whose rugged landscape is the hard
    /// case) in d = 2..6.
    #[test]
    fn never_above_the_exact_value_and_within_one_percent_on_small_sets() {
        let mut g = crate::util::pcg::Pcg64::new(8, 0);
        for trial in 0..30 {
            let d = 2 + trial % 5;
            let n = [20usize, 50, 100][trial % 3].min(if d == 6 { 50 } else { 100 });
            let kind = trial / 5 % 3;
            let x: Vec<f64> = if kind == 0 {
                (0..n * d).map(|_| g.next_f64()).collect()
            } else {
                let (name, scramble) = if kind == 1 { ("sobol", "owen") } else { ("halton", "none") };
                let gen = crate::registry::Generator::new(name, d, scramble, Some(trial as u64), None, &Default::default()).unwrap();
                let mut b = vec![0.0; n * d];
                gen.fill(0, crate::registry::Output::F64(&mut b)).unwrap();
                b
            };
            let exact = crate::metrics::star::star_exact(&x, d).unwrap().value;
            let opts = TaOptions { iterations: 20_000, trials: 4, seed: trial as u64, deadline: None };
            let lb = star_ta(&x, d, &opts).unwrap();
            assert!(lb.value <= exact + 1e-15, "trial {trial}: {} > {exact}", lb.value);
            assert!(lb.value >= 0.99 * exact, "trial {trial} d={d} n={n} kind={kind}: {} vs exact {exact}", lb.value);
            // the reported box attains the value
            let c = Columns::new(&x, d);
            let v = if lb.closed { c.excess(&lb.corner) } else { c.deficit(&lb.corner) };
            assert!((v - lb.value).abs() < 1e-15);
        }
    }

    #[test]
    fn the_same_for_one_and_two_threads() {
        let mut g = crate::util::pcg::Pcg64::new(3, 0);
        let x: Vec<f64> = (0..200 * 5).map(|_| g.next_f64()).collect();
        let opts = TaOptions { iterations: 2000, trials: 3, seed: 7, deadline: None };
        let on = |t: usize| rayon::ThreadPoolBuilder::new().num_threads(t).build().unwrap().install(|| star_ta(&x, 5, &opts).unwrap());
        assert_eq!(on(1), on(2));
    }
}
