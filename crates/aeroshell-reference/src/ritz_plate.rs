//! Ritz solution for a rectangular a × b plate with a general laminate (A, B, D with 16/26 terms
//! and B coupling), Kirchhoff kinematics ε1 = u_x, ε2 = v_y, γ = u_y + v_x, κ1 = −w_xx,
//! κ2 = −w_yy, 2κ12 = −2w_xy, mass i0 on u, v, w (no rotary inertia).
//!
//! Edges all clamped (u = v = w = w_n = 0) or all simply supported (w = 0, tangential in-plane
//! displacement 0, normal in-plane displacement free). Ritz functions: products
//! X_i(ξ) Y_j(η) of bubble-weighted Jacobi polynomials (ξ = 2x/a − 1, η = 2y/b − 1, see
//! [`super::numerics::bubble_basis`]) with boundary factors
//! - simply supported: w ∝ (1−ξ²)(1−η²), u ∝ (1−η²), v ∝ (1−ξ²);
//! - clamped: w ∝ (1−ξ²)²(1−η²)², u, v ∝ (1−ξ²)(1−η²).
//!
//! Every energy term is a product of 1-D integrals, so K, M and Ka are sums of Kronecker
//! products of p × p matrices (exact Gauss–Legendre quadrature). With B = 0 the in-plane
//! fields decouple exactly and only w is kept.
//!
//! Piston theory at flow angle ψ from x: Ka = β ∫ N_w (cos ψ ∂N_w/∂x + sin ψ ∂N_w/∂y)ᵀ dA.

use super::Wall;
use super::numerics::{
    Coalescence, ModalFlutter, bubble_basis, frequencies, gauss_legendre, select,
    sym_gen_eig_lowest,
};
use super::ritz_panel::PanelGeom;
use faer::Mat;

/// Modes of the truncated system that guides the flutter search (the result is the full
/// system's; see [`ModalFlutter::coalescence_guided`]).
const N_COARSE: usize = 24;

/// Field indices.
const U: usize = 0;
const V: usize = 1;
const W: usize = 2;

/// Strain components as sums of (component, field, x-derivative order, y-derivative order,
/// coefficient) over (ε1, ε2, γ, κ1, κ2, 2κ12): Sanders–Koiter kinematics on a flat metric
/// (A1 = A2 = 1) with constant curvatures k1 = 1/R1, k2 = 1/R2 (formulation.md):
///
/// ε1 = u_x + k1 w, ε2 = v_y + k2 w, γ = v_x + u_y, κ1 = −w_xx + k1 u_x, κ2 = −w_yy + k2 v_y,
/// 2κ12 = −2w_xy + ½(3k2 − k1) v_x + ½(3k1 − k2) u_y
///
/// (β1 = −w_x + k1 u, β2 = −w_y + k2 v, φ = ½(v_x − u_y), 2κ12 = β2,1 + β1,2 + (k2 − k1) φ);
/// `donnell` drops the u, v terms of the curvatures. k1 = k2 = 0 is the plate.
fn terms(k1: f64, k2: f64, donnell: bool) -> Vec<(usize, usize, usize, usize, f64)> {
    let s = if donnell { 0.0 } else { 1.0 };
    let mut t = vec![
        (0, U, 1, 0, 1.0),
        (0, W, 0, 0, k1),
        (1, V, 0, 1, 1.0),
        (1, W, 0, 0, k2),
        (2, U, 0, 1, 1.0),
        (2, V, 1, 0, 1.0),
        (3, W, 2, 0, -1.0),
        (3, U, 1, 0, s * k1),
        (4, W, 0, 2, -1.0),
        (4, V, 0, 1, s * k2),
        (5, W, 1, 1, -2.0),
        (5, V, 1, 0, s * 0.5 * (3.0 * k2 - k1)),
        (5, U, 0, 1, s * 0.5 * (3.0 * k1 - k2)),
    ];
    t.retain(|x| x.4 != 0.0);
    t
}

/// Ritz matrices of the plate.
pub struct PlateRitz {
    /// Stiffness.
    pub k: Mat<f64>,
    /// Mass.
    pub m: Mat<f64>,
    /// Aerodynamic stiffness for β = 1.
    pub ka: Mat<f64>,
    /// Fields kept (w only when B = 0).
    pub fields: Vec<usize>,
    /// Per DOF: (field, i, j) with i the x- and j the y-index of the Ritz function.
    pub dofs: Vec<(usize, usize, usize)>,
    /// Sides a (along x) and b.
    pub a: f64,
    /// Width b.
    pub b: f64,
}

/// 1-D integrals I[f][g][da][db](i, k) = ∫ (dᵃX_i^f)(dᵇX_k^g) dx over [0, len].
pub(crate) fn integrals_1d(len: f64, p: usize, exps: [u32; 3]) -> Vec<Vec<[[Mat<f64>; 3]; 3]>> {
    let (xi, wq) = gauss_legendre(p + 8);
    let sc = 2.0 / len;
    let bases: Vec<[Mat<f64>; 3]> = exps.iter().map(|&k| bubble_basis(k, p, &xi, &wq)).collect();
    let mut out = Vec::new();
    for f in 0..3 {
        let mut row = Vec::new();
        for g in 0..3 {
            let mk = |da: usize, db: usize| {
                Mat::<f64>::from_fn(p, p, |i, k| {
                    let s: f64 = (0..xi.len())
                        .map(|q| wq[q] * bases[f][da][(q, i)] * bases[g][db][(q, k)])
                        .sum();
                    s * 0.5 * len * sc.powi((da + db) as i32)
                })
            };
            row.push([
                [mk(0, 0), mk(0, 1), mk(0, 2)],
                [mk(1, 0), mk(1, 1), mk(1, 2)],
                [mk(2, 0), mk(2, 1), mk(2, 2)],
            ]);
        }
        out.push(row);
    }
    out
}

impl PlateRitz {
    /// Assembles K, M, Ka (per unit β, flow angle ψ in degrees) with p × p functions per field.
    pub fn new(wall: &Wall, a: f64, b: f64, clamped: bool, p: usize, flow_angle_deg: f64) -> Self {
        let flat = PanelGeom {
            a,
            b,
            k1: 0.0,
            k2: 0.0,
            donnell: false,
        };
        Self::curved(wall, &flat, clamped, p, flow_angle_deg)
    }

    /// As [`PlateRitz::new`] for the shallow panel `g` (constant curvatures, A1 = A2 = 1,
    /// Sanders–Koiter or Donnell: [`terms`]); the in-plane fields are always kept when a
    /// curvature is non-zero (it couples them to w).
    pub fn curved(
        wall: &Wall,
        g: &PanelGeom,
        clamped: bool,
        p: usize,
        flow_angle_deg: f64,
    ) -> Self {
        let (a, b) = (g.a, g.b);
        let terms = terms(g.k1, g.k2, g.donnell);
        let curved = g.k1 != 0.0 || g.k2 != 0.0;
        // bubble exponents per field in x and in y
        let (ex, ey) = if clamped {
            ([1, 1, 2], [1, 1, 2])
        } else {
            ([0, 1, 1], [1, 0, 1])
        };
        let ix = integrals_1d(a, p, ex);
        let iy = integrals_1d(b, p, ey);
        let fields: Vec<usize> = if !curved && wall.coupling_ratio() < 1e-13 {
            vec![W]
        } else {
            vec![U, V, W]
        };
        let pp = p * p;
        let nd = fields.len() * pp;
        let off = |f: usize| fields.iter().position(|&g| g == f).map(|i| i * pp);
        let c = wall.abd6();
        let mut k = Mat::<f64>::zeros(nd, nd);
        let mut m = Mat::<f64>::zeros(nd, nd);
        let mut ka = Mat::<f64>::zeros(nd, nd);
        let add =
            |dst: &mut Mat<f64>, of: usize, og: usize, coef: f64, mx: &Mat<f64>, my: &Mat<f64>| {
                for i in 0..p {
                    for j in 0..p {
                        for kk in 0..p {
                            let cx = coef * mx[(i, kk)];
                            for l in 0..p {
                                dst[(of + i * p + j, og + kk * p + l)] += cx * my[(j, l)];
                            }
                        }
                    }
                }
            };
        for &(ct, ft, xt, yt, at) in &terms {
            let Some(of) = off(ft) else { continue };
            for &(cs, fs, xs, ys, as_) in &terms {
                let Some(og) = off(fs) else { continue };
                let coef = c[ct][cs] * at * as_;
                if coef == 0.0 {
                    continue;
                }
                add(
                    &mut k,
                    of,
                    og,
                    coef,
                    &ix[ft][fs][xt][xs],
                    &iy[ft][fs][yt][ys],
                );
            }
        }
        for &f in &fields {
            let o = off(f).unwrap();
            add(&mut m, o, o, wall.i0, &ix[f][f][0][0], &iy[f][f][0][0]);
        }
        let o = off(W).unwrap();
        let psi = flow_angle_deg.to_radians();
        let (cp, sp) = (psi.cos(), psi.sin());
        if cp.abs() > 1e-15 {
            add(&mut ka, o, o, cp, &ix[W][W][0][1], &iy[W][W][0][0]);
        }
        if sp.abs() > 1e-15 {
            add(&mut ka, o, o, sp, &ix[W][W][0][0], &iy[W][W][0][1]);
        }
        // symmetrise K and M against round-off
        for i in 0..nd {
            for j in 0..i {
                let s = 0.5 * (k[(i, j)] + k[(j, i)]);
                k[(i, j)] = s;
                k[(j, i)] = s;
                let s = 0.5 * (m[(i, j)] + m[(j, i)]);
                m[(i, j)] = s;
                m[(j, i)] = s;
            }
        }
        let dofs = fields
            .iter()
            .flat_map(|&f| (0..pp).map(move |ij| (f, ij / p, ij % p)))
            .collect();
        Self {
            k,
            m,
            ka,
            fields,
            dofs,
            a,
            b,
        }
    }
}

/// The lowest `count` natural frequencies ω (rad/s, ascending) with p × p Ritz functions per
/// field; all edges clamped or all simply supported.
pub fn plate_frequencies(
    wall: &Wall,
    a: f64,
    b: f64,
    clamped: bool,
    p: usize,
    count: usize,
) -> Vec<f64> {
    let r = PlateRitz::new(wall, a, b, clamped, p, 0.0);
    frequencies(&r.k, &r.m, count)
}

impl PlateRitz {
    /// DOF classes that decouple exactly. With no 16/26 terms in A, B, D the plate is symmetric
    /// under y → b − y (u, w even / v odd, or the reverse); flow along x keeps that symmetry, so
    /// the problem splits in two. Likewise x → a − x for flow along y. Otherwise one class.
    /// Splitting is what keeps the search clean for square plates, whose exactly degenerate
    /// pairs (x ↔ y images, one of each class) are not coupled by the flow but would be mixed
    /// by round-off into spurious complex pairs.
    pub fn symmetry_classes(&self, wall: &Wall, flow_angle_deg: f64) -> Vec<Vec<usize>> {
        let psi = flow_angle_deg.to_radians();
        let orthotropic = wall.shear_coupling_ratio() < 1e-13;
        // parity of each field under the reflection (w keeps sign, the normal in-plane field flips)
        let split = |by_y: bool| {
            let mut even = vec![];
            let mut odd = vec![];
            for (idx, &(f, i, j)) in self.dofs.iter().enumerate() {
                let (deg, flip) = if by_y { (j, f == V) } else { (i, f == U) };
                if (deg % 2 == 1) ^ flip {
                    odd.push(idx)
                } else {
                    even.push(idx)
                }
            }
            vec![even, odd]
        };
        if orthotropic && psi.sin().abs() < 1e-12 {
            split(true)
        } else if orthotropic && psi.cos().abs() < 1e-12 {
            split(false)
        } else {
            vec![(0..self.dofs.len()).collect()]
        }
    }
}

/// Undamped flutter at flow angle ψ (degrees from x). `n_modes = None`: the full Ritz space
/// (default); `Some(n)`: only the lowest n natural modes overall, as a modal-truncation study.
/// Each symmetry class ([`PlateRitz::symmetry_classes`]) is searched by an adaptive march
/// (guided by its lowest 24 modes, see [`ModalFlutter::coalescence_guided`]) and bisection to
/// 1e-7; the lowest β wins. `pair` is given in the global ascending order of natural modes.
/// `None` if no coalescence below 10¹⁰ β-scales (β-scale = i0 ℓ ω1², ℓ the plate length along
/// the flow). Check `pair` and convergence in p: an under-resolved Ritz space (p = 8 clamped)
/// can coalesce first among its highest modes.
pub fn plate_flutter_modes(
    wall: &Wall,
    a: f64,
    b: f64,
    clamped: bool,
    p: usize,
    flow_angle_deg: f64,
    n_modes: Option<usize>,
) -> Option<Coalescence> {
    plate_flutter_at_least(wall, a, b, clamped, p, flow_angle_deg, n_modes, 0.0, 1.0)
}

/// As [`plate_flutter_modes`], the first coalescence of strength at least `min_strength`
/// between modes among the lowest `trusted_fraction` of those kept
/// ([`ModalFlutter::coalescence_at_least`]; 0 and 1: of any strength, any modes).
pub fn plate_flutter_at_least(
    wall: &Wall,
    a: f64,
    b: f64,
    clamped: bool,
    p: usize,
    flow_angle_deg: f64,
    n_modes: Option<usize>,
    min_strength: f64,
    trusted_fraction: f64,
) -> Option<Coalescence> {
    PlateRitz::new(wall, a, b, clamped, p, flow_angle_deg).flutter_at_least(
        wall,
        flow_angle_deg,
        n_modes,
        min_strength,
        trusted_fraction,
    )
}

/// Undamped flutter of the shallow panel `g` (flow along x at ψ = `flow_angle_deg`), all edges
/// clamped or all simply supported, as [`plate_flutter_at_least`] for a plate.
pub fn curved_flutter_at_least(
    wall: &Wall,
    g: &PanelGeom,
    clamped: bool,
    p: usize,
    flow_angle_deg: f64,
    n_modes: Option<usize>,
    min_strength: f64,
    trusted_fraction: f64,
) -> Option<Coalescence> {
    PlateRitz::curved(wall, g, clamped, p, flow_angle_deg).flutter_at_least(
        wall,
        flow_angle_deg,
        n_modes,
        min_strength,
        trusted_fraction,
    )
}

/// The lowest `count` natural frequencies ω (rad/s, ascending) of the shallow panel `g`.
pub fn curved_frequencies(
    wall: &Wall,
    g: &PanelGeom,
    clamped: bool,
    p: usize,
    count: usize,
) -> Vec<f64> {
    // Shift-invert form: the in-plane modes of a thin curved panel lie 1e6–1e8 × ω1² above
    // (round-off relative to them would swamp the lowest modes).
    let r = PlateRitz::curved(wall, g, clamped, p, 0.0);
    let (lam, _) = sym_gen_eig_lowest(&r.k, &r.m, count);
    lam.iter().map(|&l| l.max(0.0).sqrt()).collect()
}

impl PlateRitz {
    /// The modal systems of the symmetry classes at flow angle ψ, truncated to the lowest
    /// `n_modes` natural modes overall (empty classes dropped), and those modes' ω²
    /// ascending.
    pub fn modal_blocks(
        &self,
        wall: &Wall,
        flow_angle_deg: f64,
        n_modes: Option<usize>,
    ) -> (Vec<ModalFlutter>, Vec<f64>) {
        let mut systems: Vec<ModalFlutter> = self
            .symmetry_classes(wall, flow_angle_deg)
            .iter()
            .map(|idx| {
                let (k, m, ka) = (
                    select(&self.k, idx),
                    select(&self.m, idx),
                    select(&self.ka, idx),
                );
                ModalFlutter::new(&k, &m, &ka, n_modes)
            })
            .collect();
        let mut all_w2: Vec<f64> = systems
            .iter()
            .flat_map(|s| s.omega2.iter().copied())
            .collect();
        all_w2.sort_by(f64::total_cmp);
        if let Some(n) = n_modes {
            // keep the lowest n modes overall
            let cut = all_w2[n.min(all_w2.len()) - 1];
            for s in systems.iter_mut() {
                let keep = s.omega2.iter().filter(|&&l| l <= cut).count();
                *s = s.truncated(keep);
            }
            all_w2.truncate(n);
        }
        systems.retain(|s| !s.omega2.is_empty());
        (systems, all_w2)
    }
}

impl PlateRitz {
    /// The search of [`plate_flutter_at_least`] on these matrices (assembled for
    /// `flow_angle_deg`).
    pub fn flutter_at_least(
        &self,
        wall: &Wall,
        flow_angle_deg: f64,
        n_modes: Option<usize>,
        min_strength: f64,
        trusted_fraction: f64,
    ) -> Option<Coalescence> {
        let (a, b) = (self.a, self.b);
        let (systems, all_w2) = self.modal_blocks(wall, flow_angle_deg, n_modes);
        let psi = flow_angle_deg.to_radians();
        let len = a * psi.cos().abs() + b * psi.sin().abs();
        let beta_scale = wall.i0 * len * all_w2[0];
        let trusted = (trusted_fraction * all_w2.len() as f64) as usize;
        let omega2_trusted = all_w2.get(trusted).copied().unwrap_or(f64::INFINITY);
        let best = systems
            .iter()
            .filter_map(|s| {
                s.coalescence_at_least(N_COARSE, beta_scale, min_strength, omega2_trusted)
            })
            .min_by(|x, y| x.beta.total_cmp(&y.beta))?;
        let below = all_w2
            .iter()
            .filter(|&&l| l < best.omega * best.omega)
            .count();
        Some(Coalescence {
            pair: (below.saturating_sub(1), below),
            ..best
        })
    }
}

/// (β_cr, ω_cr in rad/s) of the first coalescence at flow angle ψ (degrees from x), in the full
/// Ritz space; `None` if none is found.
pub fn plate_flutter(
    wall: &Wall,
    a: f64,
    b: f64,
    clamped: bool,
    p: usize,
    flow_angle_deg: f64,
) -> Option<(f64, f64)> {
    plate_flutter_modes(wall, a, b, clamped, p, flow_angle_deg, None).map(|c| (c.beta, c.omega))
}

/// Seed Table 2 case: clamped boron–epoxy square plate (E1 = 31e6, E2 = 2.7e6, G12 = 0.75e6,
/// ν12 = 0.28, ρ = 0.192e-3; a = b = 10, h = 0.1), flow along x. Returns
/// (β* = β a³/(E2 h³), λ = β a³/D with D = E2 h³/(12(1 − ν12²)), ω_cr, ω* = ω a²√(ρh/(E2 h³))).
pub fn table2(angles_deg: &[f64], p: usize) -> Option<(f64, f64, f64, f64)> {
    let (e1, e2, g12, nu12, rho, a, h) = (31e6, 2.7e6, 0.75e6, 0.28, 0.192e-3, 10.0, 0.1);
    let wall = Wall::from_plies(e1, e2, g12, nu12, rho, angles_deg, h);
    let (beta, omega) = plate_flutter(&wall, a, a, true, p, 0.0)?;
    let e2h3 = e2 * h.powi(3);
    let d = e2h3 / (12.0 * (1.0 - nu12 * nu12));
    Some((
        beta * a.powi(3) / e2h3,
        beta * a.powi(3) / d,
        omega,
        omega * a * a * (rho * h / e2h3).sqrt(),
    ))
}

#[cfg(test)]
mod tests {
    use super::super::navier::navier_frequencies;
    use super::super::{Wall, rigidity};
    use super::*;

    const E: f64 = 70e9;
    const NU: f64 = 0.3;
    const RHO: f64 = 2700.0;
    const H: f64 = 0.002;
    const A: f64 = 0.5;

    fn iso() -> (Wall, f64) {
        (Wall::isotropic(E, NU, RHO, H), rigidity(E, NU, H))
    }

    /// Cross-ply [0/90]s rectangle, simply supported: Ritz → Navier (the polynomial Ritz
    /// space approximates the exact sines).
    #[test]
    fn simply_supported_matches_navier() {
        let wall = Wall::from_plies(
            181e9,
            10.3e9,
            7.17e9,
            0.28,
            1600.0,
            &[0.0, 90.0, 90.0, 0.0],
            0.004,
        );
        let (a, b) = (1.0, 0.7);
        let ritz = plate_frequencies(&wall, a, b, false, 12, 6);
        let nav = navier_frequencies(&wall, a, b, 6);
        for i in 0..6 {
            let rel = ritz[i] / nav[i] - 1.0;
            assert!(
                (-1e-10..1e-8).contains(&rel),
                "mode {i}: {} vs {} ({rel:e})",
                ritz[i],
                nav[i]
            );
        }
    }

    /// Coupled [0/90] wall: the in-plane fields are kept; with B = 0 forced the frequencies
    /// must rise (B coupling softens), and the two-field Ritz space must be positive definite.
    #[test]
    fn bending_extension_coupling_lowers_frequencies() {
        let wall = Wall::from_plies(31e6, 2.7e6, 0.75e6, 0.28, 0.192e-3, &[0.0, 90.0], 0.1);
        assert!(wall.coupling_ratio() > 1e-3);
        let r = PlateRitz::new(&wall, 10.0, 10.0, true, 6, 0.0);
        assert_eq!(r.fields, vec![U, V, W]);
        let coupled = plate_frequencies(&wall, 10.0, 10.0, true, 8, 3);
        let uncoupled = plate_frequencies(
            &Wall {
                b: [[0.0; 3]; 3],
                ..wall
            },
            10.0,
            10.0,
            true,
            8,
            3,
        );
        println!("[0/90] clamped: coupled {coupled:?}, B = 0 {uncoupled:?}");
        for i in 0..3 {
            assert!(coupled[i] < uncoupled[i] * 0.99, "mode {i}");
        }
    }

    /// Leissa: clamped isotropic square plate ω a²√(ρh/D) = 35.985, 73.394 (double), 108.22.
    #[test]
    fn clamped_isotropic_frequencies() {
        let (wall, d) = iso();
        let f = plate_frequencies(&wall, A, A, true, 10, 4);
        let k: Vec<f64> = f.iter().map(|w| w * A * A * (RHO * H / d).sqrt()).collect();
        println!("clamped square plate: {k:?}");
        for (i, lit) in [(0, 35.985), (1, 73.394), (2, 73.394), (3, 108.22)] {
            assert!(
                (k[i] / lit - 1.0).abs() < 1e-3,
                "mode {i}: {} vs {lit}",
                k[i]
            );
        }
    }

    /// Simply supported isotropic square plate, flow along x: λ_cr = 512.6, k ≈ 43.0, modes
    /// 1 and 2 coalesce.
    #[test]
    fn simply_supported_isotropic_flutter() {
        let (wall, d) = iso();
        let c = plate_flutter_modes(&wall, A, A, false, 10, 0.0, None).unwrap();
        let lam = c.beta * A.powi(3) / d;
        let k = c.omega * A * A * (RHO * H / d).sqrt();
        println!(
            "SS isotropic square plate: lambda_cr = {lam:.4}, k = {k:.4}, modes {:?}",
            c.pair
        );
        assert!((lam / 512.6 - 1.0).abs() < 3e-3, "lambda_cr = {lam}");
        assert!((k / 43.0 - 1.0).abs() < 1e-2, "k = {k}");
        assert_eq!(c.pair, (0, 1));
        // the same plate with the flow along y (x-parity split instead of y-parity), and two
        // oblique flows that are mirror images about the diagonal (single class)
        let c90 = plate_flutter_modes(&wall, A, A, false, 10, 90.0, None).unwrap();
        assert!(
            (c90.beta / c.beta - 1.0).abs() < 1e-6,
            "psi = 90: {} vs {}",
            c90.beta,
            c.beta
        );
        let c30 = plate_flutter_modes(&wall, A, A, false, 10, 30.0, None).unwrap();
        let c60 = plate_flutter_modes(&wall, A, A, false, 10, 60.0, None).unwrap();
        let (l30, l60) = (c30.beta * A.powi(3) / d, c60.beta * A.powi(3) / d);
        println!("SS isotropic square plate: lambda_cr = {l30:.4} (psi = 30), {l60:.4} (psi = 60)");
        assert!((l30 / l60 - 1.0).abs() < 1e-6 && l30 > lam && l30 < 1.1 * lam);
    }

    /// Clamped isotropic square plate: λ_cr ≈ 850, converged in p.
    #[test]
    fn clamped_isotropic_flutter() {
        let (wall, d) = iso();
        let c = plate_flutter_modes(&wall, A, A, true, 10, 0.0, None).unwrap();
        let c2 = plate_flutter_modes(&wall, A, A, true, 12, 0.0, None).unwrap();
        let lam = c.beta * A.powi(3) / d;
        let lam2 = c2.beta * A.powi(3) / d;
        let k = c.omega * A * A * (RHO * H / d).sqrt();
        println!(
            "clamped isotropic square plate: lambda_cr = {lam:.4} (p=10), {lam2:.4} (p=12), k = {k:.4}, modes {:?}",
            c.pair
        );
        assert!((lam / 850.0 - 1.0).abs() < 1e-2, "lambda_cr = {lam}");
        assert!((lam / lam2 - 1.0).abs() < 1e-6);
        assert_eq!(c.pair, (0, 1));
    }

    /// With too few functions (p = 8) the full Ritz space holds badly resolved high modes that
    /// coalesce first (modes 25/26 near λ ≈ 506): a full-space search must be converged in p.
    #[test]
    fn under_resolved_full_space_coalesces_spuriously() {
        let (wall, d) = iso();
        let c = plate_flutter_modes(&wall, A, A, true, 8, 0.0, None).unwrap();
        let lam = c.beta * A.powi(3) / d;
        println!(
            "clamped isotropic, p = 8: lambda_cr = {lam:.3}, modes {:?}",
            c.pair
        );
        assert!(lam < 800.0 && c.pair.0 > 10);
    }

    /// Seed Table 2 (clamped boron–epoxy, flow along x). Recorded, not asserted against the seed
    /// (β* = 472 and 194, "λ_cr" = 46.80 and 31.46); asserted converged in p. The seed's "λ_cr"
    /// matches ω* = ω a²√(ρh/(E2 h³)) of the coalescence, not β a³/D. Also printed: the result
    /// of a modal truncation to the lowest 6 modes (the seed reduces to a few modes).
    #[test]
    fn seed_table2_boron_epoxy() {
        let layups = [
            (
                "[(0/90)2]s",
                vec![0.0, 90.0, 0.0, 90.0, 90.0, 0.0, 90.0, 0.0],
            ),
            ("[0/90]", vec![0.0, 90.0]),
        ];
        for (name, angles) in layups {
            let r1 = table2(&angles, 8).unwrap();
            let r2 = table2(&angles, 10).unwrap();
            println!(
                "Table 2 {name}: beta* = {:.3} (p=8) {:.3} (p=10); lambda = beta a^3/D = {:.1} {:.1}; omega_cr = {:.2} {:.2} rad/s; omega* = {:.3} {:.3}",
                r1.0, r2.0, r1.1, r2.1, r1.2, r2.2, r1.3, r2.3
            );
            assert!((r1.0 / r2.0 - 1.0).abs() < 1e-3, "{name} not converged");
            assert!((r1.3 / r2.3 - 1.0).abs() < 1e-3, "{name} not converged");
            let (e1, e2, g12, nu12, rho, a, h) = (31e6, 2.7e6, 0.75e6, 0.28, 0.192e-3, 10.0, 0.1);
            let wall = Wall::from_plies(e1, e2, g12, nu12, rho, &angles, h);
            let c6 = plate_flutter_modes(&wall, a, a, true, 8, 0.0, Some(6)).unwrap();
            let e2h3 = e2 * h.powi(3);
            println!(
                "Table 2 {name}, lowest 6 modes only: beta* = {:.2}, omega* = {:.3}, modes {:?}",
                c6.beta * a.powi(3) / e2h3,
                c6.omega * a * a * (rho * h / e2h3).sqrt(),
                c6.pair
            );
        }
    }

    /// Curved Ritz, simply supported cross-ply shallow panels (cylindrical and spherical,
    /// R/a = 20, a/h = 100 and 1000, and a 10 × 5 cylindrical one at R/a = 2): the lowest
    /// eight frequencies and β_cr against the double-Fourier solution of
    /// [`super::super::ritz_panel`], a separate formulation (closed form per (m, n), Galerkin
    /// over m). With 18 functions the frequencies agree to round-off (observed ≤ 6.4e-12;
    /// 14 functions: ≤ 1.3e-6), β_cr to the modal truncation of the Ritz search (its lowest
    /// 90 modes against every transverse mode of the Galerkin: observed ≤ 7.5e-4).
    #[test]
    fn curved_simply_supported_matches_double_fourier() {
        use super::super::ritz_panel::{panel_flutter_at_least, panel_frequencies};
        let as4 = |angles: &[f64], h: f64| {
            Wall::from_plies(21e6, 1.4e6, 0.6e6, 0.3, 0.1475e-3, angles, h)
        };
        for g in [
            PanelGeom::cylindrical(10.0, 10.0, 200.0),
            PanelGeom::spherical(10.0, 10.0, 200.0),
            PanelGeom::cylindrical(10.0, 5.0, 20.0),
        ] {
            for (angles, h) in [(&[0.0, 90.0][..], 0.1), (&[0.0, 90.0, 90.0, 0.0][..], 0.01)] {
                let wall = as4(angles, h);
                let exact = panel_frequencies(&wall, &g, 8, 24);
                let r = curved_frequencies(&wall, &g, false, 18, 8);
                let worst = r
                    .iter()
                    .zip(&exact)
                    .map(|(x, e)| (x / e.0 - 1.0).abs())
                    .fold(0.0f64, f64::max);
                let (be, n, _) = panel_flutter_at_least(&wall, &g, 12, 20, 1e-4).unwrap();
                let c =
                    curved_flutter_at_least(&wall, &g, false, 18, 0.0, Some(90), 1e-4, 2.0 / 3.0)
                        .unwrap();
                println!(
                    "{g:?} {angles:?} h {h}: ω worst {worst:.2e}; β {:.6e} {:?} vs {be:.6e} (n {n}): {:.2e}",
                    c.beta,
                    c.pair,
                    c.beta / be - 1.0
                );
                assert!(worst < 1e-9, "{r:?} against {exact:?}");
                assert!((c.beta / be - 1.0).abs() < 1e-3, "{} against {be}", c.beta);
            }
        }
    }
}
