//! Bytes as points (any f64 bit patterns) and a metric: a clean error or a finite value.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if data.len() < 2 {
        return;
    }
    let methods = ldsample::metrics::METHODS;
    let method = methods[data[0] as usize % methods.len()];
    let d = 1 + data[1] as usize % 5;
    let x: Vec<f64> = data[2..].chunks_exact(8).take(256).map(|c| f64::from_bits(u64::from_le_bytes(c.try_into().unwrap()))).collect();
    // half of the cases fold the bits into [0, 1], so the metrics run and not only the checks
    let x: Vec<f64> = if data[0] & 0x80 != 0 { x.iter().map(|v| if v.is_finite() { v.abs().fract() } else { 0.5 }).collect() } else { x };
    if let Ok(e) = ldsample::metrics::evaluate(&x, d, method, Some(50), 1) {
        assert!(e.value.is_finite() && e.value >= 0.0, "{method}: {}", e.value);
    }
});
