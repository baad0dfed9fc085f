//! `[laminate]`: one material with a layup code or a list of angles, or explicit plies.

use super::CaseError;
use super::MaterialSpec;
use super::check::{absent, finite, invalid, quoted, required};
use aeroshell::laminate::{Laminate, Ply, parse_layup};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The stacking, bottom ply first. Give `material` + (`layup` | `angles_deg`) + `thickness`,
/// or `plies` alone.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LaminateSpec {
    /// Name of a `[materials]` entry, for `layup` or `angles_deg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<String>,
    /// Layup code such as `[(0/90)2]s` or `[0/±θ/90]s`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layup: Option<String>,
    /// Ply angles in degrees, bottom first.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angles_deg: Option<Vec<f64>>,
    /// Total thickness, shared equally by the plies of `layup` or `angles_deg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness: Option<f64>,
    /// Explicit plies, bottom first.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plies: Option<Vec<PlySpec>>,
    /// Addition: values of the symbols in `layup` (`theta = 30.0`). `theta` and `θ`
    /// (likewise phi/φ, psi/ψ, alpha/α, beta/β, gamma/γ) name the same symbol.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub symbols: BTreeMap<String, f64>,
}

/// One explicit ply.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlySpec {
    /// Name of a `[materials]` entry.
    pub material: String,
    /// Fibre angle from α1, degrees.
    pub angle_deg: f64,
    /// Ply thickness.
    pub thickness: f64,
}

/// ASCII names and the Greek letters they alias in layup codes.
const ALIASES: [(&str, &str); 6] = [
    ("theta", "θ"),
    ("phi", "φ"),
    ("psi", "ψ"),
    ("alpha", "α"),
    ("beta", "β"),
    ("gamma", "γ"),
];

/// The other spelling of a symbol name, if it has one.
pub(crate) fn alias(name: &str) -> Option<&'static str> {
    ALIASES.iter().find_map(|&(a, g)| {
        if a == name {
            Some(g)
        } else if g == name {
            Some(a)
        } else {
            None
        }
    })
}

impl LaminateSpec {
    /// Symbol values for [`parse_layup`], each under both spellings.
    pub fn symbol_values(&self) -> Vec<(String, f64)> {
        let mut out: Vec<(String, f64)> =
            self.symbols.iter().map(|(k, &v)| (k.clone(), v)).collect();
        for (k, &v) in &self.symbols {
            if let Some(a) = alias(k).filter(|a| !self.symbols.contains_key(*a)) {
                out.push((a.to_string(), v));
            }
        }
        out
    }

    /// Whether the layup code's angles depend on θ (`θ` or `theta`).
    pub fn depends_on_theta(&self) -> bool {
        let Some(code) = &self.layup else {
            return false;
        };
        let at = |t: f64| {
            let mut s: Vec<(String, f64)> = self
                .symbol_values()
                .into_iter()
                .filter(|(k, _)| k != "theta" && k != "θ")
                .collect();
            s.extend([("theta".to_string(), t), ("θ".to_string(), t)]);
            let refs: Vec<(&str, f64)> = s.iter().map(|(k, v)| (k.as_str(), *v)).collect();
            parse_layup(code, &refs)
        };
        match (at(0.0), at(1.0)) {
            (Ok(a), Ok(b)) => a != b,
            _ => code.contains('θ') || code.contains("theta"),
        }
    }

    /// The validated core laminate; `materials` resolves the names.
    pub fn build(&self, materials: &BTreeMap<String, MaterialSpec>) -> Result<Laminate, CaseError> {
        for (k, &v) in &self.symbols {
            finite(&format!("laminate.symbols.{k}"), v)?;
            if k.is_empty()
                || !k.chars().next().is_some_and(char::is_alphabetic)
                || !k.chars().all(char::is_alphanumeric)
            {
                return Err(invalid(
                    format!("laminate.symbols.{k:?}"),
                    v,
                    "named by a letter followed by letters or digits",
                ));
            }
            if let Some(a) = alias(k).filter(|a| self.symbols.contains_key(*a) && k.is_ascii()) {
                return Err(invalid(
                    format!("laminate.symbols.{a}"),
                    self.symbols[a],
                    format!("absent when laminate.symbols.{k} is given (the same symbol)"),
                ));
            }
        }
        if let Some(plies) = &self.plies {
            let why = "when laminate.plies is given";
            absent(
                "laminate.material",
                self.material.as_deref().map(quoted),
                why,
            )?;
            absent("laminate.layup", self.layup.as_deref().map(quoted), why)?;
            absent(
                "laminate.angles_deg",
                self.angles_deg.as_ref().map(|a| format!("{a:?}")),
                why,
            )?;
            absent("laminate.thickness", self.thickness, why)?;
            self.no_symbols()?;
            let mut out = Vec::with_capacity(plies.len());
            for (i, p) in plies.iter().enumerate() {
                let material = lookup(
                    materials,
                    &format!("laminate.plies[{i}].material"),
                    &p.material,
                )?;
                finite(&format!("laminate.plies[{i}].angle_deg"), p.angle_deg)?;
                finite(&format!("laminate.plies[{i}].thickness"), p.thickness)?;
                out.push(Ply {
                    material,
                    angle_deg: p.angle_deg,
                    thickness: p.thickness,
                });
            }
            return Ok(Laminate::new(out)?);
        }
        let why = "(or laminate.plies)";
        let name = self
            .material
            .as_deref()
            .ok_or_else(|| invalid("laminate.material", "nothing", format!("given {why}")))?;
        let material = lookup(materials, "laminate.material", name)?;
        let thickness = finite(
            "laminate.thickness",
            required("laminate.thickness", self.thickness, why)?,
        )?;
        match (&self.layup, &self.angles_deg) {
            (Some(_), Some(a)) => Err(invalid(
                "laminate.angles_deg",
                format!("{a:?}"),
                "absent when laminate.layup is given",
            )),
            (None, None) => Err(invalid(
                "laminate.layup",
                "nothing",
                "given (or laminate.angles_deg, or laminate.plies)",
            )),
            (Some(code), None) => {
                let s = self.symbol_values();
                let refs: Vec<(&str, f64)> = s.iter().map(|(k, v)| (k.as_str(), *v)).collect();
                Laminate::from_layup(material, code, thickness, &refs).map_err(|e| {
                    let msg = e.to_string();
                    if msg.contains("unknown symbol") {
                        // Say where a symbol's value comes from.
                        invalid(
                            "laminate.layup",
                            quoted(code),
                            format!(
                                "without unknown symbols ({msg}): sweep θ with sweep.theta_deg, \
                                 or give a value with laminate.symbols.<name>"
                            ),
                        )
                    } else {
                        e.into()
                    }
                })
            }
            (None, Some(angles)) => {
                self.no_symbols()?;
                for (i, &a) in angles.iter().enumerate() {
                    finite(&format!("laminate.angles_deg[{i}]"), a)?;
                }
                Ok(Laminate::from_angles(material, angles, thickness)?)
            }
        }
    }

    fn no_symbols(&self) -> Result<(), CaseError> {
        match self.symbols.keys().next() {
            Some(k) => Err(invalid(
                format!("laminate.symbols.{k}"),
                self.symbols[k],
                "absent unless laminate.layup is given",
            )),
            None => Ok(()),
        }
    }
}

/// The validated material `name`, or an error naming `key` and the defined names.
fn lookup(
    materials: &BTreeMap<String, MaterialSpec>,
    key: &str,
    name: &str,
) -> Result<aeroshell::laminate::Material, CaseError> {
    match materials.get(name) {
        Some(m) => m.to_material(name),
        None => {
            let known: Vec<&str> = materials.keys().map(String::as_str).collect();
            Err(invalid(
                key,
                quoted(name),
                format!("defined in [materials] (defined: {})", known.join(", ")),
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn materials() -> BTreeMap<String, MaterialSpec> {
        let m = MaterialSpec {
            e1: 31.0e6,
            e2: 2.7e6,
            g12: 0.75e6,
            nu12: 0.28,
            rho: 0.192e-3,
            alpha1: 0.0,
            alpha2: 0.0,
        };
        BTreeMap::from([("be".to_string(), m)])
    }

    fn layup(code: &str) -> LaminateSpec {
        LaminateSpec {
            material: Some("be".into()),
            layup: Some(code.into()),
            thickness: Some(0.1),
            ..Default::default()
        }
    }

    fn err(l: &LaminateSpec) -> String {
        l.build(&materials()).unwrap_err().to_string()
    }

    #[test]
    fn layup_angles_and_plies_build() {
        assert_eq!(
            layup("[(0/90)2]s")
                .build(&materials())
                .unwrap()
                .plies()
                .len(),
            8
        );
        let a = LaminateSpec {
            layup: None,
            angles_deg: Some(vec![0.0, 90.0]),
            ..layup("")
        };
        assert!((a.build(&materials()).unwrap().thickness() - 0.1).abs() < 1e-15);
        let p = LaminateSpec {
            plies: Some(vec![PlySpec {
                material: "be".into(),
                angle_deg: 45.0,
                thickness: 0.05,
            }]),
            ..Default::default()
        };
        assert_eq!(p.build(&materials()).unwrap().plies()[0].angle_deg, 45.0);
    }

    /// θ in the layup with no value says where one comes from.
    #[test]
    fn an_unknown_symbol_names_its_sources() {
        let e = layup("[0/±θ/90]s")
            .build(&materials())
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("laminate.layup must be without unknown symbols"),
            "{e}"
        );
        assert!(
            e.contains("sweep.theta_deg") && e.contains("laminate.symbols"),
            "{e}"
        );
    }

    #[test]
    fn symbols_and_aliases() {
        let mut l = layup("[0/±θ/90]s");
        l.symbols.insert("theta".into(), 30.0);
        let angles: Vec<f64> = l
            .build(&materials())
            .unwrap()
            .plies()
            .iter()
            .map(|p| p.angle_deg)
            .collect();
        assert_eq!(angles, [0.0, 30.0, -30.0, 90.0, 90.0, -30.0, 30.0, 0.0]);
        assert!(l.depends_on_theta());
        assert!(layup("[0/±theta]").depends_on_theta());
        assert!(!layup("[0/90]s").depends_on_theta());
        l.symbols.insert("θ".into(), 30.0);
        assert!(
            err(&l).starts_with(
                "laminate.symbols.θ must be absent when laminate.symbols.theta is given"
            ),
            "{}",
            err(&l)
        );
    }

    #[test]
    fn rules_name_the_key() {
        let mut l = layup("[0/90]");
        l.material = Some("x".into());
        assert_eq!(
            err(&l),
            "laminate.material must be defined in [materials] (defined: be), got \"x\""
        );
        l = layup("[0/90]");
        l.thickness = Some(-0.1);
        assert_eq!(err(&l), "laminate.thickness must be > 0, got -0.1");
        l.thickness = Some(f64::INFINITY);
        assert_eq!(err(&l), "laminate.thickness must be finite, got inf");
        l = layup("[0/90]");
        l.angles_deg = Some(vec![0.0]);
        assert_eq!(
            err(&l),
            "laminate.angles_deg must be absent when laminate.layup is given, got [0.0]"
        );
        l.layup = None;
        l.angles_deg = Some(vec![0.0, f64::NAN]);
        assert_eq!(err(&l), "laminate.angles_deg[1] must be finite, got NaN");
        l.angles_deg = None;
        assert!(err(&l).starts_with("laminate.layup must be given"));
        l = layup("[0/90]");
        l.thickness = None;
        assert_eq!(
            err(&l),
            "laminate.thickness must be given (or laminate.plies), got nothing"
        );
        assert!(
            err(&layup("[0/9x]")).contains("layup code"),
            "{}",
            err(&layup("[0/9x]"))
        );
        let mut p = LaminateSpec {
            plies: Some(vec![PlySpec {
                material: "be".into(),
                angle_deg: 0.0,
                thickness: 0.0,
            }]),
            ..Default::default()
        };
        assert_eq!(err(&p), "laminate.plies[0].thickness must be > 0, got 0");
        p.thickness = Some(0.1);
        assert_eq!(
            err(&p),
            "laminate.thickness must be absent when laminate.plies is given, got 0.1"
        );
    }
}
