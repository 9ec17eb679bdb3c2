//! Bytes as a generator request (name, d, randomization, size, parameters): a clean error, or
//! points in [0, 1) whose random access equals the bulk fill.
#![no_main]
use ldsample::registry::{catalogue, Generator, Output, Params, Value};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if data.len() < 8 {
        return;
    }
    let cat = catalogue();
    let info = &cat[data[0] as usize % cat.len()];
    let d = 1 + data[1] as usize % 8;
    let scramble = info.randomizations[data[2] as usize % info.randomizations.len()];
    let size = Some(1 + u16::from_le_bytes([data[3], data[4]]) as u64 % 512);
    let mut p = Params::new();
    let rest = &data[5..];
    for chunk in rest.chunks(9).take(3) {
        if chunk.len() < 9 || info.params.is_empty() {
            break;
        }
        let key = info.params[chunk[0] as usize % info.params.len()].name.to_string();
        let raw = i64::from_le_bytes(chunk[1..9].try_into().unwrap());
        let v = match chunk[0] % 4 {
            0 => Value::Int(raw),
            1 => Value::Int(raw % 64),
            2 => Value::Float(f64::from_bits(raw as u64)),
            _ => Value::Str(String::from_utf8_lossy(&chunk[1..9]).into_owned()),
        };
        p.insert(key, v);
    }
    if p.contains_key("directions") {
        return; // a path: the direction_table target covers the parser
    }
    let Ok(g) = Generator::new(info.name, d, scramble, Some(7), size, &p) else { return };
    let rows = (g.capacity().min(16) as usize).max(1);
    let mut buf = vec![0.0; rows * d];
    if g.fill(0, Output::F64(&mut buf)).is_ok() {
        for (k, &x) in buf.iter().enumerate() {
            assert!((0.0..1.0).contains(&x));
            assert_eq!(g.value((k / d) as u64, k % d).unwrap().to_bits(), x.to_bits());
        }
    }
});
