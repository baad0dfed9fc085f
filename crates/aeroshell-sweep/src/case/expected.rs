//! `[expected]`: reference results a case is checked against (regression tests).
//!
//! Keys: `rel_tol` (default 0.01), any result quantity (see [`is_quantity`]) as a number,
//! `n_min` (the minimising n of a `minimize` sweep) and `coalescing_modes = [i, j]` (1-based).

use super::CaseError;
use super::check::{finite, invalid};
use serde::de::{self, MapAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::collections::BTreeMap;
use std::fmt;

/// Default relative tolerance of the comparison.
pub const DEFAULT_REL_TOL: f64 = 0.01;

/// Named scalar results: `frequency_K` is ω_K in rad/s, `frequency_star_K` the
/// nondimensional ω*_K (K = 1, 2, …); `beta_g`, `beta_star_g`, `lambda_g` where the
/// required damping reaches `flutter.structural_damping_g`; `undamped_beta_cr`.
pub const QUANTITIES: [&str; 11] = [
    "beta_cr",
    "beta_star_cr",
    "lambda_cr",
    "omega_cr_rad_s",
    "omega_star_cr",
    "beta_g",
    "beta_star_g",
    "lambda_g",
    "undamped_beta_cr",
    "buckling_factor",
    "delta_t_cr",
];

/// Whether `name` is a result quantity: one of [`QUANTITIES`], `frequency_K` or `frequency_star_K`.
pub fn is_quantity(name: &str) -> bool {
    let mode = |k: &str| k.parse::<u32>().is_ok_and(|k| k >= 1) && !k.starts_with('0');
    QUANTITIES.contains(&name)
        || name.strip_prefix("frequency_star_").is_some_and(mode)
        || name.strip_prefix("frequency_").is_some_and(mode)
}

/// Expected results and their tolerance.
#[derive(Debug, Clone, PartialEq)]
pub struct ExpectedSpec {
    /// Relative tolerance, in (0, 1).
    pub rel_tol: f64,
    /// Expected quantities by name (`beta_star_cr`, `lambda_cr`, `frequency_star_1`, …).
    pub values: BTreeMap<String, f64>,
    /// Expected minimising value of the last swept key (e.g. n) of a `minimize` sweep.
    pub n_min: Option<u32>,
    /// Expected coalescing mode pair, 1-based.
    pub coalescing_modes: Option<[u32; 2]>,
}

impl Default for ExpectedSpec {
    fn default() -> Self {
        Self {
            rel_tol: DEFAULT_REL_TOL,
            values: BTreeMap::new(),
            n_min: None,
            coalescing_modes: None,
        }
    }
}

impl ExpectedSpec {
    /// Finite values, 0 < rel_tol < 1, modes >= 1.
    pub fn validate(&self) -> Result<(), CaseError> {
        let t = finite("expected.rel_tol", self.rel_tol)?;
        if !(t > 0.0 && t < 1.0) {
            return Err(invalid("expected.rel_tol", t, "in (0, 1)"));
        }
        for (k, &v) in &self.values {
            finite(&format!("expected.{k}"), v)?;
        }
        if let Some(m) = self.coalescing_modes
            && (m[0] == 0 || m[1] == 0 || m[0] == m[1])
        {
            return Err(invalid(
                "expected.coalescing_modes",
                format!("{m:?}"),
                "two different 1-based mode indices",
            ));
        }
        Ok(())
    }
}

impl Serialize for ExpectedSpec {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("rel_tol", &self.rel_tol)?;
        for (k, v) in &self.values {
            m.serialize_entry(k, v)?;
        }
        if let Some(n) = self.n_min {
            m.serialize_entry("n_min", &n)?;
        }
        if let Some(c) = self.coalescing_modes {
            m.serialize_entry("coalescing_modes", &c)?;
        }
        m.end()
    }
}

impl<'de> Deserialize<'de> for ExpectedSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_map(ExpectedVisitor)
    }
}

/// A key of `[expected]`, checked when read so that a typo is reported at its line.
struct Key(String);

impl<'de> Deserialize<'de> for Key {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let k = String::deserialize(d)?;
        if ["rel_tol", "n_min", "coalescing_modes"].contains(&k.as_str()) || is_quantity(&k) {
            return Ok(Key(k));
        }
        Err(de::Error::custom(format!(
            "unknown field `{k}` in [expected], expected rel_tol, n_min, coalescing_modes, {}, \
             frequency_K or frequency_star_K",
            QUANTITIES.join(", ")
        )))
    }
}

struct ExpectedVisitor;

impl<'de> Visitor<'de> for ExpectedVisitor {
    type Value = ExpectedSpec;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a table of expected results")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<ExpectedSpec, A::Error> {
        let mut out = ExpectedSpec::default();
        while let Some(Key(key)) = map.next_key()? {
            match key.as_str() {
                "rel_tol" => out.rel_tol = map.next_value()?,
                "n_min" => out.n_min = Some(map.next_value()?),
                "coalescing_modes" => out.coalescing_modes = Some(map.next_value()?),
                _ => drop(out.values.insert(key, map.next_value()?)),
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantities() {
        for q in ["beta_cr", "lambda_cr", "frequency_1", "frequency_star_12"] {
            assert!(is_quantity(q), "{q}");
        }
        for q in [
            "frequency_0",
            "frequency_",
            "frequency_01",
            "beta",
            "frequency_star_x",
        ] {
            assert!(!is_quantity(q), "{q}");
        }
    }

    #[test]
    fn parses_validates_and_round_trips() {
        let e: ExpectedSpec = toml::from_str(
            "lambda_cr = 512.6\nfrequency_star_1 = 43.0\nn_min = 17\nrel_tol = 0.02",
        )
        .unwrap();
        assert_eq!(e.values["lambda_cr"], 512.6);
        assert_eq!((e.n_min, e.rel_tol), (Some(17), 0.02));
        e.validate().unwrap();
        let back: ExpectedSpec = toml::from_str(&toml::to_string(&e).unwrap()).unwrap();
        assert_eq!(back, e);
        let d: ExpectedSpec = toml::from_str("beta_cr = 1.0").unwrap();
        assert_eq!(d.rel_tol, DEFAULT_REL_TOL);
        let m = toml::from_str::<ExpectedSpec>("betacr = 1.0")
            .unwrap_err()
            .to_string();
        assert!(
            m.contains("unknown field `betacr` in [expected]") && m.contains("line 1"),
            "{m}"
        );
        let bad = ExpectedSpec {
            rel_tol: 0.0,
            ..d.clone()
        };
        assert_eq!(
            bad.validate().unwrap_err().to_string(),
            "expected.rel_tol must be in (0, 1), got 0"
        );
        let bad = ExpectedSpec {
            coalescing_modes: Some([1, 1]),
            ..d
        };
        assert!(bad.validate().is_err());
    }
}
