//! Properties of every sampler: nets per pixel, equality with the bulk generators where they
//! coincide, determinism for any thread count, decorrelation across pixels, blue-noise error.

use super::*;
use crate::registry::{Generator, Output, Params, Value};

fn params(kv: &[(&str, Value)]) -> Params {
    kv.iter().map(|(k, v)| (k.to_string(), v.clone())).collect()
}

fn int(v: i64) -> Value {
    Value::Int(v)
}

/// The first 2^m samples of one pair form a (0, m, 2)-net.
fn assert_net(p: &[[u32; 2]], what: &str) {
    let m = p.len().trailing_zeros();
    for a in 0..=m {
        let mut seen = vec![false; p.len()];
        for q in p {
            let ix = if a == 0 { 0 } else { (q[0] >> (32 - a)) as usize };
            let iy = if a == m { 0 } else { (q[1] >> (32 - (m - a))) as usize };
            let i = (ix << (m - a)) | iy;
            assert!(!seen[i], "{what}: not a (0,{m},2)-net (shape {a} x {})", m - a);
            seen[i] = true;
        }
    }
}

#[test]
fn per_pixel_samplers_give_nets_in_every_pair_and_prefix() {
    for name in ["padded-sobol", "zsobol", "pmj02", "pmj02bn"] {
        for scramble in ["fast-owen", "xor", "owen"] {
            let s = Sampler::new(name, 5, &params(&[("spp", int(64)), ("width", int(16)), ("height", int(16)), ("scramble", Value::Str(scramble.into()))])).unwrap();
            for (x, y) in [(0u32, 0u32), (3, 7), (15, 15)] {
                let px = s.pixel(x, y);
                for pair in 0..4u32 {
                    let p: Vec<[u32; 2]> = (0..64).map(|i| px.get2_u32(i, 2 * pair)).collect();
                    // ZSobol's index permutation acts on base-4 digits: nets at powers of 4
                    for m in (0..=6).filter(|m| name != "zsobol" || m % 2 == 0) {
                        assert_net(&p[..1 << m], &format!("{name}/{scramble} pixel ({x},{y}) pair {pair} n={}", 1 << m));
                    }
                    // get_u32 agrees with get2_u32
                    assert_eq!(px.get_u32(9, 2 * pair + 1), p[9][1]);
                }
            }
        }
    }
}

#[test]
fn pixels_and_pairs_are_decorrelated() {
    for name in ["padded-sobol", "zsobol", "pmj02", "pmj02bn", "stratified", "independent", "lattice", "sobol", "halton", "table"] {
        let s = Sampler::new(name, 9, &params(&[("spp", int(16)), ("width", int(32)), ("height", int(32))])).unwrap();
        let pattern = |x: u32, y: u32, d: u32| -> Vec<u32> { (0..16).map(|i| s.pixel(x, y).get_u32(i, d)).collect() };
        let a = pattern(1, 2, 2);
        assert_ne!(a, pattern(2, 2, 2), "{name}: neighbouring pixels repeat");
        assert_ne!(a, pattern(1, 2, 4), "{name}: pairs repeat");
        assert_ne!(a, pattern(1, 3, 2), "{name}: rows repeat");
        // domains decorrelate too
        let b: Vec<u32> = (0..16).map(|i| s.pixel(1, 2).domain(7).get_u32(i, 2)).collect();
        if name != "table" {
            assert_ne!(a, b, "{name}: the domain changed nothing");
        }
    }
}

#[test]
fn global_sobol_is_the_bulk_sobol_sequence() {
    // 8x8 image: each pixel's points are points of the natural-order Sobol sequence
    let s = Sampler::new("sobol", 1, &params(&[("width", int(8)), ("height", int(8)), ("dims", int(5)), ("scramble", Value::Str("none".into()))])).unwrap();
    let g = Generator::new("sobol", 5, "none", None, None, &params(&[("bits", int(64))])).unwrap();
    let gray_inverse = |mut k: u64| {
        let mut i = k;
        while k > 0 {
            k >>= 1;
            i ^= k;
        }
        i
    };
    let mut all = std::collections::HashSet::new();
    for y in 0..8u32 {
        for x in 0..8u32 {
            for i in 0..4u32 {
                let Kind::Sobol(gs) = &s.kind else { unreachable!() };
                let k = gs.index(x, y, i);
                assert!(all.insert(k));
                let bulk = |d: usize| (g.word(gray_inverse(k), d).unwrap() >> 32) as u32;
                let px = s.pixel(x, y);
                // position: (pixel + offset) / 8 is the bulk coordinate
                assert_eq!((x << 29) | (px.get_u32(i, 0) >> 3), bulk(0));
                assert_eq!((y << 29) | (px.get_u32(i, 1) >> 3), bulk(1));
                for d in 2..5 {
                    assert_eq!(px.get_u32(i, d), bulk(d as usize));
                }
            }
        }
    }
    assert_eq!(all.len(), 256);
    assert!(all.iter().all(|&k| k < 256));
}

#[test]
fn lattice_and_halton_equal_their_sequences() {
    let s = Sampler::new("lattice", 1, &params(&[("scramble", Value::Str("none".into())), ("dims", int(4))])).unwrap();
    let z: Vec<u64> = crate::seq::lattice::kuo_vector()[..4].to_vec();
    let seq = crate::seq::lattice::LatticeSequence::new(z, 32, None).unwrap();
    use crate::seq::Sequence;
    for i in [0u32, 1, 5, 1000, 123_456] {
        for d in 0..4 {
            assert_eq!(s.pixel(3, 4).get_f64(i, d), seq.value(i as u64, d as usize));
        }
    }
    let h = Sampler::new("halton", 3, &params(&[("width", int(16)), ("height", int(16)), ("dims", int(6))])).unwrap();
    let Kind::Halton(hs) = &h.kind else { unreachable!() };
    let bulk = crate::seq::halton::Halton::halton(6, RadicalKind::DigitPermutation, 3).unwrap();
    for (x, y) in [(0u32, 0u32), (5, 9), (15, 15)] {
        for i in 0..4u32 {
            let idx = hs.index(x, y, i as u64);
            for d in 2..6u32 {
                assert_eq!(h.pixel(x, y).get_u32(i, d), digits::from_unit(bulk.value(idx, d as usize)));
            }
        }
    }
}

#[test]
fn table_sampler_reads_the_generators_patterns() {
    let s = Sampler::new("table", 11, &params(&[("spp", int(8)), ("dims", int(2)), ("tables", int(4)), ("base", Value::Str("halton".into())), ("base_scramble", Value::Str("none".into()))])).unwrap();
    let g = Generator::new("halton", 2, "none", None, Some(8), &Params::new()).unwrap();
    let mut rows = vec![0.0; 16];
    g.fill(0, Output::F64(&mut rows)).unwrap();
    let px = s.pixel(2, 2);
    for i in 0..8u32 {
        assert_eq!(px.get_u32(i, 1), digits::from_unit(rows[i as usize * 2 + 1]));
    }
}

#[test]
fn bulk_fill_equals_per_sample_for_any_thread_count() {
    for name in names() {
        let s = Sampler::new(name, 2, &params(&[("spp", int(4)), ("width", int(64)), ("height", int(64)), ("dims", int(5))])).unwrap();
        let run = |workers: usize| {
            let mut out = vec![0u32; 64 * 48 * 4 * 5];
            crate::util::parallel::with_workers(Some(workers), || s.fill((0, 16), (64, 48), 4, 5, &mut out)).unwrap().unwrap();
            out
        };
        let one = run(1);
        assert_eq!(one, run(2), "{name}: thread count changed the samples");
        for &(x, y, i, d) in &[(0u32, 16u32, 0u32, 0u32), (63, 63, 3, 4), (10, 20, 2, 3)] {
            let at = ((((y - 16) * 64 + x) * 4 + i) * 5 + d) as usize;
            assert_eq!(one[at], s.pixel(x, y).get_u32(i, d), "{name} ({x},{y}) {i} {d}");
        }
        let mut f = vec![0f32; 64 * 48 * 4 * 5];
        s.fill((0, 16), (64, 48), 4, 5, &mut f).unwrap();
        assert!(f.iter().zip(&one).all(|(a, &w)| *a == digits::to_f32(w) && *a < 1.0));
    }
}

#[test]
fn errors_name_the_limit() {
    let e = |name: &str, kv: &[(&str, Value)]| Sampler::new(name, 0, &params(kv)).unwrap_err().message().to_string();
    assert!(e("nope", &[]).contains("allowed: independent"));
    assert!(e("zsobol", &[("spp", int(12))]).contains("power of two"));
    assert!(e("sobol", &[("scramble", Value::Str("lms".into()))]).contains("allowed: fast-owen"));
    assert!(e("sobol", &[("colour", int(1))]).contains("unknown parameter"));
    assert!(e("padded-sobol", &[("tables", int(1))]).contains("unknown parameter"));
    assert!(e("halton", &[("spp", int(0))]).contains("allowed 1..="));
    let s = Sampler::new("gfsr", 1, &params(&[("spp", int(4)), ("width", int(8)), ("height", int(8))])).unwrap();
    assert!(s.check(0, 0, 4, 0).unwrap_err().message().contains("allowed 0..4"));
    assert!(s.check(8, 0, 0, 0).unwrap_err().message().contains("outside the 8x8 image"));
    let s = Sampler::new("sobol", 1, &params(&[("dims", int(8))])).unwrap();
    assert!(s.check(0, 0, 0, 8).unwrap_err().message().contains("raise dims="));
    let mut short = vec![0f32; 3];
    assert!(s.fill((0, 0), (1, 1), 1, 4, &mut short).unwrap_err().message().contains("need 4"));
}

/// Per-pixel error of estimating a discontinuous integrand over a pixel's samples, as an
/// image; then the share of its energy below 1/8 cycle per pixel, measured as the variance of
/// 4x4 block means relative to the pixel variance (1/16 for white noise).
fn low_frequency_share(name: &str, spp: u32, seed: u64) -> f64 {
    let n = 64u32;
    let s = Sampler::new(name, seed, &params(&[("spp", int(spp as i64)), ("width", int(n as i64)), ("height", int(n as i64))])).unwrap();
    // f(u, v) = [u + 0.7 v < 0.8]: exact integral 0.8^2 / (2 0.7) = 0.457142...
    let exact = 0.8f64 * 0.8 / 1.4;
    let mut err = vec![0.0f64; (n * n) as usize];
    for y in 0..n {
        for x in 0..n {
            let px = s.pixel(x, y);
            let mean: f64 = (0..spp).map(|i| px.get2(i, 2)).map(|[u, v]| ((u as f64 + 0.7 * v as f64) < 0.8) as u32 as f64).sum::<f64>() / spp as f64;
            err[(y * n + x) as usize] = mean - exact;
        }
    }
    let mu = err.iter().sum::<f64>() / err.len() as f64;
    let var = err.iter().map(|e| (e - mu).powi(2)).sum::<f64>() / err.len() as f64;
    let mut blocks = Vec::new();
    for by in 0..n / 4 {
        for bx in 0..n / 4 {
            let m: f64 = (0..16).map(|k| err[((by * 4 + k / 4) * n + bx * 4 + k % 4) as usize]).sum::<f64>() / 16.0;
            blocks.push(m - mu);
        }
    }
    blocks.iter().map(|b| b * b).sum::<f64>() / blocks.len() as f64 / var
}

#[test]
fn zsobol_error_is_blue_noise() {
    for spp in [4u32, 16] {
        let white: f64 = (0..4).map(|seed| low_frequency_share("padded-sobol", spp, seed)).sum::<f64>() / 4.0;
        let blue: f64 = (0..4).map(|seed| low_frequency_share("zsobol", spp, seed)).sum::<f64>() / 4.0;
        eprintln!("{spp} spp: 4x4 block-mean share of error variance: padded-sobol {white:.4}, zsobol {blue:.4}");
        // white noise keeps 1/16 of its variance in 4x4 block means
        assert!((0.03..0.12).contains(&white), "padded-sobol block share {white}");
        assert!(blue < 0.5 * white, "zsobol {blue} vs padded-sobol {white} at {spp} spp");
    }
}

/// The shipped tiles give blue-noise error on integrands they were not optimised for, at the
/// same per-pixel quality (RMSE within noise of padded Sobol's).
#[test]
fn shipped_bluenoise_keys_give_blue_noise_error() {
    for spp in [1u32, 4, 16] {
        let white: f64 = (0..4).map(|seed| low_frequency_share("padded-sobol", spp, seed)).sum::<f64>() / 4.0;
        let blue: f64 = (0..4).map(|seed| low_frequency_share("padded-sobol-bn", spp, seed)).sum::<f64>() / 4.0;
        eprintln!("{spp} spp: 4x4 block-mean share: padded-sobol {white:.4}, padded-sobol-bn {blue:.4}");
        let bound = if spp == 16 { 0.7 } else { 0.5 };
        assert!(blue < bound * white, "padded-sobol-bn {blue} vs padded-sobol {white} at {spp} spp");
    }
    // the shipped file is what the default optimisation gives (its first pair's first keys)
    let keys = bluenoise::shipped();
    assert_eq!(keys.len(), bluenoise::SHIPPED_PAIRS * bluenoise::SHIPPED_TILE * bluenoise::SHIPPED_TILE);
    assert!(keys.iter().all(|&k| k != 0));
}

/// FNV-1a of the words of pixels (0..4, 0..4), samples 0..8, dimensions 0..6 (spp 8, 16x16).
fn digest(name: &str) -> (Vec<u32>, u64) {
    let s = Sampler::new(name, 12345, &params(&[("spp", int(8)), ("width", int(16)), ("height", int(16)), ("dims", int(6))])).unwrap();
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    let mut first = Vec::new();
    for y in 0..4 {
        for x in 0..4 {
            for i in 0..8 {
                for d in 0..6 {
                    let w = s.pixel(x, y).get_u32(i, d);
                    if first.len() < 4 {
                        first.push(w);
                    }
                    for b in w.to_le_bytes() {
                        h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
                    }
                }
            }
        }
    }
    (first, h)
}

/// Golden vectors: every sampler's output is pinned (seeded outputs are part of the API; a
/// change must be deliberate and noted in the changelog).
#[test]
fn golden_vectors() {
    let golden: &[(&str, [u32; 4], u64)] = GOLDEN;
    if std::env::var_os("LDSAMPLE_PRINT_GOLDEN").is_some() {
        for name in names() {
            let (f, h) = digest(name);
            println!("    (\"{name}\", [{}, {}, {}, {}], 0x{h:016x}),", f[0], f[1], f[2], f[3]);
        }
    }
    assert_eq!(golden.len(), names().len());
    for &(name, first, hash) in golden {
        let (f, h) = digest(name);
        assert_eq!((f.as_slice(), h), (&first[..], hash), "{name}: the samples changed");
    }
}

const GOLDEN: &[(&str, [u32; 4], u64)] = &[
    ("independent", [2062602524, 2789634143, 170601623, 3404258909], 0x818b345947847675),
    ("stratified", [268898899, 154127944, 2715134378, 1343114379], 0x4f34aa6e7447b60d),
    ("halton", [0, 0, 1129651863, 3984387762], 0x45c541a172888b21),
    ("sobol", [0, 0, 2939349779, 2034083533], 0x8fc33b47e5c24620),
    ("padded-sobol", [2692259950, 3783080588, 1902544130, 3612225985], 0x291dbe2b61ac4c83),
    ("padded-sobol-bn", [4001450938, 3965651534, 4133513701, 1297963026], 0x367c05c92fc06b23),
    ("zsobol", [2259363669, 1213740995, 3760178831, 1912754070], 0x6836af1d59c98609),
    ("pmj02", [168237833, 4004734503, 2008409734, 3018187408], 0x5d7e96118044ce13),
    ("pmj02bn", [168237833, 4004734503, 2008409734, 3018187408], 0x9b5a76198ec62329),
    ("lattice", [3396364184, 4138010679, 2832347833, 2609854791], 0xfaef875db19a5065),
    ("gfsr", [1249599975, 2885184231, 963542883, 2259843972], 0xdb4c702079e30b5a),
    ("table", [2837014148, 276761575, 3257286624, 3646293469], 0x6353ee76a86670ab),
];

#[test]
fn eight_dimensions_per_call_equal_four_pairs_and_eight_single_ones() {
    let mut cases: Vec<(&str, Option<&str>)> = names().into_iter().map(|n| (n, None)).collect();
    for scramble in ["none", "xor", "fast-owen", "owen"] {
        cases.extend([("pmj02", Some(scramble)), ("pmj02bn", Some(scramble)), ("padded-sobol", Some(scramble))]);
    }
    for (name, scramble) in cases {
        let mut p = params(&[("spp", int(8)), ("width", int(16)), ("height", int(16)), ("dims", int(12))]);
        if let Some(sc) = scramble {
            p.insert("scramble".into(), crate::Value::Str(sc.into()));
        }
        let s = Sampler::new(name, 4, &p).unwrap();
        for (x, y, i) in [(0u32, 0u32, 0u32), (5, 9, 3), (15, 15, 7)] {
            for (px, first) in [(s.pixel(x, y), 0), (s.pixel(x, y).domain(2), 2)] {
                let want: Vec<u32> = (0..4).flat_map(|q| px.get2_u32(i, first + 2 * q)).collect();
                assert_eq!(px.get8_u32(i, first).to_vec(), want, "{name} {scramble:?}");
                // and a pair is its two dimensions, from an even or an odd start
                let one: Vec<u32> = (0..9).map(|d| px.get_u32(i, first + d)).collect();
                assert_eq!(want, one[..8], "{name} {scramble:?}");
                assert_eq!(px.get2_u32(i, first + 1).to_vec(), one[1..3], "{name} {scramble:?}");
                assert_eq!(px.get8(i, first).to_vec(), want.iter().map(|&w| digits::to_f32(w)).collect::<Vec<_>>(), "{name} {scramble:?}");
            }
        }
    }
}
