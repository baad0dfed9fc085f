//! `sweep.minimize`: per combination of the other swept values, the value of the last
//! swept key (e.g. n) that minimises each listed quantity (the seed's Figs. 8–12a).

use crate::case::{Point, minimize_groups};
use crate::record::{Param, Params, PointRecord};
use serde::Serialize;

/// For one combination of the other swept values, the value of the last swept key
/// (`over`) that minimises `quantity`, and the point there (null: no point has it).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalRecord {
    /// The other swept values of the group.
    #[serde(flatten)]
    pub params: Params,
    /// The minimised quantity.
    pub quantity: String,
    /// The key minimised over (the last swept key).
    pub over: String,
    /// Its minimising value.
    pub value: Option<Param>,
    /// The point there.
    pub index: Option<usize>,
    /// The minimum.
    pub minimum: Option<f64>,
    /// Whether the minimising point converged: false when its mode-count loop or its
    /// mesh check did not ([`PointRecord::is_converged`]); null without a minimum.
    pub converged: Option<bool>,
    /// The minimising value among the converged points of the group only (the same as
    /// `value` when the minimum converged): an unconverged weak coalescence can sit
    /// below every converged one (seed Fig. 10 at θ = 60°: n = 2, β 63.1 psi (β* 146)
    /// after its loop climbed to 64 modes, its mesh history 280, 160, 138, 63; the least
    /// converged n = 6 at β 95.3 (β* 221)).
    pub converged_value: Option<Param>,
    /// The point there.
    pub converged_index: Option<usize>,
    /// Its value of the quantity.
    pub converged_minimum: Option<f64>,
    /// The points of the group, in sweep order.
    pub points: Vec<usize>,
}

/// The critical records of `quantities` over `over`, group by group (quantities within).
/// Ties go to the first point in sweep order; points without the quantity are skipped.
pub fn critical(
    points: &[Point],
    records: &[PointRecord],
    over: &str,
    quantities: &[String],
) -> Vec<CriticalRecord> {
    let mut out = Vec::new();
    for group in minimize_groups(points, over) {
        let first = &records[group[0]];
        let others = Params(
            first
                .params
                .0
                .iter()
                .filter(|p| p.key != over)
                .cloned()
                .collect(),
        );
        let over_param = |i: usize| -> Option<Param> {
            records[i].params.0.iter().find(|p| p.key == over).cloned()
        };
        let least = |q: &str, only_converged: bool| {
            group
                .iter()
                .filter(|&&i| !only_converged || records[i].is_converged())
                .filter_map(|&i| records[i].quantity(q).map(|v| (i, v)))
                .fold(None, |b: Option<(usize, f64)>, (i, v)| match b {
                    Some((_, bv)) if bv <= v => b,
                    _ => Some((i, v)),
                })
        };
        for q in quantities {
            let best = least(q, false);
            let conv = least(q, true);
            out.push(CriticalRecord {
                params: others.clone(),
                quantity: q.clone(),
                over: over.to_string(),
                value: best.and_then(|(i, _)| over_param(i)),
                index: best.map(|(i, _)| i),
                minimum: best.map(|(_, v)| v),
                converged: best.map(|(i, _)| records[i].is_converged()),
                converged_value: conv.and_then(|(i, _)| over_param(i)),
                converged_index: conv.map(|(i, _)| i),
                converged_minimum: conv.map(|(_, v)| v),
                points: group.clone(),
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::Case;
    use crate::case::plan;
    use crate::case::testing::CONE;
    use crate::record::tests::blank;

    #[test]
    fn argmin_per_group_first_on_ties_skipping_missing() {
        let points = plan(&Case::from_toml_str(CONE).unwrap()).unwrap();
        let records: Vec<PointRecord> = points
            .iter()
            .map(|p| {
                let params: Vec<(&str, f64)> =
                    p.params.iter().map(|(k, v)| (k.as_str(), *v)).collect();
                let mut r = blank(p.index, &params);
                // n = 9..12 at positions 0..3 of each group.
                r.beta_cr = match p.index % 4 {
                    0 => None,
                    1 => Some(5.0),
                    2 => Some(3.0),
                    _ => Some(3.0),
                };
                r
            })
            .collect();
        let q = vec!["beta_cr".to_string(), "frequency_1".to_string()];
        let c = critical(&points, &records, "n", &q);
        assert_eq!(c.len(), 6 * 2);
        assert_eq!((c[0].quantity.as_str(), c[0].index), ("beta_cr", Some(2)));
        assert_eq!(c[0].value.as_ref().map(|p| p.value), Some(11.0));
        assert_eq!(c[0].minimum, Some(3.0));
        assert_eq!(c[0].points, [0, 1, 2, 3]);
        assert_eq!(
            c[0].params.label(),
            "theta_deg=0 geometry.semi_vertex_deg=5"
        );
        assert_eq!(
            (c[1].quantity.as_str(), c[1].index),
            ("frequency_1", Some(0))
        );
        assert_eq!(c[11].index, Some(20));
        let mut none = records.clone();
        none.iter_mut().for_each(|r| r.beta_cr = None);
        let c = critical(&points, &none, "n", &q[..1]);
        assert_eq!(
            (c[0].index, c[0].value.clone(), c[0].minimum),
            (None, None, None)
        );
        assert_eq!((c[0].converged, c[0].converged_index), (None, None));
    }

    /// An unconverged minimum is reported as such, with the least converged point of the
    /// group beside it; a converged minimum is its own converged minimum.
    #[test]
    fn the_least_converged_point_is_reported_beside_an_unconverged_minimum() {
        let points = plan(&Case::from_toml_str(CONE).unwrap()).unwrap();
        let records: Vec<PointRecord> = points
            .iter()
            .map(|p| {
                let params: Vec<(&str, f64)> =
                    p.params.iter().map(|(k, v)| (k.as_str(), *v)).collect();
                let mut r = blank(p.index, &params);
                // n = 9..12: 4, 2 (mesh unconverged), 3 (mode count unconverged), 5.
                r.beta_cr = Some([4.0, 2.0, 3.0, 5.0][p.index % 4]);
                r.mesh_converged = (p.index % 4 == 1).then_some(false);
                r.mode_count_converged = Some(p.index % 4 != 2);
                r
            })
            .collect();
        let c = critical(&points, &records, "n", &["beta_cr".to_string()]);
        assert_eq!(
            (c[0].index, c[0].minimum, c[0].converged),
            (Some(1), Some(2.0), Some(false))
        );
        assert_eq!(
            (c[0].converged_index, c[0].converged_minimum),
            (Some(0), Some(4.0))
        );
        assert_eq!(c[0].converged_value.as_ref().map(|p| p.value), Some(9.0));
        let mut ok = records.clone();
        ok.iter_mut().for_each(|r| {
            r.mesh_converged = None;
            r.mode_count_converged = Some(true);
        });
        let c = critical(&points, &ok, "n", &["beta_cr".to_string()]);
        assert_eq!((c[0].index, c[0].converged), (Some(1), Some(true)));
        assert_eq!(
            (c[0].converged_index, c[0].converged_minimum),
            (Some(1), Some(2.0))
        );
    }
}
