//! The membrane resultants of a prestress at the element Gauss points, the data the
//! geometric stiffness is built from and the results report.

use super::Prestress;
use crate::element::gauss_legendre;
use crate::laminate::ThermalResultants;

/// (N11, N22, N12) at the Gauss points of every element, element by element: on a
/// surface mesh the `order` × `order` points of [`crate::element::element_matrices`]
/// (point i1 · order + i2, i1 along α1), on a ring the `order` points along s.
#[derive(Debug, Clone, PartialEq)]
pub struct Resultants {
    /// Gauss points per direction.
    pub order: usize,
    /// Points per element: order² on a surface mesh, order on a ring.
    pub per_element: usize,
    /// The resultants, `per_element` consecutive entries per element.
    pub values: Vec<[f64; 3]>,
}

impl Resultants {
    /// Elements covered.
    pub(crate) fn element_count(&self) -> usize {
        self.values.len() / self.per_element.max(1)
    }

    /// (N11, N22, N12) at Gauss point `point` of element `element`.
    pub fn at(&self, element: usize, point: usize) -> [f64; 3] {
        self.values[element * self.per_element + point]
    }

    /// The Gauss-weighted mean of each element (its parameter-area average; the cell
    /// value of a plot).
    pub fn element_means(&self) -> Vec<[f64; 3]> {
        let rule = gauss_legendre(self.order);
        let weight = |p: usize| {
            if self.per_element == self.order {
                rule[p].1 / 2.0
            } else {
                rule[p / self.order].1 * rule[p % self.order].1 / 4.0
            }
        };
        (0..self.element_count())
            .map(|e| {
                let mut m = [0.0; 3];
                for p in 0..self.per_element {
                    let v = self.at(e, p);
                    for c in 0..3 {
                        m[c] += weight(p) * v[c];
                    }
                }
                m
            })
            .collect()
    }

    /// The least and largest value of each component over all points.
    pub fn range(&self) -> [[f64; 2]; 3] {
        let mut r = [[f64::INFINITY, f64::NEG_INFINITY]; 3];
        for v in &self.values {
            for c in 0..3 {
                r[c][0] = r[c][0].min(v[c]);
                r[c][1] = r[c][1].max(v[c]);
            }
        }
        r
    }
}

/// A prestress applied to a model: the loads, the membrane resultants they give, the
/// thermal resultants of the laminate, and what the linear model leaves out.
#[derive(Debug, Clone, PartialEq)]
pub struct PrestressField {
    /// The loads as given.
    pub load: Prestress,
    /// N11, N22, N12 at the Gauss points.
    pub resultants: Resultants,
    /// N_T, M_T of the temperature change.
    pub thermal: ThermalResultants,
    /// Where the linear prestress is only an estimate or a load went into a support.
    pub warnings: Vec<String>,
}
