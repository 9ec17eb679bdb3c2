//! The integer word of a base-2 digital construction (32 or 64 bits), and how words and
//! floats are stored into output buffers.

use std::ops::{BitAnd, BitXor, BitXorAssign, Shl, Shr};

/// A u32 or u64 holding base-2 digits, most significant digit first.
pub trait Word:
    Copy
    + Send
    + Sync
    + Default
    + Eq
    + std::fmt::Debug
    + BitXor<Output = Self>
    + BitXorAssign
    + BitAnd<Output = Self>
    + Shl<u32, Output = Self>
    + Shr<u32, Output = Self>
    + 'static
{
    /// Bits in the word.
    const BITS: u32;
    /// The word 1.
    const ONE: Self;
    /// The low BITS bits of x.
    fn from_u64(x: u64) -> Self;
    /// The word as a u64.
    fn to_u64(self) -> u64;
    /// Set bits.
    fn count_ones(self) -> u32;
}

impl Word for u32 {
    const BITS: u32 = 32;
    const ONE: Self = 1;
    #[inline(always)]
    fn from_u64(x: u64) -> Self {
        x as u32
    }
    #[inline(always)]
    fn to_u64(self) -> u64 {
        self as u64
    }
    #[inline(always)]
    fn count_ones(self) -> u32 {
        u32::count_ones(self)
    }
}

impl Word for u64 {
    const BITS: u32 = 64;
    const ONE: Self = 1;
    #[inline(always)]
    fn from_u64(x: u64) -> Self {
        x
    }
    #[inline(always)]
    fn to_u64(self) -> u64 {
        self
    }
    #[inline(always)]
    fn count_ones(self) -> u32 {
        u64::count_ones(self)
    }
}

/// An output element that a word of type W can be stored into.
///
/// Floats take the top 53 (f64) or 24 (f32) bits, so a stored value is always < 1.
pub trait FromWord<W: Word>: Copy + Send + Sync {
    /// The word stored as this type.
    fn from_word(w: W) -> Self;
}

impl FromWord<u32> for f64 {
    #[inline(always)]
    fn from_word(w: u32) -> f64 {
        w as f64 * (1.0 / 4_294_967_296.0)
    }
}
impl FromWord<u64> for f64 {
    #[inline(always)]
    fn from_word(w: u64) -> f64 {
        (w >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }
}
impl FromWord<u32> for f32 {
    #[inline(always)]
    fn from_word(w: u32) -> f32 {
        (w >> 8) as f32 * (1.0 / 16_777_216.0)
    }
}
impl FromWord<u64> for f32 {
    #[inline(always)]
    fn from_word(w: u64) -> f32 {
        (w >> 40) as f32 * (1.0 / 16_777_216.0)
    }
}
impl FromWord<u32> for u32 {
    #[inline(always)]
    fn from_word(w: u32) -> u32 {
        w
    }
}
impl FromWord<u64> for u64 {
    #[inline(always)]
    fn from_word(w: u64) -> u64 {
        w
    }
}

/// An output element that a double in [0, 1) can be stored into without reaching 1.
pub trait FromUnit: Copy + Send + Sync {
    /// x in [0, 1) stored as this type, still below 1.
    fn from_unit(x: f64) -> Self;
}

impl FromUnit for f64 {
    #[inline(always)]
    fn from_unit(x: f64) -> f64 {
        x
    }
}

impl FromUnit for f32 {
    /// Rounds toward zero, so values just below 1 stay below 1 (nearest rounding would give 1.0).
    #[inline(always)]
    fn from_unit(x: f64) -> f32 {
        let f = x as f32;
        if f as f64 > x {
            f.next_down()
        } else {
            f
        }
    }
}
