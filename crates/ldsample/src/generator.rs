//! One entry point for every generator: a name, a dimension, a randomization, a seed and
//! named parameters build a `Generator`, which fills rows start..start+n of its point stream.
//! The registry (`catalogue`) is what the Python API and the CLI list and validate against.

use crate::baseline::{AnsiRand, Jittered, NRooks, Random};
use crate::error::{Error, Result};
use crate::halton::{Radical, RadicalKind};
use crate::poisson::{self, PoissonMethod};
use crate::scramble::Base2Kind;
use crate::sobol::Sobol;
use crate::gfsr::{Gfsr, GfsrPoints, Init};
use crate::gfsr_set::{GfsrSet, Mode};
use crate::lattice::{Lattice, LatticeSequence};
use std::collections::BTreeMap;

/// A parameter value as given by a caller.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Int(i64),
    Float(f64),
    Str(String),
    Bool(bool),
    IntList(Vec<i64>),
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
            name: "gfsr",
            kind: "sequence",
            doc: "Lewis-Payne GFSR u_i = u_{i-p+q} xor u_{i-p} (primitive trinomial checked), points are non-overlapping d-tuples",
            randomizations: NONE_ONLY,
            params: vec![
                p("preset", "m521", "trinomial: lewis-payne (98,27), r250 (250,103), m521 (521,32), m607 (607,273), m1279 (1279,418)"),
                p("p", "from preset", "degree of x^p + x^q + 1 (give with q)"),
                p("q", "from preset", "middle exponent of x^p + x^q + 1"),
                p("bits", "32", "word size L, 32 or 64"),
                p("init", "lewis-payne", "lewis-payne, fushimi-tezuka (k-distributed) or seeded (p words from PCG64)"),
                p("delay", "100 p", "column delay of the Lewis-Payne / Fushimi-Tezuka initialisation"),
                p("discard", "5000 p", "outputs skipped after initialisation (a jump, not a loop)"),
                p("k", "p / resolution", "fushimi-tezuka: words equidistributed together"),
                p("resolution", "min(bits, p)", "fushimi-tezuka: bits of each word covered by the k-distribution"),
                p("table", "none", "lookup-table mode: precompute this many rows and serve them from memory"),
            ],
            integer: Some("uint32 (bits=32) or uint64 (bits=64)"),
            max_dim: MAX_FREE_DIM,
        },
        GeneratorInfo {
            name: "gfsr-set",
            kind: "point set",
            doc: "full-period GFSR / Tausworthe set: all overlapping tuples over one period plus the origin, N = 2^m",
            randomizations: &["none", "digital-shift", "owen"],
            params: vec![
                p("preset", "by N: n16, n64, n256, n1024", "searched optimum for N = 16, 64, 256, 1024 (exact D*)"),
                p("poly", "from preset", "primitive polynomial of degree m as a bit mask including x^m (e.g. 19 = x^4 + x + 1)"),
                p("delay", "from preset", "GFSR column delay (bit j of U_n is a_{n + j delay})"),
                p("decimation", "none", "Tausworthe decimation s instead of a delay (bit j of U_n is a_{s n + j})"),
                p("bits", "m", "bits per coordinate (m: the 2^-m grid of the paper-era sets)"),
                p("size", "n", "the set size N = 2^m"),
            ],
            integer: Some("uint32 (top-aligned words)"),
            max_dim: 32,
        },
        GeneratorInfo {
            name: "lattice",
            kind: "point set",
            doc: "rank-1 lattice ({n z_1/N}, ..., {n z_d/N}): good lattice points by search, Korobov or CBC vectors",
            randomizations: &["none", "cranley-patterson"],
            params: vec![
                p("g", "searched", "2D generator: z = (1, g)"),
                p("z", "searched", "the generating vector (list of d integers coprime to N)"),
                p("a", "searched", "Korobov multiplier: z = (1, a, a^2, ...) mod N"),
                p("criterion", "p2", "search criterion: zaremba, p2, distance, star (2D); p2 in higher d"),
                p("method", "korobov if N^2 d <= 4e8, else cbc", "search in d > 2 dimensions: korobov or cbc"),
                p("size", "n", "the set size N"),
            ],
            integer: None,
            max_dim: 4096,
        },
        GeneratorInfo {
            name: "fibonacci",
            kind: "point set",
            doc: "Fibonacci lattice (n/F_k, {n F_{k-1}/F_k}); N must be a Fibonacci number",
            randomizations: &["none", "cranley-patterson"],
            params: vec![p("size", "n", "the set size N = F_k")],
            integer: None,
            max_dim: 2,
        },
        GeneratorInfo {
            name: "lattice-sequence",
            kind: "sequence",
            doc: "extensible rank-1 lattice sequence {phi_2(i) z}; default z: Kuo's lattice-33002-1024-1048576.9125 (as QMCPy)",
            randomizations: &["none", "cranley-patterson"],
            params: vec![
                p("z", "Kuo's vector", "generating vector (odd integers below 2^bits)"),
                p("bits", "20", "index bits: the sequence has 2^bits points"),
            ],
            integer: None,
            max_dim: 9125,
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

    fn int_list(&self, key: &str) -> Result<Option<Vec<i64>>> {
        match self.params.get(key) {
            None => Ok(None),
            Some(Value::IntList(v)) => Ok(Some(v.clone())),
            Some(Value::Int(v)) => Ok(Some(vec![*v])),
            Some(Value::Str(s)) => s
                .split(|c: char| c == ',' || c.is_whitespace())
                .filter(|t| !t.is_empty())
                .map(|t| t.parse::<i64>())
                .collect::<std::result::Result<Vec<_>, _>>()
                .map(Some)
                .map_err(|_| Error::invalid(format!("{}: parameter {key} must be a list of integers such as '1,5,25'; got '{s}'", self.who))),
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be a list of integers; got {v:?}", self.who))),
        }
    }

    /// A non-negative integer parameter.
    fn uint(&self, key: &str) -> Result<Option<u64>> {
        match self.int(key)? {
            None => Ok(None),
            Some(v) if v >= 0 => Ok(Some(v as u64)),
            Some(v) => Err(Error::invalid(format!("{}: parameter {key} must be >= 0; got {v}", self.who))),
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
    Gfsr32(GfsrPoints<u32>),
    Gfsr64(GfsrPoints<u64>),
    GfsrSet(GfsrSet, Base2Kind, Vec<u64>),
    Lattice(Lattice),
    LatticeSeq(LatticeSequence),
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
            "gfsr" => build_gfsr(&rd, d, seed)?,
            "gfsr-set" => {
                let n = need_size()?;
                let kind = Base2Kind::parse(scramble)?;
                let set = build_gfsr_set(&rd, n, d)?;
                let keys = match kind {
                    Base2Kind::DigitalShift => crate::scramble::dimension_keys(seed_or(entropy_seed()), crate::scramble::PURPOSE_SHIFT, d),
                    Base2Kind::Owen => crate::scramble::dimension_keys(seed_or(entropy_seed()), crate::scramble::PURPOSE_OWEN, d),
                    _ => Vec::new(),
                };
                (Built::GfsrSet(set, kind, keys), n as u128)
            }
            "lattice" | "fibonacci" => {
                let n = need_size()?;
                let z = if name == "fibonacci" {
                    if d != 2 {
                        return Err(Error::invalid(format!("fibonacci: the Fibonacci lattice is 2D; got d={d}")));
                    }
                    vec![1, crate::lattice::fibonacci_generator(n)?]
                } else {
                    lattice_vector(&rd, n, d)?
                };
                let shift = if scramble == "cranley-patterson" { crate::lattice::cp_shifts(seed_or(entropy_seed()), d) } else { Vec::new() };
                (Built::Lattice(Lattice::new(n, z, shift)?), n as u128)
            }
            "lattice-sequence" => {
                let bits = match rd.int("bits")? {
                    None => crate::lattice::KUO_BITS,
                    Some(b) if (1..=52).contains(&b) => b as u32,
                    Some(b) => return Err(Error::invalid(format!("lattice-sequence: bits must be in 1..=52; got {b}"))),
                };
                let z: Vec<u64> = match rd.int_list("z")? {
                    Some(z) => {
                        if z.len() != d {
                            return Err(Error::invalid(format!("lattice-sequence: z has {} components but d = {d}", z.len())));
                        }
                        z.iter().map(|&v| u64::try_from(v).map_err(|_| Error::invalid(format!("lattice-sequence: z components must be positive; got {v}")))).collect::<Result<_>>()?
                    }
                    None => {
                        if bits != crate::lattice::KUO_BITS {
                            return Err(Error::invalid(format!("lattice-sequence: the shipped vector is for bits = {}; give z for other bits", crate::lattice::KUO_BITS)));
                        }
                        crate::lattice::kuo_vector()[..d].to_vec()
                    }
                };
                let shift = if scramble == "cranley-patterson" { crate::lattice::cp_shifts(seed_or(entropy_seed()), d) } else { Vec::new() };
                let g = LatticeSequence::new(z, bits, shift)?;
                let c = g.capacity() as u128;
                (Built::LatticeSeq(g), c)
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

    /// For gfsr: the largest k with k consecutive words equidistributed to v bits over the
    /// period (Fushimi-Tezuka rank test); an error for other generators or the seeded init.
    pub fn k_distribution(&self, v: usize) -> Result<usize> {
        let k = match &self.built {
            Built::Gfsr32(g) => g.generator().k_distribution(v),
            Built::Gfsr64(g) => g.generator().k_distribution(v),
            _ => return Err(Error::invalid(format!("{}: k-distribution is defined here for gfsr only", self.name))),
        };
        if v == 0 {
            return Err(Error::invalid("k_distribution: resolution v must be >= 1"));
        }
        k.ok_or_else(|| Error::invalid("gfsr: k-distribution needs the column offsets of the lewis-payne or fushimi-tezuka init; seeded words have none"))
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
            (Built::Gfsr32(g), Output::F64(b)) => Ok(g.fill(start, b)),
            (Built::Gfsr32(g), Output::F32(b)) => Ok(g.fill(start, b)),
            (Built::Gfsr32(g), Output::U32(b)) => Ok(g.fill(start, b)),
            (Built::Gfsr64(g), Output::F64(b)) => Ok(g.fill(start, b)),
            (Built::Gfsr64(g), Output::F32(b)) => Ok(g.fill(start, b)),
            (Built::Gfsr64(g), Output::U64(b)) => Ok(g.fill(start, b)),
            (Built::Gfsr32(_), Output::U64(_)) => Err(Error::invalid("gfsr: bits=32 gives uint32 output; use bits=64 for uint64")),
            (Built::Gfsr64(_), Output::U32(_)) => Err(Error::invalid("gfsr: bits=64 gives uint64 output; use bits=32 for uint32")),
            (Built::GfsrSet(s, kind, keys), Output::F64(b)) => Ok(s.fill(start, b, |w, j| scramble_word(*kind, keys, w, j))),
            (Built::GfsrSet(s, kind, keys), Output::F32(b)) => Ok(s.fill(start, b, |w, j| scramble_word(*kind, keys, w, j))),
            (Built::GfsrSet(s, kind, keys), Output::U32(b)) => Ok(s.fill(start, b, |w, j| scramble_word(*kind, keys, w, j))),
            (Built::Lattice(g), Output::F64(b)) => Ok(g.fill(start, b)),
            (Built::Lattice(g), Output::F32(b)) => Ok(g.fill(start, b)),
            (Built::LatticeSeq(g), Output::F64(b)) => Ok(g.fill(start, b)),
            (Built::LatticeSeq(g), Output::F32(b)) => Ok(g.fill(start, b)),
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

/// Base-2 randomization of one top-aligned 32-bit word of dimension j.
#[inline]
fn scramble_word(kind: Base2Kind, keys: &[u64], w: u32, j: usize) -> u32 {
    match kind {
        Base2Kind::DigitalShift => w ^ keys[j] as u32,
        Base2Kind::Owen => crate::scramble::owen32(w, keys[j] as u32),
        _ => w,
    }
}

fn build_gfsr(rd: &ParamReader, d: usize, seed: Option<u64>) -> Result<(Built, u128)> {
    let (p, q) = match (rd.uint("p")?, rd.uint("q")?, rd.string("preset")?) {
        (Some(p), Some(q), None) => (p as usize, q as usize),
        (None, None, preset) => {
            let name = preset.unwrap_or_else(|| "m521".into());
            let (_, p, q, _) = crate::gfsr::PRESETS.iter().find(|x| x.0 == name).ok_or_else(|| {
                Error::unknown(format!(
                    "gfsr: unknown preset '{name}'; allowed: {}",
                    crate::gfsr::PRESETS.iter().map(|x| x.0).collect::<Vec<_>>().join(", ")
                ))
            })?;
            (*p, *q)
        }
        (Some(_), Some(_), Some(_)) => return Err(Error::invalid("gfsr: give either preset or p and q, not both")),
        _ => return Err(Error::invalid("gfsr: p and q go together (the trinomial x^p + x^q + 1)")),
    };
    crate::gfsr::check_trinomial(p, q)?;
    let bits = match rd.int("bits")?.unwrap_or(32) {
        b @ (32 | 64) => b as usize,
        b => return Err(Error::invalid(format!("gfsr: bits must be 32 or 64; got {b}"))),
    };
    let delay = rd.uint("delay")?.unwrap_or(100 * p as u64);
    let discard = rd.uint("discard")?.unwrap_or(5000 * p as u64);
    let init_name = rd.string("init")?.unwrap_or_else(|| "lewis-payne".into());
    if init_name != "fushimi-tezuka" && (rd.params.contains_key("k") || rd.params.contains_key("resolution")) {
        return Err(Error::invalid("gfsr: k and resolution belong to init=fushimi-tezuka"));
    }
    let init = match init_name.as_str() {
        "lewis-payne" => Init::LewisPayne { delay, discard },
        "fushimi-tezuka" => {
            let resolution = rd.uint("resolution")?.map(|v| v as usize).unwrap_or(bits.min(p));
            let k = rd.uint("k")?.map(|v| v as usize).unwrap_or((p / resolution.max(1)).max(1));
            Init::FushimiTezuka { k, resolution, delay, discard }
        }
        "seeded" => {
            if rd.params.contains_key("delay") || rd.params.contains_key("discard") {
                return Err(Error::invalid("gfsr: delay and discard belong to the lewis-payne and fushimi-tezuka inits"));
            }
            Init::Seeded
        }
        other => return Err(Error::unknown(format!("gfsr: unknown init '{other}'; allowed: {}", Init::NAMES.join(", ")))),
    };
    let seed = match init {
        Init::Seeded => Some(seed.unwrap_or_else(entropy_seed)),
        _ => seed,
    };
    let table = rd.uint("table")?;
    if let Some(t) = table {
        if t == 0 {
            return Err(Error::invalid("gfsr: table must be >= 1 rows"));
        }
        crate::limits::check_output(t, d as u64, bits as u64 / 8)?;
    }
    Ok(if bits == 32 {
        let g = GfsrPoints::new(Gfsr::<u32>::new(p, q, &init, seed)?, d, table);
        (Built::Gfsr32(g), table.map_or(u64::MAX as u128, |t| t as u128))
    } else {
        let g = GfsrPoints::new(Gfsr::<u64>::new(p, q, &init, seed)?, d, table);
        (Built::Gfsr64(g), table.map_or(u64::MAX as u128, |t| t as u128))
    })
}

fn build_gfsr_set(rd: &ParamReader, n: u64, d: usize) -> Result<GfsrSet> {
    if !n.is_power_of_two() || n < 4 {
        return Err(Error::invalid(format!("gfsr-set: N must be a power of two >= 4 (N = 2^m); got {n}")));
    }
    let m = n.trailing_zeros() as usize;
    let bits = match rd.int("bits")? {
        None => None,
        Some(b) if (1..=32).contains(&b) => Some(b as u32),
        Some(b) => return Err(Error::invalid(format!("gfsr-set: bits must be in 1..=32; got {b}"))),
    };
    let (poly, mode) = match (rd.uint("poly")?, rd.string("preset")?) {
        (Some(_), Some(_)) => return Err(Error::invalid("gfsr-set: give either preset or poly, not both")),
        (Some(poly), None) => {
            let mode = match (rd.uint("delay")?, rd.uint("decimation")?) {
                (Some(dl), None) => Mode::Gfsr { delay: dl },
                (None, Some(s)) => Mode::Tausworthe { decimation: s },
                _ => return Err(Error::invalid("gfsr-set: with poly, give exactly one of delay (GFSR) or decimation (Tausworthe)")),
            };
            (poly, mode)
        }
        (None, preset) => {
            if rd.params.contains_key("delay") || rd.params.contains_key("decimation") {
                return Err(Error::invalid("gfsr-set: delay and decimation need poly"));
            }
            let names: Vec<&str> = crate::gfsr_set::PRESETS.iter().map(|p| p.name).collect();
            let pr = match preset {
                Some(name) => crate::gfsr_set::PRESETS.iter().find(|p| p.name == name).ok_or_else(|| {
                    Error::unknown(format!("gfsr-set: unknown preset '{name}'; allowed: {}", names.join(", ")))
                })?,
                None => crate::gfsr_set::PRESETS.iter().find(|p| p.m == m).ok_or_else(|| {
                    Error::invalid(format!(
                        "gfsr-set: no shipped preset for N = {n} (presets: N = 16, 64, 256, 1024); give poly and delay, or find them with `ldsample search gfsr -n {n}`"
                    ))
                })?,
            };
            (pr.poly, pr.mode)
        }
    };
    let deg = 63 - poly.max(1).leading_zeros() as usize;
    if deg != m {
        return Err(Error::invalid(format!("gfsr-set: poly has degree {deg}, so the set has 2^{deg} points, but size N = {n} = 2^{m}")));
    }
    GfsrSet::new(poly, mode, bits, d)
}

fn lattice_vector(rd: &ParamReader, n: u64, d: usize) -> Result<Vec<u64>> {
    let given = ["g", "z", "a"].iter().filter(|k| rd.params.contains_key(**k)).count();
    if given > 1 {
        return Err(Error::invalid("lattice: give at most one of g, z, a"));
    }
    let to_u = |v: i64| u64::try_from(v).map_err(|_| Error::invalid(format!("lattice: vector components must be positive; got {v}")));
    if let Some(g) = rd.int("g")? {
        if d != 2 {
            return Err(Error::invalid(format!("lattice: g gives the 2D vector (1, g); for d = {d} give z or a")));
        }
        return Ok(vec![1 % n, to_u(g)?]);
    }
    if let Some(z) = rd.int_list("z")? {
        if z.len() != d {
            return Err(Error::invalid(format!("lattice: z has {} components but d = {d}", z.len())));
        }
        return z.into_iter().map(to_u).collect();
    }
    if let Some(a) = rd.int("a")? {
        let a = to_u(a)?;
        crate::lattice::check_vector(n, &[a])?;
        return Ok(crate::lattice::korobov_vector(n, a, d));
    }
    if n == 1 {
        return Ok(vec![0; d]);
    }
    let criterion = crate::lattice::Criterion::parse(rd.string("criterion")?.as_deref().unwrap_or("p2"))?;
    let method = rd.string("method")?.unwrap_or_else(|| {
        if (n as u128) * (n as u128) * (d as u128) <= 400_000_000 {
            "korobov".into()
        } else {
            "cbc".into()
        }
    });
    if d == 1 {
        return Ok(vec![1]);
    }
    crate::lattice::cached_vector(n, d, criterion, &method)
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
                let d = if matches!(info.name, "jittered" | "fibonacci") { 2 } else { 3 };
                let n = if info.name == "fibonacci" { 55 } else { 64 };
                let p = points(info.name, n, d, scr, Some(5), &Params::new()).unwrap();
                assert_eq!(p.len(), n as usize * d);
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
    fn gfsr_lookup_table_equals_the_recurrence() {
        for bits in [32i64, 64] {
            let mut p = Params::new();
            p.insert("bits".into(), Value::Int(bits));
            p.insert("preset".into(), Value::Str("r250".into()));
            let direct = Generator::new("gfsr", 3, "none", None, None, &p).unwrap();
            p.insert("table".into(), Value::Int(5000));
            let table = Generator::new("gfsr", 3, "none", None, None, &p).unwrap();
            assert_eq!(table.capacity(), 5000);
            for start in [0u64, 17, 4000] {
                let (mut a, mut b) = (vec![0.0; 3000], vec![0.0; 3000]);
                direct.fill(start, Output::F64(&mut a)).unwrap();
                table.fill(start, Output::F64(&mut b)).unwrap();
                assert_eq!(a, b);
            }
            let mut c = vec![0.0; 3];
            assert!(table.fill(5000, Output::F64(&mut c)).is_err());
        }
    }

    #[test]
    fn gfsr_parameters_are_checked() {
        let mk = |kv: &[(&str, Value)]| {
            let mut p = Params::new();
            for (k, v) in kv {
                p.insert(k.to_string(), v.clone());
            }
            Generator::new("gfsr", 2, "none", None, None, &p)
        };
        assert!(mk(&[("p", Value::Int(98)), ("q", Value::Int(28))]).unwrap_err().message().contains("not a primitive"));
        assert!(mk(&[("p", Value::Int(98))]).is_err());
        assert!(mk(&[("preset", Value::Str("r251".into()))]).unwrap_err().message().contains("r250"));
        assert!(mk(&[("init", Value::Str("fushimi-tezuka".into())), ("preset", Value::Str("lewis-payne".into()))]).is_ok());
        assert!(mk(&[("k", Value::Int(3))]).is_err());
        assert!(mk(&[("bits", Value::Int(16))]).is_err());
        let g = mk(&[("init", Value::Str("seeded".into()))]).unwrap();
        let mut b = vec![0.0; 4];
        g.fill(0, Output::F64(&mut b)).unwrap();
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
        for (name, scr) in [("sobol", "owen"), ("sobol", "lms"), ("halton", "digit-permutation"), ("halton", "owen"), ("random", "none"), ("n-rooks", "none"), ("gfsr", "none"), ("lattice-sequence", "cranley-patterson")] {
            let g = Generator::new(name, 3, scr, Some(11), Some(n as u64), &Params::new()).unwrap();
            let mut a = vec![0.0; n * 3];
            let mut b = vec![0.0; n * 3];
            crate::parallel::with_workers(Some(1), || g.fill(0, Output::F64(&mut a))).unwrap().unwrap();
            crate::parallel::with_workers(Some(2), || g.fill(0, Output::F64(&mut b))).unwrap().unwrap();
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "{name} {scr}");
        }
    }
}
