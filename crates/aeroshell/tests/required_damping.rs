//! The required-damping (V-g) boundary (formulation.md, "Required damping"; issue 19) against
//! the reference crate's own scan of g = |Im λ| / Re λ (`reference::required_damping`: a
//! uniform scan in β with bisection on the Ritz models, no code shared with the core's march):
//! β_g, the onset β_cr of its interval, and the humps below it, for Dowell's square plates,
//! the issue's acceptance set (an angle-ply plate in skewed flow, the seed's Fig. 1
//! unidirectional plates and its Table 5 panels), a hump, and the claim that g on the whole
//! operator never lowers a boundary while modal damping does.

use super::reference::Wall;
use super::reference::required_damping::{
    GBoundary, curved_required_damping, plate_required_damping,
};
use super::reference::ritz_panel::PanelGeom;
use super::support::*;
use aeroshell::flutter::{Flow, FlutterOptions, FlutterResult};
use aeroshell::laminate::{Laminate, Material};
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::{Geometry, Model, ModelOptions};

/// The seed's Fig. 1 material (E1/E2 = 5, G12 = 0.35 E2).
fn unidirectional() -> Material {
    Material::new(5.0e6, 1.0e6, 0.35e6, 0.3, 0.15e-3).unwrap()
}

/// The seed's AS4/3501-6 (Table 5).
fn as4() -> Material {
    Material::new(21.0e6, 1.4e6, 0.6e6, 0.3, 0.1475e-3).unwrap()
}

/// The reference's wall of equal plies of `m`.
fn wall(m: &Material, angles: &[f64], h: f64) -> Wall {
    Wall::from_plies(m.e1, m.e2, m.g12, m.nu12, m.rho, angles, h)
}

/// A 10 × 10 plate of plies of `m` at `angles`, thickness h, all edges `edge`, on an
/// `mesh` × `mesh` grid (`None`: the default, 8 × 8).
fn plate(m: Material, angles: &[f64], h: f64, edge: EdgeCondition, mesh: Option<usize>) -> Model {
    Model::new(
        Geometry::Plate {
            length: 10.0,
            width: 10.0,
        },
        Laminate::from_angles(m, angles, h).unwrap(),
        Boundary::all(edge),
        ModelOptions {
            nx: mesh,
            ny: mesh,
            ..Default::default()
        },
    )
    .unwrap()
}

use super::support::flutter_at as solve;

/// The reference for a 10 × 10 plate: p × p Jacobi functions per field, the lowest 90
/// modes, the top third untrusted (the core's `trusted_fraction`), a uniform scan of
/// `samples` up to `beta_max`.
fn plate_reference(
    w: &Wall,
    clamped: bool,
    p: usize,
    psi: f64,
    g: f64,
    beta_max: f64,
    samples: usize,
) -> GBoundary {
    plate_required_damping(
        w,
        10.0,
        10.0,
        clamped,
        p,
        psi,
        Some(90),
        2.0 / 3.0,
        g,
        beta_max,
        samples,
    )
    .expect("the reference reaches g")
}

/// FE β_g and β_cr against the reference's (relative differences, printed).
fn compare(name: &str, r: &FlutterResult, b: &GBoundary) -> (f64, f64) {
    let (fg, fc) = (r.beta_g.unwrap(), r.beta_cr.unwrap());
    let (dg, dc) = (fg / b.beta_g - 1.0, fc / b.beta_cr() - 1.0);
    println!(
        "{name}: FE beta_g {fg:.6e}, beta_cr {fc:.6e} {:?}; reference beta_g {:.6e}, beta_cr {:.6e}: {:+.4} %, {:+.4} %; FE humps {:?}",
        r.coalescing_modes,
        b.beta_g,
        b.beta_cr(),
        100.0 * dg,
        100.0 * dc,
        r.humps
            .iter()
            .map(|h| (h.modes, h.beta_onset, h.peak_g))
            .collect::<Vec<_>>()
    );
    (dg, dc)
}

/// Dowell's isotropic square plates (flow along x, default 8 × 8 mesh), λ = β a³/D:
/// - β_cr at the default g = 0.01 is the classical onset (SS 512.6 within 0.3 %, clamped
///   850 within 0.5 % and the Ritz 851.15 within 0.3 %, as in tests/flutter.rs) and the
///   same as at g = 0 (1e-6, the refine tolerance); β_g > β_cr at g = 0.01, β_g = β_cr
///   at g = 0;
/// - β_g at g = 0.01 and 0 against the reference (p = 10; λ_g 512.7319, onset 512.6508
///   SS, 851.3274 and 851.1492 clamped; the core: 512.4379, 512.3570 and 851.1119,
///   850.9347): within 1e-3, the 8 × 8 mesh's error of the onset (measured −0.057 % SS,
///   −0.025 % clamped, at both g);
/// - the rise β_g/β_cr − 1 (1.58e-4 SS, 2.09e-4 clamped in the reference), which the mesh
///   error mostly cancels from: within 2 % (measured −0.3 % SS, −0.6 % clamped).
#[test]
fn dowell_plates_beta_g_and_onset() {
    let m = alu();
    let d = rigidity(&m, 0.1);
    let w = Wall::isotropic(m.e1, m.nu12, m.rho, 0.1);
    let lam = |b: f64| b * 1000.0 / d;
    for (edge, lam_max) in [
        (EdgeCondition::SimplySupported, 1000.0),
        (EdgeCondition::Clamped, 1500.0),
    ] {
        let clamped = edge == EdgeCondition::Clamped;
        let model = plate(m, &[0.0], 0.1, edge, None);
        let beta_max = lam_max * d / 1000.0;
        let r1 = solve(&model, 0.0, None);
        let r0 = solve(&model, 0.0, Some(0.0));
        let b1 = plate_reference(&w, clamped, 10, 0.0, 0.01, beta_max, 1000);
        let b0 = plate_reference(&w, clamped, 10, 0.0, 0.0, beta_max, 1000);
        println!(
            "{edge:?}: FE lambda_g {:.4}, lambda_cr {:.4} (g = 0: {:.4}); reference lambda_g {:.4}, onset {:.4} (g = 0: {:.4})",
            lam(r1.beta_g.unwrap()),
            lam(r1.beta_cr.unwrap()),
            lam(r0.beta_g.unwrap()),
            lam(b1.beta_g),
            lam(b1.beta_cr()),
            lam(b0.beta_g)
        );
        assert_eq!(r1.structural_damping_g, 0.01);
        let onset = lam(r1.beta_cr.unwrap());
        if clamped {
            assert!(
                rel(onset, 850.0) < 5e-3 && rel(onset, 851.15) < 3e-3,
                "{onset}"
            );
        } else {
            assert!(rel(onset, 512.6) < 3e-3, "{onset}");
        }
        assert!(rel(r1.beta_cr.unwrap(), r0.beta_cr.unwrap()) < 1e-6);
        assert!(r1.beta_g.unwrap() > r1.beta_cr.unwrap());
        assert_eq!(r0.beta_g, r0.beta_cr);
        assert_eq!(r1.coalescing_modes, Some((1, 2)));
        assert!(r1.humps.is_empty() && r1.warnings.is_empty(), "{r1:?}");
        for (r, b) in [(&r1, &b1), (&r0, &b0)] {
            let (dg, dc) = compare(&format!("{edge:?}"), r, b);
            assert!(dg.abs() < 1e-3 && dc.abs() < 1e-3);
        }
        let rise = |g: f64, c: f64| g / c - 1.0;
        let (fe, reference) = (
            rise(r1.beta_g.unwrap(), r1.beta_cr.unwrap()),
            rise(b1.beta_g, b1.beta_cr()),
        );
        println!("  rise beta_g/beta_cr - 1: FE {fe:.5e}, reference {reference:.5e}");
        assert!(rel(fe, reference) < 2e-2, "FE {fe} reference {reference}");
    }
}

/// The issue's plates (a = b = 10, h = 0.1), default 8 × 8 mesh and g = 0.01, against the
/// reference (p = 10, lowest 90 modes, 2/3 trusted; p = 12 moves its β_g by ≤ 1e-4): β_g
/// and β_cr within 1 %, modes 1–2. Measured, β_g (β_cr the same to 1e-5):
/// - clamped [(±45)2]s graphite–epoxy, ψ = 30°: +0.137 % (β_g 652.52);
/// - clamped [30], [45] (E1/E2 = 5, ψ = 0): +0.038 % (164.95), +0.084 % (128.10);
/// - simply supported [30], [45]: −0.069 % (98.76), −0.096 % (78.64).
///
/// These are strong coalescences, β_g 0.02–0.04 % above the onset. At g = 0 the
/// unidirectional plates' first onsets are humps of high modes (8 × 8: β 4.6–81, pairs
/// (6, 7) to (74, 75)) that differ from the reference's by 12–87 %, and the reference's own
/// move by up to 2.6 × between p = 10 and 12 (for the [(±45)2]s plate p = 12 finds one at
/// β 172, peak g 2e-5): the reason for a g > 0 headline. The [45] plates have a hump of modes
/// 6–7 below β_g whose peak (clamped 8.3e-3, SS 6.8e-3; reference 7.2e-3, 6.4e-3) is
/// within a factor 2 of g: `warnings` says so, and is empty for the others.
#[test]
fn issue_plates_beta_g_within_one_percent() {
    let pm45 = [45.0, -45.0, 45.0, -45.0, -45.0, 45.0, -45.0, 45.0];
    let uni = unidirectional();
    let (c, s) = (EdgeCondition::Clamped, EdgeCondition::SimplySupported);
    /// (name, material, angles, edge, ψ, the reference's scan limit)
    type Case<'a> = (&'a str, Material, &'a [f64], EdgeCondition, f64, f64);
    let cases: [Case; 5] = [
        (
            "clamped [(±45)2]s, psi 30",
            graphite_epoxy(),
            &pm45,
            c,
            30.0,
            1000.0,
        ),
        ("clamped [30]", uni, &[30.0], c, 0.0, 300.0),
        ("clamped [45]", uni, &[45.0], c, 0.0, 300.0),
        ("SS [30]", uni, &[30.0], s, 0.0, 200.0),
        ("SS [45]", uni, &[45.0], s, 0.0, 200.0),
    ];
    for (name, m, angles, edge, psi, beta_max) in cases {
        let r = solve(&plate(m, angles, 0.1, edge, None), psi, None);
        let clamped = edge == EdgeCondition::Clamped;
        let b = plate_reference(
            &wall(&m, angles, 0.1),
            clamped,
            10,
            psi,
            0.01,
            beta_max,
            1000,
        );
        let (dg, dc) = compare(name, &r, &b);
        assert!(dg.abs() < 1e-2 && dc.abs() < 1e-2, "{name}");
        assert_eq!(r.coalescing_modes, Some((1, 2)), "{name}");
        let hump_near_g = r.humps.iter().any(|h| h.peak_g >= 0.005);
        assert_eq!(
            !r.warnings.is_empty(),
            hump_near_g,
            "{name}: {:?}",
            r.warnings
        );
    }
}

/// The seed's Table 5 panels (clamped AS4/3501-6, a = b = 10, h = 0.01, R = 200;
/// cylindrical and spherical, [0/90] and [45/−45]), default mesh (17 × 17) and g = 0.01,
/// against the curved Ritz (shallow, 18 × 18 functions per field as in tests/panels.rs,
/// lowest 90 modes, 2/3 trusted): β_g and β_cr within 1 %. Measured (β_g; β_cr):
/// cylindrical [0/90] −0.075 %; −0.079 % (modes 9–10), [45/−45] +0.125 %; +0.134 %
/// (modes 3–4); shallow spherical [0/90] +0.135 %; −0.024 % (modes 10–11, β_g 3.6 × its
/// onset), [45/−45] +0.275 %; +0.413 % (modes 2–3, the onset the 17 × 17 mesh resolves
/// least well: +0.09 % on 24 × 24, tests/panels.rs). The spherical panels with the exact
/// sphere metric (the case files' `spherical_panel`) add the shallow-shell approximation
/// (a/R = 0.05): [0/90] +0.021 %; −0.010 %, [45/−45] +0.361 %; +0.574 %.
///
/// On the reference's own models every hump of the reference below β_g is in the core's
/// `humps`: the shallow spherical [0/90] panel's modes 36–37, onset β 0.035486 (within
/// 1e-4; asserted 1e-3), still open at β_g, peak g 2.369e-3 (at β 0.0747) against the
/// reference's 2.440e-3 (its g at β_g 0.0762), −2.9 %; asserted 5 %. The exact metric moves
/// that weak pair's onset to 0.03308 (−6.8 %), so its humps are not compared.
#[test]
fn table5_panels_beta_g_within_one_percent() {
    let cylindrical = |length, width| Geometry::CylindricalPanel {
        length,
        width,
        radius: 200.0,
    };
    let shallow = |length, width| Geometry::DoublyCurvedPanel {
        length,
        width,
        radius_x: 200.0,
        radius_y: 200.0,
    };
    let exact = |length, width| Geometry::SphericalPanel {
        length,
        width,
        radius: 200.0,
    };
    let (cyl, sph) = (
        PanelGeom::cylindrical(10.0, 10.0, 200.0),
        PanelGeom::spherical(10.0, 10.0, 200.0),
    );
    // (name, FE geometry, reference geometry, layup, the reference's scan limit)
    type Build = fn(f64, f64) -> Geometry;
    let cases: [(&str, Build, PanelGeom, [f64; 2], f64); 6] = [
        ("cylindrical", cylindrical, cyl, [0.0, 90.0], 0.75),
        ("cylindrical", cylindrical, cyl, [45.0, -45.0], 0.09),
        ("shallow spherical", shallow, sph, [0.0, 90.0], 0.11),
        ("shallow spherical", shallow, sph, [45.0, -45.0], 0.06),
        ("spherical", exact, sph, [0.0, 90.0], 0.11),
        ("spherical", exact, sph, [45.0, -45.0], 0.06),
    ];
    for (kind, build, geom, angles, beta_max) in cases {
        let model = Model::new(
            build(10.0, 10.0),
            Laminate::from_angles(as4(), &angles, 0.01).unwrap(),
            Boundary::all(EdgeCondition::Clamped),
            ModelOptions::default(),
        )
        .unwrap();
        let r = solve(&model, 0.0, None);
        let b = curved_required_damping(
            &wall(&as4(), &angles, 0.01),
            &geom,
            true,
            18,
            0.0,
            Some(90),
            2.0 / 3.0,
            0.01,
            beta_max,
            1000,
        )
        .expect("the reference reaches g");
        let name = format!("{kind} {angles:?}");
        let (dg, dc) = compare(&name, &r, &b);
        println!("  reference humps {:?}", b.humps);
        assert!(dg.abs() < 1e-2 && dc.abs() < 1e-2, "{name}");
        if kind == "spherical" {
            continue;
        }
        for x in &b.humps {
            assert!(
                r.humps
                    .iter()
                    .any(|h| rel(h.beta_onset, x.onset.unwrap()) < 1e-3
                        && rel(h.peak_g, x.peak_g) < 5e-2),
                "{name}: {x:?} not in {:?}",
                r.humps
            );
        }
    }
}

/// A hump below β_g: the clamped [0] plate of the seed's Fig. 1 (E1/E2 = 5) has modes 3–4
/// complex on β ≈ 104–132 (reference 106.12–134.79, peak g 6.951e-3) before the strong
/// modes 1–3 at ≈ 287.6. At g = 0.01 the core lists the (3, 4) interval in `humps` with a
/// warning (its peak is within a factor 2 of g), and β_g, β_cr are the strong pair's:
/// against the reference within 1e-3 (measured −0.009 % for both on the default 8 × 8).
/// The peak g is set by the 2.7 % gap between modes 3 and 4, which the mesh resolves less
/// well than the frequencies (tests/flutter.rs, `hump_inside_one_step_is_found`): the peak
/// converges from below with the onset: peak −3.26 %, −0.71 %, −0.27 % and onset −2.39 %,
/// −0.48 %, −0.15 % on 8², 12², 16². The 12 × 12 peak is checked to 2 %, the 8 × 8 one
/// to 5 % and below the 12 × 12 one; β_g, β_cr (−0.005 % on 12 × 12) as on 8 × 8.
#[test]
fn hump_is_listed_with_its_peak_g() {
    let m = unidirectional();
    let w = wall(&m, &[0.0], 0.1);
    let b = plate_reference(&w, true, 10, 0.0, 0.01, 400.0, 1000);
    println!("reference: {b:?}");
    let hump = b
        .humps
        .iter()
        .find(|h| h.onset.is_some_and(|o| (100.0..110.0).contains(&o)))
        .expect("the reference's hump of modes 3-4");
    let mut peaks = Vec::new();
    for mesh in [None, Some(12)] {
        let r = solve(
            &plate(m, &[0.0], 0.1, EdgeCondition::Clamped, mesh),
            0.0,
            None,
        );
        let (dg, dc) = compare(&format!("clamped [0] {mesh:?}"), &r, &b);
        let h = r
            .humps
            .iter()
            .find(|h| h.modes == (3, 4))
            .expect("the hump of modes 3-4");
        println!(
            "  hump {h:?}: peak {:+.3} %, onset {:+.3} % against the reference {hump:?}",
            100.0 * (h.peak_g / hump.peak_g - 1.0),
            100.0 * (h.beta_onset / hump.onset.unwrap() - 1.0)
        );
        assert!(dg.abs() < 1e-3 && dc.abs() < 1e-3);
        assert_eq!(r.coalescing_modes, Some((1, 3)));
        assert!(r.beta_g.unwrap() > r.beta_cr.unwrap());
        assert!(h.beta_end.is_some_and(|e| e < r.beta_cr.unwrap()), "{h:?}");
        assert!(
            r.warnings.iter().any(|w| w.contains("3-4")),
            "{:?}",
            r.warnings
        );
        peaks.push(h.peak_g);
    }
    let tol = [5e-2, 2e-2];
    for (p, t) in peaks.iter().zip(tol) {
        assert!(rel(*p, hump.peak_g) < t, "{peaks:?} {hump:?}");
    }
    assert!(peaks[0] < peaks[1] && peaks[1] < hump.peak_g, "{peaks:?}");
}

/// Damping on the whole operator never lowers a boundary; modal damping can
/// (formulation.md, "Required damping"; Ziegler–Bolotin). The two-mode side of modal ζ
/// against Routh–Hurwitz is `small_modal_damping_destabilises_below_the_coalescence`
/// (`flutter/damped.rs`), the march's β_g on two modes against the closed form
/// `beta_g_on_two_modes_is_at_or_above_the_onset` (`flutter/march.rs`), and the SS
/// plate's ζ → 0 limit (15 % below the onset) is
/// `ss_plate_small_modal_damping_limit_is_15_percent_below_coalescence` (tests/flutter.rs).
/// Here, the SS isotropic plate (8 × 8, default search): with modal ζ = 1e-3 and
/// `structural_damping_g` = 0 the headline β_cr (the damped boundary) lies below the
/// undamped onset (λ 434.75 against 512.36: 0.849 ×; asserted below 0.9 ×), which is
/// reported as `undamped_beta_cr`; without damping in the flow β_g at g = 1e-4, 1e-3,
/// 0.01, 0.03 is at or above the undamped onset (λ 512.3574, 512.3578, 512.4378,
/// 513.0854) and matches the reference (p = 10) within 1e-3 as in
/// `dowell_plates_beta_g_and_onset` (measured −0.057 % to −0.058 %).
#[test]
fn whole_operator_g_never_lowers_the_boundary_modal_zeta_does() {
    let gs = [1e-4, 1e-3, 0.01, 0.03];
    let m = alu();
    let d = rigidity(&m, 0.1);
    let w = Wall::isotropic(m.e1, m.nu12, m.rho, 0.1);
    let model = plate(m, &[0.0], 0.1, EdgeCondition::SimplySupported, None);
    let undamped = solve(&model, 0.0, Some(0.0));
    let on = undamped.beta_cr.unwrap();
    let zeta = model
        .flutter(
            &Flow {
                damping_ratio: 1e-3,
                ..Default::default()
            },
            &FlutterOptions {
                structural_damping_g: Some(0.0),
                ..Default::default()
            },
        )
        .unwrap();
    let damped = zeta.beta_cr.unwrap();
    println!(
        "SS plate: undamped onset lambda {:.4}; modal zeta 1e-3: beta_cr lambda {:.4} ({:.4} x), undamped_beta_cr {:?}",
        on * 1000.0 / d,
        damped * 1000.0 / d,
        damped / on,
        zeta.undamped_beta_cr.map(|b| b * 1000.0 / d)
    );
    assert!(damped < 0.9 * on, "damped {damped} undamped {on}");
    assert!(rel(zeta.undamped_beta_cr.unwrap(), on) < 1e-6);
    for g in gs {
        let r = solve(&model, 0.0, Some(g));
        let b = plate_reference(&w, false, 10, 0.0, g, d, 1000);
        let (dg, _) = compare(&format!("SS plate, g {g}"), &r, &b);
        assert!(r.beta_g.unwrap() >= on, "g {g}: {:?} below {on}", r.beta_g);
        assert!(b.beta_g >= b.beta_cr());
        assert!(rel(r.beta_cr.unwrap(), on) < 1e-6);
        assert!(dg.abs() < 1e-3);
    }
}
