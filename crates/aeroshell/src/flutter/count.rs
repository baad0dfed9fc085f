//! The mode-count loop: a basis's counts marched to β_g until it agrees, then the
//! settled count carried on to the final stop (humps and warnings, damped boundary,
//! flutter mode, optional full-order check).

use super::damped::damped_boundary;
use super::march::{CoalescenceSearch, GCrossing, March, Stop, is_degenerate};
use super::result::{
    Coalescence, Divergence, FlutterInfo, FlutterMode, FlutterResult, ModeCountStep,
};
use super::{Flow, FlutterOptions, Reduced};
use crate::eigen::EigenInfo;
use crate::error::{Error, Result};
use crate::model::Model;
use faer::{Mat, c64};

/// Each count of the loop up to `max_modes` adds half the last, at least this many
/// modes (8, 12, 18, 27, 40, 60, 90, 120 by default): three agreeing counts then span
/// ≈ 2.25× in modes ([`agree`]).
const COUNT_MIN_STEP: usize = 4;

/// The search limit without `beta_max` is this × max ω² / ‖K̄a‖₂: well past any
/// coalescence of the basis, where the aerodynamic term dominates the spectrum.
const LIMIT_FACTOR: f64 = 4.0;

/// The counts of the loop beyond `max_modes` (a plate or panel that has not converged
/// there): 1.5 × the last, up to `extended_max_modes` or the `available` modes.
pub(super) fn extension_counts(opts: &FlutterOptions, available: usize) -> Vec<usize> {
    let top = opts.extended_max_modes.min(available);
    let mut v = Vec::new();
    let mut n = opts.max_modes;
    while opts.modes.is_none() && n < top {
        n = (n + n / 2).min(top);
        v.push(n);
    }
    v
}

/// Mode counts tried by the convergence loop (up to `max_modes`).
pub(super) fn mode_counts(opts: &FlutterOptions, available: usize) -> Vec<usize> {
    if let Some(n) = opts.modes {
        return vec![n.min(available)];
    }
    let mut v = Vec::new();
    let mut n = opts.min_modes.max(2);
    while n < opts.max_modes.min(available) {
        v.push(n);
        n += (n / 2).max(COUNT_MIN_STEP);
    }
    v.push(opts.max_modes.min(available));
    v.dedup();
    v
}

/// One count's boundary: β_g and the onset of its interval.
fn step_of(n: usize, march: &March) -> ModeCountStep {
    let c = march.crossing();
    ModeCountStep {
        modes: n,
        beta_g: c.map(|c| c.beta),
        beta_cr: c.map(|c| march.found()[c.interval].beta_onset),
    }
}

/// Branches trusted in a basis of n modes (at least 2).
fn trusted(opts: &FlutterOptions, n: usize) -> usize {
    ((opts.trusted_fraction * n as f64).ceil() as usize).clamp(2.min(n), n)
}

fn sub(m: &Mat<f64>, n: usize) -> Mat<f64> {
    m.submatrix(0, 0, n, n).to_owned()
}

/// The mode-count loop has converged when β_cr of the last count agrees within
/// `tol` with each of the two counts before it (a span of ≈ 2.25× in modes): one
/// agreeing step can be a plateau of a truncated family. Finding no flutter never
/// agrees: a small basis can lack the partner of the first coalescence (a wide plate's
/// second streamwise mode lies above a dozen spanwise ones), so "none" is only the
/// answer of the largest count.
fn agree(history: &[ModeCountStep], tol: f64) -> bool {
    match history {
        [.., a, b, c] => close(a.beta_g, c.beta_g, tol) && close(b.beta_g, c.beta_g, tol),
        _ => false,
    }
}

/// β_cr of a count `a` and of a later count `c` agree within `tol` (relative to `c`).
fn close(a: Option<f64>, c: Option<f64>, tol: f64) -> bool {
    match (a, c) {
        (Some(p), Some(c)) => ((c - p) / c).abs() <= tol,
        _ => false,
    }
}

/// Whether no count of `history` found flutter (none at all when it is empty).
pub(super) fn no_flutter_yet(history: &[ModeCountStep]) -> bool {
    history.iter().all(|s| s.beta_g.is_none())
}

/// The mode-count loop on one basis: every count marched to its first onset.
pub(super) struct CountLoop {
    /// β_cr against mode count, including the prior counts of smaller bases.
    pub history: Vec<ModeCountStep>,
    /// The last count agreed with the two before it (or the count was fixed), and the
    /// agreement was verified ([`Verify`]).
    pub converged: bool,
    /// An agreement whose verification count lies beyond this basis.
    pub pending: Option<ModeCountStep>,
    /// The march of the last count, stopped at its first onset.
    march: March,
    /// Its mode count.
    n: usize,
    beta_max: f64,
}

/// The search limit: `opts.beta_max`, or [`LIMIT_FACTOR`] max ω² / ‖K̄a‖₂.
fn search_limit(red: &Reduced, opts: &FlutterOptions) -> Result<f64> {
    match opts.beta_max {
        Some(b) => crate::error::positive("aero.beta_max", b),
        None => {
            let wmax = red.modes.omega2.iter().copied().fold(0.0, f64::max);
            let kn = red.ka.norm_l2();
            if kn <= 0.0 {
                return Err(Error::invalid(
                    "aero",
                    "no aerodynamic coupling",
                    "a flow that does work on the modes",
                ));
            }
            Ok(LIMIT_FACTOR * wmax / kn)
        }
    }
}

/// How the mode-count loop confirms an agreement of three counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Verify {
    /// It does not (strips: their bases are the cost, and the cone and cylinder survey
    /// found no coalescence hidden above an agreeing count).
    No,
    /// On a count of at least twice the agreeing one; `more`: a larger basis follows this
    /// one (so a count beyond it is run there, not settled for here).
    Doubled {
        /// A larger basis can follow.
        more: bool,
    },
}

/// The count that confirms an agreement at `n` among `counts` (the loop's counts of every
/// basis): the first at least 2n, at most `max_modes`; none from `max_modes` on (the
/// extension counts serve slowly converging wide panels, where doubling 120–405 modes
/// would cost more than the search).
fn verification_count(counts: &[usize], n: usize, max_modes: usize) -> Option<usize> {
    if n >= max_modes {
        return None;
    }
    counts
        .iter()
        .copied()
        .find(|&c| c > n && c >= (2 * n).min(max_modes))
}

/// The mode-count loop on one basis. `prior` is the history already run on a smaller
/// basis whose modes lead this one: those counts are not marched again.
///
/// Three agreeing counts (n/2.25 … n) can all lack a pair that coalesces first once
/// more modes are trusted (the top third of a basis is not: a coalescence between modes
/// 21–22 needs 33 modes): with [`Verify::Doubled`] the agreement at n is settled only by
/// a count of at least 2n (at most `max_modes`; from `max_modes` on an agreement stands;
/// the counts between are skipped) that agrees with it; one that does not goes on as a
/// new count of the loop. (The seed's Fig. 19 panel at ψ = 30° agrees at 27 modes on
/// modes 3–4, 40 % above the boundary of modes 21–22 that 60 modes hold.) The last count
/// of a complete basis ([`KeptModes::complete`](super::KeptModes)) is converged: it is
/// the full-order answer on the mesh (a ring of 20–70 elements has 120–420 DOFs).
pub(super) fn count_loop(
    red: &Reduced,
    opts: &FlutterOptions,
    prior: &[ModeCountStep],
    pending_in: Option<ModeCountStep>,
    verify: Verify,
    g: f64,
) -> Result<CountLoop> {
    let nk = red.len();
    let beta_max = search_limit(red, opts)?;
    let search = |n: usize| CoalescenceSearch {
        beta_max,
        refine_tolerance: opts.refine_tolerance,
        record_loci: true,
        stop: Stop::AtG,
        trusted: trusted(opts, n),
        g,
    };
    let fixed = opts.modes.is_some();
    let mut history: Vec<ModeCountStep> = if fixed { Vec::new() } else { prior.to_vec() };
    let done = history.last().map_or(0, |s| s.modes);
    let mut counts: Vec<usize> = mode_counts(opts, nk)
        .into_iter()
        .chain(extension_counts(opts, nk))
        .filter(|&c| c > done)
        .collect();
    // Every count of the loop, on any basis (the verification count may lie beyond this
    // one).
    let all_counts: Vec<usize> = mode_counts(opts, usize::MAX)
        .into_iter()
        .chain(extension_counts(opts, usize::MAX))
        .collect();
    // An agreement reached on a smaller basis still waits for its verification.
    let mut pending: Option<ModeCountStep> = match verify {
        Verify::Doubled { .. } if !fixed => pending_in,
        _ => None,
    };
    let more = matches!(verify, Verify::Doubled { more: true });
    // A larger basis that kept no more modes (a strip whose extra modes are all of other
    // harmonics) adds no count: its march is run for the result, not for the history.
    let rerun = counts.is_empty();
    if rerun {
        counts.push(nk);
    }
    let mut chosen: Option<(usize, March)> = None;
    let mut converged = fixed;
    for &n in &counts {
        // The counts beyond `max_modes` serve a β_cr that converges slowly (wide panels);
        // with no flutter below the search limit on any count up to it (a small
        // `beta_max`), they would only climb to 480 modes for nothing.
        if n > opts.max_modes && no_flutter_yet(&history) && chosen.is_some() {
            break;
        }
        // Waiting for a verification, the counts below its target are skipped, but for
        // the last one of a basis, which is marched: as the verification when no larger
        // basis follows, else as an ordinary count (the target is run on a larger basis).
        let last_here = counts.last() == Some(&n);
        let verifying = match &pending {
            // A rerun adds no count, so it cannot verify.
            _ if rerun => false,
            None => false,
            Some(p) => match verification_count(&all_counts, p.modes, opts.max_modes) {
                Some(t) if n < t => {
                    if !last_here {
                        continue;
                    }
                    !more
                }
                _ => true,
            },
        };
        let mut march = March::with_options(
            &red.modes.omega2[..n],
            sub(&red.ka, n).as_ref(),
            &search(n),
            &opts.march,
        );
        if let Some(b) = history.last().and_then(|s| s.beta_g) {
            march.guide(b);
        }
        march.run(Stop::AtG)?;
        if !rerun {
            history.push(step_of(n, &march));
        }
        chosen = Some((n, march));
        if !fixed {
            let last = history.last().and_then(|s| s.beta_g);
            if verifying {
                // The verification count: settled if it agrees, a new count otherwise.
                let verified = pending.take().and_then(|p| p.beta_g);
                converged = close(verified, last, opts.mode_tolerance);
            } else if pending.is_some() {
                // An ordinary count while the verification waits for a larger basis.
            } else if agree(&history, opts.mode_tolerance) {
                match verify {
                    Verify::No => converged = true,
                    // The largest count has nothing to be verified by.
                    Verify::Doubled { .. }
                        if verification_count(&all_counts, n, opts.max_modes).is_none() =>
                    {
                        converged = true
                    }
                    Verify::Doubled { .. } => pending = history.last().cloned(),
                }
            }
            // Every mode of a complete basis: no truncation left to converge.
            if n == nk && red.modes.complete {
                converged = true;
            }
            if converged {
                break;
            }
        }
    }
    let Some((n, march)) = chosen else {
        return Err(Error::invalid("modes.count", nk, "at least 2 kept modes"));
    };
    Ok(CountLoop {
        history,
        converged,
        pending,
        march,
        n,
        beta_max,
    })
}

/// The search on one basis: the mode-count loop (its agreements verified within the
/// basis per `verify`), then [`finish`].
pub(super) fn solve(
    model: &Model,
    red: &Reduced,
    einfo: EigenInfo,
    flow: &Flow,
    opts: &FlutterOptions,
    verify: Verify,
) -> Result<FlutterResult> {
    let g = opts.damping_g(flow);
    let lp = count_loop(red, opts, &[], None, verify, g)?;
    finish(model, red, einfo, flow, opts, lp, opts.extend_past_boundary)
}

/// An onset of a pair degenerate at β = 0 below this share of the search limit is 0⁺:
/// with g = 0 the march brackets such a pair down to where round-off tells complex from
/// real. A degenerate pair whose copies stay real (a mirror-symmetric wall's mode and its
/// rotation, uncoupled) and that coalesces later has a genuine onset far above it.
const FROM_ZERO_ONSET: f64 = 1e-4;

/// The flutter mode is the eigenvector at β_onset (1 + this): just inside the interval,
/// where the pair is complex and distinct (at the onset itself the two eigenvectors
/// coincide).
const MODE_OFFSET: f64 = 1e-4;

/// The settled basis carries its march on from β_g to the final stop (`extend` × β_g,
/// or the limit when `None`), then the humps and warnings, the damped boundary, the
/// flutter mode and the optional full-order check.
pub(super) fn finish(
    model: &Model,
    red: &Reduced,
    einfo: EigenInfo,
    flow: &Flow,
    opts: &FlutterOptions,
    lp: CountLoop,
    extend: Option<f64>,
) -> Result<FlutterResult> {
    let CountLoop {
        history,
        converged,
        pending: _,
        mut march,
        n,
        beta_max,
    } = lp;
    let g = opts.damping_g(flow);
    let stop = extend.map_or(Stop::Limit, |extend| Stop::PastG { extend });
    march.run(stop)?;
    let beta_searched = march.beta();
    let crossing: Option<GCrossing> = march.crossing().copied();
    let peaks_at_g = march.peaks_at_g().to_vec();
    let divergence = march.divergences().first().map(|d| Divergence {
        mode: red.modes.kept[d.branch] + 1,
        ..d.clone()
    });
    let (mut found, loci) = march.finish()?;
    // Branch indices → natural-mode numbers.
    for c in &mut found {
        c.modes = (
            red.modes.kept[c.modes0.0] + 1,
            red.modes.kept[c.modes0.1] + 1,
        );
    }
    let critical = crossing.map(|x| x.interval);
    let first = critical.map(|k| found[k].clone());
    let omega2 = &red.modes.omega2[..n];
    // A pair degenerate at β = 0 that turns complex at once has no onset: β_cr = β_g.
    // (Opened at 0⁺ by the march, or, with g = 0, bracketed down to round-off.)
    let from_zero = first.as_ref().is_some_and(|c| {
        c.beta_onset == 0.0
            || (is_degenerate(omega2[c.modes0.0], omega2[c.modes0.1])
                && c.beta_onset <= FROM_ZERO_ONSET * beta_max)
    });
    let beta_g = crossing.map(|x| x.beta);
    let undamped_beta_cr = match from_zero {
        true => beta_g,
        false => first.as_ref().map(|c| c.beta_onset),
    };
    // A hump still open at β_g has its peak over its part below β_g.
    let humps: Vec<Coalescence> = found
        .iter()
        .enumerate()
        .filter(|&(k, c)| Some(k) != critical && beta_g.is_none_or(|b| c.beta_onset < b))
        .map(|(k, c)| {
            let mut h = c.clone();
            if let Some(&(_, peak, at)) = peaks_at_g.iter().find(|p| p.0 == k) {
                (h.peak_g, h.beta_peak) = (peak, at);
            }
            h
        })
        .collect();
    let mut warnings = Vec::new();
    if from_zero && let Some(c) = &first {
        warnings.push(format!(
            "modes {}-{} are complex from beta = 0+ (a degenerate pair, e.g. a helical pair of an angle-ply shell of revolution): no coalescence onset, beta_cr = beta_g",
            c.modes.0, c.modes.1
        ));
    }
    if g > 0.0 {
        let share = opts.hump_warning_share;
        for h in humps.iter().filter(|h| h.peak_g >= share * g) {
            warnings.push(format!(
                "hump of modes {}-{} (onset beta {:.6e}, peak g {:.3e}) within a factor {} of structural_damping_g = {g}: the boundary depends on the chosen g",
                h.modes.0,
                h.modes.1,
                h.beta_onset,
                h.peak_g,
                1.0 / share
            ));
        }
    }
    let ka = sub(&red.ka, n);
    let damped = if flow.damping.is_some() || flow.damping_ratio > 0.0 {
        // The whole basis, with roots that live on its untrusted top ignored (they give
        // truncation artefacts here as they do undamped).
        let c0 = sub(red.c0(), n);
        Some(damped_boundary(
            omega2,
            ka.as_ref(),
            c0.as_ref(),
            flow,
            &found,
            beta_max,
            opts.refine_tolerance,
            trusted(opts, n),
            g,
        )?)
    } else {
        None
    };
    let mode = match (&first, crossing) {
        (Some(c), Some(x)) if from_zero => Some(flutter_mode(red, &ka, n, x.beta, x.lam)?),
        (Some(c), _) => Some(flutter_mode(
            red,
            &ka,
            n,
            c.beta_onset * (1.0 + MODE_OFFSET),
            c64::new(c.omega * c.omega, 0.0),
        )?),
        _ => None,
    };
    let full_order_beta = match (&first, opts.full_order_check) {
        (Some(c), true) => super::full_order::full_order_beta(model, flow, c.beta_onset)?,
        _ => None,
    };
    let circumferential_purity = match (&red.modes.purity, &first) {
        (Some(p), Some(c)) => p[..=c.modes0.0.max(c.modes0.1)]
            .iter()
            .copied()
            .reduce(f64::min),
        _ => None,
    };
    let omega_g = crossing.map(|x| x.lam.sqrt().re);
    // With damping in the flow the headline is the damped system's.
    let (beta_cr, omega_cr, beta_g, omega_g) = match &damped {
        Some(d) => (d.beta, d.omega, d.beta_g, d.omega_g),
        None => (
            undamped_beta_cr,
            match from_zero {
                true => omega_g,
                false => first.as_ref().map(|c| c.omega),
            },
            beta_g,
            omega_g,
        ),
    };
    Ok(FlutterResult {
        beta_cr,
        omega_cr,
        coalescing_modes: first.as_ref().map(|c| c.modes),
        beta_g,
        omega_g,
        structural_damping_g: g,
        undamped_beta_cr,
        humps,
        warnings,
        coalescences: found,
        critical_interval: critical,
        divergence,
        damped,
        frequencies: omega2.iter().map(|w| w.max(0.0).sqrt()).collect(),
        loci,
        mode,
        info: FlutterInfo {
            modes_used: n,
            converged,
            fixed_count: opts.modes.is_some(),
            history,
            beta_max,
            beta_searched,
            dropped_modes: red.modes.dropped.clone(),
            other_harmonic_modes: red.modes.other_harmonics.clone(),
            eigen: einfo,
            full_order_beta,
            circumferential_purity,
            basis_error: None,
        },
    })
}

/// Eigenvector of Ω² + β K̄a for its complex eigenvalue nearest `target`, expanded to the
/// FE DOFs.
fn flutter_mode(
    red: &Reduced,
    ka: &Mat<f64>,
    n: usize,
    beta: f64,
    target: c64,
) -> Result<FlutterMode> {
    let a = Mat::from_fn(n, n, |i, j| {
        beta * ka[(i, j)] + if i == j { red.modes.omega2[i] } else { 0.0 }
    });
    let e = a.eigen().map_err(|e| Error::linalg("flutter mode", e))?;
    let k = (0..n)
        .filter(|&k| e.S()[k].im > 0.0)
        .min_by(|&x, &y| {
            (e.S()[x] - target)
                .norm()
                .total_cmp(&(e.S()[y] - target).norm())
        })
        .unwrap_or(0);
    let nd = red.modes.phi.nrows();
    let mut v = vec![c64::new(0.0, 0.0); nd];
    for j in 0..n {
        let q = e.U()[(j, k)];
        for (i, vi) in v.iter_mut().enumerate() {
            *vi += q * red.modes.phi[(i, j)];
        }
    }
    let big = v
        .iter()
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or(c64::new(1.0, 0.0));
    let scale = if big.norm() > 0.0 {
        big.conj() / (big.norm() * big.norm())
    } else {
        c64::new(1.0, 0.0)
    };
    Ok(FlutterMode {
        re: v.iter().map(|z| (z * scale).re).collect(),
        im: v.iter().map(|z| (z * scale).im).collect(),
    })
}
