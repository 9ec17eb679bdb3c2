//! ZSobol (Ahmed & Wonka 2020, "Screen-space blue-noise diffusion of Monte Carlo sampling
//! error via hierarchical ordering of pixels"): one Sobol sequence shared by all pixels in
//! Morton (Z) order, each pixel taking the aligned block of spp consecutive indices that its
//! Morton code names, after a random permutation of the four children at every level of the
//! quadtree, keyed by the digits above it and by the dimension pair. Neighbouring pixels thus
//! take neighbouring, complementary parts of one (0,2)-sequence, which pushes their errors'
//! correlation negative (blue noise), while each pixel's own samples stay a (0, m, 2)-net.
//! With an odd log2(spp) the last level is a base-2 digit.

use crate::error::{Error, Result};
use crate::sampler::digits::{lk_hash, sobol_pair, superset_sum, Scramble};
use crate::util::hash::mix64;

/// The 24 permutations of {0, 1, 2, 3}, each packed as four 2-bit images.
const PERMUTATIONS: [u8; 24] = permutations();

const fn permutations() -> [u8; 24] {
    let mut out = [0u8; 24];
    let mut n = 0;
    let mut a = 0;
    while a < 4 {
        let mut b = 0;
        while b < 4 {
            let mut c = 0;
            while c < 4 {
                let d = 6 - a - b - c;
                if a != b && a != c && b != c && d != a && d != b && d != c {
                    out[n] = (a | b << 2 | c << 4 | d << 6) as u8;
                    n += 1;
                }
                c += 1;
            }
            b += 1;
        }
        a += 1;
    }
    out
}

/// Digit d's image under permutation r is bits 2r, 2r + 1 of `IMAGES[d]`: with the digit the
/// same in every lane of a level, the lookup is one variable shift (no gather).
const IMAGES: [u64; 4] = images();

const fn images() -> [u64; 4] {
    let mut out = [0u64; 4];
    let mut r = 0;
    while r < 24 {
        let mut d = 0;
        while d < 4 {
            out[d] |= (((PERMUTATIONS[r] >> (2 * d)) & 3) as u64) << (2 * r);
            d += 1;
        }
        r += 1;
    }
    out
}

/// Hash multiplier of the quadtree permutations.
const LEVEL: u64 = 0x9e37_79b9_7f4a_7c15;

/// The pair key every pixel shares for pair `pair` under the (seed, domain) key `global`:
/// ZSobol's permutations and scrambles must be the same in all pixels, or neighbours would not
/// take complementary blocks.
#[inline(always)]
pub fn shared_pair_key(global: u64, pair: u32) -> u64 {
    mix64(global ^ (pair as u64 + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15))
}

/// The y-scramble key of a pair (the x key is the pair key's high word).
#[inline(always)]
fn y_key(pair_key: u64) -> u32 {
    ((pair_key.wrapping_mul(0xd129_0b6d_4a5b_5b9d) ^ (pair_key >> 29)) >> 32) as u32
}

/// The 2D Morton code of (x, y): x in the even bits.
#[inline(always)]
pub fn morton2(x: u32, y: u32) -> u64 {
    fn spread(v: u32) -> u64 {
        let mut v = v as u64;
        v = (v | v << 16) & 0x0000_ffff_0000_ffff;
        v = (v | v << 8) & 0x00ff_00ff_00ff_00ff;
        v = (v | v << 4) & 0x0f0f_0f0f_0f0f_0f0f;
        v = (v | v << 2) & 0x3333_3333_3333_3333;
        (v | v << 1) & 0x5555_5555_5555_5555
    }
    spread(x) | spread(y) << 1
}

/// Pairs whose shared keys in the root domain are hashed once, when the sampler is built
/// (128 dimensions; past them, and in other domains, a key is one hash per call).
pub const ROOT_PAIRS: usize = 64;

/// The ZSobol layout of one image, with its root domain's pair keys.
#[derive(Debug, Clone)]
pub struct ZSobol {
    log2_spp: u32,
    /// base-4 digits of (Morton code, sample index)
    digits: u32,
    /// the (seed, domain) key of the root domain, and its first pairs' shared keys
    root_global: u64,
    root: [u64; ROOT_PAIRS],
}

impl ZSobol {
    /// spp a power of two; the image is padded to the next power-of-two square. `global` is
    /// the root domain's shared key (whose pair keys are hashed here, once).
    pub fn new(spp: u32, width: u32, height: u32, global: u64) -> Result<Self> {
        if !spp.is_power_of_two() {
            return Err(Error::invalid(format!("zsobol: spp must be a power of two (its samples are aligned blocks of one sequence); got {spp}")));
        }
        let log2_res = 32 - (width.max(height).max(1) - 1).leading_zeros();
        let log2_spp = spp.trailing_zeros();
        if 2 * log2_res + log2_spp > 48 {
            return Err(Error::too_large(format!(
                "zsobol: {width}x{height} pixels at {spp} spp needs 2^{} indices; allowed up to 2^48",
                2 * log2_res + log2_spp
            )));
        }
        let root = std::array::from_fn(|p| shared_pair_key(global, p as u32));
        Ok(ZSobol { log2_spp, digits: log2_res + log2_spp.div_ceil(2), root_global: global, root })
    }

    /// Bits of (Morton code, sample index) in a pixel's Sobol index: 2 log2(res) + log2(spp).
    /// Indices past spp continue from 2^index_bits, so the image's passes are contiguous and
    /// every index below 2^32 stays below 2^64 (log2 res <= 16).
    #[inline(always)]
    fn index_bits(&self) -> u32 {
        2 * self.digits - (self.log2_spp & 1)
    }

    /// The walked word m (Morton code above the sample index's low log2 spp bits) and the
    /// pass bits above it, for sample `index` of the pixel with Morton code `morton`.
    #[inline(always)]
    fn split(&self, morton: u64, index: u32) -> (u64, u64) {
        let spp_mask = (1u64 << self.log2_spp) - 1;
        ((morton << self.log2_spp) | (index as u64 & spp_mask), (index as u64 >> self.log2_spp) << self.index_bits())
    }

    /// [`shared_pair_key`]`(global, pair)`, from the table when it holds it.
    #[inline(always)]
    pub fn pair_key(&self, global: u64, pair: u32) -> u64 {
        if global == self.root_global && (pair as usize) < ROOT_PAIRS {
            return self.root[pair as usize];
        }
        shared_pair_key(global, pair)
    }

    /// [`ZSobol::pair_key`] of four consecutive pairs (one slice of the table when it holds them).
    #[inline(always)]
    fn quad_keys(&self, global: u64, first_pair: u32) -> [u64; 4] {
        let first = first_pair as usize;
        if global == self.root_global && first + 4 <= ROOT_PAIRS {
            return self.root[first..first + 4].try_into().expect("four keys");
        }
        std::array::from_fn(|l| shared_pair_key(global, first_pair + l as u32))
    }

    /// The permuted Sobol index of sample `index` of pixel (x, y) in the pair keyed by `key`.
    /// Indices past spp continue in the next aligned block above the image.
    #[inline(always)]
    pub fn index(&self, x: u32, y: u32, index: u32, key: u64) -> u64 {
        let (m, top) = self.split(morton2(x, y), index);
        let odd = self.log2_spp & 1;
        let mut out = 0u64;
        for i in odd..self.digits {
            let shift = 2 * i - odd;
            let digit = (m >> shift) & 3;
            let higher = m >> (shift + 2);
            let h = (higher ^ key).wrapping_mul(LEVEL);
            let r = ((h >> 32) * 24) >> 32;
            out |= ((IMAGES[digit as usize] >> (2 * r)) & 3) << shift;
        }
        if odd == 1 {
            let h = ((m >> 1) ^ key).wrapping_mul(LEVEL);
            out |= (m & 1) ^ (h >> 63);
        }
        out | top
    }

    /// Sample `index` of pixel (x, y) in one pair, as two 0.32 words.
    #[inline(always)]
    pub fn pair(&self, x: u32, y: u32, index: u32, pair_key: u64, scramble: Scramble) -> [u32; 2] {
        let k = self.index(x, y, index, pair_key);
        sobol_pair(k, scramble, (pair_key >> 32) as u32, y_key(pair_key))
    }

    /// [`ZSobol::pair`] with the quadtree walk in AVX-512 lanes (eight levels per step) when the
    /// CPU has them: the same bits.
    #[inline(always)]
    pub fn pair_fast(&self, x: u32, y: u32, index: u32, pair_key: u64, scramble: Scramble) -> [u32; 2] {
        #[cfg(target_arch = "x86_64")]
        if crate::util::simd::cpu().avx512_gfni {
            // SAFETY: the CPU has every feature the function is compiled for.
            let k = unsafe { index_avx512(self, morton2(x, y), index, pair_key) };
            return sobol_pair(k, scramble, (pair_key >> 32) as u32, y_key(pair_key));
        }
        self.pair(x, y, index, pair_key, scramble)
    }

    /// Pairs `first_pair .. first_pair + 4` of sample `index` of pixel (x, y) under the shared
    /// key `global`, as eight 0.32 words (with `F`, as the bits of their f32 values), on the
    /// widest instruction set the CPU has: the same bits as four [`ZSobol::pair`] calls. The
    /// four pairs walk the quadtree together: the digits and the table row are shared, only
    /// the hash differs per lane. `None` for exact Owen scrambling (no wide path).
    #[inline(always)]
    pub fn quad_as<const F: bool>(&self, x: u32, y: u32, index: u32, global: u64, first_pair: u32, scramble: Scramble) -> Option<[u32; 8]> {
        if scramble == Scramble::Owen {
            return None;
        }
        let m = morton2(x, y);
        #[cfg(target_arch = "x86_64")]
        {
            let cpu = crate::util::simd::cpu();
            if cpu.avx512_gfni {
                // SAFETY: the CPU has every feature the function is compiled for.
                return Some(unsafe { quad_avx512::<F>(self, m, index, global, first_pair, scramble) });
            }
            if cpu.avx2 {
                // SAFETY: as above.
                return Some(unsafe { quad_avx2::<F>(self, m, index, global, first_pair, scramble) });
            }
        }
        Some(quad_body::<F, PORTABLE>(self, m, index, global, first_pair, scramble))
    }
}

/// The four pairs' permuted indices, lane by lane (the portable walk; the compiler vectorises
/// it across levels).
#[inline(always)]
fn walk(z: &ZSobol, m: u64, top: u64, keys: &[u64; 4]) -> [u64; 4] {
    let odd = z.log2_spp & 1;
    let mut k = [top; 4];
    for i in odd..z.digits {
        let shift = 2 * i - odd;
        let row = IMAGES[((m >> shift) & 3) as usize];
        let higher = m >> (shift + 2);
        for l in 0..4 {
            let h = (higher ^ keys[l]).wrapping_mul(LEVEL);
            let r = ((h >> 32) * 24) >> 32;
            k[l] |= ((row >> (2 * r)) & 3) << shift;
        }
    }
    if odd == 1 {
        for l in 0..4 {
            let h = ((m >> 1) ^ keys[l]).wrapping_mul(LEVEL);
            k[l] |= (m & 1) ^ (h >> 63);
        }
    }
    k
}

/// The walk [`quad_body`] runs (its `W`): portable, AVX2 or AVX-512.
const PORTABLE: u8 = 0;
const AVX2: u8 = 1;
const AVX512: u8 = 2;

/// [`walk`] in AVX2 lanes, one pair per lane, from the top level down (so each level's digit
/// enters by a shift of two, not a variable shift). AVX2 has no 64-bit multiply, and the
/// compiler's vectorisation of `walk` (across levels, through the stack) took 2x longer; only
/// bits 32..64 of the hash matter (and only bit 63 on the odd level), so three 32 x 32
/// products give them.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn walk_avx2(z: &ZSobol, m: u64, top: u64, keys: &[u64; 4]) -> [u64; 4] {
    use std::arch::x86_64::*;
    let odd = z.log2_spp & 1;
    let kv = _mm256_set_epi64x(keys[3] as i64, keys[2] as i64, keys[1] as i64, keys[0] as i64);
    let (l_lo, l_hi) = (_mm256_set1_epi64x(LEVEL as u32 as i64), _mm256_set1_epi64x((LEVEL >> 32) as i64));
    // bits 32..64 of (higher ^ key) LEVEL, in the low half of each lane (garbage above)
    let hash_hi = |higher: u64| {
        let a = _mm256_xor_si256(_mm256_set1_epi64x(higher as i64), kv);
        let carry = _mm256_srli_epi64::<32>(_mm256_mul_epu32(a, l_lo));
        let cross = _mm256_add_epi64(_mm256_mul_epu32(a, l_hi), _mm256_mul_epu32(_mm256_srli_epi64::<32>(a), l_lo));
        _mm256_add_epi64(carry, cross)
    };
    let mut acc = _mm256_setzero_si256();
    for i in (odd..z.digits).rev() {
        let shift = 2 * i - odd;
        let row = _mm256_set1_epi64x(IMAGES[((m >> shift) & 3) as usize] as i64);
        // 2r = 2 floor(hi32(h) 24 / 2^32)
        let t = _mm256_mul_epu32(hash_hi(m >> (shift + 2)), _mm256_set1_epi64x(24));
        let r2 = _mm256_and_si256(_mm256_srli_epi64::<31>(t), _mm256_set1_epi64x(!1));
        let img = _mm256_and_si256(_mm256_srlv_epi64(row, r2), _mm256_set1_epi64x(3));
        acc = _mm256_or_si256(_mm256_slli_epi64::<2>(acc), img);
    }
    if odd == 1 {
        // the single-bit level 0 below the others: bit 63 of its hash flips m's lowest bit
        let bit = _mm256_and_si256(_mm256_srli_epi64::<31>(hash_hi(m >> 1)), _mm256_set1_epi64x(1));
        acc = _mm256_or_si256(_mm256_slli_epi64::<1>(acc), _mm256_xor_si256(bit, _mm256_set1_epi64x((m & 1) as i64)));
    }
    let k = _mm256_or_si256(acc, _mm256_set1_epi64x(top as i64));
    let mut out = [0u64; 4];
    // SAFETY: `out` holds four u64, the 32 bytes stored.
    unsafe { _mm256_storeu_si256(out.as_mut_ptr() as *mut __m256i, k) };
    out
}

/// One level per lane of the AVX-512 walks: the permuted digit of the level whose shift is in
/// `sh`, in place, for m broadcast in `mv` under the keys in `kv`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl,avx512dq")]
#[inline]
fn step(mv: std::arch::x86_64::__m512i, kv: std::arch::x86_64::__m512i, sh: std::arch::x86_64::__m512i) -> std::arch::x86_64::__m512i {
    use std::arch::x86_64::*;
    let rows = _mm512_set_epi64(IMAGES[3] as i64, IMAGES[2] as i64, IMAGES[1] as i64, IMAGES[0] as i64, IMAGES[3] as i64, IMAGES[2] as i64, IMAGES[1] as i64, IMAGES[0] as i64);
    // the table index reads three bits: the digit and one above it (the rows repeat)
    let row = _mm512_permutexvar_epi64(_mm512_srlv_epi64(mv, sh), rows);
    let higher = _mm512_srlv_epi64(mv, _mm512_add_epi64(sh, _mm512_set1_epi64(2)));
    let h = _mm512_mullo_epi64(_mm512_xor_si512(higher, kv), _mm512_set1_epi64(LEVEL as i64));
    // 2r = 2 floor(hi32(h) 24 / 2^32)
    let t = _mm512_mul_epu32(_mm512_srli_epi64::<32>(h), _mm512_set1_epi64(24));
    let r2 = _mm512_and_si512(_mm512_srli_epi64::<31>(t), _mm512_set1_epi64(!1));
    let img = _mm512_and_si512(_mm512_srlv_epi64(row, r2), _mm512_set1_epi64(3));
    _mm512_sllv_epi64(img, sh)
}

/// [`walk`] in AVX-512 lanes: lanes 0-3 are the four pairs at one level, lanes 4-7 the same
/// pairs one level up, so a ten-level walk is five steps; the digit, its table row and the
/// higher digits come from one broadcast of m by variable shifts.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl,avx512dq")]
fn walk_avx512(z: &ZSobol, m: u64, top: u64, keys: &[u64; 4]) -> [u64; 4] {
    use std::arch::x86_64::*;
    let odd = z.log2_spp & 1;
    let levels = z.digits - odd;
    let mv = _mm512_set1_epi64(m as i64);
    let kv = _mm512_set_epi64(keys[3] as i64, keys[2] as i64, keys[1] as i64, keys[0] as i64, keys[3] as i64, keys[2] as i64, keys[1] as i64, keys[0] as i64);
    let s0 = odd as i64; // the shift of level `odd`: 2 odd - odd
    let mut sh = _mm512_set_epi64(s0 + 2, s0 + 2, s0 + 2, s0 + 2, s0, s0, s0, s0);
    let mut acc = _mm512_setzero_si512();
    let mut left = levels;
    while left > 0 {
        let lanes: __mmask8 = if left >= 2 { 0xff } else { 0x0f };
        acc = _mm512_mask_or_epi64(acc, lanes, acc, step(mv, kv, sh));
        sh = _mm512_add_epi64(sh, _mm512_set1_epi64(4));
        left = left.saturating_sub(2);
    }
    let mut k = _mm256_or_si256(_mm512_castsi512_si256(acc), _mm512_extracti64x4_epi64::<1>(acc));
    k = _mm256_or_si256(k, _mm256_set1_epi64x(top as i64));
    if odd == 1 {
        let kv4 = _mm512_castsi512_si256(kv);
        let h = _mm256_mullo_epi64(_mm256_xor_si256(_mm256_set1_epi64x((m >> 1) as i64), kv4), _mm256_set1_epi64x(LEVEL as i64));
        let bit = _mm256_xor_si256(_mm256_srli_epi64::<63>(h), _mm256_set1_epi64x((m & 1) as i64));
        k = _mm256_or_si256(k, bit);
    }
    let mut out = [0u64; 4];
    // SAFETY: `out` holds four u64, the 32 bytes stored.
    unsafe { _mm256_storeu_si256(out.as_mut_ptr() as *mut __m256i, k) };
    out
}

/// [`ZSobol::index`] in AVX-512 lanes: lane j of a step is level odd + j (+ 8 per step), so
/// the ten to twelve levels of a typical image are two steps and an OR across lanes.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,avx512f,avx512bw,avx512vl,avx512dq")]
fn index_avx512(z: &ZSobol, morton: u64, index: u32, key: u64) -> u64 {
    use std::arch::x86_64::*;
    let (m, top) = z.split(morton, index);
    let odd = z.log2_spp & 1;
    let mv = _mm512_set1_epi64(m as i64);
    let kv = _mm512_set1_epi64(key as i64);
    let s0 = odd as i64; // level odd's shift, 2 odd - odd
    let mut sh = _mm512_set_epi64(s0 + 14, s0 + 12, s0 + 10, s0 + 8, s0 + 6, s0 + 4, s0 + 2, s0);
    let mut acc = _mm512_setzero_si512();
    let mut left = z.digits - odd;
    while left > 0 {
        let lanes: __mmask8 = if left >= 8 { 0xff } else { (1u8 << left) - 1 };
        acc = _mm512_mask_or_epi64(acc, lanes, acc, step(mv, kv, sh));
        sh = _mm512_add_epi64(sh, _mm512_set1_epi64(16));
        left = left.saturating_sub(8);
    }
    let mut out = _mm512_reduce_or_epi64(acc) as u64 | top;
    if odd == 1 {
        let h = ((m >> 1) ^ key).wrapping_mul(LEVEL);
        out |= (m & 1) ^ (h >> 63);
    }
    out
}

/// The lane-parallel body of [`ZSobol::quad_as`]: the keys, the quadtree walk (`W`: the AVX-512
/// one), then the Sobol words and their scrambles, written as loops over lanes so that the
/// compiler vectorises them.
#[inline(always)]
fn quad_body<const F: bool, const W: u8>(z: &ZSobol, morton: u64, index: u32, global: u64, first_pair: u32, scramble: Scramble) -> [u32; 8] {
    let keys = z.quad_keys(global, first_pair);
    let (m, top) = z.split(morton, index);
    #[cfg(target_arch = "x86_64")]
    let k = match W {
        // SAFETY: W is AVX512 only in `quad_avx512`, which runs where the CPU has AVX-512.
        AVX512 => unsafe { walk_avx512(z, m, top, &keys) },
        // SAFETY: W is AVX2 only in `quad_avx2`, which runs where the CPU has AVX2.
        AVX2 => unsafe { walk_avx2(z, m, top, &keys) },
        _ => walk(z, m, top, &keys),
    };
    #[cfg(not(target_arch = "x86_64"))]
    let k = walk(z, m, top, &keys);
    // bit-reversed Sobol words: dimension 0 reversed is k, dimension 1 the superset-sum
    // transform of k (its low word: digits::sobol1_reversed, for any k)
    let mut w = [0u32; 8];
    let mut seeds = [0u32; 8];
    for l in 0..4 {
        w[2 * l] = k[l] as u32;
        w[2 * l + 1] = superset_sum(k[l]) as u32;
        seeds[2 * l] = (keys[l] >> 32) as u32;
        seeds[2 * l + 1] = y_key(keys[l]);
    }
    let mut out = [0u32; 8];
    for j in 0..8 {
        out[j] = match scramble {
            Scramble::FastOwen => lk_hash(w[j], seeds[j]).reverse_bits(),
            Scramble::Xor => w[j].reverse_bits() ^ seeds[j],
            _ => w[j].reverse_bits(),
        };
    }
    if F {
        out.map(|v| crate::sampler::digits::to_f32(v).to_bits())
    } else {
        out
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,bmi1,bmi2,popcnt")]
unsafe fn quad_avx2<const F: bool>(z: &ZSobol, m: u64, index: u32, global: u64, first_pair: u32, scramble: Scramble) -> [u32; 8] {
    quad_body::<F, AVX2>(z, m, index, global, first_pair, scramble)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,bmi1,bmi2,popcnt,avx512f,avx512bw,avx512vl,avx512dq,gfni")]
unsafe fn quad_avx512<const F: bool>(z: &ZSobol, m: u64, index: u32, global: u64, first_pair: u32, scramble: Scramble) -> [u32; 8] {
    quad_body::<F, AVX512>(z, m, index, global, first_pair, scramble)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_24_permutations_are_distinct_bijections() {
        let mut seen = std::collections::HashSet::new();
        for p in PERMUTATIONS {
            let mut img: Vec<u8> = (0..4).map(|d| (p >> (2 * d)) & 3).collect();
            img.sort();
            assert_eq!(img, vec![0, 1, 2, 3]);
            assert!(seen.insert(p));
        }
    }

    /// The index map is a bijection of [0, 4^digits): every pixel and sample gets its own index,
    /// and each pixel's samples are one aligned block.
    #[test]
    fn index_map_is_a_bijection_onto_aligned_blocks() {
        for spp in [1u32, 2, 4, 8, 16] {
            let z = ZSobol::new(spp, 8, 8, 7).unwrap();
            let mut all = Vec::new();
            for y in 0..8 {
                for x in 0..8 {
                    let mut block: Vec<u64> = (0..spp).map(|i| z.index(x, y, i, 0x1234)).collect();
                    block.sort();
                    assert_eq!(block[0] % spp as u64, 0);
                    assert_eq!(block, (block[0]..block[0] + spp as u64).collect::<Vec<_>>());
                    all.extend(block);
                }
            }
            all.sort();
            assert_eq!(all, (0..64 * spp as u64).collect::<Vec<_>>());
        }
    }

    /// The wide path is four pairs, bit for bit, for every scramble it covers, odd and even
    /// log2 spp, indices past spp and images whose indices pass 2^32.
    #[test]
    fn the_wide_path_equals_four_pairs() {
        for (spp, res) in [(1u32, 8u32), (2, 8), (16, 256), (32, 64), (4, 1 << 15)] {
            let root = 0x0123_4567_89ab_cdefu64;
            let z = ZSobol::new(spp, res, res, root).unwrap();
            let mut g = root;
            for t in 0..200u32 {
                // the root domain (keys from the table, pairs inside and past it) and others
                g = if t % 2 == 0 { root } else { mix64(g) };
                let (x, y) = ((g as u32) % res, ((g >> 32) as u32) % res);
                let index = if t % 3 == 0 { (g >> 7) as u32 } else { t % (2 * spp) };
                let first = (t % 5) * 3 + if t % 4 == 0 { ROOT_PAIRS as u32 - 2 } else { 0 };
                for s in [Scramble::FastOwen, Scramble::Xor, Scramble::None] {
                    let want: Vec<u32> = (0..4).flat_map(|q| z.pair(x, y, index, shared_pair_key(g, first + q), s)).collect();
                    assert_eq!(z.pair_key(g, first + 3), shared_pair_key(g, first + 3));
                    for q in 0..4 {
                        let pk = shared_pair_key(g, first + q);
                        assert_eq!(z.pair_fast(x, y, index, pk, s), z.pair(x, y, index, pk, s));
                    }
                    assert_eq!(quad_body::<false, PORTABLE>(&z, morton2(x, y), index, g, first, s).to_vec(), want);
                    assert_eq!(z.quad_as::<false>(x, y, index, g, first, s).unwrap().to_vec(), want);
                    let f: Vec<u32> = want.iter().map(|&w| crate::sampler::digits::to_f32(w).to_bits()).collect();
                    assert_eq!(z.quad_as::<true>(x, y, index, g, first, s).unwrap().to_vec(), f);
                }
            }
            assert!(z.quad_as::<false>(0, 0, 0, 1, 0, Scramble::Owen).is_none());
        }
    }

    /// The AVX2 walk gives the portable walk's indices, odd and even log2 spp, on whatever
    /// path `quad_as` takes on the machine running the tests.
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn the_avx2_walk_equals_the_portable_one() {
        if !crate::util::simd::cpu().avx2 {
            return;
        }
        for (spp, res) in [(1u32, 8u32), (2, 8), (16, 256), (32, 64), (4, 1 << 15), (8, 1 << 16)] {
            let z = ZSobol::new(spp, res, res, 7).unwrap();
            let mut g = 0x0123_4567_89ab_cdefu64;
            for _ in 0..500 {
                g = mix64(g);
                let (x, y) = ((g as u32) % res, ((g >> 32) as u32) % res);
                let (m, top) = z.split(morton2(x, y), (g >> 13) as u32 % (3 * spp));
                let keys = [1, 2, 3, 4].map(|j| mix64(g ^ j));
                // SAFETY: the CPU has AVX2 (checked above).
                assert_eq!(unsafe { walk_avx2(&z, m, top, &keys) }, walk(&z, m, top, &keys), "spp {spp} res {res}");
            }
        }
    }

    /// Indices past spp: pass j of the image (indices j spp .. (j + 1) spp of every pixel) is
    /// the j-th contiguous block of the sequence, for odd log2 spp too, and the largest
    /// image's last index stays below 2^64.
    #[test]
    fn later_passes_are_contiguous_blocks() {
        for spp in [1u32, 2, 4, 8] {
            let z = ZSobol::new(spp, 4, 4, 3).unwrap();
            let mut all: Vec<u64> = (0..4).flat_map(|y| (0..4).flat_map(move |x| (0..3 * spp).map(move |i| (x, y, i)))).map(|(x, y, i)| z.index(x, y, i, 9)).collect();
            all.sort();
            assert_eq!(all, (0..3 * 16 * spp as u64).collect::<Vec<_>>(), "spp={spp}");
        }
        let z = ZSobol::new(2, 1 << 16, 1 << 16, 3).unwrap();
        let k = z.index((1 << 16) - 1, (1 << 16) - 1, u32::MAX, 9);
        assert_eq!(k >> 33, (u32::MAX >> 1) as u64); // the pass number, whole, above 33 index bits
        assert_eq!(z.pair_fast(65535, 65535, u32::MAX, 9, Scramble::FastOwen), z.pair(65535, 65535, u32::MAX, 9, Scramble::FastOwen));
    }

    #[test]
    fn morton_interleaves() {
        assert_eq!(morton2(0b11, 0), 0b0101);
        assert_eq!(morton2(0, 0b11), 0b1010);
        assert_eq!(morton2(u32::MAX, u32::MAX), u64::MAX);
    }
}
