//! The exact reference of the lighting study: irradiance from a uniformly emitting polygon
//! (Lambert 1760), clipped to the horizon.

use crate::util::vec3::{cross, dot, normalize, scale, sub, add, V3};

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
