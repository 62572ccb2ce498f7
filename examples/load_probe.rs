//! The modal forces of the lowest modes under the in-phase and the travelling-wave roller loads
//! (issue 14): `cargo run --release --example load_probe -- [lPer_m] [tol_m]` (default: the
//! paper's L_per = 0.02346 L_hb, tolerance 2 mm), and |f1| over a scan of L_per.
use roller_battery::model::load::{modal_force, modal_force_range, paper_l_per, roller_contributions};
use roller_battery::model::{case_study::case_study, Linear, System};
use roller_battery::modal::eigen::modal_analysis;

fn main() {
    let args: Vec<f64> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let mut p = case_study();
    let lp = args.first().copied().unwrap_or(paper_l_per(p.beam_length));
    let tol = args.get(1).copied().unwrap_or(0.002);
    for l in [0.0, lp] {
        p.l_per = l;
        let sys = System::new(&p).unwrap();
        let lin = Linear::new(&sys);
        let m = modal_analysis(&sys, &lin).unwrap();
        println!("lPer = {l} m");
        for k in 0..4 {
            let psi = m.shape(k);
            let f = modal_force(&lin, &psi);
            let c = roller_contributions(&sys, &psi);
            let ph = sys.phases.unwrap_or([0.0; 8]);
            let r = if l > 0.0 { Some(modal_force_range(&c, &ph, l, tol)) } else { None };
            println!("  mode {}: f = {:+.4e} {:+.4e}i |f| = {:.4e} eff {:+.4e}  range ±{tol} m: {:?}", k + 1, f.re, f.im, f.modulus(), f.effective(), r);
        }
    }
    // scan
    let n = 41;
    for j in 0..n {
        let l = lp * (0.8 + 0.4 * j as f64 / (n - 1) as f64);
        p.l_per = l;
        let sys = System::new(&p).unwrap();
        let lin = Linear::new(&sys);
        let m = modal_analysis(&sys, &lin).unwrap();
        let f: Vec<String> = (0..4).map(|k| format!("{:.3e}", modal_force(&lin, &m.shape(k)).modulus())).collect();
        println!("L_per {:.5} m: |f1..f4| = {}", l, f.join(" "));
    }
}
