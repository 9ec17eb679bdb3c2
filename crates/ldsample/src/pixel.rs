//! Per-pixel discrepancy (the paper's Table 3): every pixel of a W x H image gets its own set
//! of N points in [0,1)^2 from a generator, and the discrepancy of each set is measured.
//!
//! Strategies for giving pixels their points (the renderer's pixel-sampler issue adds more):
//! - `same`: one set, reused by every pixel (the paper's likely protocol);
//! - `seed`: pixel p builds the generator with seed hash(seed, p) (independent randomizations);
//! - `stream`: pixel p takes rows p N .. (p+1) N of one sequence (consecutive blocks).

use crate::error::{Error, Result};
use crate::generator::{Generator, Output, Params};

const PURPOSE_PIXEL: u64 = 0x5049_5845_4c;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    Same,
    Seed,
    Stream,
}

impl Strategy {
    pub const NAMES: [&'static str; 3] = ["same", "seed", "stream"];
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "same" => Ok(Strategy::Same),
            "seed" => Ok(Strategy::Seed),
            "stream" => Ok(Strategy::Stream),
            _ => Err(Error::unknown(format!("unknown pixel strategy '{s}'; allowed: {}", Self::NAMES.join(", ")))),
        }
    }
}

/// The seed pixel p uses under the `seed` strategy.
pub fn pixel_seed(seed: u64, p: u64) -> u64 {
    crate::rng::hash3(seed, PURPOSE_PIXEL, p)
}

/// Discrepancy (`method` as in `discrepancy::evaluate`) of every pixel's N-point 2D set, row by
/// row (index y * width + x). Same result for any thread count.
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
    if !matches!(method, "star" | "l2-star" | "centered" | "wraparound" | "mixture" | "symmetric") {
        return Err(Error::unknown(format!("pixel discrepancy method '{method}'; allowed: star, l2-star, centered, wraparound, mixture, symmetric")));
    }
    let n = spp as usize;
    let measure = |pts: &[f64]| -> Result<f64> { crate::discrepancy::evaluate(pts, 2, method, None, 0).map(|e| e.value) };
    let fill = |g: &Generator, start: u64| -> Result<Vec<f64>> {
        let mut b = vec![0.0; 2 * n];
        g.fill(start, Output::F64(&mut b))?;
        Ok(b)
    };
    match strategy {
        Strategy::Same => {
            let g = Generator::new(name, 2, scramble, Some(seed), Some(spp), params)?;
            let v = measure(&fill(&g, 0)?)?;
            Ok(vec![v; pixels as usize])
        }
        Strategy::Stream => {
            let g = Generator::new(name, 2, scramble, Some(seed), Some(spp.saturating_mul(pixels)), params)?;
            if g.capacity() < (spp as u128) * pixels as u128 {
                return Err(Error::too_large(format!(
                    "{name}: the stream strategy needs {} rows but the generator has {}; use strategy 'seed' or 'same'",
                    spp as u128 * pixels as u128,
                    g.capacity()
                )));
            }
            (0..pixels).into_par_iter().map(|p| measure(&fill(&g, p * spp)?)).collect()
        }
        Strategy::Seed => {
            // build once to check the parameters and say clearly what is wrong
            Generator::new(name, 2, scramble, Some(seed), Some(spp), params)?;
            (0..pixels)
                .into_par_iter()
                .map(|p| {
                    let g = Generator::new(name, 2, scramble, Some(pixel_seed(seed, p)), Some(spp), params)?;
                    measure(&fill(&g, 0)?)
                })
                .collect()
        }
    }
}
