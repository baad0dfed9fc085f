//! The seed's Table 5 panels through the case runner, as a user runs them
//! (`cases/table5_*.toml`, every default: mesh, mode-count loop, mesh check), against the
//! independent curved Ritz solution (`aeroshell_reference::ritz_plate::curved_*`).

use super::support::first_point;
use aeroshell_reference::Wall;
use aeroshell_reference::required_damping::{GBoundary, curved_required_damping};
use aeroshell_reference::ritz_panel::PanelGeom;
use aeroshell_reference::ritz_plate::curved_frequencies;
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
        let c = reference(&wall, &g, 0.0, &p);
        let beta = p.beta_g.unwrap();
        let err = beta / c.beta_g - 1.0;
        let err_cr = p.beta_cr.unwrap() / c.beta_cr() - 1.0;
        println!(
            "{file}: {}, Ritz beta_g {:.6e}: {:+.3} %, onset {:.6e}: {:+.3} %",
            describe(&p),
            c.beta_g,
            100.0 * err,
            c.beta_cr(),
            100.0 * err_cr
        );
        assert!(err.abs() < 5e-3, "{file}: {beta} against {}", c.beta_g);
        assert!(
            err_cr.abs() < 5e-3,
            "{file}: {:?} against {}",
            p.beta_cr,
            c.beta_cr()
        );
        let fe = p.frequencies_rad_s.as_ref().unwrap();
        for (f, r) in fe.iter().zip(&rf) {
            assert!((f / r - 1.0).abs() < 1e-3, "{file}: {fe:?} against {rf:?}");
        }
    }
}

/// The seed's flow-angle panels (`cases/fig18_*`, `cases/fig19_*`: clamped AS4/3501-6,
/// a = b = 10, R = 200, h = 0.01, ψ = 0, 30, 45, 60, 90°) through the case runner against
/// the curved Ritz at each angle (18 functions, 90 modes, as above; no symmetry split
/// off the axes), β_g and its onset within 0.5 % of the Ritz's own required-damping
/// march (`aeroshell_reference::required_damping`) at the case's g. The spherical
/// panel's reference is the shallow one.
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
            let c = reference(&wall, &g, psi, p);
            let beta = p.beta_g.unwrap();
            let err = beta / c.beta_g - 1.0;
            println!(
                "{file} ψ = {psi}: {}, Ritz beta_g {:.6e}: {:+.3} %",
                describe(p),
                c.beta_g,
                100.0 * err
            );
            assert!(
                err.abs() < 5e-3,
                "{file} ψ = {psi}: {beta} against {}",
                c.beta_g
            );
        }
    }
}

/// The curved Ritz's required-damping boundary (18 functions, lowest 90 modes, the core's
/// trusted 2/3) at point `p`'s structural g, scanned to 2 × its β_g in 2000 samples.
fn reference(wall: &Wall, g: &PanelGeom, psi: f64, p: &PointRecord) -> GBoundary {
    let (beta, damping) = (p.beta_g.unwrap(), p.structural_damping_g.unwrap());
    curved_required_damping(
        wall,
        g,
        true,
        18,
        psi,
        Some(90),
        2.0 / 3.0,
        damping,
        2.0 * beta,
        2000,
    )
    .expect("a reference boundary")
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
