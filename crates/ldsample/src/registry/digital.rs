//! Catalogue entries of the base-2 digital constructions: the Sobol sequence and the
//! full-period GFSR sets, each composed with a digital randomizer.

use crate::arith::directions::PolyRow;
use crate::error::{Error, Result};
use crate::randomize::{Base2Kind, DigitalShift, Lms, NestedShuffle, NoRandomizer, Owen};
use crate::registry::params::{param, GeneratorInfo, ParamReader};
use crate::registry::stream::{OutWord, Stream};
use crate::registry::{Built, Entry, Request};
use crate::seq::gfsr_set::{self, GfsrSet, Mode};
use crate::seq::sobol::Sobol;
use crate::seq::{DigitalSequence, Scrambled};
use std::sync::Arc;

/// `seq` composed with the named base-2 randomization (LMS: `lms_seq` is the scrambled one).
fn compose<S>(seq: S, lms_seq: impl FnOnce(S) -> S, kind: Base2Kind, seed: u64) -> Arc<dyn Stream>
where
    S: DigitalSequence + 'static,
    S::Word: OutWord,
    f64: crate::util::word::FromWord<S::Word>,
    f32: crate::util::word::FromWord<S::Word>,
{
    match kind {
        Base2Kind::None => Arc::new(Scrambled::new(seq, NoRandomizer)),
        Base2Kind::DigitalShift => Arc::new(Scrambled::new(seq, DigitalShift::new(seed))),
        Base2Kind::Owen => Arc::new(Scrambled::new(seq, Owen::new(seed))),
        Base2Kind::Lms => Arc::new(Scrambled::new(lms_seq(seq), Lms::new(seed).shift())),
    }
}

/// The Sobol entry.
pub(crate) fn sobol() -> Vec<Entry> {
    vec![Entry {
        info: GeneratorInfo {
            name: "sobol",
            family: "digital",
            kind: "sequence",
            doc: "Sobol sequence, Joe-Kuo new-joe-kuo-6.21201 direction numbers, Gray-code order (equals SciPy unscrambled)",
            randomizations: &Base2Kind::NAMES,
            params: vec![
                param("bits", "32", "word size, 32 or 64"),
                param("shuffle", "false", "Burley's nested index shuffle (seeded)"),
                param("directions", "new-joe-kuo-6.21201", "a direction-number file in Joe & Kuo's format (d s a m_1..m_s rows), checked row by row"),
            ],
            integer: Some("uint32 (bits=32) or uint64 (bits=64)"),
            max_dim: crate::arith::directions::MAX_DIM,
        },
        size_rule: None,
        build: build_sobol,
    }]
}

fn build_sobol(r: &Request) -> Result<Built> {
    let shuffle = r.rd.boolean("shuffle")?.unwrap_or(false);
    let kind = Base2Kind::parse(r.scramble)?;
    let s = r.seed_or_entropy();
    let table = r.rd.string("directions")?.map(|path| crate::arith::directions::read_table(&path)).transpose()?;
    fn make<W: crate::util::word::Word + OutWord>(d: usize, kind: Base2Kind, s: u64, shuffle: bool, table: Option<&[PolyRow]>) -> Result<Built>
    where
        f64: crate::util::word::FromWord<W>,
        f32: crate::util::word::FromWord<W>,
    {
        let mut seq = match table {
            Some(rows) => Sobol::<W>::from_table(rows, d)?,
            None => Sobol::<W>::new(d)?,
        };
        if shuffle {
            seq = seq.with_shuffle(NestedShuffle::new(s));
        }
        let cap = seq.capacity();
        Ok((compose(seq, |q| q.with_lms(&Lms::new(s)), kind, s), cap))
    }
    match r.rd.int("bits")?.unwrap_or(32) {
        32 => make::<u32>(r.d, kind, s, shuffle, table.as_deref()),
        64 => make::<u64>(r.d, kind, s, shuffle, table.as_deref()),
        b => Err(Error::invalid(format!("sobol: bits must be 32 or 64; got {b}"))),
    }
}

/// The full-period GFSR set entry.
pub(crate) fn gfsr_set() -> Vec<Entry> {
    vec![Entry {
        info: GeneratorInfo {
            name: "gfsr-set",
            family: "digital",
            kind: "point set",
            doc: "full-period GFSR / Tausworthe set: all overlapping tuples over one period plus the origin, N = 2^m",
            randomizations: &["none", "digital-shift", "owen"],
            params: vec![
                param("preset", "by N: n16, n64, n256, n1024", "searched optimum for N = 16, 64, 256, 1024 (exact D*)"),
                param("poly", "from preset", "primitive polynomial of degree m as a bit mask including x^m (e.g. 19 = x^4 + x + 1)"),
                param("delay", "from preset", "GFSR column delay (bit j of U_n is a_{n + j delay})"),
                param("decimation", "none", "Tausworthe decimation s instead of a delay (bit j of U_n is a_{s n + j})"),
                param("bits", "m", "bits per coordinate (m: the 2^-m grid of the paper-era sets)"),
                param("size", "n", "the set size N = 2^m"),
            ],
            integer: Some("uint32 (top-aligned words)"),
            max_dim: 32,
        },
        size_rule: Some(check_set_size),
        build: |r| {
            let n = r.need_size()?;
            let kind = Base2Kind::parse(r.scramble)?;
            let set = build_set(&r.rd, n, r.d)?;
            let seed = if kind == Base2Kind::None { 0 } else { r.seed_or_entropy() };
            Ok((compose(set, |s| s, kind, seed), n as u128))
        },
    }]
}

/// The sizes a full-period set has: N = 2^m, m >= 2.
fn check_set_size(n: u64, _d: usize) -> Result<()> {
    if n.is_power_of_two() && n >= 4 {
        Ok(())
    } else {
        Err(Error::invalid(format!("gfsr-set: N must be a power of two >= 4 (N = 2^m); got {n}")))
    }
}

fn build_set(rd: &ParamReader, n: u64, d: usize) -> Result<GfsrSet> {
    check_set_size(n, d)?;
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
            if rd.has("delay") || rd.has("decimation") {
                return Err(Error::invalid("gfsr-set: delay and decimation need poly"));
            }
            let names: Vec<&str> = gfsr_set::PRESETS.iter().map(|p| p.name).collect();
            let pr = match preset {
                Some(name) => gfsr_set::PRESETS
                    .iter()
                    .find(|p| p.name == name)
                    .ok_or_else(|| Error::unknown(format!("gfsr-set: unknown preset '{name}'; allowed: {}", names.join(", "))))?,
                None => gfsr_set::PRESETS.iter().find(|p| p.m == m).ok_or_else(|| {
                    let how = if m <= 14 { format!(", or find them with `ldsample search gfsr -n {n}`") } else { String::new() };
                    Error::invalid(format!("gfsr-set: no shipped preset for N = {n} (presets: N = 16, 64, 256, 1024); give poly and delay{how}"))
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

