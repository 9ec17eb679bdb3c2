//! The test images: deterministic functions of the image-plane position (pixel units, x to the
//! right, y down) and of any further sample dimensions. Versioned, so cached references can tell
//! when a scene changed.

use crate::util::vec3::{dot, unit};
use crate::error::{Error, Result};

/// A scene evaluated at image-plane position (x, y) in pixels, with `extra` sample dimensions.
pub trait Scene: Sync + Send {
    /// The scene's name.
    fn name(&self) -> &'static str;
    /// Bumped whenever the image changes, so cached references are invalidated.
    fn version(&self) -> u32;
    /// Sample dimensions beyond the pixel position.
    fn extra_dims(&self) -> usize {
        0
    }
    /// The image at (x, y) pixels, with the extra sample dimensions.
    fn eval(&self, x: f64, y: f64, extra: &[f64]) -> f64;
    /// Sum over the samples of pixel (px, py): rows of `samples` are (u, v, extra...) offsets
    /// in [0, 1) within the pixel, `d` values each. Scenes may vectorise it.
    fn sum_pixel(&self, px: f64, py: f64, samples: &[f64], d: usize) -> f64 {
        samples.chunks_exact(d).map(|s| self.eval(px + s[0], py + s[1], &s[2..])).sum()
    }
}

/// The circular zone plate I = 1/2 + 1/2 cos(pi r^2 / W), r in pixels from the image centre:
/// at W = 512 the local frequency r / W reaches Nyquist at the edge midpoints and exceeds it in
/// the corners (NOTES 3).
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::render::scene::{Scene, ZonePlate};
/// let z = ZonePlate { width: 64, height: 64 };
/// assert!((z.eval(32.0, 32.0, &[]) - 1.0).abs() < 1e-12); // white at the centre
/// ```
pub struct ZonePlate {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
}

impl ZonePlate {
    /// The chirp rate pi / W.
    pub fn a(&self) -> f64 {
        std::f64::consts::PI / self.width as f64
    }
    /// The image centre in pixels.
    pub fn centre(&self) -> (f64, f64) {
        (self.width as f64 / 2.0, self.height as f64 / 2.0)
    }
}

impl Scene for ZonePlate {
    fn name(&self) -> &'static str {
        "zoneplate"
    }
    fn version(&self) -> u32 {
        1
    }
    #[inline]
    fn eval(&self, x: f64, y: f64, _: &[f64]) -> f64 {
        let (cx, cy) = self.centre();
        let (dx, dy) = (x - cx, y - cy);
        0.5 + 0.5 * super::fastmath::cos(self.a() * (dx * dx + dy * dy))
    }
    fn sum_pixel(&self, px: f64, py: f64, samples: &[f64], d: usize) -> f64 {
        #[cfg(target_arch = "x86_64")]
        if d == 2 && crate::util::simd::cpu().avx2 {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { zone_sum_avx2(self, px, py, samples) };
        }
        zone_sum(self, px, py, samples, d)
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn zone_sum_avx2(z: &ZonePlate, px: f64, py: f64, samples: &[f64]) -> f64 {
    zone_sum(z, px, py, samples, 2)
}

/// The zone plate summed over a pixel's samples (same arithmetic on every path: no FMA).
#[inline(always)]
fn zone_sum(z: &ZonePlate, px: f64, py: f64, samples: &[f64], d: usize) -> f64 {
    {
        let (cx, cy) = z.centre();
        let (ox, oy, a) = (px - cx, py - cy, z.a());
        if d == 2 {
            // lanes of 4 independent partial sums so the loop vectorises
            let mut acc = [0.0f64; 4];
            let chunks = samples.chunks_exact(8);
            let rest = chunks.remainder();
            for c in chunks {
                for l in 0..4 {
                    let (dx, dy) = (ox + c[2 * l], oy + c[2 * l + 1]);
                    acc[l] += super::fastmath::cos(a * (dx * dx + dy * dy));
                }
            }
            let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
            for r in rest.chunks_exact(2) {
                let (dx, dy) = (ox + r[0], oy + r[1]);
                s += super::fastmath::cos(a * (dx * dx + dy * dy));
            }
            let n = (samples.len() / 2) as f64;
            0.5 * n + 0.5 * s
        } else {
            samples.chunks_exact(d).map(|s| z.eval(px + s[0], py + s[1], &s[2..])).sum()
        }
    }
}

/// The paper's unnamed test scene made concrete: a pinhole camera over an infinite checkerboard
/// plane receding to the horizon, three diffuse spheres, hard shadows from a directional light,
/// and a sky gradient. Edges and texture at every frequency; values in [0, 1].
#[derive(Debug, Clone)]
pub struct Checker {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
}

const SPHERES: [([f64; 3], f64, f64); 3] = [([-1.3, 0.7, 4.0], 0.7, 0.75), ([0.5, 0.45, 3.0], 0.45, 0.55), ([1.9, 1.0, 7.0], 1.0, 0.65)];
const EYE: [f64; 3] = [0.0, 1.2, 0.0];

/// Nearest sphere hit along o + t d (t > eps): (t, index).
fn hit_sphere(o: [f64; 3], d: [f64; 3]) -> Option<(f64, usize)> {
    let mut best: Option<(f64, usize)> = None;
    for (k, (c, r, _)) in SPHERES.iter().enumerate() {
        let oc = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
        let b = dot(oc, d);
        let q = dot(oc, oc) - r * r;
        let disc = b * b - q;
        if disc < 0.0 {
            continue;
        }
        let s = disc.sqrt();
        let t = if -b - s > 1e-9 { -b - s } else { -b + s };
        if t > 1e-9 && best.is_none_or(|(bt, _)| t < bt) {
            best = Some((t, k));
        }
    }
    best
}

impl Checker {
    fn light() -> [f64; 3] {
        unit([-0.55, 1.0, -0.45])
    }
    fn shadowed(p: [f64; 3]) -> bool {
        hit_sphere(p, Self::light()).is_some()
    }
}

impl Scene for Checker {
    fn name(&self) -> &'static str {
        "scene"
    }
    fn version(&self) -> u32 {
        1
    }
    fn eval(&self, x: f64, y: f64, _: &[f64]) -> f64 {
        // pinhole camera looking along +z, tilted down by 0.25 rad, 50 degree vertical field
        let (w, h) = (self.width as f64, self.height as f64);
        let t = (25f64).to_radians().tan();
        let u = (2.0 * x / w - 1.0) * t * w / h;
        let v = (1.0 - 2.0 * y / h) * t;
        let (ct, st) = (0.25f64.cos(), 0.25f64.sin());
        let d = unit([u, v * ct - st, v * st + ct]);
        let l = Self::light();
        let plane_t = if d[1] < 0.0 { -EYE[1] / d[1] } else { f64::INFINITY };
        let sphere = hit_sphere(EYE, d);
        match sphere {
            Some((ts, k)) if ts < plane_t => {
                let (c, _, albedo) = SPHERES[k];
                let p = [EYE[0] + ts * d[0], EYE[1] + ts * d[1], EYE[2] + ts * d[2]];
                let n = unit([p[0] - c[0], p[1] - c[1], p[2] - c[2]]);
                let lit = dot(n, l).max(0.0);
                let vis = if lit > 0.0 && !Self::shadowed([p[0] + 1e-7 * n[0], p[1] + 1e-7 * n[1], p[2] + 1e-7 * n[2]]) { 1.0 } else { 0.0 };
                albedo * (0.2 + 0.8 * lit * vis)
            }
            _ if plane_t.is_finite() => {
                let p = [EYE[0] + plane_t * d[0], 0.0, EYE[2] + plane_t * d[2]];
                let parity = (p[0].floor() as i64 + p[2].floor() as i64).rem_euclid(2);
                let albedo = if parity == 0 { 0.85 } else { 0.15 };
                let vis = if Self::shadowed([p[0], 1e-7, p[2]]) { 0.0 } else { 1.0 };
                albedo * (0.2 + 0.8 * l[1] * vis)
            }
            _ => (0.55 + 0.45 * d[1]).clamp(0.0, 1.0),
        }
    }
}

/// Soft shadows: a Lambertian ground plane z = 0 seen from above over [-1, 1]^2, lit by a
/// triangular area light and shadowed by a sphere between them. Sample dimensions 3 and 4 pick
/// a point on the light through Arvo's spherical-triangle map, so pixel position and light
/// sample are stratified together by the pixel sampler. Pixel value: albedo/pi times the
/// one-sample irradiance estimate Omega cos(theta) V.
#[derive(Debug, Clone)]
pub struct SoftShadow {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
}

const LIGHT: [[f64; 3]; 3] = [[-0.35, -0.25, 1.2], [0.55, -0.1, 1.3], [0.1, 0.55, 1.25]];
const OCCLUDER: ([f64; 3], f64) = ([0.05, 0.05, 0.55], 0.22);

impl Scene for SoftShadow {
    fn name(&self) -> &'static str {
        "light"
    }
    fn version(&self) -> u32 {
        1
    }
    fn extra_dims(&self) -> usize {
        2
    }
    fn eval(&self, x: f64, y: f64, extra: &[f64]) -> f64 {
        let p = [-1.0 + 2.0 * x / self.width as f64, 1.0 - 2.0 * y / self.height as f64, 0.0];
        let rel = |v: [f64; 3]| [v[0] - p[0], v[1] - p[1], v[2] - p[2]];
        let tri = crate::warp::SphericalTriangle::new(rel(LIGHT[0]), rel(LIGHT[1]), rel(LIGHT[2]));
        let d = tri.sample([extra[0], extra[1]]);
        let cos = d[2].max(0.0);
        // occluded if the ray from p hits the sphere in front of p
        let (c, r) = OCCLUDER;
        let oc = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
        let b = dot(oc, d);
        let q = dot(oc, oc) - r * r;
        let disc = b * b - q;
        let hit = disc >= 0.0 && -b + disc.sqrt() > 0.0;
        if hit {
            0.0
        } else {
            0.8 / std::f64::consts::PI * tri.area * cos
        }
    }
}

/// Every scene's name, in the order `scene` knows them.
pub const SCENES: [&str; 3] = ["zoneplate", "scene", "light"];

/// A scene by name.
pub fn scene(name: &str, width: usize, height: usize) -> Result<Box<dyn Scene + Send>> {
    match name {
        "zoneplate" => Ok(Box::new(ZonePlate { width, height })),
        "scene" => Ok(Box::new(Checker { width, height })),
        "light" => Ok(Box::new(SoftShadow { width, height })),
        _ => Err(Error::unknown(format!("unknown scene '{name}'; allowed: {}", SCENES.join(", ")))),
    }
}

/// What the bindings list of a scene: (name, version, sample dimensions beyond the pixel).
pub fn scene_info() -> Vec<(&'static str, u32, usize)> {
    SCENES.iter().map(|&n| scene(n, 16, 16).map(|s| (n, s.version(), s.extra_dims())).expect("listed scenes build")).collect()
}
