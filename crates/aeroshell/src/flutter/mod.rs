//! Flutter in the normal-modes basis (seed eq. 12–16, formulation.md "Flutter").
//!
//! With Q = Φ q and M-orthonormal modes the equations reduce to
//! s² q + s C̄ q + (Ω² + β K̄a) q = 0. Undamped, flutter is the lowest β at which two
//! real eigenvalues ω² of Ω² + β K̄a coalesce and turn complex; with damping it is
//! where a root s crosses into Re s > 0.

mod blocks;
mod damped;
mod full_order;
mod march;
mod modal;
mod result;
mod shells;
mod tracking;

pub use damped::{DampedBoundary, damped_boundary};
pub use march::{CoalescenceSearch, March, Stop, coalescences};
pub use modal::{KeptModes, ModalBasis, Reduced};
pub use result::{
    Coalescence, Divergence, FlutterInfo, FlutterMode, FlutterResult, Loci, ModeCountStep,
};
pub use shells::{NScan, min_over_n};

use crate::eigen::{EigenInfo, EigenOptions, Modes};
use crate::error::{Error, Result};
use crate::model::Model;
use std::sync::OnceLock;

/// How aerodynamic damping μ is given (seed eq. 8).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AeroDamping {
    /// A fixed μ.
    Mu(f64),
    /// μ = β (M∞² − 2) / ((M∞² − 1) V), growing with β.
    MachVelocity {
        /// Mach number M∞ > √2.
        mach: f64,
        /// Freestream speed V.
        velocity: f64,
    },
}

impl AeroDamping {
    /// μ at dynamic-pressure parameter β.
    pub fn mu(&self, beta: f64) -> f64 {
        match *self {
            AeroDamping::Mu(m) => m,
            AeroDamping::MachVelocity { mach, velocity } => {
                let m2 = mach * mach;
                beta * (m2 - 2.0) / ((m2 - 1.0) * velocity)
            }
        }
    }
}

/// The flow: angle, curvature correction and damping.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Flow {
    /// Flow angle ψ from α1, degrees.
    pub flow_angle_deg: f64,
    /// `Some(M∞)` switches the piston-theory curvature correction on.
    pub curvature_mach: Option<f64>,
    /// Aerodynamic damping; `None` for the undamped (coalescence) boundary.
    pub damping: Option<AeroDamping>,
    /// Modal structural damping ratio ζ of every mode.
    pub damping_ratio: f64,
}

impl Flow {
    /// Checks the flow parameters.
    pub fn validate(&self) -> Result<()> {
        let psi = crate::error::finite("aero.flow_angle_deg", self.flow_angle_deg)?;
        // Two turns either way leave room for offset arithmetic (ψ + 90°, ψ − 360°);
        // beyond is a typo, and far beyond cos ψ and sin ψ carry no digits (1e300 was
        // accepted).
        if psi.abs() > 720.0 {
            return Err(Error::invalid(
                "aero.flow_angle_deg",
                psi,
                "in [-720, 720] degrees",
            ));
        }
        if let Some(m) = self.curvature_mach
            && !(m.is_finite() && m > 1.0)
        {
            return Err(Error::invalid(
                "aero.mach",
                m,
                "> 1 for the curvature correction",
            ));
        }
        match self.damping {
            Some(AeroDamping::Mu(mu)) if !(mu.is_finite() && mu >= 0.0) => {
                return Err(Error::invalid("aero.mu", mu, ">= 0"));
            }
            Some(AeroDamping::MachVelocity { mach, velocity }) => {
                if !(mach.is_finite() && mach > std::f64::consts::SQRT_2) {
                    return Err(Error::invalid(
                        "aero.mach",
                        mach,
                        "> sqrt(2) when damping derives mu from mach and velocity",
                    ));
                }
                crate::error::positive("aero.velocity", velocity)?;
            }
            _ => {}
        }
        if !(self.damping_ratio.is_finite() && self.damping_ratio >= 0.0) {
            return Err(Error::invalid(
                "modes.damping_ratio",
                self.damping_ratio,
                ">= 0",
            ));
        }
        Ok(())
    }
}

/// Knobs of the flutter search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlutterOptions {
    /// A fixed number of modes; `None` raises the count until β_cr converges.
    pub modes: Option<usize>,
    /// First mode count of the convergence loop.
    pub min_modes: usize,
    /// Largest mode count of the convergence loop.
    pub max_modes: usize,
    /// On a plate or panel whose loop has not converged by `max_modes`, the loop goes
    /// on (each count 1.5 × the last) up to this many modes; `<= max_modes` switches
    /// the extension off. A wide panel in flow across its short side needs it: its
    /// spanwise modes fill the spectrum, so the streamwise partners of the coalescing
    /// family come one per 25–90 modes (a [0] graphite–epoxy 10 × 50 plate: 572.3 at
    /// 120 modes, −0.8 %, and 576.9 at 405, within 0.02 % of the Galerkin value). Its
    /// marches stay cheap where the flow decouples the modes (`blocks`); the natural
    /// modes are the cost. Strips (symmetric or cyclic) stop at `max_modes`: they keep
    /// only the n-wave share of a basis.
    pub extended_max_modes: usize,
    /// Relative change of β_cr that counts as converged: the last mode count must agree
    /// this well with each of the two before it, and on plates and panels the count of
    /// twice its modes that verifies it with it (`result::count_loop`).
    pub mode_tolerance: f64,
    /// Search limit on β; `None` derives one from the modal spectrum.
    pub beta_max: Option<f64>,
    /// Search on to this factor × the first strong coalescence's β, then stop
    /// (`None`: search to the limit and report every interval below it). The default
    /// 1 stops at the first strong onset: β_cr, its strength and the first strong
    /// coalescence are then known, and a further march (as long as the one to β_cr)
    /// only adds intervals beyond the flutter boundary; coalescence diagrams ask for
    /// more (the sweep draws them to 1.5).
    pub extend_past_strong: Option<f64>,
    /// Relative precision of the refined boundaries.
    pub refine_tolerance: f64,
    /// Fraction of a basis of N modes whose coalescences are trusted: a coalescence
    /// involving one of the top (1 − f)·N modes is a truncation artefact (it moves or
    /// vanishes when modes are added) and is not reported.
    pub trusted_fraction: f64,
    /// Strength (growth rate / frequency just past onset) that marks a strong coalescence.
    pub strong_threshold: f64,
    /// Strength below which a coalescence is negligible: reported in
    /// [`FlutterResult::coalescences`] but neither β_cr nor tracked by the mode-count
    /// loop. Default 10⁻⁴ (a growth rate of 0.01 % of the frequency, removed by any
    /// structural damping). Such coalescences are near-crossings of two nearly uncoupled
    /// modes; where they open depends on accidental near-degeneracies of the mesh and
    /// basis, so it has no converged value (as modes are added, ever closer pairs cross
    /// at ever lower β). Measured: a clamped 10 × 20 aluminium plate has one between
    /// modes 22 and 23 at β = 422, 290, 172 and 65 on 8², 12 × 24, 16 × 32 and 24²
    /// meshes, strengths 1e-5 to 6e-5, while its first significant coalescence (modes
    /// 5–6, strength 5e-3) stays at 576.4–576.7. The weakest significant ones seen are
    /// about 10⁻³ (a cylinder's modes 1–2 at n = 30, strength 9e-4). 0 restores the
    /// first coalescence of any strength.
    pub min_strength: f64,
    /// Also verify β_cr on the full-order system without modal truncation (small meshes).
    pub full_order_check: bool,
    /// Eigen-solver knobs for the natural modes.
    pub eigen: EigenOptions,
}

impl Default for FlutterOptions {
    fn default() -> Self {
        Self {
            modes: None,
            min_modes: 8,
            max_modes: 120,
            extended_max_modes: 480,
            mode_tolerance: 1e-3,
            beta_max: None,
            extend_past_strong: Some(1.0),
            refine_tolerance: 1e-6,
            trusted_fraction: 2.0 / 3.0,
            strong_threshold: 0.01,
            min_strength: 1e-4,
            full_order_check: false,
            eigen: EigenOptions::default(),
        }
    }
}

impl FlutterOptions {
    /// Checks the knobs: finite, in range, `min_modes <= max_modes`.
    pub fn validate(&self) -> Result<()> {
        use crate::error::positive;
        if self.modes == Some(0) {
            return Err(Error::invalid("modes.count", 0, ">= 1"));
        }
        if self.min_modes < 2 {
            return Err(Error::invalid("modes.min_modes", self.min_modes, ">= 2"));
        }
        if self.max_modes < self.min_modes {
            return Err(Error::invalid(
                "modes.max_modes",
                self.max_modes,
                format!(">= modes.min_modes = {}", self.min_modes),
            ));
        }
        positive("modes.tolerance", self.mode_tolerance)?;
        if let Some(b) = self.beta_max {
            positive("aero.beta_max", b)?;
        }
        check_extension(self.extend_past_strong)?;
        let r = self.refine_tolerance;
        if !(r.is_finite() && r > 0.0 && r < 0.1) {
            return Err(Error::invalid("flutter.refine_tolerance", r, "in (0, 0.1)"));
        }
        let f = self.trusted_fraction;
        if !(f.is_finite() && f > 0.0 && f <= 1.0) {
            return Err(Error::invalid("flutter.trusted_fraction", f, "in (0, 1]"));
        }
        let t = self.strong_threshold;
        if !(t.is_finite() && t >= 0.0) {
            return Err(Error::invalid("flutter.strong_threshold", t, ">= 0"));
        }
        let m = self.min_strength;
        if !(m.is_finite() && m >= 0.0 && m <= t) {
            return Err(Error::invalid(
                "flutter.min_strength",
                m,
                format!("in [0, flutter.strong_threshold = {t}]"),
            ));
        }
        Ok(())
    }
}

/// Flow at an angle to the generator only where the circumferential model can carry
/// it ([`crate::CircumferentialModel::takes_flow_angle`]).
fn check_flow_on(model: &Model, flow: &Flow) -> Result<()> {
    let psi = flow.flow_angle_deg;
    if model.geometry().is_revolution() && !model.options().circumferential.takes_flow_angle(psi) {
        return Err(Error::invalid(
            "aero.flow_angle_deg",
            psi,
            "0 or 180 on a symmetric_strip shell (its modes are symmetric about the generator; use shell.circumferential_model = \"cyclic_strip\" or \"full\" for flow at an angle)",
        ));
    }
    Ok(())
}

/// A shell of revolution modelled by a symmetric or cyclic strip (its basis keeps only
/// the n-wave share of the natural modes).
fn is_strip(model: &Model) -> bool {
    model.geometry().is_revolution()
        && model.options().circumferential != crate::model::CircumferentialModel::Full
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

/// `flutter.extend_past_strong`, when given, is finite and ≥ 1.
fn check_extension(extend_past_strong: Option<f64>) -> Result<()> {
    match extend_past_strong {
        Some(x) if !(x.is_finite() && x >= 1.0) => {
            Err(Error::invalid("flutter.extend_past_strong", x, ">= 1"))
        }
        _ => Ok(()),
    }
}

/// Natural-mode bases of growing size for the flutter searches of one structure.
///
/// A search starts on the smallest basis and moves to the next only while its
/// mode-count loop has not converged; most structures converge with 20–30 modes. Each
/// basis (modes, eigen diagnostics and flow-independent projections) is computed once,
/// on first use, and shared by every flow searched on it, also across threads. On the
/// sparse path a basis extends the one below it ([`Model::modes_extending`]): only the
/// new modes are converged, the earlier ones are kept (β_cr moves by round-off only:
/// ≤ 7e-10 relative refined to 1e-11 on the Fig. 8 points; at the default 1e-6
/// refinement the bisection itself can land up to 6e-7 apart).
pub struct FlutterBases<'m> {
    model: &'m Model,
    opts: FlutterOptions,
    sizes: Vec<usize>,
    bases: Vec<OnceLock<Result<Basis>>>,
}

/// Placeholder size of a strip basis sized from the one below it: enough modes for the
/// loop's next count above the kept ones at the share kept so far (+ 8), at most
/// [`STRIP_MAX_FACTOR`] × `max_modes` and the DOFs.
const STRIP_SIZE: usize = 0;
/// Strip bases beyond 2 × `max_modes` at most.
const STRIP_EXTENSIONS: usize = 3;
/// A strip basis holds at most this many × `max_modes` modes (the cost of the growth:
/// Fig. 8's 250 points 26 s → 45 s on 2 threads, mesh check off; 38 of its 47
/// mode-count-unconverged points converge).
const STRIP_MAX_FACTOR: usize = 4;

/// Largest residual of a basis whose modes the next basis is built on (deflated
/// from its Lanczos); the sparse path's pairs come out ≈ 1e-11…1e-9.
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
        // A strip of n waves also carries other harmonics, which the basis leaves out:
        // compute twice as many modes so that enough n-wave modes remain.
        let strip = is_strip(model);
        let opts = &loop_options(model, opts);
        let factor = if strip { 2 } else { 1 };
        let limit = (opts.modes.unwrap_or(opts.max_modes) * factor).min(model.dofs());
        // Every other count of the mode-count loop from the fourth on (27, 60, 120 by
        // default; × 2 on a strip), so that each basis ends on a count of the loop.
        // Where the largest basis goes dense on a system above the always-dense size, the
        // tridiagonalisation of the whole system dominates and the cost hardly depends on
        // the count (6 × 6 plate, 388 DOFs: 27 modes 12.9 ms, 120 modes 17.5 ms): one
        // basis of the largest size replaces the ladder. Below it the count matters
        // (1 × 10 strip, 124 DOFs: 1.25, 3.2, 5.4 ms for 27, 54, 120) and the ladder stays.
        let n = model.dofs();
        let dense = n > opts.eigen.dense_limit
            && match opts.eigen.method {
                crate::eigen::EigenMethod::Dense => true,
                crate::eigen::EigenMethod::Sparse => false,
                crate::eigen::EigenMethod::Auto => {
                    crate::eigen::auto_dense(n, limit, opts.eigen.dense_limit)
                }
            };
        // A strip on the sparse path starts one rung higher (120, 240): it keeps only
        // 15–28 % of its modes (the rest are the harmonics 0, 2n, 3n, …), so 54 modes
        // held 15 n-wave modes where most points need 18–27, and the Lanczos needs
        // ≈ count + 230 vectors whatever the count (the clustered tail), so 54 fresh
        // (45 ms) and the extension to 120 (60 ms) cost more than 120 fresh (75 ms;
        // 976-DOF strip, one core). Seed Figs. 8 and 10 at θ = 0, 40, 80° (114 strip
        // models, one thread): 28.5 → 22.6 s, β_cr within 2.5e-4 (the loop's 1e-3),
        // the same points converged.
        let skip = if strip && n > opts.eigen.dense_limit {
            5
        } else {
            3
        };
        let mut sizes: Vec<usize> = if opts.modes.is_some() || dense {
            Vec::new()
        } else {
            result::mode_counts(opts, usize::MAX)
                .into_iter()
                .skip(skip)
                .step_by(2)
                .map(|c| (c * factor).min(limit))
                .collect()
        };
        sizes.push(limit);
        sizes.extend(result::extension_counts(opts, n));
        sizes.dedup();
        // A strip whose other harmonics crowd its spectrum keeps fewer than `max_modes`
        // of even 2 × `max_modes` modes (a 60° cone at n = 2: 23 of 240 on a 16-element
        // symmetric strip, 14 on a 64-element cyclic one, its β_cr still moving by 20 %
        // a step): while its loop has not converged, larger bases follow, each sized by
        // the share kept so far ([`STRIP_SIZE`]).
        if strip && opts.modes.is_none() {
            sizes.extend([STRIP_SIZE; STRIP_EXTENSIONS]);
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
                // (A strip size follows a basis below it: sizes[0] is a number.)
                let count = match self.sizes[k] {
                    STRIP_SIZE => self.strip_size(self.basis(k - 1)?),
                    s => s,
                };
                let (mut modes, mut info) = self.natural_modes(count, prior)?;
                let mut modal = ModalBasis::new(self.model, &modes);
                // A fixed count on a strip means that many n-wave modes: while the
                // natural modes hold fewer (the other harmonics are left out), compute
                // more, scaled by the share kept so far (a [0/±45/90]s strip kept 4 of
                // its first 24). Fewer than 2 kept is the same shortfall.
                if let Some(want) = self.opts.modes {
                    let dofs = self.model.dofs();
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
                            0 => 4 * modes.len(),
                            _ => (modes.len() * want).div_ceil(kept) + 8,
                        };
                        let next = next.max(2 * modes.len()).min(dofs);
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

    /// The size of a strip basis following `below` ([`STRIP_SIZE`]).
    fn strip_size(&self, below: &Basis) -> usize {
        let (computed, kept) = (below.modes.len(), below.modal.len().max(1));
        let target = result::mode_counts(&self.opts, usize::MAX)
            .into_iter()
            .find(|&c| c > kept)
            .unwrap_or(self.opts.max_modes);
        ((computed * target).div_ceil(kept) + 8).min(self.strip_cap())
    }

    /// The most modes a strip basis holds ([`STRIP_MAX_FACTOR`], the DOFs).
    fn strip_cap(&self) -> usize {
        (STRIP_MAX_FACTOR * self.opts.max_modes).min(self.model.dofs())
    }

    /// Whether the loop may go on from basis `k`: a next size exists, and a strip's
    /// next basis ([`STRIP_SIZE`]) is needed (fewer than `max_modes` kept) and possible
    /// (fewer modes than its cap).
    fn has_next(&self, k: usize, b: &Basis) -> bool {
        match self.sizes.get(k + 1) {
            None => false,
            Some(&STRIP_SIZE) => {
                b.modal.len() < self.opts.max_modes && b.modes.len() < self.strip_cap()
            }
            Some(_) => true,
        }
    }

    /// The lowest `count` natural modes, extending `prior` (an earlier basis of this
    /// model) when it came from the sparse path accurately enough to be deflated
    /// (its modes are kept, only the new ones converge: 240 modes of a 976-DOF strip
    /// 290 → 125 ms; seed Fig. 8 shell study (75 strip points, 1 thread) 20.2–21.0 →
    /// 15.4–15.9 s); a fresh solve otherwise.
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
    pub fn flutter(&self, flow: &Flow) -> Result<FlutterResult> {
        self.flutter_extended(flow, self.opts.extend_past_strong)
    }

    /// As [`FlutterBases::flutter`] with the final stop `extend_past_strong` in place of
    /// the options' (a coalescence diagram wants the loci past the flutter onset; a
    /// sweep point only the first and the first strong coalescence).
    pub fn flutter_extended(
        &self,
        flow: &Flow,
        extend_past_strong: Option<f64>,
    ) -> Result<FlutterResult> {
        flow.validate()?;
        check_flow_on(self.model, flow)?;
        check_extension(extend_past_strong)?;
        let mut prior = Vec::new();
        let mut pending = None;
        // The last unconverged basis and its loop: the answer when the next basis
        // cannot be computed.
        let mut previous: Option<(&Basis, Reduced, result::CountLoop)> = None;
        let mut k = 0;
        loop {
            let b = match (self.basis(k), previous.take()) {
                (Ok(b), _) => b,
                (Err(e), None) => return Err(e),
                // The next basis could not be computed: the last one stands, unconverged,
                // and says why.
                (Err(e), Some((pb, red, lp))) => {
                    let mut r = result::finish(
                        self.model,
                        &red,
                        pb.info.clone(),
                        flow,
                        &self.opts,
                        lp,
                        extend_past_strong,
                    )?;
                    r.info.basis_error = Some(match self.sizes[k] {
                        STRIP_SIZE => format!("larger strip basis not computed: {e}"),
                        s => format!("basis of {s} modes not computed: {e}"),
                    });
                    return Ok(r);
                }
            };
            let red = b.modal.reduced(flow);
            let verify = match is_strip(self.model) {
                true => result::Verify::No,
                false => result::Verify::Doubled {
                    more: self.has_next(k, b),
                },
            };
            let lp = result::count_loop(&red, &self.opts, &prior, pending.take(), verify)?;
            // Only the basis the loop settles on marches on to the final stop; with no
            // flutter on any count up to `max_modes`, larger bases are not tried (see
            // `count_loop`).
            let none = result::no_flutter_yet(&lp.history) && red.len() >= self.opts.max_modes;
            if lp.converged || !self.has_next(k, b) || none {
                return result::finish(
                    self.model,
                    &red,
                    b.info.clone(),
                    flow,
                    &self.opts,
                    lp,
                    extend_past_strong,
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
        check_flow_on(self, flow)?;
        opts.validate()?;
        let reduced = ModalBasis::new(self, modes)?.reduced(flow);
        let verify = match is_strip(self) {
            true => result::Verify::No,
            false => result::Verify::Doubled { more: false },
        };
        result::solve(
            self,
            &reduced,
            einfo,
            flow,
            &loop_options(self, opts),
            verify,
        )
    }
}
