//! Sensitivity to the rope-profile amplitude δ (issue 25): no published δ exists for the
//! paper's rope, so instead of a value this prints, over the service speeds, what one
//! millimetre of δ does to the paper's battery in the linear range (below lift-off, where the
//! response is exactly linear in δ): the harmonic force pair K_i f_c δ per roller, the largest
//! dynamic roller force per mm, and the δ at which the first roller would lift off
//! (`δ_lift = min_i N_i,static / (K_i f_c |Δ̂_i + δ̂ e^{−iφ_i}| per unit δ)`).
//!
//! The linear response to the profile is `(K − Ω²M + iΩC)⁻¹ Σ_i K_i δ̂ e^{−iφ_i} (e_ci − b_i)`
//! (tests/excitation.rs checks it against the harmonic balance), with the travelling-wave phases
//! of L_per = 0.02346 L_hb (the paper's data) and Ω = 2π V t_c / L_per.
//!
//! `cargo run --release --example profile_sensitivity [vmax_kmh] [points]`

use nalgebra::DVector;
use roller_battery::model::load::paper_l_per;
use roller_battery::model::{Linear, Params, System};

fn main() {
    let args: Vec<f64> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let vmax = args.first().copied().unwrap_or(30.0);
    let points = args.get(1).copied().unwrap_or(16.0) as usize;
    let mut p = Params::default();
    p.l_per = paper_l_per(p.beam_length);
    let mut sys = System::new(&p).unwrap();
    sys.set_profile_excitation();
    let lin = Linear::new(&sys);
    let n = sys.n;
    let fc = sys.scales.force;
    let xs = p.contact_abscissae();
    let ns = p.static_loads.per_roller_loads(p.cable_tension, &xs);
    let ph = sys.phases.unwrap();
    let cols = sys.roller_columns_at_rest();
    println!("force pair per mm of δ: K_i f_c δ = {:.0} kN (K_i = {:.3e} N/m); static loads N_i,static = {:.2} … {:.2} kN",
        p.contact_stiffness[0] * 1e-3 * 1e-3, p.contact_stiffness[0],
        ns.iter().cloned().fold(f64::INFINITY, f64::min) * 1e-3, ns.iter().cloned().fold(0.0, f64::max) * 1e-3);
    // per unit δ̂ (δ = L_hb δ̂): load G = Σ K_i e^{−iφ_i} (e_ci − b_i)
    let (mut gr, mut gi) = (DVector::zeros(n), DVector::zeros(n));
    for i in 0..8 {
        let mut v = DVector::from_iterator(n, cols[i].iter().map(|b| -b));
        v[sys.contact_dof[i]] += 1.0;
        gr += &v * (sys.contact_k[i] * ph[i].cos());
        gi -= &v * (sys.contact_k[i] * ph[i].sin());
    }
    let l_per_nd = p.l_per / p.beam_length;
    let v_scale = p.beam_length / sys.scales.tc; // m/s per unit nondimensional speed
    println!("{:>8} {:>8} {:>9} {:>16} {:>12} {:>8}", "V km/h", "V m/s", "Ω", "max dyn. kN/mm", "δ_lift mm", "roller");
    for k in 1..=points {
        let v_kmh = vmax * k as f64 / points as f64;
        let v = v_kmh / 3.6 / v_scale;
        let w = 2.0 * std::f64::consts::PI * v / l_per_nd;
        let Some((xc0, xs0)) = lin.harmonic_response(w, &gr, &gi) else { continue };
        // Δ_i is linear only for small states: evaluate it at 1e−9 of the unit-δ̂ response
        let e = 1e-9;
        let (xc, xsn): (Vec<f64>, Vec<f64>) = (xc0.iter().map(|v| e * v).collect(), xs0.iter().map(|v| e * v).collect());
        let (dc, ds) = (sys.contact_deflections(&xc).map(|d| d / e), sys.contact_deflections(&xsn).map(|d| d / e));
        let (mut worst, mut lift, mut roller) = (0.0f64, f64::INFINITY, 0);
        for i in 0..8 {
            // dynamic force per unit δ̂ [N]; per mm: × 1e−3 / L_hb
            let amp = sys.contact_k[i] * fc * (dc[i] + ph[i].cos()).hypot(ds[i] + ph[i].sin());
            let per_mm = amp * 1e-3 / p.beam_length;
            worst = worst.max(per_mm);
            let dl = ns[i] / per_mm;
            if dl < lift {
                lift = dl;
                roller = i + 1;
            }
        }
        println!("{:>8.2} {:>8.2} {:>9.4} {:>16.1} {:>12.4} {:>8}", v_kmh, v_kmh / 3.6, w, worst * 1e-3, lift, format!("P{roller}"));
    }
}
