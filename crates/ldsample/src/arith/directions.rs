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
    ROWS.get_or_init(|| {
        TABLE
            .lines()
            .skip(1)
            .filter(|l| !l.trim().is_empty())
            .map(|line| {
                let f: Vec<u32> = line.split_whitespace().map(|t| t.parse().expect("direction table is numeric")).collect();
                PolyRow { s: f[1], a: f[2], m: f[3..].to_vec() }
            })
            .collect()
    })
}

/// The direction numbers of dimensions 0..d as W-bit words, laid out `v[k * d + j]` (bit k of
/// the index, dimension j), so one row XORs into a point's state in a single vector pass.
pub fn direction_matrix<W: Word>(d: usize) -> Result<Vec<W>> {
    if d == 0 || d > MAX_DIM {
        return Err(Error::invalid(format!("sobol: d={d} is out of range; allowed 1..={MAX_DIM} (Joe-Kuo table)")));
    }
    let bits = W::BITS as usize;
    let mut out = vec![W::default(); bits * d];
    let rows = rows();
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
        assert_eq!(rows().len() + 1, MAX_DIM);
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
