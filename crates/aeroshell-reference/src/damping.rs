//! Stability of s² q + s C q + (Ω² + β K) q = 0 with small damping, by methods that share
//! nothing with the core crate's companion-form QR search:
//!
//! - [`TwoDof`]: two modes, diagonal C. The characteristic polynomial
//!   det(s² I + s C + Ω² + β K) is a quartic with closed-form coefficients, and the
//!   Routh–Hurwitz conditions decide stability; the boundary is found by a scan and a
//!   bisection on them. The undamped coalescence and the limit of the damped boundary as
//!   C → 0 at a fixed ratio c1 : c2 are closed forms (derivation on
//!   [`TwoDof::vanishing_damping_limit`]).
//! - [`vanishing_damping_limit`]: N modes, C = ε D with ε → 0, by first-order
//!   perturbation of the undamped roots (left and right eigenvectors of Ω² + β K).
//! - [`proportional_boundary`]: N modes, C = g(β) I (mass-proportional damping, the
//!   piston-theory μ on a wall whose only inertia is transverse), exactly from the
//!   eigenvalues of Ω² + β K alone.

use faer::Mat;

/// Two modes with diagonal damping: s² q + s diag(c) q + (diag(ω²) + β K) q = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoDof {
    /// ω1², ω2².
    pub omega2: [f64; 2],
    /// The aerodynamic stiffness per unit β.
    pub k: [[f64; 2]; 2],
    /// c1, c2.
    pub c: [f64; 2],
}

impl TwoDof {
    /// a0 … a4 of det(s² I + s C + Ω² + β K) = a0 s⁴ + a1 s³ + a2 s² + a3 s + a4. With
    /// p_i = ω_i² + β k_ii: (s² + c1 s + p1)(s² + c2 s + p2) − β² k12 k21.
    pub fn quartic(&self, beta: f64) -> [f64; 5] {
        let [c1, c2] = self.c;
        let p1 = self.omega2[0] + beta * self.k[0][0];
        let p2 = self.omega2[1] + beta * self.k[1][1];
        [
            1.0,
            c1 + c2,
            p1 + p2 + c1 * c2,
            c1 * p2 + c2 * p1,
            p1 * p2 - beta * beta * self.k[0][1] * self.k[1][0],
        ]
    }

    /// Routh–Hurwitz for a quartic: every root has Re s < 0 iff all a_i > 0 and
    /// a1 a2 a3 − a0 a3² − a1² a4 > 0.
    pub fn stable(&self, beta: f64) -> bool {
        let a = self.quartic(beta);
        a.iter().all(|&x| x > 0.0)
            && a[1] * a[2] * a[3] - a[0] * a[3] * a[3] - a[1] * a[1] * a[4] > 0.0
    }

    /// First β in (0, beta_max] where the Routh–Hurwitz conditions fail: a scan of 4096
    /// steps, then bisection on [`TwoDof::stable`] to the last bit.
    pub fn hurwitz_boundary(&self, beta_max: f64) -> Option<f64> {
        first_failure(|b| self.stable(b), beta_max, 4096)
    }

    /// The undamped coalescence: the eigenvalues of diag(p) + β [[0, k12], [k21, 0]]
    /// meet where (p2 − p1)² + 4 β² k12 k21 = 0, i.e. |p2 − p1| = 2 κ β, κ = √(−k12 k21).
    pub fn coalescence(&self) -> Option<f64> {
        self.first_root(0.5)
    }

    /// The limit of the Routh–Hurwitz boundary as C → 0 with c1 : c2 fixed.
    ///
    /// With C = ε diag(d1, d2): a1 = ε(d1 + d2), a2 = p1 + p2 + ε² d1 d2,
    /// a3 = ε(d1 p2 + d2 p1), a4 = p1 p2 − β² k12 k21. Using
    /// (d1 + d2)(p1 + p2) = (d1 p2 + d2 p1) + (d1 p1 + d2 p2),
    ///
    /// H = a1 a2 a3 − a3² − a1² a4 = ε² h(β) + ε⁴ d1 d2 (d1 + d2)(d1 p2 + d2 p1),
    /// h(β) = (d1 p2 + d2 p1)(d1 p1 + d2 p2) − (d1 + d2)² a4
    ///      = d1 d2 (p2 − p1)² + (d1 + d2)² β² k12 k21.
    ///
    /// The other conditions hold for small ε while p1, p2, a4 > 0, so the boundary tends to
    /// the first root of h (at the rate ε²): √(d1 d2) |p2 − p1| = (d1 + d2) κ β. The
    /// undamped coalescence is |p2 − p1| = 2 κ β, and 2 √(d1 d2) ≤ d1 + d2 with equality
    /// only for d1 = d2: any damping that is not proportional to the identity moves the
    /// boundary below the coalescence (Ziegler–Bolotin), by the factor
    /// 2 √(d1 d2)/(d1 + d2) when k11 = k22; for uniform modal damping (d_i = 2 ω_i) that is
    /// 2 √(ω1 ω2)/(ω1 + ω2), independent of ζ.
    pub fn vanishing_damping_limit(&self) -> Option<f64> {
        let [d1, d2] = self.c;
        self.first_root((d1 * d2).sqrt() / (d1 + d2))
    }

    /// Smallest β > 0 with r |p2 − p1| = κ β, p2 − p1 = Δ + β Δk linear in β.
    fn first_root(&self, r: f64) -> Option<f64> {
        let kk = -self.k[0][1] * self.k[1][0];
        if kk <= 0.0 {
            return None;
        }
        let kappa = kk.sqrt();
        let delta = self.omega2[1] - self.omega2[0];
        let dk = self.k[1][1] - self.k[0][0];
        [r * delta / (kappa - r * dk), -r * delta / (kappa + r * dk)]
            .into_iter()
            .filter(|b| b.is_finite() && *b > 0.0)
            .min_by(f64::total_cmp)
    }
}

/// First β in (0, beta_max] where `ok` fails: a scan of `steps` steps, then bisection
/// until the bracket cannot shrink.
fn first_failure(ok: impl Fn(f64) -> bool, beta_max: f64, steps: usize) -> Option<f64> {
    let mut lo = 0.0;
    for i in 1..=steps {
        let b = beta_max * i as f64 / steps as f64;
        if !ok(b) {
            let mut hi = b;
            loop {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    return Some(hi);
                }
                if ok(mid) { lo = mid } else { hi = mid }
            }
        }
        lo = b;
    }
    None
}

/// A = Ω² + β K.
fn undamped(omega2: &[f64], k: &Mat<f64>, beta: f64) -> Mat<f64> {
    let n = omega2.len();
    Mat::from_fn(n, n, |i, j| {
        beta * k[(i, j)] + if i == j { omega2[i] } else { 0.0 }
    })
}

/// Limit, as ε → 0, of the first β at which s² q + ε s D q + (Ω² + β K) q = 0 has a
/// root with Re s > 0, searched in (0, beta_max].
///
/// Below the first coalescence the eigenvalues λ_j of A = Ω² + β K are real and
/// positive, with right and left eigenvectors u_j, v_j. The roots s = ±i√λ_j move to
/// s = ±i√λ_j + ε s1 + O(ε²): projecting (2 s0 s1 + s0 D) u_j + (s0² + A) u1 = 0 on
/// v_j (v_jᵀ (s0² + A) = 0) gives s1 = −v_jᵀ D u_j / (2 v_jᵀ u_j). The system is
/// stable for small ε while every r_j = v_jᵀ D u_j / v_jᵀ u_j > 0 (at β = 0, with D
/// positive definite, v_j = u_j and r_j > 0), so the limit is the first β where some
/// r_j reaches 0, or the first coalescence if none does before it. A branch is complex
/// when |Im λ| > 1e-9 |λ|. Scan of `steps` steps, then bisection.
pub fn vanishing_damping_limit(
    omega2: &[f64],
    k: &Mat<f64>,
    d: &Mat<f64>,
    beta_max: f64,
    steps: usize,
) -> Option<f64> {
    let n = omega2.len();
    let ok = |beta: f64| -> bool {
        let a = undamped(omega2, k, beta);
        let right = a.eigen().expect("eigendecomposition of Ω² + βK");
        let left = a
            .transpose()
            .to_owned()
            .eigen()
            .expect("eigendecomposition of (Ω² + βK)ᵀ");
        let (lr, ll) = (right.S(), left.S());
        (0..n).all(|j| {
            let lam = lr[j];
            if lam.im.abs() > 1e-9 * lam.norm() {
                return false;
            }
            // The left eigenvector of the same (real, simple) eigenvalue.
            let i = (0..n)
                .min_by(|&x, &y| (ll[x] - lam).norm().total_cmp(&(ll[y] - lam).norm()))
                .unwrap();
            let (u, v) = (right.U().col(j), left.U().col(i));
            let mut vu = faer::c64::new(0.0, 0.0);
            let mut vdu = faer::c64::new(0.0, 0.0);
            for p in 0..n {
                vu += v[p] * u[p];
                for q in 0..n {
                    vdu += v[p] * faer::c64::new(d[(p, q)], 0.0) * u[q];
                }
            }
            (vdu / vu).re > 0.0
        })
    };
    first_failure(ok, beta_max, steps)
}

/// First β in (0, `beta_max`] at which s² q + g(β) s q + (Ω² + β K) q = 0 has a root with
/// Re s ≥ 0, for damping proportional to the (modal, unit) mass, C = g I, g > 0.
///
/// With C = g I the system decouples on the eigenvectors of A = Ω² + β K: each eigenvalue
/// λ = a + i b of A gives s² + g s + λ = 0, s = (−g ± √(g² − 4λ))/2. With
/// √(g² − 4λ) = p + i q (p ≥ 0): p² − q² = g² − 4a, p q = −2b, and Re s ≥ 0 iff p ≥ g,
/// i.e. iff b² ≥ g² a (a real λ ≤ 0 is divergence). So the boundary is the first β where
/// some eigenvalue of A has (Im λ)² ≥ g(β)² Re λ: no companion form, no damped
/// eigenproblem. Scan of `steps` steps, then bisection.
pub fn proportional_boundary(
    omega2: &[f64],
    k: &Mat<f64>,
    g: impl Fn(f64) -> f64,
    beta_max: f64,
    steps: usize,
) -> Option<f64> {
    let ok = |beta: f64| -> bool {
        let a = undamped(omega2, k, beta);
        let g2 = g(beta).powi(2);
        super::numerics::eigenvalues_seq(&a)
            .iter()
            .all(|l| l.re > 0.0 && l.im * l.im < g2 * l.re)
    };
    first_failure(ok, beta_max, steps)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`proportional_boundary`] on two modes against the Routh–Hurwitz boundary of the
    /// closed-form quartic with c1 = c2 = g (both scans of 4096 steps and bisections to the
    /// last bit): the same β to 1e-12.
    #[test]
    fn proportional_boundary_matches_routh_hurwitz() {
        for k in [[[0.0, 1.0], [-1.0, 0.0]], [[0.3, 1.0], [-0.8, -0.4]]] {
            for g in [0.01, 0.1, 1.0] {
                let sys = TwoDof {
                    omega2: [1.0, 6.25],
                    k,
                    c: [g, g],
                };
                let beta_max = 20.0;
                let rh = sys.hurwitz_boundary(beta_max).unwrap();
                let km = Mat::from_fn(2, 2, |i, j| k[i][j]);
                let p = proportional_boundary(&sys.omega2, &km, |_| g, beta_max, 4096).unwrap();
                assert!((p / rh - 1.0).abs() < 1e-12, "g {g}: {p} vs {rh}");
            }
        }
    }
}
