//! One entry point for every generator: a name, a dimension, a randomization, a seed and
//! named parameters build a `Generator`, which fills rows start..start+n of its point stream.
//! The registry (`catalogue`) is what the Python API and the CLI list and validate against.

use crate::baseline::{AnsiRand, Jittered, NRooks, Random};
use crate::error::{Error, Result};
use crate::halton::{Radical, RadicalKind};
use crate::poisson::{self, PoissonMethod};
use crate::scramble::Base2Kind;
use crate::sobol::Sobol;
use std::collections::BTreeMap;

/// A parameter value as given by a caller.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Int(i64),
    Float(f64),
    Str(String),
    Bool(bool),
}

/// Named parameters; every key must be known to the generator.
pub type Params = BTreeMap<String, Value>;

/// A buffer to fill, row-major n x d.
pub enum Output<'a> {
    F64(&'a mut [f64]),
    F32(&'a mut [f32]),
    U32(&'a mut [u32]),
    U64(&'a mut [u64]),
}

impl Output<'_> {
    fn len(&self) -> usize {
        match self {
            Output::F64(b) => b.len(),
            Output::F32(b) => b.len(),
            Output::U32(b) => b.len(),
            Output::U64(b) => b.len(),
        }
    }
    fn type_name(&self) -> &'static str {
        match self {
            Output::F64(_) => "float64",
            Output::F32(_) => "float32",
            Output::U32(_) => "uint32",
            Output::U64(_) => "uint64",
        }
    }
}

/// What the catalogue says about a parameter.
#[derive(Debug, Clone)]
pub struct ParamInfo {
    pub name: &'static str,
    pub default: &'static str,
    pub doc: &'static str,
}

/// What the catalogue says about a generator.
#[derive(Debug, Clone)]
pub struct GeneratorInfo {
    pub name: &'static str,
    /// "sequence" (extensible, any n) or "point set" (N fixed in advance).
    pub kind: &'static str,
    pub doc: &'static str,
    pub randomizations: &'static [&'static str],
    pub params: Vec<ParamInfo>,
    /// The integer output type, if the construction is integer.
    pub integer: Option<&'static str>,
    pub max_dim: usize,
}

const NONE_ONLY: &[&str] = &["none"];

/// Dimension cap for generators with no construction limit (memory is checked separately).
pub const MAX_FREE_DIM: usize = 1 << 20;

/// Every generator, with its randomizations and parameters.
pub fn catalogue() -> Vec<GeneratorInfo> {
    let p = |name, default, doc| ParamInfo { name, default, doc };
    vec![
        GeneratorInfo {
            name: "sobol",
            kind: "sequence",
            doc: "Sobol sequence, Joe-Kuo new-joe-kuo-6.21201 direction numbers, Gray-code order (equals SciPy unscrambled)",
            randomizations: &Base2Kind::NAMES,
            params: vec![p("bits", "32", "word size, 32 or 64"), p("shuffle", "false", "Burley's nested index shuffle (seeded)")],
            integer: Some("uint32 (bits=32) or uint64 (bits=64)"),
            max_dim: crate::directions::MAX_DIM,
        },
        GeneratorInfo {
            name: "halton",
            kind: "sequence",
            doc: "Halton sequence, radical inverse in the j-th prime base in dimension j",
            randomizations: &RadicalKind::NAMES,
            params: vec![],
            integer: None,
            max_dim: crate::radical::MAX_PRIMES,
        },
        GeneratorInfo {
            name: "hammersley",
            kind: "point set",
            doc: "Hammersley set (n/N, phi_2(n), phi_3(n), ...), N = size",
            randomizations: &RadicalKind::NAMES,
            params: vec![p("size", "n", "the set size N (rows start..start+n of it are returned)")],
            integer: None,
            max_dim: crate::radical::MAX_PRIMES + 1,
        },
        GeneratorInfo {
            name: "random",
            kind: "sequence",
            doc: "independent uniform points from PCG64 (XSL-RR 128/64), random access by index",
            randomizations: NONE_ONLY,
            params: vec![],
            integer: Some("uint64"),
            max_dim: MAX_FREE_DIM,
        },
        GeneratorInfo {
            name: "ansi-rand",
            kind: "sequence",
            doc: "the ANSI C example rand() (LCG 1103515245, 12345; 15-bit output), points rand()/32768; seed is srand()'s, default 1",
            randomizations: NONE_ONLY,
            params: vec![],
            integer: Some("uint32 (the raw rand() values)"),
            max_dim: MAX_FREE_DIM,
        },
        GeneratorInfo {
            name: "jittered",
            kind: "point set",
            doc: "one uniform point in each cell of a k^d grid; N = size must be k^d",
            randomizations: NONE_ONLY,
            params: vec![p("size", "n", "the set size N = k^d")],
            integer: None,
            max_dim: 64,
        },
        GeneratorInfo {
            name: "n-rooks",
            kind: "point set",
            doc: "N-rooks / Latin hypercube: one point per 1/N stratum in every dimension",
            randomizations: NONE_ONLY,
            params: vec![p("size", "n", "the set size N")],
            integer: None,
            max_dim: MAX_FREE_DIM,
        },
        GeneratorInfo {
            name: "poisson-disk",
            kind: "point set",
            doc: "Poisson-disk set: dart throwing (Cook 1986) or Bridson 2007; no two points closer than radius",
            randomizations: NONE_ONLY,
            params: vec![
                p("method", "dart", "dart (d <= 4) or bridson (d = 2, 3)"),
                p("radius", "0.7 * N^(-1/d) (0.5/N in 1D)", "minimum distance between points"),
                p("max_attempts", "max(1000 N, 100000)", "dart: candidate budget before giving up"),
                p("candidates", "30", "bridson: candidates per active point"),
                p("size", "n", "the set size N"),
            ],
            integer: None,
            max_dim: poisson::MAX_DART_DIM,
        },
    ]
}

/// Reads typed parameters and refuses unknown keys.
struct ParamReader<'a> {
    who: &'a str,
    params: &'a Params,
    allowed: Vec<&'static str>,
}

impl<'a> ParamReader<'a> {
    fn new(info: &GeneratorInfo, params: &'a Params) -> Result<Self> {
        let allowed: Vec<&'static str> = info.params.iter().map(|p| p.name).collect();
        for key in params.keys() {
            if !allowed.contains(&key.as_str()) {
                let list = if allowed.is_empty() { "none".to_string() } else { allowed.join(", ") };
                return Err(Error::unknown(format!("{}: unknown parameter '{key}'; allowed: {list}", info.name)));
            }
        }
        Ok(ParamReader { who: info.name, params, allowed })
    }

    fn int(&self, key: &str) -> Result<Option<i64>> {
        debug_assert!(self.allowed.contains(&key));
        match self.params.get(key) {
            None => Ok(None),
            Some(Value::Int(v)) => Ok(Some(*v)),
            Some(Value::Str(s)) => s.trim().parse().map(Some).map_err(|_| Error::invalid(format!("{}: parameter {key} must be an integer; got '{s}'", self.who))),
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be an integer; got {v:?}", self.who))),
        }
    }

    fn float(&self, key: &str) -> Result<Option<f64>> {
        match self.params.get(key) {
            None => Ok(None),
            Some(Value::Float(v)) => Ok(Some(*v)),
            Some(Value::Int(v)) => Ok(Some(*v as f64)),
            Some(Value::Str(s)) => s.trim().parse().map(Some).map_err(|_| Error::invalid(format!("{}: parameter {key} must be a number; got '{s}'", self.who))),
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be a number; got {v:?}", self.who))),
        }
    }

    fn boolean(&self, key: &str) -> Result<Option<bool>> {
        match self.params.get(key) {
            None => Ok(None),
            Some(Value::Bool(b)) => Ok(Some(*b)),
            Some(Value::Str(s)) => match s.trim().to_ascii_lowercase().as_str() {
                "true" | "1" | "yes" => Ok(Some(true)),
                "false" | "0" | "no" => Ok(Some(false)),
                _ => Err(Error::invalid(format!("{}: parameter {key} must be true or false; got '{s}'", self.who))),
            },
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be true or false; got {v:?}", self.who))),
        }
    }

    fn string(&self, key: &str) -> Result<Option<String>> {
        match self.params.get(key) {
            None => Ok(None),
            Some(Value::Str(s)) => Ok(Some(s.clone())),
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be a string; got {v:?}", self.who))),
        }
    }

    fn size(&self, default: u64) -> Result<u64> {
        match self.int("size")? {
            None => Ok(default),
            Some(v) if v >= 1 => Ok(v as u64),
            Some(v) => Err(Error::invalid(format!("{}: size must be >= 1; got {v}", self.who))),
        }
    }
}

#[derive(Debug, Clone)]
enum Built {
    Sobol32(Sobol<u32>),
    Sobol64(Sobol<u64>),
    Radical(Radical),
    Random(Random),
    Ansi(AnsiRand),
    Jittered(Jittered),
    NRooks(NRooks),
    Fixed(Vec<f64>),
}

/// A built generator: fill any rows of its stream, as often as needed.
#[derive(Debug, Clone)]
pub struct Generator {
    name: &'static str,
    d: usize,
    built: Built,
    /// Number of rows that exist (point sets: N; sequences: their index limit).
    capacity: u128,
}

/// A fresh seed from the operating system's hasher keys and the clock (for seed = None).
pub fn entropy_seed() -> u64 {
    use std::hash::{BuildHasher, Hasher};
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u128(std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_nanos()).unwrap_or(0));
    h.finish()
}

impl Generator {
    /// Builds generator `name` in d dimensions. `size` is N for point sets (None: an error for
    /// them). `seed` None draws a fresh seed (ansi-rand: C's default 1).
    pub fn new(name: &str, d: usize, scramble: &str, seed: Option<u64>, size: Option<u64>, params: &Params) -> Result<Self> {
        let cat = catalogue();
        let info = cat.iter().find(|g| g.name == name).ok_or_else(|| {
            Error::unknown(format!("unknown generator '{name}'; allowed: {}", cat.iter().map(|g| g.name).collect::<Vec<_>>().join(", ")))
        })?;
        if d == 0 {
            return Err(Error::invalid(format!("{name}: d must be >= 1")));
        }
        if d > info.max_dim {
            return Err(Error::invalid(format!("{name}: d={d} is above the maximum; allowed 1..={}", info.max_dim)));
        }
        if !info.randomizations.contains(&scramble) {
            return Err(Error::unknown(format!(
                "unknown randomization '{scramble}' for {name}; allowed: {}",
                info.randomizations.join(", ")
            )));
        }
        let rd = ParamReader::new(info, params)?;
        let seed_or = |dflt: u64| seed.unwrap_or(dflt);
        let need_size = || -> Result<u64> {
            rd.size(size.ok_or_else(|| Error::invalid(format!("{name} is a point set: its size N must be given")))?)
        };
        let (built, capacity): (Built, u128) = match name {
            "sobol" => {
                let shuffle = rd.boolean("shuffle")?.unwrap_or(false);
                let kind = Base2Kind::parse(scramble)?;
                let s = seed_or(entropy_seed());
                match rd.int("bits")?.unwrap_or(32) {
                    32 => {
                        let g = Sobol::<u32>::new(d, kind, s, shuffle)?;
                        let c = g.capacity();
                        (Built::Sobol32(g), c)
                    }
                    64 => {
                        let g = Sobol::<u64>::new(d, kind, s, shuffle)?;
                        let c = g.capacity();
                        (Built::Sobol64(g), c)
                    }
                    b => return Err(Error::invalid(format!("sobol: bits must be 32 or 64; got {b}"))),
                }
            }
            "halton" => {
                let g = Radical::halton(d, RadicalKind::parse(scramble, name)?, seed_or(entropy_seed()))?;
                let c = g.capacity() as u128;
                (Built::Radical(g), c)
            }
            "hammersley" => {
                let n = need_size()?;
                (Built::Radical(Radical::hammersley(n, d, RadicalKind::parse(scramble, name)?, seed_or(entropy_seed()))?), n as u128)
            }
            "random" => (Built::Random(Random { d, seed: seed_or(entropy_seed()) }), u64::MAX as u128),
            "ansi-rand" => {
                let s = seed_or(1);
                if s > u32::MAX as u64 {
                    return Err(Error::invalid(format!("ansi-rand: seed is srand()'s unsigned int, 0..={}; got {s}", u32::MAX)));
                }
                (Built::Ansi(AnsiRand { d, seed: s as u32 }), u64::MAX as u128)
            }
            "jittered" => {
                let n = need_size()?;
                (Built::Jittered(Jittered::new(n, d, seed_or(entropy_seed()))?), n as u128)
            }
            "n-rooks" => {
                let n = need_size()?;
                crate::limits::check_output(n, d as u64, 4)?;
                (Built::NRooks(NRooks::new(n, d, seed_or(entropy_seed()))?), n as u128)
            }
            "poisson-disk" => {
                let n = need_size()?;
                crate::limits::check_output(n, d as u64, 8)?;
                let method = match rd.string("method")?.as_deref().unwrap_or("dart") {
                    "dart" => PoissonMethod::Dart,
                    "bridson" => PoissonMethod::Bridson,
                    m => return Err(Error::unknown(format!("poisson-disk: unknown method '{m}'; allowed: dart, bridson"))),
                };
                let r = rd.float("radius")?.unwrap_or_else(|| poisson::default_radius(n, d));
                let s = seed_or(entropy_seed());
                let pts = match method {
                    PoissonMethod::Dart => {
                        let att = match rd.int("max_attempts")? {
                            None => (1000 * n).max(100_000),
                            Some(a) if a >= 1 => a as u64,
                            Some(a) => return Err(Error::invalid(format!("poisson-disk: max_attempts must be >= 1; got {a}"))),
                        };
                        poisson::dart(n, d, r, att, s)?
                    }
                    PoissonMethod::Bridson => {
                        let k = match rd.int("candidates")? {
                            None => 30,
                            Some(k) if (1..=10_000).contains(&k) => k as u32,
                            Some(k) => return Err(Error::invalid(format!("poisson-disk: candidates must be in 1..=10000; got {k}"))),
                        };
                        poisson::bridson(n, d, r, k, s)?
                    }
                };
                (Built::Fixed(pts), n as u128)
            }
            _ => unreachable!("catalogue and builder agree"),
        };
        Ok(Generator { name: info.name, d, built, capacity })
    }

    pub fn name(&self) -> &'static str {
        self.name
    }
    pub fn dim(&self) -> usize {
        self.d
    }
    /// Rows that exist: N for a point set, the index limit for a sequence.
    pub fn capacity(&self) -> u128 {
        self.capacity
    }

    /// Rows start..start+n into `out` (n = out.len() / d).
    pub fn fill(&self, start: u64, out: Output) -> Result<()> {
        if out.len() % self.d != 0 {
            return Err(Error::invalid(format!("output length {} is not a multiple of d={}", out.len(), self.d)));
        }
        let n = (out.len() / self.d) as u128;
        if start as u128 + n > self.capacity {
            let hint = match self.built {
                Built::Sobol32(_) => " (32-bit words; use bits=64 for a longer sequence)",
                Built::Radical(_) if self.name == "halton" => " (exact digits / Owen scrambling limit)",
                _ => "",
            };
            return Err(Error::too_large(format!(
                "{}: rows {start}..{} requested, but only {} exist{hint}",
                self.name,
                start as u128 + n,
                self.capacity
            )));
        }
        let tname = out.type_name();
        let no_int = || {
            Error::invalid(format!(
                "{}: {tname} output is not available; the construction is not integer (use float64 or float32)",
                self.name
            ))
        };
        match (&self.built, out) {
            (Built::Sobol32(g), Output::F64(b)) => g.fill(start, b),
            (Built::Sobol32(g), Output::F32(b)) => g.fill(start, b),
            (Built::Sobol32(g), Output::U32(b)) => g.fill(start, b),
            (Built::Sobol64(g), Output::F64(b)) => g.fill(start, b),
            (Built::Sobol64(g), Output::F32(b)) => g.fill(start, b),
            (Built::Sobol64(g), Output::U64(b)) => g.fill(start, b),
            (Built::Sobol32(_), Output::U64(_)) => Err(Error::invalid("sobol: bits=32 gives uint32 output; use bits=64 for uint64")),
            (Built::Sobol64(_), Output::U32(_)) => Err(Error::invalid("sobol: bits=64 gives uint64 output; use bits=32 for uint32")),
            (Built::Radical(g), Output::F64(b)) => g.fill(start, b),
            (Built::Radical(g), Output::F32(b)) => g.fill(start, b),
            (Built::Random(g), Output::F64(b)) => Ok(g.fill(start, b)),
            (Built::Random(g), Output::F32(b)) => Ok(g.fill(start, b)),
            (Built::Random(g), Output::U64(b)) => Ok(g.fill_words(start, b)),
            (Built::Random(_), Output::U32(_)) => Err(Error::invalid("random: integer output is uint64")),
            (Built::Ansi(g), Output::F64(b)) => Ok(g.fill(start, b)),
            (Built::Ansi(g), Output::F32(b)) => Ok(g.fill(start, b)),
            (Built::Ansi(g), Output::U32(b)) => Ok(g.fill_words(start, b)),
            (Built::Ansi(_), Output::U64(_)) => Err(Error::invalid("ansi-rand: integer output is uint32")),
            (Built::Jittered(g), Output::F64(b)) => Ok(g.fill(start, b)),
            (Built::Jittered(g), Output::F32(b)) => Ok(g.fill(start, b)),
            (Built::NRooks(g), Output::F64(b)) => g.fill(start, b),
            (Built::NRooks(g), Output::F32(b)) => g.fill(start, b),
            (Built::Fixed(p), Output::F64(b)) => {
                b.copy_from_slice(&p[start as usize * self.d..start as usize * self.d + b.len()]);
                Ok(())
            }
            (Built::Fixed(p), Output::F32(b)) => {
                use crate::word::FromUnit;
                let src = &p[start as usize * self.d..start as usize * self.d + b.len()];
                b.iter_mut().zip(src).for_each(|(o, &x)| *o = f32::from_unit(x));
                Ok(())
            }
            _ => Err(no_int()),
        }
    }
}

/// Convenience: n points (rows 0..n) of a generator as a Vec<f64>, row-major n x d.
pub fn points(name: &str, n: u64, d: usize, scramble: &str, seed: Option<u64>, params: &Params) -> Result<Vec<f64>> {
    let len = crate::limits::check_output(n, d as u64, 8)?;
    let g = Generator::new(name, d, scramble, seed, Some(n), params)?;
    let mut out = vec![0.0; len];
    g.fill(0, Output::F64(&mut out))?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_catalogued_generator_builds_and_fills() {
        for info in catalogue() {
            for &scr in info.randomizations {
                let d = if info.name == "jittered" { 2 } else { 3 };
                let p = points(info.name, 64, d, scr, Some(5), &Params::new()).unwrap();
                assert_eq!(p.len(), 64 * d);
                assert!(p.iter().all(|&x| (0.0..1.0).contains(&x)), "{} {scr}", info.name);
            }
        }
    }

    #[test]
    fn bad_names_and_params_are_refused() {
        let none = Params::new();
        assert!(matches!(points("nope", 4, 2, "none", None, &none), Err(Error::UnknownName(_))));
        assert!(matches!(points("sobol", 4, 2, "bogus", None, &none), Err(Error::UnknownName(_))));
        assert!(points("sobol", 4, 0, "none", None, &none).is_err());
        assert!(points("sobol", 4, 30000, "none", None, &none).is_err());
        let mut p = Params::new();
        p.insert("colour".into(), Value::Str("red".into()));
        let e = points("sobol", 4, 2, "none", None, &p).unwrap_err();
        assert!(e.message().contains("bits"), "{e}");
        let mut p = Params::new();
        p.insert("bits".into(), Value::Int(16));
        assert!(points("sobol", 4, 2, "none", None, &p).is_err());
        assert!(points("random", 4, 2, "owen", None, &none).is_err());
    }

    #[test]
    fn integer_output_only_where_integer() {
        let g = Generator::new("halton", 2, "none", None, None, &Params::new()).unwrap();
        let mut b = vec![0u32; 4];
        assert!(g.fill(0, Output::U32(&mut b)).is_err());
        let g = Generator::new("sobol", 2, "none", None, None, &Params::new()).unwrap();
        assert!(g.fill(0, Output::U32(&mut b)).is_ok());
        assert_eq!(b, vec![0, 0, 1 << 31, 1 << 31]);
    }

    #[test]
    fn same_output_for_one_and_two_threads() {
        let n = 100_000usize;
        for (name, scr) in [("sobol", "owen"), ("sobol", "lms"), ("halton", "digit-permutation"), ("halton", "owen"), ("random", "none"), ("n-rooks", "none")] {
            let g = Generator::new(name, 3, scr, Some(11), Some(n as u64), &Params::new()).unwrap();
            let mut a = vec![0.0; n * 3];
            let mut b = vec![0.0; n * 3];
            crate::parallel::with_workers(Some(1), || g.fill(0, Output::F64(&mut a))).unwrap().unwrap();
            crate::parallel::with_workers(Some(2), || g.fill(0, Output::F64(&mut b))).unwrap().unwrap();
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "{name} {scr}");
        }
    }
}
