//! Generalized-α time integration of the exact nonlinear equations of motion
//! `r(x, ẋ, ẍ, t) = I(x, ẍ) + V(x, ẋ) + D ẋ + G(x) − λ cos(Ωt) B(x) = 0` (paper eq. 6).
//!
//! Scheme of Chung & Hulbert (J. Appl. Mech. 60, 1993) in the form of Arnold & Brüls
//! (Multibody Syst. Dyn. 18, 2007, eqs. 11–13), which enforces the equations of motion exactly
//! at t_{n+1} and carries an auxiliary acceleration `a`:
//! - `(1 − α_m) a_{n+1} + α_m a_n = (1 − α_f) ẍ_{n+1} + α_f ẍ_n`,
//! - `x_{n+1} = x_n + h ẋ_n + h² (½ − β) a_n + h² β a_{n+1}`,
//! - `ẋ_{n+1} = ẋ_n + h (1 − γ) a_n + h γ a_{n+1}`,
//! - `r(x_{n+1}, ẋ_{n+1}, ẍ_{n+1}, t_{n+1}) = 0`,
//! with `α_m = (2ρ∞ − 1)/(ρ∞ + 1)`, `α_f = ρ∞/(ρ∞ + 1)`, `γ = ½ + α_f − α_m`,
//! `β = ¼ (γ + ½)²`: second order, unconditionally stable for linear problems, and damping the
//! unresolved high-frequency modes (contacts, cable elements; SPEC §7) to the spectral radius
//! ρ∞ ∈ [0, 1] while leaving the low modes nearly untouched. ρ∞ = 1 is the trapezoidal rule
//! (no numerical dissipation).
//!
//! The unknown is ẍ_{n+1}; with `β' = h² β (1 − α_f)/(1 − α_m)` and
//! `γ' = h γ (1 − α_f)/(1 − α_m)`, Newton's iteration matrix is `M + γ' C_t + β' K_t`. A
//! modified Newton method uses the constant `S = M0 + γ' C + β' K0` of the linearized model
//! (eq. 7), factorized once (LU): each iteration costs one residual and one back substitution,
//! and converges linearly at a rate set by the size of the nonlinear terms. When a step needs
//! more than `refresh_after` iterations, the iteration matrix is rebuilt at the current
//! iterate from the exact tangents `M(x) + γ' (D + ∂V/∂ẋ) + β' ∂G/∂x` (jets, exact) and kept
//! for the following steps (a standard "modified Newton with Jacobian refresh").

use crate::model::{Linear, System};
use nalgebra::{DMatrix, DVector, LU, Dyn};

/// Options of the integrator.
#[derive(Clone, Copy, Debug)]
pub struct GenAlphaOptions {
    /// Spectral radius at infinite frequency ρ∞ ∈ [0, 1].
    pub rho_inf: f64,
    /// Step size h (nondimensional time).
    pub h: f64,
    /// Newton tolerance on ‖Δẍ‖∞ relative to ‖ẍ‖∞.
    pub tol: f64,
    /// Absolute Newton tolerance on ‖Δẍ‖∞ (for states near rest).
    pub atol: f64,
    /// Newton iteration cap per step.
    pub max_iter: usize,
    /// Rebuild the iteration matrix when a step needs more iterations than this.
    pub refresh_after: usize,
}

impl Default for GenAlphaOptions {
    fn default() -> Self {
        GenAlphaOptions { rho_inf: 0.8, h: 0.01, tol: 1e-10, atol: 1e-12, max_iter: 40, refresh_after: 6 }
    }
}

/// Failure of a step.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrationError {
    /// Newton did not converge.
    NewtonFailed { t: f64, iterations: usize, residual: f64 },
    /// A state component became NaN or infinite, or exceeded the divergence bound.
    Diverged { t: f64, norm: f64 },
}

impl std::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IntegrationError::NewtonFailed { t, iterations, residual } => {
                write!(f, "Newton iteration failed at t = {t:.6} after {iterations} iterations (residual {residual:.3e})")
            }
            IntegrationError::Diverged { t, norm } => write!(f, "the response diverged at t = {t:.6} (|x| = {norm:.3e})"),
        }
    }
}

/// Counters.
#[derive(Clone, Copy, Debug, Default)]
pub struct StepStats {
    /// Steps taken.
    pub steps: usize,
    /// Newton iterations in total.
    pub iterations: usize,
    /// Iteration-matrix rebuilds.
    pub refreshes: usize,
    /// Half steps taken after Newton failures.
    pub substeps: usize,
}

/// Integrator state.
pub struct GenAlpha<'a> {
    sys: &'a System,
    opt: GenAlphaOptions,
    lu: LU<f64, Dyn, Dyn>,
    am: f64,
    af: f64,
    bp: f64,
    gp: f64,
    beta: f64,
    gamma: f64,
    /// Time.
    pub t: f64,
    /// Displacements.
    pub x: Vec<f64>,
    /// Velocities.
    pub v: Vec<f64>,
    /// Accelerations ẍ.
    pub acc: Vec<f64>,
    /// Auxiliary acceleration a.
    pub aux: Vec<f64>,
    /// Load amplitude λ per roller.
    pub lambda: f64,
    /// Excitation frequency Ω.
    pub big_omega: f64,
    /// Divergence bound on ‖x‖∞ (nondimensional; angles in rad).
    pub bound: f64,
    /// Counters.
    pub stats: StepStats,
    res: Vec<f64>,
    rhs: DVector<f64>,
    acc1: Vec<f64>,
    xn: Vec<f64>,
    vn: Vec<f64>,
    /// Linear stiffness K and mass M (for the state-independent blocks of the tangent).
    k_lin: DMatrix<f64>,
    m_lin: DMatrix<f64>,
}

/// Columns of the configuration and rate derivatives of the exact equations by jets (one
/// truncated Taylor evaluation per column): for DOF j, `∂G/∂x_j`, `∂(I + V − f B)/∂x_j` and
/// `∂V/∂ẋ_j` at (x, ẋ, ẍ) with the load factor f = λ cos Ωt.
struct JetColumns<'s> {
    sys: &'s System,
    xj: Vec<crate::scalar::Jet>,
    vj: Vec<crate::scalar::Jet>,
    aj: Vec<crate::scalar::Jet>,
    f: f64,
}

impl<'s> JetColumns<'s> {
    fn new(sys: &'s System, x: &[f64], v: &[f64], a: &[f64], f: f64) -> Self {
        use crate::scalar::Jet;
        let jets = |u: &[f64]| u.iter().map(|&c| Jet::cst_f(c)).collect();
        JetColumns { sys, xj: jets(x), vj: jets(v), aj: jets(a), f }
    }

    fn column(&mut self, j: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        use crate::scalar::Jet;
        let n = self.sys.n;
        let d1 = |o: &[Jet]| o.iter().map(|q| q.c[1]).collect::<Vec<f64>>();
        self.xj[j].c[1] = 1.0;
        let mut g = vec![Jet::default(); n];
        self.sys.add_stiffness(&self.xj, &mut g);
        let mut rest = vec![Jet::default(); n];
        self.sys.add_velocity(&self.xj, &self.vj, &mut rest);
        self.sys.add_inertia(&self.xj, &self.aj, &mut rest);
        let mut rest = d1(&rest);
        if self.f != 0.0 {
            let mut load = vec![Jet::default(); n];
            self.sys.add_load(&self.xj, &mut load);
            for (r, l) in rest.iter_mut().zip(&load) {
                *r -= self.f * l.c[1];
            }
        }
        self.xj[j].c[1] = 0.0;
        self.vj[j].c[1] = 1.0;
        let mut vel = vec![Jet::default(); n];
        self.sys.add_velocity(&self.xj, &self.vj, &mut vel);
        self.vj[j].c[1] = 0.0;
        (d1(&g), rest, d1(&vel))
    }
}

impl<'a> GenAlpha<'a> {
    /// New integrator at rest at t = 0 (natural initial conditions, paper §2.3); other initial
    /// states go through [`Self::set_state`].
    pub fn new(sys: &'a System, lin: &Linear, opt: GenAlphaOptions, lambda: f64, big_omega: f64) -> Self {
        let rho = opt.rho_inf.clamp(0.0, 1.0);
        let am = (2.0 * rho - 1.0) / (rho + 1.0);
        let af = rho / (rho + 1.0);
        let gamma = 0.5 + af - am;
        let beta = 0.25 * (gamma + 0.5) * (gamma + 0.5);
        let h = opt.h;
        let bp = h * h * beta * (1.0 - af) / (1.0 - am);
        let gp = h * gamma * (1.0 - af) / (1.0 - am);
        let s: DMatrix<f64> = &lin.m + &lin.c * gp + &lin.k * bp;
        let n = sys.n;
        GenAlpha {
            sys,
            opt,
            lu: s.lu(),
            am,
            af,
            bp,
            gp,
            beta,
            gamma,
            t: 0.0,
            x: vec![0.0; n],
            v: vec![0.0; n],
            acc: vec![0.0; n],
            aux: vec![0.0; n],
            lambda,
            big_omega,
            bound: 10.0,
            stats: StepStats::default(),
            res: vec![0.0; n],
            rhs: DVector::zeros(n),
            acc1: vec![0.0; n],
            xn: vec![0.0; n],
            vn: vec![0.0; n],
            k_lin: lin.k.clone(),
            m_lin: lin.m.clone(),
        }
    }

    /// Set the state (x, ẋ) at time t with the consistent acceleration ẍ = −M(x)⁻¹ r(x, ẋ, 0, t)
    /// (the residual is linear in ẍ, with the exact configuration-dependent mass matrix M(x)).
    pub fn set_state(&mut self, t: f64, x: &[f64], v: &[f64]) -> Result<(), IntegrationError> {
        let n = self.sys.n;
        self.t = t;
        self.x.copy_from_slice(x);
        self.v.copy_from_slice(v);
        let zero = vec![0.0; n];
        let (xs, vs) = (self.x.clone(), self.v.clone());
        self.residual_at(&xs, &vs, &zero, t);
        let r = DVector::from_column_slice(&self.res);
        let d = self.sys.mass_matrix(&xs).lu().solve(&r).ok_or(IntegrationError::NewtonFailed { t, iterations: 0, residual: f64::NAN })?;
        for i in 0..n {
            self.acc[i] = -d[i];
            self.aux[i] = -d[i];
        }
        Ok(())
    }

    /// Iteration matrix at (x, ẋ, ẍ, t): the exact derivative of the step residual
    /// `r(x_{n+1}(ẍ), ẋ_{n+1}(ẍ), ẍ, t)` with respect to ẍ_{n+1}:
    /// `M(x) + γ'(D + ∂V/∂ẋ) + β' ∂(I + V + G − λ cos Ωt B)/∂x`, exact, using the structure of
    /// the model (`src/model/system.rs`): M(x), V(x, ẋ) and B(x) depend on the configuration
    /// only through the seven balancer angles, V only on their rates, and G is the gradient of
    /// the potential, whose Hessian is constant outside the angle rows and columns (the cable
    /// and beam coordinates enter the contact gaps linearly). So only the seven angle columns
    /// need jets; the other columns are the linear K there and, in the angle rows, the
    /// transpose of the angle columns' G part; the cable columns of M(x) are the constant
    /// consistent mass. Equal to [`Self::tangent_full`] (all columns by jets) to round-off (tested).
    pub fn tangent(&self, x: &[f64], v: &[f64], a: &[f64], t: f64) -> DMatrix<f64> {
        const NA: usize = 7; // θA1..θA4, θB1, θB2, θC
        let n = self.sys.n;
        let b0 = self.sys.beam_dof();
        let f = self.lambda * (self.big_omega * t).cos();
        // M(x): angle and beam columns from the exact inertia (f64), cable columns constant.
        let mut s = self.m_lin.clone();
        let mut e = vec![0.0; n];
        let mut col = vec![0.0; n];
        for j in (0..NA).chain(b0..n) {
            e[j] = 1.0;
            col.iter_mut().for_each(|c| *c = 0.0);
            self.sys.add_inertia(x, &e, &mut col);
            for i in 0..n {
                s[(i, j)] = col[i];
            }
            e[j] = 0.0;
        }
        let mut cols = JetColumns::new(self.sys, x, v, a, f);
        // G part of the angle columns, kept for the symmetric angle rows of the other columns.
        let mut g_ang_v: Vec<Vec<f64>> = Vec::with_capacity(NA);
        for j in 0..NA {
            let (gcol, rest, vel) = cols.column(j);
            for i in 0..n {
                s[(i, j)] += self.bp * (gcol[i] + rest[i]) + self.gp * vel[i];
            }
            g_ang_v.push(gcol);
        }
        for j in NA..n {
            for i in 0..n {
                let kij = if i < NA { g_ang_v[i][j] } else { self.k_lin[(i, j)] };
                s[(i, j)] += self.bp * kij;
            }
        }
        for j in 0..n {
            s[(j, j)] += self.gp * self.sys.damping[j];
        }
        s
    }

    /// The iteration matrix with every column by jets (reference for [`Self::tangent`]).
    pub fn tangent_full(&self, x: &[f64], v: &[f64], a: &[f64], t: f64) -> DMatrix<f64> {
        let n = self.sys.n;
        let mut s = self.sys.mass_matrix(x);
        let f = self.lambda * (self.big_omega * t).cos();
        let mut cols = JetColumns::new(self.sys, x, v, a, f);
        for j in 0..n {
            let (gcol, rest, vel) = cols.column(j);
            for i in 0..n {
                s[(i, j)] += self.bp * (gcol[i] + rest[i]) + self.gp * vel[i];
            }
            s[(j, j)] += self.gp * self.sys.damping[j];
        }
        s
    }

    /// The step residual at a trial ẍ_{n+1} (for tests): `r(x_{n+1}, ẋ_{n+1}, ẍ_{n+1}, t_{n+1})`.
    pub fn step_residual(&mut self, acc1: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let n = self.sys.n;
        let h = self.opt.h;
        let (am, af, beta, gamma) = (self.am, self.af, self.beta, self.gamma);
        let c = (1.0 - af) / (1.0 - am);
        let mut x1 = vec![0.0; n];
        let mut v1 = vec![0.0; n];
        for i in 0..n {
            let a1 = c * acc1[i] + (af * self.acc[i] - am * self.aux[i]) / (1.0 - am);
            x1[i] = self.x[i] + h * self.v[i] + h * h * ((0.5 - beta) * self.aux[i] + beta * a1);
            v1[i] = self.v[i] + h * ((1.0 - gamma) * self.aux[i] + gamma * a1);
        }
        let t1 = self.t + h;
        self.residual_at(&x1, &v1, acc1, t1);
        (self.res.clone(), x1, v1)
    }

    fn refresh(&mut self, x: &[f64], v: &[f64], a: &[f64], t: f64) {
        self.lu = self.tangent(x, v, a, t).lu();
        self.stats.refreshes += 1;
    }

    fn residual_at(&mut self, x: &[f64], v: &[f64], a: &[f64], t: f64) {
        let f = if self.lambda != 0.0 { self.lambda * (self.big_omega * t).cos() } else { 0.0 };
        self.sys.residual_into(x, v, a, f, &mut self.res);
    }

    /// Advance one step of size h. If Newton fails, the step is retried as two half steps
    /// (recursively, down to h/8) with iteration matrices rebuilt for the smaller step; the
    /// error is returned only if that fails too.
    pub fn step(&mut self) -> Result<(), IntegrationError> {
        self.step_depth(0)
    }

    fn set_h(&mut self, h: f64) {
        self.opt.h = h;
        let c = (1.0 - self.af) / (1.0 - self.am);
        self.bp = h * h * self.beta * c;
        self.gp = h * self.gamma * c;
        let (x, v, a) = (self.x.clone(), self.v.clone(), self.acc.clone());
        let t = self.t;
        self.refresh(&x, &v, &a, t);
    }

    fn step_depth(&mut self, depth: usize) -> Result<(), IntegrationError> {
        let saved = (self.t, self.x.clone(), self.v.clone(), self.acc.clone(), self.aux.clone());
        match self.try_step() {
            Ok(()) => Ok(()),
            // Newton failure or a non-finite / runaway iterate: retry as two half steps.
            Err(_) if depth < 3 => {
                let h = self.opt.h;
                self.t = saved.0;
                self.x = saved.1;
                self.v = saved.2;
                self.acc = saved.3;
                self.aux = saved.4;
                self.set_h(0.5 * h);
                let r = self.step_depth(depth + 1).and_then(|_| self.step_depth(depth + 1));
                self.stats.substeps += 2;
                self.set_h(h);
                // the macro step counts once
                self.stats.steps -= 1;
                r
            }
            Err(e) => Err(e),
        }
    }

    fn try_step(&mut self) -> Result<(), IntegrationError> {
        let n = self.sys.n;
        let h = self.opt.h;
        let (am, af, beta, gamma) = (self.am, self.af, self.beta, self.gamma);
        let t1 = self.t + h;
        // Predictor: constant displacement, x_{n+1} = x_n. (The constant-acceleration predictor
        // throws stiff contact/cable modes far out, x1 ≈ x_n (1 − (ωh)²/2), into the nonlinear
        // range where Newton with the linear iteration matrix diverges.)
        let c = (1.0 - af) / (1.0 - am);
        let mut acc1 = std::mem::take(&mut self.acc1);
        for i in 0..n {
            let a1 = -(h * self.v[i] + h * h * (0.5 - beta) * self.aux[i]) / (h * h * beta);
            acc1[i] = (a1 - (af * self.acc[i] - am * self.aux[i]) / (1.0 - am)) / c;
        }
        let mut it = 0;
        let mut prev = f64::INFINITY;
        let mut xn = std::mem::take(&mut self.xn);
        let mut vn = std::mem::take(&mut self.vn);
        let result = loop {
            for i in 0..n {
                let a1 = c * acc1[i] + (af * self.acc[i] - am * self.aux[i]) / (1.0 - am);
                xn[i] = self.x[i] + h * self.v[i] + h * h * ((0.5 - beta) * self.aux[i] + beta * a1);
                vn[i] = self.v[i] + h * ((1.0 - gamma) * self.aux[i] + gamma * a1);
            }
            self.residual_at(&xn, &vn, &acc1, t1);
            self.rhs.as_mut_slice().copy_from_slice(&self.res);
            if !self.lu.solve_mut(&mut self.rhs) {
                break Err(IntegrationError::NewtonFailed { t: t1, iterations: it, residual: f64::NAN });
            }
            let mut dmax: f64 = 0.0;
            let mut amax: f64 = 0.0;
            for i in 0..n {
                acc1[i] -= self.rhs[i];
                dmax = dmax.max(self.rhs[i].abs());
                amax = amax.max(acc1[i].abs());
            }
            it += 1;
            if !dmax.is_finite() {
                break Err(IntegrationError::Diverged { t: t1, norm: f64::INFINITY });
            }
            // Converged, or stagnating at the round-off floor (no progress below 1e3·atol).
            if dmax <= self.opt.tol * amax || dmax <= self.opt.atol || (dmax > 0.5 * prev && dmax <= 1e3 * self.opt.atol) {
                break Ok(());
            }
            let rate = dmax / prev;
            prev = dmax;
            if it >= self.opt.max_iter {
                break Err(IntegrationError::NewtonFailed { t: t1, iterations: it, residual: dmax });
            }
            // Rebuild the iteration matrix when the iteration stalls or grows (rate > 0.5), or
            // every `refresh_after` iterations while it converges slowly (rate > 0.25); a fast
            // linear rate (small nonlinearity) keeps the matrix.
            if rate > 0.5 || (it % self.opt.refresh_after == 0 && rate > 0.25) {
                self.refresh(&xn, &vn, &acc1, t1);
                prev = f64::INFINITY;
            }
        };
        self.xn = xn;
        self.vn = vn;
        if let Err(e) = result {
            self.acc1 = acc1;
            return Err(e);
        }
        // Final update with the converged ẍ_{n+1}.
        let mut xmax: f64 = 0.0;
        for i in 0..n {
            let a1 = c * acc1[i] + (af * self.acc[i] - am * self.aux[i]) / (1.0 - am);
            self.x[i] += h * self.v[i] + h * h * ((0.5 - beta) * self.aux[i] + beta * a1);
            self.v[i] += h * ((1.0 - gamma) * self.aux[i] + gamma * a1);
            self.aux[i] = a1;
            xmax = xmax.max(self.x[i].abs());
        }
        std::mem::swap(&mut self.acc, &mut acc1);
        self.acc1 = acc1;
        self.t = t1;
        self.stats.steps += 1;
        self.stats.iterations += it;
        if !xmax.is_finite() || xmax > self.bound {
            return Err(IntegrationError::Diverged { t: t1, norm: xmax });
        }
        Ok(())
    }
}
