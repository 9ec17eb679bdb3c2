//! Output buffers. Large ones ask the kernel for transparent huge pages (as NumPy does), which
//! cuts first-touch page faults 512-fold; the values written are the same either way.

/// Buffers at least this large get the huge-page advice.
const HUGE_MIN_BYTES: usize = 4 << 20;

/// A zero-filled Vec of `len` elements (calloc: fresh pages are not written twice), or an
/// error when the allocator refuses (never an abort). `T` must be a plain number type whose
/// all-zero bytes are its zero (f32, f64, u32, u64).
pub fn zeroed<T: Copy + Default>(len: usize) -> crate::error::Result<Vec<T>> {
    let layout = std::alloc::Layout::array::<T>(len).map_err(|_| crate::error::Error::too_large(format!("a buffer of {len} elements does not fit the address space")))?;
    if layout.size() == 0 {
        return Ok(Vec::new());
    }
    // SAFETY: the layout is nonzero; a null result is handled; the buffer is zeroed, which is a
    // valid value of every type this is used with, and the Vec takes ownership with the same
    // layout (capacity = len) the allocation was made with.
    let v = unsafe {
        let p = std::alloc::alloc_zeroed(layout) as *mut T;
        if p.is_null() {
            return Err(crate::error::Error::too_large(format!(
                "could not allocate {} for the output (the system refused); request fewer points",
                crate::util::limits::human_bytes(layout.size() as u64)
            )));
        }
        Vec::from_raw_parts(p, len, len)
    };
    advise_huge_pages(&v);
    Ok(v)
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
