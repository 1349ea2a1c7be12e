use super::*;
use crate::physics::params::Params;
use crate::physics::step::newmark::StepMatrix;

fn model(elements: u32) -> BeamModel {
    let p = Params {
        elements,
        ..Params::default()
    };
    let mut m = BeamModel::new(&p);
    m.set_rayleigh(8.77, 83.17, 0.001, 0.003);
    m
}

/// Phi^T M Phi = I and Phi^T K Phi = diag(omega^2) to round-off: the off-diagonal
/// entries of Phi^T K Phi are bounded by a few eps omega_max^2 (the absolute accuracy
/// of a dense symmetric eigensolver), and of Phi^T M Phi by a few eps.
#[test]
fn the_basis_diagonalises_m_k_and_c() {
    for n_el in [1, 2, 15, 60] {
        let md = model(n_el);
        let b = ModalBasis::new(&md).unwrap();
        let nb = b.nb;
        let kmax = b.k[..nb].iter().fold(0.0f64, |a, x| a.max(*x));
        let eps = f64::EPSILON * nb as f64;
        let mut mx = vec![0.0; nb];
        let mut kx = vec![0.0; nb];
        for i in 0..nb {
            let pi = &b.phi[i * b.np..i * b.np + nb];
            md.m_bb.mul_vec(pi, &mut mx);
            md.k_bb.mul_vec(pi, &mut kx);
            for j in 0..nb {
                let pj = &b.phi[j * b.np..j * b.np + nb];
                let m_ij = crate::physics::linalg::dot(pj, &mx);
                let k_ij = crate::physics::linalg::dot(pj, &kx);
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((m_ij - want).abs() < 50.0 * eps, "M {n_el}: {i} {j} {m_ij}");
                let want = if i == j { b.k[i] } else { 0.0 };
                assert!(
                    (k_ij - want).abs() < 50.0 * eps * kmax,
                    "K {n_el}: {i} {j} {k_ij}"
                );
                // psi is M Phi, by DOF, to round-off
                assert!(
                    (b.psi[j * b.np + i] - mx[j]).abs()
                        < 50.0 * eps * mx.iter().fold(0.0, |a: f64, x| a.max(x.abs()))
                );
            }
            // phi^T C phi has the cancellation error of b2 phi^T K phi
            let c_quad = md.c_bb().quad(pi);
            assert!(
                (b.c[i] - c_quad).abs() <= 50.0 * eps * (md.b1 + md.b2 * kmax),
                "c_{i}"
            );
            assert!((md.m_bb.quad(pi) - 1.0).abs() < 50.0 * eps);
        }
    }
}

/// A modal step equals the banded fused step, after the changes of coordinates, to
/// round-off: stuck and slipping, one step from a state with every mode excited. The
/// tolerance 10 eps nb^2 of the largest value: each change of coordinates sums nb
/// products and the basis is orthonormal to about eps nb (checked above). Slipping, times
/// the amplification of the hub elimination.
#[test]
fn a_modal_step_is_the_banded_step() {
    let nm = Newmark {
        gamma: 0.5,
        beta: 0.25,
    };
    for n_el in [1, 2, 15, 60] {
        let md = model(n_el);
        let b = ModalBasis::new(&md).unwrap();
        let nb = md.nb();
        let dt = 1e-4;
        let mat = StepMatrix::new(&nm, &md, dt).unwrap();
        let ms = b.step_matrix(&nm, md.m_jj, md.fv, dt).unwrap();
        let f = |k: f64, s: f64| {
            (0..nb)
                .map(|i| s * (k * (i as f64 + 1.0)).sin())
                .collect::<Vec<_>>()
        };
        for hub in [None, Some(0.37)] {
            let (mut q, mut v, mut a) = (f(0.3, 1e-3), f(0.7, 1.0), f(1.1, 10.0));
            let mut st = b.state();
            b.enter(&q, &v, &a, &mut st);
            let mut portable = st.clone();
            let (xm, sm) = b.step(&nm, dt, &ms, hub, &mut st);
            // the dispatched (AVX) and the baseline build agree bit for bit
            let (xp, sp) = b.step_portable(&nm, dt, &ms, hub, &mut portable);
            assert_eq!(
                (xp.to_bits(), format!("{sp:?}")),
                (xm.to_bits(), format!("{sm:?}"))
            );
            for (x, y) in [
                (&st.eta, &portable.eta),
                (&st.rate, &portable.rate),
                (&st.acc, &portable.acc),
            ] {
                assert!(
                    x.iter()
                        .zip(y.iter())
                        .all(|(x, y)| x.to_bits() == y.to_bits())
                );
            }
            let mut vo = vec![0.0; nb];
            let (xb, sb) = nm.fused_step(dt, &mat, hub, &mut q, &mut v, &mut a, &mut vo);
            let (mut qm, mut vm, mut am) = (vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]);
            b.leave(&mut st, &mut qm, &mut vm, &mut am);
            // slipping, the hub elimination amplifies errors by s_theta / schur (the
            // hub inertia against the Schur complement, ~20 here)
            let amplification = match hub {
                None => 1.0,
                Some(_) => (md.m_jj + nm.gamma * dt * md.fv) / ms.schur,
            };
            let tol = 10.0 * f64::EPSILON * (nb * nb) as f64 * amplification;
            for (x, y) in [(&qm, &q), (&vm, &v), (&am, &a)] {
                let scale = y.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                for j in 0..nb {
                    assert!(
                        (x[j] - y[j]).abs() <= tol * scale,
                        "{n_el} {hub:?} dof {j}: {} vs {}",
                        x[j],
                        y[j]
                    );
                }
            }
            assert!((xm - xb).abs() <= tol * xb.abs(), "x_theta {xm} {xb}");
            let (pm, pb) = (sm.damping_power, sb.damping_power);
            assert!((pm - pb).abs() <= tol * pb, "power {pm} {pb}");
            // M_JB a' sums terms of both signs: relative to the largest term's size
            let terms = md
                .m_jb
                .iter()
                .zip(&a)
                .map(|(m, x)| (m * x).abs())
                .fold(0.0, f64::max);
            assert!(
                (sm.m_jb_a - sb.m_jb_a).abs() <= tol * terms * nb as f64,
                "M_JB a'"
            );
        }
    }
}
