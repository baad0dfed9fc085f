//! Prestress and linear buckling: buckling loads of plates and cylinders against closed
//! forms and the reference crate's Ritz with its own geometric stiffness, thermal
//! buckling, prestressed natural frequencies and flutter, and the refused inputs.

use super::reference::Wall;
use super::reference::cylinder::{cylinder_ss_axial_buckling, donnell_axial_buckling};
use super::reference::numerics::frequencies;
use super::reference::prestress::{
    buckling_factors, navier_buckling_factor, plate_buckling, prestressed_plate_flutter,
    thermal_force,
};
use super::reference::ritz_shell::{ShellGeom, ShellRitz, prestressed_shell_flutter};
use super::support::*;
use aeroshell::eigen::{EigenMethod, EigenOptions};
use aeroshell::laminate::{Laminate, Material};
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::prestress::{BucklingOptions, Prestress, PrestressState};
use aeroshell::{CircumferentialModel, Error, Geometry, Model, ModelOptions};
use std::f64::consts::PI;

/// An a × b plate on an nx × ny mesh with every edge `edge`.
fn plate(a: f64, b: f64, lam: Laminate, edge: EdgeCondition, nx: usize, ny: usize) -> Model {
    Model::new(
        Geometry::Plate {
            length: a,
            width: b,
        },
        lam,
        Boundary::all(edge),
        ModelOptions {
            nx: Some(nx),
            ny: Some(ny),
            ..Default::default()
        },
    )
    .unwrap()
}

/// μ₁ of `load` on `model`.
fn factor(model: &Model, load: &Prestress) -> f64 {
    model
        .buckling(load, &BucklingOptions::default())
        .unwrap()
        .buckling_factor()
}

/// The alu() material with an isotropic thermal expansion α.
fn hot_alu(alpha: f64) -> Material {
    alu().with_expansion(alpha, alpha).unwrap()
}

/// A graphite–epoxy ply with expansion along and across the fibres.
fn hot_graphite() -> Material {
    graphite_epoxy().with_expansion(-0.3e-6, 16.0e-6).unwrap()
}

/// The reference crate's wall of `angles` of graphite_epoxy() (h total).
fn graphite_wall(angles: &[f64], h: f64) -> Wall {
    let m = graphite_epoxy();
    Wall::from_plies(m.e1, m.e2, m.g12, m.nu12, m.rho, angles, h)
}

/// Simply supported movable (S4) isotropic plates in uniaxial compression: k = N_cr b² /
/// (π² D) = 4 for a/b = 1 and 2 (Timoshenko & Gere). Both solve the static state (it
/// is N11 = nx exactly: the cubic Hermite fields hold the linear u) with three point
/// supports (two translations and the turn in the plane). The (m, 1) modes are cubic
/// Hermite on 8 elements per half-wave: the element's O(h⁴) eigenvalue error is
/// 1.6e-5 here (observed on both, the a/b = 2 plate has twice the elements for its two
/// half-waves); asserted 1e-4.
#[test]
fn simply_supported_movable_plates_have_k_4() {
    let (h, m) = (0.1, alu());
    let d = rigidity(&m, h);
    for (a, nx) in [(10.0, 8), (20.0, 16)] {
        let model = plate(
            a,
            10.0,
            Laminate::single(m, h).unwrap(),
            EdgeCondition::SimplySupportedMovable,
            nx,
            8,
        );
        assert_eq!(
            model.point_supports().len(),
            3,
            "{:?}",
            model.point_supports()
        );
        let b = model
            .buckling(
                &Prestress::edge_loads(-1.0, 0.0, 0.0),
                &BucklingOptions::default(),
            )
            .unwrap();
        let k = b.buckling_factor() * 100.0 / (PI * PI * d);
        let [n11, n22, n12] = b.field.resultants.range();
        println!(
            "SS movable a/b = {}: k = {k:.8}, N11 in {n11:?}, {:?} path",
            a / 10.0,
            b.method
        );
        assert!(rel(k, 4.0) < 1e-4, "k = {k}");
        assert!(rel(n11[0], -1.0) < 1e-10 && rel(n11[1], -1.0) < 1e-10);
        assert!(n22[0].abs().max(n22[1].abs()) < 1e-10 && n12[0].abs().max(n12[1].abs()) < 1e-10);
        assert!(b.warnings.is_empty(), "{:?}", b.warnings);
        assert!(b.residuals.iter().all(|&r| r < 1e-8));
    }
}

/// Specially orthotropic [0/90]s graphite–epoxy plates, S4 edges, uniaxial compression:
/// N_cr = (π²/b²) min over m of [D11 (m b/a)² + 2 (D12 + 2 D66) + D22 (a/(m b))²] (the
/// formula written out here on the core's D), at a/b = 1.5 (m = 1 against 2 close) and
/// 2.5 (m = 2 against 3), membrane and solved state alike. 12 × 8 and 20 × 8 meshes,
/// ≥ 6 elements per half-wave: observed ≤ 1.3e-5; asserted 1e-4.
#[test]
fn specially_orthotropic_plates_match_the_closed_form() {
    let lam = Laminate::from_angles(graphite_epoxy(), &[0.0, 90.0, 90.0, 0.0], 0.1).unwrap();
    let d = lam.abd().d;
    let b = 10.0;
    for (a, nx) in [(15.0, 12), (25.0, 20)] {
        let closed = (1..=10)
            .map(|m| {
                let r = m as f64 * b / a;
                PI * PI / (b * b)
                    * (d[(0, 0)] * r * r
                        + 2.0 * (d[(0, 1)] + 2.0 * d[(2, 2)])
                        + d[(1, 1)] / (r * r))
            })
            .fold(f64::INFINITY, f64::min);
        let model = plate(
            a,
            b,
            lam.clone(),
            EdgeCondition::SimplySupportedMovable,
            nx,
            8,
        );
        for state in PrestressState::ALL {
            let mu = factor(
                &model,
                &Prestress::edge_loads(-1.0, 0.0, 0.0).with_state(state),
            );
            println!(
                "[0/90]s a/b = {}: {state:?} N_cr {mu:.6}, closed form {closed:.6}, {:.2e}",
                a / b,
                mu / closed - 1.0
            );
            assert!(rel(mu, closed) < 1e-4, "{mu} vs {closed}");
        }
    }
}

/// A clamped movable isotropic square plate in uniaxial compression: k = 10.07 (Levy;
/// Timoshenko & Gere), our Ritz 10.073948 (converged in p to 5e-9, within the
/// literature's 4 digits). The clamped modes converge as O(h⁴): 8.4e-4 above the Ritz
/// on 8 × 8, 1.7e-4 on 12 × 12 (ratio 4.9, 1.5⁴ = 5.1); asserted 3e-4 on 12 × 12.
#[test]
fn clamped_movable_square_plate_has_k_10_07() {
    let (h, m) = (0.1, alu());
    let d = rigidity(&m, h);
    let wall = Wall::isotropic(m.e1, m.nu12, m.rho, h);
    let ritz = plate_buckling(&wall, 10.0, 10.0, true, 12, [-1.0, 0.0, 0.0], 1)[0];
    let k_ritz = ritz * 100.0 / (PI * PI * d);
    let ks: Vec<f64> = [8, 12]
        .iter()
        .map(|&n| {
            let model = plate(
                10.0,
                10.0,
                Laminate::single(m, h).unwrap(),
                EdgeCondition::ClampedMovable,
                n,
                n,
            );
            factor(&model, &Prestress::edge_loads(-1.0, 0.0, 0.0)) * 100.0 / (PI * PI * d)
        })
        .collect();
    println!(
        "clamped movable square plate: k = {:.6} (8 x 8), {:.6} (12 x 12); Ritz {k_ritz:.6}",
        ks[0], ks[1]
    );
    assert!(rel(ks[1], k_ritz) < 3e-4, "{} vs {k_ritz}", ks[1]);
    assert!((k_ritz - 10.07).abs() < 0.005);
    assert!(
        ks[0] > ks[1] && ks[1] > k_ritz,
        "not converging from above: {ks:?}"
    );
}

/// Thermal buckling of a simply supported immovable (u = v = w = 0) isotropic square
/// plate: the solved state is N11 = N22 = −E α h ΔT/(1 − ν) exactly (u = v = 0 holds
/// everywhere), and ΔT_cr = 2π² D (1 − ν)/(E α h a²) (formulation.md). 8 × 8: the (1, 1)
/// mode's O(h⁴) error, observed 1.6e-5; asserted 1e-4.
#[test]
fn heated_immovable_isotropic_plate_buckles_at_the_closed_form() {
    let (h, alpha) = (0.1, 1.2e-5);
    let m = hot_alu(alpha);
    let d = rigidity(&m, h);
    let model = plate(
        10.0,
        10.0,
        Laminate::single(m, h).unwrap(),
        EdgeCondition::SimplySupportedImmovable,
        8,
        8,
    );
    let b = model
        .buckling(&Prestress::thermal(1.0), &BucklingOptions::default())
        .unwrap();
    let closed = 2.0 * PI * PI * d * (1.0 - m.nu12) / (m.e1 * alpha * h * 100.0);
    let dtcr = b.delta_t_cr.unwrap();
    let nt = m.e1 * alpha * h / (1.0 - m.nu12);
    let [n11, n22, _] = b.field.resultants.range();
    println!("heated immovable plate: dT_cr {dtcr:.6}, closed form {closed:.6}");
    assert!(rel(dtcr, closed) < 1e-4);
    for r in [n11, n22] {
        assert!(rel(r[0], -nt) < 1e-10 && rel(r[1], -nt) < 1e-10, "{r:?}");
    }
    assert!(rel(b.field.thermal.n[0], nt) < 1e-12);
    assert!(b.warnings.is_empty(), "{:?}", b.warnings);
}

/// Thermal buckling of laminated simply supported immovable square plates, graphite–
/// epoxy with α1 = −0.3e-6, α2 = 16e-6: the cross-ply [0/90]s against Navier's biaxial
/// closed form, the angle-ply [±45]s (D16, D26 ≠ 0, no closed form) against the Ritz of
/// the reference crate, each with the reference's own thermal resultants (the held
/// state is N = −N_T exactly). The cross-ply converges as the isotropic plate (observed
/// 2.8e-5 on 8 × 8; asserted 1e-4). On the angle-ply the twisting moment D16 w_xx +
/// D26 w_yy of a simply supported edge is singular at the corners, and both solutions
/// converge at about first order from above: FE 119.705, 119.476, 119.366, 119.260 on
/// 8², 12², 16², 24² elements, Ritz 119.386, 119.292, 119.234, 119.197, 119.171 at
/// p = 10 … 18 (their limit ≈ 119.05). FE 8 × 8 against Ritz p = 10, 12 × 12 against
/// p = 14: 2.7e-3 and 2.0e-3; asserted 3e-3, with both falling from above.
#[test]
fn heated_laminated_plates_match_navier_and_ritz() {
    let h = 0.1;
    let props = {
        let g = graphite_epoxy();
        (g.e1, g.e2, g.g12, g.nu12)
    };
    let mut history = Vec::new();
    for (angles, n) in [
        (vec![0.0, 90.0, 90.0, 0.0], 8),
        (vec![45.0, -45.0, -45.0, 45.0], 8),
        (vec![45.0, -45.0, -45.0, 45.0], 12),
    ] {
        let lam = Laminate::from_angles(hot_graphite(), &angles, h).unwrap();
        let model = plate(
            10.0,
            10.0,
            lam,
            EdgeCondition::SimplySupportedImmovable,
            n,
            n,
        );
        let dtcr = model
            .buckling(&Prestress::thermal(1.0), &BucklingOptions::default())
            .unwrap()
            .delta_t_cr
            .unwrap();
        let nt = thermal_force(props, (-0.3e-6, 16.0e-6), &angles, h, 1.0);
        let wall = graphite_wall(&angles, h);
        let reference = if angles[0] == 0.0 {
            navier_buckling_factor(&wall, 10.0, 10.0, -nt[0], -nt[1])
        } else {
            plate_buckling(&wall, 10.0, 10.0, false, n + 2, [-nt[0], -nt[1], -nt[2]], 1)[0]
        };
        println!(
            "heated {angles:?} ({n} x {n}): dT_cr {dtcr:.6}, reference {reference:.6}, {:.2e}",
            dtcr / reference - 1.0
        );
        if angles[0] == 0.0 {
            assert!(rel(dtcr, reference) < 1e-4);
        } else {
            assert!(rel(dtcr, reference) < 3e-3);
            history.push((dtcr, reference));
        }
    }
    // both from above, both falling
    let [(fe8, ritz10), (fe12, ritz14)] = history[..] else {
        unreachable!()
    };
    assert!(fe12 < fe8 && ritz14 < ritz10 && fe12 > ritz14);
}

/// A prestressed model's natural frequencies: on the S4 square plate under N11 = nx the
/// Navier modes stay sin(mπx/a) sin(nπy/b) and i0 ω² = π⁴ D (p² + q²)² + nx π² p²
/// (p = m/a, q = n/b): the first four at nx = −0.5 N_cr within the 12 × 12 mesh's
/// frequency error (observed ≤ 9.8e-5 in ω², the (2, 1) mode with 6 elements per
/// half-wave; 4.9e-4 on 8 × 8); asserted 1.5e-4.
#[test]
fn prestressed_frequencies_match_navier() {
    let (h, m) = (0.1, alu());
    let d = rigidity(&m, h);
    let ncr = 4.0 * PI * PI * d / 100.0;
    let model = plate(
        10.0,
        10.0,
        Laminate::single(m, h).unwrap(),
        EdgeCondition::SimplySupportedMovable,
        12,
        12,
    )
    .prestressed(&Prestress::edge_loads(-0.5 * ncr, 0.0, 0.0))
    .unwrap();
    let i0 = m.rho * h;
    let mut navier: Vec<f64> = (1..=4)
        .flat_map(|a| (1..=4).map(move |b| (a, b)))
        .map(|(a, b)| {
            let (p, q) = (a as f64 / 10.0, b as f64 / 10.0);
            (PI.powi(4) * d * (p * p + q * q).powi(2) - 0.5 * ncr * PI * PI * p * p) / i0
        })
        .collect();
    navier.sort_by(f64::total_cmp);
    // the lowest 4 of the model: bending modes (the in-plane ones lie far above)
    let (modes, _) = model.modes(4, &EigenOptions::default()).unwrap();
    for (i, (&fe, &nv)) in modes.omega2.iter().zip(&navier).enumerate() {
        println!(
            "mode {i}: omega^2 {fe:.6e}, Navier {nv:.6e}, {:.2e}",
            fe / nv - 1.0
        );
        assert!(rel(fe, nv) < 1.5e-4, "mode {i}: {fe} vs {nv}");
    }
    assert!(model.prestress().is_some());
    assert!(
        rel(
            model.base_stiffness().val()[0],
            plate(
                10.0,
                10.0,
                Laminate::single(m, h).unwrap(),
                EdgeCondition::SimplySupportedMovable,
                12,
                12
            )
            .stiffness()
            .val()[0]
        ) < 1e-15
    );
}

/// Flutter of the simply supported isotropic square plate (λ = β a³/D, flow along x)
/// against its compression N11/N_cr and its heating ΔT/ΔT_cr up to 0.9 of buckling,
/// against the reference crate's plate Ritz (p = 10) with its own geometric stiffness:
/// compression on S4 edges, heating on S1 (immovable) edges, where the solved state is
/// the uniform N = −N_T, so that the Ritz carries the same state. λ_cr falls from 512.6
/// to ≈ 220 (compression) and ≈ 359 (heating) at 0.9. The FE on 8 × 8 with its
/// converged mode count stays within 5.4e-4 of the Ritz at every level (the unstressed
/// plate's mesh error, −5.4e-4, shrinks as the coalescing modes soften); asserted 1e-3.
#[test]
fn flutter_falls_with_compression_and_heating_as_the_ritz() {
    let (h, alpha) = (0.1, 1.2e-5);
    let m = hot_alu(alpha);
    let d = rigidity(&m, h);
    let wall = Wall::isotropic(m.e1, m.nu12, m.rho, h);
    let ncr = 4.0 * PI * PI * d / 100.0;
    // biaxial: N11 = N22 = −E α h ΔT/(1 − ν) = −2π² D/a² at ΔT_cr
    let nt_cr = 2.0 * PI * PI * d / 100.0;
    let dt_cr = nt_cr * (1.0 - m.nu12) / (m.e1 * alpha * h);
    let movable = plate(
        10.0,
        10.0,
        Laminate::single(m, h).unwrap(),
        EdgeCondition::SimplySupportedMovable,
        8,
        8,
    );
    let immovable = plate(
        10.0,
        10.0,
        Laminate::single(m, h).unwrap(),
        EdgeCondition::SimplySupportedImmovable,
        8,
        8,
    );
    let mut last = [f64::INFINITY; 2];
    for f in [0.0, 0.3, 0.6, 0.9] {
        for (i, (model, load, n)) in [
            (
                &movable,
                Prestress::edge_loads(-f * ncr, 0.0, 0.0),
                [-f * ncr, 0.0, 0.0],
            ),
            (
                &immovable,
                Prestress::thermal(f * dt_cr),
                [-f * nt_cr, -f * nt_cr, 0.0],
            ),
        ]
        .into_iter()
        .enumerate()
        {
            let r = flutter_at(&model.prestressed(&load).unwrap(), 0.0, None);
            let lam = r.beta_cr.unwrap() * 1000.0 / d;
            let c = prestressed_plate_flutter(&wall, 10.0, 10.0, false, 10, 0.0, n).unwrap();
            let lr = c.beta * 1000.0 / d;
            let what = ["N11/N_cr", "dT/dT_cr"][i];
            println!(
                "{what} = {f}: lambda_cr {lam:.4}, Ritz {lr:.4} ({:.2e}), modes {:?}",
                lam / lr - 1.0,
                r.coalescing_modes
            );
            assert!(rel(lam, lr) < 1e-3, "{what} = {f}: {lam} vs {lr}");
            assert_eq!(r.coalescing_modes, Some((1, 2)));
            assert!(lam < last[i]);
            last[i] = lam;
        }
    }
}

/// A cylinder under axial compression in the membrane state (N11 = P, the classical
/// closed forms' assumption), on the default harmonic ring (20 and 40 elements along the
/// generator, simply supported S2 ends), R/h = 100, L = R: for n = 2, 6, 10 the lowest
/// factor at that n is the least over m of the exact (m, n) solution of the same theory
/// (Sanders strains, Donnell's rotations in K_G; `cylinder_ss_axial_buckling`). The
/// cubic Hermite error in s is O(h⁴): observed 5.5e-4, 1.9e-4, 9e-6 on 20 elements and
/// 3.6e-5, 1.2e-5, 5.7e-7 on 40 (m = 6, 5, 3 half-waves); asserted 1e-3 and 6e-5.
/// Donnell's classical formula for the same (m, n) drops the u, v terms of the
/// curvatures: it is 1.0e-4, 1.2e-3 and 6.5e-3 above (asserted within 1 %). The least
/// over n = 1…14 is the exact theory's least over (m, n), (1, 7), to round-off (one
/// half-wave along 20 elements), and 1.8 % below the classical
/// N_cl = E h²/(R √(3(1 − ν²))) of Donnell's asymptotic theory (asserted within 2 %).
#[test]
fn axially_compressed_cylinder_matches_the_classical_value() {
    let (e, nu, h, r, l) = (1.0e7, 0.3, 0.1, 10.0, 10.0);
    let mat = Material::isotropic(e, nu, 2.5e-4).unwrap();
    let wall = Wall::isotropic(e, nu, 2.5e-4, h);
    let d = rigidity(&mat, h);
    let ring = |n: usize, nx: usize| {
        Model::new(
            Geometry::Cylinder {
                length: l,
                radius: r,
            },
            Laminate::single(mat, h).unwrap(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                n: Some(n),
                nx: Some(nx),
                ..Default::default()
            },
        )
        .unwrap()
    };
    let load = Prestress::axial(-1.0).with_state(PrestressState::Membrane);
    for n in [2usize, 6, 10] {
        let (m, exact) = (1..=30)
            .map(|m| (m, -cylinder_ss_axial_buckling(&wall, l, r, m, n)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        let donnell = -donnell_axial_buckling(e, h, d, l, r, m, n);
        let fe: Vec<f64> = [20, 40]
            .iter()
            .map(|&nx| factor(&ring(n, nx), &load))
            .collect();
        println!(
            "cylinder n = {n}: N_cr {:.6} (20), {:.6} (40); exact {exact:.6} (m = {m}); Donnell {donnell:.4}",
            fe[0], fe[1]
        );
        assert!(rel(fe[0], exact) < 1e-3 && rel(fe[1], exact) < 6e-5);
        assert!(rel(exact, donnell) < 1e-2);
    }
    let (n_min, least) = (1..=14)
        .map(|n| (n, factor(&ring(n, 20), &load)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    let exact = (1..=14)
        .flat_map(|n| (1..=30).map(move |m| (m, n)))
        .map(|(m, n)| -cylinder_ss_axial_buckling(&wall, l, r, m, n))
        .fold(f64::INFINITY, f64::min);
    let classical = e * h * h / (r * (3.0 * (1.0 - nu * nu)).sqrt());
    println!("least over n: {least:.4} (n = {n_min}), exact {exact:.4}, classical {classical:.4}");
    assert!(rel(least, exact) < 1e-6);
    assert!(rel(least, classical) < 2e-2);
}

/// The solved state of the axially loaded cylinder: N11 = P along the whole generator
/// (axial equilibrium: nothing else carries the load; recovered from the displacements,
/// it holds weakly: observed 1e-4 off in the ends' bending layer on 20 elements,
/// asserted 2e-4), while the S2 ends, holding w, restrain the Poisson expansion: N22
/// tends to ν N11 = −0.3 at an end (−0.287 at the first Gauss point) in a bending layer
/// of length ≈ √(R h) that has decayed at mid-length. The ring and the cyclic strip
/// (same generator mesh) carry the same state. Every curved structure is warned about.
/// On a 20° cone the wall carries the axial force N11 r cos α, constant away from the
/// ends (observed within 3e-4 over the middle half) and 0.43 % below the membrane r1 P
/// (the rest goes into the ends' w supports, whose normal reaction has an axial
/// component on a cone: a shell effect, the same on 40 elements to 1e-5); asserted
/// 1e-3, 1 % and 1e-4.
#[test]
fn solved_state_of_shells_of_revolution() {
    let mat = Material::isotropic(1.0e7, 0.3, 2.5e-4).unwrap();
    let lam = Laminate::single(mat, 0.1).unwrap();
    let shell = |g: Geometry, cm: CircumferentialModel| {
        Model::new(
            g,
            lam.clone(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                n: Some(4),
                nx: Some(20),
                ny: (cm == CircumferentialModel::CyclicStrip).then_some(4),
                circumferential: cm,
                ..Default::default()
            },
        )
        .unwrap()
    };
    let cyl = Geometry::Cylinder {
        length: 10.0,
        radius: 10.0,
    };
    let load = Prestress::axial(-1.0);
    let ring = shell(cyl, CircumferentialModel::Harmonic)
        .prestress_field(&load)
        .unwrap();
    let [n11, n22, n12] = ring.resultants.range();
    println!("solved cylinder: N11 in {n11:?}, N22 in {n22:?}, N12 in {n12:?}");
    assert!(rel(n11[0], -1.0) < 2e-4 && rel(n11[1], -1.0) < 2e-4);
    assert!(
        n22[0] < -0.25,
        "the ends restrain the Poisson expansion: {n22:?}"
    );
    let mid = ring.resultants.element_means()[10];
    assert!(mid[1].abs() < 1e-3, "N22 at mid-length {mid:?}");
    assert!(ring.warnings.iter().any(|w| w.contains("curved")));
    let strip = shell(cyl, CircumferentialModel::CyclicStrip)
        .prestress_field(&load)
        .unwrap();
    let (a, b) = (
        ring.resultants.element_means(),
        strip.resultants.element_means(),
    );
    for i in 0..20 {
        for c in 0..3 {
            assert!((a[i][c] - b[i][c]).abs() < 1e-12, "{i} {c}");
        }
    }
    // the cone: N11 r cos α is the axial force per radian the wall carries
    let cone_at = |nx: usize| {
        let model = Model::new(
            Geometry::Cone {
                length: 10.0,
                radius: 5.0,
                semi_vertex_deg: 20.0,
            },
            lam.clone(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                n: Some(4),
                nx: Some(nx),
                ..Default::default()
            },
        )
        .unwrap();
        let a = 20f64.to_radians();
        let means = model
            .prestress_field(&load)
            .unwrap()
            .resultants
            .element_means();
        let carried = |i: usize| {
            let s = 10.0 * (i as f64 + 0.5) / nx as f64;
            means[i][0] * (5.0 + s * a.sin()) * a.cos()
        };
        (carried(nx / 4), carried(nx / 2), carried(3 * nx / 4))
    };
    let (q1, mid, q3) = cone_at(20);
    let fine = cone_at(40).1;
    println!(
        "cone: N11 r cos(alpha) = {q1:.6}, {mid:.6}, {q3:.6} (20), {fine:.6} (40); membrane -5"
    );
    assert!(rel(q1, mid) < 1e-3 && rel(q3, mid) < 1e-3);
    assert!(rel(mid, -5.0) < 1e-2 && rel(fine, mid) < 1e-4);
}

/// The sparse (Lanczos on (K_G − σK)⁻¹ K with the shift moved under μ₁) and dense paths
/// give the same buckling factors, on a 12 × 12 [±45]s S4 plate under combined
/// compression and shear, from a load 10⁻³ of buckling (the first shift far below μ₁)
/// and from one at 0.5 of it (the first shift close).
#[test]
fn sparse_and_dense_buckling_agree() {
    let lam = Laminate::from_angles(graphite_epoxy(), &[45.0, -45.0, -45.0, 45.0], 0.1).unwrap();
    let model = plate(
        10.0,
        10.0,
        lam,
        EdgeCondition::SimplySupportedMovable,
        12,
        12,
    );
    let opts = |method| BucklingOptions {
        count: 4,
        eigen: EigenOptions {
            method,
            ..Default::default()
        },
    };
    let unit = Prestress::edge_loads(-1.0, -0.3, 0.4);
    let dense = model.buckling(&unit, &opts(EigenMethod::Dense)).unwrap();
    for scale in [
        1.0,
        1e-3 * dense.buckling_factor(),
        0.5 * dense.buckling_factor(),
    ] {
        let sparse = model
            .buckling(&unit.scaled(scale), &opts(EigenMethod::Sparse))
            .unwrap();
        println!(
            "load x {scale:.4e}: sparse {:?}, dense {:?}",
            sparse.factors.iter().map(|f| f * scale).collect::<Vec<_>>(),
            dense.factors
        );
        assert_eq!(sparse.factors.len(), 4);
        for (s, d) in sparse.factors.iter().zip(&dense.factors) {
            assert!(rel(s * scale, *d) < 1e-9, "{} vs {d}", s * scale);
        }
    }
}

/// A prestress at or beyond buckling is refused, naming its buckling factor; a
/// prestressed model's mesh study keeps the prestress.
#[test]
fn prestress_beyond_buckling_is_refused() {
    let (h, m) = (0.1, alu());
    let ncr = 4.0 * PI * PI * rigidity(&m, h) / 100.0;
    let model = plate(
        10.0,
        10.0,
        Laminate::single(m, h).unwrap(),
        EdgeCondition::SimplySupportedMovable,
        8,
        8,
    );
    let err = model
        .prestressed(&Prestress::edge_loads(-1.1 * ncr, 0.0, 0.0))
        .unwrap_err();
    let text = err.to_string();
    println!("{text}");
    assert!(matches!(err, Error::Invalid { ref key, .. } if key == "prestress"));
    assert!(text.contains("below the buckling load") && text.contains("buckling factor 0.909"));
    let ps = model
        .prestressed(&Prestress::edge_loads(-0.5 * ncr, 0.0, 0.0))
        .unwrap();
    let finer = ps.with_mesh((10, 10)).unwrap();
    assert_eq!(
        finer.prestress().unwrap().load,
        ps.prestress().unwrap().load
    );
}

/// Thermal resultants: a uniform ΔT on an isotropic wall gives N_T = E α h ΔT/(1 − ν)
/// and no moment; a gradient g gives M_T = E α g h³/(12 (1 − ν)) and a warning that the
/// buckling factor is an estimate; so does an unsymmetric [0/90] heated uniformly.
#[test]
fn thermal_resultants_and_their_warnings() {
    let (h, alpha, nu, e) = (0.1, 1.2e-5, 0.3, 1.0e7);
    let lam = Laminate::single(hot_alu(alpha), h).unwrap();
    let t = lam.thermal_resultants(10.0, 0.0);
    assert!(rel(t.n[0], e * alpha * h * 10.0 / (1.0 - nu)) < 1e-12 && t.m.norm() == 0.0);
    let g = lam.thermal_resultants(0.0, 50.0);
    assert!(rel(g.m[1], e * alpha * 50.0 * h.powi(3) / (12.0 * (1.0 - nu))) < 1e-12);
    let model = plate(
        10.0,
        10.0,
        lam,
        EdgeCondition::SimplySupportedImmovable,
        4,
        4,
    );
    let load = Prestress {
        delta_t: 10.0,
        delta_t_gradient: 50.0,
        ..Default::default()
    };
    let w = model
        .buckling(&load, &BucklingOptions::default())
        .unwrap()
        .warnings;
    assert!(w.iter().any(|w| w.contains("thermal moment")), "{w:?}");
    let unsym = Laminate::from_angles(hot_graphite(), &[0.0, 90.0], 0.1).unwrap();
    assert!(!unsym.thermal_resultants(1.0, 0.0).no_moment(0.1));
}

/// Refused inputs name their key, value and rule.
#[test]
fn prestress_inputs_are_checked() {
    let plate_model = plate(
        10.0,
        10.0,
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::SimplySupportedImmovable,
        2,
        2,
    );
    let invalid =
        |r: Result<aeroshell::prestress::PrestressField, Error>, key: &str| match r.unwrap_err() {
            Error::Invalid { key: k, .. } => assert_eq!(k, key),
            other => panic!("{other}"),
        };
    invalid(
        plate_model.prestress_field(&Prestress::thermal(10.0)),
        "prestress.delta_t",
    );
    invalid(
        plate_model.prestress_field(&Prestress::edge_loads(f64::NAN, 0.0, 0.0)),
        "prestress.nx",
    );
    invalid(
        plate_model.prestress_field(&Prestress::axial(-1.0)),
        "prestress.axial_load",
    );
    invalid(
        plate_model.prestress_field(&Prestress {
            pressure: 1.0,
            state: PrestressState::Membrane,
            ..Default::default()
        }),
        "prestress.pressure",
    );
    let cyl = Model::new(
        Geometry::Cylinder {
            length: 10.0,
            radius: 10.0,
        },
        Laminate::single(alu(), 0.1).unwrap(),
        Boundary::all(EdgeCondition::SimplySupported),
        ModelOptions {
            n: Some(4),
            ..Default::default()
        },
    )
    .unwrap();
    invalid(
        cyl.prestress_field(&Prestress::edge_loads(-1.0, 0.0, 0.0)),
        "prestress.nx",
    );
    let tension = plate_model.buckling(
        &Prestress::edge_loads(1.0, 1.0, 0.0),
        &BucklingOptions::default(),
    );
    assert!(
        matches!(tension, Err(Error::Invalid { ref key, .. }) if key == "prestress"),
        "{tension:?}"
    );
    let bad = alu().with_expansion(f64::INFINITY, 0.0).unwrap_err();
    assert_eq!(bad.to_string(), "material.alpha1 must be finite, got inf");
    assert_eq!(
        EdgeCondition::parse("boundary.x0", "clamped_movable").unwrap(),
        EdgeCondition::ClampedMovable
    );
    assert_eq!(
        PrestressState::parse("prestress.state", "membrane").unwrap(),
        PrestressState::Membrane
    );
}

/// Curved panels and shell strips take a prestress too. A cylindrical panel (axis along
/// x, R = 100, 10 × 10, h = 0.1) on S4 edges under axial compression buckles above the
/// flat plate's 4π²D/b² (curvature stiffens it), in both states, with the warning of a
/// curved structure; it has two rigid in-plane motions (the slide along and the turn
/// about its axis), so two point supports (its in-plane turn is stiffened by the
/// curvature, a real mode). A cyclic strip of the axially compressed cylinder above, whose S2
/// ends leave the axial translation free (held by a point support for the solve),
/// carries the harmonics 0, n, 2n, …: its lowest factor lies at or below the n-wave
/// ring's and within 2 % of the classical value (the axisymmetric mode is at it).
#[test]
fn curved_panels_and_strips_take_a_prestress() {
    let (h, m) = (0.1, alu());
    let d = rigidity(&m, h);
    let panel = Model::new(
        Geometry::CylindricalPanel {
            length: 10.0,
            width: 10.0,
            radius: 100.0,
        },
        Laminate::single(m, h).unwrap(),
        Boundary::all(EdgeCondition::SimplySupportedMovable),
        ModelOptions {
            nx: Some(8),
            ny: Some(8),
            ..Default::default()
        },
    )
    .unwrap();
    let flat = 4.0 * PI * PI * d / 100.0;
    for state in PrestressState::ALL {
        let b = panel
            .buckling(
                &Prestress::edge_loads(-1.0, 0.0, 0.0).with_state(state),
                &BucklingOptions::default(),
            )
            .unwrap();
        println!(
            "cylindrical panel {state:?}: N_cr {:.4} (flat plate {flat:.4}), {} point supports",
            b.buckling_factor(),
            panel.point_supports().len()
        );
        assert!(b.buckling_factor() > 1.05 * flat);
        assert_eq!(panel.point_supports().len(), 2);
        assert!(b.warnings.iter().any(|w| w.contains("curved")));
    }
    let (e, nu) = (1.0e7, 0.3);
    let mat = Material::isotropic(e, nu, 2.5e-4).unwrap();
    let cylinder = |cm, ny| {
        Model::new(
            Geometry::Cylinder {
                length: 10.0,
                radius: 10.0,
            },
            Laminate::single(mat, h).unwrap(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                n: Some(10),
                nx: Some(20),
                ny,
                circumferential: cm,
                ..Default::default()
            },
        )
        .unwrap()
    };
    let load = Prestress::axial(-1.0);
    let strip = factor(&cylinder(CircumferentialModel::CyclicStrip, Some(4)), &load);
    let ring = factor(&cylinder(CircumferentialModel::Harmonic, None), &load);
    let classical = e * h * h / (10.0 * (3.0 * (1.0 - nu * nu)).sqrt());
    println!("cyclic strip {strip:.4}, ring n = 10 {ring:.4}, classical {classical:.4}");
    assert!(strip <= ring * (1.0 + 1e-3) && rel(strip, classical) < 2e-2);
}

/// The seed's steel cylinder (Fig. 6: L = 40, R = 20, h = 0.04, S2 ends), n = 16, under
/// axial compression in the membrane state, against the reference crate's Ritz along the
/// generator (28 functions a field) with its own geometric stiffness N11 w_s², at 0,
/// 0.1, 0.2 and 0.4 of the exact n = 16 buckling load (`cylinder_ss_axial_buckling`,
/// least over m). The lowest modes (m = 1, 2, 3 of n = 16) lie within 5 % of each other
/// and compression lowers ω_m² by N11 (mπ/L)²/(ρh), m² times more for m = 2: the pair
/// closes (ω2/ω1 = 1.054 → 1.019 at 0.2) and at 0.4 the m = 2 mode has crossed below
/// m = 1, so β_cr falls steeply (β* 384 → 55 at 0.4 on the default search). This is the
/// cylinder's physics, not a defect. On the default ring (26 elements) the four lowest
/// frequencies agree with the Ritz to 3e-6 (mode 4, the cubic Hermite O(h⁴) error;
/// asserted 1e-5) and β_cr of the default search to 1e-3.
#[test]
fn compressed_cylinder_flutter_falls_as_the_ritz() {
    let (l, r, h, n) = (40.0, 20.0, 0.04, 16);
    let wall = Wall::isotropic(30.0e6, 0.3, 7.33e-4, h);
    let geom = ShellGeom {
        length: l,
        r1: r,
        semi_vertex_deg: 0.0,
        clamped: false,
    };
    let model = Model::new(
        Geometry::Cylinder {
            length: l,
            radius: r,
        },
        Laminate::single(steel(), h).unwrap(),
        Boundary::all(EdgeCondition::SimplySupported),
        ModelOptions {
            n: Some(n),
            ..Default::default()
        },
    )
    .unwrap();
    let ncr = (1..=30)
        .map(|m| -cylinder_ss_axial_buckling(&wall, l, r, m, n))
        .fold(f64::INFINITY, f64::min);
    let mut last = f64::INFINITY;
    for f in [0.0, 0.1, 0.2, 0.4] {
        let n11 = -f * ncr;
        let prestressed;
        let loaded = if f == 0.0 {
            &model
        } else {
            prestressed = model
                .prestressed(&Prestress::axial(n11).with_state(PrestressState::Membrane))
                .unwrap();
            &prestressed
        };
        let (modes, _) = loaded.modes(4, &EigenOptions::default()).unwrap();
        let fe = modes.frequencies();
        let ritz = ShellRitz::prestressed(&wall, &geom, n, 28, n11);
        let rf = frequencies(&ritz.k, &ritz.m, 4);
        let fl = flutter_at(loaded, 0.0, None);
        let beta = fl.beta_cr.unwrap();
        let c = prestressed_shell_flutter(&wall, &geom, n, 28, n11).unwrap();
        println!(
            "N11/N_cr = {f}: omega {:.3?} (Ritz {:.3?}), beta_cr {beta:.5} (Ritz {:.5}, {:.1e}), modes {:?}",
            &fe[..3],
            &rf[..3],
            c.beta,
            beta / c.beta - 1.0,
            fl.coalescing_modes
        );
        for k in 0..4 {
            assert!(
                rel(fe[k], rf[k]) < 1e-5,
                "{f}: mode {}: {} vs {}",
                k + 1,
                fe[k],
                rf[k]
            );
        }
        assert!(rel(beta, c.beta) < 1e-3, "{f}: {beta} vs {}", c.beta);
        assert_eq!(fl.coalescing_modes, Some((1, 2)));
        assert!(beta < last);
        last = beta;
    }
}

/// A heated cylinder in the membrane state grows radially without hoop force (hoop
/// equilibrium N22 = −p R = 0); ends that both hold u hold its axial expansion, N11 =
/// −E α h ΔT (isotropic), so its buckling is that of the axial load P = −E α h ΔT to
/// round-off; ends that leave u free (S2) hold nothing, and a heated S2 cylinder has no
/// compression to buckle. On a cone between ends holding u, N11 r cos α is the end
/// reaction C, with ∫ ε11 ds = 0 fixing C = −E α h ΔT L sin α cos α / ln(r2/r1) (the
/// core's generator quadrature: observed 6e-16, asserted 1e-10). The clamps of the
/// solved state also hold the radial growth:
/// N22 → −(1 + ν) E α h ΔT at an end (−1.28 E α h ΔT at the first Gauss point), in a
/// bending layer of length ≈ √(R h) decayed at mid-length, and its Poisson strain makes
/// N11 = −E α h ΔT + ν ⟨N22⟩ more compressive (observed 1.6 %, asserted 2.5 %).
#[test]
fn heated_cylinder_membrane_state_is_the_held_axial_expansion() {
    let (l, r, h, alpha, dt) = (40.0, 20.0, 0.04, 6.5e-6, 10.0);
    let hot = steel().with_expansion(alpha, alpha).unwrap();
    let cylinder = |edge: EdgeCondition| {
        Model::new(
            Geometry::Cylinder {
                length: l,
                radius: r,
            },
            Laminate::single(hot, h).unwrap(),
            Boundary::all(edge),
            ModelOptions {
                n: Some(16),
                ..Default::default()
            },
        )
        .unwrap()
    };
    let held = 30.0e6 * alpha * h * dt;
    let heat = Prestress::thermal(dt).with_state(PrestressState::Membrane);
    let clamped = cylinder(EdgeCondition::Clamped);
    let field = clamped.prestress_field(&heat).unwrap();
    let [n11, n22, n12] = field.resultants.range();
    println!(
        "membrane: N11 in {n11:?}, N22 in {n22:?}, N12 in {n12:?}; -E alpha h dT = {:.6}",
        -held
    );
    assert!(rel(n11[0], -held) < 1e-12 && rel(n11[1], -held) < 1e-12);
    assert!(n22[0].abs() < 1e-9 * held && n22[1].abs() < 1e-9 * held);
    assert!(n12[0].abs() < 1e-9 * held && n12[1].abs() < 1e-9 * held);
    let thermal = factor(&clamped, &heat);
    let axial = factor(
        &clamped,
        &Prestress::axial(-held).with_state(PrestressState::Membrane),
    );
    assert!(rel(thermal, axial) < 1e-9, "{thermal} vs {axial}");
    let free = cylinder(EdgeCondition::SimplySupported)
        .prestress_field(&heat)
        .unwrap();
    assert!(
        free.resultants
            .values
            .iter()
            .flatten()
            .all(|x| x.abs() < 1e-9 * held)
    );
    // A 20° cone between clamped ends: N22 = 0, the end reaction N11 r cos α = C
    // constant along the generator, and C such that ∫ ε11 ds = ∫ (N11/(E h) + α ΔT) ds
    // = 0: C = −E α h ΔT L / ∫ ds/(r cos α), r = r1 + s sin α.
    let (r1, a) = (10.0, 20f64.to_radians());
    let cone = Model::new(
        Geometry::Cone {
            length: l,
            radius: r1,
            semi_vertex_deg: 20.0,
        },
        Laminate::single(hot, h).unwrap(),
        Boundary::all(EdgeCondition::Clamped),
        ModelOptions {
            n: Some(8),
            ..Default::default()
        },
    )
    .unwrap();
    let c = -held * l * a.sin() * a.cos() / ((r1 + l * a.sin()) / r1).ln();
    let cone_field = cone.prestress_field(&heat).unwrap();
    let nx = cone.mesh().nx();
    let order = cone.quadrature_order();
    let rule = aeroshell::element::gauss_legendre(order);
    let mut worst = 0.0f64;
    for e in 0..nx {
        for (p, &(xi, _)) in rule.iter().enumerate() {
            let s = l * (e as f64 + 0.5 * (xi + 1.0)) / nx as f64;
            let v = cone_field.resultants.at(e, p);
            worst = worst.max(rel(v[0] * (r1 + s * a.sin()) * a.cos(), c));
            assert!(v[1].abs() < 1e-9 * held && v[2].abs() < 1e-9 * held);
        }
    }
    println!("cone: N11 r cos(alpha) = C within {worst:.1e} (C = {c:.6})");
    assert!(worst < 1e-10);
    let solved = clamped.prestress_field(&Prestress::thermal(dt)).unwrap();
    let means = solved.resultants.element_means();
    let (end, mid) = (solved.resultants.at(0, 0), means[means.len() / 2]);
    println!("solved: first Gauss point {end:?}, mid-length {mid:?}");
    assert!(mid[0] < -held && rel(mid[0], -held) < 2.5e-2 && mid[1].abs() < 1e-2 * held);
    assert!(end[1] < -1.2 * held);
    let s = factor(&clamped, &Prestress::thermal(dt));
    println!(
        "buckling factor: membrane {thermal:.6}, solved {s:.6} ({:.2e})",
        s / thermal - 1.0
    );
}

/// The heated clamped steel cylinder of cases/thermal_cylinder_clamped.toml (Fig. 6
/// geometry, α = 6.5e-6, n = 17) in the membrane state (N11 = −E α h ΔT, N22 = 0),
/// against the clamped Ritz with its own N11 w_s². ΔT_cr of the n = 17 family: the
/// Ritz's μ₁ of N11 = −E α h is 186.4177 on 44 functions a field (52: 3e-9 off); the
/// buckling mode is short (the Koiter circle's roots at n = 17 are m ≈ 6 and m ≈ 20
/// half-waves, of nearly equal load), so the ring converges as h⁴ from 20 elements
/// (3.6e-3 above) to 100 (6.6e-5; asserted 5e-3 and 1e-4), 0.10 % above the classical
/// h/(α R √(3(1 − ν²))) = 186.22 (asserted 1 %). The flutter pair m = 1, 2 is long:
/// β_cr at 0, 0.1, 0.2, 0.3 of ΔT_cr (115.7 → 15.7) falls as the pair closes; on the
/// 20 elements it is 1.4–1.6e-3 above the Ritz on 28 functions (the clamped
/// ends' mesh error: 4e-4 on the 30 of the case's mesh check; asserted 2e-3).
#[test]
fn heated_clamped_cylinder_flutter_and_buckling_as_the_ritz() {
    let (l, r, h, alpha, n) = (40.0, 20.0, 0.04, 6.5e-6, 17);
    let wall = Wall::isotropic(30.0e6, 0.3, 7.33e-4, h);
    let geom = ShellGeom {
        length: l,
        r1: r,
        semi_vertex_deg: 0.0,
        clamped: true,
    };
    let hot = steel().with_expansion(alpha, alpha).unwrap();
    let ring = |nx: Option<usize>| {
        Model::new(
            Geometry::Cylinder {
                length: l,
                radius: r,
            },
            Laminate::single(hot, h).unwrap(),
            Boundary::all(EdgeCondition::Clamped),
            ModelOptions {
                n: Some(n),
                nx,
                ..Default::default()
            },
        )
        .unwrap()
    };
    let heat = Prestress::thermal(1.0).with_state(PrestressState::Membrane);
    let unit = -30.0e6 * alpha * h;
    let (k0, k1) = (
        ShellRitz::new(&wall, &geom, n, 44).k,
        ShellRitz::prestressed(&wall, &geom, n, 44, unit).k,
    );
    let kg = faer::Mat::<f64>::from_fn(k0.nrows(), k0.ncols(), |i, j| k1[(i, j)] - k0[(i, j)]);
    let ritz = buckling_factors(&k0, &kg, 1)[0];
    let model = ring(Some(20));
    let dt_cr = factor(&model, &heat);
    let fine = factor(&ring(Some(100)), &heat);
    let classical = h / (alpha * r * (3.0 * (1.0 - 0.09f64)).sqrt());
    println!(
        "dT_cr (n = {n}): {dt_cr:.5} (20 elements, {:.1e}), {fine:.5} (100, {:.1e}), Ritz {ritz:.5}, classical {classical:.4}",
        dt_cr / ritz - 1.0,
        fine / ritz - 1.0
    );
    assert!(rel(dt_cr, ritz) < 5e-3 && rel(fine, ritz) < 1e-4);
    assert!(rel(ritz, classical) < 1e-2);
    let mut last = f64::INFINITY;
    for f in [0.0, 0.1, 0.2, 0.3] {
        let prestressed;
        let loaded = if f == 0.0 {
            &model
        } else {
            prestressed = model.prestressed(&heat.scaled(f * dt_cr)).unwrap();
            &prestressed
        };
        let fl = flutter_at(loaded, 0.0, None);
        let beta = fl.beta_cr.unwrap();
        let c = prestressed_shell_flutter(&wall, &geom, n, 28, f * dt_cr * unit).unwrap();
        println!(
            "dT/dT_cr = {f}: beta_cr {beta:.5} (Ritz {:.5}, {:.1e}), modes {:?}",
            c.beta,
            beta / c.beta - 1.0,
            fl.coalescing_modes
        );
        assert!(rel(beta, c.beta) < 2e-3, "{f}: {beta} vs {}", c.beta);
        assert_eq!(fl.coalescing_modes, Some((1, 2)));
        assert!(beta < last);
        last = beta;
    }
}
