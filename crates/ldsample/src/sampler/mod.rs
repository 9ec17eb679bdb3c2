//! Per-sample samplers for renderers: small immutable values that answer any (pixel, sample
//! index, dimension) directly, with no state from earlier samples, so a render split across
//! threads, tiles or machines gives the same image (pbrt-v4's `Sampler` and OpenQMC's
//! pass-by-value sampler are the models).
//!
//! # Dimensions
//! Dimensions come in consecutive pairs for 2D decisions: (0, 1) is the position inside the
//! pixel, then (2, 3) the lens, (4, 5) the first bounce's light sample, and so on; a renderer
//! that wants named, decorrelated streams instead calls [`Pixel::domain`] with a key (OpenQMC's
//! `newDomain`), which gives the same pixel under an independent randomization.
//!
//! ```
//! use ldsample::sampler::Sampler;
//! let s = Sampler::new("zsobol", 7, &ldsample::Params::new()).unwrap(); // 16 spp, 1024x1024
//! let mut sum = 0.0;
//! for index in 0..16 {
//!     let px = s.pixel(3, 5);
//!     let [u, v] = px.get2(index, 0); // position inside pixel (3, 5)
//!     let mut dim = 2;
//!     for bounce in 0..4 {
//!         let light = px.domain(bounce).get2(index, 0); // one named domain per bounce
//!         let [a, b] = px.get2(index, dim); // or consecutive pairs
//!         dim += 2;
//!         sum += (u * v + light[0] * a * b) as f64;
//!     }
//! }
//! assert!(sum > 0.0);
//! ```
//!
//! # Output
//! Every sampler computes 0.32 fixed-point words ([`Pixel::get_u32`]); [`Pixel::get`] gives
//! their top 24 bits as an f32 (rounded toward zero: never 1.0) and [`Pixel::get_f64`] the
//! whole word / 2^32.
//!
//! # The samplers ([`names`])
//! `independent`, `stratified`, `halton`, `sobol` (global), `padded-sobol`, `zsobol`, `pmj02`,
//! `pmj02bn`, `lattice`, `gfsr` (the paper's stream mode) and `table` (its lookup tables).

pub mod bluenoise;
mod catalogue;
pub mod digits;
pub mod global_sobol;
pub mod halton;
pub mod lattice;
pub mod padded;
pub mod pmj;
pub mod stratified;
pub mod table;
pub mod zsobol;
mod fill;

pub use catalogue::{names, SamplerInfo, PARAMS, SAMPLERS};
pub use fill::SampleOut;
use catalogue::Config;

use crate::error::{Error, Result};
use crate::randomize::RadicalKind;
use crate::registry::Params;
use crate::util::hash::{hash3, mix64};
use crate::util::pcg::Pcg64;
use digits::{to_f32, to_f64, Scramble};
use std::sync::Arc;

/// Key purposes of the samplers (never change one: they pin every seeded output).
mod purpose {
    pub const PIXEL: u64 = 0x5341_4d50_4958;
    pub const DOMAIN: u64 = 0x444f_4d41_494e;
    pub const GLOBAL_DIM: u64 = 0x474c_4f42;
}

#[derive(Debug, Clone)]
enum Kind {
    Independent,
    Stratified(stratified::Stratified),
    Halton(Arc<halton::HaltonSampler>),
    Sobol(Arc<global_sobol::GlobalSobol>),
    Padded,
    PaddedBn(&'static [u64]),
    ZSobol(Arc<zsobol::ZSobol>),
    Pmj(&'static pmj::Tables),
    Lattice(Arc<[u32]>),
    Gfsr(Arc<table::Stream>),
    Table(Arc<table::Table>),
}

/// A sampler: an immutable value, cheap to clone and share between threads.
///
/// ```
/// use ldsample::{sampler::Sampler, Params, Value};
/// let mut p = Params::new();
/// p.insert("spp".into(), Value::Int(4));
/// let s = Sampler::new("pmj02", 1, &p).unwrap();
/// let v = s.pixel(10, 20).get(3, 1); // sample 3, dimension 1 of pixel (10, 20)
/// assert!((0.0..1.0).contains(&v));
/// ```
#[derive(Debug, Clone)]
pub struct Sampler {
    info: &'static SamplerInfo,
    seed: u64,
    spp: u32,
    width: u32,
    height: u32,
    dims: usize,
    scramble: Scramble,
    cranley_patterson: bool,
    /// hash2(seed, PIXEL): a pixel's key is one mix of it with the pixel
    seed_key: u64,
    kind: Kind,
}

impl Sampler {
    /// The sampler `name` of [`names`] under `seed`, with parameters from [`PARAMS`].
    pub fn new(name: &str, seed: u64, params: &Params) -> Result<Self> {
        let info = SAMPLERS
            .iter()
            .find(|s| s.name == name)
            .ok_or_else(|| Error::unknown(format!("unknown sampler {name:?}; allowed: {}", names().join(", "))))?;
        let who = info.name;
        for key in params.keys() {
            let table_only = ["base", "base_scramble", "tables"].contains(&key.as_str());
            if !PARAMS.iter().any(|p| p.0 == key) || (table_only && who != "table") {
                let allowed: Vec<&str> = PARAMS.iter().map(|p| p.0).filter(|k| who == "table" || !["base", "base_scramble", "tables"].contains(k)).collect();
                return Err(Error::unknown(format!("{who}: unknown parameter {key:?}; allowed: {}", allowed.join(", "))));
            }
        }
        let c = Config { who, params };
        let spp = c.uint("spp", 16, 1..=1 << 24)? as u32;
        let width = c.uint("width", 1024, 1..=1 << 16)? as u32;
        let height = c.uint("height", 1024, 1..=1 << 16)? as u32;
        let dims = c.uint("dims", 64, 2..=21201)? as usize;
        let scramble_name = c.string("scramble", info.scrambles[0])?;
        if !info.scrambles.contains(&scramble_name.as_str()) {
            return Err(Error::unknown(format!("{who}: unknown scramble {scramble_name:?}; allowed: {}", info.scrambles.join(", "))));
        }
        if info.power_of_two && !spp.is_power_of_two() {
            return Err(Error::invalid(format!("{who}: spp must be a power of two; got {spp} (nearest: {} or {})", spp.next_power_of_two() / 2, spp.next_power_of_two())));
        }
        let base2 = Scramble::parse(&scramble_name, who).unwrap_or(Scramble::None);
        let seed_key = hash3(seed, purpose::PIXEL, 0);
        let kind = match who {
            "independent" => Kind::Independent,
            "stratified" => Kind::Stratified(stratified::Stratified::new(spp)?),
            "halton" => Kind::Halton(Arc::new(halton::HaltonSampler::new(width, height, dims, RadicalKind::parse(&scramble_name, who)?, seed)?)),
            "sobol" => Kind::Sobol(Arc::new(global_sobol::GlobalSobol::new(width, height, dims)?)),
            "padded-sobol" => Kind::Padded,
            "padded-sobol-bn" => Kind::PaddedBn(bluenoise::shipped()),
            "zsobol" => Kind::ZSobol(Arc::new(zsobol::ZSobol::new(spp, width, height, seed_key)?)),
            "pmj02" => Kind::Pmj(pmj::tables(false)),
            "pmj02bn" => Kind::Pmj(pmj::tables(true)),
            "lattice" => Kind::Lattice(lattice::vector(dims)?.into()),
            "gfsr" => Kind::Gfsr(Arc::new(table::Stream::new(seed, dims, width, spp)?)),
            "table" => {
                let base = c.string("base", "sobol")?;
                let bs = c.string("base_scramble", "owen")?;
                let k = c.uint("tables", 16, 1..=1 << 16)? as usize;
                Kind::Table(Arc::new(table::Table::new(&base, &bs, seed, k, spp as usize, dims, scramble_name == "xor")?))
            }
            _ => unreachable!("every name of SAMPLERS is built above"),
        };
        Ok(Sampler { info, seed, spp, width, height, dims, scramble: base2, cranley_patterson: scramble_name == "cranley-patterson", seed_key, kind })
    }

    /// The sampler's registry entry.
    pub fn info(&self) -> &'static SamplerInfo {
        self.info
    }

    /// Samples per pixel it was built for.
    pub fn spp(&self) -> u32 {
        self.spp
    }

    /// The image size it was built for.
    pub fn resolution(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// The largest dimension + 1 it answers (`u32::MAX` for the padded samplers).
    pub fn max_dims(&self) -> u64 {
        match &self.kind {
            Kind::Halton(_) | Kind::Sobol(_) | Kind::Lattice(_) | Kind::Gfsr(_) | Kind::Table(_) => self.dims as u64,
            _ => u32::MAX as u64,
        }
    }

    /// The largest sample index + 1 it answers: spp for the paper's stream mode (past it a
    /// pixel would read its neighbour's samples), 2^32 or what the construction has.
    pub fn max_index(&self) -> u64 {
        match &self.kind {
            Kind::Gfsr(_) => self.spp as u64,
            Kind::Halton(h) => h.max_index().min(1 << 32),
            Kind::Sobol(_) => {
                let m = 32 - (self.width.max(self.height) - 1).leading_zeros();
                1u64 << (64 - 2 * m).min(32)
            }
            _ => 1 << 32,
        }
    }

    /// Checks a request against the sampler's range, with a message that names the limit.
    pub fn check(&self, x: u64, y: u64, index: u64, dim: u64) -> Result<()> {
        let who = self.info.name;
        if index >= self.max_index() {
            return Err(Error::invalid(format!("{who}: sample index {index} is out of range; allowed 0..{}", self.max_index())));
        }
        if dim >= self.max_dims() {
            return Err(Error::invalid(format!("{who}: dimension {dim} is out of range; allowed 0..{} (raise dims=)", self.max_dims())));
        }
        if x > u32::MAX as u64 || y > u32::MAX as u64 {
            return Err(Error::invalid(format!("{who}: pixel ({x}, {y}) is out of range; coordinates up to 2^32 - 1")));
        }
        if matches!(self.kind, Kind::ZSobol(_) | Kind::Gfsr(_)) && (x >= self.width as u64 || y >= self.height as u64) {
            return Err(Error::invalid(format!("{who}: pixel ({x}, {y}) is outside the {}x{} image it was built for (set width=, height=)", self.width, self.height)));
        }
        Ok(())
    }

    /// Pixel (x, y): its keys are hashed once, then every sample of the pixel is a few
    /// operations.
    #[inline]
    pub fn pixel(&self, x: u32, y: u32) -> Pixel<'_> {
        let base = match &self.kind {
            Kind::Halton(h) => h.index(x, y, 0),
            _ => 0,
        };
        Pixel { s: self, x, y, key: mix64(self.seed_key ^ ((y as u64) << 32 | x as u64)), global: self.seed_key, domain: 0, base }
    }
}

/// One pixel of a sampler, optionally in a named domain: a small copyable value.
#[derive(Debug, Clone, Copy)]
pub struct Pixel<'a> {
    s: &'a Sampler,
    x: u32,
    y: u32,
    /// keys everything per pixel (and domain)
    key: u64,
    /// keys what all pixels share (seed and domain): screen-space and global samplers
    global: u64,
    /// 0 outside any domain
    domain: u64,
    /// Halton: the index of the pixel's first sample
    base: u64,
}

/// A [`Pixel`] without its borrow, laid out for C (`ldsample_pixel`): the C ABI hands it to
/// the renderer by value and takes it back with the sampler it came from.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct RawPixel {
    /// Pixel column.
    pub x: u32,
    /// Pixel row.
    pub y: u32,
    /// The per-pixel key.
    pub key: u64,
    /// The key shared by every pixel.
    pub global: u64,
    /// The domain (0 outside any).
    pub domain: u64,
    /// Halton: the pixel's first index.
    pub base: u64,
}

impl Sampler {
    /// The pixel a [`RawPixel`] of this sampler describes.
    #[inline(always)]
    pub fn from_raw(&self, r: RawPixel) -> Pixel<'_> {
        Pixel { s: self, x: r.x, y: r.y, key: r.key, global: r.global, domain: r.domain, base: r.base }
    }
}

impl<'a> Pixel<'a> {
    /// This pixel without its borrow of the sampler (for the C ABI).
    pub fn to_raw(&self) -> RawPixel {
        RawPixel { x: self.x, y: self.y, key: self.key, global: self.global, domain: self.domain, base: self.base }
    }

    /// Pixel column and row.
    pub fn coords(&self) -> (u32, u32) {
        (self.x, self.y)
    }

    /// The same pixel in the domain named `key`: an independent randomization of every
    /// dimension (padded samplers: new keys; ZSobol and global Sobol: new scrambles and
    /// permutations shared by all pixels; Halton: a toroidal shift of dimensions 2..; the
    /// paper's `gfsr` and `table` modes: a new pattern choice or none).
    #[inline]
    pub fn domain(&self, key: u64) -> Pixel<'a> {
        let domain = hash3(self.domain, purpose::DOMAIN, key) | 1;
        Pixel { key: hash3(self.key, purpose::DOMAIN, key), global: hash3(self.global, purpose::DOMAIN, key), domain, ..*self }
    }

    /// One multiply and a fold: the pixel key is already a full hash, so a pair only needs a
    /// distinct, well-spread word of it.
    #[inline(always)]
    fn pair_key(&self, pair: u32) -> u64 {
        padded::pair_key(self.key, pair)
    }

    /// The global Sobol sampler's scramble key of dimension `dim`, shared by every pixel.
    #[inline(always)]
    fn global_dim_key(&self, dim: usize) -> u32 {
        (hash3(self.global, purpose::GLOBAL_DIM, dim as u64) >> 32) as u32
    }

    /// Dimensions `dim` and `dim + 1` of sample `index` as 0.32 words (for the padded
    /// samplers both from pair dim / 2 when dim is even).
    #[inline(always)]
    pub fn get2_u32(&self, index: u32, dim: u32) -> [u32; 2] {
        if dim & 1 == 0 {
            if let Some(w) = self.pair(index, dim >> 1) {
                return w;
            }
        }
        [self.one(index, dim), self.one(index, dim + 1)]
    }

    /// Dimension `dim` of sample `index` as a 0.32 word. Preconditions (checked by
    /// [`Sampler::check`], which the C and Python layers call): index < max_index, dim <
    /// max_dims.
    #[inline(always)]
    pub fn get_u32(&self, index: u32, dim: u32) -> u32 {
        self.one(index, dim)
    }

    /// Pair `pair` (dimensions 2 pair, 2 pair + 1) of the samplers built from pairs, and of the
    /// lattice (whose two shifts come from one hash); None for the others. It calls neither
    /// [`Pixel::get2_u32`] nor `one`, so nothing here is recursive: the mutual recursion
    /// that was here kept `get2_u32` out of line in every caller (a call per pair, and the
    /// caller's accumulators spilled around it).
    #[inline(always)]
    fn pair(&self, index: u32, pair: u32) -> Option<[u32; 2]> {
        let s = self.s;
        let pk = || self.pair_key(pair);
        Some(match &s.kind {
            Kind::ZSobol(z) => z.pair_fast(self.x, self.y, index, z.pair_key(self.global, pair), s.scramble),
            Kind::PaddedBn(tiles) => {
                let p = pair as usize;
                if p < bluenoise::SHIPPED_PAIRS {
                    // the seed and the domain shift the tile (toroidally), keeping its blue noise
                    let t = bluenoise::SHIPPED_TILE;
                    let (ox, oy) = (self.global as usize % t, (self.global >> 32) as usize % t);
                    let at = ((self.y as usize + oy) % t) * t + (self.x as usize + ox) % t;
                    padded::pair(index, tiles[p * t * t + at], Scramble::FastOwen)
                } else {
                    padded::pair(index, pk(), Scramble::FastOwen)
                }
            }
            Kind::Independent => {
                // consecutive dimensions are consecutive outputs: one jump for both
                let mut g = Pcg64::at(s.seed, self.key, ((index as u128) << 32) | (2 * pair) as u128);
                [(g.next_u64() >> 32) as u32, (g.next_u64() >> 32) as u32]
            }
            Kind::Sobol(g) => {
                // the pixel's Sobol index once for both dimensions
                let k = g.index(self.x, self.y, index);
                let d = 2 * pair as usize;
                [g.at(k, d, self.global_dim_key(d), s.scramble), g.at(k, d + 1, self.global_dim_key(d + 1), s.scramble)]
            }
            Kind::Padded => padded::pair(index, pk(), s.scramble),
            Kind::Pmj(t) => pmj::pixel_pair(t, index, pk(), s.scramble),
            Kind::Stratified(st) => st.pair(index, pk()),
            Kind::Lattice(z) => {
                let d = 2 * pair as usize;
                let (a, b) = (lattice::word(index, z[d]), lattice::word(index, z[d + 1]));
                if !s.cranley_patterson {
                    return Some([a, b]);
                }
                let k = pk();
                [a.wrapping_add(k as u32), b.wrapping_add((k >> 32) as u32)]
            }
            _ => return None,
        })
    }

    /// One dimension of any sampler (a paired one's through `pair`).
    #[inline(always)]
    fn one(&self, index: u32, dim: u32) -> u32 {
        let s = self.s;
        let d = dim as usize;
        match &s.kind {
            Kind::Independent => {
                let mut g = Pcg64::at(s.seed, self.key, ((index as u128) << 32) | dim as u128);
                (g.next_u64() >> 32) as u32
            }
            Kind::Padded | Kind::PaddedBn(_) | Kind::ZSobol(_) | Kind::Pmj(_) | Kind::Stratified(_) => {
                // always Some for these kinds
                self.pair(index, dim >> 1).map_or(0, |w| w[(dim & 1) as usize])
            }
            Kind::Halton(h) => {
                let w = h.sample_at(self.base + index as u64 * h.stride(), d);
                // a domain adds a toroidal shift to dimensions 2.. (the digit scrambles are fixed)
                if self.domain != 0 && d >= 2 {
                    w.wrapping_add((hash3(self.domain, purpose::GLOBAL_DIM, dim as u64) >> 32) as u32)
                } else {
                    w
                }
            }
            Kind::Sobol(g) => g.sample(self.x, self.y, index, d, self.global_dim_key(d), s.scramble),
            Kind::Lattice(z) => {
                let w = lattice::word(index, z[d]);
                let pk = self.pair_key(dim >> 1);
                match (s.cranley_patterson, dim & 1) {
                    (false, _) => w,
                    (true, 0) => w.wrapping_add(pk as u32),
                    (true, _) => w.wrapping_add((pk >> 32) as u32),
                }
            }
            Kind::Gfsr(st) => st.sample(self.x, self.y, index, d).unwrap_or(0),
            Kind::Table(t) => t.sample(self.key, index, d),
        }
    }

    /// Dimensions `dim .. dim + 8` (four pairs, `dim` even) of sample `index` as 0.32 words,
    /// in one call: for the padded Sobol samplers under fast Owen (and the blue-noise tiles'
    /// first four pairs), for pmj02, pmj02bn and zsobol under every scramble but exact Owen,
    /// and for the lattice wherever eight multipliers remain, this is the 8-wide path (AVX2
    /// or AVX-512 when the CPU has them, detected at run time; the same bits as four `get2`,
    /// tested). The global Sobol sampler finds its index once and the independent one jumps
    /// its generator once for all eight.
    #[inline(always)]
    pub fn get8_u32(&self, index: u32, dim: u32) -> [u32; 8] {
        self.wide::<false>(index, dim)
    }

    /// [`Pixel::get8_u32`] as f32 in [0, 1) (converted in the vector lanes on the wide path).
    #[inline(always)]
    pub fn get8(&self, index: u32, dim: u32) -> [f32; 8] {
        self.wide::<true>(index, dim).map(f32::from_bits)
    }

    /// The 8-wide dispatch: words, or with `F` the bits of their f32 values.
    #[inline(always)]
    fn wide<const F: bool>(&self, index: u32, dim: u32) -> [u32; 8] {
        let s = self.s;
        let out = |w: [u32; 8]| if F { w.map(|v| to_f32(v).to_bits()) } else { w };
        if dim & 1 == 0 && matches!(s.kind, Kind::Padded) && s.scramble == Scramble::FastOwen {
            let p = dim >> 1;
            return padded::quad_keys_as::<F>(index, &[0, 1, 2, 3].map(|q| self.pair_key(p + q)));
        }
        if let (Kind::ZSobol(z), true) = (&s.kind, dim & 1 == 0) {
            if let Some(w) = z.quad_as::<F>(self.x, self.y, index, self.global, dim >> 1, s.scramble) {
                return w;
            }
        }
        if let (Kind::Pmj(t), true) = (&s.kind, dim & 1 == 0) {
            let p = dim >> 1;
            if let Some(w) = pmj::quad(t, index, &[0, 1, 2, 3].map(|q| self.pair_key(p + q)), s.scramble) {
                return out(w);
            }
        }
        if let (Kind::Lattice(z), true) = (&s.kind, dim & 1 == 0) {
            if let Some(z) = z.get(dim as usize..dim as usize + 8) {
                let z: &[u32; 8] = z.try_into().expect("eight multipliers");
                return lattice::quad_as::<F>(index, z, self.key, dim >> 1, s.cranley_patterson);
            }
        }
        if let (Kind::PaddedBn(tiles), true) = (&s.kind, dim & 1 == 0 && (dim >> 1) as usize + 4 <= bluenoise::SHIPPED_PAIRS) {
            let t = bluenoise::SHIPPED_TILE;
            let (ox, oy) = (self.global as usize % t, (self.global >> 32) as usize % t);
            let at = ((self.y as usize + oy) % t) * t + (self.x as usize + ox) % t;
            let p = (dim >> 1) as usize;
            let keys = [0, 1, 2, 3].map(|q| tiles[(p + q) * t * t + at]);
            return padded::quad_keys_as::<F>(index, &keys);
        }
        if let Kind::Sobol(g) = &s.kind {
            let k = g.index(self.x, self.y, index);
            let d = dim as usize;
            return out(std::array::from_fn(|j| g.at(k, d + j, self.global_dim_key(d + j), s.scramble)));
        }
        if let Kind::Independent = s.kind {
            // one jump, then eight consecutive outputs (as eight `get` calls give)
            let mut g = Pcg64::at(s.seed, self.key, ((index as u128) << 32) | dim as u128);
            return out([0u32; 8].map(|_| (g.next_u64() >> 32) as u32));
        }
        let mut w = [0u32; 8];
        for q in 0..4 {
            let [a, b] = self.get2_u32(index, dim + 2 * q);
            w[2 * q as usize] = a;
            w[2 * q as usize + 1] = b;
        }
        out(w)
    }

    /// Dimension `dim` of sample `index` in [0, 1) as an f32 (top 24 bits, never 1.0).
    #[inline(always)]
    pub fn get(&self, index: u32, dim: u32) -> f32 {
        to_f32(self.get_u32(index, dim))
    }

    /// Dimensions `dim`, `dim + 1` as f32.
    #[inline(always)]
    pub fn get2(&self, index: u32, dim: u32) -> [f32; 2] {
        let [a, b] = self.get2_u32(index, dim);
        [to_f32(a), to_f32(b)]
    }

    /// Dimension `dim` of sample `index` in [0, 1) as an f64 (the whole word / 2^32).
    #[inline(always)]
    pub fn get_f64(&self, index: u32, dim: u32) -> f64 {
        to_f64(self.get_u32(index, dim))
    }
}


#[cfg(test)]
mod tests;
