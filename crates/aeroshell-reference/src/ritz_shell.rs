//! Ritz solution along the generator of a shell of revolution (circular cylinder or cone) with
//! exact circumferential dependence u = U(s) cos nθ, v = V(s) sin nθ, w = W(s) cos nθ.
//!
//! Geometry: semi-vertex angle α (0 for a cylinder), small-end radius r1, generator length L,
//! s ∈ [0, L] from the small end, r(s) = r1 + s sin α; A1 = 1, A2 = r, 1/R1 = 0,
//! 1/R2 = cos α / r, ∂A2/∂s = sin α. The Sanders–Koiter relations of formulation.md become
//! (c = cos α, σ = sin α):
//!
//! - ε1 = u_s, ε2 = (v_θ + σ u + c w)/r, γ = v_s − σ v/r + u_θ/r
//! - β1 = −w_s, β2 = −w_θ/r + c v/r, φ = (r v_s + σ v − u_θ)/(2r)
//! - κ1 = −w_ss, κ2 = ∂θβ2/r + σ β1/r, 2κ12 = r ∂s(β2/r) + ∂θβ1/r + (c/r) φ
//!
//! and with the assumed θ dependence (amplitudes as functions of s):
//!
//! - ε1 = U', ε2 = (nV + σU + cW)/r, γ = V' − σV/r − nU/r
//! - κ1 = −W'', κ2 = n(nW + cV)/r² − σW'/r
//! - 2κ12 = 2nW'/r − 2nσW/r² + (3/2) c V'/r − (3/2) σ c V/r² + c n U/(2r²)
//!
//! (the (3/2) factors come from the v/R2 term in β2 plus the φ term in κ12). Normal strains go
//! as cos nθ, shear strains as sin nθ; ∫cos² = ∫sin² = π (n ≥ 1), so the 16/26 stiffness
//! entries must vanish (isotropic or cross-ply walls) and are ignored.
//!
//! Ritz functions (ξ = 2s/L − 1): bubble-weighted Jacobi polynomials (see
//! [`super::numerics::bubble_basis`]) times the boundary factors
//! - simply supported (S2: v = w = 0, u free): U = Σ, V = (1−ξ²)Σ, W = (1−ξ²)Σ;
//! - clamped (u = v = w = w' = 0): U = (1−ξ²)Σ, V = (1−ξ²)Σ, W = (1−ξ²)²Σ.
//!
//! Piston theory along +s without the curvature correction: f = −β ∂w/∂s, so
//! Ka = β ∫ N_w (∂N_w/∂s)ᵀ r ds dθ and M q̈ + (K + Ka) q = 0.

use super::Wall;
use super::numerics::{Coalescence, ModalFlutter, bubble_basis, frequencies, gauss_legendre};
use faer::Mat;

/// Modes of the truncated system that guides the flutter search (the result is the full
/// system's; see [`ModalFlutter::coalescence_guided`]).
const N_COARSE: usize = 24;

/// Geometry of a cylinder (`semi_vertex_deg` = 0) or conical frustum and its end conditions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShellGeom {
    /// Generator length L.
    pub length: f64,
    /// Small-end radius r1 (the radius of a cylinder).
    pub r1: f64,
    /// Semi-vertex angle α in degrees.
    pub semi_vertex_deg: f64,
    /// Both ends clamped (u = v = w = w' = 0) instead of simply supported S2 (v = w = 0).
    pub clamped: bool,
}

/// Strain amplitudes (ε1, ε2, γ, κ1, κ2, 2κ12) at one station from U, U', V, V', W, W', W''.
pub fn strains(n: f64, alpha: f64, r: f64, d: [f64; 7]) -> [f64; 6] {
    let [u, u1, v, v1, w, w1, w2] = d;
    let (c, s) = (alpha.cos(), alpha.sin());
    [
        u1,
        (n * v + s * u + c * w) / r,
        v1 - s * v / r - n * u / r,
        -w2,
        n * (n * w + c * v) / (r * r) - s * w1 / r,
        2.0 * n * w1 / r - 2.0 * n * s * w / (r * r) + 1.5 * c * v1 / r - 1.5 * s * c * v / (r * r)
            + c * n * u / (2.0 * r * r),
    ]
}

/// Ritz matrices K, M and Ka (per unit β) for `terms` functions per field (3·terms DOF).
pub struct ShellRitz {
    /// Stiffness.
    pub k: Mat<f64>,
    /// Mass.
    pub m: Mat<f64>,
    /// Aerodynamic stiffness for β = 1.
    pub ka: Mat<f64>,
}

impl ShellRitz {
    /// Assembles the Ritz matrices for circumferential wave number n ≥ 1.
    pub fn new(wall: &Wall, geom: &ShellGeom, n: usize, terms: usize) -> Self {
        Self::prestressed(wall, geom, n, terms, 0.0)
    }

    /// As [`ShellRitz::new`] with a uniform membrane prestress N11 = `n11` (compression
    /// negative) in K: Donnell's geometric stiffness ½ ∫ N11 w_s² dA (its own, not the
    /// core's), π r ∫ N11 W_i′ W_j′ ds on the w functions.
    pub fn prestressed(wall: &Wall, geom: &ShellGeom, n: usize, terms: usize, n11: f64) -> Self {
        assert!(
            n >= 1,
            "n >= 1 required (n = 0 decouples v and needs another treatment)"
        );
        let t = terms;
        let nd = 3 * t;
        let alpha = geom.semi_vertex_deg.to_radians();
        let l = geom.length;
        let (xi, wq) = gauss_legendre(3 * t + 12);
        let (ku, kv, kw) = if geom.clamped { (1, 1, 2) } else { (0, 1, 1) };
        let bu = bubble_basis(ku, t, &xi, &wq);
        let bv = bubble_basis(kv, t, &xi, &wq);
        let bw = bubble_basis(kw, t, &xi, &wq);
        let c = wall.abd6_specially_orthotropic();
        let ds = 2.0 / l; // d/ds = (2/L) d/dξ
        let nf = n as f64;
        let mut k = Mat::<f64>::zeros(nd, nd);
        let mut m = Mat::<f64>::zeros(nd, nd);
        let mut ka = Mat::<f64>::zeros(nd, nd);
        let mut g = vec![[0.0f64; 6]; nd];
        for q in 0..xi.len() {
            let s = 0.5 * l * (1.0 + xi[q]);
            let r = geom.r1 + s * alpha.sin();
            let wt = std::f64::consts::PI * wq[q] * 0.5 * l * r;
            for j in 0..t {
                g[j] = strains(
                    nf,
                    alpha,
                    r,
                    [bu[0][(q, j)], ds * bu[1][(q, j)], 0.0, 0.0, 0.0, 0.0, 0.0],
                );
                g[t + j] = strains(
                    nf,
                    alpha,
                    r,
                    [0.0, 0.0, bv[0][(q, j)], ds * bv[1][(q, j)], 0.0, 0.0, 0.0],
                );
                g[2 * t + j] = strains(
                    nf,
                    alpha,
                    r,
                    [
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                        bw[0][(q, j)],
                        ds * bw[1][(q, j)],
                        ds * ds * bw[2][(q, j)],
                    ],
                );
            }
            let cg: Vec<[f64; 6]> = g
                .iter()
                .map(|gj| {
                    let mut o = [0.0; 6];
                    for p in 0..6 {
                        o[p] = (0..6).map(|qq| c[p][qq] * gj[qq]).sum();
                    }
                    o
                })
                .collect();
            for i in 0..nd {
                for j in 0..nd {
                    let e: f64 = (0..6).map(|p| g[i][p] * cg[j][p]).sum();
                    k[(i, j)] += wt * e;
                }
            }
            for (f, b) in [(0, &bu), (1, &bv), (2, &bw)] {
                for i in 0..t {
                    for j in 0..t {
                        m[(f * t + i, f * t + j)] += wt * wall.i0 * b[0][(q, i)] * b[0][(q, j)];
                    }
                }
            }
            for i in 0..t {
                for j in 0..t {
                    ka[(2 * t + i, 2 * t + j)] += wt * bw[0][(q, i)] * ds * bw[1][(q, j)];
                    k[(2 * t + i, 2 * t + j)] += wt * n11 * ds * ds * bw[1][(q, i)] * bw[1][(q, j)];
                }
            }
        }
        Self { k, m, ka }
    }
}

/// The lowest `count` natural frequencies ω (rad/s, ascending) for circumferential wave number
/// n, with `terms` Ritz functions per displacement field.
pub fn shell_frequencies(
    wall: &Wall,
    geom: &ShellGeom,
    n: usize,
    terms: usize,
    count: usize,
) -> Vec<f64> {
    let r = ShellRitz::new(wall, geom, n, terms);
    frequencies(&r.k, &r.m, count)
}

/// Undamped flutter (first-order piston theory along +s, no curvature correction) at fixed n,
/// in the complete Ritz space (no modal truncation): adaptive march (guided by the lowest 24
/// modes, see [`ModalFlutter::coalescence_guided`]), bisection to 1e-7. Check `pair` and
/// convergence in `terms`: when the low modes do not coalesce early (cone n ≤ 3) the first
/// coalescence of the full space is among the highest resolved modes and does not converge.
pub fn shell_flutter(wall: &Wall, geom: &ShellGeom, n: usize, terms: usize) -> Option<Coalescence> {
    let r = ShellRitz::new(wall, geom, n, terms);
    let sys = ModalFlutter::new(&r.k, &r.m, &r.ka, None);
    sys.coalescence_guided(N_COARSE, wall.i0 * geom.length * sys.omega2[0])
}

/// [`shell_flutter`] of the shell prestressed by a uniform membrane N11 = `n11`
/// ([`ShellRitz::prestressed`]).
pub fn prestressed_shell_flutter(
    wall: &Wall,
    geom: &ShellGeom,
    n: usize,
    terms: usize,
    n11: f64,
) -> Option<Coalescence> {
    let r = ShellRitz::prestressed(wall, geom, n, terms, n11);
    let sys = ModalFlutter::new(&r.k, &r.m, &r.ka, None);
    sys.coalescence_guided(N_COARSE, wall.i0 * geom.length * sys.omega2[0])
}

/// (β_cr, ω_cr in rad/s) of [`shell_flutter`]; panics if no coalescence is found.
pub fn shell_flutter_beta(wall: &Wall, geom: &ShellGeom, n: usize, terms: usize) -> (f64, f64) {
    let c = shell_flutter(wall, geom, n, terms).expect("no coalescence found");
    (c.beta, c.omega)
}

#[cfg(test)]
mod tests {
    use super::super::cylinder::cylinder_ss_frequencies;
    use super::super::{Wall, rigidity};
    use super::*;

    fn steel() -> Wall {
        Wall::isotropic(30e6, 0.3, 7.33e-4, 0.04)
    }
    const STEEL_CYL: ShellGeom = ShellGeom {
        length: 40.0,
        r1: 20.0,
        semi_vertex_deg: 0.0,
        clamped: false,
    };
    const CONE: ShellGeom = ShellGeom {
        length: 61.37,
        r1: 7.55,
        semi_vertex_deg: 5.0,
        clamped: false,
    };
    /// Ritz terms per field for the cone and for the cylinder.
    const CONE_TERMS: usize = 32;
    const CYL_TERMS: usize = 28;
    fn cone_wall() -> Wall {
        Wall::isotropic(6.5e6, 0.29, 8.33e-4, 0.051)
    }

    /// Sanders–Koiter strains vanish for rigid-body motions of a cone (n = 1): translation
    /// normal to the axis and rotation about a transverse axis.
    #[test]
    fn rigid_body_motions_are_strain_free() {
        let alpha = 17f64.to_radians();
        let (c, s) = (alpha.cos(), alpha.sin());
        for sv in [0.0, 0.7, 3.1] {
            let r = 2.0 + sv * s;
            let z = sv * c;
            // translation along X: U = sin α, V = −1, W = cos α
            let e = strains(1.0, alpha, r, [s, 0.0, -1.0, 0.0, c, 0.0, 0.0]);
            assert!(e.iter().all(|x| x.abs() < 1e-14), "translation {e:?}");
            // rotation about Y: U = z sin α − r cos α, V = −z, W = z cos α + r sin α
            let e = strains(
                1.0,
                alpha,
                r,
                [
                    z * s - r * c,
                    c * s - s * c,
                    -z,
                    -c,
                    z * c + r * s,
                    c * c + s * s,
                    0.0,
                ],
            );
            assert!(e.iter().all(|x| x.abs() < 1e-14), "rotation {e:?}");
        }
    }

    /// Cylinder limit: the Ritz frequencies equal the closed-form S2 solution (m = 1 root).
    #[test]
    fn cylinder_matches_closed_form() {
        let wall = steel();
        for n in [9, 16, 30] {
            let ritz = shell_frequencies(&wall, &STEEL_CYL, n, 14, 3);
            let mut exact: Vec<f64> = (1..=6)
                .map(|m| cylinder_ss_frequencies(&wall, 40.0, 20.0, m, n)[0])
                .collect();
            exact.sort_by(f64::total_cmp);
            for i in 0..3 {
                let rel = (ritz[i] / exact[i] - 1.0).abs();
                assert!(
                    rel < 1e-6,
                    "n={n} mode {i}: ritz {} exact {} rel {rel:.2e}",
                    ritz[i],
                    exact[i]
                );
            }
        }
    }

    /// Convergence: results change < 1e-6 (relative) from `terms` to `terms + 4`. The cone
    /// needs many terms: the S2 ends carry bending boundary layers of width ~√(r h).
    #[test]
    fn converged_in_terms() {
        let wall = cone_wall();
        for n in [4, 6] {
            let f1 = shell_frequencies(&wall, &CONE, n, CONE_TERMS, 4);
            let f2 = shell_frequencies(&wall, &CONE, n, CONE_TERMS + 4, 4);
            for i in 0..4 {
                let rel = (f1[i] / f2[i] - 1.0).abs();
                assert!(rel < 1e-6, "n={n} mode {i}: {} vs {}", f1[i], f2[i]);
            }
            let (b1, w1) = shell_flutter_beta(&wall, &CONE, n, CONE_TERMS);
            let (b2, w2) = shell_flutter_beta(&wall, &CONE, n, CONE_TERMS + 4);
            println!(
                "cone n={n}: beta_cr {b1:.8e} {b2:.8e}; omega_cr {w1:.6} {w2:.6} (terms {CONE_TERMS}, +4)"
            );
            assert!((b1 / b2 - 1.0).abs() < 1e-6 && (w1 / w2 - 1.0).abs() < 1e-6);
        }
        let (b1, w1) = shell_flutter_beta(&steel(), &STEEL_CYL, 16, CYL_TERMS);
        let (b2, w2) = shell_flutter_beta(&steel(), &STEEL_CYL, 16, CYL_TERMS + 4);
        println!("cylinder n=16: beta_cr {b1:.8e} {b2:.8e}; omega_cr {w1:.6} {w2:.6}");
        assert!((b1 / b2 - 1.0).abs() < 1e-6 && (w1 / w2 - 1.0).abs() < 1e-6);
    }

    /// Huge radius, n = 1: the shell becomes a two-dimensional panel (beam strip with plate
    /// rigidity D). Frequencies ω L²√(i0/D): π², 4π² (pinned), 22.3733, 61.6728 (clamped);
    /// undamped piston-theory flutter λ = β L³/D = 343.36 (pinned, Dowell) and 636.6 (clamped).
    /// With S2 ends a near-zero in-plane mode (u ≈ const) comes first; it carries no w.
    #[test]
    fn huge_radius_tends_to_two_dimensional_panel() {
        let (e, nu, rho, h, l) = (70e9, 0.3, 2700.0, 0.002, 0.5f64);
        let wall = Wall::isotropic(e, nu, rho, h);
        let d = rigidity(e, nu, h);
        let cases = [
            (false, [9.869604, 39.478418], 343.356),
            (true, [22.373285, 61.672823], 636.569),
        ];
        for (clamped, beam, lam_lit) in cases {
            for alpha in [0.0, 3.0] {
                let g = ShellGeom {
                    length: l,
                    r1: 1e5,
                    semi_vertex_deg: alpha,
                    clamped,
                };
                let f = shell_frequencies(&wall, &g, 1, 12, 3);
                let k: Vec<f64> = f.iter().map(|x| x * l * l * (wall.i0 / d).sqrt()).collect();
                let k = if clamped { &k[..2] } else { &k[1..3] };
                let c = shell_flutter(&wall, &g, 1, 12).unwrap();
                let lam = c.beta * l.powi(3) / d;
                println!(
                    "2-D panel limit clamped={clamped} alpha={alpha}: k {k:?}, lambda_cr {lam:.4}, modes {:?}",
                    c.pair
                );
                for i in 0..2 {
                    assert!((k[i] / beam[i] - 1.0).abs() < 1e-6, "k[{i}] = {}", k[i]);
                }
                assert!((lam / lam_lit - 1.0).abs() < 1e-5, "lambda = {lam}");
            }
        }
    }

    /// Seed Table 4: isotropic 5° cone, simply supported, β* = β_cr r1³ / D.
    #[test]
    fn seed_table4_cone() {
        let wall = cone_wall();
        let d = rigidity(6.5e6, 0.29, 0.051);
        let seed = [(4, 991.0), (5, 576.0), (6, 620.0), (7, 647.0)];
        let mut res = vec![];
        for (n, s) in seed {
            let c = shell_flutter(&wall, &CONE, n, CONE_TERMS).unwrap();
            let bstar = c.beta * CONE.r1.powi(3) / d;
            println!(
                "Table 4 cone n={n}: beta* = {bstar:.1} (seed {s}), beta_cr = {:.4}, omega_cr = {:.2} rad/s, modes {:?}",
                c.beta, c.omega, c.pair
            );
            res.push((n, bstar, s));
        }
        // conventions checked for the record: flow from the large end (−s), and the seed's
        // modal approach (a few modes kept)
        for n in [4, 5, 6, 7] {
            let r = ShellRitz::new(&wall, &CONE, n, CONE_TERMS);
            let ka_rev = &r.ka * faer::Scale(-1.0);
            let full = ModalFlutter::new(&r.k, &r.m, &ka_rev, None);
            let scale = wall.i0 * CONE.length * full.omega2[0];
            let rev = full.coalescence_guided(N_COARSE, scale).unwrap();
            let few: Vec<String> = [2, 4, 6, 10]
                .iter()
                .map(|&nm| {
                    let c = ModalFlutter::new(&r.k, &r.m, &r.ka, Some(nm))
                        .coalescence(scale)
                        .unwrap();
                    format!(
                        "{nm} modes {:.1} {:?}",
                        c.beta * CONE.r1.powi(3) / d,
                        c.pair
                    )
                })
                .collect();
            println!(
                "Table 4 cone n={n}: flow -s beta* = {:.1} {:?}; flow +s truncated: {}",
                rev.beta * CONE.r1.powi(3) / d,
                rev.pair,
                few.join(", ")
            );
        }
        for &(n, b, s) in &res[1..] {
            assert!((b / s - 1.0).abs() < 0.10, "n={n}: {b} vs seed {s}");
        }
        let nmin = res.iter().min_by(|a, b| a.1.total_cmp(&b.1)).unwrap().0;
        assert!(nmin == 5 || nmin == 6, "minimum at n={nmin}");
    }

    /// Seed Fig. 6: steel cylinder, β_cr over n = 9..=30, minimum at n = 16.
    #[test]
    fn seed_fig6_cylinder_minimum_n() {
        let wall = steel();
        let d = rigidity(30e6, 0.3, 0.04);
        let mut best = (0, f64::INFINITY);
        for n in 9..=30 {
            let c = shell_flutter(&wall, &STEEL_CYL, n, CYL_TERMS).unwrap();
            println!(
                "Fig 6 cylinder n={n}: beta_cr = {:.5}, beta R^3/D = {:.1}, beta R^3/(E h^3) = {:.2}, omega_cr = {:.2} rad/s, modes {:?}",
                c.beta,
                c.beta * 20f64.powi(3) / d,
                c.beta * 20f64.powi(3) / (30e6 * 0.04f64.powi(3)),
                c.omega,
                c.pair
            );
            if c.beta < best.1 {
                best = (n, c.beta);
            }
        }
        println!("Fig 6 cylinder: minimum beta_cr at n = {}", best.0);
        assert_eq!(best.0, 16);
    }
}
