//! The spherical rectangle: Urena, Fajardo & King's map (2013), uniform in solid angle, with
//! its inverse and its density.

use crate::error::{Error, Result};
use crate::util::vec3::{add, cross, dot, normalize, scale, sub, V3};
use crate::warp::common::{clamp01, safe_sqrt};
use std::f64::consts::PI;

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
    /// The solid angle.
    pub area: f64,
}

impl SphericalRectangle {
    /// The rectangle with corner s and perpendicular edges ex, ey, seen from o.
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

    /// The density per unit solid angle.
    pub fn pdf(&self) -> f64 {
        if self.area > 0.0 {
            1.0 / self.area
        } else {
            0.0
        }
    }
}
