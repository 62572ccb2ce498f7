//! Third-order Taylor operators of paper eq. (7), read exactly from the exact equations of
//! motion by truncated-series automatic differentiation (see [`crate::scalar::Jet`]).
//!
//! Along the line `x = ε u` (ẋ, ẍ held fixed where stated):
//! - `G(ε u) = ε K u + ε² g2(u,u) + ε³ g3(u,u,u) + O(ε⁴)`,
//! - `I(ε u, w) = M w + ε i2(u, w) + ε² i3(u,u,w) + O(ε³)`,
//! - `V(ε u, v) = d2(v,v) + ε d3(u,v,v) + O(ε²)`.
//!
//! Multilinear forms with distinct arguments follow by polarization of these symmetric forms,
//! e.g. `g2(u,v) = [g2(u+v,u+v) − g2(u−v,u−v)]/4` and
//! `6 g3(a,b,c) = g(a+b+c) − g(a+b) − g(a+c) − g(b+c) + g(a) + g(b) + g(c)`, `g(u) = g3(u,u,u)`.
//! Complex arguments (multiple scales) use the real multilinear extension.

use crate::model::System;
use crate::scalar::Jet;
use nalgebra::DVector;

type V = DVector<f64>;

/// The quadratic and cubic operators of eq. (7) for any system (the roller battery, or a
/// sample). Implementors give the six diagonal forms; the polarized multilinear forms follow.
pub trait NonlinearOps {
    /// Number of DOFs.
    fn dim(&self) -> usize;
    /// `g2(u, u)`.
    fn g2(&self, u: &V) -> V;
    /// `g3(u, u, u)`.
    fn g3(&self, u: &V) -> V;
    /// `i2(u, w)` (displacement u, acceleration w).
    fn i2(&self, u: &V, w: &V) -> V;
    /// `i3(u, u, w)`.
    fn i3(&self, u: &V, w: &V) -> V;
    /// `d2(v, v)`.
    fn d2(&self, v: &V) -> V;
    /// `d3(u, v, v)`.
    fn d3(&self, u: &V, v: &V) -> V;

    /// Symmetric bilinear `g2(u, v)`.
    fn g2_uv(&self, u: &V, v: &V) -> V {
        (self.g2(&(u + v)) - self.g2(&(u - v))) * 0.25
    }
    /// Symmetric trilinear `g3(a, b, c)`.
    fn g3_abc(&self, a: &V, b: &V, c: &V) -> V {
        let g = |x: &V| self.g3(x);
        (g(&(a + b + c)) - g(&(a + b)) - g(&(a + c)) - g(&(b + c)) + g(a) + g(b) + g(c)) / 6.0
    }
    /// `i3(a, b, w)`, symmetric in a, b.
    fn i3_abw(&self, a: &V, b: &V, w: &V) -> V {
        (self.i3(&(a + b), w) - self.i3(&(a - b), w)) * 0.25
    }
    /// Symmetric bilinear `d2(v, w)`.
    fn d2_vw(&self, v: &V, w: &V) -> V {
        (self.d2(&(v + w)) - self.d2(&(v - w))) * 0.25
    }
    /// `d3(u, v, w)`, symmetric in v, w.
    fn d3_uvw(&self, u: &V, v: &V, w: &V) -> V {
        (self.d3(u, &(v + w)) - self.d3(u, &(v - w))) * 0.25
    }
}

/// Operator evaluator bound to a system.
pub struct Operators<'a> {
    sys: &'a System,
}

impl<'a> Operators<'a> {
    /// New evaluator.
    pub fn new(sys: &'a System) -> Self {
        Operators { sys }
    }

    fn line(u: &V) -> Vec<Jet> {
        u.iter().map(|&x| Jet::line(0.0, x)).collect()
    }

    fn stiffness_jet(&self, u: &V) -> Vec<Jet> {
        let mut out = vec![Jet::default(); self.sys.n];
        self.sys.add_stiffness(&Self::line(u), &mut out);
        out
    }

    fn coef(j: &[Jet], k: usize) -> V {
        V::from_iterator(j.len(), j.iter().map(|c| c.c[k]))
    }

    fn inertia_jet(&self, u: &V, w: &V) -> Vec<Jet> {
        let wj: Vec<Jet> = w.iter().map(|&x| Jet::line(x, 0.0)).collect();
        let mut out = vec![Jet::default(); self.sys.n];
        self.sys.add_inertia(&Self::line(u), &wj, &mut out);
        out
    }

    fn velocity_jet(&self, u: &V, v: &V) -> Vec<Jet> {
        let vj: Vec<Jet> = v.iter().map(|&x| Jet::line(x, 0.0)).collect();
        let mut out = vec![Jet::default(); self.sys.n];
        self.sys.add_velocity(&Self::line(u), &vj, &mut out);
        out
    }
}

impl NonlinearOps for Operators<'_> {
    fn dim(&self) -> usize {
        self.sys.n
    }
    fn g2(&self, u: &V) -> V {
        Self::coef(&self.stiffness_jet(u), 2)
    }
    fn g3(&self, u: &V) -> V {
        Self::coef(&self.stiffness_jet(u), 3)
    }
    fn i2(&self, u: &V, w: &V) -> V {
        Self::coef(&self.inertia_jet(u, w), 1)
    }
    fn i3(&self, u: &V, w: &V) -> V {
        Self::coef(&self.inertia_jet(u, w), 2)
    }
    fn d2(&self, v: &V) -> V {
        let zero = V::zeros(self.sys.n);
        Self::coef(&self.velocity_jet(&zero, v), 0)
    }
    fn d3(&self, u: &V, v: &V) -> V {
        Self::coef(&self.velocity_jet(u, v), 1)
    }
}
