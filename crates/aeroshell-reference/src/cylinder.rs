//! Simply supported circular cylinder (Hoff S2 at both ends: v = w = 0, u free, N_x = M_x = 0),
//! Sanders–Koiter kinematics as in formulation.md with α1 = x (A1 = 1), α2 = θ (A2 = R),
//! 1/R1 = 0, 1/R2 = 1/R:
//!
//! ε1 = u_x, ε2 = (v_θ + w)/R, γ = v_x + u_θ/R, κ1 = −w_xx, κ2 = (v_θ − w_θθ)/R²,
//! 2κ12 = −2w_xθ/R + (3/2) v_x/R − u_θ/(2R²).
//!
//! With u = U cos kx cos nθ, v = V sin kx sin nθ, w = W sin kx cos nθ (k = mπ/L) the normal
//! strains all vary as sin kx cos nθ and the shear strains as cos kx sin nθ, each integrating to
//! πRL/2 over the surface (n ≥ 1), as do u², v², w² in the kinetic energy (in-plane inertia
//! included, no rotary inertia). The solution is exact when A16 = A26 = B16 = B26 = D16 = D26 = 0;
//! those entries are ignored.

use super::Wall;
use nalgebra::{Matrix3, SymmetricEigen};

/// The 6×3 map from (U, V, W) to the amplitudes of (ε1, ε2, γ, κ1, κ2, 2κ12), Sanders–Koiter;
/// `love = true` swaps in Love's first-approximation twist 2κ12 = 2(v_x − w_xθ/R)/R (used only
/// to check against literature computed with Love's theory).
fn strain_map(k: f64, r: f64, n: f64, love: bool) -> [[f64; 3]; 6] {
    let twist = if love {
        [0.0, 2.0 * k / r, 2.0 * n * k / r]
    } else {
        [n / (2.0 * r * r), 1.5 * k / r, 2.0 * n * k / r]
    };
    [
        [-k, 0.0, 0.0],
        [0.0, n / r, 1.0 / r],
        [-n / r, k, 0.0],
        [0.0, 0.0, k * k],
        [0.0, n / (r * r), n * n / (r * r)],
        twist,
    ]
}

/// The three frequencies ω (rad/s, ascending) of the (m, n) mode of a simply supported (S2)
/// cylinder of length `length` and radius `radius` (m ≥ 1, n ≥ 1).
pub fn cylinder_ss_frequencies(
    wall: &Wall,
    length: f64,
    radius: f64,
    m: usize,
    n: usize,
) -> [f64; 3] {
    frequencies_theory(wall, length, radius, m, n, false)
}

fn frequencies_theory(
    wall: &Wall,
    length: f64,
    radius: f64,
    m: usize,
    n: usize,
    love: bool,
) -> [f64; 3] {
    assert!(m >= 1 && n >= 1, "m, n >= 1 required");
    let k = m as f64 * std::f64::consts::PI / length;
    let g = strain_map(k, radius, n as f64, love);
    let c = wall.abd6_specially_orthotropic();
    let mut kk = Matrix3::<f64>::zeros();
    for i in 0..3 {
        for j in 0..3 {
            let mut s = 0.0;
            for p in 0..6 {
                for q in 0..6 {
                    s += g[p][i] * c[p][q] * g[q][j];
                }
            }
            kk[(i, j)] = s / wall.i0;
        }
    }
    let ev = SymmetricEigen::new(kk).eigenvalues;
    let mut w = [
        ev[0].max(0.0).sqrt(),
        ev[1].max(0.0).sqrt(),
        ev[2].max(0.0).sqrt(),
    ];
    w.sort_by(f64::total_cmp);
    w
}

/// The axial resultant N_x (negative: compression) at which the (m, n) mode of the simply
/// supported (S2) cylinder buckles under the uniform membrane state N_x: the Sanders–Koiter
/// stiffness of the (U, V, W) amplitudes above plus Donnell's geometric stiffness of
/// β1 = −w_x, N_x k² on W (the same πRL/2 factor), so N_x = −S/k² with S the stiffness on W
/// once U and V are condensed out. (A16 … D26 ignored, as above.)
pub fn cylinder_ss_axial_buckling(
    wall: &Wall,
    length: f64,
    radius: f64,
    m: usize,
    n: usize,
) -> f64 {
    assert!(m >= 1 && n >= 1, "m, n >= 1 required");
    let k = m as f64 * std::f64::consts::PI / length;
    let g = strain_map(k, radius, n as f64, false);
    let c = wall.abd6_specially_orthotropic();
    let mut kk = Matrix3::<f64>::zeros();
    for i in 0..3 {
        for j in 0..3 {
            for p in 0..6 {
                for q in 0..6 {
                    kk[(i, j)] += g[p][i] * c[p][q] * g[q][j];
                }
            }
        }
    }
    let kuv = kk.fixed_view::<2, 2>(0, 0).into_owned();
    let kuvw = kk.fixed_view::<2, 1>(0, 2).into_owned();
    let inv = kuv.try_inverse().expect("in-plane stiffness invertible");
    let s = kk[(2, 2)] - (kuvw.transpose() * inv * kuvw)[(0, 0)];
    -s / (k * k)
}

/// Donnell's classical axial buckling resultant of the (m, n) mode of a simply supported
/// isotropic cylinder (Young's modulus e, thickness h, rigidity d), negative:
/// −N_x = D (k² + β²)² / k² + (E h / R²) k² / (k² + β²)², k = mπ/L, β = n/R.
pub fn donnell_axial_buckling(
    e: f64,
    h: f64,
    d: f64,
    length: f64,
    radius: f64,
    m: usize,
    n: usize,
) -> f64 {
    let k = m as f64 * std::f64::consts::PI / length;
    let b = n as f64 / radius;
    let s = k * k + b * b;
    -(d * s * s / (k * k) + e * h / (radius * radius) * k * k / (s * s))
}

/// The lowest `count` frequencies (rad/s, ascending) at fixed n over m = 1..=count+5, taking the
/// lowest (transverse-dominated) root of each m.
pub fn cylinder_ss_lowest(
    wall: &Wall,
    length: f64,
    radius: f64,
    n: usize,
    count: usize,
) -> Vec<f64> {
    let mut w: Vec<f64> = (1..=count + 5)
        .map(|m| cylinder_ss_frequencies(wall, length, radius, m, n)[0])
        .collect();
    w.sort_by(f64::total_cmp);
    w.truncate(count);
    w
}

#[cfg(test)]
mod tests {
    use super::super::{Wall, rigidity};
    use super::*;

    /// Loy, Lam & Reddy (1999, Int. J. Mech. Sci. 41, Table 1; values as recalled, not
    /// re-checked against the paper): Ω = ωR√((1−ν²)ρ/E) for L/R = 20, h/R = 0.01, ν = 0.3,
    /// m = 1, computed there with Love's relations. This solution (Sanders, and the Love variant)
    /// sits systematically 1–4e-6 below those values (≤ 4.3e-4 relative, at n = 2).
    #[test]
    fn loy_lam_reddy_isotropic() {
        let (e, nu, rho, r) = (2.0e11, 0.3, 7800.0, 1.0);
        let wall = Wall::isotropic(e, nu, rho, 0.01 * r);
        let lit = [
            (1, 0.016101),
            (2, 0.009382),
            (3, 0.022105),
            (4, 0.042095),
            (5, 0.068008),
        ];
        let nd = |w: f64| w * r * ((1.0 - nu * nu) * rho / e).sqrt();
        for (n, omega_lit) in lit {
            let love = nd(frequencies_theory(&wall, 20.0 * r, r, 1, n, true)[0]);
            let sk = nd(cylinder_ss_frequencies(&wall, 20.0 * r, r, 1, n)[0]);
            println!(
                "cylinder L/R=20 h/R=0.01 n={n}: Omega Sanders {sk:.6}, Love {love:.6} (Loy et al. {omega_lit})"
            );
            assert!(
                (sk - omega_lit).abs() < 5e-4 * omega_lit,
                "n={n}: {sk} vs {omega_lit}"
            );
            assert!(
                (love - omega_lit).abs() < 5e-4 * omega_lit,
                "n={n}: {love} vs {omega_lit}"
            );
        }
    }

    /// Very long cylinder, m = 1: the bending root tends to Rayleigh's inextensional ring value
    /// ω² = D n²(n² − 1)² / (i0 R⁴ (n² + 1)) (in-plane inertia included).
    #[test]
    fn long_cylinder_tends_to_rayleigh_ring() {
        let (e, nu, rho, h, r) = (2.0e11, 0.3, 7800.0, 0.01, 1.0f64);
        let wall = Wall::isotropic(e, nu, rho, h);
        let d = rigidity(e, nu, h);
        for n in [2usize, 3, 5, 8] {
            let nf = n as f64;
            let ring = (d * nf * nf * (nf * nf - 1.0).powi(2)
                / (wall.i0 * r.powi(4) * (nf * nf + 1.0)))
                .sqrt();
            let w = cylinder_ss_frequencies(&wall, 1e4 * r, r, 1, n)[0];
            println!("L/R = 1e4, n={n}: omega {w:.6e}, Rayleigh ring {ring:.6e}");
            assert!((w / ring - 1.0).abs() < 2e-5, "n={n}: {w} vs {ring}");
        }
    }

    /// Short waves on a thin cylinder: the curvature terms fade and the bending root tends to
    /// the flat-plate value ω² = D (k² + (n/R)²)² / i0.
    #[test]
    fn short_waves_tend_to_plate() {
        let (e, nu, rho, h, r, l) = (30e6, 0.3, 7.33e-4, 0.04, 20.0, 40.0);
        let wall = Wall::isotropic(e, nu, rho, h);
        let d = rigidity(e, nu, h);
        let mut last = f64::INFINITY;
        for (m, n) in [(20, 60), (40, 120), (80, 240)] {
            let k = m as f64 * std::f64::consts::PI / l;
            let kk = k * k + (n as f64 / r).powi(2);
            let plate = (d * kk * kk / wall.i0).sqrt();
            let w = cylinder_ss_frequencies(&wall, l, r, m, n)[0];
            let rel = (w / plate - 1.0).abs();
            println!("m={m} n={n}: cylinder {w:.6e}, plate {plate:.6e}, rel {rel:.2e}");
            assert!(rel < last, "not approaching the plate value");
            last = rel;
        }
        assert!(last < 1e-3);
    }

    /// A long cylinder's n = 1, m = 1 axial buckling is Euler's column, P = π² E I / L² with
    /// I = π R³ h, N_x = −π² E R² h / (2 L²), when the prestress works on the whole slope of
    /// the lateral motion Y(x); Donnell's rotations keep only w_x = Y′ cos θ of it (not the
    /// tangential v_x = −Y′ sin θ on the flanks), half of ∫ Y′² dθ, so this theory gives
    /// twice Euler's load there (observed 1.996 at L/R = 100). Short waves tend to
    /// Donnell's closed form (observed 6e-5 at (m, n) = (40, 60)).
    #[test]
    fn axial_buckling_limits() {
        let (e, nu, h, r) = (1.0e7, 0.3, 0.1, 10.0);
        let wall = Wall::isotropic(e, nu, 1.0, h);
        let l = 100.0 * r;
        let euler = -std::f64::consts::PI.powi(2) * e * r * r * h / (2.0 * l * l);
        let n1 = cylinder_ss_axial_buckling(&wall, l, r, 1, 1);
        println!("Euler column {euler:.6}, cylinder n = 1 {n1:.6}");
        assert!((n1 / euler / 2.0 - 1.0).abs() < 3e-3);
        let d = rigidity(e, nu, h);
        let (m, n) = (40, 60);
        let sk = cylinder_ss_axial_buckling(&wall, 10.0, r, m, n);
        let don = donnell_axial_buckling(e, h, d, 10.0, r, m, n);
        println!("(m, n) = ({m}, {n}): Sanders {sk:.4}, Donnell {don:.4}");
        assert!((sk / don - 1.0).abs() < 1e-3);
    }

    /// Seed steel cylinder (L = 40, R = 20, h = 0.04): frequencies positive and the fundamental
    /// (m = 1) minimum over n falls in 8..=13, consistent with the seed's Fig. 6 (flutter
    /// frequency minimum at n = 11).
    #[test]
    fn seed_steel_cylinder_fundamental_n() {
        let wall = Wall::isotropic(30e6, 0.3, 7.33e-4, 0.04);
        let f: Vec<(usize, f64)> = (2..=30)
            .map(|n| (n, cylinder_ss_lowest(&wall, 40.0, 20.0, n, 1)[0]))
            .collect();
        assert!(f.iter().all(|&(_, w)| w > 0.0 && w.is_finite()));
        let (nmin, wmin) = f
            .iter()
            .copied()
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        println!(
            "seed steel cylinder: min over n of the m=1 frequency at n = {nmin}, omega = {wmin:.2} rad/s"
        );
        assert!((8..=13).contains(&nmin), "n_min = {nmin}");
        // the (m = 1) root is the lowest root of the three and m = 1 is the lowest m here
        for n in [5, 11, 20] {
            let all = cylinder_ss_lowest(&wall, 40.0, 20.0, n, 3);
            assert_eq!(all[0], cylinder_ss_frequencies(&wall, 40.0, 20.0, 1, n)[0]);
            assert!(all.windows(2).all(|p| p[0] <= p[1]));
        }
    }
}
