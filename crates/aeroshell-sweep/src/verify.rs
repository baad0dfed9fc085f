//! `--check`: the results against the case's `[expected]` table.
//!
//! - One point: every expected quantity and `coalescing_modes` at that point.
//! - A `minimize` sweep: per group, a minimised quantity against its minimum, other
//!   quantities and `coalescing_modes` at the point minimising the first listed quantity,
//!   and `n_min` against that point's value of the last swept key.
//! - Any other sweep: every point.
//!
//! A value passes when |got − expected| ≤ rel_tol · |expected|.

use crate::case::ExpectedSpec;
use crate::record::PointRecord;
use crate::results::RunOutput;

/// One comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckLine {
    /// Passed.
    pub pass: bool,
    /// `point 3 (n=17): beta_star_cr = 512.3, expected 512.6 (rel. error 0.06% <= 1%)`.
    pub message: String,
}

fn line(pass: bool, message: String) -> CheckLine {
    CheckLine { pass, message }
}

/// A scalar comparison.
fn compare(what: &str, name: &str, got: Option<f64>, want: f64, tol: f64) -> CheckLine {
    match got {
        None => line(
            false,
            format!("{what}: {name} has no value, expected {want}"),
        ),
        Some(g) => {
            let err = (g - want).abs() / want.abs().max(f64::MIN_POSITIVE);
            let pass = (g - want).abs() <= tol * want.abs();
            let op = if pass { "<=" } else { ">" };
            line(
                pass,
                format!(
                    "{what}: {name} = {g}, expected {want} (rel. error {:.3}% {op} {}%)",
                    100.0 * err,
                    100.0 * tol
                ),
            )
        }
    }
}

fn modes(what: &str, r: &PointRecord, want: [u32; 2]) -> CheckLine {
    let mut w = [want[0] as usize, want[1] as usize];
    w.sort_unstable();
    match r.coalescing_modes {
        None => line(
            false,
            format!("{what}: coalescing_modes has no value, expected {w:?}"),
        ),
        Some(g) => line(
            g == w,
            format!("{what}: coalescing_modes = {g:?}, expected {w:?}"),
        ),
    }
}

fn point_name(r: &PointRecord) -> String {
    match r.params.0.is_empty() {
        true => format!("point {}", r.index),
        false => format!("point {} ({})", r.index, r.params.label()),
    }
}

/// Quantities and modes at one point.
fn at_point(e: &ExpectedSpec, r: &PointRecord, skip: &[String], out: &mut Vec<CheckLine>) {
    let what = point_name(r);
    for (name, &want) in &e.values {
        if !skip.contains(name) {
            out.push(compare(&what, name, r.quantity(name), want, e.rel_tol));
        }
    }
    if let Some(m) = e.coalescing_modes {
        out.push(modes(&what, r, m));
    }
}

/// Every check the case's `[expected]` asks for (one failing line when it has none).
pub fn check(out: &RunOutput, expected: Option<&ExpectedSpec>) -> Vec<CheckLine> {
    let Some(e) = expected else {
        return vec![line(false, "the case has no [expected] table".into())];
    };
    let mut lines = Vec::new();
    if out.critical.is_empty() {
        if e.n_min.is_some() {
            lines.push(line(false, "n_min needs a sweep with minimize".to_string()));
        }
        for r in &out.points {
            at_point(e, r, &[], &mut lines);
        }
        return lines;
    }
    let first_q = &out.critical[0].quantity;
    let minimised: Vec<String> = out.critical.iter().map(|c| c.quantity.clone()).collect();
    for c in &out.critical {
        let group = match c.params.0.is_empty() {
            true => String::from("minimum"),
            false => format!("minimum at {}", c.params.label()),
        };
        if let Some(&want) = e.values.get(&c.quantity) {
            lines.push(compare(&group, &c.quantity, c.minimum, want, e.rel_tol));
        }
        if &c.quantity != first_q {
            continue;
        }
        if let Some(n) = e.n_min {
            let got = c.value.as_ref().map(|p| p.value);
            lines.push(line(
                got == Some(f64::from(n)),
                format!(
                    "{group}: {} of the minimum of {} = {}, expected n_min = {n}",
                    c.over,
                    c.quantity,
                    got.map_or("none".into(), |v| v.to_string())
                ),
            ));
        }
        match c.index {
            Some(i) => at_point(e, &out.points[i], &minimised, &mut lines),
            None => lines.push(line(false, format!("{group}: no point has {first_q}"))),
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::critical::CriticalRecord;
    use crate::record::tests::blank;
    use crate::record::{Param, Params};
    use std::collections::BTreeMap;

    fn output(points: Vec<PointRecord>, critical: Vec<CriticalRecord>) -> RunOutput {
        RunOutput {
            case_json: serde_json::Value::Null,
            points,
            critical,
            sweep_keys: vec!["n".into()],
            details: Vec::new(),
        }
    }

    fn expected(values: &[(&str, f64)]) -> ExpectedSpec {
        ExpectedSpec {
            rel_tol: 0.05,
            values: values
                .iter()
                .map(|&(k, v)| (k.to_string(), v))
                .collect::<BTreeMap<_, _>>(),
            n_min: None,
            coalescing_modes: Some([2, 1]),
        }
    }

    #[test]
    fn single_point_values_and_modes() {
        let mut r = blank(0, &[]);
        r.beta_star_cr = Some(100.0);
        r.coalescing_modes = Some([1, 2]);
        let out = output(vec![r], Vec::new());
        let lines = check(&out, Some(&expected(&[("beta_star_cr", 103.0)])));
        assert_eq!(lines.len(), 2);
        assert!(lines.iter().all(|l| l.pass), "{lines:?}");
        let lines = check(
            &out,
            Some(&expected(&[("beta_star_cr", 110.0), ("lambda_cr", 1.0)])),
        );
        let fails: Vec<&str> = lines
            .iter()
            .filter(|l| !l.pass)
            .map(|l| l.message.as_str())
            .collect();
        assert_eq!(fails.len(), 2, "{fails:?}");
        assert!(fails[0].contains("beta_star_cr = 100") && fails[1].contains("no value"));
        assert!(!check(&out, None)[0].pass);
    }

    #[test]
    fn minimize_checks_the_minimum_and_n_min() {
        let mut points: Vec<PointRecord> = [9.0, 10.0]
            .iter()
            .enumerate()
            .map(|(i, &n)| blank(i, &[("n", n)]))
            .collect();
        points[1].beta_cr = Some(7.0);
        points[1].coalescing_modes = Some([1, 2]);
        let n10 = Param {
            key: "n".into(),
            value: 10.0,
            integer: true,
        };
        let c = CriticalRecord {
            params: Params::default(),
            quantity: "beta_cr".into(),
            over: "n".into(),
            value: Some(n10.clone()),
            index: Some(1),
            minimum: Some(7.0),
            converged: Some(true),
            converged_value: Some(n10),
            converged_index: Some(1),
            converged_minimum: Some(7.0),
            points: vec![0, 1],
        };
        let out = output(points, vec![c]);
        let mut e = expected(&[("beta_cr", 7.1)]);
        e.n_min = Some(10);
        let lines = check(&out, Some(&e));
        assert_eq!(lines.len(), 3, "{lines:?}");
        assert!(lines.iter().all(|l| l.pass), "{lines:?}");
        e.n_min = Some(9);
        assert_eq!(check(&out, Some(&e)).iter().filter(|l| !l.pass).count(), 1);
    }
}
