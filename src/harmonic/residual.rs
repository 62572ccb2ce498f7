//! The harmonic-balance residual of an [`HbModel`] by AFT, with the exact condensation of the
//! linear subsystem per harmonic, its exact Jacobian and its derivatives in Ω and λ.
//!
//! Unknowns: the Fourier coefficients Q of the nonlinear coordinates q over the base period
//! `T_b = 2π/ω_b`, `ω_b = Ω/ν` (ν = 1: Ω-periodic responses; ν = 2: responses with the
//! subharmonic Ω/2), harmonics 0..=H (Krack & Gross 2019, §2.2 and §3.3):
//! 1. samples of q, q̇ = ω_b q′, q̈ = ω_b² q″ at `τ_s = 2πs/N` ([`Basis::synth`]);
//! 2. the interface forces n(τ_s) and their coefficients N ([`Basis::analyze`]);
//! 3. the interface motion per harmonic, `U_k = λ U⁰_k − H_k N_k` with the receptance
//!    `H_k = Pᵀ Z_k⁻¹ P`, `Z_k = K − (kω_b)² M + i kω_b C` (exact: the subsystem is linear);
//! 4. samples of u, u̇, ü and the residual r(τ_s) of the nonlinear rows;
//! 5. `R(Q) = D[r]`, its Fourier coefficients.
//!
//! Jacobian (exact derivative of R): with the sampled blocks ∂r/∂(q, q̇, q̈) = (A_x, A_v, A_a),
//! ∂r/∂(u, u̇, ü) = (B_x, B_v, B_a), ∂n/∂(q, q̇, q̈) = (C_x, C_v, C_a),
//! `∂R/∂Q = J_A − J_B · blockdiag(H_k) · J_C`, each J assembled from the blocks' discrete
//! Fourier sums ([`super::basis::assemble`]). In Ω (through ω_b = Ω/ν):
//! `∂R/∂ω_b = D[A_v q′ + 2ω_b A_a q″ + B_x ∂u + B_v ∂u̇ + B_a ∂ü]` with
//! `∂U_k = λ ∂U⁰_k − ∂H_k N_k − H_k D_k[C_v q′ + 2ω_b C_a q″]`,
//! `∂H_k = −(Z_k⁻¹P)ᵀ ∂Z_k (Z_k⁻¹P)` (Z symmetric), `∂Z_k = −2k²ω_b M + i k C`,
//! `∂u̇ = u′ + ω_b ∂u′`, `∂ü = 2ω_b u″ + ω_b² ∂u″`. In λ: `∂R/∂λ = D[∂r/∂λ + B ∂u]` with
//! `∂U_k = U⁰_k − H_k D_k[∂n/∂λ]`. All three are checked against central differences in tests.
//!
//! Real form of a complex coefficient: `x = a cos kτ + b sin kτ = Re((a − i b) e^{ikτ})`, so a
//! complex factor `h = h_r + i h_i` acts on (a, b) as `[[h_r, h_i], [−h_i, h_r]]`.

use super::basis::{assemble, slots, Basis, Slot, Sums};
pub use super::condensation::{receptances, Receptance, SingularSubsystem};
use super::model::{HbModel, LocalIn, LocalOut};
use nalgebra::{DMatrix, DVector};

/// `out ← λ U⁰ − H N` in real slot form, for the slots of `sl` (receptance `recs[i]` serves the
/// harmonic of slot pair i), `use_dh`: with ∂H and ∂U⁰ instead.
fn apply_receptance(sl: &[Slot], recs: &[Receptance], ni: usize, nvec: &[f64], lambda: f64, use_dh: bool, out: &mut [f64]) {
    let mut si = 0;
    let mut ri = 0;
    while si < sl.len() {
        let rec = &recs[ri];
        let (h, u0) = if use_dh { (&rec.dh, &rec.du0) } else { (&rec.h, &rec.u0) };
        match sl[si] {
            Slot::Mean => {
                for i in 0..ni {
                    let mut v = if u0.len() == ni { lambda * u0[i].re } else { 0.0 };
                    for j in 0..ni {
                        v -= h[(i, j)].re * nvec[si * ni + j];
                    }
                    out[si * ni + i] = v;
                }
                si += 1;
            }
            _ => {
                let (a, b) = (si * ni, (si + 1) * ni);
                for i in 0..ni {
                    let (mut va, mut vb) = if u0.len() == ni { (lambda * u0[i].re, -lambda * u0[i].im) } else { (0.0, 0.0) };
                    for j in 0..ni {
                        let hv = h[(i, j)];
                        let (na, nb) = (nvec[a + j], nvec[b + j]);
                        va -= hv.re * na + hv.im * nb;
                        vb -= -hv.im * na + hv.re * nb;
                    }
                    out[a + i] = va;
                    out[b + i] = vb;
                }
                si += 2;
            }
        }
        ri += 1;
    }
}

/// `W ← blockdiag(H) · JN` (rows: interface slots; JN: n_u·slots × c).
fn receptance_times(sl: &[Slot], recs: &[Receptance], ni: usize, jn: &DMatrix<f64>) -> DMatrix<f64> {
    let c = jn.ncols();
    let mut w = DMatrix::zeros(jn.nrows(), c);
    let mut si = 0;
    let mut ri = 0;
    while si < sl.len() {
        let h = &recs[ri].h;
        if sl[si] == Slot::Mean {
            let hr = h.map(|v| v.re);
            let blk = &hr * jn.rows(si * ni, ni);
            w.rows_mut(si * ni, ni).copy_from(&blk);
            si += 1;
        } else {
            let mut hb = DMatrix::zeros(2 * ni, 2 * ni);
            for i in 0..ni {
                for j in 0..ni {
                    let v = h[(i, j)];
                    hb[(i, j)] = v.re;
                    hb[(i, ni + j)] = v.im;
                    hb[(ni + i, j)] = -v.im;
                    hb[(ni + i, ni + j)] = v.re;
                }
            }
            let blk = &hb * jn.rows(si * ni, 2 * ni);
            w.rows_mut(si * ni, 2 * ni).copy_from(&blk);
            si += 2;
        }
        ri += 1;
    }
    w
}

/// What to compute besides R.
#[derive(Clone, Copy, Debug, Default)]
pub struct Want {
    /// ∂R/∂Q.
    pub jac: bool,
    /// ∂R/∂Ω.
    pub d_omega: bool,
    /// ∂R/∂λ.
    pub d_lambda: bool,
}

/// The sampled local derivative blocks along an orbit (sample-major, row-major blocks), and
/// their Fourier sums up to index 2H + 1.
#[derive(Clone, Debug)]
pub struct SampledBlocks {
    /// A_x, A_v, A_a (n_q × n_q per sample).
    pub a: [Vec<f64>; 3],
    /// B_x, B_v, B_a (n_q × n_u).
    pub b: [Vec<f64>; 3],
    /// C_x, C_v, C_a (n_u × n_q).
    pub c: [Vec<f64>; 3],
    /// Sums of a, b, c.
    pub sums: [[Sums; 3]; 3],
}

/// Result of one evaluation.
#[derive(Clone, Debug)]
pub struct HbEval {
    /// R (n_q · (2H+1)).
    pub r: DVector<f64>,
    /// ∂R/∂Q.
    pub jac: Option<DMatrix<f64>>,
    /// ∂R/∂Ω.
    pub d_omega: Option<DVector<f64>>,
    /// ∂R/∂λ.
    pub d_lambda: Option<DVector<f64>>,
    /// Interface coefficients U (slots × n_u).
    pub u: Vec<f64>,
    /// Interface-force coefficients N.
    pub n: Vec<f64>,
    /// Sampled blocks (with `jac`).
    pub blocks: Option<SampledBlocks>,
    /// Receptances at the harmonics 0..=H.
    pub recs: Vec<Receptance>,
}

/// Harmonic balance of a model on a basis.
pub struct Hb<'m, M: HbModel + ?Sized> {
    /// The model.
    pub model: &'m M,
    /// Basis (harmonics of ω_b).
    pub basis: Basis,
    /// ν: ω_b = Ω/ν, the load at harmonic ν.
    pub nu: usize,
    slots: Vec<Slot>,
    /// The receptances of the last Ω (keyed by its bits): the evaluations of a λ continuation,
    /// and those after a branch at the same Ω, need them again.
    last_recs: std::cell::RefCell<Option<(u64, Vec<Receptance>)>>,
}

impl<'m, M: HbModel + ?Sized> Hb<'m, M> {
    /// Harmonics 0..=h of Ω/ν on n samples.
    pub fn new(model: &'m M, h: usize, n: usize, nu: usize) -> Self {
        Self::with_transform(model, h, n, nu, super::basis::Transform::Auto)
    }

    /// [`Self::new`] with the AFT transforms computed as `t` says (benchmarks, checks).
    pub fn with_transform(model: &'m M, h: usize, n: usize, nu: usize, t: super::basis::Transform) -> Self {
        let basis = Basis::with_transform(h, n, 2 * h + 1 + nu, t);
        let slots = slots(&(0..=h).collect::<Vec<_>>());
        Hb { model, basis, nu, slots, last_recs: std::cell::RefCell::new(None) }
    }

    /// Number of unknowns n_q (2H + 1).
    pub fn dim(&self) -> usize {
        self.model.nq() * self.basis.nh()
    }

    /// The slots of the basis.
    pub fn slots(&self) -> &[Slot] {
        &self.slots
    }

    /// Receptances at 0..=H for Ω.
    pub fn receptances(&self, big_omega: f64) -> Result<Vec<Receptance>, SingularSubsystem> {
        if let Some((bits, recs)) = self.last_recs.borrow().as_ref() {
            if *bits == big_omega.to_bits() {
                return Ok(recs.clone());
            }
        }
        let ks: Vec<usize> = (0..=self.basis.h).collect();
        let recs = receptances(self.model, &ks, big_omega / self.nu as f64, self.nu)?;
        *self.last_recs.borrow_mut() = Some((big_omega.to_bits(), recs.clone()));
        Ok(recs)
    }

    /// Samples of q, q̇, q̈ (N × n_q each) of the coefficients z at ω_b.
    pub fn q_samples(&self, z: &[f64], w: f64) -> [Vec<f64>; 3] {
        let (nq, n) = (self.model.nq(), self.basis.n);
        let mut out = [vec![0.0; n * nq], vec![0.0; n * nq], vec![0.0; n * nq]];
        for d in 0..3 {
            self.basis.synth(z, nq, d, &mut out[d]);
        }
        out[1].iter_mut().for_each(|v| *v *= w);
        out[2].iter_mut().for_each(|v| *v *= w * w);
        out
    }

    /// Evaluate R (and what `want` asks) at coefficients z, Ω, λ.
    pub fn eval(&self, z: &[f64], big_omega: f64, lambda: f64, want: Want) -> Result<HbEval, SingularSubsystem> {
        let recs = self.receptances(big_omega)?;
        Ok(self.eval_with(z, big_omega, lambda, want, recs))
    }

    /// [`Self::eval`] with receptances already computed for this Ω.
    pub fn eval_with(&self, z: &[f64], big_omega: f64, lambda: f64, want: Want, recs: Vec<Receptance>) -> HbEval {
        let model = self.model;
        let b = &self.basis;
        let (nq, ni, nh, n) = (model.nq(), model.nu(), b.nh(), b.n);
        let w = big_omega / self.nu as f64;
        let [qs, qd, qdd] = self.q_samples(z, w);
        let zero_u = vec![0.0; ni];
        let load = |s: usize| (b.cos(self.nu, s), b.sin(self.nu, s));
        // 1–2. interface forces
        let mut nsamp = vec![0.0; n * ni];
        let mut dnl = vec![0.0; n * ni];
        if ni > 0 {
            for s in 0..n {
                let (c, sn) = load(s);
                let inp = LocalIn {
                    q: &qs[s * nq..(s + 1) * nq],
                    qd: &qd[s * nq..(s + 1) * nq],
                    qdd: &qdd[s * nq..(s + 1) * nq],
                    u: &zero_u,
                    ud: &zero_u,
                    udd: &zero_u,
                    cos: c,
                    sin: sn,
                    lambda,
                };
                model.interface_forces(&inp, &mut nsamp[s * ni..(s + 1) * ni], &mut dnl[s * ni..(s + 1) * ni]);
            }
        }
        let mut ncoef = vec![0.0; nh * ni];
        b.analyze(&nsamp, ni, &mut ncoef);
        // 3. interface motion
        let mut ucoef = vec![0.0; nh * ni];
        apply_receptance(&self.slots, &recs, ni, &ncoef, lambda, false, &mut ucoef);
        let synth3 = |coef: &[f64]| {
            let mut o = [vec![0.0; n * ni], vec![0.0; n * ni], vec![0.0; n * ni]];
            for d in 0..3 {
                b.synth(coef, ni, d, &mut o[d]);
            }
            o
        };
        let [u0s, u1s, u2s] = synth3(&ucoef);
        // 4. residual samples (and blocks)
        let jac_needed = want.jac || want.d_omega || want.d_lambda;
        let mut out = LocalOut::new(nq, ni);
        let mut rs = vec![0.0; n * nq];
        let (lq, lu, lc) = (nq * nq, nq * ni, ni * nq);
        let mk = |len: usize| if jac_needed { [vec![0.0; n * len], vec![0.0; n * len], vec![0.0; n * len]] } else { [vec![], vec![], vec![]] };
        let (mut ab, mut bb, mut cb) = (mk(lq), mk(lu), mk(lc));
        let mut drl = if jac_needed { vec![0.0; n * nq] } else { vec![] };
        let mut ud = vec![0.0; ni];
        let mut udd = vec![0.0; ni];
        for s in 0..n {
            let (c, sn) = load(s);
            for i in 0..ni {
                ud[i] = w * u1s[s * ni + i];
                udd[i] = w * w * u2s[s * ni + i];
            }
            let inp = LocalIn {
                q: &qs[s * nq..(s + 1) * nq],
                qd: &qd[s * nq..(s + 1) * nq],
                qdd: &qdd[s * nq..(s + 1) * nq],
                u: &u0s[s * ni..(s + 1) * ni],
                ud: &ud,
                udd: &udd,
                cos: c,
                sin: sn,
                lambda,
            };
            model.local(&inp, &mut out, jac_needed);
            rs[s * nq..(s + 1) * nq].copy_from_slice(&out.r);
            if jac_needed {
                for d in 0..3 {
                    ab[d][s * lq..(s + 1) * lq].copy_from_slice(&out.dr_dq[d]);
                    bb[d][s * lu..(s + 1) * lu].copy_from_slice(&out.dr_du[d]);
                    cb[d][s * lc..(s + 1) * lc].copy_from_slice(&out.dn_dq[d]);
                }
                drl[s * nq..(s + 1) * nq].copy_from_slice(&out.dr_dl);
            }
        }
        let mut r = vec![0.0; nh * nq];
        b.analyze(&rs, nq, &mut r);
        let mut res = HbEval { r: DVector::from_vec(r), jac: None, d_omega: None, d_lambda: None, u: ucoef, n: ncoef, blocks: None, recs };
        if !jac_needed {
            return res;
        }
        let mmax = 2 * b.h + 1;
        let sums3 = |v: &[Vec<f64>; 3], len: usize| [b.sums(&v[0], len, mmax), b.sums(&v[1], len, mmax), b.sums(&v[2], len, mmax)];
        let blocks = SampledBlocks { sums: [sums3(&ab, lq), sums3(&bb, lu), sums3(&cb, lc)], a: ab, b: bb, c: cb };
        // per-sample y += B_x du + B_v du̇ + B_a dü (and the like for A, C)
        let mat_vec = |m: &[f64], rows: usize, cols: usize, s: usize, x: &[f64], wgt: f64, y: &mut [f64]| {
            let blk = &m[s * rows * cols..(s + 1) * rows * cols];
            for i in 0..rows {
                let mut acc = 0.0;
                for j in 0..cols {
                    acc += blk[i * cols + j] * x[s * cols + j];
                }
                y[s * rows + i] += wgt * acc;
            }
        };
        if want.jac {
            let sl = &self.slots;
            let mut j = DMatrix::zeros(nh * nq, nh * nq);
            let [sa, sb, sc] = &blocks.sums;
            assemble(sl, sl, nq, nq, w, [Some(&sa[0]), Some(&sa[1]), Some(&sa[2])], 1, 1.0, &mut j, 0, 0);
            if ni > 0 {
                let mut jb = DMatrix::zeros(nh * nq, nh * ni);
                assemble(sl, sl, nq, ni, w, [Some(&sb[0]), Some(&sb[1]), Some(&sb[2])], 1, 1.0, &mut jb, 0, 0);
                let mut jn = DMatrix::zeros(nh * ni, nh * nq);
                assemble(sl, sl, ni, nq, w, [Some(&sc[0]), Some(&sc[1]), Some(&sc[2])], 1, 1.0, &mut jn, 0, 0);
                let wm = receptance_times(sl, &res.recs, ni, &jn);
                j.gemm(-1.0, &jb, &wm, 1.0);
            }
            res.jac = Some(j);
        }
        let bterm = |du: &[Vec<f64>; 3], y: &mut [f64]| {
            for s in 0..n {
                for d in 0..3 {
                    mat_vec(&blocks.b[d], nq, ni, s, &du[d], 1.0, y);
                }
            }
        };
        if want.d_lambda {
            let mut dn = vec![0.0; nh * ni];
            b.analyze(&dnl, ni, &mut dn);
            let mut du = vec![0.0; nh * ni];
            apply_receptance(&self.slots, &res.recs, ni, &dn, 1.0, false, &mut du);
            let [d0, d1, d2] = synth3(&du);
            let d1: Vec<f64> = d1.iter().map(|v| v * w).collect();
            let d2: Vec<f64> = d2.iter().map(|v| v * w * w).collect();
            let mut y = drl.clone();
            bterm(&[d0, d1, d2], &mut y);
            let mut out = vec![0.0; nh * nq];
            b.analyze(&y, nq, &mut out);
            res.d_lambda = Some(DVector::from_vec(out));
        }
        if want.d_omega {
            // q′ and q″ (τ-derivatives) from the physical rates
            let q1: Vec<f64> = qd.iter().map(|v| v / w).collect();
            let q2: Vec<f64> = qdd.iter().map(|v| v / (w * w)).collect();
            let mut y = vec![0.0; n * nq];
            let mut dn_s = vec![0.0; n * ni];
            for s in 0..n {
                mat_vec(&blocks.a[1], nq, nq, s, &q1, 1.0, &mut y);
                mat_vec(&blocks.a[2], nq, nq, s, &q2, 2.0 * w, &mut y);
                if ni > 0 {
                    mat_vec(&blocks.c[1], ni, nq, s, &q1, 1.0, &mut dn_s);
                    mat_vec(&blocks.c[2], ni, nq, s, &q2, 2.0 * w, &mut dn_s);
                }
            }
            if ni > 0 {
                let mut dn = vec![0.0; nh * ni];
                b.analyze(&dn_s, ni, &mut dn);
                // ∂U = λ ∂U⁰ − ∂H N − H ∂N
                let mut t1 = vec![0.0; nh * ni];
                apply_receptance(&self.slots, &res.recs, ni, &res.n, lambda, true, &mut t1);
                let mut t2 = vec![0.0; nh * ni];
                apply_receptance(&self.slots, &res.recs, ni, &dn, 0.0, false, &mut t2);
                let du: Vec<f64> = t1.iter().zip(&t2).map(|(a, c)| a + c).collect();
                let [d0, d1, d2] = synth3(&du);
                let mut g = [d0, vec![0.0; n * ni], vec![0.0; n * ni]];
                for i in 0..n * ni {
                    g[1][i] = u1s[i] + w * d1[i];
                    g[2][i] = 2.0 * w * u2s[i] + w * w * d2[i];
                }
                bterm(&g, &mut y);
            }
            let mut out = vec![0.0; nh * nq];
            b.analyze(&y, nq, &mut out);
            // ∂/∂Ω = (1/ν) ∂/∂ω_b
            res.d_omega = Some(DVector::from_vec(out) / self.nu as f64);
        }
        res.blocks = Some(blocks);
        res
    }

    /// Coefficients (slots × n_y) of the subsystem's motion y: `Y_k = λ Z_k⁻¹G_k − Z_k⁻¹P N_k`.
    pub fn y_coefficients(&self, e: &HbEval, lambda: f64) -> Vec<f64> {
        let lin = self.model.linear();
        let (ny, ni) = (lin.ny(), lin.p.ncols());
        let mut out = vec![0.0; self.basis.nh() * ny];
        if ny == 0 {
            return out;
        }
        let mut si = 0;
        let mut ri = 0;
        while si < self.slots.len() {
            let rec = &e.recs[ri];
            if self.slots[si] == Slot::Mean {
                for i in 0..ny {
                    let mut v = lambda * rec.zg[i].re;
                    for j in 0..ni {
                        v -= rec.zp[(i, j)].re * e.n[si * ni + j];
                    }
                    out[si * ny + i] = v;
                }
                si += 1;
            } else {
                for i in 0..ny {
                    let (mut va, mut vb) = (lambda * rec.zg[i].re, -lambda * rec.zg[i].im);
                    for j in 0..ni {
                        let h = rec.zp[(i, j)];
                        let (na, nb) = (e.n[si * ni + j], e.n[(si + 1) * ni + j]);
                        va -= h.re * na + h.im * nb;
                        vb -= -h.im * na + h.re * nb;
                    }
                    out[si * ny + i] = va;
                    out[(si + 1) * ny + i] = vb;
                }
                si += 2;
            }
            ri += 1;
        }
        out
    }

    /// Jacobian of the odd harmonics 1, 3, …, 2H+1 of Ω/2 at an Ω-periodic orbit (ν = 1, the
    /// sampled blocks of its evaluation): the block of a period-2T perturbation
    /// `δq = Σ_{k odd} (a_k cos kΩt/2 + b_k sin kΩt/2)`. It is singular exactly when the
    /// harmonic-balance linearization has an antiperiodic solution, i.e. a Floquet multiplier
    /// −1 (period doubling); the odd harmonics decouple from the even ones (those of Ω) at an
    /// Ω-periodic orbit. Returns None if the subsystem is singular at some kΩ/2.
    pub fn odd_jacobian(&self, e: &HbEval, big_omega: f64) -> Option<DMatrix<f64>> {
        assert_eq!(self.nu, 1, "the period-doubling block is taken at an Omega-periodic orbit");
        let blocks = e.blocks.as_ref()?;
        let (nq, ni) = (self.model.nq(), self.model.nu());
        let odd: Vec<usize> = (0..=self.basis.h).map(|k| 2 * k + 1).collect();
        let sl = slots(&odd);
        let m = sl.len();
        let wh = 0.5 * big_omega;
        let [sa, sb, sc] = &blocks.sums;
        let mut j = DMatrix::zeros(m * nq, m * nq);
        assemble(&sl, &sl, nq, nq, wh, [Some(&sa[0]), Some(&sa[1]), Some(&sa[2])], 2, 1.0, &mut j, 0, 0);
        if ni > 0 {
            let recs = receptances(self.model, &odd, wh, usize::MAX).ok()?;
            let mut jb = DMatrix::zeros(m * nq, m * ni);
            assemble(&sl, &sl, nq, ni, wh, [Some(&sb[0]), Some(&sb[1]), Some(&sb[2])], 2, 1.0, &mut jb, 0, 0);
            let mut jn = DMatrix::zeros(m * ni, m * nq);
            assemble(&sl, &sl, ni, nq, wh, [Some(&sc[0]), Some(&sc[1]), Some(&sc[2])], 2, 1.0, &mut jn, 0, 0);
            let wm = receptance_times(&sl, &recs, ni, &jn);
            j.gemm(-1.0, &jb, &wm, 1.0);
        }
        Some(j)
    }
}
