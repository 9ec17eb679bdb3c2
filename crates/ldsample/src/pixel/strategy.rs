//! How one generator's points are spread over the pixels of an image: the one list of pixel
//! strategies, shared by the renderer and the per-pixel discrepancy, and the per-pixel seed.

use crate::error::{Error, Result};
use crate::util::hash::{hash3, purpose};

/// A pixel strategy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
///
/// # Example
/// ```
/// use ldsample::pixel::Strategy;
/// assert_eq!(Strategy::parse("seed").unwrap(), Strategy::Scramble);
/// assert!(Strategy::parse("tiles").is_err());
/// ```
pub enum Strategy {
    /// One pattern in every pixel (the paper's likely protocol, with its artifacts).
    Same,
    /// The pattern plus a per-pixel Cranley-Patterson shift from a hash of the pixel.
    Shift,
    /// A per-pixel seed for the generator's randomization (Owen, digit permutation...); the
    /// paper-era name of the per-pixel discrepancy table, `seed`, is accepted for it.
    Scramble,
    /// One sequence over the whole image plane (renders only).
    Global,
    /// Pixel p takes rows p spp .. (p + 1) spp of one sequence.
    Stream,
    /// The paper's lookup tables: K patterns shared read-only, pixel p uses pattern
    /// hash(p) mod K, optionally XOR-scrambled per pixel.
    Table,
}

impl Strategy {
    /// Every strategy's name, in `Strategy` order.
    pub const NAMES: [&'static str; 6] = ["same", "shift", "scramble", "global", "stream", "table"];
    /// Other names accepted by `parse`.
    pub const ALIASES: [(&'static str, Strategy); 1] = [("seed", Strategy::Scramble)];

    /// The strategy by name (or alias).
    pub fn parse(s: &str) -> Result<Self> {
        if let Some(i) = Self::NAMES.iter().position(|&n| n == s) {
            return Ok([Strategy::Same, Strategy::Shift, Strategy::Scramble, Strategy::Global, Strategy::Stream, Strategy::Table][i]);
        }
        if let Some(&(_, st)) = Self::ALIASES.iter().find(|a| a.0 == s) {
            return Ok(st);
        }
        Err(Error::unknown(format!("unknown pixel strategy '{s}'; allowed: {} (seed = scramble)", Self::NAMES.join(", "))))
    }

    /// The strategy's name.
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// The seed pixel p uses under the `scramble` strategy.
pub fn pixel_seed(seed: u64, p: u64) -> u64 {
    hash3(seed, purpose::PIXEL, p)
}
