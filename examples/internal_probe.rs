//! 2:1 internal resonance (paper §5.2) on the default case study: coefficients, every preset's
//! branches and special points, and the timing of each preset.
//! `cargo run --release --example internal_probe [preset-id]`
use roller_battery::api::{internal_resonance, internal_resonance_presets};
use roller_battery::model::Params;
use std::time::Instant;
fn main() {
    let only = std::env::args().nth(1);
    let p = Params::default();
    for pr in internal_resonance_presets() {
        if only.as_deref().map_or(false, |o| o != pr.id) {
            continue;
        }
        let t = Instant::now();
        let r = internal_resonance(&p, &pr.options);
        let dt = t.elapsed().as_secs_f64() * 1e3;
        println!("== {} ({:.1} ms): {}", pr.id, dt, pr.title);
        let r = match r {
            Ok(r) => r,
            Err(e) => {
                println!("   error: {e}");
                continue;
            }
        };
        println!("   damping {:?} force/λ {:?} σ2 {} (model {:.5})", r.damping, r.force_per_lambda, r.sigma2, r.sigma2_model);
        if pr.id == "fig9" {
            let b = &r.branches[0];
            if let Some(i) = b.param.iter().position(|&l| l >= 8.27e-3) {
                println!("   at lambda {:.4e}: am {:.4e} an {:.4e} am/an {:.2}", b.param[i], b.am[i], b.an[i], b.am[i] / b.an[i]);
            }
        }
        if pr.id == "fig8a" {
            println!("   coefficients {:?}", r.coefficients);
        }
        if let Some(s) = &r.saturation {
            println!("   saturation {:?}", s);
        }
        for b in &r.branches {
            let amax = b.am.iter().cloned().fold(0.0, f64::max);
            let anmax = b.an.iter().cloned().fold(0.0, f64::max);
            let nst = b.stable.iter().filter(|s| **s).count();
            println!("   branch {} {:?} parent {:?}: {} pts ({} stable), param [{:.4e}, {:.4e}], max am {:.4e} an {:.4e}, stop {:?}, steps {} rej {} maxres {:.1e}",
                b.index, b.kind, b.parent, b.param.len(), nst, b.param[0], b.param[b.param.len() - 1], amax, anmax, b.stop, b.steps, b.rejected, b.max_residual);
        }
        for s in &r.special_points {
            println!("   {} {:?} {:?} br {} idx {} param {:.6e} Ω {:.5} am {:.4e} an {:.4e} res {:.1e}", s.label, s.paper_label, s.kind, s.branch, s.index, s.param, s.big_omega, s.am, s.an, s.residual);
        }
    }
}
