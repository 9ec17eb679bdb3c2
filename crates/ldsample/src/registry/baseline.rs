//! Catalogue entries of the paper's baselines: pseudo-random points (PCG64 and the ANSI C
//! `rand()`), jittered sampling, N-rooks and Poisson-disk sets; their stream adapters.

use crate::error::{Error, Result};
use crate::registry::params::{param, GeneratorInfo};
use crate::registry::stream::{no_integer, Output, Stream, Unit};
use crate::registry::{Entry, MAX_FREE_DIM};
use crate::seq::poisson::{self, PoissonMethod};
use crate::seq::random::{AnsiRand, Random};
use crate::seq::stratified::{Jittered, NRooks};
use crate::seq::Sequence;
use crate::util::word::FromUnit;
use std::sync::Arc;

const NONE_ONLY: &[&str] = &["none"];

impl Stream for Random {
    fn fill(&self, start: u64, out: Output) -> Result<()> {
        match out {
            Output::F64(b) => self.fill_units(start, b),
            Output::F32(b) => self.fill_units(start, b),
            Output::U64(b) => self.fill_words(start, b),
            o => return Err(no_integer("random", o.type_name(), Some("uint64"))),
        }
        Ok(())
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        Sequence::value(self, index, dim)
    }
    fn word(&self, index: u64, dim: usize) -> Option<u64> {
        Some(self.word(index, dim))
    }
    fn integer(&self) -> Option<&'static str> {
        Some("uint64")
    }
    fn reseeded(&self, seed: u64) -> Option<Arc<dyn Stream>> {
        Some(Arc::new(Random { d: self.d, seed }))
    }
}

impl Stream for AnsiRand {
    fn fill(&self, start: u64, out: Output) -> Result<()> {
        match out {
            Output::F64(b) => self.fill_units(start, b),
            Output::F32(b) => self.fill_units(start, b),
            Output::U32(b) => self.fill_words(start, b),
            o => return Err(no_integer("ansi-rand", o.type_name(), Some("uint32"))),
        }
        Ok(())
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        Sequence::value(self, index, dim)
    }
    fn word(&self, index: u64, dim: usize) -> Option<u64> {
        Some(self.word(index, dim) as u64)
    }
    fn integer(&self) -> Option<&'static str> {
        Some("uint32")
    }
}

/// A point set computed whole at construction (Poisson disk): row-major n x d.
#[derive(Debug, Clone)]
pub(crate) struct Fixed {
    d: usize,
    points: Vec<f64>,
}

impl Sequence for Fixed {
    fn dims(&self) -> usize {
        self.d
    }
    fn capacity(&self) -> u128 {
        (self.points.len() / self.d) as u128
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        self.points[index as usize * self.d + dim]
    }
    fn fill<T: FromUnit>(&self, start: u64, out: &mut [T]) -> Result<()> {
        let src = &self.points[start as usize * self.d..start as usize * self.d + out.len()];
        out.iter_mut().zip(src).for_each(|(o, &x)| *o = T::from_unit(x));
        Ok(())
    }
}

/// The random, ansi-rand, jittered, n-rooks and poisson-disk entries.
pub(crate) fn entries() -> Vec<Entry> {
    vec![
        Entry {
            info: GeneratorInfo {
                name: "random",
                family: "pseudo-random",
                kind: "sequence",
                doc: "independent uniform points from PCG64 (XSL-RR 128/64), random access by index",
                randomizations: NONE_ONLY,
                params: vec![],
                integer: Some("uint64"),
                max_dim: MAX_FREE_DIM,
            },
            size_rule: None,
            build: |r| Ok((Arc::new(Random { d: r.d, seed: r.seed_or_entropy() }), u64::MAX as u128)),
        },
        Entry {
            info: GeneratorInfo {
                name: "ansi-rand",
                family: "pseudo-random",
                kind: "sequence",
                doc: "the ANSI C example rand() (LCG 1103515245, 12345; 15-bit output), points rand()/32768; seed is srand()'s, default 1",
                randomizations: NONE_ONLY,
                params: vec![],
                integer: Some("uint32 (the raw rand() values)"),
                max_dim: MAX_FREE_DIM,
            },
            size_rule: None,
            build: |r| {
                let s = r.seed.unwrap_or(1);
                if s > u32::MAX as u64 {
                    return Err(Error::invalid(format!("ansi-rand: seed is srand()'s unsigned int, 0..={}; got {s}", u32::MAX)));
                }
                Ok((Arc::new(AnsiRand { d: r.d, seed: s as u32 }), u64::MAX as u128))
            },
        },
        Entry {
            info: GeneratorInfo {
                name: "jittered",
                family: "stratified",
                kind: "point set",
                doc: "one uniform point in each cell of a k^d grid; N = size must be k^d",
                randomizations: NONE_ONLY,
                params: vec![param("size", "n", "the set size N = k^d")],
                integer: None,
                max_dim: 64,
            },
            size_rule: Some(|n, d| crate::seq::stratified::Jittered::new(n, d, 0).map(|_| ())),
            build: |r| {
                let n = r.need_size()?;
                let reseed: fn(&Jittered, u64) -> Jittered = |j, seed| Jittered { seed, ..j.clone() };
                Ok((Arc::new(Unit { seq: Jittered::new(n, r.d, r.seed_or_entropy())?, reseed: Some(reseed) }), n as u128))
            },
        },
        Entry {
            info: GeneratorInfo {
                name: "n-rooks",
                family: "stratified",
                kind: "point set",
                doc: "N-rooks / Latin hypercube: one point per 1/N stratum in every dimension",
                randomizations: NONE_ONLY,
                params: vec![
                    param("size", "n", "the set size N"),
                    param("strength", "1", "1: Latin hypercube; 2: also one point per cell of every 2D p x p grid (N = p^2, p prime, d <= p + 1)"),
                    param("centered", "false", "each point at the centre of its stratum"),
                ],
                integer: None,
                max_dim: MAX_FREE_DIM,
            },
            size_rule: None,
            build: |r| {
                let n = r.need_size()?;
                crate::util::limits::check_output(n, r.d as u64, 4)?;
                let seed = r.seed_or_entropy();
                let rooks = match r.rd.int("strength")?.unwrap_or(1) {
                    1 => NRooks::new(n, r.d, seed)?,
                    2 => NRooks::orthogonal(n, r.d, seed)?,
                    s => return Err(Error::invalid(format!("n-rooks: {s} is not a valid strength; allowed 1 or 2"))),
                };
                let rooks = rooks.with_centering(r.rd.boolean("centered")?.unwrap_or(false));
                Ok((Arc::new(Unit { seq: rooks, reseed: None }), n as u128))
            },
        },
        Entry {
            info: GeneratorInfo {
                name: "poisson-disk",
                family: "blue-noise",
                kind: "point set",
                doc: "Poisson-disk set: dart throwing (Cook 1986) or Bridson 2007; no two points closer than radius",
                randomizations: NONE_ONLY,
                params: vec![
                    param("method", "dart", "dart (d <= 4) or bridson (d = 2, 3)"),
                    param("radius", "0.7 * N^(-1/d) (0.5/N in 1D)", "minimum distance between points"),
                    param("max_attempts", "max(1000 N, 100000)", "dart: candidate budget before giving up"),
                    param("candidates", "30", "bridson: candidates per active point"),
                    param("size", "n", "the set size N"),
                ],
                integer: None,
                max_dim: poisson::MAX_DART_DIM,
            },
            size_rule: None,
            build: |r| {
                let n = r.need_size()?;
                let d = r.d;
                crate::util::limits::check_output(n, d as u64, 8)?;
                let method = match r.rd.string("method")?.as_deref().unwrap_or("dart") {
                    "dart" => PoissonMethod::Dart,
                    "bridson" => PoissonMethod::Bridson,
                    m => return Err(Error::unknown(format!("poisson-disk: unknown method '{m}'; allowed: dart, bridson"))),
                };
                let rad = r.rd.float("radius")?.unwrap_or_else(|| poisson::default_radius(n, d));
                let s = r.seed_or_entropy();
                let pts = match method {
                    PoissonMethod::Dart => {
                        let att = match r.rd.int("max_attempts")? {
                            None => (1000 * n).max(100_000),
                            Some(a) if a >= 1 => a as u64,
                            Some(a) => return Err(Error::invalid(format!("poisson-disk: max_attempts must be >= 1; got {a}"))),
                        };
                        poisson::dart(n, d, rad, att, s)?
                    }
                    PoissonMethod::Bridson => {
                        let k = match r.rd.int("candidates")? {
                            None => 30,
                            Some(k) if (1..=10_000).contains(&k) => k as u32,
                            Some(k) => return Err(Error::invalid(format!("poisson-disk: candidates must be in 1..=10000; got {k}"))),
                        };
                        poisson::bridson(n, d, rad, k, s)?
                    }
                };
                Ok((Arc::new(Unit { seq: Fixed { d, points: pts }, reseed: None }), n as u128))
            },
        },
    ]
}
