//! Exact FRC of mode 1 by harmonic balance (development probe).
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::MonodromyOptions;
use roller_battery::modal::eigen::modal_analysis;
use roller_battery::model::{Linear, Params, System};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let h: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(7);
    let steps: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(64);
    let hmax: f64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(0.05);
    let lambda: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(8.27e-3);
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let modal = modal_analysis(&sys, &lin).unwrap();
    let psi = modal.shape(0);
    let mpsi = &lin.m * &psi;
    let load = if std::env::var("MODE_LOAD").is_ok() { BatteryLoad::single_mode(&lin, &psi) } else { BatteryLoad::rollers_in_phase() };
    let model = BatteryModel::new(&sys, &lin, load);
    let hb = Hb::new(&model, h, 4 * h + 4, 1);
    let stab = if steps == 0 { StabilityMethod::Off } else { StabilityMethod::Monodromy(MonodromyOptions { steps, rho_inf: 0.8, ..Default::default() }) };
    let o = BranchOptions { free: Free::Omega { lambda }, range: [0.30, 0.40], from_max: false, h_max: hmax, max_steps: 2000, stability: stab, detect_pd: true, max_amplitude: 1.5, tol: 1e-6, stop_at_pd: false };
    let t0 = std::time::Instant::now();
    let br = continue_branch(&hb, &o, Start::Rest, &mut |_| true).unwrap();
    let el = t0.elapsed().as_secs_f64();
    let nq = 7;
    for (i, pt) in br.points.iter().enumerate() {
        let e = hb.eval(&pt.z, pt.big_omega, pt.lambda, Want::default()).unwrap();
        let y = hb.y_coefficients(&e, pt.lambda);
        let ny = sys.n - nq;
        let mut a = 0.0;
        let mut b = 0.0;
        for d in 0..sys.n {
            let (ca, cb) = if d < nq { (pt.z[nq + d], pt.z[2 * nq + d]) } else { (y[ny + d - nq], y[2 * ny + d - nq]) };
            a += mpsi[d] * ca;
            b += mpsi[d] * cb;
        }
        let amp = (a * a + b * b).sqrt();
        let maxmu = pt.multipliers.iter().map(|m| m.norm()).fold(0.0, f64::max);
        let sp = br.special.iter().find(|s| s.index == i).map(|s| format!("{:?}", s.kind)).unwrap_or_default();
        if std::env::var("MULT").is_ok() {
            let mut mm: Vec<_> = pt.multipliers.iter().filter(|m| m.im >= 0.0).collect();
            mm.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
            let s: Vec<String> = mm.iter().take(6).map(|m| format!("{:.4}{:+.4}i", m.re, m.im)).collect();
            println!("     mult {}", s.join(" "));
        }
        if std::env::var("QUIET").is_err() || !sp.is_empty() {
            println!("{i:4} Omega {:.5} a1 {:.5} stable {:?} max|rho| {:.6} it {} {sp}", pt.big_omega, amp, pt.stable, maxmu, pt.iterations);
        }
    }
    println!("points {} steps {} rejected {} jacobians {} stop {:?} time {:.3} s", br.points.len(), br.steps, br.rejected, br.jacobians, br.stop, el);
}
