//! The C ABI of ldsample's per-sample samplers (`include/ldsample.h`, generated from this file
//! by cbindgen and checked by a test).
//!
//! A sampler is an opaque handle built once by name; a pixel is a plain struct the renderer
//! keeps by value; every sample is one call that returns a status. No panic crosses the
//! boundary: each entry point catches it and reports `LDSAMPLE_STATUS_INTERNAL` with a message.
//!
//! ```text
//! ldsample_sampler *s = ldsample_sampler_new("zsobol", 7, "spp=16 width=640 height=480");
//! if (!s) { fprintf(stderr, "%s\n", ldsample_last_error()); return 1; }
//! ldsample_pixel px;
//! ldsample_pixel_start(s, x, y, &px);
//! float uv[2];
//! ldsample_get2(&px, index, 0, uv);        /* position inside the pixel */
//! ldsample_pixel light = ldsample_pixel_domain(&px, 42); /* a named, decorrelated domain */
//! ldsample_sampler_free(s);
//! ```
#![allow(non_camel_case_types)]

use ldsample::sampler::{digits, RawPixel, Sampler};
use ldsample::{Error, Params, Value};
use std::cell::RefCell;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// What a call returned.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ldsample_status {
    /// Success.
    Ok = 0,
    /// An argument outside what the sampler accepts (the message names the range).
    InvalidArgument = 1,
    /// An unknown sampler, parameter or scramble name (the message lists the allowed ones).
    UnknownName = 2,
    /// A request too large for memory or the index range.
    TooLarge = 3,
    /// A construction that could not finish.
    Failed = 4,
    /// A null pointer where a value was required.
    NullPointer = 5,
    /// A bug inside ldsample (a caught panic): please report the message.
    Internal = 6,
}

/// A sampler built by name: immutable, safe to share between threads.
pub struct ldsample_sampler {
    inner: Sampler,
}

/// One pixel of a sampler, kept by value by the renderer; `sampler` must outlive it.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct ldsample_pixel {
    /// The sampler the pixel belongs to.
    pub sampler: *const ldsample_sampler,
    /// Pixel column.
    pub x: u32,
    /// Pixel row.
    pub y: u32,
    /// Per-pixel key (opaque).
    pub key: u64,
    /// Key shared by all pixels (opaque).
    pub global: u64,
    /// Domain (opaque; 0 outside any).
    pub domain: u64,
    /// The pixel's first index (opaque; Halton).
    pub base: u64,
}

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

fn set_error(msg: &str) {
    let c = CString::new(msg.replace('\0', " ")).unwrap_or_default();
    LAST_ERROR.with(|e| *e.borrow_mut() = c);
}

fn status_of(e: &Error) -> ldsample_status {
    set_error(e.message());
    match e {
        Error::InvalidArgument(_) => ldsample_status::InvalidArgument,
        Error::UnknownName(_) => ldsample_status::UnknownName,
        Error::TooLarge(_) => ldsample_status::TooLarge,
        Error::Failed(_) | Error::Interrupted(_) => ldsample_status::Failed,
    }
}

/// Runs `f`, turning a panic into `Internal` with its message.
fn guarded(f: impl FnOnce() -> ldsample_status) -> ldsample_status {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(s) => s,
        Err(p) => {
            let msg = p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_default();
            set_error(&format!("internal error (a bug: please report it): {msg}"));
            ldsample_status::Internal
        }
    }
}

/// "key=value" pairs separated by spaces or commas.
fn parse_params(text: &str) -> Result<Params, Error> {
    let mut p = Params::new();
    for item in text.split(|c: char| c == ',' || c.is_whitespace()).filter(|s| !s.is_empty()) {
        let (k, v) = item.split_once('=').ok_or_else(|| Error::invalid(format!("parameter {item:?} is not key=value (for example \"spp=16 width=640\")")))?;
        let value = v.parse::<i64>().map(Value::Int).unwrap_or_else(|_| Value::Str(v.to_string()));
        p.insert(k.to_string(), value);
    }
    Ok(p)
}

unsafe fn str_arg<'a>(p: *const c_char, what: &str) -> Result<&'a str, ldsample_status> {
    if p.is_null() {
        set_error(&format!("{what} is a null pointer"));
        return Err(ldsample_status::NullPointer);
    }
    CStr::from_ptr(p).to_str().map_err(|_| {
        set_error(&format!("{what} is not UTF-8"));
        ldsample_status::InvalidArgument
    })
}

/// The library version, e.g. "0.1.0" (a static string).
#[no_mangle]
pub extern "C" fn ldsample_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr() as *const c_char
}

/// The message of the last failed call on this thread ("" if none); valid until the next
/// failing call on the same thread.
#[no_mangle]
pub extern "C" fn ldsample_last_error() -> *const c_char {
    LAST_ERROR.with(|e| e.borrow().as_ptr())
}

/// The sampler names, comma-separated (a static string).
#[no_mangle]
pub extern "C" fn ldsample_sampler_names() -> *const c_char {
    static NAMES: std::sync::OnceLock<CString> = std::sync::OnceLock::new();
    NAMES.get_or_init(|| CString::new(ldsample::sampler::names().join(",")).unwrap_or_default()).as_ptr()
}

/// Builds the sampler `name` under `seed` with parameters "spp=16 width=640 height=480
/// scramble=fast-owen dims=64" (any subset; NULL or "" for the defaults). Returns NULL on
/// error, with the reason in `ldsample_last_error()`.
///
/// # Safety
/// `name` and `params` (if not NULL) are NUL-terminated strings.
#[no_mangle]
pub unsafe extern "C" fn ldsample_sampler_new(name: *const c_char, seed: u64, params: *const c_char) -> *mut ldsample_sampler {
    let mut out: *mut ldsample_sampler = std::ptr::null_mut();
    let _ = guarded(|| {
        let name = match str_arg(name, "name") {
            Ok(n) => n,
            Err(s) => return s,
        };
        let text = if params.is_null() { "" } else {
            match str_arg(params, "params") {
                Ok(t) => t,
                Err(s) => return s,
            }
        };
        match parse_params(text).and_then(|p| Sampler::new(name, seed, &p)) {
            Ok(s) => {
                out = Box::into_raw(Box::new(ldsample_sampler { inner: s }));
                ldsample_status::Ok
            }
            Err(e) => status_of(&e),
        }
    });
    out
}

/// Frees a sampler (NULL is ignored). Pixels of it must not be used afterwards.
///
/// # Safety
/// `s` came from `ldsample_sampler_new` and is freed once.
#[no_mangle]
pub unsafe extern "C" fn ldsample_sampler_free(s: *mut ldsample_sampler) {
    if !s.is_null() {
        drop(Box::from_raw(s));
    }
}

/// The largest sample index + 1 the sampler answers (0 for a NULL sampler).
///
/// # Safety
/// `s` is a live sampler or NULL.
#[no_mangle]
pub unsafe extern "C" fn ldsample_sampler_max_index(s: *const ldsample_sampler) -> u64 {
    s.as_ref().map_or(0, |s| s.inner.max_index())
}

/// The largest dimension + 1 the sampler answers (0 for a NULL sampler).
///
/// # Safety
/// `s` is a live sampler or NULL.
#[no_mangle]
pub unsafe extern "C" fn ldsample_sampler_max_dims(s: *const ldsample_sampler) -> u64 {
    s.as_ref().map_or(0, |s| s.inner.max_dims())
}

fn raw(p: &ldsample_pixel) -> RawPixel {
    RawPixel { x: p.x, y: p.y, key: p.key, global: p.global, domain: p.domain, base: p.base }
}

fn from_raw(s: *const ldsample_sampler, r: RawPixel) -> ldsample_pixel {
    ldsample_pixel { sampler: s, x: r.x, y: r.y, key: r.key, global: r.global, domain: r.domain, base: r.base }
}

/// Starts pixel (x, y): its keys are hashed once here, so each sample after is cheap.
///
/// # Safety
/// `s` is a live sampler, `out` points to writable memory.
#[no_mangle]
pub unsafe extern "C" fn ldsample_pixel_start(s: *const ldsample_sampler, x: u32, y: u32, out: *mut ldsample_pixel) -> ldsample_status {
    guarded(|| {
        let (Some(sampler), false) = (s.as_ref(), out.is_null()) else {
            set_error("ldsample_pixel_start: sampler or out is a null pointer");
            return ldsample_status::NullPointer;
        };
        if let Err(e) = sampler.inner.check(x as u64, y as u64, 0, 0) {
            return status_of(&e);
        }
        *out = from_raw(s, sampler.inner.pixel(x, y).to_raw());
        ldsample_status::Ok
    })
}

/// The same pixel in the domain named `key` (decorrelated from every other domain).
///
/// # Safety
/// `p` points to a pixel of a live sampler.
#[no_mangle]
pub unsafe extern "C" fn ldsample_pixel_domain(p: *const ldsample_pixel, key: u64) -> ldsample_pixel {
    let p = *p;
    match p.sampler.as_ref() {
        Some(s) => from_raw(p.sampler, s.inner.from_raw(raw(&p)).domain(key).to_raw()),
        None => p,
    }
}

#[inline(always)]
unsafe fn with_pixel(p: *const ldsample_pixel, index: u32, dim: u32, f: impl FnOnce(ldsample::sampler::Pixel<'_>)) -> ldsample_status {
    let Some(p) = p.as_ref() else {
        set_error("pixel is a null pointer");
        return ldsample_status::NullPointer;
    };
    let Some(s) = p.sampler.as_ref() else {
        set_error("the pixel's sampler is a null pointer (call ldsample_pixel_start)");
        return ldsample_status::NullPointer;
    };
    let s = &s.inner;
    if index as u64 >= s.max_index() || dim as u64 >= s.max_dims() {
        if let Err(e) = s.check(p.x as u64, p.y as u64, index as u64, dim as u64) {
            return status_of(&e);
        }
    }
    guarded(|| {
        f(s.from_raw(raw(p)));
        ldsample_status::Ok
    })
}

/// Dimension `dim` of sample `index` in [0, 1) as a float (the top 24 bits of the 0.32
/// word, rounded toward zero: never 1.0).
///
/// # Safety
/// `p` points to a pixel of a live sampler, `out` to a float.
#[no_mangle]
pub unsafe extern "C" fn ldsample_get(p: *const ldsample_pixel, index: u32, dim: u32, out: *mut f32) -> ldsample_status {
    if out.is_null() {
        set_error("out is a null pointer");
        return ldsample_status::NullPointer;
    }
    with_pixel(p, index, dim, |px| *out = px.get(index, dim))
}

/// Dimensions `dim`, `dim + 1` of sample `index` as two floats (one 2D decision).
///
/// # Safety
/// `p` points to a pixel of a live sampler, `out` to two floats.
#[no_mangle]
pub unsafe extern "C" fn ldsample_get2(p: *const ldsample_pixel, index: u32, dim: u32, out: *mut f32) -> ldsample_status {
    if out.is_null() {
        set_error("out is a null pointer");
        return ldsample_status::NullPointer;
    }
    if let Some(s) = p.as_ref().and_then(|p| p.sampler.as_ref()) {
        if dim as u64 + 1 >= s.inner.max_dims() {
            return status_of(&Error::invalid(format!("{}: dimensions {dim} and {} are out of range; allowed 0..{} (raise dims=)", s.inner.info().name, dim + 1, s.inner.max_dims())));
        }
    }
    with_pixel(p, index, dim, |px| {
        let v = px.get2(index, dim);
        *out = v[0];
        *out.add(1) = v[1];
    })
}

/// Dimensions `dim .. dim + 8` (four 2D decisions, `dim` even) of sample `index` as eight
/// floats in one call: the same values as four `ldsample_get2` calls, computed together (in
/// vector lanes for the padded Sobol samplers, pmj02/pmj02bn, ZSobol and the lattice; 2x to
/// 3.5x less time per value than four `ldsample_get2` calls in the core's render-loop
/// benchmark).
///
/// # Safety
/// `p` points to a pixel of a live sampler, `out` to eight floats.
#[no_mangle]
pub unsafe extern "C" fn ldsample_get8(p: *const ldsample_pixel, index: u32, dim: u32, out: *mut f32) -> ldsample_status {
    if out.is_null() {
        set_error("out is a null pointer");
        return ldsample_status::NullPointer;
    }
    if let Some(s) = p.as_ref().and_then(|p| p.sampler.as_ref()) {
        if dim & 1 != 0 || dim as u64 + 7 >= s.inner.max_dims() {
            return status_of(&Error::invalid(format!(
                "{}: ldsample_get8 takes an even first dimension with dimensions {dim}..{} in range; allowed 0..{} (raise dims=)",
                s.inner.info().name,
                dim as u64 + 7,
                s.inner.max_dims()
            )));
        }
    }
    with_pixel(p, index, dim, |px| {
        let v = px.get8(index, dim);
        std::ptr::copy_nonoverlapping(v.as_ptr(), out, 8);
    })
}

/// Dimension `dim` of sample `index` as the 0.32 fixed-point word (value = word / 2^32).
///
/// # Safety
/// `p` points to a pixel of a live sampler, `out` to a uint32_t.
#[no_mangle]
pub unsafe extern "C" fn ldsample_get_u32(p: *const ldsample_pixel, index: u32, dim: u32, out: *mut u32) -> ldsample_status {
    if out.is_null() {
        set_error("out is a null pointer");
        return ldsample_status::NullPointer;
    }
    with_pixel(p, index, dim, |px| *out = px.get_u32(index, dim))
}

/// Dimension `dim` of sample `index` as a double (word / 2^32, exact).
///
/// # Safety
/// `p` points to a pixel of a live sampler, `out` to a double.
#[no_mangle]
pub unsafe extern "C" fn ldsample_get_f64(p: *const ldsample_pixel, index: u32, dim: u32, out: *mut f64) -> ldsample_status {
    if out.is_null() {
        set_error("out is a null pointer");
        return ldsample_status::NullPointer;
    }
    with_pixel(p, index, dim, |px| *out = digits::to_f64(px.get_u32(index, dim)))
}

/// Every sample of the width x height pixels at (x0, y0) into `out`, laid out
/// [height][width][spp][dims] (len floats), on all cores; equal to the per-sample calls.
///
/// # Safety
/// `s` is a live sampler, `out` holds `len` floats.
#[no_mangle]
pub unsafe extern "C" fn ldsample_fill(s: *const ldsample_sampler, x0: u32, y0: u32, width: u32, height: u32, spp: u32, dims: u32, out: *mut f32, len: usize) -> ldsample_status {
    guarded(|| {
        let (Some(s), false) = (s.as_ref(), out.is_null()) else {
            set_error("ldsample_fill: sampler or out is a null pointer");
            return ldsample_status::NullPointer;
        };
        let buf = std::slice::from_raw_parts_mut(out, len);
        match s.inner.fill((x0, y0), (width, height), spp, dims, buf) {
            Ok(()) => ldsample_status::Ok,
            Err(e) => status_of(&e),
        }
    })
}
