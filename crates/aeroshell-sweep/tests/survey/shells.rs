//! Shells of revolution against the Ritz solution along the generator (exact cos nθ,
//! `aeroshell_reference::ritz_shell`, 28 functions per field, the lowest
//! `trusted_fraction` of its modes trusted as in the core) by the reference's
//! required-damping march (`required_damping::shell_required_damping`): 120 cones and
//! cylinders ([0/90/0] T300 and aluminium walls, h = 1.5 mm, generator 0.3 m, small-end
//! radius 0.15 m, semi-vertex angle 0–75°, n = 1, 2, 3, 5, 8, both ends simply supported
//! or clamped), each on the default model (the ring, `harmonic`: one standing family on
//! these mirror-symmetric walls), at the survey's g. Asserts every β_g within 0.5 % of the
//! reference or flagged (`Tally::add`). Where `shells::cone_survey_against_ritz` (core)
//! validates a model and what the check takes, this validates the check end to end.

use super::{Tally, floats, reference, run};
use aeroshell::flutter::FlutterOptions;
use aeroshell_reference::Wall;
use aeroshell_reference::required_damping::shell_required_damping;
use aeroshell_reference::ritz_shell::ShellGeom;

/// Semi-vertex angles (degrees) and wave numbers of the survey.
const ALPHAS: [f64; 6] = [0.0, 15.0, 30.0, 45.0, 60.0, 75.0];
const NS: [usize; 5] = [1, 2, 3, 5, 8];
/// Ritz terms per displacement (the first coalescence converged to < 1e-5 by 28:
/// `converged_in_terms`).
const TERMS: usize = 28;

/// One wall: its `[materials]`/`[laminate]` TOML and the Ritz reference's wall.
struct WallCase {
    name: &'static str,
    toml: &'static str,
    wall: Wall,
}

fn walls() -> [WallCase; 2] {
    [
        WallCase {
            name: "[0/90/0] T300",
            toml: include_str!("../fixtures/t300_wall.toml"),
            wall: Wall::from_plies(
                181e9,
                10.3e9,
                7.17e9,
                0.28,
                1600.0,
                &[0.0, 90.0, 0.0],
                0.0015,
            ),
        },
        WallCase {
            name: "aluminium",
            toml: r#"
[materials.al]
e1 = 70e9
e2 = 70e9
g12 = 26.923076923076923e9
nu12 = 0.3
rho = 2700.0
[laminate]
material = "al"
angles_deg = [0]
thickness = 0.0015
"#,
            wall: Wall::isotropic(70e9, 0.3, 2700.0, 0.0015),
        },
    ]
}

/// The case: `wall` on the survey's cone, swept over the semi-vertex angles and n.
fn case(wall: &WallCase, edges: &str) -> String {
    let ns: Vec<String> = NS.iter().map(|n| n.to_string()).collect();
    format!(
        r#"
title = "survey: {name}, {edges}"
{toml}
[geometry]
kind = "cone"
length = 0.3
radius = 0.15
semi_vertex_deg = 0.0
[boundary]
edges = "{edges}"
[aero]
[shell]
[sweep]
"geometry.semi_vertex_deg" = [{alphas}]
n = [{ns}]
"#,
        name = wall.name,
        toml = wall.toml,
        alphas = floats(&ALPHAS),
        ns = ns.join(", "),
    )
}

/// Runs the survey at structural damping `g`, adding its points to `tally`.
pub fn survey(tally: &mut Tally, g: f64) {
    let trusted = FlutterOptions::default().trusted_fraction;
    for wall in &walls() {
        for (edges, clamped) in [("simply_supported", false), ("clamped", true)] {
            for p in &run(&case(wall, edges), g) {
                let alpha = p.params.get("geometry.semi_vertex_deg").unwrap();
                let n = p.params.get("n").unwrap() as usize;
                let geom = ShellGeom {
                    length: 0.3,
                    r1: 0.15,
                    semi_vertex_deg: alpha,
                    clamped,
                };
                let reference = reference(p, |beta_max, samples| {
                    shell_required_damping(
                        &wall.wall, &geom, n, TERMS, trusted, g, beta_max, samples,
                    )
                });
                tally.add(
                    &format!("{} {edges} {alpha}° n = {n}", wall.name),
                    p,
                    reference,
                );
            }
        }
    }
}
