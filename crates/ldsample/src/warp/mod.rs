//! Warps from the unit square to disks, spheres, triangles and spherical polygons, each with
//! its inverse and its density (NOTES 4; Mitsuba 3's `warp.h` as the model of completeness).
//! All are measure-preserving up to a constant or follow a named density, so stratification
//! and low-discrepancy structure of the input carry over. Inputs are clamped to [0, 1] and
//! degenerate or tiny domains are handled without NaN (pbrt-v4 issues #134 and #211).

mod common;
pub mod disk;
pub mod irradiance;
pub mod sphere;
pub mod spherical_polygon;
pub mod spherical_rectangle;
pub mod spherical_triangle;
pub mod triangle;

pub use crate::util::vec3::{cross, dot, normalize, V3};
pub use disk::*;
pub use irradiance::{polygon_irradiance, polygon_irradiance_checked};
pub use sphere::*;
pub use spherical_polygon::SphericalPolygon;
pub use spherical_rectangle::SphericalRectangle;
pub use spherical_triangle::SphericalTriangle;
pub use triangle::*;

use crate::error::{Error, Result};
use std::f64::consts::PI;

/// What a warp is, for the by-name edge (bindings and CLI).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
///
/// # Example
/// ```
/// let (out, d) = ldsample::warp::apply("uniform-sphere", &[0.5, 0.25], &[], false).unwrap();
/// assert_eq!(d, 3);
/// let pdf = ldsample::warp::pdf("uniform-sphere", &out, &[]).unwrap();
/// assert_eq!(pdf[0], 1.0 / (4.0 * std::f64::consts::PI));
/// ```
pub struct WarpInfo {
    /// The warp's name.
    pub name: &'static str,
    /// How many parameter values it takes (`usize::MAX`: any multiple of 3, at least 9).
    pub params: usize,
    /// Coordinates of its output (2 for the disk, 3 otherwise).
    pub out_dim: usize,
    /// One line: the map and its density.
    pub doc: &'static str,
}

/// Every warp `apply`, `pdf` and `measure` know.
pub const WARPS: [WarpInfo; 9] = [
    WarpInfo { name: "concentric-disk", params: 0, out_dim: 2, doc: "Shirley-Chiu concentric map to the unit disk (pdf 1/pi)." },
    WarpInfo { name: "uniform-sphere", params: 0, out_dim: 3, doc: "Uniform sphere: z = 1 - 2u, phi = 2 pi v (pdf 1/(4 pi))." },
    WarpInfo { name: "uniform-hemisphere", params: 0, out_dim: 3, doc: "Uniform hemisphere about +z (pdf 1/(2 pi))." },
    WarpInfo { name: "cosine-hemisphere", params: 0, out_dim: 3, doc: "Cosine-weighted hemisphere (Malley; pdf cos(theta)/pi)." },
    WarpInfo { name: "cone", params: 1, out_dim: 3, doc: "Uniform cone about +z; parameter cos(theta_max)." },
    WarpInfo { name: "triangle", params: 9, out_dim: 3, doc: "Uniform planar triangle (Turk); parameters the vertices a, b, c." },
    WarpInfo { name: "spherical-triangle", params: 9, out_dim: 3, doc: "Arvo's area-preserving map to the spherical triangle with vertex directions a, b, c." },
    WarpInfo { name: "spherical-rectangle", params: 12, out_dim: 3, doc: "Urena-Fajardo-King map: corner, edge x, edge y, shading point." },
    WarpInfo { name: "spherical-polygon", params: usize::MAX, out_dim: 3, doc: "Fan of Arvo triangles with the first coordinate reused; parameters the vertex directions." },
];

fn info(name: &str) -> Result<&'static WarpInfo> {
    WARPS
        .iter()
        .find(|w| w.name == name)
        .ok_or_else(|| Error::unknown(format!("unknown warp '{name}'; allowed: {}", WARPS.iter().map(|w| w.name).collect::<Vec<_>>().join(", "))))
}

/// The one check of a warp's parameters (shared by `apply`, `pdf` and `measure`): their count,
/// finite values, vectors whose squared length is finite, a non-degenerate planar triangle,
/// no zero vertex direction, and cos_max in [-1, 1) for the cone.
fn check_params(name: &str, params: &[f64]) -> Result<&'static WarpInfo> {
    let want = info(name)?;
    let ok = if want.params == usize::MAX { params.len() % 3 == 0 && params.len() >= 9 } else { params.len() == want.params };
    if !ok {
        let allowed = if want.params == usize::MAX { "3 k >= 9 (k vertex directions)".to_string() } else { want.params.to_string() };
        return Err(Error::invalid(format!("warp {name} takes {allowed} parameter values; got {}", params.len())));
    }
    if let Some(v) = params.iter().find(|v| !v.is_finite()) {
        return Err(Error::invalid(format!("warp {name}: parameters must be finite; got {v}")));
    }
    if name == "cone" && !(-1.0..1.0).contains(&params[0]) {
        return Err(Error::invalid(format!("cone: cos_max must be in [-1, 1); got {}", params[0])));
    }
    if name != "cone" {
        // vertices and edges: their squared lengths must stay finite for any warp arithmetic
        if let Some(k) = params.chunks_exact(3).position(|v| !dot([v[0], v[1], v[2]], [v[0], v[1], v[2]]).is_finite()) {
            return Err(Error::invalid(format!("warp {name}: vector {k} is too large (its squared length overflows a double)")));
        }
    }
    if name == "triangle" {
        let (a, b, c) = (v3(params, 0), v3(params, 1), v3(params, 2));
        let area = triangle::triangle_area(a, b, c);
        if !(area.is_finite() && area > 0.0) {
            return Err(Error::invalid(format!("warp triangle: the vertices span area {area}; a uniform density needs a non-degenerate triangle of finite area")));
        }
    }
    if matches!(name, "spherical-triangle" | "spherical-polygon") {
        if let Some(k) = params.chunks_exact(3).position(|v| v.iter().all(|&c| c == 0.0)) {
            return Err(Error::invalid(format!("warp {name}: vertex {k} is the zero vector; vertices are directions from the shading point")));
        }
    }
    Ok(want)
}

/// The density of warp `name` at every row of `p` (its output space): per unit area for the
/// disk and the triangle, per unit solid angle for the others; 0 off the domain.
pub fn pdf(name: &str, p: &[f64], params: &[f64]) -> Result<Vec<f64>> {
    let w = check_params(name, params)?;
    if p.len() % w.out_dim != 0 {
        return Err(Error::invalid(format!("warp {name}: points must have shape (n, {})", w.out_dim)));
    }
    if let Some(v) = p.iter().find(|v| !v.is_finite()) {
        return Err(Error::invalid(format!("warp {name}: the density's points must be finite; got {v}")));
    }
    let rows = p.chunks_exact(w.out_dim);
    let row3 = |r: &[f64]| [r[0], r[1], r[2]];
    Ok(match name {
        "concentric-disk" => rows.map(|r| concentric_disk_pdf([r[0], r[1]])).collect(),
        "uniform-sphere" => rows.map(|r| uniform_sphere_pdf(row3(r))).collect(),
        "uniform-hemisphere" => rows.map(|r| uniform_hemisphere_pdf(row3(r))).collect(),
        "cosine-hemisphere" => rows.map(|r| cosine_hemisphere_pdf(row3(r))).collect(),
        "cone" => rows.map(|r| cone_pdf(row3(r), params[0])).collect(),
        _ => {
            let m = measure(name, params)?;
            if !(1.0 / m).is_finite() {
                return Err(Error::invalid(format!("warp {name}: the domain has measure {m:e}, too small for a density; the vertices are (nearly) degenerate")));
            }
            vec![1.0 / m; p.len() / w.out_dim]
        }
    })
}

fn v3(p: &[f64], k: usize) -> V3 {
    [p[3 * k], p[3 * k + 1], p[3 * k + 2]]
}

/// Applies warp `name` (or its inverse) to every row of `x` in parallel: forward maps (n, 2) to
/// (n, 3) (the disk to (n, 2)); inverse maps back. `params` as in `WARPS` (vertices row by row).
pub fn apply(name: &str, x: &[f64], params: &[f64], inverse: bool) -> Result<(Vec<f64>, usize)> {
    use rayon::prelude::*;
    check_params(name, params)?;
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
    } else if name == "concentric-disk" {
        if let Some((i, r)) = x.chunks_exact(2).enumerate().find(|(_, r)| r[0] * r[0] + r[1] * r[1] > 1.0 + 1e-9) {
            return Err(Error::invalid(format!("warp {name}: the inverse takes points of the unit disk; row {i} is at radius {}", (r[0] * r[0] + r[1] * r[1]).sqrt())));
        }
    } else if in_dim == 3 && name != "triangle" && name != "spherical-triangle" {
        // the direction warps invert unit vectors: anything else is a caller's mistake
        if let Some((i, r)) = x.chunks_exact(3).enumerate().find(|(_, r)| (dot([r[0], r[1], r[2]], [r[0], r[1], r[2]]).sqrt() - 1.0).abs() > 1e-6) {
            let len = dot([r[0], r[1], r[2]], [r[0], r[1], r[2]]).sqrt();
            return Err(Error::invalid(format!("warp {name}: the inverse takes unit directions; row {i} has length {len}")));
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
        "cone" => W::Cone(params[0]),
        "triangle" => W::Tri(v3(params, 0), v3(params, 1), v3(params, 2)),
        "spherical-triangle" => W::Sph(SphericalTriangle::new(v3(params, 0), v3(params, 1), v3(params, 2))),
        "spherical-rectangle" => W::Rect(SphericalRectangle::new(v3(params, 0), v3(params, 1), v3(params, 2), v3(params, 3))?),
        "spherical-polygon" => {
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
    // the last line of defence: a row the arithmetic could not map is an error, never a NaN
    if let Some(k) = out.iter().position(|v| !v.is_finite()) {
        return Err(Error::invalid(format!("warp {name}: row {} has no finite {} (is it on the warp's domain?)", k / out_dim, if inverse { "inverse" } else { "image" })));
    }
    Ok((out, out_dim))
}

/// Solid angle (or area) of the warp's domain, for its density: pdf = 1 / measure (except the
/// cosine hemisphere, whose pdf is cos(theta)/pi).
pub fn measure(name: &str, params: &[f64]) -> Result<f64> {
    check_params(name, params)?;
    Ok(match name {
        "concentric-disk" => PI,
        "uniform-sphere" => 4.0 * PI,
        "uniform-hemisphere" | "cosine-hemisphere" => 2.0 * PI,
        "cone" => 2.0 * PI * (1.0 - params[0]),
        "triangle" => triangle_area(v3(params, 0), v3(params, 1), v3(params, 2)),
        "spherical-triangle" => SphericalTriangle::new(v3(params, 0), v3(params, 1), v3(params, 2)).area,
        "spherical-rectangle" => SphericalRectangle::new(v3(params, 0), v3(params, 1), v3(params, 2), v3(params, 3))?.area,
        "spherical-polygon" => SphericalPolygon::new(&(0..params.len() / 3).map(|k| v3(params, k)).collect::<Vec<_>>())?.area,
        _ => return Err(Error::unknown(format!("unknown warp '{name}'"))),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::util::vec3::sub;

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
