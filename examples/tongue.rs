//! The exact period-doubling threshold near Ω ≈ 2ω1 ≈ ω3 against the asymptotic λ*
//! (`instabilityTongue`). `cargo run --release --example tongue -- [points=13] [refine=8]`
use roller_battery::api::{instability_tongue, TongueOptions};
use roller_battery::model::Params;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let points = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(13);
    let refine = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(8);
    let o: TongueOptions = serde_json::from_str(&format!("{{\"points\": {points}, \"refine\": {refine}}}")).unwrap();
    let t0 = std::time::Instant::now();
    let r = instability_tongue(&Params::default(), &o, &mut |d, t| {
        eprint!("\r{d}/{t}");
        true
    })
    .unwrap_or_else(|e| panic!("{}", e.message));
    eprintln!();
    println!("omega_m {:.5}, omega_n {:.5}, sigma2 {:+.5}", r.omega_m, r.omega_n, r.sigma2);
    for i in 0..r.big_omega.len() {
        println!("Omega {:.5}: exact lambda_PD {} (a_n {}), asymptotic lambda* {}", r.big_omega[i],
            r.lambda[i].map_or("none".into(), |l| format!("{l:.4e}")), r.amplitude_n[i].map_or("-".into(), |a| format!("{a:.4}")),
            r.lambda_star[i].map_or("none".into(), |l| format!("{l:.4e}")));
    }
    if let Some(t) = &r.tip {
        println!("exact tip: Omega {:.5}, lambda {:.4e}, a_n {:.4}", t.big_omega, t.lambda, t.amplitude_n);
    }
    let a = &r.asymptotic_tip;
    println!("asymptotic tip: Omega {:.5}, lambda* {:.4e}, a_n* {:.4}; ratio exact/asymptotic {:?}", a.big_omega, a.lambda, a.amplitude_n, r.ratio);
    println!("{} force-response continuations, {:.1} s", r.evaluations, t0.elapsed().as_secs_f64());
}
