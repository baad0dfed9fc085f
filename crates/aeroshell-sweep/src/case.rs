//! A case file (`cases/*.toml`, see case-format.md): serde structs, [`CaseError`],
//! loading and validation.
//!
//! Additions to case-format.md: `[laminate.symbols]` (layup symbol values),
//! `geometry.reference_length`, `aero.beta_max`, `boundary.edges` optional when every edge
//! is given, unquoted dotted sweep keys, range strings for any integer sweep key, and the
//! `[expected]` keys of [`ExpectedSpec`].

mod aero;
mod boundary;
pub(crate) mod check;
mod expected;
mod flutter;
mod geometry;
mod laminate;
mod material;
mod model;
mod order;
pub mod plan;
mod prestress;
mod sweep;
mod sweep_serde;
#[cfg(test)]
pub(crate) mod testing;

pub use aero::AeroSpec;
pub use boundary::{BoundarySpec, Edge};
pub use expected::{DEFAULT_REL_TOL, ExpectedSpec, QUANTITIES, is_quantity};
pub use flutter::FlutterSpec;
pub use geometry::{GeometryKind, GeometrySpec};
pub use laminate::{LaminateSpec, PlySpec};
pub use material::MaterialSpec;
pub use model::{MeshSpec, ModesSpec, ShellSpec};
pub use plan::{Point, minimize_groups, plan};
pub use prestress::PrestressSpec;
pub use sweep::{
    MAX_POINTS, SweepAxis, SweepSpec, SweepValue, SweepValues, display_key, parse_range,
};

/// The core's enums, read straight from the case file (their serde names are the
/// case-format.md spellings).
pub use aeroshell::CircumferentialModel;
pub use aeroshell::mesh::EdgeCondition;

use aeroshell::laminate::Laminate;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Everything that can be wrong with a case file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CaseError {
    /// Not TOML, an unknown key or a wrong type; the message has line, column and a snippet.
    #[error("{message}")]
    Parse {
        /// toml's message.
        message: String,
    },
    /// A value breaks a rule: `laminate.thickness must be > 0, got -0.1`.
    #[error("{key} must be {rule}, got {value}")]
    Invalid {
        /// Dotted name of the offending key.
        key: String,
        /// The value as given (`nothing` when missing).
        value: String,
        /// The rule it breaks.
        rule: String,
    },
    /// A rule of the core (materials, layup codes, plies).
    #[error(transparent)]
    Core(#[from] aeroshell::Error),
    /// A swept value the case does not accept: `sweep."geometry.widht" = 1: unknown field …`.
    #[error("{key} = {value}: {message}")]
    Sweep {
        /// The sweep key, e.g. `sweep."mesh.nx"`.
        key: String,
        /// The swept value.
        value: String,
        /// Why the overridden case cannot be read.
        message: String,
    },
    /// The file cannot be read.
    #[error("cannot read {}: {message}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The system's message.
        message: String,
    },
}

/// One analysis, or a sweep of analyses. Fields mirror the file's sections.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// Free-text title.
    pub title: String,
    /// Named materials.
    pub materials: BTreeMap<String, MaterialSpec>,
    /// The stacking.
    pub laminate: LaminateSpec,
    /// Kind of surface and dimensions.
    pub geometry: GeometrySpec,
    /// Edge conditions.
    pub boundary: BoundarySpec,
    /// Mesh density (optional).
    #[serde(default)]
    pub mesh: MeshSpec,
    /// Piston theory.
    pub aero: AeroSpec,
    /// Modal basis (optional).
    #[serde(default)]
    pub modes: ModesSpec,
    /// Shells of revolution (optional).
    #[serde(default)]
    pub shell: ShellSpec,
    /// The flutter criterion (optional).
    #[serde(default)]
    pub flutter: FlutterSpec,
    /// The prestress (optional): a temperature change and in-plane loads.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prestress: Option<PrestressSpec>,
    /// Swept keys; expanded by [`plan()`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sweep: Option<SweepSpec>,
    /// Reference results for regression.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub expected: Option<ExpectedSpec>,
}

/// Reads and validates a case file.
pub fn load_case(path: &Path) -> Result<Case, CaseError> {
    let src = std::fs::read_to_string(path).map_err(|e| CaseError::Io {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    Case::from_toml_str(&src).map_err(|e| match e {
        CaseError::Parse { message } => CaseError::Parse {
            message: format!("{}: {message}", path.display()),
        },
        e => e,
    })
}

impl Case {
    /// Parses and validates a case (sweep keys in file order).
    pub fn from_toml_str(src: &str) -> Result<Self, CaseError> {
        let case = Self::parse(src)?;
        case.validate()?;
        Ok(case)
    }

    /// Parses without validating.
    pub fn parse(src: &str) -> Result<Self, CaseError> {
        let mut case: Case = toml::from_str(src).map_err(|e| CaseError::Parse {
            message: e.to_string(),
        })?;
        if let Some(s) = &mut case.sweep {
            s.reorder(&order::sweep_key_order(src));
        }
        Ok(case)
    }

    /// Every rule of case-format.md; with a sweep, every point is checked.
    pub fn validate(&self) -> Result<(), CaseError> {
        match self.sweep {
            None => self.validate_point(),
            Some(_) => plan(self).map(drop),
        }
    }

    /// The rules of one analysis; `sweep` is ignored.
    pub(crate) fn validate_point(&self) -> Result<(), CaseError> {
        if self.title.trim().is_empty() {
            return Err(check::invalid("title", "\"\"", "a non-empty string"));
        }
        if self.materials.is_empty() {
            return Err(check::invalid(
                "materials",
                "nothing",
                "at least one [materials.NAME] table",
            ));
        }
        for (name, m) in &self.materials {
            m.to_material(name)?;
        }
        self.laminate()?;
        let kind = self.geometry.kind;
        self.geometry.validate()?;
        self.boundary.validate(kind)?;
        self.mesh.validate()?;
        self.aero.validate()?;
        self.modes.validate()?;
        self.shell.validate(kind)?;
        self.flutter.validate()?;
        if let Some(p) = &self.prestress {
            let expands = self
                .materials
                .values()
                .any(|m| m.alpha1 != 0.0 || m.alpha2 != 0.0);
            p.validate(kind, expands)?;
        }
        if kind.is_revolution() {
            let model = self.circumferential_model();
            // A ring is one element row along the generator, the harmonic exact around it.
            if model.is_ring()
                && let Some(ny) = self.mesh.ny.filter(|&ny| ny != 1)
            {
                return Err(check::invalid(
                    "mesh.ny",
                    ny,
                    format!(
                        "1 (or absent) for shell.circumferential_model = {} (a ring has no circumferential mesh)",
                        check::quoted(model.name())
                    ),
                ));
            }
            // The symmetric strip and the one standing family carry flow along the generator
            // only (the core's check and message).
            model.check_flow_angle(self.aero.flow_angle_deg)?;
        }
        self.expected
            .as_ref()
            .map_or(Ok(()), ExpectedSpec::validate)
    }

    /// The circumferential model this analysis is solved with (`sweep` ignored): the
    /// given one ([`ShellSpec::model`]), except that `harmonic` on a mirror-symmetric wall
    /// ([`aeroshell::laminate::Abd::is_reflection_symmetric`], where it is one standing
    /// family) in flow at an angle to the generator is `harmonic_pair`, the exact model
    /// that carries that flow. [`plan()`] also writes `harmonic_pair` into every such
    /// point of a sweep whose flow angles are not all along the generator.
    pub fn circumferential_model(&self) -> CircumferentialModel {
        self.resolved_model(!aeroshell::model::along_generator(self.aero.flow_angle_deg))
    }

    /// [`Case::circumferential_model`] when some analysis of the case (`off_axis`) has
    /// flow at an angle to the generator.
    pub(crate) fn resolved_model(&self, off_axis: bool) -> CircumferentialModel {
        let model = self.shell.model();
        let mirror = || {
            self.laminate()
                .is_ok_and(|l| l.abd().is_reflection_symmetric())
        };
        if model == CircumferentialModel::Harmonic
            && off_axis
            && self.geometry.kind.is_revolution()
            && mirror()
        {
            CircumferentialModel::HarmonicPair
        } else {
            model
        }
    }

    /// The core laminate.
    pub fn laminate(&self) -> Result<Laminate, CaseError> {
        self.laminate.build(&self.materials)
    }

    /// The case as a TOML table (defaults filled in).
    pub(crate) fn to_table(&self) -> Result<toml::Table, CaseError> {
        toml::Table::try_from(self).map_err(|e| CaseError::Parse {
            message: e.to_string(),
        })
    }
}

#[cfg(test)]
mod tests;
