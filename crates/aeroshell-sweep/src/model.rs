//! A validated [`Case`] mapped to the core's inputs: geometry, laminate, edge conditions,
//! model options, flow and flutter options. Absent mesh sizes and mode counts stay `None`
//! so that the core picks its converged defaults.

use crate::case::{Case, CaseError, Edge, GeometryKind};
use aeroshell::eigen::EigenOptions;
use aeroshell::flutter::{Flow, FlutterOptions};
use aeroshell::laminate::Laminate;
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::prestress::{Buckling, BucklingOptions, Prestress};
use aeroshell::{Geometry, Model, ModelOptions};
use faer::Par;

/// Everything the core needs for one point: the model's inputs
/// (`aeroshell::Model::new(geometry, laminate, boundary, model)`), the flow and the
/// flutter options.
#[derive(Debug, Clone, PartialEq)]
pub struct CoreInputs {
    /// The surface and its dimensions.
    pub geometry: Geometry,
    /// The wall.
    pub laminate: Laminate,
    /// The edge conditions.
    pub boundary: Boundary,
    /// Mesh, n and circumferential model.
    pub model: ModelOptions,
    /// Flow angle, curvature correction and damping.
    pub flow: Flow,
    /// Modal basis and β search.
    pub flutter: FlutterOptions,
    /// The prestress as given (`[prestress]`, before any `buckling_fraction` scaling).
    pub prestress: Option<Prestress>,
    /// `prestress.buckling_fraction`.
    pub buckling_fraction: Option<f64>,
}

/// A model of a case and what is known of its prestress.
#[derive(Debug)]
pub struct CaseModel {
    /// The model, prestressed (K + K_G) when the case has a prestress.
    pub model: Model,
    /// The buckling of the applied prestress on the unprestressed structure: its factor
    /// μ₁ (1/`buckling_fraction` with one), ΔT_cr, and the prestress's warnings;
    /// `Err` with the reason when it has none (no compression) or failed.
    pub buckling: Option<Result<BucklingSummary, String>>,
}

/// The buckling results a record reports, and the lowest buckling mode for the VTU.
#[derive(Debug, Clone, PartialEq)]
pub struct BucklingSummary {
    /// μ₁ of the applied prestress.
    pub factor: f64,
    /// The temperature change at buckling (thermal prestress only).
    pub delta_t_cr: Option<f64>,
    /// The lowest buckling mode (the model's DOFs, K-normalised).
    pub mode: Vec<f64>,
}

impl BucklingSummary {
    /// The summary of `b`, its factor `factor`.
    fn of(b: &Buckling, factor: f64) -> Self {
        Self {
            factor,
            delta_t_cr: b.delta_t_cr,
            mode: b.modes.col(0).iter().copied().collect(),
        }
    }
}

impl CoreInputs {
    /// The core model; with a non-zero prestress, [`Model::prestressed`] by it (scaled to
    /// `buckling_fraction` of buckling when given), and its buckling on the structure
    /// without prestress ([`Model::buckling`]). A prestress the structure does not take,
    /// or at or beyond buckling, is an error.
    pub fn model(&self) -> Result<CaseModel, CaseError> {
        let base = Model::new(
            self.geometry,
            self.laminate.clone(),
            self.boundary,
            self.model,
        )?;
        let Some(load) = self.prestress.filter(|p| !p.is_zero()) else {
            return Ok(CaseModel {
                model: base,
                buckling: None,
            });
        };
        let opts = BucklingOptions {
            count: 1,
            eigen: self.flutter.eigen,
        };
        let found: Result<Buckling, aeroshell::Error> = base.buckling(&load, &opts);
        let (applied, buckling) = match (self.buckling_fraction, found) {
            (Some(f), Ok(b)) => {
                let mu = b.buckling_factor();
                (load.scaled(f * mu), Ok(BucklingSummary::of(&b, 1.0 / f)))
            }
            (Some(f), Err(e)) => {
                return Err(crate::case::check::invalid(
                    "prestress.buckling_fraction",
                    f,
                    format!("used with a prestress that buckles ({e})"),
                ));
            }
            (None, Ok(b)) => (load, Ok(BucklingSummary::of(&b, b.buckling_factor()))),
            (None, Err(e)) => (load, Err(e.to_string())),
        };
        let model = if applied.is_zero() {
            base
        } else {
            base.prestressed(&applied)?
        };
        Ok(CaseModel {
            model,
            buckling: Some(buckling),
        })
    }
}

/// The core inputs of one analysis (`case.sweep` is ignored: pass a plan point's case).
pub fn build(case: &Case) -> Result<CoreInputs, CaseError> {
    Ok(CoreInputs {
        geometry: geometry(case)?,
        laminate: case.laminate()?,
        boundary: boundary(case)?,
        model: model_options(case),
        flow: flow(case),
        flutter: flutter_options(case),
        prestress: case.prestress.map(|p| p.load()),
        buckling_fraction: case.prestress.and_then(|p| p.buckling_fraction),
    })
}

/// The core geometry.
pub fn geometry(case: &Case) -> Result<Geometry, CaseError> {
    let g = &case.geometry;
    let need = |name: &str, v: Option<f64>| {
        v.ok_or_else(|| crate::case::check::invalid(format!("geometry.{name}"), "nothing", "given"))
    };
    let length = g.length;
    Ok(match g.kind {
        GeometryKind::Plate => Geometry::Plate {
            length,
            width: need("width", g.width)?,
        },
        GeometryKind::CylindricalPanel => Geometry::CylindricalPanel {
            length,
            width: need("width", g.width)?,
            radius: need("radius", g.radius)?,
        },
        GeometryKind::SphericalPanel => Geometry::SphericalPanel {
            length,
            width: need("width", g.width)?,
            radius: need("radius", g.radius)?,
        },
        GeometryKind::DoublyCurvedPanel => Geometry::DoublyCurvedPanel {
            length,
            width: need("width", g.width)?,
            radius_x: need("radius_x", g.radius_x)?,
            radius_y: need("radius_y", g.radius_y)?,
        },
        GeometryKind::Cylinder => Geometry::Cylinder {
            length,
            radius: need("radius", g.radius)?,
        },
        GeometryKind::Cone => Geometry::Cone {
            length,
            radius: need("radius", g.radius)?,
            semi_vertex_deg: need("semi_vertex_deg", g.semi_vertex_deg)?,
        },
    })
}

/// The core boundary; shells of revolution have no y edges (the core sets them from the
/// circumferential model), so they are given as free.
pub fn boundary(case: &Case) -> Result<Boundary, CaseError> {
    let revolution = case.geometry.kind.is_revolution();
    let get = |e: Edge| -> Result<EdgeCondition, CaseError> {
        if revolution && matches!(e, Edge::Y0 | Edge::Y1) {
            return Ok(EdgeCondition::Free);
        }
        case.boundary.edge(e).ok_or_else(|| {
            let k = format!("{e:?}").to_lowercase();
            crate::case::check::invalid(
                "boundary.edges",
                "nothing",
                format!("given when boundary.{k} is not"),
            )
        })
    };
    Ok(Boundary {
        x0: get(Edge::X0)?,
        x1: get(Edge::X1)?,
        y0: get(Edge::Y0)?,
        y1: get(Edge::Y1)?,
    })
}

/// Mesh, n and the circumferential model the analysis uses
/// ([`Case::circumferential_model`]); `None` keeps the core default.
pub fn model_options(case: &Case) -> ModelOptions {
    ModelOptions {
        nx: case.mesh.nx.map(|v| v as usize),
        ny: case.mesh.ny.map(|v| v as usize),
        n: case.shell.n.map(|v| v as usize),
        circumferential: case.circumferential_model(),
        quadrature: None,
        memory_limit: None,
    }
}

/// Flow angle, curvature correction (with `aero.mach`), aerodynamic damping and ζ.
pub fn flow(case: &Case) -> Flow {
    let a = &case.aero;
    Flow {
        flow_angle_deg: a.flow_angle_deg,
        curvature_mach: if a.curvature_correction { a.mach } else { None },
        damping: a.damping_model(),
        damping_ratio: case.modes.damping_ratio,
    }
}

/// `modes.count` (`None`: the core's convergence loop), `aero.beta_max`, and sequential
/// linear algebra (the sweep is parallel over points instead).
pub fn flutter_options(case: &Case) -> FlutterOptions {
    FlutterOptions {
        modes: case.modes.count.map(|v| v as usize),
        beta_max: case.aero.beta_max,
        structural_damping_g: case.flutter.structural_damping_g,
        eigen: EigenOptions {
            par: Par::Seq,
            ..EigenOptions::default()
        },
        ..FlutterOptions::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::plan;
    use crate::case::testing::{CONE, PLATE};

    #[test]
    fn plate_maps_to_core_inputs() {
        let c = Case::from_toml_str(PLATE).unwrap();
        let CoreInputs {
            geometry: g,
            laminate: lam,
            boundary: b,
            model: mo,
            flow: fl,
            flutter: fo,
            prestress: ps,
            buckling_fraction: bf,
        } = build(&c).unwrap();
        assert_eq!((ps, bf), (None, None));
        assert_eq!(
            g,
            Geometry::Plate {
                length: 10.0,
                width: 10.0
            }
        );
        assert_eq!(lam.plies().len(), 8);
        assert_eq!(b.x0, EdgeCondition::SimplySupported);
        assert_eq!(b.y1, EdgeCondition::Clamped);
        assert_eq!((mo.nx, mo.ny, mo.n), (Some(6), Some(6), None));
        assert_eq!((fl.curvature_mach, fl.damping), (None, None));
        assert_eq!(
            (fo.modes, fo.beta_max, fo.eigen.par),
            (Some(20), None, Par::Seq)
        );
    }

    #[test]
    fn cone_maps_n_model_and_damping() {
        let c = Case::from_toml_str(CONE).unwrap();
        let p = &plan(&c).unwrap()[5];
        let CoreInputs {
            geometry: g,
            boundary: b,
            model: mo,
            flow: fl,
            flutter: fo,
            ..
        } = build(&p.case).unwrap();
        assert!(matches!(g, Geometry::Cone { semi_vertex_deg, .. } if semi_vertex_deg == 10.0));
        assert_eq!(b.y0, EdgeCondition::Free);
        assert_eq!(mo.n, Some(10));
        assert_eq!(
            mo.circumferential,
            aeroshell::CircumferentialModel::CyclicStrip
        );
        assert_eq!(fo.modes, None);
        let mut d = p.case.clone();
        d.aero.mach = Some(3.0);
        d.aero.damping = true;
        d.aero.velocity = Some(2.0e4);
        d.aero.curvature_correction = true;
        d.modes.damping_ratio = 0.01;
        let f = flow(&d);
        assert_eq!(f.curvature_mach, Some(3.0));
        assert_eq!(
            f.damping,
            Some(aeroshell::flutter::AeroDamping::MachVelocity {
                mach: 3.0,
                velocity: 2.0e4
            })
        );
        assert_eq!(f.damping_ratio, 0.01);
        assert_eq!(fl.flow_angle_deg, 0.0);
    }
}
