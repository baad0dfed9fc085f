//! The required damping of a branch of the undamped reduced problem (formulation.md,
//! "Required damping"): the V-g criterion's g.

use faer::c64;

/// The damping g = |Im λ| / Re λ that makes an eigenvalue λ of Ω² + β K̄a harmonic when
/// applied to the whole operator, (1 + i g)(Ω² + β K̄a); with λ = (ω + iσ)² it is
/// 2s / (1 − s²), s = σ/ω. 0 on the real axis; infinite for a complex λ with Re λ ≤ 0
/// (no damping makes it harmonic).
pub(crate) fn required_g(lam: c64) -> f64 {
    if lam.im == 0.0 {
        0.0
    } else if lam.re > 0.0 {
        lam.im.abs() / lam.re
    } else {
        f64::INFINITY
    }
}

/// dg/dβ of [`required_g`] at λ moving as dλ/dβ = `dlam` (λ complex, Re λ > 0).
pub(super) fn required_g_rate(lam: c64, dlam: c64) -> f64 {
    let (x, y) = (lam.re, lam.im.abs());
    let dy = dlam.im * lam.im.signum();
    (dy * x - y * dlam.re) / (x * x)
}
