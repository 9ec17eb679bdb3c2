//! Integer arithmetic the constructions share: gcd, primality, primitive roots.

/// Greatest common divisor (Euclid).
pub fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// Whether n is prime (deterministic Miller-Rabin below 2^64).
pub fn is_prime_u64(n: u64) -> bool {
    crate::arith::factor::is_prime(n as u128)
}

/// A primitive root modulo the prime n.
pub fn primitive_root(n: u64) -> u64 {
    if n == 2 {
        return 1;
    }
    let f = crate::arith::factor::distinct_prime_factors_u64(n - 1);
    let pow = |b: u64, mut e: u64| {
        let (mut r, mut b) = (1u128, b as u128);
        while e > 0 {
            if e & 1 == 1 {
                r = r * b % n as u128;
            }
            b = b * b % n as u128;
            e >>= 1;
        }
        r as u64
    };
    (2..n).find(|&g| f.iter().all(|&q| pow(g, (n - 1) / q) != 1)).expect("a prime has a primitive root")
}
