//! The catalogue entry of the Lewis-Payne GFSR stream, and its stream adapter (integer words,
//! optionally served from a lookup table).

use crate::error::{Error, Result};
use crate::registry::entropy_seed;
use crate::registry::params::{param, GeneratorInfo};
use crate::registry::stream::{OutWord, Output, Stream};
use crate::registry::{Built, Entry, Request, MAX_FREE_DIM};
use crate::seq::gfsr::{check_trinomial, Gfsr, GfsrPoints, Init, PRESETS};
use crate::util::word::FromWord;
use std::sync::Arc;

/// The gfsr entry.
pub(crate) fn entries() -> Vec<Entry> {
    vec![Entry {
        info: GeneratorInfo {
            name: "gfsr",
            family: "pseudo-random",
            kind: "sequence",
            doc: "Lewis-Payne GFSR u_i = u_{i-p+q} xor u_{i-p} (primitive trinomial checked), points are non-overlapping d-tuples",
            randomizations: &["none"],
            params: vec![
                param("preset", "m521", "trinomial: lewis-payne (98,27), r250 (250,103), m521 (521,32), m607 (607,273), m1279 (1279,418)"),
                param("p", "from preset", "degree of x^p + x^q + 1 (give with q)"),
                param("q", "from preset", "middle exponent of x^p + x^q + 1"),
                param("bits", "32", "word size L, 32 or 64"),
                param("init", "lewis-payne", "lewis-payne, fushimi-tezuka (k-distributed; equal to lewis-payne for every preset, whose classic offsets are already maximally distributed) or seeded (p words from PCG64)"),
                param("delay", "100 p", "column delay of the Lewis-Payne / Fushimi-Tezuka initialisation"),
                param("discard", "5000 p", "outputs skipped after initialisation (a jump, not a loop)"),
                param("k", "p / resolution", "fushimi-tezuka: words equidistributed together"),
                param("resolution", "min(bits, p)", "fushimi-tezuka: bits of each word covered by the k-distribution"),
                param("table", "none", "lookup-table mode: precompute this many rows and serve them from memory"),
            ],
            integer: Some("uint32 (bits=32) or uint64 (bits=64)"),
            max_dim: MAX_FREE_DIM,
        },
        size_rule: None,
        build: build_gfsr,
    }]
}

impl<W: OutWord> Stream for GfsrPoints<W>
where
    f64: FromWord<W>,
    f32: FromWord<W>,
{
    fn fill(&self, start: u64, out: Output) -> Result<()> {
        match out {
            Output::F64(b) => GfsrPoints::fill(self, start, b),
            Output::F32(b) => GfsrPoints::fill(self, start, b),
            other => match W::slot(other) {
                Ok(b) => GfsrPoints::fill(self, start, b),
                Err(o) => return Err(crate::registry::stream::no_integer("gfsr", o.type_name(), Some(W::NAME))),
            },
        }
        Ok(())
    }
    fn value(&self, index: u64, dim: usize) -> f64 {
        f64::from_word(self.word(index, dim))
    }
    fn word(&self, index: u64, dim: usize) -> Option<u64> {
        Some(GfsrPoints::word(self, index, dim).to_u64())
    }
    fn integer(&self) -> Option<&'static str> {
        Some(W::NAME)
    }
    fn k_distribution(&self, v: usize) -> Option<Option<usize>> {
        Some(self.generator().k_distribution(v))
    }
}

fn build_gfsr(r: &Request) -> Result<Built> {
    let (rd, d, seed) = (&r.rd, r.d, r.seed);
    let (p, q) = match (rd.uint("p")?, rd.uint("q")?, rd.string("preset")?) {
        (Some(p), Some(q), None) => (p as usize, q as usize),
        (None, None, preset) => {
            let name = preset.unwrap_or_else(|| "m521".into());
            let (_, p, q, _) = PRESETS.iter().find(|x| x.0 == name).ok_or_else(|| {
                Error::unknown(format!(
                    "gfsr: unknown preset '{name}'; allowed: {}",
                    PRESETS.iter().map(|x| x.0).collect::<Vec<_>>().join(", ")
                ))
            })?;
            (*p, *q)
        }
        (Some(_), Some(_), Some(_)) => return Err(Error::invalid("gfsr: give either preset or p and q, not both")),
        _ => return Err(Error::invalid("gfsr: p and q go together (the trinomial x^p + x^q + 1)")),
    };
    check_trinomial(p, q)?;
    let bits = match rd.int("bits")?.unwrap_or(32) {
        b @ (32 | 64) => b as usize,
        b => return Err(Error::invalid(format!("gfsr: bits must be 32 or 64; got {b}"))),
    };
    let delay = rd.uint("delay")?.unwrap_or(100 * p as u64);
    let discard = rd.uint("discard")?.unwrap_or(5000 * p as u64);
    let init_name = rd.string("init")?.unwrap_or_else(|| "lewis-payne".into());
    if init_name != "fushimi-tezuka" && (rd.has("k") || rd.has("resolution")) {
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
            if rd.has("delay") || rd.has("discard") {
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
        crate::util::limits::check_output(t, d as u64, bits as u64 / 8)?;
    }
    let cap = table.map_or(u64::MAX as u128, |t| t as u128);
    Ok(if bits == 32 {
        (Arc::new(GfsrPoints::new(Gfsr::<u32>::new(p, q, &init, seed)?, d, table)) as Arc<dyn Stream>, cap)
    } else {
        (Arc::new(GfsrPoints::new(Gfsr::<u64>::new(p, q, &init, seed)?, d, table)) as Arc<dyn Stream>, cap)
    })
}
