//! The ring element of a shell of revolution: the seed's element restricted to the
//! generator s, cubic Hermite in s, times cos nθ and sin nθ exactly (formulation.md,
//! "Ring element").
//!
//! Each field is f(s, θ) = a(s) cos nθ + b(s) sin nθ with a, b cubic Hermite in s. A node
//! holds, per field, the four Hermite slots of the surface element's node: 0 → a, 1 → a′,
//! 2 → b, 3 → b′ (at θ = 0 the surface node's f, ∂1f, ∂2f/n, ∂12f/n), so the numbering,
//! edge conditions of the shell ends and the w-field offsets of the surface element
//! serve the ring unchanged.
//!
//! The real cos/sin form of the complex single harmonic e^{inθ} (its 2 × 2-block
//! Hermitian form, [[Re, −Im], [Im, Re]]) is used rather than complex arithmetic, so
//! that the real symmetric eigensolvers and the real flutter march take it as they take
//! a surface mesh. Its spectrum is that of harmonics +n and −n together: every natural
//! frequency twice (the mode and its rotation by π/2n); with flow, a travelling-wave
//! pair (complex at every β > 0 on an angle-ply wall) is a complex-conjugate pair of
//! the real form. One standing family (u, w ∝ cos nθ, v ∝ sin nθ) is the same form with
//! the other family's slots held ([`STANDING_HELD`]).
//!
//! Every bilinear form of the element is ∫₀^{2π} g(θ) dθ of a product of two fields of
//! this kind: g holds only the frequencies 0 and 2n, so the two-point rule
//! π [g(0) + g(π/2n)] is exact. At θ = 0 the fields are the cos parts, at θ = π/2n the
//! sin parts: K = π Σ_θ ∫ Bᵀ C B A1 A2 ds with B from the same Sanders–Koiter strains
//! as the surface element ([`super::kinematics`]).

use super::kinematics::strains;
use super::shell::ElementMatrices;
use super::{
    ELEMENT_DOFS, FIELD_U, FIELD_V, FIELD_W, Jet, Rect, dof, gauss_legendre, hermite::hermite_1d,
};
use crate::surface::{Metric, Surface};
use nalgebra::{Matrix6, SMatrix};
use std::f64::consts::PI;

/// DOFs of a ring element's two nodes (the first two nodes of the 48-slot element).
pub(crate) const RING_DOFS: usize = 24;

/// Node-local slots held at every node of a one-family (standing-wave) ring: the sin
/// parts of u and w and the cos part of v, leaving u, w ∝ cos nθ and v ∝ sin nθ.
pub(crate) const STANDING_HELD: [usize; 6] = [
    FIELD_U + 2,
    FIELD_U + 3,
    FIELD_V,
    FIELD_V + 1,
    FIELD_W + 2,
    FIELD_W + 3,
];

/// The jets in (s, θ) of the 8 functions of one field at Gauss point ξ of an element of
/// length `h`, at θ = 0 (`sin_station` false) or θ = π/2n, indexed `node * 4 + slot`.
pub(super) fn ring_jets(xi: f64, h: f64, n: usize, sin_station: bool) -> [Jet; 8] {
    let n = n as f64;
    // cos nθ and sin nθ at the station.
    let (c, s) = if sin_station { (0.0, 1.0) } else { (1.0, 0.0) };
    std::array::from_fn(|i| {
        let (node, slot) = (i / 4, i % 4);
        let [g, g1, g11] = hermite_1d(node, slot % 2, xi, h);
        // The part's θ factor t(θ), its derivative t′ and t″ = −n² t.
        let (t, dt) = if slot < 2 { (c, -n * s) } else { (s, n * c) };
        Jet {
            f: g * t,
            d1: g1 * t,
            d2: g * dt,
            d11: g11 * t,
            d12: g1 * dt,
            d22: -n * n * g * t,
        }
    })
}

/// The ring's quadrature on the generator interval of `rect`: for each of the `order`
/// Gauss points p (in order) and each θ station (θ = 0, then π/2n), `f(p, metric, weight,
/// jets)` with weight π w_p (h/2) A1 A2 (the two-point θ rule) and the jets of
/// [`ring_jets`].
pub(super) fn for_each_ring_point(
    surface: &dyn Surface,
    rect: &Rect,
    n: usize,
    order: usize,
    mut f: impl FnMut(usize, &Metric, f64, &[Jet; 8]),
) {
    let h = rect.a1_1 - rect.a1_0;
    for (p, &(xi, wx)) in gauss_legendre(order).iter().enumerate() {
        let s = rect.a1_0 + 0.5 * (xi + 1.0) * h;
        let met = surface.metric(s, 0.0);
        let w = PI * wx * 0.5 * h * met.a1 * met.a2;
        for station in [false, true] {
            f(p, &met, w, &ring_jets(xi, h, n, station));
        }
    }
}

/// Element DOF of term i = node * 4 + slot of `field` (the first two nodes of the 48).
pub(super) fn ring_dof(i: usize, field: usize) -> usize {
    dof(i / 4, field, i % 4)
}

/// K and M of the ring element on the generator interval [rect.a1_0, rect.a1_1] with n
/// circumferential waves (n ≥ 1), laminate stiffness `c`, mass per area `i0`, an
/// `order`-point Gauss rule in s; in the 48-slot layout of the surface element, the
/// last two nodes' rows and columns zero.
pub(crate) fn ring_matrices(
    surface: &dyn Surface,
    rect: &Rect,
    n: usize,
    c: &Matrix6<f64>,
    i0: f64,
    order: usize,
) -> ElementMatrices {
    // The ring's DOFs are the first RING_DOFS of the 48 (its two nodes).
    let mut k24 = SMatrix::<f64, RING_DOFS, RING_DOFS>::zeros();
    let mut m8 = SMatrix::<f64, 8, 8>::zeros();
    let z = Jet::default();
    for_each_ring_point(surface, rect, n, order, |_, met, w, jets| {
        let mut b = SMatrix::<f64, 6, RING_DOFS>::zeros();
        for (i, j) in jets.iter().enumerate() {
            for (field, col) in [
                (FIELD_U, strains(met, j, &z, &z)),
                (FIELD_V, strains(met, &z, j, &z)),
                (FIELD_W, strains(met, &z, &z, j)),
            ] {
                b.set_column(ring_dof(i, field), &SMatrix::<f64, 6, 1>::from(col));
            }
        }
        k24.gemm_tr(w, &b, &(c * b), 1.0);
        let nv = SMatrix::<f64, 8, 1>::from_fn(|i, _| jets[i].f);
        m8.ger(w * i0, &nv, &nv, 1.0);
    });
    let mut k = Box::new(SMatrix::<f64, ELEMENT_DOFS, ELEMENT_DOFS>::zeros());
    let mut m = Box::new(SMatrix::<f64, ELEMENT_DOFS, ELEMENT_DOFS>::zeros());
    k.fixed_view_mut::<RING_DOFS, RING_DOFS>(0, 0)
        .copy_from(&k24);
    for field in [FIELD_U, FIELD_V, FIELD_W] {
        for i in 0..8 {
            for j in 0..8 {
                m[(ring_dof(i, field), ring_dof(j, field))] = m8[(i, j)];
            }
        }
    }
    ElementMatrices { k, m }
}

/// The w–w blocks (K1, K2, Kc, C0) of the ring element, in the 16-term layout of
/// [`crate::aero::aero_element`] (entry (i, j) couples w terms i = 4 node + slot and j;
/// the last two nodes' terms zero): K1 = ∫ N (∂1N/A1)ᵀ dA, K2 = ∫ N (∂2N/A2)ᵀ dA (the
/// circumferential slope, ∂2 cos nθ = −n sin nθ, coupling the cos and sin parts),
/// Kc = ∫ N Nᵀ/R2 dA, C0 = ∫ N Nᵀ dA.
pub(crate) fn ring_aero_blocks(
    surface: &dyn Surface,
    rect: &Rect,
    n: usize,
    order: usize,
) -> [SMatrix<f64, 16, 16>; 4] {
    let mut blocks = [SMatrix::<f64, 16, 16>::zeros(); 4];
    for_each_ring_point(surface, rect, n, order, |_, m, w, jets| {
        let col = |f: &dyn Fn(&Jet) -> f64| {
            SMatrix::<f64, 16, 1>::from_fn(|i, _| if i < 8 { f(&jets[i]) } else { 0.0 })
        };
        let nv = col(&|j| j.f);
        let d1 = col(&|j| j.d1 / m.a1);
        let d2 = col(&|j| j.d2 / m.a2);
        blocks[0].ger(w, &nv, &d1, 1.0);
        blocks[1].ger(w, &nv, &d2, 1.0);
        blocks[2].ger(w * m.k2, &nv, &nv, 1.0);
        blocks[3].ger(w, &nv, &nv, 1.0);
    });
    blocks
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::Cone;

    /// The two-point θ rule equals a fine uniform θ quadrature of the same integrand:
    /// K of a [±45]-like coupled stiffness on a cone ring, n = 3.
    #[test]
    fn two_point_theta_rule_is_exact() {
        let cone = Cone::new(10.0, 4.0, 20.0).unwrap();
        let rect = Rect {
            a1_0: 2.0,
            a1_1: 3.5,
            a2_0: 0.0,
            a2_1: 2.0 * PI,
        };
        let n = 3;
        let mut c = Matrix6::<f64>::from_fn(|i, j| 1.0 / (1.0 + (i as f64 - j as f64).abs()));
        c = c * c.transpose();
        let got = ring_matrices(&cone, &rect, n, &c, 2.0, 5);
        // The same energy at P uniform θ points: f(θ) = a cos nθ + b sin nθ per field.
        let p = 24;
        let h = rect.a1_1 - rect.a1_0;
        let mut k = SMatrix::<f64, ELEMENT_DOFS, ELEMENT_DOFS>::zeros();
        let z = Jet::default();
        for &(xi, wx) in &gauss_legendre(5) {
            let s = rect.a1_0 + 0.5 * (xi + 1.0) * h;
            let met = cone.metric(s, 0.0);
            for q in 0..p {
                let th = 2.0 * PI * q as f64 / p as f64;
                let (sn, cs) = (n as f64 * th).sin_cos();
                let c0 = ring_jets(xi, h, n, false);
                let s0 = ring_jets(xi, h, n, true);
                let mut b = SMatrix::<f64, 6, ELEMENT_DOFS>::zeros();
                for i in 0..8 {
                    // cos-part jets at θ: scale the θ = 0 jets by cos, the θ = π/2n ones
                    // (derivatives of sin) by sin; a sum of the two covers both parts.
                    let mix = |a: &Jet, bj: &Jet| Jet {
                        f: a.f * cs + bj.f * sn,
                        d1: a.d1 * cs + bj.d1 * sn,
                        d2: a.d2 * cs + bj.d2 * sn,
                        d11: a.d11 * cs + bj.d11 * sn,
                        d12: a.d12 * cs + bj.d12 * sn,
                        d22: a.d22 * cs + bj.d22 * sn,
                    };
                    // Part jets at θ from the two stations: a cos part is c0 at θ = 0 and
                    // s0 (its derivative pattern) at π/2n, so f(θ) = c0 cos + s0 sin.
                    let j = mix(&c0[i], &s0[i]);
                    for (field, col) in [
                        (FIELD_U, strains(&met, &j, &z, &z)),
                        (FIELD_V, strains(&met, &z, &j, &z)),
                        (FIELD_W, strains(&met, &z, &z, &j)),
                    ] {
                        b.set_column(ring_dof(i, field), &SMatrix::<f64, 6, 1>::from(col));
                    }
                }
                let w = wx * 0.5 * h * met.a1 * met.a2 * 2.0 * PI / p as f64;
                k.gemm_tr(w, &b, &(c * b), 1.0);
            }
        }
        let scale = k.abs().max();
        assert!((got.k.as_ref() - k).abs().max() < 1e-12 * scale);
    }
}
