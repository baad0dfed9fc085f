//! Independent semi-analytical reference solutions (no finite elements).
//!
//! Everything here takes the wall stiffness as plain data ([`Wall`]) and uses none of the core
//! crate's element, assembly or flutter code, so the FE results can be tested against it:
//!
//! - [`beam`]: static divergence of a panel in cylindrical bending, closed form;
//! - [`navier`]: simply supported specially orthotropic plate, closed form;
//! - [`cylinder`]: simply supported (Hoff S2) circular cylinder, Sanders–Koiter, exact 3×3;
//! - [`ritz_shell`]: Ritz along the generator for cylinders and cones (cos nθ exact), free
//!   vibration and piston-theory flutter;
//! - [`ritz_panel`]: simply supported (SS2) cross-ply shallow curved panel, exact double
//!   Fourier series, free vibration per (m, n) and flutter by Galerkin over m;
//! - [`ritz_plate`]: Ritz for rectangular plates with a general laminate, free vibration and
//!   flutter at any flow angle;
//! - [`damping`]: Routh–Hurwitz for two-mode damped systems, closed-form and first-order
//!   limits of the damped boundary as the damping vanishes;
//! - [`required_damping`]: the flutter boundary by required structural damping (V-g):
//!   g = |Im λ| / Re λ of Ω² + β K̄a by a uniform scan and bisection, with the pair's onset and
//!   the humps below it, for the Ritz models; two-mode closed forms against stiffness damping;
//! - [`prestress`]: thermal resultants, Navier buckling loads, and the plate Ritz with its own
//!   geometric stiffness for buckling and prestressed flutter; the cylinder's axial buckling
//!   is [`cylinder::cylinder_ss_axial_buckling`];
//! - [`numerics`]: Gauss–Legendre, bubble-weighted Jacobi bases, eigen-solvers and the
//!   undamped coalescence search shared by the Ritz modules.

pub mod beam;
pub mod cylinder;
pub mod damping;
pub mod navier;
pub mod numerics;
pub mod prestress;
pub mod required_damping;
pub mod ritz_panel;
pub mod ritz_plate;
pub mod ritz_shell;

/// Wall stiffness as plain data: N = A ε + B κ, M = B ε + D κ with γ12 and 2κ12 as the shear
/// entries; `i0` is the mass per unit area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wall {
    /// Extensional stiffness A.
    pub a: [[f64; 3]; 3],
    /// Coupling stiffness B.
    pub b: [[f64; 3]; 3],
    /// Bending stiffness D.
    pub d: [[f64; 3]; 3],
    /// Mass per unit area.
    pub i0: f64,
}

impl Wall {
    /// Homogeneous isotropic wall of thickness h.
    pub fn isotropic(e: f64, nu: f64, rho: f64, h: f64) -> Self {
        let g = e / (2.0 * (1.0 + nu));
        Self::from_plies(e, e, g, nu, rho, &[0.0], h)
    }

    /// Laminate of equal-thickness plies of one orthotropic material (angles in degrees, bottom
    /// z = −h/2 first), by classical lamination theory written out here independently of the
    /// core crate.
    pub fn from_plies(
        e1: f64,
        e2: f64,
        g12: f64,
        nu12: f64,
        rho: f64,
        angles_deg: &[f64],
        h: f64,
    ) -> Self {
        let nu21 = nu12 * e2 / e1;
        let den = 1.0 - nu12 * nu21;
        let (q11, q22, q12, q66) = (e1 / den, e2 / den, nu12 * e2 / den, g12);
        let t = h / angles_deg.len() as f64;
        let mut w = Self {
            a: [[0.0; 3]; 3],
            b: [[0.0; 3]; 3],
            d: [[0.0; 3]; 3],
            i0: rho * h,
        };
        for (k, &ang) in angles_deg.iter().enumerate() {
            let th = ang.to_radians();
            let (c, s) = (th.cos(), th.sin());
            let (c2, s2) = (c * c, s * s);
            let qb11 = q11 * c2 * c2 + 2.0 * (q12 + 2.0 * q66) * s2 * c2 + q22 * s2 * s2;
            let qb22 = q11 * s2 * s2 + 2.0 * (q12 + 2.0 * q66) * s2 * c2 + q22 * c2 * c2;
            let qb12 = (q11 + q22 - 4.0 * q66) * s2 * c2 + q12 * (s2 * s2 + c2 * c2);
            let qb66 = (q11 + q22 - 2.0 * q12 - 2.0 * q66) * s2 * c2 + q66 * (s2 * s2 + c2 * c2);
            let qb16 = (q11 - q12 - 2.0 * q66) * s * c2 * c + (q12 - q22 + 2.0 * q66) * s2 * s * c;
            let qb26 = (q11 - q12 - 2.0 * q66) * s2 * s * c + (q12 - q22 + 2.0 * q66) * s * c2 * c;
            let q = [[qb11, qb12, qb16], [qb12, qb22, qb26], [qb16, qb26, qb66]];
            let z0 = -0.5 * h + k as f64 * t;
            let z1 = z0 + t;
            for i in 0..3 {
                for j in 0..3 {
                    w.a[i][j] += q[i][j] * (z1 - z0);
                    w.b[i][j] += q[i][j] * (z1 * z1 - z0 * z0) / 2.0;
                    w.d[i][j] += q[i][j] * (z1.powi(3) - z0.powi(3)) / 3.0;
                }
            }
        }
        w
    }

    /// The 6×6 matrix [[A, B], [B, D]] acting on (ε1, ε2, γ12, κ1, κ2, 2κ12).
    pub fn abd6(&self) -> [[f64; 6]; 6] {
        let mut c = [[0.0; 6]; 6];
        for i in 0..3 {
            for j in 0..3 {
                c[i][j] = self.a[i][j];
                c[i][j + 3] = self.b[i][j];
                c[i + 3][j] = self.b[i][j];
                c[i + 3][j + 3] = self.d[i][j];
            }
        }
        c
    }

    /// As [`Wall::abd6`] with the shear–extension/twist couplings (the 16 and 26 entries of A,
    /// B and D) set to zero: what a cos nθ / sin nθ or sin/cos-separable solution can represent.
    pub fn abd6_specially_orthotropic(&self) -> [[f64; 6]; 6] {
        let mut c = self.abd6();
        for (i, j) in [
            (0, 2),
            (1, 2),
            (0, 5),
            (1, 5),
            (3, 2),
            (4, 2),
            (3, 5),
            (4, 5),
        ] {
            c[i][j] = 0.0;
            c[j][i] = 0.0;
        }
        c
    }

    /// Largest |B_ij| relative to the largest |A_ij| · thickness scale √(12 D11 / A11).
    pub fn coupling_ratio(&self) -> f64 {
        let bmax = self.b.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
        let h = (12.0 * self.d[0][0] / self.a[0][0]).sqrt();
        bmax / (self.a[0][0] * h)
    }

    /// Largest 16/26 entry of A, B, D relative to the corresponding 11 entry (0 for isotropic
    /// and cross-ply walls).
    pub fn shear_coupling_ratio(&self) -> f64 {
        let mut r = 0.0f64;
        for m in [&self.a, &self.d] {
            r = r.max(m[0][2].abs() / m[0][0]).max(m[1][2].abs() / m[0][0]);
        }
        let h = (12.0 * self.d[0][0] / self.a[0][0]).sqrt();
        r.max(self.b[0][2].abs() / (self.a[0][0] * h))
            .max(self.b[1][2].abs() / (self.a[0][0] * h))
    }
}

/// Flexural rigidity E h³ / (12 (1 − ν²)).
pub fn rigidity(e: f64, nu: f64, h: f64) -> f64 {
    e * h.powi(3) / (12.0 * (1.0 - nu * nu))
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeroshell::laminate::{Laminate, Material};

    #[test]
    fn own_clt_matches_isotropic_closed_form() {
        let (e, nu, h) = (7.0e10, 0.3, 0.002);
        let w = Wall::isotropic(e, nu, 2700.0, h);
        let d = rigidity(e, nu, h);
        assert!((w.d[0][0] - d).abs() < 1e-12 * d);
        assert!((w.d[0][1] - nu * d).abs() < 1e-12 * d);
        assert!((w.d[2][2] - 0.5 * (1.0 - nu) * d).abs() < 1e-12 * d);
        assert!((w.a[0][0] - e * h / (1.0 - nu * nu)).abs() < 1e-9 * w.a[0][0]);
        assert!(w.coupling_ratio() < 1e-14);
        assert!((w.i0 - 2700.0 * h).abs() < 1e-15);
    }

    /// Cross-check of this module's CLT against the core crate's (both must agree; a failure
    /// means one of the two is wrong).
    #[test]
    fn own_clt_matches_core_laminate() {
        let (e1, e2, g12, nu12, rho) = (31e6, 2.7e6, 0.75e6, 0.28, 0.192e-3);
        let mat = Material::new(e1, e2, g12, nu12, rho).unwrap();
        for angles in [
            vec![0.0, 90.0],
            vec![0.0, 45.0, -45.0, 90.0, 90.0, -45.0, 45.0, 0.0],
            vec![30.0, -60.0, 10.0],
        ] {
            let lam = Laminate::from_angles(mat, &angles, 0.1).unwrap();
            let abd = lam.abd();
            let w = Wall::from_plies(e1, e2, g12, nu12, rho, &angles, 0.1);
            let sa = abd.a[(0, 0)];
            let sd = abd.d[(0, 0)];
            for i in 0..3 {
                for j in 0..3 {
                    assert!(
                        (abd.a[(i, j)] - w.a[i][j]).abs() < 1e-10 * sa,
                        "A{i}{j} {angles:?}"
                    );
                    assert!(
                        (abd.b[(i, j)] - w.b[i][j]).abs() < 1e-10 * sa * 0.1,
                        "B{i}{j} {angles:?}"
                    );
                    assert!(
                        (abd.d[(i, j)] - w.d[i][j]).abs() < 1e-10 * sd,
                        "D{i}{j} {angles:?}"
                    );
                }
            }
            assert!((lam.areal_density() - w.i0).abs() < 1e-12 * w.i0);
        }
    }
}
