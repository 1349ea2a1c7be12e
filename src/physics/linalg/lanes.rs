//! `N` f64 lanes with element-wise arithmetic: a beam node's (w, w') pair (`N = 2`) or a group
//! of modes (`N = 8`). The lanes never mix, so each lane's arithmetic is the same whatever the
//! vector width the compiler picks; sums across lanes are added in a fixed order.

/// `N` f64 lanes. Aligned to 16 bytes so that stored coefficients can be SSE2 memory operands.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(16))]
pub(crate) struct Lanes<const N: usize>(pub [f64; N]);

impl<const N: usize> Default for Lanes<N> {
    fn default() -> Self {
        Self::ZERO
    }
}

impl<const N: usize> Lanes<N> {
    /// All lanes 0.
    pub const ZERO: Lanes<N> = Lanes([0.0; N]);

    /// All lanes `x`.
    #[inline(always)]
    pub fn splat(x: f64) -> Lanes<N> {
        Lanes([x; N])
    }

    /// The lanes added in a fixed order, a pairwise tree (`N` a power of two): for 2 lanes
    /// `x0 + x1`, for 8 lanes `((x0 + x1) + (x2 + x3)) + ((x4 + x5) + (x6 + x7))`.
    #[inline(always)]
    pub fn sum(self) -> f64 {
        const { assert!(N.is_power_of_two()) };
        let mut x = self.0;
        let mut n = N;
        while n > 1 {
            n /= 2;
            for i in 0..n {
                x[i] = x[2 * i] + x[2 * i + 1];
            }
        }
        x[0]
    }

    /// Lanes of magnitude below `tiny` set to 0.
    #[inline(always)]
    pub fn flush_below(self, tiny: f64) -> Lanes<N> {
        let a = self.0;
        Lanes(std::array::from_fn(|i| {
            if a[i].abs() < tiny { 0.0 } else { a[i] }
        }))
    }
}

impl<const N: usize> Lanes<N> {
    /// The lane-wise larger of |self| and `m` (a running maximum of magnitudes; NaN lanes of
    /// `self` leave `m`).
    #[inline(always)]
    pub fn max_abs(self, m: Lanes<N>) -> Lanes<N> {
        Lanes(std::array::from_fn(|i| {
            let a = self.0[i].abs();
            if a > m.0[i] { a } else { m.0[i] }
        }))
    }

    /// The largest lane.
    #[inline(always)]
    pub fn max_lane(self) -> f64 {
        self.0
            .iter()
            .fold(f64::NEG_INFINITY, |m, &x| if x > m { x } else { m })
    }

    /// [`Lanes::sum`] of a loop's accumulator, behind an optimisation barrier: a compiler
    /// that sees through the accumulator to the sum may rearrange the loop into narrow
    /// vectors and shuffles, which the barrier prevents. The result is the same bit for bit.
    #[inline(always)]
    pub fn accumulated_sum(self) -> f64 {
        std::hint::black_box(self).sum()
    }

    /// [`Lanes::max_lane`] of a loop's accumulator, behind the barrier of
    /// [`Lanes::accumulated_sum`].
    #[inline(always)]
    pub fn accumulated_max(self) -> f64 {
        std::hint::black_box(self).max_lane()
    }
}

impl Lanes<2> {
    /// The lanes swapped.
    #[inline(always)]
    pub fn swap(self) -> Lanes<2> {
        Lanes([self.0[1], self.0[0]])
    }
}

// Element-wise operations as plain loops over the fixed-size array, which the compiler turns
// into vector instructions reliably (an `array::from_fn` closure it may leave scalar).
macro_rules! lanes_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<const N: usize> std::ops::$tr for Lanes<N> {
            type Output = Lanes<N>;
            #[inline(always)]
            fn $f(self, o: Lanes<N>) -> Lanes<N> {
                let (mut a, b) = (self.0, o.0);
                for i in 0..N {
                    a[i] $op b[i];
                }
                Lanes(a)
            }
        }
    };
}
lanes_op!(Add, add, +=);
lanes_op!(Sub, sub, -=);
lanes_op!(Mul, mul, *=);

impl<const N: usize> std::ops::Mul<f64> for Lanes<N> {
    type Output = Lanes<N>;
    #[inline(always)]
    fn mul(self, s: f64) -> Lanes<N> {
        let mut a = self.0;
        for x in &mut a {
            *x *= s;
        }
        Lanes(a)
    }
}

impl<const N: usize> std::ops::Neg for Lanes<N> {
    type Output = Lanes<N>;
    #[inline(always)]
    fn neg(self) -> Lanes<N> {
        let mut a = self.0;
        for x in &mut a {
            *x = -*x;
        }
        Lanes(a)
    }
}

/// `x` (of a length divisible by `N`) as chunks of `N`.
#[inline(always)]
pub(crate) fn chunks<const N: usize>(x: &[f64]) -> &[[f64; N]] {
    assert!(
        x.len().is_multiple_of(N),
        "length {} not a multiple of {N}",
        x.len()
    );
    // SAFETY: [f64; N] has the size of N f64 and the alignment of f64, the length is a
    // multiple of N, and the result borrows `x` for its lifetime (`slice::as_chunks` needs
    // Rust 1.88, above this crate's rust-version).
    unsafe { std::slice::from_raw_parts(x.as_ptr().cast::<[f64; N]>(), x.len() / N) }
}

/// Mutable [`chunks`].
#[inline(always)]
pub(crate) fn chunks_mut<const N: usize>(x: &mut [f64]) -> &mut [[f64; N]] {
    assert!(
        x.len().is_multiple_of(N),
        "length {} not a multiple of {N}",
        x.len()
    );
    // SAFETY: as in `chunks`; the mutable borrow of `x` moves into the result.
    unsafe { std::slice::from_raw_parts_mut(x.as_mut_ptr().cast::<[f64; N]>(), x.len() / N) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_follow_the_pairwise_tree() {
        let x = [1e16, 1.0, -1e16, 1.0, 3.0, 1e-3, 2.0, 7.0];
        let want = ((x[0] + x[1]) + (x[2] + x[3])) + ((x[4] + x[5]) + (x[6] + x[7]));
        assert_eq!(Lanes(x).sum().to_bits(), want.to_bits());
        assert_eq!(Lanes([0.1, 0.2]).sum().to_bits(), (0.1f64 + 0.2).to_bits());
        assert_eq!(Lanes([1.0, 2.0]).swap(), Lanes([2.0, 1.0]));
        assert_eq!(
            chunks::<2>(&[1.0, 2.0, 3.0, 4.0]),
            &[[1.0, 2.0], [3.0, 4.0]]
        );
    }
}
