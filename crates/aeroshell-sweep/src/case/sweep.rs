//! `[sweep]`: lists of values by key; the cases are their cartesian product (see `plan`).

use super::check::{invalid, quoted};
use super::{Case, CaseError};
use std::fmt;

/// Most points one sweep may expand to.
pub const MAX_POINTS: usize = 100_000;

/// Keys that may be written without a dotted path, and the paths they stand for.
pub const SHORT_KEYS: [(&str, &str); 3] = [
    ("theta_deg", "laminate.symbols.theta"),
    ("flow_angle_deg", "aero.flow_angle_deg"),
    ("n", "shell.n"),
];

/// Top-level case sections a dotted sweep path may start with.
pub const SECTIONS: [&str; 9] = [
    "materials",
    "laminate",
    "geometry",
    "boundary",
    "mesh",
    "aero",
    "modes",
    "shell",
    "prestress",
];

/// The swept keys in file order (the last varies fastest) and the quantities to minimise.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SweepSpec {
    /// Swept keys, in the order they appear in the file.
    pub axes: Vec<SweepAxis>,
    /// Quantities minimised over the last swept key, per combination of the others.
    pub minimize: Vec<String>,
}

/// One swept key and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepAxis {
    /// The key as written: `theta_deg`, `flow_angle_deg`, `n` or a dotted path.
    pub key: String,
    /// Its values.
    pub values: SweepValues,
}

/// A list of values, or an inclusive integer range string `"a..b"`.
#[derive(Debug, Clone, PartialEq)]
pub enum SweepValues {
    /// Explicit values.
    List(Vec<SweepValue>),
    /// `"a..b"` (or `"a..=b"`), both ends included.
    Range(String),
}

/// One swept number, kept integer or float as written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SweepValue {
    /// An integer.
    Int(i64),
    /// A float.
    Float(f64),
}

impl SweepValue {
    /// The value as f64.
    pub fn as_f64(self) -> f64 {
        match self {
            Self::Int(i) => i as f64,
            Self::Float(x) => x,
        }
    }

    /// The value as a TOML value.
    pub fn to_toml(self) -> toml::Value {
        match self {
            Self::Int(i) => toml::Value::Integer(i),
            Self::Float(x) => toml::Value::Float(x),
        }
    }
}

impl fmt::Display for SweepValue {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            Self::Int(i) => write!(f, "{i}"),
            Self::Float(x) => write!(f, "{x}"),
        }
    }
}

/// `sweep.key`, quoted when it is a dotted path: `sweep."materials.ortho.e2"`.
pub fn display_key(key: &str) -> String {
    if key.contains('.') {
        format!("sweep.{key:?}")
    } else {
        format!("sweep.{key}")
    }
}

impl SweepAxis {
    /// The dotted path into the case that this key sets.
    pub fn target(&self) -> &str {
        SHORT_KEYS
            .iter()
            .find(|(k, _)| *k == self.key)
            .map_or(&self.key, |(_, p)| p)
    }

    /// The values, ranges expanded; errors for empty lists, bad ranges and non-finite values.
    pub fn expand(&self) -> Result<Vec<SweepValue>, CaseError> {
        let key = display_key(&self.key);
        let values = match &self.values {
            SweepValues::List(v) if v.is_empty() => {
                return Err(invalid(key, "[]", "a non-empty list"));
            }
            SweepValues::List(v) => v.clone(),
            SweepValues::Range(s) => parse_range(&key, s)?,
        };
        for &v in &values {
            if !v.as_f64().is_finite() {
                return Err(invalid(&key, v, "finite"));
            }
            if self.key == "n" && matches!(v, SweepValue::Float(_)) {
                return Err(invalid(&key, v, "a list of integers"));
            }
        }
        Ok(values)
    }
}

/// Parses `"a..b"` or `"a..=b"` (integers, a <= b, both included).
pub fn parse_range(key: &str, s: &str) -> Result<Vec<SweepValue>, CaseError> {
    let bad = || {
        invalid(
            key,
            quoted(s),
            "a non-empty list or an inclusive integer range \"a..b\" with a <= b",
        )
    };
    let (a, b) = s.split_once("..").ok_or_else(bad)?;
    let b = b.strip_prefix('=').unwrap_or(b);
    let (a, b): (i64, i64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if a > b {
        return Err(bad());
    }
    if (b - a) as u128 >= MAX_POINTS as u128 {
        return Err(invalid(
            key,
            quoted(s),
            format!("a range of at most {MAX_POINTS} values"),
        ));
    }
    Ok((a..=b).map(SweepValue::Int).collect())
}

impl SweepSpec {
    /// The key minimised over: the last swept key.
    pub fn minimize_over(&self) -> Option<&str> {
        self.axes.last().map(|a| a.key.as_str())
    }

    /// Puts the axes in the order of `keys` (file order); unknown keys keep their place at the end.
    pub(crate) fn reorder(&mut self, keys: &[String]) {
        self.axes
            .sort_by_key(|a| keys.iter().position(|k| *k == a.key).unwrap_or(usize::MAX));
    }

    /// Rules that need the whole case: values expand, no key twice, θ in the layup, minimize.
    pub fn validate(&self, case: &Case) -> Result<(), CaseError> {
        for (i, a) in self.axes.iter().enumerate() {
            a.expand()?;
            if let Some(b) = self.axes[..i].iter().find(|b| b.target() == a.target()) {
                let rule = format!("a key not already swept (as {})", display_key(&b.key));
                return Err(invalid(display_key(&a.key), quoted(a.target()), rule));
            }
        }
        if self.axes.iter().any(|a| a.key == "theta_deg") && !case.laminate.depends_on_theta() {
            let layup = case
                .laminate
                .layup
                .as_deref()
                .map_or("nothing".to_string(), quoted);
            return Err(invalid(
                "sweep.theta_deg",
                format!("laminate.layup = {layup}"),
                "used with a laminate.layup containing θ or theta",
            ));
        }
        if !self.minimize.is_empty() && self.axes.is_empty() {
            return Err(invalid(
                "sweep.minimize",
                format!("{:?}", self.minimize),
                "used with at least one swept key",
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(key: &str, values: SweepValues) -> SweepAxis {
        SweepAxis {
            key: key.into(),
            values,
        }
    }

    #[test]
    fn ranges() {
        let v = parse_range("sweep.n", "9..30").unwrap();
        assert_eq!(
            (v.len(), v[0], v[21]),
            (22, SweepValue::Int(9), SweepValue::Int(30))
        );
        assert_eq!(parse_range("sweep.n", " 3 ..= 4 ").unwrap().len(), 2);
        assert_eq!(
            parse_range("sweep.n", "5..5").unwrap(),
            [SweepValue::Int(5)]
        );
        for bad in ["30..9", "9-30", "a..3", "1.5..3", "..3", ""] {
            let m = parse_range("sweep.n", bad).unwrap_err().to_string();
            assert!(
                m.starts_with("sweep.n must be a non-empty list or an inclusive integer range"),
                "{m}"
            );
            assert!(m.ends_with(&format!("got {bad:?}")), "{m}");
        }
        assert!(
            parse_range("sweep.n", "0..99999999999")
                .unwrap_err()
                .to_string()
                .contains("at most")
        );
    }

    #[test]
    fn expand_rules() {
        let e = axis("theta_deg", SweepValues::List(vec![]))
            .expand()
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "sweep.theta_deg must be a non-empty list, got []"
        );
        let e = axis("n", SweepValues::List(vec![SweepValue::Float(9.5)]))
            .expand()
            .unwrap_err();
        assert_eq!(e.to_string(), "sweep.n must be a list of integers, got 9.5");
        let e = axis("a.b", SweepValues::List(vec![SweepValue::Float(f64::NAN)]))
            .expand()
            .unwrap_err();
        assert_eq!(e.to_string(), "sweep.\"a.b\" must be finite, got NaN");
        assert_eq!(
            axis("n", SweepValues::Range("1..2".into())).target(),
            "shell.n"
        );
        assert_eq!(
            axis("mesh.nx", SweepValues::Range("1..2".into())).target(),
            "mesh.nx"
        );
    }
}
