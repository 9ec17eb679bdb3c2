//! Per-pixel discrepancy (the paper's Table 3): every pixel of a W x H image gets its own set
//! of N points in [0,1)^2 from a generator, by a pixel strategy, and the discrepancy of each
//! set is measured. The paper's protocols are `same` (one set reused by every pixel),
//! `scramble` (its `seed`: independent randomizations) and `stream` (consecutive blocks).

use crate::error::{Error, Result};
use crate::pixel::sampler::{PixelSampler, SamplerSpec};
use crate::pixel::strategy::Strategy;
use crate::registry::Params;

/// Discrepancy (`method` as in [`crate::metrics::evaluate`]) of every pixel's N-point 2D set,
/// row by row (index y * width + x), with the pixels' points from the [`PixelSampler`] of the
/// renderer. Same result for any thread count.
#[allow(clippy::too_many_arguments)]
pub fn pixel_discrepancy(
    name: &str,
    scramble: &str,
    seed: u64,
    spp: u64,
    params: &Params,
    width: usize,
    height: usize,
    strategy: Strategy,
    method: &str,
) -> Result<Vec<f64>> {
    use rayon::prelude::*;
    if width == 0 || height == 0 || spp == 0 {
        return Err(Error::invalid(format!("pixel discrepancy needs width, height, spp >= 1; got {width} x {height}, spp {spp}")));
    }
    let pixels = width as u64 * height as u64;
    if pixels > 1 << 24 {
        return Err(Error::too_large(format!("{width} x {height} = {pixels} pixels is above 2^24")));
    }
    if !PIXEL_METHODS.contains(&method) {
        return Err(Error::unknown(format!("pixel discrepancy method '{method}'; allowed: {}", PIXEL_METHODS.join(", "))));
    }
    if strategy == Strategy::Global {
        return Err(Error::invalid("pixel discrepancy: the global strategy gives pixels a varying number of points; use same, shift, scramble, stream or table"));
    }
    if spp > u32::MAX as u64 {
        return Err(Error::too_large(format!("pixel discrepancy: spp = {spp} is above 2^32 - 1")));
    }
    let spec = SamplerSpec {
        name: name.to_string(),
        scramble: scramble.to_string(),
        seed,
        spp: spp as usize,
        dims: 2,
        strategy,
        params: params.clone(),
        tables: 16,
        table_xor: false,
    };
    let sampler = PixelSampler::with_pixels(spec, width, pixels as usize)?;
    let n = spp as usize;
    let measure = |p: u64| -> Result<f64> {
        let mut b = vec![0.0; 2 * n];
        sampler.samples((p % width as u64) as usize, (p / width as u64) as usize, &mut b)?;
        crate::metrics::evaluate(&b, 2, method, None, 0).map(|e| e.value)
    };
    if strategy == Strategy::Same {
        // one pattern: one measurement
        return Ok(vec![measure(0)?; pixels as usize]);
    }
    (0..pixels).into_par_iter().map(measure).collect()
}

/// The strategies a per-pixel discrepancy takes: the paper's three protocols by their Table 3
/// names first (`seed` is the `scramble` strategy), then the renderer's other per-pixel ones.
pub const PIXEL_STRATEGIES: [&str; 6] = ["same", "seed", "stream", "shift", "scramble", "table"];

/// A per-pixel-discrepancy strategy by name.
pub fn parse_strategy(s: &str) -> Result<Strategy> {
    if !PIXEL_STRATEGIES.contains(&s) {
        return Err(Error::unknown(format!("unknown pixel strategy '{s}'; allowed: {}", PIXEL_STRATEGIES.join(", "))));
    }
    Strategy::parse(s)
}

/// The methods a per-pixel discrepancy may use (the exact ones that take 2D sets).
pub const PIXEL_METHODS: [&str; 6] = ["star", "l2-star", "centered", "wraparound", "mixture", "symmetric"];
