//! Finite-difference stencils over the real (non-uniform) time steps of the history.
//!
//! With the frame being solved `c` and the previous frames `p₀, p₁, p₂` (newest first) separated by
//! the steps `Δ₀` (p₀→c), `Δ₁` (p₁→p₀), `Δ₂` (p₂→p₁):
//!
//! - velocity     `v = (c − p₀) / Δ₀`
//! - acceleration `a = 2 / (Δ₀ + Δ₁) · ((c − p₀)/Δ₀ − (p₀ − p₁)/Δ₁)`
//! - jerk         `j = (a(c, p₀, p₁) − a(p₀, p₁, p₂)) / ((Δ₀ + Δ₁ + Δ₂) / 3)`
//!
//! Each is scaled by `τᵏ` (τ = [`NOMINAL_STEP`], k = order) so it reads as "change per nominal
//! frame" and costs mean the same at any solve rate. Every stencil is linear: `D = Σ wᵢ · valueᵢ`.

use crate::state::{History, NOMINAL_STEP};

/// Weights of `[c, p₀, p₁, p₂]` for one derivative order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Stencil {
    pub w: [f64; 4],
}

fn acceleration(d0: f64, d1: f64) -> [f64; 3] {
    let k = 2.0 / (d0 + d1);
    [k / d0, -k / d0 - k / d1, k / d1]
}

impl Stencil {
    /// The stencil of derivative `order` (1 velocity, 2 acceleration, 3 jerk), or `None` when the
    /// history holds fewer than `order` frames.
    pub fn new(order: usize, history: &History) -> Option<Stencil> {
        if history.len() < order {
            return None;
        }
        let (d0, d1, d2) = (history.step(0), history.step(1), history.step(2));
        let w = match order {
            1 => [1.0 / d0, -1.0 / d0, 0.0, 0.0],
            2 => {
                let a = acceleration(d0, d1);
                [a[0], a[1], a[2], 0.0]
            }
            3 => {
                let (a0, a1) = (acceleration(d0, d1), acceleration(d1, d2));
                let k = 3.0 / (d0 + d1 + d2);
                [k * a0[0], k * (a0[1] - a1[0]), k * (a0[2] - a1[1]), -k * a1[2]]
            }
            _ => return None,
        };
        let tau = NOMINAL_STEP.powi(order as i32);
        Some(Stencil { w: w.map(|v| v * tau) })
    }

    /// The three stencils available from `history` (velocity, acceleration, jerk).
    pub fn all(history: &History) -> [Option<Stencil>; 3] {
        [Stencil::new(1, history), Stencil::new(2, history), Stencil::new(3, history)]
    }

    /// `D = w₀·c + w₁·p₀ + w₂·p₁ + w₃·p₂` for a scalar quantity whose past values are given by `past(k)`.
    #[inline]
    pub fn apply(&self, current: f64, past: impl Fn(usize) -> f64) -> f64 {
        let mut d = self.w[0] * current;
        for k in 0..3 {
            if self.w[k + 1] != 0.0 {
                d += self.w[k + 1] * past(k);
            }
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn history(values: &[f64], steps: &[f64]) -> History {
        let mut h = History::default();
        for (v, s) in values.iter().zip(steps) {
            h.push_oldest(vec![*v], vec![], *s);
        }
        h
    }

    #[test]
    fn stencils_are_exact_on_polynomials_with_uneven_steps() {
        // x(t) = t³ sampled at uneven times: jerk is 6, acceleration at the middle sample ≈ 6t.
        let steps = [0.02, 0.013, 0.017];
        let t = [1.0, 1.0 - 0.02, 1.0 - 0.033, 1.0 - 0.05];
        let f = |t: f64| t * t * t;
        let h = history(&[f(t[1]), f(t[2]), f(t[3])], &steps);
        let past = |k: usize| h.previous(k).unwrap()[0];
        let tau = NOMINAL_STEP;
        let v = Stencil::new(1, &h).unwrap().apply(f(t[0]), past) / tau;
        assert!((v - (f(t[0]) - f(t[1])) / 0.02).abs() < 1e-9);
        let j = Stencil::new(3, &h).unwrap().apply(f(t[0]), past) / tau.powi(3);
        assert!((j - 6.0).abs() < 1e-6, "jerk {j}");
        // A quadratic has zero jerk and constant acceleration 2.
        let g = |t: f64| t * t;
        let h2 = history(&[g(t[1]), g(t[2]), g(t[3])], &steps);
        let past2 = |k: usize| h2.previous(k).unwrap()[0];
        let a = Stencil::new(2, &h2).unwrap().apply(g(t[0]), past2) / tau.powi(2);
        assert!((a - 2.0).abs() < 1e-9, "acceleration {a}");
        assert!(Stencil::new(3, &h2).unwrap().apply(g(t[0]), past2).abs() < 1e-12);
    }

    #[test]
    fn no_stencil_without_enough_history() {
        let h = history(&[0.0], &[0.01]);
        assert!(Stencil::new(1, &h).is_some());
        assert!(Stencil::new(2, &h).is_none());
    }
}
