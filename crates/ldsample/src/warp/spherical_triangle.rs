//! The spherical triangle: Arvo's area-preserving map (1995), its inverse and its density.

use crate::util::vec3::{add, cross, dot, normalize, scale, sub, V3};
use crate::warp::common::{clamp01, safe_sqrt};
use std::f64::consts::PI;

/// A spherical triangle with unit vertices, its angles and area (Girard).
#[derive(Debug, Clone, Copy)]
///
/// # Example
/// ```
/// use ldsample::warp::SphericalTriangle;
/// let t = SphericalTriangle::new([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
/// assert!((t.area - std::f64::consts::FRAC_PI_2).abs() < 1e-12); // one octant
/// let d = t.sample([0.3, 0.6]);
/// let u = t.inverse(d);
/// assert!((u[0] - 0.3).abs() < 1e-9 && (u[1] - 0.6).abs() < 1e-9);
/// ```
pub struct SphericalTriangle {
    /// Vertex A (unit).
    pub a: V3,
    /// Vertex B (unit).
    pub b: V3,
    /// Vertex C (unit).
    pub c: V3,
    /// The angle at A.
    pub alpha: f64,
    /// The solid angle (Girard).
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

    /// The density per unit solid angle.
    pub fn pdf(&self) -> f64 {
        if self.area > 0.0 {
            1.0 / self.area
        } else {
            0.0
        }
    }
}
