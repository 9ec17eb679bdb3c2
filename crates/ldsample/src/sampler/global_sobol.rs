//! One Sobol sequence over the whole image plane (pbrt-v4's `SobolSampler`): the first two
//! dimensions, scaled by the next power-of-two square 2^m >= the image, place every point in
//! exactly one pixel, and pixel (x, y) takes the points that fall into it, in order. Finding
//! the i-th point of a pixel is linear algebra over GF(2): with index k = i 2^(2m) + lo, the
//! top m digits of dimension 0 are the low m bits of lo reversed, and the top m digits of
//! dimension 1 are an invertible (the (0,2) property) m x m map of the next m bits, plus a
//! known term. Dimensions 0 and 1 then give the position inside the pixel (unscrambled, so the
//! mapping holds); dimensions 2.. are scrambled Sobol coordinates of index k.

use crate::arith::directions::direction_matrix;
use crate::error::{Error, Result};
use crate::sampler::digits::{sobol1_wide, Scramble};

/// The sampler's tables: the inverse map and the direction numbers of dimensions 2..dims.
#[derive(Debug, Clone)]
pub struct GlobalSobol {
    m: u32,
    /// column j: the m bits of lo that flip the j-th top digit of dimension 1 alone
    inverse: Vec<u64>,
    /// 64 direction numbers per dimension, dimension-major, 0.64 words
    directions: Vec<u64>,
    /// the first `BYTE_DIMS` dimensions' XOR of the direction numbers of every byte value at
    /// each of the index's 8 byte positions (dimension, position, value): a word is then a few
    /// lookups instead of one XOR per set index bit
    bytes: Vec<u64>,
    dims: usize,
}

/// Dimensions with byte tables (16 KiB each).
const BYTE_DIMS: usize = 32;

impl GlobalSobol {
    /// A sampler for images up to width x height (padded to a power-of-two square <= 2^16)
    /// giving `dims` dimensions.
    pub fn new(width: u32, height: u32, dims: usize) -> Result<Self> {
        let res = width.max(height).max(1);
        if res > 1 << 16 {
            return Err(Error::too_large(format!("sobol: images up to 65536 pixels on a side; got {width}x{height}")));
        }
        let m = 32 - (res - 1).leading_zeros();
        if dims > crate::arith::directions::MAX_DIM {
            return Err(Error::invalid(format!("sobol: dims={dims}; allowed 2..={}", crate::arith::directions::MAX_DIM)));
        }
        let d = dims.max(2);
        let v = direction_matrix::<u64>(d)?;
        // top m digits of dimension 1 moved by index bit b
        let col = |b: u32| (v[b as usize * d + 1] >> (64 - m)) & ((1u64 << m) - 1);
        // Gauss-Jordan over GF(2) on rows (A e_j, e_j); each row keeps left = A(right), and at
        // the end row t has left = e_t, so its right half is A^-1 e_t
        let mut rows: Vec<(u64, u64)> = (0..m).map(|j| (col(m + j), 1u64 << j)).collect();
        for t in 0..m as usize {
            let piv = (t..rows.len())
                .find(|&r| rows[r].0 >> t & 1 == 1)
                .ok_or_else(|| Error::failed("sobol: dimension 1 is not invertible here (not a (0,2)-sequence)"))?;
            rows.swap(t, piv);
            let p = rows[t];
            for (r, row) in rows.iter_mut().enumerate() {
                if r != t && row.0 >> t & 1 == 1 {
                    row.0 ^= p.0;
                    row.1 ^= p.1;
                }
            }
        }
        let inverse: Vec<u64> = rows.iter().map(|r| r.1).collect();
        let mut directions = vec![0u64; d * 64];
        for dim in 0..d {
            for b in 0..64 {
                directions[dim * 64 + b] = v[b * d + dim];
            }
        }
        let tabulated = d.min(BYTE_DIMS);
        let mut bytes = vec![0u64; tabulated * 8 * 256];
        for dim in 0..tabulated {
            for pos in 0..8 {
                let t = &mut bytes[(dim * 8 + pos) * 256..(dim * 8 + pos + 1) * 256];
                for v in 1..256usize {
                    // v with its lowest bit cleared, plus that bit's direction number
                    let low = v.trailing_zeros() as usize;
                    t[v] = t[v & (v - 1)] ^ directions[dim * 64 + pos * 8 + low];
                }
            }
        }
        Ok(GlobalSobol { m, inverse, directions, bytes, dims: d })
    }

    /// Dimensions available.
    pub fn dims(&self) -> usize {
        self.dims
    }

    /// The Sobol index of sample `i` of pixel (x, y).
    #[inline(always)]
    pub fn index(&self, x: u32, y: u32, i: u32) -> u64 {
        let m = self.m;
        if m == 0 {
            return i as u64;
        }
        let low = (x.reverse_bits() >> (32 - m)) as u64;
        let base = ((i as u64) << (2 * m)) | low;
        let top = (sobol1_wide(base) >> (64 - m)) ^ y as u64;
        let mut mid = 0u64;
        for j in 0..m {
            if top >> j & 1 == 1 {
                mid ^= self.inverse[j as usize];
            }
        }
        base | (mid << m)
    }

    /// Coordinate `dim` of Sobol point k as a 0.64 word (natural order): a lookup per nonzero
    /// byte of k in the first dimensions, one XOR per set bit past them.
    #[inline(always)]
    pub fn word(&self, k: u64, dim: usize) -> u64 {
        if dim < BYTE_DIMS {
            if let Some(t) = self.bytes.get(dim * 2048..dim * 2048 + 2048) {
                let (mut k, mut out, mut pos) = (k, 0u64, 0usize);
                while k != 0 {
                    out ^= t[pos * 256 + (k & 255) as usize];
                    k >>= 8;
                    pos += 1;
                }
                return out;
            }
        }
        self.word_by_bits(k, dim)
    }

    /// [`GlobalSobol::word`] one set bit at a time.
    #[inline(always)]
    fn word_by_bits(&self, k: u64, dim: usize) -> u64 {
        let v = &self.directions[dim * 64..dim * 64 + 64];
        let (mut k, mut out, mut b) = (k, 0u64, 0usize);
        while k != 0 {
            let t = k.trailing_zeros() as usize;
            b += t;
            out ^= v[b];
            k >>= t;
            k >>= 1;
            b += 1;
        }
        out
    }

    /// Coordinate `dim` of sample `i` of pixel (x, y): dimensions 0 and 1 the position inside
    /// the pixel, the others scrambled under `key`.
    #[inline(always)]
    pub fn sample(&self, x: u32, y: u32, i: u32, dim: usize, key: u32, scramble: Scramble) -> u32 {
        self.at(self.index(x, y, i), dim, key, scramble)
    }

    /// [`GlobalSobol::sample`] at Sobol index k (found once for all dimensions of a sample).
    #[inline(always)]
    pub fn at(&self, k: u64, dim: usize, key: u32, scramble: Scramble) -> u32 {
        let w = self.word(k, dim);
        if dim < 2 {
            ((w << self.m) >> 32) as u32
        } else {
            scramble.apply((w >> 32) as u32, key)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The byte tables give the bit-by-bit words, in tabulated dimensions and past them.
    #[test]
    fn byte_tables_equal_the_bit_loop() {
        let g = GlobalSobol::new(300, 200, 40).unwrap();
        let mut k = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..2000 {
            for dim in [0, 1, 2, 7, 31, 32, 39] {
                for kk in [k, k >> 40, k & 0xff, 0] {
                    assert_eq!(g.word(kk, dim), g.word_by_bits(kk, dim), "k {kk} dim {dim}");
                }
            }
            k = crate::util::hash::mix64(k);
        }
    }
}
