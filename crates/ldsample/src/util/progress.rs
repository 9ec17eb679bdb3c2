//! Progress of the running call, for a bar the caller draws: long loops announce their units
//! of work (`expect`) and count them off (`advance`), two relaxed atomic adds; a binding reads
//! `snapshot` from another thread every ~100 ms. The counters are reset by the outermost
//! interruptible call, so they describe that call; two calls running at once from different
//! threads share them (the bar is then approximate, the results never are).

use std::sync::atomic::{AtomicU64, Ordering};

static DONE: AtomicU64 = AtomicU64::new(0);
static TOTAL: AtomicU64 = AtomicU64::new(0);

/// Announces `units` more units of work in the running call.
#[inline]
pub(crate) fn expect(units: u64) {
    TOTAL.fetch_add(units, Ordering::Relaxed);
}

/// Counts `units` units of work as finished.
#[inline]
pub(crate) fn advance(units: u64) {
    DONE.fetch_add(units, Ordering::Relaxed);
}

/// (finished, announced) units of the running call; (0, 0) when it reports none.
pub fn snapshot() -> (u64, u64) {
    let total = TOTAL.load(Ordering::Relaxed);
    (DONE.load(Ordering::Relaxed).min(total), total)
}

/// Starts a new call's count (called by the outermost interruptible call).
pub(crate) fn reset() {
    DONE.store(0, Ordering::Relaxed);
    TOTAL.store(0, Ordering::Relaxed);
}

#[cfg(test)]
mod tests {
    /// The counters are process-wide and other tests running at the same time add to them, so
    /// an attempt may see their units; the counting is right when one attempt sees exactly its
    /// own (a broken count or clamp fails every attempt).
    #[test]
    fn counts_within_a_call_and_never_past_the_total() {
        let mut seen = Vec::new();
        for _ in 0..200 {
            let r = crate::util::parallel::with_workers(Some(2), || {
                super::reset();
                super::expect(10);
                super::advance(4);
                let a = super::snapshot();
                super::advance(100);
                (a, super::snapshot())
            })
            .unwrap();
            if r == ((4, 10), (10, 10)) {
                return;
            }
            seen.push(r);
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        panic!("no attempt counted only its own units: {:?}", &seen[..5]);
    }
}
