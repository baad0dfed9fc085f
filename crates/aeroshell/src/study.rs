//! Mesh convergence of the flutter boundary: the one driver behind the case runner, the
//! Python `Model.flutter(converge=True)` and [`Model::flutter_converged`].
//!
//! A study judges β_g (the headline's certificate; the onset β_cr of a weakly coupled pair
//! follows the small frequency gap that opens it, where its g-crossing moves little).
//! Every point with a boundary is *confirmed* on the first refinement
//! ([`StudyOptions::factor`] in each direction; along the generator only, on a strip):
//! where β_g there agrees within [`StudyOptions::tolerance`] it is settled. A point that
//! moved, or whose mode-count loop did not converge (the basis missed something, and a
//! finer mesh can show it), goes on: refined until the last change of β_g is within the
//! tolerance and no larger than the change before it (a non-monotone history can cross
//! the converged value between two meshes), at most [`StudyOptions::refinements`] times
//! and [`StudyOptions::max_elements`] elements. Humps whose peak g stays below the
//! structural g set nothing off: they are not the boundary.
//!
//! On a strip exact for its wall a point is also refined around the circumference when
//! its modes up to β_cr's pair are not pure harmonics of n (share below
//! [`StudyOptions::purity_min`]): a mode of another harmonic near-degenerate with an
//! n-wave mode leaks into it on a coarse θ mesh (a 60° [0/90/0] cone at n = 2 on the
//! 2-element quarter strip: share 0.985, its β_cr 3 % low, frequencies right to 5 digits).
//! ny is then rounded up to even, so that a quarter strip stays one.
//!
//! [`MeshStudy`] holds the state of one structure's points, which share each mesh; a
//! caller solves its points on [`MeshStudy::next_mesh`] and hands the results back
//! ([`MeshStudy::update`]), so that a sweep can run one refinement at a time across all
//! its structures.

use crate::error::Result;
use crate::flutter::{Flow, FlutterBases, FlutterOptions, FlutterResult};
use crate::model::{Model, ModelOptions};

/// Knobs of the mesh-convergence study.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct StudyOptions {
    /// Relative change of β_g between meshes that counts as converged.
    pub tolerance: f64,
    /// Refinements at most.
    pub refinements: usize,
    /// Elements of the finest mesh at most (64 × 64).
    pub max_elements: usize,
    /// Refinement factor of nx and ny at each step.
    pub factor: f64,
    /// Least share of harmonic n in the modes of β_cr on an exact strip below which the
    /// circumferential mesh is refined (`FlutterInfo::circumferential_purity`).
    pub purity_min: f64,
}

impl Default for StudyOptions {
    fn default() -> Self {
        Self {
            tolerance: 5e-3,
            refinements: 3,
            max_elements: 4096,
            factor: 1.5,
            purity_min: 0.99999,
        }
    }
}

/// What the study needs of a point's flutter result on one mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StudyPoint {
    /// β_g (none: no boundary; the point is not studied).
    pub beta_g: Option<f64>,
    /// β_cr.
    pub beta_cr: Option<f64>,
    /// The mode-count loop converged (true for a fixed count).
    pub mode_count_converged: bool,
    /// `FlutterInfo::circumferential_purity`.
    pub purity: Option<f64>,
}

impl StudyPoint {
    /// The study's view of `r`.
    pub(crate) fn of(r: &FlutterResult) -> Self {
        Self {
            beta_g: r.beta_g,
            beta_cr: r.beta_cr,
            mode_count_converged: r.info.converged,
            purity: r.info.circumferential_purity,
        }
    }
}

/// One mesh of a point's study.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MeshStep {
    /// Elements along α1.
    pub nx: usize,
    /// Elements along α2.
    pub ny: usize,
    /// β_g on it (the study judges it).
    pub beta_g: Option<f64>,
    /// β_cr on it.
    pub beta_cr: Option<f64>,
}

/// A point's verdict: whether β_g settled, and β_g on each mesh, the last one reported.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MeshVerdict {
    /// β_g settled within the tolerance.
    pub converged: bool,
    /// Every mesh solved, the default one first.
    pub history: Vec<MeshStep>,
}

/// The state of the study of one structure's points (see the module docs).
#[derive(Debug, Clone)]
pub struct MeshStudy {
    /// A mode-count loop that did not settle: three meshes at least.
    unsettled: Vec<bool>,
    /// Settled: confirmed by the first refinement alone when it agrees.
    confirm: Vec<bool>,
    /// Aliased modes (on this or a finer mesh): refined around the circumference.
    impure: Vec<bool>,
    /// The points studied, in order.
    studied: Vec<usize>,
    history: Vec<Vec<MeshStep>>,
    agreed: Vec<bool>,
    /// Points still moving.
    todo: Vec<usize>,
    /// The last mesh solved (as requested: a quarter-wave strip's model meshes half of
    /// its ny).
    mesh: (usize, usize),
    revolution: bool,
    /// Refinements made.
    steps: usize,
    opts: StudyOptions,
}

impl MeshStudy {
    /// The study of `points` (none: failed) solved on `mesh` of a structure
    /// (`revolution`: a shell of revolution's strip, refined along its generator).
    pub fn new(
        points: &[Option<StudyPoint>],
        mesh: (usize, usize),
        revolution: bool,
        opts: &StudyOptions,
    ) -> Self {
        let has = |p: &Option<StudyPoint>| p.is_some_and(|p| p.beta_g.is_some());
        let unsettled: Vec<bool> = points
            .iter()
            .map(|p| has(p) && p.is_some_and(|p| !p.mode_count_converged))
            .collect();
        let impure: Vec<bool> = points.iter().map(|p| aliased(p, opts)).collect();
        let confirm: Vec<bool> = (0..points.len())
            .map(|k| has(&points[k]) && !unsettled[k])
            .collect();
        let studied: Vec<usize> = (0..points.len()).filter(|&k| has(&points[k])).collect();
        Self {
            history: points
                .iter()
                .map(|p| vec![step(mesh, p.as_ref())])
                .collect(),
            agreed: vec![false; points.len()],
            todo: studied.clone(),
            unsettled,
            confirm,
            impure,
            studied,
            mesh,
            revolution,
            steps: 0,
            opts: *opts,
        }
    }

    /// Whether point `k` is studied (it has a boundary on the first mesh).
    pub fn takes(&self, k: usize) -> bool {
        self.studied.binary_search(&k).is_ok()
    }

    /// The points still moving, to be solved on [`MeshStudy::next_mesh`].
    pub fn todo(&self) -> &[usize] {
        &self.todo
    }

    /// The next finer mesh for the points still moving, or `None` when the study is done
    /// (no point moves, or the mesh would exceed the limits; then nothing is left to do).
    pub fn next_mesh(&mut self) -> Option<(usize, usize)> {
        if self.todo.is_empty() || self.steps >= self.opts.refinements {
            self.todo.clear();
            return None;
        }
        let up = |n: usize| (self.opts.factor * n as f64).ceil() as usize;
        let (mut nx, mut ny) = self.mesh;
        if !self.revolution {
            (nx, ny) = (up(nx), up(ny));
        } else {
            if self
                .todo
                .iter()
                .any(|&k| self.unsettled[k] || self.confirm[k])
            {
                nx = up(nx);
            }
            // Even, so that a quarter-wave strip stays one (4, 6, 10, 16; 8, 12, 18, 28).
            if self.todo.iter().any(|&k| self.impure[k]) {
                ny = up(ny);
                ny += ny % 2;
            }
        }
        if nx * ny > self.opts.max_elements {
            self.todo.clear();
            return None;
        }
        self.mesh = (nx, ny);
        self.steps += 1;
        Some((nx, ny))
    }

    /// The results of the points of [`MeshStudy::todo`] (in that order) on the last
    /// [`MeshStudy::next_mesh`]; a point that failed there (`None`) keeps its last result
    /// and stops, unsettled; a solved point's new result is the one to report.
    pub fn update(&mut self, results: &[Option<StudyPoint>]) {
        let mut next = Vec::new();
        for (&k, r) in self.todo.clone().iter().zip(results) {
            let Some(r) = r else {
                continue;
            };
            self.history[k].push(step(self.mesh, Some(r)));
            // A finer generator mesh can bring in aliased modes: ny follows from then on.
            self.impure[k] |= aliased(&Some(*r), &self.opts);
            let tol = self.opts.tolerance;
            let change = |x: &MeshStep, y: &MeshStep| match (x.beta_g, y.beta_g) {
                (Some(x), Some(y)) => ((y - x) / y).abs(),
                _ => f64::INFINITY,
            };
            let agree = match self.history[k].as_slice() {
                [.., a, b, c] => {
                    let (last, prev) = (change(b, c), change(a, b));
                    last <= tol && last <= prev
                }
                // A settled point is confirmed by one finer mesh; one that moved goes on
                // under the three-mesh rule.
                [a, b] if self.confirm[k] => change(a, b) <= tol,
                _ => false,
            };
            self.agreed[k] = agree;
            if !agree {
                next.push(k);
            }
        }
        self.todo = next;
    }

    /// The verdict on point `k` (none: not studied).
    pub fn verdict(&self, k: usize) -> Option<MeshVerdict> {
        self.takes(k).then(|| MeshVerdict {
            converged: self.agreed[k],
            history: self.history[k].clone(),
        })
    }
}

/// β_cr of point `p` on aliased modes ([`StudyOptions::purity_min`]).
fn aliased(p: &Option<StudyPoint>, opts: &StudyOptions) -> bool {
    p.is_some_and(|p| p.beta_g.is_some() && p.purity.is_some_and(|s| s < opts.purity_min))
}

/// One step of a mesh history.
fn step(mesh: (usize, usize), p: Option<&StudyPoint>) -> MeshStep {
    MeshStep {
        nx: mesh.0,
        ny: mesh.1,
        beta_g: p.and_then(|p| p.beta_g),
        beta_cr: p.and_then(|p| p.beta_cr),
    }
}

impl Model {
    /// The mesh (nx, ny) this model was asked for: the given one, else the default
    /// ([`ModelOptions::default_mesh`]); a quarter-wave strip's mesh has half its ny.
    pub(crate) fn requested_mesh(&self) -> (usize, usize) {
        let o = self.options();
        let (dx, dy) = ModelOptions::default_mesh(
            self.geometry(),
            o.circumferential,
            self.laminate().thickness(),
        );
        (o.nx.unwrap_or(dx), o.ny.unwrap_or(dy))
    }

    /// This structure on the mesh `(nx, ny)`, every other input the same (a prestress
    /// too: its state is solved again on the new mesh).
    pub fn with_mesh(&self, (nx, ny): (usize, usize)) -> Result<Model> {
        let model = Model::new(
            *self.geometry(),
            self.laminate().clone(),
            *self.boundary(),
            ModelOptions {
                nx: Some(nx),
                ny: Some(ny),
                ..*self.options()
            },
        )?;
        match self.prestress() {
            Some(field) => model.prestressed(&field.load),
            None => Ok(model),
        }
    }

    /// The flutter boundary converged in the mesh ([`MeshStudy`]): solved on this model's
    /// mesh, then on finer ones while β_g moves. Returns the result on the last mesh and
    /// the verdict (none: no boundary on the first mesh, nothing to study).
    pub fn flutter_converged(
        &self,
        flow: &Flow,
        opts: &FlutterOptions,
        study: &StudyOptions,
    ) -> Result<(FlutterResult, Option<MeshVerdict>)> {
        let first = FlutterBases::new(self, opts)?.flutter(flow)?;
        let mut s = MeshStudy::new(
            &[Some(StudyPoint::of(&first))],
            self.requested_mesh(),
            self.geometry().is_revolution(),
            study,
        );
        let mut best = first;
        while let Some(mesh) = s.next_mesh() {
            let solved = self
                .with_mesh(mesh)
                .and_then(|m| FlutterBases::new(&m, opts)?.flutter(flow));
            // A finer mesh that cannot be solved ends the study, unsettled.
            let Ok(r) = solved else {
                s.update(&[None]);
                break;
            };
            s.update(&[Some(StudyPoint::of(&r))]);
            best = r;
        }
        Ok((best, s.verdict(0)))
    }
}
