//! Bicubic Hermite shape functions (seed eq. 2) and their derivatives in (α1, α2).
//!
//! 1-D: G_i(ξ) = ¼(−ξ_i ξ³ + 3ξ_i ξ + 2), H_i(ξ) = ¼(ξ³ + ξ_i ξ² − ξ − ξ_i), ξ_i = ∓1.
//! H is scaled by h/2 so its nodal slope is d/dα = 1.

/// A shape function's value and derivatives in the surface parameters.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[allow(missing_docs)]
pub(crate) struct Jet {
    pub(crate) f: f64,
    pub(crate) d1: f64,
    pub(crate) d2: f64,
    pub(crate) d11: f64,
    pub(crate) d22: f64,
    pub(crate) d12: f64,
}

/// The 16 shape-function jets of one field, indexed `node * 4 + k`.
pub(crate) type ShapeJets = [Jet; 16];

/// 1-D Hermite functions of node side `s` (0: ξ = −1, 1: ξ = +1), component `k`
/// (0 value, 1 slope): (N, dN/dα, d²N/dα²) for element length `h`.
pub(crate) fn hermite_1d(s: usize, k: usize, xi: f64, h: f64) -> [f64; 3] {
    let xs = if s == 0 { -1.0 } else { 1.0 };
    let j = 2.0 / h; // dξ/dα
    if k == 0 {
        let f = 0.25 * (-xs * xi.powi(3) + 3.0 * xs * xi + 2.0);
        let d = 0.25 * (-3.0 * xs * xi * xi + 3.0 * xs);
        let dd = 0.25 * (-6.0 * xs * xi);
        [f, d * j, dd * j * j]
    } else {
        let c = 0.5 * h;
        let f = 0.25 * (xi.powi(3) + xs * xi * xi - xi - xs);
        let d = 0.25 * (3.0 * xi * xi + 2.0 * xs * xi - 1.0);
        let dd = 0.25 * (6.0 * xi + 2.0 * xs);
        [c * f, c * d * j, c * dd * j * j]
    }
}

/// Jets of the 16 bicubic functions at (ξ, η) of an element of size h1 × h2.
/// Component k of a node: 0 → f, 1 → ∂1f, 2 → ∂2f, 3 → ∂12f.
pub(crate) fn shape_jets(xi: f64, eta: f64, h1: f64, h2: f64) -> ShapeJets {
    let mut out = [Jet::default(); 16];
    for node in 0..4 {
        let (sa, sb) = (node % 2, node / 2);
        for k in 0..4 {
            let (kx, ky) = (k % 2, k / 2);
            let gx = hermite_1d(sa, kx, xi, h1);
            let gy = hermite_1d(sb, ky, eta, h2);
            out[node * 4 + k] = Jet {
                f: gx[0] * gy[0],
                d1: gx[1] * gy[0],
                d2: gx[0] * gy[1],
                d11: gx[2] * gy[0],
                d22: gx[0] * gy[2],
                d12: gx[1] * gy[1],
            };
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each function interpolates its own nodal quantity and none of the others.
    #[test]
    fn kronecker_property_at_nodes() {
        let (h1, h2) = (0.7, 1.9);
        for node in 0..4usize {
            let (xi, eta) = (
                if node % 2 == 0 { -1.0 } else { 1.0 },
                if node / 2 == 0 { -1.0 } else { 1.0 },
            );
            let j = shape_jets(xi, eta, h1, h2);
            for (i, s) in j.iter().enumerate() {
                let want = |k: usize| if i == node * 4 + k { 1.0 } else { 0.0 };
                assert!((s.f - want(0)).abs() < 1e-14);
                assert!((s.d1 - want(1)).abs() < 1e-14);
                assert!((s.d2 - want(2)).abs() < 1e-14);
                assert!((s.d12 - want(3)).abs() < 1e-14);
            }
        }
    }

    /// The cubic x³ y³ on [0, h1] × [0, h2] is reproduced exactly from nodal data.
    #[test]
    fn reproduces_bicubic() {
        let (h1, h2) = (0.7, 1.9);
        let f = |x: f64, y: f64| {
            [
                x.powi(3) * y.powi(3),
                3.0 * x * x * y.powi(3),
                3.0 * x.powi(3) * y * y,
                9.0 * x * x * y * y,
            ]
        };
        let (xi, eta) = (0.31, -0.42);
        let (x, y) = ((xi + 1.0) * h1 / 2.0, (eta + 1.0) * h2 / 2.0);
        let j = shape_jets(xi, eta, h1, h2);
        let mut s = Jet::default();
        for node in 0..4 {
            let nv = f((node % 2) as f64 * h1, (node / 2) as f64 * h2);
            for k in 0..4 {
                let g = j[node * 4 + k];
                s.f += g.f * nv[k];
                s.d11 += g.d11 * nv[k];
                s.d12 += g.d12 * nv[k];
            }
        }
        assert!((s.f - x.powi(3) * y.powi(3)).abs() < 1e-12);
        assert!((s.d11 - 6.0 * x * y.powi(3)).abs() < 1e-11);
        assert!((s.d12 - 9.0 * x * x * y * y).abs() < 1e-11);
    }
}
