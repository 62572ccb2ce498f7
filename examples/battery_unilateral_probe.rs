//! Probe of the unilateral battery HB: the bilateral lower branch (natural stepping in Ω from
//! 0.30), its lift-off margin, and the unilateral solution from it.
//! `cargo run --release --example battery_unilateral_probe -- [lambda] [H] [N] [stops]`
use roller_battery::harmonic::battery_unilateral::UnilateralBatteryModel;
use roller_battery::harmonic::convergence::harmonic_amplitude;
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel, HbModel};
use roller_battery::harmonic::outputs::full_coefficients;
use roller_battery::harmonic::problem::solve_fixed;
use roller_battery::harmonic::residual::Hb;
use roller_battery::harmonic::unilateral::lift_off_margin;
use roller_battery::model::params::ContactLaw;
use roller_battery::model::{Linear, Params, System};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let lambda: f64 = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(8.27e-3);
    let h: usize = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(21);
    let n: usize = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(512);
    let stops = a.get(4).map(|s| s == "1").unwrap_or(false);
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let mut pu = p.clone();
    pu.contact = ContactLaw::Unilateral;
    if stops {
        pu.stops = roller_battery::model::params::Stops::on();
    }
    let sysu = System::new(&pu).unwrap();
    let linu = Linear::new(&sysu);
    println!("n {} nb {} ne {} preload {:?}", sys.n, sys.nb, sys.ne, sys.preload);
    let bm = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hbb = Hb::new(&bm, h, n, 1);
    let um = UnilateralBatteryModel::new(&sysu, &linu, BatteryLoad::rollers_in_phase());
    let ub = UnilateralBatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    println!("nq {} ny {} nu {} u_dof {:?}", um.nq(), um.linear().ny(), um.nu(), um.u_dof);
    let hbu = Hb::new(&um, h, n, 1);
    let hbub = Hb::new(&ub, h, n, 1);
    let mut z = vec![0.0; hbb.dim()];
    let mut zu: Option<Vec<f64>> = None;
    let mut w = 0.30;
    while w < 0.3805 {
        let t = std::time::Instant::now();
        let Some(s) = solve_fixed(&hbb, &z, w, lambda, 1e-11, 1e-12, 40) else { println!("Ω {w:.4}: bilateral fails"); break };
        z = s.z;
        let x = full_coefficients(&hbb, &z, w, lambda).unwrap();
        let zq = ub.q_from_full(&x);
        let m = lift_off_margin(&hbub, &zq, w, lambda).unwrap();
        let tb = t.elapsed().as_secs_f64();
        let amp = harmonic_amplitude(&z, 7, 1, 6);
        let t = std::time::Instant::now();
        let start = zu.clone().filter(|_| m.0 < 0.0).unwrap_or(zq.clone());
        let su = solve_fixed(&hbu, &start, w, lambda, 1e-11, 1e-12, 60);
        let tu = t.elapsed().as_secs_f64();
        match su {
            Some(su) => {
                let mu = lift_off_margin(&hbu, &su.z, w, lambda).unwrap();
                let au = harmonic_amplitude(&su.z, um.nq(), 1, 6);
                let maxang = (0..7).map(|i| harmonic_amplitude(&su.z, um.nq(), 1, i)).fold(0.0, f64::max);
                println!("Ω {w:.4}: bil a(θC) {amp:.4e} margin {:.4e} (roller {}) [{tb:.2}s] | unil a(θC) {au:.4e} margin {:.4e} (roller {}) max a1(θ) {maxang:.3e} it {} [{tu:.2}s]", m.0, m.1, mu.0, mu.1, su.iterations);
                zu = Some(su.z);
            }
            None => println!("Ω {w:.4}: bil a(θC) {amp:.4e} margin {:.4e} (roller {}) | unil fails [{tu:.2}s]", m.0, m.1),
        }
        w += 0.005;
    }
}
