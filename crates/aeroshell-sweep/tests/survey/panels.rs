//! Simply supported curved panels against the exact double-Fourier solution
//! (`aeroshell_reference::ritz_panel`: Sanders–Koiter, cross-ply walls, Galerkin over
//! m = 1…20 per n = 1…12) by the reference's required-damping march
//! (`required_damping::panel_required_damping`: β_g the least over n): 72 panels of the
//! seed's Table 5 AS4 graphite–epoxy (E1 = 21e6, E2 = 1.4e6, G12 = 0.6e6, ν12 = 0.3,
//! ρ = 0.1475e-3), a = 10 along the flow, layups [0/90]s, [0/90] (B ≠ 0) and [0], h = 0.1
//! and 0.02, R = 20 and 200, b = 5, 10, 20; cylindrical (axis along the flow) and doubly
//! curved with R1 = R2 = R (the reference's constant-curvature metric, A1 = A2 = 1); each
//! on its default mesh, at the survey's g. Asserts every β_g within 0.5 % of the
//! reference or flagged (`Tally::add`).

use super::{Orthotropic, Tally, floats, reference, run};
use aeroshell_reference::required_damping::panel_required_damping;
use aeroshell_reference::ritz_panel::PanelGeom;

/// The seed's Table 5 AS4 graphite–epoxy.
pub const AS4: Orthotropic = Orthotropic {
    name: "as4",
    e1: 21e6,
    e2: 1.4e6,
    g12: 0.6e6,
    nu12: 0.3,
    rho: 0.1475e-3,
};
pub const A: f64 = 10.0;
/// Widths of each panel's sweep.
const WIDTHS: [f64; 3] = [5.0, 10.0, 20.0];
/// Fourier terms: n = 1…12 across the flow, m = 1…20 along it (converged to < 1e-5:
/// `ritz_panel::tests`).
const NMAX: usize = 12;
const MMAX: usize = 20;

/// Ply angles, bottom first.
fn layups() -> [(&'static str, Vec<f64>); 3] {
    [
        ("[0/90]s", vec![0.0, 90.0, 90.0, 0.0]),
        ("[0/90]", vec![0.0, 90.0]),
        ("[0]", vec![0.0]),
    ]
}

/// The case: the panel of plies `angles`, thickness `h`, radius `r` with all edges
/// `edges`, swept over the widths `widths` (cylindrical, or doubly curved R1 = R2 = r).
pub fn case(
    angles: &[f64],
    h: f64,
    r: f64,
    spherical: bool,
    edges: &str,
    widths: &[f64],
) -> String {
    let geometry = if spherical {
        format!("kind = \"doubly_curved_panel\"\nradius_x = {r:.1}\nradius_y = {r:.1}")
    } else {
        format!("kind = \"cylindrical_panel\"\nradius = {r:.1}")
    };
    format!(
        r#"
title = "survey panel"
{tables}[geometry]
{geometry}
length = {A:.1}
width = 10.0
[boundary]
edges = "{edges}"
[aero]
[sweep]
"geometry.width" = [{widths}]
"#,
        tables = AS4.tables(angles, h),
        widths = floats(widths),
    )
}

/// The reference's shallow panel of width `b` for a survey point, and its label.
pub fn geometry(spherical: bool, b: f64, r: f64) -> (PanelGeom, &'static str) {
    if spherical {
        (PanelGeom::spherical(A, b, r), "doubly curved")
    } else {
        (PanelGeom::cylindrical(A, b, r), "cylindrical")
    }
}

/// Runs the survey at structural damping `g`, adding its points to `tally`.
pub fn survey(tally: &mut Tally, g: f64) {
    for spherical in [false, true] {
        for (name, angles) in &layups() {
            for h in [0.1, 0.02] {
                let wall = AS4.wall(angles, h);
                for r in [20.0, 200.0] {
                    let src = case(angles, h, r, spherical, "simply_supported", &WIDTHS);
                    for p in &run(&src, g) {
                        let b = p.params.get("geometry.width").unwrap();
                        let (geom, kind) = geometry(spherical, b, r);
                        let reference = reference(p, |beta_max, samples| {
                            panel_required_damping(&wall, &geom, NMAX, MMAX, g, beta_max, samples)
                                .map(|(_, boundary)| boundary)
                        });
                        tally.add(&format!("{kind} {name} h {h} R {r} {A}×{b}"), p, reference);
                    }
                }
            }
        }
    }
}
