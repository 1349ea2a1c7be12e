//! Newmark-beta time integration (spec §6, paper section VI), acceleration form.
//!
//! With step dt and constants gamma, beta:
//!   predictor  q~ = q + dt v + (1/2 - beta) dt^2 a,   v~ = v + (1 - gamma) dt a
//!   solve      S a' = F' - C v~ - K q~,               S = M + gamma dt C + beta dt^2 K
//!   corrector  q' = q~ + beta dt^2 a',                v' = v~ + gamma dt a'
//! gamma = 1/2, beta = 1/4 (average acceleration) is unconditionally stable, second order and
//! conserves the discrete energy of an undamped linear system exactly.

use crate::physics::beam::BeamModel;
use crate::physics::linalg::lanes::Lanes;
use crate::physics::linalg::multiversion::multiversion;
use crate::physics::linalg::node::{M2, NodeLdl, P2, node_rows, pairs, pairs_mut};
use crate::physics::linalg::{FactorError, SymBand, positive_schur};

/// Newmark constants gamma and beta (1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Newmark {
    /// gamma (1).
    pub gamma: f64,
    /// beta (1).
    pub beta: f64,
}

impl Newmark {
    /// The effective matrix S = M + gamma dt C + beta dt^2 K for `C = b1 M + b2 K`.
    pub fn effective(&self, m: &SymBand, k: &SymBand, b1: f64, b2: f64, dt: f64) -> SymBand {
        let (cm, ck) = self.effective_coefficients(b1, b2, dt);
        SymBand::combine(cm, m, ck, k)
    }

    /// The coefficients of M and K in [`Newmark::effective`]: 1 + gamma dt b1 and
    /// gamma dt b2 + beta dt^2.
    pub(crate) fn effective_coefficients(&self, b1: f64, b2: f64, dt: f64) -> (f64, f64) {
        let g = self.gamma * dt;
        (1.0 + g * b1, g * b2 + self.beta * dt * dt)
    }

    /// Predictor, in place: `q <- q~`, `v <- v~`.
    #[inline]
    pub fn predict(&self, dt: f64, q: &mut [f64], v: &mut [f64], a: &[f64]) {
        let cq = (0.5 - self.beta) * dt * dt;
        let cv = (1.0 - self.gamma) * dt;
        for i in 0..q.len() {
            q[i] += dt * v[i] + cq * a[i];
            v[i] += cv * a[i];
        }
    }

    /// Corrector, in place: `q <- q~ + beta dt^2 a'`, `v <- v~ + gamma dt a'`.
    #[inline]
    pub fn correct(&self, dt: f64, q: &mut [f64], v: &mut [f64], a_new: &[f64]) {
        let cq = self.beta * dt * dt;
        let cv = self.gamma * dt;
        for i in 0..q.len() {
            q[i] += cq * a_new[i];
            v[i] += cv * a_new[i];
        }
    }

    /// The start (q0, a0) of a step of length dt from its end (q1, v1, a1) and start rates
    /// v0, by inverting the corrector: `a0 = ((v1 - v0) / dt - gamma a1) / (1 - gamma)`,
    /// `q0 = q1 - dt v0 - dt^2 ((1/2 - beta) a0 + beta a1)`; the same bits up to round-off
    /// of order eps |v| / dt in a0. Needs gamma < 1 ([`Newmark::reversible`]).
    #[allow(clippy::too_many_arguments)]
    pub fn step_start(
        &self,
        dt: f64,
        q1: &[f64],
        v1: &[f64],
        a1: &[f64],
        v0: &[f64],
        q0: &mut [f64],
        a0: &mut [f64],
    ) {
        let ca = 1.0 / (1.0 - self.gamma);
        let (cq0, cq1) = ((0.5 - self.beta) * dt * dt, self.beta * dt * dt);
        for i in 0..q1.len() {
            let a = ((v1[i] - v0[i]) / dt - self.gamma * a1[i]) * ca;
            a0[i] = a;
            q0[i] = q1[i] - dt * v0[i] - (cq0 * a + cq1 * a1[i]);
        }
    }

    /// Whether a step's start can be recovered from its end and start rates (gamma < 1).
    pub fn reversible(&self) -> bool {
        self.gamma < 1.0
    }

    /// Scalar predictor for one DOF (the hub angle).
    #[inline]
    pub fn predict1(&self, dt: f64, q: &mut f64, v: &mut f64, a: f64) {
        *q += dt * *v + (0.5 - self.beta) * dt * dt * a;
        *v += (1.0 - self.gamma) * dt * a;
    }

    /// Scalar corrector for one DOF.
    #[inline]
    pub fn correct1(&self, dt: f64, q: &mut f64, v: &mut f64, a_new: f64) {
        *q += self.beta * dt * dt * a_new;
        *v += self.gamma * dt * a_new;
    }
}

/// One node of [`StepMatrix`]: everything the fused step reads for node p, in one place so
/// that both sweeps stream through one array. The blocks (p, p + 1) are the transposes of
/// node p + 1's `*_prev` and `e` (see [`M2::apply_t`]), so they are not stored.
#[derive(Clone, Copy, Debug, Default)]
struct StepNode {
    /// Diagonal block of K_BB.
    k_diag: M2,
    /// Block (p, p - 1) of K_BB.
    k_prev: M2,
    /// Diagonal block of C_BB = b1 M_BB + b2 K_BB.
    c_diag: M2,
    /// Block (p, p - 1) of C_BB.
    c_prev: M2,
    /// E_p of the block LDL^T factor of S_BB.
    e: M2,
    /// D_p^-1 of that factor.
    dinv: M2,
    /// M_JB on the node's DOFs.
    m_jb: P2,
    /// h = D^-1 L^-1 M_JB on the node's DOFs (the hub coupling, slipping only).
    h: P2,
}

/// The Newmark effective matrix of one step size dt, factored for the fused step, with the
/// constant operators K_BB, C_BB and M_JB alongside: the block LDL^T factor of
/// S_BB = M_BB + gamma dt C_BB + beta dt^2 K_BB (the stuck configuration) and the hub's Schur
/// data for the slipping one, whose matrix is the arrow `[[s, b^T], [b, S_BB]]` with
/// `s = M_JJ + gamma dt Fv`, `b = M_JB`.
///
/// With `g = L^-1 b` and `h = D^-1 g`: `b^T S_BB^-1 r = h^T z` for `z = L^-1 r` (the forward
/// sweep's result), the Schur complement is `s - h^T g`, and `S_BB^-1 (r - b x_theta) =
/// L^-T (D^-1 z - h x_theta)`. So the hub costs one pair product per node and sweep.
#[derive(Clone, Debug)]
pub(crate) struct StepMatrix {
    /// One per node, plus a zero node at the end (the blocks beyond the tip).
    nodes: Vec<StepNode>,
    schur: f64,
}

impl StepMatrix {
    /// Factors the effective matrices of `model` for step `dt`.
    pub fn new(nm: &Newmark, model: &BeamModel, dt: f64) -> Result<Self, FactorError> {
        let mut scratch = RefactorScratch::new(nm, model, dt)?;
        let k = node_rows(&model.k_bb)?;
        let c = node_rows(&model.c_bb())?;
        let m_jb = pairs(&model.m_jb);
        let mut nodes: Vec<StepNode> = (0..scratch.ldl.nodes.len())
            .map(|p| StepNode {
                k_diag: k[p].diag,
                k_prev: k[p].prev,
                c_diag: c[p].diag,
                c_prev: c[p].prev,
                m_jb: Lanes(m_jb[p]),
                ..StepNode::default()
            })
            .collect();
        nodes.push(StepNode::default());
        let mut mat = Self { nodes, schur: 0.0 };
        mat.set_factor(nm, model, dt, &mut scratch)?;
        Ok(mat)
    }

    /// Refactors in place for step `dt` of the same `model`, with the same arithmetic as
    /// [`StepMatrix::new`] (the same bits) and without allocating: the dt-independent
    /// operators stay, the factor and the hub's Schur data are recomputed in `scratch`. On an
    /// error the matrix is not usable.
    pub fn refactor(
        &mut self,
        nm: &Newmark,
        model: &BeamModel,
        dt: f64,
        scratch: &mut RefactorScratch,
    ) -> Result<(), FactorError> {
        let (cm, ck) = nm.effective_coefficients(model.b1, model.b2, dt);
        scratch
            .s_bb
            .set_combination(cm, &model.m_bb, ck, &model.k_bb);
        scratch.ldl.refactor(&scratch.s_bb)?;
        self.set_factor(nm, model, dt, scratch)
    }

    /// The factor's part of the nodes and the Schur complement from `scratch.ldl` (the
    /// factor of S_BB for `dt`).
    fn set_factor(
        &mut self,
        nm: &Newmark,
        model: &BeamModel,
        dt: f64,
        scratch: &mut RefactorScratch,
    ) -> Result<(), FactorError> {
        scratch.g.copy_from_slice(&model.m_jb);
        let gp = pairs_mut(&mut scratch.g);
        scratch.ldl.forward(gp);
        let mut hg = 0.0;
        for (node, (f, g)) in self.nodes.iter_mut().zip(scratch.ldl.nodes.iter().zip(gp)) {
            let h = f.dinv.mul(Lanes(*g));
            hg += (h * Lanes(*g)).sum();
            node.e = f.e;
            node.dinv = f.dinv;
            node.h = h;
        }
        let schur = model.m_jj + nm.gamma * dt * model.fv - hg;
        positive_schur(schur)?;
        self.schur = schur;
        Ok(())
    }
}

/// Work space of [`StepMatrix::refactor`] (allocated once per model).
#[derive(Clone, Debug)]
pub(crate) struct RefactorScratch {
    s_bb: SymBand,
    ldl: NodeLdl,
    g: Vec<f64>,
}

impl RefactorScratch {
    /// For `model`, factoring its internal step `dt` once.
    pub fn new(nm: &Newmark, model: &BeamModel, dt: f64) -> Result<Self, FactorError> {
        let s_bb = nm.effective(&model.m_bb, &model.k_bb, model.b1, model.b2, dt);
        let ldl = NodeLdl::new(&s_bb)?;
        Ok(Self {
            s_bb,
            ldl,
            g: model.m_jb.clone(),
        })
    }
}

/// What a fused step reports besides the new state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct StepSums {
    /// `vbar^T C_BB vbar`, vbar the step average of the beam rates.
    pub damping_power: f64,
    /// `M_JB a'`, for tau_drive.
    pub m_jb_a: f64,
}

impl Newmark {
    multiversion! {
        /// One Newmark step of the beam block, fused into two sweeps over the nodes.
        ///
        /// On entry `q`, `v`, `a` hold the state at the start of the step; on exit the state at
        /// its end, and `v_old` the rates at the start. The forward sweep predicts q~, v~ one node
        /// ahead, forms `r = -K q~ - C v~` and runs the forward substitution on it; the backward
        /// sweep finishes the solve, corrects q and v and accumulates the step's damping power
        /// `vbar^T C vbar` and `M_JB a'`.
        ///
        /// `hub` is `None` for the stuck configuration (theta held). For the slipping one it is
        /// `Some(r_theta)`, the hub row's right-hand side `tau + coulomb - Fv theta_dot~`; the
        /// returned `x_theta` is then the new hub acceleration (0 when stuck).
        #[allow(clippy::too_many_arguments)]
        pub(crate) fn fused_step(
            &self,
            dt: f64,
            mat: &StepMatrix,
            hub: Option<f64>,
            q: &mut [f64],
            v: &mut [f64],
            a: &mut [f64],
            v_old: &mut [f64],
        ) -> (f64, StepSums) = fused_step_portable for ["avx" => fused_step_avx] {
            match hub {
                None => self.sweeps::<false>(dt, mat, 0.0, q, v, a, v_old),
                Some(r) => self.sweeps::<true>(dt, mat, r, q, v, a, v_old),
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn sweeps<const SLIP: bool>(
        &self,
        dt: f64,
        mat: &StepMatrix,
        r_theta: f64,
        q: &mut [f64],
        v: &mut [f64],
        a: &mut [f64],
        v_old: &mut [f64],
    ) -> (f64, StepSums) {
        let (q, v, a, vo) = (pairs_mut(q), pairs_mut(v), pairs_mut(a), pairs_mut(v_old));
        let n = mat.nodes.len() - 1;
        assert!(
            q.len() == n && v.len() == n && a.len() == n && vo.len() == n,
            "state length does not match the model"
        );
        if n == 0 {
            let sums = StepSums {
                damping_power: 0.0,
                m_jb_a: 0.0,
            };
            return (0.0, sums);
        }
        let nodes = &mat.nodes[..n + 1];
        // predictor constants as in `predict`
        let cq = (0.5 - self.beta) * dt * dt;
        let cv = (1.0 - self.gamma) * dt;
        let predict = |qp: &mut [f64; 2], vp: &mut [f64; 2], ap: &[f64; 2], vop: &mut [f64; 2]| {
            let (qi, vi, ai) = (Lanes(*qp), Lanes(*vp), Lanes(*ap));
            *vop = vi.0;
            let qt = qi + (vi * dt + ai * cq);
            let vt = vi + ai * cv;
            *qp = qt.0;
            *vp = vt.0;
            (qt, vt)
        };
        // forward sweep: predictor one node ahead, residual, L z = r (z stored in a). Each
        // pair travels with its lane swap (see `M2`).
        let sw = |x: P2| (x, x.swap());
        let zero = (P2::ZERO, P2::ZERO);
        let (mut qm, mut vm) = (zero, zero);
        let (qt, vt) = predict(&mut q[0], &mut v[0], &a[0], &mut vo[0]);
        let (mut q0, mut v0) = (sw(qt), sw(vt));
        let mut zm = zero;
        let mut hz = P2::ZERO;
        for p in 0..n {
            let (q1, v1) = if p + 1 < n {
                let (qt, vt) = predict(&mut q[p + 1], &mut v[p + 1], &a[p + 1], &mut vo[p + 1]);
                (sw(qt), sw(vt))
            } else {
                (zero, zero)
            };
            let (o, next) = (&nodes[p], &nodes[p + 1]);
            let kq = (o.k_diag.apply(q0.0, q0.1) + o.k_prev.apply(qm.0, qm.1))
                + next.k_prev.apply_t(q1.0);
            let cv = (o.c_diag.apply(v0.0, v0.1) + o.c_prev.apply(vm.0, vm.1))
                + next.c_prev.apply_t(v1.0);
            let z = -(kq + cv) - o.e.apply(zm.0, zm.1);
            a[p] = z.0;
            if SLIP {
                hz = hz + o.h * z;
            }
            (qm, vm, q0, v0, zm) = (q0, v0, q1, v1, sw(z));
        }
        let x_theta = if SLIP {
            (r_theta - hz.accumulated_sum()) / mat.schur
        } else {
            0.0
        };
        // backward sweep: D^-1, L^T x = y, corrector, damping power and M_JB a'
        let cq = self.beta * dt * dt;
        let cv = self.gamma * dt;
        let (mut xn, mut vbn) = (P2::ZERO, P2::ZERO);
        let (mut power, mut mja) = (P2::ZERO, P2::ZERO);
        for p in (0..n).rev() {
            let (o, next) = (&nodes[p], &nodes[p + 1]);
            let mut y = o.dinv.mul(Lanes(a[p]));
            if SLIP {
                y = y - o.h * P2::splat(x_theta);
            }
            let x = y - next.e.apply_t(xn);
            a[p] = x.0;
            let qn = Lanes(q[p]) + x * cq;
            let vn = Lanes(v[p]) + x * cv;
            q[p] = qn.0;
            v[p] = vn.0;
            let vb = (Lanes(vo[p]) + vn) * 0.5;
            let cvb = o.c_diag.mul(vb) + next.c_prev.apply_t(vbn) * 2.0;
            power = power + vb * cvb;
            mja = mja + o.m_jb * x;
            (xn, vbn) = (x, vb);
        }
        (
            x_theta,
            StepSums {
                damping_power: power.accumulated_sum(),
                m_jb_a: mja.accumulated_sum(),
            },
        )
    }
}

/// The number of steps and the last step's length to cover an interval `h` with steps of at
/// most `dt`. A remainder within `1e-9 dt` of zero or of `dt` is round-off in the master's
/// time, not a step of its own, so such intervals take whole steps only.
pub fn split_interval(h: f64, dt: f64) -> (u64, f64) {
    let ratio = h / dt;
    let k = ratio.round();
    if k >= 1.0 && (h - k * dt).abs() <= 1e-9 * dt {
        return (k as u64, dt);
    }
    let full = ratio.floor();
    let rest = h - full * dt;
    if full < 1.0 {
        return (1, h);
    }
    (full as u64 + 1, rest)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::linalg::{ArrowSolver, dot};
    use crate::physics::params::Params;

    /// A model with Rayleigh damping, a state with every DOF excited.
    fn setup(elements: u32) -> (BeamModel, Vec<f64>, Vec<f64>, Vec<f64>) {
        let p = Params {
            elements,
            ..Params::default()
        };
        let mut model = BeamModel::new(&p);
        model.set_rayleigh(8.77, 83.17, 0.001, 0.003);
        let nb = model.nb();
        let f = |k: f64| {
            (0..nb)
                .map(|i| (k * (i as f64 + 1.0)).sin())
                .collect::<Vec<_>>()
        };
        (
            model,
            f(0.3).iter().map(|x| 1e-3 * x).collect(),
            f(0.7),
            f(1.1),
        )
    }

    /// The unfused step, written plainly with the band matrices and the arrow solver:
    /// returns (q, v, a, x_theta, vbar^T C vbar, M_JB a).
    fn plain_step(
        nm: &Newmark,
        model: &BeamModel,
        dt: f64,
        hub: Option<f64>,
        q0: &[f64],
        v0: &[f64],
        a0: &[f64],
    ) -> (Vec<f64>, Vec<f64>, Vec<f64>, f64, f64, f64) {
        let (mut q, mut v) = (q0.to_vec(), v0.to_vec());
        nm.predict(dt, &mut q, &mut v, a0);
        let nb = q.len();
        let (mut kq, mut cv) = (vec![0.0; nb], vec![0.0; nb]);
        model.k_bb.mul_vec(&q, &mut kq);
        let c = model.c_bb();
        c.mul_vec(&v, &mut cv);
        let mut r: Vec<f64> = (0..nb).map(|i| -kq[i] - cv[i]).collect();
        let s_bb = nm.effective(&model.m_bb, &model.k_bb, model.b1, model.b2, dt);
        let arrow = ArrowSolver::new(
            model.m_jj + nm.gamma * dt * model.fv,
            &model.m_jb,
            s_bb.cholesky().unwrap(),
        )
        .unwrap();
        let x_theta = match hub {
            None => {
                arrow.block.solve_in_place(&mut r);
                0.0
            }
            Some(rt) => arrow.solve_in_place(rt, &mut r),
        };
        nm.correct(dt, &mut q, &mut v, &r);
        let vbar: Vec<f64> = (0..nb).map(|i| 0.5 * (v0[i] + v[i])).collect();
        let power = c.quad(&vbar);
        let mja = dot(&model.m_jb, &r);
        (q, v, r, x_theta, power, mja)
    }

    fn close(a: &[f64], b: &[f64], tol: f64) {
        let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(
                (x - y).abs() <= tol * scale,
                "{i}: {x} vs {y} (scale {scale})"
            );
        }
    }

    #[test]
    fn fused_step_matches_the_plain_step() {
        let nm = Newmark {
            gamma: 0.5,
            beta: 0.25,
        };
        for elements in [1, 2, 15, 60] {
            let (model, q0, v0, a0) = setup(elements);
            let dt = 1e-4;
            let mat = StepMatrix::new(&nm, &model, dt).unwrap();
            for hub in [None, Some(0.3)] {
                let (q1, v1, a1, xt1, pw1, mja1) = plain_step(&nm, &model, dt, hub, &q0, &v0, &a0);
                let (mut q, mut v, mut a) = (q0.clone(), v0.clone(), a0.clone());
                let mut vo = vec![0.0; q.len()];
                let (xt, sums) = nm.fused_step(dt, &mat, hub, &mut q, &mut v, &mut a, &mut vo);
                // round-off of two different (backward-stable) solves of the same system
                close(&a, &a1, 1e-11);
                close(&q, &q1, 1e-13);
                close(&v, &v1, 1e-13);
                assert_eq!(vo, v0);
                assert!(
                    (xt - xt1).abs() <= 1e-11 * xt1.abs().max(1e-300),
                    "{xt} {xt1}"
                );
                assert!((sums.damping_power - pw1).abs() <= 1e-12 * pw1.abs());
                let mscale: f64 = model.m_jb.iter().zip(&a1).map(|(m, x)| (m * x).abs()).sum();
                assert!((sums.m_jb_a - mja1).abs() <= 1e-11 * mscale);
                if hub.is_none() {
                    assert_eq!(xt, 0.0);
                }
                // the portable build gives the same bits as the dispatched one
                let (mut q2, mut v2, mut a2) = (q0.clone(), v0.clone(), a0.clone());
                let (xt2, sums2) =
                    nm.fused_step_portable(dt, &mat, hub, &mut q2, &mut v2, &mut a2, &mut vo);
                assert_eq!((q2, v2, a2), (q, v, a));
                assert_eq!((xt2.to_bits(), sums2), (xt.to_bits(), sums));
            }
        }
    }

    #[test]
    fn split_lands_on_the_interval() {
        assert_eq!(split_interval(1e-3, 1e-4), (10, 1e-4));
        // a master's drifted step is whole steps, not a tiny extra one
        let (n, last) = split_interval(0.009999999999999787, 1e-4);
        assert_eq!((n, last), (100, 1e-4));
        let (n, last) = split_interval(2.5e-4, 1e-4);
        assert_eq!(n, 3);
        assert!((last - 0.5e-4).abs() < 1e-18);
        assert_eq!(split_interval(3e-5, 1e-4), (1, 3e-5));
    }
}
