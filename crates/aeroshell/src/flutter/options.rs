//! Knobs of the flutter search.

use crate::eigen::EigenOptions;
use crate::error::{Error, Result};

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

/// `flutter.extend_past_strong`, when given, is finite and ≥ 1.
pub(super) fn check_extension(extend_past_strong: Option<f64>) -> Result<()> {
    match extend_past_strong {
        Some(x) if !(x.is_finite() && x >= 1.0) => {
            Err(Error::invalid("flutter.extend_past_strong", x, ">= 1"))
        }
        _ => Ok(()),
    }
}
