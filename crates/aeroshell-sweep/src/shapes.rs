//! Mode shapes on the real 3-D surface, for VTK output: the lowest natural modes and the
//! flutter mode as nodal fields of the mesh, positioned by `Surface::position`.
//!
//! Displacements are surface components (u along α1, v along α2, w along the outward
//! normal); `*_displacement` arrays are the Cartesian vector u t1 + v t2 + w n with
//! t1, t2 the unit tangents ∂r/∂αi and n = t1 × t2, for warping in a viewer.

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

/// A quad mesh of the surface with nodal fields.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ShapeField {
    /// Cartesian node positions (distinct mesh nodes).
    pub points: Vec<[f64; 3]>,
    /// Quads, counter-clockwise in (α1, α2).
    pub quads: Vec<[usize; 4]>,
    /// Nodal arrays.
    pub arrays: Vec<FieldArray>,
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

impl ShapeField {
    /// The mesh of `model` with the lowest [`SHAPE_MODES`] of `modes` (each scaled to a
    /// largest |component| of 1) and, when given, the flutter mode's real and imaginary parts.
    pub fn new(model: &Model, modes: &Modes, flutter: Option<&FlutterMode>) -> Self {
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
        if !nodes.mirror.is_empty() {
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
        };
        for k in 0..modes.len().min(SHAPE_MODES) {
            let q: Vec<f64> = modes.vectors.col(k).iter().copied().collect();
            let mut d = nodes.values(model.nodal_displacements(&q));
            let big = d.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
            if big > 0.0 {
                d.iter_mut().flatten().for_each(|x| *x /= big);
            }
            out.push_fields(&format!("mode_{}", k + 1), &d, &frames);
        }
        if let Some(f) = flutter {
            let (re, im) = (
                nodes.values(model.nodal_displacements(&f.re)),
                nodes.values(model.nodal_displacements(&f.im)),
            );
            out.push_fields("flutter_re", &re, &frames);
            out.push_fields("flutter_im", &im, &frames);
        }
        out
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
        let half = std::f64::consts::PI / n as f64;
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
