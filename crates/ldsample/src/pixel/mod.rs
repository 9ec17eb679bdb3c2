//! Pixel strategies: how samples are handed to the pixels of an image (one strategy list, the
//! per-pixel seed), the per-sample [`PixelSampler`] the renderer draws through, and the
//! per-pixel discrepancy of the paper's Table 3.

pub mod discrepancy;
pub mod sampler;
pub mod strategy;

pub use discrepancy::pixel_discrepancy;
pub use sampler::{PixelSampler, SamplerSpec};
pub use strategy::{pixel_seed, Strategy};
