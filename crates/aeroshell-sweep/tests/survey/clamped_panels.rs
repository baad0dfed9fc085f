//! Clamped curved panels against the curved-panel Ritz solution
//! (`aeroshell_reference::ritz_plate::curved_*`: Jacobi polynomials for u, v, w,
//! Sanders–Koiter on the flat metric with constant curvatures, any laminate; β_cr its
//! first coalescence of strength at least the core's `min_strength` among the lowest
//! `trusted_fraction` of its 90 lowest modes): 64 panels of the seed's Table 5 AS4
//! graphite–epoxy, a = 10 along the flow, layups [0/90]s, [0/90] (B ≠ 0), [45/−45]s and
//! [45/−45] (B16, B26 ≠ 0), h = 0.1 and 0.02, R = 20 and 200, b = 5 and 10; cylindrical
//! (axis along the flow) and doubly curved with R1 = R2 = R. A reference whose β_cr moves
//! by more than 0.1 % between 18 and 22 functions per field and direction is not used
//! (thin, deep panels carry up to ≈ 9 half-waves across), nor one whose β_cr moves when
//! `min_strength` is taken 10 % lower or higher: its first coalescence's strength sits
//! at the threshold, where β_cr jumps (a [45/−45] shallow spherical 10 × 5 panel, R = 200,
//! h = 0.1: pair 10–11 of strength 1.002e-4 in the Ritz at 375.5; the FE's 9.7e-5 and
//! 9.96e-5 on 24 × 12 and 32 × 16, 1.002e-4 on 48 × 24, so β_cr 733 or 375.5).

use super::panels::{A, AS4, case, geometry};
use super::{Tally, run};
use aeroshell::flutter::FlutterOptions;
use aeroshell_reference::ritz_plate::curved_flutter_at_least;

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

/// Runs the survey, adding its points to `tally`.
pub fn survey(tally: &mut Tally) {
    let o = FlutterOptions::default();
    for spherical in [false, true] {
        for (name, angles) in &layups() {
            for h in [0.1, 0.02] {
                let wall = AS4.wall(angles, h);
                for r in [20.0, 200.0] {
                    for p in &run(&case(angles, h, r, spherical, "clamped", &WIDTHS)) {
                        let b = p.params.get("geometry.width").unwrap();
                        let (g, kind) = geometry(spherical, b, r);
                        let label = format!("clamped {kind} {name} h {h} R {r} {A}×{b}");
                        let beta = P.map(|n| {
                            curved_flutter_at_least(
                                &wall,
                                &g,
                                true,
                                n,
                                0.0,
                                Some(MODES),
                                o.min_strength,
                                o.trusted_fraction,
                            )
                            .map(|c| c.beta)
                        });
                        // β_cr jumps where the first coalescence's strength sits at the
                        // threshold: such a point has no well-defined value.
                        let at = |f: f64| {
                            curved_flutter_at_least(
                                &wall,
                                &g,
                                true,
                                P[1],
                                0.0,
                                Some(MODES),
                                f * o.min_strength,
                                o.trusted_fraction,
                            )
                            .map(|c| c.beta)
                        };
                        match beta {
                            [Some(x), Some(y)] if ((y - x) / y).abs() < 1e-3 => {
                                let edge = [at(0.9), at(1.1)];
                                if edge
                                    .iter()
                                    .all(|b| b.is_some_and(|b| ((b - y) / y).abs() < 1e-3))
                                {
                                    tally.add(&label, p, y)
                                } else {
                                    println!(
                                        "{label}: reference at the strength threshold: {y:.5e}, at 0.9 and 1.1 × min_strength {edge:?}"
                                    );
                                    tally.skip(&label, p)
                                }
                            }
                            _ => {
                                println!("{label}: reference not converged in p: {beta:?}");
                                tally.skip(&label, p)
                            }
                        }
                    }
                }
            }
        }
    }
}
