//! The ladder of natural-mode bases of one structure and the flutter search on it:
//! the mode-count loop ([`super::count`]) on the smallest basis that converges.

use super::count;
use super::modal::{ModalBasis, Reduced};
use super::options::check_extension;
use super::{Flow, FlutterOptions, FlutterResult};
use crate::eigen::{EigenInfo, Modes};
use crate::error::{Error, Result};
use crate::model::Model;
use std::sync::OnceLock;

/// A shell of revolution modelled by a symmetric or cyclic strip (its basis keeps only
/// the n-wave share of the natural modes).
fn is_strip(model: &Model) -> bool {
    use crate::model::CircumferentialModel::{CyclicStrip, SymmetricStrip};
    model.geometry().is_revolution()
        && matches!(
            model.options().circumferential,
            SymmetricStrip | CyclicStrip
        )
}

/// How the mode-count loop verifies an agreement on `model`: on twice the count on plates,
/// panels and the full shell mesh; not on a strip or a ring, whose bases hold the n-wave
/// modes of one harmonic only (the shell survey found no agreement among those that a
/// larger count moved, and on a strip the check would cost a basis 4–7× the kept modes).
fn verify_on(model: &Model, more: bool) -> count::Verify {
    let one_harmonic = is_strip(model) || model.ring_waves().is_some();
    match one_harmonic {
        true => count::Verify::No,
        false => count::Verify::Doubled { more },
    }
}

/// `opts` as the mode-count loop uses them on `model`: a strip stops at `max_modes`
/// (its extension is switched off), so that the basis ladder and every loop over a
/// given basis agree.
fn loop_options(model: &Model, opts: &FlutterOptions) -> FlutterOptions {
    let mut o = *opts;
    if is_strip(model) {
        o.extended_max_modes = o.max_modes;
    }
    o
}

/// Natural-mode bases of growing size for the flutter searches of one structure.
///
/// A search starts on the smallest basis and moves to the next only while its
/// mode-count loop has not converged; most structures converge with 20–30 modes. Each
/// basis (modes, eigen diagnostics and flow-independent projections) is computed once,
/// on first use, and shared by every flow searched on it, also across threads. On the
/// sparse path a basis extends the one below it ([`Model::modes_extending`]): only the
/// new modes are converged, the earlier ones are kept, so β_cr moves by round-off of
/// the modes only (below the default refine tolerance).
pub struct FlutterBases<'m> {
    model: &'m Model,
    opts: FlutterOptions,
    sizes: Vec<BasisSize>,
    bases: Vec<OnceLock<Result<Basis>>>,
}

/// The size of one basis of the ladder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum BasisSize {
    /// This many natural modes.
    Count(usize),
    /// A strip basis sized from the one below it: enough modes for the loop's next
    /// count above the kept ones at the share kept so far (+ `size_margin`), at most
    /// `strip_max_factor` × `max_modes` and the DOFs.
    FromBelow,
}

/// Largest residual of a basis whose modes the next basis is built on (deflated from
/// its Lanczos): a deflated pair's error stays in the extended basis, so it must be
/// well below the eigen-solver's tolerance; the sparse path's pairs come out
/// ≈ 1e-11…1e-9.
const EXTEND_MAX_RESIDUAL: f64 = 1e-8;

/// One basis of [`FlutterBases`].
struct Basis {
    modes: Modes,
    info: EigenInfo,
    modal: ModalBasis,
}

impl<'m> FlutterBases<'m> {
    /// The ladder of bases for `model` under `opts` (nothing is computed yet).
    pub fn new(model: &'m Model, opts: &FlutterOptions) -> Result<Self> {
        opts.validate()?;
        if let Some(n) = opts.modes
            && n > model.dofs()
        {
            return Err(Error::invalid(
                "modes.count",
                n,
                format!("in 1..={} (the number of free DOFs)", model.dofs()),
            ));
        }
        // A strip of n waves also carries other harmonics, which the basis leaves out.
        let strip = is_strip(model);
        let opts = &loop_options(model, opts);
        let b = &opts.basis;
        let factor = if strip { b.strip_factor } else { 1 };
        let limit = (opts.modes.unwrap_or(opts.max_modes) * factor).min(model.dofs());
        // Where the largest basis goes dense on a system above the always-dense size, the
        // tridiagonalisation of the whole system dominates and the cost hardly depends on
        // the count: one basis of the largest size replaces the ladder. Below it the
        // count matters and the ladder stays.
        let n = model.dofs();
        let dense = n > opts.eigen.dense_limit
            && match opts.eigen.method {
                crate::eigen::EigenMethod::Dense => true,
                crate::eigen::EigenMethod::Sparse => false,
                crate::eigen::EigenMethod::Auto => {
                    crate::eigen::auto_dense(n, limit, opts.eigen.dense_limit)
                }
            };
        // A strip on the sparse path starts higher ([`BasisOptions::strip_first_rung`]).
        let skip = if strip && n > opts.eigen.dense_limit {
            b.strip_first_rung
        } else {
            b.first_rung
        };
        let mut counts: Vec<usize> = if opts.modes.is_some() || dense {
            Vec::new()
        } else {
            count::mode_counts(opts, usize::MAX)
                .into_iter()
                .skip(skip)
                .step_by(2)
                .map(|c| (c * factor).min(limit))
                .collect()
        };
        counts.push(limit);
        counts.extend(count::extension_counts(opts, n));
        counts.dedup();
        let mut sizes: Vec<BasisSize> = counts.into_iter().map(BasisSize::Count).collect();
        // A strip whose other harmonics crowd its spectrum keeps fewer than `max_modes`
        // of even 2 × `max_modes` modes (a 60° cone at n = 2 keeps 23 of 240 on a
        // 16-element symmetric strip): while its loop has not converged, larger bases
        // follow, each sized by the share kept so far ([`BasisSize::FromBelow`]).
        if strip && opts.modes.is_none() {
            sizes.extend(std::iter::repeat_n(
                BasisSize::FromBelow,
                b.strip_extensions,
            ));
        }
        Ok(Self {
            model,
            opts: *opts,
            bases: sizes.iter().map(|_| OnceLock::new()).collect(),
            sizes,
        })
    }

    fn basis(&self, k: usize) -> Result<&Basis> {
        self.bases[k]
            .get_or_init(|| {
                // A larger basis extends the one below it.
                let prior = match k {
                    0 => None,
                    _ => self.basis(k - 1).ok().map(|b| (&b.modes, &b.info)),
                };
                // (A strip size follows a basis below it: sizes[0] is a count.)
                let count = match self.sizes[k] {
                    BasisSize::FromBelow => self.strip_size(self.basis(k - 1)?),
                    BasisSize::Count(s) => s,
                };
                let (mut modes, mut info) = self.natural_modes(count, prior)?;
                let mut modal = ModalBasis::new(self.model, &modes);
                // A fixed count on a strip means that many n-wave modes: while the
                // natural modes hold fewer (the other harmonics are left out), compute
                // more, scaled by the share kept so far (a [0/±45/90]s strip keeps 4 of
                // its first 24). Fewer than 2 kept is the same shortfall.
                if let Some(want) = self.opts.modes {
                    let dofs = self.model.dofs();
                    let bo = &self.opts.basis;
                    loop {
                        let kept = match &modal {
                            Ok(b) => b.len(),
                            Err(Error::Invalid { key, .. }) if key == "modes.count" => 0,
                            Err(_) => break,
                        };
                        if kept >= want || modes.len() >= dofs {
                            break;
                        }
                        let next = match kept {
                            0 => bo.blind_growth * modes.len(),
                            _ => (modes.len() * want).div_ceil(kept) + bo.size_margin,
                        };
                        let next = next.max(bo.min_growth * modes.len()).min(dofs);
                        (modes, info) = self.natural_modes(next, Some((&modes, &info)))?;
                        modal = ModalBasis::new(self.model, &modes);
                    }
                }
                let modal = modal?;
                Ok(Basis { modes, info, modal })
            })
            .as_ref()
            .map_err(Clone::clone)
    }

    /// The size of a strip basis following `below` ([`BasisSize::FromBelow`]).
    fn strip_size(&self, below: &Basis) -> usize {
        let (computed, kept) = (below.modes.len(), below.modal.len().max(1));
        let target = count::mode_counts(&self.opts, usize::MAX)
            .into_iter()
            .find(|&c| c > kept)
            .unwrap_or(self.opts.max_modes);
        ((computed * target).div_ceil(kept) + self.opts.basis.size_margin).min(self.strip_cap())
    }

    /// The most modes a strip basis holds ([`BasisOptions::strip_max_factor`], the DOFs).
    fn strip_cap(&self) -> usize {
        (self.opts.basis.strip_max_factor * self.opts.max_modes).min(self.model.dofs())
    }

    /// Whether the loop may go on from basis `k`: a next size exists, and a strip's
    /// next basis ([`BasisSize::FromBelow`]) is needed (fewer than `max_modes` kept) and
    /// possible (fewer modes than its cap).
    fn has_next(&self, k: usize, b: &Basis) -> bool {
        match self.sizes.get(k + 1) {
            None => false,
            Some(BasisSize::FromBelow) => {
                b.modal.len() < self.opts.max_modes && b.modes.len() < self.strip_cap()
            }
            Some(BasisSize::Count(_)) => true,
        }
    }

    /// The lowest `count` natural modes, extending `prior` (an earlier basis of this
    /// model) when it came from the sparse path accurately enough to be deflated (its
    /// modes are kept, only the new ones converge: the cost of a basis is that of its
    /// new modes); a fresh solve otherwise.
    fn natural_modes(
        &self,
        count: usize,
        prior: Option<(&Modes, &EigenInfo)>,
    ) -> Result<(Modes, EigenInfo)> {
        let extendable = |i: &&EigenInfo| {
            i.method == crate::eigen::EigenMethod::Sparse && i.max_residual <= EXTEND_MAX_RESIDUAL
        };
        match prior.filter(|(_, i)| extendable(i)) {
            Some((m, _)) => self.model.modes_extending(count, &self.opts.eigen, m),
            None => self.model.modes(count, &self.opts.eigen),
        }
    }

    /// The options the bases were made with.
    pub fn options(&self) -> &FlutterOptions {
        &self.opts
    }

    /// The natural modes of the smallest basis and their diagnostics.
    pub fn modes(&self) -> Result<(&Modes, &EigenInfo)> {
        self.basis(0).map(|b| (&b.modes, &b.info))
    }

    /// The flutter boundary in `flow`, on the smallest basis that converges.
    pub(crate) fn flutter(&self, flow: &Flow) -> Result<FlutterResult> {
        self.flutter_extended(flow, self.opts.extend_past_boundary)
    }

    /// As [`FlutterBases::flutter`] with the final stop `extend_past_boundary` in place of
    /// the options' (a coalescence diagram wants the loci past the flutter onset; a
    /// sweep point only β_g).
    pub(crate) fn flutter_extended(
        &self,
        flow: &Flow,
        extend_past_boundary: Option<f64>,
    ) -> Result<FlutterResult> {
        self.flutter_at(flow, extend_past_boundary, self.opts.structural_damping_g)
    }

    /// The flutter boundary in `flow` on the smallest basis that converges, searched on to
    /// `extend_past_boundary` × β_g (a coalescence diagram wants the loci past the onset;
    /// a sweep point only β_g) at the structural damping `structural_damping_g` in place
    /// of the options' (a sweep over g shares the bases).
    pub fn flutter_at(
        &self,
        flow: &Flow,
        extend_past_boundary: Option<f64>,
        structural_damping_g: Option<f64>,
    ) -> Result<FlutterResult> {
        let opts = FlutterOptions {
            structural_damping_g,
            ..self.opts
        };
        opts.validate()?;
        flow.validate()?;
        self.model.check_flow_angle(flow.flow_angle_deg)?;
        check_extension(extend_past_boundary)?;
        let mut prior = Vec::new();
        let mut pending = None;
        // The last unconverged basis and its loop: the answer when the next basis
        // cannot be computed.
        let mut previous: Option<(&Basis, Reduced, count::CountLoop)> = None;
        let mut k = 0;
        loop {
            let b = match (self.basis(k), previous.take()) {
                (Ok(b), _) => b,
                (Err(e), None) => return Err(e),
                // The next basis could not be computed: the last one stands, unconverged,
                // and says why.
                (Err(e), Some((pb, red, lp))) => {
                    let mut r = count::finish(
                        self.model,
                        &red,
                        pb.info.clone(),
                        flow,
                        &opts,
                        lp,
                        extend_past_boundary,
                    )?;
                    r.info.basis_error = Some(match self.sizes[k] {
                        BasisSize::FromBelow => format!("larger strip basis not computed: {e}"),
                        BasisSize::Count(s) => format!("basis of {s} modes not computed: {e}"),
                    });
                    return Ok(r);
                }
            };
            let red = b.modal.reduced(flow);
            let verify = verify_on(self.model, self.has_next(k, b));
            let g = opts.damping_g(flow);
            let lp = count::count_loop(&red, &opts, &prior, pending.take(), verify, g)?;
            // Only the basis the loop settles on marches on to the final stop; with no
            // flutter on any count up to `max_modes`, larger bases are not tried (see
            // `count_loop`).
            let none = count::no_flutter_yet(&lp.history) && red.len() >= opts.max_modes;
            if lp.converged || !self.has_next(k, b) || none {
                return count::finish(
                    self.model,
                    &red,
                    b.info.clone(),
                    flow,
                    &opts,
                    lp,
                    extend_past_boundary,
                );
            }
            prior = lp.history.clone();
            pending = lp.pending;
            previous = Some((b, red, lp));
            k += 1;
        }
    }
}

impl Model {
    /// The flutter boundary of this structure in `flow`.
    pub fn flutter(&self, flow: &Flow, opts: &FlutterOptions) -> Result<FlutterResult> {
        flow.validate()?;
        FlutterBases::new(self, opts)?.flutter(flow)
    }

    /// As [`Model::flutter`], reusing natural modes already computed (a flow-angle sweep
    /// shares them).
    pub fn flutter_with_modes(
        &self,
        modes: &Modes,
        einfo: crate::eigen::EigenInfo,
        flow: &Flow,
        opts: &FlutterOptions,
    ) -> Result<FlutterResult> {
        flow.validate()?;
        self.check_flow_angle(flow.flow_angle_deg)?;
        opts.validate()?;
        let reduced = ModalBasis::new(self, modes)?.reduced(flow);
        let verify = verify_on(self, false);
        count::solve(
            self,
            &reduced,
            einfo,
            flow,
            &loop_options(self, opts),
            verify,
        )
    }
}
