//! The spherical polygon: a fan of Arvo triangles chosen by area with the first coordinate
//! reused, so the input's stratification carries over (Arvo 1995).

use crate::error::{Error, Result};
use crate::util::vec3::V3;
use crate::warp::common::clamp01;
use crate::warp::spherical_triangle::SphericalTriangle;

/// A spherical polygon (the projection of a planar convex polygon seen from a point), sampled
/// by fan triangulation: triangle k is chosen with probability area_k / area by the first
/// coordinate, which is then rescaled inside its interval and reused (Arvo 1995), so the
/// input's stratification carries over.
#[derive(Debug, Clone)]
pub struct SphericalPolygon {
    /// The fan triangles.
    pub tris: Vec<SphericalTriangle>,
    /// cumulative area fractions, last = 1
    cdf: Vec<f64>,
    /// The solid angle.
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

    /// The direction for u in `[0,1]^2`.
    pub fn sample(&self, u: [f64; 2]) -> V3 {
        let x = clamp01(u[0]);
        let k = self.cdf.iter().position(|&c| x < c).unwrap_or(self.tris.len() - 1);
        let lo = if k == 0 { 0.0 } else { self.cdf[k - 1] };
        let w = self.cdf[k] - lo;
        let x1 = if w > 0.0 { clamp01((x - lo) / w) } else { 0.0 };
        self.tris[k].sample([x1, u[1]])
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
