//! Lowest 20 natural modes of clamped [(0/90)2]s plates, `eigen::modes` on the dense
//! path (shift-invert reduction, tridiagonalisation, inverse iteration; only up to ~1500
//! DOFs) and the sparse path (shift-invert block Lanczos over a sparse Cholesky),
//! sequential (`Par::Seq`, the default); and 120 modes of the 6 × 6 plate on both paths.

#[path = "common/mod.rs"]
mod common;

use aeroshell::eigen::{EigenMethod, EigenOptions, modes};
use criterion::{BenchmarkId, Criterion, SamplingMode, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

/// Mesh sizes: 8² (708 DOFs), 11² (1368), 32² (12 036), 48² (27 268). Larger: the
/// `large` bench (128², 195 588 DOFs) and benches/compare/compare.py (92², 100 836).
const SIZES: [usize; 4] = [8, 11, 32, 48];
const COUNT: usize = 20;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("eigen20");
    g.sample_size(10).sampling_mode(SamplingMode::Flat);
    for n in SIZES {
        let model = common::clamped_plate(n);
        let (k, m) = (model.stiffness(), model.mass());
        let label = format!("{n}x{n}/{}dof", model.dofs());
        let methods: &[(&str, EigenMethod)] = if model.dofs() <= 1500 {
            &[
                ("dense", EigenMethod::Dense),
                ("sparse", EigenMethod::Sparse),
            ]
        } else {
            &[("sparse", EigenMethod::Sparse)]
        };
        for &(name, method) in methods {
            let opts = EigenOptions {
                method,
                ..Default::default()
            };
            g.measurement_time(Duration::from_secs(if model.dofs() > 20_000 {
                8
            } else {
                3
            }));
            g.bench_function(BenchmarkId::new(name, &label), |b| {
                b.iter(|| modes(black_box(k), black_box(m), COUNT, &opts).expect("modes"))
            });
        }
    }
    g.finish();
}

/// Many modes of a small model, as the flutter searches want them: 120 modes of the
/// 6 × 6 plate (388 DOFs), where `Auto` takes the dense path (count ≥ n² / 3500).
fn many(c: &mut Criterion) {
    let mut g = c.benchmark_group("eigen120");
    g.sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .measurement_time(Duration::from_secs(3));
    let model = common::clamped_plate(6);
    let (k, m) = (model.stiffness(), model.mass());
    let label = format!("6x6/{}dof", model.dofs());
    for (name, method) in [
        ("dense", EigenMethod::Dense),
        ("sparse", EigenMethod::Sparse),
    ] {
        let opts = EigenOptions {
            method,
            ..Default::default()
        };
        g.bench_function(BenchmarkId::new(name, &label), |b| {
            b.iter(|| modes(black_box(k), black_box(m), 120, &opts).expect("modes"))
        });
    }
    g.finish();
}

criterion_group! { name = benches; config = common::short(3); targets = bench, many }
criterion_main!(benches);
