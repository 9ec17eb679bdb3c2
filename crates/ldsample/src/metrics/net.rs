//! The t-value of a base-2 digital net, from its generator matrices recovered from the points.

use crate::error::{Error, Result};

/// Generator matrices of a base-2 digital net given as its 2^m points (integer words, `bits`
/// digits, top-aligned in u32): the points must form a GF(2)-linear space of dimension m (an
/// error otherwise). Returns, per coordinate, the m columns (basis images) as words.
pub fn net_matrices(words: &[u32], s: usize, m: usize) -> Result<Vec<Vec<u32>>> {
    let n = words.len() / s;
    if n != 1 << m || words.len() % s != 0 {
        return Err(Error::invalid(format!("a digital net of 2^{m} points needs {} rows; got {n}", 1u64 << m)));
    }
    // Gaussian elimination over the concatenated words picks a basis among the points
    let row = |i: usize| -> Vec<u32> { words[i * s..(i + 1) * s].to_vec() };
    let mut basis: Vec<(usize, Vec<u32>)> = Vec::new(); // (pivot bit, reduced vector)
    let mut chosen: Vec<Vec<u32>> = Vec::new();
    for i in 0..n {
        let orig = row(i);
        let mut v = orig.clone();
        for (piv, b) in &basis {
            if v[piv / 32] >> (31 - piv % 32) & 1 == 1 {
                v.iter_mut().zip(b).for_each(|(a, c)| *a ^= c);
            }
        }
        if let Some(w) = v.iter().position(|&x| x != 0) {
            let piv = w * 32 + v[w].leading_zeros() as usize;
            basis.push((piv, v));
            chosen.push(orig);
            if chosen.len() > m {
                break;
            }
        }
    }
    if chosen.len() != m {
        return Err(Error::invalid(format!("the points span a space of dimension {} over GF(2), not m = {m}: not a digital net", chosen.len())));
    }
    // closure: every point is in the span (2^m distinct points spanning dim m are then the space)
    let mut seen = std::collections::HashSet::new();
    for i in 0..n {
        seen.insert(row(i));
    }
    if seen.len() != n {
        return Err(Error::invalid("repeated points: not a digital net of 2^m distinct points"));
    }
    Ok((0..s).map(|j| chosen.iter().map(|c| c[j]).collect()).collect())
}

fn rank(rows: &mut [u32]) -> usize {
    let mut r = 0;
    for bit in (0..32).rev() {
        if let Some(p) = (r..rows.len()).find(|&i| rows[i] >> bit & 1 == 1) {
            rows.swap(r, p);
            let piv = rows[r];
            for (i, x) in rows.iter_mut().enumerate() {
                if i != r && *x >> bit & 1 == 1 {
                    *x ^= piv;
                }
            }
            r += 1;
        }
    }
    r
}

/// The t-value: the least t such that for every (d_1..d_s) with sum m - t, the first d_j rows
/// of the matrices C_j are linearly independent. `cols[j]` holds the m columns of C_j as
/// words whose top bit is row 0.
pub fn t_value(cols: &[Vec<u32>], m: usize) -> Result<usize> {
    let s = cols.len();
    if s == 0 || cols.iter().any(|c| c.len() != m) || m > 32 {
        return Err(Error::invalid("t_value needs s >= 1 matrices of m <= 32 columns each"));
    }
    // row r of C_j as an m-bit word over the columns
    let rows: Vec<Vec<u32>> = cols
        .iter()
        .map(|c| (0..m.min(32)).map(|r| c.iter().enumerate().fold(0u32, |w, (k, &col)| w | ((col >> (31 - r)) & 1) << (31 - k))).collect())
        .collect();
    let ok = |k: usize| -> bool {
        // all compositions of k into s parts, each part <= m
        let mut parts = vec![0usize; s];
        fn rec(j: usize, left: usize, parts: &mut Vec<usize>, rows: &[Vec<u32>], m: usize) -> bool {
            let s = parts.len();
            if j == s - 1 {
                if left > m {
                    return true; // impossible composition: nothing to check
                }
                parts[j] = left;
                let mut stack: Vec<u32> = (0..s).flat_map(|i| rows[i][..parts[i]].iter().copied()).collect();
                let k = stack.len();
                return rank(&mut stack) == k;
            }
            for p in 0..=left.min(m) {
                parts[j] = p;
                if !rec(j + 1, left - p, parts, rows, m) {
                    return false;
                }
            }
            true
        }
        rec(0, k, &mut parts, &rows, m)
    };
    for t in 0..=m {
        if ok(m - t) {
            return Ok(t);
        }
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::randomize::NoRandomizer;
    use crate::seq::{sobol::Sobol, Scrambled};

    #[test]
    fn sobol_2d_is_a_0_m_2_net() {
        for m in [4usize, 6, 8] {
            let n = 1usize << m;
            let mut w = vec![0u32; 2 * n];
            let g = Scrambled::new(Sobol::<u32>::new(2).unwrap(), NoRandomizer);
            g.fill(0, &mut w).unwrap();
            let cols = net_matrices(&w, 2, m).unwrap();
            assert_eq!(t_value(&cols, m).unwrap(), 0);
            let mut w3 = vec![0u32; 3 * n];
            let g3 = Scrambled::new(Sobol::<u32>::new(3).unwrap(), NoRandomizer);
            g3.fill(0, &mut w3).unwrap();
            assert_eq!(t_value(&net_matrices(&w3, 3, m).unwrap(), m).unwrap(), 1);
        }
    }
}
