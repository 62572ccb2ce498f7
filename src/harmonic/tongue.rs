//! The exact model's period-doubling threshold over the excitation frequency: the lower
//! boundary λ_PD(Ω) of the instability tongue near Ω ≈ 2ω_m ≈ ω_n and its tip (lowest λ and
//! its Ω) — the exact counterpart of the single-mode 2:1 solution's loss of stability (λ*,
//! paper §5.2).
//!
//! At each Ω of a grid the Ω-periodic branch is continued in λ from the linear response until
//! its first period doubling ([`super::branch::BranchOptions::stop_at_pd`]): the exact
//! harmonic-balance test `det J_odd` ([`super::residual::Hb::odd_jacobian`]) refined by
//! Illinois on the arclength, so each λ_PD is exact to the continuation's tolerance. The tip is
//! the grid minimum refined by golden-section search in Ω (the forced responses of the other
//! modes shift the frequencies, so it is not assumed at σ1 = 0). Every continuation has a step
//! cap and the search a fixed number of evaluations.

use super::branch::{continue_branch, BranchOptions, SpecialKind, StabilityMethod, Start};
use super::model::HbModel;
use super::problem::Free;
use super::residual::Hb;

/// The first period doubling of the force response at Ω: (λ_PD, the point's coefficients),
/// or None if none occurs in the λ range within the step cap.
pub fn first_pd<M: HbModel + ?Sized>(hb: &Hb<M>, big_omega: f64, lambda_range: [f64; 2], max_steps: usize, max_amplitude: f64, h_max: f64) -> Option<(f64, Vec<f64>)> {
    let o = BranchOptions {
        free: Free::Lambda { big_omega },
        range: lambda_range,
        from_max: false,
        h_max,
        max_steps,
        stability: StabilityMethod::Off,
        detect_pd: true,
        max_amplitude,
        tol: 1e-6,
        stop_at_pd: true,
    };
    let br = continue_branch(hb, &o, Start::Rest, &mut |_| crate::heartbeat::beat()).ok()?;
    br.special.iter().find(|s| s.kind == SpecialKind::PD).map(|s| {
        let p = &br.points[s.index];
        (p.lambda, p.z.clone())
    })
}

/// The threshold curve on a grid and its refined tip.
#[derive(Clone, Debug)]
pub struct Tongue {
    /// Ω of the grid.
    pub big_omega: Vec<f64>,
    /// λ_PD per Ω (None: no period doubling in the range).
    pub lambda: Vec<Option<f64>>,
    /// Coefficients at each threshold.
    pub z: Vec<Option<Vec<f64>>>,
    /// Tip: (Ω, λ_PD, coefficients), refined.
    pub tip: Option<(f64, f64, Vec<f64>)>,
    /// Force-response continuations run.
    pub evaluations: usize,
}

/// The threshold over `omega` on `points` frequencies, the tip refined by `refine` golden
/// steps. `progress(done, total)` returning false stops the scan.
#[allow(clippy::too_many_arguments)]
pub fn tongue<M: HbModel + ?Sized>(hb: &Hb<M>, omega: [f64; 2], points: usize, lambda_range: [f64; 2], max_steps: usize, max_amplitude: f64, refine: usize, progress: &mut dyn FnMut(usize, usize) -> bool) -> Tongue {
    let n = points.max(2);
    let total = n + refine;
    let mut t = Tongue { big_omega: vec![], lambda: vec![], z: vec![], tip: None, evaluations: 0 };
    for j in 0..n {
        let w = omega[0] + (omega[1] - omega[0]) * j as f64 / (n - 1) as f64;
        let r = first_pd(hb, w, lambda_range, max_steps, max_amplitude, 0.1);
        t.evaluations += 1;
        t.big_omega.push(w);
        t.lambda.push(r.as_ref().map(|x| x.0));
        t.z.push(r.map(|x| x.1));
        if !progress(j + 1, total) {
            return t;
        }
    }
    // grid minimum, then golden-section search on its bracket
    let Some(jmin) = (0..n).filter(|&j| t.lambda[j].is_some()).min_by(|&a, &b| t.lambda[a].unwrap().total_cmp(&t.lambda[b].unwrap())) else { return t };
    let mut best = (t.big_omega[jmin], t.lambda[jmin].unwrap(), t.z[jmin].clone().unwrap());
    let (mut a, mut b) = (t.big_omega[jmin.saturating_sub(1)], t.big_omega[(jmin + 1).min(n - 1)]);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let mut eval = |w: f64, t: &mut Tongue| -> f64 {
        t.evaluations += 1;
        match first_pd(hb, w, lambda_range, max_steps, max_amplitude, 0.1) {
            Some((l, z)) => {
                if l < best.1 {
                    best = (w, l, z);
                }
                l
            }
            None => f64::INFINITY,
        }
    };
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (f64::NAN, f64::NAN);
    for k in 0..refine {
        if fc.is_nan() {
            fc = eval(c, &mut t);
        } else if fd.is_nan() {
            fd = eval(d, &mut t);
        } else if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = eval(c, &mut t);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = eval(d, &mut t);
        }
        if !progress(n + k + 1, total) {
            break;
        }
    }
    t.tip = Some(best);
    t
}
