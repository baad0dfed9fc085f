//! Cylinders and cones: free vibration and flutter against the independent Ritz
//! solution along the generator (exact cos nθ, Sanders–Koiter, Legendre basis).

use super::reference::Wall;
use super::reference::ritz_shell::{ShellGeom, shell_flutter_beta, shell_frequencies};
use super::support::*;
use aeroshell::eigen::{EigenInfo, EigenOptions, Modes};
use aeroshell::flutter::{Flow, FlutterOptions, min_over_n};
use aeroshell::harmonic::candidate_harmonics;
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

/// A simply supported symmetric shell strip with the default (converged) mesh.
fn model(g: Geometry, lam: Laminate, n: usize) -> Model {
    let opts = ModelOptions {
        n: Some(n),
        circumferential: CircumferentialModel::SymmetricStrip,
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
            m.dominant_harmonic(&modes.vectors.col(i).iter().copied().collect::<Vec<_>>(), n) == n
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
        ModelOptions {
            circumferential: CircumferentialModel::SymmetricStrip,
            ..Default::default()
        },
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
    let (g, steel_lam, steel_wall, ss_geom) = steel_cylinder();
    let clamped_geom = ShellGeom {
        clamped: true,
        ..ss_geom
    };
    let ge = graphite_epoxy();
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
                "{name} n = {n}: FE {fe:.4} ({:?}, peak g {:.2e}, {} modes, converged {}), Ritz {rb:.4}",
                r.coalescing_modes,
                r.critical().map_or(f64::NAN, |c| c.peak_g),
                r.info.modes_used,
                r.info.converged
            );
            assert!(r.info.converged, "{name} n = {n}: {:?}", r.info.history);
            assert!(rel(fe, rb) < 5e-3, "{name} n = {n}: FE {fe} Ritz {rb}");
        }
    }
}

/// Circumferential waves of the angle-ply comparisons: the cylinder's lowest-frequency
/// family, so that three n-wave pairs lie among the full mesh's lowest 110 modes (n = 4 on
/// an 8-element strip gives the same 10 × 32 full mesh, but only one of its n-wave pairs
/// lies among the lowest 150).
const AP_N: usize = 8;
/// Elements across the cyclic strip's one wave; the full mesh has AP_N × as many (32).
const AP_STRIP_NY: usize = 4;
/// n-wave modes (three pairs) in the flutter bases compared.
const AP_MODES: usize = 6;

/// The seed's graphite-epoxy cylinder (E1 = 20e6, E2 = 1.4e6, G12 = 0.8e6, ν12 = 0.3,
/// ρ = 0.148e-3; L = 40, R = 20, h = 0.04, simply supported) with a [0/±45/90]s wall
/// (D16, D26 ≠ 0: helical modes), nx = 10, n = AP_N.
fn angle_ply_cylinder(circumferential: CircumferentialModel, ny: Option<usize>) -> Model {
    let ge = graphite_epoxy();
    Model::new(
        Geometry::Cylinder {
            length: 40.0,
            radius: 20.0,
        },
        Laminate::from_layup(ge, "[0/±45/90]s", 0.04, &[]).unwrap(),
        Boundary::all(EdgeCondition::SimplySupported),
        ModelOptions {
            n: Some(AP_N),
            nx: Some(10),
            ny,
            circumferential,
            ..Default::default()
        },
    )
    .unwrap()
}

/// The lowest `AP_MODES` elastic modes of `m` (out of `count`) for which `share` gives
/// their share of harmonic n, with those shares.
fn n_wave_basis(
    m: &Model,
    count: usize,
    share: impl Fn(&[f64]) -> Option<f64>,
) -> (Modes, EigenInfo, Vec<f64>) {
    let (all, info) = m.modes(count, &EigenOptions::default()).unwrap();
    let mut keep = Vec::new();
    let mut shares = Vec::new();
    for i in 0..all.len() {
        let q: Vec<f64> = all.vectors.col(i).iter().copied().collect();
        if keep.len() < AP_MODES
            && all.omega2[i] > 1e-6 * all.omega2[all.len() - 1]
            && let Some(s) = share(&q)
        {
            keep.push(i);
            shares.push(s);
        }
    }
    assert_eq!(keep.len(), AP_MODES, "too few n-wave modes among {count}");
    let modes = Modes {
        omega2: keep.iter().map(|&i| all.omega2[i]).collect(),
        vectors: faer::Mat::from_fn(all.vectors.nrows(), keep.len(), |r, c| {
            all.vectors[(r, keep[c])]
        }),
    };
    (modes, info, shares)
}

/// The cyclic strip (one wave, AP_STRIP_NY elements) with its lowest `AP_MODES` n-wave
/// modes: those whose dominant multiple of n is n (the flutter basis's own rule).
fn angle_ply_strip() -> (Model, Modes, EigenInfo) {
    let m = angle_ply_cylinder(CircumferentialModel::CyclicStrip, Some(AP_STRIP_NY));
    let table = m.harmonic_table(&candidate_harmonics(AP_N));
    let (modes, info, _) = n_wave_basis(&m, 24, |q| (table.dominant(q) == AP_N).then_some(1.0));
    (m, modes, info)
}

/// The full 2π mesh (AP_N × AP_STRIP_NY elements: the strip's mesh AP_N times) with its
/// lowest `AP_MODES` n-wave modes: those whose dominant harmonic among 0 … 16 (the mesh's
/// Nyquist) is n, and their shares of it.
fn angle_ply_full() -> (Model, Modes, EigenInfo, Vec<f64>) {
    let m = angle_ply_cylinder(CircumferentialModel::Full, Some(AP_N * AP_STRIP_NY));
    let ks: Vec<usize> = (0..=AP_N * AP_STRIP_NY / 2).collect();
    let table = m.harmonic_table(&ks);
    let (modes, info, shares) = n_wave_basis(&m, 112, |q| {
        let c = table.content(q);
        let best = (0..ks.len())
            .max_by(|&a, &b| c[a].total_cmp(&c[b]))
            .unwrap();
        (ks[best] == AP_N).then_some(c[best])
    });
    (m, modes, info, shares)
}

/// The cyclic strip is exact for an angle-ply wall: the full 2π mesh is the strip's mesh
/// repeated AP_N times, so its modes that repeat every 2π/n (harmonics 0, n, 2n, …, helical
/// or not) solve the strip's periodic problem on the same elements. The lowest AP_MODES
/// n-wave natural frequencies of the two models, pairs (a mode and its rotation) on both,
/// agree to round-off: 1e-8 relative (measured ≈ 1e-14; the eigen-solver's residuals are
/// ≈ 1e-10, and the frequency error is quadratic in them). The full mesh's n-wave modes
/// carry > 99 % of their norm in harmonic n (4 elements per wave).
#[test]
fn cyclic_strip_matches_full_mesh_for_angle_ply_frequencies() {
    let ((_, strip, _), (_, full, _, shares)) = (angle_ply_strip(), angle_ply_full());
    let (fs, ff) = (strip.frequencies(), full.frequencies());
    println!("cyclic strip {fs:?}\nfull mesh    {ff:?}\nshares of n  {shares:?}");
    for k in 0..AP_MODES / 2 {
        for f in [&fs, &ff] {
            assert!(rel(f[2 * k + 1], f[2 * k]) < 1e-8, "pair {k}: {f:?}");
        }
    }
    for (a, b) in fs.iter().zip(&ff) {
        assert!(rel(*a, *b) < 1e-8, "strip {fs:?} full {ff:?}");
    }
    assert!(shares.iter().all(|&s| s > 0.99), "{shares:?}");
}

/// The damped boundary of the angle-ply cylinder (modal damping ζ = 0.005, no aerodynamic
/// damping) is the same on the cyclic strip and on the full mesh, each on its lowest
/// AP_MODES n-wave modes (`flutter_with_modes`, fixed count): equal bases up to the
/// arbitrary rotation within each pair, so the same β within 2e-6 (each bisection stops
/// within the refine tolerance 1e-6 above the same crossing; measured 1e-14) and the same
/// frequency. The full model's own basis would not do: it holds every harmonic (there is
/// no n to filter on) and every helical pair flutters, so its damped boundary is that of
/// whichever harmonic first outgrows its damping (measured: β = 3.3 on its lowest 40
/// modes, from harmonics above n, against 19.64 for n = 8).
#[test]
fn cyclic_strip_matches_full_mesh_for_angle_ply_damped_boundary() {
    let flow = Flow {
        damping_ratio: 0.005,
        ..Default::default()
    };
    let opts = FlutterOptions {
        modes: Some(AP_MODES),
        ..Default::default()
    };
    let damped = |(m, modes, info): (Model, Modes, EigenInfo)| {
        m.flutter_with_modes(&modes, info, &flow, &opts)
            .unwrap()
            .damped
            .unwrap()
    };
    let (full, modes, info, _) = angle_ply_full();
    let (s, f) = (damped(angle_ply_strip()), damped((full, modes, info)));
    println!("damped boundary: cyclic strip {s:?}\nfull mesh {f:?}");
    let (bs, bf) = (s.beta.unwrap(), f.beta.unwrap());
    assert!(rel(bs, bf) < 2e-6, "strip {bs} full {bf}");
    assert!(rel(s.omega.unwrap(), f.omega.unwrap()) < 1e-6);
}

/// formulation.md, "Angle-ply walls: helical modes". Undamped, the cyclic strip's lowest
/// n-wave pair of the angle-ply cylinder turns complex at any β > 0 with Im λ ∝ β: at
/// β = 1e-3 and 2e-3 × the symmetric strip's β_cr, Im λ / β of Ω² + βK̄a (faer's dense
/// eigenvalues) equals the first-order value √(−((B11 − B22)/2)² − B12 B21) of the pair's
/// 2 × 2 block B of K̄a within 1e-3 (the O(β) correction), far above round-off; the
/// undamped search opens its first interval on that pair below those β. The symmetric
/// strip (same nx, default ny) cannot represent helical modes: its reduced eigenvalues are
/// real at those β and its boundary is a finite coalescence (converged in mode count).
#[test]
fn angle_ply_pair_is_a_travelling_wave_on_the_cyclic_strip_only() {
    use aeroshell::flutter::Reduced;
    let sym = angle_ply_cylinder(CircumferentialModel::SymmetricStrip, None);
    let r = sym
        .flutter(&Flow::default(), &FlutterOptions::default())
        .unwrap();
    let beta_sym = r
        .beta_cr
        .expect("a finite coalescence on the symmetric strip");
    assert!(r.info.converged, "{:?}", r.info.history);
    let eig = |omega2: &[f64], ka: &faer::Mat<f64>, beta: f64| {
        let n = omega2.len();
        faer::Mat::from_fn(n, n, |i, j| {
            beta * ka[(i, j)] + if i == j { omega2[i] } else { 0.0 }
        })
        .eigenvalues()
        .unwrap()
    };
    let (strip, modes, info) = angle_ply_strip();
    let red = Reduced::new(&strip, &modes, &Flow::default()).unwrap();
    let (w2, b) = (red.omega2(), &red.ka);
    let first_order = (-(0.25 * (b[(0, 0)] - b[(1, 1)]).powi(2)) - b[(0, 1)] * b[(1, 0)]).sqrt();
    let (sym_modes, _) = sym.modes(40, &EigenOptions::default()).unwrap();
    let sym_red = Reduced::new(&sym, &sym_modes, &Flow::default()).unwrap();
    for beta in [1e-3 * beta_sym, 2e-3 * beta_sym] {
        let lam = eig(w2, b, beta);
        let pair = lam
            .iter()
            .min_by(|x, y| (x.re - w2[0]).abs().total_cmp(&(y.re - w2[0]).abs()))
            .unwrap();
        let slope = pair.im.abs() / beta;
        println!(
            "beta {beta:.4e}: lowest pair Im lambda / beta {slope:.6e} (first order {first_order:.6e}), growth {:.3e} 1/s",
            pair.sqrt().im.abs()
        );
        assert!(pair.im.abs() > 1e-9 * w2[0]);
        assert!(rel(slope, first_order) < 1e-3);
        let sym_lam = eig(sym_red.omega2(), &sym_red.ka, beta);
        assert!(
            sym_lam.iter().all(|z| z.im.abs() <= 1e-12 * z.norm()),
            "symmetric strip complex at {beta}: {sym_lam:?}"
        );
    }
    let cyc = strip
        .flutter_with_modes(
            &modes,
            info,
            &Flow::default(),
            &FlutterOptions {
                modes: Some(AP_MODES),
                ..Default::default()
            },
        )
        .unwrap();
    let first = &cyc.coalescences[0];
    println!(
        "symmetric strip beta_cr {beta_sym:.4} ({:?}); cyclic strip first interval {:?} at {:.3e}",
        r.coalescing_modes, first.modes, first.beta_onset
    );
    assert_eq!(first.modes, (1, 2));
    assert!(first.beta_onset < 1e-3 * beta_sym);
}

/// A fixed mode count on a strip is that many n-wave modes: the strip's natural modes
/// also hold other harmonics (the angle-ply cyclic strip kept 4 n-wave modes of the 24
/// that twice the count gives), so the basis grows until the count is kept instead of
/// running on fewer modes than asked for.
#[test]
fn fixed_mode_count_on_a_strip_keeps_that_many_n_wave_modes() {
    for (circ, count) in [
        (CircumferentialModel::CyclicStrip, 12),
        (CircumferentialModel::SymmetricStrip, 20),
    ] {
        let ny = (circ == CircumferentialModel::CyclicStrip).then_some(AP_STRIP_NY);
        let m = angle_ply_cylinder(circ, ny);
        let r = m
            .flutter(
                &Flow::default(),
                &FlutterOptions {
                    modes: Some(count),
                    ..Default::default()
                },
            )
            .unwrap();
        println!(
            "{circ:?}: {} modes used, {} other harmonics left out",
            r.info.modes_used,
            r.info.other_harmonic_modes.len()
        );
        assert_eq!(r.info.modes_used, count, "{circ:?}");
        assert!(!r.info.other_harmonic_modes.is_empty());
    }
}

/// A mirror-symmetric wall (here graphite-epoxy [0/90]s) turns the symmetric strip into
/// the quarter-wave strip 0 ≤ θ ≤ π/2n (antisymmetry at π/2n, half the elements): its
/// n-wave modes are the cyclic strip's with the same element width (ny = 4 on the
/// half wave, 8 on the full wave), whose cos nθ partner restricted to the quarter wave
/// lies in the quarter strip's space and whose modes extend from it by reflection; so
/// the lowest three n-wave frequencies agree with the cyclic strip's pairs to round-off
/// (1e-8 relative; the solver's residuals are ≈ 1e-10 and the error in ω is quadratic
/// in them), on about 60 % of the half-wave strip's DOFs.
#[test]
fn quarter_wave_strip_of_a_mirror_symmetric_wall_equals_the_cyclic_strip() {
    let ge = graphite_epoxy();
    let lam = Laminate::from_layup(ge, "[0/90]s", 0.04, &[]).unwrap();
    assert!(lam.abd().is_reflection_symmetric());
    let g = Geometry::Cylinder {
        length: 40.0,
        radius: 20.0,
    };
    let strip = |n: usize, circumferential, ny| {
        Model::new(
            g,
            lam.clone(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                n: Some(n),
                nx: Some(12),
                ny: Some(ny),
                circumferential,
                ..Default::default()
            },
        )
        .unwrap()
    };
    for n in [6, 12] {
        let quarter = strip(n, CircumferentialModel::SymmetricStrip, 4);
        let cyclic = strip(n, CircumferentialModel::CyclicStrip, 8);
        let q = n_wave_frequencies(&quarter, n, 3);
        let c = n_wave_frequencies(&cyclic, n, 8);
        assert!(q.len() == 3 && c.len() >= 6, "{q:?} {c:?}");
        println!(
            "n = {n}: quarter strip {} DOFs {q:?}, cyclic {} DOFs {c:?}",
            quarter.dofs(),
            cyclic.dofs()
        );
        for (k, f) in q.iter().enumerate() {
            assert!(
                rel(*f, c[2 * k]) < 1e-8 && rel(*f, c[2 * k + 1]) < 1e-8,
                "n = {n}: {q:?} vs {c:?}"
            );
        }
        // 3 node lines of 13 nodes, 12 DOFs each, less the edge conditions; the
        // half-wave strip has 5 node lines
        assert!(quarter.dofs() < 3 * 13 * 12, "{}", quarter.dofs());
    }
}

/// T300 (E1 = 181, E2 = 10.3, G12 = 7.17 GPa, ν12 = 0.28, ρ = 1600 kg/m³).
fn t300() -> aeroshell::laminate::Material {
    aeroshell::laminate::Material::new(181e9, 10.3e9, 7.17e9, 0.28, 1600.0).unwrap()
}

/// The Ritz reference's wall of [`t300_cone`]: [0/90/0] T300, h = 1.5 mm.
fn t300_wall() -> Wall {
    Wall::from_plies(
        181e9,
        10.3e9,
        7.17e9,
        0.28,
        1600.0,
        &[0.0, 90.0, 0.0],
        0.0015,
    )
}

/// A cone of semi-vertex angle `alpha` (generator 0.3 m, small-end radius 0.15 m) with a
/// `material` wall of plies at `angles`, h = 1.5 mm, at `n` waves as the default
/// symmetric strip with `ny` elements around (a quarter-wave strip of ny/2 for a
/// mirror-symmetric wall) and `nx` along the generator (`None`: the defaults).
fn cone_strip(
    material: aeroshell::laminate::Material,
    angles: &[f64],
    alpha: f64,
    (x0, x1): (EdgeCondition, EdgeCondition),
    n: usize,
    (nx, ny): (Option<usize>, Option<usize>),
) -> Model {
    Model::new(
        Geometry::Cone {
            length: 0.3,
            radius: 0.15,
            semi_vertex_deg: alpha,
        },
        Laminate::from_angles(material, angles, 0.0015).unwrap(),
        Boundary {
            x0,
            x1,
            ..Boundary::all(EdgeCondition::Free)
        },
        ModelOptions {
            n: Some(n),
            nx,
            ny,
            circumferential: CircumferentialModel::SymmetricStrip,
            ..Default::default()
        },
    )
    .unwrap()
}

/// The [0/90/0] T300 cone at n = 2 with 20 elements along the generator and `ny` around.
fn t300_cone(alpha: f64, x0: EdgeCondition, x1: EdgeCondition, ny: usize) -> Model {
    cone_strip(
        t300(),
        &[0.0, 90.0, 0.0],
        alpha,
        (x0, x1),
        2,
        (Some(20), Some(ny)),
    )
}

/// The circumferential purity (`FlutterInfo::circumferential_purity`) measures the θ
/// mesh: on the default 2-element quarter strip of [0/90/0] cones at n = 2, modes of
/// harmonics 6n–7n near-degenerate with 2-wave modes leak into them, and β_cr is off
/// against the Ritz solution along the generator (exact cos nθ, 28 terms, converged to
/// 1e-9) though every frequency is right to 5 digits: 60°, SS ends: share 0.9971, +9.3 %
/// (another pair comes first); clamped: 0.9989, +0.4 %; 15°, SS: 0.99957, −5.1 %;
/// clamped: 0.99991, +1.9 % — so the mesh check's bar is 0.99999. From 3 elements on
/// the quarter wave the share is above it and β_cr within 0.3 % of Ritz (measured
/// ≤ 0.12 %: the 20 elements along the generator). Off exact strips there is no
/// purity: a plate, and a symmetric strip of an angle-ply wall, whose modes mix
/// harmonics whatever the mesh.
#[test]
fn circumferential_purity_flags_an_aliased_strip_and_refining_ny_meets_ritz() {
    use EdgeCondition::{Clamped, SimplySupported};
    let wall = t300_wall();
    for alpha in [60.0, 15.0] {
        for (edge, clamped) in [(SimplySupported, false), (Clamped, true)] {
            let geom = ShellGeom {
                length: 0.3,
                r1: 0.15,
                semi_vertex_deg: alpha,
                clamped,
            };
            let (ritz, _) = shell_flutter_beta(&wall, &geom, 2, 28);
            for ny in [4, 6, 8] {
                let m = t300_cone(alpha, edge, edge, ny);
                assert!(m.is_exact_strip() && m.is_quarter_strip());
                let r = m
                    .flutter(&Flow::default(), &FlutterOptions::default())
                    .unwrap();
                let (beta, purity) = (r.beta_cr.unwrap(), r.info.circumferential_purity.unwrap());
                println!(
                    "{alpha}° {edge:?} ny = {ny}: β_cr {beta:.6e} (Ritz {ritz:.6e}), purity {purity:.8}"
                );
                assert!(
                    r.info.converged,
                    "{alpha}° {edge:?} ny = {ny}: {:?}",
                    r.info.history
                );
                if ny == 4 {
                    assert!(purity < 0.99999, "{alpha}° {edge:?}: {purity}");
                    assert!(
                        rel(beta, ritz) > 3e-3,
                        "{alpha}° {edge:?}: {beta} vs {ritz}"
                    );
                } else {
                    assert!(purity > 0.99999, "{alpha}° {edge:?} ny = {ny}: {purity}");
                    assert!(
                        rel(beta, ritz) < 3e-3,
                        "{alpha}° {edge:?} ny = {ny}: {beta} vs {ritz}"
                    );
                }
            }
        }
    }
    let ap = angle_ply_cylinder(CircumferentialModel::SymmetricStrip, None);
    assert!(!ap.is_exact_strip());
    let r = ap
        .flutter(&Flow::default(), &FlutterOptions::default())
        .unwrap();
    assert!(r.beta_cr.is_some() && r.info.circumferential_purity.is_none());
    let cyclic = angle_ply_cylinder(CircumferentialModel::CyclicStrip, None);
    assert!(cyclic.is_exact_strip());
    let plate = square_plate(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::SimplySupported,
        6,
    );
    let r = plate
        .flutter(&Flow::default(), &FlutterOptions::default())
        .unwrap();
    assert!(r.beta_cr.is_some() && r.info.circumferential_purity.is_none());
}

/// A strip's basis grows past 2 × `max_modes` modes while its loop has not converged and
/// it keeps fewer than `max_modes`: on the clamped–SS 60° cone with 8 elements on the
/// quarter wave, harmonics 6, 10, 14, … make up all but 23 of the first 240 modes, and
/// the loop stopped there unconverged (β_cr still moving 0.2 % a step); now it goes on
/// to a converged count, within 0.1 % of the 4-element quarter strip's converged β_cr.
#[test]
fn a_crowded_strip_basis_grows_until_its_loop_converges() {
    use EdgeCondition::{Clamped, SimplySupported};
    let fine = t300_cone(60.0, Clamped, SimplySupported, 16);
    let r = fine
        .flutter(&Flow::default(), &FlutterOptions::default())
        .unwrap();
    let coarse = t300_cone(60.0, Clamped, SimplySupported, 8)
        .flutter(&Flow::default(), &FlutterOptions::default())
        .unwrap();
    println!(
        "ny = 16: {:?} modes {} {:?}; other harmonics {}",
        r.beta_cr,
        r.info.modes_used,
        r.info.history,
        r.info.other_harmonic_modes.len()
    );
    assert!(
        r.info.converged && coarse.info.converged,
        "{:?}",
        r.info.history
    );
    assert!(
        r.info.other_harmonic_modes.len() > 240 - 23,
        "{}",
        r.info.other_harmonic_modes.len()
    );
    let (b, c) = (r.beta_cr.unwrap(), coarse.beta_cr.unwrap());
    assert!(rel(b, c) < 1e-3, "{b} vs {c}");
}

/// Survey (slow, `--ignored`): [0/90/0] T300 and aluminium cones, h = 1.5 mm, generator
/// 0.3 m, small-end radius 0.15 m, semi-vertex 0–75°, SS and clamped ends, n = 1, 2, 3,
/// 5, 8, against the Ritz solution along the generator (28 terms). Every point that the
/// case runner's mesh check would leave alone on the default strip (strong β_cr, purity
/// ≥ 0.99999, mode-count loop converged) is within 0.5 % of Ritz (measured: 63 of 120
/// points, all within 0.05 %); the others are the check's.
///   cargo test --release -p aeroshell --test main cone_survey -- --ignored --nocapture
#[test]
#[ignore]
fn cone_survey_against_ritz() {
    use EdgeCondition::{Clamped, SimplySupported};
    let aluminium = aeroshell::laminate::Material::isotropic(70e9, 0.3, 2700.0).unwrap();
    let walls = [
        (t300(), vec![0.0, 90.0, 0.0], t300_wall()),
        (
            aluminium,
            vec![0.0],
            Wall::isotropic(70e9, 0.3, 2700.0, 0.0015),
        ),
    ];
    let (mut left, mut total, mut worst) = (0, 0, 0.0f64);
    for (mat, angles, wall) in &walls {
        for alpha in [0.0, 15.0, 30.0, 45.0, 60.0, 75.0] {
            for (edge, clamped) in [(SimplySupported, false), (Clamped, true)] {
                for n in [1usize, 2, 3, 5, 8] {
                    let geom = ShellGeom {
                        length: 0.3,
                        r1: 0.15,
                        semi_vertex_deg: alpha,
                        clamped,
                    };
                    let Some(c) = super::reference::ritz_shell::shell_flutter(wall, &geom, n, 28)
                    else {
                        continue;
                    };
                    let m = cone_strip(*mat, angles, alpha, (edge, edge), n, (None, None));
                    let r = m
                        .flutter(&Flow::default(), &FlutterOptions::default())
                        .unwrap();
                    total += 1;
                    let alone = r
                        .critical()
                        .is_some_and(|c| Some(c.beta_onset) == r.beta_cr)
                        && r.info.circumferential_purity.is_some_and(|p| p >= 0.99999)
                        && r.info.converged;
                    let err = rel(r.beta_cr.unwrap_or(f64::NAN), c.beta);
                    println!(
                        "{angles:?} {alpha}° {edge:?} n = {n}: Ritz {:.5e}, FE {:?} ({:+.3} %), left alone {alone}",
                        c.beta,
                        r.beta_cr,
                        100.0 * err
                    );
                    if alone {
                        left += 1;
                        worst = worst.max(err);
                        assert!(
                            err < 5e-3,
                            "{angles:?} {alpha}° {edge:?} n = {n}: {:?} vs {}",
                            r.beta_cr,
                            c.beta
                        );
                    }
                }
            }
        }
    }
    println!(
        "{left} of {total} points left alone, worst {:.3} %",
        100.0 * worst
    );
    assert!(left >= total / 3, "{left} of {total}");
}

/// The Fig. 7 [0/±45/90]s graphite–epoxy cylinder: the one-family ring
/// (`harmonic_standing`, the seed's standing-wave assumption with the cos–sin coupling
/// dropped) against the symmetric strip refined around the circumference (which also
/// couples the harmonics 0, 2n, 3n, … of its n waves), β_cr and β_g for n = 12, 17, 27
/// (g = 0.01). Run with `--ignored --nocapture`; docs/method.md quotes its table.
#[test]
#[ignore = "study: ≈ 1 min"]
fn standing_ring_against_refined_symmetric_strip_fig7() {
    let mat = aeroshell::laminate::Material::new(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3).unwrap();
    let lam = Laminate::from_layup(mat, "[0/±45/90]s", 0.04, &[]).unwrap();
    let g = Geometry::Cylinder {
        length: 40.0,
        radius: 20.0,
    };
    let solve = |n: usize, circumferential, nx: usize, ny: Option<usize>| {
        let m = Model::new(
            g,
            lam.clone(),
            Boundary::all(EdgeCondition::SimplySupported),
            ModelOptions {
                n: Some(n),
                nx: Some(nx),
                ny,
                circumferential,
                ..Default::default()
            },
        )
        .unwrap();
        let r = m
            .flutter(&Flow::default(), &FlutterOptions::default())
            .unwrap();
        (r.beta_cr.unwrap(), r.beta_g.unwrap())
    };
    println!(
        "n   ring(30) beta_cr beta_g | strip 30x8 | strip 30x12 | (strip - ring)/ring beta_cr"
    );
    let mut last = 0.0;
    for n in [12, 17, 22, 27] {
        let ring = solve(n, CircumferentialModel::HarmonicStanding, 30, None);
        let s8 = solve(n, CircumferentialModel::SymmetricStrip, 30, Some(8));
        let s12 = solve(n, CircumferentialModel::SymmetricStrip, 30, Some(12));
        println!(
            "{n:2} {:9.4} {:9.4} | {:9.4} {:9.4} | {:9.4} {:9.4} | {:+.2} %",
            ring.0,
            ring.1,
            s8.0,
            s8.1,
            s12.0,
            s12.1,
            100.0 * (s12.0 - ring.0) / ring.0
        );
        // The strip has converged around the circumference; the difference is the model's.
        assert!(rel(s8.0, s12.0) < 1e-3, "n = {n}: strip {s8:?} {s12:?}");
        let d = rel(s12.0, ring.0);
        assert!(d > last, "n = {n}: the difference {d} does not grow with n");
        last = d;
    }
}
