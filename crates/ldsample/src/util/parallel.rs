//! Parallel filling of (n, d) row-major buffers. Every value is a pure function of its point
//! index, so the result is the same for any number of threads or chunk size.

use crate::error::{Error, Result};

/// Points per parallel task; large enough to amortise a random-access start.
const CHUNK_POINTS: usize = 1 << 14;

/// Fills `out` (n rows of d values) by calling `fill(first_point, rows)` on disjoint chunks.
pub fn par_rows<T: Send, F>(out: &mut [T], d: usize, fill: F)
where
    F: Fn(u64, &mut [T]) + Sync,
{
    use rayon::prelude::*;
    if d == 0 || out.is_empty() {
        return;
    }
    let rows_per_chunk = (CHUNK_POINTS / d.max(1)).max(64);
    let chunk_len = rows_per_chunk * d;
    if out.len() <= chunk_len {
        fill(0, out);
        return;
    }
    out.par_chunks_mut(chunk_len)
        .enumerate()
        .for_each(|(c, chunk)| fill((c * rows_per_chunk) as u64, chunk));
}

/// Runs `f` on a pool of `workers` threads (None: the global pool, all cores).
pub fn with_workers<R: Send>(workers: Option<usize>, f: impl FnOnce() -> R + Send) -> Result<R> {
    match workers {
        None => Ok(f()),
        Some(0) => Err(Error::invalid("workers must be >= 1 (or None for all cores)")),
        Some(k) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(k)
                .build()
                .map_err(|e| Error::failed(format!("could not start {k} worker threads: {e}")))?;
            Ok(pool.install(f))
        }
    }
}
