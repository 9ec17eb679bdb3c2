//! Bytes as a warp, its parameters and its inputs: a clean error or finite outputs and densities.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if data.len() < 2 {
        return;
    }
    let w = &ldsample::warp::WARPS[data[0] as usize % ldsample::warp::WARPS.len()];
    let inverse = data[1] & 1 == 1;
    let vals: Vec<f64> = data[2..].chunks_exact(8).take(64).map(|c| f64::from_bits(u64::from_le_bytes(c.try_into().unwrap()))).collect();
    let np = if w.params == usize::MAX { 9 } else { w.params }.min(vals.len());
    let (params, x) = vals.split_at(np);
    if let Ok((out, _)) = ldsample::warp::apply(w.name, x, params, inverse) {
        assert!(out.iter().all(|v| v.is_finite()), "{}: {out:?}", w.name);
    }
    if let Ok(p) = ldsample::warp::pdf(w.name, x, params) {
        assert!(p.iter().all(|v| v.is_finite() && *v >= 0.0), "{}: {p:?}", w.name);
    }
});
