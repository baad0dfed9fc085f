//! Lowest 20 natural modes of clamped [(0/90)2]s plates, `eigen::modes` on the dense
//! path (shift-invert reduction, tridiagonalisation, inverse iteration; only up to ~1500
//! DOFs) and the sparse path (shift-invert block Lanczos over a sparse Cholesky),
//! sequential (`Par::Seq`, the default); 120 modes of the 6 × 6 plate on both paths; and
//! the basis ladder of an angle-ply shell strip (seed Fig. 9), the sweeps' largest cost:
//! 120 modes fresh, 240 fresh, and 120 → 240 by extension.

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

/// The strip of a seed Fig. 9 point: graphite–epoxy [(±30)2]s cylinder (L = 40, R = 20,
/// h = 0.04), n = 14, the default 20 × 4 symmetric strip (976 DOFs; an angle-ply wall,
/// so the half-wave strip, not the quarter wave). Its flutter bases are 120 modes and,
/// for ≈ 60 % of the Fig. 8–9 points, 240 by extending the 120.
fn strip(c: &mut Criterion) {
    use aeroshell::laminate::{Laminate, Material};
    use aeroshell::mesh::{Boundary, EdgeCondition};
    use aeroshell::{CircumferentialModel, Geometry, Model, ModelOptions};
    let mut g = c.benchmark_group("strip");
    g.sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .measurement_time(Duration::from_secs(3));
    let ge = Material::new(20.0e6, 1.4e6, 0.8e6, 0.3, 0.148e-3).expect("material");
    let angles = [30.0, -30.0, 30.0, -30.0, -30.0, 30.0, -30.0, 30.0];
    let model = Model::new(
        Geometry::Cylinder {
            length: 40.0,
            radius: 20.0,
        },
        Laminate::from_angles(ge, &angles, 0.04).expect("laminate"),
        Boundary::all(EdgeCondition::SimplySupported),
        ModelOptions {
            n: Some(14),
            circumferential: CircumferentialModel::SymmetricStrip,
            ..Default::default()
        },
    )
    .expect("strip");
    let label = format!("fig9_n14/{}dof", model.dofs());
    let opts = EigenOptions::default();
    for count in [120, 240] {
        g.bench_function(BenchmarkId::new(format!("fresh{count}"), &label), |b| {
            b.iter(|| model.modes(black_box(count), &opts).expect("modes"))
        });
    }
    let (prior, _) = model.modes(120, &opts).expect("modes");
    g.bench_function(BenchmarkId::new("extend120to240", &label), |b| {
        b.iter(|| {
            model
                .modes_extending(black_box(240), &opts, &prior)
                .expect("modes")
        })
    });
    g.finish();
}

criterion_group! { name = benches; config = common::short(3); targets = bench, many, strip }
criterion_main!(benches);
