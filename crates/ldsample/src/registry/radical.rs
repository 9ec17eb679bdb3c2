//! Catalogue entries of the radical-inverse family: the Halton sequence and the Hammersley set.

use crate::randomize::RadicalKind;
use crate::registry::params::{param, GeneratorInfo};
use crate::registry::stream::Unit;
use crate::registry::Entry;
use crate::seq::halton::Halton;
use std::sync::Arc;

/// The Halton and Hammersley entries.
pub(crate) fn entries() -> Vec<Entry> {
    vec![
        Entry {
            info: GeneratorInfo {
                name: "halton",
                family: "radical",
                kind: "sequence",
                doc: "Halton sequence, radical inverse in the j-th prime base in dimension j",
                randomizations: &RadicalKind::NAMES,
                params: vec![],
                integer: None,
                max_dim: crate::arith::radical::MAX_PRIMES,
            },
            size_rule: None,
            build: |r| {
                let g = Halton::halton(r.d, RadicalKind::parse(r.scramble, r.name)?, r.seed_or_entropy())?;
                let c = g.capacity() as u128;
                Ok((Arc::new(Unit { seq: g, reseed: Some(Halton::reseeded) }), c))
            },
        },
        Entry {
            info: GeneratorInfo {
                name: "hammersley",
                family: "radical",
                kind: "point set",
                doc: "Hammersley set (n/N, phi_2(n), phi_3(n), ...), N = size",
                randomizations: &RadicalKind::NAMES,
                params: vec![param("size", "n", "the set size N (rows start..start+n of it are returned)")],
                integer: None,
                max_dim: crate::arith::radical::MAX_PRIMES + 1,
            },
            size_rule: None,
            build: |r| {
                let n = r.need_size()?;
                let g = Halton::hammersley(n, r.d, RadicalKind::parse(r.scramble, r.name)?, r.seed_or_entropy())?;
                Ok((Arc::new(Unit { seq: g, reseed: Some(Halton::reseeded) }), n as u128))
            },
        },
    ]
}
