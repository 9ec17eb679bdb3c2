//! Directions: the uniform sphere and hemisphere, the cosine-weighted hemisphere and the
//! uniform cone, each with its inverse and its density per solid angle.

use crate::util::vec3::V3;
use crate::warp::common::{clamp01, safe_sqrt};
use crate::warp::disk::{concentric_disk, concentric_disk_inverse};
use std::f64::consts::PI;

/// Uniform sphere (Archimedes): z = 1 - 2u, phi = 2 pi v. pdf = 1/(4 pi).
pub fn uniform_sphere(u: [f64; 2]) -> V3 {
    let z = 1.0 - 2.0 * clamp01(u[0]);
    let r = safe_sqrt(1.0 - z * z);
    let phi = 2.0 * PI * clamp01(u[1]);
    [r * phi.cos(), r * phi.sin(), z]
}

fn phi_unit(d: V3) -> f64 {
    let p = d[1].atan2(d[0]);
    (if p < 0.0 { p + 2.0 * PI } else { p }) / (2.0 * PI)
}

/// The inverse of `uniform_sphere`.
pub fn uniform_sphere_inverse(d: V3) -> [f64; 2] {
    [clamp01((1.0 - d[2]) / 2.0), phi_unit(d)]
}

/// Uniform hemisphere about +z: z = u. pdf = 1/(2 pi).
pub fn uniform_hemisphere(u: [f64; 2]) -> V3 {
    let z = clamp01(u[0]);
    let r = safe_sqrt(1.0 - z * z);
    let phi = 2.0 * PI * clamp01(u[1]);
    [r * phi.cos(), r * phi.sin(), z]
}

/// The inverse of `uniform_hemisphere`.
pub fn uniform_hemisphere_inverse(d: V3) -> [f64; 2] {
    [clamp01(d[2]), phi_unit(d)]
}

/// Cosine-weighted hemisphere (Malley: the concentric disk lifted). pdf = cos(theta)/pi.
pub fn cosine_hemisphere(u: [f64; 2]) -> V3 {
    let p = concentric_disk(u);
    [p[0], p[1], safe_sqrt(1.0 - p[0] * p[0] - p[1] * p[1])]
}

/// The inverse of `cosine_hemisphere`.
pub fn cosine_hemisphere_inverse(d: V3) -> [f64; 2] {
    concentric_disk_inverse([d[0], d[1]])
}

/// Uniform cone about +z with cos(theta_max) = c: z = 1 - u (1 - c). pdf = 1/(2 pi (1 - c)).
pub fn cone(u: [f64; 2], cos_max: f64) -> V3 {
    let z = 1.0 - clamp01(u[0]) * (1.0 - cos_max);
    let r = safe_sqrt(1.0 - z * z);
    let phi = 2.0 * PI * clamp01(u[1]);
    [r * phi.cos(), r * phi.sin(), z]
}

/// The inverse of `cone`.
pub fn cone_inverse(d: V3, cos_max: f64) -> [f64; 2] {
    let w = 1.0 - cos_max;
    [if w > 0.0 { clamp01((1.0 - d[2]) / w) } else { 0.0 }, phi_unit(d)]
}

/// The density of `uniform_sphere` per unit solid angle: 1/(4 pi).
pub fn uniform_sphere_pdf(_d: V3) -> f64 {
    1.0 / (4.0 * PI)
}

/// The density of `uniform_hemisphere` per unit solid angle: 1/(2 pi) above the horizon.
pub fn uniform_hemisphere_pdf(d: V3) -> f64 {
    if d[2] >= 0.0 {
        1.0 / (2.0 * PI)
    } else {
        0.0
    }
}

/// The density of `cosine_hemisphere` per unit solid angle: cos(theta)/pi above the horizon.
pub fn cosine_hemisphere_pdf(d: V3) -> f64 {
    d[2].max(0.0) / PI
}

/// The density of `cone` per unit solid angle: 1/(2 pi (1 - cos_max)) inside the cone.
pub fn cone_pdf(d: V3, cos_max: f64) -> f64 {
    if d[2] >= cos_max {
        1.0 / (2.0 * PI * (1.0 - cos_max))
    } else {
        0.0
    }
}
