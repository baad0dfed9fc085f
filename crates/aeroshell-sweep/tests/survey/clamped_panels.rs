//! Clamped curved panels against the curved-panel Ritz solution
//! (`aeroshell_reference::ritz_plate::PlateRitz::curved`: Jacobi polynomials for u, v, w,
//! Sanders–Koiter on the flat metric with constant curvatures, any laminate; its 90
//! lowest modes, the lowest `trusted_fraction` of them trusted as in the core) by the
//! reference's required-damping march: 64 panels of the seed's Table 5 AS4
//! graphite–epoxy, a = 10 along the flow, layups [0/90]s, [0/90] (B ≠ 0), [45/−45]s and
//! [45/−45] (B16, B26 ≠ 0), h = 0.1 and 0.02, R = 20 and 200, b = 5 and 10; cylindrical
//! (axis along the flow) and doubly curved with R1 = R2 = R; each on its default mesh, at
//! the survey's g. A reference whose β_g moves by more than 0.1 % between 18 and 22
//! functions per field and direction is not used (thin, deep panels carry up to ≈ 9
//! half-waves across). Asserts every other β_g within 0.5 % of the reference or flagged
//! (`Tally::add`).

use super::panels::{A, AS4, case, geometry};
use super::{Tally, reference, rel, run};
use aeroshell::flutter::FlutterOptions;
use aeroshell_reference::required_damping::GBoundary;
use aeroshell_reference::ritz_plate::PlateRitz;

/// Widths of each panel's sweep.
const WIDTHS: [f64; 2] = [5.0, 10.0];
/// Ritz functions per field and direction, and the check of convergence in them.
const P: [usize; 2] = [18, 22];
/// Modes of the Ritz search.
const MODES: usize = 90;

/// Ply angles, bottom first.
fn layups() -> [(&'static str, Vec<f64>); 4] {
    [
        ("[0/90]s", vec![0.0, 90.0, 90.0, 0.0]),
        ("[0/90]", vec![0.0, 90.0]),
        ("[45/-45]s", vec![45.0, -45.0, -45.0, 45.0]),
        ("[45/-45]", vec![45.0, -45.0]),
    ]
}

/// Runs the survey at structural damping `g`, adding its points to `tally`.
pub fn survey(tally: &mut Tally, g: f64) {
    let trusted = FlutterOptions::default().trusted_fraction;
    for spherical in [false, true] {
        for (name, angles) in &layups() {
            for h in [0.1, 0.02] {
                let wall = AS4.wall(angles, h);
                for r in [20.0, 200.0] {
                    for p in &run(&case(angles, h, r, spherical, "clamped", &WIDTHS), g) {
                        let b = p.params.get("geometry.width").unwrap();
                        let (geom, kind) = geometry(spherical, b, r);
                        let label = format!("clamped {kind} {name} h {h} R {r} {A}×{b}");
                        let [coarse, fine] = P.map(|n| {
                            let ritz = PlateRitz::curved(&wall, &geom, true, n, 0.0);
                            reference(p, |beta_max, samples| {
                                ritz.required_damping(
                                    &wall,
                                    0.0,
                                    Some(MODES),
                                    trusted,
                                    g,
                                    beta_max,
                                    samples,
                                )
                            })
                        });
                        match (&coarse, &fine) {
                            (Some(x), Some(y)) if rel(x.beta_g, y.beta_g).abs() < 1e-3 => {
                                tally.add(&label, p, fine)
                            }
                            (None, None) => tally.add(&label, p, None),
                            _ => {
                                let bg = |r: &Option<_>| r.as_ref().map(|r: &GBoundary| r.beta_g);
                                tally.skip(
                                    &label,
                                    p,
                                    &format!(
                                        "not converged in p: β_g {:?} with {:?} functions",
                                        [bg(&coarse), bg(&fine)],
                                        P
                                    ),
                                )
                            }
                        }
                    }
                }
            }
        }
    }
}
