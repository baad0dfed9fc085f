//! Mode shapes on the real 3-D surface, for VTK output: the lowest natural modes, the
//! flutter mode and the lowest buckling mode as nodal fields of the mesh, positioned by
//! `Surface::position`, and the membrane prestress resultants as cell fields.
//!
//! Displacements are surface components (u along α1, v along α2, w along the outward
//! normal); `*_displacement` arrays are the Cartesian vector u t1 + v t2 + w n with
//! t1, t2 the unit tangents ∂r/∂αi and n = t1 × t2, for warping in a viewer.
//!
//! A ring model ([`Model::ring_waves`]) has one node row along the generator: its fields
//! are mapped around the whole circumference ([`Model::displacements_at`] at
//! [`ring_stations`] parallels), a closed surface.

use aeroshell::Model;
use aeroshell::eigen::Modes;
use aeroshell::flutter::FlutterMode;

/// Natural modes written per point.
pub const SHAPE_MODES: usize = 4;

/// One nodal array.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldArray {
    /// Name in the VTK file.
    pub name: String,
    /// Components per node (1 or 3).
    pub components: u32,
    /// Node-major values.
    pub data: Vec<f64>,
}

/// A quad mesh of the surface with nodal and cell fields.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ShapeField {
    /// Cartesian node positions (distinct mesh nodes).
    pub points: Vec<[f64; 3]>,
    /// Quads, counter-clockwise in (α1, α2).
    pub quads: Vec<[usize; 4]>,
    /// Nodal arrays.
    pub arrays: Vec<FieldArray>,
    /// Cell arrays (one value per quad).
    pub cells: Vec<FieldArray>,
    /// The model element each quad shows, and whether as its mirror image (the image
    /// half of a quarter-wave strip).
    pub quad_elements: Vec<(usize, bool)>,
    /// The map of a DOF vector to the nodal (u, v, w) of the points.
    values: Values,
    /// The unit tangents and normal at each point.
    frames: Vec<[[f64; 3]; 3]>,
}

/// How the nodal (u, v, w) of the written points follow from a DOF vector.
#[derive(Debug, Clone, PartialEq, Default)]
enum Values {
    /// The mesh nodes, then the images of a quarter-wave strip ([`Nodes`]).
    #[default]
    Mesh,
    /// A ring's generator nodes at its parallels.
    Ring(usize),
}

/// Unit tangents and normal at (α1, α2), by central differences of the position.
fn frame(model: &Model, a1: f64, a2: f64, step: f64) -> [[f64; 3]; 3] {
    let s = model.surface();
    let diff = |d1: f64, d2: f64| {
        let (p, m) = (s.position(a1 + d1, a2 + d2), s.position(a1 - d1, a2 - d2));
        unit([p[0] - m[0], p[1] - m[1], p[2] - m[2]])
    };
    let t1 = diff(step, 0.0);
    let t2 = diff(0.0, step);
    let n = unit([
        t1[1] * t2[2] - t1[2] * t2[1],
        t1[2] * t2[0] - t1[0] * t2[2],
        t1[0] * t2[1] - t1[1] * t2[0],
    ]);
    [t1, t2, n]
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n > 0.0 { v.map(|x| x / n) } else { v }
}

/// The nodes written: the mesh's, and on a quarter-wave strip
/// ([`Model::is_quarter_strip`]) their mirror images across θ = π/2n, so that the file
/// shows the half wave 0 ≤ θ ≤ π/n of the symmetric strip the results speak of. Every
/// mode there is antisymmetric about π/2n: u and w change sign in the image, v does not.
struct Nodes {
    /// (α1, α2) of every node written: the mesh's, then the images.
    coords: Vec<(f64, f64)>,
    /// The mesh node each image copies.
    mirror: Vec<usize>,
    /// Node written for the image of mesh node p (p itself on the mirror line).
    image: Vec<usize>,
}

impl Nodes {
    fn of(model: &Model) -> Self {
        let mesh = model.mesh();
        let n = mesh.node_count();
        let mut coords: Vec<(f64, f64)> = (0..n)
            .map(|p| {
                let (i, j) = mesh.grid(p);
                (mesh.x[i], mesh.y[j])
            })
            .collect();
        let (mut mirror, mut image) = (Vec::new(), (0..n).collect::<Vec<_>>());
        if model.is_quarter_strip() {
            let top = mesh.ny();
            let line = mesh.y[top];
            for p in 0..n {
                let (i, j) = mesh.grid(p);
                if j < top {
                    image[p] = coords.len();
                    mirror.push(p);
                    coords.push((mesh.x[i], 2.0 * line - mesh.y[j]));
                }
            }
        }
        Self {
            coords,
            mirror,
            image,
        }
    }

    /// Nodal (u, v, w) of the mesh extended to the images.
    fn values(&self, mut d: Vec<[f64; 3]>) -> Vec<[f64; 3]> {
        let images: Vec<[f64; 3]> = self
            .mirror
            .iter()
            .map(|&p| [-d[p][0], d[p][1], -d[p][2]])
            .collect();
        d.extend(images);
        d
    }
}

/// Parallels at which a ring of `n` waves is written: 8 per wave, at least 48.
pub fn ring_stations(n: usize) -> usize {
    (8 * n).max(48)
}

/// The written surface of a ring of `n` waves: generator node i at parallel k is point
/// `k * (nx + 1) + i`, θ_k = 2πk / [`ring_stations`]; quads close the circumference.
struct Ring {
    /// θ of each parallel.
    theta: Vec<f64>,
    /// α1 of each generator node.
    s: Vec<f64>,
}

impl Ring {
    fn of(model: &Model, n: usize) -> Self {
        let m = ring_stations(n);
        Self {
            theta: (0..m)
                .map(|k| 2.0 * std::f64::consts::PI * k as f64 / m as f64)
                .collect(),
            s: model.mesh().x.clone(),
        }
    }

    /// (α1, α2) of every point written.
    fn coords(&self) -> Vec<(f64, f64)> {
        self.theta
            .iter()
            .flat_map(|&t| self.s.iter().map(move |&s| (s, t)))
            .collect()
    }

    /// Quads counter-clockwise in (α1, α2), the last parallel joined to the first.
    fn quads(&self) -> Vec<[usize; 4]> {
        let (cols, m) = (self.s.len(), self.theta.len());
        (0..m)
            .flat_map(|k| {
                let next = (k + 1) % m;
                (0..cols - 1).map(move |i| {
                    [
                        k * cols + i,
                        k * cols + i + 1,
                        next * cols + i + 1,
                        next * cols + i,
                    ]
                })
            })
            .collect()
    }

    /// (u, v, w) of DOF vector `q` at every point written.
    fn values(&self, model: &Model, q: &[f64]) -> Vec<[f64; 3]> {
        // The ring's mesh nodes are its generator nodes, in order (one periodic row).
        self.theta
            .iter()
            .flat_map(|&t| model.displacements_at(q, t))
            .collect()
    }
}

/// Scales `d` to a largest |component| of 1 (a zero field stays zero).
fn normalised(mut d: Vec<[f64; 3]>) -> Vec<[f64; 3]> {
    let big = d.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    if big > 0.0 {
        d.iter_mut().flatten().for_each(|x| *x /= big);
    }
    d
}

impl ShapeField {
    /// The mesh of `model` with the lowest [`SHAPE_MODES`] of `modes` (each scaled to a
    /// largest |component| of 1) and, when given, the flutter mode's real and imaginary
    /// parts; a ring's around the whole circumference.
    pub fn new(model: &Model, modes: &Modes, flutter: Option<&FlutterMode>) -> Self {
        if let Some(n) = model.ring_waves() {
            return Self::ring(model, n, modes, flutter);
        }
        let mesh = model.mesh();
        let (l1, l2) = model.surface().extent();
        let step = 1e-6 * l1.max(l2);
        let nodes = Nodes::of(model);
        let frames: Vec<[[f64; 3]; 3]> = nodes
            .coords
            .iter()
            .map(|&(a1, a2)| frame(model, a1, a2, step))
            .collect();
        let points = nodes
            .coords
            .iter()
            .map(|&(a1, a2)| model.surface().position(a1, a2))
            .collect();
        let mut quads: Vec<[usize; 4]> = (0..mesh.element_count())
            .map(|e| {
                let [n00, n10, n01, n11] = mesh.element_nodes(e);
                [n00, n10, n11, n01]
            })
            .collect();
        let mut quad_elements: Vec<(usize, bool)> =
            (0..mesh.element_count()).map(|e| (e, false)).collect();
        if !nodes.mirror.is_empty() {
            quad_elements.extend((0..mesh.element_count()).map(|e| (e, true)));
            // The mirror image of each element, counter-clockwise again.
            let image = |p: usize| nodes.image[p];
            let mirrored: Vec<[usize; 4]> = quads
                .iter()
                .map(|&[a, b, c, d]| [image(d), image(c), image(b), image(a)])
                .collect();
            quads.extend(mirrored);
        }
        let mut out = Self {
            points,
            quads,
            arrays: Vec::new(),
            cells: Vec::new(),
            quad_elements,
            values: Values::Mesh,
            frames: Vec::new(),
        };
        out.push_modes(modes, flutter, &frames, |q| {
            nodes.values(model.nodal_displacements(q))
        });
        out.frames = frames;
        out
    }

    /// [`ShapeField::new`] of a ring of `n` waves: the generator nodes at
    /// [`ring_stations`] parallels.
    fn ring(model: &Model, n: usize, modes: &Modes, flutter: Option<&FlutterMode>) -> Self {
        let ring = Ring::of(model, n);
        let (l1, _) = model.surface().extent();
        let step = 1e-6 * l1.max(2.0 * std::f64::consts::PI);
        let coords = ring.coords();
        let frames: Vec<[[f64; 3]; 3]> = coords
            .iter()
            .map(|&(a1, a2)| frame(model, a1, a2, step))
            .collect();
        let quads = ring.quads();
        let nx = model.mesh().nx();
        let mut out = Self {
            points: coords
                .iter()
                .map(|&(a1, a2)| model.surface().position(a1, a2))
                .collect(),
            quad_elements: (0..quads.len()).map(|k| (k % nx, false)).collect(),
            quads,
            arrays: Vec::new(),
            cells: Vec::new(),
            values: Values::Ring(n),
            frames: Vec::new(),
        };
        out.push_modes(modes, flutter, &frames, |q| ring.values(model, q));
        out.frames = frames;
        out
    }

    /// The prestress of `model` (none: nothing added): the cell fields `prestress_N11`,
    /// `prestress_N22`, `prestress_N12` (each element's Gauss-weighted mean; a mirror
    /// image carries −N12, the reflection α2 → −α2 turning the shear), and with `mode`
    /// (a DOF vector of the model, the lowest buckling mode) the nodal `buckling_1_*`
    /// fields, normalised as the natural modes.
    pub fn push_prestress(&mut self, model: &Model, mode: Option<&[f64]>) {
        let Some(p) = model.prestress() else {
            return;
        };
        let means = p.resultants.element_means();
        for (c, name) in ["N11", "N22", "N12"].iter().enumerate() {
            let data = self
                .quad_elements
                .iter()
                .map(|&(e, image)| {
                    let v = means.get(e).map_or(f64::NAN, |m| m[c]);
                    if image && c == 2 { -v } else { v }
                })
                .collect();
            self.cells.push(FieldArray {
                name: format!("prestress_{name}"),
                components: 1,
                data,
            });
        }
        let Some(q) = mode.filter(|q| q.len() == model.dofs()) else {
            return;
        };
        let d = match self.values {
            Values::Mesh => Nodes::of(model).values(model.nodal_displacements(q)),
            Values::Ring(n) => Ring::of(model, n).values(model, q),
        };
        let frames = std::mem::take(&mut self.frames);
        self.push_fields("buckling_1", &normalised(d), &frames);
        self.frames = frames;
    }

    /// The fields of the lowest [`SHAPE_MODES`] natural modes (normalised) and of the
    /// flutter mode's real and imaginary parts, `at` mapping a DOF vector to the nodal
    /// (u, v, w) of the points written.
    fn push_modes(
        &mut self,
        modes: &Modes,
        flutter: Option<&FlutterMode>,
        frames: &[[[f64; 3]; 3]],
        at: impl Fn(&[f64]) -> Vec<[f64; 3]>,
    ) {
        for k in 0..modes.len().min(SHAPE_MODES) {
            let q: Vec<f64> = modes.vectors.col(k).iter().copied().collect();
            self.push_fields(&format!("mode_{}", k + 1), &normalised(at(&q)), frames);
        }
        if let Some(f) = flutter {
            self.push_fields("flutter_re", &at(&f.re), frames);
            self.push_fields("flutter_im", &at(&f.im), frames);
        }
    }

    /// `{prefix}_u`, `_v`, `_w` and `_displacement` arrays of nodal (u, v, w).
    fn push_fields(&mut self, prefix: &str, d: &[[f64; 3]], frames: &[[[f64; 3]; 3]]) {
        for (c, name) in ["u", "v", "w"].iter().enumerate() {
            self.arrays.push(FieldArray {
                name: format!("{prefix}_{name}"),
                components: 1,
                data: d.iter().map(|x| x[c]).collect(),
            });
        }
        let vec = d
            .iter()
            .zip(frames)
            .flat_map(|(x, f)| {
                (0..3).map(move |k| x[0] * f[0][k] + x[1] * f[1][k] + x[2] * f[2][k])
            })
            .collect();
        self.arrays.push(FieldArray {
            name: format!("{prefix}_displacement"),
            components: 3,
            data: vec,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aeroshell::eigen::EigenOptions;
    use aeroshell::laminate::{Laminate, Material};
    use aeroshell::mesh::{Boundary, EdgeCondition};
    use aeroshell::{CircumferentialModel, Geometry, ModelOptions};
    use std::f64::consts::PI;

    /// A ring model is written around the whole circumference: 8 parallels per wave
    /// (at least 48) of its generator nodes on the real cylinder, quads closing it with
    /// outward normals, and each field that of the ring at each parallel (cos nθ for w
    /// of the standing family; the rotated partner of the pair carries sin nθ).
    #[test]
    fn ring_is_written_around_the_whole_circumference() {
        let steel = Material::isotropic(30.0e6, 0.3, 7.33e-4).unwrap();
        let (nx, n, r) = (6, 7, 20.0);
        for (circ, stations) in [
            (CircumferentialModel::HarmonicStanding, 56),
            (CircumferentialModel::HarmonicPair, 56),
        ] {
            let model = Model::new(
                Geometry::Cylinder {
                    length: 40.0,
                    radius: r,
                },
                Laminate::single(steel, 0.04).unwrap(),
                Boundary::all(EdgeCondition::SimplySupported),
                ModelOptions {
                    nx: Some(nx),
                    n: Some(n),
                    circumferential: circ,
                    ..Default::default()
                },
            )
            .unwrap();
            assert_eq!(model.ring_waves(), Some(n));
            assert_eq!(ring_stations(n), stations);
            let (modes, _) = model.modes(4, &EigenOptions::default()).unwrap();
            let f = ShapeField::new(&model, &modes, None);
            let cols = nx + 1;
            assert_eq!(f.points.len(), cols * stations);
            assert_eq!(f.quads.len(), nx * stations);
            for p in &f.points {
                assert!((p[1].hypot(p[2]) - r).abs() < 1e-9 * r, "{p:?}");
            }
            // Each node is used by 4 quads inside, 2 on the ends: the surface is closed.
            let mut uses = vec![0; f.points.len()];
            f.quads.iter().flatten().for_each(|&p| uses[p] += 1);
            for (p, u) in uses.iter().enumerate() {
                let end = p % cols == 0 || p % cols == nx;
                assert_eq!(*u, if end { 2 } else { 4 }, "point {p}");
            }
            for q in &f.quads {
                let [a, b, c, d] = q.map(|i| f.points[i]);
                let (e1, e2) = (sub(c, a), sub(d, b));
                let normal = [
                    e1[1] * e2[2] - e1[2] * e2[1],
                    e1[2] * e2[0] - e1[0] * e2[2],
                    e1[0] * e2[1] - e1[1] * e2[0],
                ];
                let mid = [0.0, a[1] + c[1], a[2] + c[2]];
                assert!(normal[1] * mid[1] + normal[2] * mid[2] > 0.0, "{q:?}");
            }
            // Modes 1 and 2 (on the pair, a mode and its rotation): the written fields
            // are the ring's at each parallel, scaled to a largest component of 1.
            let array = |name: &str| &f.arrays.iter().find(|a| a.name == name).unwrap().data;
            let theta = |j: usize| 2.0 * std::f64::consts::PI * j as f64 / stations as f64;
            for k in 0..2 {
                let q: Vec<f64> = modes.vectors.col(k).iter().copied().collect();
                let d: Vec<[f64; 3]> = (0..stations)
                    .flat_map(|j| model.displacements_at(&q, theta(j)))
                    .collect();
                let big = d.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
                for (c, name) in ["u", "v", "w"].iter().enumerate() {
                    let got = array(&format!("mode_{}_{name}", k + 1));
                    for (p, x) in d.iter().enumerate() {
                        assert!((got[p] - x[c] / big).abs() < 1e-12, "{name} at {p}");
                    }
                }
                // w = a(s) cos nθ + b(s) sin nθ at the middle node.
                let i = nx / 2;
                let (wa, wb) = (
                    d[i][2],
                    model.displacements_at(&q, PI / (2 * n) as f64)[i][2],
                );
                for j in 0..stations {
                    let (sn, cs) = (n as f64 * theta(j)).sin_cos();
                    assert!((d[j * cols + i][2] - (wa * cs + wb * sn)).abs() < 1e-9 * big);
                }
                if circ == CircumferentialModel::HarmonicStanding {
                    // u, w ∝ cos nθ.
                    assert!(wb.abs() <= 1e-12 * wa.abs(), "{wa} {wb}");
                }
            }
        }
    }

    fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }

    /// A quarter-wave strip is written as the half wave: the images of its nodes across
    /// θ = π/2n, with u and w of opposite sign and v equal, and mirrored quads.
    #[test]
    fn quarter_wave_strip_is_written_as_the_half_wave() {
        let steel = Material::isotropic(30.0e6, 0.3, 7.33e-4).unwrap();
        let (nx, ny, n) = (4, 4, 6);
        let model = Model::new(
            Geometry::Cylinder {
                length: 40.0,
                radius: 20.0,
            },
            Laminate::single(steel, 0.04).unwrap(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                nx: Some(nx),
                ny: Some(ny),
                n: Some(n),
                circumferential: CircumferentialModel::SymmetricStrip,
                ..Default::default()
            },
        )
        .unwrap();
        assert!(model.is_quarter_strip());
        let (modes, _) = model.modes(4, &EigenOptions::default()).unwrap();
        let f = ShapeField::new(&model, &modes, None);
        assert_eq!(f.points.len(), (nx + 1) * (ny + 1));
        assert_eq!(f.quads.len(), nx * ny);
        let array = |name: &str| &f.arrays.iter().find(|a| a.name == name).unwrap().data;
        let (u, v, w) = (array("mode_1_u"), array("mode_1_v"), array("mode_1_w"));
        let nodes = Nodes::of(&model);
        assert_eq!(nodes.coords.len(), f.points.len());
        let half = PI / n as f64;
        for (k, &p) in nodes.mirror.iter().enumerate() {
            let q = model.mesh().node_count() + k;
            assert_eq!((u[q], v[q], w[q]), (-u[p], v[p], -w[p]));
            let (a1, a2) = nodes.coords[q];
            assert!(a2 > 0.5 * half && a2 <= half + 1e-12 && a1 == nodes.coords[p].0);
        }
        // Every quad is counter-clockwise in (α1, α2).
        for q in &f.quads {
            let c: Vec<(f64, f64)> = q.iter().map(|&i| nodes.coords[i]).collect();
            let area: f64 = (0..4)
                .map(|i| {
                    let (a, b) = (c[i], c[(i + 1) % 4]);
                    a.0 * b.1 - b.0 * a.1
                })
                .sum();
            assert!(area > 0.0, "{q:?}");
        }
    }
}
