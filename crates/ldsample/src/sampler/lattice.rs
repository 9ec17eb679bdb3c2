//! A rank-1 lattice sequence {phi_2(i) z} (Kuo's generating vector, as QMCPy's default
//! lattice), in 0.32 fixed point: phi_2(i) 2^32 is the bit reversal of i, and the product with
//! z wraps modulo 2^32, which is the fractional part exactly. Each pixel and dimension adds
//! its own Cranley-Patterson shift (a hashed word, added modulo 2^32).

use crate::error::{Error, Result};
use crate::sampler::digits::to_f32;
use crate::sampler::padded::pair_key;
use crate::seq::lattice::kuo_vector;

/// Coordinate `dim` of point i, unshifted.
#[inline(always)]
pub fn word(i: u32, z: u32) -> u32 {
    i.reverse_bits().wrapping_mul(z)
}

/// The generating vector's first `dims` entries as 32-bit multipliers.
pub fn vector(dims: usize) -> Result<Vec<u32>> {
    let z = kuo_vector();
    if dims > z.len() {
        return Err(Error::invalid(format!("lattice sampler: dims={dims}; allowed up to {} (Kuo's vector)", z.len())));
    }
    Ok(z[..dims].iter().map(|&v| v as u32).collect())
}

/// The 8-wide path of the lattice sampler (`Pixel::get8`): dimensions `2 first_pair ..
/// 2 first_pair + 8` of point `index` of the pixel keyed by `pixel_key`, shifted (`shift`) by
/// the words of four [`pair_key`]s, as 0.32 words (with `F`, the bits of their f32 values):
/// the same as four pairs of [`word`] plus their shifts (tested). `z`: the eight multipliers.
/// Written lane by lane, so that the compiler vectorises it, and inlined into the caller: a
/// call into an AVX-512 copy, with its result through memory, cost more than its lanes saved
/// (1.49 against 0.69 ns per dimension in the render-like loop).
#[inline(always)]
pub fn quad_as<const F: bool>(index: u32, z: &[u32; 8], pixel_key: u64, first_pair: u32, shift: bool) -> [u32; 8] {
    let r = index.reverse_bits();
    let keys = [0, 1, 2, 3].map(|q| pair_key(pixel_key, first_pair + q));
    let mut out = [0u32; 8];
    for l in 0..8 {
        let s = (keys[l / 2] >> (32 * (l & 1))) as u32;
        let w = r.wrapping_mul(z[l]).wrapping_add(if shift { s } else { 0 });
        out[l] = if F { to_f32(w).to_bits() } else { w };
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four shifted pairs, lane by lane, as words and as f32.
    #[test]
    fn the_wide_path_equals_four_pairs() {
        let z: [u32; 8] = vector(8).unwrap().try_into().unwrap();
        let mut key = 0x0123_4567_89ab_cdefu64;
        for index in [0u32, 1, 5, 1000, 1 << 20, u32::MAX] {
            for shift in [false, true] {
                let want: Vec<u32> = (0..8)
                    .map(|l| {
                        let pk = pair_key(key, 3 + l as u32 / 2);
                        let s = if l % 2 == 0 { pk as u32 } else { (pk >> 32) as u32 };
                        word(index, z[l]).wrapping_add(if shift { s } else { 0 })
                    })
                    .collect();
                assert_eq!(quad_as::<false>(index, &z, key, 3, shift).to_vec(), want);
                let f: Vec<u32> = want.iter().map(|&w| to_f32(w).to_bits()).collect();
                assert_eq!(quad_as::<true>(index, &z, key, 3, shift).to_vec(), f);
            }
            key = crate::util::hash::mix64(key);
        }
    }
}
