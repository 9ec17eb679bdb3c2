//! The pixel-sampler interface: the spp samples of pixel (x, y) in every dimension. The
//! renderer and the per-pixel discrepancy reach samples only through it. Every generator is
//! built once, before the pixel loop; a pixel then costs only new keys or a lookup. The
//! strategies (see [`Strategy`]):
//! - `same`: one pattern in every pixel (the paper's likely protocol, with its artifacts);
//! - `shift`: the pattern plus a per-pixel Cranley-Patterson shift from a hash of the pixel;
//! - `scramble` (alias `seed`): a per-pixel seed for the generator's randomization. 32-bit
//!   digital constructions (Sobol, GFSR sets) under Owen or a digital shift scramble one shared
//!   pattern of words with the pixel's keys; other generators are reseeded from the one built
//!   before the loop (new keys only). Both are bit-identical to building the generator with the
//!   pixel's seed (tested). Only randomizations that change the construction itself (LMS, the
//!   index shuffle, N-rooks' permutations) still build per pixel;
//! - `global`: one sequence over the whole image plane (handled by the renderer);
//! - `stream`: pixel p takes rows p spp .. (p + 1) spp of one sequence (how a pseudo-random
//!   generator such as the paper's rand() is naturally used);
//! - `table`: the paper's lookup tables (its section 5.2): K patterns precomputed once and
//!   shared read-only, each pixel using pattern hash(pixel) mod K, optionally XOR-scrambled per
//!   pixel on top. K = 1 repeats one pattern everywhere (the artifacts the paper warns of).

use crate::error::{Error, Result};
use crate::pixel::strategy::{pixel_seed, Strategy};
use crate::randomize::cranley_patterson::toroidal_shift;
use crate::randomize::{self, Base2Kind, DigitalRandomizer, DigitalShift, Owen};
use crate::registry::{catalogue, Generator, Output, Params, Value};
use crate::util::hash::{hash2, hash3, purpose, u64_to_unit_f64};
use std::sync::Arc;

/// What a sampler is built from.
#[derive(Debug, Clone)]
pub struct SamplerSpec {
    /// The generator's registry name.
    pub name: String,
    /// Its randomization.
    pub scramble: String,
    /// The seed of the whole image.
    pub seed: u64,
    /// Samples per pixel.
    pub spp: usize,
    /// Dimensions per sample.
    pub dims: usize,
    /// How pixels get their samples.
    pub strategy: Strategy,
    /// The generator's named parameters.
    pub params: Params,
    /// Table strategy: the number of patterns K.
    pub tables: usize,
    /// Table strategy: whether pixels XOR-scramble their pattern.
    pub table_xor: bool,
}

/// How a `scramble` pixel gets its samples, decided once.
#[derive(Debug, Clone)]
enum PerPixel {
    /// Unscrambled 32-bit words of one pattern, randomized per pixel.
    Words(Vec<u32>, Base2Kind),
    /// The generator built once, reseeded per pixel.
    Reseed(Generator),
    /// A full build per pixel (the randomization changes the construction).
    Build,
}

/// A sampler for every pixel of one image; shared read-only by the render threads.
#[derive(Debug)]
///
/// # Example
/// ```
/// use ldsample::pixel::{PixelSampler, SamplerSpec, Strategy};
/// use ldsample::Params;
/// let spec = SamplerSpec { name: "sobol".into(), scramble: "owen".into(), seed: 1, spp: 4, dims: 2,
///                          strategy: Strategy::Scramble, params: Params::new(), tables: 16, table_xor: false };
/// let s = PixelSampler::new(spec, 64).unwrap();
/// let mut px = vec![0.0; 4 * 2];
/// s.samples(10, 20, &mut px).unwrap(); // pixel (10, 20): its own Owen scramble
/// ```
pub struct PixelSampler {
    spec: SamplerSpec,
    width: usize,
    /// same / shift: the spp x dims pattern
    pattern: Vec<f64>,
    /// scramble: how a pixel is randomized
    per_pixel: Option<PerPixel>,
    /// stream: the one generator all pixels draw consecutive blocks from
    stream: Option<Generator>,
    /// table: K patterns of spp x dims values, shared read-only
    table: Arc<Vec<f64>>,
}

impl PixelSampler {
    /// A sampler for images `width` pixels wide (one pixel's worth of rows for `stream`).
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
        let mut s = PixelSampler { spec, width, pattern: Vec::new(), per_pixel: None, stream: None, table: Default::default() };
        let sp = &s.spec;
        match sp.strategy {
            Strategy::Same | Strategy::Shift => {
                let g = Generator::new(&sp.name, sp.dims, &sp.scramble, Some(sp.seed), Some(n), &sp.params)?;
                let mut p = vec![0.0; sp.spp * sp.dims];
                g.fill(0, Output::F64(&mut p))?;
                s.pattern = p;
            }
            Strategy::Scramble => {
                // built once: validates the parameters with a clear error, and is the template
                let g = Generator::new(&sp.name, sp.dims, &sp.scramble, Some(sp.seed), Some(n), &sp.params)?;
                let kind = Base2Kind::parse(&sp.scramble).ok();
                let words32 = match sp.name.as_str() {
                    "sobol" => sp.params.iter().all(|(k, v)| k == "bits" && *v == Value::Int(32)),
                    "gfsr-set" => true,
                    _ => false,
                };
                s.per_pixel = Some(match kind {
                    Some(k @ (Base2Kind::Owen | Base2Kind::DigitalShift)) if words32 => {
                        let plain = Generator::new(&sp.name, sp.dims, "none", Some(sp.seed), Some(n), &sp.params)?;
                        let mut w = vec![0u32; sp.spp * sp.dims];
                        plain.fill(0, Output::U32(&mut w))?;
                        PerPixel::Words(w, k)
                    }
                    _ => match g.reseeded(sp.seed) {
                        Some(_) => PerPixel::Reseed(g),
                        None => PerPixel::Build,
                    },
                });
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
                let len = crate::util::limits::check_output(k as u64 * n, sp.dims as u64, 8)?;
                let seq = catalogue().iter().any(|g| g.name == sp.name && g.kind == "sequence");
                let mut t: Vec<f64> = crate::util::alloc::zeroed(len)?;
                if sp.scramble == "none" && seq {
                    // consecutive blocks of one sequence
                    let g = Generator::new(&sp.name, sp.dims, "none", Some(sp.seed), Some(k as u64 * n), &sp.params)?;
                    g.fill(0, Output::F64(&mut t))?;
                } else {
                    let template = Generator::new(&sp.name, sp.dims, &sp.scramble, Some(sp.seed), Some(n), &sp.params)?;
                    for (i, chunk) in t.chunks_mut(sp.spp * sp.dims).enumerate() {
                        let seed = hash2(sp.seed, i as u64);
                        match template.reseeded(seed) {
                            Some(g) => g.fill(0, Output::F64(chunk))?,
                            None => Generator::new(&sp.name, sp.dims, &sp.scramble, Some(seed), Some(n), &sp.params)?.fill(0, Output::F64(chunk))?,
                        }
                    }
                }
                s.table = Arc::new(t);
            }
            Strategy::Global => unreachable!("refused above"),
        }
        Ok(s)
    }

    /// What the sampler was built from.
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
                let key = |j: usize| u64_to_unit_f64(hash3(sp.seed, purpose::PIXEL_SHIFT, p * d as u64 + j as u64));
                let shift: &[f64] = if d <= 16 {
                    for (j, s) in shift[..d].iter_mut().enumerate() {
                        *s = key(j);
                    }
                    &shift[..d]
                } else {
                    sh = (0..d).map(key).collect();
                    &sh
                };
                for (k, o) in out.iter_mut().enumerate() {
                    *o = toroidal_shift(self.pattern[k], shift[k % d]);
                }
            }
            Strategy::Scramble => {
                let seed = pixel_seed(sp.seed, p);
                match self.per_pixel.as_ref().expect("built with the scramble strategy") {
                    PerPixel::Words(w, Base2Kind::Owen) => scramble_words(&Owen::new(seed), w, d, out),
                    PerPixel::Words(w, _) => scramble_words(&DigitalShift::new(seed), w, d, out),
                    PerPixel::Reseed(g) => g.reseeded(seed).expect("reseedable, checked at construction").fill(0, Output::F64(out))?,
                    PerPixel::Build => {
                        let g = Generator::new(&sp.name, d, &sp.scramble, Some(seed), Some(sp.spp as u64), &sp.params)?;
                        g.fill(0, Output::F64(out))?;
                    }
                }
            }
            Strategy::Table => {
                let k = (hash3(sp.seed, purpose::TABLE, p) % sp.tables as u64) as usize;
                let len = sp.spp * d;
                let pat = &self.table[k * len..(k + 1) * len];
                if sp.table_xor {
                    // a digital shift of the pattern's 32-bit words, keyed per pixel and dimension
                    let keys: Vec<u64> = (0..d).map(|j| hash3(sp.seed, purpose::TABLE_XOR, p * d as u64 + j as u64)).collect();
                    for (i, (o, &x)) in out.iter_mut().zip(pat).enumerate() {
                        let w = (x * 4_294_967_296.0) as u32;
                        *o = DigitalShift::apply_keyed(w, keys[i % d]) as f64 * (1.0 / 4_294_967_296.0);
                    }
                } else {
                    out.copy_from_slice(pat);
                }
            }
            Strategy::Stream => self.stream.as_ref().expect("built with the stream strategy").fill(p * sp.spp as u64, Output::F64(out))?,
            Strategy::Global => unreachable!("refused at construction"),
        }
        Ok(())
    }
}

/// One pixel's pattern of words randomized by `rand` into doubles (the bulk kernel of every
/// digital randomizer).
fn scramble_words<R: DigitalRandomizer>(rand: &R, words: &[u32], d: usize, out: &mut [f64]) {
    let dim_keys: Vec<u32> = (0..d).map(|j| rand.key(j) as u32).collect();
    let keys: Vec<u32> = (0..words.len()).map(|k| dim_keys[k % d]).collect();
    randomize::store::<R, u32, f64>(words, &keys, out);
}
