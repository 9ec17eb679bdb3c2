use ldsample::metrics::star::{star_exact, bracket::star_bracket, ta::{star_ta, TaOptions}, StarBox};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args[1].parse().unwrap();
    let d: usize = args[2].parse().unwrap();
    let what = &args[3];
    let gen = ldsample::registry::Generator::new("sobol", d, "owen", Some(1), None, &Default::default()).unwrap();
    let mut x = vec![0.0; n * d];
    gen.fill(0, ldsample::registry::Output::F64(&mut x)).unwrap();
    let t = std::time::Instant::now();
    if what == "exact" {
        let v = star_exact(&x, d).unwrap();
        println!("exact {:.6e} {:.3}s", v.value, t.elapsed().as_secs_f64());
    } else {
        let lb = if what == "bta" { star_ta(&x, d, &TaOptions { iterations: 20000, trials: 4, seed: 1, deadline: None }).unwrap() } else { StarBox { value: 0.0, corner: vec![1.0; d], closed: false } };
        let t1 = t.elapsed().as_secs_f64();
        let b = star_bracket(&x, d, lb, None, 50_000_000).unwrap();
        println!("bracket ta {t1:.3}s lower {:.6e} upper {:.6e} exact {} cells {} {:.3}s", b.lower.value, b.upper, b.exact, b.cells, t.elapsed().as_secs_f64());
    }
}
