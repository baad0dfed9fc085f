//! Flutter boundaries of plates against the literature and independent Ritz solutions.

use super::reference::Wall;
use super::reference::damping::{proportional_boundary, vanishing_damping_limit};
use super::reference::ritz_plate::plate_flutter;
use super::support::*;
use aeroshell::flutter::{AeroDamping, Flow, FlutterOptions, FlutterResult};
use aeroshell::laminate::Laminate;
use aeroshell::mesh::EdgeCondition;

fn flutter(lam: Laminate, edge: EdgeCondition, nx: usize, psi: f64) -> FlutterResult {
    flutter_at_g(lam, edge, nx, psi, None)
}

/// As [`flutter`] at structural damping `g` (`None`: the default).
fn flutter_at_g(
    lam: Laminate,
    edge: EdgeCondition,
    nx: usize,
    psi: f64,
    g: Option<f64>,
) -> FlutterResult {
    flutter_at(&square_plate(lam, edge, nx), psi, g)
}

/// λ = β a³ / D and k = ω a² √(ρh/D) of an isotropic plate (a = 10).
fn lambda_k(r: &FlutterResult, h: f64) -> (f64, f64) {
    let m = alu();
    let d = rigidity(&m, h);
    (
        r.beta_cr.unwrap() * 1000.0 / d,
        r.omega_cr.unwrap() * 100.0 * (m.rho * h / d).sqrt(),
    )
}

/// Simply supported isotropic square plate: λ_cr = 512.6 within 0.3 %, k_cr ≈ 43.0
/// (Dowell; our Ritz: 512.65, 42.99), coalescence of modes 1 and 2.
#[test]
fn simply_supported_isotropic_plate() {
    let r = flutter(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::SimplySupported,
        8,
        0.0,
    );
    let (lam, k) = lambda_k(&r, 0.1);
    println!(
        "SS plate: lambda {lam:.2}, k {k:.3}, {} modes",
        r.info.modes_used
    );
    assert!(rel(lam, 512.6) < 3e-3, "lambda {lam}");
    assert!(rel(k, 43.0) < 5e-3, "k {k}");
    assert_eq!(r.coalescing_modes, Some((1, 2)));
    assert!(
        r.info.converged,
        "mode count did not converge: {:?}",
        r.info.history
    );
}

/// Clamped isotropic square plate: λ_cr ≈ 850 within 0.5 % (our Ritz: 851.15).
#[test]
fn clamped_isotropic_plate() {
    let r = flutter(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::Clamped,
        8,
        0.0,
    );
    let (lam, _) = lambda_k(&r, 0.1);
    println!(
        "clamped plate: lambda {lam:.2}, {} modes",
        r.info.modes_used
    );
    assert!(rel(lam, 850.0) < 5e-3, "lambda {lam}");
    assert!(rel(lam, 851.15) < 3e-3, "lambda {lam} vs Ritz 851.15");
}

/// Seed Table 2: clamped boron–epoxy [(0/90)2]s and [0/90] plates (a = 10, h = 0.1).
/// Converged FE β* = β a³/(E2 h³) against the independent Ritz solution (full Ritz
/// space, Jacobi-polynomial basis, in-plane coupling included) within 0.5 %.
#[test]
fn seed_table2_against_ritz() {
    let m = boron_epoxy();
    for angles in [
        vec![0.0, 90.0, 0.0, 90.0, 90.0, 0.0, 90.0, 0.0],
        vec![0.0, 90.0],
    ] {
        let lam = Laminate::from_angles(m, &angles, 0.1).unwrap();
        let wall = Wall::from_plies(m.e1, m.e2, m.g12, m.nu12, m.rho, &angles, 0.1);
        let (ritz_beta, _) = plate_flutter(&wall, 10.0, 10.0, true, 10, 0.0).unwrap();
        let r = flutter(lam, EdgeCondition::Clamped, 8, 0.0);
        let star = |b: f64| b * 1000.0 / (m.e2 * 1e-3);
        println!(
            "{angles:?}: FE beta* {:.2}, Ritz {:.2}, modes {:?}",
            star(r.beta_cr.unwrap()),
            star(ritz_beta),
            r.coalescing_modes
        );
        assert!(
            rel(r.beta_cr.unwrap(), ritz_beta) < 5e-3,
            "FE {} Ritz {}",
            star(r.beta_cr.unwrap()),
            star(ritz_beta)
        );
    }
}

/// A complex interval that one march step would span is found: the clamped [0] plate of
/// the seed's Fig. 1 (E1/E2 = 5) has modes 3–4 complex from β ≈ 104 to 132 (a weak hump,
/// peak g ≈ 7e-3), before the strong modes 1–3 onset at ≈ 287.5. One march step can
/// span the whole interval (from 35 to 141, the pair swapped). At g = 0 the hump is β_cr
/// at every count of the loop from 12 on (within 0.5 %); at the default g = 0.01 it is a
/// hump below β_g, listed with its peak, and β_cr is the strong onset. Against the
/// independent Ritz solution (10 × 10
/// functions, full Ritz space, its own march with steps ≤ 10 % of β; 12 × 12 agrees to
/// 2e-6): the onset is set by the 2.7 % gap between modes 3 and 4, which the mesh resolves
/// less well than the frequencies themselves (8 × 8: gap 90.1 rad/s against 94.3), so it
/// converges from below, −2.4 %, −0.48 %, −0.15 % on 8², 12², 16², and the 16 × 16 value
/// is checked to 0.5 %.
#[test]
fn hump_inside_one_step_is_found() {
    let m = aeroshell::laminate::Material::new(5.0e6, 1.0e6, 0.35e6, 0.3, 0.15e-3).unwrap();
    let wall = Wall::from_plies(m.e1, m.e2, m.g12, m.nu12, m.rho, &[0.0], 0.1);
    let (ritz, _) = plate_flutter(&wall, 10.0, 10.0, true, 10, 0.0).unwrap();
    let solve_at = |nx: usize, g: Option<f64>| {
        flutter_at_g(
            Laminate::from_angles(m, &[0.0], 0.1).unwrap(),
            EdgeCondition::Clamped,
            nx,
            0.0,
            g,
        )
    };
    let solve = |nx: usize| solve_at(nx, Some(0.0));
    let r = solve(8);
    let fe = r.beta_cr.unwrap();
    let history: Vec<_> = r
        .info
        .history
        .iter()
        .map(|s| (s.modes, s.beta_cr))
        .collect();
    println!(
        "clamped [0], 8 x 8, g = 0: {fe:.3} {:?}; Ritz {ritz:.3}; {history:?}",
        r.coalescing_modes,
    );
    assert_eq!(r.coalescing_modes, Some((3, 4)));
    assert_eq!(r.beta_g, r.beta_cr, "g = 0: beta_g is the first onset");
    for s in r.info.history.iter().filter(|s| s.modes >= 12) {
        assert!(rel(s.beta_cr.unwrap(), fe) < 5e-3, "{history:?}");
    }
    let d = solve_at(8, None);
    let hump = d
        .humps
        .iter()
        .find(|h| h.modes == (3, 4))
        .expect("the hump below beta_g");
    println!(
        "g = 0.01: beta_cr {:?} ({:?}), beta_g {:?}; hump {hump:?}",
        d.beta_cr, d.coalescing_modes, d.beta_g
    );
    assert!(rel(hump.beta_onset, fe) < 1e-5, "{hump:?}");
    assert!(hump.peak_g > 0.0 && hump.peak_g < 0.01, "{hump:?}");
    assert!(hump.beta_end.is_some_and(|e| e < d.beta_cr.unwrap()));
    assert!(d.beta_cr.unwrap() > 2.5 * fe, "{:?}", d.beta_cr);
    assert!(d.beta_g.unwrap() > d.beta_cr.unwrap());
    let fine: Vec<f64> = [12, 16].map(|nx| solve(nx).beta_cr.unwrap()).to_vec();
    println!("12 x 12: {:.3}, 16 x 16: {:.3}", fine[0], fine[1]);
    assert!(fe < fine[0] && fine[0] < fine[1] && fine[1] < ritz);
    assert!(rel(fine[1], ritz) < 5e-3, "FE {} Ritz {ritz}", fine[1]);
    assert!(rel(fe, ritz) < 3e-2, "FE {fe} Ritz {ritz}");
}

/// Flow-angle symmetries: β_cr(ψ) = β_cr(ψ + 180°) for any plate (reversing the flow
/// transposes the aerodynamic coupling), β_cr(ψ) = β_cr(−ψ) for a specially orthotropic one.
#[test]
fn flow_angle_symmetries() {
    let m = boron_epoxy();
    let general = Laminate::from_layup(m, "[30/-60/15]s", 0.1, &[]).unwrap();
    let model = square_plate(general, EdgeCondition::Clamped, 6);
    let at = |model: &aeroshell::Model, psi: f64| {
        model
            .flutter(
                &Flow {
                    flow_angle_deg: psi,
                    ..Default::default()
                },
                &FlutterOptions::default(),
            )
            .unwrap()
            .beta_cr
            .unwrap()
    };
    for psi in [20.0, 65.0] {
        let (a, b) = (at(&model, psi), at(&model, psi + 180.0));
        assert!(rel(a, b) < 1e-6, "psi {psi}: {a} vs {b}");
    }
    let ortho = square_plate(
        Laminate::from_layup(m, "[0/90]s", 0.1, &[]).unwrap(),
        EdgeCondition::Clamped,
        6,
    );
    for psi in [25.0, 50.0] {
        let (a, b) = (at(&ortho, psi), at(&ortho, -psi));
        assert!(rel(a, b) < 1e-6, "psi {psi}: {a} vs {b}");
    }
}

/// Aerodynamic damping: as μ → 0 the damped boundary tends to the undamped one, and
/// damping raises it.
#[test]
fn damped_boundary_tends_to_undamped() {
    let model = square_plate(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::SimplySupported,
        6,
    );
    let opts = FlutterOptions::default();
    let undamped = model
        .flutter(&Flow::default(), &opts)
        .unwrap()
        .beta_cr
        .unwrap();
    let mut last = f64::INFINITY;
    for mu in [1e-2, 1e-3, 1e-4, 1e-6] {
        let flow = Flow {
            damping: Some(AeroDamping::Mu(mu)),
            ..Default::default()
        };
        let d = model.flutter(&flow, &opts).unwrap().damped.unwrap();
        let b = d.beta.unwrap();
        assert!(
            b >= undamped * (1.0 - 1e-6),
            "mu {mu}: damped {b} below undamped {undamped}"
        );
        assert!(b - undamped <= last, "not decreasing towards undamped");
        last = b - undamped;
    }
    assert!(
        rel(undamped + last, undamped) < 1e-3,
        "mu = 1e-6 still {last} above"
    );
}

/// Aerodynamic damping on whole plates: the FE's damped boundary (companion-form roots on
/// its modal basis, default options) against the Ritz plate's, computed another way: on a
/// wall whose only inertia is transverse (B = 0, so the Ritz keeps w alone) piston theory's
/// C = μ ∫ N Nᵀ is (μ/i0) M, and s² + g s + λ = 0 on each eigenvalue λ of Ω² + β K̄a gives
/// the boundary where (Im λ)² = g² Re λ (`reference::damping::proportional_boundary`, its
/// own scan and bisection). The SS isotropic and the clamped [(0/90)2]s boron–epoxy square
/// plates (8 × 8), μ = g i0 at g = 0.1 and 1 × ω1, and μ growing with β (`mach`,
/// `velocity`: g = β (M² − 2)/((M² − 1) V i0), M = 2, V chosen so that g = ω1/2 at the
/// undamped β_cr). Tolerance 0.5 % (the mesh and modal errors of the undamped boundary:
/// Ritz 12² functions, lowest 40 modes); observed −0.10, −0.20, −0.16 % (SS; undamped
/// −0.07 %) and +0.07 % (clamped), and every damped boundary is above the undamped one.
#[test]
fn damped_plates_match_the_ritz_proportional_boundary() {
    use super::reference::numerics::ModalFlutter;
    use super::reference::ritz_plate::PlateRitz;
    let boron = boron_epoxy();
    for (name, lam, wall, edge) in [
        (
            "SS isotropic",
            Laminate::single(alu(), 0.1).unwrap(),
            Wall::isotropic(1.0e7, 0.3, 2.5e-4, 0.1),
            EdgeCondition::SimplySupported,
        ),
        (
            "clamped [(0/90)2]s boron",
            Laminate::from_layup(boron, "[(0/90)2]s", 0.1, &[]).unwrap(),
            Wall::from_plies(
                boron.e1,
                boron.e2,
                boron.g12,
                boron.nu12,
                boron.rho,
                &[0.0, 90.0, 0.0, 90.0, 90.0, 0.0, 90.0, 0.0],
                0.1,
            ),
            EdgeCondition::Clamped,
        ),
    ] {
        let clamped = edge == EdgeCondition::Clamped;
        let ritz = PlateRitz::new(&wall, 10.0, 10.0, clamped, 12, 0.0);
        assert_eq!(ritz.fields.len(), 1, "the Ritz keeps w alone");
        let sys = ModalFlutter::new(&ritz.k, &ritz.m, &ritz.ka, Some(40));
        let omega1 = sys.omega2[0].sqrt();
        let model = square_plate(lam, edge, 8);
        let opts = FlutterOptions::default();
        let undamped = model
            .flutter(&Flow::default(), &opts)
            .unwrap()
            .beta_cr
            .unwrap();
        let (mach, i0) = (2.0, wall.i0);
        let factor = (mach * mach - 2.0) / (mach * mach - 1.0);
        // V such that g = ω1/2 at the undamped β_cr: β factor / (V i0) = ω1 / 2.
        let velocity = undamped * factor / (i0 * 0.5 * omega1);
        // (damping, g(β) = μ/i0)
        type Damping = (AeroDamping, Box<dyn Fn(f64) -> f64>);
        let cases: [Damping; 3] = [
            (
                AeroDamping::Mu(0.1 * omega1 * i0),
                Box::new(move |_| 0.1 * omega1),
            ),
            (AeroDamping::Mu(omega1 * i0), Box::new(move |_| omega1)),
            (
                AeroDamping::MachVelocity { mach, velocity },
                Box::new(move |b| b * factor / (velocity * i0)),
            ),
        ];
        for (damping, g) in cases {
            let flow = Flow {
                damping: Some(damping),
                ..Default::default()
            };
            let fe = model.flutter(&flow, &opts).unwrap().damped.unwrap();
            let fe = fe.beta.unwrap();
            let reference =
                proportional_boundary(&sys.omega2, &sys.kabar, g, 4.0 * undamped, 4096).unwrap();
            println!(
                "{name}, {damping:?}: FE {fe:.6e}, Ritz {reference:.6e} ({:+.3} %), undamped {undamped:.6e}",
                100.0 * (fe / reference - 1.0)
            );
            assert!(rel(fe, reference) < 5e-3, "FE {fe} Ritz {reference}");
            assert!(fe > undamped, "damped {fe} not above undamped {undamped}");
        }
    }
}

/// Modal truncation against the full-order system on a small mesh.
#[test]
fn modal_boundary_matches_full_order() {
    let model = square_plate(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::SimplySupported,
        4,
    );
    let r = model
        .flutter(
            &Flow::default(),
            &FlutterOptions {
                full_order_check: true,
                ..Default::default()
            },
        )
        .unwrap();
    let full = r.info.full_order_beta.unwrap();
    assert!(
        rel(r.beta_cr.unwrap(), full) < 2e-3,
        "modal {} full {full}",
        r.beta_cr.unwrap()
    );
}

/// The search ends at β_g by default; `extend_past_boundary` carries the same march on
/// (β_cr, β_g and the first intervals unchanged, more intervals and loci beyond), and
/// `None` searches to the limit. Checked on the clamped cross-ply plate and on a
/// graphite-epoxy [0/0/0/90]s cylinder strip at n = 18 (the seed's Fig. 8 wall at
/// θ = 0), whose first coalescence is weak (growth 1e-3 of its frequency just past
/// onset) and still reaches g = 0.01.
#[test]
fn search_stops_at_beta_g_unless_extended() {
    use aeroshell::flutter::FlutterBases;
    let plate = square_plate(
        Laminate::from_layup(boron_epoxy(), "[(0/90)2]s", 0.1, &[]).unwrap(),
        EdgeCondition::Clamped,
        5,
    );
    let cylinder = seed_strip(
        Laminate::from_layup(graphite_epoxy(), "[0/0/0/90]s", 0.04, &[]).unwrap(),
        18,
    );
    let opts = FlutterOptions::default();
    for (name, model) in [("plate", &plate), ("cylinder", &cylinder)] {
        let bases = FlutterBases::new(model, &opts).unwrap();
        let flow = Flow::default();
        let at = bases
            .flutter_at(&flow, opts.extend_past_boundary, None)
            .unwrap();
        let past = bases.flutter_at(&flow, Some(1.5), None).unwrap();
        let all = bases.flutter_at(&flow, None, None).unwrap();
        let beta_g = at.beta_g.expect("a boundary");
        println!(
            "{name}: beta_cr {:?} beta_g {beta_g}, humps {:?}; {} / {} / {} intervals",
            at.beta_cr,
            at.humps
                .iter()
                .map(|h| (h.modes, h.beta_onset, h.peak_g))
                .collect::<Vec<_>>(),
            at.coalescences.len(),
            past.coalescences.len(),
            all.coalescences.len()
        );
        assert!(at.humps.iter().all(|h| h.peak_g < 0.01));
        assert!(at.info.beta_searched >= beta_g);
        assert!(at.beta_cr.unwrap() <= beta_g);
        let limit = (1.5 * beta_g).min(at.info.beta_max);
        assert!(rel(past.info.beta_searched, limit) < 1e-12);
        assert_eq!(all.info.beta_searched, all.info.beta_max);
        for r in [&past, &all] {
            assert_eq!(r.beta_cr, at.beta_cr);
            assert_eq!(r.beta_g, at.beta_g);
            assert_eq!(r.info.history, at.info.history);
            let k = at.coalescences.len();
            for (x, y) in r.coalescences[..k].iter().zip(&at.coalescences) {
                assert_eq!((x.modes, x.beta_onset), (y.modes, y.beta_onset));
            }
            assert!(r.loci.beta.len() > at.loci.beta.len());
        }
        assert!(all.coalescences.len() >= past.coalescences.len());
    }
}

/// A clamped 2 : 1 aluminium plate with the flow along its short side (a = 10, b = 20):
/// near-crossings of nearly uncoupled higher modes open humps (peak g ~1e-5) whose β
/// depends on the mesh and basis (FE: 422 on 8², 172 on 16 × 32, 65 on 24²; the Ritz
/// reference with 12 × 12 functions finds one at 91 between modes near ω = 12 700 rad/s);
/// they are listed as humps and are not β_cr. β_cr on the default mesh (8 × 16) is the
/// onset of modes 5–6, which reach g = 0.01, converged in mode count, and within 0.1 %
/// of the 16 × 32 mesh's.
#[test]
fn oblong_clamped_plate_ignores_negligible_crossings() {
    use aeroshell::mesh::Boundary;
    use aeroshell::{Geometry, Model, ModelOptions};
    let opts = FlutterOptions::default();
    let solve = |mesh: Option<(usize, usize)>| {
        let model = Model::new(
            Geometry::Plate {
                length: 10.0,
                width: 20.0,
            },
            Laminate::single(alu(), 0.1).unwrap(),
            Boundary::all(EdgeCondition::Clamped),
            ModelOptions {
                nx: mesh.map(|m| m.0),
                ny: mesh.map(|m| m.1),
                ..Default::default()
            },
        )
        .unwrap();
        let r = model.flutter(&Flow::default(), &opts).unwrap();
        let beta = r.beta_cr.unwrap();
        println!(
            "clamped 10 x 20 on {} x {}: beta_cr {beta:.3} modes {:?} peak g {:?}, converged {}; before it {:?}",
            model.mesh().nx(),
            model.mesh().ny(),
            r.coalescing_modes,
            r.critical().map(|c| c.peak_g),
            r.info.converged,
            r.coalescences
                .iter()
                .take_while(|c| c.beta_onset < beta)
                .map(|c| (c.modes, c.beta_onset, c.peak_g))
                .collect::<Vec<_>>()
        );
        assert!(r.critical().unwrap().peak_g >= 0.01);
        for c in r.coalescences.iter().take_while(|c| c.beta_onset < beta) {
            assert!(c.peak_g < 1e-3, "{c:?} below beta_cr");
            assert!(r.humps.contains(c), "{c:?} is a hump");
        }
        ((model.mesh().nx(), model.mesh().ny()), r)
    };
    let (mesh, coarse) = solve(None);
    assert_eq!(mesh, (8, 16));
    assert!(coarse.info.converged, "{:?}", coarse.info.history);
    let (_, fine) = solve(Some((16, 32)));
    assert!(
        fine.coalescences[0].peak_g < 1e-3 && !fine.humps.is_empty(),
        "the fine mesh has a negligible crossing first"
    );
    let (b0, b1) = (coarse.beta_cr.unwrap(), fine.beta_cr.unwrap());
    assert!(rel(b0, b1) < 1e-3, "8 x 16: {b0}, 16 x 32: {b1}");
}

/// Oblong simply supported and clamped isotropic plates (a/b = 2 and 1/2, flow along a)
/// on their default meshes (16 × 8, 8 × 16) against the independent Ritz solution.
/// Separable simply supported plates: modes with different spanwise orders do not couple,
/// so the Ritz search sees the same first coalescence (within 0.3 %). The clamped 2 : 1
/// plate (flow along the long side) likewise; the 1 : 2 clamped plate is
/// `oblong_clamped_plate_ignores_negligible_crossings`.
#[test]
fn oblong_plates_against_ritz() {
    use aeroshell::mesh::Boundary;
    use aeroshell::{Geometry, Model, ModelOptions};
    let h = 0.1;
    let wall = Wall::isotropic(alu().e1, alu().nu12, alu().rho, h);
    for (a, b, edge) in [
        (20.0, 10.0, EdgeCondition::SimplySupported),
        (10.0, 20.0, EdgeCondition::SimplySupported),
        (20.0, 10.0, EdgeCondition::Clamped),
    ] {
        let model = Model::new(
            Geometry::Plate {
                length: a,
                width: b,
            },
            Laminate::single(alu(), h).unwrap(),
            Boundary::all(edge),
            ModelOptions::default(),
        )
        .unwrap();
        let r = model
            .flutter(&Flow::default(), &FlutterOptions::default())
            .unwrap();
        let clamped = edge == EdgeCondition::Clamped;
        let (ritz, _) = plate_flutter(&wall, a, b, clamped, 12, 0.0).unwrap();
        let fe = r.beta_cr.unwrap();
        println!(
            "{a} x {b} {edge:?}: FE {fe:.4} ({:?}, peak g {:?}, {} modes, converged {}), Ritz {ritz:.4}",
            r.coalescing_modes,
            r.critical().map(|c| c.peak_g),
            r.info.modes_used,
            r.info.converged
        );
        assert!(r.info.converged, "{:?}", r.info.history);
        assert!(rel(fe, ritz) < 3e-3, "{a} x {b}: FE {fe} Ritz {ritz}");
    }
}

/// Wide simply supported [0] graphite–epoxy plates in flow across the short side
/// (a = 10 along the flow, b = 30 and 50): the spanwise family (1, n) fills the spectrum,
/// so the loop's 120 frequency-ordered modes hold only m ≤ 4 of the coalescing n = 1
/// family, whose β still moves by 1–3 % per added term (Galerkin: 461.6, 594.4, 574.2,
/// 579.4, 578.4, 579.0 for m ≤ 2 … 7 at b = 30). The extended loop (180, 270, 405 modes)
/// converges; the reference is the least over n = 1..6 of the Navier–Galerkin flutter with
/// 24 sine terms in x (converged to 1e-5). Tolerance 1e-3: the loop's own (0.1 %) plus
/// the default mesh's ≈ 2e-4. The 120-mode value of the 10 × 50 plate is checked to be off
/// by more than 0.5 %, which is why the extension is there.
#[test]
fn wide_orthotropic_plates_converge_against_navier() {
    use super::reference::navier::navier_flutter;
    use aeroshell::laminate::Material;
    use aeroshell::mesh::Boundary;
    use aeroshell::{Geometry, Model, ModelOptions};
    let (e1, e2, g12, nu12, rho, h) = (20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3, 0.1);
    let wall = Wall::from_plies(e1, e2, g12, nu12, rho, &[0.0], h);
    let mat = Material::new(e1, e2, g12, nu12, rho).unwrap();
    for b in [30.0, 50.0] {
        let model = Model::new(
            Geometry::Plate {
                length: 10.0,
                width: b,
            },
            Laminate::single(mat, h).unwrap(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions::default(),
        )
        .unwrap();
        let r = model
            .flutter(&Flow::default(), &FlutterOptions::default())
            .unwrap();
        let reference = (1..=6)
            .map(|n| navier_flutter(&wall, 10.0, b, n, 24))
            .fold(f64::INFINITY, f64::min);
        let fe = r.beta_cr.unwrap();
        let history: Vec<_> = r
            .info
            .history
            .iter()
            .map(|s| (s.modes, s.beta_cr))
            .collect();
        println!(
            "10 x {b}: FE {fe:.3} ({} modes, converged {}), Navier-Galerkin {reference:.3}; {history:?}",
            r.info.modes_used, r.info.converged
        );
        assert!(r.info.converged, "{history:?}");
        assert!(r.info.modes_used > 120);
        assert!(
            rel(fe, reference) < 1e-3,
            "10 x {b}: FE {fe} reference {reference}"
        );
        if b == 50.0 {
            let at120 = r.info.history.iter().find(|s| s.modes == 120).unwrap();
            assert!(rel(at120.beta_cr.unwrap(), reference) > 5e-3, "{at120:?}");
        }
    }
}

/// The extension past `max_modes` is for plates and panels: a strip's bases and loops
/// keep `max_modes` as their last count (its basis holds only the n-wave share).
#[test]
fn strips_do_not_extend_the_mode_count_loop() {
    use aeroshell::flutter::FlutterBases;
    let opts = FlutterOptions::default();
    assert!(opts.extended_max_modes > opts.max_modes);
    let strip = seed_strip(Laminate::single(alu(), 0.04).unwrap(), 12);
    let b = FlutterBases::new(&strip, &opts).unwrap();
    assert_eq!(b.options().extended_max_modes, opts.max_modes);
    let plate = square_plate(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::Clamped,
        4,
    );
    let b = FlutterBases::new(&plate, &opts).unwrap();
    assert_eq!(b.options().extended_max_modes, opts.extended_max_modes);
}

/// Angle-ply [±45]2s boron-epoxy square plates (D16, D26 ≠ 0), simply supported and
/// clamped, default 8 × 8 mesh, against the independent Ritz solution (12 × 12 functions
/// per field, in-plane fields and the 16/26 terms included): within 0.1 % (measured 0.07 %
/// and 0.05 %; 0.01 % and 0.016 % on 12 × 12).
#[test]
fn angle_ply_plates_against_ritz() {
    let m = boron_epoxy();
    let angles = [45.0, -45.0, 45.0, -45.0, -45.0, 45.0, -45.0, 45.0];
    for edge in [EdgeCondition::SimplySupported, EdgeCondition::Clamped] {
        let lam = Laminate::from_angles(m, &angles, 0.1).unwrap();
        let wall = Wall::from_plies(m.e1, m.e2, m.g12, m.nu12, m.rho, &angles, 0.1);
        let (ritz, _) =
            plate_flutter(&wall, 10.0, 10.0, edge == EdgeCondition::Clamped, 12, 0.0).unwrap();
        let r = flutter(lam, edge, 8, 0.0);
        let fe = r.beta_cr.unwrap();
        println!(
            "[±45]2s {edge:?}: FE {fe:.4} ({:?}, peak g {:?}), Ritz {ritz:.4}",
            r.coalescing_modes,
            r.critical().map(|c| c.peak_g)
        );
        assert!(r.info.converged, "{:?}", r.info.history);
        assert!(rel(fe, ritz) < 1e-3, "FE {fe} Ritz {ritz}");
    }
}

/// Turning the plate and the flow together changes nothing: a 20 × 10 SS aluminium plate
/// at ψ = 0 and 30° against the 10 × 20 plate at ψ = 90° and 60° (the default meshes are
/// the same 16 × 8 mesh turned), and ψ → ψ + 180°. Measured agreement 1e-11.
#[test]
fn turning_plate_and_flow_together_changes_nothing() {
    use aeroshell::mesh::Boundary;
    use aeroshell::{Geometry, Model, ModelOptions};
    let beta = |a: f64, b: f64, psi: f64| {
        Model::new(
            Geometry::Plate {
                length: a,
                width: b,
            },
            Laminate::single(alu(), 0.1).unwrap(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions::default(),
        )
        .unwrap()
        .flutter(
            &Flow {
                flow_angle_deg: psi,
                ..Default::default()
            },
            &FlutterOptions::default(),
        )
        .unwrap()
        .beta_cr
        .unwrap()
    };
    for (psi, turned) in [(0.0, 90.0), (30.0, 60.0)] {
        let (b0, b1) = (beta(20.0, 10.0, psi), beta(10.0, 20.0, turned));
        assert!(rel(b0, b1) < 1e-8, "psi {psi}: {b0} vs {b1}");
        let b2 = beta(20.0, 10.0, psi + 180.0);
        assert!(rel(b0, b2) < 1e-8, "psi {psi} + 180: {b0} vs {b2}");
    }
}

/// Uniform modal damping ζ = 0.02 puts the SS plate's damped boundary 15 % below the
/// undamped one: the Ziegler–Bolotin effect of the two-mode test
/// `small_modal_damping_destabilises_below_the_coalescence` (`flutter/damped.rs`), on the
/// real basis. Simply supported isotropic square plate (8 × 8, 40 modes): the
/// ζ → 0 limit of the damped boundary from the first-order criterion of
/// `reference::damping::vanishing_damping_limit` (left/right eigenvectors of Ω² + βK̄a,
/// D = diag(2ω); no companion form, no QR roots) on the same reduced system, against
/// `damped_boundary` through `flutter_with_modes` at ζ = 1e-3 (within 2e-5: refinement 1e-6,
/// the O(ζ²) distance and the growth threshold; measured 3.4e-6) and ζ = 0.02 (within 2e-3:
/// the O(ζ²) distance, measured 9.2e-4). The limit is 15 % (14–16 %) below the undamped β_cr,
/// so the 15 % is this effect and not an error. Reduced to the two coalescing modes,
/// (1,1) and (2,1) with ω2/ω1 = 5/2, the closed form gives 2√(ω1ω2)/(ω1 + ω2) = 0.904:
/// 9.6 % below that two-mode coalescence (β = 351 on this mesh; measured 0.9035 with
/// `damped_boundary`); the other streamwise modes (3,1), (4,1), … move the coalescence to
/// 469 and deepen the drop to 15 %. Before the growth threshold was lowered the reported
/// boundary rose back towards the undamped one as ζ → 0 (2.4 % high at ζ = 1e-3 and 12 %
/// at 1e-4 on the default 90 modes; 0.02 was barely affected: 399.0 for 398.5).
#[test]
fn ss_plate_small_modal_damping_limit_is_15_percent_below_coalescence() {
    use aeroshell::eigen::EigenOptions;
    use aeroshell::flutter::Reduced;
    let model = square_plate(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::SimplySupported,
        8,
    );
    let count = 40;
    let (modes, info) = model.modes(count, &EigenOptions::default()).unwrap();
    let opts = FlutterOptions {
        modes: Some(count),
        ..Default::default()
    };
    let at = |zeta: f64| {
        model
            .flutter_with_modes(
                &modes,
                info.clone(),
                &Flow {
                    damping_ratio: zeta,
                    ..Default::default()
                },
                &opts,
            )
            .unwrap()
    };
    let undamped = at(0.0).beta_cr.unwrap();
    let red = Reduced::new(&model, &modes, &Flow::default()).unwrap();
    let n = red.len();
    let d = faer::Mat::from_fn(n, n, |i, j| {
        if i == j {
            2.0 * red.omega2()[i].sqrt()
        } else {
            0.0
        }
    });
    let limit = vanishing_damping_limit(red.omega2(), &red.ka, &d, undamped, 64).unwrap();
    let small = at(1e-3).damped.unwrap().beta.unwrap();
    let note = at(0.02).damped.unwrap().beta.unwrap();
    println!(
        "SS plate, {n} modes: undamped {undamped:.6}, first-order limit {limit:.6} ({:.4}), damped zeta 1e-3 {small:.6}, zeta 0.02 {note:.6} ({:.4})",
        limit / undamped,
        note / undamped
    );
    assert!(rel(small, limit) < 2e-5, "zeta 1e-3: {small} limit {limit}");
    assert!(rel(note, limit) < 2e-3, "zeta 0.02: {note} limit {limit}");
    let drop = 1.0 - limit / undamped;
    assert!((0.14..0.16).contains(&drop), "drop {drop}");
}

/// A panel clamped at its trailing edge x = a and free elsewhere (isotropic, ν = 0, so
/// that it deflects in cylindrical bending exactly) diverges statically: its first
/// branch's ω² passes through zero at the beam value λ = β a³/D = 6.3297 (closed form,
/// `reference::beam`; FE and modal truncation give ≤ 1e-4 on the default 8 × 8 mesh,
/// measured 5e-6). The pair that later meets at ω² < 0 is no flutter (never β_cr). Clamped at the leading edge instead, the same panel flutters and never diverges.
#[test]
fn trailing_edge_clamped_panel_diverges_at_the_beam_value() {
    use super::reference::beam::divergence_lambda;
    use aeroshell::laminate::Material;
    use aeroshell::mesh::Boundary;
    use aeroshell::{Geometry, Model, ModelOptions};
    let (e, h) = (1.0e7, 0.01);
    let mat = Material::isotropic(e, 0.0, 2.5e-4).unwrap();
    let d = e * h * h * h / 12.0;
    let solve = |x0: EdgeCondition, x1: EdgeCondition| {
        let model = Model::new(
            Geometry::Plate {
                length: 1.0,
                width: 1.0,
            },
            Laminate::single(mat, h).unwrap(),
            Boundary {
                x0,
                x1,
                ..Boundary::all(EdgeCondition::Free)
            },
            ModelOptions::default(),
        )
        .unwrap();
        model
            .flutter(&Flow::default(), &FlutterOptions::default())
            .unwrap()
    };
    let r = solve(EdgeCondition::Free, EdgeCondition::Clamped);
    let div = r.divergence.as_ref().expect("divergence");
    let lambda = div.beta / d;
    let want = divergence_lambda();
    println!(
        "trailing edge clamped: lambda_div {lambda:.6} (beam {want:.6}), mode {}",
        div.mode
    );
    assert!((lambda / want - 1.0).abs() < 1e-4, "{lambda} vs {want}");
    assert_eq!(div.mode, 1);
    for c in &r.coalescences {
        if c.omega == 0.0 {
            assert_ne!(r.beta_cr, Some(c.beta_onset), "{c:?}");
        }
    }
    let r = solve(EdgeCondition::Clamped, EdgeCondition::Free);
    assert!(r.divergence.is_none(), "{:?}", r.divergence);
    assert!(r.beta_cr.is_some());
}

/// A search limit below the flutter boundary: no count finds flutter, which never counts
/// as converged, but the ladder stops at `max_modes` (120) instead of climbing to 480
/// modes for nothing (it took minutes): β_cr none, unconverged, 120 modes.
#[test]
fn no_flutter_below_a_small_search_limit_stops_at_max_modes() {
    let model = square_plate(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::SimplySupported,
        8,
    );
    let opts = FlutterOptions {
        beta_max: Some(10.0),
        ..Default::default()
    };
    let flow = Flow {
        flow_angle_deg: 40.0,
        ..Default::default()
    };
    let r = model.flutter(&flow, &opts).unwrap();
    assert_eq!(r.beta_cr, None);
    assert!(!r.info.converged);
    assert_eq!(r.info.modes_used, opts.max_modes);
    assert!(r.info.history.iter().all(|h| h.beta_cr.is_none()));
}
