//! The exact reference of the lighting study: irradiance from a uniformly emitting polygon
//! (Lambert 1760), clipped to the horizon.

use crate::util::vec3::{cross, dot, normalize, scale, sub, add, V3};

/// `polygon_irradiance` with its inputs checked: at least 3 finite nonzero vertex directions,
/// a finite unit normal (within 1e-9), a finite radiance.
pub fn polygon_irradiance_checked(dirs: &[V3], n: V3, radiance: f64) -> crate::error::Result<f64> {
    use crate::error::Error;
    if dirs.len() < 3 {
        return Err(Error::invalid(format!("polygon irradiance needs at least 3 vertices; got {}", dirs.len())));
    }
    if let Some(i) = dirs.iter().position(|v| !v.iter().all(|c| c.is_finite()) || dot(*v, *v) == 0.0) {
        return Err(Error::invalid(format!("polygon vertex {i} is at the shading point or not finite: its direction is undefined")));
    }
    let len = dot(n, n).sqrt();
    if !len.is_finite() || (len - 1.0).abs() > 1e-9 {
        return Err(Error::invalid(format!("the normal must be a nonzero finite vector (normalised); got length {len}")));
    }
    if !radiance.is_finite() {
        return Err(Error::invalid(format!("radiance must be finite; got {radiance}")));
    }
    Ok(polygon_irradiance(dirs, n, radiance))
}

/// Exact irradiance at a point with unit normal n from a uniformly emitting convex polygon of
/// radiance L (Lambert 1760): E = (L/2) sum_i theta_i (Gamma_i . n), Gamma_i the unit normal of
/// the arc between v_i and v_{i+1}, after clipping the polygon to the upper hemisphere of n.
pub fn polygon_irradiance(dirs: &[V3], n: V3, radiance: f64) -> f64 {
    // clip the cone of directions against the plane n . x = 0 (Sutherland-Hodgman)
    let mut poly: Vec<V3> = Vec::with_capacity(dirs.len() + 2);
    let m = dirs.len();
    for i in 0..m {
        let (p, q) = (dirs[i], dirs[(i + 1) % m]);
        let (dp, dq) = (dot(p, n), dot(q, n));
        if dp >= 0.0 {
            poly.push(p);
        }
        if (dp >= 0.0) != (dq >= 0.0) {
            let t = dp / (dp - dq);
            poly.push(add(p, scale(sub(q, p), t)));
        }
    }
    if poly.len() < 3 {
        return 0.0;
    }
    let k = poly.len();
    let mut s = 0.0;
    for i in 0..k {
        let (p, q) = (normalize(poly[i]), normalize(poly[(i + 1) % k]));
        let theta = dot(p, q).clamp(-1.0, 1.0).acos();
        let g = normalize(cross(p, q));
        s += theta * dot(g, n);
    }
    (radiance * s / 2.0).abs()
}
