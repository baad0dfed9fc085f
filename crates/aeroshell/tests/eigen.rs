//! The eigen-solver: block Lanczos against the dense path, zero modes, residual
//! guarantees on coarse meshes, determinism across thread counts.

use super::support::*;
use aeroshell::Model;
use aeroshell::eigen::{EigenMethod, EigenOptions, Modes};
use aeroshell::flutter::{Flow, FlutterOptions};
use aeroshell::laminate::Laminate;
use aeroshell::mesh::EdgeCondition;
use faer::{Mat, Par};

fn solve(model: &Model, count: usize, method: EigenMethod, par: Par) -> Modes {
    let (modes, info) = model
        .modes(
            count,
            &EigenOptions {
                method,
                par,
                ..Default::default()
            },
        )
        .unwrap();
    assert!(info.max_residual <= 1e-5, "{info:?}");
    assert_eq!(info.residuals.len(), count);
    modes
}

fn cross_ply() -> Laminate {
    Laminate::from_layup(boron_epoxy(), "[(0/90)2]s", 0.1, &[]).unwrap()
}

/// max |Φᵀ M Φ − I|.
fn orthonormality_error(model: &Model, modes: &Modes) -> f64 {
    let mphi = aeroshell::assembly::spmm(model.mass(), modes.vectors.as_ref());
    let g: Mat<f64> = modes.vectors.transpose() * &mphi;
    let mut err = 0.0f64;
    for i in 0..g.nrows() {
        for j in 0..g.ncols() {
            let want = if i == j { 1.0 } else { 0.0 };
            err = err.max((g[(i, j)] - want).abs());
        }
    }
    err
}

/// Block Lanczos and the dense path agree to 1e-8 in ω² on a mid-size problem with
/// many modes (708 DOFs, 40 modes), and both return M-orthonormal modes.
#[test]
fn block_lanczos_matches_dense() {
    let model = square_plate(cross_ply(), EdgeCondition::Clamped, 8);
    let d = solve(&model, 40, EigenMethod::Dense, Par::Seq);
    let s = solve(&model, 40, EigenMethod::Sparse, Par::Seq);
    for (a, b) in d.omega2.iter().zip(&s.omega2) {
        assert!(rel(*a, *b) < 1e-8, "dense {a} sparse {b}");
    }
    assert!(orthonormality_error(&model, &s) < 1e-10);
    assert!(orthonormality_error(&model, &d) < 1e-10);
}

/// A free plate has exactly the three out-of-plane rigid-body modes (w, θx, θy) and
/// the three in-plane ones (u, v, rotation): six zero frequencies, then the elastic
/// ones, the same on both paths.
#[test]
fn free_plate_zero_modes() {
    let model = square_plate(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::Free,
        4,
    );
    let s = solve(&model, 20, EigenMethod::Sparse, Par::Seq);
    let d = solve(&model, 20, EigenMethod::Dense, Par::Seq);
    let w7 = s.omega2[6];
    assert!(w7 > 1e3, "{:?}", s.omega2);
    for m in [&s, &d] {
        let zeros = m.omega2.iter().filter(|w| w.abs() < 1e-6 * w7).count();
        assert_eq!(zeros, 6, "{:?}", m.omega2);
    }
    for (a, b) in d.omega2[6..].iter().zip(&s.omega2[6..]) {
        assert!(rel(*a, *b) < 1e-8, "dense {a} sparse {b}");
    }
    assert!(orthonormality_error(&model, &s) < 1e-10);
}

/// Regression: the 48 modes of a 3 × 3 simply supported isotropic plate (132 DOFs)
/// used to miss the 1e-5 residual check on the top pair (1.18e-5), failing
/// `flutter()`; all paths must meet it now.
#[test]
fn coarse_simply_supported_plate_meets_residual_tolerance() {
    let model = square_plate(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::SimplySupported,
        3,
    );
    for method in [EigenMethod::Auto, EigenMethod::Dense, EigenMethod::Sparse] {
        solve(&model, 48, method, Par::Seq);
    }
    let r = model
        .flutter(&Flow::default(), &FlutterOptions::default())
        .unwrap();
    assert!(r.beta_cr.is_some());
}

/// Regression: [(0/85.3)2]s clamped 6 × 6 plate, 60 modes (54 of 60 used to pass).
#[test]
fn angle_ply_plate_60_modes_meet_residual_tolerance() {
    let lam = Laminate::from_layup(boron_epoxy(), "[(0/85.3)2]s", 0.1, &[]).unwrap();
    let model = square_plate(lam, EdgeCondition::Clamped, 6);
    for method in [EigenMethod::Auto, EigenMethod::Sparse] {
        solve(&model, 60, method, Par::Seq);
    }
}

/// The sparse path gives bitwise the same modes with 1 and 2 threads (and `Seq`), on
/// a problem large enough (12 036 DOFs) for the chunked products and the grouped
/// solves to split.
#[test]
fn sparse_path_is_deterministic_across_threads() {
    let model = square_plate(cross_ply(), EdgeCondition::Clamped, 32);
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| solve(&model, 12, EigenMethod::Sparse, Par::rayon(threads)))
    };
    let one = run(1);
    let two = run(2);
    let seq = solve(&model, 12, EigenMethod::Sparse, Par::Seq);
    for other in [&two, &seq] {
        assert_eq!(one.omega2, other.omega2);
        assert!(one.vectors == other.vectors, "vectors differ");
    }
}

/// Tiny models, many modes relative to the DOFs: every path returns all requested
/// pairs (the Lanczos spans the whole space; the probe's block exceeds n).
#[test]
fn tiny_models_on_every_path() {
    for (nx, edge) in [
        (1, EdgeCondition::SimplySupported),
        (2, EdgeCondition::Clamped),
        (2, EdgeCondition::Free),
    ] {
        let model = square_plate(Laminate::single(alu(), 0.1).unwrap(), edge, nx);
        let n = model.dofs();
        for count in [1, n / 2, n - 1, n] {
            if count == 0 {
                continue;
            }
            let d = solve(&model, count, EigenMethod::Dense, Par::Seq);
            let s = solve(&model, count, EigenMethod::Sparse, Par::Seq);
            let top = d.omega2[count - 1].abs().max(1.0);
            for (a, b) in d.omega2.iter().zip(&s.omega2) {
                assert!(
                    (a - b).abs() <= 1e-6 * top,
                    "n {n} count {count}: {a} vs {b}"
                );
            }
        }
    }
}

/// The 1 × 10 simply supported cylinder strip of the flutter studies (n = 16
/// circumferential half-waves, steel, h = 0.04; 124 DOFs): a stiffly graded spectrum.
fn strip_1x10() -> Model {
    use aeroshell::{CircumferentialModel, Geometry, ModelOptions};
    let o = ModelOptions {
        nx: Some(10),
        ny: Some(1),
        n: Some(16),
        circumferential: CircumferentialModel::SymmetricStrip,
        ..Default::default()
    };
    Model::new(
        Geometry::Cylinder {
            length: 40.0,
            radius: 20.0,
        },
        Laminate::single(steel(), 0.04).unwrap(),
        aeroshell::mesh::Boundary::all(EdgeCondition::SimplySupported),
        o,
    )
    .unwrap()
}

/// Regression: 120 modes of the 6 × 6 clamped cross-ply plate (388 DOFs) on the
/// dense path reached only 2.2e-6 (faer's divide and conquer, taken above 128, lost
/// digits); every pair must now have a relative residual ≤ 1e-8, and the modes stay
/// M-orthonormal and agree with the Lanczos.
#[test]
fn dense_path_residuals_of_all_120_plate_pairs() {
    let model = square_plate(cross_ply(), EdgeCondition::Clamped, 6);
    let (d, info) = model
        .modes(
            120,
            &EigenOptions {
                method: EigenMethod::Dense,
                ..Default::default()
            },
        )
        .unwrap();
    assert!(info.max_residual <= 1e-8, "{:e}", info.max_residual);
    assert!(orthonormality_error(&model, &d) < 1e-10);
    let s = solve(&model, 120, EigenMethod::Sparse, Par::Seq);
    for (a, b) in d.omega2.iter().zip(&s.omega2) {
        assert!(rel(*a, *b) < 1e-9, "dense {a} sparse {b}");
    }
}

/// The graded strip: dense and sparse agree to 1e-9 in ω² at 54 and 120 of 124 modes
/// (its one zero-frequency mode aside), every pair of both within 1e-8.
#[test]
fn strip_dense_and_sparse_agree() {
    let model = strip_1x10();
    assert_eq!(model.dofs(), 124);
    for count in [54, 120] {
        let run = |method| {
            model
                .modes(
                    count,
                    &EigenOptions {
                        method,
                        ..Default::default()
                    },
                )
                .unwrap()
        };
        let (d, di) = run(EigenMethod::Dense);
        let (s, si) = run(EigenMethod::Sparse);
        assert!(
            di.max_residual <= 1e-8,
            "{count}: dense {:e}",
            di.max_residual
        );
        assert!(
            si.max_residual <= 1e-8,
            "{count}: sparse {:e}",
            si.max_residual
        );
        assert!(orthonormality_error(&model, &d) < 1e-10);
        // the strip's rigid-body mode: ω² at round-off level on both paths
        let top = s.omega2[count - 1];
        for (a, b) in d.omega2.iter().zip(&s.omega2) {
            if a.abs().max(b.abs()) < 1e-9 * top {
                continue;
            }
            assert!(rel(*a, *b) < 1e-9, "{count}: dense {a} sparse {b}");
        }
        assert!(d.omega2.iter().filter(|w| w.abs() < 1e-9 * top).count() <= 1);
    }
}

/// `Auto` goes by the count as well as the size: 388 DOFs are solved densely for 120
/// modes (count ≥ n² / 3500) and by the Lanczos for 12; up to `dense_limit` always
/// densely.
#[test]
fn auto_chooses_dense_for_many_modes() {
    let plate = square_plate(cross_ply(), EdgeCondition::Clamped, 6);
    assert_eq!(plate.dofs(), 388);
    let method = |model: &Model, count| {
        model
            .modes(count, &EigenOptions::default())
            .unwrap()
            .1
            .method
    };
    assert_eq!(method(&plate, 120), EigenMethod::Dense);
    assert_eq!(method(&plate, 12), EigenMethod::Sparse);
    assert_eq!(method(&strip_1x10(), 5), EigenMethod::Dense);
}

/// The dense path gives bitwise the same modes with 1 and 2 threads and `Seq`.
#[test]
fn dense_path_is_deterministic_across_threads() {
    let model = square_plate(cross_ply(), EdgeCondition::Clamped, 6);
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| solve(&model, 60, EigenMethod::Dense, Par::rayon(threads)))
    };
    let one = run(1);
    let two = run(2);
    let seq = solve(&model, 60, EigenMethod::Dense, Par::Seq);
    for other in [&two, &seq] {
        assert_eq!(one.omega2, other.omega2);
        assert!(one.vectors == other.vectors, "vectors differ");
    }
}

/// The seed's graphite-epoxy [0/±45/90]s cylinder strip (L = 40, R = 20, h = 0.04,
/// simply supported, symmetric strip, default 20 × 4 mesh: the half wave, 976 DOFs, with
/// its n-independent zero mode; a mirror-symmetric wall would get the quarter wave)
/// with `n` waves.
fn cylinder_strip(n: usize) -> Model {
    seed_strip(
        Laminate::from_layup(graphite_epoxy(), "[0/±45/90]s", 0.04, &[]).unwrap(),
        n,
    )
}

/// `prior` → `count` modes extended against a fresh solve of `count`: ω² to 1e-9
/// (zero modes to 1e-8 of the top ω²),
/// every residual ≤ 1e-8, M-orthonormal. Returns the extended modes.
fn check_extension(model: &Model, prior: usize, count: usize, par: Par) -> Modes {
    let opts = EigenOptions {
        method: EigenMethod::Sparse,
        par,
        ..Default::default()
    };
    let (small, _) = model.modes(prior, &opts).unwrap();
    let (ext, info) = model.modes_extending(count, &opts, &small).unwrap();
    let fresh = solve(model, count, EigenMethod::Sparse, par);
    assert_eq!(ext.len(), count);
    assert_eq!(info.method, EigenMethod::Sparse);
    assert!(info.max_residual <= 1e-8, "{:?}", info.residuals);
    // zero modes (rigid-body, or the strip's n-independent one) agree to round-off
    let zero = 1e-8 * fresh.omega2[count - 1];
    for (j, (a, b)) in fresh.omega2.iter().zip(&ext.omega2).enumerate() {
        let ok = if a.abs() < zero {
            b.abs() < zero
        } else {
            rel(*a, *b) < 1e-9
        };
        assert!(ok, "mode {j}: fresh {a} extended {b}");
    }
    assert!(orthonormality_error(model, &ext) < 1e-10);
    ext
}

/// A 120-mode basis of the 976-DOF cylinder strip extending the 54-mode one agrees
/// with a fresh 120-mode solve.
#[test]
fn extended_basis_of_cylinder_strip() {
    let model = cylinder_strip(16);
    assert_eq!(model.dofs(), 976);
    check_extension(&model, 54, 120, Par::Seq);
}

/// Likewise a clamped 12 × 12 plate, 54 → 120 modes (sparse path).
#[test]
fn extended_basis_of_plate() {
    let model = square_plate(cross_ply(), EdgeCondition::Clamped, 12);
    check_extension(&model, 54, 120, Par::Seq);
}

/// A free plate's six zero modes in the prior basis: the extension keeps them and
/// finds the elastic ones above.
#[test]
fn extended_basis_with_zero_modes() {
    let model = square_plate(
        Laminate::single(alu(), 0.1).unwrap(),
        EdgeCondition::Free,
        8,
    );
    let ext = check_extension(&model, 10, 40, Par::Seq);
    let w7 = ext.omega2[6];
    assert_eq!(ext.omega2.iter().filter(|w| w.abs() < 1e-6 * w7).count(), 6);
}

/// The extension is bitwise the same with 1 and 2 threads and `Seq`, on the 12 036-DOF
/// plate of [`sparse_path_is_deterministic_across_threads`] (12 → 30 modes).
#[test]
fn extended_basis_is_deterministic_across_threads() {
    let model = square_plate(cross_ply(), EdgeCondition::Clamped, 32);
    let opts = |par| EigenOptions {
        method: EigenMethod::Sparse,
        par,
        ..Default::default()
    };
    let (small, _) = model.modes(12, &opts(Par::Seq)).unwrap();
    let extend = |par| model.modes_extending(30, &opts(par), &small).unwrap();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| extend(Par::rayon(threads)))
    };
    let (one, info) = run(1);
    assert!(info.max_residual <= 1e-8, "{info:?}");
    let (two, _) = run(2);
    let (seq, _) = extend(Par::Seq);
    for other in [&two, &seq] {
        assert_eq!(one.omega2, other.omega2);
        assert!(one.vectors == other.vectors, "vectors differ");
    }
}
