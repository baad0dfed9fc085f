//! `[mesh]`, `[modes]` and `[shell]`: the numerical model.

use super::CaseError;
use super::GeometryKind;
use super::check::{absent, at_least, finite, invalid, quoted};
use aeroshell::CircumferentialModel;
use serde::{Deserialize, Serialize};

/// Elements along α1 and α2; absent values are chosen by the solver for convergence.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshSpec {
    /// Elements along α1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nx: Option<u32>,
    /// Elements along α2 (around the strip or circumference for shells of revolution;
    /// absent or 1 on a ring, which has none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ny: Option<u32>,
    /// Mesh-convergence check of β_g (see `crate::solve`): absent, on
    /// where the mesh is the default one (a strip or ring is refined along its generator);
    /// `true` also from a given mesh; `false` never.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub converge: Option<bool>,
}

impl MeshSpec {
    /// Whether a point of a case with this mesh table gets the mesh-convergence check.
    pub fn converges(&self) -> bool {
        match self.converge {
            Some(c) => c,
            None => self.nx.is_none() && self.ny.is_none(),
        }
    }
}

impl MeshSpec {
    /// nx, ny >= 1.
    pub fn validate(&self) -> Result<(), CaseError> {
        at_least("mesh.nx", self.nx, 1)?;
        at_least("mesh.ny", self.ny, 1)
    }
}

/// The modal basis of the flutter solution.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModesSpec {
    /// Modes kept (>= 2); absent: chosen so that β_cr has converged.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub count: Option<u32>,
    /// Modal structural damping ratio ζ of every mode, in [0, 1) (default 0).
    #[serde(default)]
    pub damping_ratio: f64,
}

impl ModesSpec {
    /// count >= 2, 0 <= ζ < 1.
    pub fn validate(&self) -> Result<(), CaseError> {
        at_least("modes.count", self.count, 2)?;
        let z = finite("modes.damping_ratio", self.damping_ratio)?;
        if !(0.0..1.0).contains(&z) {
            return Err(invalid("modes.damping_ratio", z, "in [0, 1)"));
        }
        Ok(())
    }
}

/// Shells of revolution only.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShellSpec {
    /// Circumferential full waves n >= 1 (required by the strip and ring models).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n: Option<u32>,
    /// A name of [`CircumferentialModel::ALL`] (read by [`CircumferentialModel::parse`]);
    /// absent: `harmonic` ([`ShellSpec::model`]).
    #[serde(
        default,
        deserialize_with = "circumferential_model",
        skip_serializing_if = "Option::is_none"
    )]
    pub circumferential_model: Option<CircumferentialModel>,
}

/// `shell.circumferential_model` by the core's names and message
/// ([`CircumferentialModel::parse`]); toml adds the line and column.
fn circumferential_model<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<Option<CircumferentialModel>, D::Error> {
    let name = String::deserialize(d)?;
    CircumferentialModel::parse("shell.circumferential_model", &name)
        .map(Some)
        .map_err(serde::de::Error::custom)
}

impl ShellSpec {
    /// The circumferential model as given, `harmonic` when absent (the one an analysis
    /// uses is [`super::Case::circumferential_model`]: with flow at an angle to the
    /// generator of a mirror-symmetric wall, `harmonic` is solved as `harmonic_pair`).
    pub fn model(&self) -> CircumferentialModel {
        self.circumferential_model
            .unwrap_or(CircumferentialModel::Harmonic)
    }

    /// Only cylinders and cones take `[shell]` keys; the strips and rings need n, the full
    /// mesh rejects it.
    pub fn validate(&self, kind: GeometryKind) -> Result<(), CaseError> {
        if !kind.is_revolution() {
            let why = format!("for kind = \"{}\" (only cylinders and cones)", kind.name());
            absent("shell.n", self.n, &why)?;
            return absent(
                "shell.circumferential_model",
                self.circumferential_model.map(|m| quoted(m.name())),
                &why,
            );
        }
        at_least("shell.n", self.n, 1)?;
        let model = self.model();
        let why = format!("for circumferential_model = \"{}\"", model.name());
        match model {
            CircumferentialModel::Full => absent(
                "shell.n",
                self.n,
                &format!("{why} (the full mesh carries every n)"),
            ),
            _ if self.n.is_none() => Err(invalid(
                "shell.n",
                "nothing",
                format!("given (or swept) {why}"),
            )),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The check runs by default with the default mesh only; `true` and `false` decide
    /// alone.
    #[test]
    fn mesh_convergence_default() {
        assert!(MeshSpec::default().converges());
        let given = MeshSpec {
            nx: Some(12),
            ..Default::default()
        };
        assert!(!given.converges());
        let on = MeshSpec {
            nx: Some(12),
            converge: Some(true),
            ..Default::default()
        };
        assert!(on.converges());
        let off = MeshSpec {
            converge: Some(false),
            ..Default::default()
        };
        assert!(!off.converges());
    }

    #[test]
    fn mesh_and_modes() {
        MeshSpec::default().validate().unwrap();
        let m = MeshSpec {
            nx: Some(0),
            ..Default::default()
        };
        assert_eq!(
            m.validate().unwrap_err().to_string(),
            "mesh.nx must be >= 1, got 0"
        );
        let m = ModesSpec {
            count: Some(1),
            damping_ratio: 0.0,
        };
        assert_eq!(
            m.validate().unwrap_err().to_string(),
            "modes.count must be >= 2, got 1"
        );
        let m = ModesSpec {
            count: None,
            damping_ratio: 1.5,
        };
        assert_eq!(
            m.validate().unwrap_err().to_string(),
            "modes.damping_ratio must be in [0, 1), got 1.5"
        );
    }

    #[test]
    fn shell_rules() {
        use GeometryKind::*;
        let s = ShellSpec {
            n: Some(0),
            circumferential_model: None,
        };
        assert_eq!(
            s.validate(Cylinder).unwrap_err().to_string(),
            "shell.n must be >= 1, got 0"
        );
        let s = ShellSpec { n: Some(16), ..s };
        s.validate(Cone).unwrap();
        assert!(
            s.validate(Plate)
                .unwrap_err()
                .to_string()
                .starts_with("shell.n must be absent for kind = \"plate\"")
        );
        let full = ShellSpec {
            circumferential_model: Some(CircumferentialModel::Full),
            ..s
        };
        assert!(
            full.validate(Cylinder)
                .unwrap_err()
                .to_string()
                .starts_with("shell.n must be absent for circumferential_model = \"full\"")
        );
        ShellSpec { n: None, ..full }.validate(Cylinder).unwrap();
        assert_eq!(
            ShellSpec::default()
                .validate(Cylinder)
                .unwrap_err()
                .to_string(),
            "shell.n must be given (or swept) for circumferential_model = \"harmonic\", got nothing"
        );
        ShellSpec::default().validate(Plate).unwrap();
    }
}
