//! Identification of the default case study (SPEC §3): weighted least squares over plausible
//! bounds, solved by Levenberg–Marquardt (crate `levenberg-marquardt`, Moré's MINPACK variant).
//!
//! Unknowns: the [`fit_variables`] of the symmetric family, mapped to an unbounded vector z by
//! `v = lo + (hi − lo)(1 + tanh z)/2` (log-space for the stiffness, tension, EI and masses is
//! implicit in the bounds' spread). Residual vector:
//! - Table 1: `w1 (ω_s − ω_s^paper)/ω_s^paper`, s = 1..8 (weight w1 = 1, priority),
//! - mode classes: `w (1 + ι_1)`, `w (1 − ι_2)` with ι the mirror index (mode 1 skew, mode 2
//!   symmetric),
//! - velocity scale L_hb/t_c outside [280, 320] m/s, penalized linearly,
//! - a weak prior `w_p (z − z_start)` that keeps the under-determined problem well posed.
//!
//! More targets are added by pushing terms in `residuals()` (the nonlinearity issue adds
//! Table 2). Run: `cargo run --release --example calibrate [-- --from-default]`; it prints the
//! fitted values as a Rust `Params` literal for `src/model/case_study.rs` and the residuals.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::{DMatrix, DVector, Dyn, Owned};
use roller_battery::calibration::{fit_variables, fit_variables_grouped, table1_report, FitVariable, TABLE1, VELOCITY_SCALE_BAND};
use roller_battery::modal::modal_analysis;
use roller_battery::model::{Linear, Params, System};
use roller_battery::operators::Operators;
use roller_battery::perturbation::one_mode_coefficients;

/// Table 2 of the paper, one-mode Γ1..Γ4 (all nonlinearity types).
const TABLE2_ALL: [f64; 4] = [-8.58e-3, -6.19e-2, -1.08e-1, -8.46e-1];
/// Number of residuals before the prior.
const N_TARGET: usize = 11 + 4 + 12;

struct Fit {
    vars: Vec<FitVariable>,
    base: Params,
    z: DVector<f64>,
    z0: DVector<f64>,
    prior: f64,
    /// Weight of the Table 2 terms (0 = Table 1 only).
    w2: f64,
}

fn to_value(v: &FitVariable, z: f64) -> f64 {
    v.lo + (v.hi - v.lo) * 0.5 * (1.0 + z.tanh())
}
fn to_z(v: &FitVariable, x: f64) -> f64 {
    let t = (2.0 * (x - v.lo) / (v.hi - v.lo) - 1.0).clamp(-0.999999, 0.999999);
    t.atanh()
}

impl Fit {
    fn params_of(&self, z: &DVector<f64>) -> Params {
        let mut p = self.base.clone();
        // Apply in order: dP first (it rewrites dA and dB from the current excesses).
        for (v, &zi) in self.vars.iter().zip(z.iter()) {
            (v.set)(&mut p, to_value(v, zi));
        }
        p
    }

    fn residuals_at(&self, z: &DVector<f64>) -> DVector<f64> {
        let p = self.params_of(z);
        let mut r = Vec::new();
        match System::new(&p).and_then(|s| {
            let lin = Linear::new(&s);
            modal_analysis(&s, &lin).map(|m| (s, m))
        }) {
            Ok((sys, m)) => {
                for s in 0..8 {
                    r.push((m.omega[s] - TABLE1[s]) / TABLE1[s]);
                }
                r.push(0.1 * (1.0 + m.symmetry_index[0]));
                r.push(0.1 * (1.0 - m.symmetry_index[1]));
                let vs = sys.scales.length / sys.scales.tc;
                let pen = if vs < VELOCITY_SCALE_BAND[0] {
                    (VELOCITY_SCALE_BAND[0] - vs) / 300.0
                } else if vs > VELOCITY_SCALE_BAND[1] {
                    (vs - VELOCITY_SCALE_BAND[1]) / 300.0
                } else {
                    0.0
                };
                r.push(pen);
                // Table 2 (one-mode Γ, all types) and the Fig. 5 signs as hinge penalties:
                // c_i2 = 2 c_d2 < 0, c_k2 < 0, c_i3 = c_d3 > 0, c_k3 < 0 for modes 1..4.
                let ops = Operators::new(&sys);
                for k in 0..4 {
                    let c = one_mode_coefficients(&ops, &m.shape(k));
                    let g = c.gamma(m.omega[k]).all;
                    // asinh compresses the far field (one-mode Γ can be 1e4 times too large for stiff
                    // contacts) and is linear, (Γ − Γ_t)/|Γ_t|, near the target.
                    r.push(self.w2 * ((g - TABLE2_ALL[k]) / TABLE2_ALL[k].abs()).asinh());
                    let hinge = |v: f64, scale: f64| if v > 0.0 { (v / scale).asinh() } else { 0.0 };
                    r.push(self.w2 * hinge(c.ci2, 1e-3));
                    r.push(self.w2 * hinge(-c.ci3, 1e-3));
                    r.push(self.w2 * (hinge(c.ck2, 1e-2) + hinge(c.ck3, 1e-2)));
                }
            }
            Err(_) => {
                r.extend(std::iter::repeat(10.0).take(N_TARGET));
            }
        }
        for i in 0..z.len() {
            r.push(self.prior * (z[i] - self.z0[i]));
        }
        DVector::from_vec(r)
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Fit {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, z: &DVector<f64>) {
        self.z.copy_from(z);
    }
    fn params(&self) -> DVector<f64> {
        self.z.clone()
    }
    fn residuals(&self) -> Option<DVector<f64>> {
        Some(self.residuals_at(&self.z))
    }
    fn jacobian(&self) -> Option<DMatrix<f64>> {
        // Forward differences (half the cost of central ones; LM needs no more).
        let r0 = self.residuals_at(&self.z);
        let mut j = DMatrix::zeros(r0.len(), self.z.len());
        for k in 0..self.z.len() {
            let h = 1e-7 * (1.0 + self.z[k].abs());
            let mut zp = self.z.clone();
            zp[k] += h;
            let d = (self.residuals_at(&zp) - &r0) / h;
            j.set_column(k, &d);
        }
        Some(j)
    }
}

fn arg<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::args()
        .find_map(|a| a.strip_prefix(&format!("--{name}=")).and_then(|s| s.parse().ok()))
        .unwrap_or(default)
}

/// Run LM from `z_start` on `vars`, return (cost without prior, z, report line).
fn run(vars: Vec<FitVariable>, base: &Params, z_start: DVector<f64>, prior: f64, w2: f64) -> (f64, Params, String) {
    let fit = Fit { vars, base: base.clone(), z: z_start.clone(), z0: z_start, prior, w2 };
    let (fit, report) = LevenbergMarquardt::new().with_patience(300).minimize(fit);
    let r = fit.residuals_at(&fit.z);
    let cost = r.rows(0, N_TARGET).norm();
    let worst = r.rows(0, 8).amax();
    let g: Vec<String> = (0..4)
        .map(|k| format!("{:+.2e}", TABLE2_ALL[k] + (r[11 + 4 * k] / w2.max(1e-300)).sinh() * TABLE2_ALL[k].abs()))
        .collect();
    let line = format!(
        "{:?}, {} evals, Table1 max|rel| {:.2e}, cost {:.3e}, Gamma {}",
        report.termination, report.number_of_evaluations, worst, cost, if w2 > 0.0 { g.join(" ") } else { "-".into() }
    );
    (cost, fit.params_of(&fit.z), line)
}

fn z_of(vars: &[FitVariable], p: &Params) -> DVector<f64> {
    DVector::from_iterator(vars.len(), vars.iter().map(|v| to_z(v, (v.get)(p))))
}

fn main() {
    let prior: f64 = arg("prior", 1e-3);
    let w2: f64 = arg("w2", 0.005);
    let family: String = arg("family", "symmetric".to_string());
    let hmax: f64 = arg("hmax", 0.1);
    // --kmin: lower bound of the contact stiffness [N/m] (default 1e8: contact modes ≥ ~30 ω1).
    let kmin: f64 = arg("kmin", 1e8);
    let relaxed = std::env::args().any(|a| a == "--relaxed");
    let vars_of = move || {
        let mut v = if family == "grouped" { fit_variables_grouped(hmax) } else { fit_variables() };
        for f in v.iter_mut().filter(|f| f.name == "contactStiffness") {
            f.lo = kmin;
        }
        // --relaxed: bounds of a large battery (heavier rollers and balancers, stronger cable,
        // lighter beam section) — still plausible, see README.
        if relaxed {
            for f in v.iter_mut() {
                match f.name {
                    "mP" => f.hi = 100.0,
                    "mA" => f.hi = 250.0,
                    "mB" => f.hi = 500.0,
                    "mTb" => f.hi = 2000.0,
                    "cableTension" => f.hi = 1e6,
                    "beamMass" => f.lo = 50.0,
                    _ => {}
                }
            }
        }
        v
    };
    // --h0: stage 1 with every drop h = 0 (no quadratic e2 motion of the contacts, Q ≡ 0: the
    // one-mode stiffness nonlinearity is then the softening of the lever arms, d sin θ).
    let h0 = std::env::args().any(|a| a == "--h0");
    let w2_stage1: f64 = arg("stage1-w2", 0.0);
    let is_h = |v: &FitVariable| matches!(v.name, "hB" | "hA" | "hB+hA+hP");
    let starts: usize = arg("starts", 12);
    let t0 = std::time::Instant::now();
    // Deterministic pseudo-random starts (fixed LCG): every rerun gives the same answer.
    let mut seed: u64 = 0x2021_9486;
    let mut rnd = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    // Stage 1 — Table 1 only (the linear fit is reachable essentially exactly, SPEC §3):
    // multi-start from the committed defaults and pseudo-random points, keep the best few.
    let mut base = Params::default();
    if h0 {
        base.h_b = [0.0; 2];
        base.h_a = [0.0; 4];
        base.h_p = [0.0; 8];
    }
    let mut stage1: Vec<(f64, Params)> = Vec::new();
    // --stage1-cache=FILE: reuse (or write) the stage-1 optima as JSON.
    let cache: String = arg("stage1-cache", String::new());
    if !cache.is_empty() {
        if let Ok(text) = std::fs::read_to_string(&cache) {
            stage1 = serde_json::from_str(&text).expect("stage-1 cache is valid JSON");
            println!("stage 1: {} optima read from {cache}", stage1.len());
        }
    }
    // --start=FILE: a parameter set (JSON) to continue from; stage 1 is skipped.
    let start_file: String = arg("start", String::new());
    if !start_file.is_empty() {
        let text = std::fs::read_to_string(&start_file).expect("read --start");
        stage1 = vec![(0.0, serde_json::from_str(&text).expect("--start is a Params JSON"))];
    }
    for s in 0..if stage1.is_empty() { starts } else { 0 } {
        let v: Vec<FitVariable> = vars_of().into_iter().filter(|v| !(h0 && is_h(v))).collect();
        let zs = if s == 0 { z_of(&v, &base) } else { DVector::from_iterator(v.len(), (0..v.len()).map(|_| 1.5 * rnd())) };
        let (cost, p, line) = run(v, &base, zs, prior, w2_stage1);
        println!("stage 1 start {s:2}: {line}");
        stage1.push((cost, p));
    }
    stage1.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
    if !cache.is_empty() {
        std::fs::write(&cache, serde_json::to_string(&stage1).unwrap()).expect("write the stage-1 cache");
    }
    // Stage 2 — add Table 2 and the Fig. 5 signs by continuation in their weight, from each of
    // the best stage-1 solutions, so that the path stays on (near) the Table 1 manifold while
    // the one-mode Γ are pulled to the paper's values. Table 1 keeps priority (weight 1).
    let keep: usize = arg("keep", 3);
    let mut best2: Option<(f64, Params)> = None;
    let hscale: f64 = arg("hscale", 1.0);
    for (rank, (_, p1)) in stage1.iter().take(keep).enumerate() {
        let mut p = p1.clone();
        // Start with the drops shrunk (the one-mode Γ of stiff contacts needs small h).
        for h in p.h_b.iter_mut().chain(p.h_a.iter_mut()).chain(p.h_p.iter_mut()) {
            *h *= hscale;
        }
        let mut cost = f64::INFINITY;
        let w2_from: f64 = arg("w2-from", 0.0);
    let mut ladder: Vec<f64> = [0.0005, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5].into_iter().filter(|&w| w < w2 && w >= w2_from).collect();
        ladder.push(w2);
        for &w in &ladder {
            let v = vars_of();
            let zs = z_of(&v, &p);
            let (c, q, line) = run(v, &p, zs, prior, w);
            println!("stage 2 from #{rank} w2={w}: {line}");
            p = q;
            cost = c;
        }
        // Table 1 has priority: a candidate within 0.5% on every ω beats any that is not;
        // among those, the smallest total cost (Table 2 terms) wins.
        let t1 = table1_report(&p).map(|r| r.max_rel_error).unwrap_or(f64::INFINITY);
        let key = if t1 <= 5e-3 { cost } else { 1e6 + t1 };
        println!("  candidate #{rank}: Table 1 max {:.2e}, cost {:.3e}", t1, cost);
        if best2.as_ref().map_or(true, |b| key < b.0) {
            best2 = Some((key, p));
        }
    }
    let p = best2.unwrap().1;
    println!("calibration time {:.1} s", t0.elapsed().as_secs_f64());
    let out: String = arg("out", String::new());
    if !out.is_empty() {
        std::fs::write(&out, serde_json::to_string_pretty(&p).unwrap()).expect("write --out");
    }
    let vars = vars_of();
    println!("\nfitted variables:");
    for v in &vars {
        let x = (v.get)(&p);
        let at_bound = (x - v.lo).abs() < 1e-3 * (v.hi - v.lo) || (v.hi - x).abs() < 1e-3 * (v.hi - v.lo);
        println!("  {:18} = {:<14.8e} {:6} bounds [{:e}, {:e}]{}", v.name, x, v.unit, v.lo, v.hi, if at_bound { "  (at bound)" } else { "" });
    }
    let r = table1_report(&p).unwrap();
    println!("\nTable 1 residuals:");
    for s in 0..8 {
        println!("  omega{} = {:.6}  paper {:.3}  rel {:+.3e}", s + 1, r.omega[s], TABLE1[s], r.rel_error[s]);
    }
    println!("  max |rel| = {:.3e}; sigma2 = {:.5}; mode1 skew {}; mode2 lowest symmetric {}; L/tc = {:.2} m/s",
        r.max_rel_error, r.sigma2, r.mode1_skew, r.mode2_lowest_symmetric, r.velocity_scale);
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let ops = Operators::new(&sys);
    println!("\nTable 2 (one-mode Gamma, eq. 27) and Fig. 5 signs:");
    for k in 0..4 {
        let c = one_mode_coefficients(&ops, &md.shape(k));
        let g = c.gamma(md.omega[k]);
        println!("  Gamma{} all {:+.3e} (paper {:+.3e}, ratio {:.3}); inertia {:+.3e} velocity {:+.3e} stiffness {:+.3e}",
            k + 1, g.all, TABLE2_ALL[k], g.all / TABLE2_ALL[k], g.inertia, g.velocity, g.stiffness);
        println!("     ci2 {:+.3e} cd2 {:+.3e} ck2 {:+.3e} ci3 {:+.3e} cd3 {:+.3e} ck3 {:+.3e}", c.ci2, c.cd2, c.ck2, c.ci3, c.cd3, c.ck3);
    }
    println!("\nRust literal:\n{:#?}", p);
}
