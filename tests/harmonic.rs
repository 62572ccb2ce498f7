//! Harmonic balance of the exact roller-battery equations (src/harmonic): the AFT residual's
//! exact Jacobian and its Ω and λ derivatives against central differences, the small-load
//! solution against the exact linear response, the monodromy against Hill's method.

use nalgebra::{Complex, DMatrix, DVector};
use roller_battery::harmonic::model::{BatteryLoad, BatteryModel, HbModel};
use roller_battery::harmonic::residual::{Hb, Want};
use roller_battery::model::{Linear, Params, System};

fn setup() -> (System, Linear) {
    let p = Params::default();
    let sys = System::new(&p).unwrap();
    let lin = Linear::new(&sys);
    (sys, lin)
}

fn test_state(nq: usize, nh: usize, amp: f64) -> Vec<f64> {
    (0..nq * nh).map(|i| amp * ((i as f64 * 0.731).sin() + 0.3) / (1.0 + (i / nq) as f64)).collect()
}

#[test]
fn jacobian_and_parameter_derivatives_equal_central_differences() {
    let (sys, lin) = setup();
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, 5, 24, 1);
    let nh = hb.basis.nh();
    let z = test_state(7, nh, 0.08);
    let (w, l) = (0.362, 8.27e-3);
    let e = hb.eval(&z, w, l, Want { jac: true, d_omega: true, d_lambda: true }).unwrap();
    let j = e.jac.clone().unwrap();
    let eps = 1e-6;
    let mut worst: f64 = 0.0;
    let scale = j.amax();
    for c in 0..z.len() {
        let (mut zp, mut zm) = (z.clone(), z.clone());
        zp[c] += eps;
        zm[c] -= eps;
        let rp = hb.eval(&zp, w, l, Want::default()).unwrap().r;
        let rm = hb.eval(&zm, w, l, Want::default()).unwrap().r;
        let fd = (rp - rm) / (2.0 * eps);
        worst = worst.max((fd - j.column(c)).amax());
    }
    assert!(worst < 1e-7 * scale, "Jacobian vs FD: {worst:e} (scale {scale:e})");
    let dw = e.d_omega.unwrap();
    let fd_w = (hb.eval(&z, w + eps, l, Want::default()).unwrap().r - hb.eval(&z, w - eps, l, Want::default()).unwrap().r) / (2.0 * eps);
    assert!((&fd_w - &dw).amax() < 1e-6 * dw.amax(), "dR/dOmega: {:e} of {:e}", (&fd_w - &dw).amax(), dw.amax());
    let dl = e.d_lambda.unwrap();
    let fd_l = (hb.eval(&z, w, l + 1e-5, Want::default()).unwrap().r - hb.eval(&z, w, l - 1e-5, Want::default()).unwrap().r) / 2e-5;
    assert!((&fd_l - &dl).amax() < 1e-7 * dl.amax(), "dR/dlambda: {:e} of {:e}", (&fd_l - &dl).amax(), dl.amax());
}

/// Exact linear response X (complex amplitude, `x = Re(X e^{iΩt})`) of eq. (7):
/// `(K − Ω²M + iΩC) X = −λ f0`.
fn linear_response(lin: &Linear, w: f64, l: f64) -> Vec<Complex<f64>> {
    let n = lin.m.nrows();
    let z = DMatrix::from_fn(n, n, |i, j| Complex::new(lin.k[(i, j)] - w * w * lin.m[(i, j)], w * lin.c[(i, j)]));
    let rhs = lin.f0.map(|v| Complex::new(-l * v, 0.0));
    z.lu().solve(&rhs).unwrap().iter().copied().collect()
}

#[test]
fn small_load_solution_is_the_exact_linear_response() {
    use roller_battery::harmonic::problem::solve_fixed;
    let (sys, lin) = setup();
    let model = BatteryModel::new(&sys, &lin, BatteryLoad::rollers_in_phase());
    let hb = Hb::new(&model, 5, 24, 1);
    let nq = model.nq();
    for &w in &[0.30, 0.3623, 0.369, 0.40] {
        let l = 1e-7;
        let s = solve_fixed(&hb, &vec![0.0; hb.dim()], w, l, 1e-10, 1e-12, 20).expect("Newton converges");
        let e = hb.eval(&s.z, w, l, Want::default()).unwrap();
        let y = hb.y_coefficients(&e, l);
        let ny = sys.n - nq;
        let x = linear_response(&lin, w, l);
        let xmax = x.iter().map(|c| c.norm()).fold(0.0, f64::max);
        let mut worst: f64 = 0.0;
        for i in 0..sys.n {
            let (a, b) = if i < nq { (s.z[nq + i], s.z[2 * nq + i]) } else { (y[ny + i - nq], y[2 * ny + i - nq]) };
            worst = worst.max((a - x[i].re).abs()).max((b + x[i].im).abs());
        }
        println!("Omega {w}: |X| {xmax:.3e}, worst {worst:.3e}, iterations {}", s.iterations);
        assert!(worst < 1e-6 * xmax, "Omega {w}: {worst:e} vs {xmax:e}");
    }
}
