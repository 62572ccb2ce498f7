#![cfg(not(target_arch = "wasm32"))]
//! Native checks of the model: invariants, validation, finite differences of the exact
//! equations of motion, convergence.

use nalgebra::DVector;
use roller_battery::modal::{modal_analysis, Symmetry};
use roller_battery::model::{Linear, ParamError, Params, System};
use roller_battery::operators::{NonlinearOps, Operators};

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
    fn vec(&mut self, n: usize) -> DVector<f64> {
        DVector::from_iterator(n, (0..n).map(|_| self.next()))
    }
}

fn setup(p: &Params) -> (System, Linear) {
    let sys = System::new(p).unwrap();
    let lin = Linear::new(&sys);
    (sys, lin)
}

#[test]
fn dof_count_and_order() {
    let p = Params::default();
    let (sys, _) = setup(&p);
    assert_eq!(sys.n, 7 + (p.ne - 1) + p.nb);
    assert_eq!(sys.n, 30);
    let names = roller_battery::model::dof_names(p.ne, p.nb);
    assert_eq!(names[0], "θA1");
    assert_eq!(names[6], "θC");
    assert_eq!(names[7], "p2");
    assert_eq!(names[25], "p20");
    assert_eq!(names[26], "q1");
}

#[test]
fn modal_invariants() {
    for p in [Params::default(), {
        let mut q = Params::default();
        q.span_left *= 1.3;
        q.m_p[2] *= 1.5;
        q.phi_r = 0.4;
        q
    }] {
        let (sys, lin) = setup(&p);
        let m = modal_analysis(&sys, &lin).unwrap();
        let psi = &m.shapes;
        let mm = psi.transpose() * &lin.m * psi;
        let kk = psi.transpose() * &lin.k * psi;
        let n = sys.n;
        let wmax2 = m.omega[n - 1].powi(2);
        for i in 0..n {
            for j in 0..n {
                let id = if i == j { 1.0 } else { 0.0 };
                assert!((mm[(i, j)] - id).abs() < 1e-9, "PsiT M Psi [{i},{j}] = {}", mm[(i, j)]);
                let kd = if i == j { m.omega[i].powi(2) } else { 0.0 };
                assert!((kk[(i, j)] - kd).abs() < 1e-9 * wmax2, "PsiT K Psi [{i},{j}]");
            }
        }
        for w in m.omega.windows(2) {
            assert!(w[1] >= w[0]);
        }
        // K psi = w^2 M psi residual
        for s in 0..n {
            let ps = m.shape(s);
            let r = &lin.k * &ps - &lin.m * &ps * m.omega[s].powi(2);
            assert!(r.norm() < 1e-9 * wmax2 * ps.norm().max(1.0));
        }
    }
}

#[test]
fn default_case_mode_classes() {
    let (sys, lin) = setup(&Params::default());
    let m = modal_analysis(&sys, &lin).unwrap();
    assert_eq!(m.symmetry[0], Symmetry::SkewSymmetric, "mode 1 must be the skew-symmetric rocking mode");
    assert_eq!(m.symmetry[1], Symmetry::Symmetric, "mode 2 must be the lowest symmetric mode");
}

#[test]
fn linear_matrices_match_finite_differences_of_exact_equations() {
    let (sys, lin) = setup(&Params::default());
    let n = sys.n;
    let z = vec![0.0; n];
    let h = 1e-6;
    for j in 0..n {
        let mut xp = z.clone();
        xp[j] = h;
        let mut xm = z.clone();
        xm[j] = -h;
        let rp = sys.residual(&xp, &z, &z, 0.0);
        let rm = sys.residual(&xm, &z, &z, 0.0);
        let kmax = lin.k.column(j).amax();
        for i in 0..n {
            let fd = (rp[i] - rm[i]) / (2.0 * h);
            assert!((fd - lin.k[(i, j)]).abs() <= 1e-6 * kmax.max(1.0), "K[{i},{j}] fd {fd} vs {}", lin.k[(i, j)]);
        }
        // M from the exact residual's dependence on acceleration (linear at x = 0)
        let mut a = z.clone();
        a[j] = 1.0;
        let ra = sys.residual(&z, &z, &a, 0.0);
        for i in 0..n {
            assert!((ra[i] - lin.m[(i, j)]).abs() < 1e-12);
        }
    }
    // M symmetric positive definite, K symmetric
    assert!(lin.m.clone().cholesky().is_some());
    // f0 = −B(0): the generalized force of unit loads e2 at P1..P8, by virtual work with FD
    // of the contact point positions.
    let mut b = vec![0.0; n];
    for j in 0..n {
        let mut xp = z.clone();
        xp[j] = h;
        let mut xm = z.clone();
        xm[j] = -h;
        let pp = sys.positions(&xp);
        let pm = sys.positions(&xm);
        b[j] = (0..8).map(|i| (pp[i][1] - pm[i][1]) / (2.0 * h)).sum();
    }
    for j in 0..n {
        assert!((b[j] + lin.f0[j]).abs() < 1e-8, "f0[{j}]");
    }
}

/// Relative error of a vector against a reference.
fn rel(a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    (a - b).norm() / b.norm().max(1e-300)
}

/// Exact residual along (εu, εv, εw), minus nothing (λ = 0).
fn exact(sys: &System, u: &DVector<f64>, v: &DVector<f64>, w: &DVector<f64>, e: f64) -> DVector<f64> {
    let x: Vec<f64> = u.iter().map(|a| a * e).collect();
    let xd: Vec<f64> = v.iter().map(|a| a * e).collect();
    let xdd: Vec<f64> = w.iter().map(|a| a * e).collect();
    DVector::from_vec(sys.residual(&x, &xd, &xdd, 0.0))
}

/// Quadratic and cubic Taylor coefficients in ε of `f(ε)` (whose linear coefficient is
/// `linear`), by central differences with one Richardson step (errors O(ε⁴)).
fn fd_parts(f: &dyn Fn(f64) -> DVector<f64>, linear: &DVector<f64>, e: f64) -> (DVector<f64>, DVector<f64>) {
    let quad = |h: f64| (f(h) + f(-h)) / (2.0 * h * h);
    let cub = |h: f64| ((f(h) - f(-h)) / (2.0 * h) - linear) / (h * h);
    ((quad(e) * 4.0 - quad(2.0 * e)) / 3.0, (cub(e) * 4.0 - cub(2.0 * e)) / 3.0)
}

#[test]
fn taylor_operators_match_finite_differences_of_exact_equations() {
    let (sys, lin) = setup(&Params::default());
    let ops = Operators::new(&sys);
    let n = sys.n;
    let mut rng = Lcg(7);
    let zero = DVector::zeros(n);
    // ε large enough that round-off (|M w| ≫ |i3|) stays below the O(ε⁴) Richardson error.
    let e = 1e-2;
    for trial in 0..4 {
        let u = rng.vec(n) * 0.5;
        let v = rng.vec(n) * 0.5;
        let w = rng.vec(n) * 0.5;
        // Stiffness family g2, g3: exact equations along x = εu at rest.
        let (q, c) = fd_parts(&|h| exact(&sys, &u, &zero, &zero, h), &(&lin.k * &u), e);
        let (g2, g3) = (ops.g2(&u), ops.g3(&u));
        assert!(rel(&q, &g2) < 1e-5, "trial {trial}: g2 rel err {:e}", rel(&q, &g2));
        assert!(rel(&c, &g3) < 1e-5, "trial {trial}: g3 rel err {:e}", rel(&c, &g3));
        // Inertial family i2(x, ẍ), i3(x, x, ẍ): the exact equations at (εu, 0, εw) minus those
        // at (εu, 0, 0) isolate the inertial forces without any approximation.
        let f = |h: f64| exact(&sys, &u, &zero, &w, h) - exact(&sys, &u, &zero, &zero, h);
        let (q, c) = fd_parts(&f, &(&lin.m * &w), e);
        let (i2, i3) = (ops.i2(&u, &w), ops.i3(&u, &w));
        assert!(rel(&q, &i2) < 1e-5, "trial {trial}: i2 rel err {:e}", rel(&q, &i2));
        assert!(rel(&c, &i3) < 1e-5, "trial {trial}: i3 rel err {:e}", rel(&c, &i3));
        // Velocity family d2(ẋ, ẋ), d3(x, ẋ, ẋ), likewise.
        let f = |h: f64| exact(&sys, &u, &v, &zero, h) - exact(&sys, &u, &zero, &zero, h);
        // (larger ε: the subtracted stiffness forces leave round-off of their size behind)
        let (q, c) = fd_parts(&f, &(&lin.c * &v), 3.0 * e);
        let (d2, d3) = (ops.d2(&v), ops.d3(&u, &v));
        assert!(rel(&q, &d2) < 1e-5, "trial {trial}: d2 rel err {:e}", rel(&q, &d2));
        assert!(rel(&c, &d3) < 1e-5, "trial {trial}: d3 rel err {:e}", rel(&c, &d3));
        // Whole Taylor model of eq. (7) at a small random state (dominated by g2, g3).
        let lin_all = &lin.m * &w + &lin.c * &v + &lin.k * &u;
        let (q, c) = fd_parts(&|h| exact(&sys, &u, &v, &w, h), &lin_all, e);
        assert!(rel(&q, &(&g2 + &d2 + &i2)) < 1e-5 && rel(&c, &(&g3 + &d3 + &i3)) < 1e-5, "trial {trial}: eq. (7)");
    }
}

#[test]
fn polarized_forms_are_consistent() {
    let (sys, _) = setup(&Params::default());
    let ops = Operators::new(&sys);
    let mut rng = Lcg(11);
    let (a, b, c) = (rng.vec(sys.n), rng.vec(sys.n), rng.vec(sys.n));
    assert!(rel(&ops.g2_uv(&a, &a), &ops.g2(&a)) < 1e-12);
    assert!(rel(&ops.g3_abc(&a, &a, &a), &ops.g3(&a)) < 1e-10);
    // bilinearity: g2(a, b + c) = g2(a, b) + g2(a, c)
    assert!(rel(&ops.g2_uv(&a, &(&b + &c)), &(ops.g2_uv(&a, &b) + ops.g2_uv(&a, &c))) < 1e-10);
    assert!(rel(&ops.g3_abc(&a, &b, &c), &ops.g3_abc(&c, &a, &b)) < 1e-9);
    assert!(rel(&ops.d2_vw(&b, &b), &ops.d2(&b)) < 1e-12);
    assert!(rel(&ops.d3_uvw(&a, &b, &b), &ops.d3(&a, &b)) < 1e-12);
    assert!(rel(&ops.i3_abw(&a, &a, &c), &ops.i3(&a, &c)) < 1e-12);
}

#[test]
fn validation_names_the_field() {
    let check = |f: &dyn Fn(&mut Params), field: &str| {
        let mut p = Params::default();
        f(&mut p);
        let e = System::new(&p).expect_err("must be rejected");
        assert!(e.field().starts_with(field), "{e} should name {field}");
        assert!(e.to_string().contains(field));
    };
    check(&|p| p.cable_tension = -1.0, "cableTension");
    check(&|p| p.cable_tension = f64::NAN, "cableTension");
    check(&|p| p.beam_ei = f64::INFINITY, "beamEi");
    check(&|p| p.m_p[3] = 0.0, "mP[3]");
    check(&|p| p.span_left = 0.0, "spanLeft");
    check(&|p| p.ne = 5, "ne");
    check(&|p| p.nb = 0, "nb");
    check(&|p| p.d_b = [0.1, 0.1], "dB");
    check(&|p| p.d_a = [0.01; 4], "dA");
    check(&|p| p.contact_stiffness[7] = -3.0, "contactStiffness[7]");
    check(&|p| p.damping.cable = -1.0, "damping.cable");
    let e = System::new(&{
        let mut p = Params::default();
        p.cable_tension = -5.0;
        p
    })
    .unwrap_err();
    assert!(matches!(e, ParamError::NotPositive { .. }));
}

#[test]
fn serde_round_trip_and_unknown_fields() {
    let p = Params::default();
    let s = serde_json::to_string(&p).unwrap();
    assert!(s.contains("\"cableTension\""));
    let q: Params = serde_json::from_str(&s).unwrap();
    assert_eq!(p, q);
    let bad = s.replacen("\"cableTension\"", "\"cableTensionX\"", 1);
    let e = serde_json::from_str::<Params>(&bad).unwrap_err().to_string();
    assert!(e.contains("cableTensionX"), "{e}");
}

#[test]
fn frequencies_converge_with_mesh_and_beam_basis() {
    let p = Params::default();
    let base = roller_battery::calibration::table1_report(&p).unwrap().omega;
    let mut p2 = p.clone();
    p2.ne = 2 * p.ne;
    let fine = roller_battery::calibration::table1_report(&p2).unwrap().omega;
    let mut p3 = p.clone();
    p3.nb = 6;
    let beam6 = roller_battery::calibration::table1_report(&p3).unwrap().omega;
    for s in 0..8 {
        let d_ne = (fine[s] - base[s]).abs() / base[s];
        let d_nb = (beam6[s] - base[s]).abs() / base[s];
        assert!(d_ne < 5e-3, "mode {}: ne doubled changes omega by {:.3}%", s + 1, 100.0 * d_ne);
        assert!(d_nb < 5e-3, "mode {}: Nb 4 -> 6 changes omega by {:.3}%", s + 1, 100.0 * d_nb);
    }
}

#[test]
fn default_case_reproduces_table1() {
    let r = roller_battery::calibration::table1_report(&Params::default()).unwrap();
    for s in 0..8 {
        assert!(r.rel_error[s].abs() <= 2e-2, "omega{} = {} vs {}", s + 1, r.omega[s], roller_battery::calibration::TABLE1[s]);
    }
    assert!((r.sigma2 + 0.018).abs() < 1e-3, "sigma2 = {}", r.sigma2);
}

#[test]
fn fused_residual_equals_generic_residual() {
    let (sys, _) = setup(&Params::default());
    let mut rng = Lcg(5);
    for _ in 0..5 {
        let x = rng.vec(sys.n) * 0.3;
        let v = rng.vec(sys.n) * 0.3;
        let a = rng.vec(sys.n) * 0.3;
        let f = rng.next();
        let r1 = DVector::from_vec(sys.residual(x.as_slice(), v.as_slice(), a.as_slice(), f));
        let mut r2 = vec![0.0; sys.n];
        sys.residual_into(x.as_slice(), v.as_slice(), a.as_slice(), f, &mut r2);
        let r2 = DVector::from_vec(r2);
        assert!(rel(&r2, &r1) < 1e-13, "{:e}", rel(&r2, &r1));
    }
}
