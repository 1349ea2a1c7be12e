//! Node-block form of the beam block, for the time-stepping hot path.
//!
//! With two DOFs per node (w, w') and half-bandwidth 3, the beam block is block tridiagonal in
//! 2x2 node blocks: node p couples only with nodes p - 1 and p + 1, and the band slot
//! (2p, 2p - 3) is always zero. Working on node pairs halves the loop trip count, drops that
//! zero slot and lets the compiler keep each pair in one SIMD register (the lanes never mix, so
//! the arithmetic of each lane is the same whatever the vector width).

use super::FactorError;
use super::band::SymBand;
use super::lanes::{Lanes, chunks, chunks_mut};

/// Two f64 lanes: one beam node's (w, w') pair.
pub(crate) type P2 = Lanes<2>;

/// A 2x2 matrix `[[m00, m01], [m10, m11]]` stored as its diagonal `d = (m00, m11)` and
/// anti-diagonal `o = (m01, m10)`, so that `M x = d x + o swap(x)`: lane i computes
/// `m_ii x_i + m_ij x_j`, the same arithmetic as the scalar row product, with one lane swap
/// per vector (which the sweeps carry from node to node) instead of two broadcasts.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct M2 {
    /// (m00, m11).
    pub d: P2,
    /// (m01, m10).
    pub o: P2,
}

impl M2 {
    /// From the columns `c0 = (m00, m10)`, `c1 = (m01, m11)`.
    fn from_cols(c: [P2; 2]) -> M2 {
        M2 {
            d: Lanes([c[0].0[0], c[1].0[1]]),
            o: Lanes([c[1].0[0], c[0].0[1]]),
        }
    }

    /// `M x` given `x` and `xs = x.swap()`.
    #[inline(always)]
    pub fn apply(&self, x: P2, xs: P2) -> P2 {
        self.d * x + self.o * xs
    }

    /// `M x`.
    #[inline(always)]
    pub fn mul(&self, x: P2) -> P2 {
        self.apply(x, x.swap())
    }

    /// `M^T x = d x + swap(o x)`: lane i computes `m_ii x_i + m_ji x_j`, so a block and its
    /// transpose need to be stored once.
    #[inline(always)]
    pub fn apply_t(&self, x: P2) -> P2 {
        self.d * x + (self.o * x).swap()
    }
}

/// A 2x2 matrix times a pair, the matrix given as its two columns (set-up code only).
fn mat2(c: &[P2; 2], x: P2) -> P2 {
    c[0] * P2::splat(x.0[0]) + c[1] * P2::splat(x.0[1])
}

/// Views a slice of even length as node pairs.
#[inline(always)]
pub(crate) fn pairs(x: &[f64]) -> &[[f64; 2]] {
    chunks::<2>(x)
}

/// Views a mutable slice of even length as node pairs.
#[inline(always)]
pub(crate) fn pairs_mut(x: &mut [f64]) -> &mut [[f64; 2]] {
    chunks_mut::<2>(x)
}

/// The 2x2 block (rows of node `p`, columns of node `r`) of a band matrix, as columns.
fn block(a: &SymBand, p: usize, r: usize) -> [P2; 2] {
    let (i, j) = (2 * p, 2 * r);
    [
        Lanes([a.get(i, j), a.get(i + 1, j)]),
        Lanes([a.get(i, j + 1), a.get(i + 1, j + 1)]),
    ]
}

/// Transpose of a 2x2 matrix given as columns.
fn transpose2(c: &[P2; 2]) -> [P2; 2] {
    [Lanes([c[0].0[0], c[1].0[0]]), Lanes([c[0].0[1], c[1].0[1]])]
}

/// Product of two 2x2 matrices given as columns.
fn matmul2(a: &[P2; 2], b: &[P2; 2]) -> [P2; 2] {
    [mat2(a, b[0]), mat2(a, b[1])]
}

/// Checks that `a` (size 2n, half-bandwidth 3) is block tridiagonal in node pairs.
fn check_node_band(a: &SymBand) -> Result<usize, FactorError> {
    if !a.n().is_multiple_of(2) || a.kd() != 3 {
        return Err(FactorError::NotNodeBlocks(format!(
            "node-block form needs an even size and half-bandwidth 3 (n = {}, kd = {})",
            a.n(),
            a.kd()
        )));
    }
    for p in 2..a.n() / 2 {
        if a.get(2 * p, 2 * p - 3) != 0.0 {
            return Err(FactorError::NotNodeBlocks(format!(
                "band entry ({}, {}) is not zero",
                2 * p,
                2 * p - 3
            )));
        }
    }
    Ok(a.n() / 2)
}

/// Coefficients of one node row of a block-tridiagonal symmetric matrix for the gather
/// product `y_p = A_p x_p + B_p x_{p-1} + B_{p+1}^T x_{p+1}`, with `A_p` the diagonal block and
/// `B_p` the block (p, p - 1) (zero at the ends).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct NodeRow {
    /// A_p.
    pub diag: M2,
    /// B_p.
    pub prev: M2,
    /// B_{p+1}^T.
    pub next: M2,
}

impl NodeRow {
    /// `y_p` from the neighbouring pairs and their swaps.
    #[inline(always)]
    fn apply(&self, prev: (P2, P2), cur: (P2, P2), next: (P2, P2)) -> P2 {
        (self.diag.apply(cur.0, cur.1) + self.prev.apply(prev.0, prev.1))
            + self.next.apply(next.0, next.1)
    }
}

/// `y = A x` from the node rows of A (gathered per node, no scatter), x and y of length 2n.
pub(crate) fn node_mul(rows: &[NodeRow], x: &[f64], y: &mut [f64]) {
    let (x, y) = (pairs(x), pairs_mut(y));
    let n = rows.len();
    assert!(x.len() == n && y.len() == n);
    if n == 0 {
        return;
    }
    let sw = |v: P2| (v, v.swap());
    let (mut prev, mut cur) = (sw(P2::ZERO), sw(Lanes(x[0])));
    for p in 0..n {
        let next = if p + 1 < n {
            sw(Lanes(x[p + 1]))
        } else {
            sw(P2::ZERO)
        };
        y[p] = rows[p].apply(prev, cur, next).0;
        (prev, cur) = (cur, next);
    }
}

/// Node rows of a banded matrix (see [`NodeRow`]).
pub(crate) fn node_rows(a: &SymBand) -> Result<Vec<NodeRow>, FactorError> {
    let n = check_node_band(a)?;
    Ok((0..n)
        .map(|p| NodeRow {
            diag: M2::from_cols(block(a, p, p)),
            prev: if p > 0 {
                M2::from_cols(block(a, p, p - 1))
            } else {
                M2::default()
            },
            next: if p + 1 < n {
                M2::from_cols(transpose2(&block(a, p + 1, p)))
            } else {
                M2::default()
            },
        })
        .collect())
}

/// One node of the block LDL^T factor.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct NodeFactor {
    /// E_p = B_p D_{p-1}^-1, the sub-diagonal block of the unit lower factor (zero for p = 0).
    pub e: M2,
    /// D_p^-1.
    pub dinv: M2,
}

/// Block LDL^T factor `S = L D L^T` of a symmetric positive definite block-tridiagonal matrix
/// (2x2 node blocks): L unit lower block bidiagonal with blocks E_p, D block diagonal.
/// Forward `z_p = r_p - E_p z_{p-1}`, backward `x_p = D_p^-1 z_p - E_{p+1}^T x_{p+1}`: per node
/// one dependent 2x2 product each way, so the serial dependency chain is half as long as that
/// of a scalar banded solve.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct NodeLdl {
    /// Per node, in order.
    pub nodes: Vec<NodeFactor>,
}

impl NodeLdl {
    /// Factors `a` (size 2n, half-bandwidth 3, block tridiagonal). Fails when a pivot block is
    /// not positive definite.
    pub fn new(a: &SymBand) -> Result<Self, FactorError> {
        let n = check_node_band(a)?;
        let mut f = Self {
            nodes: vec![NodeFactor::default(); n],
        };
        f.factor(a)?;
        Ok(f)
    }

    /// Refactors for `a` (of the size factored before) in place, without allocating. On an
    /// error the factor is not usable.
    pub fn refactor(&mut self, a: &SymBand) -> Result<(), FactorError> {
        let n = check_node_band(a)?;
        if n != self.nodes.len() {
            return Err(FactorError::NotNodeBlocks(format!(
                "refactor of {} nodes with a matrix of {n}",
                self.nodes.len()
            )));
        }
        self.factor(a)
    }

    fn factor(&mut self, a: &SymBand) -> Result<(), FactorError> {
        let mut dinv_prev = [P2::ZERO; 2];
        for (p, node) in self.nodes.iter_mut().enumerate() {
            let mut d = block(a, p, p);
            if p > 0 {
                // D_p = A_p - E_p B_p^T with E_p = B_p D_{p-1}^-1
                let b = block(a, p, p - 1);
                let e = matmul2(&b, &dinv_prev);
                let ebt = matmul2(&e, &transpose2(&b));
                d = [d[0] - ebt[0], d[1] - ebt[1]];
                node.e = M2::from_cols(e);
            }
            // symmetric 2x2 inverse, off-diagonal averaged
            let (d00, d11) = (d[0].0[0], d[1].0[1]);
            let d01 = 0.5 * (d[1].0[0] + d[0].0[1]);
            let det = d00 * d11 - d01 * d01;
            if !(d00 > 0.0 && det > 0.0 && det.is_finite()) {
                return Err(FactorError::BlockNotPositiveDefinite { block: p, d00, det });
            }
            let inv = [
                Lanes([d11 / det, -d01 / det]),
                Lanes([-d01 / det, d00 / det]),
            ];
            node.dinv = M2::from_cols(inv);
            dinv_prev = inv;
        }
        Ok(())
    }

    /// Forward substitution `L z = r`, in place (pairs).
    pub fn forward(&self, x: &mut [[f64; 2]]) {
        let mut zm = P2::ZERO;
        for (f, xp) in self.nodes.iter().zip(x.iter_mut()) {
            let z = Lanes(*xp) - f.e.mul(zm);
            *xp = z.0;
            zm = z;
        }
    }

    /// `D^-1` and backward substitution `L^T x = D^-1 z`, in place (pairs).
    pub fn backward(&self, x: &mut [[f64; 2]]) {
        let mut xn = P2::ZERO;
        let mut e_next = M2::default();
        for (f, xp) in self.nodes.iter().zip(x.iter_mut()).rev() {
            let v = f.dinv.mul(Lanes(*xp)) - e_next.apply_t(xn);
            *xp = v.0;
            xn = v;
            e_next = f.e;
        }
    }

    /// Solves `S x = b` in place (`x` holds `b`, length 2n).
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let xp = pairs_mut(x);
        self.forward(xp);
        self.backward(xp);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn node_ldl_matches_band_cholesky() {
        // a block-tridiagonal SPD matrix with the (2p, 2p-3) slot zero, badly scaled like the
        // beam (slope DOFs ~ 1e-6 of the deflection DOFs)
        let n = 20;
        let mut a = SymBand::zeros(n, 3);
        let sc = |i: usize| if i.is_multiple_of(2) { 1.0 } else { 1e-3 };
        for i in 0..n {
            a.add(i, i, (10.0 + i as f64) * sc(i) * sc(i));
            for j in i.saturating_sub(3)..i {
                if i % 2 == 0 && i - j == 3 {
                    continue;
                }
                a.add(i, j, sc(i) * sc(j) / (1.0 + (i + 2 * j) as f64));
            }
        }
        let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
        let mut want = b.clone();
        a.cholesky().unwrap().solve_in_place(&mut want);
        let mut got = b.clone();
        NodeLdl::new(&a).unwrap().solve_in_place(&mut got);
        for i in 0..n {
            assert!(
                (got[i] - want[i]).abs() <= 1e-13 * want[i].abs().max(1.0),
                "{i}: {} {}",
                got[i],
                want[i]
            );
        }
        // node rows reproduce the band product
        let rows = node_rows(&a).unwrap();
        let mut y = vec![0.0; n];
        a.mul_vec(&b, &mut y);
        let bp = pairs(&b);
        for p in 0..n / 2 {
            let prev = if p > 0 { Lanes(bp[p - 1]) } else { P2::ZERO };
            let next = if p + 1 < n / 2 {
                Lanes(bp[p + 1])
            } else {
                P2::ZERO
            };
            let sw = |x: P2| (x, x.swap());
            let yp = rows[p].apply(sw(prev), sw(Lanes(bp[p])), sw(next));
            for l in 0..2 {
                assert!((yp.0[l] - y[2 * p + l]).abs() < 1e-14, "{p} {l}");
            }
        }
        let mut ym = vec![0.0; n];
        node_mul(&rows, &b, &mut ym);
        for i in 0..n {
            assert!((ym[i] - y[i]).abs() < 1e-14, "node_mul {i}");
        }
        // refactoring in place gives the factor of the new matrix
        let mut f = NodeLdl::new(&a).unwrap();
        let mut a2 = a.clone();
        a2.add(0, 0, 1.0);
        f.refactor(&a2).unwrap();
        assert_eq!(f, NodeLdl::new(&a2).unwrap());
        // a band with the (2p, 2p-3) slot set is refused
        a.add(4, 1, 0.1);
        assert!(NodeLdl::new(&a).is_err());
    }
}
