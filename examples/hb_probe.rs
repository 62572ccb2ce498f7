//! Probe: monodromy convergence and direct integration next to an HB point (development).
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel, HbModel};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::harmonic::stability::MonodromyOptions;
use roller_battery::integrator::generalized_alpha::{GenAlpha, GenAlphaOptions};
use roller_battery::model::{Linear, Params, System};

fn main() {
    let idx: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(70);
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let h = 7;
    let hb = Hb::new(&model, h, 4 * h + 4, 1);
    let lambda = 8.27e-3;
    let o = BranchOptions { free: Free::Omega { lambda }, range: [0.30, 0.40], from_max: false, h_max: 0.1, max_steps: 2000, stability: StabilityMethod::Off, detect_pd: false, max_amplitude: 1.5, tol: 1e-6, stop_at_pd: false };
    let _ = 0;
    let br = continue_branch(&hb, &o, Start::Rest, &mut |_| true).unwrap();
    let pt = &br.points[idx];
    let w = pt.big_omega;
    println!("point {idx}: Omega {w:.6}");
    let e = hb.eval(&pt.z, w, lambda, Want::default()).unwrap();
    for steps in [32, 64, 128, 256, 512] {
        let orb = roller_battery::harmonic::stability::OrbitView { h, q: &pt.z, u: &e.u, big_omega: w, lambda, nu: 1 };
        let mu = roller_battery::harmonic::stability::eigenvalues(&roller_battery::harmonic::stability::monodromy(&model, &orb, &MonodromyOptions { steps, rho_inf: 0.8, ..Default::default() }).unwrap()).unwrap();
        let mut mm: Vec<_> = mu.iter().filter(|m| m.im >= 0.0).collect();
        mm.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
        let s: Vec<String> = mm.iter().take(4).map(|m| format!("{:.5}{:+.5}i |{:.5}|", m.re, m.im, m.norm())).collect();
        println!("steps {steps:4}: {}", s.join("  "));
    }
    {
        use roller_battery::harmonic::stability::{eigenvalues, monodromy, OrbitView};
        let orb = OrbitView { h, q: &pt.z, u: &e.u, big_omega: w, lambda, nu: 1 };
        let phi = |s: usize| monodromy(&model, &orb, &MonodromyOptions { steps: s, rho_inf: 0.8, ..Default::default() }).unwrap();
        for (a, b) in [(16usize, 32usize), (24, 48), (32, 64), (64, 128)] {
            let r = (phi(b) * 4.0 - phi(a)) / 3.0;
            let mu = eigenvalues(&r).unwrap();
            let mut mm: Vec<_> = mu.iter().filter(|m| m.im >= 0.0).collect();
            mm.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
            let s: Vec<String> = mm.iter().take(4).map(|m| format!("{:.5}{:+.5}i |{:.5}|", m.re, m.im, m.norm())).collect();
            println!("richardson {a}/{b}: {}", s.join("  "));
        }
        if std::env::var("NOINT").is_ok() { return; }
    }
    // full state at t = 0 and its rate
    let y = hb.y_coefficients(&e, lambda);
    let nq = model.nq();
    let ny = sys.n - nq;
    let nh = hb.basis.nh();
    let mut x0 = vec![0.0; sys.n];
    let mut v0 = vec![0.0; sys.n];
    for d in 0..sys.n {
        let (c, m, off) = if d < nq { (&pt.z, nq, d) } else { (&y, ny, d - nq) };
        x0[d] = c[off];
        for k in 1..=h {
            x0[d] += c[(2 * k - 1) * m + off];
            v0[d] += k as f64 * w * c[2 * k * m + off];
        }
        let _ = nh;
    }
    let spp: usize = std::env::var("SPP").ok().and_then(|s| s.parse().ok()).unwrap_or(256);
    let periods: usize = std::env::var("PERIODS").ok().and_then(|s| s.parse().ok()).unwrap_or(400);
    let eps: f64 = std::env::var("EPS").ok().and_then(|s| s.parse().ok()).unwrap_or(1e-4);
    let per = 2.0 * std::f64::consts::PI / w;
    let go = GenAlphaOptions { rho_inf: 0.8, h: per / spp as f64, tol: 1e-10, atol: 1e-14, max_iter: 30, refresh_after: 5 };
    for (label, pert) in [("unperturbed", 0.0), ("perturbed", eps)] {
        let mut ig = GenAlpha::new(&sys, &lin, go, lambda, w);
        let mut x = x0.clone();
        x[6] += pert; // θC
        ig.set_state(0.0, &x, &v0).unwrap();
        let mut out = String::new();
        for per_i in 0..periods {
            for _ in 0..spp {
                ig.step().unwrap();
            }
            if per_i % 25 == 24 {
                let dev: f64 = (0..sys.n).map(|i| (ig.x[i] - x0[i]).abs()).fold(0.0, f64::max);
                out.push_str(&format!(" {:.2e}", dev));
            }
        }
        println!("{label}: |x(nT) − x*(0)|∞ every 25 periods:{out}");
    }
}
