//! Navier solution: simply supported, specially orthotropic (D16 = D26 = 0, B = 0) rectangular
//! plate, w = sin(mπx/a) sin(nπy/b), no rotary inertia:
//! ω_mn² = π⁴/i0 · [D11 (m/a)⁴ + 2(D12 + 2D66)(m/a)²(n/b)² + D22 (n/b)⁴].

use super::Wall;
use super::numerics::ModalFlutter;
use faer::Mat;

/// ω_mn (rad/s) of the Navier solution for one (m, n).
pub fn navier_omega(wall: &Wall, a: f64, b: f64, m: usize, n: usize) -> f64 {
    let d = &wall.d;
    let (p, q) = (m as f64 / a, n as f64 / b);
    let s =
        d[0][0] * p.powi(4) + 2.0 * (d[0][1] + 2.0 * d[2][2]) * p * p * q * q + d[1][1] * q.powi(4);
    (std::f64::consts::PI.powi(4) * s / wall.i0).sqrt()
}

/// The lowest `count` Navier frequencies ω (rad/s), ascending. (A mode (m, n) among the lowest
/// `count` has m·n ≤ count, so m, n ≤ count is searched.)
pub fn navier_frequencies(wall: &Wall, a: f64, b: f64, count: usize) -> Vec<f64> {
    let mut w: Vec<f64> = (1..=count)
        .flat_map(|m| (1..=count).map(move |n| (m, n)))
        .map(|(m, n)| navier_omega(wall, a, b, m, n))
        .collect();
    w.sort_by(f64::total_cmp);
    w.truncate(count);
    w
}

/// Piston-theory flutter (flow along x, Δp = β ∂w/∂x) of the spanwise wave number `n` by
/// Galerkin over w = Σₘ qₘ sin(mπx/a) sin(nπy/b), m = 1..=`terms`: per unit of the modal
/// mass i0 ab/4, Ω² = diag(ω_mn²) and K̄a_km = 4km / (a i0 (k² − m²)) for k + m odd (0
/// otherwise), from ∫₀ᵃ sin(kπx/a) cos(mπx/a) dx = 2ka / (π (k² − m²)). The spanwise
/// wave numbers do not couple, so the plate's β_cr is the least over n.
pub fn navier_flutter(wall: &Wall, a: f64, b: f64, n: usize, terms: usize) -> f64 {
    let omega2: Vec<f64> = (1..=terms)
        .map(|m| navier_omega(wall, a, b, m, n).powi(2))
        .collect();
    let kabar = Mat::from_fn(terms, terms, |i, j| {
        let (k, m) = ((i + 1) as f64, (j + 1) as f64);
        if (i + j) % 2 == 1 {
            4.0 * k * m / (a * wall.i0 * (k * k - m * m))
        } else {
            0.0
        }
    });
    ModalFlutter {
        omega2,
        kabar,
        ignore_above: f64::INFINITY,
    }
    .coalescence(wall.d[0][0] / a.powi(3))
    .expect("a sine series in flow coalesces")
    .beta
}

#[cfg(test)]
mod tests {
    use super::super::{Wall, rigidity};
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn isotropic_square_plate_fundamental_is_two_pi_squared() {
        let (e, nu, rho, h, a) = (70e9, 0.3, 2700.0, 0.002, 0.5);
        let wall = Wall::isotropic(e, nu, rho, h);
        let d = rigidity(e, nu, h);
        let k = |w: f64| w * a * a * (rho * h / d).sqrt();
        let f = navier_frequencies(&wall, a, a, 6);
        assert!((k(f[0]) - 2.0 * PI * PI).abs() < 1e-10);
        // (1,2) and (2,1): 5π², (2,2): 8π², (1,3)/(3,1): 10π²
        for (i, c) in [(1, 5.0), (2, 5.0), (3, 8.0), (4, 10.0), (5, 10.0)] {
            assert!(
                (k(f[i]) - c * PI * PI).abs() < 1e-9,
                "mode {i}: {} vs {}",
                k(f[i]),
                c * PI * PI
            );
        }
    }

    #[test]
    fn rectangular_orthotropic_ordering() {
        // cross-ply [0/90]s: B = 0, D16 = D26 = 0; a/b = 2 gives the (m, n) = (2, 1) mode second.
        let wall = Wall::from_plies(
            181e9,
            10.3e9,
            7.17e9,
            0.28,
            1600.0,
            &[0.0, 90.0, 90.0, 0.0],
            0.004,
        );
        assert!(wall.coupling_ratio() < 1e-14 && wall.d[0][2].abs() < 1e-12 * wall.d[0][0]);
        let (a, b) = (1.0, 0.5);
        let f = navier_frequencies(&wall, a, b, 4);
        assert!(f.windows(2).all(|p| p[0] <= p[1]));
        assert_eq!(f[0], navier_omega(&wall, a, b, 1, 1));
        assert!(f.contains(&navier_omega(&wall, a, b, 2, 1)));
    }
}
