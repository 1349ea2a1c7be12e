//! The tip impact, represented as initial conditions (spec §5, paper section V).
//!
//! Hertz contact gives the contact time T_MH (eq. 24) and the pulse length T = 1.0873 T_MH; the
//! force pulse F(t) = P/T (1 - cos 2 pi t / T) (eq. 25) with impulse P = m_b (1 + e) |v0| drives
//! the clamped beam (the hub is held by static friction). The state at t = T, from the modal
//! Duhamel integral (eqs. 22, 27), is the initial state of the simulation; e follows from the
//! energy balance (eqs. 29-32) unless prescribed.

use crate::physics::beam::BeamModel;
use crate::physics::modes::Modes;
use crate::physics::params::Params;
use crate::physics::step::newmark::Newmark;
use serde::Serialize;

/// Factor between the Hertz contact time and the pulse length: T = 1.0873 T_MH (eq. 25).
pub const PULSE_FACTOR: f64 = 1.0873;

/// k1: Hertz contact stiffness (N/m^1.5), Goldsmith:
/// k1 = 4 q_k / (3 (delta1 + delta2) sqrt(A_c + B_c)).
pub fn hertz_k1(p: &Params) -> f64 {
    4.0 * p.hertz_qk / (3.0 * (p.delta1 + p.delta2) * (p.hertz_A + p.hertz_B).sqrt())
}

/// Me: effective mass of the sphere and the tip mass `tip_mass` (kg), 1/Me = 1/m_b + 1/Mt
/// (kg), eq. (23).
pub fn effective_mass(p: &Params, tip_mass: f64) -> f64 {
    1.0 / (1.0 / p.sphere_mass + 1.0 / tip_mass)
}

/// T_MH: Hertz contact time (s), eq. (24): 2.9432 (5 Me / (4 k1))^(2/5) |v0|^(-1/5), with the
/// tip mass `tip_mass` (kg). Zero when v0 = 0 (no impact).
pub fn contact_time(p: &Params, tip_mass: f64, v0: f64) -> f64 {
    if v0 == 0.0 {
        return 0.0;
    }
    let me = effective_mass(p, tip_mass);
    2.9432 * (5.0 * me / (4.0 * hertz_k1(p))).powf(0.4) * v0.abs().powf(-0.2)
}

/// The unit-impulse pulse shape (1/T)(1 - cos 2 pi t / T) on 0 <= t <= T (1/s).
pub fn unit_pulse(t: f64, t_pulse: f64) -> f64 {
    if t < 0.0 || t > t_pulse {
        0.0
    } else {
        (1.0 - (2.0 * std::f64::consts::PI * t / t_pulse).cos()) / t_pulse
    }
}

/// Free-response basis of eta'' + 2 zeta omega eta' + omega^2 eta = 0 at time t:
/// `(g, h)` with g(0) = 1, g'(0) = -zeta omega... precisely g = e^{-zeta omega t} C(t),
/// h = e^{-zeta omega t} S(t), where C'' = k2 C, S = C' / k2 ... with C(0) = 1, S(0) = 0,
/// S'(0) = 1 and k2 = omega^2 (zeta^2 - 1). h is the unit impulse response. Under-, critically
/// and over-damped modes (Rayleigh damping overdamps the highest FE modes) are all covered,
/// the last without overflow. Returns (g, h, k2).
fn damped_basis(omega: f64, zeta: f64, t: f64) -> (f64, f64, f64) {
    let k2 = omega * omega * (zeta * zeta - 1.0);
    let zw = zeta * omega;
    if zeta < 1.0 {
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        let e = (-zw * t).exp();
        let (s, c) = (wd * t).sin_cos();
        (e * c, e * s / wd, k2)
    } else if zeta > 1.0 {
        let mu = omega * (zeta * zeta - 1.0).sqrt();
        let (ep, em) = (((mu - zw) * t).exp(), (-(mu + zw) * t).exp());
        (0.5 * (ep + em), (ep - em) / (2.0 * mu), k2)
    } else {
        let e = (-omega * t).exp();
        (e, t * e, 0.0)
    }
}

/// Response (eta(T), eta'(T)) of eta'' + 2 zeta omega eta' + omega^2 eta = b (1/T)(1 - cos 2 pi t/T)
/// from rest, in closed form (the Duhamel integral, eq. 27, evaluated analytically).
pub fn modal_pulse_response(omega: f64, zeta: f64, b: f64, t_pulse: f64) -> (f64, f64) {
    let big_w = 2.0 * std::f64::consts::PI / t_pulse;
    // H = 1 / (omega^2 - W^2 + 2 i zeta omega W)
    let (re_d, im_d) = (omega * omega - big_w * big_w, 2.0 * zeta * omega * big_w);
    let den = re_d * re_d + im_d * im_d;
    if den < 1e-16 * omega.powi(4) {
        // (near) resonance without damping: the closed form is 0/0; integrate numerically.
        return duhamel_quadrature(omega, zeta, b, t_pulse);
    }
    let (re_h, im_h) = (re_d / den, -im_d / den);
    let c = b / t_pulse;
    // particular solution eta_p = c (1/omega^2 - Re(H e^{iWt})); e^{iWT} = 1, so eta_p and
    // eta_p' take the same values at 0 and T.
    let etap = c * (1.0 / (omega * omega) - re_h);
    let detap = c * big_w * im_h;
    // homogeneous part A g + B h cancels the particular solution at t = 0
    let zw = zeta * omega;
    let a = -etap;
    let bb = -detap + zw * a;
    let (g, h, k2) = damped_basis(omega, zeta, t_pulse);
    let eta = etap + a * g + bb * h;
    let deta = detap + a * (k2 * h - zw * g) + bb * (g - zw * h);
    (eta, deta)
}

/// The same response by Gauss-Legendre quadrature of the Duhamel integral
/// eta(T) = int_0^T g(tau) h(T - tau) d tau with h the unit impulse response.
/// An independent route used as a check and at resonance.
pub fn duhamel_quadrature(omega: f64, zeta: f64, b: f64, t_pulse: f64) -> (f64, f64) {
    let (x, w) = gauss_legendre_16();
    let panels = ((omega * t_pulse).ceil() as usize * 2).max(8);
    let zw = zeta * omega;
    let hp = t_pulse / panels as f64;
    let (mut eta, mut deta) = (0.0, 0.0);
    for k in 0..panels {
        let mid = (k as f64 + 0.5) * hp;
        for (xi, wi) in x.iter().zip(&w) {
            let tau = mid + 0.5 * hp * xi;
            let f = b * unit_pulse(tau, t_pulse);
            let (g, h, _) = damped_basis(omega, zeta, t_pulse - tau);
            eta += 0.5 * hp * wi * f * h;
            deta += 0.5 * hp * wi * f * (g - zw * h);
        }
    }
    (eta, deta)
}

/// 16-point Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_16).
fn gauss_legendre_16() -> ([f64; 16], [f64; 16]) {
    let n = 16;
    let mut x = [0.0; 16];
    let mut w = [0.0; 16];
    for i in 0..n {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (z * p1 - p0) / (z * z - 1.0);
            let dz = p1 / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
    (x, w)
}

/// The impact and the state it leaves (at t' = 0, the end of the pulse).
#[derive(Clone, Debug, Serialize)]
pub struct Impact {
    /// Sphere velocity v0 (m/s), signed.
    pub v0: f64,
    /// T_MH: Hertz contact time (s), eq. (24).
    pub contact_time: f64,
    /// T: force-pulse length (s), 1.0873 T_MH.
    pub pulse_duration: f64,
    /// R = 2 m_b sum_n 1/2 (omega_n^2 C^_n^2 + C^'_n^2), eq. (32) (1).
    pub energy_ratio: f64,
    /// e from the energy balance, (1 - R) / (1 + R) (1).
    pub restitution_energy_balance: f64,
    /// e used: the override if set, else the energy balance (1).
    pub restitution: f64,
    /// P = m_b (1 + e) |v0| (N s).
    pub impulse: f64,
    /// Energy in the beam at t = T (J).
    pub modal_energy: f64,
    /// Kinetic energy the sphere loses, 1/2 m_b v0^2 (1 - e^2) (J).
    pub sphere_energy_loss: f64,
    /// Beam DOFs at t = T (m, rad).
    pub q_b: Vec<f64>,
    /// Beam DOF rates at t = T (m/s, rad/s).
    pub v_b: Vec<f64>,
    /// w(L) at t = T (m).
    pub tip_deflection: f64,
    /// dw(L)/dt at t = T (m/s).
    pub tip_deflection_rate: f64,
    /// Modal coordinates (C_n(T), C'_n(T)) of the modes used (m^{1/2} kg^{1/2}, per s).
    pub modal: Vec<(f64, f64)>,
}

/// Fills the e-dependent parts of an impact from the unit-impulse response `(q^, v^)` and its
/// energy `e_hat` (J per (N s)^2).
#[allow(clippy::too_many_arguments)]
fn finish(
    p: &Params,
    v0: f64,
    t_mh: f64,
    t_pulse: f64,
    e_hat: f64,
    mut q_b: Vec<f64>,
    mut v_b: Vec<f64>,
    mut modal: Vec<(f64, f64)>,
    tip: usize,
) -> Impact {
    let r = 2.0 * p.sphere_mass * e_hat;
    let e_bal = (1.0 - r) / (1.0 + r);
    let e = if p.restitution_override > 0.0 {
        p.restitution_override
    } else if v0 == 0.0 {
        // T -> infinity: a quasi-static pulse leaves no vibration, R -> 0, e -> 1.
        1.0
    } else {
        e_bal
    };
    let impulse = p.sphere_mass * (1.0 + e) * v0.abs();
    // C_n = P C^_n along v0
    let s = impulse * v0.signum();
    for x in q_b.iter_mut().chain(v_b.iter_mut()) {
        *x *= s;
    }
    for m in modal.iter_mut() {
        m.0 *= s;
        m.1 *= s;
    }
    Impact {
        v0,
        contact_time: t_mh,
        pulse_duration: t_pulse,
        energy_ratio: if v0 == 0.0 { 0.0 } else { r },
        restitution_energy_balance: if v0 == 0.0 { 1.0 } else { e_bal },
        restitution: e,
        impulse,
        modal_energy: impulse * impulse * e_hat,
        sphere_energy_loss: 0.5 * p.sphere_mass * v0 * v0 * (1.0 - e * e),
        tip_deflection: q_b[tip],
        tip_deflection_rate: v_b[tip],
        q_b,
        v_b,
        modal,
    }
}

/// The modal impact (spec §5): `clamped` are the clamped modes (mass-normalised with the tip
/// mass), of which the first `zeta.len()` are used, mode n with damping ratio `zeta[n]`.
pub fn modal_impact(
    model: &BeamModel,
    clamped: &Modes,
    zeta: &[f64],
    p: &Params,
    v0: f64,
) -> Impact {
    let nb = model.nb();
    let tip = model.tip();
    let t_mh = contact_time(p, model.tip_mass, v0);
    let t_pulse = PULSE_FACTOR * t_mh;
    let mut q_b = vec![0.0; nb];
    let mut v_b = vec![0.0; nb];
    let mut modal = Vec::with_capacity(zeta.len());
    let mut e_hat = 0.0;
    if v0 != 0.0 {
        for (n, &z) in zeta.iter().enumerate() {
            let w = clamped.omega[n];
            let phi = &clamped.shapes[n];
            // modal force of the unit-impulse pulse at the tip: phi_n(L) * f^(t)
            let (c, dc) = modal_pulse_response(w, z, phi[tip], t_pulse);
            e_hat += 0.5 * (w * w * c * c + dc * dc);
            for i in 0..nb {
                q_b[i] += phi[i] * c;
                v_b[i] += phi[i] * dc;
            }
            modal.push((c, dc));
        }
    } else {
        modal.resize(zeta.len(), (0.0, 0.0));
    }
    finish(p, v0, t_mh, t_pulse, e_hat, q_b, v_b, modal, tip)
}

/// A time-resolved alternative: Newmark (average acceleration) through the force pulse with
/// `steps` steps of the full clamped FE model, Rayleigh damping included. e follows from the
/// same energy balance applied to the FE energy at t = T. Modal coordinates are not computed.
pub fn time_resolved_impact(model: &BeamModel, p: &Params, v0: f64, steps: usize) -> Impact {
    let nb = model.nb();
    let tip = model.tip();
    let t_mh = contact_time(p, model.tip_mass, v0);
    let t_pulse = PULSE_FACTOR * t_mh;
    let mut q = vec![0.0; nb];
    let mut v = vec![0.0; nb];
    let mut e_hat = 0.0;
    if v0 != 0.0 {
        let nm = Newmark {
            gamma: 0.5,
            beta: 0.25,
        };
        let dt = t_pulse / steps as f64;
        let fact = nm
            .effective(&model.m_bb, &model.k_bb, model.b1, model.b2, dt)
            .cholesky()
            .expect("effective matrix of a valid model is positive definite");
        let c_bb = model.c_bb();
        let mut a = vec![0.0; nb]; // F(0) = 0 and the beam is at rest
        let mut r = vec![0.0; nb];
        let mut tmp = vec![0.0; nb];
        for k in 1..=steps {
            nm.predict(dt, &mut q, &mut v, &a);
            model.k_bb.mul_vec(&q, &mut r);
            c_bb.mul_vec(&v, &mut tmp);
            for i in 0..nb {
                r[i] = -r[i] - tmp[i];
            }
            r[tip] += unit_pulse(k as f64 * dt, t_pulse);
            fact.solve_in_place(&mut r);
            a.copy_from_slice(&r);
            nm.correct(dt, &mut q, &mut v, &a);
        }
        e_hat = 0.5 * model.m_bb.quad(&v) + 0.5 * model.k_bb.quad(&q);
    }
    finish(p, v0, t_mh, t_pulse, e_hat, q, v, Vec::new(), tip)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closed_form_matches_quadrature() {
        // two independent evaluations of the Duhamel integral, for slow, resonant-ish and
        // fast modes, damped and undamped; both are accurate to ~1e-13 relative.
        let t = 1.8e-4;
        for &(w, z) in &[
            (8.77, 0.001),
            (258.3, 0.007),
            (3.0e4, 0.0),
            (1.2e5, 0.02),
            (4e4, 1.0),
            (2e5, 7.0),
        ] {
            let (a, b) = modal_pulse_response(w, z, 0.7, t);
            let (c, d) = duhamel_quadrature(w, z, 0.7, t);
            assert!((a - c).abs() <= 1e-9 * c.abs().max(1e-30), "{w}: {a} {c}");
            assert!((b - d).abs() <= 1e-9 * d.abs().max(1e-30), "{w}: {b} {d}");
        }
        // exact resonance, undamped, falls back to quadrature and stays finite
        let w = 2.0 * std::f64::consts::PI / t;
        let (a, b) = modal_pulse_response(w, 0.0, 1.0, t);
        assert!(a.is_finite() && b.is_finite());
    }

    #[test]
    fn hertz_stiffness_matches_spec() {
        let k1 = hertz_k1(&Params::default());
        assert!((k1 / 1.86797e9 - 1.0).abs() < 1e-5, "{k1}");
    }
}
