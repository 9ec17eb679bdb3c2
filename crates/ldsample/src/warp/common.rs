//! Small numeric guards the warps share.

#[inline]
pub(crate) fn clamp01(x: f64) -> f64 {
    x.clamp(0.0, 1.0)
}
#[inline]
pub(crate) fn safe_sqrt(x: f64) -> f64 {
    x.max(0.0).sqrt()
}
