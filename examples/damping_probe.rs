//! Modal damping ratios of unit per-DOF damping groups (helper for choosing defaults).
use roller_battery::api::modal;
use roller_battery::model::Params;
fn main() {
    let base = Params::default();
    let groups: [(&str, fn(&mut Params, f64)); 5] = [
        ("thetaA", |p, v| p.damping.theta_a = [v; 4]),
        ("thetaB", |p, v| p.damping.theta_b = [v; 2]),
        ("thetaC", |p, v| p.damping.theta_c = v),
        ("cable", |p, v| p.damping.cable = v),
        ("beam", |p, v| p.damping.beam = v),
    ];
    for (name, f) in groups {
        let mut p = base.clone();
        f(&mut p, 1000.0);
        let m = modal(&p).unwrap();
        println!("{name:7} = 1000: zeta1..8 = {:?}", m.damping_ratio[..8].iter().map(|z| format!("{z:.2e}")).collect::<Vec<_>>());
    }
    let m = modal(&base).unwrap();
    println!("modal force per unit lambda: {:?}", m.modal_force[..8].iter().map(|z| format!("{z:+.3e}")).collect::<Vec<_>>());
}
