//! The pixel-sampler interface: the k-th sample of pixel (x, y) in every dimension. The
//! renderer reaches samples only through it, so later strategies (lookup tables, blue-noise
//! orderings) plug in here. Strategies for spreading one generator over many pixels:
//! - `same`: one pattern in every pixel (the paper's likely protocol, with its artifacts);
//! - `shift`: the pattern plus a per-pixel Cranley-Patterson shift from a hash of the pixel;
//! - `scramble`: a per-pixel seed for the generator's randomization (Owen, digit permutation...);
//!   base-2 Sobol takes a fast path that scrambles one shared pattern with the pixel's keys,
//!   bit-identical to building the generator with that seed;
//! - `global`: one sequence over the whole image plane (handled by the renderer);
//! - `stream`: pixel p takes rows p spp .. (p + 1) spp of one sequence (how a pseudo-random
//!   generator such as the paper's rand() is naturally used);
//! - `table`: the paper's lookup tables (its section 5.2): K patterns precomputed once and
//!   shared read-only, each pixel using pattern hash(pixel) mod K, optionally XOR-scrambled per
//!   pixel on top. K = 1 repeats one pattern everywhere (the artifacts the paper warns of).

use crate::error::{Error, Result};
use crate::generator::{Generator, Output, Params, Value};
use crate::rng::{hash3, u64_to_unit_f64};
use crate::scramble::Base2Kind;

const PURPOSE_PIXEL_SHIFT: u64 = 0x5053_4846;
const PURPOSE_TABLE: u64 = 0x5441_424c;
const PURPOSE_TABLE_XOR: u64 = 0x5441_4258;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    Same,
    Shift,
    Scramble,
    Global,
    Stream,
    Table,
}

impl Strategy {
    pub const NAMES: [&'static str; 6] = ["same", "shift", "scramble", "global", "stream", "table"];
    pub fn parse(s: &str) -> Result<Self> {
        Ok(match s {
            "same" => Strategy::Same,
            "shift" => Strategy::Shift,
            "scramble" => Strategy::Scramble,
            "global" => Strategy::Global,
            "stream" => Strategy::Stream,
            "table" => Strategy::Table,
            _ => return Err(Error::unknown(format!("unknown pixel-sampler strategy '{s}'; allowed: {}", Self::NAMES.join(", ")))),
        })
    }
}

/// What a sampler is built from.
#[derive(Debug, Clone)]
pub struct SamplerSpec {
    pub name: String,
    pub scramble: String,
    pub seed: u64,
    pub spp: usize,
    pub dims: usize,
    pub strategy: Strategy,
    pub params: Params,
    /// table strategy: number of patterns K, and whether pixels XOR-scramble their pattern
    pub tables: usize,
    pub table_xor: bool,
}

pub struct PixelSampler {
    spec: SamplerSpec,
    width: usize,
    /// same / shift: the spp x dims pattern
    pattern: Vec<f64>,
    /// scramble fast path: unscrambled Sobol words and the randomization
    words: Option<(Vec<u32>, Base2Kind)>,
    /// stream: the one generator all pixels draw consecutive blocks from
    stream: Option<Generator>,
    /// table: K patterns of spp x dims values, shared read-only
    table: std::sync::Arc<Vec<f64>>,
}

impl PixelSampler {
    pub fn new(spec: SamplerSpec, width: usize) -> Result<Self> {
        Self::with_pixels(spec, width, 1)
    }

    /// `pixels`: how many pixels will draw (the stream strategy needs pixels * spp rows).
    pub fn with_pixels(spec: SamplerSpec, width: usize, pixels: usize) -> Result<Self> {
        if spec.spp == 0 {
            return Err(Error::invalid("spp must be >= 1"));
        }
        if spec.strategy == Strategy::Global {
            return Err(Error::invalid("the global strategy is one sequence over the image; the renderer handles it"));
        }
        let n = spec.spp as u64;
        let mut s = PixelSampler { spec, width, pattern: Vec::new(), words: None, stream: None, table: Default::default() };
        let sp = &s.spec;
        match sp.strategy {
            Strategy::Same | Strategy::Shift => {
                let g = Generator::new(&sp.name, sp.dims, &sp.scramble, Some(sp.seed), Some(n), &sp.params)?;
                let mut p = vec![0.0; sp.spp * sp.dims];
                g.fill(0, Output::F64(&mut p))?;
                s.pattern = p;
            }
            Strategy::Scramble => {
                // validates the parameters once, with a clear error
                Generator::new(&sp.name, sp.dims, &sp.scramble, Some(sp.seed), Some(n), &sp.params)?;
                let plain_sobol = sp.name == "sobol" && sp.params.iter().all(|(k, v)| k == "bits" && *v == Value::Int(32));
                let kind = Base2Kind::parse(&sp.scramble).ok();
                if plain_sobol && matches!(kind, Some(Base2Kind::Owen) | Some(Base2Kind::DigitalShift)) {
                    let g = Generator::new("sobol", sp.dims, "none", None, None, &Params::new())?;
                    let mut w = vec![0u32; sp.spp * sp.dims];
                    g.fill(0, Output::U32(&mut w))?;
                    s.words = Some((w, kind.unwrap()));
                }
            }
            Strategy::Stream => {
                let rows = n as u128 * pixels.max(1) as u128;
                let g = Generator::new(&sp.name, sp.dims, &sp.scramble, Some(sp.seed), Some(rows.min(u64::MAX as u128) as u64), &sp.params)?;
                if g.capacity() < rows {
                    return Err(Error::too_large(format!(
                        "{}: the stream strategy needs {rows} rows but the generator has {}; use same, shift or scramble",
                        sp.name,
                        g.capacity()
                    )));
                }
                s.stream = Some(g);
            }
            Strategy::Table => {
                let k = sp.tables;
                if !(1..=1 << 20).contains(&k) {
                    return Err(Error::invalid(format!("table strategy: tables (K) must be in 1..=2^20; got {k}")));
                }
                let len = crate::limits::check_output(k as u64 * n, sp.dims as u64, 8)?;
                let seq = crate::generator::catalogue().iter().any(|g| g.name == sp.name && g.kind == "sequence");
                let mut t = vec![0.0; len];
                if sp.scramble == "none" && seq {
                    // consecutive blocks of one sequence
                    let g = Generator::new(&sp.name, sp.dims, "none", Some(sp.seed), Some(k as u64 * n), &sp.params)?;
                    g.fill(0, Output::F64(&mut t))?;
                } else {
                    for (i, chunk) in t.chunks_mut(sp.spp * sp.dims).enumerate() {
                        let g = Generator::new(&sp.name, sp.dims, &sp.scramble, Some(crate::rng::hash2(sp.seed, i as u64)), Some(n), &sp.params)?;
                        g.fill(0, Output::F64(chunk))?;
                    }
                }
                s.table = std::sync::Arc::new(t);
            }
            Strategy::Global => unreachable!(),
        }
        Ok(s)
    }

    pub fn spec(&self) -> &SamplerSpec {
        &self.spec
    }

    /// Stream strategy: the samples of every pixel of row y at once (one seek per row rather
    /// than per pixel), width x spp x dims values.
    pub fn stream_row(&self, y: usize, out: &mut [f64]) -> Result<bool> {
        match (&self.stream, self.spec.strategy) {
            (Some(g), Strategy::Stream) => {
                g.fill((y * self.width) as u64 * self.spec.spp as u64, Output::F64(out))?;
                Ok(true)
            }
            _ => Ok(false),
        }
    }

    /// The spp x dims samples of pixel (x, y), each in [0, 1).
    pub fn samples(&self, x: usize, y: usize, out: &mut [f64]) -> Result<()> {
        let sp = &self.spec;
        let d = sp.dims;
        let p = (y * self.width + x) as u64;
        match sp.strategy {
            Strategy::Same => out.copy_from_slice(&self.pattern),
            Strategy::Shift => {
                let mut shift = [0.0f64; 16];
                let sh: Vec<f64>;
                let shift: &[f64] = if d <= 16 {
                    for (j, s) in shift[..d].iter_mut().enumerate() {
                        *s = u64_to_unit_f64(hash3(sp.seed, PURPOSE_PIXEL_SHIFT, p * d as u64 + j as u64));
                    }
                    &shift[..d]
                } else {
                    sh = (0..d).map(|j| u64_to_unit_f64(hash3(sp.seed, PURPOSE_PIXEL_SHIFT, p * d as u64 + j as u64))).collect();
                    &sh
                };
                for (k, o) in out.iter_mut().enumerate() {
                    *o = crate::halton::toroidal_shift(self.pattern[k], shift[k % d]);
                }
            }
            Strategy::Scramble => {
                let seed = crate::pixel::pixel_seed(sp.seed, p);
                match &self.words {
                    Some((w, kind)) => {
                        // the pixel's keys repeated over the rows, then Sobol's own SIMD pass
                        let purpose = if *kind == Base2Kind::Owen { crate::scramble::PURPOSE_OWEN } else { crate::scramble::PURPOSE_SHIFT };
                        let dim_keys: Vec<u32> = (0..d).map(|j| hash3(seed, purpose, j as u64) as u32).collect();
                        let keys: Vec<u32> = (0..w.len()).map(|k| dim_keys[k % d]).collect();
                        crate::sobol::scramble_store::<u32, f64>(*kind, w, &keys, out);
                    }
                    None => {
                        let g = Generator::new(&sp.name, d, &sp.scramble, Some(seed), Some(sp.spp as u64), &sp.params)?;
                        g.fill(0, Output::F64(out))?;
                    }
                }
            }
            Strategy::Table => {
                let k = (hash3(sp.seed, PURPOSE_TABLE, p) % sp.tables as u64) as usize;
                let len = sp.spp * d;
                let pat = &self.table[k * len..(k + 1) * len];
                if sp.table_xor {
                    let keys: Vec<u32> = (0..d).map(|j| hash3(sp.seed, PURPOSE_TABLE_XOR, p * d as u64 + j as u64) as u32).collect();
                    for (i, (o, &x)) in out.iter_mut().zip(pat).enumerate() {
                        let w = (x * 4_294_967_296.0) as u32;
                        *o = (w ^ keys[i % d]) as f64 * (1.0 / 4_294_967_296.0);
                    }
                } else {
                    out.copy_from_slice(pat);
                }
            }
            Strategy::Stream => self.stream.as_ref().expect("built with the stream strategy").fill(p * sp.spp as u64, Output::F64(out))?,
            Strategy::Global => unreachable!(),
        }
        Ok(())
    }
}
