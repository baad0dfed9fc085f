//! Sweep-level surveys against the independent solutions (`aeroshell-reference`): the
//! case runner with its defaults (default mesh, mode-count loop, mesh check) on families
//! of plates and shells. Every point must be within 0.5 % of the reference (the mesh
//! check's tolerance) or flagged: `mesh_converged` or `mode_count_converged` false.
//!
//! Slow (minutes), so not in the default run; it runs with
//!   cargo test --release -p aeroshell-sweep --test survey -- --ignored [plates|panels|clamped_panels|shells]
//! (`harness = false`: its own `main`, which does nothing without `--ignored`).

mod clamped_panels;
mod panels;
mod plates;
mod shells;

use aeroshell_reference::Wall;
use aeroshell_sweep::{Case, PointRecord, RunOptions, run_case};

/// The mesh check's tolerance.
const TOLERANCE: f64 = 5e-3;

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

/// The points of the case `src`, run with the default options.
fn run(src: &str) -> Vec<PointRecord> {
    run_case(&Case::from_toml_str(src).unwrap(), &RunOptions::default())
        .unwrap()
        .points
}

/// The survey's counts and the points that are neither within the tolerance nor flagged.
#[derive(Default)]
pub struct Tally {
    total: usize,
    within: usize,
    flagged: usize,
    skipped: usize,
    worst: f64,
    failures: Vec<String>,
}

impl Tally {
    /// Point `p` has no reference value (its search found no coalescence it accepts).
    pub fn skip(&mut self, label: &str, p: &PointRecord) {
        self.skipped += 1;
        println!("{label}: no reference, sweep {:?}", p.beta_cr);
    }

    /// Compares point `p` (labelled `label`) with the reference β_cr `reference`.
    pub fn add(&mut self, label: &str, p: &PointRecord, reference: f64) {
        self.total += 1;
        let err = p
            .beta_cr
            .map_or(f64::INFINITY, |b| (b - reference) / reference);
        let verdict = match (p.mesh_converged, p.mode_count_converged) {
            (Some(false), Some(false)) => "flagged: mesh and mode count",
            (Some(false), _) => "flagged: mesh",
            (_, Some(false)) => "flagged: mode count",
            _ => "converged",
        };
        println!(
            "{label}: reference {reference:.5e}, sweep {:?} ({:+.3} %) on {}×{}, {verdict}",
            p.beta_cr,
            100.0 * err,
            p.mesh_nx,
            p.mesh_ny,
        );
        if verdict != "converged" {
            self.flagged += 1;
        } else if err.abs() < TOLERANCE {
            self.within += 1;
            self.worst = self.worst.max(err.abs());
        } else {
            self.failures.push(format!(
                "{label}: {:?} vs {reference:.5e} ({:+.3} %), not flagged",
                p.beta_cr,
                100.0 * err
            ));
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if !args
        .iter()
        .any(|a| a == "--ignored" || a == "--include-ignored")
    {
        println!("survey: skipped (slow; run with `-- --ignored`)");
        return;
    }
    let only = |name: &str| {
        let named: Vec<&String> = args
            .iter()
            .skip(1)
            .filter(|a| !a.starts_with("--"))
            .collect();
        named.is_empty() || named.iter().any(|a| a.as_str() == name)
    };
    let mut tally = Tally::default();
    if only("plates") {
        plates::survey(&mut tally);
    }
    if only("panels") {
        panels::survey(&mut tally);
    }
    if only("clamped_panels") {
        clamped_panels::survey(&mut tally);
    }
    if only("shells") {
        shells::survey(&mut tally);
    }
    println!(
        "survey: {} points, {} converged within {:.3} % of the reference, {} flagged, {} without a reference",
        tally.total,
        tally.within,
        100.0 * tally.worst,
        tally.flagged,
        tally.skipped
    );
    assert!(tally.failures.is_empty(), "{:#?}", tally.failures);
}
