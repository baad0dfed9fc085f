//! `results.partial.jsonl`: the points of a run finished so far, so that an interrupted
//! sweep can be resumed (`sweep CASE --resume`).
//!
//! Line 1 is a [`PartialHeader`] naming the case by a hash of its canonical JSON (the
//! `case` object of `results.json`); every further line is one finished point record in
//! the layout of `results.json`, except that non-integer numbers are written as strings
//! holding their shortest round-trip decimal form, so that they read back bit for bit.
//! Only records that read back equal are written: a record holding a non-finite number
//! (JSON has none) is left out and solved again on resume. The file is always rewritten
//! whole through a temporary file and a rename ([`super::write_atomic`]), so it is never
//! seen half written.

use crate::record::{
    BoundaryNames, CoalescenceRecord, DampedRecord, DivergenceRecord, LociRecord, MeshStepRecord,
    ModeCountRecord, Params, PointRecord, ResultantsRecord,
};
use serde::de::{self, Deserializer, Visitor};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::fmt;
use std::io;
use std::path::Path;

/// The file name, in the output directory.
pub const PARTIAL_FILE: &str = "results.partial.jsonl";

/// What the first line's `format` says.
const FORMAT: &str = "aeroshell-sweep partial results";

/// The first line: which case (and which program) the records belong to.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PartialHeader {
    /// Always `aeroshell-sweep partial results`.
    pub format: String,
    /// The version of aeroshell-sweep that wrote the records.
    pub version: String,
    /// [`case_hash`] of the case.
    pub case_hash: String,
    /// Points of the whole sweep.
    pub points: usize,
    /// Records that follow.
    #[serde(default)]
    pub done: usize,
    /// The run writes `coalescence_<index>.svg` of its points with details before it
    /// saves them.
    #[serde(default)]
    pub plots: bool,
    /// The same for `modes_<index>.vtu`.
    #[serde(default)]
    pub vtu: bool,
}

impl PartialHeader {
    /// The header of a run of the case `case_json` (as in `results.json`) with `points` points.
    pub fn new(case_json: &Value, points: usize) -> Self {
        Self {
            format: FORMAT.into(),
            version: env!("CARGO_PKG_VERSION").into(),
            case_hash: case_hash(case_json),
            points,
            done: 0,
            plots: false,
            vtu: false,
        }
    }

    /// Why records under `self` (read from a file) do not belong to a run with header
    /// `want`, if they do not.
    pub fn mismatch(&self, want: &PartialHeader) -> Option<String> {
        if self.format != FORMAT {
            return Some(format!(
                "it is not a partial results file (format \"{}\")",
                self.format
            ));
        }
        if self.version != want.version {
            return Some(format!(
                "it was written by aeroshell-sweep {}, this is {}",
                self.version, want.version
            ));
        }
        if self.case_hash != want.case_hash || self.points != want.points {
            return Some(format!(
                "it holds results of another case (case hash {}, {} points; this case: {}, {} points)",
                self.case_hash, self.points, want.case_hash, want.points
            ));
        }
        None
    }
}

/// `fnv1a64:<16 hex digits>`: the 64-bit FNV-1a hash of the compact JSON text of
/// `case_json` (keys sorted, so the text is canonical).
pub fn case_hash(case_json: &Value) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in case_json.to_string().bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("fnv1a64:{h:016x}")
}

/// `v` with every non-integer number replaced by its shortest round-trip decimal string.
fn exact_floats(v: &mut Value) {
    match v {
        Value::Number(n) if n.is_f64() => {
            if let Some(x) = n.as_f64() {
                *v = Value::String(format!("{x:?}"));
            }
        }
        Value::Array(a) => a.iter_mut().for_each(exact_floats),
        Value::Object(o) => o.values_mut().for_each(exact_floats),
        _ => {}
    }
}

/// The line of a record, or `None` when it would not read back equal (non-finite numbers).
pub fn record_line(r: &PointRecord) -> Option<String> {
    let mut v = serde_json::to_value(r).ok()?;
    exact_floats(&mut v);
    let line = v.to_string();
    let back = parse_record(&line, r.params.clone()).ok()?;
    (back == *r).then_some(line)
}

/// The record of a line; `params` are the point's swept values (they are not read back:
/// the plan of the case gives them exactly).
pub fn parse_record(line: &str, params: Params) -> Result<PointRecord, String> {
    let l: RecordLine = serde_json::from_str(line).map_err(|e| e.to_string())?;
    Ok(l.into_record(params))
}

/// The text of the whole file: the header (with `done` set) and the `lines` of [`record_line`].
pub fn partial_text<'a>(
    header: &PartialHeader,
    lines: impl Iterator<Item = &'a str>,
) -> io::Result<String> {
    let lines: Vec<&str> = lines.collect();
    let header = PartialHeader {
        done: lines.len(),
        ..header.clone()
    };
    let mut s = serde_json::to_string(&header).map_err(io::Error::other)?;
    s.push('\n');
    for l in lines {
        s.push_str(l);
        s.push('\n');
    }
    Ok(s)
}

/// Writes the file atomically.
pub fn write_partial<'a>(
    path: &Path,
    header: &PartialHeader,
    lines: impl Iterator<Item = &'a str>,
) -> io::Result<()> {
    super::write_atomic(path, partial_text(header, lines)?.as_bytes())
}

/// A partial results file as read: its header and its record lines (1-based line
/// numbers), or `None` when there is no such file.
pub type PartialFile = (PartialHeader, Vec<(usize, String)>);

/// Reads `path`; `Ok(None)` when it does not exist. Only the header is parsed.
pub fn read_partial(path: &Path) -> Result<Option<PartialFile>, String> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e.to_string()),
    };
    let mut lines = text.lines().enumerate();
    let first = lines.next().map_or("", |(_, l)| l);
    let header: PartialHeader = serde_json::from_str(first)
        .map_err(|e| format!("line 1 is not a partial results header: {e}"))?;
    let records = lines
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| (i + 1, l.to_string()))
        .collect();
    Ok(Some((header, records)))
}

/// A number written by [`exact_floats`] (a decimal string) or as a JSON number.
#[derive(Debug, Clone, Copy)]
struct Exact(f64);

impl<'de> Deserialize<'de> for Exact {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = Exact;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number or a decimal string")
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<Exact, E> {
                s.parse()
                    .map(Exact)
                    .map_err(|_| E::custom(format!("bad number \"{s}\"")))
            }
            fn visit_f64<E: de::Error>(self, x: f64) -> Result<Exact, E> {
                Ok(Exact(x))
            }
            fn visit_i64<E: de::Error>(self, x: i64) -> Result<Exact, E> {
                Ok(Exact(x as f64))
            }
            fn visit_u64<E: de::Error>(self, x: u64) -> Result<Exact, E> {
                Ok(Exact(x as f64))
            }
        }
        d.deserialize_any(V)
    }
}

fn opt(x: Option<Exact>) -> Option<f64> {
    x.map(|e| e.0)
}

fn list(x: Option<Vec<Exact>>) -> Option<Vec<f64>> {
    x.map(|v| v.into_iter().map(|e| e.0).collect())
}

#[derive(Deserialize)]
struct CoalescenceLine {
    modes: [usize; 2],
    beta_onset: Exact,
    beta_star_onset: Exact,
    beta_end: Option<Exact>,
    omega: Exact,
    peak_g: Option<Exact>,
    beta_peak: Exact,
}

impl From<CoalescenceLine> for CoalescenceRecord {
    fn from(c: CoalescenceLine) -> Self {
        Self {
            modes: c.modes,
            beta_onset: c.beta_onset.0,
            beta_star_onset: c.beta_star_onset.0,
            beta_end: opt(c.beta_end),
            omega: c.omega.0,
            peak_g: opt(c.peak_g),
            beta_peak: c.beta_peak.0,
        }
    }
}

#[derive(Deserialize)]
struct DampedLine {
    beta: Option<Exact>,
    beta_star: Option<Exact>,
    omega: Option<Exact>,
    mu: Option<Exact>,
    beta_eq16: Option<Exact>,
    beta_g: Option<Exact>,
}

#[derive(Deserialize)]
struct DivergenceLine {
    mode: usize,
    beta: Exact,
    beta_star: Exact,
    lambda: Exact,
}

#[derive(Deserialize)]
struct MeshStepLine {
    nx: usize,
    ny: usize,
    beta_g: Option<Exact>,
    beta_cr: Option<Exact>,
}

#[derive(Deserialize)]
struct ModeCountLine {
    modes: usize,
    beta_g: Option<Exact>,
    beta_cr: Option<Exact>,
}

#[derive(Deserialize)]
struct BoundaryLine {
    x0: String,
    x1: String,
    y0: String,
    y1: String,
}

/// A [`PointRecord`] as written; the swept values (flattened into the object) are ignored.
#[derive(Deserialize)]
struct RecordLine {
    index: usize,
    status: String,
    frequencies_rad_s: Option<Vec<Exact>>,
    frequency_star: Option<Vec<Exact>>,
    structural_damping_g: Option<Exact>,
    beta_cr: Option<Exact>,
    omega_cr_rad_s: Option<Exact>,
    coalescing_modes: Option<[usize; 2]>,
    beta_star_cr: Option<Exact>,
    lambda_cr: Option<Exact>,
    omega_star_cr: Option<Exact>,
    beta_g: Option<Exact>,
    beta_star_g: Option<Exact>,
    lambda_g: Option<Exact>,
    omega_g_rad_s: Option<Exact>,
    undamped_beta_cr: Option<Exact>,
    #[serde(default)]
    buckling_factor: Option<Exact>,
    #[serde(default)]
    delta_t_cr: Option<Exact>,
    #[serde(default)]
    prestress_resultants: Option<ResultantsLine>,
    humps: Option<Vec<CoalescenceLine>>,
    warnings: Vec<String>,
    coalescences: Option<Vec<CoalescenceLine>>,
    divergence: Option<DivergenceLine>,
    damped: Option<DampedLine>,
    modes_used: Option<usize>,
    mode_count_converged: Option<bool>,
    mode_count_history: Option<Vec<ModeCountLine>>,
    mesh_converged: Option<bool>,
    mesh_history: Option<Vec<MeshStepLine>>,
    circumferential_purity: Option<Exact>,
    beta_max: Option<Exact>,
    beta_searched: Option<Exact>,
    circumferential_model: Option<String>,
    boundary: BoundaryLine,
    mesh_nx: usize,
    mesh_ny: usize,
    dropped_modes: Option<Vec<usize>>,
    other_harmonic_modes: Option<Vec<usize>>,
    dofs: Option<usize>,
    #[serde(default)]
    loci: Option<LociLine>,
}

#[derive(Deserialize)]
struct ResultantsLine {
    n11: [Exact; 2],
    n22: [Exact; 2],
    n12: [Exact; 2],
    elements: Vec<[Exact; 3]>,
}

impl From<ResultantsLine> for ResultantsRecord {
    fn from(r: ResultantsLine) -> Self {
        let pair = |p: [Exact; 2]| p.map(|e| e.0);
        Self {
            n11: pair(r.n11),
            n22: pair(r.n22),
            n12: pair(r.n12),
            elements: r.elements.into_iter().map(|e| e.map(|x| x.0)).collect(),
        }
    }
}

#[derive(Deserialize)]
struct LociLine {
    beta: Vec<Exact>,
    beta_star: Vec<Exact>,
    frequency: Vec<Vec<Exact>>,
    g: Vec<Vec<Option<Exact>>>,
}

impl From<LociLine> for LociRecord {
    fn from(l: LociLine) -> Self {
        let exact = |v: Vec<Exact>| -> Vec<f64> { v.into_iter().map(|e| e.0).collect() };
        Self {
            beta: exact(l.beta),
            beta_star: exact(l.beta_star),
            frequency: l.frequency.into_iter().map(exact).collect(),
            g: l.g
                .into_iter()
                .map(|r| r.into_iter().map(opt).collect())
                .collect(),
        }
    }
}

impl RecordLine {
    fn into_record(self, params: Params) -> PointRecord {
        let b = self.boundary;
        PointRecord {
            index: self.index,
            params,
            status: self.status,
            frequencies_rad_s: list(self.frequencies_rad_s),
            frequency_star: list(self.frequency_star),
            beta_cr: opt(self.beta_cr),
            omega_cr_rad_s: opt(self.omega_cr_rad_s),
            coalescing_modes: self.coalescing_modes,
            beta_star_cr: opt(self.beta_star_cr),
            lambda_cr: opt(self.lambda_cr),
            omega_star_cr: opt(self.omega_star_cr),
            structural_damping_g: opt(self.structural_damping_g),
            beta_g: opt(self.beta_g),
            beta_star_g: opt(self.beta_star_g),
            lambda_g: opt(self.lambda_g),
            omega_g_rad_s: opt(self.omega_g_rad_s),
            undamped_beta_cr: opt(self.undamped_beta_cr),
            buckling_factor: opt(self.buckling_factor),
            delta_t_cr: opt(self.delta_t_cr),
            prestress_resultants: self.prestress_resultants.map(Into::into),
            humps: self.humps.map(|v| v.into_iter().map(Into::into).collect()),
            warnings: self.warnings,
            coalescences: self
                .coalescences
                .map(|v| v.into_iter().map(Into::into).collect()),
            divergence: self.divergence.map(|d| DivergenceRecord {
                mode: d.mode,
                beta: d.beta.0,
                beta_star: d.beta_star.0,
                lambda: d.lambda.0,
            }),
            damped: self.damped.map(|d| DampedRecord {
                beta: opt(d.beta),
                beta_star: opt(d.beta_star),
                omega: opt(d.omega),
                mu: opt(d.mu),
                beta_eq16: opt(d.beta_eq16),
                beta_g: opt(d.beta_g),
            }),
            modes_used: self.modes_used,
            mode_count_converged: self.mode_count_converged,
            mode_count_history: self.mode_count_history.map(|v| {
                v.into_iter()
                    .map(|m| ModeCountRecord {
                        modes: m.modes,
                        beta_g: opt(m.beta_g),
                        beta_cr: opt(m.beta_cr),
                    })
                    .collect()
            }),
            mesh_converged: self.mesh_converged,
            mesh_history: self.mesh_history.map(|v| {
                v.into_iter()
                    .map(|m| MeshStepRecord {
                        nx: m.nx,
                        ny: m.ny,
                        beta_g: opt(m.beta_g),
                        beta_cr: opt(m.beta_cr),
                    })
                    .collect()
            }),
            circumferential_purity: opt(self.circumferential_purity),
            beta_max: opt(self.beta_max),
            beta_searched: opt(self.beta_searched),
            circumferential_model: self.circumferential_model,
            boundary: BoundaryNames {
                x0: b.x0,
                x1: b.x1,
                y0: b.y0,
                y1: b.y1,
            },
            mesh_nx: self.mesh_nx,
            mesh_ny: self.mesh_ny,
            dropped_modes: self.dropped_modes,
            other_harmonic_modes: self.other_harmonic_modes,
            dofs: self.dofs,
            loci: self.loci.map(Into::into),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::record::Param;

    fn record() -> PointRecord {
        let params = Params(vec![
            Param {
                key: "theta_deg".into(),
                value: 0.1 + 0.2,
                integer: false,
            },
            Param {
                key: "n".into(),
                value: 9.0,
                integer: true,
            },
        ]);
        PointRecord {
            index: 7,
            params,
            status: "ok".into(),
            frequencies_rad_s: Some(vec![1.0 / 3.0, 2.0f64.sqrt(), 1e-300, 123456789.12345679]),
            frequency_star: Some(vec![0.0, -0.0]),
            beta_cr: Some(std::f64::consts::PI * 1e5),
            omega_cr_rad_s: None,
            coalescing_modes: Some([1, 2]),
            beta_star_cr: Some(5.0e-324),
            lambda_cr: Some(f64::MAX),
            omega_star_cr: Some(0.7),
            structural_damping_g: Some(0.01),
            beta_g: Some(1.25),
            beta_star_g: Some(2.5e-7),
            lambda_g: None,
            omega_g_rad_s: Some(3.0),
            undamped_beta_cr: Some(1.0),
            buckling_factor: Some(2.0 / 3.0),
            delta_t_cr: None,
            prestress_resultants: Some(ResultantsRecord {
                n11: [-1.0 / 3.0, 0.1],
                n22: [-2.5e-7, 0.0],
                n12: [0.0, 0.0],
                elements: vec![[-1.0 / 3.0, -2.5e-7, 0.0], [0.1, 0.0, 0.0]],
            }),
            humps: Some(vec![CoalescenceRecord {
                modes: [1, 2],
                beta_onset: 1.1,
                beta_star_onset: 2.2,
                beta_end: None,
                omega: 3.3,
                peak_g: Some(4.4e-3),
                beta_peak: 1.15,
            }]),
            warnings: vec!["a \"quoted\" warning".into()],
            coalescences: Some(vec![]),
            divergence: Some(DivergenceRecord {
                mode: 1,
                beta: 6.25,
                beta_star: 1.0 / 3.0,
                lambda: 6.3297,
            }),
            damped: Some(DampedRecord {
                beta: Some(1.0 / 7.0),
                beta_star: None,
                omega: Some(2.5),
                mu: Some(1e-9),
                beta_eq16: None,
                beta_g: Some(0.25),
            }),
            modes_used: Some(12),
            mode_count_converged: Some(true),
            mode_count_history: Some(vec![ModeCountRecord {
                modes: 12,
                beta_g: Some(0.11),
                beta_cr: Some(0.1),
            }]),
            mesh_converged: Some(false),
            mesh_history: Some(vec![MeshStepRecord {
                nx: 8,
                ny: 8,
                beta_g: Some(0.7),
                beta_cr: Some(2.0 / 3.0),
            }]),
            circumferential_purity: Some(0.9987654321),
            beta_max: Some(9.75e7),
            beta_searched: Some(1.5e7),
            circumferential_model: Some("cyclic_strip".into()),
            boundary: BoundaryNames {
                x0: "clamped".into(),
                x1: "free".into(),
                y0: "periodic".into(),
                y1: "periodic".into(),
            },
            mesh_nx: 4,
            mesh_ny: 5,
            dropped_modes: Some(vec![1]),
            other_harmonic_modes: Some(vec![]),
            dofs: Some(300),
            loci: Some(LociRecord {
                beta: vec![0.0, 1.0],
                beta_star: vec![0.0, 2.0],
                frequency: vec![vec![1.0, 1.5]],
                g: vec![vec![Some(0.0), None]],
            }),
        }
    }

    #[test]
    fn records_read_back_bit_for_bit() {
        let r = record();
        let line = record_line(&r).expect("resumable");
        let back = parse_record(&line, r.params.clone()).unwrap();
        assert_eq!(back, r);
        assert_eq!(
            serde_json::to_string(&back).unwrap(),
            serde_json::to_string(&r).unwrap()
        );
        assert_eq!(
            back.frequency_star.unwrap()[1].to_bits(),
            (-0.0f64).to_bits()
        );
    }

    #[test]
    fn records_with_non_finite_numbers_are_not_kept() {
        let mut r = record();
        r.beta_g = Some(f64::NAN);
        assert_eq!(record_line(&r), None);
        let mut r = record();
        r.humps.as_mut().unwrap()[0].omega = f64::INFINITY;
        assert_eq!(record_line(&r), None);
    }

    #[test]
    fn headers_name_the_case() {
        let a = serde_json::json!({"title": "a", "x": 1.5});
        let b = serde_json::json!({"title": "a", "x": 1.25});
        let h = PartialHeader::new(&a, 8);
        assert_eq!(h.mismatch(&PartialHeader::new(&a, 8)), None);
        assert!(
            h.mismatch(&PartialHeader::new(&b, 8))
                .unwrap()
                .contains("another case")
        );
        assert!(h.mismatch(&PartialHeader::new(&a, 9)).is_some());
        assert!(case_hash(&a).starts_with("fnv1a64:") && case_hash(&a).len() == 24);
        let text = partial_text(&h, ["{}", "{}"].into_iter()).unwrap();
        let first: PartialHeader = serde_json::from_str(text.lines().next().unwrap()).unwrap();
        assert_eq!((first.done, text.lines().count()), (2, 3));
    }
}
