//! Cylinders and cones: free vibration and flutter against the independent Ritz
//! solution along the generator (exact cos nθ, Sanders–Koiter, Legendre basis).

use super::reference::Wall;
use super::reference::ritz_shell::{ShellGeom, shell_flutter_beta, shell_frequencies};
use super::support::*;
use aeroshell::eigen::EigenOptions;
use aeroshell::flutter::{Flow, FlutterOptions, min_over_n};
use aeroshell::harmonic::dominant_harmonic;
use aeroshell::laminate::Laminate;
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::{CircumferentialModel, Geometry, Model, ModelOptions};

fn steel_cylinder() -> (Geometry, Laminate, Wall, ShellGeom) {
    (
        Geometry::Cylinder {
            length: 40.0,
            radius: 20.0,
        },
        Laminate::single(steel(), 0.04).unwrap(),
        Wall::isotropic(30.0e6, 0.3, 7.33e-4, 0.04),
        ShellGeom {
            length: 40.0,
            r1: 20.0,
            semi_vertex_deg: 0.0,
            clamped: false,
        },
    )
}

fn seed_cone() -> (Geometry, Laminate, Wall, ShellGeom) {
    (
        Geometry::Cone {
            length: 61.37,
            radius: 7.55,
            semi_vertex_deg: 5.0,
        },
        Laminate::single(cone_alloy(), 0.051).unwrap(),
        Wall::isotropic(6.5e6, 0.29, 8.33e-4, 0.051),
        ShellGeom {
            length: 61.37,
            r1: 7.55,
            semi_vertex_deg: 5.0,
            clamped: false,
        },
    )
}

/// A simply supported shell strip with the default (converged) mesh.
fn model(g: Geometry, lam: Laminate, n: usize) -> Model {
    let opts = ModelOptions {
        n: Some(n),
        ..Default::default()
    };
    Model::new(g, lam, Boundary::all(EdgeCondition::SimplySupported), opts).unwrap()
}

/// The lowest `count` natural frequencies of the n-wave family.
fn n_wave_frequencies(m: &Model, n: usize, count: usize) -> Vec<f64> {
    let (modes, _) = m.modes(4 * count + 4, &EigenOptions::default()).unwrap();
    (0..modes.len())
        .filter(|&i| modes.omega2[i] > 1e-6 * modes.omega2[modes.len() - 1])
        .filter(|&i| {
            dominant_harmonic(
                m,
                &modes.vectors.col(i).iter().copied().collect::<Vec<_>>(),
                n,
            ) == n
        })
        .map(|i| modes.omega2[i].sqrt())
        .take(count)
        .collect()
}

/// Seed steel cylinder, n = 9, 16, 30: the lowest three n-wave frequencies within 0.5 %
/// of the Ritz solution (observed: about 1e-4 on the default 20 × 4 half-wave strip).
#[test]
fn cylinder_frequencies_match_ritz() {
    let (g, lam, wall, geom) = steel_cylinder();
    for n in [9, 16, 30] {
        let fe = n_wave_frequencies(&model(g, lam.clone(), n), n, 3);
        let rz = shell_frequencies(&wall, &geom, n, 28, 3);
        for (a, b) in fe.iter().zip(&rz) {
            assert!(rel(*a, *b) < 5e-3, "n = {n}: FE {fe:?} Ritz {rz:?}");
        }
    }
}

/// Seed 5° cone, n = 5: the lowest three frequencies within 0.5 % of the Ritz solution.
#[test]
fn cone_frequencies_match_ritz() {
    let (g, lam, wall, geom) = seed_cone();
    let fe = n_wave_frequencies(&model(g, lam, 5), 5, 3);
    let rz = shell_frequencies(&wall, &geom, 5, 32, 3);
    for (a, b) in fe.iter().zip(&rz) {
        assert!(rel(*a, *b) < 5e-3, "FE {fe:?} Ritz {rz:?}");
    }
}

/// Seed Fig. 6: the steel cylinder's flutter boundary over n = 9…30 has its minimum at
/// n = 16, and there β_cr matches the Ritz solution within 0.5 %.
#[test]
fn cylinder_minimum_over_n_is_16() {
    let (g, lam, wall, geom) = steel_cylinder();
    let ns: Vec<usize> = (9..=30).collect();
    let bc = Boundary::all(EdgeCondition::SimplySupported);
    let (all, nmin) = min_over_n(
        g,
        &lam,
        bc,
        ModelOptions::default(),
        &ns,
        &Flow::default(),
        &FlutterOptions::default(),
    )
    .unwrap();
    let betas: Vec<(usize, f64)> = all.iter().map(|(n, r)| (*n, r.beta_cr.unwrap())).collect();
    println!("beta_cr(n): {betas:?}");
    assert_eq!(nmin, Some(16), "{betas:?}");
    let bmin = betas.iter().find(|(n, _)| *n == 16).unwrap().1;
    let (rb, _) = shell_flutter_beta(&wall, &geom, 16, 28);
    assert!(rel(bmin, rb) < 5e-3, "FE {bmin} Ritz {rb}");
}

/// Seed Table 4: the 5° cone, n = 4…7. β* = β r1³/D (r1 the small-end radius, the
/// seed's convention for this table) within 1 % of the Ritz solution and within 8 % of
/// the seed's finite-element column (991, 576, 620, 647), minimum at n = 5.
#[test]
fn seed_table4_cone() {
    let (g, lam, wall, geom) = seed_cone();
    let d = rigidity(&cone_alloy(), 0.051);
    let seed = [991.0, 576.0, 620.0, 647.0];
    let mut got = Vec::new();
    for (k, n) in (4..=7).enumerate() {
        let r = model(g, lam.clone(), n)
            .flutter(&Flow::default(), &FlutterOptions::default())
            .unwrap();
        let star = r.beta_cr.unwrap() * 7.55f64.powi(3) / d;
        let (rb, _) = shell_flutter_beta(&wall, &geom, n, 32);
        let ritz = rb * 7.55f64.powi(3) / d;
        println!("n = {n}: FE {star:.1} Ritz {ritz:.1} seed {}", seed[k]);
        assert!(rel(star, ritz) < 1e-2, "n = {n}: FE {star} Ritz {ritz}");
        assert!(
            rel(star, seed[k]) < 8e-2,
            "n = {n}: FE {star} seed {}",
            seed[k]
        );
        got.push(star);
    }
    let nmin = 4 + (0..4).min_by(|&a, &b| got[a].total_cmp(&got[b])).unwrap();
    assert_eq!(nmin, 5, "{got:?}");
}

/// The cyclic strip (exact for any wall) and the symmetric strip agree for an
/// isotropic cylinder.
#[test]
fn cyclic_and_symmetric_strips_agree() {
    let (g, lam, _, _) = steel_cylinder();
    let sym = n_wave_frequencies(&model(g, lam.clone(), 16), 16, 2);
    let cyc_model = Model::new(
        g,
        lam,
        Boundary::all(EdgeCondition::SimplySupported),
        ModelOptions {
            n: Some(16),
            circumferential: CircumferentialModel::CyclicStrip,
            ..Default::default()
        },
    )
    .unwrap();
    let cyc = n_wave_frequencies(&cyc_model, 16, 4);
    // The cyclic strip carries cos and sin: each frequency twice.
    for (k, s) in sym.iter().enumerate() {
        assert!(
            rel(cyc[2 * k], *s) < 1e-3 && rel(cyc[2 * k + 1], *s) < 1e-3,
            "sym {sym:?} cyclic {cyc:?}"
        );
    }
}

/// Flutter of clamped and of laminated cylinders against the Ritz solution: the seed's
/// steel cylinder with both ends clamped (u = v = w = w' = 0) at n = 12, 16, 20, and a
/// simply supported graphite-epoxy [0/90]s cylinder (E1 = 20e6, E2 = 1.4e6, G12 = 0.8e6,
/// ν12 = 0.3, h = 0.04) at n = 12, 16. Default strip; β_cr within 0.5 % (the strip's
/// discretisation error in frequency is ≈ 1e-4; the coalescence magnifies it).
#[test]
fn clamped_and_laminated_cylinder_flutter_matches_ritz() {
    use aeroshell::laminate::Material;
    let (g, steel_lam, steel_wall, ss_geom) = steel_cylinder();
    let clamped_geom = ShellGeom {
        clamped: true,
        ..ss_geom
    };
    let ge = Material::new(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3).unwrap();
    let angles = [0.0, 90.0, 90.0, 0.0];
    let ge_lam = Laminate::from_angles(ge, &angles, 0.04).unwrap();
    let ge_wall = Wall::from_plies(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3, &angles, 0.04);
    let cases = [
        (
            "steel clamped",
            &steel_lam,
            &steel_wall,
            clamped_geom,
            EdgeCondition::Clamped,
            vec![12, 16, 20],
        ),
        (
            "[0/90]s SS",
            &ge_lam,
            &ge_wall,
            ss_geom,
            EdgeCondition::SimplySupported,
            vec![12, 16],
        ),
    ];
    for (name, lam, wall, geom, edge, ns) in cases {
        for n in ns {
            let opts = ModelOptions {
                n: Some(n),
                circumferential: CircumferentialModel::SymmetricStrip,
                ..Default::default()
            };
            let m = Model::new(g, lam.clone(), Boundary::all(edge), opts).unwrap();
            let r = m
                .flutter(&Flow::default(), &FlutterOptions::default())
                .unwrap();
            let fe = r.beta_cr.unwrap();
            let (rb, _) = shell_flutter_beta(wall, &geom, n, 28);
            println!(
                "{name} n = {n}: FE {fe:.4} ({:?}, strength {:.2e}, {} modes, converged {}), Ritz {rb:.4}",
                r.coalescing_modes,
                r.strength.unwrap(),
                r.info.modes_used,
                r.info.converged
            );
            assert!(r.info.converged, "{name} n = {n}: {:?}", r.info.history);
            assert!(rel(fe, rb) < 5e-3, "{name} n = {n}: FE {fe} Ritz {rb}");
        }
    }
}
