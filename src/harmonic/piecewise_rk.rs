//! Classical RK4 for piecewise-smooth systems `ẋ = f_σ(t, x)` with the switching instants
//! located, and the state-transition matrix alongside (the time-domain reference of the
//! one-sided-spring samples, [`crate::samples`]).
//!
//! The mode σ (one flag per switching function: contact i active iff `g_i(x) > 0`) is frozen
//! over a step, so every step integrates one smooth field. After a step, a sign change of a
//! g_i means a switch inside it: its instant θ ∈ (0, h) is located by the Illinois variant of
//! regula falsi on `θ ↦ g_i(RK4 step of length θ)` (Dowell & Jarratt, BIT 11 (1971) 168;
//! at most 100 iterations, to |θ| round-off), the step is cut there, σ flipped, and the rest of
//! the step integrated in the new mode (event location: Hairer, Nørsett & Wanner,
//! *Solving ODEs I*, §II.6; without it RK4 across a slope jump is only O(h²) globally).
//!
//! State transition: `Φ̇ = ∂f_σ/∂x Φ`, `Φ(t₀) = I`, integrated by the same RK4 steps. At a
//! switch the saltation matrix (Leine & Nijmeijer, *Dynamics and Bifurcations of Non-Smooth
//! Mechanical Systems*, Springer 2004, eq. 3.47) is
//! `S = I + (f₊ − f₋) ∇gᵀ / (∇gᵀ f₋ + ∂g/∂t)`; for a force that is continuous at the switch
//! (a clipped spring: N = 0 on both sides of N = 0) `f₊ = f₋`, so S = I and Φ is continuous:
//! the located switch only restores the order (tested numerically in
//! `tests/unilateral_samples.rs`: the finite-difference transition across a switch is I + O(ε)).

/// A piecewise-smooth first-order system.
pub trait Piecewise {
    /// State dimension n.
    fn dim(&self) -> usize;
    /// Number of switching functions.
    fn switches(&self) -> usize;
    /// The switching functions g(t, x) (mode i on iff g_i > 0).
    fn switch_fn(&self, t: f64, x: &[f64], g: &mut [f64]);
    /// `f_σ(t, x)` in mode `mode`.
    fn rhs(&self, t: f64, x: &[f64], mode: &[bool], dx: &mut [f64]);
    /// `∂f_σ/∂x` (row-major n × n) in mode `mode`.
    fn jac(&self, t: f64, x: &[f64], mode: &[bool], j: &mut [f64]);
}

/// The mode of state x at t.
pub fn mode_of<P: Piecewise + ?Sized>(p: &P, t: f64, x: &[f64]) -> Vec<bool> {
    let mut g = vec![0.0; p.switches()];
    p.switch_fn(t, x, &mut g);
    g.iter().map(|v| *v > 0.0).collect()
}

/// One RK4 step of length h of x (and, if `phi` is not empty, of Φ, row-major n × n) in
/// mode `mode`.
fn rk4_step<P: Piecewise + ?Sized>(p: &P, t: f64, h: f64, x: &mut [f64], phi: &mut [f64], mode: &[bool]) {
    let n = p.dim();
    let with_phi = phi.len() == n * n;
    let m = if with_phi { n + n * n } else { n };
    let y0: Vec<f64> = x.iter().chain(phi.iter().take(if with_phi { n * n } else { 0 })).copied().collect();
    let mut jb = vec![0.0; n * n];
    let mut eval = |tt: f64, y: &[f64], out: &mut [f64]| {
        p.rhs(tt, &y[..n], mode, &mut out[..n]);
        if with_phi {
            p.jac(tt, &y[..n], mode, &mut jb);
            let ph = &y[n..];
            for i in 0..n {
                for c in 0..n {
                    let mut acc = 0.0;
                    for k in 0..n {
                        acc += jb[i * n + k] * ph[k * n + c];
                    }
                    out[n + i * n + c] = acc;
                }
            }
        }
    };
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    let mut y = vec![0.0; m];
    eval(t, &y0, &mut k1);
    for i in 0..m {
        y[i] = y0[i] + 0.5 * h * k1[i];
    }
    eval(t + 0.5 * h, &y, &mut k2);
    for i in 0..m {
        y[i] = y0[i] + 0.5 * h * k2[i];
    }
    eval(t + 0.5 * h, &y, &mut k3);
    for i in 0..m {
        y[i] = y0[i] + h * k3[i];
    }
    eval(t + h, &y, &mut k4);
    for i in 0..m {
        let v = y0[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        if i < n {
            x[i] = v;
        } else {
            phi[i - n] = v;
        }
    }
}

/// Outcome of [`integrate`].
#[derive(Clone, Debug, Default)]
pub struct Trajectory {
    /// The state at the end.
    pub x: Vec<f64>,
    /// Φ(t₁, t₀) (row-major n × n; empty unless asked).
    pub phi: Vec<f64>,
    /// States at the regular grid t₀ + i h, i = 0..steps (the end excluded).
    pub grid: Vec<Vec<f64>>,
    /// The located switching instants (t, index of g).
    pub switch_times: Vec<(f64, usize)>,
}

/// Integrates from (t0, x0) over `steps` regular steps of h, locating every switch (module
/// doc); with `stm`, also Φ. The mode at t0 is that of x0 (g > 0). At most 8 switches per
/// step are located (more: the step is taken as is, a cap, never reached by the samples).
pub fn integrate<P: Piecewise + ?Sized>(p: &P, t0: f64, x0: &[f64], h: f64, steps: usize, stm: bool) -> Trajectory {
    let n = p.dim();
    let ns = p.switches();
    let mut x = x0.to_vec();
    let mut phi = if stm { identity(n) } else { Vec::new() };
    let mut mode = mode_of(p, t0, &x);
    let mut grid = Vec::with_capacity(steps);
    let mut switch_times = Vec::new();
    let mut g = vec![0.0; ns];
    for i in 0..steps {
        grid.push(x.clone());
        let mut t = t0 + i as f64 * h;
        let t_end = t0 + (i + 1) as f64 * h;
        for _ in 0..8 {
            let rest = t_end - t;
            let (mut xt, mut pt) = (x.clone(), phi.clone());
            rk4_step(p, t, rest, &mut xt, &mut pt, &mode);
            p.switch_fn(t_end, &xt, &mut g);
            // the first switching function to change sign, with its instant
            let mut first: Option<(f64, usize)> = None;
            for j in 0..ns {
                if (g[j] > 0.0) != mode[j] {
                    let th = locate(p, t, rest, &x, &mode, j);
                    if first.is_none_or(|(f, _)| th < f) {
                        first = Some((th, j));
                    }
                }
            }
            match first {
                None => {
                    x = xt;
                    phi = pt;
                    break;
                }
                Some((th, j)) => {
                    rk4_step(p, t, th, &mut x, &mut phi, &mode);
                    t += th;
                    mode[j] = !mode[j];
                    switch_times.push((t, j));
                    if t >= t_end {
                        break;
                    }
                }
            }
        }
    }
    Trajectory { x, phi, grid, switch_times }
}

/// n × n identity, row-major.
pub fn identity(n: usize) -> Vec<f64> {
    let mut v = vec![0.0; n * n];
    for i in 0..n {
        v[i * n + i] = 1.0;
    }
    v
}

/// The instant θ ∈ [0, h] at which g_j of the RK4 step of length θ from (t, x) in `mode`
/// vanishes (Illinois regula falsi, module doc).
fn locate<P: Piecewise + ?Sized>(p: &P, t: f64, h: f64, x: &[f64], mode: &[bool], j: usize) -> f64 {
    let mut g = vec![0.0; p.switches()];
    let mut gat = |th: f64| {
        let mut xt = x.to_vec();
        rk4_step(p, t, th, &mut xt, &mut [], mode);
        p.switch_fn(t + th, &xt, &mut g);
        g[j]
    };
    let (fa, fb) = (gat(0.0), gat(h));
    if fa == 0.0 {
        return 0.0;
    }
    let br = crate::roots::illinois(&mut gat, 0.0, h, fa, fb, 4.0 * f64::EPSILON * (t.abs() + h), 100);
    if br.converged {
        return br.last;
    }
    let (a, fa, b) = (br.a, br.fa, br.b);
    // the side past the switch, so that the mode flip is consistent
    if (fa > 0.0) != mode[j] {
        a
    } else {
        b
    }
}
