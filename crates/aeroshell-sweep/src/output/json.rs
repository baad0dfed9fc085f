//! `results.json`: `{ "case": …, "points": […], "critical": […] }`, pretty-printed.

use crate::results::RunOutput;

/// The JSON text of a run.
pub fn to_json(out: &RunOutput) -> std::io::Result<String> {
    let mut s = serde_json::to_string_pretty(out)
        .map_err(|e| std::io::Error::other(format!("cannot write results as JSON: {e}")))?;
    s.push('\n');
    Ok(s)
}
