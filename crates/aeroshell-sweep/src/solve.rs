//! Solving the points of a plan. Points that differ only in aerodynamic keys (`[aero]`,
//! `modes.damping_ratio`) share one structure: the model and its ladder of natural-mode
//! bases ([`FlutterBases`]), each basis computed once on first use and shared by the
//! points.

use crate::case::{Case, CaseError, Point};
use crate::detail::{DIAGRAM_EXTENSION, PointDetail};
use crate::model::{self, BucklingSummary};
use crate::nondim::Scales;
use crate::record::{
    BoundaryNames, MeshStepRecord, Param, Params, PointRecord, PointSetup, ResultantsRecord,
};
use crate::shapes::ShapeField;
use aeroshell::flutter::{FlutterBases, FlutterOptions};
use aeroshell::study::{MeshStudy, StudyOptions, StudyPoint};
use aeroshell::{Model, ModelOptions};
use rayon::prelude::*;
use std::collections::HashMap;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// A solved point: its record, and its details when they were asked for.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The record.
    pub record: PointRecord,
    /// Loci and shapes.
    pub detail: Option<PointDetail>,
}

/// The structural part of a case: what the model and its modes depend on.
fn structure_key(case: &Case) -> String {
    let mut c = case.clone();
    c.aero = Default::default();
    c.modes.damping_ratio = 0.0;
    c.flutter = Default::default();
    c.expected = None;
    serde_json::to_string(&c).unwrap_or_default()
}

/// Point positions grouped by structure, groups in order of first appearance.
pub fn structure_groups(points: &[&Point]) -> Vec<Vec<usize>> {
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut seen: HashMap<String, usize> = HashMap::new();
    for (k, p) in points.iter().enumerate() {
        let g = *seen.entry(structure_key(&p.case)).or_insert_with(|| {
            groups.push(Vec::new());
            groups.len() - 1
        });
        groups[g].push(k);
    }
    groups
}

/// Keys whose every value is an integer in the case file.
pub fn integer_keys(case: &Case) -> Vec<String> {
    let Some(s) = &case.sweep else {
        return Vec::new();
    };
    s.axes
        .iter()
        .filter(|a| {
            a.expand().is_ok_and(|v| {
                v.iter()
                    .all(|x| matches!(x, crate::case::SweepValue::Int(_)))
            })
        })
        .map(|a| a.key.clone())
        .collect()
}

/// What is known of a point before solving it.
fn setup(point: &Point, integer: &[String]) -> PointSetup {
    let case = &point.case;
    let params = Params(
        point
            .params
            .iter()
            .map(|(k, v)| Param {
                key: k.clone(),
                value: *v,
                integer: integer.contains(k),
            })
            .collect(),
    );
    let revolution = case.geometry.kind.is_revolution();
    let circ = case.circumferential_model();
    let edge = |e| {
        case.boundary
            .edge(e)
            .map_or("free".to_string(), |c| c.name().to_string())
    };
    use crate::case::{CircumferentialModel::SymmetricStrip, Edge};
    let side = |e| match (revolution, circ) {
        (false, _) => edge(e),
        (true, SymmetricStrip) => "symmetry".to_string(),
        (true, _) => "periodic".to_string(),
    };
    let mesh = match model::geometry(case) {
        Ok(g) => {
            let o = model::model_options(case);
            let h = case.laminate().map_or(f64::NAN, |l| l.thickness());
            let (dx, dy) = ModelOptions::default_mesh(&g, o.circumferential, h);
            (o.nx.unwrap_or(dx), o.ny.unwrap_or(dy))
        }
        Err(_) => (0, 0),
    };
    PointSetup {
        index: point.index,
        params,
        scales: case.laminate().ok().map(|l| Scales::of(case, &l)),
        circumferential_model: revolution.then(|| circ.name().to_string()),
        boundary: BoundaryNames {
            x0: edge(Edge::X0),
            x1: edge(Edge::X1),
            y0: side(Edge::Y0),
            y1: side(Edge::Y1),
        },
        mesh,
    }
}

/// A panic's message.
fn panic_message(p: Box<dyn std::any::Any + Send>) -> String {
    let m = p
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "unknown".into());
    format!("internal error: {m}")
}

/// The model of a group and its flutter options (the same for every point of it).
type Structure = (
    Model,
    FlutterOptions,
    Option<Result<BucklingSummary, String>>,
);

fn structure(case: &Case) -> Result<Structure, String> {
    let core = model::build(case).map_err(|e| e.to_string())?;
    let fo = core.flutter;
    let model::CaseModel { model: m, buckling } = core.model().map_err(|e| e.to_string())?;
    // A case asking for more modes than the mesh has DOFs hears so with its mesh.
    if let Some(count) = fo.modes
        && count > m.dofs()
    {
        let mesh = m.mesh();
        return Err(crate::case::check::invalid(
            "modes.count",
            count,
            format!(
                "<= {} (the free DOFs of the {} x {} mesh)",
                m.dofs(),
                mesh.nx(),
                mesh.ny()
            ),
        )
        .to_string());
    }
    Ok((m, fo, buckling))
}

/// Flutter of one point on a group's shared bases.
fn flutter(
    m: &Model,
    bases: &FlutterBases<'_>,
    point: &Point,
    setup: &PointSetup,
    detail: bool,
    buckling: Buckled<'_>,
) -> Result<Outcome, CaseError> {
    let model::CoreInputs {
        laminate,
        flow,
        flutter: fo,
        ..
    } = model::build(&point.case)?;
    let scales = Scales::of(&point.case, &laminate);
    // A coalescence diagram shows the loci past the flutter onset.
    let extend = if detail {
        Some(DIAGRAM_EXTENSION)
    } else {
        bases.options().extend_past_boundary
    };
    // Points of one structure may differ in their structural damping g.
    let mut r = match bases.flutter_at(&flow, extend, fo.structural_damping_g) {
        Ok(r) => r,
        Err(e) => {
            let low = bases
                .modes()
                .ok()
                .map(|(modes, _)| modes.frequencies().into_iter().take(10).collect());
            let record = PointRecord::failed(setup, e.to_string(), low);
            return Ok(Outcome {
                record,
                detail: None,
            });
        }
    };
    let mut record = PointRecord::solved(setup, &scales, &r, m.dofs());
    with_prestress(&mut record, m, buckling);
    let detail = match detail {
        true => {
            let mut shapes = ShapeField::new(m, bases.modes()?.0, r.mode.as_ref());
            let mode = match buckling {
                Some(Ok(b)) => Some(&b.mode[..]),
                _ => None,
            };
            shapes.push_prestress(m, mode);
            Some(PointDetail {
                index: point.index,
                scales,
                beta_cr: r.beta_cr,
                coalescing_modes: record.coalescing_modes,
                shapes,
                loci: std::mem::take(&mut r.loci),
            })
        }
        false => None,
    };
    Ok(Outcome { record, detail })
}

/// The buckling of a group's prestress ([`model::CaseModel::buckling`]).
type Buckled<'a> = &'a Option<Result<BucklingSummary, String>>;

/// The buckling factor, ΔT_cr and the prestress's warnings in a solved point's record.
fn with_prestress(record: &mut PointRecord, m: &Model, buckling: Buckled<'_>) {
    match buckling {
        Some(Ok(b)) => {
            // (none for a prestress scaled to nothing: buckling_fraction = 0)
            record.buckling_factor = Some(b.factor).filter(|f| f.is_finite());
            record.delta_t_cr = b.delta_t_cr;
        }
        Some(Err(why)) => record
            .warnings
            .push(format!("prestress: no buckling factor ({why})")),
        None => {}
    }
    if let Some(p) = m.prestress() {
        record
            .warnings
            .extend(p.warnings.iter().map(|w| format!("prestress: {w}")));
        record.prestress_resultants = Some(ResultantsRecord::new(&p.resultants));
    }
}

/// Called with each outcome as soon as its point is solved (on a worker thread).
pub type OnSolved<'a> = &'a (dyn Fn(&Outcome) + Sync);

/// One point on a group's shared model and bases; never fails (a failure or panic
/// becomes the point's status).
fn solve_one(
    m: &Model,
    bases: &FlutterBases<'_>,
    point: &Point,
    setup: &PointSetup,
    detail: bool,
    buckling: Buckled<'_>,
) -> Outcome {
    match catch_unwind(AssertUnwindSafe(|| {
        flutter(m, bases, point, setup, detail, buckling)
    })) {
        Ok(Ok(o)) => o,
        Ok(Err(e)) => Outcome {
            record: PointRecord::failed(setup, e.to_string(), None),
            detail: None,
        },
        Err(pm) => Outcome {
            record: PointRecord::failed(setup, panic_message(pm), None),
            detail: None,
        },
    }
}

/// A structure group solved on its own mesh, and its mesh check still to run.
struct Group<'p> {
    points: Vec<&'p Point>,
    setups: Vec<PointSetup>,
    outcomes: Vec<Outcome>,
    check: Option<MeshCheck>,
}

/// Solves one structure group on its own mesh; never fails (a failure becomes the
/// points' status). Points the mesh check will not take are reported at once.
fn solve_group<'p>(
    points: Vec<&'p Point>,
    integer: &[String],
    detail: &(dyn Fn(usize) -> bool + Sync),
    solved: OnSolved<'_>,
) -> Group<'p> {
    let setups: Vec<PointSetup> = points.iter().map(|p| setup(p, integer)).collect();
    let fail = |status: &str| -> Vec<Outcome> {
        setups
            .iter()
            .map(|s| {
                let o = Outcome {
                    record: PointRecord::failed(s, status.to_string(), None),
                    detail: None,
                };
                solved(&o);
                o
            })
            .collect()
    };
    let failed = |outcomes: Vec<Outcome>, setups: Vec<PointSetup>| Group {
        points: points.clone(),
        setups,
        outcomes,
        check: None,
    };
    let (m, fo, buckling) = match catch_unwind(AssertUnwindSafe(|| structure(&points[0].case))) {
        Ok(Ok(s)) => s,
        Ok(Err(e)) => return failed(fail(&e), setups.clone()),
        Err(p) => return failed(fail(&panic_message(p)), setups.clone()),
    };
    let bases = match FlutterBases::new(&m, &fo) {
        Ok(b) => b,
        Err(e) => return failed(fail(&e.to_string()), setups.clone()),
    };
    let case = &points[0].case;
    let outcomes: Vec<Outcome> = points
        .par_iter()
        .zip(setups.par_iter())
        .map(|(p, su)| solve_one(&m, &bases, p, su, detail(p.index), &buckling))
        .collect();
    let check = case.mesh.converges().then(|| {
        MeshCheck::new(
            &outcomes,
            case.geometry.kind.is_revolution(),
            setups[0].mesh,
        )
    });
    // Checked points are reported once their check is done.
    for (k, o) in outcomes.iter().enumerate() {
        if check.as_ref().is_none_or(|c| !c.takes(k)) {
            solved(o);
        }
    }
    Group {
        points,
        setups,
        outcomes,
        check,
    }
}

/// The study's view of a solved point (none: it failed).
fn study_point(o: &Outcome) -> Option<StudyPoint> {
    let r = &o.record;
    (r.status == "ok").then(|| StudyPoint {
        beta_g: r.beta_g,
        beta_cr: r.beta_cr,
        mode_count_converged: r.mode_count_converged != Some(false),
        purity: r.circumferential_purity,
    })
}

/// The mesh-convergence study of one group ([`aeroshell::study`]): its points solved on
/// each finer mesh on one shared model and basis ladder.
struct MeshCheck(MeshStudy);

impl MeshCheck {
    /// The study of a group's `outcomes` on its mesh `mesh`.
    fn new(outcomes: &[Outcome], revolution: bool, mesh: (usize, usize)) -> Self {
        let points: Vec<Option<StudyPoint>> = outcomes.iter().map(study_point).collect();
        Self(MeshStudy::new(
            &points,
            mesh,
            revolution,
            &StudyOptions::default(),
        ))
    }

    /// Whether point `k` is studied.
    fn takes(&self, k: usize) -> bool {
        self.0.takes(k)
    }

    /// Whether a refinement is still to run.
    fn active(&self) -> bool {
        !self.0.todo().is_empty()
    }

    /// Solves the points still moving on the next finer mesh; a point that fails there
    /// keeps its last result, and a finer structure that cannot be built ends the study.
    fn refine(
        &mut self,
        points: &[&Point],
        setups: &[PointSetup],
        outcomes: &mut [Outcome],
        detail: &(dyn Fn(usize) -> bool + Sync),
    ) {
        let Some((nx, ny)) = self.0.next_mesh() else {
            return;
        };
        let todo = self.0.todo().to_vec();
        let refined: Vec<Point> = todo
            .iter()
            .map(|&k| {
                let mut p = points[k].clone();
                p.case.mesh.nx = Some(nx as u32);
                p.case.mesh.ny = Some(ny as u32);
                p
            })
            .collect();
        let none = vec![None; todo.len()];
        let Ok(Ok((m, fo, buckling))) =
            catch_unwind(AssertUnwindSafe(|| structure(&refined[0].case)))
        else {
            self.0.update(&none);
            return;
        };
        let Ok(bases) = FlutterBases::new(&m, &fo) else {
            self.0.update(&none);
            return;
        };
        let new: Vec<Outcome> = refined
            .par_iter()
            .zip(todo.par_iter())
            .map(|(p, &k)| {
                let su = PointSetup {
                    mesh: (nx, ny),
                    ..setups[k].clone()
                };
                solve_one(&m, &bases, p, &su, detail(p.index), &buckling)
            })
            .collect();
        let studied: Vec<Option<StudyPoint>> = new.iter().map(study_point).collect();
        self.0.update(&studied);
        // A point that failed on the finer mesh keeps its last result.
        for ((&k, o), p) in todo.iter().zip(new).zip(&studied) {
            if p.is_some() {
                outcomes[k] = o;
            }
        }
    }

    /// Writes the verdicts and histories into the studied points' records.
    fn finish(self, outcomes: &mut [Outcome]) {
        for (k, o) in outcomes.iter_mut().enumerate() {
            if let Some(v) = self.0.verdict(k) {
                o.record.mesh_converged = Some(v.converged);
                o.record.mesh_history = Some(
                    v.history
                        .iter()
                        .map(|s| MeshStepRecord {
                            nx: s.nx,
                            ny: s.ny,
                            beta_g: s.beta_g,
                            beta_cr: s.beta_cr,
                        })
                        .collect(),
                );
            }
        }
    }

    /// The points studied.
    fn checked(&self, n: usize) -> Vec<usize> {
        (0..n).filter(|&k| self.0.takes(k)).collect()
    }
}

/// Solves `points` in parallel (on the current rayon pool); outcomes in the order given.
/// Every structure group first on its own mesh, then the mesh check one refinement at a
/// time across the groups ([`MeshCheck`]); each point's result depends on its own
/// history only, so the order of work does not change it.
pub fn solve_points(
    points: &[&Point],
    integer: &[String],
    detail: &(dyn Fn(usize) -> bool + Sync),
    solved: OnSolved<'_>,
) -> Vec<Outcome> {
    let groups = structure_groups(points);
    let mut solved_groups: Vec<Group<'_>> = groups
        .par_iter()
        .map(|g| {
            let members: Vec<&Point> = g.iter().map(|&k| points[k]).collect();
            solve_group(members, integer, detail, solved)
        })
        .collect();
    for _ in 0..StudyOptions::default().refinements {
        solved_groups.par_iter_mut().for_each(|g| {
            if let Some(c) = g.check.as_mut().filter(|c| c.active()) {
                c.refine(&g.points, &g.setups, &mut g.outcomes, detail);
            }
        });
    }
    let mut slots: Vec<Option<Outcome>> = vec![None; points.len()];
    for (g, mut group) in groups.iter().zip(solved_groups) {
        if let Some(c) = group.check.take() {
            let checked = c.checked(group.outcomes.len());
            c.finish(&mut group.outcomes);
            checked.iter().for_each(|&k| solved(&group.outcomes[k]));
        }
        for (&k, o) in g.iter().zip(group.outcomes) {
            slots[k] = Some(o);
        }
    }
    slots.into_iter().flatten().collect()
}
