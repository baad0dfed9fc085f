//! Curved panels: free vibration and flutter of simply supported (SS2) cross-ply shallow
//! cylindrical and spherical panels against the independent double-Fourier solution
//! (`reference::ritz_panel`), at R/a = 20 and a/h = 100 and 1000 (the seed's Table 5
//! thinness), and the mesh convergence of the seed's clamped Table 5 panels.

use super::reference::Wall;
use super::reference::ritz_panel::{PanelGeom, panel_flutter, panel_frequencies};
use super::support::rel;
use aeroshell::eigen::EigenOptions;
use aeroshell::flutter::{Flow, FlutterOptions, FlutterResult};
use aeroshell::laminate::{Laminate, Material};
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::{Geometry, Model, ModelOptions};

/// The seed's AS4/3501-6 (Table 5).
fn as4() -> Material {
    Material::new(21.0e6, 1.4e6, 0.6e6, 0.3, 0.1475e-3).unwrap()
}

const A: f64 = 10.0;
const R: f64 = 200.0;

/// A square a = 10, R = 200 panel: `spherical` = shallow doubly curved with Rx = Ry = R
/// (the reference's metric, A1 = A2 = 1), else cylindrical with its axis along x.
fn panel(
    spherical: bool,
    angles: &[f64],
    h: f64,
    edge: EdgeCondition,
    mesh: Option<usize>,
) -> Model {
    let g = if spherical {
        Geometry::DoublyCurvedPanel {
            length: A,
            width: A,
            radius_x: R,
            radius_y: R,
        }
    } else {
        Geometry::CylindricalPanel {
            length: A,
            width: A,
            radius: R,
        }
    };
    Model::new(
        g,
        Laminate::from_angles(as4(), angles, h).unwrap(),
        Boundary::all(edge),
        ModelOptions {
            nx: mesh,
            ny: mesh,
            ..Default::default()
        },
    )
    .unwrap()
}

fn reference(spherical: bool, angles: &[f64], h: f64) -> (Wall, PanelGeom) {
    let m = as4();
    let wall = Wall::from_plies(m.e1, m.e2, m.g12, m.nu12, m.rho, angles, h);
    let g = if spherical {
        PanelGeom::spherical(A, A, R)
    } else {
        PanelGeom::cylindrical(A, A, R)
    };
    (wall, g)
}

fn fe_frequencies(model: &Model, count: usize) -> Vec<f64> {
    model
        .modes(count, &EigenOptions::default())
        .unwrap()
        .0
        .frequencies()
}

fn fe_flutter(model: &Model) -> FlutterResult {
    model
        .flutter(&Flow::default(), &FlutterOptions::default())
        .unwrap()
}

const LAYUPS: [&[f64]; 2] = [&[0.0, 90.0], &[0.0, 90.0, 90.0, 0.0]];

/// Mesh convergence of the SS2 panels against the reference (slow: run with
/// `cargo test --release -p aeroshell --test main -- panels::ss_mesh_study --ignored --nocapture`).
#[test]
#[ignore]
fn ss_mesh_study() {
    for spherical in [false, true] {
        for angles in LAYUPS {
            for h in [0.1, 0.01] {
                let (wall, g) = reference(spherical, angles, h);
                let rf = panel_frequencies(&wall, &g, 8, 24);
                let rb = panel_flutter(&wall, &g, 12, 20).unwrap();
                println!(
                    "{} {angles:?} a/h = {}: reference ω {:?}, β_cr {:.6e} (n = {}, pair {:?})",
                    if spherical { "sph" } else { "cyl" },
                    A / h,
                    rf.iter()
                        .map(|x| (format!("{:.2}", x.0), x.1, x.2))
                        .collect::<Vec<_>>(),
                    rb.0,
                    rb.1,
                    rb.2.pair
                );
                for n in [6, 8, 12, 16, 24] {
                    let model = panel(
                        spherical,
                        angles,
                        h,
                        EdgeCondition::SimplySupported,
                        Some(n),
                    );
                    let fe = fe_frequencies(&model, 8);
                    let err = fe
                        .iter()
                        .zip(&rf)
                        .map(|(a, b)| rel(*a, b.0))
                        .fold(0.0f64, f64::max);
                    let fl = fe_flutter(&model);
                    println!(
                        "  mesh {n}²: max rel err of 8 ω {err:.2e}; β_cr {:.6e} rel {:.2e} modes {:?} strength {:?} (N {}, conv {})",
                        fl.beta_cr.unwrap_or(f64::NAN),
                        rel(fl.beta_cr.unwrap_or(f64::NAN), rb.0),
                        fl.coalescing_modes,
                        fl.strength,
                        fl.info.modes_used,
                        fl.info.converged
                    );
                }
            }
        }
    }
}

/// Flutter of the SS2 panels with fixed FE mode counts against the reference (diagnostic).
#[test]
#[ignore]
fn ss_mode_count_study() {
    for (spherical, angles, h) in [
        (false, &[0.0, 90.0, 90.0, 0.0][..], 0.1),
        (true, &[0.0, 90.0][..], 0.01),
        (false, &[0.0, 90.0][..], 0.01),
    ] {
        let (wall, g) = reference(spherical, angles, h);
        let rb = panel_flutter(&wall, &g, 12, 20).unwrap();
        let model = panel(
            spherical,
            angles,
            h,
            EdgeCondition::SimplySupported,
            Some(16),
        );
        for n in [24, 40, 60, 90, 120] {
            let fl = model
                .flutter(
                    &Flow::default(),
                    &FlutterOptions {
                        modes: Some(n),
                        ..Default::default()
                    },
                )
                .unwrap();
            println!(
                "sph {spherical} {angles:?} h {h}: N {n}: FE β_cr {:.5e} modes {:?}; reference {:.5e} (n = {}) rel {:.2e}",
                fl.beta_cr.unwrap_or(f64::NAN),
                fl.coalescing_modes,
                rb.0,
                rb.1,
                rel(fl.beta_cr.unwrap_or(f64::NAN), rb.0)
            );
        }
    }
}

/// The default mesh rule: square plates get 8 × 8, oblong ones 8 along the shorter side and
/// square elements (8 × 16, 32 × 8); the seed's Table 5 panels (Z = a²/(Rh) = 50) get
/// 17 × 17; a thicker panel (Z = 5) stays at 8 × 8, a thicker 2 : 1 one at 16 × 8.
#[test]
fn default_mesh_rule() {
    use aeroshell::CircumferentialModel::SymmetricStrip;
    let plate = Geometry::Plate {
        length: A,
        width: A,
    };
    assert_eq!(
        ModelOptions::default_mesh(&plate, SymmetricStrip, 0.01),
        (8, 8)
    );
    for ((length, width), mesh) in [((10.0, 20.0), (8, 16)), ((40.0, 10.0), (32, 8))] {
        let g = Geometry::Plate { length, width };
        assert_eq!(ModelOptions::default_mesh(&g, SymmetricStrip, 0.1), mesh);
    }
    let long = Geometry::CylindricalPanel {
        length: 2.0 * A,
        width: A,
        radius: R,
    };
    assert_eq!(
        ModelOptions::default_mesh(&long, SymmetricStrip, 0.1),
        (16, 8)
    );
    for g in [
        Geometry::CylindricalPanel {
            length: A,
            width: A,
            radius: R,
        },
        Geometry::SphericalPanel {
            length: A,
            width: A,
            radius: R,
        },
    ] {
        assert_eq!(
            ModelOptions::default_mesh(&g, SymmetricStrip, 0.01),
            (17, 17)
        );
        assert_eq!(ModelOptions::default_mesh(&g, SymmetricStrip, 0.1), (8, 8));
    }
}

/// SS2 cross-ply ([0/90] and [0/90]s) cylindrical and shallow spherical panels, R/a = 20,
/// a/h = 100 and 1000, default mesh: the lowest eight frequencies against the exact
/// double-Fourier solution. Tolerance from the mesh study (`ss_mesh_study`): on 8 × 8
/// (a/h = 100) the largest error of the eight is 1.3e-3–4.0e-3 (bicubic Hermite, O(h⁴)), so
/// 5e-3; on the 17 × 17 default of a/h = 1000 it is ≤ 2.5e-4 (16 × 16), so 1e-3.
#[test]
fn ss_panel_frequencies_match_reference() {
    for spherical in [false, true] {
        for angles in LAYUPS {
            for (h, tol) in [(0.1, 5e-3), (0.01, 1e-3)] {
                let (wall, g) = reference(spherical, angles, h);
                let rf = panel_frequencies(&wall, &g, 8, 24);
                let fe = fe_frequencies(
                    &panel(spherical, angles, h, EdgeCondition::SimplySupported, None),
                    8,
                );
                for (f, r) in fe.iter().zip(&rf) {
                    assert!(
                        rel(*f, r.0) < tol,
                        "sph {spherical} {angles:?} h {h}: FE {fe:?} reference {rf:?}"
                    );
                }
            }
        }
    }
}

/// SS2 panels, flutter (ψ = 0): FE β_cr (default mesh, 90 modes) against the reference's
/// minimum over n of the Galerkin-in-m boundary, within 0.5 %. Observed (default meshes,
/// 90 modes): 4.8e-4 (cyl [0/90]s, a/h = 100, 8 × 8, n = 1), 4.7e-4 (cyl [0/90], a/h = 1000,
/// 17 × 17, n = 3), 1.6e-4 (sph [0/90]s, a/h = 1000, 17 × 17, n = 2). A fixed basis is used because the default mode-count
/// loop stops too early on the first one (24 modes carry m ≤ 4 of the n = 1 family:
/// 561.1 against 566.1, exactly the reference truncated to m ≤ 4).
#[test]
fn ss_panel_flutter_matches_reference() {
    for (spherical, angles, h) in [
        (false, &[0.0, 90.0, 90.0, 0.0][..], 0.1),
        (false, &[0.0, 90.0][..], 0.01),
        (true, &[0.0, 90.0, 90.0, 0.0][..], 0.01),
    ] {
        let (wall, g) = reference(spherical, angles, h);
        let (rb, n, _) = panel_flutter(&wall, &g, 12, 20).unwrap();
        let fl = panel(spherical, angles, h, EdgeCondition::SimplySupported, None)
            .flutter(
                &Flow::default(),
                &FlutterOptions {
                    modes: Some(90),
                    ..Default::default()
                },
            )
            .unwrap();
        let b = fl.beta_cr.unwrap();
        println!(
            "sph {spherical} {angles:?} h {h}: FE {b:.5e} {:?}, reference {rb:.5e} (n = {n})",
            fl.coalescing_modes
        );
        assert!(rel(b, rb) < 5e-3, "FE {b} reference {rb} (n = {n})");
    }
}

/// The seed's clamped Table 5 spherical [0/90] panel, the most mesh-sensitive of the four:
/// the default mesh gives the first four frequencies within 0.05 % and the first (weak, modes
/// 10–11) coalescence within 1 % of a 24 × 24 mesh (on 8 × 8 it was 13 % low).
#[test]
fn table5_default_mesh_is_converged() {
    let build = |mesh: Option<usize>| {
        Model::new(
            Geometry::SphericalPanel {
                length: A,
                width: A,
                radius: R,
            },
            Laminate::from_angles(as4(), &[0.0, 90.0], 0.01).unwrap(),
            Boundary::all(EdgeCondition::Clamped),
            ModelOptions {
                nx: mesh,
                ny: mesh,
                ..Default::default()
            },
        )
        .unwrap()
    };
    let (d, fine) = (fe_flutter(&build(None)), fe_flutter(&build(Some(24))));
    for (a, b) in d.frequencies.iter().zip(&fine.frequencies).take(4) {
        assert!(
            rel(*a, *b) < 5e-4,
            "{:?} {:?}",
            d.frequencies,
            fine.frequencies
        );
    }
    let (a, b) = (d.beta_cr.unwrap(), fine.beta_cr.unwrap());
    assert!(rel(a, b) < 1e-2, "default {a} fine {b}");
}

/// The FE's spherical panel (exact sphere metric, A1 = R, A2 = R sin φ) against the shallow
/// reference (A1 = A2 = 1): SS2 [0/90] and [0/90]s, a/h = 100 and 1000, the lowest eight
/// frequencies, default mesh. At a/R = 0.05 the shallow-shell approximation is within the mesh
/// error: observed 1.4e-3 and 3.7e-3 (a/h = 100, 8 × 8), 8e-5 and 1.8e-4 (a/h = 1000, 17 × 17),
/// the same as for the FE's shallow panel.
#[test]
fn spherical_metric_matches_shallow_reference() {
    for angles in LAYUPS {
        for (h, tol) in [(0.1, 5e-3), (0.01, 1e-3)] {
            let (wall, g) = reference(true, angles, h);
            let rf = panel_frequencies(&wall, &g, 8, 24);
            let model = Model::new(
                Geometry::SphericalPanel {
                    length: A,
                    width: A,
                    radius: R,
                },
                Laminate::from_angles(as4(), angles, h).unwrap(),
                Boundary::all(EdgeCondition::SimplySupported),
                ModelOptions::default(),
            )
            .unwrap();
            let fe = fe_frequencies(&model, 8);
            let worst = fe
                .iter()
                .zip(&rf)
                .map(|(f, r)| rel(*f, r.0))
                .fold(0.0f64, f64::max);
            println!("sphere metric {angles:?} h {h}: worst {worst:.2e}");
            assert!(worst < tol, "FE {fe:?} reference {rf:?}");
        }
    }
}
