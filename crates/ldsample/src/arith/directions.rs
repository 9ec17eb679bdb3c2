//! Sobol direction numbers from Joe & Kuo's `new-joe-kuo-6.21201` table.
//!
//! Source: S. Joe and F. Y. Kuo, "Constructing Sobol sequences with better two-dimensional
//! projections", SIAM J. Sci. Comput. 30 (2008) 2635-2654. The table ships in `data/joe-kuo/`
//! with its BSD-style licence. It is the table SciPy and PyTorch use, so unscrambled points
//! agree with theirs bit for bit.

use crate::error::{Error, Result};
use crate::util::word::Word;
use std::sync::OnceLock;

/// The most dimensions the table provides (dimension 1 is van der Corput, then 21200 rows).
pub const MAX_DIM: usize = 21201;

const TABLE: &str = include_str!("../../data/joe-kuo/new-joe-kuo-6.21201");

/// One row of the table: primitive polynomial degree s, inner coefficients a, initial m_1..m_s.
#[derive(Debug, Clone)]
pub struct PolyRow {
    /// Degree of the primitive polynomial.
    pub s: u32,
    /// Its interior coefficients as a bit mask.
    pub a: u32,
    /// The initial direction numbers m_1..m_s.
    pub m: Vec<u32>,
}

fn rows() -> &'static [PolyRow] {
    static ROWS: OnceLock<Vec<PolyRow>> = OnceLock::new();
    // the shipped table passes `parse_table` (tested, primitivity included), so this cannot
    // fail; certifying 21200 polynomials again at every start would cost 0.2 s
    ROWS.get_or_init(|| parse(TABLE, false).unwrap_or_default())
}

/// The most bytes a direction table may have (the 21201-dimension table is 1.5 MB).
pub const MAX_TABLE_BYTES: u64 = 64 << 20;

/// Parses a direction-number table in Joe & Kuo's format: an optional header line, then one
/// row per dimension 2, 3, ... holding `d s a m_1 .. m_s` (dimension, degree, interior
/// coefficients, initial direction numbers). Every row is checked: consecutive dimensions,
/// 1 <= s <= 63, a < 2^(s-1), each m_k odd and below 2^k, and a primitive polynomial not
/// used before (the construction needs distinct primitive polynomials). Errors name the line.
pub fn parse_table(text: &str) -> Result<Vec<PolyRow>> {
    parse(text, true)
}

fn parse(text: &str, certify: bool) -> Result<Vec<PolyRow>> {
    let mut out: Vec<PolyRow> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    let mut header = false;
    for (i, line) in text.lines().enumerate() {
        let no = i + 1;
        let tokens: Vec<&str> = line.split_whitespace().collect();
        if tokens.is_empty() {
            continue;
        }
        if out.is_empty() && !header && tokens[0].parse::<u64>().is_err() {
            header = true; // the header line (only before the first row)
            continue;
        }
        let bad = |why: String| Error::invalid(format!("direction table line {no}: {why}"));
        let f: Vec<u64> = tokens.iter().map(|t| t.parse::<u64>().map_err(|_| bad(format!("'{t}' is not a non-negative integer")))).collect::<Result<_>>()?;
        if f.len() < 4 {
            return Err(bad(format!("a row is 'd s a m_1 .. m_s'; got {} numbers", f.len())));
        }
        let (d, deg, a) = (f[0], f[1], f[2]);
        let want = out.len() as u64 + 2;
        if d != want {
            return Err(bad(format!("dimension {d} where {want} comes next (rows start at dimension 2, in order)")));
        }
        if !(1..=63).contains(&deg) {
            return Err(bad(format!("degree s = {deg}; allowed 1..=63")));
        }
        if a >> (deg - 1) != 0 {
            return Err(bad(format!("a = {a} has more than s - 1 = {} bits", deg - 1)));
        }
        if f.len() != 3 + deg as usize {
            return Err(bad(format!("degree {deg} needs {deg} initial numbers m_1..m_{deg}; got {}", f.len() - 3)));
        }
        for (k, &m) in f[3..].iter().enumerate() {
            if m % 2 == 0 || m >> (k + 1) != 0 {
                return Err(bad(format!("m_{} = {m} must be odd and below 2^{}", k + 1, k + 1)));
            }
        }
        let mask = (1u128 << deg) | ((a as u128) << 1) | 1;
        let poly = crate::arith::gf2::Poly::from_mask(mask);
        if certify && !crate::arith::gf2::is_primitive(&poly).map_err(|e| bad(e.message().to_string()))? {
            return Err(bad(format!("{} is not a primitive polynomial", crate::arith::gf2::format_poly(&poly))));
        }
        if !seen.insert(mask) {
            return Err(bad(format!("{} is used by an earlier dimension", crate::arith::gf2::format_poly(&poly))));
        }
        out.push(PolyRow { s: deg as u32, a: a as u32, m: f[3..].iter().map(|&m| m as u32).collect() });
    }
    if out.is_empty() {
        return Err(Error::invalid("direction table: no rows (expected 'd s a m_1 .. m_s' lines from dimension 2)"));
    }
    Ok(out)
}

/// Reads and parses a direction table file (`parse_table`), with the file named in errors.
pub fn read_table(path: &str) -> Result<Vec<PolyRow>> {
    let meta = std::fs::metadata(path).map_err(|e| Error::invalid(format!("direction table '{path}': {e}")))?;
    if meta.len() > MAX_TABLE_BYTES {
        return Err(Error::too_large(format!("direction table '{path}' has {} bytes; allowed up to {MAX_TABLE_BYTES}", meta.len())));
    }
    let bytes = std::fs::read(path).map_err(|e| Error::invalid(format!("direction table '{path}': {e}")))?;
    let text = String::from_utf8(bytes).map_err(|_| Error::invalid(format!("direction table '{path}' is not UTF-8 text")))?;
    parse_table(&text).map_err(|e| Error::invalid(format!("'{path}': {}", e.message())))
}

/// The direction numbers of dimensions 0..d as W-bit words, laid out `v[k * d + j]` (bit k of
/// the index, dimension j), so one row XORs into a point's state in a single vector pass.
pub fn direction_matrix<W: Word>(d: usize) -> Result<Vec<W>> {
    if d == 0 || d > MAX_DIM {
        return Err(Error::invalid(format!("sobol: d={d} is out of range; allowed 1..={MAX_DIM} (Joe-Kuo table)")));
    }
    direction_matrix_from(rows(), d)
}

/// `direction_matrix` from another table (rows for dimensions 2..): d <= rows + 1.
pub fn direction_matrix_from<W: Word>(rows: &[PolyRow], d: usize) -> Result<Vec<W>> {
    if d == 0 || d > rows.len() + 1 {
        return Err(Error::invalid(format!("sobol: d={d} is out of range for this direction table; allowed 1..={}", rows.len() + 1)));
    }
    let bits = W::BITS as usize;
    let mut out = vec![W::default(); bits * d];
    let mut v = vec![W::default(); bits];
    for j in 0..d {
        if j == 0 {
            for (k, vk) in v.iter_mut().enumerate() {
                *vk = W::ONE << (bits - 1 - k) as u32;
            }
        } else {
            let row = &rows[j - 1];
            let s = row.s as usize;
            for k in 0..bits.min(s) {
                v[k] = W::from_u64(row.m[k] as u64) << (bits - 1 - k) as u32;
            }
            for k in s..bits {
                let mut x = v[k - s] ^ (v[k - s] >> s as u32);
                for l in 1..s {
                    if (row.a >> (s - 1 - l)) & 1 == 1 {
                        x ^= v[k - l];
                    }
                }
                v[k] = x;
            }
        }
        for k in 0..bits {
            out[k * d + j] = v[k];
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_has_all_rows() {
        // parse_table also certifies every polynomial primitive and distinct
        assert_eq!(parse_table(TABLE).unwrap().len() + 1, MAX_DIM);
    }

    #[test]
    fn bad_tables_name_the_line_and_the_fault() {
        let ok = "d s a m_i\n2 1 0 1\n3 2 1 1 3\n";
        assert_eq!(parse_table(ok).unwrap().len(), 2);
        let v = direction_matrix_from::<u32>(&parse_table(ok).unwrap(), 3).unwrap();
        assert_eq!(v, direction_matrix::<u32>(3).unwrap()); // the first rows of Joe-Kuo's table
        for (text, needle) in [
            ("", "no rows"),
            ("2 1 0 1\n4 2 1 1 3", "line 2: dimension 4 where 3"),
            ("2 1 0 2", "m_1 = 2 must be odd"),
            ("2 2 1 1", "needs 2 initial numbers"),
            ("2 2 3 1 3", "more than s - 1"),
            ("2 2 0 1 3", "not a primitive polynomial"),
            ("2 1 0 1\n3 1 0 1", "used by an earlier dimension"),
            ("2 1 0 x", "'x' is not"),
            ("2 99 0 1", "degree s = 99"),
        ] {
            let e = parse_table(text).unwrap_err().message().to_string();
            assert!(e.contains(needle), "{text:?}: {e}");
        }
        assert!(direction_matrix_from::<u32>(&parse_table(ok).unwrap(), 4).unwrap_err().message().contains("allowed 1..=3"));
    }

    #[test]
    fn second_dimension_is_x_plus_1() {
        // m_k = 1, 3, 5, 15, 17, 51 for the polynomial x + 1 (NOTES section 1.3).
        let v = direction_matrix::<u32>(2).unwrap();
        let m: Vec<u32> = (0..6).map(|k| v[k * 2 + 1] >> (31 - k)).collect();
        assert_eq!(m, vec![1, 3, 5, 15, 17, 51]);
    }

    #[test]
    fn out_of_range_dimension_is_refused() {
        assert!(direction_matrix::<u32>(0).is_err());
        assert!(direction_matrix::<u32>(MAX_DIM + 1).is_err());
        assert!(direction_matrix::<u64>(MAX_DIM).is_ok());
    }
}
