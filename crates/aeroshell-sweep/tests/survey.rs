//! Sweep-level survey against the Ritz solution along the generator (exact cos nθ):
//! the case runner with its defaults — default strip, mode-count loop, mesh check — on
//! 120 shells of revolution ([0/90/0] T300 and aluminium walls, h = 1.5 mm, generator
//! 0.3 m, small-end radius 0.15 m, semi-vertex angle 0–75°, n = 1, 2, 3, 5, 8, both ends
//! simply supported or clamped). Every point must be within 0.5 % of Ritz (the mesh
//! check's tolerance) or flagged: `mesh_converged` or `mode_count_converged` false.
//! This validates the check end to end, where `shells::cone_survey_against_ritz` (core)
//! validates the default strip and what the check takes.
//!
//! Slow (minutes), so not in the default run; it runs with
//!   cargo test --release -p aeroshell-sweep --test survey -- --ignored
//! (`harness = false`: its own `main`, which does nothing without `--ignored`.)

use aeroshell_reference::Wall;
use aeroshell_reference::ritz_shell::{ShellGeom, shell_flutter};
use aeroshell_sweep::{Case, PointRecord, RunOptions, run_case};

/// Semi-vertex angles (degrees) and wave numbers of the survey.
const ALPHAS: [f64; 6] = [0.0, 15.0, 30.0, 45.0, 60.0, 75.0];
const NS: [usize; 5] = [1, 2, 3, 5, 8];
/// Ritz terms per displacement (β_cr converged to < 1e-5 by 28: `converged_in_terms`).
const TERMS: usize = 28;
/// The mesh check's tolerance.
const TOLERANCE: f64 = 5e-3;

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
            toml: r#"
[materials.t300]
e1 = 181e9
e2 = 10.3e9
g12 = 7.17e9
nu12 = 0.28
rho = 1600.0
[laminate]
material = "t300"
layup = "[0/90/0]"
thickness = 0.0015
"#,
            wall: Wall::from_plies(181e9, 10.3e9, 7.17e9, 0.28, 1600.0, &[0.0, 90.0, 0.0], 0.0015),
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
    let list = |v: &[String]| v.join(", ");
    let alphas: Vec<String> = ALPHAS.iter().map(|a| format!("{a:.1}")).collect();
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
        alphas = list(&alphas),
        ns = list(&ns),
    )
}

/// Flagged by the runner: a check that did not converge.
fn flagged(p: &PointRecord) -> bool {
    p.mesh_converged == Some(false) || p.mode_count_converged == Some(false)
}

fn main() {
    if !std::env::args().any(|a| a == "--ignored" || a == "--include-ignored") {
        println!("survey: skipped (slow; run with `-- --ignored`)");
        return;
    }
    let (mut total, mut within, mut flagged_n, mut worst) = (0, 0, 0, 0.0f64);
    let mut failures = Vec::new();
    for wall in &walls() {
        for (edges, clamped) in [("simply_supported", false), ("clamped", true)] {
            let src = case(wall, edges);
            let out = run_case(&Case::from_toml_str(&src).unwrap(), &RunOptions::default())
                .unwrap();
            for p in &out.points {
                let alpha = p.params.get("geometry.semi_vertex_deg").unwrap();
                let n = p.params.get("n").unwrap() as usize;
                let geom = ShellGeom {
                    length: 0.3,
                    r1: 0.15,
                    semi_vertex_deg: alpha,
                    clamped,
                };
                let Some(c) = shell_flutter(&wall.wall, &geom, n, TERMS) else {
                    continue;
                };
                total += 1;
                let err = p.beta_cr.map_or(f64::INFINITY, |b| (b - c.beta) / c.beta);
                let flag = flagged(p);
                println!(
                    "{} {edges} {alpha}° n = {n}: Ritz {:.5e}, sweep {:?} ({:+.3} %) on {}×{}, {}",
                    wall.name,
                    c.beta,
                    p.beta_cr,
                    100.0 * err,
                    p.mesh_nx,
                    p.mesh_ny,
                    if flag { "flagged" } else { "converged" }
                );
                if flag {
                    flagged_n += 1;
                } else if err.abs() < TOLERANCE {
                    within += 1;
                    worst = worst.max(err.abs());
                } else {
                    failures.push(format!(
                        "{} {edges} {alpha}° n = {n}: {:?} vs Ritz {:.5e} ({:+.3} %), not flagged",
                        wall.name,
                        p.beta_cr,
                        c.beta,
                        100.0 * err
                    ));
                }
            }
        }
    }
    println!(
        "survey: {total} points, {within} converged within {:.3} % of Ritz, {flagged_n} flagged",
        100.0 * worst
    );
    assert!(failures.is_empty(), "{failures:#?}");
}
