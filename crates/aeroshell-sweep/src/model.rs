//! A validated [`Case`] mapped to the core's inputs: geometry, laminate, edge conditions,
//! model options, flow and flutter options. Absent mesh sizes and mode counts stay `None`
//! so that the core picks its converged defaults.

use crate::case::{AeroDamping, Case, CaseError, Edge, EdgeCondition, GeometryKind};
use aeroshell::eigen::EigenOptions;
use aeroshell::flutter::{self, Flow, FlutterOptions};
use aeroshell::laminate::Laminate;
use aeroshell::mesh::{self, Boundary};
use aeroshell::{Geometry, ModelOptions};
use faer::Par;

/// Everything the core needs for one point.
pub type CoreInputs = (
    Geometry,
    Laminate,
    Boundary,
    ModelOptions,
    Flow,
    FlutterOptions,
);

/// The core inputs of one analysis (`case.sweep` is ignored: pass a plan point's case).
pub fn build(case: &Case) -> Result<CoreInputs, CaseError> {
    Ok((
        geometry(case)?,
        case.laminate()?,
        boundary(case)?,
        model_options(case),
        flow(case),
        flutter_options(case),
    ))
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

/// The core edge condition.
pub fn edge_condition(c: EdgeCondition) -> mesh::EdgeCondition {
    match c {
        EdgeCondition::Clamped => mesh::EdgeCondition::Clamped,
        EdgeCondition::SimplySupported => mesh::EdgeCondition::SimplySupported,
        EdgeCondition::SimplySupportedImmovable => mesh::EdgeCondition::SimplySupportedImmovable,
        EdgeCondition::Free => mesh::EdgeCondition::Free,
    }
}

/// The core boundary; shells of revolution have no y edges (the core sets them from the
/// circumferential model), so they are given as free.
pub fn boundary(case: &Case) -> Result<Boundary, CaseError> {
    let revolution = case.geometry.kind.is_revolution();
    let get = |e: Edge| -> Result<mesh::EdgeCondition, CaseError> {
        if revolution && matches!(e, Edge::Y0 | Edge::Y1) {
            return Ok(mesh::EdgeCondition::Free);
        }
        case.boundary.edge(e).map(edge_condition).ok_or_else(|| {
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

/// Mesh, n and circumferential model; `None` keeps the core default.
pub fn model_options(case: &Case) -> ModelOptions {
    ModelOptions {
        nx: case.mesh.nx.map(|v| v as usize),
        ny: case.mesh.ny.map(|v| v as usize),
        n: case.shell.n.map(|v| v as usize),
        circumferential: case.shell.model().into(),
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
        damping: match a.damping_model() {
            AeroDamping::Off => None,
            AeroDamping::Mu(mu) => Some(flutter::AeroDamping::Mu(mu)),
            AeroDamping::MachVelocity { mach, velocity } => {
                Some(flutter::AeroDamping::MachVelocity { mach, velocity })
            }
        },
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
        let (g, lam, b, mo, fl, fo) = build(&c).unwrap();
        assert_eq!(
            g,
            Geometry::Plate {
                length: 10.0,
                width: 10.0
            }
        );
        assert_eq!(lam.plies().len(), 8);
        assert_eq!(b.x0, mesh::EdgeCondition::SimplySupported);
        assert_eq!(b.y1, mesh::EdgeCondition::Clamped);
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
        let (g, _, b, mo, fl, fo) = build(&p.case).unwrap();
        assert!(matches!(g, Geometry::Cone { semi_vertex_deg, .. } if semi_vertex_deg == 10.0));
        assert_eq!(b.y0, mesh::EdgeCondition::Free);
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
            Some(flutter::AeroDamping::MachVelocity {
                mach: 3.0,
                velocity: 2.0e4
            })
        );
        assert_eq!(f.damping_ratio, 0.01);
        assert_eq!(fl.flow_angle_deg, 0.0);
    }
}
