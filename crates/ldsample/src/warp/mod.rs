//! Warps from the unit square to disks, spheres, triangles and spherical polygons, each with
//! its inverse and its density (NOTES 4; Mitsuba 3's `warp.h` as the model of completeness).
//! All are measure-preserving up to a constant or follow a named density, so stratification
//! and low-discrepancy structure of the input carry over. Inputs are clamped to [0, 1] and
//! degenerate or tiny domains are handled without NaN (pbrt-v4 issues #134 and #211).

use crate::error::{Error, Result};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

pub use crate::util::vec3::{cross, dot, normalize, V3};
use crate::util::vec3::{add, scale, sub};

#[inline]
fn clamp01(x: f64) -> f64 {
    x.clamp(0.0, 1.0)
}
#[inline]
fn safe_sqrt(x: f64) -> f64 {
    x.max(0.0).sqrt()
}

/// Shirley-Chiu concentric map to the unit disk (with the pi/2 - (pi/4)(a/b) branch, which
/// does not clump Hammersley points). pdf = 1/pi per unit area.
pub fn concentric_disk(u: [f64; 2]) -> [f64; 2] {
    let (a, b) = (2.0 * clamp01(u[0]) - 1.0, 2.0 * clamp01(u[1]) - 1.0);
    if a == 0.0 && b == 0.0 {
        return [0.0, 0.0];
    }
    let (r, phi) = if a * a > b * b { (a, FRAC_PI_4 * (b / a)) } else { (b, FRAC_PI_2 - FRAC_PI_4 * (a / b)) };
    [r * phi.cos(), r * phi.sin()]
}

pub fn concentric_disk_inverse(p: [f64; 2]) -> [f64; 2] {
    let (x, y) = (p[0], p[1]);
    let r = (x * x + y * y).sqrt();
    if r == 0.0 {
        return [0.5, 0.5];
    }
    let mut phi = y.atan2(x);
    if phi < -FRAC_PI_4 {
        phi += 2.0 * PI; // phi in [-pi/4, 7pi/4)
    }
    let (a, b) = if phi < FRAC_PI_4 {
        (r, r * phi / FRAC_PI_4)
    } else if phi < 3.0 * FRAC_PI_4 {
        (r * (FRAC_PI_2 - phi) / FRAC_PI_4, r)
    } else if phi < 5.0 * FRAC_PI_4 {
        (-r, -r * (phi - PI) / FRAC_PI_4)
    } else {
        (-r * (3.0 * FRAC_PI_2 - phi) / FRAC_PI_4, -r)
    };
    [clamp01((a + 1.0) / 2.0), clamp01((b + 1.0) / 2.0)]
}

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

pub fn uniform_hemisphere_inverse(d: V3) -> [f64; 2] {
    [clamp01(d[2]), phi_unit(d)]
}

/// Cosine-weighted hemisphere (Malley: the concentric disk lifted). pdf = cos(theta)/pi.
pub fn cosine_hemisphere(u: [f64; 2]) -> V3 {
    let p = concentric_disk(u);
    [p[0], p[1], safe_sqrt(1.0 - p[0] * p[0] - p[1] * p[1])]
}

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

pub fn cone_inverse(d: V3, cos_max: f64) -> [f64; 2] {
    let w = 1.0 - cos_max;
    [if w > 0.0 { clamp01((1.0 - d[2]) / w) } else { 0.0 }, phi_unit(d)]
}

/// Uniform planar triangle (Turk): barycentrics (1 - sqrt u, sqrt u (1 - v), sqrt u v).
pub fn triangle(u: [f64; 2], a: V3, b: V3, c: V3) -> V3 {
    let su = clamp01(u[0]).sqrt();
    let v = clamp01(u[1]);
    add(add(scale(a, 1.0 - su), scale(b, su * (1.0 - v))), scale(c, su * v))
}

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

/// A spherical triangle with unit vertices, its angles and area (Girard).
#[derive(Debug, Clone, Copy)]
pub struct SphericalTriangle {
    pub a: V3,
    pub b: V3,
    pub c: V3,
    pub alpha: f64,
    pub area: f64,
    cos_c: f64,
    u_perp: V3,
}

/// Angle at vertex p between the great arcs to q and r.
fn vertex_angle(p: V3, q: V3, r: V3) -> f64 {
    let n1 = normalize(cross(p, q));
    let n2 = normalize(cross(p, r));
    dot(n1, n2).clamp(-1.0, 1.0).acos()
}

impl SphericalTriangle {
    /// From three directions (normalised here). Degenerate triangles get area 0 and map every
    /// input to vertex A rather than NaN.
    pub fn new(a: V3, b: V3, c: V3) -> Self {
        let (a, b, c) = (normalize(a), normalize(b), normalize(c));
        let alpha = vertex_angle(a, b, c);
        let beta = vertex_angle(b, c, a);
        let gamma = vertex_angle(c, a, b);
        // Girard's formula loses digits for tiny triangles; the robust form by the triple
        // product (Van Oosterom & Strackee 1983) is used instead: tan(area/2) = |a.(b x c)| /
        // (1 + a.b + b.c + c.a)
        let num = dot(a, cross(b, c)).abs();
        let den = 1.0 + dot(a, b) + dot(b, c) + dot(c, a);
        let mut area = 2.0 * num.atan2(den);
        if !area.is_finite() || area < 0.0 {
            area = (alpha + beta + gamma - PI).max(0.0);
        }
        let cos_c = dot(a, b).clamp(-1.0, 1.0);
        let u_perp = normalize(sub(c, scale(a, dot(c, a))));
        SphericalTriangle { a, b, c, alpha, area, cos_c, u_perp }
    }

    /// Arvo's map. pdf = 1 / area in solid angle.
    pub fn sample(&self, u: [f64; 2]) -> V3 {
        if self.area <= 0.0 {
            return self.a;
        }
        let (x1, x2) = (clamp01(u[0]), clamp01(u[1]));
        let ah = x1 * self.area;
        let (s, t) = (ah - self.alpha).sin_cos();
        let (sa, ca) = self.alpha.sin_cos();
        let uu = t - ca;
        let vv = s + sa * self.cos_c;
        let den = (vv * s + uu * t) * sa;
        let q = if den != 0.0 { (((vv * t - uu * s) * ca - vv) / den).clamp(-1.0, 1.0) } else { 1.0 };
        let ch = add(scale(self.a, q), scale(self.u_perp, safe_sqrt(1.0 - q * q)));
        let z = 1.0 - x2 * (1.0 - dot(ch, self.b));
        let w = normalize(sub(ch, scale(self.b, dot(ch, self.b))));
        normalize(add(scale(self.b, z), scale(w, safe_sqrt(1.0 - z * z))))
    }

    /// Arvo's inverse: C-hat = the arc through B and P meets arc AC; x1 = area(A B C-hat)/area,
    /// x2 = (1 - P.B)/(1 - C-hat.B).
    pub fn inverse(&self, p: V3) -> [f64; 2] {
        if self.area <= 0.0 {
            return [0.0, 0.0];
        }
        let p = normalize(p);
        let mut ch = normalize(cross(cross(self.b, p), cross(self.c, self.a)));
        if dot(ch, add(self.a, self.c)) < 0.0 {
            ch = scale(ch, -1.0);
        }
        let sub_area = SphericalTriangle::new(self.a, self.b, ch).area;
        let x1 = sub_area / self.area;
        let den = 1.0 - dot(ch, self.b);
        let x2 = if den > 0.0 { (1.0 - dot(p, self.b)) / den } else { 0.0 };
        [clamp01(x1), clamp01(x2)]
    }

    pub fn pdf(&self) -> f64 {
        if self.area > 0.0 {
            1.0 / self.area
        } else {
            0.0
        }
    }
}

/// A spherical polygon (the projection of a planar convex polygon seen from a point), sampled
/// by fan triangulation: triangle k is chosen with probability area_k / area by the first
/// coordinate, which is then rescaled inside its interval and reused (Arvo 1995), so the
/// input's stratification carries over.
#[derive(Debug, Clone)]
pub struct SphericalPolygon {
    pub tris: Vec<SphericalTriangle>,
    /// cumulative area fractions, last = 1
    cdf: Vec<f64>,
    pub area: f64,
}

impl SphericalPolygon {
    /// Directions from the shading point to the polygon's vertices, in order.
    pub fn new(dirs: &[V3]) -> Result<Self> {
        if dirs.len() < 3 {
            return Err(Error::invalid(format!("a spherical polygon needs at least 3 vertices; got {}", dirs.len())));
        }
        let tris: Vec<SphericalTriangle> = (1..dirs.len() - 1).map(|k| SphericalTriangle::new(dirs[0], dirs[k], dirs[k + 1])).collect();
        let area: f64 = tris.iter().map(|t| t.area).sum();
        let mut acc = 0.0;
        let cdf = tris
            .iter()
            .map(|t| {
                acc += t.area;
                if area > 0.0 {
                    acc / area
                } else {
                    1.0
                }
            })
            .collect();
        Ok(SphericalPolygon { tris, cdf, area })
    }

    pub fn sample(&self, u: [f64; 2]) -> V3 {
        let x = clamp01(u[0]);
        let k = self.cdf.iter().position(|&c| x < c).unwrap_or(self.tris.len() - 1);
        let lo = if k == 0 { 0.0 } else { self.cdf[k - 1] };
        let w = self.cdf[k] - lo;
        let x1 = if w > 0.0 { clamp01((x - lo) / w) } else { 0.0 };
        self.tris[k].sample([x1, u[1]])
    }

    pub fn pdf(&self) -> f64 {
        if self.area > 0.0 {
            1.0 / self.area
        } else {
            0.0
        }
    }
}

/// A planar rectangle seen from a point, sampled uniformly in solid angle (Urena, Fajardo,
/// King 2013). `corner` s, edges ex, ey (perpendicular), shading point o.
#[derive(Debug, Clone, Copy)]
pub struct SphericalRectangle {
    o: V3,
    x: V3,
    y: V3,
    z: V3,
    z0: f64,
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
    b0: f64,
    b1: f64,
    k: f64,
    pub area: f64,
}

impl SphericalRectangle {
    pub fn new(corner: V3, ex: V3, ey: V3, o: V3) -> Result<Self> {
        let (lx, ly) = (dot(ex, ex).sqrt(), dot(ey, ey).sqrt());
        if lx == 0.0 || ly == 0.0 || dot(ex, ey).abs() > 1e-9 * lx * ly {
            return Err(Error::invalid("spherical rectangle: the edges must be nonzero and perpendicular"));
        }
        let x = scale(ex, 1.0 / lx);
        let y = scale(ey, 1.0 / ly);
        let mut z = cross(x, y);
        let d = sub(corner, o);
        let mut z0 = dot(d, z);
        if z0 > 0.0 {
            z = scale(z, -1.0);
            z0 = -z0;
        }
        let (x0, y0) = (dot(d, x), dot(d, y));
        let (x1, y1) = (x0 + lx, y0 + ly);
        let v00 = [x0, y0, z0];
        let v01 = [x0, y1, z0];
        let v10 = [x1, y0, z0];
        let v11 = [x1, y1, z0];
        let n0 = normalize(cross(v00, v10));
        let n1 = normalize(cross(v10, v11));
        let n2 = normalize(cross(v11, v01));
        let n3 = normalize(cross(v01, v00));
        let g0 = (-dot(n0, n1)).clamp(-1.0, 1.0).acos();
        let g1 = (-dot(n1, n2)).clamp(-1.0, 1.0).acos();
        let g2 = (-dot(n2, n3)).clamp(-1.0, 1.0).acos();
        let g3 = (-dot(n3, n0)).clamp(-1.0, 1.0).acos();
        let k = 2.0 * PI - g2 - g3;
        let area = (g0 + g1 - k).max(0.0);
        Ok(SphericalRectangle { o, x, y, z, z0, x0, y0, x1, y1, b0: n0[2], b1: n2[2], k, area })
    }

    /// Local (xu, yv) on the rectangle's plane for input u.
    fn local(&self, u: [f64; 2]) -> (f64, f64) {
        let au = clamp01(u[0]) * self.area + self.k;
        let fu = (au.cos() * self.b0 - self.b1) / au.sin();
        let cu = (fu.signum() / (fu * fu + self.b0 * self.b0).sqrt()).clamp(-1.0, 1.0);
        let xu = (-cu * self.z0 / safe_sqrt(1.0 - cu * cu)).clamp(self.x0, self.x1);
        let xu = if xu.is_finite() { xu } else { self.x0 };
        let dd = (xu * xu + self.z0 * self.z0).sqrt();
        let h0 = self.y0 / (dd * dd + self.y0 * self.y0).sqrt();
        let h1 = self.y1 / (dd * dd + self.y1 * self.y1).sqrt();
        let hv = h0 + clamp01(u[1]) * (h1 - h0);
        let yv = if hv * hv < 1.0 - 1e-12 { (hv * dd / (1.0 - hv * hv).sqrt()).clamp(self.y0, self.y1) } else { self.y1 };
        (xu, yv)
    }

    /// The sampled point on the rectangle.
    pub fn sample_point(&self, u: [f64; 2]) -> V3 {
        let (xu, yv) = self.local(u);
        add(add(add(self.o, scale(self.x, xu)), scale(self.y, yv)), scale(self.z, self.z0))
    }

    /// The sampled direction from o.
    pub fn sample(&self, u: [f64; 2]) -> V3 {
        normalize(sub(self.sample_point(u), self.o))
    }

    /// The inverse: (u, v) whose image is direction d (which must hit the rectangle).
    pub fn inverse(&self, d: V3) -> [f64; 2] {
        let dz = dot(d, self.z);
        if dz >= 0.0 || self.area <= 0.0 {
            return [0.0, 0.0];
        }
        let t = self.z0 / dz;
        let (xu, yv) = (t * dot(d, self.x), t * dot(d, self.y));
        // u: solid angle of the sub-rectangle [x0, xu] x [y0, y1] over the whole
        let part = if xu > self.x0 {
            SphericalRectangle::new(
                add(self.o, add(add(scale(self.x, self.x0), scale(self.y, self.y0)), scale(self.z, self.z0))),
                scale(self.x, xu - self.x0),
                scale(self.y, self.y1 - self.y0),
                self.o,
            )
            .map(|r| r.area)
            .unwrap_or(0.0)
        } else {
            0.0
        };
        let dd = (xu * xu + self.z0 * self.z0).sqrt();
        let h0 = self.y0 / (dd * dd + self.y0 * self.y0).sqrt();
        let h1 = self.y1 / (dd * dd + self.y1 * self.y1).sqrt();
        let hv = yv / (dd * dd + yv * yv).sqrt();
        [clamp01(part / self.area), if h1 != h0 { clamp01((hv - h0) / (h1 - h0)) } else { 0.0 }]
    }

    pub fn pdf(&self) -> f64 {
        if self.area > 0.0 {
            1.0 / self.area
        } else {
            0.0
        }
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(k: usize) -> Vec<[f64; 2]> {
        (0..k * k).map(|i| [((i % k) as f64 + 0.37) / k as f64, ((i / k) as f64 + 0.61) / k as f64]).collect()
    }

    #[test]
    fn inverses_invert() {
        let tri = SphericalTriangle::new([1.0, 0.2, 1.0], [-0.3, 1.0, 0.8], [0.1, -0.4, 1.0]);
        let rect = SphericalRectangle::new([-0.5, -0.3, 1.0], [1.2, 0.0, 0.0], [0.0, 0.9, 0.0], [0.0, 0.0, 0.0]).unwrap();
        let (a, b, c) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.2, 1.0, 0.0]);
        for u in grid(30) {
            let chk = |v: [f64; 2], what: &str| assert!((v[0] - u[0]).abs() < 1e-6 && (v[1] - u[1]).abs() < 1e-6, "{what} {u:?} -> {v:?}");
            chk(concentric_disk_inverse(concentric_disk(u)), "disk");
            chk(uniform_sphere_inverse(uniform_sphere(u)), "sphere");
            chk(uniform_hemisphere_inverse(uniform_hemisphere(u)), "hemisphere");
            chk(cosine_hemisphere_inverse(cosine_hemisphere(u)), "cosine");
            chk(cone_inverse(cone(u, 0.7), 0.7), "cone");
            chk(triangle_inverse(triangle(u, a, b, c), a, b, c), "triangle");
            chk(tri.inverse(tri.sample(u)), "spherical triangle");
            chk(rect.inverse(rect.sample(u)), "spherical rectangle");
        }
    }

    #[test]
    fn lambert_formula_matches_integration() {
        // a triangle light above a point; compare with a fine stratified Arvo estimate
        let o = [0.0, 0.0, 0.0];
        let verts = [[-0.4, 0.3, 1.0], [0.9, -0.2, 1.3], [0.2, 0.8, 0.7]];
        let dirs: Vec<V3> = verts.iter().map(|&v| normalize(sub(v, o))).collect();
        let n = normalize([0.2, -0.1, 1.0]);
        let exact = polygon_irradiance(&dirs, n, 1.0);
        let tri = SphericalTriangle::new(dirs[0], dirs[1], dirs[2]);
        let k = 400;
        let est: f64 = grid(k).iter().map(|&u| dot(tri.sample(u), n).max(0.0)).sum::<f64>() * tri.area / (k * k) as f64;
        assert!((est - exact).abs() < 1e-5 * exact, "{est} vs {exact}");
        // a square light cut by the horizon: clipping
        let sq: Vec<V3> = [[-1.0, -1.0, -0.5], [1.0, -1.0, -0.5], [1.0, 1.0, 1.0], [-1.0, 1.0, 1.0]].iter().map(|&v| normalize(v)).collect();
        let e = polygon_irradiance(&sq, [0.0, 0.0, 1.0], 1.0);
        let poly = SphericalPolygon::new(&sq).unwrap();
        let k2 = 1600;
        let est: f64 = grid(k2).iter().map(|&u| poly.sample(u)[2].max(0.0)).sum::<f64>() * poly.area / (k2 * k2) as f64;
        assert!((est - e).abs() < 1e-4 * e, "{est} vs {e}");
    }

    #[test]
    fn degenerate_and_tiny_triangles_give_no_nan() {
        let a = [0.0, 0.0, 1.0];
        let tiny = SphericalTriangle::new(a, [1e-4, 0.0, 1.0], [0.0, 1e-4, 1.0]);
        assert!(tiny.area > 0.0 && (tiny.area - 5e-9).abs() < 1e-12, "{}", tiny.area);
        let flat = SphericalTriangle::new(a, a, [0.0, 1.0, 0.0]);
        let nearly_hemisphere = SphericalTriangle::new([1.0, 0.0, 1e-9], [-0.5, 0.866, 1e-9], [-0.5, -0.866, 1e-9]);
        for t in [tiny, flat, nearly_hemisphere] {
            for u in grid(20).into_iter().chain([[0.0, 0.0], [1.0, 1.0], [0.0, 1.0], [1.0, 0.0]]) {
                let p = t.sample(u);
                assert!(p.iter().all(|x| x.is_finite()) && (dot(p, p) - 1.0).abs() < 1e-9, "{p:?}");
                assert!(t.inverse(p).iter().all(|x| x.is_finite()));
            }
        }
    }
}

/// Names of the warps `apply` knows, with how many parameter values each takes.
pub const WARPS: [(&str, usize); 9] = [
    ("concentric-disk", 0),
    ("uniform-sphere", 0),
    ("uniform-hemisphere", 0),
    ("cosine-hemisphere", 0),
    ("cone", 1),
    ("triangle", 9),
    ("spherical-triangle", 9),
    ("spherical-rectangle", 12),
    ("spherical-polygon", usize::MAX),
];

fn v3(p: &[f64], k: usize) -> V3 {
    [p[3 * k], p[3 * k + 1], p[3 * k + 2]]
}

/// Applies warp `name` (or its inverse) to every row of `x` in parallel: forward maps (n, 2) to
/// (n, 3) (the disk to (n, 2)); inverse maps back. `params` as in `WARPS` (vertices row by row).
pub fn apply(name: &str, x: &[f64], params: &[f64], inverse: bool) -> Result<(Vec<f64>, usize)> {
    use rayon::prelude::*;
    let want = WARPS.iter().find(|w| w.0 == name).ok_or_else(|| {
        Error::unknown(format!("unknown warp '{name}'; allowed: {}", WARPS.iter().map(|w| w.0).collect::<Vec<_>>().join(", ")))
    })?;
    if want.1 != usize::MAX && params.len() != want.1 {
        return Err(Error::invalid(format!("warp {name} takes {} parameter values; got {}", want.1, params.len())));
    }
    if let Some(v) = params.iter().find(|v| !v.is_finite()) {
        return Err(Error::invalid(format!("warp {name}: parameters must be finite; got {v}")));
    }
    let out_dim = if name == "concentric-disk" || inverse { 2 } else { 3 };
    let in_dim = if inverse { if name == "concentric-disk" { 2 } else { 3 } } else { 2 };
    if x.len() % in_dim != 0 {
        return Err(Error::invalid(format!("warp {name}: input must have shape (n, {in_dim})")));
    }
    if let Some(v) = x.iter().find(|v| !v.is_finite()) {
        return Err(Error::invalid(format!("warp {name}: inputs must be finite; got {v}")));
    }
    if !inverse {
        if let Some(v) = x.iter().find(|v| !(0.0..=1.0).contains(*v)) {
            return Err(Error::invalid(format!("warp {name}: inputs must lie in [0, 1]^2; got {v}")));
        }
    }
    enum W {
        Fixed,
        Cone(f64),
        Tri(V3, V3, V3),
        Sph(SphericalTriangle),
        Rect(SphericalRectangle),
        Poly(SphericalPolygon),
    }
    let w = match name {
        "cone" => {
            if !(-1.0..1.0).contains(&params[0]) {
                return Err(Error::invalid(format!("cone: cos_max must be in [-1, 1); got {}", params[0])));
            }
            W::Cone(params[0])
        }
        "triangle" => W::Tri(v3(params, 0), v3(params, 1), v3(params, 2)),
        "spherical-triangle" => W::Sph(SphericalTriangle::new(v3(params, 0), v3(params, 1), v3(params, 2))),
        "spherical-rectangle" => W::Rect(SphericalRectangle::new(v3(params, 0), v3(params, 1), v3(params, 2), v3(params, 3))?),
        "spherical-polygon" => {
            if params.len() % 3 != 0 || params.len() < 9 {
                return Err(Error::invalid("spherical-polygon takes 3 k >= 9 values (k vertex directions)"));
            }
            if inverse {
                return Err(Error::invalid("spherical-polygon has no inverse here (use its fan triangles)"));
            }
            W::Poly(SphericalPolygon::new(&(0..params.len() / 3).map(|k| v3(params, k)).collect::<Vec<_>>())?)
        }
        _ => W::Fixed,
    };
    let n = x.len() / in_dim;
    let mut out = vec![0.0; n * out_dim];
    out.par_chunks_mut(out_dim * 4096).zip(x.par_chunks(in_dim * 4096)).for_each(|(o, i)| {
        for (orow, irow) in o.chunks_exact_mut(out_dim).zip(i.chunks_exact(in_dim)) {
            if inverse {
                let r = match (&w, name) {
                    (_, "concentric-disk") => concentric_disk_inverse([irow[0], irow[1]]),
                    (_, "uniform-sphere") => uniform_sphere_inverse(normalize([irow[0], irow[1], irow[2]])),
                    (_, "uniform-hemisphere") => uniform_hemisphere_inverse(normalize([irow[0], irow[1], irow[2]])),
                    (_, "cosine-hemisphere") => cosine_hemisphere_inverse(normalize([irow[0], irow[1], irow[2]])),
                    (W::Cone(c), _) => cone_inverse(normalize([irow[0], irow[1], irow[2]]), *c),
                    (W::Tri(a, b, c), _) => triangle_inverse([irow[0], irow[1], irow[2]], *a, *b, *c),
                    (W::Sph(t), _) => t.inverse([irow[0], irow[1], irow[2]]),
                    (W::Rect(r), _) => r.inverse(normalize([irow[0], irow[1], irow[2]])),
                    _ => [0.0, 0.0],
                };
                orow.copy_from_slice(&r);
            } else {
                let u = [irow[0], irow[1]];
                match (&w, name) {
                    (_, "concentric-disk") => orow.copy_from_slice(&concentric_disk(u)),
                    (_, "uniform-sphere") => orow.copy_from_slice(&uniform_sphere(u)),
                    (_, "uniform-hemisphere") => orow.copy_from_slice(&uniform_hemisphere(u)),
                    (_, "cosine-hemisphere") => orow.copy_from_slice(&cosine_hemisphere(u)),
                    (W::Cone(c), _) => orow.copy_from_slice(&cone(u, *c)),
                    (W::Tri(a, b, c), _) => orow.copy_from_slice(&triangle(u, *a, *b, *c)),
                    (W::Sph(t), _) => orow.copy_from_slice(&t.sample(u)),
                    (W::Rect(r), _) => orow.copy_from_slice(&r.sample(u)),
                    (W::Poly(p), _) => orow.copy_from_slice(&p.sample(u)),
                    _ => {}
                }
            }
        }
    });
    Ok((out, out_dim))
}

/// Solid angle (or area) of the warp's domain, for its density: pdf = 1 / measure (except the
/// cosine hemisphere, whose pdf is cos(theta)/pi).
pub fn measure(name: &str, params: &[f64]) -> Result<f64> {
    Ok(match name {
        "concentric-disk" => PI,
        "uniform-sphere" => 4.0 * PI,
        "uniform-hemisphere" | "cosine-hemisphere" => 2.0 * PI,
        "cone" => 2.0 * PI * (1.0 - params.first().copied().unwrap_or(0.0)),
        "triangle" => {
            let (a, b, c) = (v3(params, 0), v3(params, 1), v3(params, 2));
            let n = cross(sub(b, a), sub(c, a));
            0.5 * dot(n, n).sqrt()
        }
        "spherical-triangle" => SphericalTriangle::new(v3(params, 0), v3(params, 1), v3(params, 2)).area,
        "spherical-rectangle" => SphericalRectangle::new(v3(params, 0), v3(params, 1), v3(params, 2), v3(params, 3))?.area,
        "spherical-polygon" => SphericalPolygon::new(&(0..params.len() / 3).map(|k| v3(params, k)).collect::<Vec<_>>())?.area,
        _ => return Err(Error::unknown(format!("unknown warp '{name}'"))),
    })
}
