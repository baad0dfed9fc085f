//! Sweep-level surveys against the independent solutions (`aeroshell-reference`): the
//! case runner with its defaults (default mesh, mode-count loop, mesh check) on families
//! of plates, curved panels and shells, under the required-damping (V-g) criterion at the
//! structural damping g of the case's `[flutter]` table. Each point's β_g (the least β at
//! which a trusted branch requires g) is compared with the β_g of the reference's own
//! required-damping march (`aeroshell_reference::required_damping`) at the same g, and its
//! β_cr (the onset of the pair that reaches g) with the reference's onset of that pair.
//! Every point's β_g must be within 0.5 % of the reference (the mesh check's tolerance) or
//! flagged: `mesh_converged` or `mode_count_converged` false. The β_cr agreement is
//! counted and printed, not asserted.
//!
//! Each family runs at the default g = 0.01 (`plates`, `panels`, `clamped_panels`,
//! `shells`) and at g = 0 (`plates_g0`, `panels_g0`, `clamped_panels_g0`, `shells_g0`: the
//! first coalescence of any strength among the trusted modes).
//!
//! Slow (minutes each), so not in the default run; it runs with
//!   cargo test --release -p aeroshell-sweep --test survey -- --ignored [SURVEY…]
//! (all eight without a name; `harness = false`: its own `main`, which does nothing
//! without `--ignored`).

mod clamped_panels;
mod panels;
mod plates;
mod shells;

use aeroshell::flutter::DEFAULT_STRUCTURAL_DAMPING_G;
use aeroshell_reference::Wall;
use aeroshell_reference::required_damping::GBoundary;
use aeroshell_sweep::{Case, PointRecord, RunOptions, run_case};

/// The mesh check's tolerance.
const TOLERANCE: f64 = 5e-3;
/// The reference scans (0, `REACH` × the point's β_g] (its `beta_max` without one) ...
const REACH: f64 = 1.25;
/// ... in this many uniform samples (a step of 0.25 % of β_g), each bracket bisected to
/// 1e-9. A complex interval shorter than a step can be missed.
const SAMPLES: usize = 500;
/// Where nothing reaches g in that range, the scan is repeated this many times farther, so
/// that a distant reference boundary is reported (as a disagreement), not missed.
const FARTHER: f64 = 4.0;

/// The body of a TOML array of the floats `v` (one decimal: every survey value has one).
fn floats(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:.1}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// An orthotropic material of a survey: one source for the case file's tables and the
/// reference's wall.
struct Orthotropic {
    /// The key under `[materials]`.
    name: &'static str,
    e1: f64,
    e2: f64,
    g12: f64,
    nu12: f64,
    rho: f64,
}

impl Orthotropic {
    /// The `[materials]` and `[laminate]` tables of plies at `angles` (bottom first),
    /// total thickness `h`.
    fn tables(&self, angles: &[f64], h: f64) -> String {
        let Self {
            name,
            e1,
            e2,
            g12,
            nu12,
            rho,
        } = self;
        format!(
            "[materials.{name}]\ne1 = {e1}\ne2 = {e2}\ng12 = {g12}\nnu12 = {nu12}\nrho = {rho}\n\
             [laminate]\nmaterial = \"{name}\"\nangles_deg = [{}]\nthickness = {h}\n",
            floats(angles)
        )
    }

    /// The reference's wall of the same plies.
    fn wall(&self, angles: &[f64], h: f64) -> Wall {
        Wall::from_plies(self.e1, self.e2, self.g12, self.nu12, self.rho, angles, h)
    }
}

/// The points of the case `src` with `[flutter] structural_damping_g = g`, run with the
/// default options.
fn run(src: &str, g: f64) -> Vec<PointRecord> {
    let src = format!("{src}\n[flutter]\nstructural_damping_g = {g:?}\n");
    run_case(&Case::from_toml_str(&src).unwrap(), &RunOptions::default())
        .unwrap()
        .points
}

/// The reference boundary for point `p`: `boundary(beta_max, samples)` on (0, `REACH` ×
/// the point's β_g] (its `beta_max` without one), else on `FARTHER` times that range.
/// The range is all the point gives the reference; `None`: nothing reaches g in either.
fn reference(
    p: &PointRecord,
    boundary: impl Fn(f64, usize) -> Option<GBoundary>,
) -> Option<GBoundary> {
    let range = p.beta_g.map(|b| REACH * b).or(p.beta_max)?;
    boundary(range, SAMPLES).or_else(|| boundary(FARTHER * range, SAMPLES))
}

/// Relative error of `value` against `reference`.
fn rel(value: f64, reference: f64) -> f64 {
    (value - reference) / reference
}

/// One survey's counts and the points that are neither within the tolerance nor flagged.
pub struct Tally {
    /// The survey's name and g.
    name: String,
    g: f64,
    total: usize,
    within: usize,
    flagged: usize,
    skipped: usize,
    worst: f64,
    /// Points with both β_cr, and those within the tolerance of the reference onset.
    onsets: usize,
    onsets_within: usize,
    failures: Vec<String>,
}

impl Tally {
    fn new(name: &str, g: f64) -> Self {
        Self {
            name: name.into(),
            g,
            total: 0,
            within: 0,
            flagged: 0,
            skipped: 0,
            worst: 0.0,
            onsets: 0,
            onsets_within: 0,
            failures: Vec::new(),
        }
    }

    /// Point `p` has no reference value (`why`).
    pub fn skip(&mut self, label: &str, p: &PointRecord, why: &str) {
        self.skipped += 1;
        println!("{label}: no reference ({why}), FE β_g {:?}", p.beta_g);
    }

    /// Compares point `p` (labelled `label`) with the reference boundary `reference`
    /// (`None`: nothing reaches g in the reference's range, see [`reference`]).
    pub fn add(&mut self, label: &str, p: &PointRecord, reference: Option<GBoundary>) {
        if p.status != "ok" {
            self.total += 1;
            self.failures
                .push(format!("{label}: FE point failed: {}", p.status));
            println!("{label}: FE point failed: {}", p.status);
            return;
        }
        if reference.is_none() && p.beta_g.is_none() {
            return self.skip(label, p, "neither reaches g below β_max");
        }
        self.total += 1;
        let verdict = match (p.mesh_converged, p.mode_count_converged) {
            (Some(false), Some(false)) => "flagged: mesh and mode count",
            (Some(false), _) => "flagged: mesh",
            (_, Some(false)) => "flagged: mode count",
            _ => "converged",
        };
        let r = match (&reference, p.beta_g) {
            (Some(r), _) => r,
            (None, b) => {
                let b = b.unwrap_or(f64::NAN);
                println!(
                    "{label}: FE β_g {b:.5e} on {}×{}, the reference reaches no g below {} × it; {verdict}",
                    p.mesh_nx,
                    p.mesh_ny,
                    REACH * FARTHER
                );
                if verdict == "converged" {
                    self.failures.push(format!(
                        "{label}: FE β_g {b:.5e}, the reference reaches no g below {} × it, not flagged",
                        REACH * FARTHER
                    ));
                } else {
                    self.flagged += 1;
                }
                return;
            }
        };
        let err = p.beta_g.map_or(f64::INFINITY, |b| rel(b, r.beta_g));
        let onset_err = p.beta_cr.map(|b| rel(b, r.beta_cr()));
        if let Some(e) = onset_err {
            self.onsets += 1;
            if e.abs() < TOLERANCE {
                self.onsets_within += 1;
            }
        }
        let fmt = |b: Option<f64>| b.map_or("none".to_string(), |b| format!("{b:.5e}"));
        println!(
            "{label}: β_g ref {:.5e} FE {} ({:+.3} %); β_cr ref {:.5e}{} FE {} ({}); {}×{}, {} modes, humps FE {} ref {}{}; {verdict}",
            r.beta_g,
            fmt(p.beta_g),
            100.0 * err,
            r.beta_cr(),
            if r.beta_onset.is_none() {
                " (complex from 0⁺)"
            } else {
                ""
            },
            fmt(p.beta_cr),
            onset_err.map_or("-".into(), |e| format!("{:+.3} %", 100.0 * e)),
            p.mesh_nx,
            p.mesh_ny,
            p.modes_used.unwrap_or(0),
            p.humps.as_ref().map_or(0, Vec::len),
            r.humps.len(),
            if p.warnings.is_empty() {
                String::new()
            } else {
                format!(", warnings {:?}", p.warnings)
            },
        );
        if verdict != "converged" {
            self.flagged += 1;
        } else if err.abs() < TOLERANCE {
            self.within += 1;
            self.worst = self.worst.max(err.abs());
        } else {
            self.failures.push(format!(
                "{label}: β_g {} vs reference {:.5e} ({:+.3} %), not flagged",
                fmt(p.beta_g),
                r.beta_g,
                100.0 * err
            ));
        }
    }

    /// The survey's summary line and its failures.
    fn report(&self) {
        println!(
            "survey {} (g = {}): {} points, {} converged within 0.5 % of the reference β_g (worst {:.3} %), {} flagged, {} without a reference, {} failures; β_cr within 0.5 % of the reference onset at {} of {}",
            self.name,
            self.g,
            self.total,
            self.within,
            100.0 * self.worst,
            self.flagged,
            self.skipped,
            self.failures.len(),
            self.onsets_within,
            self.onsets,
        );
        for f in &self.failures {
            println!("  failure: {f}");
        }
    }
}

/// A family's survey at a structural damping g.
type Survey = fn(&mut Tally, f64);

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if !args
        .iter()
        .any(|a| a == "--ignored" || a == "--include-ignored")
    {
        println!("survey: skipped (slow; run with `-- --ignored`)");
        return;
    }
    let named: Vec<&String> = args
        .iter()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let only = |name: &str| named.is_empty() || named.iter().any(|a| a.as_str() == name);
    let families: [(&str, Survey); 4] = [
        ("plates", plates::survey),
        ("panels", panels::survey),
        ("clamped_panels", clamped_panels::survey),
        ("shells", shells::survey),
    ];
    let mut tallies = Vec::new();
    for (family, survey) in families {
        for (suffix, g) in [("", DEFAULT_STRUCTURAL_DAMPING_G), ("_g0", 0.0)] {
            let name = format!("{family}{suffix}");
            if only(&name) {
                let mut tally = Tally::new(&name, g);
                survey(&mut tally, g);
                tally.report();
                tallies.push(tally);
            }
        }
    }
    for t in &tallies {
        t.report();
    }
    let failures: Vec<&String> = tallies.iter().flat_map(|t| &t.failures).collect();
    assert!(failures.is_empty(), "{failures:#?}");
}
