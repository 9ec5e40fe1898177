//! A bounded quasi-Newton minimiser: projected L-BFGS with a backtracking Armijo line search.
//!
//! Variables at a bound whose gradient pushes outward are held fixed for the step; the L-BFGS
//! direction is computed on the others, projected onto the box, and backtracked until it decreases
//! the cost enough. Deterministic: no randomness, no allocation after [`Lbfgsb::new`].
//!
//! The initial inverse Hessian of the two-loop recursion is diagonal, not a multiple of the
//! identity: a diagonal Hessian estimate kept by the diagonal of each BFGS update (Gilbert and
//! Lemaréchal's M1QN3 scaling). A robot's variables differ in curvature by orders of magnitude (a
//! knee moves the whole body, a wrist one link, a wheel nothing but its own smoothness term), and a
//! scalar scaling leaves the descent to crawl along the stiff ones.
//!
//! The curvature pairs persist from one minimisation to the next: warm-started per frame, the
//! previous frame's curvature is a good model of this frame's, so the first step is already a
//! quasi-Newton step (a direction that fails to descend drops the memory). [`Lbfgsb::forget`]
//! starts from scratch. A solve stops when the projected gradient is below the tolerance, or when
//! two accepted steps in a row lower the cost by less than [`RELATIVE_DECREASE`] of the decrease
//! the solve has achieved so far (the remaining gain is far below anything visible, and real-time
//! frames cannot afford it). Measured against the achieved decrease, not the cost: a goal that
//! cannot be met (a joint asked past its velocity limit) adds a constant to the cost that says
//! nothing about how far the descent still has to go.

/// Curvature pairs kept: twice the variables that can move, within these bounds. The pairs carry
/// over from frame to frame, where the Hessian changes little, so a memory longer than the
/// variables holds a model of nearly full rank and a frame's solve takes a few quasi-Newton steps
/// (with 10, Pepper's 20 joints took 25 a frame, Romeo's 29). The bounds keep the two-loop
/// recursion cheap next to a small arm's evaluation and a large robot's from growing without end.
const MEMORY: std::ops::RangeInclusive<usize> = 10..=30;
/// Armijo sufficient-decrease constant.
const ARMIJO: f64 = 1e-4;
/// Most halvings of the step in one line search.
const MAX_BACKTRACKS: usize = 30;
/// Largest change of any variable in a first (steepest-descent) step, radians or metres.
const FIRST_STEP: f64 = 0.1;
/// Largest change of any variable in one quasi-Newton step (keeps unbounded, e.g. continuous,
/// joints from leaping whole turns on a flat stretch of cost).
const MAX_STEP: f64 = 1.0;
/// A step is negligible when it lowers the cost by less than this fraction of the decrease
/// achieved since the start of the solve (of [`NEGLIGIBLE_COST`] when that is smaller).
pub const RELATIVE_DECREASE: f64 = 1e-7;
/// A decrease too small to count, in weighted cost (a joint 5 µrad off its goal at weight 1).
const NEGLIGIBLE_COST: f64 = 1e-10;
/// Consecutive negligible decreases that end a solve: one alone may be a poor step from curvature
/// carried over from the previous frame, not the end of the descent.
const SMALL_STEPS: usize = 2;
/// Smallest entry of the diagonal Hessian estimate, as a fraction of its largest.
const DIAGONAL_FLOOR: f64 = 1e-8;

/// What a minimisation did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MinimizeReport {
    pub cost: f64,
    pub iterations: usize,
    pub converged: bool,
}

/// Reusable work space for [`Lbfgsb::minimize`].
#[derive(Debug, Clone)]
pub struct Lbfgsb {
    s: Vec<Vec<f64>>,
    y: Vec<Vec<f64>>,
    rho: Vec<f64>,
    alpha: Vec<f64>,
    g: Vec<f64>,
    g_new: Vec<f64>,
    d: Vec<f64>,
    x_new: Vec<f64>,
    /// 1 for variables free in the current step, 0 for those held at a bound.
    free: Vec<f64>,
    /// Diagonal Hessian estimate (meaningful once `scaled`).
    diag: Vec<f64>,
    scaled: bool,
    /// Curvature pairs held (≤ `s.len()`, the memory) and the slot the next one goes to.
    stored: usize,
    head: usize,
}

impl Lbfgsb {
    /// Work space for `n` variables of which `movable` can move at all (the others are fixed by
    /// their bounds); the memory follows `movable` ([`MEMORY`]).
    pub fn new(n: usize, movable: usize) -> Self {
        let memory = (2 * movable).clamp(*MEMORY.start(), *MEMORY.end());
        Lbfgsb {
            s: vec![vec![0.0; n]; memory],
            y: vec![vec![0.0; n]; memory],
            rho: vec![0.0; memory],
            alpha: vec![0.0; memory],
            g: vec![0.0; n],
            g_new: vec![0.0; n],
            d: vec![0.0; n],
            x_new: vec![0.0; n],
            free: vec![1.0; n],
            diag: vec![1.0; n],
            scaled: false,
            stored: 0,
            head: 0,
        }
    }

    /// Minimises `f` over the box `[lo, hi]` starting from `x` (projected first) and from the
    /// curvature pairs of the previous call, leaving the result in `x`. `f(x, grad)` returns the
    /// cost and writes the full gradient (overwriting `grad`).
    pub fn minimize(
        &mut self,
        x: &mut [f64],
        lo: &[f64],
        hi: &[f64],
        max_iterations: usize,
        tolerance: f64,
        mut f: impl FnMut(&[f64], &mut [f64]) -> f64,
    ) -> MinimizeReport {
        debug_assert!(lo.len() == x.len() && hi.len() == x.len(), "bounds for every variable");
        for ((v, &l), &h) in x.iter_mut().zip(lo).zip(hi) {
            *v = v.clamp(l, h);
        }
        let mut fx = f(x, &mut self.g);
        let start = fx;
        let mut iterations = 0;
        let mut converged = false;
        // Consecutive steps with a negligible decrease.
        let mut small = 0;
        while iterations < max_iterations {
            if self.hold_pressed_bounds(x, lo, hi) < tolerance {
                converged = true;
                break;
            }
            iterations += 1;
            self.descent_direction();
            let Some(f_new) = self.line_search(x, lo, hi, fx, &mut f) else {
                if self.stored == 0 {
                    // Steepest descent cannot decrease the cost: we are at a (numerical) minimum.
                    converged = true;
                    break;
                }
                self.stored = 0;
                continue;
            };
            self.accept_step(x);
            let improvement = fx - f_new;
            fx = f_new;
            if improvement <= RELATIVE_DECREASE * (start - fx).max(NEGLIGIBLE_COST) {
                small += 1;
                if small >= SMALL_STEPS {
                    converged = true;
                    break;
                }
            } else {
                small = 0;
            }
        }
        MinimizeReport { cost: fx, iterations, converged }
    }

    /// Marks the variables held for this step (fixed, or at a bound their gradient pushes past) and
    /// returns the largest component of the projected gradient, the convergence measure.
    fn hold_pressed_bounds(&mut self, x: &[f64], lo: &[f64], hi: &[f64]) -> f64 {
        let mut pg = 0.0f64;
        for i in 0..x.len() {
            let step = (x[i] - self.g[i]).clamp(lo[i], hi[i]) - x[i];
            pg = pg.max(step.abs());
            let held = hi[i] <= lo[i] || (x[i] <= lo[i] && self.g[i] > 0.0) || (x[i] >= hi[i] && self.g[i] < 0.0);
            self.free[i] = if held { 0.0 } else { 1.0 };
        }
        pg
    }

    /// The L-BFGS direction in `d`, or steepest descent (memory dropped) where that does not
    /// descend; scaled so no variable moves further than the step cap.
    fn descent_direction(&mut self) {
        self.direction();
        let slope: f64 = self.g.iter().zip(&self.d).map(|(g, d)| g * d).sum();
        if slope >= 0.0 || slope.is_nan() {
            // Not a descent direction: drop the memory and take steepest descent.
            self.stored = 0;
            self.direction();
        }
        let cap = if self.stored == 0 { FIRST_STEP } else { MAX_STEP };
        let biggest = self.d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if biggest > cap {
            let k = cap / biggest;
            self.d.iter_mut().for_each(|v| *v *= k);
        }
    }

    /// Backtracks along `d` from `x` (projected onto the box) until the Armijo condition holds:
    /// the accepted cost, with the point in `x_new` and its gradient in `g_new`; None if no step does.
    fn line_search(&mut self, x: &[f64], lo: &[f64], hi: &[f64], fx: f64, f: &mut impl FnMut(&[f64], &mut [f64]) -> f64) -> Option<f64> {
        let mut step = 1.0;
        for _ in 0..MAX_BACKTRACKS {
            let mut decrease = 0.0;
            for i in 0..x.len() {
                self.x_new[i] = (x[i] + step * self.d[i]).clamp(lo[i], hi[i]);
                decrease += self.g[i] * (self.x_new[i] - x[i]);
            }
            let f_new = f(&self.x_new, &mut self.g_new);
            if f_new.is_finite() && f_new <= fx + ARMIJO * decrease && decrease < 0.0 {
                return Some(f_new);
            }
            step *= 0.5;
        }
        None
    }

    /// Moves `x` to the accepted point and its gradient into `g`, keeping the step's curvature
    /// pair if it is positive (the pair that would spoil the inverse-Hessian model is skipped).
    fn accept_step(&mut self, x: &mut [f64]) {
        let head = self.head;
        let (s, y) = (&mut self.s[head], &mut self.y[head]);
        let mut sy = 0.0;
        for i in 0..x.len() {
            s[i] = self.x_new[i] - x[i];
            y[i] = self.g_new[i] - self.g[i];
            sy += s[i] * y[i];
        }
        if sy > 1e-12 {
            self.update_diagonal(head, sy);
            self.rho[head] = 1.0 / sy;
            self.head = (head + 1) % self.s.len();
            self.stored = (self.stored + 1).min(self.s.len());
        }
        x.copy_from_slice(&self.x_new);
        std::mem::swap(&mut self.g, &mut self.g_new);
    }

    /// Updates the diagonal Hessian estimate with the pair in slot `m` (`sy = s·y > 0`): the
    /// diagonal of the BFGS update of `diag(B)`, `Bᵢ + yᵢ²/sy − (Bᵢsᵢ)²/sBs`, on the variables free
    /// in the step (held ones keep theirs: their `s` is 0 and their `y` says nothing of their
    /// curvature). The first pair starts it at `y·y / s·y` (the usual scalar scaling). Each entry
    /// stays ≥ `yᵢ²/sy ≥ 0`; a floor relative to the largest keeps it invertible.
    fn update_diagonal(&mut self, m: usize, sy: f64) {
        let (s, y, free) = (&self.s[m], &self.y[m], &self.free);
        if !self.scaled {
            let yy: f64 = y.iter().zip(free).map(|(y, f)| y * y * f).sum();
            self.diag.iter_mut().for_each(|b| *b = yy / sy);
            self.scaled = true;
        }
        let sbs: f64 = s.iter().zip(&self.diag).map(|(s, b)| s * s * b).sum();
        if sbs <= 0.0 {
            return;
        }
        let mut largest = 0.0f64;
        for i in 0..s.len() {
            if free[i] > 0.0 {
                let b = self.diag[i];
                self.diag[i] = b + y[i] * y[i] / sy - (b * s[i]).powi(2) / sbs;
                largest = largest.max(self.diag[i]);
            }
        }
        let floor = largest * DIAGONAL_FLOOR;
        for (b, f) in self.diag.iter_mut().zip(free) {
            if *f > 0.0 {
                *b = b.max(floor);
            }
        }
    }

    /// Drops the curvature pairs and the diagonal estimate, so the next minimisation starts with a
    /// steepest-descent step.
    pub fn forget(&mut self) {
        self.stored = 0;
        self.head = 0;
        self.scaled = false;
    }

    /// The gradient at the point the last [`Lbfgsb::minimize`] returned.
    pub fn gradient(&self) -> &[f64] {
        &self.g
    }

    /// `d = −H g` on the free variables (two-loop recursion over the newest `stored` pairs, from
    /// the diagonal estimate).
    /// `d` is 0 on held variables throughout, so plain dot products with it are the masked ones.
    fn direction(&mut self) {
        let (stored, head, memory) = (self.stored, self.head, self.s.len());
        let free = &self.free;
        for ((d, &g), &f) in self.d.iter_mut().zip(&self.g).zip(free) {
            *d = if f > 0.0 { -g } else { 0.0 };
        }
        let dot = |a: &[f64], b: &[f64]| -> f64 { a.iter().zip(b).map(|(p, q)| p * q).sum() };
        for k in 0..stored {
            let m = (head + memory - 1 - k) % memory;
            let a = self.rho[m] * dot(&self.s[m], &self.d);
            self.alpha[m] = a;
            for ((d, y), f) in self.d.iter_mut().zip(&self.y[m]).zip(free) {
                *d -= a * y * f;
            }
        }
        if stored > 0 {
            self.d.iter_mut().zip(&self.diag).for_each(|(d, b)| *d /= b);
        }
        for k in (0..stored).rev() {
            let m = (head + memory - 1 - k) % memory;
            let b = self.rho[m] * dot(&self.y[m], &self.d);
            let c = self.alpha[m] - b;
            for ((d, s), f) in self.d.iter_mut().zip(&self.s[m]).zip(free) {
                *d += c * s * f;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rosenbrock(x: &[f64], g: &mut [f64]) -> f64 {
        let (a, b) = (x[0], x[1]);
        g[0] = -2.0 * (1.0 - a) - 400.0 * a * (b - a * a);
        g[1] = 200.0 * (b - a * a);
        (1.0 - a).powi(2) + 100.0 * (b - a * a).powi(2)
    }

    #[test]
    fn finds_the_rosenbrock_minimum() {
        let mut x = [-1.2, 1.0];
        let r = Lbfgsb::new(2, 2).minimize(&mut x, &[-5.0, -5.0], &[5.0, 5.0], 500, 1e-8, rosenbrock);
        assert!((x[0] - 1.0).abs() < 1e-4 && (x[1] - 1.0).abs() < 1e-4, "{x:?} {r:?}");
    }

    #[test]
    fn respects_bounds_and_stops_on_the_active_one() {
        let mut x = [0.0, 0.0];
        Lbfgsb::new(2, 2).minimize(&mut x, &[-5.0, -5.0], &[0.5, 5.0], 500, 1e-8, rosenbrock);
        assert!((x[0] - 0.5).abs() < 1e-9, "{x:?}");
        assert!((x[1] - 0.25).abs() < 1e-3, "{x:?}");
    }

    #[test]
    fn a_warm_start_reuses_the_curvature() {
        let mut lbfgs = Lbfgsb::new(2, 2);
        let mut x = [-1.2, 1.0];
        lbfgs.minimize(&mut x, &[-5.0, -5.0], &[5.0, 5.0], 500, 1e-8, rosenbrock);
        let mut near = [x[0] + 1e-3, x[1] - 1e-3];
        let warm = lbfgs.minimize(&mut near, &[-5.0, -5.0], &[5.0, 5.0], 500, 1e-8, rosenbrock);
        lbfgs.forget();
        let mut again = [x[0] + 1e-3, x[1] - 1e-3];
        let cold = lbfgs.minimize(&mut again, &[-5.0, -5.0], &[5.0, 5.0], 500, 1e-8, rosenbrock);
        assert!(warm.iterations < cold.iterations, "warm {warm:?} cold {cold:?}");
        assert!((near[0] - 1.0).abs() < 1e-3 && (again[0] - 1.0).abs() < 1e-3, "{near:?} {again:?}");
    }

    #[test]
    fn a_fixed_variable_never_moves() {
        let mut x = [0.3, 0.0];
        Lbfgsb::new(2, 2).minimize(&mut x, &[0.3, -5.0], &[0.3, 5.0], 100, 1e-8, rosenbrock);
        assert_eq!(x[0], 0.3);
    }
}
