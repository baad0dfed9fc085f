//! What prestresses a structure: a temperature change and applied loads, and whether
//! their membrane state is solved for or taken as the uniform membrane state.

use crate::error::{Error, Result};
use crate::surface::Surface;

/// How the membrane resultants of a [`Prestress`] are found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PrestressState {
    /// A linear static solve on the structure's own mesh and edge conditions: K u = f
    /// for the thermal and applied loads, N = A ε + B κ − N_T at every Gauss point. The
    /// edges decide the state: `clamped` and `simply_supported_immovable` hold a thermal
    /// expansion, `simply_supported` (S2) only its tangential part, the movable
    /// conditions none. A shell of revolution is solved as its axisymmetric (n = 0)
    /// state along the generator mesh with the end conditions, whatever its
    /// circumferential model.
    #[default]
    Solved,
    /// The uniform membrane state of the loads, no solve (the assumption of the
    /// classical closed forms): N = (nx, ny, nxy) − N_T on a plate or panel (the thermal
    /// expansion fully held in the plane), the membrane resultants of the axial load and
    /// the pressure on a shell of revolution (and N22 = −p R of a cylindrical, N11 =
    /// N22 = −p R/2 of a spherical panel), without the bending of the supports. A heated
    /// shell of revolution grows radially without hoop force; ends that both hold u hold
    /// its meridional expansion (N11 = −E α h ΔT on an isotropic cylinder).
    Membrane,
}

impl PrestressState {
    /// Every state, in the order the case-file docs list them.
    pub const ALL: [Self; 2] = [Self::Solved, Self::Membrane];

    /// The state of case-file name `name` (errors name `key`).
    pub fn parse(key: &str, name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|s| s.name() == name)
            .ok_or_else(|| Error::invalid(key, format!("\"{name}\""), "one of solved, membrane"))
    }

    /// The case-file name.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Self::Solved => "solved",
            Self::Membrane => "membrane",
        }
    }
}

/// A linear prestress: a temperature change from the stress-free state and dead loads.
/// Resultants are forces per unit length, compression negative; x is α1 (the direction
/// the flow angle is measured from), y is α2. Everything scales together: the buckling
/// factor μ multiplies the whole prestress.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Prestress {
    /// Uniform temperature change ΔT (the plies need `alpha1`, `alpha2`).
    pub delta_t: f64,
    /// Through-thickness gradient dT/dz, z from the mid-surface towards +w (outward):
    /// ΔT(z) = `delta_t` + `delta_t_gradient` z.
    pub delta_t_gradient: f64,
    /// Normal resultant N11 applied on the α1 edges (x0, x1) of a plate or panel.
    pub nx: f64,
    /// Normal resultant N22 applied on the α2 edges (y0, y1) of a plate or panel.
    pub ny: f64,
    /// Shear resultant N12 applied on all four edges of a plate or panel.
    pub nxy: f64,
    /// Shells of revolution: the axial force per unit circumference of the small end
    /// (α1 = 0), applied at both ends (total axial force 2π r1 · `axial_load`; on a cone
    /// N11 = r1 `axial_load` / (r cos α) without pressure).
    pub axial_load: f64,
    /// External pressure, a dead load on the +w face (pushing along −w): the lateral
    /// pressure only (add `axial_load` = −p r1/2 for the end thrust of a closed
    /// cylinder). On a cone its axial resultant is carried to the large end as a
    /// membrane traction there.
    pub pressure: f64,
    /// Solved (default) or membrane state.
    pub state: PrestressState,
}

impl Prestress {
    /// A uniform temperature change ΔT.
    pub fn thermal(delta_t: f64) -> Self {
        Self {
            delta_t,
            ..Self::default()
        }
    }

    /// Edge resultants (nx, ny, nxy) on a plate or panel.
    pub fn edge_loads(nx: f64, ny: f64, nxy: f64) -> Self {
        Self {
            nx,
            ny,
            nxy,
            ..Self::default()
        }
    }

    /// An axial load per unit circumference on a shell of revolution.
    pub fn axial(axial_load: f64) -> Self {
        Self {
            axial_load,
            ..Self::default()
        }
    }

    /// This prestress with its state `state`.
    pub fn with_state(self, state: PrestressState) -> Self {
        Self { state, ..self }
    }

    /// Every load multiplied by `factor` (the state is linear in them).
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            delta_t: factor * self.delta_t,
            delta_t_gradient: factor * self.delta_t_gradient,
            nx: factor * self.nx,
            ny: factor * self.ny,
            nxy: factor * self.nxy,
            axial_load: factor * self.axial_load,
            pressure: factor * self.pressure,
            state: self.state,
        }
    }

    /// True when a temperature change is given.
    pub fn is_thermal(&self) -> bool {
        self.delta_t != 0.0 || self.delta_t_gradient != 0.0
    }

    /// True when nothing is loaded.
    pub fn is_zero(&self) -> bool {
        self.named().iter().all(|(_, v)| *v == 0.0)
    }

    /// The loads by their case-file names.
    pub fn named(&self) -> [(&'static str, f64); 7] {
        [
            ("delta_t", self.delta_t),
            ("delta_t_gradient", self.delta_t_gradient),
            ("nx", self.nx),
            ("ny", self.ny),
            ("nxy", self.nxy),
            ("axial_load", self.axial_load),
            ("pressure", self.pressure),
        ]
    }

    /// The non-zero loads as `name = value, …` (for messages).
    pub(crate) fn describe(&self) -> String {
        let given: Vec<String> = self
            .named()
            .iter()
            .filter(|(_, v)| *v != 0.0)
            .map(|(k, v)| format!("{k} = {v}"))
            .collect();
        if given.is_empty() {
            "no load".into()
        } else {
            given.join(", ")
        }
    }

    /// Checks the loads for the structure's `surface` (errors name `prestress.<key>`):
    /// every value finite; nx, ny, nxy on plates and panels only, axial_load on shells of
    /// revolution only; a membrane state of a pressure needs a membrane that carries it
    /// (not a plate, not a doubly curved panel of unequal curvatures).
    pub(crate) fn validate(&self, surface: &dyn Surface) -> Result<()> {
        for (k, v) in self.named() {
            if !v.is_finite() {
                return Err(Error::invalid(format!("prestress.{k}"), v, "finite"));
            }
        }
        if surface.is_revolution() {
            for (k, v) in [("nx", self.nx), ("ny", self.ny), ("nxy", self.nxy)] {
                if v != 0.0 {
                    return Err(Error::invalid(
                        format!("prestress.{k}"),
                        v,
                        "0 on a cylinder or cone (give axial_load and pressure)",
                    ));
                }
            }
        } else if self.axial_load != 0.0 {
            return Err(Error::invalid(
                "prestress.axial_load",
                self.axial_load,
                "0 on a plate or panel (give the edge resultants nx, ny, nxy)",
            ));
        }
        if self.state == PrestressState::Membrane && self.pressure != 0.0 {
            let (l1, l2) = surface.extent();
            let m = surface.metric(0.5 * l1, 0.5 * l2);
            let carried = (m.k1 == 0.0) != (m.k2 == 0.0) || (m.k1 != 0.0 && m.k1 == m.k2);
            if !carried {
                return Err(Error::invalid(
                    "prestress.pressure",
                    self.pressure,
                    "0 in a membrane state of a plate or of a doubly curved panel of unequal \
                     curvatures (no uniform membrane carries it; use state = solved)",
                ));
            }
        }
        Ok(())
    }
}
