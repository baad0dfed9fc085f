//! The seed's Table 5 panels through the case runner, as a user runs them
//! (`cases/table5_*.toml`, every default: mesh, mode-count loop, mesh check), against the
//! independent curved Ritz solution (`aeroshell_reference::ritz_plate::curved_*`).

use super::support::first_point;
use aeroshell_reference::Wall;
use aeroshell_reference::ritz_panel::PanelGeom;
use aeroshell_reference::ritz_plate::{curved_flutter_at_least, curved_frequencies};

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
            "{file}: β_cr {beta:.6e} {:?} (mesh {} × {}, converged {:?}), Ritz {:.6e} {:?}: {:+.3} %",
            p.coalescing_modes,
            p.mesh_nx,
            p.mesh_ny,
            p.mesh_converged,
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
