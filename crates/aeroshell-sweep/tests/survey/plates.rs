//! Rectangular plates against the Ritz solution for a general laminate
//! (`aeroshell_reference::ritz_plate::PlateRitz`, 18 × 18 functions per field, its lowest
//! 90 modes, the lowest `trusted_fraction` of them trusted as in the core) by the
//! reference's required-damping march: 72 plates of the seed's boron–epoxy (Table 2:
//! E1 = 31e6, E2 = 2.7e6, G12 = 0.75e6, ν12 = 0.28, ρ = 0.192e-3; a = 10 along x,
//! h = 0.1), layups [(0/90)2]s, [(±45)2]s, [(±30)2]s and the unsymmetric [0/90] (B ≠ 0),
//! widths b = 5, 10, 20, all edges simply supported or clamped, flow at ψ = 0, 30, 60°
//! from x; each on its default mesh, at the survey's g. Asserts every β_g within 0.5 %
//! of the reference or flagged (`Tally::add`).

use super::{Orthotropic, Tally, floats, reference, run};
use aeroshell::flutter::FlutterOptions;
use aeroshell_reference::ritz_plate::PlateRitz;

/// The seed's boron–epoxy.
const BORON: Orthotropic = Orthotropic {
    name: "boron",
    e1: 31e6,
    e2: 2.7e6,
    g12: 0.75e6,
    nu12: 0.28,
    rho: 0.192e-3,
};
const A: f64 = 10.0;
const H: f64 = 0.1;
/// Flow angles of each plate's sweep.
const PSI: [f64; 3] = [0.0, 30.0, 60.0];
/// Ritz functions per direction and field. The full Ritz space coalesces spuriously among
/// its poorly resolved top modes (`under_resolved_full_space_coalesces_spuriously`: a
/// [0/90] square plate's first coalescence of strength ≥ 1e-4 at 253, 517, 253, 365
/// with 10, 14, 18, 22 terms), so the reference keeps the lowest `MODES` of 18² functions per field and, as
/// the core, trusts the lowest `trusted_fraction` of them.
const TERMS: usize = 18;
/// Ritz modes kept (the core's mode-count loop converges on 27–90 for these plates).
const MODES: usize = 90;

/// Ply angles, bottom first.
fn layups() -> [(&'static str, Vec<f64>); 4] {
    [
        (
            "[(0/90)2]s",
            vec![0.0, 90.0, 0.0, 90.0, 90.0, 0.0, 90.0, 0.0],
        ),
        (
            "[(±45)2]s",
            vec![45.0, -45.0, 45.0, -45.0, -45.0, 45.0, -45.0, 45.0],
        ),
        (
            "[(±30)2]s",
            vec![30.0, -30.0, 30.0, -30.0, -30.0, 30.0, -30.0, 30.0],
        ),
        ("[0/90]", vec![0.0, 90.0]),
    ]
}

/// The case: the plate `b` wide of plies `angles` with `edges`, swept over the flow angles.
fn case(angles: &[f64], b: f64, edges: &str) -> String {
    format!(
        r#"
title = "survey plate"
{tables}[geometry]
kind = "plate"
length = {A}
width = {b}
[boundary]
edges = "{edges}"
[aero]
[sweep]
flow_angle_deg = [{psi}]
"#,
        tables = BORON.tables(angles, H),
        psi = floats(&PSI),
    )
}

/// Runs the survey at structural damping `g`, adding its points to `tally`.
pub fn survey(tally: &mut Tally, g: f64) {
    let trusted = FlutterOptions::default().trusted_fraction;
    for (name, angles) in &layups() {
        let wall = BORON.wall(angles, H);
        for (edges, clamped) in [("simply_supported", false), ("clamped", true)] {
            for b in [5.0, 10.0, 20.0] {
                for p in &run(&case(angles, b, edges), g) {
                    let psi = p.params.get("flow_angle_deg").unwrap();
                    let ritz = PlateRitz::new(&wall, A, b, clamped, TERMS, psi);
                    let r = reference(p, |beta_max, samples| {
                        ritz.required_damping(
                            &wall,
                            psi,
                            Some(MODES),
                            trusted,
                            g,
                            beta_max,
                            samples,
                        )
                    });
                    tally.add(&format!("{name} {edges} {A}×{b} ψ = {psi}°"), p, r);
                }
            }
        }
    }
}
