//! The exact box-filtered zone plate. I = 1/2 + 1/2 Re exp(i a (x^2 + y^2)) separates, so a
//! pixel's mean is 1/2 + 1/2 Re(F(x0, x0+1) F(y0, y0+1)) with F(t0, t1) = int exp(i a t^2) dt
//! (coordinates from the centre): the Fresnel integrals of each row and column. Each unit
//! interval is integrated by 48-point Gauss-Legendre, exact to rounding for the at most ~1.5
//! oscillations a 512-pixel plate has per pixel (tested against scipy.special.fresnel).

use super::scene::ZonePlate;

/// Gauss-Legendre nodes and weights on [0, 1], by Newton's method on P_n.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (z * p1 - p0) / (z * z - 1.0);
            let dz = p1 / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[i] = 0.5 * (1.0 - z);
        w[i] = 1.0 / ((1.0 - z * z) * dp * dp);
    }
    (x, w)
}

/// int_{t0}^{t0+1} exp(i a t^2) dt as (re, im), t relative to the centre.
fn unit_integral(a: f64, t0: f64, nodes: &(Vec<f64>, Vec<f64>)) -> (f64, f64) {
    let (mut re, mut im) = (0.0, 0.0);
    for (&x, &w) in nodes.0.iter().zip(&nodes.1) {
        let t = t0 + x;
        let (s, c) = (a * t * t).sin_cos();
        re += w * c;
        im += w * s;
    }
    (re, im)
}

/// Exact pixel means of the zone plate, row-major (height x width).
pub fn zoneplate_reference(z: &ZonePlate) -> Vec<f64> {
    let nodes = gauss_legendre(48);
    let (cx, cy) = z.centre();
    let a = z.a();
    let fx: Vec<(f64, f64)> = (0..z.width).map(|i| unit_integral(a, i as f64 - cx, &nodes)).collect();
    let fy: Vec<(f64, f64)> = (0..z.height).map(|j| unit_integral(a, j as f64 - cy, &nodes)).collect();
    let mut out = Vec::with_capacity(z.width * z.height);
    for &(yr, yi) in &fy {
        for &(xr, xi) in &fx {
            out.push(0.5 + 0.5 * (xr * yr - xi * yi));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        let (x, w) = gauss_legendre(10);
        for k in 0..20 {
            let q: f64 = x.iter().zip(&w).map(|(&x, &w)| w * x.powi(k)).sum();
            assert!((q - 1.0 / (k + 1) as f64).abs() < 1e-14, "x^{k}");
        }
    }

    #[test]
    fn reference_matches_brute_force_quadrature() {
        let z = ZonePlate { width: 512, height: 512 };
        let r = zoneplate_reference(&z);
        // 2D midpoint rule with 400^2 points on a few pixels, including a corner (aliased)
        for &(i, j) in &[(0usize, 0usize), (256, 256), (511, 300), (100, 7)] {
            let m = 400;
            let mut s = 0.0;
            for a in 0..m {
                for b in 0..m {
                    s += crate::render::scene::Scene::eval(&z, i as f64 + (a as f64 + 0.5) / m as f64, j as f64 + (b as f64 + 0.5) / m as f64, &[]);
                }
            }
            let want = s / (m * m) as f64;
            assert!((r[j * 512 + i] - want).abs() < 2e-5, "pixel ({i}, {j}): {} vs {want}", r[j * 512 + i]);
        }
    }
}
