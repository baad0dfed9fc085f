//! The damped boundary: s² q + s C̄ q + (Ω² + β K̄a) q = 0 solved in companion form,
//! flutter where a root first crosses into Re s > 0. C̄ = μ(β) C̄0 + diag(2ζω).
//!
//! The seed's eq. 16 criterion, k_i² / k_r ≥ (μ c)² with c the modal damping per unit
//! μ, is exact when C̄ = μ c I (no in-plane inertia in the modes, no structural
//! damping); it is reported beside the companion-form answer.

use super::march::{complex_scale, eigenvalues, is_complex};
use super::result::{Coalescence, DampedBoundary};
use super::{AeroDamping, Flow};
use crate::eigen::nonsymmetric::nonsymmetric_eigenvalues;
use crate::error::{Error, Result};
use faer::{Mat, MatRef, c64};

/// Evenly spaced probes of (0, β_max] on which the damped boundaries are first
/// bracketed (with [`INTERVAL_PROBES`] inside each undamped interval).
const PROBES: usize = 256;

/// Probes inside each undamped interval, as shares of its length from the onset: the
/// damped boundary lies just past the onset when the damping is light.
const INTERVAL_PROBES: [f64; 5] = [1e-4, 1e-3, 1e-2, 0.1, 0.5];

/// A root s = σ + iω grows when σ exceeds this share of the basis's largest natural
/// frequency.
const GROWTH_SHARE: f64 = 1e-10;

/// A companion-form root lives in the trusted part of the basis when at least this
/// share of its eigenvector's displacement part lies on the trusted modes.
const TRUSTED_SHARE: f64 = 0.5;

/// The shift of the inverse iteration off its root, relative to ‖A‖: keeps the complex
/// LU regular and still converges in two steps.
const INVERSE_SHIFT: f64 = 1e-10;

/// Largest `key` (Re s, or the required damping 2 Re s / |Im s|) of the companion-form
/// roots at β, over the roots that live in the trusted part of the basis
/// ([`TRUSTED_SHARE`] of the displacement part of the eigenvector on the first
/// `trusted` modes; the top of a truncated basis gives artefacts): Re s and |Im s| of
/// that root.
///
/// The roots come from the eigenvalues-only QR of [`crate::eigen::nonsymmetric`]; an
/// eigenvector is computed only for the candidates, in decreasing Re s, by inverse
/// iteration, until one lives in the trusted part (a full eigendecomposition of the
/// companion matrix can stall in the 2 × 2 swaps of its Schur reordering).
fn growth(
    omega2: &[f64],
    ka: MatRef<'_, f64>,
    c0: MatRef<'_, f64>,
    flow: &Flow,
    beta: f64,
    trusted: usize,
    key: impl Fn(c64) -> f64,
) -> Result<(f64, f64)> {
    let n = omega2.len();
    let mu = flow.damping.map_or(0.0, |d| d.mu(beta));
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - n == i)),
        (false, true) => -(beta * ka[(i - n, j)] + if i - n == j { omega2[j] } else { 0.0 }),
        (false, false) => {
            let (r, c) = (i - n, j - n);
            -(mu * c0[(r, c)]
                + if r == c {
                    2.0 * flow.damping_ratio * omega2[r].max(0.0).sqrt()
                } else {
                    0.0
                })
        }
    });
    let mut roots = nonsymmetric_eigenvalues(a.as_ref())?;
    // One root of each conjugate pair (the growth test uses |Im s|), largest key first.
    roots.retain(|s| s.im >= 0.0);
    roots.sort_by(|x, y| key(*y).total_cmp(&key(*x)));
    for s in roots {
        let u = inverse_iteration(a.as_ref(), s)?;
        let total: f64 = (0..n).map(|i| u[i].norm_sqr()).sum();
        let inside: f64 = (0..trusted.min(n)).map(|i| u[i].norm_sqr()).sum();
        if inside >= TRUSTED_SHARE * total {
            return Ok((s.re, s.im.abs()));
        }
    }
    Ok((f64::NEG_INFINITY, 0.0))
}

/// The eigenvector of real `a` for its eigenvalue near `s`: two steps of inverse
/// iteration (A − s' I) x_{k+1} = x_k on a pseudo-random start, with s' = s moved off
/// the exact root by [`INVERSE_SHIFT`] ‖A‖ so the complex LU stays regular.
fn inverse_iteration(a: MatRef<'_, f64>, s: c64) -> Result<Vec<c64>> {
    let n = a.nrows();
    let scale = a.norm_max().max(f64::MIN_POSITIVE);
    let shift = s + c64::new(INVERSE_SHIFT * scale, INVERSE_SHIFT * scale);
    let m = Mat::<c64>::from_fn(n, n, |i, j| {
        let v = c64::new(a[(i, j)], 0.0);
        if i == j { v - shift } else { v }
    });
    let lu = m.partial_piv_lu();
    let mut x = Mat::<c64>::from_fn(n, 1, |i, _| {
        let t = (i as f64 + 1.0) * 0.618_033_988_75;
        c64::new(t - t.floor() - 0.5, 0.25)
    });
    for _ in 0..2 {
        x = faer::linalg::solvers::Solve::solve(&lu, &x);
        let norm = (0..n).map(|i| x[(i, 0)].norm_sqr()).sum::<f64>().sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(Error::linalg(
                "companion-form flutter eigenvector",
                "inverse iteration broke down",
            ));
        }
        x = Mat::from_fn(n, 1, |i, _| x[(i, 0)] / norm);
    }
    Ok((0..n).map(|i| x[(i, 0)]).collect())
}

/// First β in (0, beta_max] at which the damped system is unstable (`beta`), and the
/// first at which a root's required damping 2 Re s / |Im s| reaches `g` (`beta_g`; the
/// same when `g` = 0). The undamped coalescence intervals guide the probes; bisection
/// refines to `tol`.
pub(crate) fn damped_boundary(
    omega2: &[f64],
    ka: MatRef<'_, f64>,
    c0: MatRef<'_, f64>,
    flow: &Flow,
    undamped: &[Coalescence],
    beta_max: f64,
    tol: f64,
    trusted: usize,
    g: f64,
) -> Result<DampedBoundary> {
    // A root s = σ + iω grows when σ > 0 beyond round-off: σ above [`GROWTH_SHARE`] of
    // the basis's largest natural frequency. Roots without any damping (in-plane modes
    // under aerodynamic damping only) come out of the balanced QR with |σ| of order
    // 1e-16 ω_max, so they never count. The threshold must stay far below the growth
    // near a boundary, which is O(ζω) when small modal damping destabilises
    // (Ziegler–Bolotin): a test on 2σω relative to max ω² would hide growth up to
    // σ/ω ∝ (ω_max/ω)² and lift the boundary at small ζ instead of letting it return to
    // the undamped β as ζ → 0 (tests/flutter.rs, `*_routh_hurwitz*`,
    // `ss_plate_small_modal_damping*`).
    let wmax = omega2.iter().copied().fold(0.0, f64::max).max(0.0).sqrt();
    let mut probes: Vec<f64> = (1..=PROBES)
        .map(|k| beta_max * k as f64 / PROBES as f64)
        .collect();
    for c in undamped {
        let end = c.beta_end.unwrap_or(beta_max);
        for f in INTERVAL_PROBES {
            probes.push(c.beta_onset + f * (end - c.beta_onset));
        }
    }
    probes.retain(|&b| b > 0.0 && b <= beta_max);
    probes.sort_by(f64::total_cmp);
    let unstable = |b: f64| -> Result<(bool, f64)> {
        let (re, im) = growth(omega2, ka, c0, flow, b, trusted, |s| s.re)?;
        Ok((re > GROWTH_SHARE * wmax, im))
    };
    let needs_g = |b: f64| -> Result<(bool, f64)> {
        let ratio = |s: c64| match s.im.abs() > 0.0 {
            true => 2.0 * s.re / s.im.abs(),
            false => f64::NEG_INFINITY,
        };
        let (re, im) = growth(omega2, ka, c0, flow, b, trusted, ratio)?;
        Ok((
            im > 0.0 && re > GROWTH_SHARE * wmax && 2.0 * re / im >= g,
            im,
        ))
    };
    let eq16 = eq16_boundary(omega2, ka, c0, flow, &probes, tol)?;
    let first = first_where(&probes, 0, tol, unstable)?;
    let (beta, omega) = first.map(|(b, w, _)| (b, w)).unzip();
    // A root that needs g > 0 grows, so no probe before the first unstable one can.
    let (beta_g, omega_g) = match (g > 0.0, first) {
        (true, Some((_, _, k))) => first_where(&probes, k, tol, needs_g)?
            .map(|(b, w, _)| (b, w))
            .unzip(),
        (true, None) => (None, None),
        (false, _) => (beta, omega),
    };
    Ok(DampedBoundary {
        beta,
        omega,
        mu: beta.and_then(|b| flow.damping.map(|d| d.mu(b))),
        beta_eq16: eq16,
        beta_g,
        omega_g,
    })
}

/// The first β of `probes[start..]` where `holds(β)` (true, a value there), refined by
/// bisection to `tol` from the probe before it (none holds before `start`); with the
/// value at the refined β and the index of the probe that first held.
fn first_where<T: Copy>(
    probes: &[f64],
    start: usize,
    tol: f64,
    holds: impl Fn(f64) -> Result<(bool, T)>,
) -> Result<Option<(f64, T, usize)>> {
    let mut lo = match start {
        0 => 0.0,
        k => probes[k - 1],
    };
    let mut hit = None;
    for (k, &b) in probes.iter().enumerate().skip(start) {
        let (yes, v) = holds(b)?;
        if yes {
            hit = Some((b, v, k));
            break;
        }
        lo = b;
    }
    let Some((mut hi, mut at, k)) = hit else {
        return Ok(None);
    };
    while hi - lo > tol * hi {
        let mid = 0.5 * (lo + hi);
        match holds(mid)? {
            (true, v) => (hi, at) = (mid, v),
            (false, _) => lo = mid,
        }
    }
    Ok(Some((hi, at, k)))
}

/// Seed eq. 16: first β where some complex ω² has Im² / Re ≥ (μ c)², c = mean
/// diagonal of C̄0 (= 1/I0 for purely transverse modes): the first probe where it
/// holds, refined by bisection to `tol` from the probe before it.
fn eq16_boundary(
    omega2: &[f64],
    ka: MatRef<'_, f64>,
    c0: MatRef<'_, f64>,
    flow: &Flow,
    probes: &[f64],
    tol: f64,
) -> Result<Option<f64>> {
    let n = omega2.len();
    let c = (0..n).map(|i| c0[(i, i)]).sum::<f64>() / n as f64;
    let holds = |b: f64| -> Result<(bool, ())> {
        let g = flow.damping.map_or(0.0, |d: AeroDamping| d.mu(b)) * c;
        let lam = eigenvalues(omega2, ka, b)?;
        let scale = complex_scale(&lam);
        let yes = lam
            .iter()
            .any(|&z| is_complex(z, scale) && z.re > 0.0 && z.im * z.im / z.re >= g * g);
        Ok((yes, ()))
    };
    Ok(first_where(probes, 0, tol, holds)?.map(|(b, _, _)| b))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `growth` (QR roots, inverse iteration for the candidates) against the full
    /// eigendecomposition, on small random damped systems where faer's is
    /// fast: the same largest trusted Re s and its |Im s|.
    #[test]
    fn growth_matches_the_full_eigendecomposition() {
        let n = 7;
        let omega2: Vec<f64> = (0..n).map(|i| (1.0 + i as f64).powi(2)).collect();
        let r = |i: usize, j: usize, s: usize| {
            let t = ((i * 31 + j * 17 + s * 7) as f64 * 0.618_033_988_75).fract();
            t - 0.5
        };
        let ka = Mat::from_fn(
            n,
            n,
            |i, j| if i == j { 0.0 } else { r(i, j, 1) - r(j, i, 1) },
        );
        let c0 = Mat::from_fn(n, n, |i, j| {
            0.1 * (r(i, j, 2) + r(j, i, 2)) + f64::from(u8::from(i == j))
        });
        let flow = Flow {
            damping: Some(AeroDamping::Mu(0.05)),
            damping_ratio: 0.02,
            ..Default::default()
        };
        for (beta, trusted) in [(0.5, 7), (3.0, 7), (6.0, 5), (12.0, 4)] {
            let (re, im) = growth(
                &omega2,
                ka.as_ref(),
                c0.as_ref(),
                &flow,
                beta,
                trusted,
                |s| s.re,
            )
            .unwrap();
            let mu = 0.05;
            let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
                (true, true) => 0.0,
                (true, false) => f64::from(u8::from(j - n == i)),
                (false, true) => {
                    -(beta * ka[(i - n, j)] + if i - n == j { omega2[j] } else { 0.0 })
                }
                (false, false) => {
                    let (p, q) = (i - n, j - n);
                    -(mu * c0[(p, q)] + if p == q { 0.04 * omega2[p].sqrt() } else { 0.0 })
                }
            });
            let e = a.eigen().unwrap();
            let mut best = (f64::NEG_INFINITY, 0.0);
            for k in 0..2 * n {
                let (s, u) = (e.S()[k], e.U().col(k));
                let total: f64 = (0..n).map(|i| u[i].norm_sqr()).sum();
                let inside: f64 = (0..trusted).map(|i| u[i].norm_sqr()).sum();
                if inside >= 0.5 * total && s.re > best.0 {
                    best = (s.re, s.im.abs());
                }
            }
            assert!(
                (re - best.0).abs() <= 1e-9 * (1.0 + best.0.abs()),
                "beta {beta}: {re} vs {}",
                best.0
            );
            assert!(
                (im - best.1).abs() <= 1e-9 * (1.0 + best.1),
                "beta {beta}: {im} vs {}",
                best.1
            );
        }
    }

    use aeroshell_reference::damping::{TwoDof, vanishing_damping_limit};

    /// Relative difference.
    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// Two-mode systems shaped like the SS square plate's first coalescence (ω1² = 1,
    /// ω2² = 6.25: its (1,1) and (2,1) modes have ω2/ω1 = 5/2): piston theory's antisymmetric
    /// coupling K = [[0, 1], [−1, 0]] of simply supported modes, and a coupling with a
    /// diagonal (as the curvature correction or a clamped edge gives).
    const TWO_MODE_OMEGA2: [f64; 2] = [1.0, 6.25];
    const TWO_MODE_COUPLINGS: [[[f64; 2]; 2]; 2] =
        [[[0.0, 1.0], [-1.0, 0.0]], [[0.3, 1.0], [-0.8, -0.4]]];

    /// `damped_boundary` on a two-mode system: the production search limit
    /// 4 max ω² / ‖K‖₂, the default refinement, no undamped intervals to guide the probes.
    fn two_mode_damped(k: [[f64; 2]; 2], c0: [f64; 2], flow: &Flow) -> DampedBoundary {
        let ka = Mat::from_fn(2, 2, |i, j| k[i][j]);
        let c0 = Mat::from_fn(2, 2, |i, j| if i == j { c0[i] } else { 0.0 });
        let beta_max = 4.0 * TWO_MODE_OMEGA2[1] / ka.norm_l2();
        damped_boundary(
            &TWO_MODE_OMEGA2,
            ka.as_ref(),
            c0.as_ref(),
            flow,
            &[],
            beta_max,
            crate::flutter::FlutterOptions::default().refine_tolerance,
            2,
            0.0,
        )
        .unwrap()
    }

    /// The Routh–Hurwitz boundary of the same system, searched over the same range.
    fn two_mode_hurwitz(k: [[f64; 2]; 2], c: [f64; 2]) -> f64 {
        let beta_max = 4.0 * TWO_MODE_OMEGA2[1] / Mat::from_fn(2, 2, |i, j| k[i][j]).norm_l2();
        TwoDof {
            omega2: TWO_MODE_OMEGA2,
            k,
            c,
        }
        .hurwitz_boundary(beta_max)
        .expect("a Routh-Hurwitz boundary")
    }

    /// Aerodynamic damping only, C = μ c I, on two modes: `damped_boundary` (companion-form
    /// QR roots, bisection) against the first β where the closed-form quartic
    /// det(s² I + s C + Ω² + β K) fails Routh–Hurwitz (own scan and bisection), and the
    /// seed's eq. 16 value, exact for C = μ c I (each eigenvalue λ of Ω² + βK gives
    /// s² + μc s + λ = 0, neutral where Im² λ / Re λ = (μc)²), against the same. For the
    /// antisymmetric coupling Routh–Hurwitz also matches the closed form
    /// β = √(Δ² + (μc)² S)/k, Δ = (ω2² − ω1²)/2, S = (ω1² + ω2²)/2, to 1e-12. Tolerance 2e-6:
    /// both searches stop within the refine tolerance 1e-6 above the crossing, and the growth
    /// threshold (Re s > 1e-10 ω_max) adds little (measured ≤ 6e-7 in all).
    #[test]
    fn damped_boundary_matches_routh_hurwitz_with_aerodynamic_damping() {
        for k in TWO_MODE_COUPLINGS {
            for (mu, c) in [(0.01, 1.0), (0.1, 1.0), (0.5, 2.0)] {
                let g = mu * c;
                let flow = Flow {
                    damping: Some(AeroDamping::Mu(mu)),
                    ..Default::default()
                };
                let d = two_mode_damped(k, [c, c], &flow);
                let rh = two_mode_hurwitz(k, [g, g]);
                let (beta, eq16) = (d.beta.unwrap(), d.beta_eq16.unwrap());
                println!(
                    "K {k:?}, mu c = {g}: Routh-Hurwitz {rh:.10}, damped {beta:.10}, eq. 16 {eq16:.10}"
                );
                if k[0][0] == 0.0 && k[1][1] == 0.0 {
                    let [w1, w2] = TWO_MODE_OMEGA2;
                    let (delta, s) = (0.5 * (w2 - w1), 0.5 * (w1 + w2));
                    let closed = (delta * delta + g * g * s).sqrt() / k[0][1].abs();
                    assert!(rel(rh, closed) < 1e-12, "RH {rh} closed form {closed}");
                }
                assert!(rel(beta, rh) < 2e-6, "damped {beta} RH {rh}");
                assert!(rel(eq16, rh) < 2e-6, "eq. 16 {eq16} RH {rh}");
            }
        }
    }

    /// Uniform modal structural damping, C = diag(2ζω1, 2ζω2), no aerodynamic damping:
    /// `damped_boundary` against the Routh–Hurwitz boundary of the closed-form quartic for
    /// ζ = 0.05 … 1e-3. Tolerance 2e-6 as for aerodynamic damping (measured ≤ 8e-7).
    #[test]
    fn damped_boundary_matches_routh_hurwitz_with_modal_damping() {
        let w = TWO_MODE_OMEGA2.map(f64::sqrt);
        for k in TWO_MODE_COUPLINGS {
            for zeta in [0.05, 0.02, 5e-3, 1e-3] {
                let flow = Flow {
                    damping_ratio: zeta,
                    ..Default::default()
                };
                let beta = two_mode_damped(k, [0.0, 0.0], &flow).beta.unwrap();
                let rh = two_mode_hurwitz(k, [2.0 * zeta * w[0], 2.0 * zeta * w[1]]);
                println!("K {k:?}, zeta {zeta}: Routh-Hurwitz {rh:.10}, damped {beta:.10}");
                assert!(rel(beta, rh) < 2e-6, "zeta {zeta}: damped {beta} RH {rh}");
            }
        }
    }

    /// Ziegler–Bolotin paradox on two modes: as uniform modal damping ζ → 0 the damped
    /// boundary tends to the closed-form limit √(c1 c2)|p2 − p1| = (c1 + c2) κ β (derived from
    /// Routh–Hurwitz in `reference::damping::TwoDof::vanishing_damping_limit`), below the
    /// undamped coalescence |p2 − p1| = 2κβ; for the antisymmetric coupling by the factor
    /// 2√(ω1 ω2)/(ω1 + ω2) = 0.9035 (ω2/ω1 = 2.5). Checked: the factor (1e-12); the first-order
    /// N-mode criterion of `reference::damping::vanishing_damping_limit` (left/right
    /// eigenvectors, used on the plate below) gives the same limit (1e-9); the Routh–Hurwitz
    /// boundary approaches it at the derived rate ζ² (the ratio of the distances at ζ = 1e-2
    /// and 1e-3 within 5 % of 100); `damped_boundary` at ζ = 1e-4 is within 3e-6 of it
    /// (refinement 1e-6, distance O(ζ²) = 2e-8, and the growth threshold; measured 1.0e-6 and
    /// 5e-7).
    /// Damping proportional to the identity has no such effect (`..._aerodynamic_damping`:
    /// μ → 0 gives back the coalescence).
    #[test]
    fn small_modal_damping_destabilises_below_the_coalescence() {
        let w = TWO_MODE_OMEGA2.map(f64::sqrt);
        for k in TWO_MODE_COUPLINGS {
            let sys = |zeta: f64| TwoDof {
                omega2: TWO_MODE_OMEGA2,
                k,
                c: [2.0 * zeta * w[0], 2.0 * zeta * w[1]],
            };
            let coalescence = sys(1.0).coalescence().unwrap();
            let limit = sys(1.0).vanishing_damping_limit().unwrap();
            let ka = Mat::from_fn(2, 2, |i, j| k[i][j]);
            let d = Mat::from_fn(2, 2, |i, j| if i == j { 2.0 * w[i] } else { 0.0 });
            let first_order =
                vanishing_damping_limit(&TWO_MODE_OMEGA2, &ka, &d, 2.0 * coalescence, 256).unwrap();
            let rh: Vec<f64> = [1e-2, 1e-3].map(|z| two_mode_hurwitz(k, sys(z).c)).to_vec();
            let damped = two_mode_damped(
                k,
                [0.0, 0.0],
                &Flow {
                    damping_ratio: 1e-4,
                    ..Default::default()
                },
            )
            .beta
            .unwrap();
            println!(
                "K {k:?}: coalescence {coalescence:.8}, limit {limit:.8} ({:.5}), first order {first_order:.8}, RH(1e-2, 1e-3) {rh:?}, damped(1e-4) {damped:.8}",
                limit / coalescence
            );
            assert!(limit < 0.95 * coalescence);
            if k[0][0] == 0.0 && k[1][1] == 0.0 {
                let factor = 2.0 * (w[0] * w[1]).sqrt() / (w[0] + w[1]);
                assert!(rel(limit / coalescence, factor) < 1e-12);
            }
            assert!(rel(first_order, limit) < 1e-9, "first order {first_order}");
            let rate = (rh[0] - limit) / (rh[1] - limit);
            assert!(rh[1] > limit && rel(rate, 100.0) < 0.05, "rate {rate}");
            assert!(rel(damped, limit) < 3e-6, "damped {damped} limit {limit}");
        }
    }
}
