//! Lewis-Payne GFSR: u_i = u_{i-p+q} XOR u_{i-p} on 32- or 64-bit words, for a primitive
//! trinomial x^p + x^q + 1 (Lewis & Payne, J. ACM 20(3), 1973). Output U_i = u_i / 2^L.
//!
//! Every bit column of the words is one m-sequence a (a_{k+p} = a_{k+q} + a_k) read at its own
//! offset: bit column j of u_i is a_{o_j + i}. The initialisations differ only in the offsets:
//! Lewis-Payne's o_j = discard + j * delay, the k-distributed one (Fushimi & Tezuka, CACM 26(7),
//! 1983) offsets chosen so that the vectors of a_{o_j + i} (j < v, i < k) are linearly
//! independent, which is their necessary and sufficient condition for k consecutive words to be
//! equidistributed to v bits over the full period. A term a_t is a linear form in the p initial
//! bits whose coefficients are those of x^t mod f, so every offset, however large, costs only a
//! polynomial power, and seeking to any index is exact (u_{s+t} = sum_k c_k u_{s+k} for
//! x^t mod f = sum_k c_k x^k).

use crate::util::hash::purpose;
use crate::error::{Error, Result};
use crate::arith::gf2::{self, Modulus, Poly};
use crate::util::pcg::Pcg64;
use crate::util::word::{FromWord, Word};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// Named trinomials (p, q), with where each comes from.
pub const PRESETS: [(&str, usize, usize, &str); 5] = [
    ("lewis-payne", 98, 27, "Lewis & Payne 1973"),
    ("r250", 250, 103, "Kirkpatrick & Stoll 1981"),
    ("m521", 521, 32, "Ripley 1987; Fushimi 1990; Okumura 1991 (the default)"),
    ("m607", 607, 273, "Tootill et al. 1973"),
    ("m1279", 1279, 418, "TestU01 / Brent's tables"),
];

/// The default trinomial: x^521 + x^32 + 1, the "M-sequence" generator of the Japanese
/// literature of the paper's time (Fushimi 1990; Okumura 1991).
pub const DEFAULT_PQ: (usize, usize) = (521, 32);

/// Largest degree accepted.
pub const MAX_P: usize = 100_000;

/// How the p initial words are made.
#[derive(Debug, Clone, PartialEq)]
pub enum Init {
    /// Column j at offset discard + j * delay (classic: delay = 100 p, discard = 5000 p).
    LewisPayne {
        /// Offset between consecutive bit columns.
        delay: u64,
        /// Outputs skipped after initialisation.
        discard: u64,
    },
    /// Offsets chosen so k consecutive words are equidistributed to `resolution` bits.
    FushimiTezuka {
        /// Words equidistributed together.
        k: usize,
        /// Bits of each word the k-distribution covers.
        resolution: usize,
        /// Starting column delay of the offset search.
        delay: u64,
        /// Outputs skipped after initialisation.
        discard: u64,
    },
    /// p words drawn from PCG64(seed) (every column nonzero).
    Seeded,
}

impl Init {
    /// The names of the inits.
    pub const NAMES: [&'static str; 3] = ["lewis-payne", "fushimi-tezuka", "seeded"];
}

/// Whether x^p + x^q + 1 is primitive (cached).
pub fn check_trinomial(p: usize, q: usize) -> Result<()> {
    static CACHE: OnceLock<Mutex<HashMap<(usize, usize), bool>>> = OnceLock::new();
    if !(2..=MAX_P).contains(&p) || q == 0 || q >= p {
        return Err(Error::invalid(format!("gfsr: need 1 <= q < p <= {MAX_P}; got p={p}, q={q}")));
    }
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    let known = cache.lock().ok().and_then(|c| c.get(&(p, q)).copied());
    let ok = match known {
        Some(ok) => ok,
        None => {
            let ok = gf2::is_primitive(&Poly::from_exponents(&[p, q, 0]))
                .map_err(|e| Error::invalid(format!("gfsr: x^{p} + x^{q} + 1: {}", e.message())))?;
            if let Ok(mut c) = cache.lock() {
                c.insert((p, q), ok);
            }
            ok
        }
    };
    if ok {
        Ok(())
    } else {
        let names: Vec<String> = PRESETS.iter().map(|(n, p, q, _)| format!("{n} ({p},{q})")).collect();
        Err(Error::invalid(format!(
            "gfsr: x^{p} + x^{q} + 1 is not a primitive trinomial, so the period would not be 2^{p} - 1; known good: {}",
            names.join(", ")
        )))
    }
}

/// A GFSR word stream, seekable, shared read-only between threads.
#[derive(Debug, Clone)]
pub struct Gfsr<W: Word> {
    p: usize,
    q: usize,
    modulus: Arc<Modulus>,
    /// u_0 .. u_{2p-2}: enough to jump to any index.
    base: Arc<Vec<W>>,
    /// Offsets o_j of the bit columns (most significant first), when defined.
    offsets: Option<Vec<u128>>,
    /// The basic m-sequence fill a_0 .. a_{p-1}, as a polynomial-sized bit vector.
    fill: Poly,
}

impl<W: Word> Gfsr<W> {
    /// Builds the generator; `seed` None keeps the classic all-ones fill of the basic m-sequence.
    pub fn new(p: usize, q: usize, init: &Init, seed: Option<u64>) -> Result<Self> {
        check_trinomial(p, q)?;
        let f = Poly::from_exponents(&[p, q, 0]);
        let modulus = Arc::new(Modulus::new(&f));
        let l = W::BITS as usize;
        let fill = match seed {
            None => Poly::from_exponents(&(0..p).collect::<Vec<_>>()),
            Some(s) => {
                let mut g = Pcg64::new(s, purpose::STREAM_GFSR_FILL);
                loop {
                    let exps: Vec<usize> = (0..p).filter(|_| g.next_u64() >> 63 == 1).collect();
                    if !exps.is_empty() {
                        break Poly::from_exponents(&exps);
                    }
                }
            }
        };
        let (words, offsets) = match init {
            Init::Seeded => {
                let s = seed.unwrap_or(0);
                let mut g = Pcg64::new(s, purpose::STREAM_GFSR_SEEDED);
                let mut w: Vec<W> = (0..p).map(|_| W::from_u64(g.next_u64())).collect();
                // a zero column would stay zero forever
                for b in 0..W::BITS {
                    if w.iter().all(|x| (*x >> b) & W::ONE == W::default()) {
                        w[b as usize % p] ^= W::ONE << b;
                    }
                }
                (w, None)
            }
            Init::LewisPayne { delay, discard } => {
                let offs: Vec<u128> = (0..l).map(|j| *discard as u128 + j as u128 * *delay as u128).collect();
                check_independent(&modulus, &offs[..l.min(p)], p, *delay)?;
                (words_from_offsets::<W>(&modulus, &fill, &offs, p), Some(offs))
            }
            Init::FushimiTezuka { k, resolution, delay, discard } => {
                let offs = k_distributed_offsets(&modulus, l, *k, *resolution, *delay, *discard)?;
                (words_from_offsets::<W>(&modulus, &fill, &offs, p), Some(offs))
            }
        };
        let mut base = words;
        for i in p..2 * p - 1 {
            let v = base[i - p] ^ base[i - p + q];
            base.push(v);
        }
        Ok(Gfsr { p, q, modulus, base: Arc::new(base), offsets, fill })
    }

    /// The degree p of the trinomial.
    pub fn p(&self) -> usize {
        self.p
    }
    /// Its middle exponent q.
    pub fn q(&self) -> usize {
        self.q
    }
    /// Column offsets o_j (bit column j of u_i is a_{o_j + i}), for the offset-based inits.
    pub fn offsets(&self) -> Option<&[u128]> {
        self.offsets.as_deref()
    }

    /// u_t .. u_{t+p-1}.
    fn state_at(&self, t: u128) -> Vec<W> {
        let p = self.p;
        if t < p as u128 {
            let t = t as usize;
            return self.base[t..t + p].to_vec();
        }
        let c = self.modulus.x_pow(t);
        let mut s = vec![W::default(); p];
        for k in c.exponents() {
            for (si, &b) in s.iter_mut().zip(&self.base[k..k + p]) {
                *si ^= b;
            }
        }
        s
    }

    /// Words u_t .. u_{t + out.len() - 1}, converted.
    pub fn fill_run<T: FromWord<W>>(&self, t: u128, out: &mut [T]) {
        let (p, q) = (self.p, self.q);
        const BLOCK: usize = 4096;
        let b = BLOCK.max(p);
        let mut buf = vec![W::default(); p + b];
        buf[..p].copy_from_slice(&self.state_at(t));
        let mut done = 0;
        while done < out.len() {
            // buf[0..p] holds the next p words; extend by b words
            let mut k = p;
            while k < p + b {
                let c = (p - q).min(p + b - k);
                let (lo, hi) = buf.split_at_mut(k);
                let (a, bq) = (&lo[k - p..k - p + c], &lo[k - p + q..k - p + q + c]);
                for ((o, &x), &y) in hi[..c].iter_mut().zip(a).zip(bq) {
                    *o = x ^ y;
                }
                k += c;
            }
            let take = b.min(out.len() - done);
            for (o, &w) in out[done..done + take].iter_mut().zip(&buf[..take]) {
                *o = T::from_word(w);
            }
            done += take;
            buf.copy_within(b..b + p, 0);
        }
    }

    /// Output words per parallel task: enough to amortise a jump (about p^2 / 2 XORs).
    pub fn chunk_words(&self) -> usize {
        (2 * self.p * self.p).max(1 << 16)
    }

    /// The largest k such that k consecutive words are equidistributed to v bits over the
    /// period (Fushimi-Tezuka's rank condition); None for the seeded initialisation.
    pub fn k_distribution(&self, v: usize) -> Option<usize> {
        let offs = self.offsets.as_ref()?;
        let v = v.min(offs.len());
        let mut basis = Basis::new(self.p);
        let mut cols: Vec<Poly> = offs[..v].iter().map(|&o| self.modulus.x_pow(o)).collect();
        for k in 0..=self.p / v.max(1) {
            if k == self.p / v.max(1) {
                return Some(k);
            }
            for c in cols.iter_mut() {
                if !basis.insert(c) {
                    return Some(k);
                }
                *c = self.modulus.times_x(c);
            }
        }
        Some(0)
    }

    /// The basic m-sequence fill (a_0 .. a_{p-1}).
    pub fn basic_fill(&self) -> &Poly {
        &self.fill
    }
}

/// Word i has bit column j (most significant first) equal to a_{o_j + i}, i < p.
/// Refuses column offsets whose bit columns are linearly dependent (the first min(L, p) of
/// them): dependent columns repeat or cancel each other, so the words stop being uniform (a
/// delay of 0 mod 2^p - 1 makes every column equal: points (0, 0) or (0.99.., 0.99..)).
fn check_independent(m: &Modulus, offs: &[u128], p: usize, delay: u64) -> Result<()> {
    let mut basis = Basis::new(p);
    for (j, &o) in offs.iter().enumerate() {
        if !basis.insert(&m.x_pow(o)) {
            return Err(Error::invalid(format!(
                "gfsr: delay = {delay} makes bit column {j} a combination of the columns before it (every column is the m-sequence at offset discard + j delay, and these offsets are linearly dependent modulo x^p + x^q + 1, e.g. delay = 0 mod 2^p - 1); choose another delay (the classic is 100 p)"
            )));
        }
    }
    Ok(())
}

fn words_from_offsets<W: Word>(m: &Modulus, fill: &Poly, offs: &[u128], p: usize) -> Vec<W> {
    let l = W::BITS as usize;
    let mut w = vec![W::default(); p];
    for (j, &o) in offs.iter().enumerate() {
        let mut c = m.x_pow(o);
        for wi in w.iter_mut() {
            if parity(&c, fill) {
                *wi ^= W::ONE << (l - 1 - j) as u32;
            }
            c = m.times_x(&c);
        }
    }
    w
}

fn parity(a: &Poly, b: &Poly) -> bool {
    a.words().iter().zip(b.words()).fold(0u32, |acc, (x, y)| acc ^ (x & y).count_ones()) & 1 == 1
}

/// Incremental GF(2) elimination over vectors of p bits.
struct Basis {
    rows: Vec<(usize, Vec<u64>)>,
    words: usize,
}

impl Basis {
    fn new(p: usize) -> Self {
        Basis { rows: Vec::new(), words: p.div_ceil(64) }
    }
    /// Adds v; false (and no change) when v is in the span.
    fn insert(&mut self, v: &Poly) -> bool {
        let mut x = v.words().to_vec();
        x.resize(self.words, 0);
        for (piv, r) in &self.rows {
            if x[piv / 64] >> (piv % 64) & 1 == 1 {
                x.iter_mut().zip(r).for_each(|(a, b)| *a ^= b);
            }
        }
        match x.iter().enumerate().find(|(_, &w)| w != 0) {
            None => false,
            Some((k, &w)) => {
                self.rows.push((k * 64 + w.trailing_zeros() as usize, x));
                true
            }
        }
    }
    fn truncate(&mut self, n: usize) {
        self.rows.truncate(n);
    }
    fn len(&self) -> usize {
        self.rows.len()
    }
}

/// Offsets for columns 0..l: the first `resolution` columns moved forward until the k x
/// resolution vectors are independent; the rest as Lewis-Payne.
fn k_distributed_offsets(m: &Modulus, l: usize, k: usize, v: usize, delay: u64, discard: u64) -> Result<Vec<u128>> {
    let p = m.degree();
    if v == 0 || v > l {
        return Err(Error::invalid(format!("gfsr: resolution must be in 1..={l}; got {v}")));
    }
    if k == 0 || k * v > p {
        return Err(Error::invalid(format!(
            "gfsr: k-distribution to {v} bits needs 1 <= k <= p / {v} = {}; got k={k}",
            p / v
        )));
    }
    let mut offs: Vec<u128> = (0..l).map(|j| discard as u128 + j as u128 * delay as u128).collect();
    let mut basis = Basis::new(p);
    const TRIES: usize = 100_000;
    for j in 0..v {
        let mut tries = 0;
        'column: loop {
            let keep = basis.len();
            let mut c = m.x_pow(offs[j]);
            for _ in 0..k {
                if !basis.insert(&c) {
                    basis.truncate(keep);
                    offs[j] += 1;
                    tries += 1;
                    if tries > TRIES {
                        return Err(Error::failed(format!("gfsr: no offset for column {j} gave {k}-distribution in {TRIES} tries")));
                    }
                    continue 'column;
                }
                c = m.times_x(&c);
            }
            break;
        }
    }
    Ok(offs)
}

/// Points from a GFSR stream: non-overlapping d-tuples (U_{dn}, ..., U_{dn+d-1}), optionally
/// served from a precomputed lookup table of the first rows (the paper's Table 6).
#[derive(Debug, Clone)]
///
/// # Example
/// ```
/// use ldsample::seq::gfsr::{Gfsr, GfsrPoints, Init};
/// let g = Gfsr::<u32>::new(98, 27, &Init::LewisPayne { delay: 9800, discard: 490000 }, None).unwrap();
/// let pts = GfsrPoints::new(g, 2, None);
/// let mut rows = vec![0u32; 3 * 2];
/// pts.fill(0, &mut rows);
/// assert_eq!(rows[5], pts.word(2, 1)); // random access equals the run
/// ```
pub struct GfsrPoints<W: Word> {
    gen: Gfsr<W>,
    d: usize,
    /// Rows 0..table_rows, row-major, shared read-only by every clone and thread.
    table: Option<Arc<Vec<W>>>,
}

impl<W: Word + FromWord<W>> GfsrPoints<W> {
    /// `table_rows` Some(r) precomputes rows 0..r (memory checked by the caller).
    pub fn new(gen: Gfsr<W>, d: usize, table_rows: Option<u64>) -> Self {
        let mut g = GfsrPoints { gen, d, table: None };
        if let Some(r) = table_rows {
            let mut t = vec![W::default(); r as usize * d];
            g.fill_direct(0, &mut t);
            g.table = Some(Arc::new(t));
        }
        g
    }

    /// The underlying word stream.
    pub fn generator(&self) -> &Gfsr<W> {
        &self.gen
    }

    /// Rows in the lookup table, if there is one.
    pub fn table_rows(&self) -> Option<u64> {
        self.table.as_ref().map(|t| (t.len() / self.d) as u64)
    }

    /// Rows start..start+n (n = out.len() / d) by running the recurrence.
    pub fn fill_direct<T: FromWord<W>>(&self, start: u64, out: &mut [T]) {
        use rayon::prelude::*;
        let t0 = start as u128 * self.d as u128;
        let chunk = self.gen.chunk_words();
        if out.len() <= chunk {
            self.gen.fill_run(t0, out);
            return;
        }
        out.par_chunks_mut(chunk)
            .enumerate()
            .for_each(|(c, part)| self.gen.fill_run(t0 + (c * chunk) as u128, part));
    }

    /// The word of coordinate `dim` of point `index` (word index*d + dim of the stream).
    pub fn word(&self, index: u64, dim: usize) -> W {
        let t = index as u128 * self.d as u128 + dim as u128;
        match &self.table {
            Some(tab) => tab[t as usize],
            None => {
                let mut o = [W::default()];
                self.gen.fill_run(t, &mut o);
                o[0]
            }
        }
    }

    /// Rows start..start+n: from the table when there is one (the caller keeps them in range).
    pub fn fill<T: FromWord<W>>(&self, start: u64, out: &mut [T]) {
        match &self.table {
            Some(t) => {
                let s = start as usize * self.d;
                let n = out.len();
                out.iter_mut().zip(&t[s..s + n]).for_each(|(o, &w)| *o = T::from_word(w));
            }
            None => self.fill_direct(start, out),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bit-level LFSR: the m-sequence a_{k+p} = a_{k+q} + a_k from the fill.
    fn naive_bits(p: usize, q: usize, fill: &Poly, n: usize) -> Vec<u8> {
        let mut a: Vec<u8> = (0..p).map(|i| fill.bit(i) as u8).collect();
        while a.len() < n {
            let k = a.len() - p;
            a.push(a[k + q] ^ a[k]);
        }
        a
    }

    fn words<W: Word + FromWord<W>>(g: &Gfsr<W>, t: u128, n: usize) -> Vec<W> {
        let mut out = vec![W::default(); n];
        g.fill_run(t, &mut out);
        out
    }

    #[test]
    fn columns_are_the_m_sequence_at_their_offsets() {
        let g = Gfsr::<u32>::new(98, 27, &Init::LewisPayne { delay: 9800, discard: 490_000 }, Some(3)).unwrap();
        let offs = g.offsets().unwrap().to_vec();
        let need = (*offs.last().unwrap() as usize) + 2000;
        let a = naive_bits(98, 27, g.basic_fill(), need);
        let w = words(&g, 0, 1500);
        for (i, &x) in w.iter().enumerate() {
            for (j, &o) in offs.iter().enumerate() {
                assert_eq!((x >> (31 - j)) & 1, a[o as usize + i] as u32, "word {i} column {j}");
            }
        }
    }

    #[test]
    fn recurrence_holds_and_seeking_is_exact() {
        for (p, q) in [(98usize, 27usize), (521, 32)] {
            let g = Gfsr::<u64>::new(p, q, &Init::LewisPayne { delay: 100 * p as u64, discard: 5000 * p as u64 }, None).unwrap();
            let w = words(&g, 0, 20_000);
            for i in p..w.len() {
                assert_eq!(w[i], w[i - p] ^ w[i - p + q]);
            }
            for t in [1u128, 97, 98, 99, 1000, 12_345] {
                assert_eq!(words(&g, t, 600), w[t as usize..t as usize + 600].to_vec(), "seek {t}");
            }
        }
    }

    #[test]
    fn period_is_2p_minus_1() {
        // x^7 + x + 1 and x^10 + x^3 + 1 are primitive
        for (p, q) in [(7usize, 1usize), (10, 3), (15, 1)] {
            let g = Gfsr::<u32>::new(p, q, &Init::LewisPayne { delay: 3, discard: 0 }, Some(1)).unwrap();
            let per = (1usize << p) - 1;
            let w = words(&g, 0, 2 * per + p);
            assert_eq!(&w[per..per + p], &w[..p], "period divides 2^{p}-1");
            // no proper divisor of the period is a period
            for dv in (1..per).filter(|k| per % k == 0) {
                assert_ne!(&w[dv..dv + p], &w[..p], "p={p} period {dv}");
            }
        }
        assert!(check_trinomial(8, 3).is_err());
        assert!(check_trinomial(98, 28).is_err());
    }

    /// Counts k-tuples of v-bit words over one full period.
    fn tuple_counts(g: &Gfsr<u32>, p: usize, k: usize, v: usize) -> HashMap<u64, usize> {
        let per = (1usize << p) - 1;
        let w = words(g, 0, per + k);
        let mut h = HashMap::new();
        for n in 0..per {
            let key = (0..k).fold(0u64, |acc, i| acc << v | (w[n + i] >> (32 - v)) as u64);
            *h.entry(key).or_insert(0) += 1;
        }
        h
    }

    #[test]
    fn fushimi_tezuka_init_is_k_distributed_over_the_period() {
        for (p, q, k, v) in [(7usize, 1usize, 2usize, 3usize), (10, 3, 5, 2), (15, 1, 3, 5), (17, 3, 2, 8)] {
            let init = Init::FushimiTezuka { k, resolution: v, delay: 100 * p as u64, discard: 0 };
            let g = Gfsr::<u32>::new(p, q, &init, Some(9)).unwrap();
            let h = tuple_counts(&g, p, k, v);
            let each = 1usize << (p - k * v);
            assert_eq!(h.len(), (1 << (k * v)) - (each == 1) as usize, "every pattern occurs");
            for (&key, &c) in &h {
                assert_eq!(c, if key == 0 { each - 1 } else { each }, "p={p} k={k} v={v} pattern {key}");
            }
            assert!(g.k_distribution(v).unwrap() >= k);
        }
    }

    #[test]
    fn k_distribution_diagnostic_agrees_with_counting() {
        // Lewis-Payne delays need not be k-distributed; the rank test must say exactly when
        let p = 10;
        for delay in [1u64, 2, 3, 7, 100] {
            let g = Gfsr::<u32>::new(p, 3, &Init::LewisPayne { delay, discard: 0 }, Some(2)).unwrap();
            let k = g.k_distribution(2).unwrap();
            for kk in 1..=5usize {
                let h = tuple_counts(&g, p, kk, 2);
                let nonzero = h.keys().filter(|&&key| key != 0).count();
                let equi = nonzero == (1 << (2 * kk)) - 1;
                assert_eq!(equi, kk <= k, "delay {delay} k {kk} (diagnostic {k})");
            }
        }
    }

    /// Regression (issue 12): delay = 0 (or any delay = 0 mod 2^p - 1) made every bit column
    /// equal and was accepted, giving points (0, 0) or (0.99.., 0.99..). It is refused now.
    #[test]
    fn dependent_columns_are_refused() {
        for delay in [0u64, 127, 254] {
            let e = Gfsr::<u32>::new(7, 1, &Init::LewisPayne { delay, discard: 0 }, None).unwrap_err();
            assert!(e.message().contains("linearly dependent"), "{e}");
        }
        assert!(Gfsr::<u32>::new(98, 27, &Init::LewisPayne { delay: 0, discard: 490_000 }, None).is_err());
        assert!(Gfsr::<u32>::new(7, 1, &Init::LewisPayne { delay: 3, discard: 0 }, None).is_ok());
    }
}
