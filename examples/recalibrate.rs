//! Recalibration of the load model and the damping against the paper's figures (issue 14).
//!
//! The geometry, masses and stiffnesses stay those of the joint fit of Table 1 and Table 2
//! (`case_study_joint_fit`): L_per and the damping change neither (they enter only the load
//! and C), so Table 1, Table 2 and the Fig. 5 signs are the joint fit's. Unknowns:
//! - L_per within ±`--band` (default 5 %) of the paper's 0.02346 L_hb (its data 2.8e−2 and
//!   7.5 are given to two digits), scanned on a fine grid (the phases 2π s_i/L_per turn by 2π
//!   per L_per of position, so |f_m| oscillates fast in L_per: a grid, not a gradient method);
//! - a damping scale ξ on every Rayleigh coefficient d_l (C → ξC), within the modal damping
//!   ratios ζ1..ζ4 ∈ [0.2 %, 2 %] (steel structures with rubber-lined rollers).
//! Stage 1 (closed forms, every grid point): the Fig. 6 multistability margin of eq. (33) at
//! Ω = 0.3623 and ln(λ*/8.27e−3) of Fig. 11c (saturation, σ1 = σ2 = 0), with the modal forces
//! |f_m| = |Σ_i c_mi e^{−iφ_i}|. Stage 2 (the best `--keep` of stage 1 by the smaller margin, and
//! by a score that also rewards small forces on modes 2–4): every claim of `src/api/claims/evaluate.rs`.
//! `cargo run --release --example recalibrate -- [--band=0.05] [--n=4000] [--keep=40] [--exact]`
use roller_battery::claims::{multistability_margin, paper_claims, LAMBDA_PAPER, OMEGA_MULTISTABLE};
use roller_battery::modal::modal_analysis;
use roller_battery::model::case_study::case_study_joint_fit;
use roller_battery::model::load::{paper_l_per, roller_contributions};
use roller_battery::model::{Linear, Params, System};
use roller_battery::operators::Operators;
use roller_battery::perturbation::full_basis_gamma;
use roller_battery::perturbation::primary::Modulation;
use roller_battery::perturbation::two_to_one::{Excited, PairData, TwoToOne};
use std::f64::consts::PI;

fn arg(name: &str, d: f64) -> f64 {
    std::env::args().find_map(|a| a.strip_prefix(&format!("--{name}=")).and_then(|s| s.parse().ok())).unwrap_or(d)
}

fn scaled(p: &Params, l_per: f64, xi: f64) -> Params {
    let mut q = p.clone();
    q.l_per = l_per;
    let d = &mut q.damping;
    d.theta_a.iter_mut().for_each(|v| *v *= xi);
    d.theta_b.iter_mut().for_each(|v| *v *= xi);
    d.theta_c *= xi;
    d.cable *= xi;
    d.beam *= xi;
    q
}

fn main() {
    let base = case_study_joint_fit();
    let sys = System::new(&base).unwrap();
    let lin = Linear::new(&sys);
    let md = modal_analysis(&sys, &lin).unwrap();
    let ops = Operators::new(&sys);
    let all: Vec<usize> = (0..sys.n).collect();
    let w1 = md.omega[0];
    let g1 = full_basis_gamma(&ops, &md.omega, &md.shapes, 0, &all).gamma;
    let cm: Vec<f64> = (0..4).map(|k| (md.shape(k).transpose() * &lin.c * md.shape(k))[(0, 0)]).collect();
    let zeta: Vec<f64> = (0..4).map(|k| cm[k] / (2.0 * md.omega[k])).collect();
    let c: Vec<[f64; 8]> = (0..4).map(|k| roller_contributions(&sys, &md.shape(k))).collect();
    let pair0 = PairData::new(&ops, &md.omega, &md.shapes, &lin.c, &lin.f0, 0, 2, 0.0);
    let s = base.contact_abscissae();
    let lp0 = paper_l_per(base.beam_length);
    let band = arg("band", 0.05);
    let n = arg("n", 4000.0) as usize;
    let keep = arg("keep", 40.0) as usize;
    // ξ grid: ζ1..ζ4 within [0.2 %, 2 %]
    let zmin = zeta.iter().cloned().fold(f64::INFINITY, f64::min);
    let zmax = zeta.iter().cloned().fold(0.0, f64::max);
    let (xlo, xhi) = (0.002 / zmin, 0.02 / zmax);
    println!("joint fit: ω1 {w1:.5}, Γ1 {g1:.4e}, ζ1..4 {:?}, ξ range for ζ in [0.2, 2] %: [{xlo:.3}, {xhi:.3}]", zeta);
    let nx = 40;
    let mut rows = Vec::new();
    for j in 0..n {
        let lp = lp0 * (1.0 - band + 2.0 * band * j as f64 / (n - 1) as f64);
        let ph: Vec<f64> = s.iter().map(|x| 2.0 * PI * x / lp).collect();
        let f: Vec<f64> = (0..4)
            .map(|k| {
                let (re, im) = (0..8).fold((0.0, 0.0), |(a, b), i| (a + c[k][i] * ph[i].cos(), b - c[k][i] * ph[i].sin()));
                re.hypot(im)
            })
            .collect();
        for i in 0..nx {
            let xi = xlo * (xhi / xlo).powf(i as f64 / (nx - 1) as f64);
            let m6 = multistability_margin(&Modulation { omega: w1, gamma: g1, damping: xi * cm[0], force: LAMBDA_PAPER * f[0] }, OMEGA_MULTISTABLE - w1);
            let mut pair = pair0;
            pair.force_m = f[0];
            pair.force_n = f[2];
            let ls = TwoToOne { pair, excited: Excited::N, lambda: 1.0, sigma1: 0.0, xi }.saturation().map_or(0.0, |s| s.lambda_star);
            let m11 = (ls / LAMBDA_PAPER).ln();
            rows.push((lp, xi, f.clone(), m6, m11, ls));
        }
    }
    let ok = rows.iter().filter(|r| r.3 >= 0.0 && r.4 >= 0.0).count();
    println!("stage 1: {} grid points, {ok} with Fig. 6 and Fig. 11c both holding", rows.len());
    // Pareto front of (m6, m11): for bins of m11, the best m6
    println!("Pareto front (stage 1): best Fig. 6 margin per Fig. 11c margin ln(λ*/8.27e−3)");
    for b in 0..12 {
        let lo = -3.0 + 0.5 * b as f64;
        if let Some(r) = rows.iter().filter(|r| r.4 >= lo).max_by(|a, b| a.3.partial_cmp(&b.3).unwrap()) {
            println!("  λ*/8.27e−3 ≥ {:7.3}: fig6 margin {:+.3} at L_per {:.5} m, ξ {:.3} (|f1..4| {:.3e} {:.3e} {:.3e} {:.3e})", lo.exp(), r.3, r.0, r.1, r.2[0], r.2[1], r.2[2], r.2[3]);
        }
    }
    // stage 2 candidates: best by min(m6, m11 − ln 1.5), and by the same with modes 2–4 small
    let score = |r: &(f64, f64, Vec<f64>, f64, f64, f64)| r.3.min(r.4 - 1.5f64.ln());
    let score2 = |r: &(f64, f64, Vec<f64>, f64, f64, f64)| score(r).min(0.0) - 0.05 * ((r.2[1] + r.2[2] + r.2[3]) / r.2[0]);
    let mut cands: Vec<&(f64, f64, Vec<f64>, f64, f64, f64)> = Vec::new();
    for (h, sc) in [&score as &dyn Fn(&_) -> f64, &score2].into_iter().enumerate() {
        let mut v: Vec<&_> = rows.iter().collect();
        v.sort_by(|a, b| sc(b).partial_cmp(&sc(a)).unwrap());
        for r in v.into_iter() {
            if cands.len() >= keep * (h + 1) / 2 {
                break;
            }
            // one per L_per value
            if !cands.iter().any(|c| (c.0 - r.0).abs() < 1e-12) {
                cands.push(r);
            }
        }
    }
    let exact = std::env::args().any(|a| a == "--exact");
    println!("stage 2: {} candidates", cands.len());
    let mut best: Option<(usize, f64, Params)> = None;
    for r in cands {
        let q = scaled(&base, r.0, r.1);
        let cl = match paper_claims(&q, exact) {
            Ok(c) => c,
            Err(e) => {
                println!("  L_per {:.6}: {e}", r.0);
                continue;
            }
        };
        let holds = cl.iter().filter(|c| c.holds).count();
        // the figure claims' smallest margin (Fig. 11c against its margin ln 1.5)
        let minm = cl
            .iter()
            .filter(|c| matches!(c.id, "fig6" | "fig9b" | "fig11b" | "fig11c" | "fig12b"))
            .map(|c| if c.id == "fig11c" { c.margin - 1.5f64.ln() } else { c.margin })
            .fold(f64::INFINITY, f64::min);
        let summary: Vec<String> = cl.iter().map(|c| format!("{}{}{:+.2}", c.id, if c.holds { "✓" } else { "✗" }, c.margin)).collect();
        println!("  L_per {:.6} m ξ {:.3}: |f1..4| {:.3e} {:.3e} {:.3e} {:.3e}; {holds}/{}: {}", r.0, r.1, r.2[0], r.2[1], r.2[2], r.2[3], cl.len(), summary.join(" "));
        if best.as_ref().is_none_or(|b| (holds, minm) > (b.0, b.1)) {
            best = Some((holds, minm, q));
        }
    }
    if let Some((h, m, q)) = best {
        println!("best: {h} claims hold, smallest figure margin {m:+.3}: lPer = {:?}, damping = {:?}", q.l_per, q.damping);
        if let Some(f) = std::env::args().find_map(|a| a.strip_prefix("--out=").map(String::from)) {
            std::fs::write(&f, serde_json::to_string_pretty(&q).unwrap()).unwrap();
            println!("written to {f}");
        }
    }
}
