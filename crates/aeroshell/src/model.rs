//! `Model`: a meshed, constrained structure with its assembled operators, ready for
//! `modes()` and `flutter()`.

use crate::aero::piston_blocks as aero_blocks;
use crate::aero::{AeroOperators, AeroWBlock, element_from_w_blocks};
use crate::assembly::{DofMap, Pattern, RowShared};
use crate::eigen::{EigenInfo, EigenOptions, Modes, modes};
use crate::element::{NODE_DOFS, STANDING_HELD, element_matrices, ring_aero_blocks, ring_matrices};
use crate::error::{Error, Result, positive};
use crate::harmonic::HarmonicTable;
use crate::laminate::Laminate;
use crate::mesh::{Boundary, EdgeCondition, Mesh};
use crate::prestress::PrestressField;
use crate::surface::{
    Cone, Cylinder, CylindricalPanel, DoublyCurvedPanel, Plate, SphericalPanel, Surface,
};
use faer::sparse::SparseColMat;
use nalgebra::SMatrix;
use std::f64::consts::PI;
use std::sync::{Arc, OnceLock};

/// The structure's reference surface, with the case file's names.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum Geometry {
    Plate {
        length: f64,
        width: f64,
    },
    CylindricalPanel {
        length: f64,
        width: f64,
        radius: f64,
    },
    SphericalPanel {
        length: f64,
        width: f64,
        radius: f64,
    },
    DoublyCurvedPanel {
        length: f64,
        width: f64,
        radius_x: f64,
        radius_y: f64,
    },
    Cylinder {
        length: f64,
        radius: f64,
    },
    Cone {
        length: f64,
        radius: f64,
        semi_vertex_deg: f64,
    },
}

impl Geometry {
    /// The validated surface.
    pub fn surface(&self) -> Result<Box<dyn Surface>> {
        Ok(match *self {
            Geometry::Plate { length, width } => Box::new(Plate::new(length, width)?),
            Geometry::CylindricalPanel {
                length,
                width,
                radius,
            } => Box::new(CylindricalPanel::new(length, width, radius)?),
            Geometry::SphericalPanel {
                length,
                width,
                radius,
            } => Box::new(SphericalPanel::new(length, width, radius)?),
            Geometry::DoublyCurvedPanel {
                length,
                width,
                radius_x,
                radius_y,
            } => Box::new(DoublyCurvedPanel::new(length, width, radius_x, radius_y)?),
            Geometry::Cylinder { length, radius } => Box::new(Cylinder::new(length, radius)?),
            Geometry::Cone {
                length,
                radius,
                semi_vertex_deg,
            } => Box::new(Cone::new(length, radius, semi_vertex_deg)?),
        })
    }

    /// True for closed shells of revolution.
    pub fn is_revolution(&self) -> bool {
        matches!(self, Geometry::Cylinder { .. } | Geometry::Cone { .. })
    }

    /// The seed's reference length of the nondimensional parameters: the side a for
    /// plates and panels, the (small-end) radius for cylinders and cones.
    pub fn reference_length(&self) -> f64 {
        match *self {
            Geometry::Plate { length, .. }
            | Geometry::CylindricalPanel { length, .. }
            | Geometry::SphericalPanel { length, .. }
            | Geometry::DoublyCurvedPanel { length, .. } => length,
            Geometry::Cylinder { radius, .. } | Geometry::Cone { radius, .. } => radius,
        }
    }

    /// True when the metric is not polynomial (cone, sphere): quadrature one order higher.
    fn curved_metric(&self) -> bool {
        matches!(
            self,
            Geometry::Cone { .. } | Geometry::SphericalPanel { .. }
        )
    }
}

/// How a shell of revolution with n circumferential waves is modelled (formulation.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CircumferentialModel {
    /// Strip 0 ≤ θ ≤ π/n with symmetry conditions on its straight edges: modes cos nθ
    /// (and its multiples); exact only for walls without bending–twisting coupling.
    /// For such a mirror-symmetric wall ([`crate::laminate::Abd::is_reflection_symmetric`])
    /// and an even `ny` the model is the quarter wave 0 ≤ θ ≤ π/2n with antisymmetry at
    /// π/2n and ny/2 elements: exactly the half-wave strip's n, 3n, 5n, … modes, without
    /// its 0, 2n, 4n, … families, on ≈ 60 % of its DOFs ([`Model::is_quarter_strip`]).
    SymmetricStrip,
    /// Strip one full wave 2π/n wide with periodic conditions: exact for any laminate.
    CyclicStrip,
    /// The whole 2π circumference, periodic.
    Full,
    /// The exact single harmonic n by ring elements along the generator
    /// (`crate::element::ring_matrices`): [`CircumferentialModel::HarmonicStanding`] on
    /// a mirror-symmetric wall ([`crate::laminate::Abd::is_reflection_symmetric`]; exact
    /// there in flow along the generator, the only flow it takes),
    /// [`CircumferentialModel::HarmonicPair`] on any other wall. The default.
    #[default]
    Harmonic,
    /// Both families of the ring: u, v, w each a(s) cos nθ + b(s) sin nθ; exact for any
    /// wall and flow angle. Every natural frequency comes twice (the mode and its
    /// rotation by π/2n); on an angle-ply wall the two are helical and, in flow, a
    /// travelling wave complex at every β > 0. Flow at an angle to the generator of a
    /// mirror-symmetric wall needs it (the circumferential slope couples the families).
    HarmonicPair,
    /// One standing family of the ring: u, w ∝ cos nθ and v ∝ sin nθ, the cos–sin
    /// coupling of A16 … D26 dropped (the seed's standing-wave assumption, without the
    /// 0, 2n, 3n, … content of its symmetric strip). Exact, and half of
    /// [`CircumferentialModel::Harmonic`], for a mirror-symmetric wall
    /// ([`crate::laminate::Abd::is_reflection_symmetric`]) in flow along the generator.
    HarmonicStanding,
}

impl CircumferentialModel {
    /// Whether a shell of revolution of this model carries flow at `flow_angle_deg` to
    /// the generator: the symmetric strip and `HarmonicStanding` only along it (their
    /// modes are symmetric about θ = 0), the others at any angle (`Harmonic` is taken as
    /// the pair it is on an angle-ply wall; a [`Model`] knows its wall). The error names
    /// the models that carry flow at an angle.
    pub fn check_flow_angle(self, flow_angle_deg: f64) -> Result<()> {
        check_flow_angle(self, self == Self::HarmonicStanding, flow_angle_deg)
    }

    /// [`CircumferentialModel::check_flow_angle`] passes.
    pub fn takes_flow_angle(self, flow_angle_deg: f64) -> bool {
        self.check_flow_angle(flow_angle_deg).is_ok()
    }

    /// True for the ring models (one element row along the generator, the harmonic exact).
    pub fn is_ring(self) -> bool {
        matches!(
            self,
            Self::Harmonic | Self::HarmonicStanding | Self::HarmonicPair
        )
    }

    /// Every model, in the order the case-file docs list them.
    pub const ALL: [Self; 6] = [
        Self::Harmonic,
        Self::HarmonicStanding,
        Self::HarmonicPair,
        Self::SymmetricStrip,
        Self::CyclicStrip,
        Self::Full,
    ];

    /// The model of case-file name `name` (errors name `key`).
    pub fn parse(key: &str, name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|m| m.name()).collect();
                Error::invalid(
                    key,
                    format!("\"{name}\""),
                    format!("one of {}", names.join(", ")),
                )
            })
    }

    /// The case-file name.
    pub fn name(self) -> &'static str {
        match self {
            Self::SymmetricStrip => "symmetric_strip",
            Self::CyclicStrip => "cyclic_strip",
            Self::Full => "full",
            Self::Harmonic => "harmonic",
            Self::HarmonicStanding => "harmonic_standing",
            Self::HarmonicPair => "harmonic_pair",
        }
    }
}

/// Flow along the generator: ψ = 0 or 180° (to round-off of the angle), the only flow a
/// standing family carries.
pub fn along_generator(flow_angle_deg: f64) -> bool {
    flow_angle_deg.to_radians().sin().abs() <= 1e-12
}

/// Whether a shell of revolution of `model` carries flow at `flow_angle_deg` to the
/// generator. The symmetric strip's modes and those of one standing ring family
/// (`standing`: `harmonic_standing`, or `harmonic` on a mirror-symmetric wall) are
/// symmetric about θ = 0, which flow along the generator (ψ = 0 or 180°) keeps and flow
/// at an angle does not (its K2 term ∂w/∂θ couples the even and odd families); the cyclic
/// strip, the full mesh and the ring pair take any angle. The error names the models
/// that do.
fn check_flow_angle(
    model: CircumferentialModel,
    standing: bool,
    flow_angle_deg: f64,
) -> Result<()> {
    let one_family = standing || model == CircumferentialModel::SymmetricStrip;
    if !one_family || along_generator(flow_angle_deg) {
        return Ok(());
    }
    let remedy = match model {
        CircumferentialModel::SymmetricStrip => {
            "\"harmonic\" (an angle-ply wall) or \"harmonic_pair\""
        }
        _ => "\"harmonic_pair\"",
    };
    Err(Error::invalid(
        "aero.flow_angle_deg",
        flow_angle_deg,
        format!(
            "0 or 180 on a {} shell of this wall (its modes are symmetric about the generator; use shell.circumferential_model = {remedy} for flow at an angle)",
            model.name()
        ),
    ))
}

/// Ring elements along the generator by default at least ([`ModelOptions::default_mesh`]).
pub const RING_DEFAULT_NX: usize = 20;

/// Ring elements along the generator by default at most.
const RING_MAX_NX: usize = 128;

/// Mesh and discretisation knobs; `None` picks the converged default.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct ModelOptions {
    /// Elements along α1.
    pub nx: Option<usize>,
    /// Elements along α2 (of the half-wave or cyclic strip, for shells of revolution; a
    /// quarter-wave strip has half as many over half the width).
    pub ny: Option<usize>,
    /// Circumferential full waves n (cylinders and cones).
    pub n: Option<usize>,
    /// Circumferential model.
    pub circumferential: CircumferentialModel,
    /// Gauss points per direction.
    pub quadrature: Option<usize>,
    /// Refuse models whose estimated memory exceeds this many bytes (default: the
    /// machine's available memory).
    #[serde(default)]
    pub memory_limit: Option<u64>,
}

impl ModelOptions {
    /// Default mesh (nx, ny) for a geometry, circumferential model and wall thickness `h`.
    ///
    /// Shells of revolution: a fixed strip mesh; a ring one element per expected
    /// half-wave along the generator (the estimate below on its length and the smallest
    /// circumferential radius of curvature, r₁ / cos α at a cone's small end), at least
    /// 20 and at most 128: the seed's Fig. 6 cylinder (L = 40, R = 20, h = 0.04) gets 26,
    /// the Figs. 10–11 cones (L = 61.37, r₁ = 7.55, h = 0.051) 58, where the fluttering
    /// pair at n = 2–4 is a high axial mode (modes 26–41) that 20 elements leave 20–40 %
    /// off. Plates: 8 elements along the shorter
    /// side and as many more along the longer one as keep them square (8 × 16 for a 2 : 1
    /// plate; at most 64): a 10 × 20 clamped aluminium plate's β_cr is 0.06 % from the
    /// 16 × 32 value on 8 × 16, 0.9 % on 8 × 8. Curved panels: at least that, and 4
    /// elements per expected half-wave of the lowest modes along each side,
    /// the half-wave count being the shallow-shell estimate
    /// side/π · (12(1 − ν²))^¼ / √(R h) (ν = 0.3, R the smaller radius of curvature),
    /// i.e. ≈ 0.58 √Z with Batdorf's Z = side²/(R h). The seed's Table 5 panels (a = 10,
    /// R = 200, h = 0.01: Z = 50) get 17 × 17: on 8 × 8 their frequencies are within 0.3 % but
    /// the first (weak) coalescence of the spherical ones is 10–13 % off; on 16 × 16 every
    /// first coalescence is within 0.5 % of the 32 × 32 value (`cases/README.md`).
    pub fn default_mesh(
        geometry: &Geometry,
        circ: CircumferentialModel,
        thickness: f64,
    ) -> (usize, usize) {
        if geometry.is_revolution() {
            return match circ {
                CircumferentialModel::SymmetricStrip => (20, 4),
                CircumferentialModel::CyclicStrip => (20, 8),
                CircumferentialModel::Full => (20, 48),
                CircumferentialModel::Harmonic
                | CircumferentialModel::HarmonicStanding
                | CircumferentialModel::HarmonicPair => (ring_elements(geometry, thickness), 1),
            };
        }
        let (l1, l2, radius) = match *geometry {
            Geometry::CylindricalPanel {
                length,
                width,
                radius,
            }
            | Geometry::SphericalPanel {
                length,
                width,
                radius,
            } => (length, width, radius.abs()),
            Geometry::DoublyCurvedPanel {
                length,
                width,
                radius_x,
                radius_y,
            } => (length, width, radius_x.abs().min(radius_y.abs())),
            Geometry::Plate { length, width } => {
                return (
                    square_elements(length, width),
                    square_elements(width, length),
                );
            }
            _ => return (8, 8),
        };
        (
            panel_elements(l1, radius, thickness).max(square_elements(l1, l2)),
            panel_elements(l2, radius, thickness).max(square_elements(l2, l1)),
        )
    }
}

/// Elements along a side of length `side` when the other side is `other`: 8 along the
/// shorter side, proportionally more along the longer one (at most 64); 8 when the data
/// are not finite and positive.
fn square_elements(side: f64, other: f64) -> usize {
    if !(side > 0.0 && other > 0.0 && side.is_finite() && other.is_finite()) {
        return 8;
    }
    ((8.0 * side / other).ceil() as usize).clamp(8, 64)
}

/// Expected half-waves of the lowest bending modes along a side of a curved shell, the
/// shallow-shell estimate side/π · (12(1 − ν²))^¼ / √(R h) with ν = 0.3; `None` when the
/// data are not finite and positive.
fn half_waves(side: f64, radius: f64, thickness: f64) -> Option<f64> {
    let rh = radius * thickness;
    (side > 0.0 && rh > 0.0 && rh.is_finite() && side.is_finite())
        .then(|| side / PI * (12.0 * (1.0 - 0.09f64)).powf(0.25) / rh.sqrt())
}

/// Elements along a curved panel's side: max(8, ⌈4 × expected half-waves⌉) (see
/// [`ModelOptions::default_mesh`]); 8 when the data are not finite and positive.
fn panel_elements(side: f64, radius: f64, thickness: f64) -> usize {
    half_waves(side, radius, thickness).map_or(8, |w| ((4.0 * w).ceil() as usize).clamp(8, 64))
}

/// Ring elements along the generator of a shell of revolution: ⌈expected half-waves⌉
/// within [`RING_DEFAULT_NX`] … [`RING_MAX_NX`] (see [`ModelOptions::default_mesh`]);
/// [`RING_DEFAULT_NX`] when the data are not finite and positive.
fn ring_elements(geometry: &Geometry, thickness: f64) -> usize {
    let (length, radius) = match *geometry {
        Geometry::Cylinder { length, radius } => (length, radius),
        Geometry::Cone {
            length,
            radius,
            semi_vertex_deg,
        } => (length, radius / semi_vertex_deg.to_radians().cos()),
        _ => return RING_DEFAULT_NX,
    };
    half_waves(length, radius, thickness).map_or(RING_DEFAULT_NX, |w| {
        (w.ceil() as usize).clamp(RING_DEFAULT_NX, RING_MAX_NX)
    })
}

/// A meshed, constrained structure and its assembled K and M.
#[derive(Debug)]
pub struct Model {
    geometry: Geometry,
    surface: Box<dyn Surface>,
    laminate: Laminate,
    boundary: Boundary,
    options: ModelOptions,
    mesh: Mesh,
    dofs: DofMap,
    pattern: Pattern,
    order: usize,
    k: SparseColMat<usize, f64>,
    m: SparseColMat<usize, f64>,
    aero: OnceLock<AeroOperators>,
    aero_w: OnceLock<Arc<AeroWBlock>>,
    harmonics: OnceLock<Option<HarmonicTable>>,
    /// A quarter-wave symmetric strip (antisymmetry at θ = π/2n).
    quarter: bool,
    /// n of a ring model (none for a surface mesh).
    ring_waves: Option<usize>,
    /// A ring of one standing family.
    standing: bool,
    /// Point supports of movable edges (node, slot).
    point_supports: Vec<(usize, usize)>,
    /// The prestress of a prestressed model, and its stiffness without it.
    prestressing: Option<Arc<Prestressing>>,
}

/// A prestressed model's prestress and the stiffness K without its K_G.
#[derive(Debug)]
struct Prestressing {
    field: PrestressField,
    base: SparseColMat<usize, f64>,
}

/// The point supports ([`crate::supports`]) of a model whose `boundary` has a movable
/// edge; none otherwise.
fn movable_supports(
    boundary: &Boundary,
    geometry: &Geometry,
    dofs: &DofMap,
    k: &SparseColMat<usize, f64>,
    m: &SparseColMat<usize, f64>,
) -> Result<Vec<(usize, usize)>> {
    if !boundary.has_movable(geometry.is_revolution()) {
        return Ok(Vec::new());
    }
    let rigid = crate::supports::rigid_motions(k, m, dofs)?;
    Ok(crate::supports::point_supports(&rigid.in_plane, dofs))
}

impl Model {
    /// Meshes `geometry`, applies `boundary` and assembles K and M. For cylinders and
    /// cones only `boundary.x0`/`x1` are used and `options.n` is required.
    pub fn new(
        geometry: Geometry,
        laminate: Laminate,
        boundary: Boundary,
        options: ModelOptions,
    ) -> Result<Self> {
        let surface = geometry.surface()?;
        let (dnx, dny) =
            ModelOptions::default_mesh(&geometry, options.circumferential, laminate.thickness());
        let (nx, ny) = (options.nx.unwrap_or(dnx), options.ny.unwrap_or(dny));
        let (l1, l2) = surface.extent();
        let (mesh, bc) = if geometry.is_revolution() {
            let n = match (options.n, options.circumferential) {
                (Some(0), _) => return Err(Error::invalid("shell.n", 0, ">= 1")),
                (Some(n), _) => n,
                (None, CircumferentialModel::Full) => 1,
                (None, _) => {
                    return Err(Error::invalid(
                        "shell.n",
                        "none",
                        "given (>= 1) for a cylinder or cone strip or ring",
                    ));
                }
            };
            match options.circumferential {
                // A mirror-symmetric wall's modes are also even or odd about the strip's
                // midline θ = π/2n, where the n-wave family (cos nθ, cos 3nθ, …) is odd
                // and the 0, 2n, 4n, … families are even: the quarter-wave strip with
                // antisymmetry there holds exactly the half-wave strip's odd modes on
                // half its elements (ny even: the midline is a node line), so the same
                // n-wave modes on ≈ 60 % of the DOFs, with the 0 and 2n families that
                // made up most of the half strip's spectrum gone.
                CircumferentialModel::SymmetricStrip
                    if ny % 2 == 0 && laminate.abd().is_reflection_symmetric() =>
                {
                    (
                        Mesh::uniform(nx, ny / 2, l1, 0.0, PI / (2 * n) as f64, false)?,
                        Boundary {
                            y0: EdgeCondition::Symmetry,
                            y1: EdgeCondition::Antisymmetry,
                            ..boundary
                        },
                    )
                }
                CircumferentialModel::SymmetricStrip => (
                    Mesh::uniform(nx, ny, l1, 0.0, PI / n as f64, false)?,
                    Boundary {
                        y0: EdgeCondition::Symmetry,
                        y1: EdgeCondition::Symmetry,
                        ..boundary
                    },
                ),
                CircumferentialModel::CyclicStrip => (
                    Mesh::uniform(nx, ny, l1, 0.0, 2.0 * PI / n as f64, true)?,
                    boundary,
                ),
                CircumferentialModel::Full => (Mesh::uniform(nx, ny, l1, 0.0, l2, true)?, boundary),
                // The generator as one periodic element row around the whole circumference:
                // the numbering, pattern and scatter of the surface mesh then serve the ring
                // (its element's two nodes fill the first half of the 48-slot element and
                // the repeated pair of the second half carries zeros).
                CircumferentialModel::Harmonic
                | CircumferentialModel::HarmonicStanding
                | CircumferentialModel::HarmonicPair => {
                    // (Mesh::uniform names nx or ny < 1 first.)
                    let mesh = Mesh::uniform(nx, ny, l1, 0.0, l2, true)?;
                    if ny > 1 {
                        return Err(Error::invalid(
                            "mesh.ny",
                            ny,
                            "1 (or absent) for a harmonic ring model: it has no circumferential mesh",
                        ));
                    }
                    (mesh, boundary)
                }
            }
        } else {
            if let Some(n) = options.n {
                return Err(Error::invalid(
                    "shell.n",
                    n,
                    "absent for a plate or panel (only cylinders and cones have n)",
                ));
            }
            (Mesh::uniform(nx, ny, l1, 0.0, l2, false)?, boundary)
        };
        let ring = geometry
            .is_revolution()
            .then_some(options.circumferential)
            .filter(|c| c.is_ring());
        if mesh.periodic && ny < 2 && ring.is_none() {
            return Err(Error::invalid(
                "mesh.ny",
                ny,
                ">= 2 for a periodic (cyclic or full) shell mesh",
            ));
        }
        let order = options
            .quadrature
            .unwrap_or(if geometry.curved_metric() { 5 } else { 4 });
        if !(2..=12).contains(&order) {
            return Err(Error::invalid("mesh.quadrature", order, "in 2..=12"));
        }
        positive("laminate.thickness", laminate.thickness())?;
        let need = memory_estimate(mesh.node_count(), mesh.element_count());
        let limit = options.memory_limit.or_else(available_memory);
        if let Some(limit) = limit
            && need > limit
        {
            return Err(Error::TooLarge {
                message: format!(
                    "mesh {nx} x {ny} ({} nodes) needs about {:.1} GiB, more than the {:.1} GiB available; use a coarser mesh",
                    mesh.node_count(),
                    need as f64 / 2f64.powi(30),
                    limit as f64 / 2f64.powi(30)
                ),
            });
        }
        let quarter = geometry.is_revolution() && bc.y1 == EdgeCondition::Antisymmetry;
        let standing = match ring {
            Some(CircumferentialModel::HarmonicStanding) => true,
            Some(CircumferentialModel::Harmonic) => laminate.abd().is_reflection_symmetric(),
            _ => false,
        };
        let held: &[usize] = if standing { &STANDING_HELD } else { &[] };
        let dofs = DofMap::holding(&mesh, &bc, held);
        if dofs.is_empty() {
            return Err(Error::invalid(
                "boundary",
                "every DOF constrained",
                "leave at least one free DOF",
            ));
        }
        let pattern = Pattern::new(&mesh, &dofs);
        let c = laminate.abd().matrix();
        let i0 = laminate.areal_density();
        let waves = ring.and(options.n);
        let rows = RowShared::new(surface.as_ref(), &mesh, |rect| {
            let em = match waves {
                Some(n) => ring_matrices(surface.as_ref(), rect, n, &c, i0, order),
                None => element_matrices(surface.as_ref(), rect, &c, i0, order),
            };
            [em.k.as_slice().to_vec(), em.m.as_slice().to_vec()]
        });
        let [k, m] = pattern.assemble_many(mesh.element_count(), |e| rows.get(e));
        // Movable edges leave rigid in-plane motion: hold it by point supports and number
        // and assemble again without those DOFs.
        let (dofs, pattern, k, m, point_supports) =
            match movable_supports(&boundary, &geometry, &dofs, &k, &m)? {
                points if points.is_empty() => (dofs, pattern, k, m, points),
                points => {
                    let dofs = dofs.holding_points(&points);
                    let pattern = Pattern::new(&mesh, &dofs);
                    let [k, m] = pattern.assemble_many(mesh.element_count(), |e| rows.get(e));
                    (dofs, pattern, k, m, points)
                }
            };
        Ok(Self {
            geometry,
            surface,
            laminate,
            boundary,
            options,
            mesh,
            dofs,
            pattern,
            order,
            k,
            m,
            aero: OnceLock::new(),
            aero_w: OnceLock::new(),
            harmonics: OnceLock::new(),
            quarter,
            ring_waves: waves,
            standing,
            point_supports,
            prestressing: None,
        })
    }

    /// The node-local (node, slot) in-plane value DOFs held as point supports of movable
    /// edges (`crate::mesh::EdgeCondition::is_movable`; empty without them): one per
    /// rigid in-plane motion those edges leave (`crate::supports`).
    pub fn point_supports(&self) -> &[(usize, usize)] {
        &self.point_supports
    }

    /// The prestress of a model made by [`Model::prestressed`]: its loads, resultants
    /// and warnings; none on an unprestressed model.
    pub fn prestress(&self) -> Option<&PrestressField> {
        self.prestressing.as_ref().map(|p| &p.field)
    }

    /// K without a prestress: [`Model::stiffness`] of an unprestressed model, K of
    /// K + K_G of a prestressed one.
    pub fn base_stiffness(&self) -> &SparseColMat<usize, f64> {
        self.prestressing.as_ref().map_or(&self.k, |p| &p.base)
    }

    /// Gauss points per direction of the element rule.
    pub fn quadrature_order(&self) -> usize {
        self.order
    }

    /// This model with the stiffness K + `kg` (K the base stiffness) and the prestress
    /// `field` kept for output; the mass, numbering, pattern and any aerodynamic
    /// operators already assembled are shared.
    pub(crate) fn with_prestress(
        &self,
        field: PrestressField,
        kg: &SparseColMat<usize, f64>,
    ) -> Result<Model> {
        let base = self.base_stiffness().clone();
        let mut k = base.clone();
        for (x, g) in k.val_mut().iter_mut().zip(kg.val()) {
            *x += g;
        }
        Ok(Self {
            geometry: self.geometry,
            surface: self.geometry.surface()?,
            laminate: self.laminate.clone(),
            boundary: self.boundary,
            options: self.options,
            mesh: self.mesh.clone(),
            dofs: self.dofs.clone(),
            pattern: self.pattern.clone(),
            order: self.order,
            k,
            m: self.m.clone(),
            aero: self.aero.clone(),
            aero_w: self.aero_w.clone(),
            harmonics: self.harmonics.clone(),
            quarter: self.quarter,
            ring_waves: self.ring_waves,
            standing: self.standing,
            point_supports: self.point_supports.clone(),
            prestressing: Some(Arc::new(Prestressing { field, base })),
        })
    }

    /// The geometry.
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }
    /// The reference surface.
    pub fn surface(&self) -> &dyn Surface {
        self.surface.as_ref()
    }
    /// The laminate.
    pub fn laminate(&self) -> &Laminate {
        &self.laminate
    }
    /// The edge conditions as given.
    pub fn boundary(&self) -> &Boundary {
        &self.boundary
    }
    /// The options as given.
    pub fn options(&self) -> &ModelOptions {
        &self.options
    }
    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }
    /// The DOF numbering.
    pub fn dof_map(&self) -> &DofMap {
        &self.dofs
    }
    /// The shared sparsity pattern.
    pub fn pattern(&self) -> &Pattern {
        &self.pattern
    }
    /// True when this symmetric strip is the quarter wave 0 ≤ θ ≤ π/2n (a mirror-symmetric
    /// wall and an even `ny`; see [`CircumferentialModel::SymmetricStrip`]).
    pub fn is_quarter_strip(&self) -> bool {
        self.quarter
    }

    /// Free DOFs.
    pub fn dofs(&self) -> usize {
        self.dofs.len()
    }
    /// Stiffness K.
    pub fn stiffness(&self) -> &SparseColMat<usize, f64> {
        &self.k
    }
    /// Consistent mass M.
    pub fn mass(&self) -> &SparseColMat<usize, f64> {
        &self.m
    }

    /// The parameter-free aerodynamic operators, assembled on first use.
    pub fn aero_operators(&self) -> &AeroOperators {
        self.aero.get_or_init(|| {
            let rows = RowShared::new(self.surface.as_ref(), &self.mesh, |rect| {
                element_from_w_blocks(self.aero_blocks(rect))
            });
            let [k1, k2, kc, c0] = self
                .pattern
                .assemble_many(self.mesh.element_count(), |e| rows.get(e));
            AeroOperators { k1, k2, kc, c0 }
        })
    }

    /// The w–w blocks of the aerodynamic operators, for the modal projections (shared
    /// by every basis of the model), assembled on first use.
    pub(crate) fn aero_w_block(&self) -> &Arc<AeroWBlock> {
        self.aero_w.get_or_init(|| {
            Arc::new(AeroWBlock::new(
                self.surface.as_ref(),
                &self.mesh,
                &self.dofs,
                |rect| self.aero_blocks(rect),
            ))
        })
    }

    /// The w–w blocks of the aerodynamic operators of the element on `rect`.
    fn aero_blocks(&self, rect: &crate::element::Rect) -> [SMatrix<f64, 16, 16>; 4] {
        match self.ring_waves {
            Some(n) => ring_aero_blocks(self.surface.as_ref(), rect, n, self.order),
            None => aero_blocks(self.surface.as_ref(), rect, self.order),
        }
    }

    /// Whether this model carries flow at `flow_angle_deg` to the generator: a plate or
    /// panel any; a symmetric strip and a one-family ring only along it (the error of
    /// [`check_flow_angle`]).
    pub(crate) fn check_flow_angle(&self, flow_angle_deg: f64) -> Result<()> {
        if !self.geometry.is_revolution() {
            return Ok(());
        }
        check_flow_angle(self.options.circumferential, self.standing, flow_angle_deg)
    }

    /// True for a ring of one standing family (u, w ∝ cos nθ, v ∝ sin nθ).
    pub fn is_standing_ring(&self) -> bool {
        self.standing
    }

    /// n of a ring model ([`CircumferentialModel::is_ring`]); none on a surface mesh.
    pub fn ring_waves(&self) -> Option<usize> {
        self.ring_waves
    }

    /// Nodal (u, v, w) of a DOF vector at every distinct mesh node (constrained = 0) on
    /// the parallel θ: on a ring, a(s) cos nθ + b(s) sin nθ of each field; on a surface
    /// mesh the nodal values (θ ignored).
    pub fn displacements_at(&self, q: &[f64], theta: f64) -> Vec<[f64; 3]> {
        let Some(n) = self.ring_waves else {
            return self.nodal_displacements(q);
        };
        let (s, c) = (n as f64 * theta).sin_cos();
        let at = |p: usize, slot: usize| self.dofs.global(p, slot).map_or(0.0, |g| q[g]);
        (0..self.mesh.node_count())
            .map(|p| std::array::from_fn(|f| c * at(p, 4 * f) + s * at(p, 4 * f + 2)))
            .collect()
    }

    /// On an n-wave strip (symmetric or cyclic) of a shell of revolution, n and the
    /// quadrature that weighs a field's harmonics ([`Model::strip_candidates`]: 0, n, 2n, … up to the mesh; the
    /// odd multiples on a quarter-wave strip), tabulated on first use
    /// (every basis of the model classifies its modes with it); `None` otherwise.
    pub(crate) fn strip_harmonics(&self) -> Option<(usize, &HarmonicTable)> {
        let n = match (
            self.geometry.is_revolution(),
            self.options.circumferential,
            self.options.n,
        ) {
            (
                true,
                CircumferentialModel::SymmetricStrip | CircumferentialModel::CyclicStrip,
                Some(n),
            ) => n,
            _ => return None,
        };
        self.harmonics
            .get_or_init(|| Some(self.harmonic_table(&self.strip_candidates(n))))
            .as_ref()
            .map(|t| (n, t))
    }

    /// The quadrature of the circumferential harmonics `ks` on this model's mesh.
    pub fn harmonic_table(&self, ks: &[usize]) -> HarmonicTable {
        HarmonicTable::new(self.surface(), self.mesh(), self.dof_map(), ks)
    }

    /// The multiples of n that this model's strip carries: the odd ones n, 3n, 5n, … on a
    /// quarter-wave strip (its antisymmetry at θ = π/2n removes 0, 2n, 4n, …, and over a
    /// quarter wave cos kθ of different odd k/n are orthogonal while cos nθ and cos 2nθ
    /// are not), else 0, n, 2n, …; at least up to 13n and 6n, and up to the highest the
    /// strip's ny elements can represent (2 ny multiples of n: each cubic Hermite element
    /// carries about a wave), so that a mode of a higher harmonic is never weighed against
    /// lower ones only and taken for n (weighed against 0…6n alone, a cyclic strip with
    /// ny = 64 takes harmonics 7n–9n of a cone for n-wave modes, its β_cr 67 % low).
    pub(crate) fn strip_candidates(&self, n: usize) -> Vec<usize> {
        let top = (2 * self.mesh().ny()).max(6);
        if self.is_quarter_strip() {
            (0..=top.max(6)).map(|j| (2 * j + 1) * n).collect()
        } else {
            (0..=top).map(|j| j * n).collect()
        }
    }

    /// The dominant multiple of `n` among those this model's strip carries
    /// (`Model::strip_candidates`) in a field.
    pub fn dominant_harmonic(&self, q: &[f64], n: usize) -> usize {
        self.harmonic_table(&self.strip_candidates(n)).dominant(q)
    }

    /// True on an n-wave strip whose modes are exactly harmonics of n for this wall: a
    /// cyclic strip (any laminate), or a symmetric strip of a wall without coupling of the
    /// normal and the shear/twist terms ([`crate::laminate::Abd::is_reflection_symmetric`]).
    /// A symmetric strip of an angle-ply wall is the seed's approximation: its modes mix
    /// harmonics whatever the mesh.
    pub fn is_exact_strip(&self) -> bool {
        self.strip_harmonics().is_some()
            && (self.options.circumferential == CircumferentialModel::CyclicStrip
                || self.laminate.abd().is_reflection_symmetric())
    }

    /// The lowest `count` natural modes (1 ≤ `count` ≤ [`Model::dofs`]; the residual
    /// tolerance must be finite and > 0).
    pub fn modes(&self, count: usize, opts: &EigenOptions) -> Result<(Modes, EigenInfo)> {
        // A NaN tolerance would let every residual check pass.
        positive("eigen.residual_tolerance", opts.residual_tolerance)?;
        modes(&self.k, &self.m, count, opts)
    }

    /// As [`Model::modes`], extending `prior`, the lowest modes of this model from an
    /// earlier call (see `crate::eigen::modes_extending`).
    pub fn modes_extending(
        &self,
        count: usize,
        opts: &EigenOptions,
        prior: &Modes,
    ) -> Result<(Modes, EigenInfo)> {
        positive("eigen.residual_tolerance", opts.residual_tolerance)?;
        crate::eigen::modes_extending(&self.k, &self.m, count, opts, prior)
    }

    /// Nodal (u, v, w) of a DOF vector at every distinct mesh node (constrained = 0).
    pub fn nodal_displacements(&self, q: &[f64]) -> Vec<[f64; 3]> {
        (0..self.mesh.node_count())
            .map(|p| std::array::from_fn(|f| self.dofs.global(p, 4 * f).map_or(0.0, |g| q[g])))
            .collect()
    }

    /// Share of a DOF vector's M-energy carried by w (1 for a pure transverse mode).
    pub fn w_fraction(&self, q: &[f64]) -> f64 {
        let (mut tot, mut w) = (0.0, 0.0);
        let (cp, ri, v) = (
            self.m.symbolic().col_ptr(),
            self.m.symbolic().row_idx(),
            self.m.val(),
        );
        let mut is_w = vec![false; self.dofs.len()];
        for (slot, g) in self.dofs.slots().iter().enumerate() {
            if let Some(g) = g {
                is_w[*g] = (slot % NODE_DOFS) >= 8;
            }
        }
        for j in 0..self.dofs.len() {
            for p in cp[j]..cp[j + 1] {
                let e = q[ri[p]] * v[p] * q[j];
                tot += e;
                if is_w[j] && is_w[ri[p]] {
                    w += e;
                }
            }
        }
        if tot > 0.0 { w / tot } else { 0.0 }
    }
}

/// Estimated peak memory (bytes) of a model with `nodes` nodes and `elements` elements:
/// six operators on the pattern (≤ 9 × 144 entries per node row), the element slot
/// table, and a sparse Cholesky factor taken as 12× the pattern.
pub fn memory_estimate(nodes: usize, elements: usize) -> u64 {
    let nnz = nodes as u64 * 12 * 9 * 12;
    nnz * 8 * 6 + nnz * 8 + elements as u64 * 48 * 48 * 4 + 12 * nnz * 8
}

/// Memory available to this process (MemAvailable of /proc/meminfo), if known.
pub fn available_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::aero_element;
    use crate::laminate::Material;

    /// Max |a − b| over the shared pattern, relative to max |a|.
    fn rel_diff(a: &SparseColMat<usize, f64>, b: &[f64]) -> f64 {
        let scale = a.val().iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let d = a
            .val()
            .iter()
            .zip(b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        d / scale
    }

    /// On a cone strip (metric varying along the axis, not around it) the row-shared
    /// K, M and aerodynamic operators equal an element-by-element assembly to round-off,
    /// for a [±45] wall (no symmetry of the element in θ to lean on).
    #[test]
    fn row_shared_element_matrices_equal_per_element_assembly() {
        let mat = Material::new(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3).unwrap();
        let lam = Laminate::from_angles(mat, &[45.0, -45.0], 0.04).unwrap();
        let model = Model::new(
            Geometry::Cone {
                length: 20.0,
                radius: 10.0,
                semi_vertex_deg: 20.0,
            },
            lam,
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                n: Some(5),
                circumferential: CircumferentialModel::CyclicStrip,
                nx: Some(6),
                ny: Some(5),
                ..Default::default()
            },
        )
        .unwrap();
        let (surface, mesh, order) = (model.surface(), &model.mesh, model.order);
        let c = model.laminate.abd().matrix();
        let i0 = model.laminate.areal_density();
        let mut values = [
            vec![0.0; model.pattern.nnz()],
            vec![0.0; model.pattern.nnz()],
        ];
        let mut aero: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0; model.pattern.nnz()]);
        for e in 0..mesh.element_count() {
            let rect = mesh.element_rect(e);
            let em = element_matrices(surface, &rect, &c, i0, order);
            model.pattern.scatter(e, em.k.as_slice(), &mut values[0]);
            model.pattern.scatter(e, em.m.as_slice(), &mut values[1]);
            for (v, a) in aero.iter_mut().zip(aero_element(surface, &rect, order)) {
                model.pattern.scatter(e, &a, v);
            }
        }
        assert!(rel_diff(model.stiffness(), &values[0]) < 1e-13);
        assert!(rel_diff(model.mass(), &values[1]) < 1e-13);
        let ops = model.aero_operators();
        for (op, v) in [&ops.k1, &ops.k2, &ops.kc, &ops.c0].into_iter().zip(&aero) {
            assert!(rel_diff(op, v) < 1e-13);
        }
    }
}
