//! `results.csv`: one row per point, the index and swept values first, then the scalar
//! results (of the prestress resultants their least and largest values, `n11_min` …);
//! lists are joined with `;`, missing values are empty.

use crate::record::PointRecord;
use crate::results::RunOutput;

/// Result columns after the swept keys.
const COLUMNS: [&str; 42] = [
    "status",
    "beta_cr",
    "omega_cr_rad_s",
    "beta_star_cr",
    "lambda_cr",
    "omega_star_cr",
    "coalescing_modes",
    "structural_damping_g",
    "beta_g",
    "beta_star_g",
    "lambda_g",
    "omega_g_rad_s",
    "undamped_beta_cr",
    "peak_g_of_humps",
    "warnings",
    "damped_beta",
    "damped_omega",
    "damped_mu",
    "damped_beta_eq16",
    "divergence_beta",
    "divergence_lambda",
    "divergence_mode",
    "modes_used",
    "mode_count_converged",
    "mesh_converged",
    "circumferential_purity",
    "beta_max",
    "beta_searched",
    "circumferential_model",
    "boundary",
    "mesh_nx",
    "mesh_ny",
    "buckling_factor",
    "delta_t_cr",
    "n11_min",
    "n11_max",
    "n22_min",
    "n22_max",
    "n12_min",
    "n12_max",
    "frequencies_rad_s",
    "frequency_star",
];

/// A field, quoted when it holds a comma, quote or line break (RFC 4180).
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn opt<T: ToString>(v: Option<T>) -> String {
    v.map_or(String::new(), |x| x.to_string())
}

fn list<T: ToString>(v: Option<&[T]>) -> String {
    v.map_or(String::new(), |l| {
        l.iter().map(T::to_string).collect::<Vec<_>>().join(";")
    })
}

fn row(p: &PointRecord) -> Vec<String> {
    let d = p.damped.as_ref();
    let mut r = vec![p.index.to_string()];
    r.extend(p.params.0.iter().map(|v| v.display()));
    r.extend([
        p.status.clone(),
        opt(p.beta_cr),
        opt(p.omega_cr_rad_s),
        opt(p.beta_star_cr),
        opt(p.lambda_cr),
        opt(p.omega_star_cr),
        list(p.coalescing_modes.as_ref().map(|m| &m[..])),
        opt(p.structural_damping_g),
        opt(p.beta_g),
        opt(p.beta_star_g),
        opt(p.lambda_g),
        opt(p.omega_g_rad_s),
        opt(p.undamped_beta_cr),
        opt(p
            .humps
            .as_ref()
            .and_then(|h| h.iter().filter_map(|c| c.peak_g).reduce(f64::max))),
        p.warnings.join("; "),
        opt(d.and_then(|d| d.beta)),
        opt(d.and_then(|d| d.omega)),
        opt(d.and_then(|d| d.mu)),
        opt(d.and_then(|d| d.beta_eq16)),
        opt(p.divergence.as_ref().map(|v| v.beta)),
        opt(p.divergence.as_ref().map(|v| v.lambda)),
        opt(p.divergence.as_ref().map(|v| v.mode)),
        opt(p.modes_used),
        opt(p.mode_count_converged),
        opt(p.mesh_converged),
        opt(p.circumferential_purity),
        opt(p.beta_max),
        opt(p.beta_searched),
        p.circumferential_model.clone().unwrap_or_default(),
        p.boundary.joined(),
        p.mesh_nx.to_string(),
        p.mesh_ny.to_string(),
        opt(p.buckling_factor),
        opt(p.delta_t_cr),
    ]);
    let ranges = p
        .prestress_resultants
        .as_ref()
        .map(|r| [r.n11, r.n22, r.n12]);
    for c in 0..3 {
        for end in 0..2 {
            r.push(opt(ranges.map(|x| x[c][end])));
        }
    }
    r.extend([
        list(p.frequencies_rad_s.as_deref()),
        list(p.frequency_star.as_deref()),
    ]);
    r
}

/// The CSV text of a run (header line, then one line per point).
pub fn to_csv(out: &RunOutput) -> String {
    let mut head = vec!["index".to_string()];
    head.extend(out.sweep_keys.iter().cloned());
    head.extend(COLUMNS.iter().map(|c| c.to_string()));
    let mut s = String::new();
    for r in std::iter::once(head).chain(out.points.iter().map(row)) {
        let cells: Vec<String> = r.iter().map(|c| field(c)).collect();
        s += &cells.join(",");
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_are_quoted_when_needed() {
        assert_eq!(field("ok"), "ok");
        assert_eq!(field("a, b"), "\"a, b\"");
        assert_eq!(field("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(list(Some(&[1, 2][..])), "1;2");
        assert_eq!(list::<f64>(None), "");
        assert_eq!(opt::<f64>(None), "");
    }
}
