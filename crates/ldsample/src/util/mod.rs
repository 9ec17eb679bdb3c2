//! Machinery every layer shares and no user needs: words, hashing and the purpose keys,
//! PCG64, double-double sums, SIMD dispatch, small vector algebra, parallel fills, size limits
//! and buffer allocation.

pub(crate) mod alloc;
pub(crate) mod cancel;
pub(crate) mod dd;
pub(crate) mod hash;
pub(crate) mod limits;
pub(crate) mod parallel;
pub(crate) mod pcg;
pub(crate) mod progress;
pub(crate) mod simd;
pub(crate) mod vec3;
pub(crate) mod word;
