//! The by-name edge of the crate, for the bindings and the CLI: a name, a dimension, a
//! randomization, a seed and named parameters build a [`Generator`], which fills rows
//! start..start+n of its point stream or answers one coordinate.
//!
//! Each family file (`digital`, `radical`, `lattice`, `gfsr`, `baseline`) lists its entries:
//! what the catalogue says and how to build it from the typed constructors of `seq` and
//! `randomize`. The list is built once per process; adding a generator is one entry.
//!
//! ```
//! use ldsample::registry::{Generator, Output, Params};
//! let g = Generator::new("sobol", 2, "owen", Some(7), None, &Params::new()).unwrap();
//! let mut rows = vec![0.0; 4 * 2];
//! g.fill(0, Output::F64(&mut rows)).unwrap();
//! assert_eq!(rows[3 * 2 + 1], g.value(3, 1).unwrap()); // bulk equals random access
//! ```

mod baseline;
mod digital;
mod gfsr;
mod lattice;
mod params;
mod radical;
mod stream;

pub use params::{GeneratorInfo, ParamInfo, Params, Value};
pub use stream::Output;

use crate::error::{Error, Result};
use params::ParamReader;
use std::sync::{Arc, OnceLock};
use stream::{no_integer, Stream};

/// Dimension cap for generators with no construction limit (memory is checked separately).
pub const MAX_FREE_DIM: usize = 1 << 20;

/// What a builder gets: the request, checked against the catalogue entry.
pub(crate) struct Request<'a> {
    pub name: &'static str,
    pub d: usize,
    pub scramble: &'a str,
    pub seed: Option<u64>,
    pub size: Option<u64>,
    pub rd: ParamReader<'a>,
}

impl Request<'_> {
    /// The seed, or a fresh one from the system.
    pub fn seed_or_entropy(&self) -> u64 {
        self.seed.unwrap_or_else(entropy_seed)
    }
    /// N for a point set (an error when it was not given).
    pub fn need_size(&self) -> Result<u64> {
        let n = self.size.ok_or_else(|| Error::invalid(format!("{} is a point set: its size N must be given", self.name)))?;
        match self.rd.size(n)? {
            0 => Err(Error::invalid(format!("{}: the set size N must be >= 1; got 0", self.name))),
            n => Ok(n),
        }
    }
}

/// A built stream and how many rows it has.
pub(crate) type Built = (Arc<dyn Stream>, u128);

/// One generator of the catalogue: what it is, and how to build it.
pub(crate) struct Entry {
    pub info: GeneratorInfo,
    /// The sizes N the construction accepts, when not every N (checked without building).
    pub size_rule: Option<fn(u64, usize) -> Result<()>>,
    pub build: fn(&Request) -> Result<Built>,
}

/// Every entry, built once.
fn entries() -> &'static [Entry] {
    static E: OnceLock<Vec<Entry>> = OnceLock::new();
    E.get_or_init(|| {
        let mut v = digital::sobol();
        v.extend(radical::entries());
        v.extend(gfsr::entries());
        v.extend(digital::gfsr_set());
        v.extend(lattice::entries());
        v.extend(baseline::entries());
        v
    })
}

/// The entry of generator `name`, or an error listing the names there are.
fn entry(name: &str) -> Result<&'static Entry> {
    entries().iter().find(|e| e.info.name == name).ok_or_else(|| {
        Error::unknown(format!("unknown generator '{name}'; allowed: {}", catalogue().iter().map(|g| g.name).collect::<Vec<_>>().join(", ")))
    })
}

/// Every generator, with its randomizations and parameters (built once per process).
pub fn catalogue() -> &'static [GeneratorInfo] {
    static C: OnceLock<Vec<GeneratorInfo>> = OnceLock::new();
    C.get_or_init(|| entries().iter().map(|e| e.info.clone()).collect())
}

/// Whether generator `name` accepts N = `n` points in `d` dimensions (jittered: N = k^d;
/// fibonacci: a Fibonacci number; gfsr-set: a power of two), without building it; the error
/// says what is allowed.
pub fn check_size(name: &str, n: u64, d: usize) -> Result<()> {
    match entry(name)?.size_rule {
        Some(rule) => rule(n, d),
        None => Ok(()),
    }
}

/// A fresh seed from the operating system's hasher keys and the clock (for seed = None).
pub fn entropy_seed() -> u64 {
    use std::hash::{BuildHasher, Hasher};
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u128(std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_nanos()).unwrap_or(0));
    h.finish()
}

/// A built generator: fill any rows of its stream, as often as needed; cheap to clone.
#[derive(Debug, Clone)]
pub struct Generator {
    name: &'static str,
    d: usize,
    stream: Arc<dyn Stream>,
    /// Number of rows that exist (point sets: N; sequences: their index limit).
    capacity: u128,
}

impl Generator {
    /// Builds generator `name` in d dimensions. `size` is N for point sets (None: an error for
    /// them). `seed` None draws a fresh seed (ansi-rand: C's default 1).
    pub fn new(name: &str, d: usize, scramble: &str, seed: Option<u64>, size: Option<u64>, params: &Params) -> Result<Self> {
        let entry = entry(name)?;
        let info = &entry.info;
        if d == 0 {
            return Err(Error::invalid(format!("{name}: d must be >= 1")));
        }
        if d > info.max_dim {
            return Err(Error::invalid(format!("{name}: d={d} is above the maximum; allowed 1..={}", info.max_dim)));
        }
        if !info.randomizations.contains(&scramble) {
            return Err(Error::unknown(format!("unknown randomization '{scramble}' for {name}; allowed: {}", info.randomizations.join(", "))));
        }
        let rd = ParamReader::new(info, params)?;
        let req = Request { name: info.name, d, scramble, seed, size, rd };
        let (stream, capacity) = (entry.build)(&req)?;
        Ok(Generator { name: info.name, d, stream, capacity })
    }

    /// The generator's name.
    pub fn name(&self) -> &'static str {
        self.name
    }
    /// Dimensions per point.
    pub fn dim(&self) -> usize {
        self.d
    }
    /// Rows that exist: N for a point set, the index limit for a sequence.
    pub fn capacity(&self) -> u128 {
        self.capacity
    }

    /// The same generator under another seed, when that costs only new keys (Owen, digital
    /// shift, Cranley-Patterson, base-b Owen...); None where it needs a full build. Equal to
    /// building with that seed (tested).
    pub fn reseeded(&self, seed: u64) -> Option<Generator> {
        self.stream.reseeded(seed).map(|stream| Generator { name: self.name, d: self.d, stream, capacity: self.capacity })
    }

    /// For gfsr: the largest k with k consecutive words equidistributed to v bits over the
    /// period (Fushimi-Tezuka rank test); an error for other generators or the seeded init.
    pub fn k_distribution(&self, v: usize) -> Result<usize> {
        let k = self.stream.k_distribution(v).ok_or_else(|| Error::invalid(format!("{}: k-distribution is defined here for gfsr only", self.name)))?;
        if v == 0 {
            return Err(Error::invalid("k_distribution: resolution v must be >= 1"));
        }
        k.ok_or_else(|| Error::invalid("gfsr: k-distribution needs the column offsets of the lewis-payne or fushimi-tezuka init; seeded words have none"))
    }

    fn check_point(&self, index: u64, dim: usize) -> Result<()> {
        if dim >= self.d {
            return Err(Error::invalid(format!("{}: dimension {dim} does not exist; allowed 0..={}", self.name, self.d - 1)));
        }
        if index as u128 >= self.capacity {
            return Err(Error::too_large(format!("{}: point {index} does not exist; allowed 0..={}", self.name, self.capacity - 1)));
        }
        Ok(())
    }

    /// Coordinate `dim` of point `index`, by random access: exactly the value `fill` stores in
    /// a float64 buffer.
    pub fn value(&self, index: u64, dim: usize) -> Result<f64> {
        self.check_point(index, dim)?;
        Ok(self.stream.value(index, dim))
    }

    /// The integer word of coordinate `dim` of point `index` (integer constructions only):
    /// exactly what `fill` stores in its integer buffer.
    pub fn word(&self, index: u64, dim: usize) -> Result<u64> {
        self.check_point(index, dim)?;
        self.stream.word(index, dim).ok_or_else(|| no_integer(self.name, "integer", None))
    }

    /// Rows start..start+n into `out` (n = out.len() / d).
    pub fn fill(&self, start: u64, out: Output) -> Result<()> {
        if out.len() % self.d != 0 {
            return Err(Error::invalid(format!("output length {} is not a multiple of d={}", out.len(), self.d)));
        }
        let n = (out.len() / self.d) as u128;
        if start as u128 + n > self.capacity {
            let hint = match self.name {
                "sobol" if self.capacity == 1 << 32 => " (32-bit words; use bits=64 for a longer sequence)",
                "halton" => " (exact digits / Owen scrambling limit)",
                _ => "",
            };
            return Err(Error::too_large(format!("{}: rows {start}..{} requested, but only {} exist{hint}", self.name, start as u128 + n, self.capacity)));
        }
        let tname = out.type_name();
        match (&out, self.stream.integer()) {
            (Output::F64(_) | Output::F32(_), _) => {}
            (_, Some(i)) if i == tname => {}
            (_, int) => {
                let mut e = no_integer(self.name, tname, int);
                if self.name == "sobol" || self.name == "gfsr" {
                    e = Error::invalid(format!("{} (bits=32 gives uint32, bits=64 uint64)", e.message()));
                }
                return Err(e);
            }
        }
        self.stream.fill(start, out)
    }
}

/// Convenience: n points (rows 0..n) of a generator as a `Vec<f64>`, row-major n x d.
pub fn points(name: &str, n: u64, d: usize, scramble: &str, seed: Option<u64>, params: &Params) -> Result<Vec<f64>> {
    let len = crate::util::limits::check_output(n, d as u64, 8)?;
    let g = Generator::new(name, d, scramble, seed, Some(n), params)?;
    // huge pages and an error (not an abort) if the system refuses
    let mut out: Vec<f64> = crate::util::alloc::zeroed(len)?;
    g.fill(0, Output::F64(&mut out))?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_catalogued_generator_builds_and_fills() {
        for info in catalogue().iter() {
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
            crate::util::parallel::with_workers(Some(1), || g.fill(0, Output::F64(&mut a))).unwrap().unwrap();
            crate::util::parallel::with_workers(Some(2), || g.fill(0, Output::F64(&mut b))).unwrap().unwrap();
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "{name} {scr}");
        }
    }

    /// A size every catalogued generator accepts in `d` dimensions.
    fn size_for(name: &str, d: usize) -> u64 {
        match name {
            "fibonacci" => 55,
            "jittered" => 8u64.pow(d as u32),
            "gfsr-set" => 64,
            _ => 64,
        }
    }

    /// Random access equals the bulk fill for every generator and randomization, at the first,
    /// interior and last rows (the last valid index of each point set; deep indices of the
    /// sequences), in f64 and in the integer output.
    #[test]
    fn value_and_word_equal_fill_everywhere() {
        for info in catalogue().iter() {
            for &scr in info.randomizations {
                for d in [1usize, 2, 3] {
                    if (info.name == "fibonacci" && d != 2) || d > info.max_dim {
                        continue;
                    }
                    let n = size_for(info.name, d);
                    let g = Generator::new(info.name, d, scr, Some(9), Some(n), &Params::new()).unwrap();
                    let deep = g.capacity().min(1 << 40) as u64;
                    let starts: Vec<u64> = if info.kind == "point set" { vec![0, n / 3, n - 5] } else { vec![0, 17, deep - 5] };
                    for start in starts {
                        let mut rows = vec![0.0; 5 * d];
                        g.fill(start, Output::F64(&mut rows)).unwrap();
                        for r in 0..5 {
                            for j in 0..d {
                                let v = g.value(start + r as u64, j).unwrap();
                                assert_eq!(v.to_bits(), rows[r * d + j].to_bits(), "{} {scr} d={d} row {}", info.name, start + r as u64);
                            }
                        }
                        if let Some(int) = info.integer {
                            let mut w32 = vec![0u32; 5 * d];
                            let mut w64 = vec![0u64; 5 * d];
                            let words: Vec<u64> = if g.fill(start, Output::U32(&mut w32)).is_ok() {
                                w32.iter().map(|&w| w as u64).collect()
                            } else {
                                g.fill(start, Output::U64(&mut w64)).unwrap();
                                w64.clone()
                            };
                            for (k, &w) in words.iter().enumerate() {
                                assert_eq!(g.word(start + (k / d) as u64, k % d).unwrap(), w, "{} {scr} {int}", info.name);
                            }
                        }
                    }
                    assert!(g.value(g.capacity().min(u64::MAX as u128) as u64, 0).is_err() || g.capacity() > u64::MAX as u128 / 2);
                    assert!(g.value(0, d).is_err());
                }
            }
        }
    }

    /// A reseeded generator equals the generator built with that seed, bit for bit.
    #[test]
    fn reseeding_equals_building_with_the_seed() {
        let mut reseedable = 0;
        for info in catalogue().iter() {
            for &scr in info.randomizations {
                let d = 2;
                let n = size_for(info.name, d);
                let g = Generator::new(info.name, d, scr, Some(1), Some(n), &Params::new()).unwrap();
                if let Some(r) = g.reseeded(77) {
                    reseedable += 1;
                    let fresh = Generator::new(info.name, d, scr, Some(77), Some(n), &Params::new()).unwrap();
                    let (mut a, mut b) = (vec![0.0; 40], vec![0.0; 40]);
                    r.fill(0, Output::F64(&mut a)).unwrap();
                    fresh.fill(0, Output::F64(&mut b)).unwrap();
                    assert_eq!(a, b, "{} {scr}", info.name);
                }
            }
        }
        assert!(reseedable >= 15, "{reseedable}");
    }

    /// The catalogue is built once: the same allocation every time.
    #[test]
    fn catalogue_is_built_once() {
        assert!(std::ptr::eq(catalogue().as_ptr(), catalogue().as_ptr()));
        for info in catalogue().iter() {
            assert!(["digital", "radical", "lattice", "pseudo-random", "stratified", "blue-noise"].contains(&info.family), "{}", info.name);
        }
        assert!(check_size("jittered", 50, 2).unwrap_err().message().contains("49"));
        assert!(check_size("jittered", 49, 2).is_ok());
        assert!(check_size("fibonacci", 56, 2).is_err());
        assert!(check_size("gfsr-set", 96, 2).is_err());
    }
}
