//! The modal representation of the rotating step: clamped modal coordinates, where S(0) is
//! diagonal and the hub's couplings enter a Newton step.

use super::{HubStep, RotatingBeam, RotatingError, RotatingStep, relative, solve_step};
use crate::physics::linalg::lanes::{Lanes, chunks, chunks_mut};
use crate::physics::linalg::multiversion::multiversion;
use crate::physics::linalg::{FactorError, positive_schur};
use crate::physics::step::modal::{LANES, ModalBasis, ModalState, ModalStep};

/// The modal representation's scratch (clamped modal coordinates, see
/// [`crate::physics::step::modal`]): there S(0) is diagonal, the factor stays at c_f = 0 and
/// the whole c A q_bar is iterated (a model whose iteration would not contract takes the
/// banded step instead).
///
/// Within a run of modal steps it carries the products A_eta eta, A_eta eta', A_eta eta''
/// from step to step (they follow the Newmark update, linear in the state, with A_eta x of
/// the step's last iterate), so that a step's first iteration needs no product and each
/// further one needs A_eta x only. What the carried products lag behind the state (the last
/// iterate's change, at most a round-off's worth of the step) enters the beam's forces
/// through c A, c dt^2 / 4 |S^-1 A| times smaller; each run starts from fresh products.
#[derive(Clone, Debug, Default)]
pub(crate) struct ModalRotating {
    q_h: Vec<f64>,
    base: Vec<f64>,
    x: Vec<f64>,
    x_new: Vec<f64>,
    /// A_eta q_bar of the current iterate.
    u: Vec<f64>,
    /// A_eta eta, A_eta eta', A_eta eta'' (carried).
    a_eta: [Vec<f64>; 3],
    /// A_eta x of the current iterate.
    a_x: Vec<f64>,
    /// Whether `a_eta` holds the products of the state.
    carried: bool,
    /// max |g_i| (sqrt(kg) m): the modal size of the rigid rotation per unit hub speed.
    g_max: f64,
    /// Iterations of the current step so far.
    iteration: usize,
}

impl ModalRotating {
    /// Scratch for `basis`.
    pub fn new(basis: &ModalBasis) -> Self {
        let z = vec![0.0; basis.diagonals().0];
        Self {
            q_h: z.clone(),
            base: z.clone(),
            x: z.clone(),
            x_new: z.clone(),
            u: z.clone(),
            a_eta: [z.clone(), z.clone(), z.clone()],
            a_x: z,
            carried: false,
            g_max: basis
                .diagonals()
                .3
                .iter()
                .fold(0.0, |m: f64, g| m.max(g.abs())),
            iteration: 0,
        }
    }

    /// A new run of modal steps starts: the products are computed afresh at its first step.
    pub fn start_run(&mut self) {
        self.carried = false;
    }

    /// Accelerations consistent with packed modal coordinates (eta, eta', eta'') at hub speed
    /// `w`, in place: eta'' = -(omega^2 eta + c eta') + w^2 A_eta eta - g theta'', with
    /// theta'' = `command` (`hub` None, prescribed) or from the hub row (J, r): J theta'' +
    /// g^T eta'' = r (returned).
    pub fn consistent_acceleration(
        &mut self,
        basis: &ModalBasis,
        packed: &mut [f64],
        w: f64,
        hub: Option<(f64, f64)>,
        command: f64,
    ) -> Option<f64> {
        let (np, k, c, g) = basis.diagonals();
        let (q, rest) = packed.split_at_mut(np);
        let (v, a) = rest.split_at_mut(np);
        if basis.has_rotation() {
            basis.rotation_mul(q, &mut self.u);
        }
        let (mut gr, mut gg) = (0.0, 0.0);
        for i in 0..np {
            let mut r = -(k[i] * q[i] + c[i] * v[i]);
            if basis.has_rotation() {
                r += w * w * self.u[i];
            }
            a[i] = r;
            gr += g[i] * r;
            gg += g[i] * g[i];
        }
        let theta_ddot = match hub {
            Some((j, r_theta)) => (r_theta - gr) / (j - gg),
            None => command,
        };
        for (ai, gi) in a.iter_mut().zip(g) {
            *ai -= gi * theta_ddot;
        }
        hub.map(|_| theta_ddot)
    }
}

impl ModalBasis {
    multiversion! {
        /// One rotating step in modal coordinates `m` ([`solve_step`] on [`ModalBeam`]).
        pub(crate) fn rotating_step(
            &self,
            data: &mut ModalRotating,
            step: &ModalStep,
            m: &mut ModalState,
            hub: &HubStep,
        ) -> Result<(RotatingStep, f64), RotatingError> =
            rotating_step_impl for ["avx512f" => rotating_step_avx512, "avx" => rotating_step_avx];
    }

    /// [`ModalBasis::rotating_step`] for the baseline target; returns the solution and P at
    /// the start of the step.
    #[inline(always)]
    pub(crate) fn rotating_step_impl(
        &self,
        data: &mut ModalRotating,
        step: &ModalStep,
        m: &mut ModalState,
        hub: &HubStep,
    ) -> Result<(RotatingStep, f64), RotatingError> {
        let mut beam = ModalBeam {
            data,
            basis: self,
            step,
            m,
        };
        let p0 = beam.begin(hub.dt);
        let mut hub = *hub;
        if let Some(f) = hub.free.as_mut() {
            f.p0 = p0;
        }
        let sol = solve_step(&mut beam, &hub)?;
        Ok((sol, p0))
    }
}

/// The modal representation of one step.
pub(crate) struct ModalBeam<'a> {
    /// Scratch.
    pub data: &'a mut ModalRotating,
    /// The basis (with A_eta when the rotational terms act).
    pub basis: &'a ModalBasis,
    /// The diagonal Newmark matrix of the step size.
    pub step: &'a ModalStep,
    /// eta, eta', eta'' (the state).
    pub m: &'a mut ModalState,
}

/// [`LANES`] modes at once.
type L = Lanes<LANES>;

impl ModalBeam<'_> {
    /// Sets up the step as [`BandedRotating::begin`]: q_h, base = -c eta' - omega^2 q_h, x =
    /// eta''. Returns P = eta^T A_eta eta (carried from the last step of the run).
    #[inline(always)]
    fn begin(&mut self, dt: f64) -> f64 {
        let (np, k, c, _) = self.basis.diagonals();
        let d = &mut *self.data;
        let (eta, rate, acc) = self.m.coords_mut();
        let (k, c) = (chunks::<LANES>(&k[..np]), chunks::<LANES>(&c[..np]));
        let (e, r) = (chunks::<LANES>(&eta[..np]), chunks::<LANES>(&rate[..np]));
        let (qh, base) = (
            chunks_mut::<LANES>(&mut d.q_h[..np]),
            chunks_mut::<LANES>(&mut d.base[..np]),
        );
        let half = L::splat(0.5 * dt);
        // slices of length nc: the loop's accesses need no bounds checks, so it vectorises
        let nc = np / LANES;
        let (k, c, e, r, qh, base) = (
            &k[..nc],
            &c[..nc],
            &e[..nc],
            &r[..nc],
            &mut qh[..nc],
            &mut base[..nc],
        );
        for b in 0..nc {
            let q = Lanes(e[b]) + Lanes(r[b]) * half;
            qh[b] = q.0;
            base[b] = (-(Lanes(c[b]) * Lanes(r[b]) + Lanes(k[b]) * q)).0;
        }
        d.x.copy_from_slice(acc);
        d.iteration = 0;
        if !self.basis.has_rotation() {
            return 0.0;
        }
        if !d.carried {
            for (y, x) in d.a_eta.iter_mut().zip([&*eta, &*rate, &*acc]) {
                self.basis.rotation_mul_impl(x, y);
            }
            d.carried = true;
        }
        lanes_dot(&d.a_eta[0][..np], &eta[..np])
    }
}

impl RotatingBeam for ModalBeam<'_> {
    /// Two passes over the modes. The first forms u = A_eta q_bar from the carried products
    /// and A_eta x (the carried A_eta eta'' for the first iterate, x = eta'', else one dense
    /// product), P_qv, the right-hand side and the hub's sums; the second the new iterate.
    ///
    /// With the free hub the solve is a Newton step in the hub's scalar couplings: with
    /// c = theta_dot (theta_dot + dt alpha) the term c u moves its alpha part into the hub
    /// column, g - theta_dot dt u, and the hub row's dependence on x through P_qv (dP_qv/dx
    /// ~ dt u / 2, times 2 theta_dot' from J_bar alpha and the Coriolis term) into the hub
    /// row, g + theta_dot' dt u. What stays lagged is c dt^2/4 A x, so the iteration
    /// contracts by about c dt^2/4 |S^-1 A| instead of theta_dot dt.
    #[inline(always)]
    fn iterate(
        &mut self,
        dt: f64,
        w0: f64,
        c: f64,
        alpha: f64,
        row: impl Fn(f64) -> Option<(f64, f64)>,
    ) -> Result<(f64, f64, f64), FactorError> {
        let (np, _, _, g) = self.basis.diagonals();
        let (inv_s, _, gh) = self.step.parts();
        let rotation = self.basis.has_rotation();
        let d = &mut *self.data;
        if rotation && d.iteration > 0 {
            self.basis.rotation_mul_impl(&d.x, &mut d.a_x);
        }
        let first = d.iteration == 0;
        d.iteration += 1;
        let (_, rate, _) = self.m.coords_mut();
        let nc = np / LANES;
        let view = |v| lanes_view(v, np);
        let (base, x, r) = (view(&d.base), view(&d.x), view(rate));
        let (inv_s, g) = (view(inv_s), view(g));
        let [aq, av, aa] = &d.a_eta;
        let (aq, av) = (view(aq), view(av));
        // A_eta x: the carried A_eta eta'' for the first iterate
        let ax = if first { view(aa) } else { view(&d.a_x) };
        let u = &mut chunks_mut::<LANES>(&mut d.u[..np])[..nc];
        let xn = &mut chunks_mut::<LANES>(&mut d.x_new[..np])[..nc];
        // the part of c that does not depend on alpha', the column and row coefficients of u
        let hub = row(0.0).is_some();
        let (c0, lambda, mu) = match (rotation, hub) {
            (false, _) => (0.0, 0.0, 0.0),
            (true, false) => (c, 0.0, 0.0),
            (true, true) => (w0 * w0, -w0 * dt, (w0 + dt * alpha) * dt),
        };
        let (cq, cv) = (L::splat(0.25 * dt * dt), L::splat(0.5 * dt));
        let (c0, lambda, mu) = (L::splat(c0), L::splat(lambda), L::splat(mu));
        // u = A_eta eta + dt/2 A_eta eta' + dt^2/4 A_eta x, P_qv = u^T v_bar; r = base + c0 u;
        // with the hub: row^T S^-1 r, row^T S^-1 col, u^T x
        let (mut p_qv, mut rr, mut rc, mut ux) = (L::ZERO, L::ZERO, L::ZERO, L::ZERO);
        for b in 0..nc {
            let xb = Lanes(x[b]);
            let ub = if rotation {
                Lanes(aq[b]) + Lanes(av[b]) * cv + Lanes(ax[b]) * cq
            } else {
                L::ZERO
            };
            u[b] = ub.0;
            p_qv = p_qv + ub * (Lanes(r[b]) + xb * cv);
            let (gb, ib) = (Lanes(g[b]), Lanes(inv_s[b]));
            let rb = Lanes(base[b]) + ub * c0;
            xn[b] = rb.0;
            let rowb = (gb + ub * mu) * ib;
            rr = rr + rowb * rb;
            rc = rc + rowb * (gb + ub * lambda);
            ux = ux + ub * xb;
        }
        let p_qv = p_qv.accumulated_sum();
        let alpha_new = match row(p_qv) {
            Some((s, r)) => {
                let rc = if rotation { rc.accumulated_sum() } else { gh };
                let schur = s - rc;
                positive_schur(schur)?;
                (r + mu.0[0] * ux.accumulated_sum() - rr.accumulated_sum()) / schur
            }
            None => alpha,
        };
        // x' = (r - col alpha') / s; the size of x: of its terms before they cancel (a
        // steady state under centrifugal load has x ~ 0 from terms ~ K q)
        let at = L::splat(alpha_new);
        // the size of the new velocities: of the beam's absolute motion, the elastic rates
        // and the rigid rotation's (g theta', g = Phi^T M_JB the modal coordinates of the
        // rigid line's mass; its largest entry times the hub speed)
        let rigid = d.g_max * w0.abs().max((w0 + dt * alpha_new).abs());
        let (mut dx, mut vmax, mut xmax) = (L::ZERO, L::ZERO, L::ZERO);
        for b in 0..nc {
            let (ub, ib) = (Lanes(u[b]), Lanes(inv_s[b]));
            let col = Lanes(g[b]) + ub * lambda;
            let xb = (Lanes(xn[b]) - col * at) * ib;
            xn[b] = xb.0;
            dx = (xb - Lanes(x[b])).max_abs(dx);
            vmax = Lanes(r[b]).max_abs(vmax);
            let terms = (Lanes(base[b]).max_abs(L::ZERO) + (ub * c0).max_abs(L::ZERO)) * ib;
            xmax = terms.max_abs(xb.max_abs(xmax));
        }
        let scale = vmax
            .accumulated_max()
            .max(rigid)
            .max(dt * xmax.accumulated_max());
        let change = relative(dt * dx.accumulated_max(), scale);
        std::mem::swap(&mut d.x, &mut d.x_new);
        Ok((alpha_new, p_qv, change))
    }

    fn factor_c(&self) -> f64 {
        0.0
    }

    fn refactor(&mut self, _c: f64) -> Result<bool, FactorError> {
        Ok(false)
    }

    #[inline(always)]
    fn finish(&mut self, dt: f64) -> (f64, f64) {
        let (np, _, c, g) = self.basis.diagonals();
        let rotation = self.basis.has_rotation();
        let d = &mut *self.data;
        if rotation && d.iteration == 1 {
            // one solve was the step (its iterate's products were the carried ones, of
            // eta'' instead of x)
            self.basis.rotation_mul_impl(&d.x, &mut d.a_x);
        }
        let (eta, rate, acc) = self.m.coords_mut();
        let nc = np / LANES;
        let (x, ax) = (lanes_view(&d.x, np), lanes_view(&d.a_x, np));
        let (c, g) = (lanes_view(c, np), lanes_view(g, np));
        let (e, r, a) = (
            &mut chunks_mut::<LANES>(&mut eta[..np])[..nc],
            &mut chunks_mut::<LANES>(&mut rate[..np])[..nc],
            &mut chunks_mut::<LANES>(&mut acc[..np])[..nc],
        );
        let [aq, av, aa] = &mut d.a_eta;
        let (aq, av, aa) = (
            &mut chunks_mut::<LANES>(&mut aq[..np])[..nc],
            &mut chunks_mut::<LANES>(&mut av[..np])[..nc],
            &mut chunks_mut::<LANES>(&mut aa[..np])[..nc],
        );
        let (half, dtl, two, h2) = (
            L::splat(0.5 * dt),
            L::splat(dt),
            L::splat(2.0),
            L::splat(0.5 * dt * dt),
        );
        let (mut power, mut gx) = (L::ZERO, L::ZERO);
        for b in 0..nc {
            let xb = Lanes(x[b]);
            let vb = Lanes(r[b]) + xb * half;
            e[b] = (Lanes(e[b]) + vb * dtl).flush_below(TINY).0;
            r[b] = (Lanes(r[b]) + xb * dtl).flush_below(TINY).0;
            a[b] = (xb * two - Lanes(a[b])).flush_below(TINY).0;
            power = power + vb * (Lanes(c[b]) * vb);
            gx = gx + Lanes(g[b]) * xb;
            if rotation {
                // the carried products follow the state: A eta += dt A eta' + dt^2/2 A x,
                // A eta' += dt A x, A eta'' = 2 A x - A eta''
                let axb = Lanes(ax[b]);
                aq[b] = (Lanes(aq[b]) + Lanes(av[b]) * dtl + axb * h2).0;
                av[b] = (Lanes(av[b]) + axb * dtl).0;
                aa[b] = (axb * two - Lanes(aa[b])).0;
            }
        }
        (power.accumulated_sum(), gx.accumulated_sum())
    }
}

/// The first `np` entries of `v` (a multiple of [`LANES`]) as exactly `np / LANES` groups of
/// lanes, so that loops over them need no bounds checks.
#[inline(always)]
fn lanes_view(v: &[f64], np: usize) -> &[[f64; LANES]] {
    &chunks::<LANES>(&v[..np])[..np / LANES]
}

/// `x^T y` in [`LANES`] lanes (lengths a multiple of it), summed in a fixed order.
#[inline(always)]
fn lanes_dot(x: &[f64], y: &[f64]) -> f64 {
    let (x, y) = (chunks::<LANES>(x), chunks::<LANES>(y));
    let mut s = L::ZERO;
    for (a, b) in x.iter().zip(y) {
        s = s + Lanes(*a) * Lanes(*b);
    }
    s.accumulated_sum()
}

/// Modal coordinates below this magnitude are set to 0 after each step, as the modal step
/// does (subnormal coordinates of decayed modes would slow every operation on them).
const TINY: f64 = 1e-290;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::beam::{BeamModel, RotationalMatrices};
    use crate::physics::linalg::SymBand;
    use crate::physics::params::Params;
    use crate::physics::step::newmark::Newmark;
    use crate::physics::step::rotating::FreeHub;

    /// The dispatched rotating step (AVX-512 or AVX here) and the baseline build agree bit
    /// for bit over a run of steps (carried products), slipping and prescribed, for a model
    /// whose product takes the register path (N = 15, 30 modes) and one that takes the
    /// general loop (N = 20, 40 modes).
    #[test]
    fn the_dispatched_rotating_step_is_the_baseline_build() {
        let nm = Newmark {
            gamma: 0.5,
            beta: 0.25,
        };
        for elements in [15, 20] {
            let p = Params {
                elements,
                rotational_effects: true,
                ..Params::default()
            };
            let mut md = BeamModel::new(&p);
            md.set_rayleigh(8.77, 83.17, 0.001, 0.003);
            let r = RotationalMatrices::new(&p, &md).unwrap();
            let mut b = ModalBasis::new(&md).unwrap();
            b.set_rotation(&SymBand::combine(1.0, &r.m_s, -1.0, &r.g_bb));
            let (nb, dt) = (md.nb(), 1e-4);
            let ms = b.step_matrix(&nm, md.m_jj, md.fv, dt).unwrap();
            let f = |k: f64, s: f64| -> Vec<f64> {
                (0..nb).map(|i| s * (k * (i as f64 + 1.0)).sin()).collect()
            };
            let (q, v, a) = (f(0.3, 1e-3), f(0.7, 1.0), f(1.1, 10.0));
            for free in [true, false] {
                let mut st = b.state();
                b.enter(&q, &v, &a, &mut st);
                let (mut base_st, mut data) = (st.clone(), ModalRotating::new(&b));
                let mut base_data = data.clone();
                let mut w = 3.0;
                for _ in 0..5 {
                    let hub = HubStep {
                        dt,
                        w0: w,
                        alpha: 2.0,
                        rotational: true,
                        free: free.then_some(FreeHub {
                            torque: 0.4,
                            m_jj: md.m_jj,
                            fv: md.fv,
                            p0: 0.0,
                        }),
                    };
                    let (sol, p0) = b.rotating_step(&mut data, &ms, &mut st, &hub).unwrap();
                    let (base, base_p0) = b
                        .rotating_step_impl(&mut base_data, &ms, &mut base_st, &hub)
                        .unwrap();
                    assert_eq!(format!("{sol:?} {p0:?}"), format!("{base:?} {base_p0:?}"));
                    let (e, r, a) = st.coords_mut();
                    let (be, br, ba) = base_st.coords_mut();
                    for (x, y) in [(e, be), (r, br), (a, ba)] {
                        assert!(x.iter().zip(&*y).all(|(x, y)| x.to_bits() == y.to_bits()));
                    }
                    w += dt * sol.alpha;
                }
            }
        }
    }
}
