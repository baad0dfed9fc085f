//! The seed's Table 5 panels through the case runner, as a user runs them
//! (`cases/table5_*.toml`, every default: mesh, mode-count loop, mesh check), against the
//! independent curved Ritz solution (`aeroshell_reference::ritz_plate::curved_*`).

use super::support::first_point;
use aeroshell_reference::Wall;
use aeroshell_reference::ritz_panel::PanelGeom;
use aeroshell_reference::ritz_plate::{curved_flutter_at_least, curved_frequencies};
use aeroshell_sweep::{Case, PointRecord, RunOptions, run_case};

/// Clamped AS4/3501-6 panels a = b = 10, R = 200, h = 0.01 (the case files' data): the
/// case's β_cr within 0.5 % of the Ritz's first coalescence of strength ≥ 1e-4 among the
/// lowest 2/3 of its 90 lowest modes (18 functions per field and direction: converged to
/// 3e-6), on the same pair, and its four lowest frequencies within 1e-3 (observed ≤ 2.4e-4).
/// The cases' spherical panels use the exact sphere metric and the reference is shallow
/// (a/R = 0.05: ≈ 1e-4 in frequency). Observed β_cr, all four weak (strength 2e-4 to 3e-3)
/// and so checked on 26² and 39² meshes: cylindrical [0/90] +0.004 %, [45/−45] +0.004 %,
/// spherical [0/90] +0.026 %, [45/−45] +0.171 % (the default 17 × 17 meshes: −0.08, +0.13,
/// −0.01, +0.57 %).
#[test]
fn table5_cases_match_the_curved_ritz() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cases");
    for (file, spherical, angles) in [
        ("table5_cylindrical_panel_0090", false, &[0.0, 90.0][..]),
        ("table5_cylindrical_panel_pm45", false, &[45.0, -45.0][..]),
        ("table5_spherical_panel_0090", true, &[0.0, 90.0][..]),
        ("table5_spherical_panel_pm45", true, &[45.0, -45.0][..]),
    ] {
        let src = std::fs::read_to_string(format!("{dir}/{file}.toml")).unwrap();
        let p = first_point(&src);
        let wall = Wall::from_plies(21.0e6, 1.4e6, 0.6e6, 0.3, 0.1475e-3, angles, 0.01);
        let g = if spherical {
            PanelGeom::spherical(10.0, 10.0, 200.0)
        } else {
            PanelGeom::cylindrical(10.0, 10.0, 200.0)
        };
        let rf = curved_frequencies(&wall, &g, true, 18, 4);
        let c =
            curved_flutter_at_least(&wall, &g, true, 18, 0.0, Some(90), 1e-4, 2.0 / 3.0).unwrap();
        let beta = p.beta_cr.unwrap();
        let err = beta / c.beta - 1.0;
        println!(
            "{file}: {}, Ritz {:.6e} {:?}: {:+.3} %",
            describe(&p),
            c.beta,
            c.pair,
            100.0 * err
        );
        assert!(err.abs() < 5e-3, "{file}: {beta} against {}", c.beta);
        assert_eq!(p.coalescing_modes, Some([c.pair.0 + 1, c.pair.1 + 1]));
        let fe = p.frequencies_rad_s.as_ref().unwrap();
        for (f, r) in fe.iter().zip(&rf) {
            assert!((f / r - 1.0).abs() < 1e-3, "{file}: {fe:?} against {rf:?}");
        }
    }
}

/// The seed's flow-angle panels (`cases/fig18_*`, `cases/fig19_*`: clamped AS4/3501-6,
/// a = b = 10, R = 200, h = 0.01, ψ = 0, 30, 45, 60, 90°) through the case runner against
/// the curved Ritz at each angle (18 functions, 90 modes, as above; no symmetry split
/// off the axes), within 0.5 % — of its first coalescence of strength ≥ 1e-4, or, where
/// that one's strength is within 10 % of the threshold, of the first one of strength
/// ≥ 1.1e-4 (β_cr jumps there). The spherical panel's reference is the shallow one.
/// Observed: Fig. 18 −0.12, −0.11, −0.11, −0.12, −0.12 % (ψ = 0 … 90°; pair 20–21 at
/// ψ ≥ 30°, strength ≈ 1.1e-4), Fig. 19 −0.10, −0.20, −0.21, −0.10, −0.10 %. Before the
/// mode-count loop verified its agreements on twice the modes, Fig. 19 at ψ = 30° was
/// +41 % (agreed at 27 modes, trusting 18, on modes 3–4; pair 21–22 comes first).
#[test]
fn flow_angle_cases_match_the_curved_ritz() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cases");
    for (file, spherical) in [
        ("fig18_cylindrical_panel_flow_angle", false),
        ("fig19_spherical_panel_flow_angle", true),
    ] {
        let src = std::fs::read_to_string(format!("{dir}/{file}.toml")).unwrap();
        let case = Case::from_toml_str(&src).unwrap();
        let out = run_case(&case, &RunOptions::default()).unwrap();
        let angles = layup_angles(&src);
        let wall = Wall::from_plies(21.0e6, 1.4e6, 0.6e6, 0.3, 0.1475e-3, &angles, 0.01);
        let g = if spherical {
            PanelGeom::spherical(10.0, 10.0, 200.0)
        } else {
            PanelGeom::cylindrical(10.0, 10.0, 200.0)
        };
        for p in &out.points {
            let psi = p.params.get("flow_angle_deg").unwrap();
            let ritz = |min: f64| {
                curved_flutter_at_least(&wall, &g, true, 18, psi, Some(90), min, 2.0 / 3.0).unwrap()
            };
            let (c, above) = (ritz(1e-4), ritz(1.1e-4));
            let beta = p.beta_cr.unwrap();
            let err = |r: f64| beta / r - 1.0;
            println!(
                "{file} ψ = {psi}: {}, Ritz {:.6e} {:?}: {:+.3} %; at 1.1 × min_strength {:.6e} {:?}: {:+.3} %",
                describe(p),
                c.beta,
                c.pair,
                100.0 * err(c.beta),
                above.beta,
                above.pair,
                100.0 * err(above.beta)
            );
            // Where the Ritz's first coalescence sits at the strength threshold (ψ = 30° of
            // Fig. 18: pair 19–20 at 0.0273, strength 1.08e-4), β_cr has no well-defined
            // value: the FE must then give one of the two neighbouring answers.
            assert!(
                err(c.beta).abs() < 5e-3 || err(above.beta).abs() < 5e-3,
                "{file} ψ = {psi}: {beta} against {} ({} above the threshold)",
                c.beta,
                above.beta
            );
        }
    }
}

/// β_cr of point `p` with its pair, final mesh and mesh verdict.
fn describe(p: &PointRecord) -> String {
    format!(
        "β_cr {:.6e} {:?} (mesh {} × {}, converged {:?})",
        p.beta_cr.unwrap_or(f64::NAN),
        p.coalescing_modes,
        p.mesh_nx,
        p.mesh_ny,
        p.mesh_converged
    )
}

/// The ply angles of a case's `layup` code (only the forms these cases use: `[a/b/…]`,
/// `±` for a pair).
fn layup_angles(src: &str) -> Vec<f64> {
    let line = src.lines().find(|l| l.starts_with("layup")).unwrap();
    let code = line.split('"').nth(1).unwrap();
    assert!(code.starts_with('[') && code.ends_with(']'), "{code}");
    code[1..code.len() - 1]
        .split('/')
        .flat_map(|t| match t.strip_prefix('±') {
            Some(a) => {
                let a: f64 = a.parse().unwrap();
                vec![a, -a]
            }
            None => vec![t.parse().unwrap()],
        })
        .collect()
}
