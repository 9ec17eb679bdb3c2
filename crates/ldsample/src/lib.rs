//! ldsample: low-discrepancy sequences, their randomizations and the baselines they are
//! measured against, for image synthesis.

pub(crate) mod util;
pub mod arith;
pub mod error;
pub mod metrics;
pub mod pixel;
pub mod randomize;
pub mod registry;
pub mod render;
pub mod search;
pub mod seq;
pub mod warp;

pub use error::{Error, Result};

/// Process-level services the bindings and the CLI need: worker pools, the memory guard and
/// large output buffers.
pub mod runtime {
    pub use crate::util::alloc::zeroed;
    pub use crate::util::limits::{check_output, max_output_bytes};
    pub use crate::util::parallel::with_workers;
}
pub use registry::{catalogue, points, Generator, GeneratorInfo, Output, Params, Value};
