//! Simply supported shallow curved panel (cylindrical, spherical or doubly curved), cross-ply
//! wall, exact double-Fourier (Navier-type) solution: free vibration in closed form per
//! (m, n) and first-order piston-theory flutter by Galerkin over m at fixed n.
//!
//! Surface: α1 = x ∈ [0, a], α2 = y ∈ [0, b], A1 = A2 = 1, constant curvatures k1 = 1/R1,
//! k2 = 1/R2 (shallow panel: formulation.md's "doubly curved shallow panel"; a cylindrical
//! panel with its axis along x is k1 = 0, k2 = 1/R). Sanders–Koiter kinematics of
//! formulation.md with A1 = A2 = 1:
//!
//! ε1 = u_x + k1 w, ε2 = v_y + k2 w, γ = v_x + u_y,
//! κ1 = −w_xx + k1 u_x, κ2 = −w_yy + k2 v_y,
//! 2κ12 = −2w_xy + ½(3k2 − k1) v_x + ½(3k1 − k2) u_y
//!
//! (`donnell = true` drops the u, v terms of the curvatures).
//!
//! Edges ("SS2" in the panel literature; the core's `EdgeCondition::SimplySupported`):
//! x = 0, a: w = v = 0, u free (N1 = M1 = 0 natural); y = 0, b: w = u = 0, v free. With
//! u = U cos px sin qy, v = V sin px cos qy, w = W sin px sin qy (p = mπ/a, q = nπ/b) the normal
//! strains and curvatures vary as sin px sin qy and the shear ones as cos px cos qy, and every
//! (m, n) decouples: the solution is exact when A16 = A26 = B16 = B26 = D16 = D26 = 0 (cross-ply
//! walls, symmetric or not; B11 = −B22 of [0/90] is allowed). Those entries are ignored.
//! In-plane inertia is included, rotary inertia is not (as in the core).
//!
//! Flutter (flow along +x, ψ = 0, no damping, no curvature correction): the load −β w_x
//! couples sin px of different m (m + m' odd) at the same n, so each n is a Galerkin problem in
//! m = 1..=M with the full (U, V, W) of each m, solved with [`ModalFlutter`] on the whole
//! Ritz space; the panel's β_cr is the minimum over n.

use super::Wall;
use super::numerics::{Coalescence, ModalFlutter, sym_gen_eig_lowest};
use faer::Mat;
use nalgebra::{Matrix3, SymmetricEigen};
use std::f64::consts::PI;

/// A shallow panel a × b with constant curvatures k1 = 1/R1 (along x) and k2 = 1/R2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PanelGeom {
    /// Length a (along x, the flow direction).
    pub a: f64,
    /// Width b.
    pub b: f64,
    /// Curvature 1/R1 of the x lines (0 for a cylindrical panel with its axis along x).
    pub k1: f64,
    /// Curvature 1/R2 of the y lines.
    pub k2: f64,
    /// Donnell instead of Sanders–Koiter curvatures.
    pub donnell: bool,
}

impl PanelGeom {
    /// Cylindrical panel, axis along x, radius r, Sanders–Koiter.
    pub fn cylindrical(a: f64, b: f64, r: f64) -> Self {
        Self {
            a,
            b,
            k1: 0.0,
            k2: 1.0 / r,
            donnell: false,
        }
    }

    /// Shallow spherical panel of radius r (k1 = k2 = 1/r), Sanders–Koiter.
    pub fn spherical(a: f64, b: f64, r: f64) -> Self {
        Self {
            a,
            b,
            k1: 1.0 / r,
            k2: 1.0 / r,
            donnell: false,
        }
    }

    /// The 6×3 map from (U, V, W) to the amplitudes of (ε1, ε2, γ, κ1, κ2, 2κ12).
    fn strain_map(&self, m: usize, n: usize) -> [[f64; 3]; 6] {
        let p = m as f64 * PI / self.a;
        let q = n as f64 * PI / self.b;
        let (k1, k2) = (self.k1, self.k2);
        let s = if self.donnell { 0.0 } else { 1.0 };
        let c2 = 0.5 * (3.0 * k2 - k1) * s;
        let c1 = 0.5 * (3.0 * k1 - k2) * s;
        [
            [-p, 0.0, k1],
            [0.0, -q, k2],
            [q, p, 0.0],
            [-s * k1 * p, 0.0, p * p],
            [0.0, -s * k2 * q, q * q],
            [c1 * q, c2 * p, -2.0 * p * q],
        ]
    }

    /// The 3×3 stiffness of one (m, n) per unit of ab/4 (the integral of sin² sin² and of
    /// cos² cos² over the panel).
    fn k3(&self, wall: &Wall, m: usize, n: usize) -> Matrix3<f64> {
        let g = self.strain_map(m, n);
        let c = wall.abd6_specially_orthotropic();
        let mut kk = Matrix3::<f64>::zeros();
        for i in 0..3 {
            for j in 0..3 {
                let mut s = 0.0;
                for (pp, cp) in c.iter().enumerate() {
                    for (qq, cpq) in cp.iter().enumerate() {
                        s += g[pp][i] * cpq * g[qq][j];
                    }
                }
                kk[(i, j)] = s;
            }
        }
        kk
    }
}

/// The three frequencies ω (rad/s, ascending) of the (m, n) family; the lowest is the
/// transverse (w-dominated) one for thin panels.
pub fn panel_mn_frequencies(wall: &Wall, g: &PanelGeom, m: usize, n: usize) -> [f64; 3] {
    assert!(m >= 1 && n >= 1, "m, n >= 1 required");
    let ev = SymmetricEigen::new(g.k3(wall, m, n) / wall.i0).eigenvalues;
    let mut w = [
        ev[0].max(0.0).sqrt(),
        ev[1].max(0.0).sqrt(),
        ev[2].max(0.0).sqrt(),
    ];
    w.sort_by(f64::total_cmp);
    w
}

/// The lowest `count` frequencies (rad/s, ascending) with their (m, n), over m, n ≤ `max_wave`,
/// lowest root of each (m, n).
pub fn panel_frequencies(
    wall: &Wall,
    g: &PanelGeom,
    count: usize,
    max_wave: usize,
) -> Vec<(f64, usize, usize)> {
    let mut w: Vec<(f64, usize, usize)> = (1..=max_wave)
        .flat_map(|m| (1..=max_wave).map(move |n| (m, n)))
        .map(|(m, n)| (panel_mn_frequencies(wall, g, m, n)[0], m, n))
        .collect();
    w.sort_by(|x, y| x.0.total_cmp(&y.0));
    w.truncate(count);
    w
}

/// K, M and Ka (per unit β, ∫ w δw_x… as in formulation.md: Ka_ij = ∫ N_i ∂1N_j dA) of the
/// n-th family with m = 1..=mmax, unknowns ordered (U_m, V_m, W_m) per m. Common factors are
/// kept exact so that β comes out dimensional.
pub(crate) fn family_matrices(wall: &Wall, g: &PanelGeom, n: usize, mmax: usize) -> [Mat<f64>; 3] {
    let dim = 3 * mmax;
    let area4 = g.a * g.b / 4.0;
    let mut k = Mat::<f64>::zeros(dim, dim);
    let mut mm = Mat::<f64>::zeros(dim, dim);
    let mut ka = Mat::<f64>::zeros(dim, dim);
    for m in 1..=mmax {
        let k3 = g.k3(wall, m, n);
        let o = 3 * (m - 1);
        for i in 0..3 {
            mm[(o + i, o + i)] = wall.i0 * area4;
            for j in 0..3 {
                k[(o + i, o + j)] = k3[(i, j)] * area4;
            }
        }
    }
    // Ka[W_m', W_m] = ∫ sin p'x sin qy · p cos px sin qy = (b/2) m m' (1 − (−1)^{m+m'})/(m'² − m²).
    for mp in 1..=mmax {
        for m in 1..=mmax {
            if (m + mp) % 2 == 1 {
                let (mf, mpf) = (m as f64, mp as f64);
                ka[(3 * (mp - 1) + 2, 3 * (m - 1) + 2)] =
                    0.5 * g.b * mf * mpf * 2.0 / (mpf * mpf - mf * mf);
            }
        }
    }
    [k, mm, ka]
}

/// The first coalescence of the n-th family (Galerkin over m = 1..=mmax), with β dimensional;
/// `None` if nothing coalesces. The modal system keeps the natural modes of the family with
/// ω² ≤ 1e4 ω1² (all the transverse ones of interest; the in-plane ones, far higher, are left
/// out: kept, their ω² up to 1e7 times ω1² would swamp the small eigenvalues of the
/// nonsymmetric solve in round-off; leaving them out changes β_cr by O(ω1²/ω²) ≤ 1e-4).
pub fn panel_flutter_n(wall: &Wall, g: &PanelGeom, n: usize, mmax: usize) -> Option<Coalescence> {
    panel_flutter_n_at_least(wall, g, n, mmax, 0.0)
}

/// As [`panel_flutter_n`], the first coalescence of strength at least `min_strength`
/// ([`ModalFlutter::coalescence_at_least`]; 0: of any strength).
pub fn panel_flutter_n_at_least(
    wall: &Wall,
    g: &PanelGeom,
    n: usize,
    mmax: usize,
    min_strength: f64,
) -> Option<Coalescence> {
    let [k, m, ka] = family_matrices(wall, g, n, mmax);
    let (lam, _) = sym_gen_eig_lowest(&k, &m, 3 * mmax);
    let keep = lam.iter().filter(|&&l| l <= 1e4 * lam[0]).count();
    let sys = ModalFlutter::new(&k, &m, &ka, Some(keep));
    // scale: the β of a pinned strip of the lowest family, D11 π³/a³ (any rough value works)
    let scale = wall.d[0][0] * PI.powi(3) / g.a.powi(3);
    sys.coalescence_at_least(usize::MAX, scale, min_strength, f64::INFINITY)
}

/// The panel's β_cr: the minimum over n = 1..=nmax of [`panel_flutter_n`], with that n.
pub fn panel_flutter(
    wall: &Wall,
    g: &PanelGeom,
    nmax: usize,
    mmax: usize,
) -> Option<(f64, usize, Coalescence)> {
    panel_flutter_at_least(wall, g, nmax, mmax, 0.0)
}

/// As [`panel_flutter`], over [`panel_flutter_n_at_least`].
pub fn panel_flutter_at_least(
    wall: &Wall,
    g: &PanelGeom,
    nmax: usize,
    mmax: usize,
    min_strength: f64,
) -> Option<(f64, usize, Coalescence)> {
    (1..=nmax)
        .filter_map(|n| {
            panel_flutter_n_at_least(wall, g, n, mmax, min_strength).map(|c| (c.beta, n, c))
        })
        .min_by(|x, y| x.0.total_cmp(&y.0))
}

#[cfg(test)]
mod tests {
    use super::super::navier::navier_omega;
    use super::super::numerics::frequencies;
    use super::super::{Wall, rigidity};
    use super::*;

    fn as4(angles: &[f64], h: f64) -> Wall {
        Wall::from_plies(21e6, 1.4e6, 0.6e6, 0.3, 0.1475e-3, angles, h)
    }

    /// Flat limit: the transverse root tends to Navier's plate value (the in-plane roots
    /// decouple exactly for a symmetric wall).
    #[test]
    fn flat_limit_is_navier() {
        let wall = as4(&[0.0, 90.0, 90.0, 0.0], 0.01);
        let g = PanelGeom::cylindrical(10.0, 10.0, 1e12);
        for (m, n) in [(1, 1), (2, 1), (1, 3), (4, 5)] {
            let w = panel_mn_frequencies(&wall, &g, m, n)[0];
            let nav = navier_omega(&wall, 10.0, 10.0, m, n);
            assert!((w / nav - 1.0).abs() < 1e-9, "({m},{n}): {w} vs {nav}");
        }
    }

    /// Isotropic shallow cylindrical panel, Donnell: the classical closed form
    /// ω² i0 = D (p² + q²)² + E h k2² p⁴ / (p² + q²)² (in-plane inertia neglected there, so
    /// agreement to the in-plane inertia effect, ≪ 1e-3 for a thin panel).
    #[test]
    fn isotropic_donnell_closed_form() {
        let (e, nu, rho, h) = (1e7, 0.3, 2.5e-4, 0.01);
        let wall = Wall::isotropic(e, nu, rho, h);
        let d = rigidity(e, nu, h);
        let mut g = PanelGeom::cylindrical(10.0, 10.0, 200.0);
        g.donnell = true;
        for (m, n) in [(1, 1), (1, 2), (1, 4), (2, 3)] {
            let (p, q) = (m as f64 * PI / 10.0, n as f64 * PI / 10.0);
            let s = p * p + q * q;
            let w2 = (d * s * s + e * h / 200f64.powi(2) * p.powi(4) / (s * s)) / wall.i0;
            let w = panel_mn_frequencies(&wall, &g, m, n)[0];
            let r = (w / w2.sqrt() - 1.0).abs();
            println!("Donnell ({m},{n}): {w:.4} vs {:.4}, rel {r:.2e}", w2.sqrt());
            assert!(r < 1e-3, "({m},{n}): {w} vs {}", w2.sqrt());
        }
    }

    /// The assembled family matrices reproduce the per-(m, n) closed form (block diagonal).
    #[test]
    fn family_matrices_reproduce_closed_form() {
        let wall = as4(&[0.0, 90.0], 0.01);
        let g = PanelGeom::spherical(10.0, 10.0, 200.0);
        let [k, m, _] = family_matrices(&wall, &g, 3, 6);
        let all = frequencies(&k, &m, 18);
        let mut closed: Vec<f64> = (1..=6)
            .flat_map(|mm| panel_mn_frequencies(&wall, &g, mm, 3))
            .collect();
        closed.sort_by(f64::total_cmp);
        for (a, b) in all.iter().zip(&closed) {
            assert!((a / b - 1.0).abs() < 1e-8, "{a} vs {b}");
        }
    }

    /// Flat isotropic square plate: β_cr from the n = 1 family reproduces Dowell's
    /// λ_cr = β a³/D ≈ 512.6 (modes (1,1)–(2,1)), and the minimum over n is at n = 1.
    #[test]
    fn flat_isotropic_plate_flutter_is_dowell() {
        let (e, nu, rho, h) = (1e7, 0.3, 2.5e-4, 0.1);
        let wall = Wall::isotropic(e, nu, rho, h);
        let g = PanelGeom::cylindrical(10.0, 10.0, 1e12);
        let (beta, n, c) = panel_flutter(&wall, &g, 4, 16).unwrap();
        let lam = beta * 1000.0 / rigidity(e, nu, h);
        println!(
            "flat plate: lambda_cr {lam:.3} at n = {n}, pair {:?}",
            c.pair
        );
        assert_eq!(n, 1);
        assert!((lam / 512.6 - 1.0).abs() < 2e-3, "{lam}");
    }

    /// Per-n flutter of the panels of the FE tests (diagnostic; run with --ignored --nocapture).
    #[test]
    #[ignore]
    fn per_n_flutter_listing() {
        for (sph, angles) in [(false, vec![0.0, 90.0, 90.0, 0.0]), (true, vec![0.0, 90.0])] {
            for h in [0.1, 0.01] {
                let wall = as4(&angles, h);
                let g = if sph {
                    PanelGeom::spherical(10.0, 10.0, 200.0)
                } else {
                    PanelGeom::cylindrical(10.0, 10.0, 200.0)
                };
                for mmax in [3, 4, 5, 6, 8, 20] {
                    let v: Vec<String> = (1..=10)
                        .map(|n| {
                            panel_flutter_n(&wall, &g, n, mmax)
                                .map_or("-".into(), |c| format!("{n}:{:.5e}{:?}", c.beta, c.pair))
                        })
                        .collect();
                    println!("sph {sph} {angles:?} h {h} M {mmax}: {}", v.join(" "));
                }
            }
        }
    }
}
