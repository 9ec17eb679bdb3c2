//! The render-like loop every sampler is measured in: W x H pixels x spp samples x 8
//! dimensions, a distinct seed per pixel, every value summed so nothing is optimised away:
//! into one accumulator per lane of a call (2, 4 or 8), as a renderer adds each dimension's
//! contribution to its own quantity; one running sum would make every contender wait on a
//! chain of dependent float additions (4 cycles each), which hid the samplers' own cost.
//! Each function returns the sum; the caller times it.

use ldsample::sampler::Sampler;
use openqmc::SamplerImpl;

/// Pixels per side, samples per pixel, dimensions per sample.
pub const W: u32 = 256;
/// Samples per pixel.
pub const SPP: u32 = 16;
/// Dimensions per sample.
pub const DIMS: u32 = 8;

/// ldsample, two dimensions at a time; the pixel state is built per (pixel, index), as a
/// renderer's StartPixelSample does.
pub fn ours(s: &Sampler) -> f32 {
    let mut acc = [0.0f32; 2];
    for y in 0..W {
        for x in 0..W {
            for i in 0..SPP {
                let px = s.pixel(x, y);
                for d in (0..DIMS).step_by(2) {
                    let [a, b] = px.get2(i, d);
                    acc[0] += a;
                    acc[1] += b;
                }
            }
        }
    }
    acc.iter().sum()
}

/// ldsample, eight dimensions per call (the 8-wide path where the sampler has one).
pub fn ours_wide(s: &Sampler) -> f32 {
    let mut acc = [0.0f32; 8];
    for y in 0..W {
        for x in 0..W {
            for i in 0..SPP {
                let px = s.pixel(x, y);
                for d in (0..DIMS).step_by(8) {
                    let v = px.get8(i, d);
                    for (a, x) in acc.iter_mut().zip(v) {
                        *a += x;
                    }
                }
            }
        }
    }
    acc.iter().sum()
}

/// ldsample, one dimension per call.
pub fn ours_scalar(s: &Sampler) -> f32 {
    let mut acc = 0.0f32;
    for y in 0..W {
        for x in 0..W {
            for i in 0..SPP {
                let px = s.pixel(x, y);
                for d in 0..DIMS {
                    acc += px.get(i, d);
                }
            }
        }
    }
    acc
}

fn seed(x: u32, y: u32) -> u32 {
    (y * W + x).wrapping_mul(0x9e37_79b9) ^ 0x1234_5678
}

/// sobol_burley, four dimensions per call.
pub fn burley_4d() -> f32 {
    let mut acc = [0.0f32; 4];
    for y in 0..W {
        for x in 0..W {
            let s = seed(x, y);
            for i in 0..SPP {
                for set in 0..DIMS / 4 {
                    let v = sobol_burley::sample_4d(i, set, s);
                    for (a, x) in acc.iter_mut().zip(v) {
                        *a += x;
                    }
                }
            }
        }
    }
    acc.iter().sum()
}

/// sobol_burley, one dimension per call.
pub fn burley_1d() -> f32 {
    let mut acc = 0.0f32;
    for y in 0..W {
        for x in 0..W {
            let s = seed(x, y);
            for i in 0..SPP {
                for d in 0..DIMS {
                    acc += sobol_burley::sample(i, d, s);
                }
            }
        }
    }
    acc
}

/// An openqmc-rs sampler: a root per (pixel, index), one 4D domain per four dimensions.
pub fn openqmc<T: SamplerImpl>() -> f32 {
    T::warm_cache();
    let mut acc = [0.0f32; 4];
    for y in 0..W as i32 {
        for x in 0..W as i32 {
            for i in 0..SPP as i32 {
                let root = openqmc::Sampler::<T>::new(x, y, 0, i);
                for k in 0..(DIMS / 4) as i32 {
                    let v = root.new_domain(k).draw_sample_f32::<4>();
                    for (a, x) in acc.iter_mut().zip(v) {
                        *a += x;
                    }
                }
            }
        }
    }
    acc.iter().sum()
}

/// Every contender: (name, peer it is judged against or "", the loop).
pub fn contenders() -> Vec<(&'static str, Box<dyn Fn() -> f32>)> {
    let mk = |name: &str, scramble: Option<&str>| {
        let mut p = ldsample::Params::new();
        p.insert("spp".into(), ldsample::Value::Int(SPP as i64));
        p.insert("width".into(), ldsample::Value::Int(W as i64));
        p.insert("height".into(), ldsample::Value::Int(W as i64));
        p.insert("dims".into(), ldsample::Value::Int(DIMS as i64));
        if let Some(s) = scramble {
            p.insert("scramble".into(), ldsample::Value::Str(s.into()));
        }
        Sampler::new(name, 1, &p).unwrap()
    };
    let mut out: Vec<(&'static str, Box<dyn Fn() -> f32>)> = Vec::new();
    for (label, name, scr) in [
        ("ldsample padded-sobol (fast-owen)", "padded-sobol", None),
        ("ldsample padded-sobol-bn", "padded-sobol-bn", None),
        ("ldsample zsobol", "zsobol", None),
        ("ldsample sobol (global)", "sobol", None),
        ("ldsample pmj02", "pmj02", None),
        ("ldsample pmj02bn", "pmj02bn", None),
        ("ldsample lattice", "lattice", None),
        ("ldsample stratified", "stratified", None),
        ("ldsample halton", "halton", None),
        ("ldsample independent", "independent", None),
    ] {
        let s = mk(name, scr);
        out.push((label, Box::new(move || ours(&s))));
    }
    let s = mk("padded-sobol", None);
    out.push(("ldsample padded-sobol, 1 dim/call", Box::new(move || ours_scalar(&s))));
    let s = mk("padded-sobol", None);
    out.push(("ldsample padded-sobol, 8 dims/call", Box::new(move || ours_wide(&s))));
    let s = mk("padded-sobol-bn", None);
    out.push(("ldsample padded-sobol-bn, 8 dims/call", Box::new(move || ours_wide(&s))));
    let s = mk("zsobol", None);
    out.push(("ldsample zsobol, 8 dims/call", Box::new(move || ours_wide(&s))));
    let s = mk("pmj02", None);
    out.push(("ldsample pmj02, 8 dims/call", Box::new(move || ours_wide(&s))));
    let s = mk("pmj02bn", None);
    out.push(("ldsample pmj02bn, 8 dims/call", Box::new(move || ours_wide(&s))));
    // openqmc's pmj scrambles by XOR (random digit scrambling) after an index shuffle: this is
    // ours under the same kind of scramble
    let s = mk("pmj02", Some("xor"));
    out.push(("ldsample pmj02 (xor)", Box::new(move || ours(&s))));
    let s = mk("pmj02", Some("xor"));
    out.push(("ldsample pmj02 (xor), 8 dims/call", Box::new(move || ours_wide(&s))));
    let s = mk("lattice", None);
    out.push(("ldsample lattice, 8 dims/call", Box::new(move || ours_wide(&s))));
    // the others' get8: four pairs' shared work once (the global Sobol index, the independent
    // generator's jump), or four get2 calls
    for (label, name) in [
        ("ldsample sobol (global), 8 dims/call", "sobol"),
        ("ldsample stratified, 8 dims/call", "stratified"),
        ("ldsample halton, 8 dims/call", "halton"),
        ("ldsample independent, 8 dims/call", "independent"),
    ] {
        let s = mk(name, None);
        out.push((label, Box::new(move || ours_wide(&s))));
    }
    out.push(("sobol_burley sample_4d", Box::new(burley_4d)));
    out.push(("sobol_burley sample", Box::new(burley_1d)));
    out.push(("openqmc sobol", Box::new(openqmc::<openqmc::sobol::SobolImpl>)));
    out.push(("openqmc sobolbn", Box::new(openqmc::<openqmc::sobolbn::SobolBnImpl>)));
    out.push(("openqmc pmj", Box::new(openqmc::<openqmc::pmj::PmjImpl>)));
    out.push(("openqmc pmjbn", Box::new(openqmc::<openqmc::pmjbn::PmjBnImpl>)));
    out.push(("openqmc lattice", Box::new(openqmc::<openqmc::lattice::LatticeImpl>)));
    out.push(("openqmc latticebn", Box::new(openqmc::<openqmc::latticebn::LatticeBnImpl>)));
    out
}

