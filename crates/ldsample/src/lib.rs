//! ldsample: low-discrepancy sequences, their randomizations and the baselines they are
//! measured against, for image synthesis.
//!
//! Layers: `directions` / `radical` (the constructions' number theory), `sobol` / `halton` /
//! `baseline` / `poisson` (the generators), `scramble` (randomizers, kept separate from the
//! sequences), `generator` (one entry point by name, used by the bindings and the CLI).

pub mod alloc;
pub mod baseline;
pub mod directions;
pub mod dd;
pub mod discrepancy;
pub mod error;
pub mod extreme;
pub mod factor;
pub mod fft;
pub mod gf2;
pub mod gfsr;
pub mod gfsr_set;
pub mod generator;
pub mod halton;
pub mod l2;
pub mod l2_direct;
pub mod lattice;
pub mod limits;
pub mod netq;
pub mod parallel;
pub mod pixel;
pub mod poisson;
pub mod radical;
pub mod render;
pub mod rng;
pub mod scramble;
pub mod sobol;
pub mod spectrum;
pub mod sphere;
pub mod star2d_blocked;
pub mod star_bound;
pub mod warps;
pub mod word;

pub use error::{Error, Result};
pub use generator::{catalogue, points, Generator, GeneratorInfo, Output, Params, Value};
