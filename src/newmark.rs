//! Newmark-beta time integration (spec §6, paper section VI), acceleration form.
//!
//! With step dt and constants gamma, beta:
//!   predictor  q~ = q + dt v + (1/2 - beta) dt^2 a,   v~ = v + (1 - gamma) dt a
//!   solve      S a' = F' - C v~ - K q~,               S = M + gamma dt C + beta dt^2 K
//!   corrector  q' = q~ + beta dt^2 a',                v' = v~ + gamma dt a'
//! gamma = 1/2, beta = 1/4 (average acceleration) is unconditionally stable, second order and
//! conserves the discrete energy of an undamped linear system exactly.

use crate::band::SymBand;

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
        let g = self.gamma * dt;
        SymBand::combine(1.0 + g * b1, m, g * b2 + self.beta * dt * dt, k)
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
