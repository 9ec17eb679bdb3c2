//! Number theory behind the constructions: radical inverses and primes, Sobol direction
//! numbers, polynomials over GF(2), integer factoring, and the FFT of the fast CBC search.

pub mod directions;
pub mod factor;
pub mod fft;
pub mod gf2;
pub mod intmath;
pub mod radical;
