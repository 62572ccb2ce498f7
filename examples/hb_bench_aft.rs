//! The AFT transforms and the Jacobian's Fourier sums, dense (plain) against FFT, per part, on
//! the roller battery (n_q = 7, n_u = 9) and on the NLvib 2-DOF unilateral-spring sample, at
//! (H, N) = (7, 4H + 4), (21, 1024), (35, 1024) and a few more.
//! Also the whole NLvib FRC (H = 21 and 35, N = 1024) with either transform.
//! `cargo run --release --example hb_bench_aft [reps=20]`
use roller_battery::harmonic::basis::Transform;
use roller_battery::harmonic::branch::{continue_branch, BranchOptions, StabilityMethod, Start};
use roller_battery::harmonic::problem::Free;
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel, HbModel};
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::model::{Linear, Params, System};
use roller_battery::samples::UnilateralTwoDof;
use std::time::Instant;

fn time<F: FnMut()>(reps: usize, mut f: F) -> f64 {
    f();
    let t = Instant::now();
    for _ in 0..reps {
        f();
    }
    t.elapsed().as_secs_f64() * 1e6 / reps as f64
}

fn parts<M: HbModel>(model: &M, h: usize, n: usize, t: Transform, reps: usize, w: f64, l: f64) -> [f64; 5] {
    let hb = Hb::with_transform(model, h, n, 1, t);
    let nq = model.nq();
    let z: Vec<f64> = (0..hb.dim()).map(|i| 0.05 * ((i as f64 * 0.7).sin()) / (1.0 + (i / nq) as f64)).collect();
    let len = nq * nq;
    let vals: Vec<f64> = (0..n * len).map(|i| (i as f64 * 0.37).sin()).collect();
    let mut out = vec![0.0; n * nq];
    let mut coef = vec![0.0; hb.basis.nh() * nq];
    let synth = time(reps, || { for d in 0..3 { hb.basis.synth(&z, nq, d, &mut out); } });
    let analyze = time(reps, || hb.basis.analyze(&out, nq, &mut coef));
    let sums = time(reps, || { hb.basis.sums(&vals, len, 2 * h + 1); });
    let res = time(reps, || { hb.eval(&z, w, l, Want::default()).unwrap(); });
    let jac = time(reps, || { hb.eval(&z, w, l, Want { jac: true, d_omega: true, ..Default::default() }).unwrap(); });
    [synth, analyze, sums, res, jac]
}

fn table<M: HbModel>(name: &str, model: &M, cases: &[(usize, usize)], reps: usize, w: f64, l: f64) {
    println!("{name}: time per call [us], plain / FFT (ratio)");
    println!("{:>4} {:>5} | {:>22} | {:>22} | {:>22} | {:>24} | {:>24}", "H", "N", "synth q,q',q''", "analyze", "sums (nq² blocks)", "eval R", "eval R, dR/dQ, dR/dΩ");
    for &(h, n) in cases {
        let r = (reps * 64 / n.max(64)).max(3);
        let p = parts(model, h, n, Transform::Plain, r, w, l);
        let f = parts(model, h, n, Transform::Fft, r, w, l);
        let cell = |i: usize| format!("{:8.1} / {:7.1} ({:4.1})", p[i], f[i], p[i] / f[i]);
        println!("{h:>4} {n:>5} | {} | {} | {} | {} | {}", cell(0), cell(1), cell(2), cell(3), cell(4));
    }
}

/// The whole FRC of NLvib's example 03 (Ω from 0.8 down to 0.5, λ = 1, no stability): time and
/// points.
fn frc(h: usize, n: usize, t: Transform) -> (f64, usize) {
    let s2 = UnilateralTwoDof::nlvib();
    let hb = Hb::with_transform(&s2, h, n, 1, t);
    let o = BranchOptions { free: Free::Omega { lambda: 1.0 }, range: [0.5, 0.8], from_max: true, h_max: 0.05, max_steps: 3000, stability: StabilityMethod::Off, detect_pd: false, max_amplitude: 100.0, tol: 1e-10, stop_at_pd: false };
    let t0 = Instant::now();
    let b = continue_branch(&hb, &o, Start::Rest, &mut |_| true).expect("branch");
    (t0.elapsed().as_secs_f64(), b.points.len())
}

fn main() {
    let reps: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(20);
    for (h, n) in [(21, 1024), (35, 1024)] {
        let (tp, np) = frc(h, n, Transform::Plain);
        let (tf, nf) = frc(h, n, Transform::Fft);
        println!("NLvib 03 FRC, H {h}, N {n} (Ω 0.8 → 0.5, no stability): plain {tp:.3} s ({np} points), FFT {tf:.3} s ({nf} points), speed-up {:.1}", tp / tf);
    }
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let cases = [(7, 32), (7, 64), (7, 96), (7, 128), (15, 64), (15, 128), (21, 256), (21, 1024), (35, 1024)];
    table("unilateral 2-DOF (NLvib example 03)", &UnilateralTwoDof::nlvib(), &cases, reps, 0.65, 1.0);
    table("roller battery (n_q = 7, n_u = 9)", &model, &cases, reps, 0.362, 8.27e-3);
}
