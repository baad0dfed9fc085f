//! The summary table printed by `sweep`: one line per point with its swept values,
//! β*_cr, β*_g, λ_cr, ω*_cr, the coalescing modes (starred when β_g did not converge in
//! the mode count, marked ~ when the mesh check did not converge, ! when the point has
//! warnings), λ of static divergence and the prestress's buckling factor where any point
//! has one, and the status; then the circumferential model of a shell's points and the
//! critical points.

use crate::results::RunOutput;
use std::fmt::Write;

fn num(v: Option<f64>) -> String {
    v.map_or("-".into(), |x| format!("{x:.4}"))
}

fn row(cells: &[String], widths: &[usize]) -> String {
    let mut s = String::new();
    for (c, w) in cells.iter().zip(widths) {
        let _ = write!(s, "{c:>w$}  ");
    }
    s.trim_end().to_string()
}

/// The table as text (one header line, one line per point, then one per critical record).
pub fn summary(out: &RunOutput) -> String {
    let mut head: Vec<String> = vec!["#".into()];
    head.extend(out.sweep_keys.iter().cloned());
    head.extend(["beta*", "beta*_g", "lambda", "omega*", "modes"].map(String::from));
    // Static divergence gets a column only where some point has one.
    let divergence = out.points.iter().any(|p| p.divergence.is_some());
    if divergence {
        head.push("div lambda".into());
    }
    // The buckling factor of a prestress likewise.
    let buckling = out.points.iter().any(|p| p.buckling_factor.is_some());
    if buckling {
        head.push("buckling".into());
    }
    head.push("status".into());
    let rows: Vec<Vec<String>> = out
        .points
        .iter()
        .map(|p| {
            let mut r = vec![p.index.to_string()];
            r.extend(p.params.0.iter().map(|v| v.display()));
            r.push(num(p.beta_star_cr));
            r.push(num(p.beta_star_g));
            r.push(num(p.lambda_cr));
            r.push(num(p.omega_star_cr));
            let star = if p.mode_count_converged == Some(false) {
                "*"
            } else {
                ""
            };
            let mesh = if p.mesh_converged == Some(false) {
                "~"
            } else {
                ""
            };
            let warn = if p.warnings.is_empty() { "" } else { "!" };
            let pair = p.coalescing_modes.map(|[i, j]| format!("{i}-{j}"));
            r.push(pair.unwrap_or_else(|| "-".into()) + star + mesh + warn);
            if divergence {
                r.push(num(p.divergence.as_ref().map(|d| d.lambda)));
            }
            if buckling {
                r.push(num(p.buckling_factor));
            }
            r.push(p.status.lines().next().unwrap_or_default().to_string());
            r
        })
        .collect();
    let mut widths: Vec<usize> = head.iter().map(|h| h.chars().count()).collect();
    for r in &rows {
        // The status column is last and left unpadded.
        for (w, c) in widths.iter_mut().zip(r).take(head.len() - 1) {
            *w = (*w).max(c.chars().count());
        }
    }
    let last = widths.len() - 1;
    widths[last] = 0;
    let mut s = row(&head, &widths) + "\n";
    for r in &rows {
        s += &(row(r, &widths) + "\n");
    }
    if out
        .points
        .iter()
        .any(|p| p.mode_count_converged == Some(false))
    {
        s += "* β_g not converged in the mode count (see mode_count_history)\n";
    }
    if out.points.iter().any(|p| p.mesh_converged == Some(false)) {
        s += "~ β_g not converged in the mesh (see mesh_history)\n";
    }
    if out.points.iter().any(|p| !p.warnings.is_empty()) {
        s += "! see the point's warnings (a hump near the structural damping g, a pair \
              complex from beta = 0+, or a note on the prestress)\n";
    }
    if divergence {
        s += "div lambda: static divergence (a real ω² through zero), reported beside β_cr \
              and before it where smaller\n";
    }
    // The model that gave the numbers (formulation.md): a case may solve `harmonic` as
    // `harmonic_pair` (flow at an angle on a mirror-symmetric wall).
    let mut models: Vec<&str> = Vec::new();
    for m in out
        .points
        .iter()
        .filter_map(|p| p.circumferential_model.as_deref())
    {
        if !models.contains(&m) {
            models.push(m);
        }
    }
    if !models.is_empty() {
        let _ = writeln!(s, "circumferential model: {}", models.join(", "));
    }
    for c in &out.critical {
        let at = if c.params.0.is_empty() {
            String::new()
        } else {
            format!(" at {}", c.params.label())
        };
        // An unconverged minimum is named so, with the least converged one beside it.
        let conv = match c.converged {
            Some(false) => format!(
                "; not converged, least converged: {} = {}, {}",
                c.over,
                c.converged_value
                    .as_ref()
                    .map_or("-".into(), |p| p.display()),
                num(c.converged_minimum)
            ),
            _ => String::new(),
        };
        let _ = writeln!(
            s,
            "min {}{at}: {} = {} (point {}, {} = {}{conv})",
            c.quantity,
            c.over,
            c.value.as_ref().map_or("-".into(), |p| p.display()),
            c.index.map_or("-".into(), |i| i.to_string()),
            c.quantity,
            num(c.minimum)
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::record::tests::blank;

    /// A shell's points name their circumferential model once each, in order; a plate's
    /// none.
    #[test]
    fn names_the_circumferential_models() {
        let out = |models: &[Option<&str>]| RunOutput {
            case_json: serde_json::Value::Null,
            points: models
                .iter()
                .enumerate()
                .map(|(i, m)| {
                    let mut r = blank(i, &[]);
                    r.circumferential_model = m.map(String::from);
                    r
                })
                .collect(),
            critical: Vec::new(),
            sweep_keys: Vec::new(),
            details: Vec::new(),
        };
        let text = summary(&out(&[
            Some("harmonic_pair"),
            Some("harmonic"),
            Some("harmonic_pair"),
        ]));
        assert!(
            text.contains("circumferential model: harmonic_pair, harmonic\n"),
            "{text}"
        );
        assert!(!summary(&out(&[None])).contains("circumferential model"));
    }
}

#[cfg(test)]
mod buckling_tests {
    use super::*;
    use crate::record::tests::blank;

    /// The buckling factor gets a column only where some point has one.
    #[test]
    fn buckling_column_only_with_a_prestress() {
        let out = |factor: Option<f64>| RunOutput {
            case_json: serde_json::Value::Null,
            points: vec![{
                let mut r = blank(0, &[]);
                r.buckling_factor = factor;
                r
            }],
            critical: Vec::new(),
            sweep_keys: Vec::new(),
            details: Vec::new(),
        };
        let with = summary(&out(Some(2.5)));
        let head = with.lines().next().unwrap();
        assert!(head.contains("buckling"), "{with}");
        assert!(with.lines().nth(1).unwrap().contains("2.5000"), "{with}");
        assert!(!summary(&out(None)).contains("buckling"));
    }
}
