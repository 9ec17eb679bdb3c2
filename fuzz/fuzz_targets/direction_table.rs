//! Any text as a Joe-Kuo direction table: a clean error, or rows whose direction matrix builds.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(rows) = ldsample::arith::directions::parse_table(text) {
            let d = rows.len().min(64) + 1;
            let v = ldsample::arith::directions::direction_matrix_from::<u32>(&rows, d).expect("a parsed table builds");
            // every column of a valid table is a bijection on the top bits: the leading bit is set
            for j in 0..d {
                assert!(v[j] >> 31 == 1, "dimension {j}");
            }
        }
    }
});
