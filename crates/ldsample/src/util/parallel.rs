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
    out.par_chunks_mut(chunk_len).enumerate().for_each(|(c, chunk)| {
        if !crate::util::cancel::requested() {
            fill((c * rows_per_chunk) as u64, chunk)
        }
    });
}

/// The most worker threads one call may ask for.
pub const MAX_WORKERS: usize = 1024;

/// The global pool, built once by us (not lazily by rayon, which panics on a bad
/// `RAYON_NUM_THREADS`): its thread count, or why it could not be built.
fn global_pool() -> std::result::Result<usize, String> {
    static POOL: std::sync::OnceLock<std::result::Result<usize, String>> = std::sync::OnceLock::new();
    POOL.get_or_init(|| {
        let threads = match std::env::var("RAYON_NUM_THREADS") {
            Err(_) => None,
            Ok(v) => match v.trim().parse::<usize>() {
                Ok(0) => Some(std::thread::available_parallelism().map_or(1, |c| c.get())), // all cores
                Ok(k) if k <= MAX_WORKERS => Some(k),
                _ => {
                    // build the default pool anyway, so that rayon never reads the bad value
                    let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
                    let _ = rayon::ThreadPoolBuilder::new().num_threads(cores).build_global();
                    return Err(format!("RAYON_NUM_THREADS={v:?} is not a thread count; allowed 0 (all cores) or 1..={MAX_WORKERS}"));
                }
            },
        };
        let mut b = rayon::ThreadPoolBuilder::new();
        if let Some(k) = threads {
            b = b.num_threads(k);
        }
        match b.build_global() {
            Ok(()) => Ok(rayon::current_num_threads()),
            // already built (by an earlier caller in this process): use it
            Err(_) => Ok(rayon::current_num_threads()),
        }
    })
    .clone()
}

/// Builds the global pool now (before anything parallel runs) and says whether the thread
/// count the environment asks for is valid.
pub fn check_pool() -> Result<()> {
    global_pool().map(|_| ()).map_err(Error::invalid)
}

/// The message of a caught panic.
fn panic_message(p: Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` on a pool of `workers` threads (None: the global pool, all cores). A bad thread
/// count, a pool that cannot start, or a panic inside `f` become errors, never a crash.
pub fn with_workers<R: Send>(workers: Option<usize>, f: impl FnOnce() -> R + Send) -> Result<R> {
    let run = |f: Box<dyn FnOnce() -> R + Send + '_>| {
        let (r, interrupted) = crate::util::cancel::interruptible(|| std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)));
        if interrupted {
            return Err(Error::Interrupted("interrupted (Ctrl-C)".into()));
        }
        r.map_err(|p| Error::failed(format!("internal error (a bug: please report it): {}", panic_message(p))))
    };
    match workers {
        None => {
            global_pool().map_err(Error::invalid)?;
            run(Box::new(f))
        }
        Some(0) => Err(Error::invalid("workers must be >= 1 (or None for all cores)")),
        Some(k) if k > MAX_WORKERS => Err(Error::invalid(format!("workers = {k} is too many; allowed 1..={MAX_WORKERS} (or None for all cores)"))),
        Some(k) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(k)
                .build()
                .map_err(|e| Error::failed(format!("could not start {k} worker threads: {e}")))?;
            pool.install(|| run(Box::new(f)))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_counts_and_panics_are_errors() {
        assert!(with_workers(Some(MAX_WORKERS + 1), || 1).unwrap_err().message().contains("too many"));
        assert!(with_workers(Some(0), || 1).is_err());
        let e = with_workers(Some(1), || -> u32 { panic!("boom") }).unwrap_err();
        assert!(e.message().contains("boom") && e.message().contains("internal error"), "{e}");
        assert_eq!(with_workers(None, || 7).unwrap(), 7);
        let e = with_workers(Some(1), || crate::util::cancel::request_for_test()).unwrap_err();
        assert!(matches!(e, Error::Interrupted(_)));
        assert_eq!(with_workers(Some(1), || 8).unwrap(), 8); // the flag does not outlive the call
    }
}
