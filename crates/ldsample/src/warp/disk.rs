//! The unit disk: Shirley-Chiu's concentric map, its inverse and its density.

use crate::warp::common::clamp01;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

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

/// The inverse of `concentric_disk`.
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

/// The density of `concentric_disk` per unit area: 1/pi inside the disk, 0 outside.
pub fn concentric_disk_pdf(p: [f64; 2]) -> f64 {
    if p[0] * p[0] + p[1] * p[1] <= 1.0 {
        1.0 / PI
    } else {
        0.0
    }
}
