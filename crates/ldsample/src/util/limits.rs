//! Size checks made before any allocation, so a huge request is an error, not an abort.

use crate::error::{Error, Result};

/// Bytes of memory the system says are available (Linux `MemAvailable`), if it says.
pub fn available_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib.saturating_mul(1024))
}

/// The most bytes one output may take: `LDSAMPLE_MAX_BYTES` if set, else 80% of available memory.
pub fn max_output_bytes() -> u64 {
    if let Ok(v) = std::env::var("LDSAMPLE_MAX_BYTES") {
        if let Ok(b) = v.trim().parse::<u64>() {
            return b;
        }
    }
    match available_memory() {
        Some(avail) => avail / 10 * 8,
        None => 1u64 << 40,
    }
}

/// Checks that an (n, d) array of `elem_bytes`-byte elements can be allocated; returns n * d.
pub fn check_output(n: u64, d: u64, elem_bytes: u64) -> Result<usize> {
    let count = n
        .checked_mul(d)
        .filter(|&c| c <= isize::MAX as u64 / elem_bytes.max(1))
        .ok_or_else(|| Error::too_large(format!("n * d = {n} * {d} overflows; reduce n or d")))?;
    let bytes = count * elem_bytes;
    let limit = max_output_bytes();
    if bytes > limit {
        return Err(Error::too_large(format!(
            "output of n={n} x d={d} ({}) exceeds the memory limit of {} (80% of available memory, \
             or LDSAMPLE_MAX_BYTES); request fewer points or generate in chunks with a start index",
            human_bytes(bytes),
            human_bytes(limit)
        )));
    }
    Ok(count as usize)
}

/// Bytes as a short human string (KiB, MiB, GiB).
pub fn human_bytes(b: u64) -> String {
    const UNITS: [&str; 5] = ["B", "KiB", "MiB", "GiB", "TiB"];
    let mut v = b as f64;
    let mut u = 0;
    while v >= 1024.0 && u + 1 < UNITS.len() {
        v /= 1024.0;
        u += 1;
    }
    if u == 0 {
        format!("{b} B")
    } else {
        format!("{v:.1} {}", UNITS[u])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_is_refused() {
        assert!(check_output(1 << 40, 1 << 30, 8).is_err());
        assert!(check_output(u64::MAX, 2, 8).is_err());
        assert_eq!(check_output(10, 3, 8).unwrap(), 30);
    }
}
