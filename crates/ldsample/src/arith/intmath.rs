//! Integer arithmetic the constructions share: the gcd (a leaf, below factoring).

/// Greatest common divisor (Euclid), for u64 and u128 alike.
///
/// ```
/// assert_eq!(ldsample::arith::intmath::gcd(12u64, 18), 6);
/// ```
pub fn gcd<T: Copy + PartialEq + Default + std::ops::Rem<Output = T>>(mut a: T, mut b: T) -> T {
    while b != T::default() {
        (a, b) = (b, a % b);
    }
    a
}
