//! Prints the default case study against the paper's Table 1.
//! `cargo run --release --example case_study [-- params.json]`
use roller_battery::api::modal;
use roller_battery::calibration::{table1_report, TABLE1};
use roller_battery::model::Params;

fn main() {
    // Optional argument: a parameter set as JSON (e.g. written by `calibrate --out=FILE`).
    let p: Params = match std::env::args().nth(1) {
        Some(f) => serde_json::from_str(&std::fs::read_to_string(f).expect("read params")).expect("Params JSON"),
        None => Params::default(),
    };
    let r = table1_report(&p).expect("defaults are valid");
    let m = modal(&p).unwrap();
    println!("t_c = {:.6e} s, L_hb/t_c = {:.2} m/s", m.tc, r.velocity_scale);
    println!(" s   omega     paper    rel.err    Hz      symmetry  (index)  zeta     psi'f0");
    for s in 0..8 {
        println!(
            "{:2} {:8.5} {:8.3} {:+9.2e} {:7.3}  {:14} {:+.3} {:.2e} {:+.3e}",
            s + 1, r.omega[s], TABLE1[s], r.rel_error[s], m.freq_hz[s], m.symmetry[s], m.symmetry_index[s],
            m.damping_ratio[s], m.modal_force[s]
        );
    }
    for s in 8..m.omega.len().min(14) {
        println!("{:2} {:8.5}                    {:7.3}  {:14} {:+.3}", s + 1, m.omega[s], m.freq_hz[s], m.symmetry[s], m.symmetry_index[s]);
    }
    let sys = roller_battery::model::System::new(&p).unwrap();
    let lin = roller_battery::model::Linear::new(&sys);
    let md = roller_battery::modal::modal_analysis(&sys, &lin).unwrap();
    let ops = roller_battery::operators::Operators::new(&sys);
    let all: Vec<usize> = (0..sys.n).collect();
    println!("mode  ci2        cd2        ck2        ci3        cd3        ck3     | G_all     G_inertia  G_velocity G_stiff  | G_full   (paper all)");
    let paper = [-8.58e-3, -6.19e-2, -1.08e-1, -8.46e-1];
    for m in 0..4 {
        let c = roller_battery::perturbation::one_mode_coefficients(&ops, &md.shape(m));
        let g = c.gamma(md.omega[m]);
        let f = roller_battery::perturbation::full_basis_gamma(&ops, &md.omega, &md.shapes, m, &all);
        println!("{:2} {:+.3e} {:+.3e} {:+.3e} {:+.3e} {:+.3e} {:+.3e} | {:+.3e} {:+.3e} {:+.3e} {:+.3e} | {:+.3e} ({:+.2e}) div {:.3} @{}",
            m + 1, c.ci2, c.cd2, c.ck2, c.ci3, c.cd3, c.ck3, g.all, g.inertia, g.velocity, g.stiffness, f.gamma, paper[m], f.min_divisor, f.min_divisor_mode);
    }
    println!("max |rel err| = {:.3e}, sigma2 = {:.5}, mode1 skew = {}, mode2 lowest symmetric = {}",
        r.max_rel_error, r.sigma2, r.mode1_skew, r.mode2_lowest_symmetric);
    // Convergence of the lowest eight frequencies: ne doubled, Nb 4 -> 6.
    let mut p2 = p.clone();
    p2.ne *= 2;
    let mut p3 = p.clone();
    p3.nb = 6;
    let f2 = table1_report(&p2).unwrap().omega;
    let f3 = table1_report(&p3).unwrap().omega;
    let d2: Vec<String> = (0..8).map(|s| format!("{:.3}%", 100.0 * (f2[s] - r.omega[s]).abs() / r.omega[s])).collect();
    let d3: Vec<String> = (0..8).map(|s| format!("{:.3}%", 100.0 * (f3[s] - r.omega[s]).abs() / r.omega[s])).collect();
    println!("ne {} -> {}: |d omega|/omega = {}", p.ne, p2.ne, d2.join(" "));
    println!("Nb 4 -> 6:  |d omega|/omega = {}", d3.join(" "));
}
