//! Prestress references: thermal resultants by classical lamination theory, Navier's
//! buckling loads of simply supported specially orthotropic plates, and the plate Ritz
//! ([`super::ritz_plate`]) with its own geometric stiffness for buckling and prestressed
//! flutter. Nothing of the core crate is used.
//!
//! A uniform membrane prestress (N11, N22, N12) adds U_G = ½ ∫ [N11 w_x² + N22 w_y² +
//! 2 N12 w_x w_y] dA: on the Ritz functions X_i(x) Y_j(y) of w it is a sum of Kronecker
//! products of the 1-D integrals ∫ X_i′ X_k′, ∫ X_i X_k, ∫ X_i′ X_k (and in y), exact by
//! Gauss–Legendre. Buckling: the largest θ = 1/μ of L⁻¹ (−K_G) L⁻ᵀ, K = L Lᵀ.

use super::Wall;
use super::numerics::{Coalescence, sym_gen_eig};
use super::ritz_plate::{PlateRitz, integrals_1d};
use faer::Mat;
use std::f64::consts::PI;

/// Thermal force resultant N_T = Σ Q̄ ᾱ t ΔT of equal-thickness plies of one material
/// (E1, E2, G12, ν12; angles in degrees; the moment of a symmetric stacking vanishes),
/// written out here as each ply's principal stress Q α (no shear there) rotated to the
/// plate axes (G12 does not enter).
pub fn thermal_force(
    (e1, e2, _g12, nu12): (f64, f64, f64, f64),
    (alpha1, alpha2): (f64, f64),
    angles_deg: &[f64],
    h: f64,
    delta_t: f64,
) -> [f64; 3] {
    let nu21 = nu12 * e2 / e1;
    let den = 1.0 - nu12 * nu21;
    let (q11, q22, q12) = (e1 / den, e2 / den, nu12 * e2 / den);
    let t = h / angles_deg.len() as f64;
    let mut n = [0.0; 3];
    for &ang in angles_deg {
        let (s, c) = ang.to_radians().sin_cos();
        // the ply's expansion in the plate axes (engineering shear) and its stress σ = Q̄ ᾱ
        // by rotating the principal stress back: σ_x = c² σ1 + s² σ2, σ_xy = s c (σ1 − σ2)
        let s1 = q11 * alpha1 + q12 * alpha2;
        let s2 = q12 * alpha1 + q22 * alpha2;
        let sig = [
            c * c * s1 + s * s * s2,
            s * s * s1 + c * c * s2,
            s * c * (s1 - s2),
        ];
        for i in 0..3 {
            n[i] += sig[i] * t * delta_t;
        }
    }
    n
}

/// Navier: the least factor μ by which the uniform compression (N11, N22) (negative =
/// compression) buckles a simply supported specially orthotropic a × b plate,
/// min over (m, n) of π² [D11 p⁴ + 2 (D12 + 2 D66) p² q² + D22 q⁴] / (−N11 p² − N22 q²),
/// p = m/a, q = n/b, over the (m, n) that the load compresses; m, n ≤ 40.
pub fn navier_buckling_factor(wall: &Wall, a: f64, b: f64, n11: f64, n22: f64) -> f64 {
    let d = &wall.d;
    let mut best = f64::INFINITY;
    for m in 1..=40 {
        for n in 1..=40 {
            let (p, q) = (m as f64 / a, n as f64 / b);
            let load = -n11 * p * p - n22 * q * q;
            if load <= 0.0 {
                continue;
            }
            let stiff = d[0][0] * p.powi(4)
                + 2.0 * (d[0][1] + 2.0 * d[2][2]) * p * p * q * q
                + d[1][1] * q.powi(4);
            best = best.min(PI * PI * stiff / load);
        }
    }
    best
}

/// The geometric stiffness of the uniform membrane state `n` = (N11, N22, N12) on the w
/// functions of `r` (a plate Ritz of p × p functions per field, all edges clamped or all
/// simply supported), in the layout of `r.k`.
pub fn plate_geometric(r: &PlateRitz, clamped: bool, n: [f64; 3]) -> Mat<f64> {
    let nd = r.dofs.len();
    let pp = nd / r.fields.len();
    let p = (pp as f64).sqrt().round() as usize;
    let e = if clamped { 2 } else { 1 };
    let ix = integrals_1d(r.a, p, [e, e, e]);
    let iy = integrals_1d(r.b, p, [e, e, e]);
    // the w block: field index 2 in integrals_1d's layout, offset of W in r's DOFs
    let w = 2;
    let off = r.dofs.iter().position(|d| d.0 == w).expect("w is kept");
    let mut kg = Mat::<f64>::zeros(nd, nd);
    let terms = [
        (n[0], (1, 1), (0, 0)),
        (n[1], (0, 0), (1, 1)),
        (n[2], (1, 0), (0, 1)),
        (n[2], (0, 1), (1, 0)),
    ];
    for (coef, (xa, xb), (ya, yb)) in terms {
        if coef == 0.0 {
            continue;
        }
        let (mx, my) = (&ix[w][w][xa][xb], &iy[w][w][ya][yb]);
        for i in 0..p {
            for j in 0..p {
                for k in 0..p {
                    for l in 0..p {
                        kg[(off + i * p + j, off + k * p + l)] += coef * mx[(i, k)] * my[(j, l)];
                    }
                }
            }
        }
    }
    kg
}

/// The lowest `count` positive buckling factors μ of (K + μ K_G) φ = 0 (K positive
/// definite): 1/θ for the largest θ > 0 of L⁻¹ (−K_G) L⁻ᵀ.
pub fn buckling_factors(k: &Mat<f64>, kg: &Mat<f64>, count: usize) -> Vec<f64> {
    let minus_kg = Mat::<f64>::from_fn(kg.nrows(), kg.ncols(), |i, j| -kg[(i, j)]);
    // −K_G φ = θ K φ, ascending θ.
    let (theta, _) = sym_gen_eig(&minus_kg, k);
    let top = theta.iter().map(|t| t.abs()).fold(0.0, f64::max);
    theta
        .iter()
        .rev()
        .copied()
        .take_while(|&t| t > 1e-12 * top)
        .take(count)
        .map(|t| 1.0 / t)
        .collect()
}

/// The lowest buckling factors of the uniform state `n` on a plate (Ritz, p × p
/// functions per field).
pub fn plate_buckling(
    wall: &Wall,
    a: f64,
    b: f64,
    clamped: bool,
    p: usize,
    n: [f64; 3],
    count: usize,
) -> Vec<f64> {
    let r = PlateRitz::new(wall, a, b, clamped, p, 0.0);
    let kg = plate_geometric(&r, clamped, n);
    buckling_factors(&r.k, &kg, count)
}

/// Undamped flutter (the first coalescence, as [`super::ritz_plate::plate_flutter_modes`])
/// of the plate prestressed by the uniform state `n`: the Ritz of K + K_G + β Ka, flow at
/// ψ degrees from x.
pub fn prestressed_plate_flutter(
    wall: &Wall,
    a: f64,
    b: f64,
    clamped: bool,
    p: usize,
    flow_angle_deg: f64,
    n: [f64; 3],
) -> Option<Coalescence> {
    let r = PlateRitz::new(wall, a, b, clamped, p, flow_angle_deg);
    let kg = plate_geometric(&r, clamped, n);
    let prestressed = PlateRitz { k: &r.k + &kg, ..r };
    prestressed.flutter_at_least(wall, flow_angle_deg, None, 0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::super::rigidity;
    use super::*;

    /// The Ritz buckling loads of simply supported plates converge to Navier's: isotropic
    /// k = 4 at a/b = 1 and 2, a cross-ply [0/90]s one at a/b = 1.5, biaxial compression.
    #[test]
    fn ritz_buckling_matches_navier() {
        let iso = Wall::isotropic(70e9, 0.3, 2700.0, 0.002);
        let d = rigidity(70e9, 0.3, 0.002);
        for ab in [1.0, 2.0] {
            let mu = plate_buckling(&iso, ab, 1.0, false, 10, [-1.0, 0.0, 0.0], 1)[0];
            let k = mu / (PI * PI * d);
            println!("SS isotropic a/b = {ab}: k = {k:.10}");
            assert!((k / 4.0 - 1.0).abs() < 1e-9, "k = {k}");
        }
        let cross = Wall::from_plies(
            181e9,
            10.3e9,
            7.17e9,
            0.28,
            1600.0,
            &[0.0, 90.0, 90.0, 0.0],
            0.004,
        );
        for n in [[-1.0, 0.0, 0.0], [-1.0, -0.5, 0.0]] {
            let mu = plate_buckling(&cross, 1.5, 1.0, false, 12, n, 1)[0];
            let nav = navier_buckling_factor(&cross, 1.5, 1.0, n[0], n[1]);
            println!("SS [0/90]s 1.5 x 1 under {n:?}: Ritz {mu:.8e}, Navier {nav:.8e}");
            assert!((mu / nav - 1.0).abs() < 1e-8);
        }
    }

    /// The clamped isotropic square plate in uniaxial compression: k = 10.07 (Levy;
    /// Timoshenko & Gere), converged in p.
    #[test]
    fn clamped_square_plate_k() {
        let iso = Wall::isotropic(70e9, 0.3, 2700.0, 0.002);
        let d = rigidity(70e9, 0.3, 0.002);
        let k = |p| plate_buckling(&iso, 1.0, 1.0, true, p, [-1.0, 0.0, 0.0], 1)[0] / (PI * PI * d);
        let (k10, k14) = (k(10), k(14));
        println!("clamped square plate: k = {k10:.8} (p = 10), {k14:.8} (p = 14)");
        assert!((k14 - 10.07).abs() < 0.005);
        assert!((k10 / k14 - 1.0).abs() < 1e-6);
    }

    /// Isotropic thermal resultant: N_T = E α h ΔT / (1 − ν) in both directions, no shear.
    #[test]
    fn isotropic_thermal_force() {
        let (e, nu) = (70e9, 0.3);
        let n = thermal_force((e, e, e / 2.6, nu), (2.3e-5, 2.3e-5), &[0.0], 0.002, 10.0);
        let want = e * 2.3e-5 * 0.002 * 10.0 / (1.0 - nu);
        assert!((n[0] / want - 1.0).abs() < 1e-12 && (n[1] / want - 1.0).abs() < 1e-12);
        assert!(n[2].abs() < 1e-9 * want);
    }
}
