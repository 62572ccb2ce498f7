//! How robust the recalibrated case's claims are to roller positions (issue 14): every contact
//! point's half distance dP[i] perturbed independently, uniformly within ±δ, and the figure
//! claims (Figs. 6, 9b, 11b, 11c, 12b) evaluated; prints the share of samples where all hold and
//! the range of |f1|, |f3|.
//! `cargo run --release --example claims_tolerance -- [samples]`
use roller_battery::claims::paper_claims;
use roller_battery::model::case_study::case_study_recalibrated;
use roller_battery::model::load::modal_force;
use roller_battery::model::{Linear, System};
use roller_battery::modal::modal_analysis;

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(40);
    let base = case_study_recalibrated();
    let mut seed = 0x1414u64;
    let mut rnd = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for delta in [1e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3] {
        let mut ok = 0;
        let (mut f1, mut f3) = ((f64::INFINITY, 0.0f64), (f64::INFINITY, 0.0f64));
        let mut per: std::collections::BTreeMap<&str, usize> = Default::default();
        for _ in 0..n {
            let mut p = base.clone();
            for d in p.d_p.iter_mut() {
                *d += delta * rnd();
            }
            let sys = System::new(&p).unwrap();
            let lin = Linear::new(&sys);
            let md = modal_analysis(&sys, &lin).unwrap();
            let a = modal_force(&lin, &md.shape(0)).modulus();
            let b = modal_force(&lin, &md.shape(2)).modulus();
            f1 = (f1.0.min(a), f1.1.max(a));
            f3 = (f3.0.min(b), f3.1.max(b));
            let c = paper_claims(&p, false).unwrap();
            let mut all = true;
            for c in c.iter().filter(|c| ["fig6", "fig9b", "fig11b", "fig11c", "fig12b"].contains(&c.id)) {
                if !c.holds {
                    all = false;
                    *per.entry(c.id).or_default() += 1;
                }
            }
            ok += all as usize;
        }
        println!("δ = ±{:.2} mm: all figure claims hold in {ok}/{n}; |f1| in [{:.3e}, {:.3e}], |f3| in [{:.3e}, {:.3e}]; failures per claim {:?}", delta * 1e3, f1.0, f1.1, f3.0, f3.1, per);
    }
}
