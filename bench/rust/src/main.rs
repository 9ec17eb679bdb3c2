//! The ratio table: every contender in one run, best of 5, as ns per dimension, with each of
//! ours against its peer. `cargo run --release` (add RUSTFLAGS="-C target-cpu=native" for the
//! native column). Arguments, if any, keep only the contenders whose names contain one of
//! them (and the ratios between those), for a quick look at a few rows.

use ldsample_bench::{contenders, DIMS, SPP, W};
use std::time::Instant;

fn main() {
    let per = (W as f64) * (W as f64) * SPP as f64 * DIMS as f64;
    let only: Vec<String> = std::env::args().skip(1).collect();
    let mut rows: Vec<(&str, f64)> = Vec::new();
    for (name, f) in contenders() {
        if !only.is_empty() && !only.iter().any(|o| name.contains(o.as_str())) {
            continue;
        }
        std::hint::black_box(f()); // warm caches and tables
        let best = (0..5)
            .map(|_| {
                let t = Instant::now();
                std::hint::black_box(f());
                t.elapsed().as_secs_f64()
            })
            .fold(f64::MAX, f64::min);
        rows.push((name, best * 1e9 / per));
    }
    // a ratio whose rows were filtered out prints NaN
    let get = |n: &str| rows.iter().find(|r| r.0 == n).map_or(f64::NAN, |r| r.1);
    println!("{W}x{W} pixels x {SPP} spp x {DIMS} dims, one thread, best of 5");
    println!("{:<36} {:>10}", "sampler", "ns/dim");
    for (n, v) in &rows {
        println!("{n:<36} {v:>10.2}");
    }
    let burley_or_oqmc = get("sobol_burley sample_4d").min(get("openqmc sobol"));
    println!();
    println!("ratios (lower is better; target in brackets)");
    println!("padded-sobol / min(sobol_burley 4d, openqmc sobol) = {:.2} [<= 0.5]", get("ldsample padded-sobol (fast-owen)") / burley_or_oqmc);
    println!("padded-sobol 8 dims/call / min(sobol_burley 4d, openqmc sobol) = {:.2} [<= 0.5]", get("ldsample padded-sobol, 8 dims/call") / burley_or_oqmc);
    println!("padded-sobol-bn 8 dims/call / openqmc sobolbn = {:.2} [<= 0.7]", get("ldsample padded-sobol-bn, 8 dims/call") / get("openqmc sobolbn"));
    println!("pmj02 / openqmc pmj = {:.2} [<= 0.5]", get("ldsample pmj02") / get("openqmc pmj"));
    println!("pmj02bn / openqmc pmjbn = {:.2} [<= 0.7]", get("ldsample pmj02bn") / get("openqmc pmjbn"));
    println!("pmj02 8 dims/call / openqmc pmj = {:.2} [<= 0.5]", get("ldsample pmj02, 8 dims/call") / get("openqmc pmj"));
    println!("pmj02bn 8 dims/call / openqmc pmjbn = {:.2} [<= 0.7]", get("ldsample pmj02bn, 8 dims/call") / get("openqmc pmjbn"));
    println!("pmj02 (xor) / openqmc pmj (xor too) = {:.2} [<= 0.5]", get("ldsample pmj02 (xor)") / get("openqmc pmj"));
    println!("pmj02 (xor) 8 dims/call / openqmc pmj (xor too) = {:.2} [<= 0.5]", get("ldsample pmj02 (xor), 8 dims/call") / get("openqmc pmj"));
    println!("zsobol / openqmc sobolbn = {:.2} [<= 0.7]", get("ldsample zsobol") / get("openqmc sobolbn"));
    println!("zsobol 8 dims/call / openqmc sobolbn = {:.2} [<= 0.7]", get("ldsample zsobol, 8 dims/call") / get("openqmc sobolbn"));
    println!("lattice / openqmc lattice = {:.2}", get("ldsample lattice") / get("openqmc lattice"));
    println!("lattice 8 dims/call / openqmc lattice = {:.2}", get("ldsample lattice, 8 dims/call") / get("openqmc lattice"));
    println!("zsobol ns per 2D sample = {:.2} [<= 10]", 2.0 * get("ldsample zsobol"));
    println!("zsobol 8 dims/call, ns per 2D sample = {:.2} [<= 10]", 2.0 * get("ldsample zsobol, 8 dims/call"));
    if !only.is_empty() && !only.iter().any(|o| "construction".contains(o.as_str())) {
        return;
    }
    // pmj02 construction, against Pharr 2019's reported 1.27 us per sample at 4096 samples
    for (label, c) in [("pmj02", 1usize), ("pmj02bn (8 candidates)", 8)] {
        let best = (0..5u64)
            .map(|seed| {
                let t = Instant::now();
                std::hint::black_box(ldsample::sampler::pmj::pmj02(4096, seed, c).unwrap());
                t.elapsed().as_secs_f64()
            })
            .fold(f64::MAX, f64::min);
        let ns = best * 1e9 / 4096.0;
        // the target is pmj02's; pmj02bn's best-candidate search is reported beside it
        let target = if c == 1 { " [>= 10x]" } else { "" };
        println!("{label} construction, 4096 samples: {ns:.0} ns per sample ({:.1}x faster than 1270 ns){target}", 1270.0 / ns);
    }
}
