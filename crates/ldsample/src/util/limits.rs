//! Size checks made before any allocation, so a huge request is an error, not an abort.

use crate::error::{Error, Result};

/// A `Key: value kB` line of a /proc file, in bytes.
fn proc_kib(path: &str, key: &str) -> Option<u64> {
    let text = std::fs::read_to_string(path).ok()?;
    let line = text.lines().find(|l| l.starts_with(key))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib.saturating_mul(1024))
}

/// What the address-space limit (`ulimit -v`, RLIMIT_AS) leaves for this process.
fn rlimit_headroom() -> Option<u64> {
    #[cfg(unix)]
    {
        let mut r = libc::rlimit { rlim_cur: 0, rlim_max: 0 };
        // SAFETY: getrlimit only writes the struct we pass.
        if unsafe { libc::getrlimit(libc::RLIMIT_AS, &mut r) } != 0 || r.rlim_cur == libc::RLIM_INFINITY {
            return None;
        }
        let used = proc_kib("/proc/self/status", "VmSize:").unwrap_or(0);
        Some((r.rlim_cur as u64).saturating_sub(used))
    }
    #[cfg(not(unix))]
    None
}

/// What the memory cgroup (v2 `memory.max`, v1 `memory.limit_in_bytes`) leaves, the tightest
/// of this process's group and the root of the mount.
fn cgroup_headroom() -> Option<u64> {
    let groups = std::fs::read_to_string("/proc/self/cgroup").ok()?;
    let mut best: Option<u64> = None;
    let mut consider = |limit: &str, usage: &str| {
        let read = |p: &str| std::fs::read_to_string(p).ok().and_then(|s| s.trim().parse::<u64>().ok());
        if let (Some(l), u) = (read(limit), read(usage).unwrap_or(0)) {
            if l < (1u64 << 60) {
                let h = l.saturating_sub(u);
                best = Some(best.map_or(h, |b: u64| b.min(h)));
            }
        }
    };
    for line in groups.lines() {
        let mut parts = line.splitn(3, ':');
        let (_, controllers, path) = (parts.next(), parts.next().unwrap_or(""), parts.next().unwrap_or("/"));
        if controllers.is_empty() {
            for dir in [format!("/sys/fs/cgroup{path}"), "/sys/fs/cgroup".into()] {
                consider(&format!("{dir}/memory.max"), &format!("{dir}/memory.current"));
            }
        } else if controllers.split(',').any(|c| c == "memory") {
            for dir in [format!("/sys/fs/cgroup/memory{path}"), "/sys/fs/cgroup/memory".into()] {
                consider(&format!("{dir}/memory.limit_in_bytes"), &format!("{dir}/memory.usage_in_bytes"));
            }
        }
    }
    best
}

/// Bytes of memory this process may really use: the least of what the system says is
/// available (Linux `MemAvailable`), what `ulimit -v` leaves and what the cgroup leaves.
pub fn available_memory() -> Option<u64> {
    [proc_kib("/proc/meminfo", "MemAvailable:"), rlimit_headroom(), cgroup_headroom()].into_iter().flatten().min()
}

/// The most bytes one output may take: `LDSAMPLE_MAX_BYTES` if set (an error if it is not a
/// byte count), else 80% of the memory the process may use.
pub fn max_output_bytes() -> Result<u64> {
    if let Ok(v) = std::env::var("LDSAMPLE_MAX_BYTES") {
        return v
            .trim()
            .parse::<u64>()
            .map_err(|_| Error::invalid(format!("LDSAMPLE_MAX_BYTES={v:?} is not a byte count; give a whole number of bytes, such as 4000000000")));
    }
    Ok(match available_memory() {
        Some(avail) => avail / 10 * 8,
        None => 1u64 << 40,
    })
}

/// Checks that an (n, d) array of `elem_bytes`-byte elements can be allocated; returns n * d.
pub fn check_output(n: u64, d: u64, elem_bytes: u64) -> Result<usize> {
    let count = n
        .checked_mul(d)
        .filter(|&c| c <= isize::MAX as u64 / elem_bytes.max(1))
        .ok_or_else(|| Error::too_large(format!("n * d = {n} * {d} overflows; reduce n or d")))?;
    let bytes = count * elem_bytes;
    let limit = max_output_bytes()?;
    if bytes > limit {
        return Err(Error::too_large(format!(
            "output of n={n} x d={d} ({}) exceeds the memory limit of {} (80% of the memory this process may use: \
             available memory, ulimit -v and the cgroup limit; or LDSAMPLE_MAX_BYTES); request fewer points or dimensions, or generate in chunks (points(..., start=), --start)",
            human_bytes(bytes),
            human_bytes(limit)
        )));
    }
    Ok(count as usize)
}

/// Checks that an internal table of `elems` elements of `elem_bytes` bytes (a permutation, a
/// point list a construction builds before any output) fits the same memory limit as outputs.
pub fn check_table(what: &str, elems: u64, elem_bytes: u64) -> Result<()> {
    let bytes = elems.checked_mul(elem_bytes).filter(|&b| b <= isize::MAX as u64);
    let limit = max_output_bytes()?;
    match bytes {
        Some(b) if b <= limit => Ok(()),
        _ => Err(Error::too_large(format!(
            "{what} needs {} of working memory, above the limit of {} (80% of the memory this process may use, or LDSAMPLE_MAX_BYTES); use a smaller set",
            bytes.map_or("more than 2^63 bytes".into(), human_bytes),
            human_bytes(limit)
        ))),
    }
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
