//! Random parameter sets inside the documented ranges of `Params` (log-uniform magnitudes, a
//! valid roller order by construction): how many pass the modal analysis, and how the others
//! fail. `cargo run --release --example range_probe -- [samples=2000] [seed=1]`.
use roller_battery::api;
use roller_battery::model::params::ranges::*;
use roller_battery::model::Params;

pub struct Rng(pub u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
    fn log(&mut self, (lo, hi, _): (f64, f64, &str)) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.next()).exp()
    }
    fn lin(&mut self, (lo, hi, _): (f64, f64, &str)) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn zero_or(&mut self, r: (f64, f64, &str)) -> f64 {
        if self.next() < 0.2 { 0.0 } else { self.log(r) }
    }
}

pub fn sample(r: &mut Rng) -> Params {
    let mut p = Params::default();
    loop {
        for v in p.d_p.iter_mut() { *v = r.log(HALF_DISTANCE); }
        let g = |r: &mut Rng| r.log((1e-3, 5.0, "m"));
        // dA0 + dA1 > dP1 + dP2 (+ gap), dA2 + dA3 > dP5 + dP6
        let s0 = p.d_p[1] + p.d_p[2] + g(r);
        let s1 = p.d_p[5] + p.d_p[6] + g(r);
        let t0 = r.next() * 0.8 + 0.1;
        let t1 = r.next() * 0.8 + 0.1;
        p.d_a = [s0 * t0, s0 * (1.0 - t0), s1 * t1, s1 * (1.0 - t1)];
        let sb = p.d_a[1] + p.d_p[3] + p.d_a[2] + p.d_p[4] + g(r);
        let tb = r.next() * 0.8 + 0.1;
        p.d_b = [sb * tb, sb * (1.0 - tb)];
        if p.d_a.iter().chain(&p.d_b).all(|v| *v >= 1e-3 && *v <= 20.0) { break; }
    }
    for v in p.h_p.iter_mut().chain(p.h_a.iter_mut()).chain(p.h_b.iter_mut()) { *v = r.lin(DROP); }
    p.phi_r = r.lin(PHI_R);
    for v in p.m_p.iter_mut() { *v = r.log(ROLLER_MASS); }
    for v in p.m_a.iter_mut().chain(p.m_b.iter_mut()) { *v = r.zero_or(HINGE_MASS); }
    p.m_tb = r.zero_or(TIP_MASS);
    p.cable_tension = r.log(TENSION);
    p.cable_mass = r.log(CABLE_MASS);
    p.span_left = r.log(SPAN);
    p.span_right = r.log(SPAN);
    p.beam_ei = r.log(BEAM_EI);
    p.beam_mass = r.log(BEAM_MASS);
    p.beam_length = r.log(BEAM_LENGTH);
    for v in p.contact_stiffness.iter_mut() { *v = r.log(CONTACT_STIFFNESS); }
    p.ne = 9 + (r.next() * 60.0) as usize;
    p.nb = 1 + (r.next() * 10.0) as usize % 10;
    p
}

fn main() {
    if std::env::var("EXTREMES").is_ok() {
        extremes();
        return;
    }
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(2000);
    let mut r = Rng(args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1));
    let mut counts = std::collections::BTreeMap::<String, usize>::new();
    let mut worst_orth: f64 = 0.0;
    for _ in 0..n {
        let p = sample(&mut r);
        let key = match api::modal(&p) {
            Ok(m) => {
                assert!(m.omega.iter().all(|w| w.is_finite() && *w > 0.0));
                worst_orth = worst_orth.max(m.orthonormality_error);
                "ok".to_string()
            }
            Err(e) => {
                let rule = e.message.split(':').nth(1).unwrap_or("").trim().chars().take(60).collect::<String>();
                format!("{} | {}", e.field, rule)
            }
        };
        *counts.entry(key).or_default() += 1;
    }
    for (k, v) in &counts { println!("{v:6}  {k}"); }
    println!("worst orthonormality error of the OK sets: {worst_orth:e}");
}

/// Each scalar field alone at the ends of its range (the others at the defaults).
#[allow(dead_code)]
pub fn extremes() {
    use roller_battery::model::params::ranges;
    let cases: Vec<(&str, fn(&mut Params, f64), (f64, f64, &str))> = vec![
        ("dP", |p, v| p.d_p = [v; 8], ranges::HALF_DISTANCE),
        ("mP", |p, v| p.m_p = [v; 8], ranges::ROLLER_MASS),
        ("mA", |p, v| p.m_a = [v; 4], ranges::HINGE_MASS),
        ("mB", |p, v| p.m_b = [v; 2], ranges::HINGE_MASS),
        ("mTb", |p, v| p.m_tb = v, ranges::TIP_MASS),
        ("cableTension", |p, v| p.cable_tension = v, ranges::TENSION),
        ("cableMass", |p, v| p.cable_mass = v, ranges::CABLE_MASS),
        ("spanLeft", |p, v| p.span_left = v, ranges::SPAN),
        ("beamEi", |p, v| p.beam_ei = v, ranges::BEAM_EI),
        ("beamMass", |p, v| p.beam_mass = v, ranges::BEAM_MASS),
        ("beamLength", |p, v| p.beam_length = v, ranges::BEAM_LENGTH),
        ("contactStiffness", |p, v| p.contact_stiffness = [v; 8], ranges::CONTACT_STIFFNESS),
        ("contactStiffness[0]", |p, v| p.contact_stiffness[0] = v, ranges::CONTACT_STIFFNESS),
        ("damping.beam", |p, v| p.damping.beam = v, ranges::DAMPING),
    ];
    for (name, set, (lo, hi, _)) in cases {
        for v in [lo, hi] {
            let mut p = Params::default();
            set(&mut p, v);
            let r = api::modal(&p);
            println!("{name} = {v:e}: {}", match r { Ok(m) => format!("ok, omega1 {:.4e}", m.omega[0]), Err(e) => e.message.chars().take(200).collect() });
        }
    }
}
