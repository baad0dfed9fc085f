//! One whole flutter search — `Model::new` + `model.flutter(&Flow::default(),
//! &FlutterOptions::default())` (modes, reduction, coalescence march, mode-count
//! convergence loop) — on ONE core: rayon's global pool 1 thread wide (the bench re-runs
//! itself with `RAYON_NUM_THREADS=1` unless that is set) and faer `Par::Seq`.
//! Cases: the clamped [(0/90)2]s boron-epoxy plate on a 6 × 6 mesh; the seed's steel
//! cylinder (L = 40, R = 20, h = 0.04, n = 16, simply supported) on the seed's 1 × 10
//! symmetric strip (`nx = 10, ny = 1`) and on the default strip (20 × 4).
//!
//! `flutter_parts` splits the 6 × 6 plate's search on the 48-mode basis it converges
//! with: natural modes (sparse and dense path), the modal reduction, one 48 × 48
//! nonsymmetric eigenvalue solve at the first onset (the march's unit of work; faer's
//! `eigenvalues` and aeroshell's eigenvalues-only QR), and `flutter_with_modes` with the
//! basis fixed to 48. Before it, a plain timing loop
//! (min of 20 runs) prints both kernels on the 27, 60 and 120-mode reduced matrices.

#[path = "common/mod.rs"]
mod common;

use aeroshell::Model;
use aeroshell::eigen::nonsymmetric::{NonsymmetricWork, eigenvalues_into};
use aeroshell::eigen::{EigenMethod, EigenOptions};
use aeroshell::flutter::{Flow, FlutterOptions, Reduced};
use criterion::{Criterion, criterion_group};
use faer::{Mat, c64};
use std::hint::black_box;
use std::time::Instant;

/// A named model builder.
type Builder = (&'static str, fn() -> Model);

fn bench(c: &mut Criterion) {
    faer::set_global_parallelism(faer::Par::Seq);
    let flow = Flow::default();
    let opts = FlutterOptions::default();
    let cases: [Builder; 3] = [
        ("plate_6x6_clamped", || common::clamped_plate(6)),
        ("cylinder_strip_1x10", || {
            common::cylinder_strip(Some((10, 1)))
        }),
        ("cylinder_strip_default_20x4", || {
            common::cylinder_strip(None)
        }),
    ];
    let mut g = c.benchmark_group("flutter_1core");
    for (name, build) in cases {
        let m = build();
        let r = m.flutter(&flow, &opts).expect("flutter");
        eprintln!(
            "{name}: {} DOFs, beta_cr = {:?}, modes used {}, converged {}, eigen {:?}",
            m.dofs(),
            r.beta_cr,
            r.info.modes_used,
            r.info.converged,
            r.info.eigen.method
        );
        g.bench_function(name, |b| {
            b.iter(|| build().flutter(black_box(&flow), &opts).expect("flutter"))
        });
    }
    g.finish();

    let mut g = c.benchmark_group("flutter_parts_plate6x6");
    let model = common::clamped_plate(6);
    let n = 48;
    for (name, method) in [
        ("modes48_sparse", EigenMethod::Sparse),
        ("modes48_dense", EigenMethod::Dense),
    ] {
        let eo = EigenOptions {
            method,
            ..Default::default()
        };
        g.bench_function(name, |b| b.iter(|| model.modes(n, &eo).expect("modes")));
    }
    let (modes, info) = model.modes(n, &EigenOptions::default()).expect("modes");
    g.bench_function("reduce48", |b| {
        b.iter(|| Reduced::new(&model, black_box(&modes), &flow).expect("reduce"))
    });
    let red = Reduced::new(&model, &modes, &flow).expect("reduce");
    let fixed = FlutterOptions {
        modes: Some(n),
        ..opts
    };
    // The first onset of any strength (g = 0) on the 48-mode basis.
    let first = model
        .flutter_with_modes(
            &modes,
            info.clone(),
            &flow,
            &FlutterOptions {
                structural_damping_g: Some(0.0),
                ..fixed
            },
        )
        .expect("flutter");
    let beta_cr = first.coalescences.first().map_or(1.0, |c| c.beta_onset);
    eprintln!(
        "plate 6x6, {} kept modes: first onset beta = {beta_cr}",
        red.len()
    );
    let a = Mat::from_fn(red.len(), red.len(), |i, j| {
        beta_cr * red.ka[(i, j)] + if i == j { red.modes.omega2[i] } else { 0.0 }
    });
    g.bench_function("eigenvalues48", |b| {
        b.iter(|| {
            let v: Vec<c64> = black_box(&a).eigenvalues().expect("eig");
            v
        })
    });
    let mut work = NonsymmetricWork::new();
    let mut lam = Vec::new();
    g.bench_function("eigenvalues48_hqr", |b| {
        b.iter(|| {
            eigenvalues_into(black_box(&a).as_ref(), &mut work, &mut lam).expect("eig");
            lam.len()
        })
    });
    kernel_sizes(&model, &flow, beta_cr);
    g.bench_function("flutter_with_modes48", |b| {
        b.iter(|| {
            model
                .flutter_with_modes(black_box(&modes), info.clone(), &flow, &fixed)
                .expect("flutter")
        })
    });
    g.finish();
}

/// Min over 20 runs (of `reps` calls each) of the time per call, ms.
fn min_time(reps: usize, mut f: impl FnMut()) -> f64 {
    (0..20)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            t.elapsed().as_secs_f64() * 1e3 / reps as f64
        })
        .fold(f64::INFINITY, f64::min)
}

/// faer `eigenvalues` against the eigenvalues-only QR on Ω² + β K̄a of the plate's
/// leading 27, 60 and 120 modes at β (the first onset of the 48-mode basis).
fn kernel_sizes(model: &Model, flow: &Flow, beta: f64) {
    let (modes, _) = model.modes(120, &EigenOptions::default()).expect("modes");
    let red = Reduced::new(model, &modes, flow).expect("reduce");
    let mut work = NonsymmetricWork::new();
    let mut lam = Vec::new();
    for n in [27, 60, 120] {
        let a = Mat::from_fn(n, n, |i, j| {
            beta * red.ka[(i, j)] + if i == j { red.modes.omega2[i] } else { 0.0 }
        });
        let reps = (20_000 / (n * n)).max(1);
        let faer = min_time(reps, || {
            let v: Vec<c64> = black_box(&a).eigenvalues().expect("eig");
            black_box(v);
        });
        let ours = min_time(reps, || {
            eigenvalues_into(black_box(&a).as_ref(), &mut work, &mut lam).expect("eig");
        });
        let complex = lam.iter().filter(|z| z.im != 0.0).count();
        eprintln!(
            "eigenvalues n = {n:3} ({complex} complex): faer {faer:.4} ms, hqr {ours:.4} ms, \
             ratio {:.2}",
            faer / ours
        );
    }
}

criterion_group! { name = benches; config = common::short(3); targets = bench }
fn main() {
    common::rayon_threads(1);
    benches();
    Criterion::default().configure_from_args().final_summary();
}
