//! Circumferential harmonic content of a displacement field on a shell of revolution.
//!
//! A strip of width π/n (or a cyclic strip 2π/n) also carries the harmonics 0, 2n,
//! 3n, … of its n waves. Projecting u, v, w on cos kθ and sin kθ along each parallel
//! tells which family a natural mode belongs to, so that the flutter basis for "n
//! waves" holds n-wave modes only (the 3n family would otherwise flutter first and be
//! reported as n).
//!
//! [`HarmonicTable`] tabulates the quadrature once per model (points, weights, shape
//! values, DOF indices, cos kθ and sin kθ); classifying each mode is then a pass of
//! multiply-adds over the table, or one pass per group of modes
//! ([`HarmonicTable::dominant_many`]).

use crate::assembly::DofMap;
use crate::element::{FIELD_U, FIELD_V, FIELD_W, NODE_DOFS, gauss_legendre, shape_jets};
use crate::mesh::Mesh;
use crate::surface::Surface;
use faer::MatRef;

/// Modes classified per pass over the table by [`HarmonicTable::dominant_many`]: with
/// their DOF values interleaved row-major, each table entry is read once per group and
/// feeds 4 independent multiply-adds (four lanes fill the FMA pipeline; eight spill
/// registers).
const LANES: usize = 4;

/// One quadrature point of a parallel: weight, field interpolation, harmonics.
#[derive(Debug, Clone)]
struct Point {
    /// w_η · h2/2 · A2: the θ-integration weight.
    weight: f64,
    /// The 16 Hermite terms: shape value and the DOF index of u, v and w (the DOF
    /// count where constrained).
    terms: [(f64, [usize; 3]); 16],
    /// cos kθ and sin kθ for each k.
    trig: Vec<(f64, f64)>,
}

/// One parallel (an α1 Gauss station) with its α1-integration weight.
#[derive(Debug, Clone)]
struct Parallel {
    dx: f64,
    points: Vec<Point>,
    /// ⟨cos kθ, cos kθ⟩ and ⟨sin kθ, sin kθ⟩ along it, per k.
    norms: Vec<(f64, f64)>,
}

/// The share of a field's norm carried by harmonic k, ∫ dα1 Σ_f ⟨f, g_k⟩²_θ / ⟨g_k, g_k⟩_θ
/// over ∫ dα1 Σ_f ⟨f, f⟩_θ (the θ products taken along each parallel), tabulated for a
/// mesh and a set of k ([`crate::Model::harmonic_table`]). On a symmetric strip u and w
/// are even in θ and v is odd, so g_k = cos kθ for u, w and sin kθ for v (the two are not
/// orthogonal over a half wave); on a periodic strip both are used for every field.
#[derive(Debug, Clone)]
pub struct HarmonicTable {
    ks: Vec<usize>,
    periodic: bool,
    /// The DOF count (the index of a constrained term).
    dofs: usize,
    parallels: Vec<Parallel>,
}

impl HarmonicTable {
    /// Tabulates the parallels of `mesh` on `surface`, its DOFs numbered by `dofs`, for
    /// the harmonics `ks`.
    pub(crate) fn new(surface: &dyn Surface, mesh: &Mesh, dofs: &DofMap, ks: &[usize]) -> Self {
        let rule = gauss_legendre(4);
        let (nx, ny) = (mesh.nx(), mesh.ny());
        let mut parallels = Vec::with_capacity(nx * rule.len());
        for ex in 0..nx {
            for &(xi, wx) in &rule {
                let mut par = Parallel {
                    dx: 0.0,
                    points: Vec::with_capacity(ny * rule.len()),
                    norms: vec![(0.0, 0.0); ks.len()],
                };
                for ey in 0..ny {
                    let e = ey * nx + ex;
                    let rect = mesh.element_rect(e);
                    let (h1, h2) = rect.size();
                    par.dx = 0.5 * h1 * wx;
                    let g = dofs.element(&mesh.element_nodes(e));
                    for &(eta, wy) in &rule {
                        let (a1, th) = rect.point(xi, eta);
                        let weight = wy * 0.5 * h2 * surface.metric(a1, th).a2;
                        let jets = shape_jets(xi, eta, h1, h2);
                        let terms = std::array::from_fn(|t| {
                            let (node, k) = (t / 4, t % 4);
                            let dof = |field: usize| {
                                g[node * NODE_DOFS + field + k].unwrap_or(dofs.len())
                            };
                            (jets[t].f, [FIELD_U, FIELD_V, FIELD_W].map(dof))
                        });
                        let trig: Vec<(f64, f64)> = ks
                            .iter()
                            .map(|&k| {
                                let (s, c) = (k as f64 * th).sin_cos();
                                (c, s)
                            })
                            .collect();
                        for (nk, &(c, s)) in par.norms.iter_mut().zip(&trig) {
                            nk.0 += weight * c * c;
                            nk.1 += weight * s * s;
                        }
                        par.points.push(Point {
                            weight,
                            terms,
                            trig,
                        });
                    }
                }
                parallels.push(par);
            }
        }
        Self {
            ks: ks.to_vec(),
            periodic: mesh.periodic,
            dofs: dofs.len(),
            parallels,
        }
    }

    /// Share of the field `q`'s norm carried by each tabulated harmonic.
    pub fn content(&self, q: &[f64]) -> Vec<f64> {
        let col = MatRef::from_column_major_slice(q, q.len(), 1);
        self.content_many(col).pop().unwrap_or_default()
    }

    /// The tabulated harmonic carrying the largest share of `q`.
    pub fn dominant(&self, q: &[f64]) -> usize {
        self.largest(&self.content(q))
    }

    /// [`HarmonicTable::content`] of each column of `q` (DOF vectors of the model), a
    /// few columns per pass over the table; each column's operations and their order
    /// do not depend on the others, so the result is the same bit for bit whatever
    /// the grouping.
    pub(crate) fn content_many(&self, q: MatRef<'_, f64>) -> Vec<Vec<f64>> {
        let n = self.dofs;
        let mut out = Vec::with_capacity(q.ncols());
        // A zero row for the constrained terms.
        let mut qi = vec![0.0; (n + 1) * LANES];
        let mut c0 = 0;
        while c0 < q.ncols() {
            let g = LANES.min(q.ncols() - c0);
            qi.iter_mut().for_each(|t| *t = 0.0);
            for l in 0..g {
                for (r, &t) in q.col(c0 + l).iter().take(n).enumerate() {
                    qi[r * LANES + l] = t;
                }
            }
            let (energy, total) = self.content_lanes(&qi);
            out.extend((0..g).map(|l| {
                energy
                    .iter()
                    .map(|e| if total[l] > 0.0 { e[l] / total[l] } else { 0.0 })
                    .collect()
            }));
            c0 += g;
        }
        out
    }

    /// [`HarmonicTable::dominant`] of each column of `q` (see
    /// [`HarmonicTable::content_many`]).
    #[cfg(test)]
    pub(crate) fn dominant_many(&self, q: MatRef<'_, f64>) -> Vec<usize> {
        self.content_many(q)
            .iter()
            .map(|c| self.largest(c))
            .collect()
    }

    /// For each column of `q`: its dominant harmonic ([`HarmonicTable::dominant`]) and
    /// the share of harmonic `k` (0 when `k` is not tabulated). On a strip that is exact
    /// for its wall a natural mode of an axisymmetric shell is one harmonic, so the share
    /// of n of an n-wave mode below 1 is the θ-discretisation's aliasing (see
    /// [`crate::flutter::FlutterInfo::circumferential_purity`]).
    pub(crate) fn dominant_and_share_many(
        &self,
        q: MatRef<'_, f64>,
        k: usize,
    ) -> Vec<(usize, f64)> {
        let at = self.ks.iter().position(|&x| x == k);
        self.content_many(q)
            .iter()
            .map(|c| (self.largest(c), at.map_or(0.0, |j| c[j])))
            .collect()
    }

    /// The harmonic of the largest share (the last of equal ones).
    fn largest(&self, c: &[f64]) -> usize {
        let best = (0..self.ks.len())
            .max_by(|&a, &b| c[a].total_cmp(&c[b]))
            .unwrap_or(0);
        self.ks[best]
    }

    /// The energies per k and the totals of the [`LANES`] fields interleaved in `qi`
    /// (DOF-major): per parallel, the field values at its points, the line integral of
    /// |f|² and the (cos kθ, sin kθ) projections (those a symmetric strip does not use
    /// are not formed), with a lane index inside every loop.
    fn content_lanes(&self, qi: &[f64]) -> (Vec<[f64; LANES]>, [f64; LANES]) {
        const L: usize = LANES;
        let nk = self.ks.len();
        let mut energy = vec![[0.0; L]; nk];
        let mut total = [0.0; L];
        let mut proj = vec![[[0.0f64; L]; 6]; nk];
        for par in &self.parallels {
            proj.iter_mut().for_each(|p| *p = [[0.0; L]; 6]);
            let mut line = [0.0; L];
            for p in &par.points {
                // `Sum` for f64 starts from −0.0. A constrained term adds s·0 = ±0, which
                // leaves every sum as it was (up to the sign of a zero, which no later
                // product or sum sees).
                let mut f = [[-0.0f64; L]; 3];
                for &(s, i) in &p.terms {
                    for (fl, &i) in f.iter_mut().zip(&i) {
                        let qr = &qi[i * L..i * L + L];
                        for l in 0..L {
                            fl[l] += s * qr[l];
                        }
                    }
                }
                for l in 0..L {
                    line[l] +=
                        p.weight * (f[0][l] * f[0][l] + f[1][l] * f[1][l] + f[2][l] * f[2][l]);
                }
                let wf = f.map(|fl| fl.map(|x| p.weight * x));
                for (pj, &(c, s)) in proj.iter_mut().zip(&p.trig) {
                    if self.periodic {
                        for fi in 0..3 {
                            for l in 0..L {
                                pj[fi][l] += wf[fi][l] * c;
                                pj[3 + fi][l] += wf[fi][l] * s;
                            }
                        }
                    } else {
                        for l in 0..L {
                            pj[0][l] += wf[0][l] * c;
                            pj[4][l] += wf[1][l] * s;
                            pj[2][l] += wf[2][l] * c;
                        }
                    }
                }
            }
            for l in 0..L {
                total[l] += par.dx * line[l];
            }
            for ((e, pj), &(nc, ns)) in energy.iter_mut().zip(&proj).zip(&par.norms) {
                for fi in 0..3 {
                    let (use_cos, use_sin) = if self.periodic {
                        (true, true)
                    } else {
                        (fi != 1, fi == 1)
                    };
                    for l in 0..L {
                        if use_cos && nc > 1e-300 {
                            e[l] += par.dx * pj[fi][l] * pj[fi][l] / nc;
                        }
                        if use_sin && ns > 1e-300 {
                            e[l] += par.dx * pj[3 + fi][l] * pj[3 + fi][l] / ns;
                        }
                    }
                }
            }
        }
        (energy, total)
    }
}

/// The multiples of n that a half-wave or cyclic strip carries and
/// [`crate::Model::dominant_harmonic`] weighs: 0, n, 2n, … 6n.
pub fn candidate_harmonics(n: usize) -> Vec<usize> {
    (0..=6).map(|j| j * n).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eigen::EigenOptions;
    use crate::laminate::{Laminate, Material};
    use crate::mesh::{Boundary, EdgeCondition};
    use crate::model::{CircumferentialModel, Geometry, Model, ModelOptions};

    /// The grouped classification of the lowest 60 modes (not a multiple of the group)
    /// of a symmetric and a cyclic angle-ply strip is the one column at a time, bit for
    /// bit: the lanes of a group do not leak into each other.
    #[test]
    fn grouped_content_is_per_mode_content() {
        let mat = Material::new(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3).unwrap();
        let lam = Laminate::from_layup(mat, "[0/±θ/90]s", 0.04, &[("θ", 40.0)]).unwrap();
        for circumferential in [
            CircumferentialModel::SymmetricStrip,
            CircumferentialModel::CyclicStrip,
        ] {
            let n = 12;
            let opts = ModelOptions {
                n: Some(n),
                circumferential,
                ..Default::default()
            };
            let geometry = Geometry::Cylinder {
                length: 40.0,
                radius: 20.0,
            };
            let boundary = Boundary::all(EdgeCondition::SimplySupported);
            let model = Model::new(geometry, lam.clone(), boundary, opts).unwrap();
            let (modes, _) = model.modes(60, &EigenOptions::default()).unwrap();
            let table = model.harmonic_table(&candidate_harmonics(n));
            let many = table.content_many(modes.vectors.as_ref());
            let dominant = table.dominant_many(modes.vectors.as_ref());
            assert_eq!(many.len(), modes.len());
            let mut families = std::collections::BTreeSet::new();
            for (i, (c, &d)) in many.iter().zip(&dominant).enumerate() {
                let q: Vec<f64> = modes.vectors.col(i).iter().copied().collect();
                let one = table.content(&q);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(c), bits(&one), "{circumferential:?} mode {i}");
                assert_eq!(d, table.dominant(&q), "{circumferential:?} mode {i}");
                families.insert(d);
            }
            // The modes span several families, so the decisions are not trivial.
            assert!(families.len() >= 2, "{circumferential:?}: {families:?}");
        }
    }
}
