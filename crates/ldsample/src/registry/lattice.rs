//! Catalogue entries of the rank-1 lattices: good lattice points (given or searched), the
//! Fibonacci lattice and the extensible lattice sequence, each optionally Cranley-Patterson
//! shifted.

use crate::error::{Error, Result};
use crate::randomize::CranleyPatterson;
use crate::registry::params::{param, GeneratorInfo, ParamReader};
use crate::registry::stream::Unit;
use crate::registry::{Entry, Request};
use crate::search::lattice::{cached_vector, Criterion};
use crate::seq::lattice::{check_vector, fibonacci_generator, korobov_vector, kuo_vector, Lattice, LatticeSequence, KUO_BITS};
use std::sync::Arc;

const SHIFTS: &[&str] = &["none", "cranley-patterson"];

fn shift(r: &Request) -> Option<CranleyPatterson> {
    (r.scramble == "cranley-patterson").then(|| CranleyPatterson::new(r.seed_or_entropy(), r.d))
}

fn reseed_lattice(l: &Lattice, seed: u64) -> Lattice {
    l.with_shift(Some(CranleyPatterson::new(seed, l.vector().len())))
}

fn reseed_sequence(l: &LatticeSequence, seed: u64) -> LatticeSequence {
    l.with_shift(Some(CranleyPatterson::new(seed, l.dims())))
}

fn unit_lattice(l: Lattice, shifted: bool) -> Arc<Unit<Lattice>> {
    Arc::new(Unit { seq: l, reseed: if shifted { Some(reseed_lattice) } else { None } })
}

/// The lattice, Fibonacci and lattice-sequence entries.
pub(crate) fn entries() -> Vec<Entry> {
    vec![
        Entry {
            info: GeneratorInfo {
                name: "lattice",
                family: "lattice",
                kind: "point set",
                doc: "rank-1 lattice ({n z_1/N}, ..., {n z_d/N}): good lattice points by search, Korobov or CBC vectors",
                randomizations: SHIFTS,
                params: vec![
                    param("g", "searched", "2D generator: z = (1, g)"),
                    param("z", "searched", "the generating vector (list of d integers coprime to N)"),
                    param("a", "searched", "Korobov multiplier: z = (1, a, a^2, ...) mod N"),
                    param("criterion", "p2", "search criterion: zaremba, p2, distance, star (2D); p2 in higher d"),
                    param("method", "korobov if N^2 d <= 4e8, else cbc", "search in d > 2 dimensions: korobov or cbc"),
                    param("size", "n", "the set size N"),
                ],
                integer: None,
                max_dim: 4096,
            },
            size_rule: None,
            build: |r| {
                let n = r.need_size()?;
                let z = lattice_vector(&r.rd, n, r.d)?;
                let s = shift(r);
                let shifted = s.is_some();
                Ok((unit_lattice(Lattice::new(n, z, s)?, shifted), n as u128))
            },
        },
        Entry {
            info: GeneratorInfo {
                name: "fibonacci",
                family: "lattice",
                kind: "point set",
                doc: "Fibonacci lattice (n/F_k, {n F_{k-1}/F_k}); N must be a Fibonacci number",
                randomizations: SHIFTS,
                params: vec![param("size", "n", "the set size N = F_k")],
                integer: None,
                max_dim: 2,
            },
            size_rule: Some(|n, _| crate::seq::lattice::fibonacci_generator(n).map(|_| ())),
            build: |r| {
                let n = r.need_size()?;
                if r.d != 2 {
                    return Err(Error::invalid(format!("fibonacci: the Fibonacci lattice is 2D; got d={}", r.d)));
                }
                let z = vec![1, fibonacci_generator(n)?];
                let s = shift(r);
                let shifted = s.is_some();
                Ok((unit_lattice(Lattice::new(n, z, s)?, shifted), n as u128))
            },
        },
        Entry {
            info: GeneratorInfo {
                name: "lattice-sequence",
                family: "lattice",
                kind: "sequence",
                doc: "extensible rank-1 lattice sequence {phi_2(i) z}; default z: Kuo's lattice-33002-1024-1048576.9125 (as QMCPy)",
                randomizations: SHIFTS,
                params: vec![param("z", "Kuo's vector", "generating vector (odd integers below 2^bits)"), param("bits", "20", "index bits: the sequence has 2^bits points")],
                integer: None,
                max_dim: 9125,
            },
            size_rule: None,
            build: build_sequence,
        },
    ]
}

fn build_sequence(r: &Request) -> Result<crate::registry::Built> {
    let d = r.d;
    let bits = match r.rd.int("bits")? {
        None => KUO_BITS,
        Some(b) if (1..=52).contains(&b) => b as u32,
        Some(b) => return Err(Error::invalid(format!("lattice-sequence: bits must be in 1..=52; got {b}"))),
    };
    let z: Vec<u64> = match r.rd.int_list("z")? {
        Some(z) => {
            if z.len() != d {
                return Err(Error::invalid(format!("lattice-sequence: z has {} components but d = {d}", z.len())));
            }
            z.iter().map(|&v| u64::try_from(v).map_err(|_| Error::invalid(format!("lattice-sequence: z components must be positive; got {v}")))).collect::<Result<_>>()?
        }
        None => {
            if bits != KUO_BITS {
                return Err(Error::invalid(format!("lattice-sequence: the shipped vector is for bits = {KUO_BITS}; give z for other bits")));
            }
            kuo_vector()[..d].to_vec()
        }
    };
    let s = shift(r);
    let shifted = s.is_some();
    let g = LatticeSequence::new(z, bits, s)?;
    let c = 1u128 << bits;
    Ok((Arc::new(Unit { seq: g, reseed: if shifted { Some(reseed_sequence) } else { None } }), c))
}

fn lattice_vector(rd: &ParamReader<'_>, n: u64, d: usize) -> Result<Vec<u64>> {
    let given = ["g", "z", "a"].iter().filter(|k| rd.has(k)).count();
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
        check_vector(n, &[a])?;
        return Ok(korobov_vector(n, a, d));
    }
    if n == 1 {
        return Ok(vec![0; d]);
    }
    let criterion = Criterion::parse(rd.string("criterion")?.as_deref().unwrap_or("p2"))?;
    // in 2D the default is the exhaustive search by `criterion`; in d > 2 Korobov while its
    // O(N^2 d) cost is small, else CBC
    let method = rd.string("method")?.unwrap_or_else(|| {
        if d <= 2 || (n as f64) * (n as f64) * (d as f64) <= 4e8 {
            "korobov".into()
        } else {
            "cbc".into()
        }
    });
    if d == 1 {
        return Ok(vec![1]);
    }
    cached_vector(n, d, criterion, &method)
}
