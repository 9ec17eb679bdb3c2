//! Hostile inputs for every public entry point of the core, generated (a fixed-seed fuzzer,
//! so CI sees the same cases every run): every generator with random dimensions, sizes,
//! randomization names and parameter values; every metric on points with NaN, infinities,
//! out-of-range values and odd shapes; every warp with degenerate parameters; the
//! periodogram. Each call must return a clean error or a correct-looking result (finite, in
//! range, random access equal to the bulk fill) and never panic.

use ldsample::registry::{catalogue, Generator, Output, Params, Value};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The fuzzer's seed offset: 0 in CI; `HOSTILE_SEED=k` explores other cases.
fn seed(k: u64) -> u64 {
    k + std::env::var("HOSTILE_SEED").ok().and_then(|s| s.parse::<u64>().ok()).unwrap_or(0) * 1000
}

/// SplitMix64: a tiny deterministic source of cases.
struct Cases(u64);

impl Cases {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len() as u64) as usize]
    }
    fn uniform(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A float that is usually in [0, 1) and sometimes hostile.
    fn coord(&mut self) -> f64 {
        match self.below(40) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -0.0,
            3 => 1.0,
            4 => -1e-300,
            5 => 1.0 + f64::EPSILON,
            6 => f64::MIN_POSITIVE,
            _ => (self.next() >> 11) as f64 / (1u64 << 53) as f64,
        }
    }
    fn value(&mut self) -> Value {
        match self.below(12) {
            0 => Value::Int(i64::MIN),
            1 => Value::Int(i64::MAX),
            2 => Value::Int(-(self.below(5) as i64)),
            3 => Value::Int(self.below(70) as i64),
            4 => Value::Float(f64::NAN),
            5 => Value::Float(-1.5),
            6 => Value::Float((self.next() >> 11) as f64 / (1u64 << 53) as f64),
            7 => Value::Str(String::new()),
            8 => Value::Str("1,2,,3".into()),
            9 => Value::Str("\u{0}\u{ffff}x".into()),
            10 => Value::Bool(self.below(2) == 0),
            _ => Value::IntList((0..self.below(4)).map(|_| self.below(1 << 20) as i64 - 3).collect()),
        }
    }
}

/// Runs `f`, failing the test (with the case) if it panics.
fn no_panic<R>(what: &str, f: impl FnOnce() -> R) -> R {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(p) => {
            let msg = p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_default();
            panic!("{what}: panicked: {msg}");
        }
    }
}

#[test]
fn generators_under_hostile_parameters() {
    let mut c = Cases(seed(1));
    let (mut built, mut refused) = (0, 0);
    for info in catalogue() {
        for _ in 0..120 {
            let d = match c.below(8) {
                0 => 0,
                1 => info.max_dim,
                2 => info.max_dim.saturating_add(1),
                _ => 1 + c.below(5) as usize,
            };
            let scramble = match c.below(6) {
                0 => "bogus",
                1 => "",
                _ => *c.pick(info.randomizations),
            };
            let size = match c.below(6) {
                0 => None,
                1 => Some(0),
                2 => Some(u64::MAX),
                _ => Some(1 + c.below(300)),
            };
            let mut p = Params::new();
            for _ in 0..c.below(3) {
                let key = if c.below(5) == 0 || info.params.is_empty() { "no-such-param".to_string() } else { c.pick(&info.params).name.to_string() };
                p.insert(key, c.value());
            }
            let seed = if c.below(4) == 0 { None } else { Some(c.next()) };
            let case = format!("{}(d={d}, scramble={scramble:?}, size={size:?}, params={p:?})", info.name);
            if std::env::var_os("HOSTILE_TRACE").is_some() {
                eprintln!("{case}");
            }
            let g = no_panic(&case, || Generator::new(info.name, d, scramble, seed, size, &p));
            let Ok(g) = g else {
                refused += 1;
                continue;
            };
            built += 1;
            // a few rows: finite, in [0, 1), and random access equal to the bulk fill
            let rows = (g.capacity().min(64) as usize).clamp(1, (4096 / g.dim()).max(1));
            let mut buf = vec![0.0; rows * g.dim()];
            let filled = no_panic(&case, || g.fill(0, Output::F64(&mut buf)));
            if filled.is_err() {
                continue;
            }
            assert!(buf.iter().all(|v| (0.0..1.0).contains(v)), "{case}: a value outside [0, 1)");
            for _ in 0..64 {
                let k = c.below(buf.len() as u64) as usize;
                let v = buf[k];
                let (i, j) = ((k / g.dim()) as u64, k % g.dim());
                assert_eq!(no_panic(&case, || g.value(i, j)).unwrap().to_bits(), v.to_bits(), "{case}: value({i}, {j})");
            }
            // past the end and past the dimension: errors
            assert!(no_panic(&case, || g.value(u64::MAX, 0)).is_err() || g.capacity() > u64::MAX as u128);
            assert!(no_panic(&case, || g.value(0, g.dim())).is_err());
            let mut tail = vec![0.0; g.dim()];
            let _ = no_panic(&case, || g.fill(u64::MAX, Output::F64(&mut tail)));
        }
    }
    eprintln!("generators: {built} built and checked, {refused} refused cleanly");
    assert!(built > 100 && refused > 200, "built {built}, refused {refused}");
}

#[test]
fn metrics_on_hostile_points() {
    let mut c = Cases(seed(2));
    let mut ok = 0;
    for _ in 0..1500 {
        let d = c.below(7) as usize;
        let n = c.below(40) as usize;
        let mut x: Vec<f64> = (0..n * d.max(1) + if c.below(10) == 0 { 1 } else { 0 }).map(|_| c.uniform()).collect();
        if !x.is_empty() && c.below(3) == 0 {
            let k = c.below(x.len() as u64) as usize;
            x[k] = c.coord(); // often hostile
        }
        let method = if c.below(12) == 0 { "bogus" } else { *c.pick(&ldsample::metrics::METHODS) };
        let iterations = match c.below(4) {
            0 => None,
            1 => Some(0),
            _ => Some(1 + c.below(200) as usize),
        };
        let case = format!("{method} of {} values in d = {d} (iterations {iterations:?})", x.len());
        let r = no_panic(&case, || ldsample::metrics::evaluate(&x, d, method, iterations, c.0));
        if let Ok(e) = r {
            ok += 1;
            assert!(e.value.is_finite() && e.value >= 0.0, "{case}: {}", e.value);
            if method.starts_with("star") || method == "extreme" {
                assert!(e.value <= 1.0, "{case}: {}", e.value);
            }
        }
    }
    eprintln!("metrics: 1500 cases, {ok} answered");
    assert!(ok > 100, "only {ok} valid cases");
}

#[test]
fn warps_and_spectra_on_hostile_input() {
    let mut c = Cases(seed(3));
    let mut ok = 0;
    for _ in 0..2000 {
        let w = c.pick(&ldsample::warp::WARPS);
        let inverse = c.below(2) == 0;
        let np = match c.below(5) {
            0 => c.below(20) as usize,
            _ if w.params == usize::MAX => 3 * (3 + c.below(3) as usize),
            _ => w.params,
        };
        let mut params: Vec<f64> = (0..np).map(|_| 2.0 * c.uniform() - 1.0).collect();
        if !params.is_empty() && c.below(4) == 0 {
            let k = c.below(np as u64) as usize;
            params[k] = *c.pick(&[0.0, f64::NAN, f64::INFINITY, 1e300]);
        }
        if w.name == "cone" && !params.is_empty() && c.below(2) == 0 {
            params[0] = c.uniform(); // a valid cos(theta_max)
        }
        let dim = if inverse { w.out_dim } else { 2 };
        let rows = c.below(6) as usize;
        let mut x: Vec<f64> = Vec::new();
        for _ in 0..rows {
            if inverse {
                // unit directions (or disk points), the warps' outputs
                let (u, v) = (c.uniform(), c.uniform());
                let (z, phi) = (1.0 - 2.0 * u, std::f64::consts::TAU * v);
                let r = (1.0 - z * z).max(0.0).sqrt();
                if dim == 2 {
                    x.extend([0.7 * r * phi.cos(), 0.7 * r * phi.sin()]);
                } else {
                    x.extend([r * phi.cos(), r * phi.sin(), z]);
                }
            } else {
                x.extend([c.uniform(), c.uniform()]);
            }
        }
        if c.below(8) == 0 {
            x.push(0.5); // a ragged row
        } else if !x.is_empty() && c.below(4) == 0 {
            let k = c.below(x.len() as u64) as usize;
            x[k] = c.coord() * 3.0 - 1.0; // often out of the domain
        }
        let case = format!("{} (inverse {inverse}) of {} values, params {params:?}", w.name, x.len());
        if inverse {
            if let Ok(p) = no_panic(&case, || ldsample::warp::pdf(w.name, &x, &params)) {
                assert!(p.iter().all(|v| v.is_finite() && *v >= 0.0), "{case}: pdf {p:?}");
            }
            if let Ok(m) = no_panic(&case, || ldsample::warp::measure(w.name, &params)) {
                assert!(m.is_finite() && m >= 0.0, "{case}: measure {m}");
            }
        }
        if let Ok((out, od)) = no_panic(&case, || ldsample::warp::apply(w.name, &x, &params, inverse)) {
            ok += 1;
            assert!(out.iter().all(|v| v.is_finite()), "{case}: {out:?} (dim {od})");
        }
    }
    eprintln!("warps: 2000 cases, {ok} answered");
    assert!(ok > 300, "only {ok} valid warp cases");
    for _ in 0..200 {
        let n = c.below(30) as usize;
        let xy: Vec<f64> = (0..2 * n + if c.below(8) == 0 { 1 } else { 0 }).map(|_| c.coord()).collect();
        let k = *c.pick(&[0usize, 1, 2, 3, 8, 16, 4096]);
        let case = format!("periodogram of {} values, K = {k}", xy.len());
        if let Ok(p) = no_panic(&case, || ldsample::metrics::spectrum::periodogram(&xy, k)) {
            assert!(p.len() == k * k && p.iter().all(|v| v.is_finite() && *v >= 0.0), "{case}");
        }
    }
}

/// The inputs `cargo fuzz` found (fuzz/), kept as regressions.
#[test]
fn cases_found_by_cargo_fuzz() {
    use ldsample::registry::{Generator, Params, Value};
    // a radius so small that the 4D grid size overflowed u128 (a panic in debug builds)
    let mut p = Params::new();
    p.insert("radius".into(), Value::Float(1e-15));
    let e = Generator::new("poisson-disk", 4, "none", Some(1), Some(10), &p).err().expect("refused");
    assert!(e.message().contains("too small"), "{e}");
    // a concentric-disk inverse far outside the disk gave NaN
    let e = ldsample::warp::apply("concentric-disk", &[6e-154, 1.7e156], &[], true).unwrap_err();
    assert!(e.message().contains("unit disk"), "{e}");
    // a spherical polygon of vanishing solid angle gave an infinite density
    let tiny = [1.0, 0.0, 1.0, 1.0, 1e-300, 1.0, 1.0, 0.0, 1.0 + 1e-300];
    assert!(ldsample::warp::pdf("spherical-polygon", &[0.0, 0.0, 1.0], &tiny).map(|p| p[0].is_finite()).unwrap_or(true));
    // n-rooks tables are priced before they are built
    let e = Generator::new("n-rooks", 4000, "none", Some(1), Some(u32::MAX as u64), &Params::new()).err().expect("refused");
    assert!(e.message().contains("memory limit") || e.message().contains("working memory"), "{e}");
}
