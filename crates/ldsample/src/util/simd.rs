//! The one CPU-feature dispatch of the crate: the instruction-set level is detected once and
//! cached, and every kernel with a SIMD build matches on it. Kernels compile the same portable
//! body under `#[target_feature]`, so every level gives the same bits (tested per kernel).

use std::sync::OnceLock;

/// What the running CPU offers, as far as our kernels care.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Cpu {
    /// AVX2 (with BMI1/2, POPCNT).
    pub avx2: bool,
    /// AVX2 and FMA.
    pub fma: bool,
    /// AVX-512 F/BW/VL/DQ with GFNI (one-instruction bit reversal in bytes).
    pub avx512_gfni: bool,
}

/// The running CPU's features, detected on first use.
pub(crate) fn cpu() -> Cpu {
    static CPU: OnceLock<Cpu> = OnceLock::new();
    *CPU.get_or_init(detect)
}

#[cfg(target_arch = "x86_64")]
fn detect() -> Cpu {
    use std::arch::is_x86_feature_detected as has;
    let avx2 = has!("avx2") && has!("bmi1") && has!("bmi2") && has!("popcnt");
    Cpu {
        avx2,
        fma: avx2 && has!("fma"),
        avx512_gfni: avx2 && has!("avx512f") && has!("avx512bw") && has!("avx512vl") && has!("avx512dq") && has!("gfni"),
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn detect() -> Cpu {
    Cpu { avx2: false, fma: false, avx512_gfni: false }
}

/// Eight independent running maxima of f(0..n), so the loop vectorises without reassociating
/// anything (the maximum is exact whatever the order).
#[inline(always)]
pub(crate) fn lane_max(n: usize, f: impl Fn(usize) -> f64) -> f64 {
    let mut acc = [f64::NEG_INFINITY; 8];
    let full = n / 8 * 8;
    for base in (0..full).step_by(8) {
        for (l, a) in acc.iter_mut().enumerate() {
            let d = f(base + l);
            *a = if d > *a { d } else { *a };
        }
    }
    for j in full..n {
        let d = f(j);
        acc[0] = if d > acc[0] { d } else { acc[0] };
    }
    acc.iter().copied().fold(f64::NEG_INFINITY, |a, b| if b > a { b } else { a })
}
