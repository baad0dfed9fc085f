//! Knobs of the flutter search.

use super::Flow;
use super::march::MarchOptions;
use crate::eigen::EigenOptions;
use crate::error::{Error, Result};

/// The structural damping g of an undamped flow when none is given: a lightly damped
/// composite skin (flutter clearance asks margins of 0.02–0.03).
pub const DEFAULT_STRUCTURAL_DAMPING_G: f64 = 0.01;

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
    /// family come one per 25–90 modes (a [0] graphite–epoxy 10 × 50 plate is 0.8 % low
    /// at 120 modes and within 0.02 % of the Galerkin value at 405). Its marches stay
    /// cheap where the flow decouples the modes (`blocks`); the natural modes are the
    /// cost. Strips (symmetric or cyclic) stop at `max_modes`: they keep only the n-wave
    /// share of a basis.
    pub extended_max_modes: usize,
    /// Relative change of β_cr that counts as converged: the last mode count must agree
    /// this well with each of the two before it, and on plates and panels the count of
    /// twice its modes that verifies it with it (`count::count_loop`).
    pub mode_tolerance: f64,
    /// Search limit on β; `None` derives one from the modal spectrum.
    pub beta_max: Option<f64>,
    /// Search on to this factor × β_g, then stop (`None`: search to the limit and report
    /// every interval below it). The default 1 stops at β_g; coalescence diagrams ask for
    /// more (the sweep draws them to 1.5).
    pub extend_past_boundary: Option<f64>,
    /// Relative precision of the refined boundaries.
    pub refine_tolerance: f64,
    /// Fraction of a basis of N modes whose coalescences are trusted: a coalescence
    /// involving one of the top (1 − f)·N modes is a truncation artefact (it moves or
    /// vanishes when modes are added) and is not reported.
    pub trusted_fraction: f64,
    /// The structural damping g the structure has (hysteretic, on the whole operator):
    /// a branch flutters where its required damping reaches it (formulation.md,
    /// "Required damping"). `None`: [`DEFAULT_STRUCTURAL_DAMPING_G`] for an undamped
    /// flow, 0 when the flow has damping (μ or ζ), whose boundary is then the damped
    /// system's. 0 gives the first coalescence of any strength.
    pub structural_damping_g: Option<f64>,
    /// A hump (an interval below β_g) whose peak required damping reaches this share of
    /// the structural g draws a warning: the boundary then depends on the chosen g.
    pub hump_warning_share: f64,
    /// Also verify β_cr on the full-order system without modal truncation (small meshes).
    pub full_order_check: bool,
    /// Step control of the coalescence march.
    pub march: MarchOptions,
    /// Growth of the natural-mode bases.
    pub basis: BasisOptions,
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
            extend_past_boundary: Some(1.0),
            refine_tolerance: 1e-6,
            trusted_fraction: 2.0 / 3.0,
            structural_damping_g: None,
            hump_warning_share: 0.5,
            full_order_check: false,
            march: MarchOptions::default(),
            basis: BasisOptions::default(),
            eigen: EigenOptions::default(),
        }
    }
}

impl FlutterOptions {
    /// The structural damping g used in `flow`: as given, else
    /// [`DEFAULT_STRUCTURAL_DAMPING_G`] without damping in the flow and 0 with it.
    pub(crate) fn damping_g(&self, flow: &Flow) -> f64 {
        self.structural_damping_g.unwrap_or(if flow.is_damped() {
            0.0
        } else {
            DEFAULT_STRUCTURAL_DAMPING_G
        })
    }

    /// Checks the knobs: finite, in range, `min_modes <= max_modes`.
    pub(crate) fn validate(&self) -> Result<()> {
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
        check_extension(self.extend_past_boundary)?;
        let r = self.refine_tolerance;
        if !(r.is_finite() && r > 0.0 && r < 0.1) {
            return Err(Error::invalid("flutter.refine_tolerance", r, "in (0, 0.1)"));
        }
        let f = self.trusted_fraction;
        if !(f.is_finite() && f > 0.0 && f <= 1.0) {
            return Err(Error::invalid("flutter.trusted_fraction", f, "in (0, 1]"));
        }
        if let Some(g) = self.structural_damping_g {
            check_structural_damping_g(g)?;
        }
        let h = self.hump_warning_share;
        if !(h.is_finite() && h > 0.0) {
            return Err(Error::invalid("flutter.hump_warning_share", h, "> 0"));
        }
        self.march.validate()?;
        self.basis.validate()
    }
}

/// `flutter.structural_damping_g` is finite and ≥ 0 (the case reader checks it here too).
pub fn check_structural_damping_g(g: f64) -> Result<f64> {
    let g = crate::error::finite("flutter.structural_damping_g", g)?;
    if g < 0.0 {
        return Err(Error::invalid("flutter.structural_damping_g", g, ">= 0"));
    }
    Ok(g)
}

/// `flutter.extend_past_boundary`, when given, is finite and ≥ 1.
pub(super) fn check_extension(extend_past_boundary: Option<f64>) -> Result<()> {
    match extend_past_boundary {
        Some(x) if !(x.is_finite() && x >= 1.0) => {
            Err(Error::invalid("flutter.extend_past_boundary", x, ">= 1"))
        }
        _ => Ok(()),
    }
}

/// Growth of the natural-mode bases of [`super::FlutterBases`] (all counts of modes, or
/// factors on them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub struct BasisOptions {
    /// The first basis of the ladder is the mode-count loop's count of this index
    /// (0-based), the next ones every other count after it, so that each basis ends on a
    /// count of the loop (3: 27, 60, 120 modes by default).
    pub first_rung: usize,
    /// [`BasisOptions::first_rung`] of a strip on the sparse path. A strip keeps only
    /// 15–28 % of its modes (the rest are the harmonics 0, 2n, 3n, …), and the Lanczos
    /// needs about count + 230 vectors whatever the count (the clustered tail), so it
    /// starts higher (5: 120, 240 modes by default).
    pub strip_first_rung: usize,
    /// A strip computes this many × the modes its loop counts, so that enough n-wave
    /// modes remain once the other harmonics are left out.
    pub strip_factor: usize,
    /// At most this many strip bases follow the ladder, each sized from the one below it
    /// ([`BasisSize::FromBelow`]), while the loop has not converged and fewer than
    /// `max_modes` modes are kept.
    pub strip_extensions: usize,
    /// A strip basis holds at most this many × `max_modes` modes (and the DOFs): the
    /// bound on the cost of the growth.
    pub strip_max_factor: usize,
    /// Modes added to a size scaled from the share kept so far (its estimate is that of
    /// the basis below, which may keep a smaller share).
    pub size_margin: usize,
    /// With a fixed count that the natural modes do not yet hold, the next basis has at
    /// least this many × the modes of the last.
    pub min_growth: usize,
    /// The same when the last basis kept no mode to scale from.
    pub blind_growth: usize,
}

impl Default for BasisOptions {
    fn default() -> Self {
        Self {
            first_rung: 3,
            strip_first_rung: 5,
            strip_factor: 2,
            strip_extensions: 3,
            strip_max_factor: 4,
            size_margin: 8,
            min_growth: 2,
            blind_growth: 4,
        }
    }
}

impl BasisOptions {
    /// Checks the knobs: the factors at least 1 (`min_growth` and `blind_growth` at
    /// least 2, so that a basis that falls short grows).
    pub(crate) fn validate(&self) -> Result<()> {
        for (key, v, min) in [
            ("strip_factor", self.strip_factor, 1),
            ("strip_max_factor", self.strip_max_factor, 1),
            ("min_growth", self.min_growth, 2),
            ("blind_growth", self.blind_growth, 2),
        ] {
            if v < min {
                return Err(Error::invalid(
                    format!("flutter.basis.{key}"),
                    v,
                    format!(">= {min}"),
                ));
            }
        }
        Ok(())
    }
}
