//! The harmonic ring model of shells of revolution (`CircumferentialModel::Harmonic`,
//! `HarmonicStanding`, `HarmonicPair`: cubic Hermite along the generator, cos nθ and
//! sin nθ exact) against independent values: the Ritz solution along the generator
//! (exact cos nθ, Legendre basis, its own code) for frequencies and flutter, the standing
//! family for the pair on a mirror-symmetric wall, and the cyclic strip refined in θ for
//! an angle-ply wall (where the Ritz solution, cos nθ only, does not apply).

use super::reference::Wall;
use super::reference::numerics::ModalFlutter;
use super::reference::required_damping::shell_required_damping;
use super::reference::ritz_shell::{ShellGeom, ShellRitz, shell_flutter_beta, shell_frequencies};
use super::support::*;
use aeroshell::eigen::EigenOptions;
use aeroshell::flutter::{Flow, FlutterOptions, min_over_n};
use aeroshell::laminate::Laminate;
use aeroshell::mesh::{Boundary, EdgeCondition};
use aeroshell::{CircumferentialModel, Error, Geometry, Model, ModelOptions};

use CircumferentialModel::{CyclicStrip, Harmonic, HarmonicPair, HarmonicStanding};
use EdgeCondition::{Clamped, SimplySupported};

/// A shell of revolution as the core sees it and as the Ritz reference sees it.
#[derive(Clone)]
struct Shell {
    geometry: Geometry,
    laminate: Laminate,
    wall: Wall,
    /// The Ritz geometry with simply supported ends.
    ritz: ShellGeom,
    /// Ritz functions per field: 4 more move the frequencies compared here by less than
    /// 1e-8 and the coalescences by less than 1e-7.
    terms: usize,
}

impl Shell {
    /// The Ritz geometry with both ends `edge`.
    fn ritz_geom(&self, edge: EdgeCondition) -> ShellGeom {
        ShellGeom {
            clamped: edge == Clamped,
            ..self.ritz
        }
    }

    /// The ring (or strip) model with both ends `edge`, n waves, `nx` elements along the
    /// generator and `ny` around (`None`: the defaults).
    fn model(
        &self,
        edge: EdgeCondition,
        n: usize,
        circumferential: CircumferentialModel,
        nx: Option<usize>,
        ny: Option<usize>,
    ) -> Model {
        model(
            &self.geometry,
            &self.laminate,
            edge,
            n,
            circumferential,
            (nx, ny),
        )
    }

    /// The default ring (`Harmonic`) with both ends `edge` and `nx` elements.
    fn ring(&self, edge: EdgeCondition, n: usize, nx: Option<usize>) -> Model {
        self.model(edge, n, Harmonic, nx, None)
    }
}

/// A shell of revolution with both ends `edge`, n waves and `mesh` = (nx, ny) (`None`:
/// the defaults).
fn model(
    geometry: &Geometry,
    laminate: &Laminate,
    edge: EdgeCondition,
    n: usize,
    circumferential: CircumferentialModel,
    (nx, ny): (Option<usize>, Option<usize>),
) -> Model {
    Model::new(
        *geometry,
        laminate.clone(),
        Boundary::all(edge),
        ModelOptions {
            n: Some(n),
            nx,
            ny,
            circumferential,
            ..Default::default()
        },
    )
    .unwrap()
}

fn cylinder_geometry() -> (Geometry, ShellGeom) {
    (
        Geometry::Cylinder {
            length: 40.0,
            radius: 20.0,
        },
        ShellGeom {
            length: 40.0,
            r1: 20.0,
            semi_vertex_deg: 0.0,
            clamped: false,
        },
    )
}

/// The seed's steel cylinder (Fig. 6): L = 40, R = 20, h = 0.04, E = 30e6, ν = 0.3,
/// ρ = 7.33e-4.
fn steel_cylinder() -> Shell {
    let (geometry, ritz) = cylinder_geometry();
    Shell {
        geometry,
        laminate: Laminate::single(steel(), 0.04).unwrap(),
        wall: Wall::isotropic(30.0e6, 0.3, 7.33e-4, 0.04),
        ritz,
        terms: 28,
    }
}

/// The same cylinder with a graphite–epoxy wall (E1 = 20e6, E2 = 1.4e6, G12 = 0.8e6,
/// ν12 = 0.3, ρ = 0.148e-3, h = 0.04) of equal plies at `angles` (cross-ply here).
fn graphite_cylinder(angles: &[f64]) -> Shell {
    let (geometry, ritz) = cylinder_geometry();
    Shell {
        geometry,
        laminate: Laminate::from_angles(graphite_epoxy(), angles, 0.04).unwrap(),
        wall: Wall::from_plies(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3, angles, 0.04),
        ritz,
        terms: 28,
    }
}

/// The seed's Table 4 cone: semi-vertex 5°, generator 61.37, small-end radius 7.55,
/// h = 0.051, E = 6.5e6, ν = 0.29, ρ = 8.33e-4.
fn seed_cone() -> Shell {
    Shell {
        geometry: Geometry::Cone {
            length: 61.37,
            radius: 7.55,
            semi_vertex_deg: 5.0,
        },
        laminate: Laminate::single(cone_alloy(), 0.051).unwrap(),
        wall: Wall::isotropic(6.5e6, 0.29, 8.33e-4, 0.051),
        ritz: ShellGeom {
            length: 61.37,
            r1: 7.55,
            semi_vertex_deg: 5.0,
            clamped: false,
        },
        terms: 40,
    }
}

/// A [0/90/0] T300 cone (E1 = 181, E2 = 10.3, G12 = 7.17 GPa, ν12 = 0.28, ρ = 1600
/// kg/m³, h = 1.5 mm; generator 0.3 m, small-end radius 0.15 m) of semi-vertex `alpha`.
fn t300_cone(alpha: f64) -> Shell {
    let angles = [0.0, 90.0, 0.0];
    let t300 = aeroshell::laminate::Material::new(181e9, 10.3e9, 7.17e9, 0.28, 1600.0).unwrap();
    Shell {
        geometry: Geometry::Cone {
            length: 0.3,
            radius: 0.15,
            semi_vertex_deg: alpha,
        },
        laminate: Laminate::from_angles(t300, &angles, 0.0015).unwrap(),
        wall: Wall::from_plies(181e9, 10.3e9, 7.17e9, 0.28, 1600.0, &angles, 0.0015),
        ritz: ShellGeom {
            length: 0.3,
            r1: 0.15,
            semi_vertex_deg: alpha,
            clamped: false,
        },
        terms: 32,
    }
}

/// The seed's [0/±45/90]s graphite–epoxy cylinder (the steel cylinder's geometry),
/// simply supported, n waves, `circumferential` model, mesh (10, `ny`).
fn angle_ply_cylinder(n: usize, circumferential: CircumferentialModel, ny: Option<usize>) -> Model {
    let laminate = Laminate::from_layup(graphite_epoxy(), "[0/±45/90]s", 0.04, &[]).unwrap();
    let (geometry, _) = cylinder_geometry();
    model(
        &geometry,
        &laminate,
        SimplySupported,
        n,
        circumferential,
        (Some(10), ny),
    )
}

/// The lowest `count` natural frequencies (rad/s).
fn frequencies(m: &Model, count: usize) -> Vec<f64> {
    m.modes(count, &EigenOptions::default())
        .unwrap()
        .0
        .frequencies()
}

/// Values in scientific notation, for the printed record.
fn sci(v: &[f64]) -> String {
    let s: Vec<String> = v.iter().map(|x| format!("{x:.3e}")).collect();
    format!("[{}]", s.join(", "))
}

/// Signed relative difference.
fn signed(a: f64, b: f64) -> f64 {
    (a - b) / b
}

/// Observed order of convergence from errors `coarse` and `fine` on meshes whose sizes
/// differ by `ratio`.
fn order(coarse: f64, fine: f64, ratio: f64) -> f64 {
    (coarse.abs() / fine.abs()).ln() / ratio.ln()
}

/// Richardson extrapolation of values `f` on meshes of `x` elements (f = f∞ + C x^−p):
/// (p, f∞), p by bisection on the ratio of the two differences.
fn richardson(x: [f64; 3], f: [f64; 3]) -> (f64, f64) {
    let ratio = (f[0] - f[1]) / (f[1] - f[2]);
    let model = |p: f64| (x[0].powf(-p) - x[1].powf(-p)) / (x[1].powf(-p) - x[2].powf(-p));
    let (mut lo, mut hi) = (0.1, 20.0);
    assert!(
        model(lo) < ratio && ratio < model(hi),
        "no power law through {f:?}"
    );
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if model(mid) < ratio {
            lo = mid
        } else {
            hi = mid
        }
    }
    let p = 0.5 * (lo + hi);
    let c = (f[1] - f[2]) / (x[1].powf(-p) - x[2].powf(-p));
    (p, f[2] - c * x[2].powf(-p))
}

/// Asserts that `strip`, the values on cyclic strips of ny = 8, 12, 16 elements around
/// one wave, converge to `ring` from above with an observed order in [4, 5.6] per
/// refinement, and that their Richardson limit lies within 6e-6 of `ring` and at least
/// 8 times closer to it than the finest strip.
#[track_caller]
fn assert_strip_converges_to(what: &str, ring: f64, strip: [f64; 3]) {
    let e = strip.map(|v| signed(v, ring));
    let (p1, p2) = (order(e[0], e[1], 1.5), order(e[1], e[2], 4.0 / 3.0));
    let (p, limit) = richardson([8.0, 12.0, 16.0], strip);
    let el = signed(limit, ring);
    println!(
        "{what}: ring {ring:.9}, strip ny = 8, 12, 16 {strip:?}, rel {}, orders {p1:.2} {p2:.2}; Richardson p {p:.2}, limit {limit:.9}, rel {el:.2e}",
        sci(&e)
    );
    assert!(e.iter().all(|x| *x > 0.0), "{what}: {e:?}");
    for q in [p1, p2] {
        assert!((4.0..5.6).contains(&q), "{what}: orders {p1} {p2}");
    }
    assert!(
        el.abs() < 6e-6 && el.abs() < e[2] / 8.0,
        "{what}: {el} ({e:?})"
    );
}

/// Flutter options on a fixed basis of `modes` natural modes, structural g = `g`, the
/// boundaries refined to 1e-9.
fn fixed_basis(modes: usize, g: f64) -> FlutterOptions {
    FlutterOptions {
        modes: Some(modes),
        structural_damping_g: Some(g),
        refine_tolerance: 1e-9,
        ..Default::default()
    }
}

/// The Ritz system's first coalescence on its lowest `modes` natural modes: (β, 0-based
/// pair), β refined from the search's 1e-7 to 1e-12 by bisection on "some eigenvalue
/// complex" (relative to its own modulus).
fn ritz_truncated(
    shell: &Shell,
    edge: EdgeCondition,
    n: usize,
    modes: usize,
) -> (f64, (usize, usize)) {
    let geom = shell.ritz_geom(edge);
    let r = ShellRitz::new(&shell.wall, &geom, n, shell.terms);
    let sys = ModalFlutter::new(&r.k, &r.m, &r.ka, Some(modes));
    let c = sys
        .coalescence(shell.wall.i0 * geom.length * sys.omega2[0])
        .expect("a coalescence");
    let (mut lo, mut hi) = (c.beta * (1.0 - 1e-6), c.beta * (1.0 + 1e-6));
    assert!(!sys.is_complex(lo) && sys.is_complex(hi));
    while hi - lo > 1e-12 * hi {
        let mid = 0.5 * (lo + hi);
        if sys.is_complex(mid) {
            hi = mid
        } else {
            lo = mid
        }
    }
    (hi, c.pair)
}

/// Simply supported ends, a ring of 20 elements along the generator (`Harmonic`
/// is the standing family on these mirror-symmetric walls): the lowest four frequencies
/// against the Ritz solution (exact cos nθ, converged to ≤ 1e-9), for the steel cylinder
/// at n = 2, 9, 16, 30, graphite–epoxy [0/90]s and unsymmetric [0/90] cylinders (B11,
/// B22 ≠ 0) at n = 5, 12, the seed's 5° cone at n = 3, 5, 8 and [0/90/0] T300 cones of
/// 15° and 60° at n = 2, 4. The discretisation error grows with the mode's axial wave
/// number: on the cylinders (whose S2 modes are sin mπs/L exactly) the observed maxima
/// over those n of the four modes are 1.2e-9, 9.1e-8, 1.1e-6, 5.7e-6 (tolerances 5e-9,
/// 3e-7, 3e-6, 1.5e-5); the cones' S2 ends carry bending boundary layers of width
/// ~√(r h) (0.6 on the seed cone, against elements 3.1 long): observed ≤ 1.9e-5 on the
/// seed cone and ≤ 5.5e-5 on the T300 cones (tolerances 4e-5 and 1e-4).
#[test]
fn simply_supported_frequencies_match_ritz() {
    let cylinder_tol = [5e-9, 3e-7, 3e-6, 1.5e-5];
    let cases: Vec<(&str, Shell, Vec<usize>, [f64; 4])> = vec![
        (
            "steel cylinder",
            steel_cylinder(),
            vec![2, 9, 16, 30],
            cylinder_tol,
        ),
        (
            "[0/90]s cylinder",
            graphite_cylinder(&[0.0, 90.0, 90.0, 0.0]),
            vec![5, 12],
            cylinder_tol,
        ),
        (
            "[0/90] cylinder",
            graphite_cylinder(&[0.0, 90.0]),
            vec![5, 12],
            cylinder_tol,
        ),
        ("seed cone", seed_cone(), vec![3, 5, 8], [4e-5; 4]),
        ("15° T300 cone", t300_cone(15.0), vec![2, 4], [1e-4; 4]),
        ("60° T300 cone", t300_cone(60.0), vec![2, 4], [1e-4; 4]),
    ];
    for (name, shell, ns, tol) in cases {
        for n in ns {
            let m = shell.ring(SimplySupported, n, Some(20));
            assert!(m.is_standing_ring(), "{name}");
            let fe = frequencies(&m, 4);
            let rz = shell_frequencies(&shell.wall, &shell.ritz, n, shell.terms, 4);
            let e: Vec<f64> = fe.iter().zip(&rz).map(|(a, b)| signed(*a, *b)).collect();
            println!("{name} n = {n}: ring {fe:?}, rel {}", sci(&e));
            for k in 0..4 {
                assert!(
                    e[k].abs() < tol[k],
                    "{name} n = {n}: ring {fe:?} Ritz {rz:?}"
                );
            }
        }
    }
}

/// Clamped ends (u = v = w = w′ = 0 in both models): the lowest four frequencies against
/// the Ritz solution, for the steel cylinder at n = 9, 16, the [0/90]s cylinder at n = 12,
/// the seed cone at n = 5 and the [0/90/0] T300 cones at n = 2. The clamped ends carry
/// bending boundary layers of width ≈ 0.76 √(R h) (0.68 on the cylinders), which the
/// 20 elements (2.0 long there) do not resolve: observed 4e-5 … 1.1e-3 on the
/// cylinders and up to 3.3e-3 on the seed cone (tolerance 5e-3). With 80 elements on the
/// cylinders and 160 on the cones (from 40 elements on the error falls as h⁴, ratios
/// 15–16 per halving) they are ≤ 5.7e-6 (tolerance 1.5e-5).
#[test]
fn clamped_frequencies_match_ritz() {
    let cases: Vec<(&str, Shell, usize, usize)> = vec![
        ("steel cylinder", steel_cylinder(), 9, 80),
        ("steel cylinder", steel_cylinder(), 16, 80),
        (
            "[0/90]s cylinder",
            graphite_cylinder(&[0.0, 90.0, 90.0, 0.0]),
            12,
            80,
        ),
        ("seed cone", seed_cone(), 5, 160),
        ("15° T300 cone", t300_cone(15.0), 2, 160),
        ("60° T300 cone", t300_cone(60.0), 2, 160),
    ];
    for (name, shell, n, fine) in cases {
        let rz = shell_frequencies(&shell.wall, &shell.ritz_geom(Clamped), n, shell.terms, 4);
        for (nx, tol) in [(Some(20), 5e-3), (Some(fine), 1.5e-5)] {
            let fe = frequencies(&shell.ring(Clamped, n, nx), 4);
            let e: Vec<f64> = fe.iter().zip(&rz).map(|(a, b)| signed(*a, *b)).collect();
            println!("{name} clamped n = {n}, nx = {nx:?}: rel {}", sci(&e));
            assert!(
                e.iter().all(|x| x.abs() < tol),
                "{name} n = {n} nx = {nx:?}: {e:?}"
            );
        }
    }
}

/// On a mirror-symmetric wall the two families of `HarmonicPair` (cos and sin) decouple
/// and each is `HarmonicStanding` (the sin family is the cos family rotated by π/2n), so
/// the pair's spectrum is the standing one with every frequency twice, to round-off
/// (1e-10; observed ≤ 4e-14), on twice the DOFs: steel cylinder SS (n = 9) and clamped
/// (n = 16), unsymmetric [0/90] cylinder (n = 12), seed cone (n = 5). In flow along the
/// generator the pair's β_g on its lowest 12 modes is the standing family's on its
/// lowest 6 (steel cylinder, n = 16) to the refine tolerance (1e-8; observed 3e-10).
#[test]
fn pair_on_a_mirror_symmetric_wall_is_the_standing_family_twice() {
    let cases = [
        ("steel cylinder SS", steel_cylinder(), SimplySupported, 9),
        ("steel cylinder clamped", steel_cylinder(), Clamped, 16),
        (
            "[0/90] cylinder",
            graphite_cylinder(&[0.0, 90.0]),
            SimplySupported,
            12,
        ),
        ("seed cone", seed_cone(), SimplySupported, 5),
    ];
    for (name, shell, edge, n) in cases {
        let standing = shell.model(edge, n, HarmonicStanding, None, None);
        let pair = shell.model(edge, n, HarmonicPair, None, None);
        assert!(standing.is_standing_ring() && !pair.is_standing_ring());
        assert_eq!(pair.dofs(), 2 * standing.dofs(), "{name}");
        let fs = frequencies(&standing, 6);
        let fp = frequencies(&pair, 12);
        let worst = (0..12).map(|i| rel(fp[i], fs[i / 2])).fold(0.0, f64::max);
        println!("{name}: standing {fs:?}, pair worst rel {worst:.2e}");
        assert!(worst < 1e-10, "{name}: standing {fs:?} pair {fp:?}");
    }
    let shell = steel_cylinder();
    let beta_g = |c, modes| {
        shell
            .model(SimplySupported, 16, c, None, None)
            .flutter(&Flow::default(), &fixed_basis(modes, 0.01))
            .unwrap()
            .beta_g
            .unwrap()
    };
    let (gs, gp) = (beta_g(HarmonicStanding, 6), beta_g(HarmonicPair, 12));
    println!(
        "n = 16: beta_g standing {gs:.12}, pair {gp:.12}, rel {:.2e}",
        signed(gp, gs)
    );
    assert!(rel(gp, gs) < 1e-8, "{gs} vs {gp}");
}

/// Flutter on a fixed basis: the ring's first coalescence (structural g = 0) on its
/// lowest 12 natural modes against the Ritz system's on its own lowest 12, refined to
/// 1e-12: the same truncation of the same problem, so they differ by the discretisation
/// of those modes only. (On the steel cylinder at n = 9 both use 8: the 12-mode Ritz
/// truncation coalesces first between its top two modes, an artefact the ring's search
/// leaves out as untrusted.) Simply supported on 20 elements: steel cylinder
/// n = 9, 16 (observed 6.5e-7, 7.3e-8; tolerance 2e-6), [0/90]s cylinder n = 12 (1.4e-5;
/// 3e-5), seed cone n = 5 (5.0e-6; 1.5e-5); clamped on 80 (cylinder) and 160 (cone)
/// elements, which resolve the end layers (see `clamped_frequencies_match_ritz`): steel
/// cylinder n = 16, seed cone n = 5 (1.1e-5, 4.4e-6; 3e-5).
#[test]
fn flutter_on_a_fixed_basis_matches_the_truncated_ritz() {
    let ss = |name, shell, n, modes, tol| (name, shell, SimplySupported, n, Some(20), modes, tol);
    let clamped = |name, shell, n, nx, tol| (name, shell, Clamped, n, Some(nx), 12, tol);
    let cases = [
        ss("steel cylinder", steel_cylinder(), 9, 8, 2e-6),
        ss("steel cylinder", steel_cylinder(), 16, 12, 2e-6),
        ss(
            "[0/90]s cylinder",
            graphite_cylinder(&[0.0, 90.0, 90.0, 0.0]),
            12,
            12,
            3e-5,
        ),
        ss("seed cone", seed_cone(), 5, 12, 1.5e-5),
        clamped("steel cylinder", steel_cylinder(), 16, 80, 3e-5),
        clamped("seed cone", seed_cone(), 5, 160, 3e-5),
    ];
    for (name, shell, edge, n, nx, k, tol) in cases {
        let r = shell
            .ring(edge, n, nx)
            .flutter(&Flow::default(), &fixed_basis(k, 0.0))
            .unwrap();
        let (rb, pair) = ritz_truncated(&shell, edge, n, k);
        let fe = r.beta_cr.unwrap();
        println!(
            "{name} {edge:?} n = {n}, nx = {nx:?}, {k} modes: ring {fe:.9} {:?}, Ritz {rb:.9} {pair:?}, rel {:.2e}",
            r.coalescing_modes,
            signed(fe, rb)
        );
        assert_eq!(pair, (0, 1), "{name} {edge:?} n = {n}");
        assert_eq!(r.coalescing_modes, Some((1, 2)), "{name} {edge:?} n = {n}");
        assert!(rel(fe, rb) < tol, "{name} {edge:?} n = {n}: {fe} vs {rb}");
    }
}

/// The default search (mode-count loop, structural g = 0.01) on the default ring against
/// the Ritz solution in its whole space: the seed's Fig. 6 steel cylinder at n = 16 and
/// its Table 4 cone at n = 5. β_cr (the onset of the pair that reaches g) against the
/// Ritz first coalescence (92.1015, 103.0939), β_g against the Ritz V-g scan at the same
/// g: within the loop's tolerance on the headline (1e-3; observed 5e-6 on the cylinder's
/// 27 modes and 1.0e-4 on the cone's 18: the truncation, which
/// `flutter_on_a_fixed_basis_matches_the_truncated_ritz` takes out; a loop that stops on
/// 60 or more ring modes also carries the late detection of the ignored
/// `beta_cr_on_a_wide_ring_basis_is_the_onset`, 2.6e-4 here). The cone's β* = β r1³/D (r1 the small-end radius) within 8 % of
/// the seed's FE value 576 (observed 565.5, the Ritz's 565.6).
#[test]
fn seed_cylinder_and_cone_flutter_match_ritz() {
    for (name, shell, n) in [
        ("Fig. 6 cylinder", steel_cylinder(), 16),
        ("Table 4 cone", seed_cone(), 5),
    ] {
        let r = shell
            .ring(SimplySupported, n, None)
            .flutter(&Flow::default(), &FlutterOptions::default())
            .unwrap();
        let (rb, _) = shell_flutter_beta(&shell.wall, &shell.ritz, n, shell.terms);
        let rg = shell_required_damping(
            &shell.wall,
            &shell.ritz,
            n,
            shell.terms,
            2.0 / 3.0,
            0.01,
            400.0,
            400,
        )
        .unwrap();
        let (cr, g) = (r.beta_cr.unwrap(), r.beta_g.unwrap());
        println!(
            "{name} n = {n}: ring beta_cr {cr:.6} (Ritz {rb:.6}, rel {:.2e}), beta_g {g:.6} (Ritz {:.6}, rel {:.2e}), {} modes",
            signed(cr, rb),
            rg.beta_g,
            signed(g, rg.beta_g),
            r.info.modes_used
        );
        assert!(r.info.converged, "{name}: {:?}", r.info.history);
        assert_eq!(r.coalescing_modes, Some((1, 2)), "{name}");
        assert!(rel(cr, rb) < 1e-3, "{name}: {cr} vs {rb}");
        assert!(rel(g, rg.beta_g) < 1e-3, "{name}: {g} vs {}", rg.beta_g);
        if n == 5 {
            let star = cr * 7.55f64.powi(3) / rigidity(&cone_alloy(), 0.051);
            println!("{name}: beta* {star:.2} (seed 576)");
            assert!(rel(star, 576.0) < 0.08, "{star}");
        }
    }
}

/// The minimum over n with the default model (the ring) and the default search: at n = 16
/// for the Fig. 6 cylinder over n = 9…30 (the seed's and the Ritz solution's), at n = 5
/// for the Table 4 cone over n = 4…7 (the seed's). Its neighbours lie at least 1.3 %
/// (cylinder n = 17) and 2.4 % (cone n = 6) above, beyond the ring's error there
/// (≤ 1e-3, `seed_cylinder_and_cone_flutter_match_ritz`): asserted ≥ 0.5 %.
#[test]
fn minimum_over_n_with_the_ring() {
    let bc = Boundary::all(SimplySupported);
    for (name, shell, ns, expected) in [
        (
            "Fig. 6 cylinder",
            steel_cylinder(),
            (9..=30).collect::<Vec<usize>>(),
            16,
        ),
        ("Table 4 cone", seed_cone(), (4..=7).collect(), 5),
    ] {
        let (all, nmin) = min_over_n(
            shell.geometry,
            &shell.laminate,
            bc,
            ModelOptions::default(),
            &ns,
            &Flow::default(),
            &FlutterOptions::default(),
        )
        .unwrap();
        let betas: Vec<(usize, f64)> = all.iter().map(|(n, r)| (*n, r.beta_cr.unwrap())).collect();
        println!("{name}: beta_cr(n) {betas:?}");
        assert_eq!(nmin, Some(expected), "{name}: {betas:?}");
        let at = |n: usize| betas.iter().find(|(k, _)| *k == n).unwrap().1;
        for k in [expected - 1, expected + 1] {
            assert!(at(k) > 1.005 * at(expected), "{name}: {betas:?}");
        }
    }
}

/// The lowest `count` natural frequencies of a cyclic strip's n-wave modes (those whose
/// dominant multiple of n is n).
fn strip_n_wave_frequencies(m: &Model, n: usize, count: usize) -> Vec<f64> {
    let (modes, _) = m.modes(3 * count, &EigenOptions::default()).unwrap();
    let f: Vec<f64> = (0..modes.len())
        .filter(|&i| {
            let q: Vec<f64> = modes.vectors.col(i).iter().copied().collect();
            m.dominant_harmonic(&q, n) == n
        })
        .map(|i| modes.omega2[i].sqrt())
        .take(count)
        .collect();
    assert_eq!(f.len(), count, "too few n-wave modes");
    f
}

/// The lowest four (n-wave) natural frequencies, β_g (g = 0.01) and the damped boundary
/// (modal ζ = 0.005) of `m`, both searches on the lowest 12 (n-wave) modes.
fn angle_ply_quantities(m: &Model, n: usize) -> ([f64; 4], f64, f64) {
    let opts = fixed_basis(12, 0.01);
    let f = if m.ring_waves().is_some() {
        frequencies(m, 4)
    } else {
        strip_n_wave_frequencies(m, n, 4)
    };
    let damped = Flow {
        damping_ratio: 0.005,
        ..Default::default()
    };
    let damped_opts = FlutterOptions {
        structural_damping_g: None,
        ..opts
    };
    (
        [f[0], f[1], f[2], f[3]],
        m.flutter(&Flow::default(), &opts).unwrap().beta_g.unwrap(),
        m.flutter(&damped, &damped_opts)
            .unwrap()
            .damped
            .unwrap()
            .beta
            .unwrap(),
    )
}

/// The seed's [0/±45/90]s graphite–epoxy cylinder (D16, D26 ≠ 0: helical modes, beyond
/// the cos nθ Ritz): `Harmonic` is the pair, exact in θ, and its helical pairs are
/// degenerate to round-off (1e-10). The cyclic strip (one wave, periodic, exact for any
/// wall) on the same 10 elements along the generator differs from it only by its cubic
/// Hermite discretisation in θ, so as ny grows it must converge to the ring
/// ([`assert_strip_converges_to`]). At n = 12 and 17, for the two lowest pairs of
/// natural frequencies, β_g (g = 0.01) and the damped boundary (ζ = 0.005), both models
/// on their lowest 12 (n-wave) modes: on ny = 8, 12, 16 the strip's differences from the
/// ring (4e-4 … 2.2e-3 at ny = 8, 1.4e-5 … 6.4e-5 at ny = 16) fall with observed orders
/// 4.5–5.2, and their
/// Richardson limits lie within 0.6e-6 … 3.5e-6 of the ring, 12–29 times closer than the
/// finest strip.
#[test]
fn angle_ply_cyclic_strip_converges_to_the_ring_pair() {
    for n in [12, 17] {
        let ring = angle_ply_cylinder(n, Harmonic, None);
        assert!(!ring.is_standing_ring());
        let (fr, gr, dr) = angle_ply_quantities(&ring, n);
        for k in [0, 2] {
            assert!(rel(fr[k + 1], fr[k]) < 1e-10, "n = {n}: {fr:?}");
        }
        let strips: Vec<([f64; 4], f64, f64)> = [8, 12, 16]
            .iter()
            .map(|&ny| angle_ply_quantities(&angle_ply_cylinder(n, CyclicStrip, Some(ny)), n))
            .collect();
        for k in [0, 2] {
            let s = std::array::from_fn(|j| strips[j].0[k]);
            assert_strip_converges_to(&format!("n = {n} omega_{}", k + 1), fr[k], s);
        }
        assert_strip_converges_to(
            &format!("n = {n} beta_g"),
            gr,
            std::array::from_fn(|j| strips[j].1),
        );
        assert_strip_converges_to(
            &format!("n = {n} damped beta"),
            dr,
            std::array::from_fn(|j| strips[j].2),
        );
    }
}

/// Order of convergence along the generator: the simply supported steel cylinder at
/// n = 16 on 5, 10, 20, 40 ring elements. The second to fourth frequencies against the
/// Ritz solution fall with observed orders 4.65–5.19 per halving (asserted in [4, 6):
/// h⁴ or faster for cubic Hermite; the first is within 1e-10 already on 20 elements and
/// runs into the eigen-solver's round-off). β_cr on a fixed 12-mode basis (g = 0)
/// against the Ritz system on its lowest 12 modes: its error changes sign between 10 and
/// 20 elements (−6.7e-5, then 7.3e-8), so the orders (2.8, 9.9, 4.0) follow no single
/// power law; asserted: each halving divides it by at least 2^2.5, and by 2^3.5 … 2^6
/// from 20 to 40 elements.
#[test]
fn order_of_convergence_along_the_generator() {
    let shell = steel_cylinder();
    let n = 16;
    let rz = shell_frequencies(&shell.wall, &shell.ritz, n, shell.terms, 4);
    let (rb, _) = ritz_truncated(&shell, SimplySupported, n, 12);
    let mut fe = vec![];
    let mut be = vec![];
    for nx in [5, 10, 20, 40] {
        let m = shell.ring(SimplySupported, n, Some(nx));
        let f = frequencies(&m, 4);
        fe.push(
            f.iter()
                .zip(&rz)
                .map(|(a, b)| signed(*a, *b))
                .collect::<Vec<f64>>(),
        );
        let r = m.flutter(&Flow::default(), &fixed_basis(12, 0.0)).unwrap();
        be.push(signed(r.beta_cr.unwrap(), rb));
    }
    for k in 1..4 {
        let e: Vec<f64> = fe.iter().map(|v| v[k]).collect();
        let p: Vec<f64> = e.windows(2).map(|w| order(w[0], w[1], 2.0)).collect();
        println!("omega_{}: rel {}, orders {p:.2?}", k + 1, sci(&e));
        assert!(e.iter().all(|x| *x > 0.0), "mode {k}: {e:?}");
        assert!(p.iter().all(|x| (4.0..6.0).contains(x)), "mode {k}: {p:?}");
    }
    let p: Vec<f64> = be.windows(2).map(|w| order(w[0], w[1], 2.0)).collect();
    println!("beta_cr (12 modes): rel {}, orders {p:.2?}", sci(&be));
    assert!(p.iter().all(|x| *x > 2.5), "{p:?}");
    assert!((3.5..6.0).contains(&p[2]), "{p:?}");
}

/// A ring has no circumferential mesh: `mesh.ny` other than 1 (or absent) is refused,
/// naming `mesh.ny` and the value, on every ring model; ny = 1 is the ring itself.
#[test]
fn a_ring_refuses_a_circumferential_mesh() {
    let shell = steel_cylinder();
    for c in [Harmonic, HarmonicStanding, HarmonicPair] {
        let r = Model::new(
            shell.geometry,
            shell.laminate.clone(),
            Boundary::all(SimplySupported),
            ModelOptions {
                n: Some(9),
                ny: Some(2),
                circumferential: c,
                ..Default::default()
            },
        );
        match r {
            Err(e @ Error::Invalid { .. }) => {
                let msg = e.to_string();
                assert!(msg.starts_with("mesh.ny must be 1"), "{c:?}: {msg}");
                assert!(msg.ends_with("got 2"), "{c:?}: {msg}");
            }
            other => panic!("{c:?}: expected mesh.ny to be refused, got {other:?}"),
        }
        let one = shell.model(SimplySupported, 9, c, None, Some(1));
        let default = shell.model(SimplySupported, 9, c, None, None);
        assert_eq!(one.dofs(), default.dofs(), "{c:?}");
    }
}

/// Flow at ψ = 30° to the generator couples the cos and sin families (its ∂w/∂θ term):
/// one family cannot carry it, so `Harmonic` on a mirror-symmetric (isotropic) wall and
/// `HarmonicStanding` refuse it naming `aero.flow_angle_deg` and pointing to
/// `harmonic_pair`, while ψ = 0 and 180° pass. `HarmonicPair` takes it, exactly in θ:
/// the cyclic strip's β_g at the same angle (g = 0.01, lowest 12 modes, the same 10
/// elements along the generator) converges to the pair's as ny = 8, 12, 16 grows
/// (observed orders 4.3–4.5, Richardson limit 2.9e-6 off; see
/// [`assert_strip_converges_to`]).
#[test]
fn flow_at_an_angle_needs_the_pair() {
    let shell = steel_cylinder();
    let n = 16;
    let at = |psi: f64| Flow {
        flow_angle_deg: psi,
        ..Default::default()
    };
    let opts = fixed_basis(12, 0.01);
    for c in [Harmonic, HarmonicStanding] {
        let m = shell.model(SimplySupported, n, c, Some(10), None);
        match m.flutter(&at(30.0), &opts) {
            Err(e @ Error::Invalid { .. }) => {
                let msg = e.to_string();
                assert!(
                    msg.starts_with("aero.flow_angle_deg must be"),
                    "{c:?}: {msg}"
                );
                assert!(
                    msg.contains("harmonic_pair") && msg.ends_with("got 30"),
                    "{c:?}: {msg}"
                );
            }
            other => panic!("{c:?}: expected the flow angle to be refused, got {other:?}"),
        }
        for psi in [0.0, 180.0] {
            assert!(m.flutter(&at(psi), &opts).is_ok(), "{c:?} at {psi}");
        }
    }
    let beta_g = |c, ny| {
        shell
            .model(SimplySupported, n, c, Some(10), ny)
            .flutter(&at(30.0), &opts)
            .unwrap()
            .beta_g
            .unwrap()
    };
    let strip = [8, 12, 16].map(|ny| beta_g(CyclicStrip, Some(ny)));
    assert_strip_converges_to("psi = 30 beta_g", beta_g(HarmonicPair, None), strip);
}

/// A branch is complex when |Im λ| exceeds 1e-7 of its own |λ| (`march::is_complex`), not
/// of the basis's largest: a basis reaching the ring's in-plane modes (ω² up to 1e12
/// against the pair's 4e6) would otherwise see a coalescence only well past its onset
/// (98.49 on 90 modes, 121.07 on all 122). The steel cylinder at n = 18
/// (20 elements, 122 DOFs, g = 0): the reduced eigenvalues are the same on 40, 60 and 90
/// modes (the pair is λ = 4.2307e6 ± 6.4e3 i at β = 98.2 on each), and β_cr must be the
/// Ritz value 98.0959 on each (within 1e-4), as the core's full-order check finds.
#[test]
fn beta_cr_on_a_wide_ring_basis_is_the_onset() {
    let shell = steel_cylinder();
    let n = 18;
    let (rb, _) = shell_flutter_beta(&shell.wall, &shell.ritz, n, shell.terms);
    let m = shell.ring(SimplySupported, n, Some(20));
    for k in [40, 60, 90] {
        let r = m.flutter(&Flow::default(), &fixed_basis(k, 0.0)).unwrap();
        let b = r.beta_cr.unwrap();
        println!(
            "{k} modes: beta_cr {b:.6} (Ritz {rb:.6}, rel {:.2e})",
            signed(b, rb)
        );
        assert!(rel(b, rb) < 1e-4, "{k} modes: {b} vs {rb}");
    }
}

/// On a mirror-symmetric wall in flow along the generator the pair's two families are
/// uncoupled, so its degenerate pairs (a mode and its rotation) stay real to their
/// coalescence, which both copies reach at once: the pair's β_cr is the standing
/// family's onset (steel cylinder, n = 16, 10 elements: 91.2947, β_g 92.9195 on both),
/// with the coalescing modes told apart from the copies and no "complex from β = 0⁺"
/// warning.
#[test]
fn pair_on_a_mirror_symmetric_wall_has_the_standing_onset() {
    let shell = steel_cylinder();
    let n = 16;
    let run = |c, modes| {
        shell
            .model(SimplySupported, n, c, Some(10), None)
            .flutter(&Flow::default(), &fixed_basis(modes, 0.01))
            .unwrap()
    };
    let (standing, pair) = (run(HarmonicStanding, 6), run(HarmonicPair, 12));
    println!(
        "standing beta_cr {:?} beta_g {:?}; pair beta_cr {:?} beta_g {:?} {:?}",
        standing.beta_cr, standing.beta_g, pair.beta_cr, pair.beta_g, pair.warnings
    );
    assert!(pair.warnings.is_empty(), "{:?}", pair.warnings);
    assert!(rel(pair.beta_cr.unwrap(), standing.beta_cr.unwrap()) < 1e-8);
}

/// The default ring mesh: one element per expected half-wave along the generator,
/// L/π · (12(1 − ν²))^¼ / √(R h) with R the smallest circumferential radius of curvature
/// (r₁ / cos α on a cone), at least 20 and at most 128.
#[test]
fn default_ring_mesh_follows_the_half_wave_estimate() {
    use aeroshell::CircumferentialModel::{Harmonic, HarmonicPair, HarmonicStanding};
    let fig6 = Geometry::Cylinder {
        length: 40.0,
        radius: 20.0,
    };
    let cone = Geometry::Cone {
        length: 61.37,
        radius: 7.55,
        semi_vertex_deg: 5.0,
    };
    let short = Geometry::Cylinder {
        length: 15.0,
        radius: 8.0,
    };
    let thin = Geometry::Cylinder {
        length: 400.0,
        radius: 20.0,
    };
    for circ in [Harmonic, HarmonicStanding, HarmonicPair] {
        assert_eq!(ModelOptions::default_mesh(&fig6, circ, 0.04), (26, 1));
        assert_eq!(ModelOptions::default_mesh(&cone, circ, 0.051), (58, 1));
        assert_eq!(ModelOptions::default_mesh(&short, circ, 0.04), (20, 1));
        assert_eq!(ModelOptions::default_mesh(&thin, circ, 0.04), (128, 1));
    }
}

/// Every mode of a fine ring is a basis like any other: its top (the in-plane modes,
/// ω² up to 10⁸ × the lowest bending ω² on 60 elements) does not make the lowest modes
/// look rigid, and the complete basis gives the boundary the bases converge to (steel
/// cylinder, n = 6, 60 elements, 362 DOFs: β_g 525.8, 557.10, 557.129 on 120, 180, 240
/// modes, 557.130 on all; asserted 1e-5 against 240).
#[test]
fn a_complete_fine_ring_basis_keeps_its_lowest_modes() {
    let shell = steel_cylinder();
    let m = shell.ring(SimplySupported, 6, Some(60));
    let (w, _) = m.modes(m.dofs(), &EigenOptions::default()).unwrap();
    assert!(
        w.omega2[w.len() - 1] > 1e7 * w.omega2[0],
        "spread {:e}",
        w.omega2[w.len() - 1] / w.omega2[0]
    );
    let all = m
        .flutter(&Flow::default(), &fixed_basis(m.dofs(), 0.01))
        .unwrap();
    let some = m
        .flutter(&Flow::default(), &fixed_basis(240, 0.01))
        .unwrap();
    let (a, b) = (all.beta_g.unwrap(), some.beta_g.unwrap());
    assert!(((a - b) / a).abs() < 1e-5, "{a} vs {b}");
}
