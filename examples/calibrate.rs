//! Identification of the default case study (SPEC §3): weighted least squares over plausible
//! bounds, solved by Levenberg–Marquardt (crate `levenberg-marquardt`, Moré's MINPACK variant).
//!
//! Unknowns: the fit variables of a family (`--family=symmetric|grouped|joint`, default joint, see
//! `roller_battery::calibration::fit_variables*`), mapped to an unbounded vector z by
//! `v = lo + (hi − lo)(1 + tanh z)/2`. Residuals: `calibration::joint_residuals` (Table 1 with
//! priority, σ2, the velocity band, the mode classes, and — with `--w2 > 0` — Table 2 as signed
//! log distances with the split signs of Table 2 and c_k3 < 0 of Fig. 5 as hinges), plus a weak
//! prior `w_p (z − z_start)` that keeps the under-determined problem well posed.
//!
//! Modes:
//! - default, Table 1 only: multi-start (`--starts=N`, the first from the committed defaults or
//!   `--start=FILE`, the others pseudo-random, deterministic) and the best kept.
//! - `--joint`: per start, a Table 1 stage, then the joint objective with the Table 2 weight
//!   raised in three steps to `--w2`; every result printed with both residuals.
//! - `--polish --start=FILE`: from a set, the joint objective with the Table 1 weight raised
//!   3 → 300 (the Pareto front between the two tables, one point per weight).
//! - `--hop --start=FILE`: basin hopping, LM on the joint objective from random perturbations
//!   (`--amp`, in z) of a set.
//! Options: `--w1` (Table 1 weight, default 10), `--band1` (free relative tolerance on each ω),
//! `--w2`, `--band2` (free log tolerance on each Γ), `--hmax` (|h| bound of the grouped and joint
//! families), `--kmin` (lower contact stiffness bound), `--phimin` (lower φ_R bound: φ_R is what
//! excites mode 1, SPEC §3), `--relaxed` (bounds of a large battery), `--out=FILE` (JSON of the
//! best set; `--out` with `--joint`/`--polish`/`--hop` writes every result as FILE_k.json),
//! `--signs` (weight of the sign hinges relative to `--w2`), `--seed`, `--patience`,
//! `--claims=W` (issue 14: adds the load model and the damping to the unknowns,
//! `calibration::fit_variables_load`, and the figure claims of `src/api/claims/evaluate.rs` as hinge
//! residuals of weight W, `claims::claim_residuals`; a local method: the global search over
//! L_per, whose phases make |f_m| oscillate fast, is `examples/recalibrate.rs`), `--fig5=W` (the
//! 24 Fig. 5 signs as hinge residuals of weight W, `calibration::fig5_residuals`).
//! Run: `cargo run --release --example calibrate -- [options]`; it prints the fitted values, both
//! residuals and a Rust `Params` literal for `src/model/case_study.rs`.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::{DMatrix, DVector, Dyn, Owned};
use roller_battery::calibration::{
    fig5_residuals, fit_variables, fit_variables_grouped, fit_variables_joint, fit_variables_load, joint_residuals, table1_report, table2_report, FitVariable, JointWeights,
    JOINT_RESIDUALS, TABLE1, TABLE2_ALL,
};
use roller_battery::claims::{claim_residuals, CLAIM_RESIDUALS};
use roller_battery::model::Params;

struct Fit {
    vars: Vec<FitVariable>,
    base: Params,
    z: DVector<f64>,
    z0: DVector<f64>,
    prior: f64,
    w: JointWeights,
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
        // Applied in order: each setter reads what the earlier ones wrote (e.g. dP rewrites dA
        // and dB from the current excesses; group ratios come last).
        for (v, &zi) in self.vars.iter().zip(z.iter()) {
            (v.set)(&mut p, to_value(v, zi));
        }
        p
    }

    fn residuals_at(&self, z: &DVector<f64>) -> DVector<f64> {
        let p = self.params_of(z);
        let mut r = joint_residuals(&p, &self.w).unwrap_or_else(|_| vec![10.0; JOINT_RESIDUALS]);
        let w3: f64 = arg("claims", 0.0);
        if w3 > 0.0 {
            let c = claim_residuals(&p, w3);
            debug_assert_eq!(c.len(), CLAIM_RESIDUALS);
            r.extend(c);
        }
        let w5: f64 = arg("fig5", 0.0);
        if w5 > 0.0 {
            r.extend(fig5_residuals(&p, w5));
        }
        r.extend((0..z.len()).map(|i| self.prior * (z[i] - self.z0[i])));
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
            j.set_column(k, &((self.residuals_at(&zp) - &r0) / h));
        }
        Some(j)
    }
}

fn arg<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::args()
        .find_map(|a| a.strip_prefix(&format!("--{name}=")).and_then(|s| s.parse().ok()))
        .unwrap_or(default)
}
fn flag(name: &str) -> bool {
    std::env::args().any(|a| a == format!("--{name}"))
}

/// The fit variables of the chosen family with the command-line bounds.
fn vars() -> Vec<FitVariable> {
    // The committed defaults live in the joint family (inner/outer groups): the smaller families
    // would overwrite their group ratios.
    let family: String = arg("family", "joint".to_string());
    let hmax: f64 = arg("hmax", 0.15);
    let mut v = match family.as_str() {
        "grouped" => fit_variables_grouped(hmax),
        "joint" => fit_variables_joint(hmax),
        _ => fit_variables(),
    };
    if arg("claims", 0.0) > 0.0 {
        v.extend(fit_variables_load());
    }
    for f in v.iter_mut() {
        match f.name {
            "contactStiffness" => f.lo = arg("kmin", if family == "symmetric" { 1e8 } else { 1e7 }),
            "phiR" => f.lo = arg("phimin", f.lo),
            _ => {}
        }
        // --relaxed: bounds of a large battery (heavier rollers and balancers, stronger cable,
        // lighter beam section).
        if flag("relaxed") {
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
}

fn z_of(vars: &[FitVariable], p: &Params) -> DVector<f64> {
    DVector::from_iterator(vars.len(), vars.iter().map(|v| to_z(v, (v.get)(p))))
}

/// LM from `z_start` with weights `w`; returns the fitted set.
fn run(base: &Params, z_start: DVector<f64>, w: JointWeights) -> Params {
    let fit = Fit { vars: vars(), base: base.clone(), z: z_start.clone(), z0: z_start, prior: arg("prior", 1e-3), w };
    let (fit, _) = LevenbergMarquardt::new().with_patience(arg("patience", 300)).minimize(fit);
    fit.params_of(&fit.z)
}

/// One line with both residuals: Table 1 max |rel|, σ2, worst Γ factor and Γ ratios.
fn summary(p: &Params) -> (f64, f64, String) {
    let (Ok(t1), Ok(t2)) = (table1_report(p), table2_report(p)) else { return (f64::INFINITY, f64::INFINITY, "invalid".into()) };
    let ratios: Vec<String> = t2.ratio.iter().map(|r| format!("{r:+.2}")).collect();
    let line = format!(
        "Table 1 max|rel| {:.2e}, sigma2 {:+.4}, L/tc {:.0} m/s, pitch {:.2} m | Gamma/paper {} (worst x{:.2}), split signs {:?}, Fig. 5 signs {:?} | phiR {:.3}, K {:.2e}",
        t1.max_rel_error, t1.sigma2, t1.velocity_scale, t1.min_roller_pitch, ratios.join(" "), t2.worst_factor, t2.split_signs_ok, t2.fig5_signs_ok, p.phi_r, p.contact_stiffness[0]
    );
    let claims = roller_battery::claims::paper_claims(p, false).map(|c| c.iter().map(|c| format!("{}{}", c.id, if c.holds { "+" } else { "-" })).collect::<Vec<_>>().join(" ")).unwrap_or_default();
    (t1.max_rel_error, t2.worst_factor, format!("{line} | claims {claims}"))
}

fn main() {
    let t0 = std::time::Instant::now();
    let out: String = arg("out", String::new());
    let save = |p: &Params, tag: &str| {
        if !out.is_empty() {
            let f = if tag.is_empty() { out.clone() } else { format!("{out}_{tag}.json") };
            std::fs::write(&f, serde_json::to_string_pretty(p).unwrap()).expect("write --out");
        }
    };
    let seed0: u64 = arg("seed", 0);
    let mut seed: u64 = 0x2021_9486 ^ seed0.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    // Deterministic pseudo-random numbers in [−1, 1) (fixed LCG): reruns give the same answer.
    let mut rnd = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let start_file: String = arg("start", String::new());
    let base: Params = if start_file.is_empty() {
        Params::default()
    } else {
        serde_json::from_str(&std::fs::read_to_string(&start_file).expect("read --start")).expect("--start is a Params JSON")
    };
    let w1: f64 = arg("w1", 10.0);
    let w2: f64 = arg("w2", if flag("joint") || flag("polish") || flag("hop") { 1.0 } else { 0.0 });
    let joint = |table1: f64, table2: f64| JointWeights { table1, table1_band: arg("band1", 0.0), table2, table2_band: arg("band2", 0.0), signs: arg("signs", 0.3) };
    let starts: usize = arg("starts", 12);
    let n = vars().len();
    let mut results: Vec<(f64, f64, Params)> = Vec::new();
    if flag("polish") {
        let mut p = base.clone();
        for t in [3.0, 10.0, 30.0, 100.0, 300.0] {
            p = run(&p, z_of(&vars(), &p), joint(t, w2));
            let (a, b, line) = summary(&p);
            println!("polish w1={t}: {line}");
            save(&p, &format!("w1_{t}"));
            results.push((a, b, p.clone()));
        }
    } else if flag("hop") {
        let z0 = z_of(&vars(), &base);
        let amp: f64 = arg("amp", 0.5);
        for s in 0..starts {
            let zs = if s == 0 { z0.clone() } else { DVector::from_iterator(n, (0..n).map(|i| z0[i] + amp * rnd())) };
            let p = run(&base, zs, joint(w1, w2));
            let (a, b, line) = summary(&p);
            println!("hop {s:2}: {line}");
            save(&p, &format!("hop{seed0}_{s}"));
            results.push((a, b, p));
        }
    } else {
        for s in 0..starts {
            let zs = if s == 0 { z_of(&vars(), &base) } else { DVector::from_iterator(n, (0..n).map(|_| 1.5 * rnd())) };
            // Table 1 first (SPEC §3: reachable essentially exactly), ...
            let mut p = run(&base, zs, joint(1.0, 0.0));
            if w2 > 0.0 {
                // ... then Table 2 by continuation in its weight, so that the path starts on
                // (near) the Table 1 manifold.
                for f in [0.1, 0.3, 1.0] {
                    p = run(&p, z_of(&vars(), &p), joint(w1, f * w2));
                }
            }
            let (a, b, line) = summary(&p);
            println!("start {s:2}: {line}");
            if flag("joint") {
                save(&p, &format!("start{seed0}_{s}"));
            }
            results.push((a, b, p));
        }
    }
    // Table 1 has priority: among the sets within 2 % on every ω (the bar) the smallest
    // worst Γ factor wins; without Table 2 in the fit, the smallest Table 1 residual.
    results.sort_by(|x, y| {
        let key = |r: &(f64, f64, Params)| if w2 > 0.0 && r.0 <= 0.02 { (0.0, r.1) } else { (1.0, r.0) };
        key(x).partial_cmp(&key(y)).unwrap()
    });
    let p = results.first().expect("at least one start").2.clone();
    println!("calibration time {:.1} s", t0.elapsed().as_secs_f64());
    if !(flag("joint") || flag("polish") || flag("hop")) {
        save(&p, "");
    }
    println!("\nbest set, fitted variables:");
    for v in &vars() {
        let x = (v.get)(&p);
        let at_bound = (x - v.lo).abs() < 1e-3 * (v.hi - v.lo) || (v.hi - x).abs() < 1e-3 * (v.hi - v.lo);
        println!("  {:18} = {:<14.8e} {:6} bounds [{:e}, {:e}]{}", v.name, x, v.unit, v.lo, v.hi, if at_bound { "  (at bound)" } else { "" });
    }
    let r = table1_report(&p).unwrap();
    println!("\nTable 1 residuals:");
    for s in 0..8 {
        println!("  omega{} = {:.6}  paper {:.3}  rel {:+.3e}", s + 1, r.omega[s], TABLE1[s], r.rel_error[s]);
    }
    println!(
        "  max |rel| = {:.3e}; sigma2 = {:.5}; mode1 skew {}; mode2 lowest symmetric {}; L/tc = {:.2} m/s; roller pitch >= {:.3} m",
        r.max_rel_error, r.sigma2, r.mode1_skew, r.mode2_lowest_symmetric, r.velocity_scale, r.min_roller_pitch
    );
    let t2 = table2_report(&p).unwrap();
    println!("\nTable 2 (one-mode Gamma, eq. 27), Fig. 5 signs, full-basis Gamma:");
    for k in 0..4 {
        let (g, c) = (&t2.gamma[k], &t2.coeffs[k]);
        println!(
            "  Gamma{} all {:+.3e} (paper {:+.3e}, ratio {:+.3}); inertia {:+.3e} velocity {:+.3e} stiffness {:+.3e}; full basis {:+.3e}",
            k + 1, g.all, TABLE2_ALL[k], t2.ratio[k], g.inertia, g.velocity, g.stiffness, t2.gamma_full[k]
        );
        println!("     ci2 {:+.3e} cd2 {:+.3e} ck2 {:+.3e} ci3 {:+.3e} cd3 {:+.3e} ck3 {:+.3e}", c.ci2, c.cd2, c.ck2, c.ci3, c.cd3, c.ck3);
    }
    println!("  worst factor x{:.3}; split signs {:?}; Fig. 5 signs {:?}", t2.worst_factor, t2.split_signs_ok, t2.fig5_signs_ok);
    println!("\nRust literal:\n{:#?}", p);
}
