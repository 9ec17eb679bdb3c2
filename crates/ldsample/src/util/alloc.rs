//! Output buffers. Large ones ask the kernel for transparent huge pages (as NumPy does), which
//! cuts first-touch page faults 512-fold; the values written are the same either way.

/// Buffers at least this large get the huge-page advice.
const HUGE_MIN_BYTES: usize = 4 << 20;

/// A zero-filled Vec of `len` elements (calloc: fresh pages are not written twice).
pub fn zeroed<T: Copy + Default>(len: usize) -> Vec<T> {
    let v = vec![T::default(); len];
    advise_huge_pages(&v);
    v
}

#[cfg(target_os = "linux")]
fn advise_huge_pages<T>(v: &[T]) {
    const HUGE: usize = 2 << 20;
    let bytes = std::mem::size_of_val(v);
    if bytes < HUGE_MIN_BYTES {
        return;
    }
    let start = v.as_ptr() as usize;
    let lo = start.div_ceil(HUGE) * HUGE;
    let hi = (start + bytes) / HUGE * HUGE;
    if hi > lo {
        // SAFETY: [lo, hi) lies inside the allocation owned by `v`; MADV_HUGEPAGE only changes
        // how the kernel backs those pages, never their contents. Failure is harmless.
        unsafe {
            libc::madvise(lo as *mut libc::c_void, hi - lo, libc::MADV_HUGEPAGE);
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn advise_huge_pages<T>(_v: &[T]) {}
