//! Kernel timings into a pre-faulted buffer (compute cost without first-touch page faults).
//! Run: cargo run --release --example kernels -p ldsample
use ldsample::registry::{Generator, Output, Params};
use std::time::Instant;

fn main() {
    let n: usize = 1 << 20;
    for d in [2usize, 32] {
        let mut buf = vec![1.0f64; n * d];
        for (name, scr) in [("sobol", "none"), ("sobol", "owen"), ("sobol", "lms"), ("halton", "none"), ("halton", "digit-permutation"), ("halton", "owen"), ("random", "none")] {
            let g = Generator::new(name, d, scr, Some(1), Some(n as u64), &Params::new()).unwrap();
            let mut best = f64::INFINITY;
            for _ in 0..5 {
                let t = Instant::now();
                ldsample::runtime::with_workers(Some(1), || g.fill(0, Output::F64(&mut buf))).unwrap().unwrap();
                best = best.min(t.elapsed().as_secs_f64());
            }
            println!("{name:8} {scr:18} d={d:3} {:7.3} ns/coord", best / (n * d) as f64 * 1e9);
        }
    }
}
