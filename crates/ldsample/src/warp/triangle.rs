//! The planar triangle: Turk's map (uniform by area), its inverse and its density.

use crate::util::vec3::{add, cross, dot, scale, sub, V3};
use crate::warp::common::clamp01;

/// Uniform planar triangle (Turk): barycentrics (1 - sqrt u, sqrt u (1 - v), sqrt u v).
pub fn triangle(u: [f64; 2], a: V3, b: V3, c: V3) -> V3 {
    let su = clamp01(u[0]).sqrt();
    let v = clamp01(u[1]);
    add(add(scale(a, 1.0 - su), scale(b, su * (1.0 - v))), scale(c, su * v))
}

/// The inverse of `triangle`.
pub fn triangle_inverse(p: V3, a: V3, b: V3, c: V3) -> [f64; 2] {
    // barycentric coordinates by areas
    let n = cross(sub(b, a), sub(c, a));
    let nn = dot(n, n);
    if nn == 0.0 {
        return [0.0, 0.0];
    }
    let wb = dot(cross(sub(p, a), sub(c, a)), n) / nn;
    let wc = dot(cross(sub(b, a), sub(p, a)), n) / nn;
    let s = wb + wc; // = sqrt(u)
    [clamp01(s * s), if s > 0.0 { clamp01(wc / s) } else { 0.0 }]
}

/// The area of the triangle abc.
pub fn triangle_area(a: V3, b: V3, c: V3) -> f64 {
    let n = cross(sub(b, a), sub(c, a));
    0.5 * dot(n, n).sqrt()
}

/// The density of `triangle` per unit area: 1 / area (0 for a degenerate triangle).
pub fn triangle_pdf(a: V3, b: V3, c: V3) -> f64 {
    let m = triangle_area(a, b, c);
    if m > 0.0 {
        1.0 / m
    } else {
        0.0
    }
}
