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

/// The reference's wall and shallow square panel a = b = A, radius R.
fn reference(spherical: bool, angles: &[f64], h: f64) -> (Wall, PanelGeom) {
    clamped_reference(spherical, angles, h, A, R)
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
                        "  mesh {n}²: max rel err of 8 ω {err:.2e}; β_cr {:.6e} rel {:.2e} modes {:?} peak g {:?} (N {}, conv {})",
                        fl.beta_cr.unwrap_or(f64::NAN),
                        rel(fl.beta_cr.unwrap_or(f64::NAN), rb.0),
                        fl.coalescing_modes,
                        fl.critical().map(|c| c.peak_g),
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

/// The clamped panels checked against the curved Ritz solution
/// (`reference::ritz_plate::curved_*`: Jacobi-polynomial Ritz for u, v, w with the same
/// Sanders–Koiter kinematics on a flat metric with constant curvatures, its own lamination
/// theory and coalescence search): the seed's four Table 5 panels (a = b = 10, R = 200,
/// h = 0.01, [0/90] and [45/−45], cylindrical and — shallow — spherical) and a deeper,
/// thicker 10 × 5 cylindrical panel (R = 20, h = 0.1, [0/90]s).
/// (`spherical`, layup, h, b, R).
const CLAMPED: [(bool, &[f64], f64, f64, f64); 5] = [
    (false, &[0.0, 90.0], 0.01, A, R),
    (false, &[45.0, -45.0], 0.01, A, R),
    (true, &[0.0, 90.0], 0.01, A, R),
    (true, &[45.0, -45.0], 0.01, A, R),
    (false, &[0.0, 90.0, 90.0, 0.0], 0.1, 5.0, 20.0),
];

/// Ritz functions per field and direction of the clamped references: converged to ≤ 3e-6
/// in β_cr and 1e-6 in the frequencies between 18 and 22 (measured on all five panels).
const CLAMPED_P: usize = 18;

/// A clamped panel of [`CLAMPED`] on the FE side: `shallow` spherical panels are the
/// reference's doubly curved shallow panel, otherwise the exact sphere metric.
fn clamped_panel(spherical: bool, shallow: bool, angles: &[f64], h: f64, b: f64, r: f64) -> Model {
    let g = match (spherical, shallow) {
        (false, _) => Geometry::CylindricalPanel {
            length: A,
            width: b,
            radius: r,
        },
        (true, true) => Geometry::DoublyCurvedPanel {
            length: A,
            width: b,
            radius_x: r,
            radius_y: r,
        },
        (true, false) => Geometry::SphericalPanel {
            length: A,
            width: b,
            radius: r,
        },
    };
    Model::new(
        g,
        Laminate::from_angles(as4(), angles, h).unwrap(),
        Boundary::all(EdgeCondition::Clamped),
        ModelOptions::default(),
    )
    .unwrap()
}

/// The reference's wall and shallow A × b panel of radius r (any edges).
fn clamped_reference(spherical: bool, angles: &[f64], h: f64, b: f64, r: f64) -> (Wall, PanelGeom) {
    let m = as4();
    let wall = Wall::from_plies(m.e1, m.e2, m.g12, m.nu12, m.rho, angles, h);
    let g = if spherical {
        PanelGeom::spherical(A, b, r)
    } else {
        PanelGeom::cylindrical(A, b, r)
    };
    (wall, g)
}

/// Clamped curved panels ([`CLAMPED`]), default meshes (17 × 17 for Table 5, 17 × 9 for the
/// R = 20 panel): the lowest six frequencies against the curved Ritz. Observed: 1.1e-4,
/// 1.4e-4, 1.2e-4, 2.4e-4 (Table 5), 3.8e-4 (R = 20); bicubic Hermite, O(h⁴): 2e-3. The
/// exact sphere metric against the shallow reference adds the shallow-shell approximation
/// (a/R = 0.05): within the same tolerance.
#[test]
fn clamped_panel_frequencies_match_ritz() {
    use super::reference::ritz_plate::curved_frequencies;
    for (spherical, angles, h, b, r) in CLAMPED {
        let (wall, g) = clamped_reference(spherical, angles, h, b, r);
        let rf = curved_frequencies(&wall, &g, true, CLAMPED_P, 6);
        for shallow in if spherical {
            vec![true, false]
        } else {
            vec![true]
        } {
            let fe = fe_frequencies(&clamped_panel(spherical, shallow, angles, h, b, r), 6);
            let worst = fe
                .iter()
                .zip(&rf)
                .map(|(f, x)| rel(*f, *x))
                .fold(0.0f64, f64::max);
            println!(
                "clamped sph {spherical} (shallow {shallow}) {angles:?} h {h} R {r}: worst {worst:.2e}"
            );
            assert!(worst < 2e-3, "FE {fe:?} Ritz {rf:?}");
        }
    }
}

/// Clamped curved panels ([`CLAMPED`]): the FE's default flutter search (default mesh,
/// mode-count loop) against the curved Ritz's first coalescence of strength ≥ 1e-4 among the
/// lowest 2/3 of its lowest 90 modes (the core's `min_strength` and `trusted_fraction`),
/// within 0.5 %, the same pair. Observed: −0.08 %, +0.13 %, −0.02 %, +0.41 % (the shallow
/// spherical [45/−45]: +0.09 % on 24 × 24), −0.03 %. The exact sphere metric (the seed's
/// spherical cases) on its default mesh: −0.008 % and +0.57 % (its weak modes 2–3, strength
/// 9e-4: the runner's mesh check takes it to +0.17 % on 39 × 39; that is tested through the
/// case files, `panel::table5_cases_match_the_curved_ritz` in the sweep crate).
#[test]
fn clamped_panel_flutter_matches_ritz() {
    use super::reference::ritz_plate::curved_flutter_at_least;
    for (spherical, angles, h, b, r) in CLAMPED {
        let (wall, g) = clamped_reference(spherical, angles, h, b, r);
        let c = curved_flutter_at_least(&wall, &g, true, CLAMPED_P, 0.0, Some(90), 1e-4, 2.0 / 3.0)
            .unwrap();
        let fl = fe_flutter(&clamped_panel(spherical, true, angles, h, b, r));
        let beta = fl.beta_cr.unwrap();
        println!(
            "clamped sph {spherical} {angles:?} h {h} R {r}: FE {beta:.6e} {:?}, Ritz {:.6e} {:?}: {:+.3} %",
            fl.coalescing_modes,
            c.beta,
            c.pair,
            100.0 * (beta / c.beta - 1.0)
        );
        assert!(rel(beta, c.beta) < 5e-3, "FE {beta} Ritz {}", c.beta);
        assert_eq!(fl.coalescing_modes, Some((c.pair.0 + 1, c.pair.1 + 1)));
    }
}

/// Convergence study of the clamped references (18, 22 functions; the [(±45)]s R = 20 panel's
/// weak pair 9–10 is not settled in p: 521.6, 521.2, none) and the FE on the default and a
/// 24-element mesh (slow: run with `cargo test --release -p aeroshell --test main --
/// panels::clamped_ritz_study --ignored --nocapture`).
#[test]
#[ignore]
fn clamped_ritz_study() {
    use super::reference::ritz_plate::{curved_flutter_at_least, curved_frequencies};
    for (cyl, angles, h, b, r) in [
        (true, &[0.0, 90.0][..], 0.01, 10.0, 200.0),
        (true, &[45.0, -45.0][..], 0.01, 10.0, 200.0),
        (false, &[0.0, 90.0][..], 0.01, 10.0, 200.0),
        (false, &[45.0, -45.0][..], 0.01, 10.0, 200.0),
        (true, &[0.0, 90.0, 90.0, 0.0][..], 0.1, 5.0, 20.0),
        (true, &[45.0, -45.0, -45.0, 45.0][..], 0.1, 5.0, 20.0),
    ] {
        let (wall, g) = clamped_reference(!cyl, angles, h, b, r);
        let t = std::time::Instant::now();
        for p in [14, CLAMPED_P, 22] {
            let f = curved_frequencies(&wall, &g, true, p, 6);
            let c = curved_flutter_at_least(&wall, &g, true, p, 0.0, Some(90), 1e-4, 2.0 / 3.0);
            println!(
                "{cyl} {angles:?} h {h} b {b} R {r} p {p}: ω {:?} β {:?} ({:.1} s)",
                f.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>(),
                c.map(|c| (c.beta, c.pair)),
                t.elapsed().as_secs_f64()
            );
        }
        let geo = if cyl {
            Geometry::CylindricalPanel {
                length: A,
                width: b,
                radius: r,
            }
        } else {
            Geometry::DoublyCurvedPanel {
                length: A,
                width: b,
                radius_x: r,
                radius_y: r,
            }
        };
        for mesh in [None, Some(24)] {
            let model = Model::new(
                geo,
                Laminate::from_angles(as4(), angles, h).unwrap(),
                Boundary::all(EdgeCondition::Clamped),
                ModelOptions {
                    nx: mesh,
                    ny: mesh.map(|n| (n as f64 * b / A).round() as usize),
                    ..Default::default()
                },
            )
            .unwrap();
            let fl = fe_flutter(&model);
            println!(
                "   FE {:?}: ω {:?} β {:?} modes {:?} peak g {:?} N {} conv {}",
                (model.mesh().x.len() - 1, model.mesh().y.len() - 1),
                fl.frequencies
                    .iter()
                    .take(6)
                    .map(|x| format!("{x:.4}"))
                    .collect::<Vec<_>>(),
                fl.beta_cr,
                fl.coalescing_modes,
                fl.critical().map(|c| c.peak_g),
                fl.info.modes_used,
                fl.info.converged
            );
        }
    }
}
